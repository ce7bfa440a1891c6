"""The MIMesh from Python: fit, extract a level, blend (paper section 3.3 and eq. (6))."""
import math

import mimesh  # noqa: F401  (first: it makes OSMesa answer VTK's GL calls)
from mimesh import (
    vtkMIMeshArrayNames,
    vtkMIMeshHierarchy,
    vtkMIMeshPipeline,
)
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_FLOAT, VTK_STRING, vtkCommand, vtkIdList
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm


def hand_pair(base):
    """The one pipeline over the hand pair (conftest.hand_pair_base), its branches updated."""
    pipeline = vtkMIMeshPipeline()
    pipeline.SetBaseFileName(str(base))
    assert pipeline.Update(), pipeline.GetLastError()
    return pipeline


def test_fit_extract_blend(hand_pair_base):
    pipeline = hand_pair(hand_pair_base)
    fit = pipeline.GetFit()
    fit.SetLevel(3)
    assert pipeline.UpdateFit(), pipeline.GetLastError()
    assert fit.GetLastError() == ""
    h = fit.GetOutput()
    assert isinstance(h, vtkMIMeshHierarchy)
    # 4 base faces: V_3 = V0 + E0 (2^3 - 1) + F0 (2^3 - 1)(2^3 - 2) / 2 = 4 + 42 + 84.
    assert h.GetNumberOfVertices() == 130
    assert h.GetNumberOfFaces() == 4 * (1 + 4 + 16 + 64)
    assert h.GetCompleteLevel() == 3
    faces = vtkIdList()
    h.GetLevelFaces(3, faces)
    assert faces.GetNumberOfIds() == 256
    assert h.GetPositions(1).GetNumberOfTuples() == 130
    uv = [0.0, 0.0]
    h.GetVertexParameter(129, uv)
    assert 0.0 <= uv[0] <= 1.0 and 0.0 <= uv[1] <= 1.0

    extract = pipeline.GetExtract()
    extract.SetLevel(2)
    extract.SetTarget(1)
    blend = pipeline.GetBlend(0)
    blend.SetWeights(2, [0.25, 0.75])
    blend.Update()
    assert blend.GetLastError() == ""
    out = blend.GetOutput()
    assert out.GetNumberOfPolys() == 64
    level = extract.GetOutput()
    p0 = level.GetPointData().GetArray(vtkMIMeshArrayNames.Position(0))
    p1 = level.GetPointData().GetArray(vtkMIMeshArrayNames.Position(1))
    for v in range(0, out.GetNumberOfPoints(), 5):
        expected = [0.25 * a + 0.75 * b for a, b in zip(p0.GetTuple3(v), p1.GetTuple3(v))]
        assert all(math.isclose(x, y, abs_tol=1e-12) for x, y in zip(out.GetPoint(v), expected))
    assert out.GetPointData().GetNormals().GetNumberOfTuples() == out.GetNumberOfPoints()

    # In single precision: the level's positions are floats, and so are the blended points.
    extract.SetOutputPointsPrecision(vtkAlgorithm.SINGLE_PRECISION)
    blend.Update()
    assert blend.GetLastError() == ""
    level, out = extract.GetOutput(), blend.GetOutput()
    assert level.GetPointData().GetArray(vtkMIMeshArrayNames.Position(0)).GetDataType() == VTK_FLOAT
    assert out.GetPoints().GetDataType() == VTK_FLOAT
    p0 = level.GetPointData().GetArray(vtkMIMeshArrayNames.Position(0))
    p1 = level.GetPointData().GetArray(vtkMIMeshArrayNames.Position(1))
    for v in range(0, out.GetNumberOfPoints(), 5):
        expected = [0.25 * a + 0.75 * b for a, b in zip(p0.GetTuple3(v), p1.GetTuple3(v))]
        assert all(math.isclose(x, y, rel_tol=1e-6, abs_tol=1e-6) for x, y in zip(out.GetPoint(v), expected))


def test_refusals_reach_python_observers(hand_pair_base):
    pipeline = hand_pair(hand_pair_base)
    pipeline.GetFit().SetLevel(1)
    extract = pipeline.GetExtract()
    extract.SetLevel(2)
    messages = []

    @calldata_type(VTK_STRING)
    def collect(obj, event, text):
        messages.append(text)

    extract.AddObserver(vtkCommand.ErrorEvent, collect)
    extract.Update()
    assert extract.GetLastError() == "level 2 was not built: the MIMesh has levels 0..1"
    assert extract.GetOutput().GetNumberOfPoints() == 0
    assert len(messages) == 1

    extract.SetLevel(1)
    blend = pipeline.GetBlend(0)
    blend.AddObserver(vtkCommand.ErrorEvent, collect)
    blend.SetWeights(2, [0.5, 0.6])
    blend.Update()
    assert blend.GetLastError() == "the weights sum to 1.1, not 1 (eq. (6) needs a sum of 1 within 1e-9)"
    blend.SetAllowExtrapolation(True)
    blend.SetWeights(2, [1.5, -0.5])
    blend.Update()
    assert blend.GetLastError() == ""
