/**
 * @class   vtkMIMeshBlend
 * @brief   multi-target morphing: blends the K positions of a MIMesh level (paper eq. (6))
 *
 * Input: a level of a MIMesh as vtkMIMeshExtractLevel writes it, whose point data has the
 * arrays Position(0)..Position(K-1) (vtkMIMeshArrayNames; 3 components, all vtkDoubleArray or
 * all vtkFloatArray, as vtkMIMeshExtractLevel's OutputPointsPrecision makes them). Output: the
 * same mesh (cells and every array passed) with the points, of the positions' type,
 *
 *     v(t_1, ..., t_K) = sum_i t_i v^i,   sum_i t_i = 1,   0 <= t_i <= 1        eq. (6)
 *
 * and, unless ComputeNormals is off, point normals (float, the active normals, named
 * "Normals") of the blended surface: at each vertex, the sum of its faces' area-weighted
 * normals, normalized. That sum is quadratic in the weights, sum_{k <= l} t_k t_l N^{kl}, so
 * for up to 4 inputs the K (K + 1) / 2 vectors N^{kl} of each vertex are computed once per
 * input and each execution only weights them (memory: 3 K (K + 1) / 2 doubles a vertex); with
 * more inputs the faces' cross products are taken from the blended points.
 * Points that are copies of one MIMesh vertex (one HierarchyVertex: vtkMIMeshExtractLevel's
 * atlas seams) are welded for the normals: one sum over the faces of all the copies, the same
 * normal on each, so that the shading is smooth across the seams.
 * Field data BlendWeights holds the weights; PositionInput is dropped.
 *
 * In float the blend is computed in float (the weights rounded to float), the normals' sums in
 * double either way.
 *
 * Weights are checked at every execution: exactly K of them (one per position array), each
 * finite and >= 0, summing to 1 within 1e-9. AllowExtrapolation lifts the sign condition
 * (t_i < 0 or > 1 extrapolates along the morph) but keeps the sum, without which the result
 * would depend on where the origin is. Position arrays of two types are refused, naming them.
 * A refusal is one error naming the defect (also GetLastError) and an empty output.
 *
 * Changing weights re-executes this filter only: the fit and the extraction upstream are not
 * touched. The faces around each vertex are kept between executions and rebuilt only when
 * the input's cells change, the vectors N^{kl} only when the input changes. The loops are plain
 * loops over the raw arrays, threaded with vtkSMPTools, one vertex an iteration (no atomics).
 * The output arrays are new at each execution, as VTK filters make them, and the normals'
 * terms stay double: the blend runs near the speed of a plain loop making the same blend,
 * which memory bounds (the timings, against vtkInterpolateDataSetAttributes too:
 * Testing/Benchmarks/README.md, "Fit and blend").
 *
 * @sa vtkMIMeshExtractLevel (the stage before) vtkMIMeshFit vtkMIMeshArrayNames
 * vtkMIMeshRenderImage vtkMIMeshPolyDataWriter
 */
#ifndef vtkMIMeshBlend_h
#define vtkMIMeshBlend_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkWrappingHints.h" // for VTK_SIZEHINT

#include <string> // for std::string
#include <vector> // for std::vector

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshBlend : public vtkPolyDataAlgorithm
{
public:
  /// No weights (set them: K are needed), AllowExtrapolation off, ComputeNormals on.
  static vtkMIMeshBlend* New();
  vtkTypeMacro(vtkMIMeshBlend, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The weights t_1..t_K of eq. (6) (numbers, no unit), t_i for input i - 1. Default none:
  /// an execution needs K of them.
  void SetWeights(int n, const double* weights) VTK_SIZEHINT(weights, n);
  void SetNumberOfWeights(int n);
  int GetNumberOfWeights() const { return static_cast<int>(this->Weights.size()); }
  /// Sets t for input i, growing the list with zeros when i is beyond it.
  void SetWeight(int i, double t);
  double GetWeight(int i) const;
  ///@}

  ///@{
  /// Accept negative weights and weights above 1 (their sum must still be 1). Default off.
  vtkSetMacro(AllowExtrapolation, vtkTypeBool);
  vtkGetMacro(AllowExtrapolation, vtkTypeBool);
  vtkBooleanMacro(AllowExtrapolation, vtkTypeBool);
  ///@}

  ///@{
  /// Compute point normals of the blended mesh. Default on.
  vtkSetMacro(ComputeNormals, vtkTypeBool);
  vtkGetMacro(ComputeNormals, vtkTypeBool);
  vtkBooleanMacro(ComputeNormals, vtkTypeBool);
  ///@}

  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }

  /// The check of the weights (see the class doc) for K inputs: "" or why they are refused.
  /// vtkMIMeshNormalMapBlend checks its weights with it too.
  VTK_WRAPEXCLUDE static std::string CheckWeights(
    const std::vector<double>& weights, int K, bool allowExtrapolation);

protected:
  vtkMIMeshBlend();
  ~vtkMIMeshBlend() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<double> Weights;
  vtkTypeBool AllowExtrapolation;
  vtkTypeBool ComputeNormals;
  std::string LastError;

  // The corners around each vertex (CSR), and the cells they were built from; the first point
  // of each point's hierarchy vertex where it has copies (else empty).
  std::vector<vtkIdType> Weld;
  std::vector<vtkIdType> RingStart;
  std::vector<vtkIdType> Ring;
  vtkMTimeType AdjacencyCellsTime = 0;
  void* AdjacencyCells = nullptr;
  // The K (K + 1) / 2 vectors a vertex whose sum, weighted by t_k t_l, is its normal, and the
  // input they were computed from.
  std::vector<double> Terms;
  vtkMTimeType TermsInputTime = 0;
  void* TermsInput = nullptr;

private:
  vtkMIMeshBlend(const vtkMIMeshBlend&) = delete;
  void operator=(const vtkMIMeshBlend&) = delete;
};

#endif
