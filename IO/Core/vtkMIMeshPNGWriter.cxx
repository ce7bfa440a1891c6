#include "vtkMIMeshPNGWriter.h"

#include "vtkImageData.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkMIMeshImageFiles.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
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
  int dims[3];
  image->GetDimensions(dims);
  const std::string temporary = vtkMIMeshAtomicFile::TemporaryName(path);
  std::string why;
  const bool written = vtkMIMeshImageFiles::Write("png", temporary, pixels->GetPointer(0), dims[0],
    dims[1], pixels->GetNumberOfComponents(), 8, why);
  if (!written && !vtkMIMeshImageFiles::IsLoaded())
  {
    this->Refuse(path + ": " + why); // OpenImageIO could not be loaded: say why
    return;
  }
  this->CommitFile(written, temporary); // "FILE: cannot write the file" when not written
}
