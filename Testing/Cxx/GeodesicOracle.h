// Exact geodesic distances between vertices of a triangle mesh (CGAL's
// Surface_mesh_shortest_path, Chen-Han/Xin-Wang): the oracle the partition's curves are
// measured against. About 0.1-1.5 s per source vertex, so tests use few sources.
#ifndef GeodesicOracle_h
#define GeodesicOracle_h

#include <memory>
#include <vector>

class vtkPolyData;

namespace mimesh_test
{
class GeodesicOracle
{
public:
  explicit GeodesicOracle(vtkPolyData* mesh);
  ~GeodesicOracle();
  /// Exact geodesic distances from vertex `source` to each of `targets`.
  std::vector<double> Distances(long long source, const std::vector<long long>& targets);

private:
  struct Impl;
  std::unique_ptr<Impl> P;
};
}

#endif
