#include "vtkMIMeshCheckLandmarks.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshEdgeGraph.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMIMeshVectorMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <tuple>
#include <unordered_set>
#include <utility>

vtkStandardNewMacro(vtkMIMeshCheckLandmarks);

namespace
{
using vtkMIMeshVectorMath::Cross;
using vtkMIMeshVectorMath::Dot;
using vtkMIMeshVectorMath::Sub;
using vtkMIMeshVectorMath::Vec3;
using Triangle = std::array<vtkIdType, 3>;
using mimesh::Graph;
using mimesh::Search;

std::string Number(double x, const char* format = "%.3f")
{
  char text[32];
  std::snprintf(text, sizeof(text), format, x);
  return text;
}

// One input as the checks see it: positions, outward area-weighted vertex normals, the edge
// graph (compressed rows, with lengths) and the bounding-box diagonal.
struct Surface
{
  std::string Name; // "input k (FILE)"
  std::vector<Vec3> P;
  std::vector<Vec3> N;
  Graph Edges;                 // the mesh's edges
  Graph Coarse;                // empty, or the coarse graph of an input of many vertices (Coarsen)
  std::vector<vtkIdType> Node; // each vertex's node of Coarse
  double Near = 0.0;           // within this distance, Edges is searched too (Coarsen)
  double Diagonal = 1.0;
  double Area = 0.0;

  void Load(vtkPolyData* mesh, int k)
  {
    auto* source = vtkStringArray::SafeDownCast(
      mesh->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::SourceFile()));
    this->Name =
      "input " + std::to_string(k) +
      (source && source->GetNumberOfValues() > 0 ? " (" + source->GetValue(0) + ")" : "");
    const vtkIdType n = mesh->GetNumberOfPoints();
    this->P.resize(n);
    this->N.assign(n, { 0.0, 0.0, 0.0 });
    for (vtkIdType v = 0; v < n; ++v)
    {
      mesh->GetPoint(v, this->P[v].data());
    }
    double volume = 0.0;
    auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      it->GetCurrentCell(npts, pts);
      for (vtkIdType i = 1; i + 1 < npts; ++i) // a fan: the area-weighted normal of a polygon
      {
        const Vec3& a = this->P[pts[0]];
        const Vec3 c = Cross(Sub(this->P[pts[i]], a), Sub(this->P[pts[i + 1]], a));
        volume += Dot(a, c);
        this->Area += 0.5 * std::sqrt(Dot(c, c));
        for (vtkIdType j : { pts[0], pts[i], pts[i + 1] })
        {
          for (int d = 0; d < 3; ++d)
          {
            this->N[j][d] += c[d];
          }
        }
      }
    }
    const double outward = volume < 0.0 ? -1.0 : 1.0; // an inside-out input is not a mirror
    for (Vec3& normal : this->N)
    {
      const double length = std::sqrt(Dot(normal, normal));
      for (double& x : normal)
      {
        x = length > 0.0 ? outward * x / length : 0.0;
      }
    }
    this->Diagonal = mesh->GetLength(); // the bounding box's diagonal
    if (!(this->Diagonal > 0.0))
    {
      this->Diagonal = 1.0;
    }
  }

  // The edge graph, built for one input at a time (step 2) and released after its searches.
  void BuildEdges(vtkPolyData* mesh) { this->Edges = mimesh::EdgeGraph(mesh, this->P); }

  void ReleaseEdges()
  {
    this->Edges = Graph();
    this->Coarse = Graph();
    std::vector<vtkIdType>().swap(this->Node);
  }

  // Builds Coarse, a graph of about `nodes` nodes (see the class doc): the vertices `keep` and
  // the first vertex of every cube of side h = sqrt(Area / nodes) are seeds; each vertex
  // belongs to its nearest seed along the edges (one multi-source Dijkstra); two seeds whose
  // regions touch are joined by the shortest path seed - edge - seed across their border. A
  // path of this graph is a path of the mesh's, so its distances are never shorter; within
  // Near = 10 h of a source the mesh's edges are searched as well, where the detours through
  // the seeds would weigh most.
  void Coarsen(vtkIdType nodes, const std::vector<vtkIdType>& keep)
  {
    const vtkIdType n = static_cast<vtkIdType>(this->P.size());
    const double h = std::sqrt(this->Area / static_cast<double>(std::max<vtkIdType>(nodes, 1)));
    if (!(h > 0.0) || n == 0)
    {
      return;
    }
    Vec3 low = this->P[0];
    for (const Vec3& p : this->P)
    {
      for (int d = 0; d < 3; ++d)
      {
        low[d] = std::min(low[d], p[d]);
      }
    }
    std::vector<vtkIdType> label(n, -1), seeds;
    std::vector<double> distance(n, std::numeric_limits<double>::infinity());
    auto seed = [&](vtkIdType v)
    {
      if (label[v] < 0)
      {
        label[v] = static_cast<vtkIdType>(seeds.size());
        distance[v] = 0.0;
        seeds.push_back(v);
      }
    };
    for (vtkIdType v : keep)
    {
      seed(v);
    }
    std::unordered_set<std::uint64_t> cubes;
    cubes.reserve(2 * static_cast<size_t>(nodes));
    for (vtkIdType v = 0; v < n; ++v)
    {
      std::uint64_t key = 0;
      for (int d = 0; d < 3; ++d)
      {
        key = (key << 21) | (static_cast<std::uint64_t>((this->P[v][d] - low[d]) / h) & 0x1FFFFF);
      }
      if (cubes.insert(key).second)
      {
        seed(v);
      }
    }
    mimesh::VertexHeap front;
    front.Resize(n);
    for (vtkIdType v : seeds)
    {
      front.Lower(v, 0.0);
    }
    while (!front.Empty())
    {
      const auto [d, u] = front.Pop();
      for (vtkIdType i = this->Edges.Start[u]; i < this->Edges.Start[u + 1]; ++i)
      {
        const vtkIdType w = this->Edges.Next[i];
        if (d + this->Edges.Length[i] < distance[w])
        {
          distance[w] = d + this->Edges.Length[i];
          label[w] = label[u];
          front.Lower(w, distance[w]);
        }
      }
    }
    // The links between touching regions, as (B, Length) per region A: counted, placed (a
    // counting sort by A), then each region's few sorted by (B, Length); of each (A, B) the
    // shortest is kept.
    const vtkIdType S = static_cast<vtkIdType>(seeds.size());
    auto eachLink = [&](auto&& f)
    {
      for (vtkIdType u = 0; u < n; ++u)
      {
        for (vtkIdType i = this->Edges.Start[u]; i < this->Edges.Start[u + 1]; ++i)
        {
          const vtkIdType w = this->Edges.Next[i];
          if (label[u] >= 0 && label[w] >= 0 && label[u] != label[w])
          {
            f(label[u], label[w], distance[u] + this->Edges.Length[i] + distance[w]);
          }
        }
      }
    };
    std::vector<vtkIdType> first(S + 1, 0);
    eachLink([&](vtkIdType a, vtkIdType, double) { ++first[a + 1]; });
    for (vtkIdType a = 0; a < S; ++a)
    {
      first[a + 1] += first[a];
    }
    std::vector<std::pair<vtkIdType, double>> links(first[S]);
    {
      std::vector<vtkIdType> at(first.begin(), first.end() - 1);
      eachLink([&](vtkIdType a, vtkIdType b, double length) { links[at[a]++] = { b, length }; });
    }
    Graph& g = this->Coarse;
    g.Start.assign(S + 1, 0);
    for (vtkIdType a = 0; a < S; ++a)
    {
      std::sort(links.begin() + first[a], links.begin() + first[a + 1]);
      for (vtkIdType i = first[a]; i < first[a + 1]; ++i)
      {
        if (i == first[a] || links[i].first != links[i - 1].first)
        {
          g.Next.push_back(links[i].first);
          g.Length.push_back(links[i].second);
        }
      }
      g.Start[a + 1] = static_cast<vtkIdType>(g.Next.size());
    }
    this->Node.swap(label);
    this->Near = 10.0 * h;
  }

  // Surface distances (along the edges, divided by the diagonal) from vertex `source` to each
  // of `targets` into `out`; infinity for a target in another component. On a coarse graph,
  // its distances, or the edges' within Near of the source.
  void Distances(vtkIdType source, const vtkIdType* targets, size_t count, Search& fine,
    Search& coarse, std::vector<vtkIdType>& nodes, double* out) const
  {
    const double infinity = std::numeric_limits<double>::infinity();
    nodes.assign(targets, targets + count);
    std::fill(out, out + count, infinity);
    auto keep = [&](size_t i, double d) { out[i] = std::min(out[i], d / this->Diagonal); };
    if (!this->Coarse.Start.empty())
    {
      fine.Run(this->Edges, source, nodes, this->Near, keep);
      for (vtkIdType& t : nodes)
      {
        t = this->Node[t];
      }
      coarse.Run(this->Coarse, this->Node[source], nodes, infinity, keep);
      return;
    }
    fine.Run(this->Edges, source, nodes, infinity, keep);
  }
};

// The base mesh as the checks see it: K ids per base vertex, names, triangles, edges.
struct Base
{
  std::vector<std::vector<vtkIdType>> Ids; // [base vertex][input]
  std::vector<std::string> Names;
  std::vector<Triangle> Triangles;
  std::vector<std::pair<vtkIdType, vtkIdType>> Edges; // vtkMIMeshBaseTopology's numbering

  vtkIdType Size() const { return static_cast<vtkIdType>(this->Ids.size()); }
  std::string Name(vtkIdType v) const
  {
    return this->Names[v].empty() ? "base vertex " + std::to_string(v) : this->Names[v];
  }
};

// The sign of base triangle t on surface s with the corners' ids `id` (+1, -1), or 0 when the
// corner normals are not all on one side of the triangle's plane (no reliable sign).
int Orientation(const Surface& s, const std::array<vtkIdType, 3>& id)
{
  const Vec3 c = Cross(Sub(s.P[id[1]], s.P[id[0]]), Sub(s.P[id[2]], s.P[id[0]]));
  int sign = 0;
  for (vtkIdType v : id)
  {
    const double d = Dot(c, s.N[v]);
    const int corner = d > 0.0 ? 1 : (d < 0.0 ? -1 : 0);
    if (corner == 0 || (sign != 0 && corner != sign))
    {
      return 0;
    }
    sign = corner;
  }
  return sign;
}

// Step 1 on input k: the triangles of reliable sign on inputs 0 and k that agree, and those
// that are flipped, with ids `ids` (per base vertex, its id on input k).
std::pair<int, int> Vote(const Base& base, const std::vector<int>& reference, const Surface& s,
  const std::vector<vtkIdType>& ids, const std::vector<vtkIdType>& triangles)
{
  int agree = 0, flipped = 0;
  for (vtkIdType t : triangles)
  {
    const Triangle& tri = base.Triangles[t];
    const int sign =
      reference[t] == 0 ? 0 : Orientation(s, { ids[tri[0]], ids[tri[1]], ids[tri[2]] });
    agree += sign != 0 && sign == reference[t] ? 1 : 0;
    flipped += sign != 0 && sign != reference[t] ? 1 : 0;
  }
  return { agree, flipped };
}

// For a mirrored input: the pair of base vertices whose swap on input k turns the most
// flipped triangles back (the pair, and how many).
std::pair<std::pair<vtkIdType, vtkIdType>, int> BestSwap(
  const Base& base, const std::vector<int>& reference, const Surface& s, int k)
{
  std::vector<std::vector<vtkIdType>> around(base.Size());
  for (vtkIdType t = 0; t < static_cast<vtkIdType>(base.Triangles.size()); ++t)
  {
    for (vtkIdType v : base.Triangles[t])
    {
      around[v].push_back(t);
    }
  }
  std::vector<vtkIdType> ids(base.Size());
  for (vtkIdType v = 0; v < base.Size(); ++v)
  {
    ids[v] = base.Ids[v][k];
  }
  std::pair<std::pair<vtkIdType, vtkIdType>, int> best{ { -1, -1 }, 0 };
  for (vtkIdType a = 0; a < base.Size(); ++a)
  {
    for (vtkIdType b = a + 1; b < base.Size(); ++b)
    {
      std::vector<vtkIdType> triangles = around[a];
      triangles.insert(triangles.end(), around[b].begin(), around[b].end());
      std::sort(triangles.begin(), triangles.end());
      triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
      const auto before = Vote(base, reference, s, ids, triangles);
      std::swap(ids[a], ids[b]);
      const auto after = Vote(base, reference, s, ids, triangles);
      std::swap(ids[a], ids[b]);
      const int gain = before.second - after.second;
      if (gain > best.second)
      {
        best = { { a, b }, gain };
      }
    }
  }
  return best;
}

// Step 2: how far the star of base vertex a, put at the place (on input k) of base vertex x,
// is from a's star on input 0: the mean of |log(d_k / d_0)| over the edges from a to its
// neighbours (but x).
double StarCost(const std::vector<std::vector<std::vector<double>>>& g, int k,
  const std::vector<vtkIdType>& ring, vtkIdType a, vtkIdType x)
{
  double sum = 0.0;
  int n = 0;
  for (vtkIdType b : ring)
  {
    const vtkIdType at = b == x ? a : b; // a swap moves x's neighbour a to x's place
    const double dk = g[k][x][at], d0 = g[0][a][b];
    if (dk > 0.0 && d0 > 0.0 && std::isfinite(dk) && std::isfinite(d0))
    {
      sum += std::abs(std::log(dk / d0));
      ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

// Every base vertex's surface distances to all others, on every input: [input][from][to].
using Distances = std::vector<std::vector<std::vector<double>>>;

// Step 1: "" or why the first mirrored input is refused; the votes of every input.
std::string CheckOrientation(const Base& base, const std::vector<Surface>& surfaces,
  std::vector<int>& agreeing, std::vector<int>& flipped)
{
  std::vector<int> reference;
  std::vector<vtkIdType> all(base.Triangles.size());
  for (vtkIdType t = 0; t < static_cast<vtkIdType>(all.size()); ++t)
  {
    const Triangle& tri = base.Triangles[t];
    all[t] = t;
    reference.push_back(
      Orientation(surfaces[0], { base.Ids[tri[0]][0], base.Ids[tri[1]][0], base.Ids[tri[2]][0] }));
  }
  for (int k = 1; k < static_cast<int>(surfaces.size()); ++k)
  {
    std::vector<vtkIdType> ids(base.Size());
    for (vtkIdType v = 0; v < base.Size(); ++v)
    {
      ids[v] = base.Ids[v][k];
    }
    std::tie(agreeing[k], flipped[k]) = Vote(base, reference, surfaces[k], ids, all);
    // Fewer than a quarter of the triangles with a clear sign on both tell nothing.
    if (flipped[k] > agreeing[k] && 4 * (agreeing[k] + flipped[k]) >= static_cast<int>(all.size()))
    {
      // One pair whose swap makes the input agree again is named; a set mirrored as a whole
      // has none (its best single swap turns only a few triangles back).
      const auto swap = BestSwap(base, reference, surfaces[k], k);
      bool onePair = false;
      if (swap.second > 0)
      {
        std::swap(ids[swap.first.first], ids[swap.first.second]);
        const auto after = Vote(base, reference, surfaces[k], ids, all);
        onePair = after.first >= after.second;
      }
      return surfaces[k].Name + " is mirrored against " + surfaces[0].Name + ": " +
             std::to_string(flipped[k]) + " of the " + std::to_string(agreeing[k] + flipped[k]) +
             " base triangles whose sign is clear on both turn the other way " +
             (onePair ? "(swapping " + base.Name(swap.first.first) + " and " +
                          base.Name(swap.first.second) + " turns them back)"
                      : std::string("(left and right swapped?)"));
    }
  }
  return "";
}

// Step 2: "" or why the pair that gains most by an exchange, on the first input with one, is
// refused.
std::string CheckSwaps(const Base& base, const std::vector<Surface>& surfaces, const Distances& g,
  double factor, double minimum, vtkIdType placed)
{
  std::vector<std::vector<vtkIdType>> rings(base.Size());
  for (const auto& [a, b] : base.Edges)
  {
    rings[a].push_back(b);
    rings[b].push_back(a);
  }
  for (int k = 1; k < static_cast<int>(surfaces.size()); ++k)
  {
    // The star cost of base vertex a put at the place of base vertex x on input k.
    auto cost = [&](vtkIdType a, vtkIdType x) { return StarCost(g, k, rings[a], a, x); };
    double bestGain = 0.0;
    vtkIdType ba = -1, bb = -1;
    for (vtkIdType a = 0; a < std::min(placed, base.Size()); ++a)
    {
      for (vtkIdType b = a + 1; b < base.Size(); ++b)
      {
        const double before = cost(a, a) + cost(b, b);
        const double after = cost(a, b) + cost(b, a);
        if (before > minimum && before > factor * after && before - after > bestGain)
        {
          bestGain = before - after;
          ba = a;
          bb = b;
        }
      }
    }
    if (ba >= 0)
    {
      return base.Name(ba) + " and " + base.Name(bb) + " are swapped on " + surfaces[k].Name +
             ": each sits where the other is on " + surfaces[0].Name +
             " (swapped back, the surface distances to their neighbours agree " +
             Number((cost(ba, ba) + cost(bb, bb)) / (cost(ba, bb) + cost(bb, ba)), "%.1f") +
             " times better)";
    }
  }
  return "";
}

// A base edge far apart on input Far and Ratio times closer on input Close.
struct Stretch
{
  vtkIdType Edge;
  int Far;
  int Close;
  double Ratio;
};

// Step 3: the edges longer than `far` on one input and more than `factor` times shorter on
// another (the worst pair of inputs of each).
std::vector<Stretch> StretchedEdges(const Base& base, const Distances& g, double factor, double far)
{
  std::vector<Stretch> out;
  const int K = static_cast<int>(g.size());
  for (vtkIdType e = 0; e < static_cast<vtkIdType>(base.Edges.size()); ++e)
  {
    const auto [a, b] = base.Edges[e];
    Stretch worst{ e, -1, -1, 0.0 };
    for (int j = 0; j < K; ++j)
    {
      for (int i = 0; i < K; ++i)
      {
        const double dj = g[j][a][b], ratio = dj / std::max(g[i][a][b], 1e-300);
        if (i != j && dj > far && ratio > factor && ratio > worst.Ratio)
        {
          worst = { e, j, i, ratio };
        }
      }
    }
    if (worst.Far >= 0)
    {
      out.push_back(worst);
    }
  }
  return out;
}

// The base mesh's ids, names, triangles and edges: "" or what is missing.
// Step 4 for input k: the 90th percentile, over the pairs of base vertices, of max(r, 1/r),
// r the ratio of their distances on inputs k and 0, each divided by its input's mean; and the
// share of the pairs over `limit`.
std::pair<double, double> PairDistortion(const Distances& g, int k, double limit)
{
  const size_t V = g[0].size();
  double mean0 = 0.0, meank = 0.0;
  size_t n = 0;
  for (size_t a = 0; a < V; ++a)
  {
    for (size_t b = a + 1; b < V; ++b)
    {
      if (g[0][a][b] > 0.0 && g[k][a][b] > 0.0)
      {
        mean0 += g[0][a][b];
        meank += g[k][a][b];
        ++n;
      }
    }
  }
  std::vector<double> ratios;
  ratios.reserve(n);
  size_t over = 0;
  for (size_t a = 0; a < V; ++a)
  {
    for (size_t b = a + 1; b < V && n > 0; ++b)
    {
      if (g[0][a][b] > 0.0 && g[k][a][b] > 0.0)
      {
        const double r = (g[k][a][b] / meank) / (g[0][a][b] / mean0);
        ratios.push_back(std::max(r, 1.0 / r));
        over += ratios.back() > limit ? 1 : 0;
      }
    }
  }
  if (ratios.empty())
  {
    return { 1.0, 0.0 };
  }
  const size_t at = std::min(ratios.size() - 1, static_cast<size_t>(0.9 * ratios.size()));
  std::nth_element(ratios.begin(), ratios.begin() + at, ratios.end());
  return { ratios[at], double(over) / double(ratios.size()) };
}

std::string ReadBase(vtkPolyData* mesh, int K, Base& base)
{
  auto* ids = mesh->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex());
  if (!ids || ids->GetNumberOfComponents() != K)
  {
    return "the base mesh has no " + std::string(vtkMIMeshArrayNames::CorrespondingVertex()) +
           " array of " + std::to_string(K) + " components (one per connected input)";
  }
  auto* names = vtkStringArray::SafeDownCast(
    mesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::VertexName()));
  for (vtkIdType v = 0; v < ids->GetNumberOfTuples(); ++v)
  {
    std::vector<vtkIdType> tuple(K);
    for (int k = 0; k < K; ++k)
    {
      tuple[k] = static_cast<vtkIdType>(ids->GetComponent(v, k));
    }
    base.Ids.push_back(tuple);
    base.Names.push_back(names && v < names->GetNumberOfValues() ? names->GetValue(v) : "");
  }
  // The one topology every stage reads (vtkMIMeshBaseTopology): faces in the file's order,
  // edges as sorted pairs.
  std::string error;
  vtkMIMeshBaseTopology* topology = vtkMIMeshBaseTopology::Get(mesh, error);
  if (!topology)
  {
    return error;
  }
  for (vtkIdType f = 0; f < topology->GetNumberOfFaces(); ++f)
  {
    base.Triangles.push_back(topology->Face(f));
  }
  for (vtkIdType e = 0; e < topology->GetNumberOfEdges(); ++e)
  {
    base.Edges.push_back(topology->Edge(e));
  }
  return "";
}
}

vtkMIMeshCheckLandmarks::vtkMIMeshCheckLandmarks()
  : StretchFactor(5.0)
  , FarDistance(0.2)
  , SwapFactor(3.0)
  , MinimumSwapCost(0.5)
  , MinimumBaseVertices(12)
  , Source(nullptr)
{
  this->SetNumberOfInputPorts(2);
}

vtkMIMeshCheckLandmarks::~vtkMIMeshCheckLandmarks()
{
  this->SetSource(nullptr);
}

int vtkMIMeshCheckLandmarks::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  }
  return 1;
}

int vtkMIMeshCheckLandmarks::GetNumberOfAgreeingTriangles(int k) const
{
  return k >= 0 && k < static_cast<int>(this->Agreeing.size()) ? this->Agreeing[k] : 0;
}

double vtkMIMeshCheckLandmarks::GetSurfaceDistance(int k, vtkIdType a, vtkIdType b) const
{
  if (k < 0 || k >= static_cast<int>(this->Distance.size()) || a < 0 || b < 0 ||
      a >= static_cast<vtkIdType>(this->Distance[k].size()) ||
      b >= static_cast<vtkIdType>(this->Distance[k].size()))
  {
    return -1.0;
  }
  return this->Distance[k][a][b];
}

int vtkMIMeshCheckLandmarks::GetNumberOfFlippedTriangles(int k) const
{
  return k >= 0 && k < static_cast<int>(this->Flipped.size()) ? this->Flipped[k] : 0;
}

double vtkMIMeshCheckLandmarks::GetDistortion(int k) const
{
  return k >= 0 && k < static_cast<int>(this->Distortion.size()) ? this->Distortion[k] : 0.0;
}

int vtkMIMeshCheckLandmarks::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Warnings.clear();
  this->Agreeing.clear();
  this->Flipped.clear();
  this->Distance.clear();
  this->Distortion.clear();
  this->LastError.clear();
  const std::string prefix = this->Source && *this->Source ? std::string(this->Source) + ": " : "";
  auto fail = [&](const std::string& m)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, prefix + m); };
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return fail(badIds);
  }
  const int K = inputVector[1]->GetNumberOfInformationObjects();
  Base base;
  std::string error = mesh ? ReadBase(mesh, K, base) : "no base mesh";
  if (!error.empty())
  {
    return fail(error);
  }
  this->Agreeing.assign(K, 0);
  this->Flipped.assign(K, 0);
  if (base.Size() < this->MinimumBaseVertices)
  {
    output->ShallowCopy(mesh); // a coarse layout: too few base vertices to judge (see the header)
    return 1;
  }
  std::vector<Surface> surfaces(K);
  for (int k = 0; k < K; ++k)
  {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[1], k);
    surfaces[k].Load(input, k);
    for (vtkIdType v = 0; v < base.Size(); ++v)
    {
      if (base.Ids[v][k] < 0 || base.Ids[v][k] >= static_cast<vtkIdType>(surfaces[k].P.size()))
      {
        return fail(base.Name(v) + ": id " + std::to_string(base.Ids[v][k]) + " on " +
                    surfaces[k].Name + " is out of range");
      }
    }
  }

  // 1. Orientation against input 0.
  if (!(error = CheckOrientation(base, surfaces, this->Agreeing, this->Flipped)).empty())
  {
    return fail(error);
  }
  this->UpdateProgress(0.1);

  // 2. Swapped pairs, from every base vertex's surface distances to all others on every input.
  // The distances are symmetric, so the search from base vertex v only looks for the ones
  // after it; the searches run in parallel, and so do the inputs (each builds its graphs, then
  // frees them) unless an observer watches this filter's progress (its callback then runs on
  // this thread, input by input).
  Distances& g = this->Distance; // kept for GetSurfaceDistance
  g.assign(K, {});
  const vtkIdType V = base.Size();
  auto distancesOn = [&](int k)
  {
    std::vector<vtkIdType> targets(V);
    for (vtkIdType v = 0; v < V; ++v)
    {
      targets[v] = base.Ids[v][k];
    }
    g[k].assign(V, std::vector<double>(V, 0.0));
    surfaces[k].BuildEdges(vtkPolyData::GetData(inputVector[1], k));
    if (static_cast<vtkIdType>(surfaces[k].P.size()) > this->MaximumGraphVertices)
    {
      surfaces[k].Coarsen(this->MaximumGraphVertices, targets);
    }
    struct Buffers
    {
      Search Fine, Coarse;
      std::vector<vtkIdType> Nodes;
    };
    vtkSMPThreadLocal<Buffers> buffers;
    vtkSMPTools::For(0, V, 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        Buffers& b = buffers.Local();
        for (vtkIdType v = begin; v < end; ++v)
        {
          surfaces[k].Distances(targets[v], targets.data() + v + 1, V - v - 1, b.Fine, b.Coarse,
            b.Nodes, g[k][v].data() + v + 1);
        }
      });
    for (vtkIdType v = 0; v < V; ++v)
    {
      for (vtkIdType w = v + 1; w < V; ++w)
      {
        g[k][w][v] = g[k][v][w];
      }
    }
    surfaces[k].ReleaseEdges();
  };
  if (K > 1 && !this->HasObserver(vtkCommand::ProgressEvent))
  {
    vtkSMPTools::For(0, K, 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          distancesOn(static_cast<int>(k));
        }
      });
    this->UpdateProgress(0.9);
  }
  else
  {
    for (int k = 0; k < K && !this->GetAbortExecute(); ++k)
    {
      distancesOn(k);
      this->UpdateProgress(0.1 + 0.8 * (k + 1) / K);
    }
  }
  if (this->GetAbortExecute())
  {
    output->Initialize();
    return 1;
  }
  if (!(error = CheckSwaps(base, surfaces, g, this->SwapFactor, this->MinimumSwapCost,
          this->PlacedVertices < 0 ? base.Size() : this->PlacedVertices))
         .empty())
  {
    return fail(error);
  }

  // 3. Base edges far apart on one input and close on another.
  for (const Stretch& stretch : StretchedEdges(base, g, this->StretchFactor, this->FarDistance))
  {
    const auto [a, b] = base.Edges[stretch.Edge];
    const std::string text =
      "base edge " + base.Name(a) + " - " + base.Name(b) + ": its corners are " +
      Number(g[stretch.Far][a][b]) + " of the diagonal apart on " + surfaces[stretch.Far].Name +
      " but " + Number(g[stretch.Close][a][b]) + " on " + surfaces[stretch.Close].Name + " (" +
      Number(stretch.Ratio, "%.1f") + " times)";
    if (stretch.Ratio >= 2.0 * this->StretchFactor &&
        g[stretch.Far][a][b] >= 2.0 * this->FarDistance)
    {
      return fail(text + ": is one of them on another part (limb) there?");
    }
    this->Warnings.push_back(prefix + text);
  }

  // 4. The distances between all base vertices, input k against input 0.
  this->Distortion.assign(K, 0.0);
  for (int k = 1; k < K; ++k)
  {
    const auto [ratio, over] = PairDistortion(g, k, this->MaximumDistortion);
    this->Distortion[k] = ratio;
    if (ratio > this->MaximumDistortion)
    {
      const std::string text =
        "the base vertices' surface distances on " + surfaces[k].Name + " differ from those on " +
        surfaces[0].Name + " by more than " + Number(this->MaximumDistortion, "%.1f") +
        " times for " + Number(100.0 * over, "%.0f") +
        "% of the pairs (each divided by its input's mean; " + "90th percentile " +
        Number(ratio, "%.2f") + " times): they do not correspond as a whole";
      if (this->RefuseDistortion)
      {
        return fail(text + "; give landmarks instead (mimesh landmarks suggests the tips)");
      }
      this->Warnings.push_back(prefix + text);
    }
  }
  for (const std::string& warning : this->Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  output->ShallowCopy(mesh);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMIMeshCheckLandmarks::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StretchFactor: " << this->StretchFactor << "\n";
  os << indent << "FarDistance: " << this->FarDistance << "\n";
  os << indent << "SwapFactor: " << this->SwapFactor << "\n";
  os << indent << "MinimumSwapCost: " << this->MinimumSwapCost << "\n";
  os << indent << "PlacedVertices: " << this->PlacedVertices << "\n";
  os << indent << "MaximumGraphVertices: " << this->MaximumGraphVertices << "\n";
  os << indent << "MinimumBaseVertices: " << this->MinimumBaseVertices << "\n";
  os << indent << "MaximumDistortion: " << this->MaximumDistortion << "\n";
  os << indent << "RefuseDistortion: " << this->RefuseDistortion << "\n";
  os << indent << "Source: " << (this->Source ? this->Source : "(none)") << "\n";
}
