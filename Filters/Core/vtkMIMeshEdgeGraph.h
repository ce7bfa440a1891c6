/**
 * A mesh's edge graph and Dijkstra's search on it, shared by the checks and suggestions of
 * landmarks (vtkMIMeshCheckLandmarks, vtkMIMeshSuggestLandmarks). Private to
 * MIMesh::FiltersCore, namespace mimesh.
 *
 * Distances along the edges are longer than the surface's geodesics (by a few percent on
 * well-shaped meshes): both users compare such distances with each other, never with exact
 * geodesics.
 */
#ifndef vtkMIMeshEdgeGraph_h
#define vtkMIMeshEdgeGraph_h

#include "vtkType.h"

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

class vtkPolyData;

namespace mimesh
{
/// A graph in compressed rows: the neighbours of v are Next[Start[v] .. Start[v + 1]), at
/// distances Length.
struct Graph
{
  std::vector<vtkIdType> Start;
  std::vector<vtkIdType> Next;
  std::vector<double> Length;

  vtkIdType Size() const { return static_cast<vtkIdType>(this->Start.size()) - 1; }
};

/// The edge graph of `mesh`'s polygons with the positions P (one per point): each edge once
/// per direction, a vertex's neighbours in increasing order, lengths Euclidean.
Graph EdgeGraph(vtkPolyData* mesh, const std::vector<std::array<double, 3>>& P);

/// One thread's buffers for searches: kept between searches, so that a search costs what it
/// visits, not the size of the graph.
struct Search
{
  std::vector<double> Distance; // infinity where not reached
  std::vector<vtkIdType> Reached;
  std::vector<vtkIdType> Wanted; // > 0 at a target not reached yet
  std::vector<std::pair<double, vtkIdType>> Front;

  /// Dijkstra's search on g from `source`, stopped when every target is reached or the front
  /// is beyond `radius`; calls found(i, d) for each target i reached within the radius.
  template <typename Found>
  void Run(const Graph& g, vtkIdType source, const std::vector<vtkIdType>& targets, double radius,
    Found&& found)
  {
    this->Prepare(g);
    size_t left = 0;
    for (vtkIdType t : targets)
    {
      left += this->Wanted[t]++ ? 0 : 1;
    }
    this->Grow(g, { source }, radius, true, left);
    for (size_t i = 0; i < targets.size(); ++i)
    {
      if (this->Distance[targets[i]] <= radius)
      {
        found(i, this->Distance[targets[i]]);
      }
      this->Wanted[targets[i]] = 0;
    }
    this->Reset();
  }

  /// The distance of every vertex of g from the nearest of `sources` (infinity where not
  /// reached).
  std::vector<double> All(const Graph& g, const std::vector<vtkIdType>& sources)
  {
    this->Prepare(g);
    this->Grow(g, sources, std::numeric_limits<double>::infinity(), false, 0);
    std::vector<double> all = this->Distance;
    this->Reset();
    return all;
  }

private:
  void Prepare(const Graph& g)
  {
    const size_t n = static_cast<size_t>(g.Size());
    if (this->Distance.size() != n)
    {
      this->Distance.assign(n, std::numeric_limits<double>::infinity());
      this->Wanted.assign(n, 0);
    }
  }

  // The search itself: until the front is beyond `radius` or, `untilReached`, the `left`
  // wanted vertices are reached.
  void Grow(const Graph& g, const std::vector<vtkIdType>& sources, double radius, bool untilReached,
    size_t left)
  {
    using Item = std::pair<double, vtkIdType>;
    const auto later = std::greater<Item>();
    this->Front.clear();
    for (vtkIdType source : sources)
    {
      if (this->Distance[source] > 0.0)
      {
        this->Distance[source] = 0.0;
        this->Reached.push_back(source);
        this->Front.push_back({ 0.0, source });
      }
    }
    std::make_heap(this->Front.begin(), this->Front.end(), later);
    while (!this->Front.empty() && (!untilReached || left > 0))
    {
      std::pop_heap(this->Front.begin(), this->Front.end(), later);
      const auto [d, u] = this->Front.back();
      this->Front.pop_back();
      if (d > radius)
      {
        break;
      }
      if (d > this->Distance[u])
      {
        continue;
      }
      if (this->Wanted[u] > 0)
      {
        this->Wanted[u] = 0;
        --left;
      }
      for (vtkIdType i = g.Start[u]; i < g.Start[u + 1]; ++i)
      {
        const vtkIdType w = g.Next[i];
        const double dw = d + g.Length[i];
        if (dw < this->Distance[w])
        {
          if (this->Distance[w] == std::numeric_limits<double>::infinity())
          {
            this->Reached.push_back(w);
          }
          this->Distance[w] = dw;
          this->Front.push_back({ dw, w });
          std::push_heap(this->Front.begin(), this->Front.end(), later);
        }
      }
    }
  }

  void Reset()
  {
    for (vtkIdType v : this->Reached)
    {
      this->Distance[v] = std::numeric_limits<double>::infinity();
    }
    this->Reached.clear();
  }
};
}

#endif
