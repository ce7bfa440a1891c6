#include "vtkMIMeshInBetweenQuality.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMIMeshInBetweenQuality);

namespace
{
double Distance(vtkDataArray* p, vtkIdType i, vtkIdType j)
{
  double a[3], b[3];
  p->GetTuple(i, a);
  p->GetTuple(j, b);
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
}

double vtkMIMeshInBetweenQuality::Volume(vtkPolyData* mesh, vtkDataArray* points)
{
  vtkDataArray* p = points ? points : mesh->GetPoints()->GetData();
  double sum = 0.0;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    for (vtkIdType k = 1; k + 1 < size; ++k) // a fan for polygons
    {
      double a[3], b[3], c[3];
      p->GetTuple(ids[0], a);
      p->GetTuple(ids[k], b);
      p->GetTuple(ids[k + 1], c);
      // a . (b x c): six times the signed volume of the tetrahedron with the origin.
      sum += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
             a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
  }
  return sum / 6.0;
}

double vtkMIMeshInBetweenQuality::VolumeRatio(vtkPolyData* frame, vtkDataArray* a, vtkDataArray* b)
{
  return Volume(frame) / (0.5 * (Volume(frame, a) + Volume(frame, b)));
}

double vtkMIMeshInBetweenQuality::EdgeLengthRatioQuantile(
  vtkPolyData* frame, vtkDataArray* a, vtkDataArray* b, double t, double q)
{
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  auto it = vtk::TakeSmartPointer(frame->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    for (vtkIdType k = 0; k < size; ++k)
    {
      const vtkIdType i = ids[k], j = ids[(k + 1) % size];
      edges.insert({ std::min(i, j), std::max(i, j) });
    }
  }
  if (edges.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  vtkDataArray* p = frame->GetPoints()->GetData();
  std::vector<double> ratios;
  ratios.reserve(edges.size());
  for (const auto& [i, j] : edges)
  {
    const double even = (1.0 - t) * Distance(a, i, j) + t * Distance(b, i, j);
    ratios.push_back(even > 0.0 ? Distance(p, i, j) / even : 1.0);
  }
  const size_t k = std::min(ratios.size() - 1,
    static_cast<size_t>(std::floor(std::clamp(q, 0.0, 1.0) * (ratios.size() - 1))));
  std::nth_element(ratios.begin(), ratios.begin() + k, ratios.end());
  return ratios[k];
}
