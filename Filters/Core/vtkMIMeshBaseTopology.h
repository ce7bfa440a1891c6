/**
 * @class   vtkMIMeshBaseTopology
 * @brief   the combinatorics of a base interpolation mesh that every stage agrees on
 *
 * Base edges are numbered by sorting their (smaller, larger) vertex pairs: edge e joins
 * Edge(e) = (a, b) with a < b. Each base face lists its corners in the file's order and its
 * three edges, edge i joining corner i and corner (i + 1) % 3. Around each base vertex the
 * neighbours are listed in counter-clockwise order as seen from outside (the order the
 * consistently oriented triangles imply), the order the partition's curves must keep at a
 * corner. Build() expects a valid base mesh (vtkMIMeshBaseMeshReader checked it).
 *
 * This numbering is the contract between the stages: the partition's CurveId and the curves'
 * BaseEdgeId, the parameterization's sides, the fit's curve samples and the hierarchy's
 * vertex records all name base edge e and face edge i as defined here, and a base mesh has one
 * topology for all of them: Get() builds it once and keeps it with the base mesh (in the data
 * object's vtkInformation), until the base mesh's triangles change.
 *
 * @sa vtkMIMeshPatchLayout vtkMIMeshBaseMeshReader vtkMIMeshPatchPartition vtkMIMeshParameterize
 * vtkMIMeshFit vtkMIMeshHierarchy
 */
#ifndef vtkMIMeshBaseTopology_h
#define vtkMIMeshBaseTopology_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <array>   // for std::array
#include <string>  // for std::string
#include <utility> // for std::pair
#include <vector>  // for std::vector

class vtkCellArray;
class vtkInformationObjectBaseKey;
class vtkPolyData;

class MIMESHFILTERSCORE_EXPORT vtkMIMeshBaseTopology : public vtkObject
{
public:
  /// Empty (no vertices, edges or faces) until Build().
  static vtkMIMeshBaseTopology* New();
  vtkTypeMacro(vtkMIMeshBaseTopology, vtkObject);

  /// Reads the triangles of `base`; false (and GetLastError) when it is not a closed,
  /// consistently oriented manifold triangle mesh.
  bool Build(vtkPolyData* base);
  std::string GetLastError() const { return this->LastError; }

  /**
   * The topology of `base`, kept with it and built only when its triangles are others or were
   * modified since: every stage fed by one base mesh reads one topology. Null when the mesh is
   * refused, with the reason in `error`.
   */
  static vtkMIMeshBaseTopology* Get(vtkPolyData* base, std::string& error);
  /// The key under which Get() keeps the topology in a base mesh's information.
  static vtkInformationObjectBaseKey* TOPOLOGY();

  vtkIdType GetNumberOfVertices() const { return this->NumberOfVertices; }
  vtkIdType GetNumberOfEdges() const { return static_cast<vtkIdType>(this->EdgeList.size()); }
  vtkIdType GetNumberOfFaces() const { return static_cast<vtkIdType>(this->Faces.size()); }

  /// The two vertices of edge e, smaller first.
  std::pair<vtkIdType, vtkIdType> Edge(vtkIdType e) const { return this->EdgeList[e]; }
  /// The edge joining a and b, or -1.
  vtkIdType FindEdge(vtkIdType a, vtkIdType b) const;
  /// Corners of face f in the mesh's order.
  const std::array<vtkIdType, 3>& Face(vtkIdType f) const { return this->Faces[f]; }
  /// Edge i of face f joins Face(f)[i] and Face(f)[(i + 1) % 3].
  const std::array<vtkIdType, 3>& FaceEdges(vtkIdType f) const { return this->FaceEdgeList[f]; }
  /// The two faces of edge e: the one running it from smaller to larger vertex first.
  std::pair<vtkIdType, vtkIdType> EdgeFaces(vtkIdType e) const { return this->EdgeFaceList[e]; }
  /// Neighbours of v, counter-clockwise seen from outside.
  const std::vector<vtkIdType>& Ring(vtkIdType v) const { return this->Rings[v]; }

protected:
  vtkMIMeshBaseTopology() = default;
  ~vtkMIMeshBaseTopology() override = default;

  vtkIdType NumberOfVertices = 0;
  std::vector<std::pair<vtkIdType, vtkIdType>> EdgeList;
  std::vector<std::array<vtkIdType, 3>> Faces;
  std::vector<std::array<vtkIdType, 3>> FaceEdgeList;
  std::vector<std::pair<vtkIdType, vtkIdType>> EdgeFaceList;
  std::vector<std::vector<vtkIdType>> Rings;
  std::string LastError;
  // What Build() read (see Get()).
  vtkSmartPointer<vtkCellArray> Polys;
  vtkMTimeType PolysTime = 0;
  vtkIdType NumberOfPointsBuilt = -1;

private:
  vtkMIMeshBaseTopology(const vtkMIMeshBaseTopology&) = delete;
  void operator=(const vtkMIMeshBaseTopology&) = delete;
};

#endif
