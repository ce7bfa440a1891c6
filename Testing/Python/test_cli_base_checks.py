"""`mimesh base` and the base-mesh reader check landmarks for sense before anything is built
(vtkMIMeshCheckLandmarks): a mirrored input, a swapped pair and a landmark on another limb are
refused by name, a stretched base edge is warned about; `base` says what it does and takes
--max-flips."""
import json
import re


def _landmarks(mesh_dir):
    return json.loads((mesh_dir.parent / "quadrupeds-landmarks.json").read_text())


def _meshes(mesh_dir):
    return [mesh_dir / f"{m}.off" for m in ("cow", "bull", "triceratops")]


def _index(data, name):
    return next(i for i, l in enumerate(data["landmarks"]) if l["name"] == name)


def _mirror(entries, k):
    """Swaps the ids on input k of every pair of entries named ...left... and ...right...."""
    names = {e["name"]: i for i, e in enumerate(entries)}
    for name, i in names.items():
        if "left" in name and name.replace("left", "right") in names:
            j = names[name.replace("left", "right")]
            entries[i]["ids"][k], entries[j]["ids"][k] = entries[j]["ids"][k], entries[i]["ids"][k]


def _neighbour(off, vertex, avoid):
    """A vertex of the OFF file `off` that shares a face with `vertex` and is not in `avoid`."""
    tokens = [t for line in off.read_text().splitlines() for t in line.split("#")[0].split()]
    nv, nf = int(tokens[1]), int(tokens[2])
    i = 4 + 3 * nv
    for _ in range(nf):
        n = int(tokens[i])
        face = [int(t) for t in tokens[i + 1:i + 1 + n]]
        i += 1 + n
        if vertex in face:
            for v in face:
                if v != vertex and v not in avoid:
                    return v
    raise AssertionError("no free neighbour")


def test_base_refuses_a_swapped_pair_and_a_mirrored_input(mimesh, mesh_dir, scratch):
    data = _landmarks(mesh_dir)
    a, b = _index(data, "front_left_hoof"), _index(data, "front_right_hoof")
    ids = data["landmarks"]
    ids[a]["ids"][1], ids[b]["ids"][1] = ids[b]["ids"][1], ids[a]["ids"][1]
    swapped = scratch / "swapped.json"
    swapped.write_text(json.dumps(data))
    meshes = _meshes(mesh_dir)
    r = mimesh("base", *meshes, "--landmarks", swapped, "-o", scratch / "b.json")
    assert r.returncode == 1
    assert r.stderr.startswith(f"mimesh: error: {swapped}: front_left_hoof and front_right_hoof are "
                               f"swapped on input 1 ({meshes[1]}): each sits where the other is on "
                               f"input 0 ({meshes[0]})"), r.stderr
    assert r.stderr.count("\n") == 1 and not (scratch / "b.json").exists()

    data = _landmarks(mesh_dir)
    _mirror(data["landmarks"], 2)
    mirrored = scratch / "mirrored.json"
    mirrored.write_text(json.dumps(data))
    r = mimesh("base", *meshes, "--landmarks", mirrored, "-o", scratch / "b.json", "--keep-connectivity")
    assert r.returncode == 1
    assert r.stderr.startswith(f"mimesh: error: {mirrored}: input 2 ({meshes[2]}) is mirrored against "
                               f"input 0 ({meshes[0]}): "), r.stderr
    assert "(left and right swapped?)" in r.stderr and not (scratch / "b.json").exists()


def test_a_landmark_on_another_limb_is_warned_about_or_refused(mimesh, mesh_dir, scratch):
    meshes = _meshes(mesh_dir)
    for k, refused in ((1, True), (2, False)):
        data = _landmarks(mesh_dir)
        used = {l["ids"][k] for l in data["landmarks"]}
        hind = data["landmarks"][_index(data, "hind_left_outer")]["ids"][k]
        data["landmarks"][_index(data, "front_left_outer")]["ids"][k] = _neighbour(meshes[k], hind, used)
        moved = scratch / f"moved{k}.json"
        moved.write_text(json.dumps(data))
        out = scratch / f"moved{k}.base.json"
        r = mimesh("base", *meshes, "--landmarks", moved, "-o", out, "--keep-connectivity")
        edge = (f"{moved}: base edge front_left_front - front_left_outer: its corners are "
                r"0\.\d+ of the diagonal apart on " + re.escape(f"input {k} ({meshes[k]}) but ") +
                r"0\.\d+ on input \d")
        if refused:  # on the bull the edge runs across half the body: clearly implausible
            assert r.returncode == 1
            assert re.match("mimesh: error: " + edge, r.stderr), r.stderr
            assert not out.exists()
        else:  # the triceratops' legs are short: the edges are warned about, one line each
            assert r.returncode == 0, r.stderr
            warnings = r.stderr.splitlines()
            assert warnings and all(w.startswith(f"mimesh: warning: {moved}: base edge ") for w in warnings)
            assert any(re.match("mimesh: warning: " + edge, w) for w in warnings), r.stderr
            assert all("front_left_outer" in w for w in warnings)


def test_the_reader_refuses_a_mirrored_base_mesh(mimesh, mesh_dir, scratch):
    base = json.loads((mesh_dir.parent / "quadrupeds.json").read_text())
    base["inputs"] = [str(m) for m in _meshes(mesh_dir)]
    _mirror(base["vertices"], 1)
    mirrored = scratch / "mirrored.json"
    mirrored.write_text(json.dumps(base))
    r = mimesh("partition", mirrored, "-o", scratch / "out")
    assert r.returncode == 1
    assert r.stderr.startswith(f"mimesh: error: {mirrored}: input 1 ({_meshes(mesh_dir)[1]}) is "
                               "mirrored against input 0"), r.stderr
    # The committed base meshes pass without a word.
    r = mimesh("partition", mesh_dir.parent / "quadrupeds.json", "-o", scratch / "real")
    assert r.returncode == 0 and r.stderr == "", r.stderr


def test_base_help_and_max_flips(mimesh, mesh_dir, scratch):
    r = mimesh("base", "--help")
    assert r.returncode == 0
    assert "K >= 2 mesh files (at most 1000)" in r.stdout
    assert "base [OPTIONS] meshes..." in r.stdout  # not "meshes(2x)": two or more
    assert "--max-flips INT:INT in [0 - 100000]=40" in r.stdout, r.stdout
    assert "then Y about the y axis, then Z about the z axis" in r.stdout
    # --max-flips 0: the detours are measured and reported, nothing is flipped.
    base = scratch / "b.json"
    r = mimesh("base", *_meshes(mesh_dir), "--landmarks", mesh_dir.parent / "quadrupeds-landmarks.json",
               "-o", base, "--max-flips", "0", "--json")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert report["untangle"]["flips"] == []
    assert report["untangle"]["detours_before"] == len(report["untangle"]["detours_after"]) > 0
    assert report["warnings"] == []
    assert set(report["seconds"]) == {"propose", "check", "untangle", "check untangled", "partition", "total"}
    r = mimesh("base", *_meshes(mesh_dir), "-o", base, "--max-flips", "-1")
    assert r.returncode != 0 and "--max-flips" in r.stderr


def test_the_automatic_proposal_refuses_unlike_shapes(mimesh, mesh_dir, scratch):
    """Matched by position, a fist and a man (and a cow and a cactus) get base vertices that do
    not correspond: their surface distances differ more than twice for over a tenth of the pairs
    (vtkMIMeshCheckLandmarks, step 4). The proposal refuses before untangling, with or without
    it, and writes nothing (a base-mesh file read back is only warned about: TestCheckLandmarks)."""
    for a, b in (("hand", "homer"), ("cow", "cactus")):
        out = scratch / f"{a}_{b}.json"
        r = mimesh("base", mesh_dir / f"{a}.off", mesh_dir / f"{b}.off", "--vertices", "40", "-o", out)
        assert r.returncode == 1, r.stdout + r.stderr
        assert re.fullmatch(
            rf"mimesh: error: the base vertices' surface distances on input 1 \({re.escape(str(mesh_dir / b))}\.off\) "
            rf"differ from those on input 0 \({re.escape(str(mesh_dir / a))}\.off\) by more than 2\.0 times for "
            r"[0-9]+% of the pairs \(each divided by its input's mean; 90th percentile [0-9.]+ times\): they do not "
            r"correspond as a whole; give landmarks instead \(mimesh landmarks suggests the tips\)\n", r.stderr), r.stderr
        assert not out.exists()
    kept = scratch / "kept.json"
    r = mimesh("base", mesh_dir / "hand.off", mesh_dir / "homer.off", "--vertices", "40", "-o", kept,
               "--keep-connectivity")
    assert r.returncode == 1 and not kept.exists()
