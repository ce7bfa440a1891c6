/**
 * @class   vtkMIMeshFit
 * @brief   uniform subdivision fitting: builds the MIMesh from M^0 and K parameterized inputs
 *
 * Paper section 3.3 (Fig. 4, eq. (2)). Input port 0 is the base interpolation mesh M^0;
 * input port 1 (repeatable) takes the K parameterized cut meshes, connection k being input
 * S^k as vtkMIMeshParameterize writes it: point data BaseFace and BaseCoordinates (the
 * point's place on M^0), CornerId and CurveId, cell data PatchId (vtkMIMeshArrayNames).
 * The output is a vtkMIMeshHierarchy.
 *
 * The filter:
 *
 * 1. checks the inputs: M^0 a closed oriented triangle mesh, K >= 1 connections (K equal to
 *    the base mesh's number of CorrespondingVertex components when it has that array, and
 *    connection k carrying InputIndex k when it has that field), the arrays of every input,
 *    finite parameters, a corner point for every base vertex, a patch for every base face
 *    with some parameter triangle that is not flat, corner and curve points on their base
 *    vertex or edge in every patch that uses them;
 * 2. builds, per input and in parallel (vtkSMPTools), the point location structures of the
 *    parameter domain:
 *    - per patch, its triangles with their corners' (u, v) in the patch's base face (a point
 *      kept in another face, a corner or curve point, is converted exactly), listed in the
 *      cells they overlap of a uniform grid with as many cells as the patch has triangles:
 *      locating a parameter tests the few triangles of its cell (GetMeanTrianglesTested;
 *      the paper asks O(log n));
 *    - per base edge, its curve: the corners at t = 0 and 1 and the curve points in order of
 *      their t (the weight of the edge's larger base vertex), found by binary search;
 * 3. starts the hierarchy (level 0 = M^0, each base vertex at its corner point on each input)
 *    and, for each level 1..Level: splits every face 4-to-1, each new vertex's parameter the
 *    midpoint of its edge's, and places each new vertex on every input in parallel:
 *    - inside a base face: the parameter triangle (p_i, p_j, p_k) that holds it, and
 *      p = alpha p_i + beta p_j + gamma p_k with its barycentric coordinates, eq. (2);
 *    - on a base edge: along that edge's curve, between the two curve points whose t
 *      bracket its t, linearly: eq. (2) on the boundary triangle that has that curve segment
 *      as an edge. The vertex is one vertex of both patches, placed once: no cracks;
 *    - on a base vertex: the corner point.
 *    A parameter that no triangle holds (only possible by rounding at the patch boundary, or
 *    where the parameterization folds) takes the nearest triangle of its grid cell and
 *    its neighbours, with clamped coordinates; GetNumberOfLocateFallbacks counts them.
 *
 * 4. with LocalFitting on, goes on from level Level by the local subdivision fitting of
 *    section 3.3 (eq. (3), (4), steps 1-5, see vtkMIMeshLocalFit.h): every leaf whose error
 *    E(f), the largest distance from the input's points in the face to the face's
 *    triangle, in units of the input's bounding-box diagonal and the maximum over the
 *    inputs, is over Epsilon is split 4-to-1, and the leaves the red-green closure needs
 *    (vtkMIMeshHierarchy::Restrict), until no leaf below MaximumLevel is over Epsilon.
 *    The hierarchy's leaves are then at different levels; vtkMIMeshExtractLevel extracts
 *    them, and any level, conforming (vtkMIMeshHierarchy::GetConformingFaces).
 *
 * Progress is reported per stage and level and GetAbortExecute honoured (an aborted
 * execution leaves an empty output, no error). Every refusal is one error message (also
 * GetLastError) and an empty output. Timings of the fit: Testing/Benchmarks/README.md.
 *
 * @sa vtkMIMeshParameterize (the stage before) vtkMIMeshExtractLevel (the stage after)
 * vtkMIMeshHierarchy vtkMIMeshHierarchyWriter vtkMIMeshBaseTopology vtkMIMeshArrayNames
 */
#ifndef vtkMIMeshFit_h
#define vtkMIMeshFit_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkDataObjectAlgorithm.h"

#include <functional> // for std::function
#include <string>     // for std::string
#include <vector>     // for std::vector

class vtkMIMeshHierarchy;
class vtkPolyData;

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshFit : public vtkDataObjectAlgorithm
{
public:
  /// Level 3, LocalFitting off, Epsilon 0.01, MaximumLevel 8, MaximumNumberOfFaces 0,
  /// MinimumClosureAngle 0.
  static vtkMIMeshFit* New();
  vtkTypeMacro(vtkMIMeshFit, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The subdivision level n of the uniform fitting: M^1..M^n are built, M^n with 4^n faces
  /// per base face (65,536 at level 8). Clamped to [0, 8]; default 3.
  vtkSetClampMacro(Level, int, 0, 8);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /// Local subdivision fitting (step 4) after the uniform levels. Default off.
  vtkSetMacro(LocalFitting, vtkTypeBool);
  vtkGetMacro(LocalFitting, vtkTypeBool);
  vtkBooleanMacro(LocalFitting, vtkTypeBool);
  ///@}

  ///@{
  /// The threshold epsilon of the local fitting on E(f) (eq. (4)), a fraction of each input's
  /// bounding-box diagonal (the paper's 0.01 and 0.001). Default 0.01; must be a number > 0
  /// (the execution refuses others).
  vtkSetMacro(Epsilon, double);
  vtkGetMacro(Epsilon, double);
  ///@}

  ///@{
  /// A face budget for the local fitting (beyond the paper): when > 0, the leaf with the
  /// largest E(f) is split first, one at a time with its closure, while the conforming mesh of
  /// the leaves has fewer faces than this (and its worst leaf is over Epsilon); the last split
  /// may pass it by a few faces. Default 0 (no budget: every leaf over Epsilon is split);
  /// otherwise at least the base mesh's face count (the execution refuses less).
  vtkSetClampMacro(MaximumNumberOfFaces, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfFaces, vtkIdType);
  ///@}

  ///@{
  /// Degrees (beyond the paper): the red-green closure bisects a leaf with one T-vertex unless
  /// the bisection would make a triangle with an angle under this on some input where the leaf
  /// has none; such a leaf is split 4-to-1 instead, with the closure that needs. 0 bisects
  /// every such leaf (the paper's closure). Default 0; clamped to [0, 30] (at 30 even an
  /// equilateral face's halves, 30-60-90, are refused, which refines towards MaximumLevel).
  /// The guard cascades where the inputs' triangles are thin (a split face's other neighbours
  /// get T-vertices in turn): Testing/Benchmarks/README.md gives its cost in faces and time.
  vtkSetClampMacro(MinimumClosureAngle, double, 0.0, 30.0);
  vtkGetMacro(MinimumClosureAngle, double);
  ///@}

  ///@{
  /// The local fitting's error two-sided (beyond the paper): E^k(f) of eq. (3) is also at least
  /// the distance from the face's edge midpoints and centroid on S^k to S^k, so that a face
  /// whose triangle bridges a gap of the surface (between a horn and an ear, where a patch
  /// squeezes the surface between them), far from S^k while the samples in it are near it, is
  /// split too (vtkMIMeshLocalFit.h). Default off: eq. (3) as the paper has it. Testing/
  /// Benchmarks/README.md compares both.
  vtkSetMacro(TwoSidedError, vtkTypeBool);
  vtkGetMacro(TwoSidedError, vtkTypeBool);
  vtkBooleanMacro(TwoSidedError, vtkTypeBool);
  ///@}

  ///@{
  /// The deepest level the local fitting may split to. Default 8; 0..16, and at least Level
  /// (the execution refuses less).
  vtkSetClampMacro(MaximumLevel, int, 0, 16);
  vtkGetMacro(MaximumLevel, int);
  ///@}

  ///@{
  /// The base mesh M^0 on port 0; the parameterized inputs on port 1, in the order k.
  void SetBaseConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void AddParameterizationConnection(vtkAlgorithmOutput* output)
  {
    this->AddInputConnection(1, output);
  }
  ///@}

  /// The output, the MIMesh.
  vtkMIMeshHierarchy* GetOutput();

  ///@{
  /// The results of the last execution (zeros after a refusal).
  /// Vertices placed by the nearest triangle rather than the one holding them (see step 3).
  vtkIdType GetNumberOfLocateFallbacks() const { return this->LocateFallbacks; }
  /// Parameter triangles tested per located vertex and input, on average (step 3).
  double GetMeanTrianglesTested() const
  {
    return this->Locates > 0 ? static_cast<double>(this->TrianglesTested) / this->Locates : 0.0;
  }
  /// Seconds to build the location structures of all inputs (step 2).
  double GetLocatorTime() const { return this->LocatorTime; }
  /// Seconds to split and place level l (1..Level); 0 for other l.
  double GetLevelTime(int level) const;
  /// Local fitting: faces split because E(f) > Epsilon, and by the closure.
  vtkIdType GetNumberOfErrorSplits() const { return this->ErrorSplits; }
  vtkIdType GetNumberOfClosureSplits() const { return this->ClosureSplits; }
  /// Local fitting: of the closure's splits, those made instead of a bisection with an angle
  /// under MinimumClosureAngle.
  vtkIdType GetNumberOfAngleSplits() const { return this->AngleSplits; }
  /// Local fitting: seconds of step 4 (errors, splits, closure and placing).
  double GetLocalTime() const { return this->LocalTime; }
  /// Local fitting: E(f) of eq. (4) of hierarchy face f, and input k's term E^k(f) / B(S^k)
  /// (NaN for faces it did not measure, and without local fitting). Exact for the leaves; for a
  /// face split because it was over Epsilon (without a face budget), a value over Epsilon for
  /// each input over it there (the measure stops at the first sample over), not always E(f).
  double GetFaceError(vtkIdType face) const;
  double GetFaceInputError(vtkIdType face, int k) const;
  /// Local fitting, per input: the faces split because input k alone was over Epsilon (the
  /// other inputs' faces there are subdivided "redundantly", as the paper says of eq. (4)).
  vtkIdType GetNumberOfSplitsAskedByInputAlone(int k) const;
  /// Local fitting, per input: the q-quantile (0 <= q <= 1; 0.5 the median, 1 the maximum) of
  /// E^k(f) / B(S^k) over the leaves; NaN without local fitting.
  double GetLeafInputErrorQuantile(int k, double q) const;
  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }
  ///@}

protected:
  vtkMIMeshFit();
  ~vtkMIMeshFit() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  bool FitLocally(vtkMIMeshHierarchy* output, const std::vector<vtkPolyData*>& meshes,
    const std::function<void(vtkIdType, vtkIdType)>& place);

  int Level;
  vtkTypeBool LocalFitting;
  double Epsilon;
  int MaximumLevel;
  vtkIdType MaximumNumberOfFaces = 0;
  vtkIdType ErrorSplits = 0;
  vtkIdType ClosureSplits = 0;
  vtkIdType AngleSplits = 0;
  double MinimumClosureAngle = 0.0;
  vtkTypeBool TwoSidedError = 0;
  double LocalTime = 0.0;
  std::vector<double> FaceErrors;
  std::vector<double> FaceInputErrors;
  std::vector<vtkIdType> SoleAskers;
  std::vector<std::vector<double>> LeafInputErrors; // per input, the leaves' in face order
  vtkIdType LocateFallbacks = 0;
  vtkIdType Locates = 0;
  vtkIdType TrianglesTested = 0;
  double LocatorTime = 0.0;
  std::vector<double> LevelTimes;
  std::string LastError;

private:
  vtkMIMeshFit(const vtkMIMeshFit&) = delete;
  void operator=(const vtkMIMeshFit&) = delete;
};

#endif
