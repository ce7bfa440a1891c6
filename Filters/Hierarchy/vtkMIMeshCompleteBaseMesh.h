/**
 * @class   vtkMIMeshCompleteBaseMesh
 * @brief   a full base mesh from a base mesh on a few landmarks: the added vertices are
 *          carried to every input through the map the landmarks' base mesh defines
 *
 * The paper (section 3.1) has the user make the base mesh, each vertex named on every input.
 * A few landmarks (tips and joints: 10-20 for an animal) are quick to place, but a base mesh
 * on them alone has long patches, and more vertices placed by hand need rings round every
 * limb. This filter adds the vertices and their correspondences itself:
 *
 * 1. the base mesh on the landmarks (port 0; as vtkMIMeshProposeBaseMesh makes it from
 *    landmarks, and vtkMIMeshUntangleBaseMesh untangles it) partitions every input
 *    (vtkMIMeshPatchPartition) and each patch is parameterized onto its base triangle
 *    (vtkMIMeshParameterize, eq. (1)). That is a map between the inputs: a point of S^1 at
 *    (u, v) in base face f is the point of S^k at (u, v) in the patch of f (eq. (2)), the map
 *    the MIMesh of this base mesh converges to. Each vertex of S^1 gets its image on every
 *    input through it;
 * 2. vtkMIMeshProposeBaseMesh with LandmarksOnly off adds TargetVertices minus the landmarks'
 *    number of vertices of S^1, spread evenly by farthest-point sampling along its edges,
 *    and makes the base mesh the dual of the geodesic Voronoi regions of landmarks and added
 *    vertices on S^1. Each added vertex takes, on every other input, the free vertex nearest
 *    its image there (ImageArrayName). The landmarks keep their ids and names and come first.
 *
 * The added vertices correspond because the map does: it is continuous and one-to-one
 * (Floater's maps of the patches are, and the patches share their curves' points). Where the
 * landmarks' patches are long, the map is as distorted as they are; the added vertices are then
 * where that map puts them, and the correspondence stage can refine the result
 * (vtkMIMeshOptimizeCorrespondence).
 *
 * Untangle the result (vtkMIMeshUntangleBaseMesh) before using it: the simplified mesh's
 * connectivity suits S^1, and its geodesics can cross on another input.
 *
 * Progress: the partitions and parameterizations of the inputs, then the simplification.
 * Every refusal (a base mesh that does not partition an input, a base mesh whose
 * CorrespondingVertex does not name K vertices, fewer than 2 inputs) is one error naming the
 * input and the defect, and an empty output.
 *
 * Input port 0: the base mesh on the landmarks (CorrespondingVertex with K components;
 * VertexName optional). Input port 1 (repeatable): the K inputs S^1..S^K, in order, as
 * vtkMIMeshReader makes them. Output: a base mesh as vtkMIMeshProposeBaseMesh makes it, with
 * max(TargetVertices, landmarks) vertices.
 *
 * @sa vtkMIMeshProposeBaseMesh vtkMIMeshUntangleBaseMesh vtkMIMeshCheckLandmarks
 * vtkMIMeshPatchPartition vtkMIMeshParameterize
 */
#ifndef vtkMIMeshCompleteBaseMesh_h
#define vtkMIMeshCompleteBaseMesh_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshCompleteBaseMesh : public vtkPolyDataAlgorithm
{
public:
  /// TargetVertices 60.
  static vtkMIMeshCompleteBaseMesh* New();
  vtkTypeMacro(vtkMIMeshCompleteBaseMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The base mesh on the landmarks, on port 0.
  void SetBaseConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  /// One input S^k on port 1, in order k = 0, 1, ...
  void AddMeshConnection(vtkAlgorithmOutput* output) { this->AddInputConnection(1, output); }

  ///@{
  /// Base vertices wanted, the landmarks included (clamped to [4, 100000]; fewer than the
  /// landmarks gives the landmarks' base mesh's vertices unchanged). Default 60.
  vtkSetClampMacro(TargetVertices, int, 4, 100000);
  vtkGetMacro(TargetVertices, int);
  ///@}

  /// The message of the last failed execution, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshCompleteBaseMesh();
  ~vtkMIMeshCompleteBaseMesh() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TargetVertices = 60;
  std::string LastError;

private:
  vtkMIMeshCompleteBaseMesh(const vtkMIMeshCompleteBaseMesh&) = delete;
  void operator=(const vtkMIMeshCompleteBaseMesh&) = delete;
};

#endif
