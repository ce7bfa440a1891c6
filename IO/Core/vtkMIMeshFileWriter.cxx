#include "vtkMIMeshFileWriter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshImageFiles.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <unistd.h>

vtkMIMeshFileWriter::vtkMIMeshFileWriter(const char* dataType, const char* noun)
  : FileName(nullptr)
  , DataType(dataType)
  , Noun(noun)
{
}

vtkMIMeshFileWriter::~vtkMIMeshFileWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMIMeshFileWriter::Write()
{
  this->LastError.clear();
  if (!this->FileName || !*this->FileName)
  {
    return this->Refuse("No file name given.");
  }
  if (this->GetNumberOfInputConnections(0) == 0)
  {
    return this->Refuse(std::string(this->FileName) + ": no " + this->Noun + " to write");
  }
  this->InputChecked = false;
  this->Superclass::Write(); // always writes: it marks this writer modified
  if (!this->InputChecked)
  {
    // WriteData never ran: the pipeline above failed.
    this->RefuseMissingInput();
  }
  return this->LastError.empty() ? 1 : 0;
}

int vtkMIMeshFileWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), this->DataType.c_str());
  return 1;
}

vtkDataObject* vtkMIMeshFileWriter::GetInputObjectToWrite()
{
  this->InputChecked = true;
  return this->GetInput();
}

vtkDataSet* vtkMIMeshFileWriter::GetInputToWrite()
{
  vtkDataSet* input = vtkDataSet::SafeDownCast(this->GetInputObjectToWrite());
  if (!input || input->GetNumberOfPoints() == 0)
  {
    this->RefuseMissingInput();
    return nullptr;
  }
  auto* mesh = vtkPolyData::SafeDownCast(input);
  const std::string badIds = mesh ? vtkMIMeshCheck::CheckPointIds(mesh, "the mesh") : std::string();
  if (!badIds.empty())
  {
    this->Refuse(std::string(this->FileName) + ": " + badIds);
    return nullptr;
  }
  return input;
}

void vtkMIMeshFileWriter::RefuseMissingInput()
{
  this->Refuse(
    std::string(this->FileName) + ": no " + this->Noun + " to write (the pipeline above failed)");
}

void vtkMIMeshFileWriter::Silence(vtkObject* formatWriter)
{
  vtkNew<vtkCallbackCommand> quiet;
  formatWriter->AddObserver(vtkCommand::ErrorEvent, quiet);
}

namespace
{
// Why a file cannot be made at `path` as far as its directory tells: missing, not a directory,
// not writable; empty when the directory is fine.
std::string DirectoryProblem(const std::string& path)
{
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::filesystem::path directory = parent.empty() ? "." : parent;
  std::error_code ec;
  if (!std::filesystem::exists(directory, ec))
  {
    return "the directory " + directory.string() + " does not exist";
  }
  if (!std::filesystem::is_directory(directory, ec))
  {
    return directory.string() + " is not a directory";
  }
  if (::access(directory.c_str(), W_OK) != 0)
  {
    return "the directory " + directory.string() + ": " + std::strerror(errno);
  }
  return "";
}
}

bool vtkMIMeshFileWriter::CommitFile(
  bool written, const std::string& temporary, const std::string& why)
{
  const std::string path = this->FileName;
  if (!written)
  {
    vtkMIMeshAtomicFile::Discard(temporary);
    const std::string directory = DirectoryProblem(path);
    const std::string reason = !directory.empty() ? directory : why;
    this->Refuse(path + ": cannot write the file" + (reason.empty() ? "" : " (" + reason + ")"));
    return false;
  }
  std::string error;
  if (!vtkMIMeshAtomicFile::Commit(temporary, path, &error))
  {
    this->Refuse(error);
    return false;
  }
  return true;
}

int vtkMIMeshFileWriter::Refuse(const std::string& message)
{
  return vtkMIMeshRefusal::Refuse(this, this->LastError, message);
}

vtkUnsignedCharArray* vtkMIMeshFileWriter::GetPixelsToWrite(
  vtkImageData* image, int fewest, int most, const std::string& what)
{
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int channels = pixels ? pixels->GetNumberOfComponents() : 0;
  if (pixels && channels >= fewest && channels <= most && image->GetDimensions()[2] == 1)
  {
    return pixels;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  this->Refuse(std::string(this->FileName) + ": the image is not 8-bit " + what + " (" +
               (scalars ? std::to_string(scalars->GetNumberOfComponents()) + " components of " +
                            scalars->GetDataTypeAsString()
                        : std::string("no scalars")) +
               ")");
  return nullptr;
}

//------------------------------------------------------------------------------
void vtkMIMeshFileWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}

bool vtkMIMeshFileWriter::WriteImageToTemporary(vtkImageData* image, vtkUnsignedCharArray* pixels,
  const std::string& format, int bits, std::string& temporary, std::string& why)
{
  int dims[3];
  image->GetDimensions(dims);
  temporary = vtkMIMeshAtomicFile::TemporaryName(this->FileName);
  return vtkMIMeshImageFiles::Write(format, temporary, pixels->GetPointer(0), dims[0], dims[1],
    pixels->GetNumberOfComponents(), bits, why);
}
