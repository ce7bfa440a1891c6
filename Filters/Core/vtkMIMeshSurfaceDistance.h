/**
 * @class   vtkMIMeshSurfaceDistance
 * @brief   Metro-style distance between two triangle surfaces, both ways (CGAL AABB trees)
 *
 * Measures how far an approximation A (input port 0, e.g. one level of the MIMesh for input
 * k, extracted as a plain triangle vtkPolyData) is from the reference surface S (input port
 * 1, the input S^k), the way the Metro tool (Cignoni, Rocchini and Scopigno 1998) does and
 * as the paper's Table 1 reports it: the "mean square error" (L2 norm) and the maximum
 * (Hausdorff) error, as percentages of the diagonal of S's bounding box.
 *
 * The filter:
 *
 * 1. checks both inputs: polygons only (no vertices, lines or strips), every polygon a
 *    triangle of existing points with finite coordinates, at least one triangle, a positive
 *    total area. A refusal is one error message (also kept for GetLastError()), empty
 *    outputs, NaN distances and zero counts;
 * 2. builds one CGAL AABB tree of triangles per surface, with its internal KD-tree for
 *    distance queries, and keeps it while that input is not modified (a sweep over the
 *    levels of a MIMesh against one S^k builds S's tree once). Closest points are exact up
 *    to double rounding; a degenerate triangle is treated as its longest edge;
 * 3. samples each surface X (A for the forward direction A -> S, S for the backward one
 *    S -> A) deterministically (no random numbers: the result depends on the inputs and
 *    SamplesFactor only, not on the number of threads):
 *    - vertex samples: every point used by a triangle;
 *    - edge samples: on every edge (each shared edge once), floor(length / h) points evenly
 *      spaced strictly inside it, where h = max(sqrt(area(X) / N), total edge length of
 *      X / N): the mean spacing of the area samples, widened where needed so that there
 *      are never more edge samples than area samples (slivers);
 *    - area samples: N = ceil(SamplesFactor * max(#triangles of A, #triangles of S)),
 *      the same N in both directions; triangle t gets round(N * C_t / area(X)) -
 *      round(N * C_{t-1} / area(X)) of them, C_t being the area of triangles 0..t (so the
 *      counts add up to N exactly and follow the area); inside t they are placed by the
 *      two-dimensional R2 low-discrepancy sequence started at (1/3, 1/3), folded into the
 *      triangle (a single sample is the centroid);
 *    so each direction has at least N samples: GetForwardNumberOfSamples() >= N;
 * 4. measures the distance from every sample to the other surface, in parallel
 *    (vtkSMPTools over the points, the edges, then the triangles of X, each in ten blocks;
 *    progress is reported and AbortExecute honoured between blocks: an aborted execution
 *    empties the outputs without an error). Sums are taken in a fixed order afterwards;
 * 5. reduces, per direction X -> Y:
 *    - RMS = sqrt(sum of d^2 over the area samples / N): the "mean square error" of the
 *      paper, the root of the mean squared distance, i.e. the L2 norm of the distance over
 *      X divided by sqrt(area(X)). Only the area samples count here, because they are
 *      uniform per unit area; vertex and edge samples would overweight where X is finely
 *      meshed;
 *    - Max = the largest distance over all samples (vertices, edges, area): the one-sided
 *      Hausdorff distance from X to Y, as sampled;
 *    and symmetrically: Max = max(forward Max, backward Max) (the Hausdorff distance) and
 *    RMS = the root of the mean of d^2 over the union of both directions' area samples,
 *    sqrt((forward RMS^2 + backward RMS^2) / 2), since both have N of them;
 * 6. writes output 0: A (shallow copy, every array passed) with point data
 *    SurfaceDistance, each point's distance to S, and cell data FoldedFace (1 on the faces
 *    GetNumberOfFoldedFaces counts, else 0), and output 1: S likewise with each
 *    point's distance to A (points used by no triangle get their distance too).
 *
 * Every *Percent value is 100 * value / GetReferenceDiagonal(), the length of the diagonal of
 * the bounding box of the points of S used by triangles, whichever direction it belongs to.
 * The other distances are in the inputs' units.
 *
 * @sa vtkMIMeshExtractLevel (the approximation) vtkMIMeshReader (the reference)
 */
#ifndef vtkMIMeshSurfaceDistance_h
#define vtkMIMeshSurfaceDistance_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class MIMESHFILTERSCORE_EXPORT vtkMIMeshSurfaceDistance : public vtkPolyDataAlgorithm
{
public:
  /// SamplesFactor 10.
  static vtkMIMeshSurfaceDistance* New();
  vtkTypeMacro(vtkMIMeshSurfaceDistance, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Area samples per direction = ceil(SamplesFactor * max(#triangles of A, #triangles of
  /// S)). Default 10 (Metro's default density); clamped to [0.01, 10000].
  vtkSetClampMacro(SamplesFactor, double, 0.01, 10000.0);
  vtkGetMacro(SamplesFactor, double);
  ///@}

  ///@{
  /// The approximation A on input port 0.
  void SetApproximationConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(0, output);
  }
  void SetApproximationData(vtkDataObject* a) { this->SetInputData(0, a); }
  ///@}

  ///@{
  /// The reference surface S on input port 1.
  void SetReferenceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetReferenceData(vtkDataObject* s) { this->SetInputData(1, s); }
  ///@}

  /// The point data array of both outputs: distance to the other surface.
  static const char* DistanceArrayName() { return "SurfaceDistance"; }
  /// Output 0's cell array that marks A's folded faces (GetNumberOfFoldedFaces).
  static const char* FoldedArrayName() { return "FoldedFace"; }

  ///@{
  /// Forward direction A -> S (samples on A, distances to S) of the last execution; NaN
  /// after a refusal.
  double GetForwardRMS() const;
  double GetForwardMax() const;
  double GetForwardRMSPercent() const;
  double GetForwardMaxPercent() const;
  /// Vertex + edge + area samples on A; 0 after a refusal.
  vtkIdType GetForwardNumberOfSamples() const;
  ///@}

  ///@{
  /// Backward direction S -> A (samples on S, distances to A), as above.
  double GetBackwardRMS() const;
  double GetBackwardMax() const;
  double GetBackwardRMSPercent() const;
  double GetBackwardMaxPercent() const;
  vtkIdType GetBackwardNumberOfSamples() const;
  ///@}

  ///@{
  /// Symmetric: RMS over the union of both directions' area samples, Max of both (the
  /// Hausdorff distance); NaN after a refusal.
  double GetRMS() const;
  double GetMax() const;
  double GetRMSPercent() const;
  double GetMaxPercent() const;
  /// Samples of both directions together.
  vtkIdType GetNumberOfSamples() const;
  /// The area samples N of each direction (step 3).
  vtkIdType GetNumberOfAreaSamples() const;
  /**
   * Faces of A folded over (both surfaces oriented alike). With m(x) the normal of S's
   * triangle closest to x, a face with normal n is folded when n is more than 90 degrees
   * from m at each of its three corners, or from m at its centroid and at one corner at
   * least. The centroid alone would not do: where A cuts through a thin part of S (a face
   * whose corners lie on the outer side of an ear, a tail or a thin shell), the centroid can
   * be nearer the part's other side, which faces the other way, although the face agrees
   * with S at every corner. 0 after a refusal.
   */
  vtkIdType GetNumberOfFoldedFaces() const;
  /// Diagonal of the bounding box of S, the unit of the *Percent values; NaN after a refusal.
  double GetReferenceDiagonal() const;
  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }
  ///@}

protected:
  vtkMIMeshSurfaceDistance();
  ~vtkMIMeshSurfaceDistance() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SamplesFactor;
  std::string LastError;

  struct Internals;
  std::unique_ptr<Internals> Impl;

private:
  vtkMIMeshSurfaceDistance(const vtkMIMeshSurfaceDistance&) = delete;
  void operator=(const vtkMIMeshSurfaceDistance&) = delete;
};

#endif
