// Private to MIMesh::FiltersCore: the construction of vtkMIMeshPatchPartition's curves, one
// per base edge, traced and cut into the mesh one after the other so that together they stay
// valid (Praun et al. 2001): an order (spanning tree first), and for each curve the sectors
// at its corners and the blocking of what is already traced (CurveTracer, TraceSegment).
#ifndef vtkMIMeshCurveNetwork_h
#define vtkMIMeshCurveNetwork_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkMIMeshCurveTracer.h"    // for RefineSettings
#include "vtkMIMeshCutMesh.h"        // for CutMesh

#include <functional> // for std::function
#include <vector>     // for std::vector

class vtkMIMeshBaseTopology;

namespace mimesh
{
namespace partition
{
/// Where the curves of one input S^k run between: the base mesh's corners on S^k and each
/// base edge's waypoints.
struct CurveEnds
{
  std::vector<vtkIdType> CornerOf; // base vertex -> its mesh vertex
  /// Per base edge: its corner, mid-points and corner on the mesh, smaller base vertex first.
  std::vector<std::vector<vtkIdType>> Waypoints;
  std::vector<char> Reserved; // per mesh vertex of S^k: some curve's mid-point
};

/// The order in which to trace the base edges: with `spanningTreeFirst`, a minimum spanning
/// tree of the base mesh (Kruskal, by the straight-line length through each edge's
/// waypoints), then the other edges; each group shortest first. Without: shortest first.
MIMESHFILTERSCORE_EXPORT std::vector<vtkIdType> OrderEdges(const CutMesh& mesh,
  const vtkMIMeshBaseTopology* base, const CurveEnds& ends, bool spanningTreeFirst);

/// Marks in `allowed` (reset first: one mark per mesh face) the faces around corner a in which
/// the curve of base edge e may leave it: the sector between the traced curves that neighbour
/// e in the base mesh's counter-clockwise order at a. With fewer than two of them traced, all
/// faces around a.
MIMESHFILTERSCORE_EXPORT void SectorFaces(const CutMesh& mesh, const vtkMIMeshBaseTopology* base,
  const CurveEnds& ends, const std::vector<char>& traced, vtkIdType e, vtkIdType a, Marks& allowed);

/// How TraceCurves traces (vtkMIMeshPatchPartition's parameters).
struct TraceSettings
{
  /// Block traced curves, keep the corners' sectors (ConstructValidity).
  bool Construct = true;
  /// A* weight of the coarse search and of its repair (CoarseHeuristicWeight).
  double CoarseHeuristicWeight = 1.2;
  /// The refined search and the straightening.
  RefineSettings Refine;
};

/// What TraceCurves did.
struct TraceOutcome
{
  std::vector<vtkIdType> Failed;   // base edges for which no valid curve was found
  std::vector<vtkIdType> Repaired; // base edge of each segment traced across faces (repair)
  int CutFailures = 0;             // segments that did not become edges (never, if all is well)
  bool Aborted = false;            // `progress` asked to stop
  double TraceSeconds = 0.0;       // tracing, without the cutting
  double CutSeconds = 0.0;         // cutting the curves into the mesh
};

/// Traces the curve of every base edge in `order`, segment by segment between its
/// waypoints, cuts each into `mesh` at once and records it in mesh.Curves. A curve that
/// finds no valid region is not retried later, since every later curve only blocks more (and
/// narrows its corners' sectors). After each curve, `progress` is told the fraction done
/// (0 to 0.9); it returns true to abort.
MIMESHFILTERSCORE_EXPORT TraceOutcome TraceCurves(CutMesh& mesh, const vtkMIMeshBaseTopology* base,
  const CurveEnds& ends, const std::vector<vtkIdType>& order, const TraceSettings& settings,
  const std::function<bool(double, vtkIdType)>& progress);

/// The length of curve e of `mesh` (the polyline through its vertices); final once traced,
/// since later curves cannot cross it.
MIMESHFILTERSCORE_EXPORT double CurveLength(const CutMesh& mesh, vtkIdType e);

/// The length of each curve of `mesh` (the polyline through its vertices).
MIMESHFILTERSCORE_EXPORT std::vector<double> CurveLengths(const CutMesh& mesh);
} // namespace partition
} // namespace mimesh

#endif
