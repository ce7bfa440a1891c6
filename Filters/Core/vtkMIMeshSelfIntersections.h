/**
 * @class   vtkMIMeshSelfIntersections
 * @brief   counts the triangles of a mesh that cross another of its triangles (CGAL's
 *          self-intersection test, exact predicates)
 *
 * A morph's in-between can pass a part through another (a leg through the belly), which no
 * volume or edge measure shows. This counts the triangles involved: a triangle counts when it
 * intersects another triangle of the mesh anywhere but in the vertices or the edge the two
 * share; a degenerate triangle (zero area) counts too. The test is CGAL's
 * Polygon_mesh_processing::self_intersections: a box-intersection broad phase over the
 * triangles' bounding boxes (the role an AABB tree would play), then exact predicates
 * (Exact_predicates_inexact_constructions_kernel) on each candidate pair, with the shared
 * vertex and shared edge cases handled.
 *
 * The mesh is taken as it is connected: polygons that are all triangles, each edge shared by
 * at most two of them with consistent orientation (any level of a MIMesh, extracted or blended,
 * is). Other input is refused with -1 and GetLastError() saying why.
 *
 * @sa vtkMIMeshInBetweenQuality
 */
#ifndef vtkMIMeshSelfIntersections_h
#define vtkMIMeshSelfIntersections_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for GetLastError

class vtkDataArray;
class vtkPolyData;

class MIMESHFILTERSCORE_EXPORT vtkMIMeshSelfIntersections : public vtkObject
{
public:
  static vtkMIMeshSelfIntersections* New();
  vtkTypeMacro(vtkMIMeshSelfIntersections, vtkObject);

  /**
   * The number of triangles of `mesh` that intersect another of its triangles (see the class
   * description), with the points `points` (3 components a point, as many as the mesh has;
   * null: the mesh's own points). -1 when the mesh is not a triangle mesh as described, or
   * `points` does not fit it (GetLastError()).
   */
  vtkIdType Count(vtkPolyData* mesh, vtkDataArray* points = nullptr);

  /// Why the last Count returned -1, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshSelfIntersections() = default;
  ~vtkMIMeshSelfIntersections() override = default;

private:
  vtkMIMeshSelfIntersections(const vtkMIMeshSelfIntersections&) = delete;
  void operator=(const vtkMIMeshSelfIntersections&) = delete;

  std::string LastError;
};

#endif
