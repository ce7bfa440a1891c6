"""mimesh build / info / extract / error / render on a .mimesh file, and their refusals."""
import json
import struct

import pytest


@pytest.fixture(scope="module")
def built(mimesh, build_dir, tmp_path_factory):
    """The authored quadruped base mesh (cow, bull, triceratops) built to M3."""
    out = tmp_path_factory.mktemp("mimesh") / "quadrupeds.mimesh"
    r = mimesh("build", build_dir / "Data" / "quadrupeds.json", "--level", 3, "-o", out, "--json")
    assert r.returncode == 0, r.stdout + r.stderr
    return out, json.loads(r.stdout)


def test_build_reports_every_stage(built):
    out, report = built
    assert out.exists()
    assert [i["patches"] for i in report["inputs"]] == [100, 100, 100]
    assert [i["flipped_parameter_triangles"] for i in report["inputs"]] == [0, 0, 0]
    assert len(report["fit"]["levels"]) == 3
    # V = V0 + E0 (2^n - 1) + F0 (2^n - 1)(2^n - 2) / 2 with V0 = 52, E0 = 150, F0 = 100, n = 3.
    assert report["fit"]["vertices"] == 52 + 150 * 7 + 100 * 7 * 6 // 2
    assert report["fit"]["faces"] == 100 * (1 + 4 + 16 + 64)
    assert report["output"]["bytes"] == out.stat().st_size


def test_info_counts_every_level(mimesh, built):
    out, _ = built
    r = mimesh("info", out, "--json")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    assert info["encoding"] == "binary"
    assert info["complete_level"] == 3
    assert [(l["faces"], l["vertices"]) for l in info["levels"]] == [
        (100 * 4**n, 52 + 150 * (2**n - 1) + 100 * (2**n - 1) * (2**n - 2) // 2) for n in range(4)
    ]
    assert all(i["exists"] for i in info["inputs"])
    assert info["bytes"] == out.stat().st_size


def test_extract_target_and_blend(mimesh, built, scratch):
    out, _ = built
    for args, name in ((["--target", 1], "bull3.obj"), (["--weights", "0.2,0.3,0.5"], "blend3.ply")):
        r = mimesh("extract", out, "--level", 3, *args, "-o", scratch / name, "--json")
        assert r.returncode == 0, r.stderr
        assert json.loads(r.stdout)["faces"] == 100 * 64
        assert (scratch / name).stat().st_size > 0


@pytest.mark.parametrize(
    "weights, message",
    [
        ("0.5,0.5", "3 weights are needed (one per input), 2 were given"),
        ("1.2,-0.2,0", "weight 1 is negative (-0.2)"),
        ("0.5,0.4,0.2", "the weights sum to 1.1, not 1"),
        ("a,b,c", "--weights 'a,b,c': 'a' is not a number"),
    ],
)
def test_extract_refuses_bad_weights_and_writes_nothing(mimesh, built, scratch, weights, message):
    out, _ = built
    target = scratch / "never.obj"
    r = mimesh("extract", out, "--level", 2, "--weights", weights, "-o", target)
    assert r.returncode != 0
    assert message in r.stderr, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert not target.exists()


def test_extract_refuses_a_level_that_was_not_built(mimesh, built, scratch):
    out, _ = built
    r = mimesh("extract", out, "--level", 5, "--target", 0, "-o", scratch / "m5.obj")
    assert r.returncode == 1
    assert "level 5 was not built: the MIMesh has levels 0..3" in r.stderr, r.stderr
    assert not (scratch / "m5.obj").exists()


def test_error_refuses_a_level_that_was_not_built(mimesh, built):
    out, _ = built
    r = mimesh("error", out, "--level", 7)
    assert r.returncode == 1
    assert r.stdout == ""
    assert r.stderr == "mimesh: error: level 7 was not built: the MIMesh has levels 0..3\n"


def test_error_decreases_with_the_level(mimesh, built):
    out, _ = built
    rms = []
    for level in (0, 2, 3):
        r = mimesh("error", out, "--level", level, "--json")
        assert r.returncode == 0, r.stderr
        table = json.loads(r.stdout)
        assert "bounding-box diagonal" in table["convention"]
        rms.append([i["rms_percent"] for i in table["inputs"]])
    for k in range(3):
        assert rms[0][k] > rms[1][k] > rms[2][k], rms


def test_render_a_strip_of_blends(mimesh, built, scratch):
    out, _ = built
    png = scratch / "strip.png"
    r = mimesh("render", out, "--level", 3, "--weights", "1,0,0;0,1,0;0.25,0.25,0.5", "--size", "200x150", "-o", png)
    assert r.returncode == 0, r.stderr
    with open(png, "rb") as f:
        head = f.read(24)
    assert struct.unpack(">II", head[16:24]) == (600, 150)


def test_render_columns_and_view_up(mimesh, built, mesh_dir, scratch):
    """--columns N wraps a strip into rows (the last padded); --view-up turns the picture, and a
    vector without a direction is refused."""
    out, _ = built
    png = scratch / "rows.png"
    r = mimesh("render", out, "--level", 2, "--size", "100x80", "--columns", 2, "--json",
               "--weights", "1,0,0;0.5,0.5,0;0,1,0;0,0.5,0.5;0,0,1", "-o", png)
    assert r.returncode == 0, r.stderr
    assert (json.loads(r.stdout)["width"], json.loads(r.stdout)["height"]) == (200, 240)
    with open(png, "rb") as f:
        assert struct.unpack(">II", f.read(24)[16:24]) == (200, 240)
    y_up, z_up = scratch / "y.png", scratch / "z.png"
    for png, up in ((y_up, "0,1,0"), (z_up, "0,0,1")):
        r = mimesh("render", mesh_dir / "cow.off", "--size", "120x90", "--view-up", up, "-o", png)
        assert r.returncode == 0, r.stderr
    assert y_up.read_bytes() != z_up.read_bytes()
    never = scratch / "never.png"
    r = mimesh("render", mesh_dir / "cow.off", "--view-up", "0,0,0", "-o", never)
    assert r.returncode == 1
    assert "the view-up vector (0.000000, 0.000000, 0.000000) has no direction" in r.stderr, r.stderr
    assert not never.exists()


def test_render_a_close_up_frames_the_box_given(mimesh, built, build_dir, scratch):
    """--frame: the camera frames a box (Data/frame_around.py gives one around a named base
    vertex), a different picture from the whole body; an empty range is refused."""
    import pathlib
    import subprocess
    import sys

    out, _ = built
    box = subprocess.run([sys.executable, pathlib.Path(__file__).resolve().parents[2] / "Data" / "frame_around.py",
                          build_dir / "Data" / "quadrupeds.json", "tail_tip", "0", "0.1"],
                         capture_output=True, text=True, check=True).stdout.strip()
    assert len(box.split(",")) == 6
    whole, close = scratch / "whole.png", scratch / "close.png"
    for png, more in ((whole, []), (close, ["--frame", box])):
        r = mimesh("render", out, "--level", 3, "--target", 0, "--size", "160x120", "-o", png, *more)
        assert r.returncode == 0, r.stderr
    assert whole.read_bytes() != close.read_bytes()
    never = scratch / "never.png"
    r = mimesh("render", out, "--level", 3, "--frame", "0,1,1,0,0,1", "-o", never)
    assert r.returncode == 2
    assert "--frame: the box's y range 1, 0 is empty" in r.stderr, r.stderr
    assert not never.exists()


def test_corrupt_truncated_and_orphaned_files_are_refused(mimesh, built, scratch):
    out, _ = built
    data = out.read_bytes()
    truncated = scratch / "truncated.mimesh"
    truncated.write_bytes(data[:-10])
    r = mimesh("info", truncated)
    assert r.returncode == 1
    assert r.stderr.strip() == f"mimesh: error: {truncated}: the payload should have {len(data) - 32} bytes, the file has {len(data) - 42} (truncated)"
    corrupt = scratch / "corrupt.mimesh"
    corrupt.write_bytes(data[:1000] + bytes([data[1000] ^ 1]) + data[1001:])
    r = mimesh("info", corrupt)
    assert r.returncode == 1
    assert "the checksum does not match (the file is corrupt)" in r.stderr
    # Moved away from its inputs (paths are relative to the file): info says so, error refuses.
    orphan = scratch / "deeper" / "orphan.mimesh"
    orphan.parent.mkdir()
    orphan.write_bytes(data)
    r = mimesh("info", orphan, "--json")
    assert r.returncode == 0
    assert not any(i["exists"] for i in json.loads(r.stdout)["inputs"])
    r = mimesh("error", orphan, "--level", 1)
    assert r.returncode == 1
    assert "input 0, " in r.stderr and "is missing" in r.stderr, r.stderr


def test_plot_error_against_faces(mimesh, built, scratch):
    out, _ = built
    png = scratch / "error.png"
    r = mimesh("plot", out, "-o", png, "--json")
    assert r.returncode == 0, r.stderr
    series = json.loads(r.stdout)["series"]
    # One chart per input, each with the uniform levels and the decimation at their counts.
    assert [(s["input"], s["kind"]) for s in series] == [
        (name, kind) for name in ("cow", "bull", "triceratops")
        for kind in ("MIMesh, uniform levels", "quadric decimation")]
    mimesh_cow = series[0]
    assert mimesh_cow["faces"] == [100 * 4**n for n in range(4)]
    assert all(a > b for a, b in zip(mimesh_cow["rms_percent"], mimesh_cow["rms_percent"][1:]))
    with open(png, "rb") as f:
        head = f.read(24)
    assert struct.unpack(">II", head[16:24]) == (3 * 720, 540)


def test_writing_into_a_pipe_keeps_the_pipe(mimesh, built, scratch):
    """-o onto a FIFO (or /dev/null) writes into it; it is not replaced by a regular file."""
    import os
    import threading

    out, _ = built
    fifo = scratch / "pipe.obj"
    os.mkfifo(fifo)
    received = []
    reader = threading.Thread(target=lambda: received.append(open(fifo, "rb").read()))
    reader.start()
    r = mimesh("extract", out, "--level", 1, "--target", 0, "-o", fifo)
    reader.join(timeout=60)
    assert r.returncode == 0, r.stderr
    assert fifo.is_fifo()
    assert received and received[0].count(b"\nf ") == 100 * 4


def test_render_marks_the_folded_faces(mimesh, built, scratch):
    """--color folds draws --target's shape with the faces `mimesh error` counts as folded in
    red: red pixels when it counts some (none in the plain picture); a blend is refused,
    nothing written. (Rendering.ColorByFoldsDrawsTheMarkedFacesRed checks the colouring.)"""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from mimesh import vtkMIMeshImageReader
    out, _ = built
    r = mimesh("error", out, "--level", 3, "--json")
    assert r.returncode == 0, r.stderr
    folded = json.loads(r.stdout)["inputs"][1]["folded_faces"]
    red = {}
    for color in ("plain", "folds"):
        png = scratch / f"bull_{color}.png"
        r = mimesh("render", out, "--level", 3, "--target", 1, "--color", color, "--size", "800x600", "-o", png)
        assert r.returncode == 0, r.stderr
        reader = vtkMIMeshImageReader()
        reader.SetFileName(str(png))
        reader.Update()
        rgb = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).astype(int)
        red[color] = int(((rgb[:, 0] > 150) & (rgb[:, 1] < 90) & (rgb[:, 2] < 90)).sum())
    assert red["plain"] == 0, red
    assert (red["folds"] > 0) == (folded > 0), (red, folded)
    never = scratch / "never_folds.png"
    r = mimesh("render", out, "--level", 3, "--color", "folds", "--weights", "0.5,0.5,0", "-o", never)
    assert r.returncode == 2
    assert "--color folds draws one input's shape (--target), not a blend: drop --weights" in r.stderr
    assert not never.exists()
    r = mimesh("render", out, "--level", 3, "--color", "folds", "--target", 3, "-o", never)
    assert r.returncode == 2
    assert f"{out}: --target 3 is not one of its 3 inputs" in r.stderr, r.stderr
    assert not never.exists()


def test_approximate_objective_lowers_the_error_on_every_input(mimesh, built, build_dir, scratch):
    """build --correspondence --correspondence-objective approximate: M2 closer to each input."""
    out = scratch / "approximate.mimesh"
    r = mimesh("build", build_dir / "Data" / "quadrupeds.json", "--level", 2, "--correspondence",
               "--correspondence-objective", "approximate", "-o", out)
    assert r.returncode == 0, r.stdout + r.stderr
    rms = []
    for f in (built[0], out):
        r = mimesh("error", f, "--level", 2, "--json")
        assert r.returncode == 0, r.stderr
        rms.append([i["rms_percent"] for i in json.loads(r.stdout)["inputs"]])
    assert all(a < p for p, a in zip(*rms)), rms


def test_an_unknown_correspondence_objective_is_refused(mimesh, build_dir, scratch):
    out = scratch / "never.mimesh"
    r = mimesh("build", build_dir / "Data" / "quadrupeds.json", "--level", 1, "--correspondence",
               "--correspondence-objective", "closest", "-o", out)
    assert r.returncode != 0
    assert "--correspondence-objective: closest not in {agree,approximate,unfold}" in r.stderr
    assert not out.exists()
