#include "vtkMIMeshPartitionPipeline.h"

#include "vtkFieldData.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseMeshReader.h"
#include "vtkMIMeshParameterize.h"
#include "vtkMIMeshPatchPartition.h"
#include "vtkMIMeshReader.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

vtkStandardNewMacro(vtkMIMeshPartitionPipeline);

vtkMIMeshPartitionPipeline::vtkMIMeshPartitionPipeline()
  : Base(vtkSmartPointer<vtkMIMeshBaseMeshReader>::New())
  , Fit(vtkSmartPointer<vtkMIMeshFit>::New())
{
  this->Fit->SetBaseConnection(this->Base->GetOutputPort());
}

vtkMIMeshPartitionPipeline::~vtkMIMeshPartitionPipeline() = default;

void vtkMIMeshPartitionPipeline::SetBaseFileName(const std::string& name)
{
  if (name != this->BaseFileName)
  {
    this->BaseFileName = name;
    this->Base->SetFileName(name.c_str());
    this->Partitions.clear();
    this->Parameterizations.clear();
    this->Readers.clear();
    this->Modified();
  }
}

bool vtkMIMeshPartitionPipeline::Build()
{
  this->LastError.clear();
  this->Base->Update();
  if (!this->Base->GetLastError().empty())
  {
    this->LastError = this->Base->GetLastError();
    return false;
  }
  auto* files = vtkStringArray::SafeDownCast(
    this->Base->GetOutput()->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
  const int K = files ? static_cast<int>(files->GetNumberOfValues()) : 0;
  if (static_cast<int>(this->Partitions.size()) == K)
  {
    return true;
  }
  this->Readers.clear();
  this->Partitions.clear();
  this->Parameterizations.clear();
  for (int k = 0; k < K; ++k)
  {
    auto reader = vtkSmartPointer<vtkMIMeshReader>::New();
    reader->SetFileName(files->GetValue(k).c_str());
    auto partition = vtkSmartPointer<vtkMIMeshPatchPartition>::New();
    partition->SetInputConnection(0, reader->GetOutputPort());
    partition->SetInputConnection(1, this->Base->GetOutputPort());
    partition->SetInputIndex(k);
    auto parameterize = vtkSmartPointer<vtkMIMeshParameterize>::New();
    parameterize->SetInputConnection(0, partition->GetOutputPort(0));
    parameterize->SetBaseConnection(this->Base->GetOutputPort());
    this->Readers.push_back(reader);
    this->Partitions.push_back(partition);
    this->Parameterizations.push_back(parameterize);
  }
  this->Fit->RemoveAllInputConnections(1);
  for (const auto& parameterize : this->Parameterizations)
  {
    this->Fit->AddParameterizationConnection(parameterize->GetOutputPort(0));
  }
  return true;
}

bool vtkMIMeshPartitionPipeline::UpdateFit()
{
  if (!this->Update())
  {
    return false;
  }
  this->Fit->Update();
  this->LastError = this->Fit->GetLastError();
  return this->LastError.empty();
}

bool vtkMIMeshPartitionPipeline::UpdateInput(int k)
{
  if (!this->Build())
  {
    return false;
  }
  if (k < 0 || k >= this->GetNumberOfInputs())
  {
    this->LastError = "input " + std::to_string(k) + " does not exist";
    return false;
  }
  this->Parameterizations[k]->Update();
  for (const std::string& error :
    { this->Readers[k]->GetLastError(), this->Partitions[k]->GetLastError(), this->Parameterizations[k]->GetLastError() })
  {
    if (!error.empty())
    {
      this->LastError = error;
      return false;
    }
  }
  return true;
}

bool vtkMIMeshPartitionPipeline::Update()
{
  if (!this->Build())
  {
    return false;
  }
  for (int k = 0; k < this->GetNumberOfInputs(); ++k)
  {
    if (!this->UpdateInput(k))
    {
      return false;
    }
  }
  return true;
}

vtkAlgorithmOutput* vtkMIMeshPartitionPipeline::GetOutputPort(int k)
{
  return this->Parameterizations[k]->GetOutputPort(0);
}
