"""mimesh bake (the normal maps of a .mimesh file) and mimesh extract --normal-map, and their
refusals."""
import json
import re

import pytest


@pytest.fixture(scope="module")
def built(mimesh, build_dir, tmp_path_factory):
    """The authored quadruped base mesh (cow, bull, triceratops) built to M3."""
    out = tmp_path_factory.mktemp("maps") / "quadrupeds.mimesh"
    r = mimesh("build", build_dir / "Data" / "quadrupeds.json", "--level", 3, "-o", out)
    assert r.returncode == 0, r.stdout + r.stderr
    return out


@pytest.mark.parametrize("fmt, magic", [("png", b"\x89PNG"), ("tga", None), ("exr", b"\x76\x2f\x31\x01")])
def test_bake_writes_one_map_per_input(mimesh, built, scratch, fmt, magic):
    r = mimesh("bake", built, "-o", scratch / "maps", "--size", 128, "--format", fmt, "--json")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    names = [m["file"].split("/")[-1] for m in report["maps"]]
    assert names == [f"cow.{fmt}", f"bull.{fmt}", f"triceratops.{fmt}"]
    assert sorted(p.name for p in (scratch / "maps").iterdir()) == sorted(names)
    for m in report["maps"]:
        assert 25 < m["interpolated_percent"] < 100  # 128 texels: the padding takes much
        assert m["gutter_percent"] > 0
        if magic:
            assert (scratch / "maps" / m["file"].split("/")[-1]).read_bytes()[:4] == magic


def test_bake_refuses_a_small_size_and_writes_nothing(mimesh, built, scratch):
    r = mimesh("bake", built, "-o", scratch / "maps", "--size", 63)
    assert r.returncode == 1
    assert "a normal map of 63 x 63 texels is refused: the size must be from 64 to 16384" in r.stderr
    assert not (scratch / "maps").exists()
    r = mimesh("bake", built, "-o", scratch / "maps", "--size", "big")
    assert r.returncode != 0 and "big" in r.stderr


def test_extract_writes_an_obj_with_texture_coordinates_and_its_material(mimesh, built, scratch):
    r = mimesh("bake", built, "-o", scratch, "--size", 256)
    assert r.returncode == 0, r.stderr
    r = mimesh("extract", built, "--level", 2, "--target", 1, "--normal-map", scratch / "bull.png",
               "-o", scratch / "bull2.obj", "--json")
    assert r.returncode == 0, r.stderr
    obj = (scratch / "bull2.obj").read_text().splitlines()
    assert obj[:2] == ["mtllib bull2.mtl", "usemtl mimesh_normal_map"]
    vt = [l for l in obj if l.startswith("vt ")]
    v = [l for l in obj if l.startswith("v ")]
    assert len(vt) == len(v) == json.loads(r.stdout)["vertices"]
    assert all(0 < float(x) < 1 for l in vt for x in l.split()[1:])
    assert "norm bull.png" in (scratch / "bull2.mtl").read_text().splitlines()
    # Without the map the same level has fewer vertices: none copied along the base edges.
    r = mimesh("extract", built, "--level", 2, "--target", 1, "-o", scratch / "plain.obj", "--json")
    assert json.loads(r.stdout)["vertices"] == 52 + 150 * 3 + 100 * 3
    assert not any(l.startswith("vt ") for l in (scratch / "plain.obj").read_text().splitlines())


def test_extract_refuses_a_missing_or_unreadable_map(mimesh, built, scratch):
    r = mimesh("extract", built, "--level", 2, "--normal-map", scratch / "none.png",
               "-o", scratch / "x.obj")
    assert r.returncode == 1
    assert f"{scratch / 'none.png'}: no such file" in r.stderr
    (scratch / "bad.png").write_text("not an image")
    r = mimesh("extract", built, "--level", 2, "--normal-map", scratch / "bad.png",
               "-o", scratch / "x.obj")
    assert r.returncode == 1 and "cannot read the image" in r.stderr
    assert sorted(p.name for p in scratch.iterdir()) == ["bad.png"]


def test_render_a_strip_with_blended_maps_and_refuse_missing_ones(mimesh, built, scratch):
    r = mimesh("bake", built, "-o", scratch / "maps", "--size", 128)
    assert r.returncode == 0, r.stderr
    r = mimesh("render", built, "--level", 2, "--normal-maps", scratch / "maps", "--color", "plain",
               "--weights", "1,0,0;0.5,0.5,0;0,0,1", "--size", "160x120", "-o", scratch / "strip.png",
               "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["width"] == 3 * 160
    r = mimesh("render", built, "--level", 2, "--normal-maps", scratch / "none", "-o", scratch / "x.png")
    assert r.returncode == 1
    assert f"{scratch / 'none' / 'cow.png'}: no such file" in r.stderr
    assert not (scratch / "x.png").exists()


def test_bake_prints_the_storage_table(mimesh, built, scratch):
    """Paper Table 2: the MIMesh file and the K maps against the K inputs as OBJ, in bytes."""
    r = mimesh("bake", built, "-o", scratch / "maps", "--size", 128, "--storage")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    start = lines.index("storage (paper Table 2), bytes:")
    rows = [re.fullmatch(r"  (.{13})\s*(\d+)  (.*)", l) for l in lines[start + 1:-1]]
    assert all(rows), lines[start:]
    parts = [m.group(1).strip() for m in rows]
    sizes = [int(m.group(2)) for m in rows]
    names = [m.group(3) for m in rows]
    assert parts == ["MIMesh", "normal map", "normal map", "normal map", "stored",
                     "input as OBJ", "input as OBJ", "input as OBJ", "inputs"]
    # Each file's row is its size on disk; the totals add up; the ratio is theirs.
    assert names[0] == str(built) and sizes[0] == built.stat().st_size
    for i, name in enumerate(["cow", "bull", "triceratops"]):
        assert names[1 + i] == str(scratch / "maps" / f"{name}.png")
        assert sizes[1 + i] == (scratch / "maps" / f"{name}.png").stat().st_size
        assert names[5 + i].endswith(f"/{name}.off")
        assert sizes[5 + i] > 100_000  # thousands of `v` and `f` lines
    assert sizes[4] == sum(sizes[:4]) and names[4] == "the MIMesh (to M3) and 3 maps"
    assert sizes[8] == sum(sizes[5:8]) and names[8] == "the 3 inputs as OBJ"
    assert lines[-1].startswith(f"  ratio {sizes[4] / sizes[8]:.3f} (stored / inputs")
    # The same in the JSON report; nothing is left beside the maps.
    r = mimesh("bake", built, "-o", scratch / "maps", "--size", 128, "--storage", "--json")
    assert r.returncode == 0, r.stderr
    storage = json.loads(r.stdout)["storage"]
    assert [row["part"] for row in storage["rows"]] == parts[:4] + parts[5:8]
    assert [row["bytes"] for row in storage["rows"]] == sizes[:4] + sizes[5:8]
    assert (storage["stored_bytes"], storage["input_bytes"]) == (sizes[4], sizes[8])
    assert storage["max_level"] == 3
    assert storage["ratio"] == pytest.approx(sizes[4] / sizes[8], rel=1e-12)
    assert sorted(p.name for p in (scratch / "maps").iterdir()) == ["bull.png", "cow.png", "triceratops.png"]


def test_bake_a_tangent_space_map_and_refuse_a_missing_level(mimesh, built, scratch):
    """--space tangent --level L: maps relative to M^L's frames, mostly its own normal (blue)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
    r = mimesh("bake", built, "-o", scratch / "tangent", "--size", 128, "--space", "tangent",
               "--level", 2, "--json")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert (report["space"], report["level"]) == ("tangent", 2)
    reader = vtkPNGReader()
    reader.SetFileName(str(scratch / "tangent" / "bull.png"))
    reader.Update()
    rgb = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    used = rgb[(rgb != 0).any(axis=1)]
    assert len(used) > 0.5 * len(rgb)
    assert sorted(used[:, 2])[len(used) // 2] > 240  # z = n . N near 1: (z + 1) / 2 near 255
    for args, message in [
        (["--space", "tangent"], "--space tangent needs --level L"),
        (["--level", "2"], "--level is for --space tangent"),
        (["--space", "tangent", "--level", "9"],
         "level 9 was not built: the MIMesh has levels 0..3 (for a tangent-space map)"),
    ]:
        r = mimesh("bake", built, "-o", scratch / "none", *args)
        assert r.returncode != 0 and message in r.stderr, r.stderr
        assert r.stderr.count("error") == 1, r.stderr
        assert not (scratch / "none").exists()


def test_render_refuses_maps_of_two_sizes_an_unreadable_map_and_one_not_rgb(mimesh, built, scratch):
    """The issue's bad input for --normal-maps: one error each, no picture written."""
    import shutil
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    for size in (128, 256):
        r = mimesh("bake", built, "-o", scratch / str(size), "--size", size)
        assert r.returncode == 0, r.stderr
    shutil.copy(scratch / "256" / "bull.png", scratch / "128" / "bull.png")
    render = ["render", built, "--level", 2, "--weights", "0.5,0.5,0", "-o", scratch / "x.png",
              "--normal-maps", scratch / "128"]
    r = mimesh(*render)
    assert r.returncode == 1
    assert r.stderr == (f"mimesh: error: {scratch / '128' / 'bull.png'}: the map is 256 x 256 texels, "
                        f"{scratch / '128' / 'cow.png'} 128 x 128: the maps of one MIMesh are of one size\n")
    (scratch / "128" / "bull.png").write_text("not an image")
    r = mimesh(*render)
    assert r.returncode == 1 and r.stderr.count("error") == 1 and "cannot read the image" in r.stderr
    rgba = vtkImageData()
    rgba.SetDimensions(128, 128, 1)
    rgba.AllocateScalars(3, 4)  # VTK_UNSIGNED_CHAR, RGBA
    writer = vtkPNGWriter()
    writer.SetInputData(rgba)
    writer.SetFileName(str(scratch / "128" / "bull.png"))
    writer.Write()
    r = mimesh(*render)
    assert r.returncode == 1
    assert r.stderr == (f"mimesh: error: {scratch / '128' / 'bull.png'}: the image has 4 channels, "
                        "a normal map has 3 (RGB)\n")
    assert not (scratch / "x.png").exists()
