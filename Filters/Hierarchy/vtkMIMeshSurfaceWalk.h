// One parameterized input as a surface to move points on (private to MIMesh::FiltersHierarchy):
// every patch's triangles in one list, their neighbours across each edge and around each point,
// and a walk to the closest point of the surface from a nearby triangle. The correspondence
// stage's agreement mode (vtkMIMeshAgreeMaps) moves MIMesh vertices over S^k with it, across
// patch boundaries (the base mesh's curves), and reads each moved vertex's parameter back from
// the triangle it lands in.
#ifndef vtkMIMeshSurfaceWalk_h
#define vtkMIMeshSurfaceWalk_h

#include "vtkMIMeshInputLocator.h" // for InputLocator
#include "vtkType.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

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
} // namespace vtkMIMeshSurfaceWalk

#endif
