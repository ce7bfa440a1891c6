"""An output that is one of the command's inputs is refused (same file by device and inode,
whatever its name), and the input is left as it was."""
import json
import shutil


def _unchanged(path, before):
    return path.read_bytes() == before


def test_base_refuses_an_output_that_is_an_input(mimesh, mesh_dir, tmp_path):
    cow, bull = tmp_path / "cow.off", tmp_path / "bull.off"
    shutil.copy(mesh_dir / "cow.off", cow)
    shutil.copy(mesh_dir / "bull.off", bull)
    before = cow.read_bytes()
    r = mimesh("base", cow, bull, "-o", tmp_path / "." / "cow.off", "--keep-connectivity")
    assert r.returncode == 1
    assert (f"the output {tmp_path / '.' / 'cow.off'} is the input {cow}: writing it would "
            "destroy the input; choose another output") in r.stderr, r.stderr
    assert _unchanged(cow, before)


def test_build_refuses_the_base_mesh_or_an_input_mesh_as_output(mimesh, build_dir, mesh_dir, tmp_path):
    base = tmp_path / "cactus.base.json"
    text = json.loads((build_dir / "Data" / "cactus_scaled.base.json").read_text())
    text["inputs"] = [str((build_dir / "Data" / i).resolve()) for i in text["inputs"]]
    base.write_text(json.dumps(text))
    before = base.read_bytes()
    r = mimesh("build", base, "--level", 1, "-o", base)
    assert r.returncode == 1
    assert f"the output {base} is the input {base}" in r.stderr, r.stderr
    assert _unchanged(base, before)
    first = text["inputs"][0]
    before = open(first, "rb").read()
    r = mimesh("build", base, "--level", 1, "-o", first)
    assert r.returncode == 1
    assert f"the output {first} is the input" in r.stderr, r.stderr
    assert open(first, "rb").read() == before


def test_extract_refuses_the_mimesh_file_or_an_input_as_output(mimesh, build_dir, tmp_path):
    out = tmp_path / "cactus.mimesh"
    r = mimesh("build", build_dir / "Data" / "cactus_scaled.base.json", "--level", 1, "-o", out)
    assert r.returncode == 0, r.stderr
    inputs = json.loads(mimesh("info", out, "--json").stdout)["inputs"]
    for target in (out, inputs[0]["file"]):
        before = open(target, "rb").read()
        r = mimesh("extract", out, "--level", 1, "--target", 0, "-o", target)
        assert r.returncode == 1
        assert f"the output {target} is the input" in r.stderr, r.stderr
        assert open(target, "rb").read() == before


def test_option_values_that_were_clamped_are_refused(mimesh, mesh_dir, build_dir, tmp_path):
    """Each gets CLI11's one line and exit status 105 (a parse error), and writes nothing."""
    never = tmp_path / "never.out"
    base = build_dir / "Data" / "cactus_scaled.base.json"
    cases = [
        (("partition", base, "-o", never, "--heuristic-weights", "nan,nan"),
         "--heuristic-weights: 'nan' is not a finite number"),
        (("base", mesh_dir / "cow.off", mesh_dir / "bull.off", "-o", never, "--vertices", 0),
         "--vertices: Value 0 not in range 4 to 1000000"),
    ]
    for args, message in cases:
        r = mimesh(*args)
        assert r.returncode == 105, r.stderr
        assert message in r.stderr, r.stderr
        assert not never.exists()
    out = tmp_path / "cactus.mimesh"
    assert mimesh("build", base, "--level", 1, "-o", out).returncode == 0
    for args, message in [(("--target", -1), "--target: Value -1 not in range"),
                          (("--weights", ""), "--weights: the value is empty")]:
        r = mimesh("extract", out, "--level", 1, *args, "-o", never)
        assert r.returncode == 105, r.stderr
        assert message in r.stderr, r.stderr
        assert not never.exists()
