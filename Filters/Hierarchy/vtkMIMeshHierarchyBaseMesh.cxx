#include "vtkMIMeshHierarchyBaseMesh.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

vtkStandardNewMacro(vtkMIMeshHierarchyBaseMesh);

int vtkMIMeshHierarchyBaseMesh::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMIMeshHierarchy");
  return 1;
}

int vtkMIMeshHierarchyBaseMesh::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMIMeshHierarchy* input = vtkMIMeshHierarchy::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  auto refuse = [this, output](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  if (!input || input->GetNumberOfFaces() == 0)
  {
    return refuse("the input has no MIMesh (an empty hierarchy: did the fit fail?)");
  }
  const int K = input->GetNumberOfInputs();
  const vtkIdType V0 = input->GetNumberOfBaseVertices();
  vtkFieldData* field = input->GetFieldData();
  auto* files =
    vtkStringArray::SafeDownCast(field->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
  auto* corresponding = vtkIdTypeArray::SafeDownCast(
    field->GetAbstractArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  if (!files || files->GetNumberOfValues() != K || !corresponding ||
      corresponding->GetNumberOfComponents() != K || corresponding->GetNumberOfTuples() != V0)
  {
    return refuse(std::string("the MIMesh does not carry its base mesh's ") +
                  vtkMIMeshArrayNames::InputFiles() + " (" + std::to_string(K) + " names) and " +
                  vtkMIMeshArrayNames::CorrespondingVertex() + " (" + std::to_string(V0) + " x " +
                  std::to_string(K) + " ids)");
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(V0);
  for (vtkIdType v = 0; v < V0; ++v)
  {
    double p[3];
    input->GetPosition(0, v, p);
    points->SetPoint(v, p);
  }
  vtkNew<vtkCellArray> triangles;
  for (vtkIdType f = 0; f < input->GetNumberOfBaseFaces(); ++f)
  {
    vtkIdType ids[3];
    input->GetFaceVertices(f, ids);
    triangles->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(triangles);
  output->GetPointData()->AddArray(corresponding);
  output->GetFieldData()->AddArray(files);
  if (vtkAbstractArray* midpoints = field->GetAbstractArray(vtkMIMeshArrayNames::EdgeMidPoints()))
  {
    output->GetFieldData()->AddArray(midpoints);
  }
  vtkNew<vtkIntArray> positionInput;
  positionInput->SetName(vtkMIMeshArrayNames::PositionInput());
  positionInput->InsertNextValue(0);
  output->GetFieldData()->AddArray(positionInput);
  return 1;
}
