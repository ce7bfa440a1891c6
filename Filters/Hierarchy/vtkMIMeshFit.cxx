#include "vtkMIMeshFit.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshLocalFit.h"
#include "vtkMIMeshPatchLayout.h"
#include "vtkMIMeshPatchTriangles.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

vtkStandardNewMacro(vtkMIMeshFit);

namespace
{
using Vec3 = std::array<double, 3>;

std::string Id(vtkIdType i)
{
  return std::to_string(i);
}

// The weight of base vertex `corner` in the barycentric (u, v) of base face `face`, or NaN
// when it is not a corner of that face.
double CornerWeight(
  const vtkMIMeshBaseTopology& base, vtkIdType face, const double uv[2], vtkIdType corner)
{
  const auto& c = base.Face(face);
  const double w[3] = { (1.0 - uv[0]) - uv[1], uv[0], uv[1] };
  for (int i = 0; i < 3; ++i)
  {
    if (c[i] == corner)
    {
      return w[i];
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The triangles of one patch in its base face's parameter domain, binned in a uniform grid
// over [0, 1]^2 (the domain u, v >= 0, u + v <= 1 fills half of it).
struct PatchLocator : mimesh::hierarchy::PatchTriangles
{
  int Grid = 1;
  std::vector<vtkIdType> CellStart;
  std::vector<vtkIdType> CellTriangles;
  bool Usable = false; // some triangle is not flat, so that Locate always finds one

  int Cell(double x) const
  {
    return std::min(this->Grid - 1, std::max(0, static_cast<int>(std::floor(x * this->Grid))));
  }

  // Bins every triangle into the cells it overlaps, row by row: in each row of cells, the
  // x-extent of the triangle clipped to the row's slab. Not merely the cells of its bounding
  // box: a distorted patch has long slivers whose boxes cover much of the domain. Slabs and
  // extents are grown by a rounding margin, so that a point on a triangle's edge finds it.
  void Build()
  {
    constexpr double margin = 1e-12;
    const vtkIdType n = static_cast<vtkIdType>(this->Triangles.size());
    this->Grid = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
    const int g = this->Grid;
    std::vector<std::pair<vtkIdType, vtkIdType>> entries; // (cell, triangle)
    entries.reserve(4 * n);
    for (vtkIdType t = 0; t < n; ++t)
    {
      const auto& p = this->Uv[t];
      const int y0 = this->Cell(std::min({ p[1], p[3], p[5] }) - margin);
      const int y1 = this->Cell(std::max({ p[1], p[3], p[5] }) + margin);
      for (int y = y0; y <= y1; ++y)
      {
        const double slab[2] = { static_cast<double>(y) / g - margin,
          static_cast<double>(y + 1) / g + margin };
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (int i = 0; i < 3; ++i)
        {
          const double xi = p[2 * i], yi = p[2 * i + 1];
          if (yi >= slab[0] && yi <= slab[1])
          {
            lo = std::min(lo, xi);
            hi = std::max(hi, xi);
          }
          const int j = (i + 1) % 3;
          const double xj = p[2 * j], yj = p[2 * j + 1];
          for (double line : slab)
          {
            if ((yi - line) * (yj - line) < 0.0)
            {
              const double x = xi + (line - yi) * (xj - xi) / (yj - yi);
              lo = std::min(lo, x);
              hi = std::max(hi, x);
            }
          }
        }
        if (lo > hi)
        {
          continue;
        }
        for (int x = this->Cell(lo - margin); x <= this->Cell(hi + margin); ++x)
        {
          entries.emplace_back(static_cast<vtkIdType>(y) * g + x, t);
        }
      }
    }
    this->CellStart.assign(static_cast<size_t>(g) * g + 1, 0);
    for (const auto& [cell, t] : entries)
    {
      ++this->CellStart[cell + 1];
    }
    for (size_t c = 1; c < this->CellStart.size(); ++c)
    {
      this->CellStart[c] += this->CellStart[c - 1];
    }
    this->CellTriangles.resize(entries.size());
    std::vector<vtkIdType> fill(this->CellStart.begin(), this->CellStart.end() - 1);
    for (const auto& [cell, t] : entries)
    {
      this->CellTriangles[fill[cell]++] = t;
    }
    double b[3];
    this->Usable = false;
    for (vtkIdType t = 0; t < n && !this->Usable; ++t)
    {
      this->Usable = this->Barycentric(t, 0.0, 0.0, b);
    }
  }

  // Barycentric coordinates of (u, v) in triangle t; false when it is flat.
  bool Barycentric(vtkIdType t, double u, double v, double b[3]) const
  {
    const auto& p = this->Uv[t];
    const double x1 = p[2] - p[0], y1 = p[3] - p[1], x2 = p[4] - p[0], y2 = p[5] - p[1];
    const double d = x1 * y2 - x2 * y1;
    if (!(std::abs(d) > 1e-300))
    {
      return false;
    }
    const double du = u - p[0], dv = v - p[1];
    b[1] = (du * y2 - x2 * dv) / d;
    b[2] = (x1 * dv - du * y1) / d;
    b[0] = 1.0 - b[1] - b[2];
    return true;
  }

  // The triangle that holds (u, v) and the barycentric coordinates there (eq. (2)); when no
  // triangle holds it, the nearest one of the 3 x 3 cells around (every triangle if those
  // are empty) with clamped coordinates, and `fallback` set. Needs a triangle that is not
  // flat (Usable).
  vtkIdType Locate(double u, double v, double b[3], bool& fallback, vtkIdType& tested) const
  {
    constexpr double inside = -1e-12;
    const int cx = this->Cell(u), cy = this->Cell(v);
    vtkIdType best = -1;
    double bestMin = -std::numeric_limits<double>::infinity();
    double trial[3];
    auto consider = [&](vtkIdType t)
    {
      ++tested;
      if (this->Barycentric(t, u, v, trial))
      {
        const double m = std::min({ trial[0], trial[1], trial[2] });
        if (m > bestMin)
        {
          bestMin = m;
          best = t;
          std::copy(trial, trial + 3, b);
        }
      }
    };
    const size_t c = static_cast<size_t>(cy) * this->Grid + cx;
    for (vtkIdType i = this->CellStart[c]; i < this->CellStart[c + 1]; ++i)
    {
      consider(this->CellTriangles[i]);
      if (bestMin >= inside)
      {
        fallback = false;
        return best;
      }
    }
    for (int y = std::max(0, cy - 1); y <= std::min(this->Grid - 1, cy + 1); ++y)
    {
      for (int x = std::max(0, cx - 1); x <= std::min(this->Grid - 1, cx + 1); ++x)
      {
        const size_t n = static_cast<size_t>(y) * this->Grid + x;
        for (vtkIdType i = this->CellStart[n]; i < this->CellStart[n + 1]; ++i)
        {
          consider(this->CellTriangles[i]);
        }
      }
    }
    if (best < 0)
    {
      for (vtkIdType t = 0; t < static_cast<vtkIdType>(this->Triangles.size()); ++t)
      {
        consider(t);
      }
    }
    fallback = bestMin < inside;
    if (fallback && best >= 0)
    {
      double sum = 0.0;
      for (int i = 0; i < 3; ++i)
      {
        b[i] = std::max(0.0, b[i]);
        sum += b[i];
      }
      for (int i = 0; i < 3; ++i)
      {
        b[i] /= sum;
      }
    }
    return best;
  }
};

// A base edge's curve on one input: its points in order of t (0 at the smaller base vertex).
struct CurveSamples
{
  std::vector<double> T;
  std::vector<vtkIdType> Points;
};

// What one input needs to place vertices.
struct InputLocator
{
  std::vector<Vec3> Points;
  std::vector<vtkIdType> Corner;
  std::vector<PatchLocator> Patches;
  std::vector<CurveSamples> Curves;

  void PlaceOnCurve(vtkIdType e, double t, double p[3]) const
  {
    const CurveSamples& c = this->Curves[e];
    const size_t n = c.T.size();
    size_t i = std::upper_bound(c.T.begin(), c.T.end(), t) - c.T.begin();
    i = std::min(n - 2, i == 0 ? 0 : i - 1);
    const double span = c.T[i + 1] - c.T[i];
    const double a = span > 0.0 ? std::min(1.0, std::max(0.0, (t - c.T[i]) / span)) : 0.0;
    const Vec3& p0 = this->Points[c.Points[i]];
    const Vec3& p1 = this->Points[c.Points[i + 1]];
    for (int j = 0; j < 3; ++j)
    {
      p[j] = (1.0 - a) * p0[j] + a * p1[j];
    }
  }

  // eq. (2) in the patch of base face f; true when a fallback was needed.
  bool PlaceInPatch(vtkIdType f, const double uv[2], double p[3], vtkIdType& tested) const
  {
    const PatchLocator& patch = this->Patches[f];
    double b[3];
    bool fallback = false;
    const vtkIdType t = patch.Locate(uv[0], uv[1], b, fallback, tested);
    const auto& tri = patch.Triangles[t];
    for (int j = 0; j < 3; ++j)
    {
      p[j] = b[0] * this->Points[tri[0]][j] + b[1] * this->Points[tri[1]][j] +
             b[2] * this->Points[tri[2]][j];
    }
    return fallback;
  }
};

vtkIdTypeArray* IdArray(vtkFieldData* data, const char* name)
{
  auto* a = vtkIdTypeArray::SafeDownCast(data->GetAbstractArray(name));
  return a && a->GetNumberOfComponents() == 1 ? a : nullptr;
}

// Gathers input k's points, corners, curves and patch triangles (serial), from its patch
// layout (vtkMIMeshPatchLayout, which checked the patches) and its parameters; the grids are
// built afterwards, in parallel. Returns an error message, or empty.
std::string GatherInput(vtkPolyData* mesh, int k, vtkMIMeshBaseTopology* base, InputLocator& in)
{
  const std::string input = "input " + std::to_string(k);
  if (!mesh)
  {
    return input + " is not a vtkPolyData";
  }
  auto* faceIds = IdArray(mesh->GetPointData(), vtkMIMeshArrayNames::BaseFace());
  auto* coordinates = vtkDoubleArray::SafeDownCast(
    mesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::BaseCoordinates()));
  auto* cornerIds = IdArray(mesh->GetPointData(), vtkMIMeshArrayNames::CornerId());
  auto* curveIds = IdArray(mesh->GetPointData(), vtkMIMeshArrayNames::CurveId());
  auto* patchIds = IdArray(mesh->GetCellData(), vtkMIMeshArrayNames::PatchId());
  if (!faceIds || !coordinates || coordinates->GetNumberOfComponents() != 2 || !cornerIds ||
      !curveIds || !patchIds)
  {
    return input + " is not parameterized: it needs the point arrays " +
           vtkMIMeshArrayNames::BaseFace() + ", " + vtkMIMeshArrayNames::BaseCoordinates() + ", " +
           vtkMIMeshArrayNames::CornerId() + ", " + vtkMIMeshArrayNames::CurveId() +
           " and the cell array " + vtkMIMeshArrayNames::PatchId() +
           " (as vtkMIMeshParameterize writes them)";
  }
  std::string error;
  vtkMIMeshPatchLayout* layout = vtkMIMeshPatchLayout::Get(mesh, base, error);
  if (!layout)
  {
    return input + ": " + error;
  }
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  const vtkIdType numFaces = base->GetNumberOfFaces();
  in.Points.resize(numPoints);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    mesh->GetPoint(i, in.Points[i].data());
    const vtkIdType face = faceIds->GetValue(i);
    double uv[2];
    coordinates->GetTypedTuple(i, uv);
    if (face < -1 || face >= numFaces)
    {
      return input + ": point " + Id(i) + " has BaseFace " + Id(face) +
             ", out of the base mesh's range";
    }
    if (face >= 0 && !(std::isfinite(uv[0]) && std::isfinite(uv[1])))
    {
      return input + ": point " + Id(i) + " has a parameter that is not a finite number";
    }
  }
  in.Corner.resize(base->GetNumberOfVertices());
  for (vtkIdType v = 0; v < base->GetNumberOfVertices(); ++v)
  {
    in.Corner[v] = layout->GetCornerPoint(v);
  }
  // Each curve's points in order from Edge(e).first, with t their parameter: the weight of
  // Edge(e).second in their base face.
  in.Curves.assign(base->GetNumberOfEdges(), {});
  for (vtkIdType e = 0; e < base->GetNumberOfEdges(); ++e)
  {
    const std::vector<vtkIdType>& curve = layout->GetCurve(e);
    CurveSamples& c = in.Curves[e];
    c.Points = curve;
    c.T.assign(curve.size(), 0.0);
    c.T.back() = 1.0;
    for (size_t j = 1; j + 1 < curve.size(); ++j)
    {
      const vtkIdType i = curve[j], face = faceIds->GetValue(i);
      double uv[2];
      coordinates->GetTypedTuple(i, uv);
      c.T[j] = face < 0 ? std::numeric_limits<double>::quiet_NaN()
                        : CornerWeight(*base, face, uv, base->Edge(e).second);
      if (!std::isfinite(c.T[j]))
      {
        return input + ": point " + Id(i) + " on the curve of base edge " + Id(e) +
               " has its parameter in base face " + Id(face) + ", which does not have that edge";
      }
    }
  }

  // Triangles, each corner's (u, v) in the triangle's own patch.
  return mimesh::hierarchy::GatherPatchTriangles(
    layout, base, faceIds, coordinates, input, in.Patches);
}

// Step 3: places vertices [first, last) of the hierarchy on every input.
struct PlaceVertices
{
  vtkMIMeshHierarchy* Hierarchy;
  const std::vector<InputLocator>& Inputs;
  std::vector<double*> Positions;
  std::atomic<vtkIdType>& Fallbacks;
  std::atomic<vtkIdType>& Locates;
  std::atomic<vtkIdType>& Tested;

  void operator()(vtkIdType first, vtkIdType last) const
  {
    const vtkMIMeshBaseTopology& base = *this->Hierarchy->GetBaseTopology();
    vtkIdType fallbacks = 0, locates = 0, tested = 0;
    for (vtkIdType v = first; v < last; ++v)
    {
      const int kind = this->Hierarchy->GetVertexBaseKind(v);
      const vtkIdType element = this->Hierarchy->GetVertexBaseElement(v);
      double uv[2];
      this->Hierarchy->GetVertexParameter(v, uv);
      const double t =
        kind == vtkMIMeshHierarchy::ON_BASE_EDGE
          ? CornerWeight(base, this->Hierarchy->GetVertexBaseFace(v), uv, base.Edge(element).second)
          : 0.0;
      for (size_t k = 0; k < this->Inputs.size(); ++k)
      {
        const InputLocator& in = this->Inputs[k];
        double* p = this->Positions[k] + 3 * v;
        if (kind == vtkMIMeshHierarchy::ON_BASE_VERTEX)
        {
          std::copy_n(in.Points[in.Corner[element]].begin(), 3, p);
        }
        else if (kind == vtkMIMeshHierarchy::ON_BASE_EDGE)
        {
          in.PlaceOnCurve(element, t, p);
        }
        else
        {
          fallbacks += in.PlaceInPatch(element, uv, p, tested) ? 1 : 0;
          ++locates;
        }
      }
    }
    this->Fallbacks += fallbacks;
    this->Locates += locates;
    this->Tested += tested;
  }
};
// Step 1: the K parameterized inputs, in order, and the output's base (with what the base mesh
// knows of the inputs). Returns the refusal, or empty.
std::string ConnectInputs(vtkInformationVector* port1, vtkPolyData* baseMesh,
  vtkMIMeshHierarchy* output, std::vector<vtkPolyData*>& meshes)
{
  const int K = port1->GetNumberOfInformationObjects();
  if (auto* corresponding = vtkIdTypeArray::SafeDownCast(
        baseMesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::CorrespondingVertex())))
  {
    if (corresponding->GetNumberOfComponents() != K)
    {
      return "the base mesh has correspondences for " +
             std::to_string(corresponding->GetNumberOfComponents()) + " inputs, " +
             std::to_string(K) + " parameterized inputs are connected";
    }
  }
  meshes.assign(K, nullptr);
  for (int k = 0; k < K; ++k)
  {
    meshes[k] = vtkPolyData::GetData(port1, k);
    auto* index = meshes[k] ? vtkIntArray::SafeDownCast(meshes[k]->GetFieldData()->GetAbstractArray(
                                vtkMIMeshArrayNames::InputIndex()))
                            : nullptr;
    if (index && index->GetNumberOfValues() == 1 && index->GetValue(0) != k)
    {
      return "connection " + std::to_string(k) + " on port 1 is input " +
             std::to_string(index->GetValue(0)) + " (its " + vtkMIMeshArrayNames::InputIndex() +
             "): connect the inputs in order";
    }
  }
  if (!output->InitializeBase(baseMesh, K))
  {
    return output->GetLastError();
  }
  // What the base mesh knows of the inputs goes with the MIMesh (and into its file): the
  // input file names, the mid-points, and each base vertex's vertex on every input.
  for (const char* name :
    { vtkMIMeshArrayNames::InputFiles(), vtkMIMeshArrayNames::EdgeMidPoints() })
  {
    if (vtkAbstractArray* array = baseMesh->GetFieldData()->GetAbstractArray(name))
    {
      output->GetFieldData()->AddArray(array);
    }
  }
  if (vtkAbstractArray* ids =
        baseMesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::CorrespondingVertex()))
  {
    output->GetFieldData()->AddArray(ids);
  }
  return {};
}

// Step 2: each input's points, corners, curves and patch grids (in parallel). Returns the
// refusal, or empty.
std::string BuildLocators(const std::vector<vtkPolyData*>& meshes, vtkMIMeshBaseTopology* topology,
  std::vector<InputLocator>& inputs)
{
  const int K = static_cast<int>(meshes.size());
  inputs.resize(K);
  for (int k = 0; k < K; ++k)
  {
    const std::string error = GatherInput(meshes[k], k, topology, inputs[k]);
    if (!error.empty())
    {
      return error;
    }
  }
  const vtkIdType numFaces = topology->GetNumberOfFaces();
  vtkSMPTools::For(0, K * numFaces,
    [&inputs, numFaces](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = first; i < last; ++i)
      {
        inputs[i / numFaces].Patches[i % numFaces].Build();
      }
    });
  for (int k = 0; k < K; ++k)
  {
    for (vtkIdType f = 0; f < numFaces; ++f)
    {
      if (!inputs[k].Patches[f].Usable)
      {
        return "input " + std::to_string(k) + ": every parameter triangle of patch " + Id(f) +
               " is flat (a degenerate parameterization has no inverse for eq. (2))";
      }
    }
  }
  return {};
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshFit::vtkMIMeshFit()
  : Level(3)
  , LocalFitting(0)
  , Epsilon(0.01)
  , MaximumLevel(8)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

vtkMIMeshFit::~vtkMIMeshFit() = default;

vtkMIMeshHierarchy* vtkMIMeshFit::GetOutput()
{
  return vtkMIMeshHierarchy::SafeDownCast(this->GetOutputDataObject(0));
}

double vtkMIMeshFit::GetLevelTime(int level) const
{
  return level >= 0 && level < static_cast<int>(this->LevelTimes.size()) ? this->LevelTimes[level]
                                                                         : 0.0;
}

int vtkMIMeshFit::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
    // Optional for the executive, so that no input is refused here, with this filter's words.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkMIMeshFit::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkMIMeshHierarchy");
  return 1;
}

int vtkMIMeshFit::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMIMeshHierarchy::MakeOutput(outputVector);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMIMeshFit::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* baseMesh = vtkPolyData::GetData(inputVector[0], 0);
  vtkMIMeshHierarchy* output = vtkMIMeshHierarchy::GetData(outputVector, 0);
  this->LastError.clear();
  this->LocateFallbacks = 0;
  this->Locates = 0;
  this->TrianglesTested = 0;
  this->LocatorTime = 0.0;
  this->LevelTimes.assign(this->Level + 1, 0.0);
  this->ErrorSplits = this->ClosureSplits = this->AngleSplits = 0;
  this->LocalTime = 0.0;
  this->FaceErrors.clear();
  this->FaceInputErrors.clear();
  this->SoleAskers.clear();
  this->LeafInputErrors.clear();
  auto refuse = [this, output](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  auto abort = [this, output]()
  {
    output->Initialize();
    return 1;
  };
  if (!baseMesh)
  {
    return refuse("no base mesh on input port 0");
  }
  if (inputVector[1]->GetNumberOfInformationObjects() < 1)
  {
    return refuse("no parameterized input on port 1");
  }
  if (this->LocalFitting && !(this->Epsilon > 0.0 && std::isfinite(this->Epsilon)))
  {
    return refuse(
      "the local fitting's epsilon is " + std::to_string(this->Epsilon) +
      ": it must be a number greater than 0 (a fraction of each input's bounding-box diagonal)");
  }
  if (this->LocalFitting && this->MaximumNumberOfFaces > 0 &&
      this->MaximumNumberOfFaces < baseMesh->GetNumberOfPolys())
  {
    return refuse("the local fitting's face budget " + std::to_string(this->MaximumNumberOfFaces) +
                  " is under the base mesh's " + std::to_string(baseMesh->GetNumberOfPolys()) +
                  " faces");
  }
  if (this->LocalFitting && this->MaximumLevel < this->Level)
  {
    return refuse("the local fitting's maximum level " + std::to_string(this->MaximumLevel) +
                  " is under the uniform level " + std::to_string(this->Level) + " it starts from");
  }

  // 1. Inputs.
  std::vector<vtkPolyData*> meshes;
  std::string error = ConnectInputs(inputVector[1], baseMesh, output, meshes);
  if (!error.empty())
  {
    return refuse(error);
  }
  const int K = static_cast<int>(meshes.size());
  vtkMIMeshBaseTopology* topology = output->GetBaseTopology();
  const vtkMIMeshBaseTopology& base = *topology;
  {
    // V = V0 + E0 (2^n - 1) + F0 (2^n - 1)(2^n - 2) / 2 at level n; F0 (4^(n+1) - 1) / 3 faces.
    const vtkIdType s = vtkIdType(1) << this->Level;
    output->Reserve(base.GetNumberOfVertices() + base.GetNumberOfEdges() * (s - 1) +
                      base.GetNumberOfFaces() * (s - 1) * (s - 2) / 2,
      base.GetNumberOfFaces() * (4 * s * s - 1) / 3);
  }

  // 2. Location structures.
  const auto start = std::chrono::steady_clock::now();
  std::vector<InputLocator> inputs;
  error = BuildLocators(meshes, topology, inputs);
  if (!error.empty())
  {
    return refuse(error);
  }
  this->LocatorTime =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  this->UpdateProgress(0.1);
  if (this->GetAbortExecute())
  {
    return abort();
  }

  // 3. Level 0, then each level: split every face of the level above, place the new vertices.
  std::atomic<vtkIdType> fallbacks(0), locates(0), tested(0);
  auto place = [&](vtkIdType first, vtkIdType last)
  {
    std::vector<double*> positions(K);
    for (int k = 0; k < K; ++k)
    {
      positions[k] = output->GetPositions(k)->GetPointer(0);
    }
    vtkSMPTools::For(
      first, last, PlaceVertices{ output, inputs, positions, fallbacks, locates, tested });
  };
  place(0, output->GetNumberOfVertices());
  double work = 0.0, done = 0.0;
  for (int l = 1; l <= this->Level; ++l)
  {
    work += std::pow(4.0, l);
  }
  vtkIdType levelFirst = 0, levelLast = output->GetNumberOfFaces();
  for (int l = 1; l <= this->Level; ++l)
  {
    const auto levelStart = std::chrono::steady_clock::now();
    const vtkIdType firstVertex = output->GetNumberOfVertices();
    for (vtkIdType f = levelFirst; f < levelLast; ++f)
    {
      output->Subdivide(f);
    }
    levelFirst = levelLast;
    levelLast = output->GetNumberOfFaces();
    place(firstVertex, output->GetNumberOfVertices());
    this->LevelTimes[l] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - levelStart).count();
    done += std::pow(4.0, l);
    // With local fitting to come, the uniform levels take the progress to one half.
    this->UpdateProgress(0.1 + (this->LocalFitting ? 0.4 : 0.9) * done / work);
    if (this->GetAbortExecute())
    {
      return abort();
    }
  }
  // 4. Local fitting from there (section 3.3, steps 1-5).
  if (this->LocalFitting && !this->FitLocally(output, meshes, place))
  {
    return abort();
  }
  this->LocateFallbacks = fallbacks;
  this->Locates = locates;
  this->TrianglesTested = tested;
  if (this->Level == 0 || this->LocalFitting)
  {
    this->UpdateProgress(1.0);
  }
  return 1;
}

// Step 4 (section 3.3, steps 1-5) on `output`, fitted uniformly to Level and placed; false when
// aborted.
bool vtkMIMeshFit::FitLocally(vtkMIMeshHierarchy* output, const std::vector<vtkPolyData*>& meshes,
  const std::function<void(vtkIdType, vtkIdType)>& place)
{
  const auto localStart = std::chrono::steady_clock::now();
  std::vector<vtkMIMeshLocalFit::Samples> samples;
  for (vtkPolyData* mesh : meshes)
  {
    samples.push_back(vtkMIMeshLocalFit::Gather(mesh));
  }
  const auto progress = [this](int round)
  {
    this->UpdateProgress(std::min(0.99, 0.5 + 0.05 * round));
    return !this->GetAbortExecute();
  };
  vtkMIMeshLocalFit::Settings settings;
  settings.Epsilon = this->Epsilon;
  settings.MaximumLevel = this->MaximumLevel;
  settings.MaximumNumberOfFaces = this->MaximumNumberOfFaces;
  settings.MinimumClosureAngle = this->MinimumClosureAngle;
  const auto result = this->MaximumNumberOfFaces > 0
                        ? vtkMIMeshLocalFit::RefineToBudget(output, samples, settings, place,
                            progress, this->FaceErrors, this->FaceInputErrors)
                        : vtkMIMeshLocalFit::Refine(output, samples, settings, place, progress,
                            this->FaceErrors, this->FaceInputErrors);
  if (result.Aborted)
  {
    return false;
  }
  this->ErrorSplits = result.Splits;
  this->ClosureSplits = result.ClosureSplits;
  this->AngleSplits = result.AngleSplits;
  this->SoleAskers = result.SoleAsker;
  this->SoleAskers.resize(meshes.size(), 0);
  this->LeafInputErrors.assign(meshes.size(), {});
  for (vtkIdType f = 0; f < output->GetNumberOfFaces(); ++f)
  {
    for (int k = 0; k < static_cast<int>(meshes.size()) && output->GetFaceNumberOfChildren(f) == 0;
         ++k)
    {
      this->LeafInputErrors[k].push_back(this->GetFaceInputError(f, k));
    }
  }
  for (auto& errors : this->LeafInputErrors)
  {
    std::sort(errors.begin(), errors.end());
  }
  vtkNew<vtkDoubleArray> record;
  record->SetName(vtkMIMeshArrayNames::LocalFit());
  record->SetNumberOfComponents(4);
  const double values[4] = { this->Epsilon, static_cast<double>(this->MaximumLevel),
    static_cast<double>(this->MaximumNumberOfFaces), this->MinimumClosureAngle };
  record->InsertNextTuple(values);
  output->GetFieldData()->AddArray(record);
  this->LocalTime =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - localStart).count();
  return true;
}

double vtkMIMeshFit::GetFaceError(vtkIdType face) const
{
  return face >= 0 && face < static_cast<vtkIdType>(this->FaceErrors.size())
           ? this->FaceErrors[face]
           : std::numeric_limits<double>::quiet_NaN();
}

vtkIdType vtkMIMeshFit::GetNumberOfSplitsAskedByInputAlone(int k) const
{
  return k >= 0 && k < static_cast<int>(this->SoleAskers.size()) ? this->SoleAskers[k] : 0;
}

double vtkMIMeshFit::GetLeafInputErrorQuantile(int k, double q) const
{
  if (k < 0 || k >= static_cast<int>(this->LeafInputErrors.size()) ||
      this->LeafInputErrors[k].empty() || !(q >= 0.0 && q <= 1.0))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const std::vector<double>& e = this->LeafInputErrors[k];
  return e[static_cast<size_t>(std::lround(q * static_cast<double>(e.size() - 1)))];
}

double vtkMIMeshFit::GetFaceInputError(vtkIdType face, int k) const
{
  const size_t K =
    this->FaceErrors.empty() ? 0 : this->FaceInputErrors.size() / this->FaceErrors.size();
  return face >= 0 && k >= 0 && static_cast<size_t>(k) < K &&
             face < static_cast<vtkIdType>(this->FaceErrors.size())
           ? this->FaceInputErrors[face * K + k]
           : std::numeric_limits<double>::quiet_NaN();
}

//------------------------------------------------------------------------------
void vtkMIMeshFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "LocalFitting: " << this->LocalFitting << "\n";
  os << indent << "Epsilon: " << this->Epsilon << "\n";
  os << indent << "MaximumLevel: " << this->MaximumLevel << "\n";
  os << indent << "MaximumNumberOfFaces: " << this->MaximumNumberOfFaces << "\n";
  os << indent << "MinimumClosureAngle: " << this->MinimumClosureAngle << "\n";
  os << indent << "LocateFallbacks: " << this->LocateFallbacks << "\n";
  os << indent << "MeanTrianglesTested: " << this->GetMeanTrianglesTested() << "\n";
  os << indent << "LocatorTime: " << this->LocatorTime << " s\n";
  for (size_t l = 1; l < this->LevelTimes.size(); ++l)
  {
    os << indent << "LevelTime(" << l << "): " << this->LevelTimes[l] << " s\n";
  }
  os << indent << "LastError: " << this->LastError << "\n";
}
