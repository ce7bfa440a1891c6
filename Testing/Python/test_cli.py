"""The mimesh command line: exit statuses, messages, and files written whole or not at all."""
import json
import os
import re
import shutil
import struct
import subprocess

import pytest


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", head[16:24])


GOOD = ["cow", "bull", "triceratops", "homer", "hand", "cactus"]
REFUSED = {
    "elephant": "elephant.off: genus 3, the method needs genus 0",
    "elk": "elk.off: genus 1, the method needs genus 0",
    "mushroom": "mushroom.off: 64 boundary edges in 1 loop (first: edge 137-2048), the method needs a closed surface",
    "pig": "pig.off: 55 boundary edges in 7 loops (first: edge 0-2), the method needs a closed surface",
}


def test_check_good_meshes(mimesh, mesh_dir):
    r = mimesh("check", *[mesh_dir / f"{m}.off" for m in GOOD])
    assert r.returncode == 0, r.stdout + r.stderr
    lines = r.stdout.splitlines()
    assert len(lines) == len(GOOD)
    for m, line in zip(GOOD, lines):
        assert line.startswith(f"{mesh_dir / m}.off: ok: ")
        assert line.endswith("genus 0") or "warning" in line
    assert r.stderr == ""


@pytest.mark.parametrize("name", sorted(REFUSED))
def test_check_refuses(mimesh, mesh_dir, name):
    r = mimesh("check", mesh_dir / f"{name}.off")
    assert r.returncode == 1
    assert r.stdout == f"{mesh_dir}/{REFUSED[name]}\n"


def test_check_one_bad_mesh_fails_the_whole_call(mimesh, mesh_dir, test_data):
    r = mimesh("check", mesh_dir / "cow.off", test_data / "Meshes" / "bowtie_vertex.off")
    assert r.returncode == 1
    assert len(r.stdout.splitlines()) == 2
    assert "non-manifold vertex (first: vertex 0, where 2 fans of faces meet)" in r.stdout


def test_check_json(mimesh, mesh_dir):
    r = mimesh("check", "--json", mesh_dir / "elk.off", mesh_dir / "hand.off")
    assert r.returncode == 1
    data = json.loads(r.stdout)
    assert [d["ok"] for d in data] == [False, True]
    assert data[0]["genus"] == 1 and data[0]["euler_characteristic"] == 0
    assert data[1]["vertices"] == 1197 and data[1]["triangles"] == 2390


def test_json_output_is_valid_utf8_whatever_the_file_names(build_dir, mesh_dir, scratch):
    """A byte that is not UTF-8 in a file name is written as \\xHH in --json output."""
    name = os.fsencode(str(scratch)) + b"/caf\xe9.off"  # Latin-1, not UTF-8
    shutil.copy(mesh_dir / "hand.off", name)
    missing = os.fsencode(str(scratch)) + b"/\xff.off"
    r = subprocess.run([os.fsencode(str(build_dir / "bin" / "mimesh")), b"check", b"--json", name, missing],
                       capture_output=True)
    assert r.returncode == 1
    data = json.loads(r.stdout.decode("utf-8"))  # strict: fails on any byte that is not UTF-8
    assert data[0]["file"] == f"{scratch}/caf\\xE9.off" and data[0]["ok"] is True
    assert data[1]["file"] == f"{scratch}/\\xFF.off" and data[1]["ok"] is False
    assert data[1]["error"] == f"{scratch}/\\xFF.off: cannot open the file"


def test_check_missing_and_unknown_files(mimesh, scratch):
    r = mimesh("check", scratch / "none.off", scratch / "x.xyz")
    assert r.returncode == 1
    assert r.stderr.splitlines() == [
        f"mimesh: error: {scratch}/none.off: cannot open the file",
        f"mimesh: error: {scratch}/x.xyz: unknown mesh format 'xyz', expected .off, .obj, .ply, .stl or .vtp",
    ]


def test_render_cow_without_display(mimesh, mesh_dir, scratch):
    assert "DISPLAY" not in os.environ
    out = scratch / "cow.png"
    r = mimesh("render", mesh_dir / "cow.off", "-o", out, "--size", "320x200")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith(f"wrote {out} (320x200, llvmpipe")
    assert r.stderr == "", "no GLEW or GLX message"
    assert png_size(out) == (320, 200)
    assert not list(scratch.glob("*.tmp.*"))


def test_render_json(mimesh, mesh_dir, scratch):
    r = mimesh("render", mesh_dir / "hand.off", "-o", scratch / "hand.png", "--json")
    assert r.returncode == 0
    data = json.loads(r.stdout)
    assert data["width"] == 800 and data["height"] == 600
    assert "llvmpipe" in data["renderer"]


@pytest.mark.parametrize("size", ["10", "0x10", "800x", "99999x10", "axb"])
def test_render_refuses_bad_sizes(mimesh, mesh_dir, scratch, size):
    out = scratch / "x.png"
    r = mimesh("render", mesh_dir / "cow.off", "-o", out, "--size", size)
    assert r.returncode == 2
    assert f"--size '{size}' must be WIDTHxHEIGHT" in r.stderr
    assert not out.exists()


def test_render_missing_mesh_writes_nothing(mimesh, scratch):
    out = scratch / "x.png"
    r = mimesh("render", scratch / "none.off", "-o", out)
    assert r.returncode == 1
    assert r.stderr.splitlines()[0] == f"mimesh: error: {scratch}/none.off: cannot open the file"
    assert not out.exists()
    assert not list(scratch.glob("*"))


def test_render_into_missing_directory(mimesh, mesh_dir, scratch):
    out = scratch / "no" / "dir" / "x.png"
    r = mimesh("render", mesh_dir / "cow.off", "-o", out)
    assert r.returncode == 1
    assert f"mimesh: error: {out}: cannot write the file" in r.stderr


def test_usage_errors(mimesh):
    assert mimesh().returncode != 0
    assert mimesh("frobnicate").returncode != 0
    r = mimesh("--version")
    assert r.returncode == 0 and "mimesh" in r.stdout


def test_base_then_partition(mimesh, mesh_dir, scratch):
    base = scratch / "quadrupeds.json"
    r = mimesh("base", mesh_dir / "cow.off", mesh_dir / "bull.off", mesh_dir / "triceratops.off",
               "-o", base, "--vertices", "30", "--rotate", "1:0:180:0", "--keep-connectivity")
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith(f"wrote {base} (30 base vertices, 56 triangles)\nchecking its partition")
    assert r.stdout.count(" 56 patches, 84 curves, ") == 3
    out = scratch / "partition"
    r = mimesh("partition", base, "-o", out, "--json")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert [d["patches"] for d in data["inputs"]] == [56, 56, 56]
    assert [d["flipped_parameter_triangles"] for d in data["inputs"]] == [0, 0, 0]
    assert all(d["bijective"] for d in data["inputs"])
    for name in ("cow", "bull", "triceratops"):
        assert (out / f"{name}.cut.vtp").stat().st_size > 0
        assert (out / f"{name}.curves.vtp").stat().st_size > 0
    assert not list(out.glob("*.tmp.*"))


def test_base_refuses_bad_rotation_and_partition_bad_base(mimesh, mesh_dir, scratch):
    r = mimesh("base", mesh_dir / "cow.off", mesh_dir / "bull.off", "-o", scratch / "b.json", "--rotate", "1:y:180")
    assert r.returncode == 2
    assert "--rotate '1:y:180' must be INPUT:X:Y:Z (degrees)" in r.stderr
    assert not (scratch / "b.json").exists()
    for rotation in ("99999999999:0:0:0", "1:1.2.3:0:0", "1:0:1e999:0"):
        r = mimesh("base", mesh_dir / "cow.off", mesh_dir / "bull.off", "-o", scratch / "b.json",
                   "--rotate", rotation)
        assert r.returncode == 2, r.stderr
        assert f"--rotate '{rotation}' must be INPUT:X:Y:Z (degrees)" in r.stderr
        assert not (scratch / "b.json").exists()
    bad = scratch / "bad.json"
    bad.write_text('{"format": "mimesh-base", "version": 1, "inputs": ["cow.off"]}')
    r = mimesh("partition", bad, "-o", scratch / "out")
    assert r.returncode == 1
    assert r.stderr.strip() == f"mimesh: error: {bad}: 'inputs' must list at least 2 mesh files (the method morphs K >= 2)"


def test_partition_check_geodesic(mimesh, mesh_dir, scratch):
    base = scratch / "hands.json"
    base.write_text(
        '{"format": "mimesh-base", "version": 1,\n'
        f' "inputs": ["{mesh_dir / "hand.off"}", "{mesh_dir / "hand_bent.off"}"],\n'
        ' "vertices": [[0, 0], [300, 100], [600, 200], [900, 300]],\n'
        ' "triangles": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]}\n'
    )
    r = mimesh("partition", base, "-o", scratch / "out", "--check-geodesic", "--json")
    assert r.returncode == 0, r.stderr
    for entry in json.loads(r.stdout)["inputs"]:
        g = entry["curve_length_over_exact_geodesic"]
        assert g["curves"] == 6
        assert 1.0 - 1e-9 <= g["min"] <= g["median"] <= g["max"]
    r = mimesh("partition", base, "-o", scratch / "out2", "--check-geodesic")
    assert r.returncode == 0
    assert r.stdout.count("curve length / exact geodesic over 6 curves: min 1.0") == 2


def test_partition_heuristic_weights(mimesh, mesh_dir, scratch):
    base = scratch / "hands-weights.json"
    base.write_text(
        '{"format": "mimesh-base", "version": 1,\n'
        f' "inputs": ["{mesh_dir / "hand.off"}", "{mesh_dir / "hand_bent.off"}"],\n'
        ' "vertices": [[0, 0], [300, 100], [600, 200], [900, 300]],\n'
        ' "triangles": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]}\n'
    )
    for given, expected in ((None, [1.2, 1.03]), ("1,1", [1.0, 1.0]), ("1.5,1.1", [1.5, 1.1])):
        extra = [] if given is None else ["--heuristic-weights", given]
        r = mimesh("partition", base, "-o", scratch / "weights", "--json", *extra)
        assert r.returncode == 0, r.stderr
        inputs = json.loads(r.stdout)["inputs"]
        assert [e["heuristic_weights"] for e in inputs] == [expected, expected]
        assert all(e["ok"] and e["patches"] == 4 for e in inputs)
    for bad, message in (("0.5,1", "--heuristic-weights: Value 0.5 not in range"),
                         ("1.2", "--heuristic-weights: At least 2 required but received 1")):
        r = mimesh("partition", base, "-o", scratch / "weights", "--heuristic-weights", bad)
        assert r.returncode != 0
        assert r.stderr.startswith(message), r.stderr


def test_base_from_landmarks(mimesh, mesh_dir, scratch):
    landmarks = mesh_dir.parent / "quadrupeds-landmarks.json"
    meshes = [mesh_dir / f"{m}.off" for m in ("cow", "bull", "triceratops")]
    base = scratch / "quadrupeds.json"
    r = mimesh("base", *meshes, "--landmarks", landmarks, "-o", base)
    assert r.returncode == 0, r.stdout + r.stderr
    # The simplified cow's connectivity, then flips of base edges whose curves detoured (how
    # many is the tool's business; one line each, and none left detouring).
    assert r.stdout.startswith(f"wrote {base} (52 base vertices, 100 triangles)\n")
    m = re.search(r"^(\d+) curves detoured; (\d+) base edges flipped, 0 curves still detour$", r.stdout, re.M)
    assert m, r.stdout
    assert r.stdout.count("  base edge ") == int(m.group(2)) and "  still: " not in r.stdout
    assert r.stdout.count(" 100 patches, 150 curves, ") == 3
    assert r.stdout.count(" repairs, 0 flipped parameter triangles") == 3
    names = [v["name"] for v in json.loads(base.read_text())["vertices"]]
    assert names == [l["name"] for l in json.loads(landmarks.read_text())["landmarks"]]
    # Meshes in another order than the landmarks' inputs are refused, naming both.
    r = mimesh("base", meshes[1], meshes[0], meshes[2], "--landmarks", landmarks, "-o", scratch / "b.json")
    assert r.returncode == 1
    assert r.stderr.strip() == (f"mimesh: error: {landmarks}: input 0 of the landmarks is meshes/cow.off, "
                                f"but the mesh given is {meshes[1]}")
    assert not (scratch / "b.json").exists()
    # A landmark out of range on one input: the landmark file, the landmark and the input.
    bad = scratch / "bad.json"
    data = json.loads(landmarks.read_text())
    data["landmarks"][5]["ids"][2] = 2832
    bad.write_text(json.dumps(data))
    r = mimesh("base", *meshes, "--landmarks", bad, "-o", scratch / "c.json")
    assert r.returncode == 1
    assert r.stderr.strip() == (f"mimesh: error: {bad}: landmark 5 (cheek_left): id 2832 on input 2 "
                                f"({meshes[2]}) is out of range (2832 vertices)")
    assert not (scratch / "c.json").exists()


def test_base_from_few_landmarks_completed(mimesh, mesh_dir, scratch):
    # 16 tips and joints, completed to 24 base vertices (vtkMIMeshCompleteBaseMesh): the
    # landmarks first, with their names and ids, the added vertices unnamed (a bare id list).
    landmarks = mesh_dir.parent / "quadrupeds-tips.json"
    meshes = [mesh_dir / f"{m}.off" for m in ("cow", "bull", "triceratops")]
    base = scratch / "tips.json"
    r = mimesh("base", *meshes, "--landmarks", landmarks, "--vertices", "24", "--keep-connectivity",
               "-o", base)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith(f"wrote {base} (24 base vertices, 44 triangles)\n")
    assert r.stdout.count(" 44 patches, 66 curves, ") == 3
    assert re.search(r"^base: propose [0-9.]+ s, check [0-9.]+ s, complete [0-9.]+ s, "
                     r"check completed [0-9.]+ s, partition", r.stdout, re.M), r.stdout
    vertices = json.loads(base.read_text())["vertices"]
    given = json.loads(landmarks.read_text())["landmarks"]
    assert [v["name"] for v in vertices[:16]] == [l["name"] for l in given]
    assert [v["ids"] for v in vertices[:16]] == [l["ids"] for l in given]
    assert all(isinstance(v, list) and len(v) == 3 for v in vertices[16:])
    # Without --vertices, the landmarks alone.
    r = mimesh("base", *meshes, "--landmarks", landmarks, "--keep-connectivity", "-o", base)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith(f"wrote {base} (16 base vertices, 28 triangles)\n")
    assert " complete " not in r.stdout


def test_render_and_plot_run_in_mimesh_render(build_dir, mesh_dir, tmp_path):
    # mimesh itself does not load the offscreen rendering (OSMesa and its LLVM): `render` and
    # `plot` execute mimesh_render beside it, with the same arguments. Without it, one error.
    exe = build_dir / "bin" / "mimesh"
    libraries = subprocess.run(["ldd", str(exe)], capture_output=True, text=True).stdout
    assert "libOSMesa" not in libraries and "libLLVM" not in libraries
    alone = tmp_path / "mimesh"
    alone.write_bytes(exe.read_bytes())
    alone.chmod(0o755)
    r = subprocess.run([str(alone), "render", str(mesh_dir / "cow.off"), "-o", str(tmp_path / "cow.png")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 1
    assert r.stderr == (f"mimesh: error: render runs {tmp_path / 'mimesh_render'}, which could not be "
                        "started (No such file or directory)\n")
    assert not (tmp_path / "cow.png").exists()
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    r = subprocess.run([str(exe), "render", str(mesh_dir / "cow.off"), "-o", str(tmp_path / "cow.png"),
                        "--size", "64x48"], capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    assert png_size(tmp_path / "cow.png") == (64, 48)
