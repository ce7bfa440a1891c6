#include "vtkMIMeshPatchPartition.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkMIMeshPatchPartition);

namespace
{
using Point = std::array<double, 3>;

double Distance(const Point& a, const Point& b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// The point at fraction s from a towards b.
Point PointOnEdge(const Point& a, const Point& b, double s)
{
  return { a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]) };
}

std::uint64_t EdgeKey(vtkIdType a, vtkIdType b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
}

// A triangle mesh that curves are cut into: faces are split in place (the old face dies,
// new ones are appended), vertices only ever appended, so S^k's ids stay valid.
class CutMesh
{
public:
  std::vector<Point> P;
  std::vector<std::array<vtkIdType, 3>> T;
  std::vector<char> Alive;
  std::vector<std::vector<vtkIdType>> VF; // live faces around each vertex, oldest first
  std::vector<vtkIdType> Corner;           // base vertex, or -1
  std::vector<std::vector<vtkIdType>> VertexCurves;       // curves through a non-corner vertex
  std::unordered_map<std::uint64_t, std::vector<vtkIdType>> CurveEdges; // mesh edge -> curves
  std::vector<std::vector<vtkIdType>> Curves; // per base edge: its vertices, smaller corner first

  vtkIdType AddVertex(const Point& p)
  {
    this->P.push_back(p);
    this->VF.emplace_back();
    this->Corner.push_back(-1);
    this->VertexCurves.emplace_back();
    return static_cast<vtkIdType>(this->P.size() - 1);
  }

  vtkIdType AddFace(vtkIdType a, vtkIdType b, vtkIdType c)
  {
    const vtkIdType f = static_cast<vtkIdType>(this->T.size());
    this->T.push_back({ a, b, c });
    this->Alive.push_back(1);
    this->VF[a].push_back(f);
    this->VF[b].push_back(f);
    this->VF[c].push_back(f);
    return f;
  }

  template <typename F>
  void ForFaces(vtkIdType v, F&& f) const
  {
    for (vtkIdType face : this->VF[v])
    {
      f(face);
    }
  }

  // Face f dies: it leaves the lists of its corners (the others keep their order), so that
  // walks around a vertex need not read Alive.
  void Kill(vtkIdType f)
  {
    this->Alive[f] = 0;
    for (vtkIdType v : this->T[f])
    {
      auto& around = this->VF[v];
      around.erase(std::find(around.begin(), around.end(), f));
    }
  }

  // Appends the live faces of edge (a, b) to `out`, in the order of VF[a].
  void AppendFacesOfEdge(vtkIdType a, vtkIdType b, std::vector<vtkIdType>& out) const
  {
    for (vtkIdType f : this->VF[a])
    {
      const auto& t = this->T[f];
      if (t[0] == b || t[1] == b || t[2] == b)
      {
        out.push_back(f);
      }
    }
  }

  std::vector<vtkIdType> FacesOfEdge(vtkIdType a, vtkIdType b) const
  {
    std::vector<vtkIdType> out;
    this->AppendFacesOfEdge(a, b, out);
    return out;
  }

  bool IsCurveEdge(vtkIdType a, vtkIdType b) const { return this->CurveEdges.count(EdgeKey(a, b)) > 0; }

  // A corner, or a vertex of a traced curve.
  bool OnCurve(vtkIdType v) const { return this->Corner[v] >= 0 || !this->VertexCurves[v].empty(); }

  // Inserts a vertex on edge (a, b) at fraction s from a and splits the faces on both sides.
  vtkIdType SplitEdge(vtkIdType a, vtkIdType b, double s)
  {
    const vtkIdType v = this->AddVertex(PointOnEdge(this->P[a], this->P[b], s));
    for (vtkIdType f : this->FacesOfEdge(a, b))
    {
      auto t = this->T[f];
      // Rotate so that the edge is t[0] -> t[1] in the face's own order.
      while (!((t[0] == a && t[1] == b) || (t[0] == b && t[1] == a)))
      {
        std::rotate(t.begin(), t.begin() + 1, t.end());
      }
      this->Kill(f);
      this->AddFace(t[0], v, t[2]);
      this->AddFace(v, t[1], t[2]);
    }
    const auto found = this->CurveEdges.find(EdgeKey(a, b));
    if (found != this->CurveEdges.end())
    {
      const std::vector<vtkIdType> curves = found->second;
      this->CurveEdges.erase(found);
      for (vtkIdType c : curves)
      {
        auto& seq = this->Curves[c];
        for (size_t i = 0; i + 1 < seq.size(); ++i)
        {
          if ((seq[i] == a && seq[i + 1] == b) || (seq[i] == b && seq[i + 1] == a))
          {
            seq.insert(seq.begin() + static_cast<std::ptrdiff_t>(i) + 1, v);
            break;
          }
        }
        this->CurveEdges[EdgeKey(a, v)].push_back(c);
        this->CurveEdges[EdgeKey(v, b)].push_back(c);
        this->VertexCurves[v].push_back(c);
      }
    }
    return v;
  }

  // Makes the straight segment u-w (inside the flat region of one original face) a chain of
  // edges, splitting the edges it crosses; returns the vertices strictly between u and w.
  // Needed where an earlier split of the same face left u and w without a common edge.
  std::vector<vtkIdType> InsertSegment(vtkIdType u, vtkIdType w)
  {
    std::vector<vtkIdType> inside;
    auto sub = [](const Point& a, const Point& b) { return Point{ a[0] - b[0], a[1] - b[1], a[2] - b[2] }; };
    auto cross = [](const Point& a, const Point& b) {
      return Point{ a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
    };
    auto dot = [](const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    vtkIdType at = u;
    for (int guard = 0; guard < 10000 && this->FacesOfEdge(at, w).empty(); ++guard)
    {
      vtkIdType next = -1;
      const std::vector<vtkIdType> around = this->VF[at]; // SplitEdge changes VF
      for (vtkIdType f : around)
      {
        if (next >= 0)
        {
          break;
        }
        if (!this->Alive[f])
        {
          continue;
        }
        auto t = this->T[f];
        while (t[0] != at)
        {
          std::rotate(t.begin(), t.begin() + 1, t.end());
        }
        const Point pu = this->P[at], pa = this->P[t[1]], pb = this->P[t[2]], pw = this->P[w];
        const Point n = cross(sub(pa, pu), sub(pb, pu));
        const Point d = sub(pw, pu);
        if (dot(cross(sub(pa, pu), d), n) < 0 || dot(cross(d, sub(pb, pu)), n) < 0)
        {
          continue; // w is not in this face's sector at `at`
        }
        const double den = dot(cross(d, sub(pb, pa)), n);
        if (std::abs(den) < 1e-300)
        {
          continue;
        }
        const double s = -dot(cross(d, sub(pa, pu)), n) / den;
        if (s <= 1e-9)
        {
          next = t[1]; // the segment runs through vertex a
        }
        else if (s >= 1.0 - 1e-9)
        {
          next = t[2];
        }
        else
        {
          next = this->SplitEdge(t[1], t[2], s);
        }
      }
      if (next < 0 || next == w)
      {
        break;
      }
      inside.push_back(next);
      at = next;
    }
    return inside;
  }

  // The faces around v in counter-clockwise order (seen from outside), as (face, from, to)
  // with the face being (v, from, to); starts after the edge (v, start) when given.
  std::vector<std::array<vtkIdType, 3>> Ring(vtkIdType v, vtkIdType start = -1) const
  {
    std::unordered_map<vtkIdType, std::pair<vtkIdType, vtkIdType>> next; // from -> (to, face)
    this->ForFaces(v, [&](vtkIdType f) {
      auto t = this->T[f];
      while (t[0] != v)
      {
        std::rotate(t.begin(), t.begin() + 1, t.end());
      }
      next[t[1]] = { t[2], f };
    });
    std::vector<std::array<vtkIdType, 3>> ring;
    if (next.empty())
    {
      return ring;
    }
    vtkIdType u = (start >= 0 && next.count(start)) ? start : next.begin()->first;
    const vtkIdType first = u;
    do
    {
      const auto it = next.find(u);
      if (it == next.end() || ring.size() > next.size())
      {
        break;
      }
      ring.push_back({ it->second.second, u, it->second.first });
      u = it->second.first;
    } while (u != first);
    return ring;
  }
};

// A node of the search graph: a mesh vertex, or Steiner point i (1..m) on edge (a < b).
struct Node
{
  vtkIdType A, B; // B == -1 for a vertex
  int I, N;       // Steiner point I of the N on its edge
  int Edge;       // the search's index of that edge (-1 for a vertex)
};

struct SearchRequest
{
  vtkIdType Source = -1, Target = -1;
  int Steiner = 0;
  const std::vector<char>* Corridor = nullptr; // faces the search may use (null: all)
  const std::vector<char>* SourceFaces = nullptr; // faces it may leave the source through
  const std::vector<char>* TargetFaces = nullptr; // faces it may enter the target through
  bool Block = true;
  const std::vector<char>* Reserved = nullptr; // vertices nobody but their own curve may use
  // A*'s heuristic is this times the straight-line distance to the target: above 1 the path
  // found may be longer than the graph's shortest, by at most this factor (closed nodes are
  // not reopened; the bound holds for a consistent heuristic, Likhachev et al. 2003).
  double HeuristicWeight = 1.0;

  // Whether the path may not pass through vertex v of `mesh`: another corner, a vertex of a
  // traced curve, or another curve's mid-point (never its own ends).
  bool Blocks(const CutMesh& mesh, vtkIdType v) const
  {
    if (!this->Block || v == this->Source || v == this->Target)
    {
      return false;
    }
    return mesh.OnCurve(v) ||
      (this->Reserved && v < static_cast<vtkIdType>(this->Reserved->size()) && (*this->Reserved)[v]);
  }
};

// An open-addressing table from 64-bit keys (edge keys, face ids) to ints, emptied in O(1) by
// a stamp: no allocation per key, unlike a node-based map. A value of -1 means "absent" (so
// setting it to -1 erases the key).
class KeyIndex
{
public:
  void Clear()
  {
    this->Used = 0;
    if (++this->Stamp == 0)
    {
      for (Slot& s : this->Slots)
      {
        s.Stamp = 0;
      }
      this->Stamp = 1;
    }
  }

  // The value of `key`, -1 when it was not there (the caller sets it). The reference is
  // valid until the next call.
  int& FindOrAdd(std::uint64_t key)
  {
    if (2 * (this->Used + 1) > this->Slots.size())
    {
      this->Grow();
    }
    const size_t mask = this->Slots.size() - 1;
    for (size_t i = this->Hash(key) & mask;; i = (i + 1) & mask)
    {
      Slot& s = this->Slots[i];
      if (s.Stamp != this->Stamp)
      {
        s = { key, -1, this->Stamp };
        ++this->Used;
        return s.Value;
      }
      if (s.Key == key)
      {
        return s.Value;
      }
    }
  }

private:
  struct Slot
  {
    std::uint64_t Key;
    int Value;
    unsigned Stamp;
  };

  static size_t Hash(std::uint64_t key)
  {
    return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 32);
  }

  void Grow()
  {
    std::vector<Slot> old;
    old.swap(this->Slots);
    this->Slots.assign(std::max<size_t>(1024, 2 * old.size()), Slot{ 0, -1, 0 });
    const unsigned stamp = this->Stamp;
    this->Stamp = 1;
    this->Used = 0;
    for (const Slot& s : old)
    {
      if (s.Stamp == stamp)
      {
        this->FindOrAdd(s.Key) = s.Value;
      }
    }
  }

  std::vector<Slot> Slots;
  size_t Used = 0;
  unsigned Stamp = 1;
};

class Tracer
{
public:
  // Edges longer than `spacing` times the Steiner count get proportionally more points.
  Tracer(const CutMesh& mesh, double spacing)
    : Mesh(mesh)
    , Spacing(spacing)
  {
  }

  int Count(vtkIdType a, vtkIdType b, int steiner) const
  {
    if (steiner <= 0 || this->Spacing <= 0.0)
    {
      return steiner;
    }
    const double wanted = Distance(this->Mesh.P[a], this->Mesh.P[b]) / this->Spacing * steiner;
    return std::max(steiner, std::min(4 * steiner, static_cast<int>(std::ceil(wanted))));
  }

  // Shortest path as nodes from source to target (A*, Euclidean heuristic); empty when there
  // is none. Nodes are made lazily, so the cost follows the region searched; each face's
  // nodes are looked up once per search and cached, and so are the faces of each edge.
  std::vector<Node> Search(const SearchRequest& r)
  {
    const CutMesh& m = this->Mesh;
    if (r.Steiner == 0 && (this->ClosedOff(r, r.Source, r.SourceFaces) || this->ClosedOff(r, r.Target, r.TargetFaces)))
    {
      return {}; // without searching the whole region on the other side
    }
    const Point target = m.P[r.Target];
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
    auto addNode = [&](const Node& n, const Point& p, bool blocked) {
      this->Nodes.push_back(n);
      this->Flags.push_back(static_cast<unsigned char>(
        (blocked ? BlockedFlag : 0) | (n.B < 0 && n.A == r.Target ? TargetFlag : 0)));
      this->X.push_back(p[0]);
      this->Y.push_back(p[1]);
      this->Z.push_back(p[2]);
      this->H.push_back(r.HeuristicWeight * Distance(p, target));
      this->Dist.push_back(std::numeric_limits<double>::infinity());
      this->Parent.push_back(-1);
      this->HeapPos.push_back(-1);
      return static_cast<int>(this->Nodes.size() - 1);
    };
    auto nodeOfVertex = [&](vtkIdType v) {
      if (this->VertexStamp[v] != this->Stamp)
      {
        this->VertexStamp[v] = this->Stamp;
        this->VertexNode[v] = addNode({ v, -1, 0, 0, -1 }, m.P[v], r.Blocks(m, v));
      }
      return this->VertexNode[v];
    };
    // The Steiner points of edge (a, b), made on first use: (first node, count).
    auto steinerBase = [&](vtkIdType a, vtkIdType b) {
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
          addNode(n, this->Position(n), blocked);
        }
      }
      return std::make_pair(this->Edges[edge].Base, this->Edges[edge].Count);
    };
    // The nodes of face f: its three vertices, then each edge's Steiner points.
    auto faceNodes = [&](vtkIdType f) -> const FaceCache& {
      FaceCache& c = this->FaceNodes[f];
      if (c.Stamp != this->Stamp)
      {
        c.Stamp = this->Stamp;
        const auto& t = m.T[f];
        for (int i = 0; i < 3; ++i)
        {
          c.Vertex[i] = nodeOfVertex(t[i]);
        }
        for (int i = 0; i < 3; ++i)
        {
          c.EdgeBase[i] = c.EdgeCount[i] = 0;
          if (r.Steiner > 0)
          {
            std::tie(c.EdgeBase[i], c.EdgeCount[i]) = steinerBase(t[i], t[(i + 1) % 3]);
          }
        }
      }
      return c;
    };
    // The live faces of the edge of Steiner points `edge` (A < B), in the order of VF[A].
    auto facesOfEdge = [&](int edge, vtkIdType a, vtkIdType b) {
      EdgeNodes& e = this->Edges[edge];
      if (e.FirstFace < 0)
      {
        e.FirstFace = static_cast<int>(this->EdgeFaces.size());
        m.AppendFacesOfEdge(a, b, this->EdgeFaces);
        e.FaceCount = static_cast<int>(this->EdgeFaces.size()) - e.FirstFace;
      }
      return std::make_pair(e.FirstFace, e.FirstFace + e.FaceCount);
    };
    this->Heap.clear();
    const int source = nodeOfVertex(r.Source);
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
      const Node here = this->Nodes[n];
      const double px = this->X[n], py = this->Y[n], pz = this->Z[n];
      const double dn = this->Dist[n];
      // Node q at distance d through n, in face f: taken when shorter, q is open and not
      // blocked, and (at the target) f is a face it may be entered through. The distance is
      // compared first: most nodes met are closed or farther, and that is one branch.
      auto improve = [&](int q, double d, vtkIdType f) {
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
      auto relax = [&](int q, vtkIdType f) {
        const double dx = px - this->X[q], dy = py - this->Y[q], dz = pz - this->Z[q];
        improve(q, dn + std::sqrt(dx * dx + dy * dy + dz * dz), f);
      };
      // The Steiner points first .. first + count - 1 of one edge: their distances in one
      // pass without branches (which the compiler vectorizes), then the comparisons.
      auto relaxRun = [&](int first, int count, vtkIdType f) {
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
      auto relaxFace = [&](vtkIdType f, bool again) {
        if (r.Corridor && !(*r.Corridor)[f])
        {
          return false;
        }
        if (r.SourceFaces && n == source && !(*r.SourceFaces)[f])
        {
          return false;
        }
        const FaceCache& c = faceNodes(f);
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
        for (vtkIdType f : m.VF[here.A])
        {
          relaxFace(f, false);
        }
      }
      else
      {
        const auto [first, last] = facesOfEdge(here.Edge, here.A, here.B);
        bool again = false;
        for (int i = first; i < last; ++i)
        {
          again = relaxFace(this->EdgeFaces[i], again) || again;
        }
      }
    }
    std::vector<Node> path;
    for (int n = goal; n >= 0; n = this->Parent[n])
    {
      path.push_back(this->Nodes[n]);
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  // Whether end v of the path (source or target) has no neighbour along the mesh edges that
  // the path may use: every vertex of its allowed faces is blocked. (At a corner whose sector
  // the curves already traced have closed off.)
  bool ClosedOff(const SearchRequest& r, vtkIdType v, const std::vector<char>* allowed) const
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

  static double Fraction(const Node& n) { return n.B < 0 ? 0.0 : double(n.I) / double(n.N + 1); }

  Point Position(const Node& n) const
  {
    if (n.B < 0)
    {
      return this->Mesh.P[n.A];
    }
    return PointOnEdge(this->Mesh.P[n.A], this->Mesh.P[n.B], Fraction(n));
  }

private:
  // A 4-ary heap of node ids keyed by A*'s f = Dist + H, with each node's place kept in
  // HeapPos, so that a shorter distance lowers the key in place instead of pushing the
  // node again. The key is kept beside the id, so that sifting reads no node state. Lower(q)
  // inserts q, or moves it up after its Dist fell.
  struct HeapEntry
  {
    double Key;
    int Node;
  };
  static constexpr int Arity = 4; // children per heap node: fewer levels to sift through

  void Lower(int q)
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

  int PopMin()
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

  struct FaceCache
  {
    unsigned Stamp = 0;
    std::array<int, 3> Vertex, EdgeBase, EdgeCount;
  };
  // The Steiner points of one edge (Count nodes from Base) and where its faces are listed in
  // EdgeFaces (FirstFace -1 until first needed).
  struct EdgeNodes
  {
    int Base, Count, FirstFace, FaceCount;
  };
  const CutMesh& Mesh;
  double Spacing;
  unsigned Stamp = 0;
  // The search's state of each node, one array per field: flags (one byte each, read on
  // every relaxation, they stay in cache), position, A*'s heuristic H (the straight-line
  // distance to the target), distance from the source, parent, and place in Heap (-1 when
  // not in it). A run of Steiner points is contiguous in each, for relaxRun's pass.
  enum : unsigned char
  {
    DoneFlag = 1,
    BlockedFlag = 2,
    TargetFlag = 4
  };
  static constexpr int MaxRun = 4 * 32; // Count()'s largest, for SteinerPoints' largest
  std::vector<HeapEntry> Heap;
  std::vector<Node> Nodes;
  std::vector<unsigned char> Flags;
  std::vector<double> X, Y, Z, H, Dist;
  std::vector<int> Parent, HeapPos;
  std::vector<EdgeNodes> Edges;
  std::vector<vtkIdType> EdgeFaces;
  KeyIndex EdgeIndex;
  std::vector<unsigned> VertexStamp;
  std::vector<int> VertexNode;
  std::vector<FaceCache> FaceNodes;
};

// A point of a traced curve: mesh vertex A (B == -1), or the point at fraction S from A on
// the edge (A < B).
struct PathPoint
{
  vtkIdType A, B;
  double S;
};

// Exact shortening of a traced path: the faces it passes through, unfolded into the plane,
// form a strip, and the shortest path inside the strip is found by the funnel algorithm (Lee
// and Preparata 1984). Where that path bends at a free vertex around which the other side is
// shorter (less than pi of surface angle), the strip is moved to the other side and the funnel
// run again, until no bend can be undone (the wedge flips of Sharp and Crane's FlipOut, 2020,
// done on the strip). The result is a geodesic among the vertices it may not pass: curves,
// other corners and mid-points, which it keeps a clearance from (a fraction of each edge).
class Straightener
{
public:
  // `scale`: the mean edge length, which the clearance and the snapping distance follow.
  Straightener(const CutMesh& mesh, const SearchRequest& r, double scale)
    : Mesh(mesh)
    , Request(r)
    , Clearance(0.1 * scale)
    , Snap(0.05 * scale)
  {
  }

  // The point at fraction u from a on the edge (a, b), kept Clearance away from a vertex it
  // may not pass (at most half the edge), and moved onto a free vertex closer than Snap (so
  // that cutting makes no sliver faces and no tiny edges for later curves to squeeze
  // through).
  PathPoint Place(vtkIdType a, vtkIdType b, double u) const
  {
    if (a > b)
    {
      std::swap(a, b);
      u = 1.0 - u;
    }
    const double length = Distance(this->Mesh.P[a], this->Mesh.P[b]);
    const double clear = this->ClearFraction(a, b);
    const double snap = length > 0.0 ? std::min(0.5, this->Snap / length) : 0.5;
    // The path's own ends count as blocked here: only its first and last point are on them.
    auto keepOff = [&](vtkIdType v) {
      return this->Blocked(v) || v == this->Request.Source || v == this->Request.Target;
    };
    const bool blockedA = keepOff(a), blockedB = keepOff(b);
    u = std::min(blockedB ? 1.0 - clear : 1.0, std::max(blockedA ? clear : 0.0, u));
    if (!blockedA && u <= snap)
    {
      return { a, -1, 0.0 };
    }
    if (!blockedB && u >= 1.0 - snap)
    {
      return { b, -1, 0.0 };
    }
    return { a, b, u };
  }

  // Every edge point of the path placed by Place (repeated vertices dropped).
  std::vector<PathPoint> Regularize(const std::vector<PathPoint>& path) const
  {
    std::vector<PathPoint> out;
    for (const PathPoint& p : path)
    {
      const PathPoint q = p.B < 0 ? p : this->Place(p.A, p.B, p.S);
      if (!out.empty() && out.back().B < 0 && q.B < 0 && out.back().A == q.A)
      {
        continue;
      }
      out.push_back(q);
    }
    return out;
  }

  // The shortened path, or an empty one when the path's strip cannot be built.
  std::vector<PathPoint> Run(const std::vector<PathPoint>& path)
  {
    std::vector<vtkIdType> strip;
    if (!this->BuildStrip(path, strip))
    {
      return {};
    }
    std::vector<PathPoint> best;
    double bestLength = std::numeric_limits<double>::infinity();
    for (int iteration = 0; iteration < 200; ++iteration)
    {
      std::vector<PathPoint> out;
      std::vector<vtkIdType> flipAt;
      if (!this->Funnel(strip, out, flipAt))
      {
        break;
      }
      const double length = this->Length(out);
      if (length >= bestLength * (1.0 - 1e-12))
      {
        break;
      }
      best.swap(out);
      bestLength = length;
      if (flipAt.empty())
      {
        break;
      }
      std::vector<vtkIdType> flipped = strip;
      bool any = false;
      for (vtkIdType v : flipAt)
      {
        any = this->Flip(v, flipped) || any;
      }
      if (!any || !this->Clean(flipped))
      {
        break;
      }
      strip.swap(flipped);
    }
    return best;
  }

  // Joins each point to the last later one it shares a face with (the straight segment in
  // that face is no longer), so that no face holds more than two points of the path: a face
  // with three (after cutting, a triangle with all its corners on one curve) or an interior
  // edge between two points of one curve would have no area in the parameterization. The
  // corner sectors are kept: the first and last segments stay in allowed faces.
  std::vector<PathPoint> Shortcut(const std::vector<PathPoint>& path) const
  {
    const size_t n = path.size();
    if (n < 3)
    {
      return path;
    }
    std::unordered_map<vtkIdType, size_t> last;
    for (size_t j = 0; j < n; ++j)
    {
      for (vtkIdType f : this->FacesOf(path[j]))
      {
        if (j + 1 == n && this->Request.TargetFaces && !(*this->Request.TargetFaces)[f])
        {
          continue;
        }
        last[f] = j;
      }
    }
    std::vector<PathPoint> out{ path[0] };
    for (size_t i = 0; i + 1 < n;)
    {
      size_t j = i + 1;
      for (vtkIdType f : this->FacesOf(path[i]))
      {
        if (i == 0 && this->Request.SourceFaces && !(*this->Request.SourceFaces)[f])
        {
          continue;
        }
        const auto found = last.find(f);
        j = found != last.end() ? std::max(j, found->second) : j;
      }
      out.push_back(path[j]);
      i = j;
    }
    return out;
  }

  double Length(const std::vector<PathPoint>& path) const
  {
    double l = 0.0;
    for (size_t i = 1; i < path.size(); ++i)
    {
      l += Distance(this->Position(path[i - 1]), this->Position(path[i]));
    }
    return l;
  }

  Point Position(const PathPoint& p) const
  {
    if (p.B < 0)
    {
      return this->Mesh.P[p.A];
    }
    return PointOnEdge(this->Mesh.P[p.A], this->Mesh.P[p.B], p.S);
  }

private:
  using Vec2 = std::array<double, 2>;


  bool Blocked(vtkIdType v) const { return this->Request.Blocks(this->Mesh, v); }

  // The clearance as a fraction of edge (a, b), at most half of it.
  double ClearFraction(vtkIdType a, vtkIdType b) const
  {
    const double length = Distance(this->Mesh.P[a], this->Mesh.P[b]);
    return length > 0.0 ? std::min(0.5, this->Clearance / length) : 0.5;
  }

  bool Has(vtkIdType f, vtkIdType v) const
  {
    const auto& t = this->Mesh.T[f];
    return t[0] == v || t[1] == v || t[2] == v;
  }

  std::vector<vtkIdType> FacesOf(const PathPoint& p) const
  {
    std::vector<vtkIdType> out;
    this->AppendFacesOf(p, out);
    return out;
  }

  void AppendFacesOf(const PathPoint& p, std::vector<vtkIdType>& out) const
  {
    if (p.B >= 0)
    {
      this->Mesh.AppendFacesOfEdge(p.A, p.B, out);
    }
    else
    {
      out.insert(out.end(), this->Mesh.VF[p.A].begin(), this->Mesh.VF[p.A].end());
    }
  }

  double CornerAngle(vtkIdType f, vtkIdType v) const
  {
    auto t = this->Mesh.T[f];
    while (t[0] != v)
    {
      std::rotate(t.begin(), t.begin() + 1, t.end());
    }
    const Point& o = this->Mesh.P[v];
    const Point& a = this->Mesh.P[t[1]];
    const Point& b = this->Mesh.P[t[2]];
    const double ax = a[0] - o[0], ay = a[1] - o[1], az = a[2] - o[2];
    const double bx = b[0] - o[0], by = b[1] - o[1], bz = b[2] - o[2];
    const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
  }

  // The surface angle around v, summed once per straightener (the mesh does not change while
  // it runs, and the funnel asks again at every iteration).
  double TotalAngle(vtkIdType v) const
  {
    int& at = this->TotalAngleIndex.FindOrAdd(static_cast<std::uint64_t>(v));
    if (at < 0)
    {
      double total = 0.0;
      this->Mesh.ForFaces(v, [&](vtkIdType f) { total += this->CornerAngle(f, v); });
      at = static_cast<int>(this->TotalAngles.size());
      this->TotalAngles.push_back(total);
    }
    return this->TotalAngles[at];
  }

  // The faces around v from f to g (both excluded), along the side of smaller angle when
  // `shorter`, else along the side that does not contain `avoid` (the faces of the other run).
  bool Around(vtkIdType v, vtkIdType f, vtkIdType g, std::vector<vtkIdType>& between,
    const std::vector<vtkIdType>* avoid = nullptr) const
  {
    const auto ring = this->Mesh.Ring(v);
    const auto n = static_cast<std::ptrdiff_t>(ring.size());
    std::ptrdiff_t i = -1, j = -1;
    for (std::ptrdiff_t q = 0; q < n; ++q)
    {
      i = ring[q][0] == f ? q : i;
      j = ring[q][0] == g ? q : j;
    }
    if (i < 0 || j < 0 || i == j)
    {
      return false;
    }
    std::vector<vtkIdType> ccw, cw;
    double angleCcw = 0.0, angleCw = 0.0;
    bool ccwHits = false, cwHits = false;
    auto hits = [&](vtkIdType face) {
      return avoid && std::find(avoid->begin(), avoid->end(), face) != avoid->end();
    };
    for (std::ptrdiff_t q = (i + 1) % n; q != j; q = (q + 1) % n)
    {
      ccw.push_back(ring[q][0]);
      angleCcw += avoid ? 0.0 : this->CornerAngle(ring[q][0], v); // only the shorter side needs angles
      ccwHits = ccwHits || hits(ring[q][0]);
    }
    for (std::ptrdiff_t q = (i - 1 + n) % n; q != j; q = (q - 1 + n) % n)
    {
      cw.push_back(ring[q][0]);
      angleCw += avoid ? 0.0 : this->CornerAngle(ring[q][0], v);
      cwHits = cwHits || hits(ring[q][0]);
    }
    if (avoid && avoid->empty())
    {
      if (ccw.empty() == cw.empty())
      {
        return false;
      }
      between = ccw.empty() ? cw : ccw; // the run was one edge; the other side is the rest
    }
    else if (avoid)
    {
      if (ccwHits == cwHits)
      {
        return false;
      }
      between = ccwHits ? cw : ccw;
    }
    else
    {
      between = angleCcw <= angleCw ? ccw : cw;
    }
    return true;
  }

  // The faces the path runs through, each adjacent to the next across an edge.
  bool BuildStrip(const std::vector<PathPoint>& path, std::vector<vtkIdType>& strip) const
  {
    strip.clear();
    vtkIdType previous = -1;
    // The faces of path[i] and path[i + 1]; each point's are looked up once.
    std::vector<vtkIdType> here, next;
    if (!path.empty())
    {
      this->AppendFacesOf(path[0], next);
    }
    for (size_t i = 0; i + 1 < path.size(); ++i)
    {
      here.swap(next);
      next.clear();
      this->AppendFacesOf(path[i + 1], next);
      // A face both points lie in; where there are two (a piece along an edge), the previous
      // one, or one inside the corner's sector at either end.
      vtkIdType face = -1;
      int best = -1;
      for (vtkIdType f : here)
      {
        if (std::find(next.begin(), next.end(), f) == next.end())
        {
          continue;
        }
        const bool inSource = i > 0 || !this->Request.SourceFaces || (*this->Request.SourceFaces)[f];
        const bool inTarget =
          i + 2 < path.size() || !this->Request.TargetFaces || (*this->Request.TargetFaces)[f];
        const int score = (f == previous ? 1 : 0) + (inSource ? 2 : 0) + (inTarget ? 2 : 0);
        if (score > best)
        {
          best = score;
          face = f;
        }
      }
      if (face < 0)
      {
        return false;
      }
      if (previous >= 0 && face != previous)
      {
        const PathPoint& at = path[i];
        if (at.B < 0)
        {
          std::vector<vtkIdType> between;
          if (!this->Around(at.A, previous, face, between))
          {
            return false;
          }
          strip.insert(strip.end(), between.begin(), between.end());
        }
      }
      if (face != previous)
      {
        strip.push_back(face);
      }
      previous = face;
    }
    return this->Clean(strip);
  }

  // Removes loops (a face visited twice) and trims the strip to the last face around the
  // source and the first around the target; false when that breaks a corner's sector.
  bool Clean(std::vector<vtkIdType>& strip) const
  {
    std::vector<vtkIdType> out;
    KeyIndex& at = this->StripIndex; // face -> its place in out
    at.Clear();
    for (vtkIdType f : strip)
    {
      int& place = at.FindOrAdd(static_cast<std::uint64_t>(f));
      if (place >= 0)
      {
        const size_t keep = static_cast<size_t>(place) + 1;
        for (size_t q = keep; q < out.size(); ++q)
        {
          at.FindOrAdd(static_cast<std::uint64_t>(out[q])) = -1;
        }
        out.resize(keep);
        continue;
      }
      place = static_cast<int>(out.size());
      out.push_back(f);
    }
    const vtkIdType s = this->Request.Source, t = this->Request.Target;
    size_t first = 0;
    for (size_t q = 0; q < out.size(); ++q)
    {
      first = this->Has(out[q], s) ? q : first;
    }
    size_t last = out.size();
    for (size_t q = first; q < out.size() && last == out.size(); ++q)
    {
      last = this->Has(out[q], t) ? q : last;
    }
    if (out.empty() || !this->Has(out[first], s) || last == out.size())
    {
      return false;
    }
    if ((this->Request.SourceFaces && !(*this->Request.SourceFaces)[out[first]]) ||
      (this->Request.TargetFaces && !(*this->Request.TargetFaces)[out[last]]))
    {
      return false;
    }
    strip.assign(out.begin() + static_cast<std::ptrdiff_t>(first),
      out.begin() + static_cast<std::ptrdiff_t>(last) + 1);
    return true;
  }

  // Moves the run of strip faces around v to v's other side.
  bool Flip(vtkIdType v, std::vector<vtkIdType>& strip) const
  {
    size_t i0 = strip.size(), i1 = 0;
    for (size_t q = 0; q < strip.size(); ++q)
    {
      if (this->Has(strip[q], v))
      {
        i0 = std::min(i0, q);
        i1 = q;
      }
    }
    if (i0 >= i1)
    {
      return false;
    }
    const std::vector<vtkIdType> run(strip.begin() + static_cast<std::ptrdiff_t>(i0) + 1,
      strip.begin() + static_cast<std::ptrdiff_t>(i1));
    std::vector<vtkIdType> other;
    if (!this->Around(v, strip[i0], strip[i1], other, &run))
    {
      return false;
    }
    std::vector<vtkIdType> out(strip.begin(), strip.begin() + static_cast<std::ptrdiff_t>(i0) + 1);
    out.insert(out.end(), other.begin(), other.end());
    out.insert(out.end(), strip.begin() + static_cast<std::ptrdiff_t>(i1), strip.end());
    strip.swap(out);
    return true;
  }

  // Unfolds the strip, runs the funnel, and maps the result back onto the mesh. flipAt gets
  // the free vertices where the path bends with less than pi of angle on the other side.
  bool Funnel(const std::vector<vtkIdType>& strip, std::vector<PathPoint>& out,
    std::vector<vtkIdType>& flipAt) const
  {
    struct Portal
    {
      Vec2 Left, Right;    // as the funnel sees them (shrunk away from blocked vertices)
      Vec2 A, B;           // the edge's ends, A < B by id
      vtkIdType VA, VB;    // -1 for the source and target "portals"
      vtkIdType VLeft, VRight;
    };
    const vtkIdType s = this->Request.Source, t = this->Request.Target;
    // The current face's three vertices and their 2D positions in the unfolding.
    struct Unfolded
    {
      std::array<vtkIdType, 3> V{ { -1, -1, -1 } };
      std::array<Vec2, 3> P{};
      bool Has(vtkIdType v) const { return v == this->V[0] || v == this->V[1] || v == this->V[2]; }
      Vec2 operator[](vtkIdType v) const
      {
        for (int i = 0; i < 3; ++i)
        {
          if (this->V[i] == v)
          {
            return this->P[i];
          }
        }
        return { 0.0, 0.0 };
      }
    };
    Unfolded uv;
    auto len = [&](vtkIdType a, vtkIdType b) { return Distance(this->Mesh.P[a], this->Mesh.P[b]); };
    auto third = [&](vtkIdType f, vtkIdType a, vtkIdType b) {
      for (vtkIdType v : this->Mesh.T[f])
      {
        if (v != a && v != b)
        {
          return v;
        }
      }
      return vtkIdType(-1);
    };
    // First face: the source at the origin, its next vertex on the x axis.
    {
      auto f = this->Mesh.T[strip.front()];
      while (f[0] != s)
      {
        std::rotate(f.begin(), f.begin() + 1, f.end());
      }
      const double c = len(f[0], f[1]), b = len(f[0], f[2]), a = len(f[1], f[2]);
      const double x = (b * b + c * c - a * a) / (2.0 * c);
      uv.V = f;
      uv.P = { { { 0.0, 0.0 }, { c, 0.0 }, { x, std::sqrt(std::max(0.0, b * b - x * x)) } } };
    }
    auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
      return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    };
    auto lerp = [](const Vec2& a, const Vec2& b, double u) {
      return Vec2{ a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]) };
    };
    std::vector<Portal> portals;
    portals.push_back({ uv[s], uv[s], uv[s], uv[s], -1, -1, s, s });
    for (size_t q = 0; q + 1 < strip.size(); ++q)
    {
      const vtkIdType f = strip[q], g = strip[q + 1];
      vtkIdType a = -1, b = -1;
      for (vtkIdType v : this->Mesh.T[f])
      {
        if (this->Has(g, v))
        {
          (a < 0 ? a : b) = v;
        }
      }
      if (b < 0)
      {
        return false;
      }
      if (a > b)
      {
        std::swap(a, b);
      }
      const vtkIdType c = third(f, a, b), d = third(g, a, b);
      // d on the other side of a-b from c.
      const Vec2 pa = uv[a], pb = uv[b], pc = uv[c];
      const double ab = len(a, b), ad = len(a, d), bd = len(b, d);
      const double x = (ad * ad - bd * bd + ab * ab) / (2.0 * ab);
      const double y = std::sqrt(std::max(0.0, ad * ad - x * x));
      const Vec2 ex{ (pb[0] - pa[0]) / ab, (pb[1] - pa[1]) / ab };
      Vec2 ey{ -ex[1], ex[0] };
      if (cross(pa, pb, pc) > 0)
      {
        ey = { -ey[0], -ey[1] };
      }
      const Vec2 pd{ pa[0] + x * ex[0] + y * ey[0], pa[1] + x * ex[1] + y * ey[1] };
      // Left when crossing from c's side: c left of a->b means b is on the left.
      const bool bLeft = cross(pa, pb, pc) > 0;
      Portal p{ {}, {}, pa, pb, a, b, bLeft ? b : a, bLeft ? a : b };
      const double clear = this->ClearFraction(a, b);
      const double ua = this->Blocked(a) ? clear : 0.0;
      const double ub = this->Blocked(b) ? 1.0 - clear : 1.0;
      const Vec2 sa = lerp(pa, pb, ua), sb = lerp(pa, pb, ub);
      p.Left = bLeft ? sb : sa;
      p.Right = bLeft ? sa : sb;
      portals.push_back(p);
      uv.V = { { a, b, d } };
      uv.P = { { pa, pb, pd } };
    }
    if (!uv.Has(t))
    {
      return false;
    }
    portals.push_back({ uv[t], uv[t], uv[t], uv[t], -1, -1, t, t });

    // The funnel (Mononen's "simple stupid funnel"); apexes as (portal, left side?).
    auto area = [](const Vec2& a, const Vec2& b, const Vec2& c) {
      return (c[0] - a[0]) * (b[1] - a[1]) - (b[0] - a[0]) * (c[1] - a[1]);
    };
    auto same = [](const Vec2& a, const Vec2& b) {
      return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) < 1e-12;
    };
    std::vector<std::pair<size_t, bool>> apexes{ { 0, true } };
    Vec2 apex = portals[0].Left, left = apex, right = apex;
    size_t leftIndex = 0, rightIndex = 0;
    // One side crossed the other: its end becomes the next apex, and the funnel starts again.
    auto restartAt = [&](size_t index, bool onLeft) {
      apexes.push_back({ index, onLeft });
      apex = onLeft ? left : right;
      left = right = apex;
      leftIndex = rightIndex = index;
      return index;
    };
    for (size_t i = 1; i < portals.size(); ++i)
    {
      const Vec2 l = portals[i].Left, r = portals[i].Right;
      if (area(apex, right, r) <= 0.0)
      {
        if (same(apex, right) || area(apex, left, r) > 0.0)
        {
          right = r;
          rightIndex = i;
        }
        else
        {
          i = restartAt(leftIndex, true);
          continue;
        }
      }
      if (area(apex, left, l) >= 0.0)
      {
        if (same(apex, left) || area(apex, right, l) < 0.0)
        {
          left = l;
          leftIndex = i;
        }
        else
        {
          i = restartAt(rightIndex, false);
          continue;
        }
      }
    }
    apexes.push_back({ portals.size() - 1, true });

    // Back onto the mesh: each apex, and where each straight piece crosses each portal.
    auto crossing = [&](const Portal& p, double u) { return this->Place(p.VA, p.VB, u); };
    auto add = [&](const PathPoint& p) {
      if (!out.empty() && out.back().B < 0 && p.B < 0 && out.back().A == p.A)
      {
        return;
      }
      out.push_back(p);
    };
    auto apexPoint = [&](const std::pair<size_t, bool>& a) -> Vec2 {
      return a.second ? portals[a.first].Left : portals[a.first].Right;
    };
    out.clear();
    flipAt.clear();
    add({ s, -1, 0.0 });
    for (size_t q = 0; q + 1 < apexes.size(); ++q)
    {
      const Vec2 from = apexPoint(apexes[q]), to = apexPoint(apexes[q + 1]);
      for (size_t i = apexes[q].first + 1; i < apexes[q + 1].first; ++i)
      {
        const Portal& p = portals[i];
        // Where from-to meets the line A-B, as a fraction from A.
        const double den = cross({ 0.0, 0.0 }, { to[0] - from[0], to[1] - from[1] },
          { p.B[0] - p.A[0], p.B[1] - p.A[1] });
        double u = 0.5;
        if (std::abs(den) > 1e-300)
        {
          u = cross({ 0.0, 0.0 }, { p.A[0] - from[0], p.A[1] - from[1] },
                { to[0] - from[0], to[1] - from[1] }) / den;
        }
        add(crossing(p, u));
      }
      if (q + 2 < apexes.size())
      {
        const Portal& p = portals[apexes[q + 1].first];
        const vtkIdType v = apexes[q + 1].second ? p.VLeft : p.VRight;
        const bool shrunk = this->Blocked(v);
        add(shrunk ? crossing(p, v == p.VA ? 0.0 : 1.0) : PathPoint{ v, -1, 0.0 });
        if (!shrunk)
        {
          // The angle on the other side of v: its total angle minus the path's angle on the
          // strip's side (the reflex one, at a bend of the funnel).
          const Vec2 at = apexPoint(apexes[q + 1]);
          const Vec2 next = apexPoint(apexes[q + 2]);
          const double ax = from[0] - at[0], ay = from[1] - at[1];
          const double bx = next[0] - at[0], by = next[1] - at[1];
          const double inside = std::atan2(std::abs(ax * by - ay * bx), ax * bx + ay * by);
          const double total = this->TotalAngle(v);
          if (total - (2.0 * vtkMath::Pi() - inside) < vtkMath::Pi() - 1e-9)
          {
            flipAt.push_back(v);
          }
        }
      }
    }
    add({ t, -1, 0.0 });
    return true;
  }

  const CutMesh& Mesh;
  const SearchRequest& Request;
  double Clearance, Snap;
  mutable KeyIndex StripIndex; // Clean's, kept to reuse its memory
  mutable KeyIndex TotalAngleIndex; // vertex -> its place in TotalAngles
  mutable std::vector<double> TotalAngles;
};

std::string EdgeName(const vtkMIMeshBaseTopology* base, vtkIdType e)
{
  return "base edge " + std::to_string(e) + " (" + std::to_string(base->Edge(e).first) + "-" +
    std::to_string(base->Edge(e).second) + ")";
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshPatchPartition::vtkMIMeshPatchPartition()
  : InputIndex(0)
  , ConstructValidity(1)
  , SteinerPoints(3)
  , CorridorRings(8)
  , CoarseHeuristicWeight(1.2)
  , RefinedHeuristicWeight(1.03)
  , StraightenCurves(1)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkMIMeshPatchPartition::~vtkMIMeshPatchPartition() = default;

int vtkMIMeshPatchPartition::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

std::string vtkMIMeshPatchPartition::GetRepairReport() const
{
  std::string s;
  for (const auto& r : this->Repairs)
  {
    s += r + "\n";
  }
  return s;
}

std::string vtkMIMeshPatchPartition::GetValidationReport() const
{
  std::string s;
  for (const auto& p : this->Problems)
  {
    s += p + "\n";
  }
  return s;
}

//------------------------------------------------------------------------------
int vtkMIMeshPatchPartition::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using Clock = std::chrono::steady_clock;
  this->LastError.clear();
  this->Repairs.clear();
  this->Problems.clear();
  this->Conflicts.clear();
  this->CurveLengths.clear();
  this->NumberOfPatches = 0;
  this->TraceTime = this->CutTime = 0.0;
  this->CutFailures = 0;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* baseMesh = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* curvesOut = vtkPolyData::GetData(outputVector, 1);
  const int k = this->InputIndex;
  const std::string onInput = " on input " + std::to_string(k);
  auto fail = [&](const std::string& message) {
    curvesOut->Initialize();
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message);
  };
  if (!input || !baseMesh)
  {
    return fail("the partition needs an input mesh (port 0) and a base mesh (port 1)");
  }
  auto* corresponding = vtkIdTypeArray::SafeDownCast(
    baseMesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  if (!corresponding)
  {
    return fail(std::string("the base mesh has no ") + vtkMIMeshArrayNames::CorrespondingVertex() +
      " array (read it with vtkMIMeshBaseMeshReader)");
  }
  if (k >= corresponding->GetNumberOfComponents())
  {
    return fail("input " + std::to_string(k) + " does not exist: the base mesh has " +
      std::to_string(corresponding->GetNumberOfComponents()) + " inputs");
  }
  std::string name = "input " + std::to_string(k);
  if (auto* source = vtkStringArray::SafeDownCast(
        input->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::SourceFile())))
  {
    name = source->GetValue(0);
  }
  const vtkMIMeshCheck::Result check = vtkMIMeshCheck::Analyze(input);
  if (!check.IsMorphable() || check.NonTriangles > 0)
  {
    return fail(name + ": " + (check.NonTriangles ? "faces are not all triangles (triangulate first)" : check.Defects()));
  }
  vtkNew<vtkMIMeshBaseTopology> base;
  if (!base->Build(baseMesh))
  {
    return fail("the base mesh is not valid: " + base->GetLastError());
  }

  // The cut mesh starts as S^k.
  CutMesh mesh;
  const vtkIdType n0 = input->GetNumberOfPoints();
  for (vtkIdType v = 0; v < n0; ++v)
  {
    Point p;
    input->GetPoint(v, p.data());
    mesh.AddVertex(p);
  }
  {
    auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
    vtkIdType npts;
    const vtkIdType* pts;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      it->GetCurrentCell(npts, pts);
      mesh.AddFace(pts[0], pts[1], pts[2]);
    }
  }
  const vtkIdType nb = base->GetNumberOfVertices();
  std::vector<vtkIdType> cornerOf(nb);
  for (vtkIdType b = 0; b < nb; ++b)
  {
    const vtkIdType v = corresponding->GetTypedComponent(b, k);
    if (v < 0 || v >= n0)
    {
      return fail("base vertex " + std::to_string(b) + onInput + ": vertex id " + std::to_string(v) +
        " is out of range (" + name + " has " + std::to_string(n0) + " vertices)");
    }
    if (mesh.Corner[v] >= 0)
    {
      return fail("base vertices " + std::to_string(mesh.Corner[v]) + " and " + std::to_string(b) +
        " both sit on vertex " + std::to_string(v) + onInput);
    }
    mesh.Corner[v] = b;
    cornerOf[b] = v;
  }

  // Each base edge's waypoints on S^k: corner, mid-points, corner, smaller base vertex first.
  const vtkIdType ne = base->GetNumberOfEdges();
  std::vector<std::vector<vtkIdType>> waypoints(ne);
  std::vector<char> reserved(n0, 0);
  std::vector<vtkIdType> reservedBy(n0, -1);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    waypoints[e] = { cornerOf[base->Edge(e).first] };
  }
  if (auto* mid = vtkIdTypeArray::SafeDownCast(
        baseMesh->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::EdgeMidPoints())))
  {
    std::vector<std::vector<vtkIdType>> given(ne);
    std::vector<char> reversed(ne, 0);
    for (vtkIdType i = 0; i < mid->GetNumberOfTuples(); ++i)
    {
      vtkIdType t[4];
      mid->GetTypedTuple(i, t);
      if (t[2] != k)
      {
        continue;
      }
      const vtkIdType e = base->FindEdge(t[0], t[1]);
      if (e < 0 || t[3] < 0 || t[3] >= n0 || mesh.Corner[t[3]] >= 0 || reserved[t[3]])
      {
        return fail("mid-point " + std::to_string(t[3]) + " of base edge " + std::to_string(t[0]) + "-" +
          std::to_string(t[1]) + onInput + " is not valid");
      }
      given[e].push_back(t[3]);
      reversed[e] = t[0] > t[1];
      reserved[t[3]] = 1;
      reservedBy[t[3]] = e;
    }
    for (vtkIdType e = 0; e < ne; ++e)
    {
      if (reversed[e])
      {
        std::reverse(given[e].begin(), given[e].end());
      }
      waypoints[e].insert(waypoints[e].end(), given[e].begin(), given[e].end());
    }
  }
  for (vtkIdType e = 0; e < ne; ++e)
  {
    waypoints[e].push_back(cornerOf[base->Edge(e).second]);
  }

  // 1. Order: spanning tree (Kruskal, shortest first), then the others, shortest first.
  std::vector<double> estimate(ne, 0.0);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    for (size_t i = 1; i < waypoints[e].size(); ++i)
    {
      estimate[e] += Distance(mesh.P[waypoints[e][i - 1]], mesh.P[waypoints[e][i]]);
    }
  }
  std::vector<vtkIdType> byLength(ne);
  std::iota(byLength.begin(), byLength.end(), vtkIdType(0));
  std::stable_sort(byLength.begin(), byLength.end(),
    [&](vtkIdType a, vtkIdType b) { return estimate[a] < estimate[b]; });
  std::vector<vtkIdType> order;
  if (this->ConstructValidity)
  {
    std::vector<vtkIdType> parent(nb);
    std::iota(parent.begin(), parent.end(), vtkIdType(0));
    std::function<vtkIdType(vtkIdType)> find = [&](vtkIdType x) {
      return parent[x] == x ? x : parent[x] = find(parent[x]);
    };
    std::vector<char> inTree(ne, 0);
    for (vtkIdType e : byLength)
    {
      const vtkIdType a = find(base->Edge(e).first), b = find(base->Edge(e).second);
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
  }
  else
  {
    order = byLength;
  }

  // 2.-3. Trace and cut, curve by curve.
  mesh.Curves.assign(ne, {});
  std::vector<char> traced(ne, 0);
  // Steiner points are spread by length: an edge longer than the mean gets more of them.
  double meanEdge = 0.0;
  for (const auto& t : mesh.T)
  {
    for (int i = 0; i < 3; ++i)
    {
      meanEdge += Distance(mesh.P[t[i]], mesh.P[t[(i + 1) % 3]]) / (3.0 * double(mesh.T.size()));
    }
  }
  Tracer tracer(mesh, meanEdge);
  const auto traceStart = Clock::now();
  double cutSeconds = 0.0;
  const bool construct = this->ConstructValidity != 0;

  // Faces around corner `a` in which the curve of base edge e may leave it: the sector between
  // the traced curves that neighbour e in the base mesh's counter-clockwise order at a.
  auto sectorFaces = [&](vtkIdType e, vtkIdType a, std::vector<char>& allowed) {
    allowed.assign(mesh.T.size(), 0);
    const vtkIdType va = cornerOf[a];
    const auto& ring = base->Ring(a);
    const vtkIdType other = base->Edge(e).first == a ? base->Edge(e).second : base->Edge(e).first;
    const auto j = std::find(ring.begin(), ring.end(), other) - ring.begin();
    const auto d = static_cast<std::ptrdiff_t>(ring.size());
    // The first mesh vertex after the corner on the curve of a traced neighbour edge.
    auto firstStep = [&](vtkIdType neighbour) -> vtkIdType {
      const vtkIdType ce = base->FindEdge(a, neighbour);
      if (ce < 0 || !traced[ce])
      {
        return -1;
      }
      const auto& c = mesh.Curves[ce];
      return c.front() == va ? c[1] : c[c.size() - 2];
    };
    vtkIdType prev = -1, next = -1;
    int tracedCount = 0;
    for (std::ptrdiff_t s = 1; s < d; ++s)
    {
      if (prev < 0)
      {
        prev = firstStep(ring[(j - s + d) % d]);
      }
      if (next < 0)
      {
        next = firstStep(ring[(j + s) % d]);
      }
    }
    for (vtkIdType nbr : ring)
    {
      tracedCount += firstStep(nbr) >= 0 ? 1 : 0;
    }
    const auto faces = mesh.Ring(va, tracedCount >= 2 ? prev : -1);
    for (const auto& f : faces)
    {
      allowed[f[0]] = 1;
      if (tracedCount >= 2 && f[2] == next)
      {
        break;
      }
    }
  };

  auto traceSegment = [&](vtkIdType e, vtkIdType from, vtkIdType to, bool atStart, bool atEnd,
                        std::vector<PathPoint>& result) -> bool {
    std::vector<Node> path;
    std::vector<char> sourceFaces, targetFaces;
    SearchRequest r;
    r.Source = from;
    r.Target = to;
    r.Block = construct;
    r.HeuristicWeight = this->CoarseHeuristicWeight;
    r.Reserved = construct ? &reserved : nullptr;
    if (construct && atStart)
    {
      sectorFaces(e, base->Edge(e).first, sourceFaces);
      r.SourceFaces = &sourceFaces;
    }
    if (construct && atEnd)
    {
      sectorFaces(e, base->Edge(e).second, targetFaces);
      r.TargetFaces = &targetFaces;
    }
    // Kanai-Suzuki selective refinement: a coarse graph over the whole mesh (the mesh edges;
    // one Steiner point per edge where that is closed off, as at a corner whose neighbours
    // are all on curves), then finer graphs in corridors around the path found.
    r.Steiner = 0;
    path = tracer.Search(r);
    if (path.empty())
    {
      // Repair: no path along the mesh edges (its corner's sector, or a gap between curves,
      // is closed off by vertices of curves already traced): the graph gains a point inside
      // every edge, so the curve may cross faces there.
      r.Steiner = 1;
      path = tracer.Search(r);
      if (!path.empty())
      {
        this->Repairs.push_back(EdgeName(base, e) + onInput +
          ": no path along the mesh edges (closed off by other curves), traced across faces");
      }
    }
    if (path.empty())
    {
      return false;
    }
    std::vector<char> corridor;
    std::vector<char> near; // ring + 1 of each vertex in the corridor, 0 outside
    std::vector<vtkIdType> frontier, grown;
    // The faces of every vertex within `rings` - 1 rings of p's vertices. A face is marked when
    // a ring grows through it, which sets `near` for all its corners: met again, it has nothing
    // more to give.
    auto corridorAround = [&](const std::vector<PathPoint>& p, int rings) {
      near.assign(mesh.P.size(), 0);
      corridor.assign(mesh.T.size(), 0);
      frontier.clear();
      for (const PathPoint& n : p)
      {
        for (vtkIdType v : { n.A, n.B })
        {
          if (v >= 0 && !near[v])
          {
            near[v] = 1;
            frontier.push_back(v);
          }
        }
      }
      for (int ring = 1; ring < rings; ++ring)
      {
        grown.clear();
        for (vtkIdType v : frontier)
        {
          mesh.ForFaces(v, [&](vtkIdType f) {
            if (corridor[f])
            {
              return;
            }
            corridor[f] = 1;
            for (vtkIdType w : mesh.T[f])
            {
              if (!near[w])
              {
                near[w] = static_cast<char>(ring + 1);
                grown.push_back(w);
              }
            }
          });
        }
        frontier.swap(grown);
      }
      // The outermost ring was not grown from.
      for (vtkIdType v : frontier)
      {
        mesh.ForFaces(v, [&](vtkIdType f) { corridor[f] = 1; });
      }
    };
    // Each search's path is shortened exactly in its strip of faces (Straightener). Then one
    // refined search, with SteinerPoints per edge in a corridor of CorridorRings around the
    // shortened path, shortened in turn; the shorter of the two is kept. (The coarse graph can
    // settle in the wrong valley where two routes differ by a few percent; the refined graph
    // in a wide corridor finds the right one.)
    Straightener straightener(mesh, r, meanEdge);
    auto finish = [&](const std::vector<Node>& p) {
      std::vector<PathPoint> points;
      for (const Node& n : p)
      {
        points.push_back({ n.A, n.B, Tracer::Fraction(n) });
      }
      if (this->StraightenCurves)
      {
        std::vector<PathPoint> straight = straightener.Run(points);
        if (!straight.empty() && straightener.Length(straight) < straightener.Length(points))
        {
          points.swap(straight);
        }
      }
      return points;
    };
    // The refined search around `best`; its shortened path replaces `best` when shorter.
    // True when the refined path came near the corridor's rim (within two rings), where a
    // shorter one may lie outside: then the caller searches again around the new path.
    auto refine = [&](std::vector<PathPoint>& best) {
      if (this->SteinerPoints <= 0)
      {
        return false;
      }
      corridorAround(best, this->CorridorRings);
      SearchRequest fine = r;
      fine.Corridor = &corridor;
      fine.Steiner = this->SteinerPoints;
      fine.HeuristicWeight = this->RefinedHeuristicWeight;
      const std::vector<Node> refined = tracer.Search(fine);
      if (refined.empty())
      {
        return false;
      }
      int rim = 0;
      for (const Node& n : refined)
      {
        rim = std::max<int>(rim, near[n.A]);
        rim = std::max<int>(rim, n.B >= 0 ? near[n.B] : 0);
      }
      std::vector<PathPoint> candidate = finish(refined);
      if (straightener.Length(candidate) < straightener.Length(best))
      {
        best.swap(candidate);
        return rim >= this->CorridorRings - 1;
      }
      return false;
    };
    result = finish(path);
    // Again around the new path while the last one ran near the corridor's rim (the coarse
    // path can lie several rings off the valley the refined graph finds), at most 4 times.
    for (int pass = 0; pass < 4; ++pass)
    {
      if (!refine(result))
      {
        break;
      }
    }
    result = straightener.Shortcut(straightener.Regularize(result));
    return true;
  };

  // Cuts a traced path into the mesh; returns its vertices.
  auto cut = [&](const std::vector<PathPoint>& path) {
    std::vector<vtkIdType> verts;
    // Points inserted so far on each original edge: (fraction from the smaller end, vertex).
    std::unordered_map<std::uint64_t, std::vector<std::pair<double, vtkIdType>>> inserted;
    for (const PathPoint& n : path)
    {
      if (n.B < 0)
      {
        verts.push_back(n.A);
        continue;
      }
      const double t = n.S;
      auto& on = inserted[EdgeKey(n.A, n.B)];
      double lo = 0.0, hi = 1.0;
      vtkIdType vlo = n.A, vhi = n.B;
      for (const auto& [s, v] : on)
      {
        if (s < t && s > lo)
        {
          lo = s;
          vlo = v;
        }
        if (s > t && s < hi)
        {
          hi = s;
          vhi = v;
        }
      }
      const vtkIdType v = mesh.SplitEdge(vlo, vhi, (t - lo) / (hi - lo));
      on.push_back({ t, v });
      verts.push_back(v);
    }
    // Each segment must be an edge now; where a face was split twice it may not be yet.
    std::vector<vtkIdType> chained;
    for (size_t j = 0; j < verts.size(); ++j)
    {
      if (j > 0 && mesh.FacesOfEdge(chained.back(), verts[j]).empty())
      {
        for (vtkIdType v : mesh.InsertSegment(chained.back(), verts[j]))
        {
          chained.push_back(v);
        }
      }
      chained.push_back(verts[j]);
    }
    for (size_t j = 1; j < chained.size(); ++j)
    {
      if (mesh.FacesOfEdge(chained[j - 1], chained[j]).empty())
      {
        this->CutFailures++;
      }
    }
    return chained;
  };

  // One pass: a curve that finds no valid region is not retried later, since every later
  // curve only blocks more (and narrows its corners' sectors); all such curves are named.
  std::vector<vtkIdType> failed;
  for (vtkIdType e : order)
  {
    std::vector<vtkIdType> curve;
    bool ok = true;
    const auto& w = waypoints[e];
    for (size_t i = 0; i + 1 < w.size() && ok; ++i)
    {
      std::vector<PathPoint> path;
      ok = traceSegment(e, w[i], w[i + 1], i == 0, i + 2 == w.size(), path);
      if (!ok)
      {
        break;
      }
      const auto cutStart = Clock::now();
      auto verts = cut(path);
      cutSeconds += std::chrono::duration<double>(Clock::now() - cutStart).count();
      curve.insert(curve.end(), verts.begin() + (curve.empty() ? 0 : 1), verts.end());
      // Mark at once: the next segment of this curve must not cross this one.
      for (size_t j = 0; j < verts.size(); ++j)
      {
        const vtkIdType v = verts[j];
        if (mesh.Corner[v] < 0)
        {
          mesh.VertexCurves[v].push_back(e);
        }
        if (j > 0)
        {
          mesh.CurveEdges[EdgeKey(verts[j - 1], v)].push_back(e);
        }
      }
    }
    if (!ok)
    {
      failed.push_back(e);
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
    this->UpdateProgress(0.9 * double(std::count(traced.begin(), traced.end(), 1)) / double(ne));
    if (this->GetAbortExecute())
    {
      return fail("aborted");
    }
  }
  this->TraceTime = std::chrono::duration<double>(Clock::now() - traceStart).count() - cutSeconds;
  if (this->CutFailures > 0)
  {
    return fail(name + onInput + ": " + std::to_string(this->CutFailures) +
      " curve segments could not be cut into the mesh (an internal error; please report it)");
  }
  if (!failed.empty())
  {
    std::string s;
    bool throughMidPoints = false;
    for (vtkIdType e : failed)
    {
      s += (s.empty() ? "" : "; ") + EdgeName(base, e);
      throughMidPoints = throughMidPoints || waypoints[e].size() > 2;
    }
    return fail(name + onInput + ": no valid curve for " + s +
      ": the region where it must run is closed off by other curves" +
      (throughMidPoints ? " (check that its mid-points lie between the patches on either side of it)"
                        : " (add mid-points to this edge or move its corners)"));
  }

  // Curve lengths, known before validation (so that they can be measured in any mode).
  this->CurveLengths.assign(ne, 0.0);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const auto& seq = mesh.Curves[e];
    for (size_t i = 1; i < seq.size(); ++i)
    {
      this->CurveLengths[e] += Distance(mesh.P[seq[i - 1]], mesh.P[seq[i]]);
    }
  }

  // 5. Validate and gather.
  const auto gatherStart = Clock::now();
  // Curves sharing vertices or edges, or passing through other corners.
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(mesh.P.size()); ++v)
  {
    const auto& c = mesh.VertexCurves[v];
    if (c.size() < 2)
    {
      continue;
    }
    for (size_t i = 0; i < c.size(); ++i)
    {
      for (size_t j = i + 1; j < c.size(); ++j)
      {
        // Around v: do the neighbours of c[j] lie on both sides of c[i]?
        auto neighbours = [&](vtkIdType e) {
          const auto& seq = mesh.Curves[e];
          const auto at = std::find(seq.begin(), seq.end(), v) - seq.begin();
          return std::make_pair(seq[at - 1], seq[at + 1]);
        };
        const auto [p1, n1] = neighbours(c[i]);
        const auto [p2, n2] = neighbours(c[j]);
        const std::string both = EdgeName(base, c[i]) + " and " + EdgeName(base, c[j]) + onInput;
        this->Conflicts.emplace_back(std::min(c[i], c[j]), std::max(c[i], c[j]));
        if (p2 == p1 || p2 == n1 || n2 == p1 || n2 == n1)
        {
          this->Problems.push_back(both + " share a mesh edge at vertex " + std::to_string(v));
          continue;
        }
        const auto ring = mesh.Ring(v, p1);
        int side = 0, sideP2 = -1, sideN2 = -1;
        for (const auto& f : ring)
        {
          if (f[1] == n1)
          {
            side = 1;
          }
          if (f[1] == p2)
          {
            sideP2 = side;
          }
          if (f[1] == n2)
          {
            sideN2 = side;
          }
        }
        this->Problems.push_back(both + (sideP2 != sideN2 ? " cross at vertex " : " touch at vertex ") +
          std::to_string(v) + ", which is not a common endpoint");
      }
    }
  }
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const auto& seq = mesh.Curves[e];
    for (size_t i = 1; i + 1 < seq.size(); ++i)
    {
      if (mesh.Corner[seq[i]] >= 0)
      {
        this->Problems.push_back(EdgeName(base, e) + onInput + " passes through the corner of base vertex " +
          std::to_string(mesh.Corner[seq[i]]));
      }
    }
  }
  // Cyclic order at corners.
  for (vtkIdType b = 0; b < nb; ++b)
  {
    const vtkIdType va = cornerOf[b];
    std::vector<vtkIdType> found;
    for (const auto& f : mesh.Ring(va))
    {
      const auto it = mesh.CurveEdges.find(EdgeKey(va, f[1]));
      if (it == mesh.CurveEdges.end())
      {
        continue;
      }
      for (vtkIdType e : it->second)
      {
        if (base->Edge(e).first == b || base->Edge(e).second == b)
        {
          found.push_back(base->Edge(e).first == b ? base->Edge(e).second : base->Edge(e).first);
        }
      }
    }
    std::vector<vtkIdType> expected = base->Ring(b);
    bool same = found.size() == expected.size();
    if (same && !found.empty())
    {
      const auto start = std::find(found.begin(), found.end(), expected[0]);
      same = start != found.end();
      if (same)
      {
        std::rotate(found.begin(), start, found.end());
        same = found == expected;
      }
    }
    if (!same && found.size() == expected.size())
    {
      // Curves out of place around b are in each other's way.
      std::vector<vtkIdType> misplaced;
      for (size_t i = 0; i < found.size(); ++i)
      {
        if (found[i] != expected[i])
        {
          misplaced.push_back(base->FindEdge(b, expected[i]));
        }
      }
      for (size_t i = 0; i < misplaced.size(); ++i)
      {
        for (size_t j = i + 1; j < misplaced.size(); ++j)
        {
          this->Conflicts.emplace_back(std::min(misplaced[i], misplaced[j]), std::max(misplaced[i], misplaced[j]));
        }
      }
    }
    if (!same)
    {
      auto list = [](const std::vector<vtkIdType>& l) {
        std::string s;
        for (vtkIdType x : l)
        {
          s += (s.empty() ? "" : ", ") + std::to_string(x);
        }
        return "(" + s + ")";
      };
      this->Problems.push_back("at base vertex " + std::to_string(b) + onInput +
        " the curves leave towards base vertices " + list(found) +
        " counter-clockwise, but the base mesh has " + list(expected));
    }
  }

  std::sort(this->Conflicts.begin(), this->Conflicts.end());
  this->Conflicts.erase(std::unique(this->Conflicts.begin(), this->Conflicts.end()), this->Conflicts.end());

  // Patches: faces connected across edges that are no curve.
  std::vector<vtkIdType> alive;
  std::vector<vtkIdType> compact(mesh.T.size(), -1);
  for (vtkIdType f = 0; f < static_cast<vtkIdType>(mesh.T.size()); ++f)
  {
    if (mesh.Alive[f])
    {
      compact[f] = static_cast<vtkIdType>(alive.size());
      alive.push_back(f);
    }
  }
  std::vector<vtkIdType> component(alive.size(), -1);
  vtkIdType components = 0;
  std::vector<vtkIdType> patchOf;
  const vtkIdType nf = base->GetNumberOfFaces();
  std::vector<vtkIdType> faceComponent(nf, -1);
  for (size_t start = 0; start < alive.size(); ++start)
  {
    if (component[start] >= 0)
    {
      continue;
    }
    const vtkIdType id = components++;
    std::vector<vtkIdType> stack{ static_cast<vtkIdType>(start) };
    component[start] = id;
    std::set<vtkIdType> candidates, boundaryCurves;
    std::set<std::uint64_t> edges;
    std::set<vtkIdType> vertices;
    vtkIdType faces = 0;
    while (!stack.empty())
    {
      const vtkIdType c = stack.back();
      stack.pop_back();
      ++faces;
      const auto& t = mesh.T[alive[c]];
      for (int i = 0; i < 3; ++i)
      {
        const vtkIdType u = t[i], w = t[(i + 1) % 3];
        vertices.insert(u);
        edges.insert(EdgeKey(u, w));
        const auto curve = mesh.CurveEdges.find(EdgeKey(u, w));
        if (curve != mesh.CurveEdges.end())
        {
          for (vtkIdType e : curve->second)
          {
            boundaryCurves.insert(e);
            const auto& seq = mesh.Curves[e];
            const auto at = std::find(seq.begin(), seq.end(), u) - seq.begin();
            const bool forward = at + 1 < static_cast<std::ptrdiff_t>(seq.size()) && seq[at + 1] == w;
            candidates.insert(forward ? base->EdgeFaces(e).first : base->EdgeFaces(e).second);
          }
          continue;
        }
        for (vtkIdType g : mesh.FacesOfEdge(u, w))
        {
          const vtkIdType cg = compact[g];
          if (cg >= 0 && component[cg] < 0)
          {
            component[cg] = id;
            stack.push_back(cg);
          }
        }
      }
    }
    const vtkIdType chi = static_cast<vtkIdType>(vertices.size()) - static_cast<vtkIdType>(edges.size()) + faces;
    vtkIdType patch = candidates.size() == 1 ? *candidates.begin() : -1;
    std::string curvesText;
    for (vtkIdType e : boundaryCurves)
    {
      curvesText += (curvesText.empty() ? "" : ", ") + std::to_string(e);
    }
    if (patch < 0)
    {
      std::string facesText;
      for (vtkIdType f : candidates)
      {
        facesText += (facesText.empty() ? "" : ", ") + std::to_string(f);
      }
      this->Problems.push_back("a region" + onInput + " bounded by base edges (" + curvesText +
        ") belongs to " + (candidates.empty() ? std::string("no base face") : "base faces (" + facesText + ")") +
        ": it must be one patch");
    }
    else
    {
      const auto& fe = base->FaceEdges(patch);
      const std::set<vtkIdType> expected(fe.begin(), fe.end());
      if (boundaryCurves != expected)
      {
        this->Problems.push_back("the patch of base face " + std::to_string(patch) + onInput +
          " is bounded by base edges (" + curvesText + ") instead of its three (" + std::to_string(fe[0]) +
          ", " + std::to_string(fe[1]) + ", " + std::to_string(fe[2]) + ")");
      }
      if (chi != 1)
      {
        this->Problems.push_back("the patch of base face " + std::to_string(patch) + onInput +
          " is not a disk (V - E + F = " + std::to_string(chi) + ")");
      }
      if (faceComponent[patch] >= 0)
      {
        this->Problems.push_back("base face " + std::to_string(patch) + onInput + " has more than one patch");
      }
      faceComponent[patch] = id;
    }
    patchOf.push_back(patch);
  }
  for (vtkIdType f = 0; f < nf; ++f)
  {
    if (faceComponent[f] < 0)
    {
      this->Problems.push_back("base face " + std::to_string(f) + onInput + " has no patch");
    }
  }
  this->CutTime = cutSeconds + std::chrono::duration<double>(Clock::now() - gatherStart).count();
  if (!this->Problems.empty())
  {
    std::string first = this->Problems[0];
    return fail(name + ": the partition is not valid: " + first +
      (this->Problems.size() > 1 ? " (and " + std::to_string(this->Problems.size() - 1) + " more problems)" : ""));
  }
  this->NumberOfPatches = nf;

  // Outputs.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.P.size()));
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(mesh.P.size()); ++v)
  {
    points->SetPoint(v, mesh.P[v].data());
  }
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdTypeArray> patchIds;
  patchIds->SetName(vtkMIMeshArrayNames::PatchId());
  patchIds->SetNumberOfTuples(static_cast<vtkIdType>(alive.size()));
  for (size_t c = 0; c < alive.size(); ++c)
  {
    const auto& t = mesh.T[alive[c]];
    polys->InsertNextCell({ t[0], t[1], t[2] });
    patchIds->SetValue(static_cast<vtkIdType>(c), patchOf[component[c]]);
  }
  vtkNew<vtkIdTypeArray> cornerIds, curveIds;
  cornerIds->SetName(vtkMIMeshArrayNames::CornerId());
  curveIds->SetName(vtkMIMeshArrayNames::CurveId());
  cornerIds->SetNumberOfTuples(static_cast<vtkIdType>(mesh.P.size()));
  curveIds->SetNumberOfTuples(static_cast<vtkIdType>(mesh.P.size()));
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(mesh.P.size()); ++v)
  {
    cornerIds->SetValue(v, mesh.Corner[v]);
    curveIds->SetValue(v, mesh.Corner[v] < 0 && !mesh.VertexCurves[v].empty() ? mesh.VertexCurves[v][0] : -1);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetCellData()->AddArray(patchIds);
  output->GetPointData()->AddArray(cornerIds);
  output->GetPointData()->AddArray(curveIds);
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(input->GetFieldData());
  vtkNew<vtkIntArray> inputIndex;
  inputIndex->SetName(vtkMIMeshArrayNames::InputIndex());
  inputIndex->InsertNextValue(k);
  fieldData->AddArray(inputIndex);
  output->SetFieldData(fieldData);

  vtkNew<vtkPoints> curvePoints;
  curvePoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> edgeIds;
  edgeIds->SetName(vtkMIMeshArrayNames::BaseEdgeId());
  vtkNew<vtkDoubleArray> lengths;
  lengths->SetName("mimesh.CurveLength");
  for (vtkIdType e = 0; e < ne; ++e)
  {
    const auto& seq = mesh.Curves[e];
    lines->InsertNextCell(static_cast<vtkIdType>(seq.size()));
    for (size_t i = 0; i < seq.size(); ++i)
    {
      lines->InsertCellPoint(curvePoints->InsertNextPoint(mesh.P[seq[i]].data()));
    }
    edgeIds->InsertNextValue(e);
    lengths->InsertNextValue(this->CurveLengths[e]);
  }
  curvesOut->SetPoints(curvePoints);
  curvesOut->SetLines(lines);
  curvesOut->GetCellData()->AddArray(edgeIds);
  curvesOut->GetCellData()->AddArray(lengths);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMIMeshPatchPartition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InputIndex: " << this->InputIndex << "\n";
  os << indent << "ConstructValidity: " << this->ConstructValidity << "\n";
  os << indent << "SteinerPoints: " << this->SteinerPoints << "\n";
  os << indent << "CorridorRings: " << this->CorridorRings << "\n";
  os << indent << "CoarseHeuristicWeight: " << this->CoarseHeuristicWeight << "\n";
  os << indent << "RefinedHeuristicWeight: " << this->RefinedHeuristicWeight << "\n";
  os << indent << "StraightenCurves: " << this->StraightenCurves << "\n";
}
