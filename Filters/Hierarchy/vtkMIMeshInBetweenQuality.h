/**
 * @class   vtkMIMeshInBetweenQuality
 * @brief   measures of an in-between shape against the two targets it runs between: volume and
 *          edge lengths (does a morph thin out half-way?)
 *
 * For a frame at time t of a morph from target a to target b, all three on the same
 * connectivity (a level of a MIMesh: the frame from vtkMIMeshBlend or vtkMIMeshInterpolate,
 * the targets its Position(a) and Position(b) arrays):
 * - VolumeRatio: the frame's enclosed volume over the mean of the targets' volumes;
 * - EdgeLengthRatioQuantile: the q-quantile over the edges of the frame's edge length over
 *   (1 - t) l_a + t l_b, the length the edge would have if it shrank or grew evenly (1 for
 *   either target; well under 1 where parts thin out).
 *
 * @sa vtkMIMeshInterpolate vtkMIMeshBlend
 */
#ifndef vtkMIMeshInBetweenQuality_h
#define vtkMIMeshInBetweenQuality_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkObject.h"

class vtkDataArray;
class vtkPolyData;

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshInBetweenQuality : public vtkObject
{
public:
  static vtkMIMeshInBetweenQuality* New();
  vtkTypeMacro(vtkMIMeshInBetweenQuality, vtkObject);

  /// The volume enclosed by the triangles of `mesh` on `points` (3 a point; null: the mesh's
  /// own points), in the cube of the points' unit; > 0 for outward-oriented closed meshes.
  static double Volume(vtkPolyData* mesh, vtkDataArray* points = nullptr);

  /// The frame's volume over the mean of the volumes of `mesh` on positions `a` and `b`.
  static double VolumeRatio(vtkPolyData* frame, vtkDataArray* a, vtkDataArray* b);

  /**
   * The q-quantile (q in [0, 1]) of the frame's edge lengths over (1 - t) l_a + t l_b, the
   * edge's lengths on positions a and b. NaN for a mesh without edges.
   */
  static double EdgeLengthRatioQuantile(
    vtkPolyData* frame, vtkDataArray* a, vtkDataArray* b, double t, double q);

protected:
  vtkMIMeshInBetweenQuality() = default;
  ~vtkMIMeshInBetweenQuality() override = default;

private:
  vtkMIMeshInBetweenQuality(const vtkMIMeshInBetweenQuality&) = delete;
  void operator=(const vtkMIMeshInBetweenQuality&) = delete;
};

#endif
