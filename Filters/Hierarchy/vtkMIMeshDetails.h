/**
 * @class   vtkMIMeshDetails
 * @brief   the MIMesh as a base mesh and detail coefficients (paper section 4.2, eq. (5))
 *
 * Every vertex p^i of level i > 0 is the midpoint of an edge (p_s^{i-1}, p_e^{i-1}) of a coarser
 * face, the two parents vtkMIMeshHierarchy records, plus a difference vector, its detail
 * coefficient:
 *
 *     p^i = 1/2 (p_s^{i-1} + p_e^{i-1}) + D_i                                  eq. (5)
 *
 * so that a MIMesh is M^0 and the details of every input (the paper's re-definition). Compute
 * gives input k's details as one array over the hierarchy's vertices: D_v for a vertex with
 * parents, and the vertex's own position for a base vertex (M^0's vertex; it has no parents),
 * so that the array alone is the MIMesh on that input. Reconstruct is the inverse: coarse to
 * fine, each vertex's parents first. Both work on adaptive hierarchies (leaves at different
 * levels) alike: a vertex's parents are the corners of the face that made it, always of a
 * coarser level.
 *
 * The round trip is not bit-exact (D = p - m and m + D each round once), but the rounding does
 * not grow with the levels beyond a few units in the last place: the tests check 1e-12 of the
 * bounding-box diagonal on every level and input.
 *
 * Refinement (C++ only) is the parent structure as flat arrays over any closed set of vertices
 * (a level's vertices, renumbered, as vtkMIMeshExtractLevel writes them: every vertex's parents
 * are in the set), ordered coarse to fine in level groups, for the loops that follow eq. (5)
 * (Propagate: values[v] = 1/2 (values[s] + values[e]) + add[v]); a level group's vertices are
 * independent, so each group is one threaded loop.
 *
 * @sa vtkMIMeshHierarchy vtkMIMeshInterpolate
 */
#ifndef vtkMIMeshDetails_h
#define vtkMIMeshDetails_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h"  // for the returned arrays
#include "vtkWrappingHints.h" // for VTK_WRAPEXCLUDE

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkDoubleArray;
class vtkMIMeshHierarchy;

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshDetails : public vtkObject
{
public:
  static vtkMIMeshDetails* New();
  vtkTypeMacro(vtkMIMeshDetails, vtkObject);

  /**
   * The details of input k of `hierarchy` (eq. (5)): one 3-tuple per hierarchy vertex, in the
   * inputs' unit; a base vertex's tuple is its position. Null when k is not an input.
   */
  static vtkSmartPointer<vtkDoubleArray> Compute(vtkMIMeshHierarchy* hierarchy, int k);

  /**
   * The positions that `details` (Compute's array of some input) describe: one 3-tuple per
   * hierarchy vertex. Null when `details` does not have one 3-tuple per vertex.
   */
  static vtkSmartPointer<vtkDoubleArray> Reconstruct(
    vtkMIMeshHierarchy* hierarchy, vtkDoubleArray* details);

  /// The parents of a set of vertices, coarse to fine (see the class doc).
  struct VTK_WRAPEXCLUDE Refinement
  {
    /// Per vertex of the set: its two parents in the set's numbering, or -1, -1.
    std::vector<std::array<vtkIdType, 2>> Parents;
    /// The vertices with parents, level by level: Order[LevelStart[l] .. LevelStart[l + 1]) are
    /// level l + 1's.
    std::vector<vtkIdType> Order;
    std::vector<vtkIdType> LevelStart;
    /// Per vertex of the set: the corners opposite its parent edge in the two faces on that
    /// edge that were split (-1 where that face was not: an edge on the border of a finer
    /// region), for the local frames.
    std::vector<std::array<vtkIdType, 2>> Opposite;
  };

  /**
   * The refinement of the hierarchy vertices `vertices` (vertex i of the set is hierarchy
   * vertex vertices[i]; every vertex's parents must be in the set). Empty when `vertices` is
   * empty, every vertex of the hierarchy.
   */
  VTK_WRAPEXCLUDE static Refinement MakeRefinement(
    vtkMIMeshHierarchy* hierarchy, const std::vector<vtkIdType>& vertices = {});

  /**
   * eq. (5) over a refinement, `components` values a vertex: for each vertex with parents
   * (s, e), coarse to fine, values[v] = 1/2 (values[s] + values[e]) + add[v] (add null: 0).
   * The vertices without parents keep their values.
   */
  VTK_WRAPEXCLUDE static void Propagate(
    const Refinement& refinement, int components, double* values, const double* add);

  /**
   * The local frame of a parent edge (s, e) with the faces (s, e, c) and, unless d is null,
   * (e, s, d) on it: the rows of `frame` (3 x 3, row-major) are the unit edge direction, the
   * unit normal of the faces (their sum) made orthogonal to the edge, and their cross product.
   * False (frame untouched) where the edge or the normal is degenerate.
   */
  VTK_WRAPEXCLUDE static bool EdgeFrame(
    const double s[3], const double e[3], const double c[3], const double* d, double frame[9]);

  /**
   * Details in local frames (the option beyond the paper): for each vertex of the refinement
   * with parents, its detail D (eq. (5), from `positions`, 3 a vertex) in the EdgeFrame of its
   * parent edge on the same positions, into `local`; `world` gets D itself, and `valid` whether
   * the frame existed (where not, `local` holds D). The other vertices get their positions.
   */
  VTK_WRAPEXCLUDE static void ToLocalFrames(const Refinement& refinement, const double* positions,
    double* local, double* world, std::vector<char>& valid);

  /**
   * eq. (5) with details interpolated in local frames between two targets a and b (ToLocalFrames
   * of each): coarse to fine, p_v = 1/2 (p_s + p_e) + R_v(t) ((1 - t) d^a + t d^b), R_v(t) the
   * EdgeFrame on `values` at that point; where a frame is missing (on a target or now) the world
   * details are interpolated instead. `values` holds the vertices without parents already.
   */
  VTK_WRAPEXCLUDE static void PropagateInLocalFrames(const Refinement& refinement, double* values,
    const double* localA, const double* worldA, const std::vector<char>& validA,
    const double* localB, const double* worldB, const std::vector<char>& validB, double t);

protected:
  vtkMIMeshDetails() = default;
  ~vtkMIMeshDetails() override = default;

private:
  vtkMIMeshDetails(const vtkMIMeshDetails&) = delete;
  void operator=(const vtkMIMeshDetails&) = delete;
};

#endif
