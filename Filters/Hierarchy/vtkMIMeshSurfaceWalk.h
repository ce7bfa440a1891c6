// One parameterized input as a surface to move points on (private to MIMesh::FiltersHierarchy):
// every patch's triangles in one list, their neighbours across each edge and around each point,
// and a walk to the closest point of the surface from a nearby triangle. The correspondence
// stage's agreement mode (vtkMIMeshAgreeMaps) moves MIMesh vertices over S^k with it, across
// patch boundaries (the base mesh's curves), and reads each moved vertex's parameter back from
// the triangle it lands in.
#ifndef vtkMIMeshSurfaceWalk_h
#define vtkMIMeshSurfaceWalk_h

#include "vtkMIMeshInputLocator.h" // for InputLocator
#include "vtkMIMeshLevelCut.h"     // for vtkMIMeshLevelCut
#include "vtkType.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

class vtkMIMeshHierarchy;

namespace vtkMIMeshSurfaceWalk
{
using Vec3 = vtkMIMeshInputLocator::Vec3;

inline Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline Vec3 Unit(const Vec3& a)
{
  const double n = std::sqrt(Dot(a, a));
  return n > 0.0 ? Vec3{ a[0] / n, a[1] / n, a[2] / n } : Vec3{ 0.0, 0.0, 0.0 };
}

/// The closest point of triangle (a, b, c) to p, as barycentric weights w (Ericson, "Real-Time
/// Collision Detection", 5.1.5: the Voronoi regions of the corners, then of the edges; a flat
/// triangle's corner a when p is in none of them).
void ClosestWeights(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, double w[3]);
/// The squared distance from p to triangle (a, b, c): to its closest point (ClosestWeights).
double SquaredDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// The triangles around each of `numberOfPoints` points, as CSR: point p's are
/// incident[start[p]] .. incident[start[p + 1] - 1], in the order of `triangles`.
void PointTriangles(const std::vector<std::array<vtkIdType, 3>>& triangles,
  vtkIdType numberOfPoints, std::vector<vtkIdType>& start, std::vector<vtkIdType>& incident);

/// Among triangle t and the triangles around its corners (`start`, `incident`:
/// PointTriangles), the first (smallest index) of those whose squared distance to p is at most
/// the least of theirs plus `tolerance` squared, with that squared distance `d2`: a point on
/// the surface (within `tolerance`) ties with every triangle it is on; one off the surface only
/// with triangles at exactly its least distance. `xyz` holds 3 coordinates a point. A point
/// whose closest point is on an edge or at a corner of t is as close to the triangles there,
/// all around t's corners; which of them a locator returns (t) depends on the order its
/// threaded build left them in, this answer does not.
vtkIdType FirstOfTheClosest(const double* xyz,
  const std::vector<std::array<vtkIdType, 3>>& triangles, const std::vector<vtkIdType>& start,
  const std::vector<vtkIdType>& incident, vtkIdType t, const Vec3& p, double tolerance, double& d2);

/// Whether the triangle (p0, p1, p2) folds over against the surface normals n0, n1, n2 under
/// its corners: its normal at 90 degrees or more from one of them, or the triangle flat (doubled
/// area at most 1e-10 times its longest edge squared, as vtkMIMeshParameterize judges flat
/// triangles: it has no normal, and no map to another input's image).
inline bool ImageFolds(const Vec3 p[3], const Vec3 n[3])
{
  const Vec3 normal = Cross(Sub(p[1], p[0]), Sub(p[2], p[0]));
  double longest = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const Vec3 e = Sub(p[(i + 1) % 3], p[i]);
    longest = std::max(longest, Dot(e, e));
  }
  if (!(std::sqrt(Dot(normal, normal)) > 1e-10 * longest))
  {
    return true;
  }
  return !(Dot(normal, n[0]) > 0.0 && Dot(normal, n[1]) > 0.0 && Dot(normal, n[2]) > 0.0);
}

/// Each point's normal on `in`: the sum of the cross products of its patch triangles' edges
/// (area-weighted), made unit (0 for a point of no triangle).
std::vector<Vec3> PointNormals(const vtkMIMeshInputLocator::InputLocator& in);

/// Floater 2003's mean value weights of vertex v in its ring (counter-clockwise), with the
/// ring's 3D angles, from `positions` (x, y, z per vertex), into w (summing to 1).
void MeanValueWeights(
  const double* positions, vtkIdType v, const std::vector<vtkIdType>& ring, std::vector<double>& w);

/// A point of the surface: its triangle (an index into Surface::Triangles), its barycentric
/// coordinates there and its position.
struct Hit
{
  vtkIdType Triangle = -1;
  double B[3] = { 1.0, 0.0, 0.0 };
  Vec3 P{};
};

struct Surface
{
  const vtkMIMeshInputLocator::InputLocator* In = nullptr;
  std::vector<std::array<vtkIdType, 3>> Triangles;   // point ids of In->Points
  std::vector<vtkIdType> PatchStart;                 // triangle id of patch f's first triangle
  std::vector<vtkIdType> PointStart, PointTriangles; // CSR: point -> triangles around it
  std::vector<Vec3> TriangleNormals;                 // unit
  std::vector<Vec3> PointNormals;                    // area-weighted, unit
  double Area = 0.0;

  /// Gathers every patch's triangles of `in`. Returns the refusal (`name` names the input),
  /// or empty: an edge that is not in exactly two triangles (the cut mesh is not closed).
  std::string Build(const vtkMIMeshInputLocator::InputLocator& in, const std::string& name);

  /// The patch (base face) of triangle t and t's index in it.
  vtkIdType PatchOf(vtkIdType t, vtkIdType& local) const;

  /// The closest point of triangle t to y.
  Hit Closest(vtkIdType t, const Vec3& y) const;

  /**
   * The closest point of the surface to y found by walking from triangle `start`: from the
   * current triangle's closest point, to the triangles around the corners of the feature it
   * lies on (an edge or a corner) while one of them is closer. A local minimum of the distance,
   * which is the closest point for a y near the surface and a start near y.
   */
  Hit Project(const Vec3& y, vtkIdType start) const;

  /// The surface's normal at a hit, interpolated from the point normals (unit).
  Vec3 Normal(const Hit& h) const;

  /// The parameter of a hit: its base face (returned) and barycentric (u, v) on that face.
  vtkIdType Parameter(const Hit& h, double uv[2]) const;

  /// The hit of the parameter (u, v) on base face f (eq. (2) in f's patch).
  Hit Locate(vtkIdType f, const double uv[2]) const;
};

/// The MIMesh's vertices on one input while a stage moves them over it (the agreement and the
/// approximation modes of the correspondence stage): the surface, the input's scale
/// (1 / sqrt(area), so that inputs of any size compare), and per hierarchy vertex where it is
/// and where the fit put it.
struct Moving
{
  Surface S;
  double Scale = 1.0;
  double* Positions = nullptr;
  std::vector<Hit> At;
  std::vector<Vec3> Fit;

  /// Input k of `h` on the surface of `in`: every vertex at its parameter on input k, at the
  /// fit's exact position. Returns the refusal, or empty.
  std::string Build(vtkMIMeshHierarchy* h, int k, const vtkMIMeshInputLocator::InputLocator& in);
  /// Stores every vertex's parameter on input k, read back from the triangle it is on (base
  /// vertices keep their corner), as the hierarchy's per-input parameters.
  void StoreParameters(vtkMIMeshHierarchy* h, int k) const;
  /// The vertices of cut m made at `level` follow their parents: moved by the mean of the
  /// parents' displacements since the fit, then back onto the surface (in parallel).
  void Carry(const vtkMIMeshHierarchy* h, const vtkMIMeshLevelCut& m, int level);

  Vec3 P(vtkIdType v) const
  {
    return { this->Positions[3 * v], this->Positions[3 * v + 1], this->Positions[3 * v + 2] };
  }
  void Set(vtkIdType v, const Hit& h)
  {
    this->At[v] = h;
    std::copy(h.P.begin(), h.P.end(), this->Positions + 3 * v);
  }
};

using Vec2 = std::array<double, 2>;

/// A tangent frame (t1, t2) at a point of normal n.
struct Frame
{
  Vec3 T1, T2;
  explicit Frame(const Vec3& n)
  {
    const Vec3 a = std::abs(n[0]) < 0.6 ? Vec3{ 1.0, 0.0, 0.0 } : Vec3{ 0.0, 1.0, 0.0 };
    this->T1 = Unit(Cross(n, a));
    this->T2 = Cross(n, this->T1);
  }
  /// d's coordinates in the frame, times `scale`.
  Vec2 Of(const Vec3& d, double scale) const
  {
    return { scale * Dot(d, this->T1), scale * Dot(d, this->T2) };
  }
};

/// Whether triangle t of cut m folds on the input of `in` (ImageFolds against the normals of
/// the input's triangles under its corners), with vertex `moved` at `h` (if given).
bool Folds(
  const Moving& in, const vtkMIMeshLevelCut& m, vtkIdType t, vtkIdType moved, const Hit* h);
/// Flags of v's triangles in cut m folding with v at h; returns how many fold.
int FoldFlags(const Moving& in, const vtkMIMeshLevelCut& m, vtkIdType v, const Hit& h,
  std::vector<char>& flags);
/// Whether `after` flags no triangle that `before` did not.
bool NoNewFold(const std::vector<char>& before, const std::vector<char>& after);

/// What a run of a moving mode did: per level l (1..L) and input k, at (l - 1) * K + k, the
/// triangles of cut l that fold on input k (Folds) before and after; the steps taken.
struct MoveCounts
{
  std::vector<vtkIdType> Initial, Final;
  vtkIdType Steps = 0;
};

/// Runs `move(index)` (index into m.Movable; returns the steps taken) for every movable vertex
/// of cut m, colour by colour, each colour in parallel (vtkSMPTools: no two vertices of a colour
/// share a triangle); returns the steps.
vtkIdType MoveByColour(const vtkMIMeshLevelCut& m, const std::function<int(size_t)>& move);

/**
 * A mode of the correspondence stage that moves the vertices over the inputs (AGREE,
 * APPROXIMATE), run by Mode::Run: Begin once the inputs are on their surfaces, then per level
 * l = 1..L StartLevel and Round after Round (each returns the steps it took) until one takes no
 * step or `iterations` were done.
 */
struct Mode
{
  std::vector<Moving> Inputs;

  virtual ~Mode() = default;
  virtual void Begin(const std::vector<vtkMIMeshLevelCut>& levels) { (void)levels; }
  virtual void StartLevel(const vtkMIMeshLevelCut& m, int level) = 0;
  virtual vtkIdType Round(const vtkMIMeshLevelCut& m, int level) = 0;

  /// Puts every input's vertices on its surface (Moving::Build), runs the levels of `levels`
  /// (entry 0 unused) as above, counts the folds before and after, and stores the per-input
  /// parameters. `progress` gets the share done after each level and returns false to stop.
  /// Returns the refusal, or empty.
  std::string Run(vtkMIMeshHierarchy* h,
    const std::vector<vtkMIMeshInputLocator::InputLocator>& locators,
    const std::vector<vtkMIMeshLevelCut>& levels, int iterations, MoveCounts& counts,
    const std::function<bool(double)>& progress);
};

/// Appends to `out` the folding triangles of cut l on input k, for l = 1..L and every k
/// (`levels[l]` the cut of level l; entry 0 unused).
void CountFolds(const std::vector<Moving>& inputs, const std::vector<vtkMIMeshLevelCut>& levels,
  std::vector<vtkIdType>& out);

/**
 * The offset p of least `energy(p)` (a function of a 2D offset, infinite where not allowed)
 * near 0: Newton's method, the derivatives by central differences (step 1e-4 `reach`), a
 * backtracking line search, at most `iterations` steps of at most half `reach` each, and in
 * all at most half `reach` from 0 (where a tangent plane still describes the surface).
 */
template <typename Energy>
Vec2 Minimize(const Energy& energy, double reach, int iterations = 4)
{
  const double h = 1e-4 * reach;
  Vec2 p{ 0.0, 0.0 };
  double value = energy(p);
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    auto at = [&](double dx, double dy) { return energy(Vec2{ p[0] + dx, p[1] + dy }); };
    const double xp = at(h, 0), xm = at(-h, 0), yp = at(0, h), ym = at(0, -h);
    const double pp = at(h, h), pm = at(h, -h), mp = at(-h, h), mm = at(-h, -h);
    if (!std::isfinite(xp + xm + yp + ym + pp + pm + mp + mm))
    {
      break;
    }
    const double gx = (xp - xm) / (2 * h), gy = (yp - ym) / (2 * h);
    const double g = std::hypot(gx, gy);
    if (!(g > 0.0))
    {
      break;
    }
    const double hxx = (xp - 2 * value + xm) / (h * h), hyy = (yp - 2 * value + ym) / (h * h);
    const double hxy = (pp - pm - mp + mm) / (4 * h * h);
    const double det = hxx * hyy - hxy * hxy;
    Vec2 d;
    if (hxx > 0.0 && det > 0.0)
    {
      d = { -(hyy * gx - hxy * gy) / det, -(hxx * gy - hxy * gx) / det };
    }
    else
    {
      d = { -0.25 * reach * gx / g, -0.25 * reach * gy / g };
    }
    const double length = std::hypot(d[0], d[1]);
    if (length > 0.5 * reach)
    {
      d = { d[0] * 0.5 * reach / length, d[1] * 0.5 * reach / length };
    }
    bool lowered = false;
    for (double a = 1.0; a > 1e-3; a *= 0.5)
    {
      const Vec2 q{ p[0] + a * d[0], p[1] + a * d[1] };
      const double trial = energy(q);
      if (trial < value)
      {
        p = q;
        value = trial;
        lowered = true;
        break;
      }
    }
    if (!lowered || std::hypot(d[0], d[1]) < 1e-6 * reach)
    {
      break;
    }
  }
  const double length = std::hypot(p[0], p[1]);
  if (length > 0.5 * reach)
  {
    p = { p[0] * 0.5 * reach / length, p[1] * 0.5 * reach / length };
  }
  return p;
}
} // namespace vtkMIMeshSurfaceWalk

#endif
