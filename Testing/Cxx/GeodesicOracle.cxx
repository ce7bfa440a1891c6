#include "GeodesicOracle.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

namespace mimesh_test
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;

struct GeodesicOracle::Impl
{
  Mesh M;
  std::vector<Mesh::Vertex_index> V;
};

GeodesicOracle::GeodesicOracle(vtkPolyData* mesh)
  : P(new Impl)
{
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    double p[3];
    mesh->GetPoint(v, p);
    P->V.push_back(P->M.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  }
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  vtkIdType n;
  const vtkIdType* ids;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, ids);
    P->M.add_face(P->V[ids[0]], P->V[ids[1]], P->V[ids[2]]);
  }
}

GeodesicOracle::~GeodesicOracle() = default;

std::vector<double> GeodesicOracle::Distances(long long source, const std::vector<long long>& targets)
{
  ShortestPath sp(P->M);
  sp.add_source_point(P->V[source]);
  std::vector<double> out;
  for (long long t : targets)
  {
    out.push_back(sp.shortest_distance_to_source_points(P->V[t]).first);
  }
  return out;
}
}
