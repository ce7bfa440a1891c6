#include "vtkMIMeshDetails.h"

#include "vtkDoubleArray.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <algorithm>

vtkStandardNewMacro(vtkMIMeshDetails);

vtkSmartPointer<vtkDoubleArray> vtkMIMeshDetails::Compute(vtkMIMeshHierarchy* hierarchy, int k)
{
  vtkDoubleArray* positions = hierarchy ? hierarchy->GetPositions(k) : nullptr;
  if (!positions)
  {
    return nullptr;
  }
  const vtkIdType n = hierarchy->GetNumberOfVertices();
  auto details = vtkSmartPointer<vtkDoubleArray>::New();
  details->SetNumberOfComponents(3);
  details->SetNumberOfTuples(n);
  const double* p = positions->GetPointer(0);
  double* d = details->GetPointer(0);
  vtkSMPTools::For(0, n,
    [hierarchy, p, d](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        vtkIdType parents[2];
        hierarchy->GetVertexParents(v, parents);
        for (int j = 0; j < 3; ++j)
        {
          // eq. (5): D = p - 1/2 (p_s + p_e); a base vertex keeps its position.
          d[3 * v + j] = parents[0] < 0
                           ? p[3 * v + j]
                           : p[3 * v + j] - 0.5 * (p[3 * parents[0] + j] + p[3 * parents[1] + j]);
        }
      }
    });
  return details;
}

vtkSmartPointer<vtkDoubleArray> vtkMIMeshDetails::Reconstruct(
  vtkMIMeshHierarchy* hierarchy, vtkDoubleArray* details)
{
  if (!hierarchy || !details || details->GetNumberOfComponents() != 3 ||
      details->GetNumberOfTuples() != hierarchy->GetNumberOfVertices())
  {
    return nullptr;
  }
  auto positions = vtkSmartPointer<vtkDoubleArray>::New();
  positions->DeepCopy(details); // the base vertices' positions, the others' details
  vtkMIMeshDetails::Propagate(vtkMIMeshDetails::MakeRefinement(hierarchy), 3,
    positions->GetPointer(0), details->GetPointer(0));
  return positions;
}

vtkMIMeshDetails::Refinement vtkMIMeshDetails::MakeRefinement(
  vtkMIMeshHierarchy* hierarchy, const std::vector<vtkIdType>& vertices)
{
  Refinement r;
  const bool all = vertices.empty();
  const vtkIdType n =
    all ? hierarchy->GetNumberOfVertices() : static_cast<vtkIdType>(vertices.size());
  // The set's number of each hierarchy vertex in it.
  std::vector<vtkIdType> local;
  if (!all)
  {
    local.assign(hierarchy->GetNumberOfVertices(), -1);
    for (vtkIdType i = 0; i < n; ++i)
    {
      local[vertices[i]] = i;
    }
  }
  r.Parents.resize(n);
  std::vector<vtkIdType> perLevel;
  std::vector<int> level(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType v = all ? i : vertices[i];
    vtkIdType parents[2];
    hierarchy->GetVertexParents(v, parents);
    for (int j = 0; j < 2; ++j)
    {
      r.Parents[i][j] = parents[j] < 0 || all ? parents[j] : local[parents[j]];
    }
    level[i] = hierarchy->GetVertexLevel(v);
    if (parents[0] >= 0)
    {
      perLevel.resize(std::max<size_t>(perLevel.size(), level[i]), 0);
      ++perLevel[level[i] - 1];
    }
  }
  // A counting sort by level: each level's vertices in the set's order.
  r.LevelStart.assign(perLevel.size() + 1, 0);
  for (size_t l = 0; l < perLevel.size(); ++l)
  {
    r.LevelStart[l + 1] = r.LevelStart[l] + perLevel[l];
  }
  r.Order.resize(r.LevelStart.back());
  std::vector<vtkIdType> fill(r.LevelStart.begin(), r.LevelStart.end() - 1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (r.Parents[i][0] >= 0)
    {
      r.Order[fill[level[i] - 1]++] = i;
    }
  }
  return r;
}

void vtkMIMeshDetails::Propagate(
  const Refinement& refinement, int components, double* values, const double* add)
{
  const vtkIdType* order = refinement.Order.data();
  const auto* parents = refinement.Parents.data();
  for (size_t l = 0; l + 1 < refinement.LevelStart.size(); ++l)
  {
    // One level's vertices depend on coarser ones only.
    vtkSMPTools::For(refinement.LevelStart[l], refinement.LevelStart[l + 1],
      [=](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType i = first; i < last; ++i)
        {
          const vtkIdType v = order[i];
          const double* s = values + components * parents[v][0];
          const double* e = values + components * parents[v][1];
          double* out = values + components * v;
          for (int j = 0; j < components; ++j)
          {
            out[j] = 0.5 * (s[j] + e[j]) + (add ? add[components * v + j] : 0.0);
          }
        }
      });
  }
}
