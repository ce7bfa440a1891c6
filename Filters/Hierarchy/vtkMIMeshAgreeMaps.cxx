#include "vtkMIMeshAgreeMaps.h"

#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshLevelCut.h"
#include "vtkMIMeshSurfaceWalk.h"

#include <algorithm>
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
using vtkMIMeshSurfaceWalk::Vec2;
constexpr double Infinite = std::numeric_limits<double>::infinity();

using Input = vtkMIMeshSurfaceWalk::Moving;
using vtkMIMeshSurfaceWalk::FoldFlags;
using vtkMIMeshSurfaceWalk::Frame;
using vtkMIMeshSurfaceWalk::NoNewFold;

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

// The offset of v in its frame of least energy, within reach of its nearest ring vertex.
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
  return vtkMIMeshSurfaceWalk::Minimize([&](const Vec2& p) { return Energy(faces, e, p); }, reach);
}

} // namespace

// The faces of cut m around v with each other input's flattened image.
std::vector<RingFace> Ring(
  const std::vector<Input>& inputs, const vtkMIMeshLevelCut& m, vtkIdType v, int k)
{
  std::vector<RingFace> faces;
  for (vtkIdType i = m.Start[v]; i < m.Start[v + 1]; ++i)
  {
    const auto& t = m.Triangles[m.Incident[i]];
    const int c = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    RingFace f{ t[(c + 1) % 3], t[(c + 2) % 3], m.Incident[i], {} };
    for (int j = 0; j < static_cast<int>(inputs.size()); ++j)
    {
      if (j == k)
      {
        continue;
      }
      const Input& in = inputs[j];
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

double Distortion::operator()(const Vec2& p) const
{
  return Energy(this->Faces, this->E, p);
}

Distortion MakeDistortion(const std::vector<vtkMIMeshSurfaceWalk::Moving>& inputs,
  const vtkMIMeshLevelCut& m, vtkIdType v, int k, const vtkMIMeshSurfaceWalk::Frame& frame)
{
  Distortion d;
  d.Faces = Ring(inputs, m, v, k);
  d.E = Edges(inputs[k], d.Faces, inputs[k].At[v], frame);
  return d;
}

namespace
{
// The surface point of v moved by `fraction` of offset p (scaled, in `frame`, the tangent
// frame at v's place) on input k.
Hit Moved(const Input& in, vtkIdType v, const Frame& frame, const Vec2& p, double fraction)
{
  const Hit& from = in.At[v];
  Vec3 y = from.P;
  for (int j = 0; j < 3; ++j)
  {
    y[j] += fraction * (p[0] * frame.T1[j] + p[1] * frame.T2[j]) / in.Scale;
  }
  return in.S.Project(y, from.Triangle);
}

// Where the other inputs have v in its ring (the mean of their mean value weights), on
// input k.
Vec3 Target(
  const std::vector<Input>& inputs, vtkIdType v, const std::vector<vtkIdType>& ring, int k)
{
  const Input& in = inputs[k];
  std::vector<double> lambda(ring.size(), 0.0), w;
  const int K = static_cast<int>(inputs.size());
  for (int j = 0; j < K; ++j)
  {
    if (j != k)
    {
      vtkMIMeshSurfaceWalk::MeanValueWeights(inputs[j].Positions, v, ring, w);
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

} // namespace

int Unfold(std::vector<Input>& inputs, const vtkMIMeshLevelCut& m, vtkIdType v,
  const std::vector<vtkIdType>& ring, int k, const std::vector<char>& before, int folded)
{
  Input& in = inputs[k];
  const Vec3 target = Target(inputs, v, ring, k);
  const Frame frame(in.S.Normal(in.At[v]));
  const Vec2 p = frame.Of(Sub(target, in.At[v].P), in.Scale);
  std::vector<char> after;
  for (double fraction = 1.0; fraction > 0.1; fraction *= 0.5)
  {
    const Hit h = Moved(in, v, frame, p, fraction);
    if (FoldFlags(in, m, v, h, after) < folded && NoNewFold(before, after))
    {
      in.Set(v, h);
      return 1;
    }
  }
  return 0;
}

namespace
{
struct Agreement : vtkMIMeshSurfaceWalk::Mode
{
  vtkMIMeshHierarchy* H = nullptr;
  int Reference = 0;

  // The energy of v's faces on input k with v at h (infinite when one turns over).
  double EnergyAt(const std::vector<RingFace>& faces, int k, const Hit& h) const
  {
    const Input& in = this->Inputs[k];
    return Energy(faces, Edges(in, faces, h, Frame(in.S.Normal(h))), { 0.0, 0.0 });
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
      return vtkMIMeshAgreeMaps::Unfold(this->Inputs, m, v, m.Rings[index], k, before, folded);
    }
    if (k == this->Reference)
    {
      return 0;
    }
    const std::vector<RingFace> faces = vtkMIMeshAgreeMaps::Ring(this->Inputs, m, v, k);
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
      const Hit h = Moved(in, v, frame, p, fraction);
      if (this->EnergyAt(faces, k, h) < current && FoldFlags(in, m, v, h, after) == 0)
      {
        in.Set(v, h);
        return 1;
      }
    }
    return 0;
  }

  // Level l's vertices follow their parents on each input but the reference.
  void StartLevel(const vtkMIMeshLevelCut& m, int level) override
  {
    for (int k = 0; k < static_cast<int>(this->Inputs.size()); ++k)
    {
      if (k != this->Reference)
      {
        this->Inputs[k].Carry(this->H, m, level);
      }
    }
  }

  // Every movable vertex of cut m on every input.
  vtkIdType Round(const vtkMIMeshLevelCut& m, int) override
  {
    return vtkMIMeshSurfaceWalk::MoveByColour(m,
      [&](size_t index)
      {
        int moved = 0;
        for (int k = 0; k < static_cast<int>(this->Inputs.size()); ++k)
        {
          moved += this->Move(m, index, k);
        }
        return moved;
      });
  }
};
} // namespace

std::string Run(vtkMIMeshHierarchy* h,
  const std::vector<vtkMIMeshInputLocator::InputLocator>& inputs,
  const std::vector<vtkMIMeshLevelCut>& levels, int iterations, int reference,
  vtkMIMeshSurfaceWalk::MoveCounts& counts, const std::function<bool(double)>& progress)
{
  Agreement r;
  r.H = h;
  r.Reference = reference;
  return r.Run(h, inputs, levels, iterations, counts, progress);
}
} // namespace vtkMIMeshAgreeMaps
