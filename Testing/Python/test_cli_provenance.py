"""Provenance (issue 16, item 4): a .mimesh file records the size and content hash of each input;
what measures against the inputs (error, plot, bake) refuses an input that changed or is
missing, naming it and what changed, while what needs only the MIMesh (extract, render, info)
runs without any input."""
import json
import shutil

import pytest


@pytest.fixture
def pair(mimesh, mesh_dir, tmp_path):
    for name in ("hand.off", "hand_bent.off"):
        shutil.copy(mesh_dir / name, tmp_path / name)
    base = tmp_path / "pair.json"
    base.write_text(
        '{"format": "mimesh-base", "version": 1, "inputs": ["hand.off", "hand_bent.off"],\n'
        ' "vertices": [[0, 0], [300, 100], [600, 200], [900, 300]],\n'
        ' "triangles": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]}\n')
    out = tmp_path / "pair.mimesh"
    r = mimesh("build", base, "--level", 1, "-o", out)
    assert r.returncode == 0, r.stderr
    return out


def test_an_input_that_changed_is_refused_by_what_measures_against_it(mimesh, pair):
    bent = pair.parent / "hand_bent.off"
    original = bent.read_bytes()
    prefix = f"mimesh: error: {pair}: input 1, {bent}, "
    remedy = ": rebuild the MIMesh, or restore the input"
    bent.write_bytes(original + b"# one more line\n")
    for args in (("error", pair, "--level", 1), ("plot", pair, "-o", pair.parent / "p.png"),
                 ("bake", pair, "-o", pair.parent / "maps")):
        r = mimesh(*args)
        assert r.returncode == 1, args
        assert r.stderr.strip() == (prefix + f"has changed since the MIMesh was built ({len(original)} bytes "
                                    f"then, {len(original) + 16} now){remedy}"), args
    assert not (pair.parent / "p.png").exists() and not (pair.parent / "maps").exists()
    # The same size, another content: the hash tells.
    changed = bytearray(original)
    changed[original.index(b"\n") + 1] ^= 1
    bent.write_bytes(bytes(changed))
    r = mimesh("error", pair, "--level", 1)
    assert r.returncode == 1
    assert r.stderr.startswith(prefix + "has changed since the MIMesh was built (same size, content hash ")
    assert r.stderr.strip().endswith(remedy)
    bent.unlink()
    r = mimesh("error", pair, "--level", 1)
    assert r.returncode == 1 and r.stderr.strip() == prefix + "is missing"
    bent.write_bytes(original)
    r = mimesh("error", pair, "--level", 1, "--json")
    assert r.returncode == 0, r.stderr


def test_what_needs_only_the_mimesh_runs_without_its_inputs(mimesh, pair):
    for name in ("hand.off", "hand_bent.off"):
        (pair.parent / name).unlink()
    r = mimesh("extract", pair, "--level", 1, "--target", 1, "-o", pair.parent / "bent.obj")
    assert r.returncode == 0, r.stderr
    r = mimesh("info", pair, "--json")
    assert r.returncode == 0, r.stderr
    assert [i["exists"] for i in json.loads(r.stdout)["inputs"]] == [False, False]
    r = mimesh("render", pair, "--level", 1, "--size", "64x48", "-o", pair.parent / "r.png")
    assert r.returncode == 0, r.stderr
