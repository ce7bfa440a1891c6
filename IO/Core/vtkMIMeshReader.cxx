#include "vtkMIMeshReader.h"

#include <sys/stat.h>

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshMeshParsing.h"
#include "vtkMIMeshMessage.h"
#include "vtkMIMeshOBJParser.h"
#include "vtkMIMeshOFFReader.h"
#include "vtkMIMeshPLYParser.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMIMeshVTPCheck.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataReader.h"
#include <vtksys/SystemTools.hxx>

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

// The whole file, read once for our own parsers; false when it cannot be read.
bool ReadWholeFile(const std::string& fileName, std::string& bytes)
{
  std::ifstream in(fileName, std::ios::binary);
  std::error_code error;
  const auto size = std::filesystem::file_size(fileName, error);
  if (!in || error)
  {
    return false;
  }
  bytes.resize(static_cast<size_t>(size));
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  bytes.resize(static_cast<size_t>(in.gcount()));
  return !in.bad();
}

// Runs `use` on the file's bytes. Empty, or the defect `use` threw.
template <typename Use>
std::string OnFileBytes(const std::string& fileName, Use use)
{
  std::string bytes;
  if (!ReadWholeFile(fileName, bytes))
  {
    return "cannot read the file";
  }
  try
  {
    use(bytes);
  }
  catch (const vtkMIMeshMeshParsing::FormatError& e)
  {
    return e.what();
  }
  catch (const std::bad_alloc&)
  {
    return "not enough memory to read the file";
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

// VTK 9.1's STL reader takes a binary file's triangle count from its header and allocates for
// it before reading (a header of a few bytes claiming 400 million triangles took gigabytes):
// the count is bounded by the file's size first, 50 bytes a triangle after the 84-byte header.
// Binary as the reader decides (vtkSTLReader::GetSTLFileType: DetectFileType, anything but
// text). Empty, or the defect.
std::string CheckBinarySTL(const std::string& fileName)
{
  if (vtksys::SystemTools::DetectFileType(fileName.c_str()) == vtksys::SystemTools::FileTypeText)
  {
    return {};
  }
  std::ifstream in(fileName, std::ios::binary);
  unsigned char header[84];
  std::error_code ec;
  const auto size = std::filesystem::file_size(fileName, ec);
  if (ec || !in.read(reinterpret_cast<char*>(header), sizeof(header)))
  {
    return {}; // shorter than a header: the reader's own refusal
  }
  const std::uint32_t count =
    static_cast<std::uint32_t>(header[80]) | static_cast<std::uint32_t>(header[81]) << 8 |
    static_cast<std::uint32_t>(header[82]) << 16 |
    static_cast<std::uint32_t>(header[83]) << 24; // little-endian, as the format stores it
  if (count > (size - 84) / 50)
  {
    return "the binary STL header's " + std::to_string(count) +
           " triangles are impossible for a file of " + std::to_string(size) + " bytes";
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
// OFF (our own reader), STL and VTP (VTK's) as an algorithm whose error is collected. Empty,
// or the defect.
std::string RunVTKReader(
  const std::string& fileName, const std::string& ext, vtkSmartPointer<vtkPolyData>& mesh)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == "off")
  {
    auto r = vtkSmartPointer<vtkMIMeshOFFReader>::New();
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
  if (!innerError.empty())
  {
    return innerError;
  }
  mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  return {};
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
void vtkMIMeshReader::SetPreloaded(
  vtkPolyData* mesh, const std::string& fileName, const std::string& stamp)
{
  const std::string file = mesh ? fileName : std::string(), at = mesh ? stamp : std::string();
  // The same unchanged file read again elsewhere gives the same mesh: no new execution.
  const bool same = (mesh != nullptr) == (this->Preloaded != nullptr) &&
                    file == this->PreloadedFile && at == this->PreloadedStamp;
  this->Preloaded = mesh;
  this->PreloadedFile = file;
  this->PreloadedStamp = at;
  if (!same)
  {
    this->Modified();
  }
}

std::string vtkMIMeshReader::Stamp(const std::string& fileName)
{
  struct stat st;
  if (stat(fileName.c_str(), &st) != 0)
  {
    return {};
  }
  return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino) + ":" +
         std::to_string(st.st_size) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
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
  if (this->Preloaded && fileName == this->PreloadedFile && !this->PreloadedStamp.empty() &&
      Stamp(fileName) == this->PreloadedStamp)
  {
    output->ShallowCopy(this->Preloaded);
    return 1;
  }
  vtkSmartPointer<vtkPolyData> mesh;
  std::string defect;
  if (ext == "obj" || ext == "ply")
  {
    // Our own parsers: VTK 9.1's OBJ and PLY readers crash on malformed files.
    defect = OnFileBytes(fileName,
      [&](const std::string& bytes) {
        mesh = ext == "obj" ? vtkMIMeshOBJParser::Parse(bytes) : vtkMIMeshPLYParser::Parse(bytes);
      });
  }
  else if (ext == "vtp")
  {
    // What vtkXMLPolyDataReader will allocate, bounded by the file's size first.
    defect = OnFileBytes(fileName, vtkMIMeshVTPCheck::Check);
  }
  else if (ext == "stl")
  {
    defect = CheckBinarySTL(fileName);
  }
  if (defect.empty())
  {
    defect = mesh ? "" : RunVTKReader(fileName, ext, mesh);
  }
  if (!defect.empty())
  {
    // vtkMIMeshOFFReader's messages already start with the file name.
    return fail(defect.rfind(fileName, 0) == 0 ? defect : fileName + ": " + defect);
  }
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
