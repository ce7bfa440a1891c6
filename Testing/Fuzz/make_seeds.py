"""Writes the seed meshes of the OBJ, PLY, STL and VTP fuzz targets (run_fuzzers.sh): each OFF
file given, through VTK's writers, as OBJ, PLY (ASCII and binary), STL (ASCII and binary) and
VTP (ASCII, binary and appended). Usage: make_seeds.py CORPUS_DIR MESH.off..."""
import os
import sys

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def read_off(path):
    """A plain OFF file (no colours) as a vtkPolyData; enough for the seeds."""
    words = []
    for line in open(path):
        words += line.split("#")[0].split()
    assert words[0].endswith("OFF"), path
    nv, nf = int(words[1]), int(words[2])
    values = words[4:]
    points = vtkPoints()
    for i in range(nv):
        points.InsertNextPoint(*(float(v) for v in values[3 * i:3 * i + 3]))
    polys = vtkCellArray()
    at = 3 * nv
    for _ in range(nf):
        n = int(values[at])
        polys.InsertNextCell(n, [int(v) for v in values[at + 1:at + 1 + n]])
        at += 1 + n
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(polys)
    return mesh


def write_ascii_and_binary(writer_class, mesh, directory, stem, extension):
    """`mesh` as DIRECTORY/STEM-ascii.EXT and STEM-binary.EXT, by a VTK writer with file types
    (vtkPLYWriter, vtkSTLWriter)."""
    os.makedirs(directory, exist_ok=True)
    for kind, ascii in (("ascii", True), ("binary", False)):
        writer = writer_class()
        writer.SetInputData(mesh)
        if ascii:
            writer.SetFileTypeToASCII()
        else:
            writer.SetFileTypeToBinary()
        writer.SetFileName(os.path.join(directory, f"{stem}-{kind}.{extension}"))
        writer.Write()


def main():
    corpus = sys.argv[1]
    for path in sys.argv[2:]:
        mesh = read_off(path)
        stem = os.path.splitext(os.path.basename(path))[0]
        os.makedirs(os.path.join(corpus, "obj"), exist_ok=True)
        obj = vtkOBJWriter()
        obj.SetInputData(mesh)
        obj.SetFileName(os.path.join(corpus, "obj", stem + ".obj"))
        obj.Write()
        for writer, extension in ((vtkPLYWriter, "ply"), (vtkSTLWriter, "stl")):
            write_ascii_and_binary(writer, mesh, os.path.join(corpus, extension), stem, extension)
        os.makedirs(os.path.join(corpus, "vtp"), exist_ok=True)
        for kind in ("ascii", "binary", "appended"):
            vtp = vtkXMLPolyDataWriter()
            vtp.SetInputData(mesh)
            getattr(vtp, {"ascii": "SetDataModeToAscii", "binary": "SetDataModeToBinary",
                          "appended": "SetDataModeToAppended"}[kind])()
            vtp.SetFileName(os.path.join(corpus, "vtp", f"{stem}-{kind}.vtp"))
            vtp.Write()


if __name__ == "__main__":
    main()
