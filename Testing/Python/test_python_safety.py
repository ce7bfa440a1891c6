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
