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
#include <queue>
#include <set>
#include <sstream>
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
  std::vector<std::vector<vtkIdType>> VF; // faces around each vertex, dead ones included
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

  void ForFaces(vtkIdType v, const std::function<void(vtkIdType)>& f) const
  {
    for (vtkIdType face : this->VF[v])
    {
      if (this->Alive[face])
      {
        f(face);
      }
    }
  }

  std::vector<vtkIdType> FacesOfEdge(vtkIdType a, vtkIdType b) const
  {
    std::vector<vtkIdType> out;
    for (vtkIdType f : this->VF[a])
    {
      const auto& t = this->T[f];
      if (this->Alive[f] && (t[0] == b || t[1] == b || t[2] == b))
      {
        out.push_back(f);
      }
    }
    return out;
  }

  bool IsCurveEdge(vtkIdType a, vtkIdType b) const { return this->CurveEdges.count(EdgeKey(a, b)) > 0; }

  // Inserts a vertex on edge (a, b) at fraction s from a and splits the faces on both sides.
  vtkIdType SplitEdge(vtkIdType a, vtkIdType b, double s)
  {
    Point p;
    for (int c = 0; c < 3; ++c)
    {
      p[c] = this->P[a][c] + s * (this->P[b][c] - this->P[a][c]);
    }
    const vtkIdType v = this->AddVertex(p);
    for (vtkIdType f : this->FacesOfEdge(a, b))
    {
      auto t = this->T[f];
      // Rotate so that the edge is t[0] -> t[1] in the face's own order.
      while (!((t[0] == a && t[1] == b) || (t[0] == b && t[1] == a)))
      {
        std::rotate(t.begin(), t.begin() + 1, t.end());
      }
      this->Alive[f] = 0;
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
      const std::vector<vtkIdType> around = this->VF[at]; // SplitEdge appends to VF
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
  int I;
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
};

class Tracer
{
public:
  explicit Tracer(const CutMesh& mesh)
    : Mesh(mesh)
  {
  }

  // Shortest path as nodes from source to target; empty when there is none.
  std::vector<Node> Search(const SearchRequest& r)
  {
    this->Nodes.clear();
    this->EdgeBase.clear();
    // Vertex nodes are allocated lazily too, through a map, so the cost follows the region.
    std::unordered_map<vtkIdType, int> vertexNode;
    auto nodeOfVertex = [&](vtkIdType v) {
      const auto [it, fresh] = vertexNode.emplace(v, static_cast<int>(this->Nodes.size()));
      if (fresh)
      {
        this->Nodes.push_back({ v, -1, 0 });
      }
      return it->second;
    };
    auto steinerBase = [&](vtkIdType a, vtkIdType b) {
      const auto key = EdgeKey(a, b);
      const auto [it, fresh] = this->EdgeBase.emplace(key, static_cast<int>(this->Nodes.size()));
      if (fresh)
      {
        for (int i = 1; i <= r.Steiner; ++i)
        {
          this->Nodes.push_back({ std::min(a, b), std::max(a, b), i });
        }
      }
      return it->second;
    };
    auto blocked = [&](int n) {
      const Node& x = this->Nodes[n];
      if (!r.Block)
      {
        return false;
      }
      if (x.B < 0)
      {
        if (x.A == r.Source || x.A == r.Target)
        {
          return false;
        }
        return this->Mesh.Corner[x.A] >= 0 || !this->Mesh.VertexCurves[x.A].empty() ||
          (r.Reserved && x.A < static_cast<vtkIdType>(r.Reserved->size()) && (*r.Reserved)[x.A]);
      }
      return this->Mesh.IsCurveEdge(x.A, x.B);
    };
    const Point target = this->Mesh.P[r.Target];
    std::vector<double> dist;
    std::vector<int> parent;
    std::vector<char> done;
    auto grow = [&]() {
      dist.resize(this->Nodes.size(), std::numeric_limits<double>::infinity());
      parent.resize(this->Nodes.size(), -1);
      done.resize(this->Nodes.size(), 0);
    };
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    const int source = nodeOfVertex(r.Source);
    grow();
    dist[source] = 0.0;
    queue.push({ Distance(this->Mesh.P[r.Source], target), source });
    int goal = -1;
    std::vector<int> faceNodes;
    while (!queue.empty())
    {
      const int n = queue.top().second;
      queue.pop();
      if (done[n])
      {
        continue;
      }
      done[n] = 1;
      const Node here = this->Nodes[n];
      if (here.B < 0 && here.A == r.Target)
      {
        goal = n;
        break;
      }
      const Point pn = this->Position(here, r.Steiner);
      auto relaxFace = [&](vtkIdType f) {
        if (r.Corridor && !(*r.Corridor)[f])
        {
          return;
        }
        if (here.B < 0 && here.A == r.Source && r.SourceFaces && !(*r.SourceFaces)[f])
        {
          return;
        }
        const auto& t = this->Mesh.T[f];
        faceNodes.clear();
        for (int i = 0; i < 3; ++i)
        {
          faceNodes.push_back(nodeOfVertex(t[i]));
        }
        if (r.Steiner > 0)
        {
          for (int i = 0; i < 3; ++i)
          {
            const int base = steinerBase(t[i], t[(i + 1) % 3]);
            for (int s = 0; s < r.Steiner; ++s)
            {
              faceNodes.push_back(base + s);
            }
          }
        }
        grow();
        for (int q : faceNodes)
        {
          if (q == n || done[q] || blocked(q))
          {
            continue;
          }
          const Node& there = this->Nodes[q];
          if (there.B < 0 && there.A == r.Target && r.TargetFaces && !(*r.TargetFaces)[f])
          {
            continue;
          }
          const Point pq = this->Position(there, r.Steiner);
          const double d = dist[n] + Distance(pn, pq);
          if (d < dist[q])
          {
            dist[q] = d;
            parent[q] = n;
            queue.push({ d + Distance(pq, target), q });
          }
        }
      };
      if (here.B < 0)
      {
        this->Mesh.ForFaces(here.A, relaxFace);
      }
      else
      {
        for (vtkIdType f : this->Mesh.FacesOfEdge(here.A, here.B))
        {
          relaxFace(f);
        }
      }
    }
    std::vector<Node> path;
    for (int n = goal; n >= 0; n = parent[n])
    {
      path.push_back(this->Nodes[n]);
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  Point Position(const Node& n, int steiner) const
  {
    if (n.B < 0)
    {
      return this->Mesh.P[n.A];
    }
    const double s = double(n.I) / double(steiner + 1);
    const Point& a = this->Mesh.P[n.A];
    const Point& b = this->Mesh.P[n.B];
    return { a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]) };
  }

  double Length(const std::vector<Node>& path, int steiner) const
  {
    double l = 0.0;
    for (size_t i = 1; i < path.size(); ++i)
    {
      l += Distance(this->Position(path[i - 1], steiner), this->Position(path[i], steiner));
    }
    return l;
  }

private:
  const CutMesh& Mesh;
  std::vector<Node> Nodes;
  std::unordered_map<std::uint64_t, int> EdgeBase;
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
  , CoarseSteinerPoints(3)
  , FineSteinerPoints(10)
  , CorridorRings(3)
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
    this->LastError = message;
    vtkErrorMacro(<< message);
    output->Initialize();
    curvesOut->Initialize();
    return 0;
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
  Tracer tracer(mesh);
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
                        std::vector<Node>& path) -> bool {
    std::vector<char> sourceFaces, targetFaces;
    SearchRequest r;
    r.Source = from;
    r.Target = to;
    r.Block = construct;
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
    // Kanai-Suzuki selective refinement: a coarse graph over the whole mesh (one Steiner point
    // per edge, so that a curve can still leave a corner whose neighbours are all on curves),
    // then finer graphs in corridors around the previous path.
    r.Steiner = this->CoarseSteinerPoints > 0 ? 1 : 0;
    this->StepsOfLastPath = r.Steiner;
    path = tracer.Search(r);
    if (path.empty())
    {
      return false;
    }
    std::vector<char> corridor;
    auto corridorAround = [&](const std::vector<Node>& p, int rings) {
      std::vector<char> near(mesh.P.size(), 0);
      std::vector<vtkIdType> frontier;
      for (const Node& n : p)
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
        std::vector<vtkIdType> grown;
        for (vtkIdType v : frontier)
        {
          mesh.ForFaces(v, [&](vtkIdType f) {
            for (vtkIdType w : mesh.T[f])
            {
              if (!near[w])
              {
                near[w] = 1;
                grown.push_back(w);
              }
            }
          });
        }
        frontier.swap(grown);
      }
      corridor.assign(mesh.T.size(), 0);
      for (vtkIdType v = 0; v < static_cast<vtkIdType>(near.size()); ++v)
      {
        if (near[v])
        {
          mesh.ForFaces(v, [&](vtkIdType f) { corridor[f] = 1; });
        }
      }
    };
    // Then corridors around the previous path: once with the coarse graph and a wide
    // corridor, then with the fine graph and a narrow one, repeated while the corridor
    // walks towards the geodesic (each pass can only move the path a few rings).
    struct Pass
    {
      int Steiner, Rings;
    };
    std::vector<Pass> passes;
    if (this->CoarseSteinerPoints > 0)
    {
      passes.push_back({ this->CoarseSteinerPoints, this->CorridorRings });
    }
    if (this->FineSteinerPoints > 0)
    {
      passes.push_back({ this->FineSteinerPoints, 2 });
    }
    double length = tracer.Length(path, this->StepsOfLastPath);
    for (size_t pass = 0; pass < passes.size() + 6; ++pass)
    {
      const Pass& p = passes[std::min(pass, passes.size() - 1)];
      if (pass >= passes.size() && passes.back().Steiner != this->FineSteinerPoints)
      {
        break;
      }
      corridorAround(path, p.Rings);
      r.Corridor = &corridor;
      r.Steiner = p.Steiner;
      std::vector<Node> refined = tracer.Search(r);
      if (refined.empty())
      {
        break; // keep the previous path; it is valid
      }
      const double refinedLength = tracer.Length(refined, p.Steiner);
      const bool converged = pass + 1 >= passes.size() && refinedLength > length * (1.0 - 1e-4);
      path.swap(refined);
      this->StepsOfLastPath = p.Steiner;
      length = refinedLength;
      if (converged)
      {
        break;
      }
    }
    return true;
  };

  // Cuts a traced path into the mesh; returns its vertices.
  auto cut = [&](const std::vector<Node>& path, int steiner) {
    std::vector<vtkIdType> verts;
    // Points inserted so far on each original edge: (fraction from the smaller end, vertex).
    std::unordered_map<std::uint64_t, std::vector<std::pair<double, vtkIdType>>> inserted;
    for (const Node& n : path)
    {
      if (n.B < 0)
      {
        verts.push_back(n.A);
        continue;
      }
      const double t = double(n.I) / double(steiner + 1);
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

  std::vector<vtkIdType> pending = order;
  for (int attempt = 0; attempt < 2 && !pending.empty(); ++attempt)
  {
    std::vector<vtkIdType> failed;
    for (vtkIdType e : pending)
    {
      std::vector<vtkIdType> curve;
      bool ok = true;
      const auto& w = waypoints[e];
      for (size_t i = 0; i + 1 < w.size() && ok; ++i)
      {
        std::vector<Node> path;
        ok = traceSegment(e, w[i], w[i + 1], i == 0, i + 2 == w.size(), path);
        if (!ok)
        {
          break;
        }
        const auto cutStart = Clock::now();
        auto verts = cut(path, this->StepsOfLastPath);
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
    if (!failed.empty() && attempt == 0 && construct)
    {
      for (vtkIdType e : failed)
      {
        this->Repairs.push_back(EdgeName(base, e) + onInput +
          ": no valid curve while the others were missing; retried after them");
      }
    }
    pending.swap(failed);
  }
  this->TraceTime = std::chrono::duration<double>(Clock::now() - traceStart).count() - cutSeconds;
  if (this->CutFailures > 0)
  {
    return fail(name + onInput + ": " + std::to_string(this->CutFailures) +
      " curve segments could not be cut into the mesh (an internal error; please report it)");
  }
  if (!pending.empty())
  {
    std::string s;
    for (vtkIdType e : pending)
    {
      s += (s.empty() ? "" : "; ") + EdgeName(base, e);
    }
    return fail(name + onInput + ": no valid curve for " + s +
      ": the region where it must run is closed off by other curves (add mid-points to this edge "
      "or move its corners)");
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
  os << indent << "Steiner points: " << this->CoarseSteinerPoints << ", " << this->FineSteinerPoints << "\n";
  os << indent << "CorridorRings: " << this->CorridorRings << "\n";
}
