#include "vtkMIMeshReader.h"

#include "vtkAlgorithm.h"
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

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPoints.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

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

// A file a reader can take: a regular file (through symlinks). Empty, or the defect.
std::string NotARegularFile(const std::string& fileName)
{
  std::error_code error;
  const auto status = std::filesystem::status(fileName, error);
  if (error || status.type() == std::filesystem::file_type::not_found)
  {
    return "cannot open the file";
  }
  if (status.type() == std::filesystem::file_type::directory)
  {
    return "is a directory, not a mesh file";
  }
  if (status.type() != std::filesystem::file_type::regular)
  {
    return "is not a regular file (a pipe, a socket or a device): give a mesh file";
  }
  return {};
}

// The PLY header's element counts against the file's size, before VTK's PLY reader allocates
// for them: every element takes at least its properties' bytes (binary: the scalars' sizes and
// each list's count; ASCII: two characters per value). Empty, or the defect.
std::string CheckPLYHeader(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  std::error_code error;
  const auto size = static_cast<double>(std::filesystem::file_size(fileName, error));
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0)
  {
    return "not a PLY file: the first line is not 'ply'";
  }
  bool ascii = true;
  struct Element
  {
    std::string Name;
    double Count = 0;
    double MinimumBytes = 0;
  };
  std::vector<Element> elements;
  const auto scalarBytes = [](const std::string& type) -> int
  {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
      return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
      return 2;
    if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
        type == "float32")
      return 4;
    if (type == "double" || type == "float64")
      return 8;
    return 0;
  };
  // The header is text lines up to end_header; 1 MB of it is more than any real file has.
  for (std::streamoff read = 0; std::getline(in, line); read += line.size() + 1)
  {
    if (read > (1 << 20))
    {
      return "the PLY header has no end_header in its first megabyte";
    }
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header")
    {
      double least = static_cast<double>(in.tellg());
      for (const Element& e : elements)
      {
        least += e.Count * e.MinimumBytes;
        if (least > size)
        {
          return "the PLY header's " + std::to_string(static_cast<long long>(e.Count)) + " " +
                 e.Name + " elements are impossible for a file of " +
                 std::to_string(static_cast<long long>(size)) + " bytes";
        }
      }
      return {};
    }
    if (keyword == "format")
    {
      std::string format;
      words >> format;
      ascii = format == "ascii";
      if (!ascii && format != "binary_little_endian" && format != "binary_big_endian")
      {
        return "the PLY format '" + format +
               "' is not ascii, binary_little_endian or binary_big_endian";
      }
    }
    else if (keyword == "element")
    {
      Element e;
      words >> e.Name >> e.Count;
      if (!words || !(e.Count >= 0) || e.Count != std::floor(e.Count))
      {
        return "the PLY header line '" + line + "' has no element count";
      }
      elements.push_back(e);
    }
    else if (keyword == "property" && !elements.empty())
    {
      std::string type;
      words >> type;
      if (type == "list")
      {
        words >> type; // the count's type: a list has at least its count
      }
      const int bytes = scalarBytes(type);
      if (bytes == 0)
      {
        return "the PLY header line '" + line + "' has an unknown property type '" + type + "'";
      }
      elements.back().MinimumBytes += ascii ? 2 : bytes;
    }
  }
  return "the PLY header has no end_header";
}

// The coordinates of an OBJ's vertex lines ("v x y z"), which vtkOBJReader reads as 0 where
// they are no numbers ("nan", "inf", "x"). Empty, or the line and vertex.
std::string CheckOBJVertices(const std::string& fileName)
{
  std::ifstream in(fileName);
  std::string line;
  long long vertex = 0;
  for (long long number = 1; std::getline(in, line); ++number)
  {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t'))
    {
      continue;
    }
    const char* at = line.c_str() + 1;
    for (int i = 0; i < 3; ++i)
    {
      char* end = nullptr;
      const double x = std::strtod(at, &end);
      if (end == at || !std::isfinite(x))
      {
        return "line " + std::to_string(number) + ": vertex " + std::to_string(vertex) +
               " needs three finite coordinates";
      }
      at = end;
    }
    ++vertex;
  }
  return {};
}

// The one gate every mesh passes, whatever reader read it: finite coordinates, and every cell's
// vertex ids in range. Empty, or the element and its defect.
std::string CheckMesh(vtkPolyData* mesh)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return "vertex " + std::to_string(i) + " needs three finite coordinates";
    }
  }
  struct Kind
  {
    vtkCellArray* Cells;
    const char* Name;
  };
  for (const Kind& kind : { Kind{ mesh->GetPolys(), "face" }, Kind{ mesh->GetStrips(), "strip" },
         Kind{ mesh->GetLines(), "line" }, Kind{ mesh->GetVerts(), "vertex cell" } })
  {
    if (!kind.Cells)
    {
      continue;
    }
    auto cells = vtk::TakeSmartPointer(kind.Cells->NewIterator());
    vtkIdType c = 0;
    for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell(), ++c)
    {
      vtkIdType size;
      const vtkIdType* ids;
      cells->GetCurrentCell(size, ids);
      for (vtkIdType j = 0; j < size; ++j)
      {
        if (ids[j] < 0 || ids[j] >= n)
        {
          return std::string(kind.Name) + " " + std::to_string(c) + " refers to vertex " +
                 std::to_string(ids[j]) + ", but the file has " + std::to_string(n) + " vertices";
        }
      }
    }
  }
  return {};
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
  auto fail = [&](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  if (!this->FileName || !*this->FileName)
  {
    return fail("No file name given.");
  }
  const std::string fileName = this->FileName;
  const std::string ext = Extension(fileName);
  if (!CanReadFile(fileName))
  {
    return fail(
      fileName + ": unknown mesh format '" + ext + "', expected .off, .obj, .ply, .stl or .vtp");
  }
  if (const std::string defect = NotARegularFile(fileName); !defect.empty())
  {
    return fail(fileName + ": " + defect);
  }
  if (!std::ifstream(fileName).good())
  {
    return fail(fileName + ": cannot open the file");
  }
  if (ext == "ply" || ext == "obj")
  {
    if (const std::string defect =
          ext == "ply" ? CheckPLYHeader(fileName) : CheckOBJVertices(fileName);
        !defect.empty())
    {
      return fail(fileName + ": " + defect);
    }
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
  if (const std::string defect = CheckMesh(mesh); !defect.empty())
  {
    return fail(fileName + ": " + defect);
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
