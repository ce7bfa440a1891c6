/**
 * @class   vtkMIMeshParameterize
 * @brief   maps every patch of a cut mesh onto its base triangle (paper section 3.2, eq. (1))
 *
 * Input 0 is the cut mesh of one input surface S^k: closed, consistently (outward) oriented
 * triangles with the patch partition's arrays (vtkMIMeshArrayNames): cell data PatchId (the
 * base face of each triangle), point data CornerId (the base vertex a point is the corner
 * of, or -1) and CurveId (the base edge whose curve passes through a non-corner point, or
 * -1). Input 1 is the base mesh M^0 (triangles, oriented like the cut mesh).
 *
 * The filter:
 *
 * 1. checks the arrays and groups the triangles by patch; every base face needs a patch;
 * 2. checks that each patch is a disk (connected, one boundary loop through no point twice,
 *    Euler characteristic 1) whose boundary meets its base face's corners (c0, c1, c2) in
 *    that counter-clockwise order, with the curve of face edge i (vtkMIMeshBaseTopology) and
 *    nothing else between corners i and i + 1, and no corner or curve point inside;
 * 3. checks that the two patches beside a curve see the same point sequence, and gives each
 *    curve point its fraction t of the curve's 3D arc length, measured from the end with
 *    the smaller base vertex id. t is computed once per curve, so both patches place the
 *    point identically; it is rounded to a multiple of 2^-52 so that 1 - t is exact too;
 * 4. per patch, in parallel (vtkSMPTools): fixes the boundary on the equilateral reference
 *    triangle c0 -> (0, 0), c1 -> (1, 0), c2 -> (1/2, sqrt(3)/2) (corners on corners, curve
 *    points at t along their edge: chord-length spacing) and writes every interior point as
 *    the convex combination of its one-ring of eq. (1), with Floater's shape-preserving
 *    weights (Floater 1997, geodesic polar map) by default, mean value weights (Floater
 *    2003) or uniform (Tutte) weights; solves the sparse, non-symmetric system with
 *    Eigen's BiCGSTAB (relative residual 1e-13; a Jacobi preconditioner, or from 2048
 *    unknowns on an aggregation multigrid one, whose iterations stay nearly flat as the
 *    patch grows), or with SparseLU where the iteration does not converge or SOLVER_DIRECT
 *    asks for it;
 *    then, beyond the paper, up to StretchIterations rounds that reweight and solve again
 *    to spread the samples of the fitting more evenly (SetStretchIterations);
 * 5. measures each patch: parameter triangles with signed area <= 0 (flipped; a flat one,
 *    doubled area at most 1e-10 times its longest edge squared, counts too: it has no
 *    inverse), and the relative difference between the sum of their unsigned areas and
 *    the reference triangle's area (0 for a bijection; a fold covers some of it twice);
 * 6. writes the output: input 0 shallow-copied (every array passed), plus point data
 *    BaseFace and BaseCoordinates (u, v): p = (1 - u - v) c0 + u c1 + v c2 on that face.
 *    An interior point gets its patch; a point on a curve gets the smaller of its two
 *    patches, with weight exactly 0 on the third corner; a corner gets the smallest patch
 *    around it and exactly that corner's coordinates. Points in no triangle get -1, (0, 0).
 *
 * Flipped triangles are reported with a warning that lists the patches (so the result can
 * still be looked at), or with an error when FailOnFlips is on. Every refusal is one error
 * message, also kept for GetLastError(), and empties the output. An aborted execution
 * (SetAbortExecute) also empties the output, without an error.
 *
 * Convex weights with a convex boundary cannot fold (Tutte, Floater), except where a
 * triangle has its three corners on one curve or an interior edge joins two points of one
 * curve: such triangles collapse onto the triangle's edge and count as flipped. The
 * partition should not make them.
 *
 * Where the geodesic polar map of a one-ring has a scaled angle of pi or more (a very
 * obtuse fan), no triangle of the map holds the centre; such a vertex gets mean value
 * weights instead, and where weights are not finite (coincident points) uniform ones.
 * GetNumberOfWeightFallbacks() counts these vertices.
 *
 * @sa vtkMIMeshPatchPartition (the stage before: the cut mesh) vtkMIMeshFit (the stage after)
 * vtkMIMeshArrayNames vtkMIMeshBaseTopology vtkMIMeshParameterCheckerboard
 */
#ifndef vtkMIMeshParameterize_h
#define vtkMIMeshParameterize_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class MIMESHFILTERSCORE_EXPORT vtkMIMeshParameterize : public vtkPolyDataAlgorithm
{
public:
  /// Weights FLOATER_SHAPE_PRESERVING, Solver SOLVER_ITERATIVE, FailOnFlips off,
  /// StretchIterations 3.
  static vtkMIMeshParameterize* New();
  vtkTypeMacro(vtkMIMeshParameterize, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum WeightType
  {
    FLOATER_SHAPE_PRESERVING = 0, ///< Floater 1997, geodesic polar map (the paper's choice)
    MEAN_VALUE = 1,               ///< Floater 2003
    UNIFORM = 2                   ///< Tutte's barycentric mapping
  };

  ///@{
  /// The convex-combination weights lambda_ij of eq. (1): FLOATER_SHAPE_PRESERVING,
  /// MEAN_VALUE or UNIFORM. Default FLOATER_SHAPE_PRESERVING.
  vtkSetClampMacro(Weights, int, FLOATER_SHAPE_PRESERVING, UNIFORM);
  vtkGetMacro(Weights, int);
  void SetWeightsToShapePreserving() { this->SetWeights(FLOATER_SHAPE_PRESERVING); }
  void SetWeightsToMeanValue() { this->SetWeights(MEAN_VALUE); }
  void SetWeightsToUniform() { this->SetWeights(UNIFORM); }
  ///@}

  enum SolverType
  {
    SOLVER_ITERATIVE = 0, ///< BiCGSTAB, SparseLU where it does not converge
    SOLVER_DIRECT = 1     ///< SparseLU always
  };

  ///@{
  /// How each patch's system is solved: SOLVER_ITERATIVE or SOLVER_DIRECT. Default
  /// SOLVER_ITERATIVE. Both give the same parameters up to rounding (TestParameterize
  /// checks them within 1e-11).
  vtkSetClampMacro(Solver, int, SOLVER_ITERATIVE, SOLVER_DIRECT);
  vtkGetMacro(Solver, int);
  void SetSolverToIterative() { this->SetSolver(SOLVER_ITERATIVE); }
  void SetSolverToDirect() { this->SetSolver(SOLVER_DIRECT); }
  ///@}

  ///@{
  /**
   * Beyond the paper: after eq. (1), up to this many rounds of Yoshizawa, Belyaev and Seidel's
   * stretch reduction (2004): each lambda_ij is divided by the L2 stretch (Sander et al. 2001)
   * at neighbour j and eq. (1) is solved again, with the same boundary, while the patch's
   * stretch decreases. Regions that the map shrinks, such as a tail or a leg inside a patch
   * that also holds body, grow in the base triangle, so that the subdivision fitting samples
   * them more densely (the errors with 0, 3 and 5 rounds: Testing/Benchmarks/README.md,
   * "Parameterization"). The weights stay convex, so the map stays a bijection. Each round
   * costs about one more solve. Rounds, clamped to [0, 100]; default 3; 0 gives eq. (1)
   * alone.
   */
  vtkSetClampMacro(StretchIterations, int, 0, 100);
  vtkGetMacro(StretchIterations, int);
  ///@}

  ///@{
  /// Fail the execution (one error naming the patches) when a parameter triangle is flipped.
  /// Default off: a warning, and the output is kept so that it can be inspected.
  vtkSetMacro(FailOnFlips, vtkTypeBool);
  vtkGetMacro(FailOnFlips, vtkTypeBool);
  vtkBooleanMacro(FailOnFlips, vtkTypeBool);
  ///@}

  ///@{
  /// The base mesh M^0 on input port 1 (the cut mesh goes on port 0).
  void SetBaseConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetBaseData(vtkDataObject* base) { this->SetInputData(1, base); }
  ///@}

  ///@{
  /// The results of the last execution (zeros after a refusal).
  vtkIdType GetNumberOfPatches() const;
  /// Parameter triangles with signed area <= 0 or flat (see step 5), over all patches.
  vtkIdType GetNumberOfFlippedTriangles() const;
  vtkIdType GetPatchFlippedTriangles(vtkIdType patch) const;
  /// (sum of the patch's unsigned parameter areas - reference area) / reference area.
  double GetPatchAreaError(vtkIdType patch) const;
  /// No flipped triangle and |area error| <= 1e-9.
  bool GetPatchIsBijective(vtkIdType patch) const;
  /// Every patch bijective.
  bool GetIsBijective() const;
  /// Points inside patches (the unknowns of eq. (1)), over all patches.
  vtkIdType GetNumberOfInteriorPoints() const;
  /// Interior points whose weights fell back (see the class doc).
  vtkIdType GetNumberOfWeightFallbacks() const;
  /// Patches whose system SparseLU solved (SOLVER_DIRECT, or BiCGSTAB did not converge).
  vtkIdType GetNumberOfDirectSolves() const;
  /// Rounds of stretch reduction kept, summed over the patches.
  vtkIdType GetNumberOfStretchIterations() const;
  /// Wall-clock seconds of step 4 (weights and solves, all patches).
  double GetSolveTime() const;
  /// Seconds one patch's weights and solve took (on its thread).
  double GetPatchSolveTime(vtkIdType patch) const;
  /**
   * (u, v) of cut-mesh point `pointId` in base face `patch`, as that patch's own solve put
   * it; false when the point is not in the patch. A curve point has coordinates in both of
   * its patches (the output keeps the smaller patch's), a corner in all of its patches.
   */
  bool GetPatchCoordinates(vtkIdType patch, vtkIdType pointId, double uv[2]) const;
  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }
  ///@}

protected:
  vtkMIMeshParameterize();
  ~vtkMIMeshParameterize() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The project's refusal (vtkMIMeshRefusal); keepResults leaves the last results readable.
  int Refuse(vtkPolyData* output, const std::string& message, bool keepResults = false);
  /// The warning (or, with FailOnFlips, the error) that lists the patches with flips.
  std::string FlipReport() const;

  int Weights;
  int Solver;
  vtkTypeBool FailOnFlips;
  int StretchIterations;
  std::string LastError;

  struct Results;
  std::unique_ptr<Results> Last;

private:
  vtkMIMeshParameterize(const vtkMIMeshParameterize&) = delete;
  void operator=(const vtkMIMeshParameterize&) = delete;
};

#endif
