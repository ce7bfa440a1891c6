"""Shared fixtures of the Python suites: paths come from ctest's environment."""
import os
import pathlib
import subprocess

import pytest


def _path(name):
    value = os.environ.get(name)
    if not value:
        pytest.exit(f"{name} is not set: run the Python tests through ctest", returncode=2)
    return pathlib.Path(value)


@pytest.fixture(scope="session")
def build_dir():
    return _path("MIMESH_BUILD_DIR")


@pytest.fixture(scope="session")
def mimesh(build_dir):
    """Runs build/bin/mimesh with the given arguments; its CompletedProcess (text output)."""
    exe = build_dir / "bin" / "mimesh"
    assert exe.exists()

    def run(*args):
        return subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True, timeout=300)

    return run


@pytest.fixture(scope="session")
def mesh_dir():
    return _path("MIMESH_MESH_DIR")


@pytest.fixture(scope="session")
def test_data():
    return _path("MIMESH_TEST_DATA")


@pytest.fixture
def scratch(request):
    d = _path("MIMESH_TEST_OUTPUT") / ("python." + request.node.name)
    if d.exists():
        for p in sorted(d.rglob("*"), reverse=True):
            p.rmdir() if p.is_dir() and not p.is_symlink() else p.unlink()
    d.mkdir(parents=True, exist_ok=True)
    return d


@pytest.fixture
def hand_pair_base(mesh_dir, scratch):
    """A tetrahedron base mesh over the hand and its synthetic bent copy (K = 2)."""
    base = scratch / "pair.json"
    base.write_text(
        '{"format": "mimesh-base", "version": 1,\n'
        f' "inputs": ["{mesh_dir / "hand.off"}", "{mesh_dir / "hand_bent.off"}"],\n'
        ' "vertices": [[0, 0], [300, 100], [600, 200], [900, 300]],\n'
        ' "triangles": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]}\n'
    )
    return base
