"""vtkMIMeshSurfaceDistance from Python: composed with vtkmodules filters like any VTK filter."""
import math

from mimesh import vtkMIMeshOFFReader, vtkMIMeshSurfaceDistance
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkFiltersCore import vtkQuadricDecimation


def test_cow_against_decimated_cow(mesh_dir):
    reader = vtkMIMeshOFFReader()
    reader.SetFileName(str(mesh_dir / "cow.off"))
    decimate = vtkQuadricDecimation()
    decimate.SetInputConnection(reader.GetOutputPort())
    decimate.SetTargetReduction(0.75)
    distance = vtkMIMeshSurfaceDistance()
    distance.SetApproximationConnection(decimate.GetOutputPort())
    distance.SetReferenceConnection(reader.GetOutputPort())
    distance.Update()

    faces = reader.GetOutput().GetNumberOfCells()
    assert distance.GetNumberOfAreaSamples() == 10 * faces
    assert distance.GetForwardNumberOfSamples() >= 10 * faces
    assert 0 < distance.GetRMS() <= distance.GetMax()
    assert math.isclose(distance.GetRMSPercent(), 100 * distance.GetRMS() / distance.GetReferenceDiagonal())
    assert 0 < distance.GetRMSPercent() < 0.5
    d = distance.GetOutput(0).GetPointData().GetArray(vtkMIMeshSurfaceDistance.DistanceArrayName())
    assert d.GetNumberOfTuples() == decimate.GetOutput().GetNumberOfPoints()
    assert 0 < d.GetRange()[1] <= distance.GetForwardMax()


def test_missing_reference_is_refused(mesh_dir):
    reader = vtkMIMeshOFFReader()
    reader.SetFileName(str(mesh_dir / "cow.off"))
    distance = vtkMIMeshSurfaceDistance()
    errors = []

    @calldata_type(VTK_STRING)
    def collect(obj, event, text):
        errors.append(text)

    distance.AddObserver(vtkCommand.ErrorEvent, collect)
    distance.SetApproximationConnection(reader.GetOutputPort())
    distance.Update()
    assert len(errors) == 1
    assert distance.GetLastError() == "no reference surface on input port 1"
    assert math.isnan(distance.GetRMS())
    assert distance.GetOutput(0).GetNumberOfPoints() == 0
