#include "vtkMIMeshLocalFit.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshSurfaceWalk.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <queue>
#include <utility>

namespace
{
using Vec3 = std::array<double, 3>;

Vec3 Sub(const double a[3], const double b[3])
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The smallest angle of triangle (a, b, c), in degrees (0 for a degenerate one).
double SmallestAngle(const double a[3], const double b[3], const double c[3])
{
  const double* p[3] = { a, b, c };
  double smallest = 180.0;
  for (int i = 0; i < 3; ++i)
  {
    const Vec3 u = Sub(p[(i + 1) % 3], p[i]);
    const Vec3 v = Sub(p[(i + 2) % 3], p[i]);
    const Vec3 n = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    smallest = std::min(smallest, std::atan2(std::sqrt(Dot(n, n)), Dot(u, v)) * 180.0 / M_PI);
  }
  return smallest;
}

// Each sample's face, per input: input k's samples ordered so that each leaf's are contiguous,
// Order[k][Begin[k][f] .. End[k][f]) those in leaf f (no list per face: a split partitions its
// face's range in place).
struct Assignment
{
  std::vector<std::vector<vtkIdType>> Order;
  std::vector<std::vector<vtkIdType>> Begin, End;
  std::vector<vtkIdType> Kept; // Distribute's scratch, kept between splits
  std::vector<char> Child;

  const vtkIdType* begin(size_t k, vtkIdType f) const
  {
    return this->Order[k].data() + this->Begin[k][f];
  }
  const vtkIdType* end(size_t k, vtkIdType f) const
  {
    return this->Order[k].data() + this->End[k][f];
  }
};

// The parameter triangle of face `face` on its base face, for ChildHolding.
struct ParameterTriangle
{
  double C[2], E1[2], E2[2], Area, InverseArea;
  ParameterTriangle(const vtkMIMeshHierarchy* h, vtkIdType face)
  {
    vtkIdType v[3];
    h->GetFaceVertices(face, v);
    const vtkIdType base = h->GetFaceBaseFace(face);
    double c[3][2];
    for (int i = 0; i < 3; ++i)
    {
      h->GetVertexParameterInFace(v[i], base, c[i]);
    }
    this->C[0] = c[0][0];
    this->C[1] = c[0][1];
    this->E1[0] = c[1][0] - c[0][0];
    this->E1[1] = c[1][1] - c[0][1];
    this->E2[0] = c[2][0] - c[0][0];
    this->E2[1] = c[2][1] - c[0][1];
    this->Area = this->E1[0] * this->E2[1] - this->E1[1] * this->E2[0];
    this->InverseArea = 1.0 / this->Area;
  }

  // The child of the split face holding parameter `uv` (of its base face): child i where its
  // corner's weight is at least 1/2, else the middle one (Fig. 4). (The weights use the area's
  // reciprocal: a sample within rounding of a boundary between children, which both hold, may
  // go to either.)
  int ChildHolding(const std::array<double, 2>& uv) const
  {
    const double d[2] = { uv[0] - this->C[0], uv[1] - this->C[1] };
    const double w1 = (d[0] * this->E2[1] - d[1] * this->E2[0]) * this->InverseArea;
    const double w2 = (this->E1[0] * d[1] - this->E1[1] * d[0]) * this->InverseArea;
    const double w[3] = { 1.0 - w1 - w2, w1, w2 };
    for (int i = 0; i < 3; ++i)
    {
      if (w[i] >= 0.5)
      {
        return i;
      }
    }
    return 3;
  }
};

// Hands split face f's samples to its four children: its range split in four, in child order.
void Distribute(const vtkMIMeshHierarchy* h, const std::vector<vtkMIMeshLocalFit::Samples>& inputs,
  vtkIdType f, Assignment& assigned)
{
  const vtkIdType first = h->GetFaceChild(f, 0);
  const vtkIdType faces = h->GetNumberOfFaces();
  std::vector<vtkIdType>& kept = assigned.Kept;
  std::vector<char>& child = assigned.Child;
  std::optional<ParameterTriangle> triangle; // made for the first input with samples in f
  for (size_t k = 0; k < inputs.size(); ++k)
  {
    auto& begin = assigned.Begin[k];
    auto& end = assigned.End[k];
    begin.resize(faces, 0);
    end.resize(faces, 0);
    const vtkIdType b = begin[f], e = end[f];
    if (b == e)
    {
      for (int c = 0; c < 4; ++c)
      {
        begin[first + c] = end[first + c] = b;
      }
      continue;
    }
    if (!triangle)
    {
      triangle.emplace(h, f);
    }
    vtkIdType* order = assigned.Order[k].data();
    vtkIdType count[4] = { 0, 0, 0, 0 };
    child.resize(e - b);
    for (vtkIdType i = b; i < e; ++i)
    {
      child[i - b] = static_cast<char>(triangle->ChildHolding(inputs[k].Uv[order[i]]));
      ++count[static_cast<int>(child[i - b])];
    }
    kept.assign(order + b, order + e);
    vtkIdType at[4];
    at[0] = b;
    for (int c = 1; c < 4; ++c)
    {
      at[c] = at[c - 1] + count[c - 1];
    }
    for (int c = 0; c < 4; ++c)
    {
      begin[first + c] = at[c];
      end[first + c] = at[c] + count[c];
    }
    for (vtkIdType i = b; i < e; ++i)
    {
      order[at[static_cast<int>(child[i - b])]++] = kept[i - b];
    }
    end[f] = begin[f]; // a split face keeps no sample
  }
}

// Closest points on one input's surface, for the two-sided error: a uniform grid of cubes of
// about a triangle's size (about four cubes per triangle at most), each triangle listed in the
// cubes its bounding box overlaps. A query looks at shells of cubes around its point, nearest
// first, skipping cubes no nearer than the best so far, until no cube left can hold a nearer point.
// Read-only once built: threads share it.
class TriangleGrid
{
public:
  explicit TriangleGrid(vtkPolyData* mesh)
  {
    vtkPoints* points = mesh->GetPoints();
    this->P.resize(points ? points->GetNumberOfPoints() : 0);
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(this->P.size()); ++i)
    {
      points->GetPoint(i, this->P[i].data());
    }
    vtkCellArray* polys = mesh->GetPolys();
    const vtkIdType n = polys ? polys->GetNumberOfCells() : 0;
    this->T.reserve(n);
    vtkNew<vtkIdList> cell;
    double area = 0.0;
    for (vtkIdType c = 0; c < n; ++c)
    {
      polys->GetCellAtId(c, cell); // the vtkIdList form: safe while other grids are built
      const vtkIdType* ids = cell->GetPointer(0);
      if (cell->GetNumberOfIds() == 3)
      {
        this->T.push_back({ ids[0], ids[1], ids[2] });
        const Vec3 u = Sub(this->P[ids[1]].data(), this->P[ids[0]].data());
        const Vec3 v = Sub(this->P[ids[2]].data(), this->P[ids[0]].data());
        const Vec3 x = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
          u[0] * v[1] - u[1] * v[0] };
        area += 0.5 * std::sqrt(Dot(x, x));
      }
    }
    if (this->T.empty())
    {
      return;
    }
    double high[3];
    for (int d = 0; d < 3; ++d)
    {
      this->Low[d] = std::numeric_limits<double>::infinity();
      high[d] = -std::numeric_limits<double>::infinity();
    }
    for (const auto& t : this->T)
    {
      for (vtkIdType v : t)
      {
        for (int d = 0; d < 3; ++d)
        {
          this->Low[d] = std::min(this->Low[d], this->P[v][d]);
          high[d] = std::max(high[d], this->P[v][d]);
        }
      }
    }
    // Cubes of about a triangle's size, at most about four per triangle (flat or degenerate
    // surfaces too: the cube grows until the count is bounded).
    const double triangles = static_cast<double>(this->T.size());
    double extent[3], largest = 0.0;
    for (int d = 0; d < 3; ++d)
    {
      extent[d] = high[d] - this->Low[d];
      largest = std::max(largest, extent[d]);
    }
    this->H =
      std::max({ std::sqrt(area / triangles), 1e-9 * largest, std::numeric_limits<double>::min() });
    auto count = [&](int d) { return std::max(1.0, std::ceil(extent[d] / this->H)); };
    while (count(0) * count(1) * count(2) > 4.0 * triangles + 64.0)
    {
      this->H *= 1.25;
    }
    for (int d = 0; d < 3; ++d)
    {
      this->N[d] = static_cast<int>(count(d));
    }
    const size_t cells = static_cast<size_t>(this->N[0]) * this->N[1] * this->N[2];
    this->Start.assign(cells + 1, 0);
    auto forCells = [this](const std::array<vtkIdType, 3>& t, auto&& f)
    {
      int lo[3], hi[3];
      for (int d = 0; d < 3; ++d)
      {
        const double a = std::min({ this->P[t[0]][d], this->P[t[1]][d], this->P[t[2]][d] });
        const double b = std::max({ this->P[t[0]][d], this->P[t[1]][d], this->P[t[2]][d] });
        lo[d] = this->Cell(a, d);
        hi[d] = this->Cell(b, d);
      }
      for (int z = lo[2]; z <= hi[2]; ++z)
        for (int y = lo[1]; y <= hi[1]; ++y)
          for (int x = lo[0]; x <= hi[0]; ++x)
            f(this->Index(x, y, z));
    };
    for (const auto& t : this->T)
    {
      forCells(t, [this](size_t c) { ++this->Start[c + 1]; });
    }
    for (size_t c = 0; c < cells; ++c)
    {
      this->Start[c + 1] += this->Start[c];
    }
    this->Items.resize(this->Start[cells]);
    std::vector<vtkIdType> fill(this->Start.begin(), this->Start.end() - 1);
    for (size_t i = 0; i < this->T.size(); ++i)
    {
      forCells(this->T[i], [&](size_t c) { this->Items[fill[c]++] = static_cast<vtkIdType>(i); });
    }
  }

  // The squared distance from p to the surface (infinity without triangles).
  double Squared(const Vec3& p) const
  {
    double best = std::numeric_limits<double>::infinity();
    if (this->T.empty())
    {
      return best;
    }
    int c[3];
    for (int d = 0; d < 3; ++d)
    {
      c[d] = this->Cell(p[d], d);
    }
    const int last = std::max({ this->N[0], this->N[1], this->N[2] });
    for (int r = 0; r <= last; ++r)
    {
      // The cubes of shells 0..r-1 fill a box around p; every cube of shell r and beyond is
      // outside it, at least p's distance to the box's nearest side away.
      if (r > 0)
      {
        double inside = std::numeric_limits<double>::infinity();
        for (int d = 0; d < 3; ++d)
        {
          const double lo = this->Low[d] + (c[d] - r + 1) * this->H;
          const double hi = this->Low[d] + (c[d] + r) * this->H;
          inside = std::min({ inside, p[d] - lo, hi - p[d] });
        }
        inside = std::max(inside, 0.0);
        if (best <= inside * inside)
        {
          break;
        }
      }
      for (int z = c[2] - r; z <= c[2] + r; ++z)
      {
        if (z < 0 || z >= this->N[2])
        {
          continue;
        }
        for (int y = c[1] - r; y <= c[1] + r; ++y)
        {
          if (y < 0 || y >= this->N[1])
          {
            continue;
          }
          const bool side = std::abs(z - c[2]) == r || std::abs(y - c[1]) == r;
          for (int x = c[0] - r; x <= c[0] + r; x += (side || r == 0) ? 1 : 2 * r)
          {
            if (x >= 0 && x < this->N[0] && this->BoxSquared(p, x, y, z) < best)
            {
              const size_t cell = this->Index(x, y, z);
              for (vtkIdType i = this->Start[cell]; i < this->Start[cell + 1]; ++i)
              {
                const auto& t = this->T[this->Items[i]];
                best = std::min(best, vtkMIMeshSurfaceWalk::SquaredDistance(
                                        p, this->P[t[0]], this->P[t[1]], this->P[t[2]]));
              }
            }
          }
        }
      }
    }
    return best;
  }

private:
  int Cell(double x, int d) const
  {
    const double i = std::floor((x - this->Low[d]) / this->H);
    return static_cast<int>(std::clamp(i, 0.0, static_cast<double>(this->N[d] - 1)));
  }
  // The squared distance from p to cube (x, y, z).
  double BoxSquared(const Vec3& p, int x, int y, int z) const
  {
    const int i[3] = { x, y, z };
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d)
    {
      const double lo = this->Low[d] + i[d] * this->H;
      const double g = std::max({ lo - p[d], p[d] - (lo + this->H), 0.0 });
      d2 += g * g;
    }
    return d2;
  }
  size_t Index(int x, int y, int z) const
  {
    return (static_cast<size_t>(z) * this->N[1] + y) * this->N[0] + x;
  }

  std::vector<Vec3> P;
  std::vector<std::array<vtkIdType, 3>> T;
  double Low[3] = { 0.0, 0.0, 0.0 };
  double H = 1.0;
  int N[3] = { 1, 1, 1 };
  std::vector<vtkIdType> Start, Items; // cube -> its triangles
};

// The two-sided error's distances to the inputs' surfaces (one grid per input).
class SurfaceDistance
{
public:
  explicit SurfaceDistance(const std::vector<vtkMIMeshLocalFit::Samples>& inputs)
  {
    this->Grids.resize(inputs.size());
    vtkSMPTools::For(0, static_cast<vtkIdType>(inputs.size()),
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType k = first; k < last; ++k)
        {
          this->Grids[k].reset(new TriangleGrid(inputs[k].Surface));
        }
      });
  }

  // The squared distance from p to input k's surface.
  double Squared(size_t k, const Vec3& p) const { return this->Grids[k]->Squared(p); }

private:
  std::vector<std::unique_ptr<TriangleGrid>> Grids;
};

// eq. (3) and (4) for the faces `faces`, in parallel. With `splitAbove` finite, a face below
// `maximumLevel` is only measured until it is known to be over it: input k's scan stops at the
// first sample that takes E^k(f) over splitAbove (by the same test as the split's, so exactly
// when the full scan finds it over), and such a face keeps that value, a lower bound of E^k(f)
// that is still over splitAbove. Leaves that stay leaves are measured in full. With `surface`,
// the two-sided error (vtkMIMeshLocalFit.h).
void ComputeErrors(const vtkMIMeshHierarchy* h,
  const std::vector<vtkMIMeshLocalFit::Samples>& inputs, const Assignment& assigned,
  const std::vector<vtkIdType>& faces, std::vector<double>& errors, std::vector<double>& perInput,
  SurfaceDistance* surface, double splitAbove = std::numeric_limits<double>::infinity(),
  int maximumLevel = 0)
{
  const size_t K = inputs.size();
  errors.resize(h->GetNumberOfFaces(), std::numeric_limits<double>::quiet_NaN());
  perInput.resize(h->GetNumberOfFaces() * K, std::numeric_limits<double>::quiet_NaN());
  std::vector<const double*> positions(K);
  for (size_t k = 0; k < K; ++k)
  {
    positions[k] = h->GetPositions(static_cast<int>(k))->GetPointer(0);
  }
  vtkSMPTools::For(0, static_cast<vtkIdType>(faces.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const vtkIdType f = faces[i];
        vtkIdType v[3];
        h->GetFaceVertices(f, v);
        const bool mayStop = h->GetFaceLevel(f) < maximumLevel;
        double e = 0.0;
        for (size_t k = 0; k < K; ++k)
        {
          if (!surface && assigned.begin(k, f) == assigned.end(k, f))
          {
            perInput[f * K + k] = 0.0; // no sample: E^k(f) = 0
            continue;
          }
          const double* at = positions[k];
          const Vec3 a{ at[3 * v[0]], at[3 * v[0] + 1], at[3 * v[0] + 2] };
          const Vec3 b{ at[3 * v[1]], at[3 * v[1] + 1], at[3 * v[1] + 2] };
          const Vec3 c{ at[3 * v[2]], at[3 * v[2] + 1], at[3 * v[2] + 2] };
          // eq. (3), in squared distances (the root of the largest is the largest root). The
          // scan stops on the split's own test, E^k(f) over splitAbove, checked when the
          // largest distance grows.
          const double diagonal = inputs[k].Diagonal;
          double ek2 = 0.0;
          bool over = false;
          auto raise = [&](double d2)
          {
            if (d2 > ek2)
            {
              ek2 = d2;
              over = mayStop && std::sqrt(ek2) / diagonal > splitAbove;
            }
          };
          for (const vtkIdType* q = assigned.begin(k, f); q != assigned.end(k, f) && !over; ++q)
          {
            raise(vtkMIMeshSurfaceWalk::SquaredDistance(inputs[k].Points[*q], a, b, c));
          }
          // The two-sided term: the edge midpoints' and the centroid's distances to S^k. The
          // corners are on S^k (every placed vertex is a point of the input's surface): a point
          // no farther from one of them than the largest distance so far cannot raise it, and
          // is not looked up.
          const Vec3* corners[3] = { &a, &b, &c };
          for (int j = 0; surface && j < 4 && !over; ++j)
          {
            Vec3 p;
            for (int d = 0; d < 3; ++d)
            {
              p[d] = j < 3 ? 0.5 * ((*corners[j])[d] + (*corners[(j + 1) % 3])[d])
                           : (a[d] + b[d] + c[d]) / 3.0;
            }
            double nearest = std::numeric_limits<double>::infinity();
            for (const Vec3* corner : corners)
            {
              const Vec3 g = { p[0] - (*corner)[0], p[1] - (*corner)[1], p[2] - (*corner)[2] };
              nearest = std::min(nearest, Dot(g, g));
            }
            if (nearest > ek2)
            {
              raise(surface->Squared(k, p));
            }
          }
          const double ek = std::sqrt(ek2) / diagonal;
          perInput[f * K + k] = ek;
          e = std::max(e, ek); // eq. (4)
        }
        errors[f] = e;
      }
    });
}
// Step 1: every sample in its leaf (descending from its base face's root).
Assignment AssignAll(
  const vtkMIMeshHierarchy* h, const std::vector<vtkMIMeshLocalFit::Samples>& inputs)
{
  Assignment assigned;
  const size_t K = inputs.size();
  const vtkIdType F = h->GetNumberOfFaces();
  assigned.Order.resize(K);
  assigned.Begin.assign(K, std::vector<vtkIdType>(F, 0));
  assigned.End.assign(K, std::vector<vtkIdType>(F, 0));
  for (size_t k = 0; k < K; ++k)
  {
    const vtkIdType n = static_cast<vtkIdType>(inputs[k].Face.size());
    std::vector<vtkIdType> leaf(n);
    for (vtkIdType s = 0; s < n; ++s)
    {
      vtkIdType f = inputs[k].Face[s];
      while (h->GetFaceNumberOfChildren(f) == 4)
      {
        f = h->GetFaceChild(f, ParameterTriangle(h, f).ChildHolding(inputs[k].Uv[s]));
      }
      leaf[s] = f;
      ++assigned.End[k][f];
    }
    // Counting sort by leaf, in sample order within a leaf.
    vtkIdType at = 0;
    for (vtkIdType f = 0; f < F; ++f)
    {
      assigned.Begin[k][f] = at;
      at += assigned.End[k][f];
      assigned.End[k][f] = assigned.Begin[k][f];
    }
    assigned.Order[k].resize(n);
    for (vtkIdType s = 0; s < n; ++s)
    {
      assigned.Order[k][assigned.End[k][leaf[s]]++] = s;
    }
  }
  return assigned;
}

// Counts split face f for the one input over epsilon there, if only one is (Result::SoleAsker).
void CountSoleAsker(
  const std::vector<double>& perInput, vtkIdType f, double epsilon, std::vector<vtkIdType>& sole)
{
  const size_t K = sole.size();
  int askers = 0, asker = -1;
  for (size_t k = 0; k < K; ++k)
  {
    if (perInput[f * K + k] > epsilon)
    {
      ++askers;
      asker = static_cast<int>(k);
    }
  }
  if (askers == 1)
  {
    ++sole[asker];
  }
}

// Each vertex a's directed leaf edges a -> b, with the leaf that runs each: up to Inline of them
// in a flat array (no allocation per vertex), the rest of a vertex of higher valence (a base
// vertex) in a list of its own.
class HalfEdges
{
public:
  void Add(vtkIdType a, vtkIdType b, vtkIdType leaf)
  {
    if (this->Of.size() <= static_cast<size_t>(a))
    {
      this->Of.resize(std::max<size_t>(a + 1, 2 * this->Of.size()));
    }
    Slots& s = this->Of[a];
    if (s.Spill < 0 && s.Count < Inline)
    {
      s.Edges[s.Count++] = { b, leaf };
      return;
    }
    if (s.Spill < 0)
    {
      s.Spill = static_cast<int>(this->Spilled.size());
      this->Spilled.emplace_back(s.Edges, s.Edges + s.Count);
    }
    this->Spilled[s.Spill].push_back({ b, leaf });
  }

  // The leaf running a -> b, or -1.
  vtkIdType Find(vtkIdType a, vtkIdType b) const
  {
    if (a < 0 || static_cast<size_t>(a) >= this->Of.size())
    {
      return -1;
    }
    const Slots& s = this->Of[a];
    const HalfEdge* first = s.Spill < 0 ? s.Edges : this->Spilled[s.Spill].data();
    const HalfEdge* last = first + (s.Spill < 0 ? s.Count : this->Spilled[s.Spill].size());
    for (const HalfEdge* e = first; e != last; ++e)
    {
      if (e->first == b)
      {
        return e->second;
      }
    }
    return -1;
  }

  void Remove(vtkIdType a, vtkIdType b)
  {
    Slots& s = this->Of[a];
    if (s.Spill >= 0)
    {
      auto& list = this->Spilled[s.Spill];
      const auto at =
        std::find_if(list.begin(), list.end(), [b](const HalfEdge& e) { return e.first == b; });
      if (at != list.end())
      {
        *at = list.back();
        list.pop_back();
      }
      return;
    }
    for (int i = 0; i < s.Count; ++i)
    {
      if (s.Edges[i].first == b)
      {
        s.Edges[i] = s.Edges[--s.Count];
        return;
      }
    }
  }

private:
  using HalfEdge = std::pair<vtkIdType, vtkIdType>; // (b, the leaf running edge a -> b)
  static constexpr int Inline = 6;                  // about six edges leave a vertex
  struct Slots
  {
    HalfEdge Edges[Inline];
    int Count = 0;
    int Spill = -1; // index into Spilled, once more than Inline
  };
  std::vector<Slots> Of;
  std::vector<std::vector<HalfEdge>> Spilled;
};

// The leaves of a hierarchy with their edges, for a closure that looks only at the
// neighbours of what was split (the face budget splits one face at a time), and the exact
// number of conforming faces: the leaves, plus one for each leaf with one T-vertex (bisected).
class LocalClosure
{
public:
  /// `count`: keep the number of conforming faces (GetNumberOfFaces), which the face budget
  /// needs; it costs a look at the T-vertices of every face a split touches.
  LocalClosure(vtkMIMeshHierarchy* h, bool count)
    : H(h)
    , Count(count)
  {
    for (vtkIdType f : h->GetLevelFaces(h->GetMaxLevel()))
    {
      this->AddLeaf(f);
    }
  }

  /// The conforming faces (with count on).
  vtkIdType GetNumberOfFaces() const { return this->Leaves + this->Bisected; }

  // Splits the leaves among `forced` 4-to-1, then every leaf the closure needs around them (two
  // T-vertices or a neighbour two levels finer), and returns the faces split: those of
  // `forced` first (`forcedSplit` of them), then the closure's.
  std::vector<vtkIdType> Split(const std::vector<vtkIdType>& forced, vtkIdType& forcedSplit)
  {
    std::vector<vtkIdType> split, queue, touched;
    const auto splitOne = [&](vtkIdType g)
    {
      std::vector<vtkIdType>& around = this->Around;
      this->Neighbours(g, around);
      this->RemoveLeaf(g);
      const vtkIdType first = this->H->Subdivide(g);
      for (int i = 0; i < 4; ++i)
      {
        this->AddLeaf(first + i, false);
        touched.push_back(first + i);
      }
      split.push_back(g);
      queue.insert(queue.end(), around.begin(), around.end());
      touched.insert(touched.end(), around.begin(), around.end());
    };
    for (vtkIdType g : forced)
    {
      if (this->H->GetFaceNumberOfChildren(g) == 0)
      {
        splitOne(g);
      }
    }
    forcedSplit = static_cast<vtkIdType>(split.size());
    while (!queue.empty())
    {
      const vtkIdType g = queue.back();
      queue.pop_back();
      if (this->H->GetFaceNumberOfChildren(g) == 0 && this->NeedsSplit(g))
      {
        splitOne(g);
      }
    }
    if (this->Count)
    {
      for (vtkIdType g : touched)
      {
        this->Recount(g);
      }
    }
    this->Touched = std::move(touched);
    return split;
  }

  // The faces the last Split changed or looked at: its new leaves and the split faces'
  // neighbours (some may have been split since).
  const std::vector<vtkIdType>& GetTouched() const { return this->Touched; }

private:
  // `count`: keep the bisected count now (Split recounts what it touched at its end instead).
  void AddLeaf(vtkIdType f, bool count = true)
  {
    vtkIdType v[3];
    this->H->GetFaceVertices(f, v);
    for (int i = 0; i < 3; ++i)
    {
      this->Owner.Add(v[i], v[(i + 1) % 3], f);
    }
    ++this->Leaves;
    if (this->OneT.size() <= static_cast<size_t>(f))
    {
      this->OneT.resize(std::max<size_t>(f + 1, 2 * this->OneT.size()), 0);
    }
    if (count && this->Count)
    {
      this->Recount(f);
    }
  }

  void RemoveLeaf(vtkIdType f)
  {
    vtkIdType v[3];
    this->H->GetFaceVertices(f, v);
    for (int i = 0; i < 3; ++i)
    {
      this->Owner.Remove(v[i], v[(i + 1) % 3]);
    }
    --this->Leaves;
    this->Bisected -= this->OneT[f];
    this->OneT[f] = 0;
  }

  // Whether leaf f is bisected by the closure (exactly one T-vertex), kept in the count.
  void Recount(vtkIdType f)
  {
    if (this->H->GetFaceNumberOfChildren(f) != 0)
    {
      return;
    }
    vtkIdType m[3];
    const char one = this->H->GetFaceTVertices(f, std::numeric_limits<int>::max(), m) == 1 ? 1 : 0;
    this->Bisected += one - this->OneT[f];
    this->OneT[f] = one;
  }

  // vtkMIMeshHierarchy::NeedsClosureSplit(f) for leaf f (two T-vertices, or a neighbour two
  // levels finer), from the leaves' edges first: an edge that a leaf runs the other way has no
  // midpoint (only the two faces of an edge split it), so the hierarchy's midpoints are only
  // looked up for the others.
  bool NeedsSplit(vtkIdType f) const
  {
    vtkIdType v[3];
    this->H->GetFaceVertices(f, v);
    int count = 0;
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType a = v[i], b = v[(i + 1) % 3];
      if (this->Owner.Find(b, a) >= 0)
      {
        continue;
      }
      const vtkIdType m = this->H->FindMidpoint(a, b);
      if (m < 0)
      {
        continue; // a coarser leaf across
      }
      if (this->H->FindMidpoint(a, m) >= 0 || this->H->FindMidpoint(m, b) >= 0)
      {
        return true; // a neighbour two levels finer
      }
      ++count;
    }
    return count >= 2;
  }

  // The leaves across f's edges at its level or one coarser (the finer ones are not changed
  // by splitting f: their side already has f's midpoints).
  void Neighbours(vtkIdType f, std::vector<vtkIdType>& out) const
  {
    out.clear();
    vtkIdType v[3];
    this->H->GetFaceVertices(f, v);
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType a = v[i], b = v[(i + 1) % 3];
      if (this->Find(b, a, out))
      {
        continue;
      }
      // f's edge is half of a coarser neighbour's: b its midpoint (a-c), or a (c-b).
      vtkIdType pb[2], pa[2];
      this->H->GetVertexParents(b, pb);
      this->H->GetVertexParents(a, pa);
      if (pb[0] == a || pb[1] == a)
      {
        this->Find(pb[0] == a ? pb[1] : pb[0], a, out);
      }
      else if (pa[0] == b || pa[1] == b)
      {
        this->Find(b, pa[0] == b ? pa[1] : pa[0], out);
      }
    }
  }

  bool Find(vtkIdType a, vtkIdType b, std::vector<vtkIdType>& out) const
  {
    const vtkIdType leaf = this->Owner.Find(a, b);
    if (leaf < 0)
    {
      return false;
    }
    out.push_back(leaf);
    return true;
  }

  vtkMIMeshHierarchy* H;
  bool Count;
  HalfEdges Owner;
  std::vector<vtkIdType> Around; // Split's scratch: a split face's neighbours
  std::vector<char> OneT;        // per face: a leaf with one T-vertex
  std::vector<vtkIdType> Touched;
  vtkIdType Leaves = 0;
  vtkIdType Bisected = 0;
};

// Splits with the local closure, handing each split face's samples to its children, and
// keeps the counts of a Result; then splits, instead of bisecting, the leaves around what it
// split whose bisection would make a sliver (Settings::MinimumClosureAngle).
class Splitter
{
public:
  Splitter(vtkMIMeshHierarchy* h, const std::vector<vtkMIMeshLocalFit::Samples>& inputs,
    Assignment& assigned, double minimumAngle, vtkMIMeshLocalFit::Result& result, bool count)
    : H(h)
    , Inputs(inputs)
    , Assigned(assigned)
    , MinimumAngle(minimumAngle)
    , Out(result)
    , Closure(h, count)
  {
  }

  vtkIdType GetNumberOfFaces() const { return this->Closure.GetNumberOfFaces(); }

  // Splits the leaves `faces` (over epsilon) with the closure they need; returns the faces of
  // `faces` split (those still leaves).
  std::vector<vtkIdType> SplitForError(const std::vector<vtkIdType>& faces)
  {
    vtkIdType forced = 0;
    std::vector<vtkIdType> split = this->Split(faces, forced);
    this->Out.Splits += forced;
    this->Out.ClosureSplits += static_cast<vtkIdType>(split.size()) - forced;
    split.resize(forced);
    return split;
  }

  // Once the vertices are placed (`place(first, last)`): the leaves the splits touched whose
  // bisection would make a sliver are split with their closure, placed, and so on until none.
  void AvoidSlivers(const std::function<void(vtkIdType, vtkIdType)>& place)
  {
    while (this->MinimumAngle > 0.0 && !this->Touched.empty())
    {
      std::vector<vtkIdType> slivers;
      for (vtkIdType g : this->Touched)
      {
        if (this->H->GetFaceNumberOfChildren(g) == 0 &&
            vtkMIMeshLocalFit::BisectionMakesSliver(this->H, g, this->MinimumAngle))
        {
          slivers.push_back(g);
        }
      }
      this->Touched.clear();
      if (slivers.empty())
      {
        break;
      }
      std::sort(slivers.begin(), slivers.end());
      slivers.erase(std::unique(slivers.begin(), slivers.end()), slivers.end());
      const vtkIdType placed = this->H->GetNumberOfVertices();
      vtkIdType forced = 0;
      const std::vector<vtkIdType> split = this->Split(slivers, forced);
      this->Out.AngleSplits += forced;
      this->Out.ClosureSplits += static_cast<vtkIdType>(split.size());
      place(placed, this->H->GetNumberOfVertices());
    }
    this->Touched.clear();
  }

private:
  std::vector<vtkIdType> Split(const std::vector<vtkIdType>& faces, vtkIdType& forced)
  {
    const std::vector<vtkIdType> split = this->Closure.Split(faces, forced);
    for (vtkIdType g : split)
    {
      Distribute(this->H, this->Inputs, g, this->Assigned);
    }
    if (this->MinimumAngle > 0.0)
    {
      const std::vector<vtkIdType>& touched = this->Closure.GetTouched();
      this->Touched.insert(this->Touched.end(), touched.begin(), touched.end());
    }
    return split;
  }

  vtkMIMeshHierarchy* H;
  const std::vector<vtkMIMeshLocalFit::Samples>& Inputs;
  Assignment& Assigned;
  double MinimumAngle;
  vtkMIMeshLocalFit::Result& Out;
  LocalClosure Closure;
  std::vector<vtkIdType> Touched;
};
} // namespace

namespace
{
// The two-sided error's distances, when asked for (null otherwise).
std::unique_ptr<SurfaceDistance> TwoSidedSurface(
  const std::vector<vtkMIMeshLocalFit::Samples>& inputs, const vtkMIMeshLocalFit::Settings& s)
{
  if (!s.TwoSided)
  {
    return nullptr;
  }
  for (const auto& input : inputs)
  {
    if (!input.Surface)
    {
      return nullptr;
    }
  }
  return std::unique_ptr<SurfaceDistance>(new SurfaceDistance(inputs));
}
} // namespace

namespace vtkMIMeshLocalFit
{
double PointTriangleDistance(
  const double p[3], const double a[3], const double b[3], const double c[3])
{
  const auto vec = [](const double* x) { return Vec3{ x[0], x[1], x[2] }; };
  return std::sqrt(vtkMIMeshSurfaceWalk::SquaredDistance(vec(p), vec(a), vec(b), vec(c)));
}

std::vector<double> SquaredDistancesToSurface(
  vtkPolyData* surface, const std::vector<std::array<double, 3>>& points)
{
  const TriangleGrid grid(surface);
  std::vector<double> out(points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    out[i] = grid.Squared(points[i]);
  }
  return out;
}

Samples Gather(vtkPolyData* mesh, bool surface)
{
  Samples s;
  auto* faces = vtkIdTypeArray::SafeDownCast(
    mesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::BaseFace()));
  auto* uv = vtkDoubleArray::SafeDownCast(
    mesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::BaseCoordinates()));
  double bounds[6];
  mesh->GetBounds(bounds);
  s.Diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                         (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
                         (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  if (!(s.Diagonal > 0.0))
  {
    s.Diagonal = 1.0;
  }
  if (surface)
  {
    s.Surface = vtkSmartPointer<vtkPolyData>::New();
    s.Surface->SetPoints(mesh->GetPoints());
    s.Surface->SetPolys(mesh->GetPolys());
  }
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    if (faces->GetValue(i) < 0)
    {
      continue;
    }
    std::array<double, 3> p;
    mesh->GetPoint(i, p.data());
    std::array<double, 2> t;
    uv->GetTypedTuple(i, t.data());
    s.Points.push_back(p);
    s.Face.push_back(faces->GetValue(i));
    s.Uv.push_back(t);
  }
  return s;
}

bool BisectionMakesSliver(const vtkMIMeshHierarchy* h, vtkIdType face, double degrees)
{
  vtkIdType m[3];
  if (h->GetFaceTVertices(face, std::numeric_limits<int>::max(), m) != 1)
  {
    return false;
  }
  const int i = m[0] >= 0 ? 0 : (m[1] >= 0 ? 1 : 2);
  vtkIdType v[3];
  h->GetFaceVertices(face, v);
  for (int k = 0; k < h->GetNumberOfInputs(); ++k)
  {
    // Edge i runs from corner i to i + 1; the halves share the T-vertex and corner i + 2.
    double a[3], b[3], c[3], t[3];
    h->GetPosition(k, v[i], a);
    h->GetPosition(k, v[(i + 1) % 3], b);
    h->GetPosition(k, v[(i + 2) % 3], c);
    h->GetPosition(k, m[i], t);
    if (SmallestAngle(a, b, c) >= degrees &&
        std::min(SmallestAngle(a, t, c), SmallestAngle(t, b, c)) < degrees)
    {
      return true;
    }
  }
  return false;
}

Result Refine(vtkMIMeshHierarchy* h, const std::vector<Samples>& inputs, const Settings& settings,
  const std::function<void(vtkIdType, vtkIdType)>& place, const std::function<bool(int)>& progress,
  std::vector<double>& errors, std::vector<double>& perInput)
{
  const auto surface = TwoSidedSurface(inputs, settings);
  Result result;
  result.SoleAsker.assign(inputs.size(), 0);
  // Step 1: every sample in its leaf.
  Assignment assigned = AssignAll(h, inputs);
  Splitter splitter(h, inputs, assigned, settings.MinimumClosureAngle, result, false);
  std::vector<vtkIdType> active = h->GetLevelFaces(h->GetMaxLevel());
  while (!active.empty())
  {
    // Step 2: E(f) of the new leaves; those over epsilon stay in the list.
    ComputeErrors(h, inputs, assigned, active, errors, perInput, surface.get(), settings.Epsilon,
      settings.MaximumLevel);
    std::vector<vtkIdType> split;
    for (vtkIdType f : active)
    {
      if (errors[f] > settings.Epsilon && h->GetFaceLevel(f) < settings.MaximumLevel)
      {
        split.push_back(f);
      }
    }
    if (split.empty())
    {
      break;
    }
    // Step 3: the 4-to-1 splits; step 4: the closure's (red-green) splits around each, then
    // the placing (and the slivers' splits).
    const vtkIdType firstVertex = h->GetNumberOfVertices();
    const vtkIdType firstFace = h->GetNumberOfFaces();
    for (vtkIdType f : splitter.SplitForError(split))
    {
      CountSoleAsker(perInput, f, settings.Epsilon, result.SoleAsker);
    }
    place(firstVertex, h->GetNumberOfVertices());
    splitter.AvoidSlivers(place);
    // Step 5: again, for the leaves this round made.
    active.clear();
    for (vtkIdType f = firstFace; f < h->GetNumberOfFaces(); ++f)
    {
      if (h->GetFaceNumberOfChildren(f) == 0)
      {
        active.push_back(f);
      }
    }
    ++result.Rounds;
    if (!progress(result.Rounds))
    {
      result.Aborted = true;
      break;
    }
  }
  errors.resize(h->GetNumberOfFaces(), std::numeric_limits<double>::quiet_NaN());
  perInput.resize(h->GetNumberOfFaces() * inputs.size(), std::numeric_limits<double>::quiet_NaN());
  return result;
}

Result RefineToBudget(vtkMIMeshHierarchy* h, const std::vector<Samples>& inputs,
  const Settings& settings, const std::function<void(vtkIdType, vtkIdType)>& place,
  const std::function<bool(int)>& progress, std::vector<double>& errors,
  std::vector<double>& perInput)
{
  const auto surface = TwoSidedSurface(inputs, settings);
  const double epsilon = settings.Epsilon;
  Result result;
  result.SoleAsker.assign(inputs.size(), 0);
  Assignment assigned = AssignAll(h, inputs);
  std::vector<vtkIdType> leaves = h->GetLevelFaces(h->GetMaxLevel());
  ComputeErrors(h, inputs, assigned, leaves, errors, perInput, surface.get());
  // The worst leaf first (ties: the older face, so that the order does not depend on threads).
  using Entry = std::pair<double, vtkIdType>;
  auto later = [](const Entry& x, const Entry& y)
  { return x.first < y.first || (x.first == y.first && x.second > y.second); };
  std::priority_queue<Entry, std::vector<Entry>, decltype(later)> worst(later);
  for (vtkIdType f : leaves)
  {
    worst.push({ errors[f], f });
  }
  Splitter splitter(h, inputs, assigned, settings.MinimumClosureAngle, result, true);
  while (!worst.empty() && splitter.GetNumberOfFaces() < settings.MaximumNumberOfFaces)
  {
    const auto [e, f] = worst.top();
    worst.pop();
    if (h->GetFaceNumberOfChildren(f) != 0 || h->GetFaceLevel(f) >= settings.MaximumLevel)
    {
      continue;
    }
    if (!(e > epsilon))
    {
      break;
    }
    const vtkIdType firstVertex = h->GetNumberOfVertices();
    const vtkIdType firstFace = h->GetNumberOfFaces();
    splitter.SplitForError({ f });
    CountSoleAsker(perInput, f, epsilon, result.SoleAsker);
    place(firstVertex, h->GetNumberOfVertices());
    splitter.AvoidSlivers(place);
    std::vector<vtkIdType> children;
    for (vtkIdType g = firstFace; g < h->GetNumberOfFaces(); ++g)
    {
      children.push_back(g);
    }
    ComputeErrors(h, inputs, assigned, children, errors, perInput, surface.get());
    for (vtkIdType g : children)
    {
      worst.push({ errors[g], g });
    }
    ++result.Rounds;
    if (result.Rounds % 256 == 0 && !progress(result.Rounds / 256))
    {
      result.Aborted = true;
      break;
    }
  }
  errors.resize(h->GetNumberOfFaces(), std::numeric_limits<double>::quiet_NaN());
  perInput.resize(h->GetNumberOfFaces() * inputs.size(), std::numeric_limits<double>::quiet_NaN());
  return result;
}
}
