#include "vtkMIMeshPNGWriter.h"

#include "vtkImageData.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"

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
  const std::string temporary = vtkMIMeshAtomicFile::TemporaryName(this->FileName);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(temporary.c_str());
  Silence(writer);
  writer->Write();
  this->CommitFile(writer->GetErrorCode() == 0, temporary);
}
