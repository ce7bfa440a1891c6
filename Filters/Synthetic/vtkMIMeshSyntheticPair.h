/**
 * @class   vtkMIMeshSyntheticPair
 * @brief   makes S^2 from S^1: a differently tessellated, smoothly deformed copy whose true
 *          correspondence with S^1 is known
 *
 * Ground truth for accuracy measurements of the correspondence the MIMesh method builds
 * (Michikawa et al. 2001, section 3): a point x on S^1 corresponds to D(x) on S^2, where D
 * is the deformation below. The input S^1 must be a closed, manifold, connected, genus-0
 * triangle mesh (vtkMIMeshCheck::Analyze); anything else fails the execution with one error
 * naming the mesh and the defect. Steps:
 *
 * 1. Isotropic remeshing (CGAL Polygon_mesh_processing::isotropic_remeshing on a
 *    Surface_mesh, NumberOfIterations iterations, no edge protected, only the KeptVertices)
 *    with target edge length EdgeLengthFactor times the mean edge length of S^1, so that S^2
 *    shares no tessellation with S^1 but those vertices. Every remeshed vertex is then
 *    projected onto S^1 (closest point of a CGAL AABB tree over S^1's triangles), so it lies
 *    on S^1 up to rounding.
 *    Deterministic: the same input and parameters give the same output, bit for bit.
 * 2. The deformation D (below) moves every remeshed vertex x to D(x).
 *
 * Output: S^2, a closed, manifold, genus-0 triangle mesh with double-precision points.
 * Point data vtkMIMeshArrayNames::TruePreimage() ("mimesh.TruePreimage", vtkDoubleArray, 3
 * components): each vertex's position before the deformation, a point on S^1. Nothing else
 * of the input (arrays, field data, verts, lines) is passed: S^2 is a new mesh.
 *
 * The deformation D. The reference frame is the input's: B = [lo, hi], the axis-aligned
 * bounding box of the points used by S^1's triangles, centre c = (lo + hi) / 2, extents
 * L_i = hi_i - lo_i. The axes sorted by extent, ties to the lower index, are a (longest),
 * m (middle) and s (shortest); t(x) = (x_a - c_a) / L_a lies in [-1/2, 1/2] on B. A is
 * Amount. R_k(theta) is the right-handed rotation by theta about the line through c parallel
 * to axis k: with (i, j) = ((k + 1) mod 3, (k + 2) mod 3),
 *
 *     y_i = c_i + cos(theta) (x_i - c_i) - sin(theta) (x_j - c_j)
 *     y_j = c_j + sin(theta) (x_i - c_i) + cos(theta) (x_j - c_j)
 *     y_k = x_k
 *
 * - BEND:  D(x) = R_s(theta(x)) x with theta(x) = (A pi / 180) t(x): a rotation about the
 *   axis through c parallel to the shortest axis, by an angle that grows linearly along the
 *   longest axis from -A/2 to +A/2 degrees; the two ends end up turned by A relative to each
 *   other (the shape bends in the plane of its longest and middle axes). The Jacobian
 *   determinant is 1 -+ (A pi / 180) (x_m - c_m) / L_a >= 1 - |A| pi / 360 > 0 on B.
 *   |A| <= 90.
 * - TWIST: D(x) = R_a(theta(x)) x with the same theta: a twist about the longest axis by A
 *   degrees from end to end. Volume-preserving (Jacobian determinant 1). |A| <= 360.
 * - SCALE: D(x)_a = c_a + (1 + A / 100) (x_a - c_a) and D(x)_k = c_k + (1 - A / 200)
 *   (x_k - c_k) for k != a: A percent longer along the longest axis, A/2 percent thinner
 *   across it. -100 < A < 200.
 *
 * Deform() applies D with the frame and parameters of the last successful execution (D
 * depends on the input's box), so that any point of S^1 can be mapped to S^2;
 * ApplyDeformation() does the same for an explicit frame.
 *
 * @sa vtkMIMeshCheck vtkMIMeshProposeBaseMesh (PreimageArrayName) vtkMIMeshArrayNames
 */
#ifndef vtkMIMeshSyntheticPair_h
#define vtkMIMeshSyntheticPair_h

#include "MIMeshFiltersSyntheticModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <vector> // for std::vector

#include <string> // for std::string

class MIMESHFILTERSSYNTHETIC_EXPORT vtkMIMeshSyntheticPair : public vtkPolyDataAlgorithm
{
public:
  /// The deformations D (see the class doc).
  enum DeformationType
  {
    BEND = 0,
    TWIST = 1,
    SCALE = 2
  };

  /// Deformation BEND, Amount 40, EdgeLengthFactor 1.3, NumberOfIterations 3.
  static vtkMIMeshSyntheticPair* New();
  vtkTypeMacro(vtkMIMeshSyntheticPair, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The deformation D: BEND, TWIST or SCALE. Default BEND.
  vtkSetClampMacro(Deformation, int, BEND, SCALE);
  vtkGetMacro(Deformation, int);
  void SetDeformationToBend() { this->SetDeformation(BEND); }
  void SetDeformationToTwist() { this->SetDeformation(TWIST); }
  void SetDeformationToScale() { this->SetDeformation(SCALE); }
  /// "bend", "twist", "scale", or nullptr for another value.
  static const char* GetDeformationName(int deformation);
  /// The inverse of GetDeformationName (case-sensitive), or -1.
  static int GetDeformationFromName(const char* name);
  ///@}

  ///@{
  /// The size of D: the total angle in degrees for BEND (|A| <= 90) and TWIST (|A| <= 360),
  /// the percentage for SCALE (-100 < A < 200). Default 40. A value out of range fails the
  /// execution (the range depends on the deformation, so it is not clamped).
  vtkSetMacro(Amount, double);
  vtkGetMacro(Amount, double);
  ///@}

  ///@{
  /// Target edge length of the remeshing, as a multiple of the input's mean edge length.
  /// Default 1.3 (1 / 1.3^2: about 40% fewer vertices than the input). Clamped to [0.2, 10].
  vtkSetClampMacro(EdgeLengthFactor, double, 0.2, 10.0);
  vtkGetMacro(EdgeLengthFactor, double);
  ///@}

  ///@{
  /**
   * Vertices of S^1 (ids) that S^2 keeps exactly: the remeshing neither moves nor removes
   * them, so each has an S^2 vertex at D of its position, with itself as true preimage. A
   * base mesh's corners, so that their correspondence is the truth exactly. Default none;
   * ids out of range fail the execution.
   */
  void SetKeptVertices(const std::vector<vtkIdType>& ids);
  const std::vector<vtkIdType>& GetKeptVertices() const { return this->KeptVertices; }
  ///@}

  ///@{
  /// Iterations of the isotropic remeshing (split, collapse, flip, relax, project).
  /// Default 3. Clamped to [1, 100].
  vtkSetClampMacro(NumberOfIterations, int, 1, 100);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  /**
   * Applies D, with the frame and the Deformation and Amount of the last successful
   * execution, to any point `in` (usually of S^1). Returns false, and copies `in`, when
   * the filter has not executed successfully yet.
   */
  bool Deform(const double in[3], double out[3]) const;

  /**
   * Applies D for an explicit reference box `bounds` (xmin, xmax, ymin, ymax, zmin, zmax).
   * Returns false, and copies `in`, when ValidateParameters refuses the deformation and
   * amount or the box has a non-positive extent.
   */
  static bool ApplyDeformation(
    int deformation, double amount, const double bounds[6], const double in[3], double out[3]);

  /// An empty string when (deformation, amount) is valid, else the reason, e.g.
  /// "Amount 250 is out of range for scale: it needs -100 < Amount < 200".
  static std::string ValidateParameters(int deformation, double amount);

  /// The axes of `bounds` by extent, ties to the lower index: axes = (a, m, s), the
  /// longest, the middle and the shortest.
  static void SortAxesByExtent(const double bounds[6], int axes[3]);

  /// The version of CGAL this module was compiled with ("5.5.1"), for provenance records.
  static const char* GetCGALVersion();

  ///@{
  /// The last successful execution: whether there was one; its reference box (the box of
  /// S^1, see the class doc); the mean edge length of S^1 and the target edge length of the
  /// remeshing; the Deformation and Amount that D used.
  bool GetHasReferenceFrame() const { return this->Frame.Valid; }
  void GetReferenceBounds(double bounds[6]) const;
  double GetInputMeanEdgeLength() const { return this->Frame.InputMeanEdgeLength; }
  double GetTargetEdgeLength() const { return this->Frame.TargetEdgeLength; }
  int GetExecutedDeformation() const { return this->Frame.Deformation; }
  double GetExecutedAmount() const { return this->Frame.Amount; }
  ///@}

protected:
  vtkMIMeshSyntheticPair();
  ~vtkMIMeshSyntheticPair() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Deformation;
  double Amount;
  double EdgeLengthFactor;
  std::vector<vtkIdType> KeptVertices;
  int NumberOfIterations;

  /// What Deform() uses: set by each successful execution, cleared by a failed one.
  struct ExecutedFrame
  {
    bool Valid = false;
    int Deformation = BEND;
    double Amount = 0.0;
    double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
    double InputMeanEdgeLength = 0.0;
    double TargetEdgeLength = 0.0;
  };
  ExecutedFrame Frame;

private:
  vtkMIMeshSyntheticPair(const vtkMIMeshSyntheticPair&) = delete;
  void operator=(const vtkMIMeshSyntheticPair&) = delete;
};

#endif
