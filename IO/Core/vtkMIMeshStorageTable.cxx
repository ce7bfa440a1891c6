#include "vtkMIMeshStorageTable.h"

#include "vtkMIMeshPolyDataWriter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTypeInt64Array.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

vtkStandardNewMacro(vtkMIMeshStorageTable);

namespace
{
namespace fs = std::filesystem;

// A fresh directory under the system's temporary one, or empty.
std::string TemporaryDirectory()
{
  std::error_code ec;
  std::string pattern = (fs::temp_directory_path(ec) / "mimesh-storage-XXXXXX").string();
  if (ec || !mkdtemp(pattern.data()))
  {
    return {};
  }
  return pattern;
}

// The size of a regular file, or -1 with `error` set.
long long FileBytes(const std::string& file, std::string& error)
{
  std::error_code ec;
  const bool regular = fs::is_regular_file(file, ec);
  const auto size = regular ? fs::file_size(file, ec) : 0;
  if (!regular || ec)
  {
    error = file + ": cannot take the file's size (" +
            (ec ? ec.message() : std::string("not a regular file")) + ")";
    return -1;
  }
  return static_cast<long long>(size);
}
}

vtkMIMeshStorageTable::vtkMIMeshStorageTable()
  : Table(vtkSmartPointer<vtkTable>::New())
{
}

vtkMIMeshStorageTable::~vtkMIMeshStorageTable() = default;

void vtkMIMeshStorageTable::AddInput(const std::string& name, vtkPolyData* mesh)
{
  this->InputNames.push_back(name);
  this->Inputs.emplace_back(mesh);
}

void vtkMIMeshStorageTable::RemoveAll()
{
  this->MapFileNames.clear();
  this->InputNames.clear();
  this->Inputs.clear();
}

double vtkMIMeshStorageTable::GetRatio() const
{
  return this->InputBytes > 0 ? double(this->StoredBytes) / double(this->InputBytes) : 0.0;
}

bool vtkMIMeshStorageTable::Measure()
{
  this->LastError.clear();
  this->Table->Initialize();
  this->StoredBytes = this->InputBytes = 0;
  vtkNew<vtkStringArray> parts, files;
  vtkNew<vtkTypeInt64Array> bytes;
  parts->SetName("Part");
  files->SetName("File");
  bytes->SetName("Bytes");
  // `raised`: the stage that failed (the OBJ writer) has raised the error itself.
  auto refuse = [this](const std::string& message, bool raised = false)
  {
    this->Table->Initialize();
    this->StoredBytes = this->InputBytes = 0;
    this->LastError = message;
    if (!raised)
    {
      vtkErrorMacro(<< message);
    }
    return false;
  };
  auto row = [&](const char* part, const std::string& file, long long size)
  {
    parts->InsertNextValue(part);
    files->InsertNextValue(file);
    bytes->InsertNextValue(size);
  };

  // Step 1: the files stored.
  if (this->MIMeshFileName.empty())
  {
    return refuse("no MIMesh file to measure");
  }
  if (this->Inputs.empty())
  {
    return refuse("no input mesh to measure as OBJ");
  }
  std::string error;
  std::vector<std::string> stored{ this->MIMeshFileName };
  stored.insert(stored.end(), this->MapFileNames.begin(), this->MapFileNames.end());
  for (size_t i = 0; i < stored.size(); ++i)
  {
    const long long size = FileBytes(stored[i], error);
    if (size < 0)
    {
      return refuse(error);
    }
    row(i == 0 ? "MIMesh" : "normal map", stored[i], size);
    this->StoredBytes += size;
  }

  // Step 2: the inputs as OBJ, in a directory of their own that is removed after.
  const std::string directory = TemporaryDirectory();
  if (directory.empty())
  {
    return refuse("cannot make a temporary directory to write the inputs as OBJ");
  }
  bool raised = false;
  for (size_t k = 0; k < this->Inputs.size() && error.empty(); ++k)
  {
    const std::string obj = (fs::path(directory) / (std::to_string(k) + ".obj")).string();
    vtkNew<vtkMIMeshPolyDataWriter> writer;
    writer->SetInputData(this->Inputs[k]);
    writer->SetFileName(obj.c_str());
    if (!this->Inputs[k])
    {
      error = "input " + this->InputNames[k] + ": no mesh to write as OBJ";
      break;
    }
    if (!writer->Write())
    {
      error = writer->GetLastError();
      raised = true;
      break;
    }
    const long long size = FileBytes(obj, error);
    if (size >= 0)
    {
      row("input as OBJ", this->InputNames[k], size);
      this->InputBytes += size;
    }
  }
  std::error_code ec;
  fs::remove_all(directory, ec);
  if (!error.empty())
  {
    return refuse(error, raised);
  }

  // Step 3.
  this->Table->AddColumn(parts);
  this->Table->AddColumn(files);
  this->Table->AddColumn(bytes);
  return true;
}

void vtkMIMeshStorageTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MIMeshFileName: " << this->MIMeshFileName << "\n";
  os << indent << "Maps: " << this->MapFileNames.size() << "\n";
  os << indent << "Inputs: " << this->Inputs.size() << "\n";
}
