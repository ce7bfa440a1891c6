#include "vtkMIMeshImageWriter.h"

#include "vtkImageData.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkObjectFactory.h"
#include "vtkUnsignedCharArray.h"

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
  vtkUnsignedCharArray* pixels = this->GetPixelsToWrite(image, 3, 3, "RGB");
  if (!pixels)
  {
    return;
  }
  std::string temporary, why;
  if (!this->WriteImageToTemporary(image, pixels, format, this->BitsPerChannel, temporary, why))
  {
    vtkMIMeshAtomicFile::Discard(temporary);
    this->Refuse(path + ": " + why);
    return;
  }
  this->CommitFile(true, temporary);
}

void vtkMIMeshImageWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BitsPerChannel: " << this->BitsPerChannel << "\n";
}
