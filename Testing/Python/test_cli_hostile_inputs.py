"""The hostile user's cases of issue 16 ("Why"), replayed through the command line: each bad
file or value gets one clear refusal naming the file (or option), the element and the defect,
a non-zero exit, and nothing is written or overwritten; work stays bounded (memory and CPU
limits on the child: an unbounded read or search is killed and fails the test). The cases of
outputs that name an input, modes, links, pipes and signals are test_cli_outputs.py's; an input
replaced after the build, test_cli_provenance.py's; misuse from Python, test_python_safety.py's."""
import json
import os
import resource
import subprocess

import pytest

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

PLY_HEADER = ("ply\nformat ascii 1.0\nelement vertex {n}\nproperty float x\nproperty float y\n"
              "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
              "end_header\n")


def _vtp(path, points, triangle):
    """A binary (appended, raw) VTP file, as VTK writes it: NaN and out-of-range ids included."""
    mesh = vtkPolyData()
    p = vtkPoints()
    for x in points:
        p.InsertNextPoint(*x)
    mesh.SetPoints(p)
    cells = vtkCellArray()
    cells.InsertNextCell(3, triangle)
    mesh.SetPolys(cells)
    w = vtkXMLPolyDataWriter()
    w.SetFileName(str(path))
    w.SetInputData(mesh)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    assert w.Write() == 1


def _limited(cpu_seconds=30, memory_bytes=3 << 30):
    """For the child: a bound on its CPU time and address space (an unbounded read or search is
    killed instead of running for minutes or taking the machine's memory)."""
    def limit():
        resource.setrlimit(resource.RLIMIT_CPU, (cpu_seconds, cpu_seconds))
        resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
    return limit


def _run(build_dir, *args, cpu_seconds=30):
    return subprocess.run([str(build_dir / "bin" / "mimesh"), *map(str, args)],
                          capture_output=True, text=True, errors="replace", timeout=120,
                          preexec_fn=_limited(cpu_seconds))


def _one_refusal(r):
    """The refusal's one line: mimesh's own ("mimesh: error: ...") or the option parser's (its
    line, then CLI11's hint to run --help)."""
    assert r.returncode > 0, (r.returncode, r.stderr)  # neither success nor killed by a signal
    lines = [l for l in r.stderr.splitlines() if l and l != "Run with --help for more information."]
    assert len(lines) == 1, r.stderr
    return lines[0]


MESH_CASES = {
    # name: (file, contents, what the refusal says)
    "obj_id_0": ("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
                 "line 4: face 0 refers to vertex 0: OBJ ids start at 1"),
    "obj_nan": ("nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n",
                "line 2: vertex 1 needs three finite coordinates"),
    "ply_negative_id": ("neg.ply", PLY_HEADER.format(n=3) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 -5\n",
                        "line 13: face 0 refers to vertex -5, but the file has 3 vertices"),
    "ply_too_large_id": ("big.ply", PLY_HEADER.format(n=3) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
                         "line 13: face 0 refers to vertex 3, but the file has 3 vertices"),
    "ply_inf": ("inf.ply", PLY_HEADER.format(n=3) + "0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n",
                "line 11: vertex 1 needs three finite coordinates"),
    "ply_header_claims_2e9_vertices": (
        "huge.ply", PLY_HEADER.format(n=2000000000),
        "the PLY header's 2000000000 vertex elements are impossible for a file of"),
    "off_nan": ("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
                "line 4: vertex 1 needs three finite coordinates"),
}


def test_a_binary_stl_header_beyond_the_file_is_refused_before_allocating(build_dir, tmp_path):
    # VTK's reader allocated for the header's count first (the STL fuzz target's first find).
    stl = tmp_path / "huge.stl"
    stl.write_bytes(b"\x80" * 80 + (4000000000).to_bytes(4, "little") + b"\x00" * 50)
    line = _one_refusal(_run(build_dir, "check", stl))
    assert line == (f"mimesh: error: {stl}: the binary STL header's 4000000000 triangles are "
                    "impossible for a file of 134 bytes"), line


@pytest.mark.parametrize("case", sorted(MESH_CASES))
def test_a_bad_mesh_file_is_one_refusal(build_dir, tmp_path, case):
    name, text, message = MESH_CASES[case]
    (tmp_path / name).write_text(text)
    line = _one_refusal(_run(build_dir, "check", tmp_path / name))
    assert line.startswith(f"mimesh: error: {tmp_path / name}: "), line
    assert message in line, line


def test_bad_vtp_ids_and_coordinates_are_one_refusal_each(build_dir, tmp_path):
    triangle = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    _vtp(tmp_path / "id.vtp", triangle, [0, 1, 7])
    _vtp(tmp_path / "nan.vtp", [(0, 0, 0), (1, 0, float("nan")), (0, 1, 0)], [0, 1, 2])
    line = _one_refusal(_run(build_dir, "check", tmp_path / "id.vtp"))
    assert "id.vtp: face 0 refers to vertex 7, but the file has 3 vertices" in line, line
    line = _one_refusal(_run(build_dir, "check", tmp_path / "nan.vtp"))
    assert "nan.vtp: vertex 1" in line and "finite" in line, line


def test_what_is_not_a_regular_file_is_refused_without_reading_it(build_dir, tmp_path):
    (tmp_path / "dir.off").mkdir()
    os.mkfifo(tmp_path / "fifo.off")
    (tmp_path / "zero.off").symlink_to("/dev/zero")
    line = _one_refusal(_run(build_dir, "check", tmp_path / "dir.off"))
    assert line == f"mimesh: error: {tmp_path / 'dir.off'}: is a directory, not a mesh file"
    for name in ("fifo.off", "zero.off"):  # read until memory runs out, before
        line = _one_refusal(_run(build_dir, "check", tmp_path / name))
        assert line == (f"mimesh: error: {tmp_path / name}: is not a regular file (a pipe, a "
                        "socket or a device): give a mesh file"), line


JSON_CASES = {
    "number_beyond_double": ('{"format": "mimesh-base", "version": 1, "inputs": [1e400]}',
                             "not valid JSON: number overflow parsing '1e400'"),
    "deep_nesting": ("[" * 100000, "not valid JSON at line 1, column 100001"),
    "version_beyond_32_bits": ('{"format": "mimesh-base", "version": 4294967297}',
                               "version 4294967297 is newer than this reader"),
}


@pytest.mark.parametrize("case", sorted(JSON_CASES))
def test_a_bad_base_mesh_file_is_one_refusal_and_writes_nothing(build_dir, tmp_path, case):
    text, message = JSON_CASES[case]
    base = tmp_path / "base.json"
    base.write_text(text)
    out = tmp_path / "out.mimesh"
    line = _one_refusal(_run(build_dir, "build", base, "-o", out))
    assert line.startswith(f"mimesh: error: {base}: "), line
    assert message in line, line
    assert sorted(p.name for p in tmp_path.iterdir()) == ["base.json"]  # no output, no temporary


def test_a_file_name_that_is_not_utf8_gives_valid_json(build_dir, mesh_dir, tmp_path):
    name = os.fsencode(tmp_path) + b"/c\xff.off"
    with open(name, "wb") as f:
        f.write((mesh_dir / "cow.off").read_bytes())
    r = subprocess.run([os.fsencode(build_dir / "bin" / "mimesh"), b"check", name, b"--json"],
                       capture_output=True, timeout=120, preexec_fn=_limited())
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout.decode("utf-8"))  # strict UTF-8: the byte is escaped
    assert report[0]["file"].endswith("c\\xFF.off"), report[0]["file"]


@pytest.fixture(scope="module")
def quadrupeds_m1(build_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("hostile") / "q.mimesh"
    r = _run(build_dir, "build", build_dir / "Data" / "quadrupeds.json", "--level", 1, "-o", out)
    assert r.returncode == 0, r.stderr
    return out


@pytest.mark.parametrize("args, message", [
    (("extract", "{q}", "--level", "-1", "-o", "{out}"),
     "--level: '-1' is neither a level (0, 1, 2, ...) nor 'leaves'"),
    (("extract", "{q}", "--level", "1", "--target", "-1", "-o", "{out}"),
     "--target: '-1' is not an input's index (0 for the first input, 1, 2, ...)"),
    (("extract", "{q}", "--level", "1", "--weights", "", "-o", "{out}"),
     "--weights: the value is empty"),
    (("extract", "{q}", "--level", "1", "--target", "3", "-o", "{out}"),
     "mimesh: error: target 3 does not exist: the MIMesh has 3 inputs"),
    (("base", "{cow}", "{bull}", "--vertices", "0", "-o", "{out}"),
     "--vertices: Value 0 not in range 4 to 1000000"),
    (("base", "{cow}", "{bull}", "--rotate", "99999999999:0:0", "-o", "{out}"),
     "--rotate '99999999999:0:0' must be INPUT:X:Y:Z (degrees)"),
    (("partition", "{base}", "--heuristic-weights", "nan,nan"),
     "--heuristic-weights: 'nan' is not a finite number"),
])
def test_an_option_value_out_of_its_range_is_one_refusal(build_dir, mesh_dir, quadrupeds_m1,
                                                         tmp_path, args, message):
    out = tmp_path / "out.obj"
    fill = {"q": quadrupeds_m1, "out": out, "cow": mesh_dir / "cow.off",
            "bull": mesh_dir / "bull.off", "base": build_dir / "Data" / "quadrupeds.json"}
    line = _one_refusal(_run(build_dir, *[a.format(**fill) for a in args]))
    assert message in line, line
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_a_proposal_of_400_vertices_on_its_own_connectivity_stays_bounded(build_dir, mesh_dir,
                                                                         tmp_path):
    # Grew past 6 GB, before; under a 3 GiB limit it answers (here: the proposal's own check
    # refuses the correspondence it found), and writes nothing.
    out = tmp_path / "b.json"
    r = _run(build_dir, "base", mesh_dir / "cow.off", mesh_dir / "bull.off", "--vertices", 400,
             "--keep-connectivity", "-o", out)
    assert r.returncode == 1, r.stderr
    assert "mimesh: error: " in _one_refusal(r)
    assert not out.exists()


def test_a_vertex_moved_to_3e38_is_measured_in_bounded_time(build_dir, tmp_path):
    # `error` took 20 times longer than on the file unchanged (25 s of CPU against 1.6 s: every
    # query visited every box of the input's tree); under a 10 s CPU limit it measures the
    # vertex as far as it is.
    text = tmp_path / "q.mimesh"
    r = _run(build_dir, "build", build_dir / "Data" / "quadrupeds.json", "--level", 1, "--text",
             "-o", text)
    assert r.returncode == 0, r.stderr
    lines = text.read_text().split("\n")
    first = lines.index("positions 0") + 1
    lines[first] = "3e38 3e38 3e38"
    text.write_text("\n".join(lines))
    r = _run(build_dir, "error", text, "--level", 1, "--json", cpu_seconds=10)
    assert r.returncode == 0, r.stderr
    rows = {row["input"]: row for row in json.loads(r.stdout)["inputs"]}
    assert rows[0]["max_percent"] > 1e38  # 3e38 away, on a cow of diagonal about 1
    assert rows[1]["max_percent"] < 100  # the other inputs as they were
