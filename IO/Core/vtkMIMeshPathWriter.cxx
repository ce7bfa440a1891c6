#include "vtkMIMeshPathWriter.h"

#include "vtkMIMeshAtomicFile.h"
#include "vtkMIMeshPathSet.h"
#include "vtkObjectFactory.h"

#include <nlohmann/json.hpp>

#include <sstream>

vtkStandardNewMacro(vtkMIMeshPathWriter);

namespace
{
// One leg: its targets, then one path a line.
void WriteLeg(
  std::ostream& out, vtkMIMeshPathSet* paths, const std::vector<std::string>& names, bool straight)
{
  out << "    {\"from\": " << paths->GetFrom() << ", \"to\": " << paths->GetTo()
      << ",\n     \"paths\": [";
  std::vector<vtkIdType> listed = paths->GetEditedVertices();
  if (straight)
  {
    listed.resize(static_cast<size_t>(paths->GetNumberOfBaseVertices()));
    for (vtkIdType v = 0; v < paths->GetNumberOfBaseVertices(); ++v)
    {
      listed[v] = v;
    }
  }
  for (size_t i = 0; i < listed.size(); ++i)
  {
    const vtkIdType v = listed[i];
    double c1[3], c2[3];
    paths->GetControlOffsets(v, c1, c2);
    nlohmann::ordered_json path = { { "vertex", v } };
    if (v < static_cast<vtkIdType>(names.size()) && !names[v].empty())
    {
      path["name"] = names[v];
    }
    path["c1"] = { c1[0], c1[1], c1[2] };
    path["c2"] = { c2[0], c2[1], c2[2] };
    out << (i == 0 ? "\n" : ",\n") << "       " << path.dump();
  }
  out << (listed.empty() ? "]}" : "\n     ]}");
}
}

vtkMIMeshPathWriter::vtkMIMeshPathWriter()
  : FileName(nullptr)
  , WriteStraightPaths(1)
{
}

vtkMIMeshPathWriter::~vtkMIMeshPathWriter()
{
  this->SetFileName(nullptr);
}

void vtkMIMeshPathWriter::AddPaths(vtkMIMeshPathSet* paths)
{
  if (paths)
  {
    this->Legs.emplace_back(paths);
    this->Modified();
  }
}

void vtkMIMeshPathWriter::RemoveAllPaths()
{
  this->Legs.clear();
  this->Modified();
}

bool vtkMIMeshPathWriter::Write()
{
  this->LastError.clear();
  auto refuse = [this](const std::string& message)
  {
    this->LastError = message;
    vtkErrorMacro(<< message);
    return false;
  };
  if (!this->FileName || !*this->FileName)
  {
    return refuse("No file name given.");
  }
  const std::string fileName = this->FileName;
  if (this->Legs.empty())
  {
    return refuse(fileName + ": no path set to write");
  }
  const vtkIdType nv = this->Legs[0]->GetNumberOfBaseVertices();
  for (size_t l = 0; l < this->Legs.size(); ++l)
  {
    if (this->Legs[l]->GetNumberOfBaseVertices() != nv)
    {
      return refuse(fileName + ": leg " + std::to_string(l) + " has paths for " +
                    std::to_string(this->Legs[l]->GetNumberOfBaseVertices()) +
                    " base vertices, leg 0 for " + std::to_string(nv));
    }
    const vtkIdType bad = this->Legs[l]->GetFirstNonFiniteVertex();
    if (bad >= 0)
    {
      return refuse(fileName + ": leg " + std::to_string(l) + ": base vertex " +
                    std::to_string(bad) + " has a control offset that is not a finite number");
    }
  }
  std::ostringstream out;
  out << "{\n  \"format\": \"mimesh-paths\",\n  \"version\": 1,\n  \"base_vertices\": " << nv
      << ",\n  \"legs\": [\n";
  for (size_t l = 0; l < this->Legs.size(); ++l)
  {
    WriteLeg(out, this->Legs[l], this->VertexNames, this->WriteStraightPaths);
    out << (l + 1 < this->Legs.size() ? ",\n" : "\n");
  }
  out << "  ]\n}\n";
  std::string error;
  if (!vtkMIMeshAtomicFile::WriteText(fileName, out.str(), &error))
  {
    return refuse(error);
  }
  return true;
}

void vtkMIMeshPathWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Legs: " << this->Legs.size() << "\n";
  os << indent << "WriteStraightPaths: " << this->WriteStraightPaths << "\n";
}
