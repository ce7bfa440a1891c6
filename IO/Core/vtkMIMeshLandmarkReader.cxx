#include "vtkMIMeshLandmarkReader.h"

#include "vtkIdTypeArray.h"
#include "vtkMIMeshJSONSupport.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"

#include <filesystem>
#include <map>

vtkStandardNewMacro(vtkMIMeshLandmarkReader);

namespace
{
using json = nlohmann::json;
using LandmarkError = vtkMIMeshJSONSupport::Error;
}

vtkMIMeshLandmarkReader::vtkMIMeshLandmarkReader()
  : FileName(nullptr)
  , Ids(vtkSmartPointer<vtkIdTypeArray>::New())
  , Names(vtkSmartPointer<vtkStringArray>::New())
{
}

vtkMIMeshLandmarkReader::~vtkMIMeshLandmarkReader()
{
  this->SetFileName(nullptr);
}

vtkIdTypeArray* vtkMIMeshLandmarkReader::GetIds()
{
  return this->Ids;
}

vtkStringArray* vtkMIMeshLandmarkReader::GetNames()
{
  return this->Names;
}

bool vtkMIMeshLandmarkReader::Read()
{
  this->LastError.clear();
  this->Ids = vtkSmartPointer<vtkIdTypeArray>::New();
  this->Names = vtkSmartPointer<vtkStringArray>::New();
  this->Inputs.clear();
  const std::string fileName = this->FileName ? this->FileName : "";
  try
  {
    if (fileName.empty())
    {
      throw LandmarkError("no file name given");
    }
    const json doc = vtkMIMeshJSONSupport::Parse(fileName);
    vtkMIMeshJSONSupport::CheckFormat(
      doc, "mimesh-landmarks", "a landmark file", "'inputs' and 'landmarks'");
    const json& inputs = vtkMIMeshJSONSupport::Member(doc, "inputs", "the file");
    if (!inputs.is_array() || inputs.size() < 2)
    {
      throw LandmarkError("'inputs' must list at least 2 mesh files (the method morphs K >= 2)");
    }
    for (size_t k = 0; k < inputs.size(); ++k)
    {
      if (!inputs[k].is_string() || inputs[k].get<std::string>().empty())
      {
        throw LandmarkError("input " + std::to_string(k) + " must be a file name");
      }
      this->Inputs.push_back(inputs[k].get<std::string>());
    }
    const int K = static_cast<int>(this->Inputs.size());

    const json& landmarks = vtkMIMeshJSONSupport::Member(doc, "landmarks", "the file");
    if (!landmarks.is_array() || landmarks.size() < 4)
    {
      throw LandmarkError("'landmarks' must list at least 4 landmarks (a tetrahedron)");
    }
    this->Ids->SetNumberOfComponents(K);
    std::map<std::string, size_t> byName;
    for (size_t l = 0; l < landmarks.size(); ++l)
    {
      std::string where = "landmark " + std::to_string(l);
      const json& entry = landmarks[l];
      if (!entry.is_object())
      {
        throw LandmarkError(where + " must be an object with 'name' and 'ids'");
      }
      for (const auto& item : entry.items())
      {
        if (item.key() != "name" && item.key() != "ids" && item.key() != "how")
        {
          throw LandmarkError(
            where + ": unknown key '" + item.key() + "' (expected 'name', 'ids', 'how')");
        }
      }
      const json& name = vtkMIMeshJSONSupport::Member(entry, "name", where);
      if (!name.is_string() || name.get<std::string>().empty())
      {
        throw LandmarkError(where + ": 'name' must be a non-empty string");
      }
      const auto [it, fresh] = byName.emplace(name.get<std::string>(), l);
      if (!fresh)
      {
        throw LandmarkError("landmarks " + std::to_string(it->second) + " and " +
                            std::to_string(l) + " are both named '" + name.get<std::string>() +
                            "'");
      }
      where += " (" + name.get<std::string>() + ")";
      const auto how = entry.find("how");
      if (how != entry.end() && !how->is_string())
      {
        throw LandmarkError(where + ": 'how' must be a string");
      }
      const json& ids = vtkMIMeshJSONSupport::Member(entry, "ids", where);
      if (!ids.is_array() || static_cast<int>(ids.size()) != K)
      {
        throw LandmarkError(where + " has " +
                            (ids.is_array() ? std::to_string(ids.size()) : "no list of") +
                            " ids, but there are " + std::to_string(K) + " inputs");
      }
      std::vector<vtkIdType> tuple(K);
      for (int k = 0; k < K; ++k)
      {
        tuple[k] =
          vtkMIMeshJSONSupport::ToId(ids[k], where + ": the id on input " + std::to_string(k));
        if (tuple[k] < 0)
        {
          throw LandmarkError(where + ": the id on input " + std::to_string(k) + " is negative (" +
                              std::to_string(tuple[k]) + ")");
        }
      }
      this->Ids->InsertNextTypedTuple(tuple.data());
      this->Names->InsertNextValue(name.get<std::string>());
    }
  }
  catch (const LandmarkError& e)
  {
    this->LastError = fileName + ": " + e.what();
    this->Ids = vtkSmartPointer<vtkIdTypeArray>::New();
    this->Names = vtkSmartPointer<vtkStringArray>::New();
    this->Inputs.clear();
    vtkErrorMacro(<< this->LastError);
    return false;
  }
  return true;
}

std::string vtkMIMeshLandmarkReader::CheckInputs(const std::vector<std::string>& files) const
{
  const std::string fileName = this->FileName ? this->FileName : "";
  if (files.size() != this->Inputs.size())
  {
    return fileName + ": the landmarks are for " + std::to_string(this->Inputs.size()) +
           " inputs, but " + std::to_string(files.size()) + " meshes were given";
  }
  for (size_t k = 0; k < files.size(); ++k)
  {
    namespace fs = std::filesystem;
    if (fs::path(files[k]).filename() != fs::path(this->Inputs[k]).filename())
    {
      return fileName + ": input " + std::to_string(k) + " of the landmarks is " + this->Inputs[k] +
             ", but the mesh given is " + files[k];
    }
  }
  return "";
}
