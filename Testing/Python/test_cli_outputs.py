"""Outputs: one that is one of the command's inputs is refused (same file by device and inode,
whatever its name), and the input is left as it was; a file replaced keeps its mode, a symbolic
link is written through, a device or a pipe is written into (its temporary elsewhere), a signal
removes the temporary, and a temporary left by a killed process is cleaned by the next write."""
import json
import os
import shutil
import signal
import stat
import subprocess
import threading
import time

import pytest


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
    for args, message in [(("--target", -1), "--target: '-1' is not an input's index"),
                          (("--weights", ""), "--weights: the value is empty")]:
        r = mimesh("extract", out, "--level", 1, *args, "-o", never)
        assert r.returncode == 105, r.stderr
        assert message in r.stderr, r.stderr
        assert not never.exists()


@pytest.fixture(scope="module")
def small_mimesh(mimesh, build_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("outputs") / "cactus.mimesh"
    r = mimesh("build", build_dir / "Data" / "cactus_scaled.base.json", "--level", 1, "-o", out)
    assert r.returncode == 0, r.stderr
    return out


def _extract(mimesh, source, output):
    return mimesh("extract", source, "--level", 1, "--target", 0, "-o", output)


def _temporaries(directory):
    return sorted(p.name for p in directory.iterdir() if ".tmp." in p.name)


def test_a_replaced_file_keeps_its_mode(mimesh, small_mimesh, tmp_path):
    out = tmp_path / "m.obj"
    assert _extract(mimesh, small_mimesh, out).returncode == 0
    os.chmod(out, 0o600)
    out.write_text("old")
    r = _extract(mimesh, small_mimesh, out)
    assert r.returncode == 0, r.stderr
    assert stat.S_IMODE(out.stat().st_mode) == 0o600
    assert "v " in out.read_text()
    assert _temporaries(tmp_path) == []


def test_a_symbolic_link_is_written_through(mimesh, small_mimesh, tmp_path):
    real = tmp_path / "real"
    real.mkdir()
    target = real / "m.obj"
    target.write_text("old")
    link = tmp_path / "link.obj"
    link.symlink_to(os.path.join("real", "m.obj"))  # relative, resolved beside the link
    r = _extract(mimesh, small_mimesh, link)
    assert r.returncode == 0, r.stderr
    assert link.is_symlink() and os.readlink(link) == os.path.join("real", "m.obj")
    assert "v " in target.read_text()
    assert _temporaries(tmp_path) == [] and _temporaries(real) == []


def test_a_pipe_is_written_into_and_dev_null_needs_no_temporary_in_dev(mimesh, small_mimesh, tmp_path):
    fifo = tmp_path / "fifo.obj"
    os.mkfifo(fifo)
    received = []
    reader = threading.Thread(target=lambda: received.append(open(fifo, "rb").read()))
    reader.start()
    r = _extract(mimesh, small_mimesh, fifo)
    reader.join(timeout=60)
    assert r.returncode == 0, r.stderr
    assert b"v " in received[0]
    assert stat.S_ISFIFO(fifo.lstat().st_mode) and _temporaries(tmp_path) == []
    r = mimesh("paths", small_mimesh, "-o", "/dev/null")
    assert r.returncode == 0, r.stderr
    assert not [n for n in os.listdir("/dev") if n.startswith("null.tmp.")]


def test_a_signal_removes_the_temporary(build_dir, small_mimesh, tmp_path):
    """The output is a pipe nobody reads yet: the data waits, complete, in its temporary (in
    TMPDIR) while the writer blocks opening the pipe; SIGTERM then ends it without a trace."""
    fifo = tmp_path / "never_read.obj"
    os.mkfifo(fifo)
    tmpdir = tmp_path / "tmpdir"
    tmpdir.mkdir()
    process = subprocess.Popen(
        [str(build_dir / "bin" / "mimesh"), "extract", str(small_mimesh), "--level", "1", "--target", "0",
         "-o", str(fifo)], env={**os.environ, "TMPDIR": str(tmpdir)}, stdout=subprocess.PIPE,
        stderr=subprocess.PIPE)
    deadline = time.monotonic() + 60
    while not _temporaries(tmpdir) and time.monotonic() < deadline and process.poll() is None:
        time.sleep(0.02)
    assert _temporaries(tmpdir), "the temporary never appeared"
    time.sleep(0.1)  # let the writer reach the pipe's open
    process.send_signal(signal.SIGTERM)
    assert process.wait(timeout=60) == -signal.SIGTERM
    assert _temporaries(tmpdir) == []


def test_a_temporary_of_a_killed_process_is_cleaned_by_the_next_write(mimesh, small_mimesh, tmp_path):
    dead = subprocess.Popen(["true"])
    dead.wait()  # its pid runs nothing now
    stale = tmp_path / f"m.obj.tmp.{dead.pid}.0.obj"
    stale.write_text("half")
    other = tmp_path / f"n.obj.tmp.{dead.pid}.0"  # another file's: not this write's business
    other.write_text("half")
    live = tmp_path / f"m.obj.tmp.{os.getpid()}.0"  # a running process's: kept
    live.write_text("half")
    r = _extract(mimesh, small_mimesh, tmp_path / "m.obj")
    assert r.returncode == 0, r.stderr
    assert _temporaries(tmp_path) == sorted([other.name, live.name])
