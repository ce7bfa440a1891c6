// Private to MIMesh::FiltersCore: the exact shortening of a path that vtkMIMeshPatchPartition's
// tracer found (CurveTracer).
//
// The faces the path passes through, unfolded into the plane, form a strip, and the shortest
// path inside the strip is found by the funnel algorithm (Lee and Preparata 1984). Where that
// path bends at a free vertex around which the other side is shorter (less than pi of surface
// angle), the strip is moved to the other side and the funnel run again, until no bend can be
// undone (the wedge flips of Sharp and Crane's FlipOut, 2020, done on the strip). The result
// is a geodesic among the vertices it may not pass: curves, other corners and mid-points
// (SearchRequest::Blocks), which it keeps a clearance from (a fraction of each edge).
#ifndef vtkMIMeshCurveStraightener_h
#define vtkMIMeshCurveStraightener_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkMIMeshCurveTracer.h"    // for SearchRequest
#include "vtkMIMeshCutMesh.h"        // for CutMesh, PathPoint
#include "vtkMIMeshKeyIndex.h"       // for KeyIndex

#include <algorithm> // for std::min
#include <array>     // for std::array
#include <utility>   // for std::pair
#include <vector>    // for std::vector

namespace mimesh
{
namespace partition
{
class MIMESHFILTERSCORE_EXPORT CurveStraightener
{
public:
  /// `r`: the request the path was found for (its source, target, sectors and blocked
  /// vertices); kept by reference. `scale`: the mean edge length, which the clearance (0.1 of
  /// it) and the snapping distance (0.05 of it) follow.
  CurveStraightener(const CutMesh& mesh, const SearchRequest& r, double scale);

  /// The point at fraction u from a on the edge (a, b), kept Clearance away from a vertex it
  /// may not pass (at most half the edge), and moved onto a free vertex closer than Snap (so
  /// that cutting makes no sliver faces and no tiny edges for later curves to squeeze
  /// through).
  PathPoint Place(vtkIdType a, vtkIdType b, double u) const;

  /// Every edge point of the path placed by Place (repeated vertices dropped).
  std::vector<PathPoint> Regularize(const std::vector<PathPoint>& path) const;

  /// The shortened path, or an empty one when the path's strip cannot be built.
  std::vector<PathPoint> Run(const std::vector<PathPoint>& path);

  /// Joins each point to the last later one it shares a face with (the straight segment in
  /// that face is no longer), so that no face holds more than two points of the path: a face
  /// with three (after cutting, a triangle with all its corners on one curve) or an interior
  /// edge between two points of one curve would have no area in the parameterization. The
  /// corner sectors are kept: the first and last segments stay in allowed faces.
  std::vector<PathPoint> Shortcut(const std::vector<PathPoint>& path) const;

  double Length(const std::vector<PathPoint>& path) const;

  Point Position(const PathPoint& p) const
  {
    if (p.B < 0)
    {
      return this->Mesh.P[p.A];
    }
    return PointOnEdge(this->Mesh.P[p.A], this->Mesh.P[p.B], p.S);
  }

private:
  using Vec2 = std::array<double, 2>;
  // An edge the strip crosses, unfolded.
  struct Portal
  {
    Vec2 Left, Right; // as the funnel sees them (shrunk away from blocked vertices)
    Vec2 A, B;        // the edge's ends, A < B by id
    vtkIdType VA, VB; // -1 for the source and target "portals"
    vtkIdType VLeft, VRight;
  };
  // A corner of the funnel's path: (portal, on its left side?).
  using Apex = std::pair<size_t, bool>;

  bool Blocked(vtkIdType v) const { return this->Request.Blocks(this->Mesh, v); }

  // The clearance as a fraction of edge (a, b), at most half of it.
  double ClearFraction(vtkIdType a, vtkIdType b) const
  {
    const double length = Distance(this->Mesh.P[a], this->Mesh.P[b]);
    return length > 0.0 ? std::min(0.5, this->Clearance / length) : 0.5;
  }

  bool Has(vtkIdType f, vtkIdType v) const
  {
    const auto& t = this->Mesh.T[f];
    return t[0] == v || t[1] == v || t[2] == v;
  }

  std::vector<vtkIdType> FacesOf(const PathPoint& p) const;
  void AppendFacesOf(const PathPoint& p, std::vector<vtkIdType>& out) const;
  double CornerAngle(vtkIdType f, vtkIdType v) const;
  // The surface angle around v, summed once per straightener (the mesh does not change while
  // it runs, and the funnel asks again at every iteration).
  double TotalAngle(vtkIdType v) const;
  // The faces around v from f to g (both excluded), along the side of smaller angle when
  // `avoid` is null, else along the side that does not contain `avoid` (the faces of the other
  // run).
  bool Around(vtkIdType v, vtkIdType f, vtkIdType g, std::vector<vtkIdType>& between,
    const std::vector<vtkIdType>* avoid = nullptr) const;
  // The faces the path runs through, each adjacent to the next across an edge.
  bool BuildStrip(const std::vector<PathPoint>& path, std::vector<vtkIdType>& strip) const;
  // Removes loops (a face visited twice) and trims the strip to the last face around the
  // source and the first around the target; false when that breaks a corner's sector.
  bool Clean(std::vector<vtkIdType>& strip) const;
  // Moves the run of strip faces around v to v's other side.
  bool Flip(vtkIdType v, std::vector<vtkIdType>& strip) const;
  // Unfolds the strip, runs the funnel, and maps the result back onto the mesh. flipAt gets
  // the free vertices where the path bends with less than pi of angle on the other side.
  bool Funnel(const std::vector<vtkIdType>& strip, std::vector<PathPoint>& out,
    std::vector<vtkIdType>& flipAt) const;
  // The strip unfolded into the plane: the source, each edge crossed, the target.
  bool Unfold(const std::vector<vtkIdType>& strip, std::vector<Portal>& portals) const;
  // The funnel (Mononen's "simple stupid funnel") through the portals: the path's corners.
  std::vector<Apex> Apexes(const std::vector<Portal>& portals) const;
  // The funnel's path back on the mesh: each apex, and where each straight piece crosses
  // each portal.
  void MapBack(const std::vector<Portal>& portals, const std::vector<Apex>& apexes,
    std::vector<PathPoint>& out, std::vector<vtkIdType>& flipAt) const;

  const CutMesh& Mesh;
  const SearchRequest& Request;
  double Clearance, Snap;
  mutable KeyIndex StripIndex;      // Clean's, kept to reuse its memory
  mutable KeyIndex TotalAngleIndex; // vertex -> its place in TotalAngles
  mutable std::vector<double> TotalAngles;
};
} // namespace partition
} // namespace mimesh

#endif
