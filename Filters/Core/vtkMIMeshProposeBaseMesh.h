/**
 * @class   vtkMIMeshProposeBaseMesh
 * @brief   proposes a base interpolation mesh for K inputs (a starting point to edit by hand)
 *
 * The paper (section 3.1) has the user build the base mesh; this filter proposes one, in two
 * documented, reproducible steps:
 *
 * 1. Simplify the first input S^1 by vertex removal down to TargetVertices vertices:
 *    repeated half-edge collapses (u into v: u disappears, v keeps its position, so the
 *    survivors are a subset of S^1's vertices), cheapest first by the quadric error of v's
 *    position against u's and v's planes (Garland and Heckbert 1997, the paper's [8]). A
 *    collapse is skipped when it would break the link condition (the surface stays a closed
 *    genus-0 manifold), leave a vertex with fewer than 3 neighbours, or turn a face by more
 *    than 90 degrees. The base triangles are the simplified mesh's triangles, oriented as S^1.
 * 2. For every other input S^k, each base vertex takes the vertex of S^k nearest to it after
 *    both meshes are normalised: rotated by the input's Rotation (degrees about x, then y,
 *    then z; default none), then translated and scaled per axis so that the bounding box
 *    becomes [-1, 1]^3. Two base vertices never take the same vertex: the later one (in base
 *    vertex order) takes the nearest free vertex. With a PreimageArrayName, an input is
 *    matched through that point-data array instead (3 components per vertex: the point of S^1
 *    it corresponds to, as vtkMIMeshArrayNames::TruePreimage() of a synthetic pair): each base
 *    vertex takes the free vertex of S^k whose preimage is nearest its position on S^1.
 *
 * With landmarks (SetLandmarks: base vertices chosen by hand, one vertex id on every input,
 * paper section 3.1), step 1 keeps exactly the landmarks' vertices of S^1: every other vertex
 * is collapsed away, cheapest first as above, and a landmark is never the vertex that
 * disappears; TargetVertices is then ignored. So that the base edges join landmarks that are
 * neighbours on the surface, a vertex first only collapses into a neighbour nearest (along
 * edges) to the same landmark: each landmark's region shrinks onto it, and the base mesh is
 * the dual of that geodesic Voronoi diagram (a Delaunay-like triangulation of the landmarks).
 * What that leaves (a region that is not a disk) then collapses across regions, and last, if
 * needed, with the 90-degree test off (the partition uses only the connectivity). Step 2 is
 * skipped: each base vertex takes its landmark's ids on every input, and its landmark's name.
 * The base vertices come in landmark order. Landmarks are
 * refused (one error naming the landmark, the input and the defect) when there are fewer than
 * 4, when their number of ids is not K, when an id is out of range, or when two landmarks
 * share a vertex of one input.
 *
 * Progress: the fraction of the collapses of step 1 made (the matching of step 2 is quick).
 *
 * Input port 0 (repeatable): the K inputs, each a closed genus-0 triangle mesh with the
 * SourceFile field array vtkMIMeshReader writes. Output: a base mesh as
 * vtkMIMeshBaseMeshReader makes it (write it with vtkMIMeshBaseMeshWriter).
 *
 * @sa vtkMIMeshReader (the inputs) vtkMIMeshLandmarkReader vtkMIMeshUntangleBaseMesh (the
 * stage after, in `mimesh base`) vtkMIMeshBaseMeshWriter vtkMIMeshSyntheticPair
 */
#ifndef vtkMIMeshProposeBaseMesh_h
#define vtkMIMeshProposeBaseMesh_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <array>  // for std::array
#include <string> // for std::string
#include <vector> // for std::vector

class vtkIdTypeArray;
class vtkStringArray;

class MIMESHFILTERSCORE_EXPORT vtkMIMeshProposeBaseMesh : public vtkPolyDataAlgorithm
{
public:
  /// TargetVertices 40, no rotations, no landmarks, no PreimageArrayName.
  static vtkMIMeshProposeBaseMesh* New();
  vtkTypeMacro(vtkMIMeshProposeBaseMesh, vtkPolyDataAlgorithm);

  ///@{
  /// Base vertices wanted (a count, clamped to [4, 100000]). Default 40. Ignored with
  /// landmarks unless LandmarksOnly is off (then at least the landmarks' number).
  vtkSetClampMacro(TargetVertices, int, 4, 100000);
  vtkGetMacro(TargetVertices, int);
  ///@}

  ///@{
  /**
   * With landmarks: on (default), the base vertices are exactly the landmarks; off, there are
   * TargetVertices of them (at least the landmarks): the landmarks, then vertices of S^1
   * spread evenly by farthest-point sampling along its edges (each the vertex farthest from
   * the landmarks and those taken before it). All are then kept as landmarks are in step 1
   * (the base mesh is the dual of their geodesic Voronoi regions), and each added vertex is
   * matched on the other inputs by step 2 (through ImageArrayName or PreimageArrayName when set),
   * never taking a landmark's vertex. The added vertices come after the landmarks, in the order
   * they were taken, unnamed. vtkMIMeshCompleteBaseMesh uses it to complete a base mesh on a few
   * landmarks.
   */
  vtkSetMacro(LandmarksOnly, bool);
  vtkGetMacro(LandmarksOnly, bool);
  vtkBooleanMacro(LandmarksOnly, bool);
  ///@}

  /// Rotation of input k before normalisation, degrees about x, y, z (applied in that order).
  void SetRotation(int k, double x, double y, double z);

  ///@{
  /**
   * Landmarks: `ids` has K components, one tuple per landmark (its vertex on each input);
   * `names` (may be null) one name per landmark. Both are copied. Null `ids` (or
   * ClearLandmarks()) returns to the proposal without landmarks.
   */
  void SetLandmarks(vtkIdTypeArray* ids, vtkStringArray* names);
  void ClearLandmarks() { this->SetLandmarks(nullptr, nullptr); }
  vtkIdType GetNumberOfLandmarks() const;
  ///@}

  ///@{
  /**
   * The point-data array (3 components, positions on S^1) through which every other input is
   * matched in step 2, instead of normalised positions; an input without it is refused. Null
   * (default): normalised positions.
   */
  vtkSetStringMacro(PreimageArrayName);
  vtkGetStringMacro(PreimageArrayName);
  ///@}

  ///@{
  /**
   * The point-data array of input 0 (3 K components: for each vertex of S^1, its image on
   * input 0, 1, ..., K - 1) through which the vertices added to landmarks are matched in
   * step 2 (LandmarksOnly off): each takes the free vertex of S^k nearest its image there.
   * Null (default): PreimageArrayName, or normalised positions. vtkMIMeshCompleteBaseMesh
   * sets it.
   */
  vtkSetStringMacro(ImageArrayName);
  vtkGetStringMacro(ImageArrayName);
  ///@}

  ///@{
  /// Where the landmarks came from (a file name); errors about a landmark begin with it.
  /// Default none.
  vtkSetStringMacro(LandmarkSource);
  vtkGetStringMacro(LandmarkSource);
  ///@}

  /// The message of the last failed execution, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshProposeBaseMesh();
  ~vtkMIMeshProposeBaseMesh() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TargetVertices;
  bool LandmarksOnly;
  std::vector<std::array<double, 3>> Rotations;
  std::vector<std::vector<vtkIdType>> Landmarks; // [landmark][input]
  std::vector<std::string> LandmarkNames;
  char* LandmarkSource;
  char* PreimageArrayName;
  char* ImageArrayName;
  std::string LastError;

private:
  vtkMIMeshProposeBaseMesh(const vtkMIMeshProposeBaseMesh&) = delete;
  void operator=(const vtkMIMeshProposeBaseMesh&) = delete;
};

#endif
