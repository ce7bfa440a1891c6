#include "vtkMIMeshCurveStraightener.h"

#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace mimesh
{
namespace partition
{
//------------------------------------------------------------------------------
CurveStraightener::CurveStraightener(const CutMesh& mesh, const SearchRequest& r, double scale)
  : Mesh(mesh)
  , Request(r)
  , Clearance(0.1 * scale)
  , Snap(0.05 * scale)
{
}

//------------------------------------------------------------------------------
PathPoint CurveStraightener::Place(vtkIdType a, vtkIdType b, double u) const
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
  auto keepOff = [&](vtkIdType v)
  { return this->Blocked(v) || v == this->Request.Source || v == this->Request.Target; };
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

//------------------------------------------------------------------------------
std::vector<PathPoint> CurveStraightener::Regularize(const std::vector<PathPoint>& path) const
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

//------------------------------------------------------------------------------
std::vector<PathPoint> CurveStraightener::Run(const std::vector<PathPoint>& path)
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

//------------------------------------------------------------------------------
std::vector<PathPoint> CurveStraightener::Shortcut(const std::vector<PathPoint>& path) const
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

//------------------------------------------------------------------------------
double CurveStraightener::Length(const std::vector<PathPoint>& path) const
{
  double l = 0.0;
  for (size_t i = 1; i < path.size(); ++i)
  {
    l += Distance(this->Position(path[i - 1]), this->Position(path[i]));
  }
  return l;
}

//------------------------------------------------------------------------------
std::vector<vtkIdType> CurveStraightener::FacesOf(const PathPoint& p) const
{
  std::vector<vtkIdType> out;
  this->AppendFacesOf(p, out);
  return out;
}

//------------------------------------------------------------------------------
void CurveStraightener::AppendFacesOf(const PathPoint& p, std::vector<vtkIdType>& out) const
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

//------------------------------------------------------------------------------
double CurveStraightener::CornerAngle(vtkIdType f, vtkIdType v) const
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

//------------------------------------------------------------------------------
double CurveStraightener::TotalAngle(vtkIdType v) const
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

//------------------------------------------------------------------------------
bool CurveStraightener::Around(vtkIdType v, vtkIdType f, vtkIdType g,
  std::vector<vtkIdType>& between, const std::vector<vtkIdType>* avoid) const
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
  auto hits = [&](vtkIdType face)
  { return avoid && std::find(avoid->begin(), avoid->end(), face) != avoid->end(); };
  for (std::ptrdiff_t q = (i + 1) % n; q != j; q = (q + 1) % n)
  {
    ccw.push_back(ring[q][0]);
    angleCcw +=
      avoid ? 0.0 : this->CornerAngle(ring[q][0], v); // only the shorter side needs angles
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

//------------------------------------------------------------------------------
bool CurveStraightener::BuildStrip(
  const std::vector<PathPoint>& path, std::vector<vtkIdType>& strip) const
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

//------------------------------------------------------------------------------
bool CurveStraightener::Clean(std::vector<vtkIdType>& strip) const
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

//------------------------------------------------------------------------------
bool CurveStraightener::Flip(vtkIdType v, std::vector<vtkIdType>& strip) const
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

//------------------------------------------------------------------------------
bool CurveStraightener::Funnel(const std::vector<vtkIdType>& strip, std::vector<PathPoint>& out,
  std::vector<vtkIdType>& flipAt) const
{
  std::vector<Portal> portals;
  if (!this->Unfold(strip, portals))
  {
    return false;
  }
  this->MapBack(portals, this->Apexes(portals), out, flipAt);
  return true;
}

namespace
{
double Cross(
  const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}
} // namespace

//------------------------------------------------------------------------------
bool CurveStraightener::Unfold(
  const std::vector<vtkIdType>& strip, std::vector<Portal>& portals) const
{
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
  auto third = [&](vtkIdType f, vtkIdType a, vtkIdType b)
  {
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
  auto lerp = [](const Vec2& a, const Vec2& b, double u) {
    return Vec2{ a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]) };
  };
  portals.clear();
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
    if (Cross(pa, pb, pc) > 0)
    {
      ey = { -ey[0], -ey[1] };
    }
    const Vec2 pd{ pa[0] + x * ex[0] + y * ey[0], pa[1] + x * ex[1] + y * ey[1] };
    // Left when crossing from c's side: c left of a->b means b is on the left.
    const bool bLeft = Cross(pa, pb, pc) > 0;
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
  return true;
}

//------------------------------------------------------------------------------
std::vector<CurveStraightener::Apex> CurveStraightener::Apexes(
  const std::vector<Portal>& portals) const
{
  auto area = [](const Vec2& a, const Vec2& b, const Vec2& c)
  { return (c[0] - a[0]) * (b[1] - a[1]) - (b[0] - a[0]) * (c[1] - a[1]); };
  auto same = [](const Vec2& a, const Vec2& b)
  { return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) < 1e-12; };
  std::vector<Apex> apexes{ { 0, true } };
  Vec2 apex = portals[0].Left, left = apex, right = apex;
  size_t leftIndex = 0, rightIndex = 0;
  // One side crossed the other: its end becomes the next apex, and the funnel starts again.
  auto restartAt = [&](size_t index, bool onLeft)
  {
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
  return apexes;
}

//------------------------------------------------------------------------------
void CurveStraightener::MapBack(const std::vector<Portal>& portals, const std::vector<Apex>& apexes,
  std::vector<PathPoint>& out, std::vector<vtkIdType>& flipAt) const
{
  const vtkIdType s = this->Request.Source, t = this->Request.Target;
  auto crossing = [&](const Portal& p, double u) { return this->Place(p.VA, p.VB, u); };
  auto add = [&](const PathPoint& p)
  {
    if (!out.empty() && out.back().B < 0 && p.B < 0 && out.back().A == p.A)
    {
      return;
    }
    out.push_back(p);
  };
  auto apexPoint = [&](const Apex& a) -> Vec2
  { return a.second ? portals[a.first].Left : portals[a.first].Right; };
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
      const double den = Cross(
        { 0.0, 0.0 }, { to[0] - from[0], to[1] - from[1] }, { p.B[0] - p.A[0], p.B[1] - p.A[1] });
      double u = 0.5;
      if (std::abs(den) > 1e-300)
      {
        u = Cross({ 0.0, 0.0 }, { p.A[0] - from[0], p.A[1] - from[1] },
              { to[0] - from[0], to[1] - from[1] }) /
            den;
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
}
} // namespace partition
} // namespace mimesh
