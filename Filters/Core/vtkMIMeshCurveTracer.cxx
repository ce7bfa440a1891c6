#include "vtkMIMeshCurveTracer.h"

#include "vtkMIMeshCurveStraightener.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace mimesh
{
namespace partition
{
//------------------------------------------------------------------------------
CurveTracer::CurveTracer(const CutMesh& mesh, double spacing)
  : Mesh(mesh)
  , Spacing(spacing)
{
}

//------------------------------------------------------------------------------
inline void CurveTracer::Reset()
{
  const CutMesh& m = this->Mesh;
  if (++this->Stamp == 0)
  {
    // The stamps wrapped around: forget them all (once in 2^32 searches).
    std::fill(this->VertexStamp.begin(), this->VertexStamp.end(), 0u);
    for (FaceCache& c : this->FaceNodes)
    {
      c.Stamp = 0;
    }
    this->Stamp = 1;
  }
  this->Nodes.clear();
  this->Flags.clear();
  for (auto* v : { &this->X, &this->Y, &this->Z, &this->H, &this->Dist })
  {
    v->clear();
  }
  this->Parent.clear();
  this->HeapPos.clear();
  this->Edges.clear();
  this->EdgeFaces.clear();
  this->EdgeIndex.Clear();
  if (this->VertexStamp.size() < m.P.size())
  {
    this->VertexStamp.resize(m.P.size(), 0);
    this->VertexNode.resize(m.P.size(), -1);
  }
  if (this->FaceNodes.size() < m.T.size())
  {
    this->FaceNodes.resize(m.T.size());
  }
  this->Heap.clear();
}

//------------------------------------------------------------------------------
inline int CurveTracer::AddNode(const Node& n, const Point& p, bool blocked)
{
  const SearchRequest& r = *this->Request;
  this->Nodes.push_back(n);
  this->Flags.push_back(static_cast<unsigned char>(
    (blocked ? BlockedFlag : 0) | (n.B < 0 && n.A == r.Target ? TargetFlag : 0)));
  this->X.push_back(p[0]);
  this->Y.push_back(p[1]);
  this->Z.push_back(p[2]);
  this->H.push_back(r.HeuristicWeight * Distance(p, this->Target));
  this->Dist.push_back(std::numeric_limits<double>::infinity());
  this->Parent.push_back(-1);
  this->HeapPos.push_back(-1);
  return static_cast<int>(this->Nodes.size() - 1);
}

//------------------------------------------------------------------------------
inline int CurveTracer::NodeOfVertex(vtkIdType v)
{
  if (this->VertexStamp[v] != this->Stamp)
  {
    this->VertexStamp[v] = this->Stamp;
    this->VertexNode[v] =
      this->AddNode({ v, -1, 0, 0, -1 }, this->Mesh.P[v], this->Request->Blocks(this->Mesh, v));
  }
  return this->VertexNode[v];
}

//------------------------------------------------------------------------------
inline std::pair<int, int> CurveTracer::SteinerBase(vtkIdType a, vtkIdType b)
{
  const CutMesh& m = this->Mesh;
  const SearchRequest& r = *this->Request;
  int& edge = this->EdgeIndex.FindOrAdd(EdgeKey(a, b));
  if (edge < 0)
  {
    edge = static_cast<int>(this->Edges.size());
    const int count = this->Count(a, b, r.Steiner);
    const vtkIdType lo = std::min(a, b), hi = std::max(a, b);
    // A curve's edge joins two vertices on curves: the map is asked only then.
    const bool blocked = r.Block && m.OnCurve(a) && m.OnCurve(b) && m.IsCurveEdge(a, b);
    this->Edges.push_back({ static_cast<int>(this->Nodes.size()), count, -1, 0 });
    for (int i = 1; i <= count; ++i)
    {
      const Node n{ lo, hi, i, count, edge };
      this->AddNode(n, this->Position(n), blocked);
    }
  }
  return std::make_pair(this->Edges[edge].Base, this->Edges[edge].Count);
}

//------------------------------------------------------------------------------
inline const CurveTracer::FaceCache& CurveTracer::FaceNodesOf(vtkIdType f)
{
  FaceCache& c = this->FaceNodes[f];
  if (c.Stamp != this->Stamp)
  {
    c.Stamp = this->Stamp;
    const auto& t = this->Mesh.T[f];
    for (int i = 0; i < 3; ++i)
    {
      c.Vertex[i] = this->NodeOfVertex(t[i]);
    }
    for (int i = 0; i < 3; ++i)
    {
      c.EdgeBase[i] = c.EdgeCount[i] = 0;
      if (this->Request->Steiner > 0)
      {
        std::tie(c.EdgeBase[i], c.EdgeCount[i]) = this->SteinerBase(t[i], t[(i + 1) % 3]);
      }
    }
  }
  return c;
}

//------------------------------------------------------------------------------
inline std::pair<int, int> CurveTracer::FacesOfSteinerEdge(int edge, vtkIdType a, vtkIdType b)
{
  EdgeNodes& e = this->Edges[edge];
  if (e.FirstFace < 0)
  {
    e.FirstFace = static_cast<int>(this->EdgeFaces.size());
    this->Mesh.AppendFacesOfEdge(a, b, this->EdgeFaces);
    e.FaceCount = static_cast<int>(this->EdgeFaces.size()) - e.FirstFace;
  }
  return std::make_pair(e.FirstFace, e.FirstFace + e.FaceCount);
}

//------------------------------------------------------------------------------
inline void CurveTracer::Expand(int n, int source)
{
  const SearchRequest& r = *this->Request;
  const Node here = this->Nodes[n];
  const double px = this->X[n], py = this->Y[n], pz = this->Z[n];
  const double dn = this->Dist[n];
  // Node q at distance d through n, in face f: taken when shorter, q is open and not
  // blocked, and (at the target) f is a face it may be entered through. The distance is
  // compared first: most nodes met are closed or farther, and that is one branch.
  auto improve = [&](int q, double d, vtkIdType f)
  {
    if (!(d < this->Dist[q]))
    {
      return;
    }
    const unsigned char flags = this->Flags[q];
    if ((flags & (DoneFlag | BlockedFlag)) ||
        ((flags & TargetFlag) && r.TargetFaces && !(*r.TargetFaces)[f]))
    {
      return;
    }
    this->Dist[q] = d;
    this->Parent[q] = n;
    this->Lower(q);
  };
  auto relax = [&](int q, vtkIdType f)
  {
    const double dx = px - this->X[q], dy = py - this->Y[q], dz = pz - this->Z[q];
    improve(q, dn + std::sqrt(dx * dx + dy * dy + dz * dz), f);
  };
  // The Steiner points first .. first + count - 1 of one edge: their distances in one
  // pass without branches (which the compiler vectorizes), then the comparisons.
  auto relaxRun = [&](int first, int count, vtkIdType f)
  {
    double d[MaxRun];
    const double* x = this->X.data() + first;
    const double* y = this->Y.data() + first;
    const double* z = this->Z.data() + first;
    for (int i = 0; i < count; ++i)
    {
      const double dx = px - x[i], dy = py - y[i], dz = pz - z[i];
      d[i] = dn + std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    for (int i = 0; i < count; ++i)
    {
      improve(first + i, d[i], f);
    }
  };
  // `again`: n is a Steiner point whose own edge was relaxed from an earlier face. Its
  // ends and neighbours along the edge are skipped then: relaxing them again gives the
  // same distances, so changes nothing, except at the target, which the earlier face may
  // have refused (outside its sector). Returns whether the face was relaxed.
  auto relaxFace = [&](vtkIdType f, bool again)
  {
    if (r.Corridor && !(*r.Corridor)[f])
    {
      return false;
    }
    if (r.SourceFaces && n == source && !(*r.SourceFaces)[f])
    {
      return false;
    }
    const FaceCache& c = this->FaceNodesOf(f);
    for (int i = 0; i < 3; ++i)
    {
      const int q = c.Vertex[i];
      if (again && !(this->Flags[q] & TargetFlag) &&
          (this->Nodes[q].A == here.A || this->Nodes[q].A == here.B))
      {
        continue;
      }
      relax(q, f);
    }
    for (int i = 0; i < 3; ++i)
    {
      if (here.B >= 0 && n >= c.EdgeBase[i] && n < c.EdgeBase[i] + c.EdgeCount[i])
      {
        // Along its own edge, only the neighbouring points (the rest are further on).
        if (again)
        {
          continue;
        }
        if (n > c.EdgeBase[i])
        {
          relax(n - 1, f);
        }
        if (n + 1 < c.EdgeBase[i] + c.EdgeCount[i])
        {
          relax(n + 1, f);
        }
        continue;
      }
      if (here.B < 0 && c.EdgeCount[i] > 0 && (c.Vertex[i] == n || c.Vertex[(i + 1) % 3] == n))
      {
        // Along an edge of its own, a vertex reaches the nearest point only.
        const Node& first = this->Nodes[c.EdgeBase[i]];
        relax(first.A == here.A ? c.EdgeBase[i] : c.EdgeBase[i] + c.EdgeCount[i] - 1, f);
        continue;
      }
      relaxRun(c.EdgeBase[i], c.EdgeCount[i], f);
    }
    return true;
  };
  if (here.B < 0)
  {
    for (vtkIdType f : this->Mesh.VF[here.A])
    {
      relaxFace(f, false);
    }
  }
  else
  {
    const auto [first, last] = this->FacesOfSteinerEdge(here.Edge, here.A, here.B);
    bool again = false;
    for (int i = first; i < last; ++i)
    {
      again = relaxFace(this->EdgeFaces[i], again) || again;
    }
  }
}

//------------------------------------------------------------------------------
bool CurveTracer::ClosedOff(
  const SearchRequest& r, vtkIdType v, const std::vector<char>* allowed) const
{
  for (vtkIdType f : this->Mesh.VF[v])
  {
    if (allowed && !(*allowed)[f])
    {
      continue;
    }
    for (vtkIdType w : this->Mesh.T[f])
    {
      if (w != v && !r.Blocks(this->Mesh, w))
      {
        return false;
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
inline void CurveTracer::Lower(int q)
{
  const double f = this->Dist[q] + this->H[q];
  if (this->HeapPos[q] < 0)
  {
    this->HeapPos[q] = static_cast<int>(this->Heap.size());
    this->Heap.push_back({ f, q });
  }
  int i = this->HeapPos[q];
  while (i > 0)
  {
    const int up = (i - 1) / Arity;
    if (this->Heap[up].Key <= f)
    {
      break;
    }
    this->Heap[i] = this->Heap[up];
    this->HeapPos[this->Heap[i].Node] = i;
    i = up;
  }
  this->Heap[i] = { f, q };
  this->HeapPos[q] = i;
}

//------------------------------------------------------------------------------
inline int CurveTracer::PopMin()
{
  const int top = this->Heap.front().Node;
  this->HeapPos[top] = -1;
  const HeapEntry last = this->Heap.back();
  this->Heap.pop_back();
  const int n = static_cast<int>(this->Heap.size());
  if (n > 0)
  {
    int i = 0;
    for (;;)
    {
      const int first = Arity * i + 1;
      if (first >= n)
      {
        break;
      }
      int child = first;
      for (int c = first + 1; c < std::min(n, first + Arity); ++c)
      {
        child = this->Heap[c].Key < this->Heap[child].Key ? c : child;
      }
      if (this->Heap[child].Key >= last.Key)
      {
        break;
      }
      this->Heap[i] = this->Heap[child];
      this->HeapPos[this->Heap[i].Node] = i;
      i = child;
    }
    this->Heap[i] = last;
    this->HeapPos[last.Node] = i;
  }
  return top;
}
//------------------------------------------------------------------------------
std::vector<Node> CurveTracer::Search(const SearchRequest& r)
{
  if (r.Steiner == 0 &&
      (this->ClosedOff(r, r.Source, r.SourceFaces) || this->ClosedOff(r, r.Target, r.TargetFaces)))
  {
    return {}; // without searching the whole region on the other side
  }
  this->Request = &r;
  this->Target = this->Mesh.P[r.Target];
  this->Reset();
  const int source = this->NodeOfVertex(r.Source);
  this->Dist[source] = 0.0;
  this->Lower(source);
  int goal = -1;
  while (!this->Heap.empty())
  {
    const int n = this->PopMin();
    if (this->Flags[n] & DoneFlag)
    {
      continue;
    }
    this->Flags[n] |= DoneFlag;
    if (this->Flags[n] & TargetFlag)
    {
      goal = n;
      break;
    }
    this->Expand(n, source);
  }
  std::vector<Node> path;
  for (int n = goal; n >= 0; n = this->Parent[n])
  {
    path.push_back(this->Nodes[n]);
  }
  std::reverse(path.begin(), path.end());
  this->Request = nullptr;
  return path;
}

//------------------------------------------------------------------------------
void Corridor::Grow(const CutMesh& mesh, const std::vector<PathPoint>& path, int rings)
{
  // A face is marked when a ring grows through it, which sets Near for all its corners: met
  // again, it has nothing more to give.
  this->Near.Reset(mesh.P.size());
  this->FaceMarks.Reset(mesh.T.size());
  this->Frontier.clear();
  for (const PathPoint& n : path)
  {
    for (vtkIdType v : { n.A, n.B })
    {
      if (v >= 0 && !this->Near[v])
      {
        this->Near.Mark(v, 1);
        this->Frontier.push_back(v);
      }
    }
  }
  for (int ring = 1; ring < rings; ++ring)
  {
    this->Grown.clear();
    for (vtkIdType v : this->Frontier)
    {
      for (vtkIdType f : mesh.VF[v])
      {
        if (this->FaceMarks[f])
        {
          continue;
        }
        this->FaceMarks.Mark(f);
        for (vtkIdType w : mesh.T[f])
        {
          if (!this->Near[w])
          {
            this->Near.Mark(w, static_cast<char>(ring + 1));
            this->Grown.push_back(w);
          }
        }
      }
    }
    this->Frontier.swap(this->Grown);
  }
  // The outermost ring was not grown from.
  for (vtkIdType v : this->Frontier)
  {
    for (vtkIdType f : mesh.VF[v])
    {
      this->FaceMarks.Mark(f);
    }
  }
}

//------------------------------------------------------------------------------
int Corridor::Reach(const std::vector<Node>& path) const
{
  int rim = 0;
  for (const Node& n : path)
  {
    rim = std::max<int>(rim, this->Near[n.A]);
    rim = std::max<int>(rim, n.B >= 0 ? this->Near[n.B] : 0);
  }
  return rim;
}

namespace
{
// The search's nodes as path points, shortened exactly when that makes them shorter.
std::vector<PathPoint> Finish(
  const std::vector<Node>& nodes, CurveStraightener& straightener, bool straighten)
{
  std::vector<PathPoint> points;
  for (const Node& n : nodes)
  {
    points.push_back({ n.A, n.B, CurveTracer::Fraction(n) });
  }
  if (straighten)
  {
    std::vector<PathPoint> straight = straightener.Run(points);
    if (!straight.empty() && straightener.Length(straight) < straightener.Length(points))
    {
      points.swap(straight);
    }
  }
  return points;
}

// The refined search around `best`; its shortened path replaces `best` when shorter. (The
// coarse graph can settle in the wrong valley where two routes differ by a few percent; the
// refined graph in a wide corridor finds the right one.) True when the refined path came near
// the corridor's rim (within two rings), where a shorter one may lie outside: then the caller
// searches again around the new path.
bool Refine(CurveTracer& tracer, CurveStraightener& straightener, Corridor& corridor,
  const SearchRequest& coarse, const RefineSettings& settings, std::vector<PathPoint>& best)
{
  if (settings.SteinerPoints <= 0)
  {
    return false;
  }
  corridor.Grow(tracer.GetMesh(), best, settings.CorridorRings);
  SearchRequest fine = coarse;
  fine.Corridor = &corridor.Faces();
  fine.Steiner = settings.SteinerPoints;
  fine.HeuristicWeight = settings.HeuristicWeight;
  const std::vector<Node> refined = tracer.Search(fine);
  if (refined.empty())
  {
    return false;
  }
  const int rim = corridor.Reach(refined);
  std::vector<PathPoint> candidate = Finish(refined, straightener, settings.Straighten);
  if (straightener.Length(candidate) < straightener.Length(best))
  {
    best.swap(candidate);
    return rim >= settings.CorridorRings - 1;
  }
  return false;
}
} // namespace

//------------------------------------------------------------------------------
bool TraceSegment(CurveTracer& tracer, const SearchRequest& coarse, const RefineSettings& settings,
  std::vector<PathPoint>& result, bool& repaired)
{
  // A coarse graph over the whole mesh (the mesh edges; one Steiner point per edge where that
  // is closed off, as at a corner whose neighbours are all on curves), then finer graphs in
  // corridors around the path found.
  SearchRequest r = coarse;
  r.Steiner = 0;
  std::vector<Node> path = tracer.Search(r);
  repaired = false;
  if (path.empty())
  {
    // Repair: no path along the mesh edges (its corner's sector, or a gap between curves,
    // is closed off by vertices of curves already traced): the graph gains a point inside
    // every edge, so the curve may cross faces there.
    r.Steiner = 1;
    path = tracer.Search(r);
    repaired = !path.empty();
  }
  if (path.empty())
  {
    return false;
  }
  CurveStraightener straightener(tracer.GetMesh(), r, settings.MeanEdge);
  Corridor& corridor = tracer.GetCorridor();
  result = Finish(path, straightener, settings.Straighten);
  // Again around the new path while the last one ran near the corridor's rim (the coarse
  // path can lie several rings off the valley the refined graph finds), at most 4 times.
  for (int pass = 0; pass < 4; ++pass)
  {
    if (!Refine(tracer, straightener, corridor, r, settings, result))
    {
      break;
    }
  }
  result = straightener.Shortcut(straightener.Regularize(result));
  return true;
}

} // namespace partition
} // namespace mimesh
