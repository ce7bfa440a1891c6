"""Where a MIMesh level misses its inputs: the squared distance from every input vertex to the
level's shape on that input, summed by the base vertex nearest to it (straight-line).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
        Testing/Benchmarks/error_by_landmark.py build/output/quadrupeds.mimesh build/Data/quadrupeds.json [LEVEL]

Prints, per input, the vertex-sampled RMS and max distance (one direction only, input to
MIMesh; in % of the input's bounding-box diagonal; `mimesh error` gives the Metro-style
numbers of both directions) and the share of the squared error near each of the eight base
vertices that gather most of it. A diagnostic, not a test.
"""
import json
import sys

import numpy as np

import mimesh
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkImplicitPolyDataDistance


def main(hierarchy_file, base_file, level=4):
    reader = mimesh.vtkMIMeshHierarchyReader()
    reader.SetFileName(hierarchy_file)
    extract = mimesh.vtkMIMeshExtractLevel()
    extract.SetInputConnection(reader.GetOutputPort())
    extract.SetLevel(level)
    base = mimesh.vtkMIMeshBaseMeshReader()
    base.SetFileName(base_file)
    base.Update()
    if base.GetLastError():
        sys.exit(base.GetLastError())
    names = json.load(open(base_file))["vertices"]
    names = [v["name"] if isinstance(v, dict) and "name" in v else str(i) for i, v in enumerate(names)]
    ids = vtk_to_numpy(base.GetOutput().GetPointData().GetArray("mimesh.CorrespondingVertex"))
    files = base.GetOutput().GetFieldData().GetAbstractArray("mimesh.InputFiles")
    for k in range(ids.shape[1]):
        extract.SetTarget(k)
        extract.Update()
        mesh = mimesh.vtkMIMeshReader()
        mesh.SetFileName(files.GetValue(k))
        mesh.Update()
        points = vtk_to_numpy(mesh.GetOutput().GetPoints().GetData())
        diagonal = np.linalg.norm(points.max(0) - points.min(0))
        distance = vtkImplicitPolyDataDistance()
        distance.SetInput(extract.GetOutput())
        d = np.array([abs(distance.EvaluateFunction(*p)) for p in points]) / diagonal * 100.0
        corners = points[ids[:, k]]
        nearest = np.argmin(((points[:, None, :] - corners[None]) ** 2).sum(-1), 1)
        share = np.bincount(nearest, weights=d ** 2, minlength=len(corners)) / (d ** 2).sum()
        worst = np.argsort(-share)[:8]
        print(f"{files.GetValue(k)}: M{level}, input to MIMesh at its vertices: RMS {np.sqrt((d ** 2).mean()):.3f}%, "
              f"max {d.max():.3f}%")
        print("  share of the squared error near: " + ", ".join(f"{names[i]} {100 * share[i]:.0f}%" for i in worst))


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) > 3 else 4)
