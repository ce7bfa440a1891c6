#include "vtkMIMeshReader.h"

#include "vtkCallbackCommand.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshMessage.h"
#include "vtkMIMeshOFFReader.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkAlgorithm.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>

vtkStandardNewMacro(vtkMIMeshReader);

namespace
{
std::string Extension(const std::string& fileName)
{
  const auto dot = fileName.find_last_of('.');
  const auto slash = fileName.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string ext = fileName.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Collects the error and warning texts of an inner reader instead of printing them.
void CollectMessage(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* messages = static_cast<std::string*>(clientData);
  const std::string text = vtkMIMeshMessage::Text(static_cast<const char*>(callData));
  if (!text.empty() && messages->empty())
  {
    *messages = text;
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshReader::vtkMIMeshReader()
  : FileName(nullptr)
{
  this->SetNumberOfInputPorts(0);
}

vtkMIMeshReader::~vtkMIMeshReader()
{
  this->SetFileName(nullptr);
}

bool vtkMIMeshReader::CanReadFile(const std::string& fileName)
{
  const std::string ext = Extension(fileName);
  return ext == "off" || ext == "obj" || ext == "ply" || ext == "stl" || ext == "vtp";
}

//------------------------------------------------------------------------------
int vtkMIMeshReader::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  auto fail = [&](const std::string& message) {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message);
  };
  if (!this->FileName || !*this->FileName)
  {
    return fail("No file name given.");
  }
  const std::string fileName = this->FileName;
  const std::string ext = Extension(fileName);
  if (!CanReadFile(fileName))
  {
    return fail(fileName + ": unknown mesh format '" + ext +
      "', expected .off, .obj, .ply, .stl or .vtp");
  }
  if (!std::ifstream(fileName).good())
  {
    return fail(fileName + ": cannot open the file");
  }

  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == "off")
  {
    auto r = vtkSmartPointer<vtkMIMeshOFFReader>::New();
    r->SetFileName(fileName.c_str());
    reader = r;
  }
  else if (ext == "obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(fileName.c_str());
    reader = r;
  }
  else if (ext == "ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(fileName.c_str());
    reader = r;
  }
  else if (ext == "stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(fileName.c_str());
    r->MergingOn();
    reader = r;
  }
  else
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(fileName.c_str());
    reader = r;
  }

  std::string innerError;
  vtkNew<vtkCallbackCommand> collect;
  collect->SetCallback(CollectMessage);
  collect->SetClientData(&innerError);
  reader->AddObserver(vtkCommand::ErrorEvent, collect);
  reader->Update();
  if (reader->GetExecutive() && !innerError.empty())
  {
    // vtkMIMeshOFFReader's messages already start with the file name.
    return fail(innerError.rfind(fileName, 0) == 0 ? innerError : fileName + ": " + innerError);
  }
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!mesh || mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() + mesh->GetNumberOfLines() == 0)
  {
    return fail(fileName + ": the file holds no faces");
  }

  output->ShallowCopy(mesh);
  vtkNew<vtkFieldData> fieldData; // a new one: the format reader's stays untouched
  fieldData->ShallowCopy(mesh->GetFieldData());
  vtkNew<vtkStringArray> source;
  source->SetName(vtkMIMeshArrayNames::SourceFile());
  source->InsertNextValue(fileName);
  fieldData->AddArray(source);
  output->SetFieldData(fieldData);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMIMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
