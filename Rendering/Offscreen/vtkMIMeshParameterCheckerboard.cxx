#include "vtkMIMeshParameterCheckerboard.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshCheck.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>

vtkStandardNewMacro(vtkMIMeshParameterCheckerboard);

vtkMIMeshParameterCheckerboard::vtkMIMeshParameterCheckerboard()
  : Patch(0)
  , Squares(8)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

int vtkMIMeshParameterCheckerboard::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMIMeshParameterCheckerboard::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
  return 1;
}

int vtkMIMeshParameterCheckerboard::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* baseMesh = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    vtkErrorMacro(<< badIds);
    return 0;
  }
  auto* patches =
    vtkIdTypeArray::SafeDownCast(input->GetCellData()->GetArray(vtkMIMeshArrayNames::PatchId()));
  auto* faces =
    vtkIdTypeArray::SafeDownCast(input->GetPointData()->GetArray(vtkMIMeshArrayNames::BaseFace()));
  auto* uv = vtkDoubleArray::SafeDownCast(
    input->GetPointData()->GetArray(vtkMIMeshArrayNames::BaseCoordinates()));
  vtkNew<vtkMIMeshBaseTopology> base;
  if (!patches || !faces || !uv || !baseMesh || !base->Build(baseMesh))
  {
    vtkErrorMacro("The input needs PatchId, BaseFace and BaseCoordinates (vtkMIMeshParameterize) "
                  "and port 1 the base mesh.");
    return 0;
  }
  if (this->Patch >= base->GetNumberOfFaces())
  {
    vtkErrorMacro("Patch " << this->Patch << " does not exist (" << base->GetNumberOfFaces()
                           << " base faces).");
    return 0;
  }
  const auto& corners = base->Face(this->Patch);
  // A point's weight on a base vertex, from whichever base face its coordinates are on.
  auto weightOn = [&](vtkIdType point, vtkIdType baseVertex)
  {
    const auto& f = base->Face(faces->GetValue(point));
    const double u = uv->GetComponent(point, 0), v = uv->GetComponent(point, 1);
    const double w[3] = { 1.0 - u - v, u, v };
    for (int i = 0; i < 3; ++i)
    {
      if (f[i] == baseVertex)
      {
        return w[i];
      }
    }
    return 0.0;
  };
  vtkPolyData* rest = vtkPolyData::GetData(outputVector, 1);
  vtkNew<vtkCellArray> patchCells, restCells;
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(input->GetNumberOfPoints());
  tcoords->Fill(0.0);
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    input->GetCellPoints(c, n, ids);
    if (patches->GetValue(c) != this->Patch)
    {
      restCells->InsertNextCell(n, ids);
      continue;
    }
    patchCells->InsertNextCell(n, ids);
    for (vtkIdType i = 0; i < n; ++i)
    {
      tcoords->SetTuple2(ids[i], this->Squares * weightOn(ids[i], corners[1]),
        this->Squares * weightOn(ids[i], corners[2]));
    }
  }
  output->SetPoints(input->GetPoints());
  output->SetPolys(patchCells);
  output->GetPointData()->SetTCoords(tcoords);
  rest->SetPoints(input->GetPoints());
  rest->SetPolys(restCells);
  return 1;
}
