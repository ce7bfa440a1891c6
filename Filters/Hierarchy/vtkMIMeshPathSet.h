/**
 * @class   vtkMIMeshPathSet
 * @brief   the interpolation paths of one morph leg (target From -> target To), one per base
 *          vertex (paper section 4.2, Fig. 10)
 *
 * Each base vertex follows a cubic Bezier curve from its position a on target From to its
 * position b on target To, with the two inner control points stored as offsets c1, c2 from
 * the straight path's thirds:
 *
 *     P0 = a,  P1 = a + (b - a) / 3 + c1,  P2 = a + 2 (b - a) / 3 + c2,  P3 = b,
 *     B(t) = (1 - t) a + t b + 3 (1 - t)^2 t c1 + 3 (1 - t) t^2 c2,
 *
 * so that an unedited path (c1 = c2 = 0, the default) is the straight path of eq. (6), and an
 * edit never moves the ends (t = 0 and t = 1). The offsets are in the units and frame of the
 * positions the paths run between (a level's Position(k) arrays, vtkMIMeshExtractLevel: in the
 * target's frame when aligned).
 *
 * vtkMIMeshInterpolate moves the base vertices along these curves and the finer vertices with
 * them through eq. (5); vtkMIMeshPathReader and vtkMIMeshPathWriter keep path sets in a file.
 * Every setter that changes something calls Modified(), so that a pipeline re-executes.
 *
 * @sa vtkMIMeshInterpolate vtkMIMeshDetails vtkMIMeshPathReader vtkMIMeshPathWriter
 */
#ifndef vtkMIMeshPathSet_h
#define vtkMIMeshPathSet_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkObject.h"

#include <array>  // for std::array
#include <vector> // for std::vector

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshPathSet : public vtkObject
{
public:
  /// No base vertices, From 0, To 1.
  static vtkMIMeshPathSet* New();
  vtkTypeMacro(vtkMIMeshPathSet, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The number of base vertices (M^0's), each with a straight path: resets every edit.
  /// Default 0.
  void SetNumberOfBaseVertices(vtkIdType n);
  vtkIdType GetNumberOfBaseVertices() const { return static_cast<vtkIdType>(this->Offsets.size()); }
  ///@}

  ///@{
  /// The leg's targets (0-based input indices): the paths run from From to To. Default 0, 1.
  vtkSetMacro(From, int);
  vtkGetMacro(From, int);
  vtkSetMacro(To, int);
  vtkGetMacro(To, int);
  ///@}

  ///@{
  /// The offsets c1, c2 of base vertex v's inner control points (see the class doc), in the
  /// positions' unit. Default 0, 0 (a straight path). Ignored for v out of range.
  void SetControlOffsets(vtkIdType v, const double c1[3], const double c2[3]);
  void GetControlOffsets(vtkIdType v, double c1[3], double c2[3]) const;
  ///@}

  /// Back to straight paths everywhere.
  void Reset();
  /// Base vertices whose path is not straight (some offset not 0), in order.
  std::vector<vtkIdType> GetEditedVertices() const;
  /// The first base vertex with an offset that is not a finite number, or -1.
  vtkIdType GetFirstNonFiniteVertex() const;

  /**
   * The offset of base vertex v's path from the straight one at time t:
   * 3 (1 - t)^2 t c1 + 3 (1 - t) t^2 c2.
   */
  void EvaluateOffset(vtkIdType v, double t, double offset[3]) const;

  /// Copies another path set (base vertices, targets, offsets).
  void DeepCopy(vtkMIMeshPathSet* other);

protected:
  vtkMIMeshPathSet() = default;
  ~vtkMIMeshPathSet() override = default;

  int From = 0;
  int To = 1;
  std::vector<std::array<double, 6>> Offsets; // c1 then c2, per base vertex

private:
  vtkMIMeshPathSet(const vtkMIMeshPathSet&) = delete;
  void operator=(const vtkMIMeshPathSet&) = delete;
};

#endif
