"""`mimesh landmarks` (vtkMIMeshSuggestLandmarks): a landmark file of the tips matched on every
input that `mimesh base` takes, pictures of each input with its tips numbered, and one clear
refusal for what it cannot do."""
import json

import mimesh  # noqa: F401 (first: it makes OSMesa answer VTK's GL calls)
from mimesh import vtkMIMeshImageReader
from vtkmodules.util.numpy_support import vtk_to_numpy


def _meshes(mesh_dir):
    return [mesh_dir / f"{m}.off" for m in ("cow", "bull", "triceratops")]


def _rgb(png):
    reader = vtkMIMeshImageReader()
    reader.SetFileName(str(png))
    reader.Update()
    assert reader.GetOutput().GetDimensions()[:2] == (800, 600)
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).astype(int)


def test_landmarks_writes_a_file_that_base_builds_from(mimesh, mesh_dir, scratch):
    meshes = _meshes(mesh_dir)
    tips, pictures = scratch / "tips.json", scratch / "pictures"
    r = mimesh("landmarks", *meshes, "-o", tips, "--render", pictures, "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    written = json.loads(tips.read_text())
    assert written["format"] == "mimesh-landmarks"
    assert len(written["landmarks"]) == out["landmarks"] >= 4
    assert [l["name"] for l in written["landmarks"]] == [f"tip_{i + 1}" for i in range(out["landmarks"])]
    for k, entry in enumerate(out["inputs"]):
        # Each landmark is one of the input's tips, and each tip is reported once.
        named = {t["vertex"]: t["landmark"] for t in entry["tips"]}
        for landmark in written["landmarks"]:
            assert named[landmark["ids"][k]] == landmark["name"]
        assert [p.split("/")[-1] for p in entry["pictures"]] == [
            f"{meshes[k].stem}_front.png", f"{meshes[k].stem}_back.png"]
    # Landmarks green, unmatched tips orange, on the cow from the front.
    rgb = _rgb(pictures / "cow_front.png")
    green = ((rgb[:, 1] > 120) & (rgb[:, 0] < 80) & (rgb[:, 2] < 110)).sum()
    orange = ((rgb[:, 0] > 200) & (rgb[:, 1] > 100) & (rgb[:, 1] < 170) & (rgb[:, 2] < 60)).sum()
    unmatched = sum(t["landmark"] is None for t in out["inputs"][0]["tips"])
    assert green > 0 and (orange > 0) == (unmatched > 0), (green, orange, unmatched)
    r = mimesh("base", *meshes, "--landmarks", tips, "--keep-connectivity", "-o", scratch / "base.json")
    assert r.returncode == 0, r.stderr
    assert f"({out['landmarks']} base vertices" in r.stdout


def test_landmarks_prints_what_it_found(mimesh, mesh_dir, scratch):
    meshes = _meshes(mesh_dir)
    r = mimesh("landmarks", *meshes, "-o", scratch / "tips.json")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith(f"wrote {scratch / 'tips.json'} (") and lines[0].endswith(
        " landmarks: the tips matched on every input)")
    for k, mesh in enumerate(meshes):
        assert lines[1 + k].startswith(f"{mesh}: "), lines


def test_landmarks_refuses_one_mesh_and_an_output_that_is_an_input(mimesh, mesh_dir, scratch):
    r = mimesh("landmarks", "--help")
    assert r.returncode == 0 and "landmarks [OPTIONS] meshes..." in r.stdout, r.stdout
    r = mimesh("landmarks", mesh_dir / "cow.off", "-o", scratch / "one.json")
    assert r.returncode != 0
    assert r.stderr.startswith("meshes: At least 2 required but received 1\n"), r.stderr
    assert not (scratch / "one.json").exists()
    copy = scratch / "cow.off"
    copy.write_bytes((mesh_dir / "cow.off").read_bytes())
    before = copy.read_bytes()
    r = mimesh("landmarks", copy, mesh_dir / "bull.off", "-o", copy)
    assert r.returncode == 1
    assert r.stderr.count("\n") == 1 and str(copy) in r.stderr, r.stderr
    assert copy.read_bytes() == before
    r = mimesh("landmarks", mesh_dir / "cow.off", scratch / "missing.off", "-o", scratch / "m.json")
    assert r.returncode == 1
    assert str(scratch / "missing.off") in r.stderr and r.stderr.count("\n") == 1, r.stderr
    assert not (scratch / "m.json").exists()
