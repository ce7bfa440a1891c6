#include "vtkMIMeshBaseMeshWriter.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkMIMeshCheck.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkMIMeshBaseMeshWriter);

namespace fs = std::filesystem;

//------------------------------------------------------------------------------
vtkMIMeshBaseMeshWriter::vtkMIMeshBaseMeshWriter()
  : FileName(nullptr)
{
}

vtkMIMeshBaseMeshWriter::~vtkMIMeshBaseMeshWriter()
{
  this->SetFileName(nullptr);
}

int vtkMIMeshBaseMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{
// Base vertex v's ids on the inputs, "[a, b, ...]".
std::string IdList(vtkIdTypeArray* corresponding, vtkIdType v)
{
  std::ostringstream ids;
  ids << "[";
  for (int k = 0; k < corresponding->GetNumberOfComponents(); ++k)
  {
    ids << (k ? ", " : "") << corresponding->GetTypedComponent(v, k);
  }
  ids << "]";
  return ids.str();
}

// Base vertex v's name, or "".
std::string NameOf(vtkStringArray* names, vtkIdType v)
{
  return names && v < names->GetNumberOfValues() ? names->GetValue(v) : std::string();
}

// The rest of a landmark file after its inputs: each point a landmark.
std::string LandmarkList(vtkPolyData* base, vtkIdTypeArray* corresponding, vtkStringArray* names,
  std::ostringstream& out, std::string* error)
{
  using nlohmann::json;
  auto* how = vtkStringArray::SafeDownCast(
    base->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::LandmarkHow()));
  out << "],\n  \"landmarks\": [\n";
  const vtkIdType nv = base->GetNumberOfPoints();
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const std::string name = NameOf(names, v);
    if (name.empty())
    {
      if (error)
      {
        *error = "landmark " + std::to_string(v) + " has no name (" +
                 vtkMIMeshArrayNames::VertexName() + ")";
      }
      return std::string();
    }
    out << "    {\"name\": " << json(name).dump() << ", \"ids\": " << IdList(corresponding, v);
    if (how && v < how->GetNumberOfValues() && !how->GetValue(v).empty())
    {
      out << ", \"how\": " << json(std::string(how->GetValue(v))).dump();
    }
    out << "}" << (v + 1 < nv ? ",\n" : "\n");
  }
  out << "  ]\n}\n";
  return out.str();
}
}

//------------------------------------------------------------------------------
std::string vtkMIMeshBaseMeshWriter::Format(
  vtkPolyData* base, const std::string& directory, std::string* error, bool landmarks)
{
  auto fail = [error](const std::string& message)
  {
    if (error)
    {
      *error = message;
    }
    return std::string();
  };
  if (!base)
  {
    return fail("no base mesh to write");
  }
  const std::string badIds = vtkMIMeshCheck::CheckPointIds(base, "the base mesh");
  if (!badIds.empty())
  {
    return fail(badIds);
  }
  auto* corresponding = vtkIdTypeArray::SafeDownCast(
    base->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  auto* files = vtkStringArray::SafeDownCast(
    base->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
  if (!corresponding || !files)
  {
    return fail(std::string("the base mesh needs the point array ") +
                vtkMIMeshArrayNames::CorrespondingVertex() + " and the field array " +
                vtkMIMeshArrayNames::InputFiles() + " (as vtkMIMeshBaseMeshReader writes them)");
  }
  const vtkIdType K = files->GetNumberOfValues();
  if (K < 2 || corresponding->GetNumberOfComponents() != K ||
      corresponding->GetNumberOfTuples() != base->GetNumberOfPoints())
  {
    return fail(std::string("the array ") + vtkMIMeshArrayNames::CorrespondingVertex() + " has " +
                std::to_string(corresponding->GetNumberOfComponents()) + " components and " +
                std::to_string(corresponding->GetNumberOfTuples()) + " tuples, expected " +
                std::to_string(K) + " (one per input) and " +
                std::to_string(base->GetNumberOfPoints()));
  }
  auto* names = vtkStringArray::SafeDownCast(
    base->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::VertexName()));
  auto* midpoints = vtkIdTypeArray::SafeDownCast(
    base->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::EdgeMidPoints()));
  if (midpoints && midpoints->GetNumberOfComponents() != 4)
  {
    return fail(std::string("the array ") + vtkMIMeshArrayNames::EdgeMidPoints() +
                " must have 4 components (a, b, input, vertex)");
  }

  using nlohmann::json;
  std::ostringstream out;
  out << "{\n  \"format\": \"" << (landmarks ? "mimesh-landmarks" : "mimesh-base")
      << "\",\n  \"version\": 1,\n  \"inputs\": [";
  const fs::path dir =
    fs::absolute(fs::path(directory.empty() ? "." : directory)).lexically_normal();
  for (vtkIdType k = 0; k < K; ++k)
  {
    // Relative names (as a reader was given them) are relative to the working directory.
    const fs::path p = fs::absolute(fs::path(std::string(files->GetValue(k)))).lexically_normal();
    fs::path rel = p.lexically_relative(dir);
    if (rel.empty())
    {
      rel = p;
    }
    out << (k ? ", " : "") << json(rel.string()).dump();
  }
  const vtkIdType nv = base->GetNumberOfPoints();
  if (landmarks)
  {
    return LandmarkList(base, corresponding, names, out, error);
  }
  out << "],\n  \"vertices\": [\n";
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const std::string ids = IdList(corresponding, v), name = NameOf(names, v);
    out << "    ";
    if (name.empty())
    {
      out << ids;
    }
    else
    {
      out << "{\"name\": " << json(name).dump() << ", \"ids\": " << ids << "}";
    }
    out << (v + 1 < nv ? ",\n" : "\n");
  }
  out << "  ],\n  \"triangles\": [\n";
  auto it = vtk::TakeSmartPointer(base->GetPolys()->NewIterator());
  vtkIdType npts;
  const vtkIdType* pts;
  bool first = true;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, pts);
    if (npts != 3)
    {
      return fail("base face " + std::to_string(it->GetCurrentCellId()) + " is not a triangle");
    }
    out << (first ? "" : ",\n") << "    [" << pts[0] << ", " << pts[1] << ", " << pts[2] << "]";
    first = false;
  }
  out << "\n  ]";
  if (midpoints && midpoints->GetNumberOfTuples() > 0)
  {
    // Consecutive tuples of the same (edge, input) form one entry, in their order.
    out << ",\n  \"midpoints\": [\n";
    const vtkIdType n = midpoints->GetNumberOfTuples();
    for (vtkIdType i = 0; i < n;)
    {
      vtkIdType t[4];
      midpoints->GetTypedTuple(i, t);
      out << "    {\"edge\": [" << t[0] << ", " << t[1] << "], \"input\": " << t[2]
          << ", \"vertices\": [";
      vtkIdType j = i;
      for (; j < n; ++j)
      {
        vtkIdType u[4];
        midpoints->GetTypedTuple(j, u);
        if (u[0] != t[0] || u[1] != t[1] || u[2] != t[2])
        {
          break;
        }
        out << (j > i ? ", " : "") << u[3];
      }
      out << "]}" << (j < n ? ",\n" : "\n");
      i = j;
    }
    out << "  ]";
  }
  out << "\n}\n";
  return out.str();
}

//------------------------------------------------------------------------------
int vtkMIMeshBaseMeshWriter::Write()
{
  this->LastError = "nothing was written";
  this->Modified(); // a Write() always writes, even when nothing upstream changed
  this->Superclass::Write();
  return this->LastError.empty() ? 1 : 0;
}

void vtkMIMeshBaseMeshWriter::WriteData()
{
  this->LastError.clear();
  if (!this->FileName || !*this->FileName)
  {
    this->LastError = "No file name given.";
    vtkErrorMacro(<< this->LastError);
    return;
  }
  const std::string path = this->FileName;
  std::string error;
  const std::string text = Format(vtkPolyData::SafeDownCast(this->GetInput()),
    fs::absolute(fs::path(path)).parent_path().string(), &error, this->Landmarks);
  if (text.empty())
  {
    this->LastError = path + ": " + error;
    vtkErrorMacro(<< this->LastError);
    return;
  }
  if (!vtkMIMeshAtomicFile::WriteText(path, text, &error))
  {
    this->LastError = error;
    vtkErrorMacro(<< this->LastError);
  }
}

//------------------------------------------------------------------------------
void vtkMIMeshBaseMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Landmarks: " << this->Landmarks << "\n";
}
