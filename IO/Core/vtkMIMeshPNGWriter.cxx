#include "vtkMIMeshPNGWriter.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCallbackCommand.h"
#include "vtkImageData.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"

vtkStandardNewMacro(vtkMIMeshPNGWriter);

vtkMIMeshPNGWriter::vtkMIMeshPNGWriter()
  : FileName(nullptr)
{
  this->SetNumberOfOutputPorts(0);
}

vtkMIMeshPNGWriter::~vtkMIMeshPNGWriter()
{
  this->SetFileName(nullptr);
}

int vtkMIMeshPNGWriter::FillOutputPortInformation(int, vtkInformation*)
{
  return 1;
}

int vtkMIMeshPNGWriter::Write()
{
  this->LastError.clear();
  if (!this->FileName || !*this->FileName)
  {
    this->LastError = "No file name given.";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  const std::string path = this->FileName;
  if (this->GetNumberOfInputConnections(0) == 0)
  {
    this->LastError = path + ": no image to write";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  vtkAlgorithm* upstream = this->GetInputAlgorithm(0, 0);
  upstream->Update(this->GetInputConnection(0, 0)->GetIndex());
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  if (!image || image->GetNumberOfPoints() == 0)
  {
    this->LastError = path + ": no image to write (the pipeline above failed)";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  const std::string temporary = vtkMIMeshAtomicFile::TemporaryName(path);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(temporary.c_str());
  vtkNew<vtkCallbackCommand> quiet; // its complaint becomes this writer's one message
  writer->AddObserver(vtkCommand::ErrorEvent, quiet);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    vtkMIMeshAtomicFile::Discard(temporary);
    this->LastError = path + ": cannot write the file";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  std::string error;
  if (!vtkMIMeshAtomicFile::Commit(temporary, path, &error))
  {
    this->LastError = error;
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  return 1;
}
