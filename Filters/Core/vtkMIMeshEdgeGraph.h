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

/// A 4-ary min-heap of vertices keyed by (distance, id), each vertex's place kept so that a
/// shorter distance moves it up in place instead of adding a stale entry. The keys compare as
/// pairs (distance, id) do, so a search pops its vertices in the order a heap of such pairs
/// with stale entries skipped would: the same distances, and the same ties.
class VertexHeap
{
public:
  /// Room for vertices 0 .. n - 1 (the heap empty).
  void Resize(size_t n)
  {
    this->Heap.clear();
    this->Place.assign(n, -1);
  }
  size_t Capacity() const { return this->Place.size(); }
  bool Empty() const { return this->Heap.empty(); }
  /// Inserts v with `key`, or moves it up to its new, smaller key.
  void Lower(vtkIdType v, double key)
  {
    vtkIdType i = this->Place[v];
    if (i < 0)
    {
      i = static_cast<vtkIdType>(this->Heap.size());
      this->Heap.push_back({ key, v });
    }
    const Entry e{ key, v };
    while (i > 0)
    {
      const vtkIdType up = (i - 1) / Arity;
      if (!Less(e, this->Heap[up]))
      {
        break;
      }
      this->Heap[i] = this->Heap[up];
      this->Place[this->Heap[i].Id] = i;
      i = up;
    }
    this->Heap[i] = e;
    this->Place[v] = i;
  }
  /// Removes the vertex of the smallest key: (key, vertex).
  std::pair<double, vtkIdType> Pop()
  {
    const Entry top = this->Heap.front();
    this->Place[top.Id] = -1;
    const Entry last = this->Heap.back();
    this->Heap.pop_back();
    const vtkIdType n = static_cast<vtkIdType>(this->Heap.size());
    if (n > 0)
    {
      vtkIdType i = 0;
      for (;;)
      {
        const vtkIdType first = Arity * i + 1;
        if (first >= n)
        {
          break;
        }
        vtkIdType child = first;
        for (vtkIdType c = first + 1; c < std::min(n, first + Arity); ++c)
        {
          child = Less(this->Heap[c], this->Heap[child]) ? c : child;
        }
        if (!Less(this->Heap[child], last))
        {
          break;
        }
        this->Heap[i] = this->Heap[child];
        this->Place[this->Heap[i].Id] = i;
        i = child;
      }
      this->Heap[i] = last;
      this->Place[last.Id] = i;
    }
    return { top.Key, top.Id };
  }
  /// Empties the heap (in the time of what it holds).
  void Clear()
  {
    for (const Entry& e : this->Heap)
    {
      this->Place[e.Id] = -1;
    }
    this->Heap.clear();
  }

private:
  struct Entry
  {
    double Key;
    vtkIdType Id;
  };
  static constexpr vtkIdType Arity = 4; // children per node: fewer levels to sift through
  static bool Less(const Entry& a, const Entry& b)
  {
    return a.Key < b.Key || (!(b.Key < a.Key) && a.Id < b.Id);
  }
  std::vector<Entry> Heap;
  std::vector<vtkIdType> Place; // -1: not in the heap
};

/// One thread's buffers for searches: kept between searches, so that a search costs what it
/// visits, not the size of the graph.
struct Search
{
  std::vector<double> Distance; // infinity where not reached
  std::vector<vtkIdType> Reached;
  std::vector<vtkIdType> Wanted; // > 0 at a target not reached yet
  VertexHeap Front;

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
      this->Front.Resize(n);
    }
  }

  // The search itself: until the front is beyond `radius` or, `untilReached`, the `left`
  // wanted vertices are reached.
  void Grow(const Graph& g, const std::vector<vtkIdType>& sources, double radius, bool untilReached,
    size_t left)
  {
    for (vtkIdType source : sources)
    {
      if (this->Distance[source] > 0.0)
      {
        this->Distance[source] = 0.0;
        this->Reached.push_back(source);
        this->Front.Lower(source, 0.0);
      }
    }
    while (!this->Front.Empty() && (!untilReached || left > 0))
    {
      const auto [d, u] = this->Front.Pop();
      if (d > radius)
      {
        break;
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
          this->Front.Lower(w, dw);
        }
      }
    }
    this->Front.Clear();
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
