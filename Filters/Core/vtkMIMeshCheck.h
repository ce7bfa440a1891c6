/**
 * @class   vtkMIMeshCheck
 * @brief   checks that a surface is one the morphing method can take, and says why not
 *
 * The MIMesh stages need closed, manifold, connected, genus-0 triangle meshes (paper
 * section 3: every input is cut into patches, one per face of a genus-0 base mesh).
 * This filter passes its input through and, on the way, measures:
 *
 * 1. triangulation: faces that are not triangles (triangulated, with a warning);
 * 2. manifoldness: edges in more than two faces, and vertices whose faces form more than
 *    one fan (bow ties);
 * 3. closedness: boundary edges (edges in one face) and the loops they form;
 * 4. orientation: interior edges whose two faces run it the same way;
 * 5. connected components (of faces), the Euler characteristic V - E + F over the
 *    vertices used by faces, and the genus g = (2C - chi - B) / 2 for C components and
 *    B boundary loops;
 * 6. degenerate faces (a repeated vertex, or area below 1e-10 times the square of the
 *    longest edge), duplicate vertices (identical coordinates) and unused vertices.
 *
 * With RequireMorphable on (the default), any defect in 1-6 other than non-triangles,
 * duplicate and unused vertices (these warn) fails the execution with one error that
 * names the mesh and each defect, for example
 * `elephant.off: genus 3, the method needs genus 0`. Ids in messages are 0-based.
 *
 * The mesh's name comes from MeshName, else from the field data array
 * vtkMIMeshArrayNames::SourceFile() that vtkMIMeshReader writes (its file name), else
 * "mesh".
 *
 * @sa vtkMIMeshReader (the stage before) vtkMIMeshBaseMeshReader (which checks every input
 * with it, and its base mesh with Analyze) vtkMIMeshSyntheticPair
 */
#ifndef vtkMIMeshCheck_h
#define vtkMIMeshCheck_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkInformationObjectBaseKey;
class vtkInformationVector;

#include <string> // for std::string

class vtkPolyData;

class MIMESHFILTERSCORE_EXPORT vtkMIMeshCheck : public vtkPolyDataAlgorithm
{
public:
  /// RequireMorphable on, no MeshName.
  static vtkMIMeshCheck* New();
  vtkTypeMacro(vtkMIMeshCheck, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Fail the execution (with one error message) when the mesh is not a closed, manifold,
  /// connected, genus-0 triangle mesh free of degenerate faces. Default on.
  vtkSetMacro(RequireMorphable, vtkTypeBool);
  vtkGetMacro(RequireMorphable, vtkTypeBool);
  vtkBooleanMacro(RequireMorphable, vtkTypeBool);
  ///@}

  ///@{
  /// Name used in messages (a file name, usually). Default none: see the class doc.
  vtkSetStringMacro(MeshName);
  vtkGetStringMacro(MeshName);
  ///@}

  /// What one check found. Counts are over the triangulated surface.
  struct Result
  {
    vtkIdType Points = 0;
    vtkIdType Faces = 0;
    vtkIdType NonTriangles = 0;
    vtkIdType Edges = 0;
    vtkIdType BoundaryEdges = 0;
    vtkIdType BoundaryLoops = 0;
    vtkIdType NonManifoldEdges = 0;
    vtkIdType NonManifoldVertices = 0;
    vtkIdType MisorientedEdges = 0;
    vtkIdType Components = 0;
    vtkIdType EulerCharacteristic = 0;
    vtkIdType Genus = -1; ///< -1 where undefined (non-manifold)
    vtkIdType DegenerateFaces = 0;
    vtkIdType DuplicatePoints = 0;
    vtkIdType UnusedPoints = 0;
    /// One example of each defect, for messages ("edge 3-7 in 3 faces").
    std::string FirstNonManifoldEdge, FirstNonManifoldVertex, FirstBoundaryEdge;
    std::string FirstMisorientedEdge, FirstDegenerateFace, FirstUnusedPoint, FirstDuplicatePoint;

    /// True when the method can take the mesh (see RequireMorphable).
    bool IsMorphable() const;
    /// "genus 3, the method needs genus 0; ..." or empty when morphable.
    std::string Defects() const;
    /// Non-fatal findings: non-triangles, duplicate and unused vertices; or empty.
    std::string Warnings() const;
    /// "2904 vertices, 5804 triangles, closed, manifold, 1 component, genus 0".
    std::string Summary() const;
  };

  /**
   * Checks a triangle surface given as polys. With checkGeometry off, degenerate faces
   * and duplicate points are not looked for (topology only, as for a base mesh).
   * Non-triangle polys are counted, not triangulated: triangulate first.
   *
   * The result is kept with the mesh's arrays (in the information of its points' data array,
   * with its polys and both their modification times), so that another mesh sharing them
   * (a shallow copy: the base-mesh reader's checked input, then a pipeline branch's) is not
   * checked again until one of them is modified.
   */
  static Result Analyze(vtkPolyData* mesh, bool checkGeometry = true);
  /// The key under which Analyze keeps its result in a points array's information.
  static vtkInformationObjectBaseKey* ANALYSIS();

  /**
   * The first poly of `mesh` that uses a point the mesh does not have (an id < 0 or >= its
   * number of points), as the refusal "cell C of WHAT uses point P, but there are N points";
   * empty when every id is one of its points. Every stage checks its inputs with it (through
   * CheckInputPointIds) before anything indexes with their ids.
   */
  static std::string CheckPointIds(vtkPolyData* mesh, const std::string& what);

  /**
   * CheckPointIds on every vtkPolyData input of `algorithm` (others are skipped), in port and
   * connection order: the first refusal, or empty. An input is named "input C" on a filter of
   * one repeatable port, "the input" on one of one plain port, "input C on port P" on a
   * repeatable port of several and "the mesh on port P" on a plain one of several.
   */
  static std::string CheckInputPointIds(
    vtkAlgorithm* algorithm, vtkInformationVector** inputVector);

  ///@{
  /// The results of the last execution.
  const Result& GetResult() const { return this->LastResult; }
  bool GetIsMorphable() const { return this->LastResult.IsMorphable(); }
  vtkIdType GetNumberOfBoundaryEdges() const { return this->LastResult.BoundaryEdges; }
  vtkIdType GetNumberOfBoundaryLoops() const { return this->LastResult.BoundaryLoops; }
  vtkIdType GetNumberOfNonManifoldEdges() const { return this->LastResult.NonManifoldEdges; }
  vtkIdType GetNumberOfNonManifoldVertices() const { return this->LastResult.NonManifoldVertices; }
  vtkIdType GetNumberOfComponents() const { return this->LastResult.Components; }
  vtkIdType GetGenus() const { return this->LastResult.Genus; }
  vtkIdType GetEulerCharacteristic() const { return this->LastResult.EulerCharacteristic; }
  vtkIdType GetNumberOfDegenerateFaces() const { return this->LastResult.DegenerateFaces; }
  vtkIdType GetNumberOfDuplicatePoints() const { return this->LastResult.DuplicatePoints; }
  vtkIdType GetNumberOfNonTriangles() const { return this->LastResult.NonTriangles; }
  /// One line: "cow.off: ok: 2904 vertices, ..." or "elephant.off: genus 3, ...".
  std::string GetReport() const { return this->LastReport; }
  ///@}

protected:
  vtkMIMeshCheck();
  ~vtkMIMeshCheck() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkTypeBool RequireMorphable;
  char* MeshName;
  Result LastResult;
  std::string LastReport;

private:
  // Analyze without its record.
  static Result Compute(vtkPolyData* mesh, bool checkGeometry);

  vtkMIMeshCheck(const vtkMIMeshCheck&) = delete;
  void operator=(const vtkMIMeshCheck&) = delete;
};

#endif
