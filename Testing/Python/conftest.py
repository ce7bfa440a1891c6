"""Shared fixtures of the Python suites: paths come from ctest's environment."""
import os
import pathlib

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
            p.unlink() if p.is_file() else p.rmdir()
    d.mkdir(parents=True, exist_ok=True)
    return d
