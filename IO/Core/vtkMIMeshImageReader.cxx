#include "vtkMIMeshImageReader.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshImageFiles.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <vector>

#include <sys/stat.h>

vtkStandardNewMacro(vtkMIMeshImageReader);

namespace
{
// Empty if the file exists, else why not.
std::string CheckExists(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    return "No file name given.";
  }
  struct stat st;
  return stat(fileName, &st) == 0 ? "" : std::string(fileName) + ": no such file";
}

// The refusal of an image with `channels` channels, or empty for 3.
std::string CheckChannels(const char* fileName, int channels)
{
  return channels == 3
           ? ""
           : std::string(fileName) + ": the image has " + std::to_string(channels) +
               (channels == 1 ? " channel" : " channels") + ", a normal map has 3 (RGB)";
}
}

vtkMIMeshImageReader::vtkMIMeshImageReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkMIMeshImageReader::~vtkMIMeshImageReader()
{
  this->SetFileName(nullptr);
}

int vtkMIMeshImageReader::RequestInformation(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  int width = 1, height = 1, channels = 0;
  std::string why;
  if (!CheckExists(this->FileName).empty() ||
      !vtkMIMeshImageFiles::Inspect(this->FileName, width, height, channels, why) ||
      !CheckChannels(this->FileName, channels).empty())
  {
    width = height = 1; // RequestData refuses
  }
  const int extent[6] = { 0, width - 1, 0, height - 1, 0, 0 };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

int vtkMIMeshImageReader::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->LastError.clear();
  this->Format.clear();
  this->Compression.clear();
  std::string error = CheckExists(this->FileName);
  if (!error.empty())
  {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, error);
  }
  int width = 0, height = 0, channels = 0;
  std::vector<unsigned char> rgb;
  std::string why;
  if (!vtkMIMeshImageFiles::Read(
        this->FileName, width, height, channels, rgb, this->Format, this->Compression, why))
  {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output,
      std::string(this->FileName) + ": cannot read the image (" + why + ")");
  }
  error = CheckChannels(this->FileName, channels);
  if (!error.empty())
  {
    this->Format.clear();
    this->Compression.clear();
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, error);
  }
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetName(vtkMIMeshArrayNames::NormalMap());
  pixels->SetNumberOfComponents(3);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  std::copy(rgb.begin(), rgb.end(), pixels->GetPointer(0));
  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->GetPointData()->SetScalars(pixels);
  return 1;
}

void vtkMIMeshImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
