#include "vtkMIMeshExactGeodesic.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshPatchPartition.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <limits>

vtkStandardNewMacro(vtkMIMeshExactGeodesic);

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;
}

struct vtkMIMeshExactGeodesic::Internals
{
  Mesh M;
  std::vector<Mesh::Vertex_index> V;
};

vtkMIMeshExactGeodesic::vtkMIMeshExactGeodesic()
  : Impl(new Internals)
{
}

vtkMIMeshExactGeodesic::~vtkMIMeshExactGeodesic() = default;

void vtkMIMeshExactGeodesic::SetMesh(vtkPolyData* mesh)
{
  this->Impl.reset(new Internals);
  if (!mesh)
  {
    return;
  }
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    double p[3];
    mesh->GetPoint(v, p);
    this->Impl->V.push_back(this->Impl->M.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  }
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  vtkIdType n;
  const vtkIdType* ids;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, ids);
    if (n == 3)
    {
      this->Impl->M.add_face(this->Impl->V[ids[0]], this->Impl->V[ids[1]], this->Impl->V[ids[2]]);
    }
  }
  this->Modified();
}

std::vector<double> vtkMIMeshExactGeodesic::Distances(vtkIdType source, const std::vector<vtkIdType>& targets)
{
  std::vector<double> out;
  const auto n = static_cast<vtkIdType>(this->Impl->V.size());
  if (source < 0 || source >= n)
  {
    vtkErrorMacro("Vertex " << source << " is not a vertex of the mesh (" << n << " vertices).");
    return std::vector<double>(targets.size(), -1.0);
  }
  ShortestPath sp(this->Impl->M);
  sp.add_source_point(this->Impl->V[source]);
  for (vtkIdType t : targets)
  {
    out.push_back(t >= 0 && t < n ? sp.shortest_distance_to_source_points(this->Impl->V[t]).first : -1.0);
  }
  return out;
}

std::vector<double> vtkMIMeshExactGeodesic::CurveRatios(
  vtkPolyData* base, int k, vtkMIMeshPatchPartition* partition)
{
  vtkNew<vtkMIMeshBaseTopology> topo;
  auto* ids = base ? vtkIdTypeArray::SafeDownCast(
                       base->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()))
                   : nullptr;
  if (!ids || !partition || !topo->Build(base) || k < 0 || k >= ids->GetNumberOfComponents() ||
    partition->GetNumberOfCurves() != topo->GetNumberOfEdges())
  {
    vtkErrorMacro("CurveRatios needs a base mesh with input " << k << " and its partition.");
    return {};
  }
  std::vector<char> withMidPoints(topo->GetNumberOfEdges(), 0);
  if (auto* mid = vtkIdTypeArray::SafeDownCast(
        base->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::EdgeMidPoints())))
  {
    for (vtkIdType i = 0; i < mid->GetNumberOfTuples(); ++i)
    {
      const vtkIdType e = topo->FindEdge(mid->GetTypedComponent(i, 0), mid->GetTypedComponent(i, 1));
      if (mid->GetTypedComponent(i, 2) == k && e >= 0)
      {
        withMidPoints[e] = 1;
      }
    }
  }
  std::vector<double> ratios(topo->GetNumberOfEdges(), std::numeric_limits<double>::quiet_NaN());
  for (vtkIdType a = 0; a < topo->GetNumberOfVertices(); ++a)
  {
    std::vector<vtkIdType> targets, edges;
    for (vtkIdType b : topo->Ring(a))
    {
      const vtkIdType e = topo->FindEdge(a, b);
      if (b > a && !withMidPoints[e]) // each edge once, from its smaller vertex
      {
        targets.push_back(ids->GetTypedComponent(b, k));
        edges.push_back(e);
      }
    }
    if (targets.empty())
    {
      continue;
    }
    const auto exact = this->Distances(ids->GetTypedComponent(a, k), targets);
    for (size_t i = 0; i < edges.size(); ++i)
    {
      ratios[edges[i]] = partition->GetCurveLength(edges[i]) / exact[i];
    }
  }
  return ratios;
}

double vtkMIMeshExactGeodesic::Distance(vtkIdType a, vtkIdType b)
{
  return this->Distances(a, { b })[0];
}
