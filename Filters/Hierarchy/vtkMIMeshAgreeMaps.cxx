#include "vtkMIMeshAgreeMaps.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshLevelCut.h"
#include "vtkMIMeshSurfaceWalk.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace vtkMIMeshAgreeMaps
{
namespace
{
using vtkMIMeshSurfaceWalk::Hit;
using vtkMIMeshSurfaceWalk::Surface;
using Vec3 = vtkMIMeshSurfaceWalk::Vec3;
using vtkMIMeshSurfaceWalk::Cross;
using vtkMIMeshSurfaceWalk::Dot;
using vtkMIMeshSurfaceWalk::Sub;
using Vec2 = std::array<double, 2>;
constexpr double Infinite = std::numeric_limits<double>::infinity();

// One input: its surface, its scale (1 / sqrt(area), so that inputs of any size compare), and
// per hierarchy vertex where it is and where the fit put it.
struct Input
{
  Surface S;
  double Scale = 1.0;
  double* Positions = nullptr;
  std::vector<Hit> At;
  std::vector<Vec3> Fit;

  Vec3 P(vtkIdType v) const
  {
    return { this->Positions[3 * v], this->Positions[3 * v + 1], this->Positions[3 * v + 2] };
  }
  void Set(vtkIdType v, const Hit& h)
  {
    this->At[v] = h;
    std::copy(h.P.begin(), h.P.end(), this->Positions + 3 * v);
  }
};

// A tangent frame (t1, t2, n) at a point.
struct Frame
{
  Vec3 T1, T2;
  explicit Frame(const Vec3& n)
  {
    const Vec3 a = std::abs(n[0]) < 0.6 ? Vec3{ 1.0, 0.0, 0.0 } : Vec3{ 0.0, 1.0, 0.0 };
    Vec3 t = Cross(n, a);
    const double l = std::sqrt(Dot(t, t));
    this->T1 = { t[0] / l, t[1] / l, t[2] / l };
    this->T2 = Cross(n, this->T1);
  }
  Vec2 Of(const Vec3& d, double scale) const
  {
    return { scale * Dot(d, this->T1), scale * Dot(d, this->T2) };
  }
};

// One face (v, a, b) around the moving vertex: on each other input j its flattened image's
// inverse edge matrix and area (scaled), the source of the map to the moving input.
struct Source
{
  double Inverse[4]; // S^-1, row major
  double Area;
};
struct RingFace
{
  vtkIdType A, B, Face;
  std::vector<Source> Sources;
};

// Whether face t of cut m folds on input k (the image's normal at 90 degrees or more from the
// normal of the input's triangle under any corner, or flat), with `moved` at `h` (if given).
bool Folds(const Input& in, const vtkMIMeshLevelCut& m, vtkIdType t, vtkIdType moved, const Hit* h)
{
  const auto& tri = m.Triangles[t];
  Vec3 p[3], n[3];
  for (int i = 0; i < 3; ++i)
  {
    const bool is = h && tri[i] == moved;
    p[i] = is ? h->P : in.P(tri[i]);
    n[i] = in.S.TriangleNormals[is ? h->Triangle : in.At[tri[i]].Triangle];
  }
  return vtkMIMeshSurfaceWalk::ImageFolds(p, n);
}

// Flags of v's faces in cut m folding on input k with v at h.
int FoldFlags(
  const Input& in, const vtkMIMeshLevelCut& m, vtkIdType v, const Hit& h, std::vector<char>& flags)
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

// The symmetric Dirichlet energy (||J||^2 + ||J^-1||^2, weighted by the source's area) of the
// maps from every other input's image of v's faces to their image on the moving input, with
// the ring's edges e (scaled, in the moving input's tangent frame) and v offset by p: infinite
// when a face turns over in the frame (the energy's barrier).
double Energy(
  const std::vector<RingFace>& faces, const std::vector<std::array<Vec2, 2>>& e, const Vec2& p)
{
  double sum = 0.0;
  for (size_t f = 0; f < faces.size(); ++f)
  {
    const double t00 = e[f][0][0] - p[0], t10 = e[f][0][1] - p[1];
    const double t01 = e[f][1][0] - p[0], t11 = e[f][1][1] - p[1];
    const double det = t00 * t11 - t01 * t10;
    if (!(det > 0.0))
    {
      return Infinite;
    }
    for (const Source& s : faces[f].Sources)
    {
      const double* q = s.Inverse;
      const double j00 = t00 * q[0] + t01 * q[2], j01 = t00 * q[1] + t01 * q[3];
      const double j10 = t10 * q[0] + t11 * q[2], j11 = t10 * q[1] + t11 * q[3];
      const double dj = j00 * j11 - j01 * j10;
      const double fro = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11;
      sum += s.Area * fro * (1.0 + 1.0 / (dj * dj));
    }
  }
  return sum;
}

// The ring's edges of v at hit h on input k, in `frame` (the tangent frame at h).
std::vector<std::array<Vec2, 2>> Edges(
  const Input& in, const std::vector<RingFace>& faces, const Hit& h, const Frame& frame)
{
  std::vector<std::array<Vec2, 2>> e(faces.size());
  for (size_t f = 0; f < faces.size(); ++f)
  {
    e[f][0] = frame.Of(Sub(in.P(faces[f].A), h.P), in.Scale);
    e[f][1] = frame.Of(Sub(in.P(faces[f].B), h.P), in.Scale);
  }
  return e;
}

// The offset of v in its frame of least energy: Newton's method on the 2 x 2 problem, with
// the derivatives by central differences and a backtracking line search.
Vec2 Minimize(const std::vector<RingFace>& faces, const std::vector<std::array<Vec2, 2>>& e)
{
  double reach = Infinite;
  for (const auto& f : e)
  {
    for (const Vec2& x : f)
    {
      reach = std::min(reach, std::hypot(x[0], x[1]));
    }
  }
  const double h = 1e-4 * reach;
  Vec2 p{ 0.0, 0.0 };
  double value = Energy(faces, e, p);
  for (int iteration = 0; iteration < 4; ++iteration)
  {
    auto at = [&](double dx, double dy) { return Energy(faces, e, { p[0] + dx, p[1] + dy }); };
    const double xp = at(h, 0), xm = at(-h, 0), yp = at(0, h), ym = at(0, -h);
    const double pp = at(h, h), pm = at(h, -h), mp = at(-h, h), mm = at(-h, -h);
    if (!std::isfinite(xp + xm + yp + ym + pp + pm + mp + mm))
    {
      break;
    }
    const double gx = (xp - xm) / (2 * h), gy = (yp - ym) / (2 * h);
    const double hxx = (xp - 2 * value + xm) / (h * h), hyy = (yp - 2 * value + ym) / (h * h);
    const double hxy = (pp - pm - mp + mm) / (4 * h * h);
    const double det = hxx * hyy - hxy * hxy;
    Vec2 d;
    if (hxx > 0.0 && det > 0.0)
    {
      d = { -(hyy * gx - hxy * gy) / det, -(hxx * gy - hxy * gx) / det };
    }
    else
    {
      const double g = std::hypot(gx, gy);
      d = { -0.25 * reach * gx / g, -0.25 * reach * gy / g };
    }
    // At most half way to the nearest ring vertex per iteration.
    const double length = std::hypot(d[0], d[1]);
    if (length > 0.5 * reach)
    {
      d = { d[0] * 0.5 * reach / length, d[1] * 0.5 * reach / length };
    }
    bool lowered = false;
    for (double a = 1.0; a > 1e-3; a *= 0.5)
    {
      const Vec2 q{ p[0] + a * d[0], p[1] + a * d[1] };
      const double trial = Energy(faces, e, q);
      if (trial < value)
      {
        p = q;
        value = trial;
        lowered = true;
        break;
      }
    }
    if (!lowered || std::hypot(d[0], d[1]) < 1e-6 * reach)
    {
      break;
    }
  }
  // In all at most half way to the nearest ring vertex, where the tangent plane still
  // describes the surface.
  constexpr double cap = 0.5;
  const double length = std::hypot(p[0], p[1]);
  if (length > cap * reach)
  {
    p = { p[0] * cap * reach / length, p[1] * cap * reach / length };
  }
  return p;
}

struct Agreement
{
  vtkMIMeshHierarchy* H = nullptr;
  std::vector<Input> Inputs;
  int Reference = 0;

  // The faces of cut m around v with each other input's flattened image.
  std::vector<RingFace> Ring(const vtkMIMeshLevelCut& m, vtkIdType v, int k) const
  {
    std::vector<RingFace> faces;
    for (vtkIdType i = m.Start[v]; i < m.Start[v + 1]; ++i)
    {
      const auto& t = m.Triangles[m.Incident[i]];
      const int c = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
      RingFace f{ t[(c + 1) % 3], t[(c + 2) % 3], m.Incident[i], {} };
      for (int j = 0; j < static_cast<int>(this->Inputs.size()); ++j)
      {
        if (j == k)
        {
          continue;
        }
        const Input& in = this->Inputs[j];
        const Vec3 p = in.P(v);
        Vec3 a = Sub(in.P(f.A), p), b = Sub(in.P(f.B), p);
        for (int x = 0; x < 3; ++x)
        {
          a[x] *= in.Scale;
          b[x] *= in.Scale;
        }
        const double la = std::sqrt(Dot(a, a));
        const Vec3 n = Cross(a, b);
        const double area2 = std::sqrt(Dot(n, n));
        if (!(la > 0.0) || !(area2 > 1e-12 * Dot(a, a)))
        {
          continue; // a flat image on input j says nothing of the map
        }
        // S = [(la, 0), (a.b / la, area2 / la)] (columns): det S = area2.
        const double s00 = la, s01 = Dot(a, b) / la, s11 = area2 / la;
        Source s;
        s.Inverse[0] = s11 / area2;
        s.Inverse[1] = -s01 / area2;
        s.Inverse[2] = 0.0;
        s.Inverse[3] = s00 / area2;
        s.Area = 0.5 * area2;
        f.Sources.push_back(s);
      }
      faces.push_back(std::move(f));
    }
    return faces;
  }

  // The energy of v's faces on input k with v at h (infinite when one turns over).
  double EnergyAt(const std::vector<RingFace>& faces, int k, const Hit& h) const
  {
    const Input& in = this->Inputs[k];
    return Energy(faces, Edges(in, faces, h, Frame(in.S.Normal(h))), { 0.0, 0.0 });
  }

  // The surface point of v moved by `fraction` of offset p (scaled, in `frame`, the tangent
  // frame at v's place) on input k.
  Hit Moved(int k, vtkIdType v, const Frame& frame, const Vec2& p, double fraction) const
  {
    const Input& in = this->Inputs[k];
    const Hit& from = in.At[v];
    Vec3 y = from.P;
    for (int j = 0; j < 3; ++j)
    {
      y[j] += fraction * (p[0] * frame.T1[j] + p[1] * frame.T2[j]) / in.Scale;
    }
    return in.S.Project(y, from.Triangle);
  }

  // Unfolds v's faces on input k: towards the place the other inputs give v in its ring (the
  // mean of their mean value weights), the first of the fractions 1, 1/2, ... 1/8 of the way
  // that folds fewer of v's faces and none that did not fold.
  // Where the other inputs have v in its ring (the mean of their mean value weights), on
  // input k.
  Vec3 Target(vtkIdType v, const std::vector<vtkIdType>& ring, int k) const
  {
    const Input& in = this->Inputs[k];
    std::vector<double> lambda(ring.size(), 0.0), w;
    const int K = static_cast<int>(this->Inputs.size());
    for (int j = 0; j < K; ++j)
    {
      if (j != k)
      {
        vtkMIMeshSurfaceWalk::MeanValueWeights(this->Inputs[j].Positions, v, ring, w);
        for (size_t i = 0; i < ring.size(); ++i)
        {
          lambda[i] += w[i] / (K - 1);
        }
      }
    }
    Vec3 target{ 0.0, 0.0, 0.0 };
    for (size_t i = 0; i < ring.size(); ++i)
    {
      const Vec3 q = in.P(ring[i]);
      for (int j = 0; j < 3; ++j)
      {
        target[j] += lambda[i] * q[j];
      }
    }
    return target;
  }

  int Unfold(const vtkMIMeshLevelCut& m, vtkIdType v, const std::vector<vtkIdType>& ring, int k,
    const std::vector<char>& before, int folded)
  {
    Input& in = this->Inputs[k];
    const Vec3 target = this->Target(v, ring, k);
    const Frame frame(in.S.Normal(in.At[v]));
    const Vec2 p = frame.Of(Sub(target, in.At[v].P), in.Scale);
    std::vector<char> after;
    for (double fraction = 1.0; fraction > 0.1; fraction *= 0.5)
    {
      const Hit h = this->Moved(k, v, frame, p, fraction);
      if (FoldFlags(in, m, v, h, after) < folded && NoNewFold(before, after))
      {
        in.Set(v, h);
        return 1;
      }
    }
    return 0;
  }

  // One vertex on one input: unfold where a face folds, else (not on the reference) the step
  // of least energy that folds no face.
  int Move(const vtkMIMeshLevelCut& m, size_t index, int k)
  {
    const vtkIdType v = m.Movable[index];
    Input& in = this->Inputs[k];
    std::vector<char> before, after;
    const int folded = FoldFlags(in, m, v, in.At[v], before);
    if (folded > 0)
    {
      return this->Unfold(m, v, m.Rings[index], k, before, folded);
    }
    if (k == this->Reference)
    {
      return 0;
    }
    const std::vector<RingFace> faces = this->Ring(m, v, k);
    const Frame frame(in.S.Normal(in.At[v]));
    const auto e = Edges(in, faces, in.At[v], frame);
    const double current = Energy(faces, e, { 0.0, 0.0 });
    if (!std::isfinite(current))
    {
      return 0;
    }
    const Vec2 p = Minimize(faces, e);
    if (p[0] == 0.0 && p[1] == 0.0)
    {
      return 0;
    }
    for (double fraction = 1.0; fraction > 0.1; fraction *= 0.5)
    {
      const Hit h = this->Moved(k, v, frame, p, fraction);
      if (this->EnergyAt(faces, k, h) < current && FoldFlags(in, m, v, h, after) == 0)
      {
        in.Set(v, h);
        return 1;
      }
    }
    return 0;
  }

  // Level l's vertices follow their parents on each input but the reference: moved by the mean
  // of the parents' displacements since the fit, then back onto the surface.
  void Carry(const vtkMIMeshLevelCut& m, int level)
  {
    const int K = static_cast<int>(this->Inputs.size());
    vtkSMPTools::For(0, static_cast<vtkIdType>(m.Movable.size()),
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType i = first; i < last; ++i)
        {
          const vtkIdType v = m.Movable[i];
          if (this->H->GetVertexLevel(v) != level)
          {
            continue;
          }
          vtkIdType parents[2];
          this->H->GetVertexParents(v, parents);
          for (int k = 0; k < K; ++k)
          {
            Input& in = this->Inputs[k];
            if (k == this->Reference || parents[0] < 0 || parents[1] < 0)
            {
              continue;
            }
            Vec3 y = in.P(v);
            double moved = 0.0;
            for (vtkIdType a : parents)
            {
              const Vec3 d = Sub(in.P(a), in.Fit[a]);
              moved += Dot(d, d);
              for (int j = 0; j < 3; ++j)
              {
                y[j] += 0.5 * d[j];
              }
            }
            if (moved > 0.0)
            {
              in.Set(v, in.S.Project(y, in.At[v].Triangle));
            }
          }
        }
      });
  }

  vtkIdType CountFolds(const vtkMIMeshLevelCut& m, int k) const
  {
    vtkIdType n = 0;
    for (size_t t = 0; t < m.Triangles.size(); ++t)
    {
      n += Folds(this->Inputs[k], m, static_cast<vtkIdType>(t), -1, nullptr) ? 1 : 0;
    }
    return n;
  }
};
} // namespace

std::string Run(vtkMIMeshHierarchy* h,
  const std::vector<vtkMIMeshInputLocator::InputLocator>& inputs,
  const std::vector<vtkMIMeshLevelCut>& levels, int iterations, int reference, Counts& counts,
  const std::function<bool(double)>& progress)
{
  Agreement r;
  r.H = h;
  r.Reference = reference;
  const int K = static_cast<int>(inputs.size());
  const vtkIdType V = h->GetNumberOfVertices();
  r.Inputs.resize(K);
  for (int k = 0; k < K; ++k)
  {
    Input& in = r.Inputs[k];
    const std::string error = in.S.Build(inputs[k], "input " + std::to_string(k));
    if (!error.empty())
    {
      return error;
    }
    in.Scale = in.S.Area > 0.0 ? 1.0 / std::sqrt(in.S.Area) : 1.0;
    in.Positions = h->GetPositions(k)->GetPointer(0);
    in.At.resize(V);
    in.Fit.resize(V);
    for (vtkIdType v = 0; v < V; ++v)
    {
      double uv[2];
      h->GetVertexInputParameter(k, v, uv);
      in.At[v] = in.S.Locate(h->GetVertexInputFace(k, v), uv);
      in.At[v].P = in.P(v); // the fit's exact place (a corner, a curve point)
      in.Fit[v] = in.P(v);
    }
  }
  const int maxLevel = static_cast<int>(levels.size()) - 1;
  for (int level = 1; level <= maxLevel; ++level)
  {
    for (int k = 0; k < K; ++k)
    {
      counts.Initial.push_back(r.CountFolds(levels[level], k));
    }
  }
  for (int level = 1; level <= maxLevel; ++level)
  {
    const vtkMIMeshLevelCut& m = levels[level];
    r.Carry(m, level);
    for (int round = 0; round < iterations; ++round)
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
              for (int k = 0; k < K; ++k)
              {
                local += r.Move(m, static_cast<size_t>(colour[i]), k);
              }
            }
            steps += local;
          });
      }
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
  for (int level = 1; level <= maxLevel; ++level)
  {
    for (int k = 0; k < K; ++k)
    {
      counts.Final.push_back(r.CountFolds(levels[level], k));
    }
  }
  for (int k = 0; k < K; ++k)
  {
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
        f = r.Inputs[k].S.Parameter(r.Inputs[k].At[v], uv);
      }
      params->SetTypedTuple(v, uv);
      faces->SetValue(v, f);
    }
    h->GetFieldData()->AddArray(params);
    h->GetFieldData()->AddArray(faces);
    h->GetPositions(k)->Modified();
  }
  return {};
}
} // namespace vtkMIMeshAgreeMaps
