#include "vtkMIMeshPolyDataWriter.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkObjectFactory.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkSTLWriter.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

vtkStandardNewMacro(vtkMIMeshPolyDataWriter);

namespace
{
bool WriteOFF(vtkPolyData* mesh, const std::string& path)
{
  std::ofstream out(path, std::ios::binary);
  out << "OFF\n" << mesh->GetNumberOfPoints() << " " << mesh->GetNumberOfPolys() << " 0\n";
  out << std::setprecision(17);
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    double p[3];
    mesh->GetPoint(v, p);
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  vtkIdType n;
  const vtkIdType* ids;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, ids);
    out << n;
    for (vtkIdType i = 0; i < n; ++i)
    {
      out << " " << ids[i];
    }
    out << "\n";
  }
  out.close();
  return static_cast<bool>(out);
}
} // namespace

vtkMIMeshPolyDataWriter::vtkMIMeshPolyDataWriter()
  : vtkMIMeshFileWriter("vtkPolyData", "mesh")
{
}

vtkMIMeshPolyDataWriter::~vtkMIMeshPolyDataWriter()
{
  this->SetNormalMapFileName(nullptr);
}

bool vtkMIMeshPolyDataWriter::AddMaterial(const std::string& temporary)
{
  const std::filesystem::path path(this->FileName);
  const std::string stem = path.stem().string();
  std::ifstream in(temporary, std::ios::binary);
  std::ostringstream obj;
  obj << "mtllib " << stem << ".mtl\nusemtl mimesh_normal_map\n" << in.rdbuf();
  in.close();
  const std::string material = "# MIMesh: an object-space normal map in the mesh's frame, "
                               "RGB = (n + 1) / 2 (vtkMIMeshNormalMapBake)\n"
                               "newmtl mimesh_normal_map\nKa 0 0 0\nKd 0.8 0.8 0.8\nKs 0 0 0\n"
                               "norm " +
                               std::string(this->NormalMapFileName) + "\n";
  std::string error;
  if (!vtkMIMeshAtomicFile::WriteText(temporary, obj.str(), &error) ||
      !vtkMIMeshAtomicFile::WriteText(
        (path.parent_path() / (stem + ".mtl")).string(), material, &error))
  {
    this->Refuse(error);
    return false;
  }
  return true;
}

void vtkMIMeshPolyDataWriter::WriteData()
{
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(this->GetInputToWrite());
  if (!mesh)
  {
    return;
  }
  const std::string path = this->FileName;
  std::string ext = path.substr(
    path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.') + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // The temporary keeps the extension: some VTK writers append theirs otherwise.
  const std::string temporary = vtkMIMeshAtomicFile::TemporaryName(path, "." + ext);
  bool ok = false;
  auto run = [&](auto writer)
  {
    writer->SetInputData(mesh);
    writer->SetFileName(temporary.c_str());
    Silence(writer);
    ok = writer->Write() == 1 && writer->GetErrorCode() == 0;
  };
  if (ext == "vtp")
  {
    run(vtkSmartPointer<vtkXMLPolyDataWriter>::New());
  }
  else if (ext == "obj")
  {
    run(vtkSmartPointer<vtkOBJWriter>::New());
    if (ok && this->NormalMapFileName && *this->NormalMapFileName && !this->AddMaterial(temporary))
    {
      vtkMIMeshAtomicFile::Discard(temporary);
      return;
    }
  }
  else if (ext == "ply")
  {
    run(vtkSmartPointer<vtkPLYWriter>::New());
  }
  else if (ext == "stl")
  {
    run(vtkSmartPointer<vtkSTLWriter>::New());
  }
  else if (ext == "off")
  {
    ok = WriteOFF(mesh, temporary);
  }
  else
  {
    this->Refuse(
      path + ": unknown mesh format '" + ext + "', expected .vtp, .obj, .ply, .stl or .off");
    return;
  }
  this->CommitFile(ok, temporary);
}
