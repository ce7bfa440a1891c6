/**
 * @class   vtkMIMeshExactGeodesic
 * @brief   exact geodesic distances between vertices of a triangle mesh (CGAL), as an oracle
 *
 * Wraps CGAL's Surface_mesh_shortest_path (the Chen-Han / Xin-Wang algorithm): one sequence
 * tree per source vertex, then any number of distances from it. A sequence tree costs far
 * more than the partition's whole search (Testing/Benchmarks/README.md, "Exact geodesics"),
 * so the partition never uses it to trace; it measures the partition's curves
 * (`mimesh partition --check-geodesic`, the tests, the benchmark). Distances are in the
 * mesh's units.
 *
 * @sa vtkMIMeshPatchPartition vtkMIMeshUntangleBaseMesh vtkMIMeshBaseTopology
 */
#ifndef vtkMIMeshExactGeodesic_h
#define vtkMIMeshExactGeodesic_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkMIMeshPatchPartition;
class vtkPolyData;

class MIMESHFILTERSCORE_EXPORT vtkMIMeshExactGeodesic : public vtkObject
{
public:
  /// No mesh: set one before asking for distances.
  static vtkMIMeshExactGeodesic* New();
  vtkTypeMacro(vtkMIMeshExactGeodesic, vtkObject);

  /// The triangle mesh (copied; later changes to it are not seen).
  void SetMesh(vtkPolyData* mesh);

  /// Exact geodesic distance between vertices a and b (one sequence tree from a).
  double Distance(vtkIdType a, vtkIdType b);

  /// Exact geodesic distances from `source` to each of `targets` (one sequence tree).
  std::vector<double> Distances(vtkIdType source, const std::vector<vtkIdType>& targets);

  /**
   * Curve length / exact geodesic between its corners, for every base edge (numbered as in
   * vtkMIMeshBaseTopology) of the partition of input k, the mesh set here being S^k: lengths
   * from the partition's last execution, corners from `base`'s CorrespondingVertex. Edges
   * with mid-points on input k are not measured (NaN). One sequence tree per base vertex.
   */
  std::vector<double> CurveRatios(vtkPolyData* base, int k, vtkMIMeshPatchPartition* partition);

protected:
  vtkMIMeshExactGeodesic();
  ~vtkMIMeshExactGeodesic() override;

  struct Internals;
  std::unique_ptr<Internals> Impl;

private:
  vtkMIMeshExactGeodesic(const vtkMIMeshExactGeodesic&) = delete;
  void operator=(const vtkMIMeshExactGeodesic&) = delete;
};

#endif
