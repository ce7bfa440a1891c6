#include "vtkMIMeshImageReader.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <OpenImageIO/imageio.h>

#include <sys/stat.h>

vtkStandardNewMacro(vtkMIMeshImageReader);

namespace
{
// The file's image, opened, or null with `error` set.
std::unique_ptr<OIIO::ImageInput> Open(const char* fileName, std::string& error)
{
  if (!fileName || !*fileName)
  {
    error = "No file name given.";
    return nullptr;
  }
  struct stat st;
  if (stat(fileName, &st) != 0)
  {
    error = std::string(fileName) + ": no such file";
    return nullptr;
  }
  auto in = OIIO::ImageInput::open(fileName);
  if (!in)
  {
    error = std::string(fileName) + ": cannot read the image (" + OIIO::geterror() + ")";
    return nullptr;
  }
  const int channels = in->spec().nchannels;
  if (channels != 3)
  {
    error = std::string(fileName) + ": the image has " + std::to_string(channels) +
            (channels == 1 ? " channel" : " channels") + ", a normal map has 3 (RGB)";
    return nullptr;
  }
  return in;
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
  std::string error;
  auto in = Open(this->FileName, error);
  const int width = in ? in->spec().width : 1, height = in ? in->spec().height : 1;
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
  std::string error;
  auto in = Open(this->FileName, error);
  if (!in)
  {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, error);
  }
  const OIIO::ImageSpec& spec = in->spec();
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetName(vtkMIMeshArrayNames::NormalMap());
  pixels->SetNumberOfComponents(3);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(spec.width) * spec.height);
  // The file's top row is VTK's last: read into the rows last to first.
  const OIIO::stride_t row = 3 * static_cast<OIIO::stride_t>(spec.width);
  unsigned char* last = pixels->GetPointer(0) + row * (spec.height - 1);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, last, OIIO::AutoStride, -row))
  {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output,
      std::string(this->FileName) + ": cannot read the image (" + in->geterror() + ")");
  }
  this->Format = in->format_name();
  this->Compression = spec.get_string_attribute("compression");
  in->close();
  output->SetExtent(0, spec.width - 1, 0, spec.height - 1, 0, 0);
  output->GetPointData()->SetScalars(pixels);
  return 1;
}

void vtkMIMeshImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
