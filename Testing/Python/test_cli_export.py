"""mimesh export (glTF 2.0 with morph targets): the files it writes, each checked by the Khronos
validator (Testing/Scripts/validate_gltf.js, installed by .ci/build.sh), and its refusals."""
import json
import os
import pathlib
import struct
import subprocess

import pytest

SCRIPTS = pathlib.Path(__file__).resolve().parent.parent / "Scripts"


@pytest.fixture(scope="module")
def built(mimesh, build_dir, tmp_path_factory):
    """The authored quadruped base mesh (cow, bull, triceratops) built to M2."""
    out = tmp_path_factory.mktemp("export") / "quadrupeds.mimesh"
    r = mimesh("build", build_dir / "Data" / "quadrupeds.json", "--level", 2, "-o", out)
    assert r.returncode == 0, r.stdout + r.stderr
    return out


def validate(build_dir, *files):
    """The validator's report on `files`; fails the test on any error or warning (or no node)."""
    env = dict(os.environ, NODE_PATH=str(build_dir / "tools" / "node_modules"))
    r = subprocess.run(["node", str(SCRIPTS / "validate_gltf.js"), *map(str, files)],
                       capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.count(": 0 errors, 0 warnings") == len(files), r.stdout
    return r.stdout


def glb_json(path):
    data = pathlib.Path(path).read_bytes()
    assert data[:4] == b"glTF"
    (length,) = struct.unpack("<I", data[12:16])
    return json.loads(data[20:20 + length])


def test_export_writes_a_glb_and_a_gltf_with_its_bin(mimesh, built, build_dir, scratch):
    r = mimesh("export", built, "--level", 2, "-o", scratch / "q.glb", "--json")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert (report["faces"], report["morph_targets"]) == (1600, 2)
    assert report["bytes"] == (scratch / "q.glb").stat().st_size
    doc = glb_json(scratch / "q.glb")
    assert doc["meshes"][0]["extras"]["targetNames"] == ["bull", "triceratops"]
    r = mimesh("export", built, "--level", 2, "-o", scratch / "q.gltf", "--targets", "1,2",
               "--weights", "0.5", "--texcoords", 512)
    assert r.returncode == 0, r.stderr
    assert "1 morph targets" in r.stdout
    doc = json.loads((scratch / "q.gltf").read_text())
    assert doc["buffers"][0]["uri"] == "q.bin"
    assert doc["meshes"][0]["weights"] == [0.5]
    assert doc["meshes"][0]["extras"]["targetNames"] == ["triceratops"]
    assert sorted(p.name for p in scratch.iterdir()) == ["q.bin", "q.glb", "q.gltf"]
    validate(build_dir, scratch / "q.glb", scratch / "q.gltf")


def test_export_animates_the_key_sequence_and_samples_edited_paths(mimesh, built, build_dir, scratch):
    out = scratch / "keys.glb"
    r = mimesh("export", built, "--level", 2, "-o", out, "--animate", "0,1,2", "--seconds", 4, "--json")
    assert r.returncode == 0, r.stderr
    doc = glb_json(out)
    sampler = doc["animations"][0]["samplers"][0]
    assert doc["accessors"][sampler["input"]]["count"] == 3
    assert doc["accessors"][sampler["input"]]["max"] == [4.0]
    # Data/quadrupeds-paths.json edits leg 0 -> 1: 7 in-betweens (8 samples) become targets.
    paths = SCRIPTS.parent.parent / "Data" / "quadrupeds-paths.json"
    sampled = scratch / "sampled.glb"
    r = mimesh("export", built, "--level", 2, "-o", sampled, "--animate", "0,1,2", "--paths", paths, "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["morph_targets"] == 2 + 7
    names = glb_json(sampled)["meshes"][0]["extras"]["targetNames"]
    assert names[:3] == ["bull", "triceratops", "cow->bull 0.125"]
    validate(build_dir, out, sampled)


@pytest.mark.parametrize("args, message", [
    (["--level", 5], "OUT: level 5 was not built: the MIMesh has levels 0..2"),
    (["--level", 2, "--targets", "0,3"], "OUT: target 3 does not exist: the MIMesh has 3 inputs"),
    (["--level", 2, "--animate", "0,7"], "OUT: animation key 7 does not exist: the MIMesh has 3 inputs"),
    (["--level", 2, "--targets", "0,1", "--animate", "0,2"],
     "OUT: animation key 2 is not one of the targets written"),
    (["--level", 2, "--weights", "0.5"], "OUT: 1 default weights for 2 morph targets"),
])
def test_export_refusals_name_the_defect_and_write_nothing(mimesh, built, scratch, args, message):
    out = scratch / "out.glb"
    r = mimesh("export", built, "-o", out, *args)
    assert r.returncode == 1
    assert r.stderr == "mimesh: error: " + message.replace("OUT", str(out)) + "\n"
    assert list(scratch.iterdir()) == []


def test_export_refuses_a_folder_that_does_not_exist(mimesh, built, scratch):
    out = scratch / "missing" / "out.gltf"
    r = mimesh("export", built, "--level", 2, "-o", out)
    assert r.returncode == 1
    assert r.stderr == f"mimesh: error: {out}: the folder {out.parent} does not exist\n"
    assert list(scratch.iterdir()) == []
    r = mimesh("export", built, "--level", 2, "-o", scratch / "out.glb", "--paths", "p.json")
    assert r.returncode != 0 and "--animate" in r.stderr
