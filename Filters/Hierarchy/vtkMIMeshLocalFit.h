/**
 * The local subdivision fitting of paper section 3.3 (eq. (3), (4), steps 1-5), private to
 * MIMesh::FiltersHierarchy: vtkMIMeshFit runs it when its Epsilon is set.
 *
 * Samples. Every point of input k's parameterized cut mesh with a parameter (BaseFace f0 and
 * (u, v), as vtkMIMeshParameterize writes them) is a sample of S^k; it belongs to the one
 * MIMesh face whose parameter triangle holds (u, v) in f0's quad-tree: at a 4-to-1 split,
 * with w its barycentric weights on the face's corners, child i (i < 3) when w_i >= 1/2, else
 * the middle child (the children of Fig. 4 tile the face exactly). A point on a base edge or
 * base vertex belongs to the face of its kept base face (the smaller one) only.
 *
 * Error. E^k(f), eq. (3), is the largest Euclidean distance from f's samples of S^k to f's
 * triangle on S^k (its corners' positions on input k), each distance to the closest point
 * of the triangle (Ericson 2005, "Real-Time Collision Detection" 5.1.5: the Voronoi region of
 * the point decides between a corner, an edge and the inside). E(f), eq. (4), is
 * max_k E^k(f) / B(S^k), B the diagonal of S^k's bounding box. A face without samples has
 * E = 0 (without the two-sided error, below).
 *
 * Two-sided error (beyond the paper, Settings::TwoSided). Eq. (3) measures from S^k to the
 * face only, so a triangle may bridge a gap of S^k (between a horn and an ear, where the
 * parameterization squeezes the surface between them) while every sample that falls in it
 * lies near it. With TwoSided, E^k(f) is also at least the distance from each of the three
 * edge midpoints and the centroid of f's triangle on S^k to S^k (the closest point of the cut
 * mesh's triangles, found in a uniform grid of the triangles, one per input, that the threads
 * share): near where the face's split puts its new vertices, and its middle. A
 * point nearer to a corner of the face than the face's largest distance so far cannot raise
 * it and is not looked up.
 *
 * Refinement. Steps 2-5: every leaf with E(f) > epsilon below the maximum level is split
 * 4-to-1, its samples handed to its children; then the leaves around them that the red-green
 * closure needs split are (step 4: a leaf with two T-vertices or a neighbour two levels finer,
 * vtkMIMeshHierarchy::NeedsClosureSplit), found from a map of the leaves' edges that looks only
 * at the split faces' neighbours (the same least restricted refinement as
 * vtkMIMeshHierarchy::Restrict(), without its passes over every leaf), those splits also
 * handing their samples on; the new vertices are placed (by
 * the caller's `place`, the uniform fit's point location); the new leaves' errors are
 * computed, and so on until no leaf is over epsilon (or at the maximum level). The closure's
 * bisections are made when a level is extracted (vtkMIMeshHierarchy::GetConformingFaces).
 *
 * Slivers (beyond the paper). On the inputs a bisection can be much thinner than its face: the
 * T-vertex sits on the surface, and the face's angle at the opposite corner is halved. A leaf
 * whose bisection would make an angle under Settings::MinimumClosureAngle on some input, where
 * the leaf itself has none, is split 4-to-1 instead, and the closure goes on from its
 * neighbours; every cut of the tree then has only
 * bisections without such new slivers (a T-vertex in a cut is one of the full tree's).
 */
#ifndef vtkMIMeshLocalFit_h
#define vtkMIMeshLocalFit_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkPolyData.h"                  // for vtkSmartPointer<vtkPolyData>
#include "vtkSmartPointer.h"              // for Samples::Surface
#include "vtkType.h"

#include <array>
#include <functional>
#include <vector>

class vtkMIMeshHierarchy;

namespace vtkMIMeshLocalFit
{
/// One input's samples.
struct Samples
{
  std::vector<std::array<double, 3>> Points;
  std::vector<vtkIdType> Face;           // base face of the parameter
  std::vector<std::array<double, 2>> Uv; // (u, v) on it
  double Diagonal = 1.0;                 // B(S^k)
  /// The cut mesh's triangles, for the two-sided error (Settings::TwoSided); else null.
  vtkSmartPointer<vtkPolyData> Surface;
};

/// The samples of a parameterized cut mesh (points with BaseFace >= 0); its arrays checked.
/// `surface`: keep its triangles too (the two-sided error).
Samples Gather(vtkPolyData* parameterized, bool surface = false);

/// What a refinement is asked for (vtkMIMeshFit's settings of the same names).
struct Settings
{
  double Epsilon = 0.01;
  int MaximumLevel = 8;
  vtkIdType MaximumNumberOfFaces = 0; ///< RefineToBudget's budget
  /// Degrees: a leaf with one T-vertex whose bisection would make a triangle with a smaller
  /// angle on some input, where the leaf itself has none, is split 4-to-1 instead (with the
  /// closure that split needs). 0: the paper's closure, bisect every such leaf.
  double MinimumClosureAngle = 0.0;
  /// E^k(f) also at least the distance from f's edge midpoints and centroid on S^k to S^k (see
  /// the file doc); needs every input's Samples::Surface.
  bool TwoSided = false;
};

/// What a refinement did.
struct Result
{
  vtkIdType Splits = 0;        ///< faces split because E(f) > epsilon
  vtkIdType ClosureSplits = 0; ///< faces split by the closure, AngleSplits included
  /// Faces split 4-to-1 because their bisection would have made an angle under
  /// MinimumClosureAngle (see Settings).
  vtkIdType AngleSplits = 0;
  /// Per input k: the splits only input k asked for (E^k(f) / B(S^k) over epsilon for k
  /// alone): the "redundantly subdivided faces" of the other inputs the paper admits.
  std::vector<vtkIdType> SoleAsker;
  int Rounds = 0;       ///< rounds of steps 2-4
  bool Aborted = false; ///< progress asked to stop
};

/**
 * Steps 2-5 on `hierarchy`, whose leaves are placed: refines until no leaf below
 * MaximumLevel has E(f) > Epsilon. After each round's placing, leaves whose bisection would
 * make a sliver (Settings::MinimumClosureAngle) are split, closed and placed, until none is
 * left. `place(first, last)` places vertices first..last-1; `progress(round)`, called after
 * each round, returns false to abort. `errors` gets E(f) per face (NaN where not computed),
 * `perInput` E^k(f) / B(S^k) per face and input: exact for the leaves; a face split for its
 * error keeps a value over Epsilon for the inputs that asked for the split (the scan of its
 * samples stops at the first one over Epsilon), and its exact E^k(f) for the others.
 */
Result Refine(vtkMIMeshHierarchy* hierarchy, const std::vector<Samples>& inputs,
  const Settings& settings, const std::function<void(vtkIdType, vtkIdType)>& place,
  const std::function<bool(int round)>& progress, std::vector<double>& errors,
  std::vector<double>& perInput);

/**
 * The face budget (beyond the paper): from `hierarchy` (restricted, placed), splits the leaf
 * with the largest E(f) first (a priority queue), with the closure its split needs (looking
 * only at the split faces' neighbours, slivers avoided as in Refine), while the conforming
 * mesh of the leaves has fewer than MaximumNumberOfFaces faces (the leaves, plus one for each
 * leaf the closure bisects) and the worst leaf below MaximumLevel is over Epsilon. The last
 * split, with its closure, may take the count a few faces past the budget. `progress(n)` is
 * called every 256 splits.
 */
Result RefineToBudget(vtkMIMeshHierarchy* hierarchy, const std::vector<Samples>& inputs,
  const Settings& settings, const std::function<void(vtkIdType, vtkIdType)>& place,
  const std::function<bool(int)>& progress, std::vector<double>& errors,
  std::vector<double>& perInput);

/// Whether bisecting leaf `face` at its one T-vertex (the closure's red split) would make a
/// triangle with an angle under `degrees` on an input where the face has none (false for a
/// leaf without exactly one T-vertex). Its corners and T-vertex must be placed.
MIMESHFILTERSHIERARCHY_EXPORT bool BisectionMakesSliver(
  const vtkMIMeshHierarchy* hierarchy, vtkIdType face, double degrees);

/// The two-sided error's closest points (its grid of `surface`'s triangles, built once): the
/// squared distance from each of `points` to the triangles of `surface`.
MIMESHFILTERSHIERARCHY_EXPORT std::vector<double> SquaredDistancesToSurface(
  vtkPolyData* surface, const std::vector<std::array<double, 3>>& points);

/// The distance from `p` to the triangle (a, b, c): to its closest point (see the file doc;
/// vtkMIMeshSurfaceWalk::ClosestWeights, shared with the correspondence stage).
MIMESHFILTERSHIERARCHY_EXPORT double PointTriangleDistance(
  const double p[3], const double a[3], const double b[3], const double c[3]);
}

#endif
