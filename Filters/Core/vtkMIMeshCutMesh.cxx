#include "vtkMIMeshCutMesh.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cstddef>

namespace mimesh
{
namespace partition
{
//------------------------------------------------------------------------------
void CutMesh::Assign(vtkPolyData* mesh)
{
  *this = CutMesh();
  const vtkIdType n = mesh->GetNumberOfPoints();
  const vtkIdType nf = mesh->GetPolys()->GetNumberOfCells();
  // Room for the vertices and faces the cuts add (a few per curve crossing, a small share),
  // and each vertex's face list sized once from its valence instead of grown by doubling.
  this->P.reserve(n + n / 8);
  this->VF.reserve(n + n / 8);
  this->Corner.reserve(n + n / 8);
  this->VertexCurves.reserve(n + n / 8);
  this->T.reserve(nf + nf / 8);
  this->Alive.reserve(nf + nf / 8);
  for (vtkIdType v = 0; v < n; ++v)
  {
    Point p;
    mesh->GetPoint(v, p.data());
    this->AddVertex(p);
  }
  std::vector<vtkIdType> valence(n, 0);
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  vtkIdType npts;
  const vtkIdType* pts;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, pts);
    for (int i = 0; i < 3; ++i)
    {
      ++valence[pts[i]];
    }
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    this->VF[v].reserve(valence[v] + 2);
  }
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, pts);
    this->AddFace(pts[0], pts[1], pts[2]);
  }
}

//------------------------------------------------------------------------------
double CutMesh::MeanEdgeLength() const
{
  double mean = 0.0;
  for (const auto& t : this->T)
  {
    for (int i = 0; i < 3; ++i)
    {
      mean += Distance(this->P[t[i]], this->P[t[(i + 1) % 3]]) / (3.0 * double(this->T.size()));
    }
  }
  return mean;
}

//------------------------------------------------------------------------------
void CutMesh::Kill(vtkIdType f)
{
  this->Alive[f] = 0;
  for (vtkIdType v : this->T[f])
  {
    auto& around = this->VF[v];
    around.erase(std::find(around.begin(), around.end(), f));
  }
}

//------------------------------------------------------------------------------
vtkIdType CutMesh::SplitEdge(vtkIdType a, vtkIdType b, double s)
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

//------------------------------------------------------------------------------
std::vector<vtkIdType> CutMesh::InsertSegment(vtkIdType u, vtkIdType w)
{
  std::vector<vtkIdType> inside;
  auto sub = [](const Point& a, const Point& b) {
    return Point{ a[0] - b[0], a[1] - b[1], a[2] - b[2] };
  };
  auto cross = [](const Point& a, const Point& b)
  {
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

//------------------------------------------------------------------------------
std::vector<vtkIdType> CutMesh::CutPath(const std::vector<PathPoint>& path, int& failures)
{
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
    const vtkIdType v = this->SplitEdge(vlo, vhi, (t - lo) / (hi - lo));
    on.push_back({ t, v });
    verts.push_back(v);
  }
  // Each segment must be an edge now; where a face was split twice it may not be yet.
  std::vector<vtkIdType> chained;
  for (size_t j = 0; j < verts.size(); ++j)
  {
    if (j > 0 && this->FacesOfEdge(chained.back(), verts[j]).empty())
    {
      for (vtkIdType v : this->InsertSegment(chained.back(), verts[j]))
      {
        chained.push_back(v);
      }
    }
    chained.push_back(verts[j]);
  }
  for (size_t j = 1; j < chained.size(); ++j)
  {
    if (this->FacesOfEdge(chained[j - 1], chained[j]).empty())
    {
      failures++;
    }
  }
  return chained;
}

//------------------------------------------------------------------------------
void CutMesh::MarkCurve(vtkIdType e, const std::vector<vtkIdType>& verts)
{
  for (size_t j = 0; j < verts.size(); ++j)
  {
    const vtkIdType v = verts[j];
    if (this->Corner[v] < 0)
    {
      this->VertexCurves[v].push_back(e);
    }
    if (j > 0)
    {
      this->CurveEdges[EdgeKey(verts[j - 1], v)].push_back(e);
    }
  }
}

//------------------------------------------------------------------------------
std::vector<std::array<vtkIdType, 3>> CutMesh::Ring(vtkIdType v, vtkIdType start) const
{
  std::unordered_map<vtkIdType, std::pair<vtkIdType, vtkIdType>> next; // from -> (to, face)
  this->ForFaces(v,
    [&](vtkIdType f)
    {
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
} // namespace partition
} // namespace mimesh
