#include "vtkMIMeshBlend.h"

#include "vtkMIMeshCheck.h"
#include "vtkMIMeshHierarchy.h"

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

#include <algorithm>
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

// For vertex v, the other two vertices (b, c) of each face (v, b, c) around it, in the face's
// order: ring[2 i], ring[2 i + 1] for start[v] <= i < start[v + 1]. With `weld` (not empty),
// a face's corner at v counts for weld[v], the first point of v's hierarchy vertex, whose
// ring so holds the faces of all of its copies (and the copies' rings none).
template <typename Id>
void BuildRing(const Id* ids, vtkIdType n, vtkIdType numFaces, const std::vector<vtkIdType>& weld,
  std::vector<vtkIdType>& start, std::vector<vtkIdType>& ring)
{
  auto centre = [&weld](vtkIdType v) { return weld.empty() ? v : weld[v]; };
  start.assign(n + 1, 0);
  for (vtkIdType j = 0; j < 3 * numFaces; ++j)
  {
    ++start[centre(ids[j]) + 1];
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    start[v + 1] += start[v];
  }
  ring.resize(2 * start[n]);
  std::vector<vtkIdType> fill(start.begin(), start.end() - 1);
  for (vtkIdType f = 0; f < numFaces; ++f)
  {
    for (int i = 0; i < 3; ++i)
    {
      vtkIdType* corner = &ring[2 * fill[centre(ids[3 * f + i])]++];
      corner[0] = ids[3 * f + (i + 1) % 3];
      corner[1] = ids[3 * f + (i + 2) % 3];
    }
  }
}

// The values of position arrays known to be vtkFloatArray (T = float) or vtkDoubleArray.
template <typename T>
T* Values(vtkDataArray* a)
{
  return vtkAOSDataArrayTemplate<T>::FastDownCast(a)->GetPointer(0);
}

template <typename T>
std::vector<const T*> Values(const std::vector<vtkDataArray*>& arrays)
{
  std::vector<const T*> values;
  for (vtkDataArray* a : arrays)
  {
    values.push_back(Values<T>(a));
  }
  return values;
}

// sum += (b - a) x (c - d), in double whatever T is.
template <typename T>
inline void AddCross(const T* b, const T* a, const T* c, const T* d, double* sum)
{
  const double u[3] = { double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2] };
  const double e[3] = { double(c[0]) - d[0], double(c[1]) - d[1], double(c[2]) - d[2] };
  sum[0] += u[1] * e[2] - u[2] * e[1];
  sum[1] += u[2] * e[0] - u[0] * e[2];
  sum[2] += u[0] * e[1] - u[1] * e[0];
}

inline void StoreUnit(const double* s, float* normal)
{
  const double length = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  const double scale = length > 0.0 ? 1.0 / length : 0.0;
  for (int j = 0; j < 3; ++j)
  {
    normal[j] = static_cast<float>(s[j] * scale);
  }
}

// The vertex normal is the sum over the faces (a, b, c) around a of (b - a) x (c - a), twice
// the area times the unit normal. With the points of eq. (6), b - a = sum_k t_k (b^k - a^k),
// so the sum is sum_{k <= l} t_k t_l N^{kl} with, per vertex,
//   N^{kk} = sum_faces (b^k - a^k) x (c^k - a^k),
//   N^{kl} = sum_faces (b^k - a^k) x (c^l - a^l) + (b^l - a^l) x (c^k - a^k)   (k < l):
// the exact normal of the blended surface for any weights, from K (K + 1) / 2 vectors a vertex
// that a pass over the vertices reads in order, instead of the corners' scattered points.
// Beyond this many vectors a vertex, they cost more memory than they save time.
constexpr int MaximumTermsPerVertex = 10;

template <typename T>
void BuildNormalTerms(const std::vector<const T*>& positions, const vtkIdType* start,
  const vtkIdType* ring, vtkIdType n, double* terms)
{
  const int K = static_cast<int>(positions.size());
  const int numTerms = K * (K + 1) / 2;
  vtkSMPTools::For(0, n,
    [&positions, start, ring, terms, K, numTerms](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        double* term = terms + 3 * numTerms * v;
        std::fill(term, term + 3 * numTerms, 0.0);
        for (vtkIdType i = start[v]; i < start[v + 1]; ++i)
        {
          const vtkIdType b = 3 * ring[2 * i], c = 3 * ring[2 * i + 1], a = 3 * v;
          for (int k = 0, m = 0; k < K; ++k)
          {
            const T* pk = positions[k];
            for (int l = k; l < K; ++l, ++m)
            {
              const T* pl = positions[l];
              AddCross(pk + b, pk + a, pl + c, pl + a, term + 3 * m);
              if (l != k)
              {
                AddCross(pl + b, pl + a, pk + c, pk + a, term + 3 * m);
              }
            }
          }
        }
      }
    });
}

// eq. (6) over contiguous memory: out = sum_k t_k P_k, the first two inputs in one pass (all of
// them for two: no partial sums to read back), then each further one added.
template <typename T>
void BlendPositions(const std::vector<const T*>& positions, const double* w, vtkIdType n, T* out)
{
  const int K = static_cast<int>(positions.size());
  vtkSMPTools::For(0, n,
    [&positions, w, K, out](vtkIdType first, vtkIdType last)
    {
      const vtkIdType b = 3 * first, e = 3 * last;
      const T* p0 = positions[0];
      const T w0 = static_cast<T>(w[0]);
      if (K == 1)
      {
        for (vtkIdType j = b; j < e; ++j)
        {
          out[j] = w0 * p0[j];
        }
        return;
      }
      const T* p1 = positions[1];
      const T w1 = static_cast<T>(w[1]);
      for (vtkIdType j = b; j < e; ++j)
      {
        out[j] = w0 * p0[j] + w1 * p1[j];
      }
      for (int k = 2; k < K; ++k)
      {
        const T* p = positions[k];
        const T wk = static_cast<T>(w[k]);
        for (vtkIdType j = b; j < e; ++j)
        {
          out[j] += wk * p[j];
        }
      }
    });
}

// The normals from the faces' cross products on the blended points (too many inputs to keep
// their terms).
template <typename T>
void NormalsFromPoints(
  const T* points, const vtkIdType* start, const vtkIdType* ring, vtkIdType n, float* normals)
{
  vtkSMPTools::For(0, n,
    [points, start, ring, normals](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        const T* a = points + 3 * v;
        double sum[3] = { 0.0, 0.0, 0.0 };
        for (vtkIdType i = start[v]; i < start[v + 1]; ++i)
        {
          AddCross(points + 3 * ring[2 * i], a, points + 3 * ring[2 * i + 1], a, sum);
        }
        StoreUnit(sum, normals + 3 * v);
      }
    });
}

std::string Number(double x)
{
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

// Calls f with a value of the positions' type: a float for vtkFloatArray, else a double.
template <typename F>
void WithValueType(vtkDataArray* positions, F&& f)
{
  if (positions->GetDataType() == VTK_FLOAT)
  {
    f(float());
  }
  else
  {
    f(double());
  }
}

// The position arrays of `input` into `arrays`: Position(0), Position(1), ... for as long as
// they exist, all vtkDoubleArray or all vtkFloatArray. "" or why not.
std::string GetPositions(vtkPolyData* input, std::vector<vtkDataArray*>& arrays)
{
  const vtkIdType n = input->GetNumberOfPoints();
  for (int k = 0;; ++k)
  {
    const std::string name = vtkMIMeshArrayNames::Position(k);
    vtkAbstractArray* found = input->GetPointData()->GetAbstractArray(name.c_str());
    if (!found)
    {
      break;
    }
    vtkDataArray* a = vtkDoubleArray::SafeDownCast(found);
    a = a ? a : vtkFloatArray::SafeDownCast(found);
    if (!a || a->GetNumberOfComponents() != 3 || a->GetNumberOfTuples() != n)
    {
      return "the array " + name +
             " is not one 3D position per point in a vtkDoubleArray or a vtkFloatArray";
    }
    if (!arrays.empty() && a->GetDataType() != arrays[0]->GetDataType())
    {
      return "the position arrays are not of one type: " + vtkMIMeshArrayNames::Position(0) +
             " is a " + arrays[0]->GetClassName() + ", " + name + " a " + a->GetClassName() +
             " (blend all in double or all in float)";
    }
    arrays.push_back(a);
  }
  if (arrays.empty())
  {
    return std::string("the input has no position arrays (") + vtkMIMeshArrayNames::Position(0) +
           ", ...): blend a level extracted by vtkMIMeshExtractLevel";
  }
  return "";
}

// The corners around each vertex of `polys` (BuildRing) for n points, welded by `weld`: "" or
// why not.
std::string BuildRings(vtkCellArray* polys, vtkIdType n, const std::vector<vtkIdType>& weld,
  std::vector<vtkIdType>& start, std::vector<vtkIdType>& ring)
{
  const vtkIdType numFaces = polys->GetNumberOfCells();
  if (numFaces > 0 && polys->IsHomogeneous() != 3)
  {
    return "the input's faces are not all triangles";
  }
  WithConnectivity(polys, [n, numFaces, &weld, &start, &ring](auto* ids)
    { BuildRing(ids, n, numFaces, weld, start, ring); });
  return "";
}

// The unit normals of the blended surface from the terms of BuildNormalTerms: the sum over
// the pairs k <= l of t_k t_l N^{kl}.
void NormalsFromTerms(const double* terms, const double* w, int K, vtkIdType n, float* normals)
{
  const int numTerms = K * (K + 1) / 2;
  // The factor of each term: t_k t_l for the pair k <= l, in the order BuildNormalTerms uses.
  std::vector<double> factors;
  for (int k = 0; k < K; ++k)
  {
    for (int l = k; l < K; ++l)
    {
      factors.push_back(w[k] * w[l]);
    }
  }
  const double* factor = factors.data();
  vtkSMPTools::For(0, n,
    [normals, terms, factor, numTerms](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        const double* term = terms + 3 * numTerms * v;
        double sum[3] = { 0.0, 0.0, 0.0 };
        for (int m = 0; m < numTerms; ++m)
        {
          sum[0] += factor[m] * term[3 * m];
          sum[1] += factor[m] * term[3 * m + 1];
          sum[2] += factor[m] * term[3 * m + 2];
        }
        StoreUnit(sum, normals + 3 * v);
      }
    });
}

// The unit vertex normals of the blended surface: from the terms of BuildNormalTerms when
// there are (not null), else from the faces around each vertex (start, ring) on the blended
// points.
vtkSmartPointer<vtkFloatArray> BlendedNormals(const double* terms, const double* w, int K,
  vtkDataArray* blended, const vtkIdType* start, const vtkIdType* ring)
{
  const vtkIdType n = blended->GetNumberOfTuples();
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  float* nrm = normals->GetPointer(0);
  if (terms)
  {
    NormalsFromTerms(terms, w, K, n, nrm);
  }
  else
  {
    WithValueType(blended,
      [&](auto zero) { NormalsFromPoints(Values<decltype(zero)>(blended), start, ring, n, nrm); });
  }
  return normals;
}

// The output's structure, point and cell data and field data from the input, with the
// weights as the BlendWeights array and without PositionInput (the points are no input's).
void PassInput(vtkPolyData* input, const std::vector<double>& weights, vtkPolyData* output)
{
  output->CopyStructure(input);
  // The input's normals (of other points) are not passed: ComputeNormals makes new ones.
  output->GetPointData()->CopyNormalsOff();
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  vtkNew<vtkFieldData> field;
  field->ShallowCopy(input->GetFieldData());
  field->RemoveArray(vtkMIMeshArrayNames::PositionInput());
  vtkNew<vtkDoubleArray> array;
  array->SetName(vtkMIMeshArrayNames::BlendWeights());
  for (double t : weights)
  {
    array->InsertNextValue(t);
  }
  field->AddArray(array);
  output->SetFieldData(field);
}
}

// The weights of eq. (6): one per input, finite, >= 0 unless extrapolating, with a sum of 1.
// "" or why not.
std::string vtkMIMeshBlend::CheckWeights(
  const std::vector<double>& weights, int K, bool allowExtrapolation)
{
  const int given = static_cast<int>(weights.size());
  if (given != K)
  {
    return std::to_string(K) + " weights are needed (one per input), " + std::to_string(given) +
           (given == 1 ? " was" : " were") + " given";
  }
  double sum = 0.0;
  for (int k = 0; k < K; ++k)
  {
    const double t = weights[k];
    if (!std::isfinite(t))
    {
      return "weight " + std::to_string(k) + " is not a finite number (" + Number(t) + ")";
    }
    if (t < 0.0 && !allowExtrapolation)
    {
      return "weight " + std::to_string(k) + " is negative (" + Number(t) +
             "): eq. (6) blends with weights >= 0; AllowExtrapolation accepts it";
    }
    sum += t;
  }
  if (!(std::abs(sum - 1.0) <= 1e-9))
  {
    return "the weights sum to " + Number(sum) + ", not 1 (eq. (6) needs a sum of 1 within 1e-9)";
  }
  return "";
}

// The first point of each point's hierarchy vertex (HierarchyVertex), where some hierarchy
// vertex has several points (vtkMIMeshExtractLevel's atlas seams); else empty.
std::vector<vtkIdType> WeldMap(vtkPolyData* input)
{
  auto* ids = vtkIdTypeArray::SafeDownCast(
    input->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::HierarchyVertex()));
  const vtkIdType n = input->GetNumberOfPoints();
  if (!ids || ids->GetNumberOfValues() != n || n == 0)
  {
    return {};
  }
  const vtkIdType* v = ids->GetPointer(0);
  const vtkIdType top = *std::max_element(v, v + n);
  if (*std::min_element(v, v + n) < 0)
  {
    return {};
  }
  std::vector<vtkIdType> first(top + 1, -1), weld(n);
  bool copies = false;
  for (vtkIdType i = 0; i < n; ++i)
  {
    vtkIdType& f = first[v[i]];
    copies = copies || f >= 0;
    f = f < 0 ? i : f;
    weld[i] = f;
  }
  return copies ? weld : std::vector<vtkIdType>();
}

vtkMIMeshBlend::vtkMIMeshBlend()
  : AllowExtrapolation(0)
  , ComputeNormals(1)
{
}

vtkMIMeshBlend::~vtkMIMeshBlend() = default;

namespace
{
// Whether n weights can be a MIMesh's (one per input); if not, says so through `blend`.
bool WeightsFit(vtkMIMeshBlend* blend, long long n, const std::string& what)
{
  if (n <= vtkMIMeshHierarchy::GetMaximumNumberOfInputs())
  {
    return true;
  }
  vtkErrorWithObjectMacro(blend, << what << ": a MIMesh has at most "
                                 << vtkMIMeshHierarchy::GetMaximumNumberOfInputs() << " inputs");
  return false;
}
}

void vtkMIMeshBlend::SetWeights(int n, const double* weights)
{
  if (!WeightsFit(this, n, std::to_string(n) + " weights"))
  {
    return;
  }
  std::vector<double> w(weights, weights + std::max(0, n));
  if (w != this->Weights)
  {
    this->Weights = std::move(w);
    this->Modified();
  }
}

void vtkMIMeshBlend::SetNumberOfWeights(int n)
{
  if (!WeightsFit(this, n, std::to_string(n) + " weights"))
  {
    return;
  }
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
  if (!WeightsFit(this, static_cast<long long>(i) + 1, "weight index " + std::to_string(i)))
  {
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
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return refuse(badIds);
  }
  if (!input)
  {
    return refuse("no input");
  }
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<vtkDataArray*> arrays;
  std::string error = GetPositions(input, arrays);
  if (error.empty())
  {
    error = CheckWeights(this->Weights, static_cast<int>(arrays.size()), this->AllowExtrapolation);
  }
  if (!error.empty())
  {
    return refuse(error);
  }
  const int K = static_cast<int>(arrays.size());

  // For the normals: the corners around each vertex, kept while the cells are the same, and the
  // terms of the normals (BuildNormalTerms), kept while the input is; the weights enter neither.
  vtkCellArray* polys = input->GetPolys();
  const int numTerms = K * (K + 1) / 2;
  const bool termsPerVertex = numTerms <= MaximumTermsPerVertex;
  if (this->ComputeNormals &&
      (polys != this->AdjacencyCells || polys->GetMTime() != this->AdjacencyCellsTime ||
        static_cast<vtkIdType>(this->RingStart.size()) != n + 1))
  {
    this->Weld = WeldMap(input);
    if (!(error = BuildRings(polys, n, this->Weld, this->RingStart, this->Ring)).empty())
    {
      return refuse(error);
    }
    this->AdjacencyCells = polys;
    this->AdjacencyCellsTime = polys->GetMTime();
    this->TermsInput = nullptr;
  }
  if (this->ComputeNormals && termsPerVertex &&
      (input != this->TermsInput || input->GetMTime() != this->TermsInputTime ||
        static_cast<vtkIdType>(this->Terms.size()) != 3 * numTerms * n))
  {
    this->Terms.resize(3 * numTerms * n);
    WithValueType(arrays[0],
      [&](auto zero)
      {
        BuildNormalTerms(Values<decltype(zero)>(arrays), this->RingStart.data(), this->Ring.data(),
          n, this->Terms.data());
      });
    this->TermsInput = input;
    this->TermsInputTime = input->GetMTime();
  }
  else if (!termsPerVertex && !this->Terms.empty())
  {
    std::vector<double>().swap(this->Terms);
    this->TermsInput = nullptr;
  }

  // eq. (6), in the positions' type, and the normals of the blended surface.
  auto blended = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(arrays[0]->GetDataType()));
  blended->SetNumberOfComponents(3);
  blended->SetNumberOfTuples(n);
  const double* w = this->Weights.data();
  WithValueType(arrays[0],
    [&](auto zero)
    {
      using T = decltype(zero);
      BlendPositions(Values<T>(arrays), w, n, Values<T>(blended));
    });
  vtkSmartPointer<vtkFloatArray> normals;
  if (this->ComputeNormals)
  {
    normals = BlendedNormals(termsPerVertex ? this->Terms.data() : nullptr, w, K, blended,
      this->RingStart.data(), this->Ring.data());
    // A copy's ring is empty: it takes its hierarchy vertex's first point's normal.
    float* nrm = normals->GetPointer(0);
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(this->Weld.size()); ++i)
    {
      std::copy_n(nrm + 3 * this->Weld[i], 3, nrm + 3 * i);
    }
  }

  PassInput(input, this->Weights, output);
  vtkNew<vtkPoints> points;
  points->SetData(blended);
  output->SetPoints(points);
  if (normals)
  {
    output->GetPointData()->SetNormals(normals);
  }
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
