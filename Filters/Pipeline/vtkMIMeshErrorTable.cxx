#include "vtkMIMeshErrorTable.h"

#include "vtkCallbackCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMIMeshSurfaceDistance.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkQuadricDecimation.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMIMeshErrorTable);

namespace
{
// The output's columns, filled a row at a time.
struct Columns
{
  vtkNew<vtkIntArray> Input, Level;
  vtkNew<vtkIdTypeArray> InputFaces, Faces, Folded, DecimatedFaces;
  vtkNew<vtkDoubleArray> RMS, Max, DecimatedRMS, DecimatedMax;

  Columns()
  {
    this->Input->SetName(vtkMIMeshErrorTable::InputColumnName());
    this->Level->SetName(vtkMIMeshErrorTable::LevelColumnName());
    this->InputFaces->SetName(vtkMIMeshErrorTable::InputFacesColumnName());
    this->Faces->SetName(vtkMIMeshErrorTable::FacesColumnName());
    this->RMS->SetName(vtkMIMeshErrorTable::RMSPercentColumnName());
    this->Max->SetName(vtkMIMeshErrorTable::MaxPercentColumnName());
    this->Folded->SetName(vtkMIMeshErrorTable::FoldedFacesColumnName());
    this->DecimatedFaces->SetName(vtkMIMeshErrorTable::DecimatedFacesColumnName());
    this->DecimatedRMS->SetName(vtkMIMeshErrorTable::DecimatedRMSPercentColumnName());
    this->DecimatedMax->SetName(vtkMIMeshErrorTable::DecimatedMaxPercentColumnName());
  }

  void AddTo(vtkTable* table)
  {
    for (vtkAbstractArray* column : std::vector<vtkAbstractArray*>{ this->Input, this->Level,
           this->InputFaces, this->Faces, this->RMS, this->Max, this->Folded, this->DecimatedFaces,
           this->DecimatedRMS, this->DecimatedMax })
    {
      table->AddColumn(column);
    }
  }
};

// Keeps an internal stage's errors (and its executive's echo) off the output window: the
// table raises the stage's message itself, once.
void Silence(vtkAlgorithm* stage, vtkCommand* quiet)
{
  stage->AddObserver(vtkCommand::ErrorEvent, quiet);
  stage->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
}
}

vtkMIMeshErrorTable::vtkMIMeshErrorTable()
  : Level(-1)
  , Leaves(0)
  , CompareWithDecimation(1)
  , SamplesFactor(10.0)
{
  this->SetNumberOfInputPorts(2);
}

vtkMIMeshErrorTable::~vtkMIMeshErrorTable() = default;

int vtkMIMeshErrorTable::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMIMeshHierarchy");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

std::string vtkMIMeshErrorTable::GetConvention() const
{
  std::ostringstream text;
  text << "Metro-style: vertices, edges and faces of both surfaces sampled (at least "
       << this->SamplesFactor
       << " x max(face counts) samples per direction), exact closest points; RMS and max "
          "(Hausdorff) over both directions, in % of the input's bounding-box diagonal; folded "
          "faces: normal more than 90 degrees from the input's nearest triangle's at all three "
          "corners, or at the centroid and one corner";
  return text.str();
}

int vtkMIMeshErrorTable::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMIMeshHierarchy* input = vtkMIMeshHierarchy::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  this->LastError.clear();
  auto refuse = [this, output](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return refuse(badIds);
  }
  const int K = inputVector[1]->GetNumberOfInformationObjects();
  if (!input)
  {
    return refuse("no MIMesh on port 0");
  }
  if (K != input->GetNumberOfInputs())
  {
    const int inputs = input->GetNumberOfInputs();
    return refuse("the MIMesh has " + std::to_string(inputs) +
                  (inputs == 1 ? " input, " : " inputs, ") + std::to_string(K) +
                  (K == 1 ? " mesh was given" : " meshes were given"));
  }
  // Every level is a conforming cut of an adaptive MIMesh too (vtkMIMeshExtractLevel), so
  // "every level" runs to the deepest leaf; the leaves are the deepest cut.
  const int deepest = std::max(input->GetMaxLevel(), 0);
  const int first = this->Leaves ? deepest : (this->Level < 0 ? 0 : this->Level);
  const int last = this->Leaves || this->Level < 0 ? deepest : this->Level;

  // Shallow copies, so that the internal stages do not join the caller's pipeline.
  vtkNew<vtkMIMeshHierarchy> mimesh;
  mimesh->ShallowCopy(input);
  vtkNew<vtkCallbackCommand> quiet;
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputData(mimesh);
  extract->SetLeaves(this->Leaves);
  Silence(extract, quiet);
  Columns columns;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int measurements = K * (last - first + 1);
  for (int k = 0; k < K; ++k)
  {
    vtkNew<vtkPolyData> surface;
    surface->ShallowCopy(vtkPolyData::GetData(inputVector[1], k));
    const vtkIdType surfaceFaces = surface->GetNumberOfPolys();
    // One distance filter per input: S^k's search tree is built once for all its levels.
    vtkNew<vtkMIMeshSurfaceDistance> distance;
    distance->SetSamplesFactor(this->SamplesFactor);
    distance->SetReferenceData(surface);
    Silence(distance, quiet);
    for (int level = first; level <= last; ++level)
    {
      if (this->GetAbortExecute())
      {
        output->Initialize();
        return 1;
      }
      extract->SetLevel(level);
      extract->SetTarget(k);
      extract->Update();
      if (!extract->GetLastError().empty())
      {
        return refuse(extract->GetLastError());
      }
      const vtkIdType faces = extract->GetOutput()->GetNumberOfPolys();
      distance->SetApproximationConnection(extract->GetOutputPort());
      distance->Update();
      if (!distance->GetLastError().empty())
      {
        return refuse(distance->GetLastError());
      }
      columns.Input->InsertNextValue(k);
      columns.Level->InsertNextValue(level);
      columns.InputFaces->InsertNextValue(surfaceFaces);
      columns.Faces->InsertNextValue(faces);
      columns.RMS->InsertNextValue(distance->GetRMSPercent());
      columns.Max->InsertNextValue(distance->GetMaxPercent());
      columns.Folded->InsertNextValue(distance->GetNumberOfFoldedFaces());
      if (this->CompareWithDecimation && faces < surfaceFaces)
      {
        vtkNew<vtkQuadricDecimation> decimate;
        decimate->SetInputData(surface);
        decimate->SetTargetReduction(1.0 - double(faces) / double(surfaceFaces));
        distance->SetApproximationConnection(decimate->GetOutputPort());
        distance->Update();
        if (!distance->GetLastError().empty())
        {
          return refuse(distance->GetLastError());
        }
        columns.DecimatedFaces->InsertNextValue(decimate->GetOutput()->GetNumberOfPolys());
        columns.DecimatedRMS->InsertNextValue(distance->GetRMSPercent());
        columns.DecimatedMax->InsertNextValue(distance->GetMaxPercent());
      }
      else
      {
        columns.DecimatedFaces->InsertNextValue(0);
        columns.DecimatedRMS->InsertNextValue(nan);
        columns.DecimatedMax->InsertNextValue(nan);
      }
      this->UpdateProgress(double(columns.Input->GetNumberOfValues()) / measurements);
    }
  }
  output->Initialize();
  columns.AddTo(output);
  return 1;
}

void vtkMIMeshErrorTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "Leaves: " << this->Leaves << "\n";
  os << indent << "CompareWithDecimation: " << this->CompareWithDecimation << "\n";
  os << indent << "SamplesFactor: " << this->SamplesFactor << "\n";
}
