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


def glb_chunk(path):
    """The .glb's binary chunk (the buffer)."""
    data = pathlib.Path(path).read_bytes()
    (length,) = struct.unpack("<I", data[12:16])
    start = 20 + length
    (bin_length,) = struct.unpack("<I", data[start:start + 4])
    return data[start + 8:start + 8 + bin_length]


def floats(doc, buffer, accessor, width):
    """The rows of a dense float accessor."""
    a = doc["accessors"][accessor]
    view = doc["bufferViews"][a["bufferView"]]
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    values = struct.unpack(f"<{a['count'] * width}f", buffer[start:start + 4 * a["count"] * width])
    return [values[i:i + width] for i in range(0, len(values), width)]


def check_normal_map(doc, buffer, size):
    """One material with normalTexture, one SIZE x SIZE PNG image in the buffer, TANGENT unit
    with |w| = 1 and TEXCOORD_0 in [0, 1] on every vertex; the targets keep POSITION/NORMAL."""
    assert len(doc["materials"]) == 1 and len(doc["images"]) == 1 and len(doc["textures"]) == 1
    assert doc["materials"][0]["normalTexture"]["index"] == 0
    image = doc["images"][0]
    assert image["mimeType"] == "image/png" and "uri" not in image
    view = doc["bufferViews"][image["bufferView"]]
    png = buffer[view.get("byteOffset", 0):view.get("byteOffset", 0) + view["byteLength"]]
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and png[12:16] == b"IHDR"
    assert struct.unpack(">II", png[16:24]) == (size, size)
    assert png[24:26] == bytes([8, 2])  # 8-bit RGB
    primitive = doc["meshes"][0]["primitives"][0]
    n = doc["accessors"][primitive["attributes"]["POSITION"]]["count"]
    tangents = floats(doc, buffer, primitive["attributes"]["TANGENT"], 4)
    uv = floats(doc, buffer, primitive["attributes"]["TEXCOORD_0"], 2)
    assert len(tangents) == len(uv) == n
    for t in tangents:
        assert abs(t[0] ** 2 + t[1] ** 2 + t[2] ** 2 - 1) < 1e-5 and abs(t[3]) == 1.0
    assert all(0.0 <= c <= 1.0 for row in uv for c in row)
    for target in primitive["targets"]:
        assert sorted(target) == ["NORMAL", "POSITION"]


def test_export_writes_the_tangent_space_normal_map(mimesh, built, build_dir, scratch):
    glb, gltf = scratch / "nm.glb", scratch / "nm.gltf"
    r = mimesh("export", built, "--level", 1, "-o", glb, "--normal-map", 128, "--json")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert report["normal_map"] == 128 and report["bytes"] == glb.stat().st_size
    check_normal_map(glb_json(glb), glb_chunk(glb), 128)
    # The same vertices as --texcoords (the atlas's, seams copied per face).
    r = mimesh("export", built, "--level", 1, "-o", scratch / "uv.glb", "--texcoords", 128, "--json")
    assert json.loads(r.stdout)["vertices"] == report["vertices"]
    r = mimesh("export", built, "--level", 1, "-o", gltf, "--normal-map", 128)
    assert r.returncode == 0, r.stderr
    assert "normal map 128 x 128" in r.stdout
    # The .gltf keeps the image in its .bin: no image file of its own.
    assert sorted(p.name for p in scratch.iterdir()) == ["nm.bin", "nm.glb", "nm.gltf", "uv.glb"]
    check_normal_map(json.loads(gltf.read_text()), (scratch / "nm.bin").read_bytes(), 128)
    validate(build_dir, glb, gltf)


def test_export_refuses_a_normal_map_it_cannot_bake(mimesh, mesh_dir, built, tmp_path):
    out = tmp_path / "out.glb"
    for args, message in ((["--normal-map", 32], "--normal-map 32: the map's size must be at least 64 texels"),
                          (["--normal-map", 64, "--level", "leaves"], "--normal-map needs a level L, not "
                           "leaves (the map is baked against L)")):
        r = mimesh("export", built, "-o", out, *(["--level", 1] if "leaves" not in args else []), *args)
        assert r.returncode == 2 and r.stderr == "mimesh: error: " + message + "\n"
    # A MIMesh whose input is missing: the pipeline's one line, no file.
    for name in ("hand.off", "hand_bent.off"):
        (tmp_path / name).write_bytes((mesh_dir / name).read_bytes())
    base = tmp_path / "pair.json"
    base.write_text(
        '{"format": "mimesh-base", "version": 1, "inputs": ["hand.off", "hand_bent.off"],\n'
        ' "vertices": [[0, 0], [300, 100], [600, 200], [900, 300]],\n'
        ' "triangles": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]}\n')
    pair = tmp_path / "pair.mimesh"
    assert mimesh("build", base, "--level", 1, "-o", pair).returncode == 0
    (tmp_path / "hand_bent.off").unlink()
    r = mimesh("export", pair, "--level", 1, "-o", out, "--normal-map", 64)
    assert r.returncode == 1
    assert r.stderr == f"mimesh: error: {pair}: input 1, {tmp_path / 'hand_bent.off'}, is missing\n"
    assert not out.exists()
