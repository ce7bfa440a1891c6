"""The Python pipeline: the same modules as C++, composed with vtkmodules, with DISPLAY unset."""
import os
import subprocess
import sys

import mimesh  # first: it makes OSMesa answer VTK's GL calls
from mimesh import (
    vtkMIMeshBaseMeshReader,
    vtkMIMeshBaseMeshWriter,
    vtkMIMeshCheck,
    vtkMIMeshImageCompare,
    vtkMIMeshPNGWriter,
    vtkMIMeshReader,
    vtkMIMeshRenderImage,
    vtkMIMeshArrayNames,
)
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand


def quiet(*objects):
    """Collects error messages instead of printing them."""
    messages = []

    @calldata_type(VTK_STRING)
    def collect(obj, event, text):
        messages.append(text)

    for o in objects:
        o.AddObserver(vtkCommand.ErrorEvent, collect)
    return messages


def run_python(code):
    """Runs `code` in a Python process of its own; its CompletedProcess (text output)."""
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)


def test_no_display():
    assert "DISPLAY" not in os.environ


def test_reader_then_render_matches_the_cpp_baseline(mesh_dir, test_data, scratch):
    reader = vtkMIMeshReader()
    reader.SetFileName(str(mesh_dir / "cow.off"))
    render = vtkMIMeshRenderImage()
    render.SetInputConnection(reader.GetOutputPort())
    render.SetWidth(400)
    render.SetHeight(300)
    render.Update()
    assert render.GetLastError() == ""
    assert "llvmpipe" in render.GetRenderWindow().GetRendererString()
    compare = vtkMIMeshImageCompare()
    compare.SetBaselineDirectory(str(test_data / "Baseline"))
    compare.SetOutputDirectory(str(scratch))
    # The same baseline as the C++ test: both languages render the same image.
    assert compare.Compare(render.GetOutput(), "cow") == 1, compare.GetMessage()

    writer = vtkMIMeshPNGWriter()
    writer.SetInputConnection(render.GetOutputPort())
    writer.SetFileName(str(scratch / "cow.png"))
    assert writer.Write() == 1
    assert (scratch / "cow.png").stat().st_size > 1000


def test_check_from_python(mesh_dir):
    reader = vtkMIMeshReader()
    reader.SetFileName(str(mesh_dir / "elephant.off"))
    check = vtkMIMeshCheck()
    check.SetInputConnection(reader.GetOutputPort())
    messages = quiet(check, check.GetExecutive())
    check.Update()
    assert check.GetReport() == "elephant.off: genus 3, the method needs genus 0"
    assert not check.GetIsMorphable()
    assert check.GetGenus() == 3
    assert check.GetEulerCharacteristic() == -4
    assert check.GetOutput().GetNumberOfPolys() == 0
    assert any("genus 3" in m for m in messages)


def test_base_mesh_round_trip_from_python(mesh_dir, scratch):
    base = scratch / "tetra.json"
    base.write_text(
        '{"format": "mimesh-base", "version": 1,\n'
        f' "inputs": ["{mesh_dir / "hand.off"}", "{mesh_dir / "cactus.off"}"],\n'
        ' "vertices": [[0, 0], [100, 100], [200, 200], [300, 300]],\n'
        ' "triangles": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]}\n'
    )
    reader = vtkMIMeshBaseMeshReader()
    reader.SetFileName(str(base))
    reader.Update()
    assert reader.GetLastError() == ""
    out = reader.GetOutput()
    assert out.GetNumberOfPoints() == 4 and out.GetNumberOfPolys() == 4
    ids = out.GetPointData().GetAbstractArray(vtkMIMeshArrayNames.CorrespondingVertex())
    assert ids.GetNumberOfComponents() == 2
    assert ids.GetComponent(3, 1) == 300
    writer = vtkMIMeshBaseMeshWriter()
    writer.SetInputData(out)
    writer.SetFileName(str(scratch / "again.json"))
    assert writer.Write() == 1
    again = vtkMIMeshBaseMeshReader()
    again.SetFileName(str(scratch / "again.json"))
    again.Update()
    assert again.GetLastError() == ""
    assert again.GetOutput().GetNumberOfPolys() == 4


WRONG_ORDER = """
import vtkmodules.vtkRenderingOpenGL2
import warnings
with warnings.catch_warnings(record=True) as w:
    warnings.simplefilter("always")
    import mimesh
    print("WARNED" if any("imported before mimesh" in str(x.message) for x in w) else "SILENT")
from mimesh import vtkMIMeshReader, vtkMIMeshRenderImage, vtkMIMeshPNGWriter
r = vtkMIMeshReader(); r.SetFileName(%r)
ri = vtkMIMeshRenderImage(); ri.SetInputConnection(r.GetOutputPort())
wr = vtkMIMeshPNGWriter(); wr.SetInputConnection(ri.GetOutputPort()); wr.SetFileName(%r)
print("WRITE", wr.Write())
print("ERROR", ri.GetLastError())
"""


def test_importing_vtk_rendering_first_gives_a_clear_error(mesh_dir, scratch):
    png = scratch / "never.png"
    result = run_python(WRONG_ORDER % (str(mesh_dir / "cow.off"), str(png)))
    assert result.returncode == 0, result.stderr  # no crash
    assert "WARNED" in result.stdout
    assert "WRITE 0" in result.stdout
    assert "OpenGL calls reach GLVND's libGL instead of OSMesa" in result.stdout
    assert not png.exists()


def test_partition_and_parameterize_from_python(hand_pair_base):
    """The same wiring as the command line: base reader, reader, partition, parameterize."""
    from mimesh import vtkMIMeshPipeline
    from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: F401

    pipeline = vtkMIMeshPipeline()
    pipeline.SetBaseFileName(str(hand_pair_base))
    ok = pipeline.UpdateInput(0)
    assert ok, pipeline.GetLastError()
    partition = pipeline.GetPartition(0)
    param = pipeline.GetParameterization(0)
    assert partition.GetNumberOfPatches() == 4
    assert param.GetNumberOfFlippedTriangles() == 0
    assert param.GetIsBijective()
    out = param.GetOutput()
    assert out.GetPointData().GetArray(vtkMIMeshArrayNames.BaseCoordinates()).GetNumberOfComponents() == 2


LAZY_IMAGES = """
import mimesh
from mimesh import vtkMIMeshImageWriter, vtkMIMeshReader
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkImageData

def loaded():
    with open("/proc/self/maps") as maps:
        return any("libOpenImageIO" in line for line in maps)

reader = vtkMIMeshReader()
reader.SetFileName(%r)
reader.Update()
print("MESH", reader.GetOutput().GetNumberOfPolys(), loaded())
image = vtkImageData()
image.SetDimensions(8, 8, 1)
pixels = vtkUnsignedCharArray()
pixels.SetNumberOfComponents(3)
pixels.SetNumberOfTuples(64)
pixels.Fill(128)
image.GetPointData().SetScalars(pixels)
writer = vtkMIMeshImageWriter()
writer.SetInputData(image)
writer.SetFileName(%r)
print("IMAGE", writer.Write(), loaded())
"""


def test_openimageio_is_loaded_only_when_an_image_file_is_used(mesh_dir, scratch):
    """Its 260 libraries take 0.4 s to load: a program without images must not pay for them."""
    png = scratch / "grey.png"
    result = run_python(LAZY_IMAGES % (str(mesh_dir / "cow.off"), str(png)))
    assert result.returncode == 0, result.stderr
    assert "MESH 5804 False" in result.stdout, result.stdout
    assert "IMAGE 1 True" in result.stdout, result.stdout
    assert png.stat().st_size > 0
