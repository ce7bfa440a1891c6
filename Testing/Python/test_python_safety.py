"""Misuse from Python is a VTK error, never a dead interpreter: every wrapped accessor of the
MIMesh, the pipeline and the blend checks its index, and sizes are bounded by what a MIMesh can
need (issue 16, item 5). Each case asserts the documented answer and the one error it reports."""
import math

import pytest

import mimesh  # noqa: F401  (first: it makes OSMesa answer VTK's GL calls)
from mimesh import vtkMIMeshBlend, vtkMIMeshHierarchy, vtkMIMeshPipeline
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkFiltersSources import vtkPlatonicSolidSource


class Errors:
    """The error messages an object reports (ErrorEvent), instead of printing them."""

    def __init__(self, obj):
        self.messages = []

        @calldata_type(VTK_STRING)
        def on_error(caller, event, message):
            self.messages.append(message)

        obj.AddObserver(vtkCommand.ErrorEvent, on_error)

    def one(self):
        assert len(self.messages) == 1, self.messages
        return self.messages.pop().strip()  # VTK's "ERROR: In FILE, line N / OBJECT: message"


@pytest.fixture
def octahedron_mimesh():
    solid = vtkPlatonicSolidSource()
    solid.SetSolidTypeToOctahedron()
    solid.Update()
    h = vtkMIMeshHierarchy()
    assert h.InitializeBase(solid.GetOutput(), 2), h.GetLastError()
    assert (h.GetNumberOfVertices(), h.GetNumberOfFaces()) == (6, 8)
    return h


def test_hierarchy_accessors_refuse_ids_that_do_not_exist(octahedron_mimesh):
    h = octahedron_mimesh
    errors = Errors(h)
    three, two = [7, 7, 7], [7, 7]
    for face in (-1, 8, 10**9):
        h.GetFaceVertices(face, three)
        assert three == [-1, -1, -1]
        assert errors.one().endswith(f"GetFaceVertices: face {face} does not exist (the MIMesh has 8)")
        for method in ("GetFaceLevel", "GetFaceParent", "GetFaceBaseFace", "GetFaceNumberOfChildren"):
            assert getattr(h, method)(face) == -1
            assert errors.one().endswith(f"{method}: face {face} does not exist (the MIMesh has 8)")
        assert h.GetFaceChild(face, 0) == -1
        assert "GetFaceChild: face" in errors.one()
        assert h.NeedsClosureSplit(face) is False
        assert "NeedsClosureSplit: face" in errors.one()
    for vertex in (-1, 6, 2**40):
        assert h.GetVertexLevel(vertex) == -1
        assert errors.one().endswith(f"GetVertexLevel: vertex {vertex} does not exist (the MIMesh has 6)")
        h.GetVertexParents(vertex, two)
        assert two == [-1, -1]
        assert "GetVertexParents: vertex" in errors.one()
        for method in ("GetVertexBaseFace", "GetVertexBaseKind", "GetVertexBaseElement"):
            assert getattr(h, method)(vertex) == -1
            assert f"{method}: vertex {vertex}" in errors.one()
        uv = [0.0, 0.0]
        h.GetVertexParameter(vertex, uv)
        assert all(math.isnan(x) for x in uv)
        assert "GetVertexParameter: vertex" in errors.one()
        assert h.GetVertexParameterInFace(vertex, 0, uv) is False
        assert "GetVertexParameterInFace: vertex" in errors.one()
        p = [0.0, 0.0, 0.0]
        h.GetPosition(0, vertex, p)
        assert all(math.isnan(x) for x in p)
        assert "GetPosition: vertex" in errors.one()
        h.SetPosition(1, vertex, p)
        assert "SetPosition: vertex" in errors.one()
    for k in (-1, 2):
        p = [0.0, 0.0, 0.0]
        h.GetPosition(k, 0, p)
        assert errors.one().endswith(f"GetPosition: input {k} does not exist (the MIMesh has 2)")
        h.SetVertexInputParameter(k, 0, [0.5, 0.5])
        assert f"SetVertexInputParameter: input {k}" in errors.one()
        assert h.GetPositions(k) is None
    # The good ids still answer, and nothing was reported for them.
    h.GetFaceVertices(7, three)
    assert min(three) >= 0 and h.GetFaceLevel(7) == 0 and h.GetVertexLevel(5) == 0
    assert h.Subdivide(8) == -1 and h.Subdivide(-1) == -1
    assert errors.messages == []


def test_sizes_are_bounded_by_what_a_mimesh_can_need(octahedron_mimesh):
    h = octahedron_mimesh
    errors = Errors(h)
    assert h.Reserve(2**40, 2**40) is False
    assert errors.one().endswith("Reserve: cannot allocate room for 1099511627776 vertices and 1099511627776 faces")
    assert h.Reserve(-1, 5) is False
    assert "Reserve: negative counts" in errors.one()
    assert h.Reserve(100, 200) is True and h.GetNumberOfVertices() == 6
    most = vtkMIMeshHierarchy.GetMaximumNumberOfInputs()
    assert most == 65536
    solid = vtkPlatonicSolidSource()
    solid.SetSolidTypeToOctahedron()
    solid.Update()
    other = vtkMIMeshHierarchy()
    assert other.InitializeBase(solid.GetOutput(), most + 1) is False
    assert other.GetLastError() == f"a MIMesh needs 1 to {most} inputs, {most + 1} were given"
    blend = vtkMIMeshBlend()
    blend_errors = Errors(blend)
    blend.SetWeight(2**31 - 1, 0.5)
    assert blend_errors.one().endswith(f"weight index {2**31 - 1}: a MIMesh has at most {most} inputs")
    blend.SetNumberOfWeights(2**31 - 1)
    assert blend_errors.one().endswith(f"{2**31 - 1} weights: a MIMesh has at most {most} inputs")
    assert blend.GetNumberOfWeights() == 0
    blend.SetWeight(2, 0.25)
    assert blend.GetNumberOfWeights() == 3 and blend.GetWeight(2) == 0.25
    assert blend_errors.messages == []


def test_pipeline_accessors_refuse_indices_that_do_not_exist(hand_pair_base):
    pipeline = vtkMIMeshPipeline()
    errors = Errors(pipeline)
    assert pipeline.GetOutputPort(3) is None
    assert errors.one().endswith(
        "input 3 does not exist: the pipeline has 0 (Build() makes one branch per input of the base mesh)")
    pipeline.SetBaseFileName(str(hand_pair_base))
    assert pipeline.Build(), pipeline.GetLastError()
    for method in ("GetInputReader", "GetPartition", "GetParameterization", "GetNormalMapBake", "GetOutputPort"):
        for k in (-1, 2):
            assert getattr(pipeline, method)(k) is None
            assert errors.one().endswith(f"input {k} does not exist: the pipeline has 2 "
                                         "(Build() makes one branch per input of the base mesh)")
        assert getattr(pipeline, method)(1) is not None
    assert pipeline.GetBlend(-3) is None
    assert errors.one().endswith("blend -3 does not exist: the pipeline has 1 (SetNumberOfBlends sets how many)")
    assert pipeline.GetBlend(0) is not None
    assert errors.messages == []


# --- Bad connectivity: a polygon using a point the mesh does not have -------------------------
#
# Every wrapped algorithm of the `mimesh` module that takes vtkPolyData, each of its mesh ports fed
# a triangulated octahedron whose face 3 uses point 50000000 (and, in a second case, point -1),
# its other ports a valid input: the interpreter survives (each class runs in a subprocess, so a
# crash fails that class's case only), Update() or Write() reports one error naming the cell and
# the point, and the outputs are empty (a writer leaves no file).
#
# Covered: the classes of BAD_CONNECTIVITY_INPUTS below (class: what each port takes; the "mesh"
# ports get the bad mesh in turn, a repeatable port two connections, each in turn), which the
# first test checks are all the algorithms of the module with a vtkPolyData port. Excluded: the
# readers (vtkMIMeshReader, vtkMIMeshOFFReader, vtkMIMeshBaseMeshReader, vtkMIMeshHierarchyReader,
# vtkMIMeshImageReader: no input port); the algorithms whose inputs are no vtkPolyData
# (vtkMIMeshExtractLevel, vtkMIMeshHierarchyBaseMesh, vtkMIMeshHierarchyWriter and
# vtkMIMeshGLTFWriter take a MIMesh, vtkMIMeshNormalMapBlend, vtkMIMeshImageWriter and
# vtkMIMeshPNGWriter images, vtkMIMeshChartImage tables); and the classes that are no algorithm:
# data objects and helpers (vtkMIMeshHierarchy, vtkMIMeshPipeline, which reads files,
# vtkMIMeshSelfIntersections, vtkMIMeshExactGeodesic, vtkMIMeshMapDistortion, ...), the landmark
# and path readers and writers, the render window.
MESH, REPEATED, MIMESH = "mesh", "meshes", "MIMesh"
BAD_CONNECTIVITY_INPUTS = {
    "vtkMIMeshBlend": [MESH],
    "vtkMIMeshCheck": [MESH],
    "vtkMIMeshCheckLandmarks": [MESH, REPEATED],
    "vtkMIMeshCompleteBaseMesh": [MESH, REPEATED],
    "vtkMIMeshErrorTable": [MIMESH, REPEATED],
    "vtkMIMeshFit": [MESH, REPEATED],
    "vtkMIMeshInterpolate": [MESH, MIMESH],
    "vtkMIMeshNormalMapBake": [MIMESH, MESH, MESH],
    "vtkMIMeshOptimizeCorrespondence": [MIMESH, REPEATED],
    "vtkMIMeshParameterCheckerboard": [MESH, MESH],
    "vtkMIMeshParameterize": [MESH, MESH],
    "vtkMIMeshPatchPartition": [MESH, MESH],
    "vtkMIMeshProposeBaseMesh": [REPEATED],
    "vtkMIMeshRenderImage": [REPEATED],
    "vtkMIMeshSuggestLandmarks": [REPEATED],
    "vtkMIMeshSurfaceDistance": [MESH, MESH],
    "vtkMIMeshSyntheticPair": [MESH],
    "vtkMIMeshUntangleBaseMesh": [MESH, REPEATED],
    "vtkMIMeshBaseMeshWriter": [MESH],
    "vtkMIMeshPolyDataWriter": [MESH],
}
BAD_FACE, BAD_POINTS = 3, (50000000, -1)


def _octahedron(bad_point=None):
    solid = vtkPlatonicSolidSource()
    solid.SetSolidTypeToOctahedron()
    solid.Update()
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkTriangleFilter
    triangles = vtkTriangleFilter()
    triangles.SetInputData(solid.GetOutput())
    triangles.Update()
    mesh = vtkPolyData()
    mesh.DeepCopy(triangles.GetOutput())
    if bad_point is not None:
        from vtkmodules.vtkCommonCore import vtkIdList
        polys, cell = vtkCellArray(), vtkIdList()
        for c in range(mesh.GetNumberOfPolys()):
            mesh.GetPolys().GetCellAtId(c, cell)
            ids = [cell.GetId(j) for j in range(cell.GetNumberOfIds())]
            if c == BAD_FACE:
                ids[2] = bad_point
            polys.InsertNextCell(3, ids)
        mesh.SetPolys(polys)
    return mesh


def _is_empty(data):
    if data is None:
        return True
    if data.IsA("vtkDataSet"):
        return data.GetNumberOfPoints() == 0 and data.GetNumberOfCells() == 0
    if data.IsA("vtkTable"):
        return data.GetNumberOfRows() == 0 and data.GetNumberOfColumns() == 0
    if data.IsA("vtkMIMeshHierarchy"):
        return data.GetNumberOfVertices() == 0 and data.GetNumberOfFaces() == 0
    return False


def _bad_connectivity_child(name, scratch):
    """Runs in a subprocess: one JSON line per case (port, connection, point) on stdout, and the
    case about to run on stderr (what a crash leaves)."""
    import json
    import os
    import sys
    ports = BAD_CONNECTIVITY_INPUTS[name]
    hierarchy = vtkMIMeshHierarchy()
    assert hierarchy.InitializeBase(_octahedron(), 2), hierarchy.GetLastError()
    for port, kind in enumerate(ports):
        if kind == MIMESH:
            continue
        for connection in range(2 if kind == REPEATED else 1):
            for point in BAD_POINTS:
                case = {"port": port, "connection": connection, "point": point}
                print("running", json.dumps(case), file=sys.stderr, flush=True)
                algorithm = getattr(mimesh, name)()
                errors = Errors(algorithm)
                for p, k in enumerate(ports):
                    if k == MIMESH:
                        algorithm.SetInputDataObject(p, hierarchy)
                        continue
                    for c in range(2 if k == REPEATED else 1):
                        mesh = _octahedron(point if (p, c) == (port, connection) else None)
                        if k == REPEATED:
                            algorithm.AddInputDataObject(p, mesh)
                        else:
                            algorithm.SetInputDataObject(p, mesh)
                if algorithm.IsA("vtkWriter"):
                    path = os.path.join(scratch, f"{name}.{port}.{connection}.{point}.out")
                    algorithm.SetFileName(path)
                    algorithm.Write()
                    case["empty"] = not os.path.exists(path)
                else:
                    algorithm.Update()
                    case["empty"] = all(_is_empty(algorithm.GetOutputDataObject(o))
                                        for o in range(algorithm.GetNumberOfOutputPorts()))
                case["errors"] = errors.messages
                print(json.dumps(case), flush=True)


def test_bad_connectivity_classes_are_all_the_polydata_algorithms():
    from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
    algorithms = set()
    for n in dir(mimesh):
        cls = getattr(mimesh, n)
        if n.startswith("vtkMIMesh") and isinstance(cls, type) and issubclass(cls, vtkAlgorithm):
            try:
                a = cls()
            except TypeError:  # abstract (vtkMIMeshFileWriter)
                continue
            if any(a.GetInputPortInformation(p).Get(vtkAlgorithm.INPUT_REQUIRED_DATA_TYPE()) == "vtkPolyData"
                   for p in range(a.GetNumberOfInputPorts())):
                algorithms.add(n)
    assert algorithms == set(BAD_CONNECTIVITY_INPUTS)


@pytest.mark.parametrize("name", sorted(BAD_CONNECTIVITY_INPUTS))
def test_bad_connectivity_is_refused(name, scratch):
    import json
    import pathlib
    import subprocess
    import sys
    here = pathlib.Path(__file__).parent
    code = (f"import sys; sys.path.insert(0, {str(here)!r}); import test_python_safety as t; "
            f"t._bad_connectivity_child({name!r}, {str(scratch)!r})")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, (f"{name} died ({run.returncode}) on "
                                 f"{run.stderr.strip().splitlines()[-1:] if run.stderr else '?'}: "
                                 f"{run.stderr[-2000:]}")
    cases = [json.loads(line) for line in run.stdout.splitlines() if line.startswith("{")]
    assert cases, run.stderr
    for case in cases:
        assert len(case["errors"]) == 1, case
        message = case["errors"][0].strip()
        assert f"cell {BAD_FACE} of " in message and message.endswith(
            f" uses point {case['point']}, but there are 6 points"), case
        assert case["empty"], case


@pytest.mark.parametrize("point", BAD_POINTS)
def test_a_base_mesh_with_bad_connectivity_is_refused_by_the_hierarchy(point):
    # Not an algorithm, so not in the list above: its base topology checks the ids itself.
    h = vtkMIMeshHierarchy()
    assert h.InitializeBase(_octahedron(point), 2) is False
    assert h.GetLastError() == (f"the base mesh: base face {BAD_FACE} uses point {point}, "
                                "but there are 6 points")
    assert (h.GetNumberOfVertices(), h.GetNumberOfFaces()) == (0, 0)
