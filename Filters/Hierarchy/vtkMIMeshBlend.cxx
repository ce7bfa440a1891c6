#include "vtkMIMeshBlend.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkMIMeshBlend);

namespace
{
// Calls f with the raw connectivity ids of `cells` (32 or 64 bit storage).
template <typename F>
void WithConnectivity(vtkCellArray* cells, F&& f)
{
  if (cells->IsStorage64Bit())
  {
    f(cells->GetConnectivityArray64()->GetPointer(0));
  }
  else
  {
    f(cells->GetConnectivityArray32()->GetPointer(0));
  }
}

std::string Number(double x)
{
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}
}

vtkMIMeshBlend::vtkMIMeshBlend()
  : AllowExtrapolation(0)
  , ComputeNormals(1)
{
}

vtkMIMeshBlend::~vtkMIMeshBlend() = default;

void vtkMIMeshBlend::SetWeights(int n, const double* weights)
{
  std::vector<double> w(weights, weights + std::max(0, n));
  if (w != this->Weights)
  {
    this->Weights = std::move(w);
    this->Modified();
  }
}

void vtkMIMeshBlend::SetNumberOfWeights(int n)
{
  if (n >= 0 && n != this->GetNumberOfWeights())
  {
    this->Weights.resize(n, 0.0);
    this->Modified();
  }
}

void vtkMIMeshBlend::SetWeight(int i, double t)
{
  if (i < 0)
  {
    vtkErrorMacro(<< "weight index " << i << " is negative");
    return;
  }
  if (i >= this->GetNumberOfWeights())
  {
    this->Weights.resize(i + 1, 0.0);
  }
  else if (this->Weights[i] == t)
  {
    return;
  }
  this->Weights[i] = t;
  this->Modified();
}

double vtkMIMeshBlend::GetWeight(int i) const
{
  return i >= 0 && i < this->GetNumberOfWeights() ? this->Weights[i] : 0.0;
}

int vtkMIMeshBlend::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  auto refuse = [this, output](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  if (!input)
  {
    return refuse("no input");
  }

  // The position arrays: Position(0), Position(1), ... for as long as they exist.
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<const double*> positions;
  for (int k = 0;; ++k)
  {
    vtkAbstractArray* found =
      input->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::Position(k).c_str());
    if (!found)
    {
      break;
    }
    auto* a = vtkDoubleArray::SafeDownCast(found);
    if (!a || a->GetNumberOfComponents() != 3 || a->GetNumberOfTuples() != n)
    {
      return refuse("the array " + vtkMIMeshArrayNames::Position(k) +
                    " is not one 3D position per point in a vtkDoubleArray");
    }
    positions.push_back(a->GetPointer(0));
  }
  const int K = static_cast<int>(positions.size());
  if (K == 0)
  {
    return refuse(std::string("the input has no position arrays (") +
                  vtkMIMeshArrayNames::Position(0) +
                  ", ...): blend a level extracted by vtkMIMeshExtractLevel");
  }

  // The weights of eq. (6).
  if (this->GetNumberOfWeights() != K)
  {
    return refuse(std::to_string(K) + " weights are needed (one per input), " +
                  std::to_string(this->GetNumberOfWeights()) +
                  (this->GetNumberOfWeights() == 1 ? " was" : " were") + " given");
  }
  double sum = 0.0;
  for (int k = 0; k < K; ++k)
  {
    const double t = this->Weights[k];
    if (!std::isfinite(t))
    {
      return refuse("weight " + std::to_string(k) + " is not a finite number (" + Number(t) + ")");
    }
    if (t < 0.0 && !this->AllowExtrapolation)
    {
      return refuse("weight " + std::to_string(k) + " is negative (" + Number(t) +
                    "): eq. (6) blends with weights >= 0; AllowExtrapolation accepts it");
    }
    sum += t;
  }
  if (!(std::abs(sum - 1.0) <= 1e-9))
  {
    return refuse(
      "the weights sum to " + Number(sum) + ", not 1 (eq. (6) needs a sum of 1 within 1e-9)");
  }

  // eq. (6), input by input over contiguous memory: out = sum_k t_k P_k.
  vtkNew<vtkDoubleArray> blended;
  blended->SetNumberOfComponents(3);
  blended->SetNumberOfTuples(n);
  double* out = blended->GetPointer(0);
  const double* w = this->Weights.data();
  vtkSMPTools::For(0, n,
    [out, w, K, &positions](vtkIdType first, vtkIdType last)
    {
      const vtkIdType b = 3 * first, e = 3 * last;
      const double* p0 = positions[0];
      const double w0 = w[0];
      for (vtkIdType j = b; j < e; ++j)
      {
        out[j] = w0 * p0[j];
      }
      for (int k = 1; k < K; ++k)
      {
        const double* p = positions[k];
        const double wk = w[k];
        for (vtkIdType j = b; j < e; ++j)
        {
          out[j] += wk * p[j];
        }
      }
    });

  output->CopyStructure(input);
  // The input's normals (of other points) are not passed: ComputeNormals makes new ones.
  output->GetPointData()->CopyNormalsOff();
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  vtkNew<vtkFieldData> field;
  field->ShallowCopy(input->GetFieldData());
  field->RemoveArray(vtkMIMeshArrayNames::PositionInput());
  vtkNew<vtkDoubleArray> weights;
  weights->SetName(vtkMIMeshArrayNames::BlendWeights());
  for (double t : this->Weights)
  {
    weights->InsertNextValue(t);
  }
  field->AddArray(weights);
  output->SetFieldData(field);
  vtkNew<vtkPoints> points;
  points->SetData(blended);
  output->SetPoints(points);

  if (!this->ComputeNormals)
  {
    return 1;
  }
  // The faces around each vertex, kept while the cells are the same.
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType numFaces = polys->GetNumberOfCells();
  if (polys != this->AdjacencyCells || polys->GetMTime() != this->AdjacencyCellsTime ||
      static_cast<vtkIdType>(this->VertexFaceStart.size()) != n + 1)
  {
    if (numFaces > 0 && polys->IsHomogeneous() != 3)
    {
      return refuse("the input's faces are not all triangles");
    }
    this->VertexFaceStart.assign(n + 1, 0);
    auto adjacency = [this, n, numFaces](auto* ids)
    {
      for (vtkIdType j = 0; j < 3 * numFaces; ++j)
      {
        ++this->VertexFaceStart[ids[j] + 1];
      }
      for (vtkIdType v = 0; v < n; ++v)
      {
        this->VertexFaceStart[v + 1] += this->VertexFaceStart[v];
      }
      this->VertexFaces.resize(this->VertexFaceStart[n]);
      std::vector<vtkIdType> fill(this->VertexFaceStart.begin(), this->VertexFaceStart.end() - 1);
      for (vtkIdType j = 0; j < 3 * numFaces; ++j)
      {
        this->VertexFaces[fill[ids[j]]++] = j / 3;
      }
    };
    WithConnectivity(polys, adjacency);
    this->AdjacencyCells = polys;
    this->AdjacencyCellsTime = polys->GetMTime();
  }
  // Per face: the cross product of two edges (twice the area times the unit normal).
  this->FaceNormals.resize(3 * numFaces);
  double* faceNormals = this->FaceNormals.data();
  auto faces = [&](auto* ids)
  {
    vtkSMPTools::For(0, numFaces,
      [faceNormals, out, ids](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType f = first; f < last; ++f)
        {
          const double* a = out + 3 * ids[3 * f];
          const double* b = out + 3 * ids[3 * f + 1];
          const double* c = out + 3 * ids[3 * f + 2];
          const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
          const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
          faceNormals[3 * f] = u[1] * v[2] - u[2] * v[1];
          faceNormals[3 * f + 1] = u[2] * v[0] - u[0] * v[2];
          faceNormals[3 * f + 2] = u[0] * v[1] - u[1] * v[0];
        }
      });
  };
  WithConnectivity(polys, faces);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  float* nrm = normals->GetPointer(0);
  const vtkIdType* start = this->VertexFaceStart.data();
  const vtkIdType* around = this->VertexFaces.data();
  vtkSMPTools::For(0, n,
    [nrm, start, around, faceNormals](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        double s[3] = { 0.0, 0.0, 0.0 };
        for (vtkIdType i = start[v]; i < start[v + 1]; ++i)
        {
          const double* fn = faceNormals + 3 * around[i];
          s[0] += fn[0];
          s[1] += fn[1];
          s[2] += fn[2];
        }
        const double length = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        const double scale = length > 0.0 ? 1.0 / length : 0.0;
        for (int j = 0; j < 3; ++j)
        {
          nrm[3 * v + j] = static_cast<float>(s[j] * scale);
        }
      }
    });
  output->GetPointData()->SetNormals(normals);
  return 1;
}

void vtkMIMeshBlend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Weights:";
  for (double t : this->Weights)
  {
    os << " " << t;
  }
  os << "\n";
  os << indent << "AllowExtrapolation: " << this->AllowExtrapolation << "\n";
  os << indent << "ComputeNormals: " << this->ComputeNormals << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
