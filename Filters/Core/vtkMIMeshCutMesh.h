// Private to MIMesh::FiltersCore: the triangle mesh that vtkMIMeshPatchPartition cuts its
// curves into, and the points of a traced curve on it.
//
// Faces are split in place (the old face dies, new ones are appended) and vertices are only
// ever appended, so the ids of the input mesh S^k stay valid. The small queries the tracer
// asks in its inner loop (OnCurve, IsCurveEdge, AppendFacesOfEdge) are defined here, inline.
#ifndef vtkMIMeshCutMesh_h
#define vtkMIMeshCutMesh_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkType.h"                 // for vtkIdType

#include <array>         // for std::array
#include <cmath>         // for std::sqrt
#include <cstdint>       // for std::uint64_t
#include <unordered_map> // for std::unordered_map
#include <utility>       // for std::swap
#include <vector>        // for std::vector

class vtkPolyData;

namespace mimesh
{
namespace partition
{
using Point = std::array<double, 3>;

inline double Distance(const Point& a, const Point& b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// The point at fraction s from a towards b.
inline Point PointOnEdge(const Point& a, const Point& b, double s)
{
  return { a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]) };
}

/// The key of the undirected edge (a, b): the smaller id in the high 32 bits.
inline std::uint64_t EdgeKey(vtkIdType a, vtkIdType b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
}

/// A point of a traced curve: mesh vertex A (B == -1), or the point at fraction S from A on
/// the edge (A < B).
struct PathPoint
{
  vtkIdType A, B;
  double S;
};

class MIMESHFILTERSCORE_EXPORT CutMesh
{
public:
  std::vector<Point> P;
  std::vector<std::array<vtkIdType, 3>> T;
  std::vector<char> Alive;
  std::vector<std::vector<vtkIdType>> VF;           // live faces around each vertex, oldest first
  std::vector<vtkIdType> Corner;                    // base vertex, or -1
  std::vector<std::vector<vtkIdType>> VertexCurves; // curves through a non-corner vertex
  std::unordered_map<std::uint64_t, std::vector<vtkIdType>> CurveEdges; // mesh edge -> curves
  std::vector<std::vector<vtkIdType>> Curves; // per base edge: its vertices, smaller corner first

  /// The points and triangles of `mesh` (its polys, all triangles), no corners, no curves.
  void Assign(vtkPolyData* mesh);

  /// The mean length of the faces' edges (each interior edge counted twice, dead faces too:
  /// ask before cutting).
  double MeanEdgeLength() const;

  vtkIdType AddVertex(const Point& p)
  {
    this->P.push_back(p);
    this->VF.emplace_back();
    this->Corner.push_back(-1);
    this->VertexCurves.emplace_back();
    return static_cast<vtkIdType>(this->P.size() - 1);
  }

  vtkIdType AddFace(vtkIdType a, vtkIdType b, vtkIdType c)
  {
    const vtkIdType f = static_cast<vtkIdType>(this->T.size());
    this->T.push_back({ a, b, c });
    this->Alive.push_back(1);
    this->VF[a].push_back(f);
    this->VF[b].push_back(f);
    this->VF[c].push_back(f);
    return f;
  }

  template <typename F>
  void ForFaces(vtkIdType v, F&& f) const
  {
    for (vtkIdType face : this->VF[v])
    {
      f(face);
    }
  }

  /// Face f dies: it leaves the lists of its corners (the others keep their order), so that
  /// walks around a vertex need not read Alive.
  void Kill(vtkIdType f);

  /// Appends the live faces of edge (a, b) to `out`, in the order of VF[a].
  void AppendFacesOfEdge(vtkIdType a, vtkIdType b, std::vector<vtkIdType>& out) const
  {
    for (vtkIdType f : this->VF[a])
    {
      const auto& t = this->T[f];
      if (t[0] == b || t[1] == b || t[2] == b)
      {
        out.push_back(f);
      }
    }
  }

  std::vector<vtkIdType> FacesOfEdge(vtkIdType a, vtkIdType b) const
  {
    std::vector<vtkIdType> out;
    this->AppendFacesOfEdge(a, b, out);
    return out;
  }

  bool IsCurveEdge(vtkIdType a, vtkIdType b) const
  {
    return this->CurveEdges.count(EdgeKey(a, b)) > 0;
  }

  /// A corner, or a vertex of a traced curve.
  bool OnCurve(vtkIdType v) const { return this->Corner[v] >= 0 || !this->VertexCurves[v].empty(); }

  /// Inserts a vertex on edge (a, b) at fraction s from a and splits the faces on both sides.
  vtkIdType SplitEdge(vtkIdType a, vtkIdType b, double s);

  /// Makes the straight segment u-w (inside the flat region of one original face) a chain of
  /// edges, splitting the edges it crosses; returns the vertices strictly between u and w.
  /// Needed where an earlier split of the same face left u and w without a common edge.
  std::vector<vtkIdType> InsertSegment(vtkIdType u, vtkIdType w);

  /// Cuts a traced path into the mesh: a vertex is inserted where it crosses an edge, and
  /// segments that are no edge yet are made chains of edges (InsertSegment). Returns the
  /// path's vertices; `failures` counts the segments that still are no edge (never, if all
  /// is well).
  std::vector<vtkIdType> CutPath(const std::vector<PathPoint>& path, int& failures);

  /// Marks the chain of vertices `verts` as part of curve e (its non-corner vertices and its
  /// edges), at once, so that the next segment of the curve cannot cross it.
  void MarkCurve(vtkIdType e, const std::vector<vtkIdType>& verts);

  /// The faces around v in counter-clockwise order (seen from outside), as (face, from, to)
  /// with the face being (v, from, to); starts after the edge (v, start) when given.
  std::vector<std::array<vtkIdType, 3>> Ring(vtkIdType v, vtkIdType start = -1) const;
};
} // namespace partition
} // namespace mimesh

#endif
