#include "vtkMIMeshPathReader.h"

#include "vtkMIMeshJSONSupport.h"
#include "vtkMIMeshPathSet.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>
#include <set>

vtkStandardNewMacro(vtkMIMeshPathReader);

namespace
{
using json = nlohmann::json;
using PathError = vtkMIMeshJSONSupport::Error;
using vtkMIMeshJSONSupport::Member;
using vtkMIMeshJSONSupport::ToId;

// An offset: 3 finite numbers.
void ReadOffset(const json& path, const char* key, const std::string& where, double out[3])
{
  const json& value = Member(path, key, where);
  const bool numbers =
    value.is_array() && value.size() == 3 &&
    std::all_of(value.begin(), value.end(), [](const json& x) { return x.is_number(); });
  for (int j = 0; numbers && j < 3; ++j)
  {
    out[j] = value[j].get<double>();
  }
  if (!numbers || !std::isfinite(out[0]) || !std::isfinite(out[1]) || !std::isfinite(out[2]))
  {
    throw PathError(where + ": '" + key + "' must be 3 finite numbers, found " + value.dump());
  }
}

// A leg's target: an input of the MIMesh (below `inputs` when that is not 0).
int ReadTarget(const json& leg, const char* key, const std::string& where, int inputs)
{
  const vtkIdType k = ToId(Member(leg, key, where), where + ": '" + key + "'");
  if (k < 0 && inputs == 0)
  {
    throw PathError(
      where + ": '" + key + "' must be a target index >= 0, found " + std::to_string(k));
  }
  if (k < 0 || (inputs > 0 && k >= inputs))
  {
    throw PathError(where + ": '" + key + "' is target " + std::to_string(k) +
                    ", which does not exist: the MIMesh has " + std::to_string(inputs) +
                    " inputs (0.." + std::to_string(inputs - 1) + ")");
  }
  return static_cast<int>(k);
}

// A path's optional name: a string, and the name the MIMesh gives its base vertex `v` if it
// gives one (`names`: one per base vertex, or none).
void CheckName(
  const json& path, vtkIdType v, const std::vector<std::string>& names, const std::string& where)
{
  if (!path.contains("name"))
  {
    return;
  }
  const json& name = path["name"];
  if (!name.is_string())
  {
    throw PathError(where + ": 'name' must be a string, found " + name.dump());
  }
  const std::string expected =
    v < static_cast<vtkIdType>(names.size()) ? names[static_cast<size_t>(v)] : std::string();
  if (!expected.empty() && name.get<std::string>() != expected)
  {
    throw PathError(where + ": base vertex " + std::to_string(v) + " is '" +
                    name.get<std::string>() + "' in the path file but '" + expected +
                    "' in the MIMesh (a path file of another base mesh)");
  }
}

vtkSmartPointer<vtkMIMeshPathSet> ReadLeg(
  const json& leg, size_t l, vtkIdType nv, int inputs, const std::vector<std::string>& names)
{
  const std::string where = "leg " + std::to_string(l);
  if (!leg.is_object())
  {
    throw PathError(where + " must be an object with 'from', 'to' and 'paths'");
  }
  auto paths = vtkSmartPointer<vtkMIMeshPathSet>::New();
  paths->SetNumberOfBaseVertices(nv);
  paths->SetFrom(ReadTarget(leg, "from", where, inputs));
  paths->SetTo(ReadTarget(leg, "to", where, inputs));
  if (paths->GetFrom() == paths->GetTo())
  {
    throw PathError(where + " runs from target " + std::to_string(paths->GetFrom()) + " to itself");
  }
  const json& list = Member(leg, "paths", where);
  if (!list.is_array())
  {
    throw PathError(where + ": 'paths' must be a list");
  }
  std::set<vtkIdType> seen;
  for (size_t i = 0; i < list.size(); ++i)
  {
    const std::string at = where + ", path " + std::to_string(i);
    if (!list[i].is_object())
    {
      throw PathError(at + " must be an object with 'vertex', 'c1' and 'c2'");
    }
    const vtkIdType v = ToId(Member(list[i], "vertex", at), at + ": 'vertex'");
    if (v < 0 || v >= nv)
    {
      throw PathError(at + ": base vertex " + std::to_string(v) +
                      " does not exist (the base mesh has " + std::to_string(nv) + " vertices)");
    }
    if (!seen.insert(v).second)
    {
      throw PathError(
        at + ": base vertex " + std::to_string(v) + " has a path already in this leg");
    }
    CheckName(list[i], v, names, at);
    double c1[3], c2[3];
    ReadOffset(list[i], "c1", at + " (base vertex " + std::to_string(v) + ")", c1);
    ReadOffset(list[i], "c2", at + " (base vertex " + std::to_string(v) + ")", c2);
    paths->SetControlOffsets(v, c1, c2);
  }
  return paths;
}
}

vtkMIMeshPathReader::vtkMIMeshPathReader()
  : FileName(nullptr)
  , NumberOfBaseVertices(0)
  , NumberOfInputs(0)
{
}

vtkMIMeshPathReader::~vtkMIMeshPathReader()
{
  this->SetFileName(nullptr);
}

bool vtkMIMeshPathReader::Read()
{
  this->LastError.clear();
  this->Legs.clear();
  const std::string fileName = this->FileName ? this->FileName : "";
  try
  {
    if (fileName.empty())
    {
      throw PathError("no file name given");
    }
    const json doc = vtkMIMeshJSONSupport::Parse(fileName);
    vtkMIMeshJSONSupport::CheckFormat(
      doc, "mimesh-paths", "a path file", "'base_vertices' and 'legs'");
    const vtkIdType nv = ToId(Member(doc, "base_vertices", "the file"), "'base_vertices'");
    if (nv < 1)
    {
      throw PathError("'base_vertices' must be a positive count, found " + std::to_string(nv));
    }
    if (this->NumberOfBaseVertices > 0 && nv != this->NumberOfBaseVertices)
    {
      throw PathError("the paths are for a base mesh of " + std::to_string(nv) +
                      " vertices, the MIMesh's has " + std::to_string(this->NumberOfBaseVertices) +
                      " (a path file of another base mesh)");
    }
    const json& legs = Member(doc, "legs", "the file");
    if (!legs.is_array() || legs.empty())
    {
      throw PathError("'legs' must list at least one leg");
    }
    for (size_t l = 0; l < legs.size(); ++l)
    {
      auto paths = ReadLeg(legs[l], l, nv, this->NumberOfInputs, this->VertexNames);
      for (size_t m = 0; m < l; ++m)
      {
        if (this->Legs[m]->GetFrom() == paths->GetFrom() &&
            this->Legs[m]->GetTo() == paths->GetTo())
        {
          throw PathError("legs " + std::to_string(m) + " and " + std::to_string(l) +
                          " both run from target " + std::to_string(paths->GetFrom()) + " to " +
                          std::to_string(paths->GetTo()));
        }
      }
      this->Legs.push_back(paths);
    }
  }
  catch (const PathError& e)
  {
    this->Legs.clear();
    this->LastError =
      (fileName.empty() ? std::string("the path reader") : fileName) + ": " + e.what();
    vtkErrorMacro(<< this->LastError);
    return false;
  }
  return true;
}

vtkMIMeshPathSet* vtkMIMeshPathReader::GetPaths(int leg) const
{
  return leg >= 0 && leg < this->GetNumberOfLegs() ? this->Legs[leg].Get() : nullptr;
}

vtkMIMeshPathSet* vtkMIMeshPathReader::FindPaths(int from, int to) const
{
  for (const auto& paths : this->Legs)
  {
    if (paths->GetFrom() == from && paths->GetTo() == to)
    {
      return paths;
    }
  }
  return nullptr;
}

void vtkMIMeshPathReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfBaseVertices: " << this->NumberOfBaseVertices << "\n";
  os << indent << "NumberOfInputs: " << this->NumberOfInputs << "\n";
  os << indent << "VertexNames: " << this->VertexNames.size() << "\n";
  os << indent << "Legs: " << this->GetNumberOfLegs() << "\n";
}
