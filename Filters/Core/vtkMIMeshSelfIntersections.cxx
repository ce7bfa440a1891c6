#include "vtkMIMeshSelfIntersections.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <exception>
#include <iterator>
#include <vector>

vtkStandardNewMacro(vtkMIMeshSelfIntersections);

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
}

vtkIdType vtkMIMeshSelfIntersections::Count(vtkPolyData* mesh, vtkDataArray* points)
{
  this->LastError.clear();
  if (!mesh || !mesh->GetPolys())
  {
    this->LastError = "no mesh";
    return -1;
  }
  vtkDataArray* p = points ? points : (mesh->GetPoints() ? mesh->GetPoints()->GetData() : nullptr);
  const vtkIdType n = mesh->GetNumberOfPoints();
  if (!p || p->GetNumberOfComponents() != 3 || p->GetNumberOfTuples() != n)
  {
    this->LastError =
      "the points are not 3 components for each of the mesh's " + std::to_string(n) + " points";
    return -1;
  }
  std::vector<Kernel::Point_3> soupPoints(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    p->GetTuple(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      this->LastError = "point " + std::to_string(i) + " is not finite";
      return -1;
    }
    soupPoints[static_cast<size_t>(i)] = Kernel::Point_3(x[0], x[1], x[2]);
  }
  std::vector<std::array<size_t, 3>> triangles;
  triangles.reserve(static_cast<size_t>(mesh->GetNumberOfPolys()));
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    if (size != 3)
    {
      this->LastError = "polygon " + std::to_string(it->GetCurrentCellId()) + " has " +
                        std::to_string(size) + " vertices, not 3";
      return -1;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (ids[k] < 0 || ids[k] >= n)
      {
        this->LastError = "triangle " + std::to_string(it->GetCurrentCellId()) + " uses point " +
                          std::to_string(ids[k]) + ", which does not exist";
        return -1;
      }
    }
    triangles.push_back(
      { static_cast<size_t>(ids[0]), static_cast<size_t>(ids[1]), static_cast<size_t>(ids[2]) });
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(triangles))
  {
    this->LastError = "the triangles do not form an oriented manifold mesh (an edge shared by "
                      "more than two triangles, or by two of opposite orientations)";
    return -1;
  }
  Mesh m;
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  try
  {
    PMP::polygon_soup_to_polygon_mesh(soupPoints, triangles, m);
    PMP::self_intersections(m, std::back_inserter(pairs));
  }
  catch (const std::exception& e)
  {
    this->LastError = std::string("the self-intersection test failed: ") + e.what();
    return -1;
  }
  std::vector<char> involved(m.number_of_faces(), 0);
  for (const auto& [f, g] : pairs)
  {
    involved[static_cast<size_t>(f)] = 1;
    involved[static_cast<size_t>(g)] = 1;
  }
  vtkIdType count = 0;
  for (char c : involved)
  {
    count += c;
  }
  return count;
}
