#include "vtkMIMeshImageWriter.h"

#include "vtkImageData.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>

vtkStandardNewMacro(vtkMIMeshImageWriter);

vtkMIMeshImageWriter::vtkMIMeshImageWriter()
  : vtkMIMeshFileWriter("vtkImageData", "image")
{
}

void vtkMIMeshImageWriter::SetBitsPerChannel(int bits)
{
  bits = bits > 12 ? 16 : 8;
  if (bits != this->BitsPerChannel)
  {
    this->BitsPerChannel = bits;
    this->Modified();
  }
}

std::string vtkMIMeshImageWriter::FormatOf(const std::string& fileName)
{
  const size_t dot = fileName.find_last_of('.');
  std::string extension = dot == std::string::npos ? "" : fileName.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == "png" || extension == "tga" || extension == "exr" ? extension : "";
}

void vtkMIMeshImageWriter::WriteData()
{
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputToWrite());
  if (!image)
  {
    return;
  }
  const std::string path = this->FileName;
  const std::string format = FormatOf(path);
  if (format.empty())
  {
    this->Refuse(path + ": not an image file name this writer knows (.png, .tga or .exr)");
    return;
  }
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  int dims[3];
  image->GetDimensions(dims);
  if (!pixels || pixels->GetNumberOfComponents() != 3 || dims[2] != 1)
  {
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    this->Refuse(path + ": the image is not 8-bit RGB (" +
                 (scalars ? std::to_string(scalars->GetNumberOfComponents()) + " components of " +
                              scalars->GetDataTypeAsString()
                          : std::string("no scalars")) +
                 ")");
    return;
  }

  // OpenImageIO picks the format from the real name; the data goes to the temporary one.
  using OIIO::TypeDesc;
  auto out = OIIO::ImageOutput::create(path);
  if (!out)
  {
    this->Refuse(path + ": OpenImageIO cannot write it (" + OIIO::geterror() + ")");
    return;
  }
  TypeDesc type = TypeDesc::UINT8;
  OIIO::ImageSpec spec(dims[0], dims[1], 3, type);
  if (format == "png" && this->BitsPerChannel == 16)
  {
    spec.set_format(TypeDesc::UINT16);
  }
  else if (format == "tga")
  {
    spec.attribute("compression", "rle");
  }
  else if (format == "exr")
  {
    spec.set_format(TypeDesc::HALF);
    spec.attribute("compression", "zip");
  }
  const std::string temporary = vtkMIMeshAtomicFile::TemporaryName(path);
  // VTK's row 0 is the bottom one, the file's the top one: the rows go last to first.
  const OIIO::stride_t row = 3 * static_cast<OIIO::stride_t>(dims[0]);
  const unsigned char* last = pixels->GetPointer(0) + row * (dims[1] - 1);
  const bool written = out->open(temporary, spec) &&
                       out->write_image(TypeDesc::UINT8, last, OIIO::AutoStride, -row) &&
                       out->close();
  const std::string why = written ? "" : out->geterror();
  out.reset();
  if (!written)
  {
    vtkMIMeshAtomicFile::Discard(temporary);
    this->Refuse(path + ": cannot write the file (" + why + ")");
    return;
  }
  this->CommitFile(true, temporary);
}

void vtkMIMeshImageWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BitsPerChannel: " << this->BitsPerChannel << "\n";
}
