#include "vtkMIMeshEdgeGraph.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>

namespace mimesh
{
Graph EdgeGraph(vtkPolyData* mesh, const std::vector<std::array<double, 3>>& P)
{
  // Each polygon edge once per direction, counted per vertex first (compressed rows).
  const vtkIdType n = static_cast<vtkIdType>(P.size());
  std::vector<vtkIdType> count(n + 1, 0);
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      ++count[pts[i] + 1];
      ++count[pts[(i + 1) % npts] + 1];
    }
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    count[v + 1] += count[v];
  }
  std::vector<vtkIdType> adjacent(count[n]);
  {
    std::vector<vtkIdType> at(count.begin(), count.end() - 1);
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      it->GetCurrentCell(npts, pts);
      for (vtkIdType i = 0; i < npts; ++i)
      {
        adjacent[at[pts[i]]++] = pts[(i + 1) % npts];
        adjacent[at[pts[(i + 1) % npts]]++] = pts[i];
      }
    }
  }
  Graph g;
  g.Start.assign(1, 0);
  g.Next.reserve(count[n] / 2 + n);
  g.Length.reserve(count[n] / 2 + n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    const auto first = adjacent.begin() + count[v], last = adjacent.begin() + count[v + 1];
    std::sort(first, last);
    const auto end = std::unique(first, last);
    for (auto w = first; w != end; ++w)
    {
      const double d[3] = { P[*w][0] - P[v][0], P[*w][1] - P[v][1], P[*w][2] - P[v][2] };
      g.Next.push_back(*w);
      g.Length.push_back(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
    }
    g.Start.push_back(static_cast<vtkIdType>(g.Next.size()));
  }
  return g;
}
}
