/**
 * @class   vtkMIMeshMapDistortion
 * @brief   how much the inter-surface map of a MIMesh distorts, face by face (issue 13)
 *
 * A MIMesh face has one image on every input (its corners' positions there). The map from its
 * image on input i to its image on input j is affine; its conformal distortion is
 * sigma1 / sigma2 >= 1, the ratio of the map's singular values (1 where the two images are
 * similar triangles, whatever their sizes; infinite where either is flat). Quantiles gives
 * that ratio's median, 90th percentile and maximum over the conforming faces of a level's cut
 * (vtkMIMeshHierarchy::GetConformingFaces; the bisected halves of the closure count as faces).
 * `mimesh error` prints them for every pair of inputs.
 *
 * @sa vtkMIMeshOptimizeCorrespondence vtkMIMeshErrorTable
 */
#ifndef vtkMIMeshMapDistortion_h
#define vtkMIMeshMapDistortion_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkObject.h"
#include "vtkWrappingHints.h" // for VTK_WRAPEXCLUDE

#include <array> // for std::array

class vtkMIMeshHierarchy;

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshMapDistortion : public vtkObject
{
public:
  static vtkMIMeshMapDistortion* New();
  vtkTypeMacro(vtkMIMeshMapDistortion, vtkObject);

  /**
   * sigma1 / sigma2 of the map from face image (a0, a1, a2) to (b0, b1, b2), each in its own
   * plane; infinity when either triangle is flat.
   */
  static double ConformalDistortion(const double a[3][3], const double b[3][3]);

  /**
   * The median, 90th percentile and maximum of ConformalDistortion from input i's images to
   * input j's over the faces of `level`'s cut (0..GetMaxLevel()); NaNs when the hierarchy has
   * no such level or input.
   */
  VTK_WRAPEXCLUDE static std::array<double, 3> Quantiles(
    vtkMIMeshHierarchy* h, int level, int i, int j);

protected:
  vtkMIMeshMapDistortion() = default;
  ~vtkMIMeshMapDistortion() override = default;

private:
  vtkMIMeshMapDistortion(const vtkMIMeshMapDistortion&) = delete;
  void operator=(const vtkMIMeshMapDistortion&) = delete;
};

#endif
