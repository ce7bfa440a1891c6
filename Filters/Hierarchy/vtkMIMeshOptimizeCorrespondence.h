/**
 * @class   vtkMIMeshOptimizeCorrespondence
 * @brief   moves MIMesh vertices over each input: to unfold the faces whose image folds over,
 *          so that the K images of every face agree, or so that each image lies closer to its
 *          input (beyond the paper; issue 13)
 *
 * Input port 0 is the MIMesh (vtkMIMeshFit's output); input port 1 (repeatable) takes the K
 * parameterized cut meshes the fit took, in the order k. The output is a copy of the MIMesh
 * whose vertices have one parameter per input (vtkMIMeshHierarchy::GetVertexInputParameter)
 * and their positions there.
 *
 * The fit places every vertex at one (u, v) on M^0, shared by all inputs. Where an input's
 * parameterization shears within one MIMesh face, the face's image on that input is a sliver
 * that can turn over (a fold). For every level l = 1..L of the tree cut
 * (vtkMIMeshHierarchy::GetConformingFaces), coarse to fine (or the deepest level L only,
 * RepairCoarseLevels off), the stage:
 *
 * 1. counts, per input, the faces of each cut that violate: a face whose parameter triangle is
 *    not counter-clockwise on its base face, whose image is flat (doubled area at most 1e-10
 *    times its longest edge squared), or whose image's normal is at 90 degrees or more
 *    from the normal of the input's triangle that holds one of its corners (stricter than
 *    `mimesh error`'s count, vtkMIMeshSurfaceDistance, which asks all three corners or the
 *    centre and one);
 * 2. colours level l's vertices so that no two of a colour share a face, and for Iterations
 *    rounds moves each colour's vertices in parallel (vtkSMPTools), each vertex v on each
 *    input k where one of its faces violates: towards the target q = sum_i lambda_i p^k(n_i)
 *    of its ring n_i, lambda = (1 - Regularity) mean_j lambda^j + Regularity / (ring size),
 *    lambda^j the mean value weights (Floater 2003, with the ring's 3D angles) of v in its ring
 *    on input j, so that v goes where the other inputs have it in its ring; the step is taken
 *    in k's parameter domain through the least-squares inverse of the Jacobian of the
 *    parameter triangle that holds v, at most half way to v's nearest neighbour there, inside
 *    v's base face (for a vertex inside one) or along its curve (on a base edge); v is located
 *    again (eq. (2)), so that it stays exactly on its input;
 * 3. takes the shortest of the steps 1/8, 1/4, 1/2, 1 that lowers the violations among v's
 *    faces on that input, summed over the cuts l..L (v is a vertex of each: a step at a coarse
 *    level moves v in every finer one), with no face violating that did not before, keeps v
 *    inside a parameter triangle, and leaves the
 *    largest and the sum of squares of the chord errors around v, in cut l and in cut L (the
 *    distance from each of v's edges' middles and faces' centres to the surface point of
 *    their parameters' middle), no more than ChordGrowth times what they were, so that
 *    unfolding a face does not cut through the surface next to it. Where no step towards the
 *    target does, the same steps in eight directions, the one leaving the fewest violations,
 *    then the smallest chord errors. No count of any level ever goes up.
 *
 * Base vertices stay at their corners; vertices stay on their base face or base edge (they do
 * not cross patch boundaries); vertices without a violating face stay where the fit put
 * them. GetNumberOfViolations(l, k) is step 1's count left at level l on input k.
 *
 * That is the UNFOLD objective (the default). The AGREE objective (SetObjective) moves the
 * vertices so that the map between the inputs has little distortion, measured on the MIMesh's
 * own triangles (issue 13, after Schreiner et al. 2004, "Inter-surface mapping": symmetric
 * distortion, coarse to fine):
 *
 * - the energy of vertex v on input k is the symmetric Dirichlet energy sum_f sum_(j != k)
 *   A_j(f) (|J|_F^2 + |J^-1|_F^2) of the affine maps J from face f's image on input j to its
 *   image on input k, over v's faces f in the cut, each image scaled by 1 / sqrt(area of its
 *   input) (inputs of any size compare), A_j(f) the area of the scaled image on j; infinite when
 *   a face turns over in k's tangent plane at v (a barrier against folds);
 * - the Reference input (default 0) keeps the fit's sampling: its vertices move only to unfold
 *   a folded face; every other input's vertices move to lower the energy: Newton's method on v's
 *   offset in the tangent plane at v (derivatives by central differences, a backtracking line
 *   search, in all at most half way to v's nearest ring vertex), then back onto the surface by
 *   walking from v's triangle to the closest point (vtkMIMeshSurfaceWalk, private): vertices
 *   move over the surface, not in a patch's parameter domain, so they cross patch boundaries
 *   (the curves are one valid layout, not the correspondence); the step is taken (1, 1/2, 1/4
 *   of it) where the energy on the surface is lower and none of v's faces folds on k;
 * - a vertex with a folded face on input k (any input) moves instead towards the place the
 *   other inputs give it in its ring (their mean value weights, Floater 2003), the first of the
 *   fractions 1, 1/2, ... 1/8 that folds fewer of its faces and none that did not fold;
 * - coarse to fine: for l = 1..L, the vertices made at level l first follow their parents (the
 *   mean of the parents' displacements since the fit, then back onto the surface), then every
 *   vertex of cut l but the base vertices moves, colour by colour (vtkSMPTools), for Iterations
 *   rounds or until a round takes no step;
 * - each vertex's parameter on input k is read back from the triangle it lands in: its patch's
 *   base face (GetVertexInputFace) and (u, v) there.
 *
 * The APPROXIMATE objective (beyond the paper) moves the vertices so that each input's image
 * of the MIMesh lies closer to that input, keeping the maps' agreement:
 *
 * - the distance energy of vertex v on input k is sum_s w_s d(s, t_s)^2 over points s spread
 *   over S^k (each input triangle split r x r, r from its share of the area so that a triangle
 *   of the cut gets about 8, one point at the centre of each small triangle, w_s its area),
 *   t_s the triangle of the cut closest to s (found again at each round, vtkStaticCellLocator)
 *   where t_s is one of v's triangles: the least squares fit of the cut to S^k;
 * - v minimizes D / D_0 + AgreementWeight A / A_0, D the distance energy, A the AGREE energy
 *   above (no sliver, little drift of the map between the inputs), each relative to its value
 *   where v is (so that neither's units matter): Newton's method on v's offset in the tangent
 *   plane (derivatives by central differences), at most half way to v's nearest ring vertex,
 *   then back onto the surface by the closest-point walk; the step (1, 1/2, 1/4 of it) is taken
 *   where the sum on the surface is lower and no face of v folds that did not (nor more);
 * - a vertex with a face folded that did not fold in the fit (coarser vertices' moves fold faces
 *   of the finer cuts) first moves towards the centre of its ring on that input, the first of
 *   1, 1/2, ... 1/8 of the way that folds fewer of its faces and none that did not;
 * - every input moves, base vertices stay; coarse to fine as AGREE (new vertices follow their
 *   parents unless that folds more of their faces, then every vertex of cut l moves, colour by
 *   colour, for Iterations rounds or until a round takes no step); per-input parameters are
 *   read back as AGREE's.
 *
 * What it gains and costs (the surface error, folds by `mimesh error`'s criterion, the map's
 * distortion, time): mimesh_benchmark_foldovers, Testing/Benchmarks/README.md.
 *
 * Folds are counted as in step 1 without the parameter-domain rule (a face's image with a
 * normal at 90 degrees or more from the input's triangle under a corner, or flat). What AGREE
 * does and does not reach (the map's distortion, the synthetic pairs' known maps, the surface
 * error, folds and time, with UNFOLD and without the stage): mimesh_benchmark_foldovers,
 * Testing/Benchmarks/README.md.
 * Measurements (folds per level and input, surface errors, the synthetic pairs' known map,
 * time, with and without the stage): mimesh_benchmark_foldovers, Testing/Benchmarks/README.md.
 *
 * @sa vtkMIMeshFit (the stage before) vtkMIMeshExtractLevel (the stage after)
 * vtkMIMeshHierarchy vtkMIMeshPipeline
 */
#ifndef vtkMIMeshOptimizeCorrespondence_h
#define vtkMIMeshOptimizeCorrespondence_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkDataObjectAlgorithm.h"

#include <string> // for std::string
#include <vector> // for std::vector

class vtkMIMeshHierarchy;

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshOptimizeCorrespondence : public vtkDataObjectAlgorithm
{
public:
  /// Iterations 8, Regularity 0.5, ChordGrowth 1, RepairCoarseLevels on.
  static vtkMIMeshOptimizeCorrespondence* New();
  vtkTypeMacro(vtkMIMeshOptimizeCorrespondence, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What the stage optimizes (SetObjective).
  enum ObjectiveType
  {
    UNFOLD = 0,     ///< each input's folded faces, on its own (steps 1-3 above)
    AGREE = 1,      ///< the K images agree, crossing patch boundaries (below)
    APPROXIMATE = 2 ///< each input's images lie close to it, crossing patch boundaries (below)
  };

  ///@{
  /// UNFOLD, AGREE or APPROXIMATE. Default UNFOLD.
  vtkSetClampMacro(Objective, int, UNFOLD, APPROXIMATE);
  vtkGetMacro(Objective, int);
  ///@}

  ///@{
  /// AGREE: the input whose vertices move only to unfold a face (the others move to agree
  /// with it). Clamped to [0, 65535] (the last input when it is past it); default 0.
  vtkSetClampMacro(Reference, int, 0, 65535);
  vtkGetMacro(Reference, int);
  ///@}

  ///@{
  /// APPROXIMATE: the weight of the agreement energy's relative change against the distance
  /// energy's (0: the distance alone, which lowers the error most and distorts the map most).
  /// Clamped to [0, 1000]; default 1 (equal).
  vtkSetClampMacro(AgreementWeight, double, 0.0, 1000.0);
  vtkGetMacro(AgreementWeight, double);
  ///@}

  ///@{
  /// Rounds of step 2 (AGREE, APPROXIMATE: of moves) at each level moved. Clamped to [0, 100];
  /// default 8 (0 leaves the fit's positions).
  vtkSetClampMacro(Iterations, int, 0, 100);
  vtkGetMacro(Iterations, int);
  ///@}

  ///@{
  /// The share of the uniform weights in the target of step 2: 0 follows the other inputs
  /// only, 1 is Laplacian smoothing on each input alone. Clamped to [0, 1]; default 0.5.
  vtkSetClampMacro(Regularity, double, 0.0, 1.0);
  vtkGetMacro(Regularity, double);
  ///@}

  ///@{
  /// A step must not make the largest, nor the sum of squares, of the chord errors around the
  /// vertex (step 3) more than this many times (squared for the sum) what they were. Clamped to
  /// [1, 1000]; default 1.
  vtkSetClampMacro(ChordGrowth, double, 1.0, 1000.0);
  vtkGetMacro(ChordGrowth, double);
  ///@}

  ///@{
  /// Move the vertices of every level, coarse to fine (on), or of the deepest level only (off).
  /// Vertices are shared across levels, so a coarse vertex's step also moves it in every finer
  /// level (step 3 counts them all). Default on.
  vtkSetMacro(RepairCoarseLevels, vtkTypeBool);
  vtkGetMacro(RepairCoarseLevels, vtkTypeBool);
  vtkBooleanMacro(RepairCoarseLevels, vtkTypeBool);
  ///@}

  ///@{
  /// The MIMesh on port 0; the parameterized inputs on port 1, in the order k.
  void SetHierarchyConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void AddParameterizationConnection(vtkAlgorithmOutput* output)
  {
    this->AddInputConnection(1, output);
  }
  ///@}

  /// The output, the MIMesh with per-input parameters.
  vtkMIMeshHierarchy* GetOutput();

  ///@{
  /// The results of the last execution (empty after a refusal).
  /// Faces of the cut at `level` (1..max) violating step 3's rules on input k afterwards.
  vtkIdType GetNumberOfViolations(int level, int k) const;
  /// The same before any step was taken (the fit's).
  vtkIdType GetNumberOfInitialViolations(int level, int k) const;
  /// Steps taken, over all levels, vertices, inputs and rounds.
  vtkIdType GetNumberOfSteps() const { return this->Steps; }
  /// Seconds of the execution.
  double GetTime() const { return this->Time; }
  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }
  ///@}

protected:
  vtkMIMeshOptimizeCorrespondence();
  ~vtkMIMeshOptimizeCorrespondence() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Objective = UNFOLD;
  int Reference = 0;
  int Iterations = 8;
  double AgreementWeight = 1.0;
  double Regularity = 0.5;
  double ChordGrowth = 1.0;
  vtkTypeBool RepairCoarseLevels = 1;
  int K = 0;
  std::vector<vtkIdType> Violations;        // (level - 1) * K + k
  std::vector<vtkIdType> InitialViolations; // the same
  vtkIdType Steps = 0;
  double Time = 0.0;
  std::string LastError;

private:
  vtkMIMeshOptimizeCorrespondence(const vtkMIMeshOptimizeCorrespondence&) = delete;
  void operator=(const vtkMIMeshOptimizeCorrespondence&) = delete;
};

#endif
