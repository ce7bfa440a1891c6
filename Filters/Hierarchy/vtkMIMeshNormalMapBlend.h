/**
 * @class   vtkMIMeshNormalMapBlend
 * @brief   blends the K normal maps of a MIMesh by the weights of a geometry blend (paper §4.1)
 *
 * "For 3D morphing, we interpolate not only between geometries but also between two normal
 * maps." Input port 0 (repeatable): the K maps of vtkMIMeshNormalMapBake, in input order, all
 * of one size, 8-bit RGB. Output: one map of that size whose every texel is
 *
 *     n = sum_k t_k n_k / |sum_k t_k n_k|,   n_k = 2 c_k / 255 - 1
 *
 * quantized back to 0..255: object-space normals blend linearly and are normalized after
 * blending. When the geometry's inputs were aligned onto a target (vtkMIMeshExtractLevel's
 * Alignment), each map's normals are in its own input's frame: SetAlignment with the level's
 * field data Alignment turns n_k by the rotation of input k's transform first (the 4 x 4
 * matrix's upper 3 x 3 over its scale), so that the maps blend in the target's frame too. A texel
 * that no map uses (every n_k zero, the empty cells) stays (0, 0, 0). The weights are
 * vtkMIMeshBlend's, checked by the same rule (vtkMIMeshBlend::CheckWeights): K of them, each >= 0,
 * summing to 1. Demand-driven: a change of weights re-executes this filter only, and feeds one
 * texture (vtkMIMeshRenderImage's input port 1). The texel rows are shared among threads
 * (vtkSMPTools).
 *
 * Refusals (one error, GetLastError(), an empty output): no map; weights that vtkMIMeshBlend
 * refuses; a map that is not 8-bit RGB; maps of different sizes, naming both.
 *
 * @sa vtkMIMeshNormalMapBake vtkMIMeshBlend vtkMIMeshRenderImage
 */
#ifndef vtkMIMeshNormalMapBlend_h
#define vtkMIMeshNormalMapBlend_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkImageAlgorithm.h"
#include "vtkWrappingHints.h" // for VTK_SIZEHINT

#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshNormalMapBlend : public vtkImageAlgorithm
{
public:
  /// No weights (K are needed).
  static vtkMIMeshNormalMapBlend* New();
  vtkTypeMacro(vtkMIMeshNormalMapBlend, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The weights t_1..t_K (numbers, no unit), t_i for map i - 1. Default none.
  void SetWeights(int n, const double* weights) VTK_SIZEHINT(weights, n);
  int GetNumberOfWeights() const { return static_cast<int>(this->Weights.size()); }
  ///@}

  /// The transforms of vtkMIMeshExtractLevel's field data Alignment (16 components, one tuple
  /// per map; null: none, every map where it is). Default none.
  void SetAlignment(vtkDataArray* alignment);

  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshNormalMapBlend();
  ~vtkMIMeshNormalMapBlend() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<double> Weights;
  std::vector<double> Rotations; // 9 a map, row-major; empty: none
  std::string LastError;

private:
  vtkMIMeshNormalMapBlend(const vtkMIMeshNormalMapBlend&) = delete;
  void operator=(const vtkMIMeshNormalMapBlend&) = delete;
};

#endif
