#include "vtkMIMeshInterpolate.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPathSet.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkMIMeshInterpolate);

namespace
{
std::string Number(double x)
{
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

// The position array of target k on the level, as a vtkDoubleArray or vtkFloatArray of one 3D
// tuple a point; null if there is none.
vtkDataArray* TargetPositions(vtkPolyData* input, int k)
{
  vtkAbstractArray* a =
    input->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::Position(k).c_str());
  vtkDataArray* d = vtkDoubleArray::SafeDownCast(a);
  d = d ? d : vtkFloatArray::SafeDownCast(a);
  return d && d->GetNumberOfComponents() == 3 &&
             d->GetNumberOfTuples() == input->GetNumberOfPoints()
           ? d
           : nullptr;
}

// eq. (6) with weights (1 - t, t) on a and b, as vtkMIMeshBlend computes it (in T, the weights
// rounded to T), plus the offsets when there are.
template <typename T>
void MoveAlongPaths(const T* a, const T* b, double t, const double* offsets, vtkIdType n, T* out)
{
  const T wa = static_cast<T>(1.0 - t), wb = static_cast<T>(t);
  vtkSMPTools::For(0, n,
    [=](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType j = 3 * first; j < 3 * last; ++j)
      {
        out[j] = wa * a[j] + wb * b[j];
        if (offsets)
        {
          out[j] += static_cast<T>(offsets[j]);
        }
      }
    });
}

template <typename T>
const T* Values(vtkDataArray* a)
{
  return vtkAOSDataArrayTemplate<T>::FastDownCast(a)->GetPointer(0);
}
// The path set of leg `leg` (from -> to): for this MIMesh's base mesh, this leg's targets,
// finite offsets. "" (also for no path set) or why not.
std::string CheckPaths(
  vtkMIMeshPathSet* paths, vtkMIMeshHierarchy* hierarchy, int leg, int from, int to)
{
  if (!paths)
  {
    return "";
  }
  const std::string where = "the path set of leg " + std::to_string(leg) + " (target " +
                            std::to_string(from) + " -> " + std::to_string(to) + ")";
  if (paths->GetNumberOfBaseVertices() != hierarchy->GetNumberOfBaseVertices())
  {
    return where + " is for a base mesh of " + std::to_string(paths->GetNumberOfBaseVertices()) +
           " vertices, the MIMesh's has " + std::to_string(hierarchy->GetNumberOfBaseVertices());
  }
  if (paths->GetFrom() != from || paths->GetTo() != to)
  {
    return where + " runs from target " + std::to_string(paths->GetFrom()) + " to " +
           std::to_string(paths->GetTo());
  }
  const vtkIdType bad = paths->GetFirstNonFiniteVertex();
  if (bad >= 0)
  {
    return where + ": base vertex " + std::to_string(bad) +
           " has a control offset that is not a finite number";
  }
  return "";
}
// The edited base vertices' paths of the leg as polylines of `samples` points each, from their
// positions on a to those on b (Fig. 10's black lines).
void EditedPathLines(vtkDataArray* a, vtkDataArray* b, vtkIdTypeArray* ids, vtkMIMeshPathSet* paths,
  int samples, vtkPolyData* lines)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIdTypeArray> vertex;
  vertex->SetName(vtkMIMeshArrayNames::HierarchyVertex());
  const std::vector<vtkIdType> edited = paths->GetEditedVertices();
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
  {
    const vtkIdType v = ids->GetValue(i);
    if (!std::binary_search(edited.begin(), edited.end(), v))
    {
      continue;
    }
    double pa[3], pb[3];
    a->GetTuple(i, pa);
    b->GetTuple(i, pb);
    cells->InsertNextCell(samples);
    for (int k = 0; k < samples; ++k)
    {
      const double s = static_cast<double>(k) / (samples - 1);
      double o[3];
      paths->EvaluateOffset(v, s, o);
      cells->InsertCellPoint(points->InsertNextPoint((1.0 - s) * pa[0] + s * pb[0] + o[0],
        (1.0 - s) * pa[1] + s * pb[1] + o[1], (1.0 - s) * pa[2] + s * pb[2] + o[2]));
    }
    vertex->InsertNextValue(v);
  }
  lines->SetPoints(points);
  lines->SetLines(cells);
  lines->GetCellData()->AddArray(vertex);
}
}

vtkMIMeshInterpolate::vtkMIMeshInterpolate()
  : Keys{ 0, 1 }
  , Paths(1)
  , Time(0.0)
  , DetailsFrame(WORLD_FRAMES)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkMIMeshInterpolate::~vtkMIMeshInterpolate() = default;

void vtkMIMeshInterpolate::SetHierarchyConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

int vtkMIMeshInterpolate::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(
    vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkMIMeshHierarchy");
  return 1;
}

void vtkMIMeshInterpolate::SetKeys(int n, const int* keys)
{
  std::vector<int> k(keys, keys + std::max(0, n));
  if (k != this->Keys)
  {
    this->Keys = std::move(k);
    this->Paths.resize(static_cast<size_t>(this->GetNumberOfLegs()));
    this->Modified();
  }
}

int vtkMIMeshInterpolate::GetKey(int i) const
{
  return i >= 0 && i < this->GetNumberOfKeys() ? this->Keys[i] : -1;
}

void vtkMIMeshInterpolate::SetPaths(int leg, vtkMIMeshPathSet* paths)
{
  if (leg < 0 || leg >= this->GetNumberOfLegs())
  {
    vtkErrorMacro(<< "leg " << leg << " does not exist: the key sequence has "
                  << this->GetNumberOfLegs() << " legs");
    return;
  }
  if (this->Paths[leg] != paths)
  {
    this->Paths[leg] = paths;
    this->Modified();
  }
}

vtkMIMeshPathSet* vtkMIMeshInterpolate::GetPaths(int leg) const
{
  return leg >= 0 && leg < this->GetNumberOfLegs() ? this->Paths[leg].Get() : nullptr;
}

vtkMTimeType vtkMIMeshInterpolate::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (const auto& paths : this->Paths)
  {
    t = paths ? std::max(t, paths->GetMTime()) : t;
  }
  return t;
}

void vtkMIMeshInterpolate::GetLegTime(int& leg, double& t) const
{
  const int legs = std::max(1, this->GetNumberOfLegs());
  const double s = this->Time * legs;
  leg = std::min(std::max(static_cast<int>(std::floor(s)), 0), legs - 1);
  t = s - leg;
}

int vtkMIMeshInterpolate::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkMIMeshHierarchy* hierarchy = vtkMIMeshHierarchy::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData::GetData(outputVector, 1)->Initialize();
  this->LastError.clear();
  auto refuse = [this, output](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return refuse(badIds);
  }
  if (!input || !hierarchy || hierarchy->GetNumberOfFaces() == 0)
  {
    return refuse("no MIMesh: connect the hierarchy (SetHierarchyConnection) and a level of it");
  }
  auto* ids = vtkIdTypeArray::SafeDownCast(
    input->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::HierarchyVertex()));
  const vtkIdType n = input->GetNumberOfPoints();
  if (!ids || ids->GetNumberOfTuples() != n)
  {
    return refuse(std::string("the input has no ") + vtkMIMeshArrayNames::HierarchyVertex() +
                  " array: interpolate a level extracted by vtkMIMeshExtractLevel");
  }
  const int K = hierarchy->GetNumberOfInputs();
  if (this->GetNumberOfKeys() < 2)
  {
    return refuse(
      "a morph needs at least 2 keys, " + std::to_string(this->GetNumberOfKeys()) + " were given");
  }
  for (int i = 0; i < this->GetNumberOfKeys(); ++i)
  {
    if (this->Keys[i] < 0 || this->Keys[i] >= K || !TargetPositions(input, this->Keys[i]))
    {
      return refuse("key " + std::to_string(i) + ": target " + std::to_string(this->Keys[i]) +
                    " does not exist: the MIMesh has " + std::to_string(K) + " inputs (0.." +
                    std::to_string(K - 1) + ")");
    }
  }
  if (!(this->Time >= 0.0 && this->Time <= 1.0))
  {
    return refuse("time " + Number(this->Time) + " is not in [0, 1]");
  }
  int leg;
  double t;
  this->GetLegTime(leg, t);
  const int from = this->Keys[leg], to = this->Keys[leg + 1];
  vtkMIMeshPathSet* paths = this->Paths[leg];
  const std::string pathError = CheckPaths(paths, hierarchy, leg, from, to);
  if (!pathError.empty())
  {
    return refuse(pathError);
  }
  vtkDataArray* a = TargetPositions(input, from);
  vtkDataArray* b = TargetPositions(input, to);
  if (a->GetDataType() != b->GetDataType())
  {
    return refuse("the position arrays of targets " + std::to_string(from) + " and " +
                  std::to_string(to) + " are not of one type");
  }

  // The parents of the level's vertices, kept while the level and the hierarchy are the same.
  const bool edited = paths && !paths->GetEditedVertices().empty();
  const bool local = this->DetailsFrame == LOCAL_FRAMES;
  const vtkMTimeType sources = std::max(input->GetMTime(), hierarchy->GetMTime());
  if ((edited || local) && (this->RefinementTime < sources ||
                             static_cast<vtkIdType>(this->Refinement.Parents.size()) != n))
  {
    const vtkIdType* hv = ids->GetPointer(0);
    this->Refinement = vtkMIMeshDetails::MakeRefinement(hierarchy, { hv, hv + n });
    this->RefinementTime = sources;
  }
  // The base vertices' offsets from their straight paths at t (0 elsewhere).
  std::vector<double> offsets;
  if (edited)
  {
    offsets.assign(3 * n, 0.0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType v = ids->GetValue(i);
      if (v < hierarchy->GetNumberOfBaseVertices())
      {
        paths->EvaluateOffset(v, t, offsets.data() + 3 * i);
      }
    }
  }

  auto moved = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(a->GetDataType()));
  moved->SetNumberOfComponents(3);
  moved->SetNumberOfTuples(n);
  if (local)
  {
    this->MoveWithLocalDetails(a, b, from, to, t, offsets, sources, moved);
  }
  else
  {
    // World frames: eq. (6) plus the base offsets carried down with no details.
    if (edited)
    {
      vtkMIMeshDetails::Propagate(this->Refinement, 3, offsets.data(), nullptr);
    }
    const double* o = offsets.empty() ? nullptr : offsets.data();
    if (a->GetDataType() == VTK_FLOAT)
    {
      MoveAlongPaths(Values<float>(a), Values<float>(b), t, o, n,
        vtkFloatArray::FastDownCast(moved)->GetPointer(0));
    }
    else
    {
      MoveAlongPaths(Values<double>(a), Values<double>(b), t, o, n,
        vtkDoubleArray::FastDownCast(moved)->GetPointer(0));
    }
  }

  output->CopyStructure(input);
  output->GetPointData()->CopyNormalsOff(); // the input's normals are of other points
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  vtkNew<vtkFieldData> field;
  field->ShallowCopy(input->GetFieldData());
  field->RemoveArray(vtkMIMeshArrayNames::PositionInput());
  output->SetFieldData(field);
  vtkNew<vtkPoints> points;
  points->SetData(moved);
  output->SetPoints(points);
  if (edited)
  {
    EditedPathLines(a, b, ids, paths, this->PathSamples, vtkPolyData::GetData(outputVector, 1));
  }
  return 1;
}

void vtkMIMeshInterpolate::MoveWithLocalDetails(vtkDataArray* a, vtkDataArray* b, int from, int to,
  double t, const std::vector<double>& offsets, vtkMTimeType sources, vtkDataArray* moved)
{
  const vtkIdType n = a->GetNumberOfTuples();
  LocalDetails& d = this->Local;
  if (d.Time < sources || d.From != from || d.To != to ||
      static_cast<vtkIdType>(d.ValidA.size()) != n)
  {
    // The two targets' details in the frames of their own parent edges (t does not enter).
    std::vector<double> positions(3 * n);
    for (int side = 0; side < 2; ++side)
    {
      vtkDataArray* p = side == 0 ? a : b;
      for (vtkIdType i = 0; i < n; ++i)
      {
        p->GetTuple(i, positions.data() + 3 * i);
      }
      std::vector<double>& l = side == 0 ? d.LocalA : d.LocalB;
      std::vector<double>& w = side == 0 ? d.WorldA : d.WorldB;
      l.resize(3 * n);
      w.resize(3 * n);
      vtkMIMeshDetails::ToLocalFrames(
        this->Refinement, positions.data(), l.data(), w.data(), side == 0 ? d.ValidA : d.ValidB);
    }
    d.Time = sources;
    d.From = from;
    d.To = to;
  }
  // The base vertices on their paths (the others' entries are made by the recursion).
  std::vector<double> values(3 * n, 0.0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (this->Refinement.Parents[i][0] < 0)
    {
      for (int j = 0; j < 3; ++j)
      {
        values[3 * i + j] = (1.0 - t) * d.WorldA[3 * i + j] + t * d.WorldB[3 * i + j] +
                            (offsets.empty() ? 0.0 : offsets[3 * i + j]);
      }
    }
  }
  vtkMIMeshDetails::PropagateInLocalFrames(this->Refinement, values.data(), d.LocalA.data(),
    d.WorldA.data(), d.ValidA, d.LocalB.data(), d.WorldB.data(), d.ValidB, t);
  if (auto* doubles = vtkDoubleArray::FastDownCast(moved))
  {
    std::copy(values.begin(), values.end(), doubles->GetPointer(0));
  }
  else
  {
    float* out = vtkFloatArray::FastDownCast(moved)->GetPointer(0);
    std::transform(
      values.begin(), values.end(), out, [](double x) { return static_cast<float>(x); });
  }
}

void vtkMIMeshInterpolate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Keys:";
  for (int k : this->Keys)
  {
    os << " " << k;
  }
  os << "\n" << indent << "Time: " << this->Time << "\n";
  os << indent << "DetailsFrame: " << (this->DetailsFrame == LOCAL_FRAMES ? "local" : "world")
     << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
