#include "vtkMIMeshLevelCut.h"

#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshSurfaceWalk.h"

#include <algorithm>
#include <utility>

void vtkMIMeshLevelCut::Build(vtkMIMeshHierarchy* h, int level, bool coarser)
{
  std::vector<vtkIdType> faceOf;
  h->GetConformingFaces(level, this->Triangles, faceOf);
  this->BaseFace.resize(faceOf.size());
  for (size_t t = 0; t < faceOf.size(); ++t)
  {
    this->BaseFace[t] = h->GetFaceBaseFace(faceOf[t]);
  }
  const vtkIdType V = h->GetNumberOfVertices();
  vtkMIMeshSurfaceWalk::PointTriangles(this->Triangles, V, this->Start, this->Incident);
  this->Movable.clear();
  this->Rings.clear();
  for (vtkIdType v = 0; v < V; ++v)
  {
    std::vector<vtkIdType> ring;
    const int made = h->GetVertexLevel(v);
    if ((made == level || (coarser && made < level)) &&
        h->GetVertexBaseKind(v) != vtkMIMeshHierarchy::ON_BASE_VERTEX && this->Ring(v, ring))
    {
      this->Movable.push_back(v);
      this->Rings.push_back(std::move(ring));
    }
  }
  this->Colour(h);
}

bool vtkMIMeshLevelCut::Ring(vtkIdType v, std::vector<vtkIdType>& ring) const
{
  const vtkIdType n = this->Start[v + 1] - this->Start[v];
  if (n < 3)
  {
    return false;
  }
  std::vector<std::pair<vtkIdType, vtkIdType>> next; // (a, b) for triangle (v, a, b)
  for (vtkIdType i = this->Start[v]; i < this->Start[v + 1]; ++i)
  {
    const auto& t = this->Triangles[this->Incident[i]];
    const int c = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    next.emplace_back(t[(c + 1) % 3], t[(c + 2) % 3]);
  }
  ring.assign(1, next[0].first);
  while (static_cast<vtkIdType>(ring.size()) <= n)
  {
    auto it = std::find_if(next.begin(), next.end(),
      [&ring](const std::pair<vtkIdType, vtkIdType>& e) { return e.first == ring.back(); });
    if (it == next.end())
    {
      return false;
    }
    if (it->second == ring.front())
    {
      return static_cast<vtkIdType>(ring.size()) == n;
    }
    ring.push_back(it->second);
  }
  return false;
}

// Greedy colouring of the movable vertices: no two of a colour share a triangle.
void vtkMIMeshLevelCut::Colour(vtkMIMeshHierarchy* h)
{
  std::vector<int> colour(h->GetNumberOfVertices(), -1);
  this->Colours.clear();
  for (size_t i = 0; i < this->Movable.size(); ++i)
  {
    std::vector<char> used(this->Colours.size() + 1, 0);
    for (vtkIdType w : this->Rings[i])
    {
      if (colour[w] >= 0)
      {
        used[colour[w]] = 1;
      }
    }
    const int c = static_cast<int>(std::find(used.begin(), used.end(), 0) - used.begin());
    if (c == static_cast<int>(this->Colours.size()))
    {
      this->Colours.emplace_back();
    }
    colour[this->Movable[i]] = c;
    this->Colours[c].push_back(static_cast<vtkIdType>(i));
  }
}
