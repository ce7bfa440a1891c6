/**
 * @class   vtkMIMeshSuggestLandmarks
 * @brief   proposes landmarks: the tips of every input (limbs, tail, ears, horns), matched
 *          across the inputs
 *
 * A landmark file (vtkMIMeshLandmarkReader) names one vertex per input for each landmark. The
 * tips are the landmarks a user places first, and they can be found and matched without a
 * hand (beyond the paper, which leaves every base vertex to the user):
 *
 * 1. Tips of each input: the maxima of the average geodesic distance (AGD; Zhang et al. 2005,
 *    "Feature-based surface parameterization and texture mapping"; Katz et al. 2005 use the
 *    same extremities), AGD(v) the area-weighted mean distance from v to the surface. A tip
 *    of a protrusion is far from most of the surface, and AGD does not change under bending.
 *    AGD is estimated from NumberOfSamples sources spread by farthest-point sampling, each
 *    weighted by the area of its Voronoi region; distances run along the mesh edges
 *    (vtkMIMeshEdgeGraph). A maximum's protrusion is its persistence: the fall of AGD from the
 *    tip to the saddle where its region of higher AGD meets one of a higher maximum (the
 *    superlevel sets' merge tree, over the edge graph), about the length of the protrusion
 *    it tops. A maximum is a tip when its protrusion is at least MinimumProtrusion times
 *    sqrt(area) of its input (scale-free: a sphere has none, a bump of a scan's noise is far
 *    below); at most MaximumNumberOfTips per input, the most protruding first. The global
 *    maximum's protrusion is the whole range of AGD.
 * 2. Matching input k to input 0: each tip of input 0 goes to one tip of input k or to none,
 *    no tip twice (a branch-and-bound search, exhaustive within 2,000,000 steps, which the
 *    default 12 tips a side stay within on the repository's meshes; past them the best found is kept, with a
 *    warning). Lengths are divided by each
 *    input's mean AGD, so that the inputs' sizes do not matter. Two matched tips must have
 *    their AGD, and every two matched tips their geodesic distance, within Tolerance (a
 *    fraction of the larger) of each other on both inputs. Among such matchings the one with
 *    the most tips wins; then the one whose matched triples turn the same way on both inputs
 *    most often; then the smallest sum of squared relative differences. A triple's turn is
 *    the sign of det(a - c, b - c, d - c), c the input's area centroid, counted only where
 *    |det| is at least a quarter of the product of the three lengths on both inputs: distances
 *    alone cannot tell a left hoof from a right one, this can, as long as the inputs stand
 *    alike (a turn of a whole input keeps every sign; a mirrored input flips them all).
 * 3. The tips of input 0 matched on every input become the landmarks, in input 0's order of
 *    protrusion, named tip_1, tip_2, ...; the others are kept per input (GetTips), so that
 *    a user can add them by hand.
 *
 * Input port 0 (repeatable): the K >= 2 inputs, closed or not, each one connected surface
 * with triangles or polygons. Output: one vertex per landmark at its place on input 0, with
 * point data CorrespondingVertex (K components: its vertex on each input) and the string
 * arrays VertexName and LandmarkHow (vtkMIMeshArrayNames: how it was found, for the landmark
 * file's "how"). A refusal (fewer than two inputs, an input without faces or in several
 * pieces) is one error and an empty output.
 *
 * Cost: per input NumberOfSamples Dijkstra searches twice (farthest-point sampling, then
 * the weighted sum, in parallel) and one per tip; the inputs in parallel (vtkSMPTools).
 *
 * @sa vtkMIMeshProposeBaseMesh (whose SetLandmarks takes them) vtkMIMeshLandmarkReader
 * vtkMIMeshCheckLandmarks
 */
#ifndef vtkMIMeshSuggestLandmarks_h
#define vtkMIMeshSuggestLandmarks_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string
#include <vector> // for std::vector

class MIMESHFILTERSCORE_EXPORT vtkMIMeshSuggestLandmarks : public vtkPolyDataAlgorithm
{
public:
  /// MinimumProtrusion 0.05, MaximumNumberOfTips 12, NumberOfSamples 32, Tolerance 0.3.
  static vtkMIMeshSuggestLandmarks* New();
  vtkTypeMacro(vtkMIMeshSuggestLandmarks, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// One input S^k, in order k = 0, 1, ...
  void AddMeshConnection(vtkAlgorithmOutput* output) { this->AddInputConnection(0, output); }

  ///@{
  /// A maximum of AGD is a tip when its protrusion (persistence) is at least this times
  /// sqrt(area) of its input; clamped to [0, 1]. Default 0.05.
  vtkSetClampMacro(MinimumProtrusion, double, 0.0, 1.0);
  vtkGetMacro(MinimumProtrusion, double);
  ///@}

  ///@{
  /// At most this many tips per input, the most protruding; clamped to [1, 24] (the matching
  /// is exhaustive within its budget, see the class doc). Default 12.
  vtkSetClampMacro(MaximumNumberOfTips, int, 1, 24);
  vtkGetMacro(MaximumNumberOfTips, int);
  ///@}

  ///@{
  /// Sources of the AGD estimate; clamped to [4, 256]. Default 32.
  vtkSetClampMacro(NumberOfSamples, int, 4, 256);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /// Matched tips' AGD and geodesic distances may differ by this fraction of the larger;
  /// clamped to [0, 1]. Default 0.3: corresponding parts of unlike shapes (a cow's legs and a
  /// triceratops') differ in proportion by about that much.
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  /// After an execution: the tips of input k, most protruding first (vertex ids), their
  /// protrusions (divided by sqrt(area)) and, for each, the landmark it became (-1: none).
  const std::vector<vtkIdType>& GetTips(int k) const { return this->Tips.at(k); }
  const std::vector<double>& GetProtrusions(int k) const { return this->Protrusions.at(k); }
  const std::vector<int>& GetLandmarkOfTips(int k) const { return this->LandmarkOf.at(k); }
  int GetNumberOfInputs() const { return static_cast<int>(this->Tips.size()); }
  /// The message of the last failed execution, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshSuggestLandmarks();
  ~vtkMIMeshSuggestLandmarks() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MinimumProtrusion = 0.05;
  int MaximumNumberOfTips = 12;
  int NumberOfSamples = 32;
  double Tolerance = 0.3;
  std::vector<std::vector<vtkIdType>> Tips;
  std::vector<std::vector<double>> Protrusions;
  std::vector<std::vector<int>> LandmarkOf;
  std::string LastError;

private:
  vtkMIMeshSuggestLandmarks(const vtkMIMeshSuggestLandmarks&) = delete;
  void operator=(const vtkMIMeshSuggestLandmarks&) = delete;
};

#endif
