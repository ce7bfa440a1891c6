#include "vtkMIMeshParameterize.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshBiCGSTAB.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshMultigrid.h"
#include "vtkMIMeshPatchLayout.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMIMeshRingWeights.h"
#include "vtkMIMeshVectorMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

vtkStandardNewMacro(vtkMIMeshParameterize);

namespace
{
using namespace vtkMIMeshVectorMath;

// The equilateral reference triangle: c0, c1, c2 counter-clockwise, as the patches run.
constexpr double HalfSqrt3 = 0.86602540378443864676;
constexpr double ReferenceArea = 0.5 * HalfSqrt3;
constexpr Vec2 Reference[3] = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 0.5, HalfSqrt3 } };
constexpr double Pi = 3.14159265358979323846;

// A patch is bijective when its unsigned parameter areas add up to the reference area.
constexpr double AreaTolerance = 1e-9;

// A parameter triangle whose doubled area is at most this times its longest edge squared
// is flat (as vtkMIMeshCheck judges degenerate faces).
constexpr double FlatShape = 1e-10;

// Relative residual of the iterative solve: far below what the fitting can see, and
// reached in doubles (about 1e-15 is the floor on these systems).
constexpr double SolverTolerance = 1e-13;

// Unknowns from which eq. (1) is solved with the multigrid preconditioner: where it overtakes
// Jacobi's on the benchmark's jittered octahedra (about 2k unknowns on these machines).
constexpr vtkIdType MultigridSize = 2048;

// The inputs every patch reads, gathered once so that the threads touch no VTK object.
struct CutMesh
{
  std::vector<Vec3> Points;
};

// One patch: its layout (vtkMIMeshPatchLayout: local mesh, boundary, one-rings) and its
// solution.
struct PatchData
{
  const vtkMIMeshPatchLayout::Patch* Layout = nullptr;
  vtkIdType Face = -1;
  std::vector<Vec2> Uv;          // position in the reference triangle
  std::vector<Vec2> Coordinates; // (u, v) on base face Face
  vtkIdType Interior = 0;        // unknowns of eq. (1)
  vtkIdType Fallbacks = 0;
  bool DirectSolve = false;  // SparseLU: asked for, or BiCGSTAB stalled
  int StretchIterations = 0; // re-solves of ReduceStretch that were kept
  vtkIdType Flipped = 0;
  double AreaError = 0.0;
  double Seconds = 0.0;
  std::string Error;

  /// After the solve only the coordinates and the measures are kept.
  void ReleaseWorkingData() { std::vector<Vec2>().swap(this->Uv); }
};

std::string Id(vtkIdType id)
{
  return std::to_string(id);
}

// Multiples of 2^-52 in [0, 1] make 1 - t, and u + v = 1 on an edge, exact in doubles.
double Quantize(double t)
{
  return std::ldexp(std::nearbyint(std::ldexp(std::clamp(t, 0.0, 1.0), 52)), -52);
}

// eq. (1) with the weights `lambda` (per interior point, in ring order), solved into p.Uv's
// interior points; `warm` starts the iteration from the current p.Uv. False on a singular
// system (p.Error says so).
bool SolveSystem(PatchData& p, const std::vector<double>& lambda, int solver, bool warm)
{
  const vtkMIMeshPatchLayout::Patch& L = *p.Layout;
  const vtkIdType nv = static_cast<vtkIdType>(L.Points.size());
  const vtkIdType n = p.Interior;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(L.Ring.size() + n);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
  Eigen::MatrixXd guess(n, 2);
  for (vtkIdType v = 0, row = 0; v < nv; ++v)
  {
    if (L.Interior[v] < 0)
    {
      continue;
    }
    guess(row, 0) = p.Uv[v][0];
    guess(row, 1) = p.Uv[v][1];
    entries.emplace_back(row, row, 1.0);
    for (vtkIdType k = L.RingStart[row]; k < L.RingStart[row + 1]; ++k)
    {
      const vtkIdType w = L.Ring[k];
      if (L.Interior[w] >= 0)
      {
        entries.emplace_back(row, L.Interior[w], -lambda[k]);
      }
      else
      {
        rhs(row, 0) += lambda[k] * p.Uv[w][0];
        rhs(row, 1) += lambda[k] * p.Uv[w][1];
      }
    }
    ++row;
  }
  // BiCGSTAB with a Jacobi preconditioner needs about a hundred iterations on 2k unknowns and
  // takes about half the time of SparseLU there, but its iterations grow like the square root
  // of the size; from MultigridSize unknowns on, an aggregation multigrid preconditioner keeps
  // them nearly flat (mimesh_benchmark_parameterize measures both). SparseLU takes over where
  // either stalls. Both columns (u and v) are solved at once, as Eigen's BiCGSTAB would solve
  // each (vtkMIMeshBiCGSTAB.h).
  Eigen::SparseMatrix<double, Eigen::RowMajor> matrix(n, n);
  matrix.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixXd x;
  bool direct = solver == vtkMIMeshParameterize::SOLVER_DIRECT;
  auto iterate = [&](const mimesh::solve::Preconditioner& preconditioner)
  {
    x = warm ? guess : Eigen::MatrixXd::Zero(n, 2);
    return mimesh::solve::BiCGSTAB(matrix, preconditioner, rhs, x, SolverTolerance) ==
           Eigen::Success;
  };
  if (!direct && n >= MultigridSize)
  {
    mimesh::solve::AggregationMultigrid multigrid;
    multigrid.compute(matrix);
    direct = multigrid.info() != Eigen::Success || !iterate(multigrid);
  }
  else if (!direct)
  {
    mimesh::solve::JacobiPreconditioner jacobi;
    jacobi.Compute(matrix);
    direct = !iterate(jacobi);
  }
  if (direct)
  {
    p.DirectSolve = true;
    const Eigen::SparseMatrix<double> columns = matrix;
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu(columns);
    if (lu.info() != Eigen::Success)
    {
      p.Error = "patch " + Id(p.Face) + ": the linear system of eq. (1) is singular";
      return false;
    }
    x = lu.solve(rhs);
  }
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const vtkIdType r = L.Interior[v];
    if (r >= 0)
    {
      p.Uv[v] = { x(r, 0), x(r, 1) };
    }
  }
  return true;
}

// Sander et al. 2001: the squared L2 stretch of the map from the parameter triangle (a, b, c)
// onto the surface triangle (pa, pb, pc), the mean of its squared singular values (up to the
// patch's scale, which cancels below). Infinite for a flat or flipped parameter triangle.
double SquaredStretch(
  const Vec2& a, const Vec2& b, const Vec2& c, const Vec3& pa, const Vec3& pb, const Vec3& pc)
{
  const double area2 = SignedArea2(a, b, c);
  if (!(area2 > 0.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  Vec3 ds, dt;
  for (int j = 0; j < 3; ++j)
  {
    ds[j] = (pa[j] * (b[1] - c[1]) + pb[j] * (c[1] - a[1]) + pc[j] * (a[1] - b[1])) / area2;
    dt[j] = (pa[j] * (c[0] - b[0]) + pb[j] * (a[0] - c[0]) + pc[j] * (b[0] - a[0])) / area2;
  }
  return 0.5 * (Dot(ds, ds) + Dot(dt, dt));
}

// Yoshizawa, Belyaev and Seidel 2004 ("A fast and simple stretch-minimizing mesh
// parameterization"): divide each lambda_ij by the stretch at neighbour j and solve eq. (1)
// again, so that regions the map shrinks (where the subdivision would sample the surface
// sparsely) grow, while the weights stay convex (the map stays a bijection). Repeats at most
// `iterations` times while the patch's stretch, sqrt(sum A sigma^2 / sum A) over its surface
// triangles, decreases; the last map that lowered it is kept.
void ReduceStretch(
  PatchData& p, const CutMesh& mesh, std::vector<double>& lambda, int solver, int iterations)
{
  const vtkMIMeshPatchLayout::Patch& L = *p.Layout;
  const vtkIdType nv = static_cast<vtkIdType>(L.Points.size());
  std::vector<double> area(L.Local.size());
  for (size_t t = 0; t < L.Local.size(); ++t)
  {
    const auto& tri = L.Local[t];
    const Vec3& a = mesh.Points[L.Points[tri[0]]];
    area[t] =
      0.5 * CrossNorm(Sub(mesh.Points[L.Points[tri[1]]], a), Sub(mesh.Points[L.Points[tri[2]]], a));
  }
  std::vector<double> stretch(nv), weight(nv);
  // The patch's stretch, and each point's (area-weighted over its triangles).
  auto measure = [&]()
  {
    std::fill(stretch.begin(), stretch.end(), 0.0);
    std::fill(weight.begin(), weight.end(), 0.0);
    double sum = 0.0, total = 0.0;
    for (size_t t = 0; t < L.Local.size(); ++t)
    {
      const auto& tri = L.Local[t];
      const double s2 =
        SquaredStretch(p.Uv[tri[0]], p.Uv[tri[1]], p.Uv[tri[2]], mesh.Points[L.Points[tri[0]]],
          mesh.Points[L.Points[tri[1]]], mesh.Points[L.Points[tri[2]]]);
      if (!std::isfinite(s2) || !(area[t] > 0.0))
      {
        continue;
      }
      sum += area[t] * s2;
      total += area[t];
      for (vtkIdType v : tri)
      {
        stretch[v] += area[t] * s2;
        weight[v] += area[t];
      }
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      stretch[v] = weight[v] > 0.0 ? std::sqrt(stretch[v] / weight[v]) : 0.0;
    }
    return total > 0.0 ? std::sqrt(sum / total) : 0.0;
  };
  double current = measure();
  std::vector<Vec2> previous;
  for (int it = 0; it < iterations && current > 0.0; ++it)
  {
    for (vtkIdType row = 0; row < p.Interior; ++row)
    {
      double sum = 0.0;
      for (vtkIdType k = L.RingStart[row]; k < L.RingStart[row + 1]; ++k)
      {
        const double s = stretch[L.Ring[k]];
        lambda[k] /= s > 0.0 ? s : current;
        sum += lambda[k];
      }
      for (vtkIdType k = L.RingStart[row]; k < L.RingStart[row + 1]; ++k)
      {
        lambda[k] /= sum;
      }
    }
    previous = p.Uv;
    if (!SolveSystem(p, lambda, solver, true))
    {
      return;
    }
    const double next = measure();
    if (!(next < current))
    {
      p.Uv.swap(previous);
      return;
    }
    current = next;
    p.StretchIterations = it + 1;
  }
}

// Step 4 and 5 for one patch: boundary on the reference triangle, eq. (1), measures.
void SolvePatch(PatchData& p, const CutMesh& mesh, const vtkMIMeshBaseTopology& base,
  const std::vector<double>& curveT, int weights, int solver, int stretchIterations)
{
  const vtkMIMeshPatchLayout::Patch& L = *p.Layout;
  const auto clockStart = std::chrono::steady_clock::now();
  const vtkIdType nv = static_cast<vtkIdType>(L.Points.size());
  const auto& face = base.Face(p.Face);
  const auto& faceEdges = base.FaceEdges(p.Face);
  p.Uv.assign(nv, { 0.0, 0.0 });
  p.Coordinates.assign(nv, { 0.0, 0.0 });

  // The boundary: corners on corners; a curve point at fraction s from corner i, where
  // s = t when the curve's t runs from corner i, else 1 - t (exact, see Quantize).
  for (int i = 0; i < 3; ++i)
  {
    const vtkIdType c = L.Loop[L.CornerAt[i]];
    p.Uv[c] = Reference[i];
    p.Coordinates[c] = { i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0 };
    const bool fromCorner = base.Edge(faceEdges[i]).first == face[i];
    const Vec2& a = Reference[i];
    const Vec2& b = Reference[(i + 1) % 3];
    for (size_t k = L.CornerAt[i] + 1; k < L.CornerAt[i + 1]; ++k)
    {
      const vtkIdType v = L.Loop[k];
      const double t = curveT[L.Points[v]];
      const double s = fromCorner ? t : 1.0 - t;
      p.Uv[v] = { (1.0 - s) * a[0] + s * b[0], (1.0 - s) * a[1] + s * b[1] };
      double weight[3] = { 0.0, 0.0, 0.0 };
      weight[i] = 1.0 - s;
      weight[(i + 1) % 3] = s;
      p.Coordinates[v] = { weight[1], weight[2] };
    }
  }

  // eq. (1): u_i - sum_j lambda_ij u_j = 0, the boundary's terms moved to the right side.
  const vtkIdType n = static_cast<vtkIdType>(L.RingStart.size()) - 1;
  p.Interior = n;
  if (n > 0)
  {
    // lambda_ij of every interior point, in the order of its ring.
    std::vector<double> lambda(L.Ring.size());
    {
      std::vector<Vec3> e;
      std::vector<double> ring;
      vtkIdType row = 0;
      for (vtkIdType v = 0; v < nv; ++v)
      {
        if (L.Interior[v] < 0)
        {
          continue;
        }
        const Vec3& centre = mesh.Points[L.Points[v]];
        e.clear();
        for (vtkIdType k = L.RingStart[row]; k < L.RingStart[row + 1]; ++k)
        {
          e.push_back(Sub(mesh.Points[L.Points[L.Ring[k]]], centre));
        }
        p.Fallbacks += vtkMIMeshRingWeights::Compute(e, weights, ring) ? 0 : 1;
        std::copy(ring.begin(), ring.end(), lambda.begin() + L.RingStart[row]);
        ++row;
      }
    }
    if (!SolveSystem(p, lambda, solver, false))
    {
      return;
    }
    if (stretchIterations > 0)
    {
      ReduceStretch(p, mesh, lambda, solver, stretchIterations);
      if (!p.Error.empty())
      {
        return;
      }
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (L.Interior[v] < 0)
      {
        continue;
      }
      // The affine map from the reference triangle to barycentric (u, v).
      const double bv = p.Uv[v][1] / HalfSqrt3;
      p.Coordinates[v] = { p.Uv[v][0] - 0.5 * bv, bv };
    }
  }

  // A flat parameter triangle has no inverse for the fitting to use, so it counts with the
  // flipped ones. Flat is judged by shape, not size (the mesh check's rule), so that
  // triangles crowded into a small region (a long protrusion) do not count.
  double area = 0.0;
  for (const auto& t : L.Local)
  {
    const Vec2 &a = p.Uv[t[0]], &b = p.Uv[t[1]], &c = p.Uv[t[2]];
    const double a2 = SignedArea2(a, b, c);
    const double longest = std::max({ Length2(a, b), Length2(b, c), Length2(c, a) });
    p.Flipped += a2 > FlatShape * longest ? 0 : 1;
    area += 0.5 * std::abs(a2);
  }
  p.AreaError = (area - ReferenceArea) / ReferenceArea;
  p.ReleaseWorkingData();
  p.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
}

struct SolvePatches
{
  std::vector<PatchData>& Patches;
  const std::vector<vtkIdType>& Order; // patches, largest first
  const CutMesh& Mesh;
  const vtkMIMeshBaseTopology& Base;
  const std::vector<double>& CurveT;
  int Weights;
  int Solver;
  int StretchIterations;
  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      SolvePatch(this->Patches[this->Order[i]], this->Mesh, this->Base, this->CurveT, this->Weights,
        this->Solver, this->StretchIterations);
    }
  }
};

// The first patch's refusal, in patch order (so that it does not depend on the threads).
std::string FirstError(const std::vector<PatchData>& patches)
{
  for (const auto& p : patches)
  {
    if (!p.Error.empty())
    {
      return p.Error;
    }
  }
  return {};
}
} // namespace

//------------------------------------------------------------------------------
struct vtkMIMeshParameterize::Results
{
  vtkSmartPointer<vtkMIMeshPatchLayout> Layout; // what Patches[f].Layout points into
  std::vector<PatchData> Patches;
  double SolveTime = 0.0;
};

//------------------------------------------------------------------------------
vtkMIMeshParameterize::vtkMIMeshParameterize()
  : Weights(FLOATER_SHAPE_PRESERVING)
  , Solver(SOLVER_ITERATIVE)
  , FailOnFlips(0)
  , StretchIterations(3)
  , Last(new Results)
{
  this->SetNumberOfInputPorts(2);
}

vtkMIMeshParameterize::~vtkMIMeshParameterize() = default;

int vtkMIMeshParameterize::FillInputPortInformation(int port, vtkInformation* info)
{
  (void)port;
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
vtkIdType vtkMIMeshParameterize::GetNumberOfPatches() const
{
  return static_cast<vtkIdType>(this->Last->Patches.size());
}

vtkIdType vtkMIMeshParameterize::GetNumberOfFlippedTriangles() const
{
  vtkIdType n = 0;
  for (const auto& p : this->Last->Patches)
  {
    n += p.Flipped;
  }
  return n;
}

vtkIdType vtkMIMeshParameterize::GetPatchFlippedTriangles(vtkIdType patch) const
{
  return patch >= 0 && patch < this->GetNumberOfPatches() ? this->Last->Patches[patch].Flipped : -1;
}

double vtkMIMeshParameterize::GetPatchAreaError(vtkIdType patch) const
{
  return patch >= 0 && patch < this->GetNumberOfPatches()
           ? this->Last->Patches[patch].AreaError
           : std::numeric_limits<double>::quiet_NaN();
}

bool vtkMIMeshParameterize::GetPatchIsBijective(vtkIdType patch) const
{
  return this->GetPatchFlippedTriangles(patch) == 0 &&
         std::abs(this->GetPatchAreaError(patch)) <= AreaTolerance;
}

bool vtkMIMeshParameterize::GetIsBijective() const
{
  for (vtkIdType p = 0; p < this->GetNumberOfPatches(); ++p)
  {
    if (!this->GetPatchIsBijective(p))
    {
      return false;
    }
  }
  return this->GetNumberOfPatches() > 0;
}

vtkIdType vtkMIMeshParameterize::GetNumberOfInteriorPoints() const
{
  vtkIdType n = 0;
  for (const auto& p : this->Last->Patches)
  {
    n += p.Interior;
  }
  return n;
}

vtkIdType vtkMIMeshParameterize::GetNumberOfWeightFallbacks() const
{
  vtkIdType n = 0;
  for (const auto& p : this->Last->Patches)
  {
    n += p.Fallbacks;
  }
  return n;
}

vtkIdType vtkMIMeshParameterize::GetNumberOfDirectSolves() const
{
  return std::count_if(this->Last->Patches.begin(), this->Last->Patches.end(),
    [](const PatchData& p) { return p.DirectSolve; });
}

vtkIdType vtkMIMeshParameterize::GetNumberOfStretchIterations() const
{
  vtkIdType n = 0;
  for (const auto& p : this->Last->Patches)
  {
    n += p.StretchIterations;
  }
  return n;
}

double vtkMIMeshParameterize::GetSolveTime() const
{
  return this->Last->SolveTime;
}

double vtkMIMeshParameterize::GetPatchSolveTime(vtkIdType patch) const
{
  return patch >= 0 && patch < this->GetNumberOfPatches() ? this->Last->Patches[patch].Seconds
                                                          : 0.0;
}

bool vtkMIMeshParameterize::GetPatchCoordinates(
  vtkIdType patch, vtkIdType pointId, double uv[2]) const
{
  if (patch < 0 || patch >= this->GetNumberOfPatches())
  {
    return false;
  }
  const PatchData& p = this->Last->Patches[patch];
  const vtkIdType local = p.Layout->LocalIndex(pointId);
  if (local < 0)
  {
    return false;
  }
  uv[0] = p.Coordinates[local][0];
  uv[1] = p.Coordinates[local][1];
  return true;
}

//------------------------------------------------------------------------------
namespace
{
// Step 3 of the class doc: one t per curve point, its fraction of the curve's 3D arc length
// from the corner of the smaller base vertex; NaN elsewhere. Returns the refusal, or empty.
std::string CurveFractions(const vtkMIMeshPatchLayout& layout, const vtkMIMeshBaseTopology& base,
  const CutMesh& mesh, std::vector<double>& curveT)
{
  curveT.assign(mesh.Points.size(), std::numeric_limits<double>::quiet_NaN());
  for (vtkIdType e = 0; e < base.GetNumberOfEdges(); ++e)
  {
    const std::vector<vtkIdType>& curve = layout.GetCurve(e);
    std::vector<double> length(curve.size(), 0.0);
    for (size_t k = 1; k < curve.size(); ++k)
    {
      length[k] = length[k - 1] + Norm(Sub(mesh.Points[curve[k]], mesh.Points[curve[k - 1]]));
    }
    if (!(length.back() > 0.0) || !std::isfinite(length.back()))
    {
      const auto [a, b] = base.Edge(e);
      return "the curve of base edge " + Id(e) + " (base vertices " + Id(a) + "-" + Id(b) +
             ") has zero length";
    }
    for (size_t k = 1; k + 1 < curve.size(); ++k)
    {
      curveT[curve[k]] = Quantize(length[k] / length.back());
    }
  }
  return {};
}

// Steps 4 and 5 for every patch, in batches between which progress is reported and abort
// honoured; false when aborted. `seconds` is the wall-clock time of the solves. The patches
// are solved largest first, and a batch holds about a tenth of all the points, so that no
// thread waits long for another's last large patch; each patch's result does not depend on
// the order.
bool SolveAll(vtkMIMeshParameterize* self, std::vector<PatchData>& patches,
  const vtkMIMeshBaseTopology& base, const CutMesh& mesh, const std::vector<double>& curveT,
  double& seconds)
{
  const vtkIdType numFaces = static_cast<vtkIdType>(patches.size());
  const auto clockStart = std::chrono::steady_clock::now();
  std::vector<vtkIdType> order(numFaces);
  std::iota(order.begin(), order.end(), vtkIdType(0));
  auto size = [&](vtkIdType f)
  { return static_cast<double>(patches[f].Layout ? patches[f].Layout->Points.size() : 0); };
  std::stable_sort(
    order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) { return size(a) > size(b); });
  double total = 0.0;
  for (vtkIdType f : order)
  {
    total += size(f);
  }
  const vtkIdType threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  for (vtkIdType first = 0; first < numFaces;)
  {
    vtkIdType last = first;
    for (double work = 0.0; last < numFaces && (last - first < 2 * threads || work < 0.1 * total);
         ++last)
    {
      work += size(order[last]);
    }
    vtkSMPTools::For(first, last, 1,
      SolvePatches{ patches, order, mesh, base, curveT, self->GetWeights(), self->GetSolver(),
        self->GetStretchIterations() });
    self->UpdateProgress(0.15 + 0.8 * static_cast<double>(last) / static_cast<double>(numFaces));
    if (self->GetAbortExecute())
    {
      return false;
    }
    first = last;
  }
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
  return true;
}

// Step 6: point data BaseFace and BaseCoordinates, each point in the smallest patch that
// holds it.
void AddCoordinates(const std::vector<PatchData>& patches, vtkPolyData* output)
{
  const vtkIdType numPoints = output->GetNumberOfPoints();
  vtkNew<vtkIdTypeArray> baseFace;
  baseFace->SetName(vtkMIMeshArrayNames::BaseFace());
  baseFace->SetNumberOfValues(numPoints);
  baseFace->Fill(-1);
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetName(vtkMIMeshArrayNames::BaseCoordinates());
  coordinates->SetNumberOfComponents(2);
  coordinates->SetNumberOfTuples(numPoints);
  coordinates->Fill(0.0);
  for (const auto& p : patches)
  {
    for (size_t k = 0; k < p.Layout->Points.size(); ++k)
    {
      const vtkIdType point = p.Layout->Points[k];
      if (baseFace->GetValue(point) == -1)
      {
        baseFace->SetValue(point, p.Face);
        coordinates->SetTypedTuple(point, p.Coordinates[k].data());
      }
    }
  }
  output->GetPointData()->AddArray(baseFace);
  output->GetPointData()->AddArray(coordinates);
}
} // namespace

int vtkMIMeshParameterize::Refuse(vtkPolyData* output, const std::string& message, bool keepResults)
{
  // Keeping the results lets a caller see which patches a FailOnFlips refusal is about.
  if (!keepResults)
  {
    this->Last = std::make_unique<Results>();
  }
  return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message);
}

std::string vtkMIMeshParameterize::FlipReport() const
{
  std::string list;
  for (const auto& p : this->Last->Patches)
  {
    list += p.Flipped > 0 ? (list.empty() ? "" : ", ") + Id(p.Face) : "";
  }
  const vtkIdType flipped = this->GetNumberOfFlippedTriangles();
  return Id(flipped) +
         (flipped == 1 ? " flipped parameter triangle in patch"
                       : " flipped parameter triangles in patch") +
         (list.find(',') == std::string::npos ? " " : "es ") + list;
}

int vtkMIMeshParameterize::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* baseMesh = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Last = std::make_unique<Results>();
  this->LastError.clear();
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return this->Refuse(output, badIds);
  }
  if (!input || !baseMesh)
  {
    return this->Refuse(
      output, !input ? "no cut mesh on input port 0" : "no base mesh on input port 1");
  }

  // 1-2. The base topology and the patch layout (arrays, patches, disks, corners, curves).
  std::string error;
  vtkMIMeshBaseTopology* base = vtkMIMeshBaseTopology::Get(baseMesh, error);
  if (!base)
  {
    return this->Refuse(output, "the base mesh: " + error);
  }
  this->Last->Layout = vtkMIMeshPatchLayout::Get(input, base, error);
  if (!this->Last->Layout)
  {
    return this->Refuse(output, error);
  }
  const vtkIdType numFaces = base->GetNumberOfFaces();
  this->Last->Patches.resize(numFaces);
  for (vtkIdType f = 0; f < numFaces; ++f)
  {
    this->Last->Patches[f].Face = f;
    this->Last->Patches[f].Layout = &this->Last->Layout->GetPatch(f);
  }
  this->UpdateProgress(0.1);

  // 3. One t per curve point.
  CutMesh mesh;
  mesh.Points.resize(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    input->GetPoint(i, mesh.Points[i].data());
  }
  std::vector<double> curveT;
  error = CurveFractions(*this->Last->Layout, *base, mesh, curveT);
  if (!error.empty())
  {
    return this->Refuse(output, error);
  }
  this->UpdateProgress(0.15);

  // 4-5. Boundaries, eq. (1), stretch reduction, measures.
  if (!SolveAll(this, this->Last->Patches, *base, mesh, curveT, this->Last->SolveTime))
  {
    this->Last = std::make_unique<Results>(); // aborted: no results, no error
    output->Initialize();
    return 1;
  }
  error = FirstError(this->Last->Patches);
  if (!error.empty())
  {
    return this->Refuse(output, error);
  }

  // 6. Output.
  output->ShallowCopy(input);
  AddCoordinates(this->Last->Patches, output);
  // The output shares the input's cells and arrays, and so its layout: the fit reads it.
  output->GetInformation()->Set(vtkMIMeshPatchLayout::LAYOUT(), this->Last->Layout);
  if (this->GetNumberOfFlippedTriangles() > 0)
  {
    if (this->FailOnFlips)
    {
      return this->Refuse(output, this->FlipReport(), true);
    }
    vtkWarningMacro(<< this->FlipReport());
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMIMeshParameterize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* names[] = { "FloaterShapePreserving", "MeanValue", "Uniform" };
  os << indent << "Weights: " << names[this->Weights] << "\n";
  os << indent << "Solver: " << (this->Solver == SOLVER_DIRECT ? "Direct" : "Iterative") << "\n";
  os << indent << "FailOnFlips: " << this->FailOnFlips << "\n";
  os << indent << "StretchIterations: " << this->StretchIterations << "\n";
  os << indent << "Patches: " << this->GetNumberOfPatches() << "\n";
  os << indent << "FlippedTriangles: " << this->GetNumberOfFlippedTriangles() << "\n";
  os << indent << "WeightFallbacks: " << this->GetNumberOfWeightFallbacks() << "\n";
  os << indent << "DirectSolves: " << this->GetNumberOfDirectSolves() << "\n";
  os << indent << "SolveTime: " << this->GetSolveTime() << " s\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
