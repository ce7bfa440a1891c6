#include "vtkMIMeshCompleteBaseMesh.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshInputLocator.h"
#include "vtkMIMeshParameterize.h"
#include "vtkMIMeshPatchPartition.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <vector>

vtkStandardNewMacro(vtkMIMeshCompleteBaseMesh);

namespace
{
// The point-data array, on the copy of S^1 handed to the simplification, of each vertex's
// image on every input.
constexpr const char* ImageName = "mimesh.CompleteBaseMesh.Image";

std::string InputName(vtkPolyData* input, int k)
{
  auto* source = vtkStringArray::SafeDownCast(
    input->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::SourceFile()));
  return source && source->GetNumberOfValues() > 0 ? source->GetValue(0)
                                                   : "input " + std::to_string(k);
}

// Step 1 for input k: its cut mesh parameterized by `base`, or null with `error`.
vtkSmartPointer<vtkPolyData> Parameterized(
  vtkPolyData* mesh, vtkPolyData* base, int k, std::string& error)
{
  vtkNew<vtkMIMeshPatchPartition> partition;
  partition->SetInputData(0, mesh);
  partition->SetInputData(1, base);
  partition->SetInputIndex(k);
  vtkMIMeshRefusal::Quiet(partition);
  vtkNew<vtkMIMeshParameterize> parameterize;
  parameterize->SetInputConnection(0, partition->GetOutputPort(0));
  parameterize->SetInputData(1, base);
  vtkMIMeshRefusal::Quiet(parameterize);
  parameterize->GetExecutive()->Update();
  const std::string why =
    !partition->GetLastError().empty() ? partition->GetLastError() : parameterize->GetLastError();
  if (!why.empty())
  {
    error = "the landmarks' base mesh does not partition input " + std::to_string(k) + " (" +
            InputName(mesh, k) + "): " + why;
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(parameterize->GetOutput());
  return out;
}

// Each of the `n` vertices of S^1 (the first n points of its cut mesh) placed on every input
// through the parameter domain: its (face, u, v), eq. (2) in input k's patch of that face.
vtkSmartPointer<vtkDoubleArray> Images(
  vtkPolyData* cut, vtkIdType n, const std::vector<vtkMIMeshInputLocator::InputLocator>& inputs)
{
  auto* faces = cut->GetPointData()->GetArray(vtkMIMeshArrayNames::BaseFace());
  auto* uvs = cut->GetPointData()->GetArray(vtkMIMeshArrayNames::BaseCoordinates());
  const int K = static_cast<int>(inputs.size());
  auto out = vtkSmartPointer<vtkDoubleArray>::New();
  out->SetName(ImageName);
  out->SetNumberOfComponents(3 * K);
  out->SetNumberOfTuples(n);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<double> p(3 * K, 0.0);
      for (vtkIdType v = begin; v < end; ++v)
      {
        const vtkIdType f = static_cast<vtkIdType>(faces->GetComponent(v, 0));
        double uv[2] = { uvs->GetComponent(v, 0), uvs->GetComponent(v, 1) };
        vtkIdType tested = 0;
        for (int k = 0; k < K; ++k)
        {
          if (f >= 0 && f < static_cast<vtkIdType>(inputs[k].Patches.size()))
          {
            inputs[k].PlaceInPatch(f, uv, p.data() + 3 * k, tested);
          }
        }
        out->SetTypedTuple(v, p.data());
      }
    });
  return out;
}
} // namespace

vtkMIMeshCompleteBaseMesh::vtkMIMeshCompleteBaseMesh()
{
  this->SetNumberOfInputPorts(2);
}

void vtkMIMeshCompleteBaseMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetVertices: " << this->TargetVertices << "\n";
}

int vtkMIMeshCompleteBaseMesh::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  }
  return 1;
}

int vtkMIMeshCompleteBaseMesh::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* base = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  auto fail = [&](const std::string& m)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, m); };
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return fail(badIds);
  }
  const int K = inputVector[1]->GetNumberOfInformationObjects();
  auto* corresponding = base ? vtkIdTypeArray::SafeDownCast(base->GetPointData()->GetArray(
                                 vtkMIMeshArrayNames::CorrespondingVertex()))
                             : nullptr;
  if (!corresponding)
  {
    return fail("the landmarks' base mesh has no " +
                std::string(vtkMIMeshArrayNames::CorrespondingVertex()) + " array of ids");
  }
  if (K < 2 || corresponding->GetNumberOfComponents() != K)
  {
    return fail("the landmarks' base mesh names vertices on " +
                std::to_string(corresponding->GetNumberOfComponents()) + " inputs but " +
                std::to_string(K) + " inputs are connected (at least 2 are needed)");
  }
  std::vector<vtkSmartPointer<vtkPolyData>> inputs;
  for (int k = 0; k < K; ++k)
  {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(vtkPolyData::GetData(inputVector[1], k));
    inputs.push_back(copy);
  }

  // 1. The map between the inputs: every input partitioned and parameterized by the landmarks'
  // base mesh, and each vertex of S^1 placed on every input through it.
  this->UpdateProgress(0.0);
  std::vector<vtkSmartPointer<vtkPolyData>> cuts;
  std::vector<vtkPolyData*> cutMeshes;
  std::string error;
  for (int k = 0; k < K; ++k)
  {
    cuts.push_back(Parameterized(inputs[k], base, k, error));
    if (!cuts.back())
    {
      return fail(error);
    }
    cutMeshes.push_back(cuts.back());
    this->UpdateProgress(0.6 * (k + 1) / K);
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
  }
  vtkMIMeshBaseTopology* topology = vtkMIMeshBaseTopology::Get(base, error);
  std::vector<vtkMIMeshInputLocator::InputLocator> locators;
  if (!topology || !(error = vtkMIMeshInputLocator::Build(cutMeshes, topology, locators)).empty())
  {
    return fail("the landmarks' base mesh: " + error);
  }
  inputs[0]->GetPointData()->AddArray(Images(cuts[0], inputs[0]->GetNumberOfPoints(), locators));
  this->UpdateProgress(0.7);

  // 2. S^1 simplified onto the landmarks and as many more vertices, matched through the map.
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  auto* names = vtkStringArray::SafeDownCast(
    base->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::VertexName()));
  propose->SetLandmarks(corresponding, names);
  propose->LandmarksOnlyOff();
  propose->SetTargetVertices(this->TargetVertices);
  propose->SetImageArrayName(ImageName);
  for (const auto& input : inputs)
  {
    propose->AddInputData(0, input);
  }
  vtkMIMeshRefusal::Quiet(propose);
  propose->GetExecutive()->Update();
  if (!propose->GetLastError().empty())
  {
    return fail("completing the landmarks' base mesh: " + propose->GetLastError());
  }
  output->ShallowCopy(propose->GetOutput());
  this->UpdateProgress(1.0);
  return 1;
}
