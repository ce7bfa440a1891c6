"""mimesh paths, morph and inspect: the default path file, in-betweens as OBJ frames and a PNG
strip, an edited path that moves the in-betweens only, the in-between report, and the refusals."""
import json
import struct

import pytest


@pytest.fixture(scope="module")
def built(mimesh, build_dir, tmp_path_factory):
    """The authored quadruped base mesh (cow, bull, triceratops) built to M2."""
    out = tmp_path_factory.mktemp("morph") / "quadrupeds.mimesh"
    r = mimesh("build", build_dir / "Data" / "quadrupeds.json", "--level", 2, "-o", out)
    assert r.returncode == 0, r.stdout + r.stderr
    return out


def read_obj_vertices(path):
    return [tuple(map(float, line.split()[1:4])) for line in path.read_text().splitlines() if line.startswith("v ")]


def test_paths_writes_a_straight_set_for_every_leg(mimesh, built, scratch):
    paths = scratch / "paths.json"
    r = mimesh("paths", built, "-o", paths, "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == {"file": str(paths), "legs": 2, "base_vertices": 52}
    doc = json.loads(paths.read_text())
    assert (doc["format"], doc["version"], doc["base_vertices"]) == ("mimesh-paths", 1, 52)
    assert [(leg["from"], leg["to"]) for leg in doc["legs"]] == [(0, 1), (1, 2)]
    assert all(p["c1"] == [0, 0, 0] and p["c2"] == [0, 0, 0] for leg in doc["legs"] for p in leg["paths"])
    assert [p["vertex"] for p in doc["legs"][0]["paths"]] == list(range(52))
    # The base mesh's names, which the MIMesh keeps, go with the paths.
    assert doc["legs"][0]["paths"][3]["name"] == "horn_left"


def test_morph_frames_follow_an_edited_path_and_keep_the_targets(mimesh, built, scratch):
    paths = scratch / "paths.json"
    assert mimesh("paths", built, "-o", paths).returncode == 0
    straight = scratch / "straight"
    r = mimesh("morph", built, "--from", 0, "--to", 1, "--level", 2, "--frames", 3, "--frames-dir", straight, "--json")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert [f["t"] for f in report["frames"]] == [0.0, 0.5, 1.0]
    assert report["faces"] == 100 * 16 and report["edited_paths"] == 0
    # Edit the left horn's path (base vertex 3) of leg 0 -> 1.
    doc = json.loads(paths.read_text())
    doc["legs"][0]["paths"][3]["c1"] = [0.0, 0.2, 0.0]
    doc["legs"][0]["paths"][3]["c2"] = [0.0, 0.2, 0.0]
    paths.write_text(json.dumps(doc))
    edited = scratch / "edited"
    r = mimesh("morph", built, "--level", 2, "--frames", 3, "--frames-dir", edited, "--paths", paths, "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["edited_paths"] == 1
    for i in (0, 2):
        assert read_obj_vertices(edited / f"frame_00{i}.obj") == read_obj_vertices(straight / f"frame_00{i}.obj")
    a = read_obj_vertices(straight / "frame_001.obj")
    b = read_obj_vertices(edited / "frame_001.obj")
    moved = [i for i in range(len(a)) if a[i] != b[i]]
    assert 0 < len(moved) < len(a) // 4
    # The horn's vertex itself: 3 (1 - t)^2 t c1 + 3 (1 - t) t^2 c2 = 0.75 * 0.2 up at t = 1/2.
    assert b[3][1] - a[3][1] == pytest.approx(0.15, abs=1e-5)


def test_morph_strip(mimesh, built, scratch):
    png = scratch / "strip.png"
    r = mimesh("morph", built, "--from", 1, "--to", 2, "--level", 2, "--frames", 4, "--size", "120x90", "-o", png)
    assert r.returncode == 0, r.stderr
    assert "wrote 4 frames of target 1 -> 2" in r.stdout
    with open(png, "rb") as f:
        head = f.read(24)
    assert struct.unpack(">II", head[16:24]) == (4 * 120, 90)


@pytest.mark.parametrize(
    "args, message",
    [
        (["--from", 0, "--to", 3], "key 1: target 3 does not exist: the MIMesh has 3 inputs (0..2)"),
        (["--from", 1, "--to", 1], "--from and --to are both target 1: a morph runs between two targets"),
    ],
)
def test_morph_refuses_unknown_targets(mimesh, built, scratch, args, message):
    r = mimesh("morph", built, "--level", 2, "--frames-dir", scratch / "f", *args)
    assert r.returncode != 0
    assert r.stderr.strip() == f"mimesh: error: {message}"
    assert not (scratch / "f").exists()


def test_morph_refuses_bad_path_files(mimesh, built, scratch):
    paths = scratch / "paths.json"
    def refusal(doc):
        paths.write_text(json.dumps(doc) if isinstance(doc, dict) else doc)
        r = mimesh("morph", built, "--level", 2, "--frames-dir", scratch / "f", "--paths", paths)
        assert r.returncode == 1
        assert not (scratch / "f").exists()
        return r.stderr.strip()
    leg = {"from": 0, "to": 1, "paths": [{"vertex": 3, "c1": [0, 1, 0], "c2": [0, 0, 0]}]}
    doc = {"format": "mimesh-paths", "version": 1, "base_vertices": 76, "legs": [leg]}
    assert refusal(doc) == (f"mimesh: error: {paths}: the paths are for a base mesh of 76 vertices, the MIMesh's "
                            "has 52 (a path file of another base mesh)")
    doc["base_vertices"] = 52
    leg["paths"][0]["c2"] = [0, "x", 0]
    assert refusal(doc) == (f"mimesh: error: {paths}: leg 0, path 0 (base vertex 3): 'c2' must be 3 finite "
                            "numbers, found [0,\"x\",0]")
    assert refusal(json.dumps(doc).replace('"x"', "1e999")) == (
        f"mimesh: error: {paths}: not valid JSON: number overflow parsing '1e999'")
    leg["paths"][0]["c2"] = [0, 0, 0]
    leg["to"] = 7
    assert refusal(doc) == (f"mimesh: error: {paths}: leg 0: 'to' is target 7, which does not exist: the MIMesh "
                            "has 3 inputs (0..2)")
    leg["to"] = 1
    leg["paths"][0]["name"] = "ear_left"
    assert refusal(doc) == (f"mimesh: error: {paths}: leg 0, path 0: base vertex 3 is 'ear_left' in the path "
                            "file but 'horn_left' in the MIMesh (a path file of another base mesh)")
    leg["paths"][0]["name"] = "horn_left"
    leg["to"] = 2
    assert refusal(doc) == f"mimesh: error: {paths} has no leg from target 0 to 1"


def test_morph_needs_one_output_and_two_frames(mimesh, built, scratch):
    r = mimesh("morph", built, "--level", 2)
    assert r.returncode != 0 and "output" in r.stderr
    r = mimesh("morph", built, "--level", 2, "--frames-dir", scratch / "f", "-o", scratch / "s.png")
    assert r.returncode != 0
    r = mimesh("morph", built, "--level", 2, "--frames", 1, "--frames-dir", scratch / "f")
    assert r.returncode != 0 and "--frames" in r.stderr


def test_morph_reports_the_in_betweens_shape_in_world_and_local_frames(mimesh, built, scratch):
    reports = {}
    for details in ("world", "local"):
        r = mimesh("morph", built, "--level", 2, "--frames", 3, "--frames-dir", scratch / details,
                   "--details", details, "--json")
        assert r.returncode == 0, r.stderr
        reports[details] = json.loads(r.stdout)
        assert reports[details]["details"] == details
    for details, report in reports.items():
        frames = report["frames"]
        # The ends are the targets: every edge as long as on its target.
        assert frames[0]["edge_ratio_p05"] == pytest.approx(1.0, abs=1e-9)
        assert frames[2]["edge_ratio_p05"] == pytest.approx(1.0, abs=1e-9)
        assert 0 < frames[1]["edge_ratio_p05"] < 1 and frames[1]["volume_ratio"] > 0
    for i in (0, 2):
        for va, vb in zip(read_obj_vertices(scratch / "world" / f"frame_00{i}.obj"),
                          read_obj_vertices(scratch / "local" / f"frame_00{i}.obj")):
            assert va == pytest.approx(vb, abs=1e-5)
    r = mimesh("morph", built, "--level", 2, "--frames-dir", scratch / "x", "--details", "polar")
    assert r.returncode != 0 and "polar" in r.stderr


def test_inspect_reports_every_mode_at_every_time(mimesh, built, build_dir, scratch):
    r = mimesh("inspect", built, "--level", 2, "--json")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert [(m["from"], m["to"]) for m in report["morphs"]] == [(0, 1), (1, 2)]
    for morph in report["morphs"]:
        assert morph["faces"] == 100 * 16
        assert [m["mode"] for m in morph["modes"]] == ["linear", "local frames"]
        for mode in morph["modes"]:
            frames = mode["frames"]
            assert [f["t"] for f in frames] == [0, 0.25, 0.5, 0.75, 1]
            for f in (frames[0], frames[-1]):  # the targets themselves
                assert f["edge_ratio_p05"] == pytest.approx(1.0, abs=1e-9)
            assert all(f["volume_ratio"] > 0 and f["self_intersecting_triangles"] >= 0 for f in frames)
        # Both modes have the same targets, so the same counts at t = 0 and 1.
        linear, local = morph["modes"]
        for i in (0, -1):
            assert linear["frames"][i]["self_intersecting_triangles"] == local["frames"][i]["self_intersecting_triangles"]
    # The repository's edited paths add their two modes on the morph they edit.
    paths = build_dir / "Data" / "quadrupeds-paths.json"
    r = mimesh("inspect", built, "--level", 2, "--paths", paths, "--morphs", "0:1,2:1", "--times", "0.5", "--json")
    assert r.returncode == 0, r.stderr
    morphs = json.loads(r.stdout)["morphs"]
    assert [m["mode"] for m in morphs[0]["modes"]] == ["linear", "local frames", "paths, world frames",
                                                       "paths, local frames"]
    assert [m["mode"] for m in morphs[1]["modes"]] == ["linear", "local frames"]
    r = mimesh("inspect", built, "--level", 2, "--times", "0,0.5")
    assert r.returncode == 0, r.stderr
    assert r.stdout.count("linear") == 2 * 2 and "self-intersecting" in r.stdout


@pytest.mark.parametrize(
    "args, message",
    [
        (["--morphs", "0:3"], "--morphs: '0:3' is not a morph between two targets of this MIMesh (0..2)"),
        (["--morphs", "1:1"], "--morphs: '1:1' is not a morph between two targets of this MIMesh (0..2)"),
        (["--morphs", "0-1"], "--morphs: '0-1' is not FROM:TO (two target indices, for example 0:1)"),
        (["--times", "0,1.5"], "--times '0,1.5' must be times in [0, 1] separated by commas, for example 0,0.5,1"),
        (["--times", "nan"], "--times 'nan' must be times in [0, 1] separated by commas, for example 0,0.5,1"),
    ],
)
def test_inspect_refuses_bad_morphs_and_times(mimesh, built, args, message):
    r = mimesh("inspect", built, "--level", 2, *args)
    assert r.returncode == 2
    assert r.stderr.strip() == f"mimesh: error: {message}"
