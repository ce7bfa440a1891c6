#include "vtkMIMeshPNGWriter.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"

vtkStandardNewMacro(vtkMIMeshPNGWriter);

vtkMIMeshPNGWriter::vtkMIMeshPNGWriter()
  : vtkMIMeshFileWriter("image")
{
}

int vtkMIMeshPNGWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkMIMeshPNGWriter::WriteData()
{
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!this->CheckData(image && image->GetNumberOfPoints() > 0))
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
