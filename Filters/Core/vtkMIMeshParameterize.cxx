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
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <Eigen/IterativeLinearSolvers>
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
using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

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

// The inputs every patch reads, gathered once so that the threads touch no VTK object.
struct CutMesh
{
  std::vector<Vec3> Points;
  std::vector<std::array<vtkIdType, 3>> Triangles;
  const vtkIdType* Patch = nullptr;  // per triangle
  const vtkIdType* Corner = nullptr; // per point
  const vtkIdType* Curve = nullptr;  // per point
};

// One patch: its own small mesh (local point indices), its boundary and its solution.
struct PatchData
{
  vtkIdType Face = -1;
  std::vector<vtkIdType> Cells;                // cut-mesh triangles of the patch
  std::vector<vtkIdType> Points;               // cut-mesh ids, sorted: position = local index
  std::vector<std::array<vtkIdType, 3>> Local; // the triangles in local indices
  std::vector<vtkIdType> Loop;                 // boundary, counter-clockwise, Loop[0] = c0
  std::array<size_t, 4> CornerAt{};            // Loop positions of c0, c1, c2, then Loop.size()
  std::vector<vtkIdType> RingStart, Ring;      // interior points' one-rings, counter-clockwise
  std::vector<vtkIdType> Unknown;              // local index -> row of eq. (1), -1 on the boundary
  std::vector<Vec2> Uv;                        // position in the reference triangle
  std::vector<Vec2> Coordinates;               // (u, v) on base face Face
  vtkIdType Interior = 0;                      // unknowns of eq. (1)
  vtkIdType Fallbacks = 0;
  bool DirectSolve = false; // SparseLU: asked for, or BiCGSTAB stalled
  int StretchIterations = 0; // re-solves of ReduceStretch that were kept
  vtkIdType Flipped = 0;
  double AreaError = 0.0;
  double Seconds = 0.0;
  std::string Error;

  vtkIdType LocalIndex(vtkIdType point) const
  {
    const auto found = std::lower_bound(this->Points.begin(), this->Points.end(), point);
    return found != this->Points.end() && *found == point ? found - this->Points.begin() : -1;
  }
  /// Cut-mesh ids from corner i to corner i + 1 (both included): the curve of face edge i.
  std::vector<vtkIdType> Side(int i) const
  {
    std::vector<vtkIdType> side;
    for (size_t k = this->CornerAt[i]; k <= this->CornerAt[i + 1]; ++k)
    {
      side.push_back(this->Points[this->Loop[k % this->Loop.size()]]);
    }
    return side;
  }
  /// After the solve only the points, their coordinates and the measures are kept.
  void ReleaseWorkingData()
  {
    for (auto* ids : { &this->Cells, &this->Loop, &this->RingStart, &this->Ring, &this->Unknown })
    {
      std::vector<vtkIdType>().swap(*ids);
    }
    std::vector<std::array<vtkIdType, 3>>().swap(this->Local);
    std::vector<Vec2>().swap(this->Uv);
  }
};

std::string Id(vtkIdType id)
{
  return std::to_string(id);
}

Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}

double CrossNorm(const Vec3& a, const Vec3& b)
{
  const Vec3 c = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0] };
  return Norm(c);
}

double Cross2(const Vec2& a, const Vec2& b)
{
  return a[0] * b[1] - a[1] * b[0];
}

double SignedArea2(const Vec2& a, const Vec2& b, const Vec2& c)
{
  return Cross2({ b[0] - a[0], b[1] - a[1] }, { c[0] - a[0], c[1] - a[1] });
}

double Length2(const Vec2& a, const Vec2& b)
{
  return (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
}

// Multiples of 2^-52 in [0, 1] make 1 - t, and u + v = 1 on an edge, exact in doubles.
double Quantize(double t)
{
  return std::ldexp(std::nearbyint(std::ldexp(std::clamp(t, 0.0, 1.0), 52)), -52);
}

// The id array `name` of `data`, one value per tuple; else null and `error` says why.
vtkIdTypeArray* IdArray(vtkDataSetAttributes* data, const char* name, const std::string& where,
  const std::string& item, vtkIdType tuples, std::string& error)
{
  vtkAbstractArray* any = data->GetAbstractArray(name);
  auto* ids = vtkIdTypeArray::SafeDownCast(any);
  if (!any)
  {
    error = "the cut mesh has no " + where + " array " + name;
  }
  else if (!ids || ids->GetNumberOfComponents() != 1 || ids->GetNumberOfTuples() != tuples)
  {
    error = "the cut mesh's " + where + " array " + name +
            " must be a vtkIdTypeArray with one value per " + item;
    ids = nullptr;
  }
  return ids;
}

// Steps 1 and 2 of the class doc for one patch: local mesh, disk check, corners and curves
// on the boundary, interior one-rings. Returns the refusal, or empty. `localOf` (one entry
// per cut-mesh point, all -1 on entry and on return) maps points to local indices meanwhile,
// in place of a binary search in Points per triangle corner.
std::string BuildPatch(PatchData& p, const CutMesh& mesh, const vtkMIMeshBaseTopology& base,
  std::vector<vtkIdType>& localOf)
{
  const std::string name = "patch " + Id(p.Face);
  const std::string notDisk = name + " is not a disk: ";
  for (vtkIdType cell : p.Cells)
  {
    for (vtkIdType point : mesh.Triangles[cell])
    {
      if (localOf[point] == -1)
      {
        localOf[point] = 0;
        p.Points.push_back(point);
      }
    }
  }
  std::sort(p.Points.begin(), p.Points.end());
  const vtkIdType nv = static_cast<vtkIdType>(p.Points.size());
  for (vtkIdType k = 0; k < nv; ++k)
  {
    localOf[p.Points[k]] = k;
  }
  p.Local.reserve(p.Cells.size());
  for (vtkIdType cell : p.Cells)
  {
    const auto& t = mesh.Triangles[cell];
    p.Local.push_back({ localOf[t[0]], localOf[t[1]], localOf[t[2]] });
  }
  for (vtkIdType point : p.Points)
  {
    localOf[point] = -1;
  }

  // One-rings: at corner a of triangle (a, b, c) the ring runs from b to c.
  std::vector<vtkIdType> fanStart(nv + 1, 0);
  for (const auto& t : p.Local)
  {
    for (vtkIdType v : t)
    {
      ++fanStart[v + 1];
    }
  }
  std::partial_sum(fanStart.begin(), fanStart.end(), fanStart.begin());
  std::vector<std::array<vtkIdType, 2>> fans(fanStart[nv]);
  {
    std::vector<vtkIdType> fill(fanStart.begin(), fanStart.end() - 1);
    for (const auto& t : p.Local)
    {
      for (int i = 0; i < 3; ++i)
      {
        fans[fill[t[i]]++] = { t[(i + 1) % 3], t[(i + 2) % 3] };
      }
    }
  }

  // Edges, from the fans: fan (b, c) at a runs edge a-b outwards and c-a inwards. An edge
  // run outwards once and never back is a boundary edge, the loop running it that way.
  std::vector<vtkIdType> next(nv, -1);
  vtkIdType boundaryEdges = 0, pinched = -1;
  for (vtkIdType a = 0; a < nv; ++a)
  {
    for (vtkIdType k = fanStart[a]; k < fanStart[a + 1]; ++k)
    {
      const vtkIdType b = fans[k][0];
      vtkIdType out = 0, back = 0;
      for (vtkIdType m = fanStart[a]; m < fanStart[a + 1]; ++m)
      {
        out += fans[m][0] == b ? 1 : 0;
        back += fans[m][1] == b ? 1 : 0;
      }
      auto edge = [&]()
      {
        return "edge " + Id(std::min(p.Points[a], p.Points[b])) + "-" +
               Id(std::max(p.Points[a], p.Points[b]));
      };
      if (out + back > 2)
      {
        return notDisk + edge() + " is in " + Id(out + back) + " of its triangles";
      }
      if (out > 1)
      {
        return notDisk + "its two triangles at " + edge() + " are oriented inconsistently";
      }
      if (back == 0)
      {
        ++boundaryEdges;
        pinched = next[a] != -1 && pinched == -1 ? a : pinched;
        next[a] = b;
      }
    }
  }
  const vtkIdType edges = (3 * static_cast<vtkIdType>(p.Local.size()) + boundaryEdges) / 2;

  // Connected components of points, across the triangles' edges.
  {
    std::vector<char> seen(nv, 0);
    std::vector<vtkIdType> stack;
    vtkIdType components = 0;
    for (vtkIdType s = 0; s < nv; ++s)
    {
      if (seen[s])
      {
        continue;
      }
      ++components;
      seen[s] = 1;
      stack.push_back(s);
      while (!stack.empty())
      {
        const vtkIdType v = stack.back();
        stack.pop_back();
        for (vtkIdType k = fanStart[v]; k < fanStart[v + 1]; ++k)
        {
          for (vtkIdType w : fans[k])
          {
            if (!seen[w])
            {
              seen[w] = 1;
              stack.push_back(w);
            }
          }
        }
      }
    }
    if (components != 1)
    {
      return notDisk + "its triangles form " + std::to_string(components) + " connected components";
    }
  }

  // The boundary: one simple loop.
  const auto start = std::find_if(next.begin(), next.end(), [](vtkIdType n) { return n != -1; });
  if (start == next.end())
  {
    return notDisk + "it has no boundary";
  }
  if (pinched != -1)
  {
    return notDisk + "its boundary passes twice through point " + Id(p.Points[pinched]);
  }
  {
    std::vector<char> onLoop(nv, 0);
    vtkIdType loops = 0;
    for (vtkIdType s = 0; s < nv; ++s)
    {
      if (next[s] == -1 || onLoop[s])
      {
        continue;
      }
      ++loops;
      for (vtkIdType v = s; !onLoop[v]; v = next[v])
      {
        onLoop[v] = 1;
        if (loops == 1)
        {
          p.Loop.push_back(v);
        }
      }
    }
    if (loops != 1)
    {
      return notDisk + "its boundary has " + std::to_string(loops) + " loops";
    }
  }
  const vtkIdType euler = nv - edges + static_cast<vtkIdType>(p.Local.size());
  if (euler != 1)
  {
    return notDisk + "its Euler characteristic is " + std::to_string(euler) + ", a disk's is 1";
  }

  // Corners: exactly the base face's three, in its counter-clockwise order.
  const auto& face = base.Face(p.Face);
  std::array<vtkIdType, 3> cornerPoint = { -1, -1, -1 };
  std::array<size_t, 3> cornerAt{};
  for (size_t k = 0; k < p.Loop.size(); ++k)
  {
    const vtkIdType point = p.Points[p.Loop[k]];
    const vtkIdType corner = mesh.Corner[point];
    if (corner < 0)
    {
      continue;
    }
    const auto i = std::find(face.begin(), face.end(), corner) - face.begin();
    if (i == 3)
    {
      return name + ": its boundary passes through point " + Id(point) +
             ", the corner of base vertex " + Id(corner) + ", which is not a corner of base face " +
             Id(p.Face);
    }
    if (cornerPoint[i] != -1)
    {
      return name + ": its boundary passes through two corners of base vertex " + Id(corner) +
             " (points " + Id(cornerPoint[i]) + " and " + Id(point) + ")";
    }
    cornerPoint[i] = point;
    cornerAt[i] = k;
  }
  for (int i = 0; i < 3; ++i)
  {
    if (cornerPoint[i] == -1)
    {
      return name + ": its boundary does not pass through the corner of base vertex " + Id(face[i]);
    }
  }
  std::rotate(p.Loop.begin(), p.Loop.begin() + cornerAt[0], p.Loop.end());
  const size_t n = p.Loop.size();
  p.CornerAt = { 0, (cornerAt[1] + n - cornerAt[0]) % n, (cornerAt[2] + n - cornerAt[0]) % n, n };
  if (p.CornerAt[1] > p.CornerAt[2])
  {
    return name + ": its boundary meets the corners of base vertices " + Id(face[0]) + ", " +
           Id(face[2]) + ", " + Id(face[1]) + " in this order, base face " + Id(p.Face) + " runs " +
           Id(face[0]) + ", " + Id(face[1]) + ", " + Id(face[2]) + " (counter-clockwise)";
  }

  // Between corners i and i + 1 runs the curve of face edge i, and nothing else.
  const auto& faceEdges = base.FaceEdges(p.Face);
  for (int i = 0; i < 3; ++i)
  {
    for (size_t k = p.CornerAt[i] + 1; k < p.CornerAt[i + 1]; ++k)
    {
      const vtkIdType point = p.Points[p.Loop[k]];
      if (mesh.Curve[point] != faceEdges[i])
      {
        return name + ": point " + Id(point) +
               " on its boundary between the corners of base vertices " + Id(face[i]) + " and " +
               Id(face[(i + 1) % 3]) + " has CurveId " + Id(mesh.Curve[point]) + ", base edge " +
               Id(faceEdges[i]) + " expected";
      }
    }
  }

  // Interior points: no marks; their one-rings, in order, are the rows of eq. (1).
  p.Unknown.assign(nv, 0);
  for (vtkIdType v : p.Loop)
  {
    p.Unknown[v] = -1;
  }
  vtkIdType unknowns = 0;
  p.RingStart.assign(1, 0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (p.Unknown[v] == -1)
    {
      continue;
    }
    const vtkIdType point = p.Points[v];
    if (mesh.Corner[point] >= 0)
    {
      return name + ": point " + Id(point) + ", the corner of base vertex " +
             Id(mesh.Corner[point]) + ", is inside the patch";
    }
    if (mesh.Curve[point] >= 0)
    {
      return name + ": point " + Id(point) + ", on the curve of base edge " +
             Id(mesh.Curve[point]) + ", is inside the patch";
    }
    p.Unknown[v] = unknowns++;
    const vtkIdType first = fanStart[v], degree = fanStart[v + 1] - first;
    vtkIdType w = fans[first][0];
    for (vtkIdType step = 0; step < degree; ++step)
    {
      p.Ring.push_back(w);
      const auto found = std::find_if(fans.begin() + first, fans.begin() + first + degree,
        [w](const std::array<vtkIdType, 2>& f) { return f[0] == w; });
      w = found != fans.begin() + first + degree ? (*found)[1] : -1;
      if (w == -1 || (w == fans[first][0]) != (step == degree - 1))
      {
        return notDisk + "its triangles around point " + Id(point) + " do not form one fan";
      }
    }
    p.RingStart.push_back(static_cast<vtkIdType>(p.Ring.size()));
  }
  return {};
}

// Floater 1997: lay the one-ring out by its geodesic polar map (angles scaled to add up to
// 2 pi, lengths kept); for each neighbour l, the barycentric coordinates of the centre in
// the map's triangle (l, k, k + 1) that holds it; the weights are their average over l.
// False where no triangle holds the centre (a scaled angle of pi or more).
bool ShapePreservingWeights(const std::vector<Vec3>& e, std::vector<double>& w)
{
  const size_t d = e.size();
  std::vector<double> angle(d), phi(d + 1, 0.0);
  for (size_t k = 0; k < d; ++k)
  {
    angle[k] = std::atan2(CrossNorm(e[k], e[(k + 1) % d]), Dot(e[k], e[(k + 1) % d]));
  }
  const double total = std::accumulate(angle.begin(), angle.end(), 0.0);
  if (!(total > 0.0))
  {
    return false;
  }
  for (size_t k = 0; k < d; ++k)
  {
    angle[k] *= 2.0 * Pi / total;
  }
  std::vector<Vec2> q(d);
  for (size_t k = 0; k < d; ++k)
  {
    const double r = Norm(e[k]);
    q[k] = { r * std::cos(phi[k]), r * std::sin(phi[k]) };
    phi[k + 1] = phi[k] + angle[k];
  }
  w.assign(d, 0.0);
  for (size_t l = 0; l < d; ++l)
  {
    // The ray from q_l through the centre leaves the polygon through side (k, k + 1): the
    // first k at which the angle swept from q_l reaches pi.
    double swept = 0.0;
    size_t m = 0;
    while (m < d && swept + angle[(l + m) % d] < Pi)
    {
      swept += angle[(l + m) % d];
      ++m;
    }
    if (m == 0 || m >= d - 1)
    {
      return false;
    }
    const size_t k = (l + m) % d, k1 = (l + m + 1) % d;
    const double area = SignedArea2(q[l], q[k], q[k1]);
    if (!(area > 0.0))
    {
      return false;
    }
    double tau[3] = { Cross2(q[k], q[k1]) / area, Cross2(q[k1], q[l]) / area,
      Cross2(q[l], q[k]) / area };
    for (double& t : tau)
    {
      if (t < -1e-12)
      {
        return false;
      }
      t = std::max(t, 0.0);
    }
    const double sum = tau[0] + tau[1] + tau[2];
    w[l] += tau[0] / sum;
    w[k] += tau[1] / sum;
    w[k1] += tau[2] / sum;
  }
  for (double& x : w)
  {
    x /= static_cast<double>(d);
  }
  return true;
}

// Floater 2003: w_k = (tan(a_{k-1} / 2) + tan(a_k / 2)) / |e_k|, a_k the angle between
// e_k and e_{k+1}; tan(a / 2) = |a x b| / (|a||b| + a . b) stays accurate for small angles.
void MeanValueWeights(const std::vector<Vec3>& e, std::vector<double>& w)
{
  const size_t d = e.size();
  std::vector<double> tanHalf(d);
  for (size_t k = 0; k < d; ++k)
  {
    const Vec3& a = e[k];
    const Vec3& b = e[(k + 1) % d];
    tanHalf[k] = CrossNorm(a, b) / (Norm(a) * Norm(b) + Dot(a, b));
  }
  w.resize(d);
  for (size_t k = 0; k < d; ++k)
  {
    w[k] = (tanHalf[(k + d - 1) % d] + tanHalf[k]) / Norm(e[k]);
  }
  const double sum = std::accumulate(w.begin(), w.end(), 0.0);
  for (double& x : w)
  {
    x /= sum;
  }
}

bool AllFinitePositive(const std::vector<double>& w)
{
  return std::all_of(w.begin(), w.end(), [](double x) { return std::isfinite(x) && x >= 0.0; });
}

// The lambda_ij of eq. (1) for the ring `e` (neighbours minus centre, counter-clockwise);
// false where the requested kind fell back (shape-preserving to mean value, to uniform).
bool RingWeights(const std::vector<Vec3>& e, int type, std::vector<double>& w)
{
  if (type == vtkMIMeshParameterize::FLOATER_SHAPE_PRESERVING && ShapePreservingWeights(e, w) &&
      AllFinitePositive(w))
  {
    return true;
  }
  if (type != vtkMIMeshParameterize::UNIFORM)
  {
    MeanValueWeights(e, w);
    if (AllFinitePositive(w))
    {
      return type == vtkMIMeshParameterize::MEAN_VALUE;
    }
  }
  w.assign(e.size(), 1.0 / static_cast<double>(e.size()));
  return type == vtkMIMeshParameterize::UNIFORM;
}

// eq. (1) with the weights `lambda` (per interior point, in ring order), solved into p.Uv's
// interior points; `warm` starts the iteration from the current p.Uv. False on a singular
// system (p.Error says so).
bool SolveSystem(PatchData& p, const std::vector<double>& lambda, int solver, bool warm)
{
  const vtkIdType nv = static_cast<vtkIdType>(p.Points.size());
  const vtkIdType n = p.Interior;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(p.Ring.size() + n);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
  Eigen::MatrixXd guess(n, 2);
  for (vtkIdType v = 0, row = 0; v < nv; ++v)
  {
    if (p.Unknown[v] < 0)
    {
      continue;
    }
    guess(row, 0) = p.Uv[v][0];
    guess(row, 1) = p.Uv[v][1];
    entries.emplace_back(row, row, 1.0);
    for (vtkIdType k = p.RingStart[row]; k < p.RingStart[row + 1]; ++k)
    {
      const vtkIdType w = p.Ring[k];
      if (p.Unknown[w] >= 0)
      {
        entries.emplace_back(row, p.Unknown[w], -lambda[k]);
      }
      else
      {
        rhs(row, 0) += lambda[k] * p.Uv[w][0];
        rhs(row, 1) += lambda[k] * p.Uv[w][1];
      }
    }
    ++row;
  }
  // Jacobi-preconditioned BiCGSTAB needs about a hundred iterations on 2k unknowns and
  // takes about half the time of SparseLU there; SparseLU takes over where it stalls.
  Eigen::SparseMatrix<double, Eigen::RowMajor> matrix(n, n);
  matrix.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixXd x;
  bool direct = solver == vtkMIMeshParameterize::SOLVER_DIRECT;
  if (!direct)
  {
    Eigen::BiCGSTAB<Eigen::SparseMatrix<double, Eigen::RowMajor>> iterative;
    iterative.setTolerance(SolverTolerance);
    iterative.compute(matrix);
    x = warm ? Eigen::MatrixXd(iterative.solveWithGuess(rhs, guess))
             : Eigen::MatrixXd(iterative.solve(rhs));
    direct = iterative.info() != Eigen::Success;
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
    const vtkIdType r = p.Unknown[v];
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
double SquaredStretch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec3& pa, const Vec3& pb,
  const Vec3& pc)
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
void ReduceStretch(PatchData& p, const CutMesh& mesh, std::vector<double>& lambda, int solver,
  int iterations)
{
  const vtkIdType nv = static_cast<vtkIdType>(p.Points.size());
  std::vector<double> area(p.Local.size());
  for (size_t t = 0; t < p.Local.size(); ++t)
  {
    const auto& tri = p.Local[t];
    const Vec3& a = mesh.Points[p.Points[tri[0]]];
    area[t] = 0.5 * CrossNorm(Sub(mesh.Points[p.Points[tri[1]]], a),
                      Sub(mesh.Points[p.Points[tri[2]]], a));
  }
  std::vector<double> stretch(nv), weight(nv);
  // The patch's stretch, and each point's (area-weighted over its triangles).
  auto measure = [&]()
  {
    std::fill(stretch.begin(), stretch.end(), 0.0);
    std::fill(weight.begin(), weight.end(), 0.0);
    double sum = 0.0, total = 0.0;
    for (size_t t = 0; t < p.Local.size(); ++t)
    {
      const auto& tri = p.Local[t];
      const double s2 = SquaredStretch(p.Uv[tri[0]], p.Uv[tri[1]], p.Uv[tri[2]],
        mesh.Points[p.Points[tri[0]]], mesh.Points[p.Points[tri[1]]],
        mesh.Points[p.Points[tri[2]]]);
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
      for (vtkIdType k = p.RingStart[row]; k < p.RingStart[row + 1]; ++k)
      {
        const double s = stretch[p.Ring[k]];
        lambda[k] /= s > 0.0 ? s : current;
        sum += lambda[k];
      }
      for (vtkIdType k = p.RingStart[row]; k < p.RingStart[row + 1]; ++k)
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
  const auto clockStart = std::chrono::steady_clock::now();
  const vtkIdType nv = static_cast<vtkIdType>(p.Points.size());
  const auto& face = base.Face(p.Face);
  const auto& faceEdges = base.FaceEdges(p.Face);
  p.Uv.assign(nv, { 0.0, 0.0 });
  p.Coordinates.assign(nv, { 0.0, 0.0 });

  // The boundary: corners on corners; a curve point at fraction s from corner i, where
  // s = t when the curve's t runs from corner i, else 1 - t (exact, see Quantize).
  for (int i = 0; i < 3; ++i)
  {
    const vtkIdType c = p.Loop[p.CornerAt[i]];
    p.Uv[c] = Reference[i];
    p.Coordinates[c] = { i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0 };
    const bool fromCorner = base.Edge(faceEdges[i]).first == face[i];
    const Vec2& a = Reference[i];
    const Vec2& b = Reference[(i + 1) % 3];
    for (size_t k = p.CornerAt[i] + 1; k < p.CornerAt[i + 1]; ++k)
    {
      const vtkIdType v = p.Loop[k];
      const double t = curveT[p.Points[v]];
      const double s = fromCorner ? t : 1.0 - t;
      p.Uv[v] = { (1.0 - s) * a[0] + s * b[0], (1.0 - s) * a[1] + s * b[1] };
      double weight[3] = { 0.0, 0.0, 0.0 };
      weight[i] = 1.0 - s;
      weight[(i + 1) % 3] = s;
      p.Coordinates[v] = { weight[1], weight[2] };
    }
  }

  // eq. (1): u_i - sum_j lambda_ij u_j = 0, the boundary's terms moved to the right side.
  const vtkIdType n = static_cast<vtkIdType>(p.RingStart.size()) - 1;
  p.Interior = n;
  if (n > 0)
  {
    // lambda_ij of every interior point, in the order of its ring.
    std::vector<double> lambda(p.Ring.size());
    {
      std::vector<Vec3> e;
      std::vector<double> ring;
      vtkIdType row = 0;
      for (vtkIdType v = 0; v < nv; ++v)
      {
        if (p.Unknown[v] < 0)
        {
          continue;
        }
        const Vec3& centre = mesh.Points[p.Points[v]];
        e.clear();
        for (vtkIdType k = p.RingStart[row]; k < p.RingStart[row + 1]; ++k)
        {
          e.push_back(Sub(mesh.Points[p.Points[p.Ring[k]]], centre));
        }
        p.Fallbacks += RingWeights(e, weights, ring) ? 0 : 1;
        std::copy(ring.begin(), ring.end(), lambda.begin() + p.RingStart[row]);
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
      if (p.Unknown[v] < 0)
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
  for (const auto& t : p.Local)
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

struct BuildPatches
{
  std::vector<PatchData>& Patches;
  const CutMesh& Mesh;
  const vtkMIMeshBaseTopology& Base;
  mutable vtkSMPThreadLocal<std::vector<vtkIdType>> LocalOf; // BuildPatch's map, per thread
  void operator()(vtkIdType begin, vtkIdType end) const
  {
    std::vector<vtkIdType>& localOf = this->LocalOf.Local();
    localOf.resize(this->Mesh.Points.size(), -1);
    for (vtkIdType f = begin; f < end; ++f)
    {
      this->Patches[f].Error = BuildPatch(this->Patches[f], this->Mesh, this->Base, localOf);
    }
  }
};

struct SolvePatches
{
  std::vector<PatchData>& Patches;
  const CutMesh& Mesh;
  const vtkMIMeshBaseTopology& Base;
  const std::vector<double>& CurveT;
  int Weights;
  int Solver;
  int StretchIterations;
  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType f = begin; f < end; ++f)
    {
      SolvePatch(this->Patches[f], this->Mesh, this->Base, this->CurveT, this->Weights,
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
  const vtkIdType local = p.LocalIndex(pointId);
  if (local < 0)
  {
    return false;
  }
  uv[0] = p.Coordinates[local][0];
  uv[1] = p.Coordinates[local][1];
  return true;
}

//------------------------------------------------------------------------------
int vtkMIMeshParameterize::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* baseMesh = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Last = std::make_unique<Results>();
  this->LastError.clear();
  // Keeping the results lets a caller see which patches a FailOnFlips refusal is about.
  auto refuse = [this, output](const std::string& message, bool keepResults = false)
  {
    this->LastError = message;
    if (!keepResults)
    {
      this->Last = std::make_unique<Results>();
    }
    vtkErrorMacro(<< message);
    output->Initialize();
    return 0;
  };
  if (!input || !baseMesh)
  {
    return refuse(!input ? "no cut mesh on input port 0" : "no base mesh on input port 1");
  }

  // 1. Arrays, triangles, patches.
  vtkNew<vtkMIMeshBaseTopology> base;
  if (!base->Build(baseMesh))
  {
    return refuse("the base mesh: " + base->GetLastError());
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  const vtkIdType numCells = input->GetNumberOfCells();
  std::string error;
  vtkIdTypeArray* patchIds = IdArray(
    input->GetCellData(), vtkMIMeshArrayNames::PatchId(), "cell data", "cell", numCells, error);
  vtkIdTypeArray* cornerIds = patchIds
                                ? IdArray(input->GetPointData(), vtkMIMeshArrayNames::CornerId(),
                                    "point data", "point", numPoints, error)
                                : nullptr;
  vtkIdTypeArray* curveIds = cornerIds
                               ? IdArray(input->GetPointData(), vtkMIMeshArrayNames::CurveId(),
                                   "point data", "point", numPoints, error)
                               : nullptr;
  if (!curveIds)
  {
    return refuse(error);
  }
  if (input->GetNumberOfPolys() != numCells)
  {
    return refuse("the cut mesh has " + Id(numCells - input->GetNumberOfPolys()) +
                  " cells that are not polygons, the parameterization needs triangles only");
  }
  CutMesh mesh;
  mesh.Patch = patchIds->GetPointer(0);
  mesh.Corner = cornerIds->GetPointer(0);
  mesh.Curve = curveIds->GetPointer(0);
  mesh.Triangles.reserve(numCells);
  {
    auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
    vtkIdType npts;
    const vtkIdType* pts;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      it->GetCurrentCell(npts, pts);
      if (npts != 3)
      {
        return refuse("cell " + Id(it->GetCurrentCellId()) + " of the cut mesh is not a triangle");
      }
      mesh.Triangles.push_back({ pts[0], pts[1], pts[2] });
    }
  }
  mesh.Points.resize(numPoints);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    input->GetPoint(i, mesh.Points[i].data());
  }
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    if (mesh.Corner[i] < -1 || mesh.Corner[i] >= base->GetNumberOfVertices())
    {
      return refuse("point " + Id(i) + " has CornerId " + Id(mesh.Corner[i]) +
                    ", the base mesh has " + Id(base->GetNumberOfVertices()) + " vertices");
    }
    if (mesh.Curve[i] < -1 || mesh.Curve[i] >= base->GetNumberOfEdges())
    {
      return refuse("point " + Id(i) + " has CurveId " + Id(mesh.Curve[i]) +
                    ", the base mesh has " + Id(base->GetNumberOfEdges()) + " edges");
    }
  }
  const vtkIdType numFaces = base->GetNumberOfFaces();
  std::vector<PatchData> patches(numFaces);
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (mesh.Patch[c] < 0 || mesh.Patch[c] >= numFaces)
    {
      return refuse("triangle " + Id(c) + " has PatchId " + Id(mesh.Patch[c]) +
                    ", the base mesh has " + Id(numFaces) + " faces");
    }
    patches[mesh.Patch[c]].Cells.push_back(c);
  }
  for (vtkIdType f = 0; f < numFaces; ++f)
  {
    patches[f].Face = f;
    if (patches[f].Cells.empty())
    {
      return refuse("base face " + Id(f) + " has no patch (no triangle has PatchId " + Id(f) + ")");
    }
  }
  this->UpdateProgress(0.05);

  // 2. Every patch a disk with the right corners and curves.
  vtkSMPTools::For(0, numFaces, 1, BuildPatches{ patches, mesh, *base, {} });
  error = FirstError(patches);
  if (!error.empty())
  {
    return refuse(error);
  }
  this->UpdateProgress(0.1);

  // 3. One t per curve point, from the face that runs the curve from its smaller vertex.
  std::vector<double> curveT(numPoints, std::numeric_limits<double>::quiet_NaN());
  for (vtkIdType e = 0; e < base->GetNumberOfEdges(); ++e)
  {
    const auto [a, b] = base->Edge(e);
    const auto [f1, f2] = base->EdgeFaces(e);
    const auto side = [&](vtkIdType f)
    {
      const auto& edges = base->FaceEdges(f);
      return patches[f].Side(
        static_cast<int>(std::find(edges.begin(), edges.end(), e) - edges.begin()));
    };
    const std::vector<vtkIdType> forward = side(f1);
    std::vector<vtkIdType> backward = side(f2);
    std::reverse(backward.begin(), backward.end());
    const std::string curve =
      "the curve of base edge " + Id(e) + " (base vertices " + Id(a) + "-" + Id(b) + ")";
    if (forward != backward)
    {
      return refuse(curve + " is not the same in patches " + Id(f1) + " and " + Id(f2));
    }
    std::vector<double> length(forward.size(), 0.0);
    for (size_t k = 1; k < forward.size(); ++k)
    {
      length[k] = length[k - 1] + Norm(Sub(mesh.Points[forward[k]], mesh.Points[forward[k - 1]]));
    }
    if (!(length.back() > 0.0) || !std::isfinite(length.back()))
    {
      return refuse(curve + " has zero length");
    }
    for (size_t k = 1; k + 1 < forward.size(); ++k)
    {
      curveT[forward[k]] = Quantize(length[k] / length.back());
    }
  }
  this->UpdateProgress(0.15);

  // 4-5. The solves, in batches between which progress is reported and abort honoured.
  const auto clockStart = std::chrono::steady_clock::now();
  const vtkIdType batch =
    std::max<vtkIdType>(2 * vtkSMPTools::GetEstimatedNumberOfThreads(), (numFaces + 9) / 10);
  for (vtkIdType first = 0; first < numFaces; first += batch)
  {
    const vtkIdType last = std::min(numFaces, first + batch);
    vtkSMPTools::For(
      first, last, 1, SolvePatches{
      patches, mesh, *base, curveT, this->Weights, this->Solver, this->StretchIterations });
    this->UpdateProgress(0.15 + 0.8 * static_cast<double>(last) / static_cast<double>(numFaces));
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
  }
  const double solveTime =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
  error = FirstError(patches);
  if (!error.empty())
  {
    return refuse(error);
  }

  // 6. Output: each point in the smallest patch that holds it.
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
    for (size_t k = 0; k < p.Points.size(); ++k)
    {
      const vtkIdType point = p.Points[k];
      if (baseFace->GetValue(point) == -1)
      {
        baseFace->SetValue(point, p.Face);
        coordinates->SetTypedTuple(point, p.Coordinates[k].data());
      }
    }
  }
  output->ShallowCopy(input);
  output->GetPointData()->AddArray(baseFace);
  output->GetPointData()->AddArray(coordinates);

  this->Last->Patches = std::move(patches);
  this->Last->SolveTime = solveTime;
  const vtkIdType flipped = this->GetNumberOfFlippedTriangles();
  if (flipped > 0)
  {
    std::string list;
    for (const auto& p : this->Last->Patches)
    {
      list += p.Flipped > 0 ? (list.empty() ? "" : ", ") + Id(p.Face) : "";
    }
    const std::string message = Id(flipped) +
                                (flipped == 1 ? " flipped parameter triangle in patch"
                                              : " flipped parameter triangles in patch") +
                                (list.find(',') == std::string::npos ? " " : "es ") + list;
    if (this->FailOnFlips)
    {
      return refuse(message, true);
    }
    vtkWarningMacro(<< message);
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
