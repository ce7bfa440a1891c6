#include "vtkMIMeshPNGWriter.h"

#include "vtkImageData.h"
#include "vtkMIMeshImageFiles.h"
#include "vtkObjectFactory.h"
#include "vtkUnsignedCharArray.h"

vtkStandardNewMacro(vtkMIMeshPNGWriter);

vtkMIMeshPNGWriter::vtkMIMeshPNGWriter()
  : vtkMIMeshFileWriter("vtkImageData", "image")
{
}

void vtkMIMeshPNGWriter::WriteData()
{
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputToWrite());
  if (!image)
  {
    return;
  }
  const std::string path = this->FileName;
  vtkUnsignedCharArray* pixels = this->GetPixelsToWrite(image, 1, 4, "with 1 to 4 channels");
  if (!pixels)
  {
    return;
  }
  std::string temporary, why;
  const bool written = this->WriteImageToTemporary(image, pixels, "png", 8, temporary, why);
  if (!written && !vtkMIMeshImageFiles::IsLoaded())
  {
    this->Refuse(path + ": " + why); // OpenImageIO could not be loaded: say why
    return;
  }
  this->CommitFile(written, temporary, why); // "FILE: cannot write the file (WHY)" when not
}
