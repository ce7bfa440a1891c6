#include "vtkMIMeshPipeline.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

#include <chrono>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkMIMeshPipeline);

vtkMIMeshPipeline::vtkMIMeshPipeline()
  : Base(vtkSmartPointer<vtkMIMeshBaseMeshReader>::New())
  , Fit(vtkSmartPointer<vtkMIMeshFit>::New())
  , Correspondence(vtkSmartPointer<vtkMIMeshOptimizeCorrespondence>::New())
  , MIMeshReader(vtkSmartPointer<vtkMIMeshHierarchyReader>::New())
  , Extract(vtkSmartPointer<vtkMIMeshExtractLevel>::New())
  , Interpolate(vtkSmartPointer<vtkMIMeshInterpolate>::New())
  , MIMeshBase(vtkSmartPointer<vtkMIMeshHierarchyBaseMesh>::New())
{
  this->Fit->SetBaseConnection(this->Base->GetOutputPort());
  this->Interpolate->SetInputConnection(this->Extract->GetOutputPort());
  this->MIMeshBase->SetInputConnection(this->MIMeshReader->GetOutputPort());
  this->Correspondence->SetHierarchyConnection(this->Fit->GetOutputPort());
  this->ConnectHierarchy();
  this->SetNumberOfBlends(1);
}

vtkMIMeshPipeline::~vtkMIMeshPipeline() = default;

void vtkMIMeshPipeline::SetBaseFileName(const std::string& name)
{
  if (name == this->BaseFileName && this->MIMeshFileName.empty())
  {
    return;
  }
  this->BaseFileName = name;
  this->MIMeshFileName.clear();
  // The branches stay (Build() gives their readers the new base file's inputs), unless they
  // were made over a MIMesh file's base mesh.
  if (this->BranchesFromMIMesh)
  {
    this->ClearBranches();
  }
  this->Base->SetFileName(name.c_str());
  this->ConnectHierarchy();
  this->Modified();
}

void vtkMIMeshPipeline::SetMIMeshFileName(const std::string& name)
{
  if (name == this->MIMeshFileName && this->BaseFileName.empty())
  {
    return;
  }
  this->MIMeshFileName = name;
  this->BaseFileName.clear();
  // The branches belong to a base file: a .mimesh source has none until
  // BuildInputsFromMIMesh().
  this->ClearBranches();
  this->MIMeshReader->SetFileName(name.c_str());
  // The MIMesh alone needs no input (a level, a blend, a path); the inputs are checked when
  // their branches are made (BuildInputsFromMIMesh).
  this->MIMeshReader->CheckInputFilesOff();
  this->ConnectHierarchy();
  this->Modified();
}

void vtkMIMeshPipeline::ConnectHierarchy()
{
  vtkAlgorithmOutput* source = this->GetHierarchyPort();
  if (this->Extract->GetNumberOfInputConnections(0) != 1 ||
      this->Extract->GetInputConnection(0, 0) != source)
  {
    this->Extract->SetInputConnection(source);
  }
  if (this->Interpolate->GetNumberOfInputConnections(1) != 1 ||
      this->Interpolate->GetInputConnection(1, 0) != source)
  {
    this->Interpolate->SetHierarchyConnection(source);
  }
  for (const auto& bake : this->Bakes)
  {
    if (bake->GetInputConnection(0, 0) != source)
    {
      bake->SetMIMeshConnection(source);
    }
  }
}

void vtkMIMeshPipeline::ClearBranches()
{
  this->Readers.clear();
  this->Partitions.clear();
  this->Parameterizations.clear();
  this->BaseCopies.clear();
  this->CopiedFrom.clear();
  this->SharedBase = nullptr;
  this->InputTimes.clear();
  this->Bakes.clear();
  this->Fit->RemoveAllInputConnections(1);
  this->Correspondence->RemoveAllInputConnections(1);
  this->BranchesFromMIMesh = false;
}

vtkAlgorithmOutput* vtkMIMeshPipeline::GetHierarchyPort()
{
  if (!this->MIMeshFileName.empty())
  {
    return this->MIMeshReader->GetOutputPort();
  }
  return this->OptimizeCorrespondence ? this->Correspondence->GetOutputPort()
                                      : this->Fit->GetOutputPort();
}

void vtkMIMeshPipeline::SetOptimizeCorrespondence(bool on)
{
  if (on != this->OptimizeCorrespondence)
  {
    this->OptimizeCorrespondence = on;
    this->ConnectHierarchy();
    this->Modified();
  }
}

void vtkMIMeshPipeline::SetNumberOfBlends(int n)
{
  n = std::max(n, 1);
  if (n == this->GetNumberOfBlends())
  {
    return;
  }
  this->Blends.resize(n);
  for (auto& blend : this->Blends)
  {
    if (!blend)
    {
      blend = vtkSmartPointer<vtkMIMeshBlend>::New();
      blend->SetInputConnection(this->Extract->GetOutputPort());
    }
  }
  this->Modified();
}

bool vtkMIMeshPipeline::Succeeded(std::initializer_list<std::string> errors)
{
  for (const std::string& error : errors)
  {
    if (!error.empty())
    {
      this->LastError = error;
      return false;
    }
  }
  return true;
}

bool vtkMIMeshPipeline::Build()
{
  this->LastError.clear();
  if (!this->MIMeshFileName.empty())
  {
    return true;
  }
  this->Base->Update();
  if (!this->Succeeded({ this->Base->GetLastError() }))
  {
    return false;
  }
  this->MakeBranches(this->Base->GetOutput(),
    vtkStringArray::SafeDownCast(this->Base->GetOutput()->GetFieldData()->GetAbstractArray(
      vtkMIMeshArrayNames::InputFiles())));
  // The base reader has read every input to check it: each branch takes that mesh instead of
  // reading the file again (as long as the file is unchanged).
  for (int k = 0; k < this->GetNumberOfInputs(); ++k)
  {
    if (vtkPolyData* mesh = this->Base->GetInputMesh(k))
    {
      this->Readers[k]->SetPreloaded(
        mesh, this->Base->GetInputFile(k), this->Base->GetInputStamp(k));
    }
  }
  return true;
}

void vtkMIMeshPipeline::MakeBranches(vtkPolyData* base, vtkStringArray* files)
{
  const int K = files ? static_cast<int>(files->GetNumberOfValues()) : 0;
  if (K != this->GetNumberOfInputs())
  {
    this->Readers.resize(std::min(K, this->GetNumberOfInputs()));
    this->Partitions.resize(this->Readers.size());
    this->Parameterizations.resize(this->Readers.size());
    this->BaseCopies.resize(this->Readers.size());
    this->CopiedFrom.resize(this->Readers.size());
    this->Bakes.resize(this->Readers.size());
    for (int k = this->GetNumberOfInputs(); k < K; ++k)
    {
      auto reader = vtkSmartPointer<vtkMIMeshReader>::New();
      auto baseCopy = vtkSmartPointer<vtkTrivialProducer>::New();
      auto partition = vtkSmartPointer<vtkMIMeshPatchPartition>::New();
      partition->SetInputConnection(0, reader->GetOutputPort());
      partition->SetBaseConnection(baseCopy->GetOutputPort());
      partition->SetInputIndex(k);
      auto parameterize = vtkSmartPointer<vtkMIMeshParameterize>::New();
      parameterize->SetInputConnection(0, partition->GetOutputPort(0));
      parameterize->SetBaseConnection(baseCopy->GetOutputPort());
      auto bake = vtkSmartPointer<vtkMIMeshNormalMapBake>::New();
      bake->SetMIMeshConnection(this->GetHierarchyPort());
      bake->SetParameterizationConnection(parameterize->GetOutputPort(0));
      bake->SetInputMeshConnection(reader->GetOutputPort());
      bake->SetInput(k);
      this->Readers.push_back(reader);
      this->BaseCopies.push_back(baseCopy);
      this->CopiedFrom.emplace_back(nullptr, 0);
      this->Partitions.push_back(partition);
      this->Parameterizations.push_back(parameterize);
      this->Bakes.push_back(bake);
    }
    this->Fit->RemoveAllInputConnections(1);
    this->Correspondence->RemoveAllInputConnections(1);
    for (const auto& parameterize : this->Parameterizations)
    {
      this->Fit->AddParameterizationConnection(parameterize->GetOutputPort(0));
      this->Correspondence->AddParameterizationConnection(parameterize->GetOutputPort(0));
    }
  }
  // A reader whose file name is unchanged is not modified, so it does not read again.
  for (int k = 0; k < K; ++k)
  {
    this->Readers[k]->SetFileName(files->GetValue(k).c_str());
  }
  this->ShareBase(base);
}

void vtkMIMeshPipeline::ShareBase(vtkPolyData* base)
{
  // A branch whose copy is of this output at its present state keeps it, so that it does not
  // execute again.
  const std::pair<vtkPolyData*, vtkMTimeType> now(base, base ? base->GetMTime() : 0);
  // The copies share the base output's topology (the data they are copies of): what each
  // branch derives from it (its patch layout) is then what the fit, which reads the base
  // output, looks up, not derived again.
  std::string error;
  vtkMIMeshBaseTopology* topology = base ? vtkMIMeshBaseTopology::Get(base, error) : nullptr;
  for (size_t k = 0; k < this->BaseCopies.size(); ++k)
  {
    if (this->CopiedFrom[k] == now)
    {
      continue;
    }
    vtkNew<vtkPolyData> copy;
    if (base)
    {
      copy->ShallowCopy(base);
    }
    if (topology)
    {
      copy->GetInformation()->Set(vtkMIMeshBaseTopology::TOPOLOGY(), topology);
    }
    this->BaseCopies[k]->SetOutput(copy);
    this->CopiedFrom[k] = now;
  }
  this->SharedBase = base;
}

bool vtkMIMeshPipeline::BranchesObserved()
{
  static const unsigned long events[] = { vtkCommand::StartEvent, vtkCommand::EndEvent,
    vtkCommand::ProgressEvent, vtkCommand::ErrorEvent, vtkCommand::WarningEvent,
    vtkCommand::ModifiedEvent };
  for (int k = 0; k < this->GetNumberOfInputs(); ++k)
  {
    for (vtkAlgorithm* stage : { static_cast<vtkAlgorithm*>(this->Readers[k]),
           static_cast<vtkAlgorithm*>(this->Partitions[k]),
           static_cast<vtkAlgorithm*>(this->Parameterizations[k]),
           static_cast<vtkAlgorithm*>(this->BaseCopies[k]) })
    {
      for (unsigned long event : events)
      {
        if (stage->HasObserver(event) || stage->GetExecutive()->HasObserver(event))
        {
          return true;
        }
      }
    }
  }
  return false;
}

bool vtkMIMeshPipeline::CheckMIMeshInputs()
{
  const std::string changed =
    vtkMIMeshHierarchyReader::CheckInputs(this->MIMeshReader->GetOutput());
  if (!changed.empty())
  {
    this->LastError = this->MIMeshFileName + ": " + changed;
    vtkErrorMacro(<< this->LastError);
    return false;
  }
  return true;
}

bool vtkMIMeshPipeline::BuildInputsFromMIMesh()
{
  if (this->MIMeshFileName.empty())
  {
    return this->Build();
  }
  this->LastError.clear();
  this->MIMeshBase->Update();
  if (!this->Succeeded({ this->MIMeshReader->GetLastError(), this->MIMeshBase->GetLastError() }))
  {
    return false;
  }
  if (!this->CheckMIMeshInputs())
  {
    return false;
  }
  this->MakeBranches(this->MIMeshBase->GetOutput(),
    vtkStringArray::SafeDownCast(this->MIMeshBase->GetOutput()->GetFieldData()->GetAbstractArray(
      vtkMIMeshArrayNames::InputFiles())));
  this->BranchesFromMIMesh = true;
  return true;
}

bool vtkMIMeshPipeline::UpdateNormalMap(int k)
{
  if (!(this->MIMeshFileName.empty() ? this->Build() : this->BuildInputsFromMIMesh()))
  {
    return false;
  }
  if (k < 0 || k >= this->GetNumberOfInputs())
  {
    this->LastError = "input " + std::to_string(k) + " does not exist";
    return false;
  }
  if (!(this->MIMeshFileName.empty() ? this->UpdateFit() : this->UpdateInput(k)))
  {
    return false;
  }
  this->Bakes[k]->Update();
  return this->Succeeded({ this->Bakes[k]->GetLastError() });
}

bool vtkMIMeshPipeline::UpdateInput(int k)
{
  if (!(this->BranchesFromMIMesh ? this->BuildInputsFromMIMesh() : this->Build()))
  {
    return false;
  }
  if (k < 0 || k >= this->GetNumberOfInputs())
  {
    this->LastError = "input " + std::to_string(k) + " does not exist";
    return false;
  }
  this->Parameterizations[k]->Update();
  return this->Succeeded({ this->GetInputError(k) });
}

bool vtkMIMeshPipeline::Update()
{
  if (!(this->BranchesFromMIMesh ? this->BuildInputsFromMIMesh() : this->Build()))
  {
    return false;
  }
  const int K = this->GetNumberOfInputs();
  this->InputTimes.resize(K, 0.0);
  auto updateBranch = [this](vtkIdType first, vtkIdType last)
  {
    for (vtkIdType k = first; k < last; ++k)
    {
      vtkDataObject* out = this->Parameterizations[k]->GetOutputDataObject(0);
      const vtkMTimeType before = out ? out->GetMTime() : 0;
      const auto start = std::chrono::steady_clock::now();
      this->Parameterizations[k]->Update();
      out = this->Parameterizations[k]->GetOutputDataObject(0);
      if (!out || out->GetMTime() != before)
      {
        this->InputTimes[k] =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
    }
  };
  this->BranchesRanAtOnce = K > 1 && !this->BranchesObserved();
  if (this->BranchesRanAtOnce)
  {
    // A stage's error or warning goes to the output window, which is made on first use: made
    // here, before two branches could both make it.
    vtkOutputWindow::GetInstance();
    vtkSMPTools::For(0, K, 1, updateBranch); // the branches share no stage
  }
  else
  {
    updateBranch(0, K);
  }
  for (int k = 0; k < K; ++k)
  {
    if (!this->Succeeded({ this->GetInputError(k) }))
    {
      return false;
    }
  }
  return true;
}

std::string vtkMIMeshPipeline::GetInputError(int k) const
{
  if (k < 0 || k >= this->GetNumberOfInputs())
  {
    return "";
  }
  for (const std::string& error : { this->Readers[k]->GetLastError(),
         this->Partitions[k]->GetLastError(), this->Parameterizations[k]->GetLastError() })
  {
    if (!error.empty())
    {
      return error;
    }
  }
  return "";
}

double vtkMIMeshPipeline::GetInputUpdateTime(int k) const
{
  return k >= 0 && k < static_cast<int>(this->InputTimes.size())
           ? this->InputTimes[k]
           : std::numeric_limits<double>::quiet_NaN();
}

bool vtkMIMeshPipeline::UpdateFit()
{
  if (!this->MIMeshFileName.empty())
  {
    this->LastError.clear();
    this->MIMeshReader->Update();
    return this->Succeeded({ this->MIMeshReader->GetLastError() });
  }
  if (!this->Update())
  {
    return false;
  }
  this->Fit->Update();
  if (!this->Succeeded({ this->Fit->GetLastError() }))
  {
    return false;
  }
  if (!this->OptimizeCorrespondence)
  {
    return true;
  }
  this->Correspondence->Update();
  return this->Succeeded({ this->Correspondence->GetLastError() });
}

bool vtkMIMeshPipeline::UpdateExtract()
{
  if (!this->UpdateFit())
  {
    return false;
  }
  this->Extract->Update();
  return this->Succeeded({ this->Extract->GetLastError() });
}

bool vtkMIMeshPipeline::UpdateBlend(int i)
{
  if (i < 0 || i >= this->GetNumberOfBlends())
  {
    this->LastError = "blend " + std::to_string(i) + " does not exist";
    return false;
  }
  if (!this->UpdateExtract())
  {
    return false;
  }
  this->Blends[i]->Update();
  return this->Succeeded({ this->Blends[i]->GetLastError() });
}

bool vtkMIMeshPipeline::UpdateInterpolate()
{
  if (!this->UpdateExtract())
  {
    return false;
  }
  this->Interpolate->Update();
  return this->Succeeded({ this->Interpolate->GetLastError() });
}

namespace
{
// Element i of `stages`, or null with an error naming what does not exist (a Python user's bad
// index is an error, never a crash).
template <typename Stage>
Stage* Checked(vtkMIMeshPipeline* self, const std::vector<vtkSmartPointer<Stage>>& stages, int i,
  const char* what, const char* made)
{
  if (i >= 0 && i < static_cast<int>(stages.size()))
  {
    return stages[i];
  }
  vtkErrorWithObjectMacro(self, << what << " " << i << " does not exist: the pipeline has "
                                << stages.size() << " (" << made << ")");
  return nullptr;
}

constexpr const char* Branches = "Build() makes one branch per input of the base mesh";
}

vtkMIMeshReader* vtkMIMeshPipeline::GetInputReader(int k)
{
  return Checked(this, this->Readers, k, "input", Branches);
}

vtkMIMeshPatchPartition* vtkMIMeshPipeline::GetPartition(int k)
{
  return Checked(this, this->Partitions, k, "input", Branches);
}

vtkMIMeshParameterize* vtkMIMeshPipeline::GetParameterization(int k)
{
  return Checked(this, this->Parameterizations, k, "input", Branches);
}

vtkMIMeshBlend* vtkMIMeshPipeline::GetBlend(int i)
{
  return Checked(this, this->Blends, i, "blend", "SetNumberOfBlends sets how many");
}

vtkMIMeshNormalMapBake* vtkMIMeshPipeline::GetNormalMapBake(int k)
{
  return Checked(this, this->Bakes, k, "input", Branches);
}

vtkAlgorithmOutput* vtkMIMeshPipeline::GetOutputPort(int k)
{
  vtkMIMeshParameterize* end = this->GetParameterization(k);
  return end ? end->GetOutputPort(0) : nullptr;
}

void vtkMIMeshPipeline::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BaseFileName: " << this->BaseFileName << "\n";
  os << indent << "MIMeshFileName: " << this->MIMeshFileName << "\n";
  os << indent << "NumberOfInputs: " << this->GetNumberOfInputs() << "\n";
  os << indent << "NumberOfBlends: " << this->GetNumberOfBlends() << "\n";
  os << indent << "OptimizeCorrespondence: " << this->OptimizeCorrespondence << "\n";
}
