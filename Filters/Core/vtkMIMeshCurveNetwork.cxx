#include "vtkMIMeshCurveNetwork.h"

#include "vtkMIMeshBaseTopology.h"

#include <algorithm>
#include <chrono>
#include <numeric>

namespace mimesh
{
namespace partition
{
namespace
{
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Union-find: the root of x's set, with path compression.
vtkIdType Root(std::vector<vtkIdType>& parent, vtkIdType x)
{
  return parent[x] == x ? x : parent[x] = Root(parent, parent[x]);
}

// The first mesh vertex after corner a on the curve of base edge (a, neighbour), -1 while
// that curve is not traced.
vtkIdType FirstStep(const CutMesh& mesh, const vtkMIMeshBaseTopology* base, const CurveEnds& ends,
  const std::vector<char>& traced, vtkIdType a, vtkIdType neighbour)
{
  const vtkIdType ce = base->FindEdge(a, neighbour);
  if (ce < 0 || !traced[ce])
  {
    return -1;
  }
  const auto& c = mesh.Curves[ce];
  return c.front() == ends.CornerOf[a] ? c[1] : c[c.size() - 2];
}

// Traces segment i of base edge e's curve (between waypoints i and i + 1), in its corners'
// sectors when it starts or ends at one.
bool TraceEdgeSegment(CurveTracer& tracer, const CutMesh& mesh, const vtkMIMeshBaseTopology* base,
  const CurveEnds& ends, const std::vector<char>& traced, const TraceSettings& settings,
  vtkIdType e, size_t i, Marks& sourceFaces, Marks& targetFaces, std::vector<PathPoint>& path,
  bool& repaired)
{
  const auto& w = ends.Waypoints[e];
  SearchRequest r;
  r.Source = w[i];
  r.Target = w[i + 1];
  r.Block = settings.Construct;
  r.HeuristicWeight = settings.CoarseHeuristicWeight;
  r.Reserved = settings.Construct ? &ends.Reserved : nullptr;
  if (settings.Construct && i == 0)
  {
    SectorFaces(mesh, base, ends, traced, e, base->Edge(e).first, sourceFaces);
    r.SourceFaces = &sourceFaces.Values();
  }
  if (settings.Construct && i + 2 == w.size())
  {
    SectorFaces(mesh, base, ends, traced, e, base->Edge(e).second, targetFaces);
    r.TargetFaces = &targetFaces.Values();
  }
  return TraceSegment(tracer, r, settings.Refine, path, repaired);
}
} // namespace

//------------------------------------------------------------------------------
std::vector<vtkIdType> OrderEdges(const CutMesh& mesh, const vtkMIMeshBaseTopology* base,
  const CurveEnds& ends, bool spanningTreeFirst)
{
  const vtkIdType ne = base->GetNumberOfEdges();
  std::vector<double> estimate(ne, 0.0);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const auto& w = ends.Waypoints[e];
    for (size_t i = 1; i < w.size(); ++i)
    {
      estimate[e] += Distance(mesh.P[w[i - 1]], mesh.P[w[i]]);
    }
  }
  std::vector<vtkIdType> byLength(ne);
  std::iota(byLength.begin(), byLength.end(), vtkIdType(0));
  std::stable_sort(byLength.begin(), byLength.end(),
    [&](vtkIdType a, vtkIdType b) { return estimate[a] < estimate[b]; });
  if (!spanningTreeFirst)
  {
    return byLength;
  }
  std::vector<vtkIdType> order;
  std::vector<vtkIdType> parent(base->GetNumberOfVertices());
  std::iota(parent.begin(), parent.end(), vtkIdType(0));
  std::vector<char> inTree(ne, 0);
  for (vtkIdType e : byLength)
  {
    const vtkIdType a = Root(parent, base->Edge(e).first), b = Root(parent, base->Edge(e).second);
    if (a != b)
    {
      parent[a] = b;
      inTree[e] = 1;
      order.push_back(e);
    }
  }
  for (vtkIdType e : byLength)
  {
    if (!inTree[e])
    {
      order.push_back(e);
    }
  }
  return order;
}

//------------------------------------------------------------------------------
void SectorFaces(const CutMesh& mesh, const vtkMIMeshBaseTopology* base, const CurveEnds& ends,
  const std::vector<char>& traced, vtkIdType e, vtkIdType a, Marks& allowed)
{
  allowed.Reset(mesh.T.size());
  const auto& ring = base->Ring(a);
  const vtkIdType other = base->Edge(e).first == a ? base->Edge(e).second : base->Edge(e).first;
  const auto j = std::find(ring.begin(), ring.end(), other) - ring.begin();
  const auto d = static_cast<std::ptrdiff_t>(ring.size());
  vtkIdType prev = -1, next = -1;
  int tracedCount = 0;
  for (std::ptrdiff_t s = 1; s < d; ++s)
  {
    if (prev < 0)
    {
      prev = FirstStep(mesh, base, ends, traced, a, ring[(j - s + d) % d]);
    }
    if (next < 0)
    {
      next = FirstStep(mesh, base, ends, traced, a, ring[(j + s) % d]);
    }
  }
  for (vtkIdType nbr : ring)
  {
    tracedCount += FirstStep(mesh, base, ends, traced, a, nbr) >= 0 ? 1 : 0;
  }
  const auto faces = mesh.Ring(ends.CornerOf[a], tracedCount >= 2 ? prev : -1);
  for (const auto& f : faces)
  {
    allowed.Mark(f[0]);
    if (tracedCount >= 2 && f[2] == next)
    {
      break;
    }
  }
}

//------------------------------------------------------------------------------
TraceOutcome TraceCurves(CutMesh& mesh, const vtkMIMeshBaseTopology* base, const CurveEnds& ends,
  const std::vector<vtkIdType>& order, const TraceSettings& settings,
  const std::function<bool(double, vtkIdType)>& progress)
{
  TraceOutcome outcome;
  const vtkIdType ne = base->GetNumberOfEdges();
  mesh.Curves.assign(ne, {});
  std::vector<char> traced(ne, 0);
  // Steiner points are spread by length: an edge longer than the mean gets more of them.
  CurveTracer tracer(mesh, settings.Refine.MeanEdge);
  Marks sourceFaces, targetFaces; // the corners' sectors, kept from one curve to the next
  const auto traceStart = Clock::now();
  for (vtkIdType e : order)
  {
    std::vector<vtkIdType> curve;
    bool ok = true;
    const auto& w = ends.Waypoints[e];
    for (size_t i = 0; i + 1 < w.size() && ok; ++i)
    {
      std::vector<PathPoint> path;
      bool repaired = false;
      ok = TraceEdgeSegment(
        tracer, mesh, base, ends, traced, settings, e, i, sourceFaces, targetFaces, path, repaired);
      if (!ok)
      {
        break;
      }
      if (repaired)
      {
        outcome.Repaired.push_back(e);
      }
      const auto cutStart = Clock::now();
      auto verts = mesh.CutPath(path, outcome.CutFailures);
      outcome.CutSeconds += SecondsSince(cutStart);
      curve.insert(curve.end(), verts.begin() + (curve.empty() ? 0 : 1), verts.end());
      mesh.MarkCurve(e, verts);
    }
    if (!ok)
    {
      outcome.Failed.push_back(e);
      continue;
    }
    // A mid-point counts once.
    for (vtkIdType v : curve)
    {
      auto& c = mesh.VertexCurves[v];
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
    }
    mesh.Curves[e] = curve;
    traced[e] = 1;
    if (progress(0.9 * double(std::count(traced.begin(), traced.end(), 1)) / double(ne), e))
    {
      outcome.Aborted = true;
      return outcome;
    }
  }
  outcome.TraceSeconds = SecondsSince(traceStart) - outcome.CutSeconds;
  return outcome;
}

//------------------------------------------------------------------------------
double CurveLength(const CutMesh& mesh, vtkIdType e)
{
  double length = 0.0;
  const auto& seq = mesh.Curves[e];
  for (size_t i = 1; i < seq.size(); ++i)
  {
    length += Distance(mesh.P[seq[i - 1]], mesh.P[seq[i]]);
  }
  return length;
}

std::vector<double> CurveLengths(const CutMesh& mesh)
{
  std::vector<double> lengths(mesh.Curves.size(), 0.0);
  for (size_t e = 0; e < mesh.Curves.size(); ++e)
  {
    lengths[e] = CurveLength(mesh, static_cast<vtkIdType>(e));
  }
  return lengths;
}
} // namespace partition
} // namespace mimesh
