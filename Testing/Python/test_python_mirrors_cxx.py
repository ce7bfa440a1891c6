"""The whole morph composed stage by stage in Python equals what the C++ command line makes.

Python: readers -> partition (k) -> parameterization -> fit -> extract -> blend -> offscreen
render, wired by hand (not through vtkMIMeshPipeline) on purpose: the point is that the stages
compose from Python as the one pipeline composes them in C++. C++: `mimesh build` (double
precision) then `mimesh extract` and `mimesh render` on the .mimesh file. The blended points
must be identical, and the pictures identical pixel for pixel.
"""
import subprocess

import numpy as np

import mimesh  # noqa: F401  (first: it makes OSMesa answer VTK's GL calls)
from mimesh import (
    vtkMIMeshBaseMeshReader,
    vtkMIMeshBlend,
    vtkMIMeshExtractLevel,
    vtkMIMeshFit,
    vtkMIMeshParameterize,
    vtkMIMeshPatchPartition,
    vtkMIMeshReader,
    vtkMIMeshRenderImage,
)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

LEVEL = 3
WEIGHTS = [0.2, 0.3, 0.5]


def test_python_pipeline_equals_the_command_line(build_dir, scratch):
    base_file = build_dir / "Data" / "quadrupeds.json"
    exe = build_dir / "bin" / "mimesh"
    weights = ",".join(str(w) for w in WEIGHTS)

    # C++, through the command line.
    built = scratch / "q.mimesh"
    for args in (
        ["build", base_file, "--level", LEVEL, "--double", "-o", built],
        ["extract", built, "--level", LEVEL, "--weights", weights, "-o", scratch / "cxx.vtp"],
        ["render", built, "--level", LEVEL, "--weights", weights, "--size", "320x240", "-o", scratch / "cxx.png"],
    ):
        r = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr

    # Python, stage by stage.
    base = vtkMIMeshBaseMeshReader()
    base.SetFileName(str(base_file))
    base.Update()
    assert base.GetLastError() == ""
    files = base.GetOutput().GetFieldData().GetAbstractArray(mimesh.vtkMIMeshArrayNames.InputFiles())
    fit = vtkMIMeshFit()
    fit.SetBaseConnection(base.GetOutputPort())
    stages = []
    for k in range(files.GetNumberOfValues()):
        reader = vtkMIMeshReader()
        reader.SetFileName(files.GetValue(k))
        partition = vtkMIMeshPatchPartition()
        partition.SetInputConnection(0, reader.GetOutputPort())
        partition.SetBaseConnection(base.GetOutputPort())
        partition.SetInputIndex(k)
        parameterize = vtkMIMeshParameterize()
        parameterize.SetInputConnection(0, partition.GetOutputPort(0))
        parameterize.SetBaseConnection(base.GetOutputPort())
        fit.AddParameterizationConnection(parameterize.GetOutputPort(0))
        stages += [reader, partition, parameterize]
    fit.SetLevel(LEVEL)
    extract = vtkMIMeshExtractLevel()
    extract.SetInputConnection(fit.GetOutputPort())
    extract.SetLevel(LEVEL)
    extract.SetAlignmentToSimilarity()
    blend = vtkMIMeshBlend()
    blend.SetInputConnection(extract.GetOutputPort())
    blend.SetWeights(len(WEIGHTS), WEIGHTS)
    render = vtkMIMeshRenderImage()
    render.SetInputConnection(blend.GetOutputPort())
    render.SetWidth(320)
    render.SetHeight(240)
    render.Update()
    assert fit.GetLastError() == "" and blend.GetLastError() == "" and render.GetLastError() == ""
    assert all(p.GetNumberOfPatches() == 100 for p in stages[1::3])

    # The same points, bit for bit (the file keeps doubles), and the same faces.
    cxx = vtkXMLPolyDataReader()
    cxx.SetFileName(str(scratch / "cxx.vtp"))
    cxx.Update()
    ours, theirs = blend.GetOutput(), cxx.GetOutput()
    assert ours.GetNumberOfPoints() == theirs.GetNumberOfPoints() == 52 + 150 * 7 + 100 * 7 * 6 // 2
    assert np.array_equal(vtk_to_numpy(ours.GetPoints().GetData()), vtk_to_numpy(theirs.GetPoints().GetData()))
    assert np.array_equal(
        vtk_to_numpy(ours.GetPolys().GetConnectivityArray()), vtk_to_numpy(theirs.GetPolys().GetConnectivityArray())
    )

    # The same picture, pixel for pixel.
    png = vtkPNGReader()
    png.SetFileName(str(scratch / "cxx.png"))
    png.Update()
    a = vtk_to_numpy(render.GetOutput().GetPointData().GetScalars())
    b = vtk_to_numpy(png.GetOutput().GetPointData().GetScalars())
    assert a.shape == b.shape
    assert np.array_equal(a, b)
    assert a.std() > 10  # a picture, not a blank
