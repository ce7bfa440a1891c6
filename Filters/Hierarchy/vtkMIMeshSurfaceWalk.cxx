#include "vtkMIMeshSurfaceWalk.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace vtkMIMeshSurfaceWalk
{
void ClosestWeights(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, double w[3])
{
  const Vec3 ab = Sub(b, a), ac = Sub(c, a), ap = Sub(p, a);
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  auto set = [w](double x, double y, double z)
  {
    w[0] = x;
    w[1] = y;
    w[2] = z;
  };
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return set(1.0, 0.0, 0.0);
  }
  const Vec3 bp = Sub(p, b);
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return set(0.0, 1.0, 0.0);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double t = d1 / (d1 - d3);
    return set(1.0 - t, t, 0.0);
  }
  const Vec3 cp = Sub(p, c);
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return set(0.0, 0.0, 1.0);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double t = d2 / (d2 - d6);
    return set(1.0 - t, 0.0, t);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return set(0.0, 1.0 - t, t);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) // a flat triangle: its corners
  {
    return set(1.0, 0.0, 0.0);
  }
  set(va / sum, vb / sum, vc / sum);
}

double SquaredDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  double w[3];
  ClosestWeights(a, b, c, p, w);
  const Vec3 d{ p[0] - (w[0] * a[0] + w[1] * b[0] + w[2] * c[0]),
    p[1] - (w[0] * a[1] + w[1] * b[1] + w[2] * c[1]),
    p[2] - (w[0] * a[2] + w[1] * b[2] + w[2] * c[2]) };
  return Dot(d, d);
}

void PointTriangles(const std::vector<std::array<vtkIdType, 3>>& triangles,
  vtkIdType numberOfPoints, std::vector<vtkIdType>& start, std::vector<vtkIdType>& incident)
{
  start.assign(numberOfPoints + 1, 0);
  for (const auto& t : triangles)
  {
    for (vtkIdType v : t)
    {
      ++start[v + 1];
    }
  }
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    start[v + 1] += start[v];
  }
  incident.resize(start[numberOfPoints]);
  std::vector<vtkIdType> fill(start.begin(), start.end() - 1);
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    for (vtkIdType v : triangles[t])
    {
      incident[fill[v]++] = static_cast<vtkIdType>(t);
    }
  }
}

vtkIdType FirstOfTheClosest(const double* xyz,
  const std::vector<std::array<vtkIdType, 3>>& triangles, const std::vector<vtkIdType>& start,
  const std::vector<vtkIdType>& incident, vtkIdType t, const Vec3& p, double tolerance, double& d2)
{
  // The triangles around t's corners (t among them, up to three times) with their squared
  // distances, in a buffer each thread reuses.
  thread_local std::vector<std::pair<vtkIdType, double>> around;
  around.clear();
  double least = std::numeric_limits<double>::infinity();
  for (vtkIdType corner : triangles[t])
  {
    for (vtkIdType i = start[corner]; i < start[corner + 1]; ++i)
    {
      Vec3 c[3];
      for (int j = 0; j < 3; ++j)
      {
        const double* x = xyz + 3 * triangles[incident[i]][j];
        c[j] = { x[0], x[1], x[2] };
      }
      around.emplace_back(incident[i], SquaredDistance(p, c[0], c[1], c[2]));
      least = std::min(least, around.back().second);
    }
  }
  // Not (sqrt(least) + tolerance)^2: off the surface, two triangles that are not neighbours
  // (the two sides of a thin part) can be that close to equidistant, and only one of them is
  // around each locator answer.
  const double reach2 = least + tolerance * tolerance;
  vtkIdType first = -1;
  for (const auto& [u, e2] : around)
  {
    if (e2 <= reach2 && (first < 0 || u < first))
    {
      first = u;
      d2 = e2;
    }
  }
  return first;
}

void MeanValueWeights(
  const double* positions, vtkIdType v, const std::vector<vtkIdType>& ring, std::vector<double>& w)
{
  auto at = [positions](vtkIdType i) {
    return Vec3{ positions[3 * i], positions[3 * i + 1], positions[3 * i + 2] };
  };
  const size_t n = ring.size();
  const Vec3 centre = at(v);
  std::vector<Vec3> e(n);
  std::vector<double> r(n), tanHalf(n);
  for (size_t i = 0; i < n; ++i)
  {
    e[i] = Sub(at(ring[i]), centre);
    r[i] = std::sqrt(Dot(e[i], e[i]));
  }
  for (size_t i = 0; i < n; ++i)
  {
    const size_t j = (i + 1) % n;
    const Vec3 c = Cross(e[i], e[j]);
    const double denominator = r[i] * r[j] + Dot(e[i], e[j]);
    tanHalf[i] = denominator > 0.0 ? std::sqrt(Dot(c, c)) / denominator : 1e6;
  }
  double sum = 0.0;
  w.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    w[i] = r[i] > 0.0 ? (tanHalf[(i + n - 1) % n] + tanHalf[i]) / r[i] : 0.0;
    sum += w[i];
  }
  for (double& x : w)
  {
    x = sum > 0.0 ? x / sum : 1.0 / static_cast<double>(n);
  }
}

std::vector<Vec3> PointNormals(const vtkMIMeshInputLocator::InputLocator& in)
{
  std::vector<Vec3> normals(in.Points.size(), Vec3{ 0.0, 0.0, 0.0 });
  for (const auto& patch : in.Patches)
  {
    for (const auto& t : patch.Triangles)
    {
      const auto& p = in.Points;
      const Vec3 n = Cross(Sub(p[t[1]], p[t[0]]), Sub(p[t[2]], p[t[0]]));
      for (vtkIdType i : t)
      {
        for (int j = 0; j < 3; ++j)
        {
          normals[i][j] += n[j];
        }
      }
    }
  }
  for (auto& n : normals)
  {
    n = Unit(n);
  }
  return normals;
}

std::string Surface::Build(const vtkMIMeshInputLocator::InputLocator& in, const std::string& name)
{
  this->In = &in;
  this->Triangles.clear();
  this->PatchStart.assign(1, 0);
  for (const auto& patch : in.Patches)
  {
    this->Triangles.insert(this->Triangles.end(), patch.Triangles.begin(), patch.Triangles.end());
    this->PatchStart.push_back(static_cast<vtkIdType>(this->Triangles.size()));
  }
  vtkMIMeshSurfaceWalk::PointTriangles(this->Triangles, static_cast<vtkIdType>(in.Points.size()),
    this->PointStart, this->PointTriangles);
  this->TriangleNormals.resize(this->Triangles.size());
  this->PointNormals = vtkMIMeshSurfaceWalk::PointNormals(in);
  this->Area = 0.0;
  std::unordered_map<std::uint64_t, int> edges; // (a, b) with a < b -> triangles seen
  for (size_t t = 0; t < this->Triangles.size(); ++t)
  {
    const auto& tri = this->Triangles[t];
    const Vec3 n =
      Cross(Sub(in.Points[tri[1]], in.Points[tri[0]]), Sub(in.Points[tri[2]], in.Points[tri[0]]));
    this->TriangleNormals[t] = Unit(n);
    this->Area += 0.5 * std::sqrt(Dot(n, n));
    for (int i = 0; i < 3; ++i)
    {
      const auto a = static_cast<std::uint64_t>(std::min(tri[i], tri[(i + 1) % 3]));
      const auto b = static_cast<std::uint64_t>(std::max(tri[i], tri[(i + 1) % 3]));
      ++edges[(b << 32) | a];
    }
  }
  for (const auto& [key, count] : edges)
  {
    if (count != 2)
    {
      return name + ": the edge of cut-mesh points " + std::to_string(key & 0xffffffffu) + " and " +
             std::to_string(key >> 32) + " is in " + std::to_string(count) +
             " triangles of the patches (2 expected)";
    }
  }
  return {};
}

vtkIdType Surface::PatchOf(vtkIdType t, vtkIdType& local) const
{
  const auto at = std::upper_bound(this->PatchStart.begin(), this->PatchStart.end(), t);
  const vtkIdType f = static_cast<vtkIdType>(at - this->PatchStart.begin()) - 1;
  local = t - this->PatchStart[f];
  return f;
}

Hit Surface::Closest(vtkIdType t, const Vec3& y) const
{
  const auto& tri = this->Triangles[t];
  const auto& p = this->In->Points;
  Hit h;
  h.Triangle = t;
  ClosestWeights(p[tri[0]], p[tri[1]], p[tri[2]], y, h.B);
  for (int j = 0; j < 3; ++j)
  {
    h.P[j] = h.B[0] * p[tri[0]][j] + h.B[1] * p[tri[1]][j] + h.B[2] * p[tri[2]][j];
  }
  return h;
}

Hit Surface::Project(const Vec3& y, vtkIdType start) const
{
  Hit best = this->Closest(start, y);
  Vec3 d = Sub(best.P, y);
  double distance = Dot(d, d);
  // Each move strictly shortens the distance, so the walk ends; the cap guards against rounding.
  for (int step = 0; step < 100000; ++step)
  {
    if (best.B[0] > 0.0 && best.B[1] > 0.0 && best.B[2] > 0.0)
    {
      break; // inside the triangle: a local minimum
    }
    const auto& tri = this->Triangles[best.Triangle];
    Hit next = best;
    double shortest = distance;
    for (int i = 0; i < 3; ++i)
    {
      if (!(best.B[i] > 0.0))
      {
        continue;
      }
      for (vtkIdType j = this->PointStart[tri[i]]; j < this->PointStart[tri[i] + 1]; ++j)
      {
        const vtkIdType t = this->PointTriangles[j];
        if (t == best.Triangle)
        {
          continue;
        }
        const Hit h = this->Closest(t, y);
        const Vec3 e = Sub(h.P, y);
        const double de = Dot(e, e);
        if (de < shortest * (1.0 - 1e-12))
        {
          shortest = de;
          next = h;
        }
      }
    }
    if (next.Triangle == best.Triangle)
    {
      break;
    }
    best = next;
    distance = shortest;
  }
  return best;
}

Vec3 Surface::Normal(const Hit& h) const
{
  const auto& tri = this->Triangles[h.Triangle];
  Vec3 n{ 0.0, 0.0, 0.0 };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      n[j] += h.B[i] * this->PointNormals[tri[i]][j];
    }
  }
  n = Unit(n);
  return Dot(n, n) > 0.0 ? n : this->TriangleNormals[h.Triangle];
}

vtkIdType Surface::Parameter(const Hit& h, double uv[2]) const
{
  vtkIdType local;
  const vtkIdType f = this->PatchOf(h.Triangle, local);
  const auto& q = this->In->Patches[f].Uv[local];
  uv[0] = h.B[0] * q[0] + h.B[1] * q[2] + h.B[2] * q[4];
  uv[1] = h.B[0] * q[1] + h.B[1] * q[3] + h.B[2] * q[5];
  return f;
}

Hit Surface::Locate(vtkIdType f, const double uv[2]) const
{
  const auto& patch = this->In->Patches[f];
  Hit h;
  bool fallback = false;
  vtkIdType tested = 0;
  const vtkIdType local = patch.Locate(uv[0], uv[1], h.B, fallback, tested);
  h.Triangle = this->PatchStart[f] + local;
  const auto& tri = this->Triangles[h.Triangle];
  const auto& p = this->In->Points;
  for (int j = 0; j < 3; ++j)
  {
    h.P[j] = h.B[0] * p[tri[0]][j] + h.B[1] * p[tri[1]][j] + h.B[2] * p[tri[2]][j];
  }
  return h;
}

std::string Moving::Build(
  vtkMIMeshHierarchy* h, int k, const vtkMIMeshInputLocator::InputLocator& in)
{
  const std::string error = this->S.Build(in, "input " + std::to_string(k));
  if (!error.empty())
  {
    return error;
  }
  const vtkIdType V = h->GetNumberOfVertices();
  this->Scale = this->S.Area > 0.0 ? 1.0 / std::sqrt(this->S.Area) : 1.0;
  this->Positions = h->GetPositions(k)->GetPointer(0);
  this->At.resize(V);
  this->Fit.resize(V);
  for (vtkIdType v = 0; v < V; ++v)
  {
    double uv[2];
    h->GetVertexInputParameter(k, v, uv);
    this->At[v] = this->S.Locate(h->GetVertexInputFace(k, v), uv);
    this->At[v].P = this->P(v); // the fit's exact place (a corner, a curve point)
    this->Fit[v] = this->P(v);
  }
  return {};
}

void Moving::StoreParameters(vtkMIMeshHierarchy* h, int k) const
{
  const vtkIdType V = h->GetNumberOfVertices();
  vtkNew<vtkDoubleArray> params;
  params->SetName(vtkMIMeshArrayNames::InputParameter(k).c_str());
  params->SetNumberOfComponents(2);
  params->SetNumberOfTuples(V);
  vtkNew<vtkIdTypeArray> faces;
  faces->SetName(vtkMIMeshArrayNames::InputParameterFace(k).c_str());
  faces->SetNumberOfTuples(V);
  for (vtkIdType v = 0; v < V; ++v)
  {
    double uv[2];
    vtkIdType f = h->GetVertexBaseFace(v);
    if (h->GetVertexBaseKind(v) == vtkMIMeshHierarchy::ON_BASE_VERTEX)
    {
      h->GetVertexParameter(v, uv);
    }
    else
    {
      f = this->S.Parameter(this->At[v], uv);
    }
    params->SetTypedTuple(v, uv);
    faces->SetValue(v, f);
  }
  h->GetFieldData()->AddArray(params);
  h->GetFieldData()->AddArray(faces);
  h->GetPositions(k)->Modified();
}

void Moving::Carry(const vtkMIMeshHierarchy* h, const vtkMIMeshLevelCut& m, int level)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(m.Movable.size()),
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = first; i < last; ++i)
      {
        const vtkIdType v = m.Movable[i];
        vtkIdType parents[2];
        h->GetVertexParents(v, parents);
        if (h->GetVertexLevel(v) != level || parents[0] < 0 || parents[1] < 0)
        {
          continue;
        }
        Vec3 y = this->P(v);
        double moved = 0.0;
        for (vtkIdType a : parents)
        {
          const Vec3 d = Sub(this->P(a), this->Fit[a]);
          moved += Dot(d, d);
          for (int j = 0; j < 3; ++j)
          {
            y[j] += 0.5 * d[j];
          }
        }
        if (moved > 0.0)
        {
          this->Set(v, this->S.Project(y, this->At[v].Triangle));
        }
      }
    });
}

bool Folds(const Moving& in, const vtkMIMeshLevelCut& m, vtkIdType t, vtkIdType moved, const Hit* h)
{
  const auto& tri = m.Triangles[t];
  Vec3 p[3], n[3];
  for (int i = 0; i < 3; ++i)
  {
    const bool is = h && tri[i] == moved;
    p[i] = is ? h->P : in.P(tri[i]);
    n[i] = in.S.TriangleNormals[is ? h->Triangle : in.At[tri[i]].Triangle];
  }
  return ImageFolds(p, n);
}

int FoldFlags(
  const Moving& in, const vtkMIMeshLevelCut& m, vtkIdType v, const Hit& h, std::vector<char>& flags)
{
  flags.clear();
  for (vtkIdType i = m.Start[v]; i < m.Start[v + 1]; ++i)
  {
    flags.push_back(Folds(in, m, m.Incident[i], v, &h) ? 1 : 0);
  }
  return static_cast<int>(std::count(flags.begin(), flags.end(), 1));
}

bool NoNewFold(const std::vector<char>& before, const std::vector<char>& after)
{
  for (size_t i = 0; i < before.size(); ++i)
  {
    if (after[i] && !before[i])
    {
      return false;
    }
  }
  return true;
}

std::string Mode::Run(vtkMIMeshHierarchy* h,
  const std::vector<vtkMIMeshInputLocator::InputLocator>& locators,
  const std::vector<vtkMIMeshLevelCut>& levels, int iterations, MoveCounts& counts,
  const std::function<bool(double)>& progress)
{
  const int K = static_cast<int>(locators.size());
  this->Inputs.resize(K);
  for (int k = 0; k < K; ++k)
  {
    const std::string error = this->Inputs[k].Build(h, k, locators[k]);
    if (!error.empty())
    {
      return error;
    }
  }
  CountFolds(this->Inputs, levels, counts.Initial);
  this->Begin(levels);
  const int maxLevel = static_cast<int>(levels.size()) - 1;
  for (int level = 1; level <= maxLevel; ++level)
  {
    const vtkMIMeshLevelCut& m = levels[level];
    this->StartLevel(m, level);
    for (int round = 0; round < iterations; ++round)
    {
      const vtkIdType steps = this->Round(m, level);
      counts.Steps += steps;
      if (steps == 0)
      {
        break;
      }
    }
    if (!progress(static_cast<double>(level) / maxLevel))
    {
      return {};
    }
  }
  CountFolds(this->Inputs, levels, counts.Final);
  for (int k = 0; k < K; ++k)
  {
    this->Inputs[k].StoreParameters(h, k);
  }
  return {};
}

vtkIdType MoveByColour(const vtkMIMeshLevelCut& m, const std::function<int(size_t)>& move)
{
  std::atomic<vtkIdType> steps(0);
  for (const auto& colour : m.Colours)
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(colour.size()),
      [&](vtkIdType first, vtkIdType last)
      {
        vtkIdType local = 0;
        for (vtkIdType i = first; i < last; ++i)
        {
          local += move(static_cast<size_t>(colour[i]));
        }
        steps += local;
      });
  }
  return steps;
}

void CountFolds(const std::vector<Moving>& inputs, const std::vector<vtkMIMeshLevelCut>& levels,
  std::vector<vtkIdType>& out)
{
  for (size_t level = 1; level < levels.size(); ++level)
  {
    const vtkMIMeshLevelCut& m = levels[level];
    for (const Moving& in : inputs)
    {
      vtkIdType n = 0;
      for (size_t t = 0; t < m.Triangles.size(); ++t)
      {
        n += Folds(in, m, static_cast<vtkIdType>(t), -1, nullptr);
      }
      out.push_back(n);
    }
  }
}
} // namespace vtkMIMeshSurfaceWalk
