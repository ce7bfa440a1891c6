#include "vtkMIMeshOptimizeCorrespondence.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshAgreeMaps.h"
#include "vtkMIMeshApproximateInputs.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshInputLocator.h"
#include "vtkMIMeshLevelCut.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMIMeshSurfaceWalk.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>

vtkStandardNewMacro(vtkMIMeshOptimizeCorrespondence);

namespace
{
using vtkMIMeshInputLocator::InputLocator;
using Vec3 = vtkMIMeshInputLocator::Vec3;
using Uv = std::array<double, 2>;

using vtkMIMeshSurfaceWalk::Cross;
using vtkMIMeshSurfaceWalk::Dot;
using vtkMIMeshSurfaceWalk::Sub;
using vtkMIMeshSurfaceWalk::Unit;

// Parameters stay this far inside their base face or base edge.
constexpr double Inside = 1e-9;

// Where a vertex is on one input: its position, the input's normal there, and how its
// position changes with its parameter (the columns d p / d u, d p / d v inside a base face;
// d p / d t in the first column on a base edge).
struct Place
{
  Vec3 P{};
  Vec3 N{};
  Vec3 Du{};
  Vec3 Dv{};
  bool OnSurface = false; // located inside a parameter triangle (no fallback)
};

// One input: its locator, its point normals, and per vertex of the hierarchy its parameter,
// position and normal.
struct InputState
{
  const InputLocator* In = nullptr;
  std::vector<Vec3> PointNormals;
  std::vector<Uv> Params; // on the vertex's base face
  std::vector<Vec3> Normals;
  double* Positions = nullptr;
};

// What every step reads: the hierarchy and the inputs.
struct Context
{
  vtkMIMeshHierarchy* H = nullptr;
  const vtkMIMeshBaseTopology* Base = nullptr;
  std::vector<InputState> Inputs;

  // The (u, v) of `uv` (on the vertex's base face) on base face `face`.
  Uv InFace(vtkIdType vertex, const Uv& uv, vtkIdType face) const
  {
    const vtkIdType own = this->H->GetVertexBaseFace(vertex);
    if (own == face)
    {
      return uv;
    }
    const double w[3] = { 1.0 - uv[0] - uv[1], uv[0], uv[1] };
    double out[3];
    vtkMIMeshHierarchy::MapWeights(this->Base, own, w, face, out);
    return { out[1], out[2] };
  }

  // A parameter of edge vertex `vertex` exactly on its base edge: t (the weight of the edge's
  // second vertex, as vtkMIMeshInputLocator::CornerWeight reads it) kept to a multiple of
  // 2^-52 inside (0, 1), so that 1 - t is exact and the third corner's weight is exactly 0.
  Uv OnEdge(vtkIdType vertex, const Uv& uv) const
  {
    const vtkIdType face = this->H->GetVertexBaseFace(vertex);
    const auto edge = this->Base->Edge(this->H->GetVertexBaseElement(vertex));
    double t = vtkMIMeshInputLocator::CornerWeight(*this->Base, face, uv.data(), edge.second);
    t = std::ldexp(std::nearbyint(std::ldexp(std::clamp(t, Inside, 1.0 - Inside), 52)), -52);
    const auto& corners = this->Base->Face(face);
    double w[3];
    for (int i = 0; i < 3; ++i)
    {
      w[i] = corners[i] == edge.second ? t : (corners[i] == edge.first ? 1.0 - t : 0.0);
    }
    return { w[1], w[2] };
  }

  // The vertex on input k at parameter uv (eq. (2)); base vertices at their corner.
  Place Locate(int k, vtkIdType vertex, const Uv& uv) const
  {
    const InputState& s = this->Inputs[k];
    const InputLocator& in = *s.In;
    const int kind = this->H->GetVertexBaseKind(vertex);
    const vtkIdType element = this->H->GetVertexBaseElement(vertex);
    Place r;
    if (kind == vtkMIMeshHierarchy::ON_BASE_VERTEX)
    {
      const vtkIdType c = in.Corner[element];
      r.P = in.Points[c];
      r.N = s.PointNormals[c];
      r.OnSurface = true;
      return r;
    }
    if (kind == vtkMIMeshHierarchy::ON_BASE_EDGE)
    {
      const double t = vtkMIMeshInputLocator::CornerWeight(*this->Base,
        this->H->GetVertexBaseFace(vertex), uv.data(), this->Base->Edge(element).second);
      const auto& curve = in.Curves[element];
      double a;
      const size_t i = in.CurveSegment(element, t, a);
      const vtkIdType p0 = curve.Points[i], p1 = curve.Points[i + 1];
      const double span = curve.T[i + 1] - curve.T[i];
      for (int j = 0; j < 3; ++j)
      {
        r.P[j] = (1.0 - a) * in.Points[p0][j] + a * in.Points[p1][j];
        r.N[j] = (1.0 - a) * s.PointNormals[p0][j] + a * s.PointNormals[p1][j];
        r.Du[j] = span > 0.0 ? (in.Points[p1][j] - in.Points[p0][j]) / span : 0.0;
      }
      r.N = Unit(r.N);
      r.OnSurface = span > 0.0;
      return r;
    }
    const auto& patch = in.Patches[element];
    double b[3];
    bool fallback = false;
    vtkIdType tested = 0;
    const vtkIdType t = patch.Locate(uv[0], uv[1], b, fallback, tested);
    const auto& tri = patch.Triangles[t];
    const auto& q = patch.Uv[t];
    for (int j = 0; j < 3; ++j)
    {
      r.P[j] =
        b[0] * in.Points[tri[0]][j] + b[1] * in.Points[tri[1]][j] + b[2] * in.Points[tri[2]][j];
      r.N[j] = b[0] * s.PointNormals[tri[0]][j] + b[1] * s.PointNormals[tri[1]][j] +
               b[2] * s.PointNormals[tri[2]][j];
    }
    // The normal of the triangle that holds the vertex (the one `mimesh error` compares with,
    // vtkMIMeshSurfaceDistance: the closest triangle's).
    r.N = Unit(
      Cross(Sub(in.Points[tri[1]], in.Points[tri[0]]), Sub(in.Points[tri[2]], in.Points[tri[0]])));
    // J = [P1 - P0, P2 - P0] D^-1 with D = [uv1 - uv0, uv2 - uv0] (columns).
    const double a11 = q[2] - q[0], a21 = q[3] - q[1], a12 = q[4] - q[0], a22 = q[5] - q[1];
    const double det = a11 * a22 - a12 * a21;
    const Vec3 e1 = Sub(in.Points[tri[1]], in.Points[tri[0]]);
    const Vec3 e2 = Sub(in.Points[tri[2]], in.Points[tri[0]]);
    for (int j = 0; j < 3; ++j)
    {
      r.Du[j] = (e1[j] * a22 - e2[j] * a21) / det;
      r.Dv[j] = (-e1[j] * a12 + e2[j] * a11) / det;
    }
    r.OnSurface = !fallback && det != 0.0;
    return r;
  }
};

// Step 3's rules for triangle t on input k, with vertex `moved` at (p, n, uv) instead.
bool Violates(const Context& c, const vtkMIMeshLevelCut& m, int k, vtkIdType t, vtkIdType moved,
  const Place& place, const Uv& uv)
{
  const InputState& s = c.Inputs[k];
  const auto& tri = m.Triangles[t];
  Vec3 p[3], n[3];
  Uv q[3];
  for (int i = 0; i < 3; ++i)
  {
    const vtkIdType v = tri[i];
    const bool is = v == moved;
    p[i] =
      is ? place.P : Vec3{ s.Positions[3 * v], s.Positions[3 * v + 1], s.Positions[3 * v + 2] };
    n[i] = is ? place.N : s.Normals[v];
    q[i] = c.InFace(v, is ? uv : s.Params[v], m.BaseFace[t]);
  }
  const double area =
    (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[2][0] - q[0][0]) * (q[1][1] - q[0][1]);
  if (!(area > 0.0))
  {
    return true;
  }
  return vtkMIMeshSurfaceWalk::ImageFolds(p, n);
}

// The largest chord error of v's edges on input k with v at (place, uv): the distance from
// each edge's middle to the surface point at the middle of its ends' parameters (where the
// next level would put its vertex), so that a step that unfolds a face does not cut through
// the surface elsewhere.
std::array<double, 2> ChordError(const Context& c, const vtkMIMeshLevelCut& m, int k, vtkIdType v,
  const Place& place, const Uv& uv)
{
  const InputState& s = c.Inputs[k];
  double worst = 0.0, sum = 0.0;
  for (vtkIdType i = m.Start[v]; i < m.Start[v + 1]; ++i)
  {
    const vtkIdType t = m.Incident[i];
    const auto& tri = m.Triangles[t];
    const int at = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
    const vtkIdType w = tri[(at + 1) % 3];
    const vtkIdType face = m.BaseFace[t];
    const Uv a = c.InFace(v, uv, face), b = c.InFace(w, s.Params[w], face);
    const auto& patch = s.In->Patches[face];
    double bc[3];
    bool fallback = false;
    vtkIdType tested = 0;
    const vtkIdType hit =
      patch.Locate(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), bc, fallback, tested);
    const auto& pts = patch.Triangles[hit];
    Vec3 middle;
    for (int j = 0; j < 3; ++j)
    {
      const double surface = bc[0] * s.In->Points[pts[0]][j] + bc[1] * s.In->Points[pts[1]][j] +
                             bc[2] * s.In->Points[pts[2]][j];
      middle[j] = 0.5 * (place.P[j] + s.Positions[3 * w + j]) - surface;
    }
    worst = std::max(worst, std::sqrt(Dot(middle, middle)));
    sum += Dot(middle, middle);
    // The face's centre likewise.
    const Uv d = c.InFace(tri[(at + 2) % 3], s.Params[tri[(at + 2) % 3]], face);
    const vtkIdType inside =
      patch.Locate((a[0] + b[0] + d[0]) / 3.0, (a[1] + b[1] + d[1]) / 3.0, bc, fallback, tested);
    const auto& q = patch.Triangles[inside];
    const vtkIdType u = tri[(at + 2) % 3];
    for (int j = 0; j < 3; ++j)
    {
      const double surface = bc[0] * s.In->Points[q[0]][j] + bc[1] * s.In->Points[q[1]][j] +
                             bc[2] * s.In->Points[q[2]][j];
      middle[j] = (place.P[j] + s.Positions[3 * w + j] + s.Positions[3 * u + j]) / 3.0 - surface;
    }
    worst = std::max(worst, std::sqrt(Dot(middle, middle)));
    sum += Dot(middle, middle);
  }
  return { worst, sum };
}

// A step's chord errors against those before it: the largest and the sum of squares, neither
// more than `growth` (squared for the sum) times what they were.
bool WithinChord(
  const std::array<double, 2>& after, const std::array<double, 2>& before, double growth)
{
  return after[0] <= growth * before[0] && after[1] <= growth * growth * before[1];
}

// The parameter step for displacement d at `place`: the least-squares inverse of the
// Jacobian (a vertex on a base edge moves along its curve only), on the vertex's base face.
Uv ParameterStep(const Context& c, vtkIdType v, const Place& place, const Vec3& d)
{
  if (c.H->GetVertexBaseKind(v) == vtkMIMeshHierarchy::ON_BASE_EDGE)
  {
    const double g = Dot(place.Du, place.Du);
    const double dt = g > 0.0 ? Dot(d, place.Du) / g : 0.0;
    // t is the weight of the edge's second vertex on the vertex's base face.
    const auto& corners = c.Base->Face(c.H->GetVertexBaseFace(v));
    const vtkIdType element = c.H->GetVertexBaseElement(v);
    const vtkIdType first = c.Base->Edge(element).first, second = c.Base->Edge(element).second;
    double w[3] = { 0.0, 0.0, 0.0 };
    for (int i = 0; i < 3; ++i)
    {
      w[i] = corners[i] == second ? dt : (corners[i] == first ? -dt : 0.0);
    }
    return { w[1], w[2] };
  }
  const double a = Dot(place.Du, place.Du), b = Dot(place.Du, place.Dv),
               e = Dot(place.Dv, place.Dv);
  const double det = a * e - b * b;
  if (!(det > 0.0))
  {
    return { 0.0, 0.0 };
  }
  const double x = Dot(place.Du, d), y = Dot(place.Dv, d);
  return { (e * x - b * y) / det, (a * y - b * x) / det };
}

// The distance from v to its nearest ring neighbour in v's parameter domain on one input.
double NearestNeighbour(
  const Context& c, const InputState& s, vtkIdType v, const std::vector<vtkIdType>& ring)
{
  const vtkIdType face = c.H->GetVertexBaseFace(v);
  const Uv& uv = s.Params[v];
  double nearest = 1.0;
  for (vtkIdType w : ring)
  {
    const Uv q = c.InFace(w, s.Params[w], face);
    nearest = std::min(nearest, std::hypot(q[0] - uv[0], q[1] - uv[1]));
  }
  return nearest;
}

// The largest s <= 1 keeping uv + s step inside the base face (weights >= Inside).
double FeasibleFraction(const Uv& uv, const Uv& step)
{
  const double w[3] = { 1.0 - uv[0] - uv[1], uv[0], uv[1] };
  const double dw[3] = { -step[0] - step[1], step[0], step[1] };
  double s = 1.0;
  for (int i = 0; i < 3; ++i)
  {
    // Weights that are 0 stay 0 (the third corner of an edge vertex).
    if (dw[i] < 0.0 && w[i] > 0.0)
    {
      s = std::min(s, 0.9 * (w[i] - Inside) / -dw[i]);
    }
  }
  return std::max(0.0, s);
}

// Step 2-3 for one vertex on every input; returns the steps taken.
// Violations of v's faces on input k, summed over the cuts from `level` to the deepest (v is
// a vertex of each of them), with v at (place, uv).
// `flags` gets one flag per face, in the order of the cuts and their incidences.
int CountAllViolations(const Context& c, const std::vector<vtkMIMeshLevelCut>& levels, int level,
  int k, vtkIdType v, const Place& place, const Uv& uv, std::vector<char>& flags)
{
  flags.clear();
  for (size_t l = static_cast<size_t>(level); l < levels.size(); ++l)
  {
    const vtkMIMeshLevelCut& m = levels[l];
    for (vtkIdType i = m.Start[v]; i < m.Start[v + 1]; ++i)
    {
      flags.push_back(Violates(c, m, k, m.Incident[i], v, place, uv) ? 1 : 0);
    }
  }
  return static_cast<int>(std::count(flags.begin(), flags.end(), 1));
}

// Whether every face violating in `after` violated in `before` (a step may not trade a new
// fold for old ones).
bool NoNewViolation(const std::vector<char>& before, const std::vector<char>& after)
{
  for (size_t i = 0; i < before.size() && i < after.size(); ++i)
  {
    if (after[i] && !before[i])
    {
      return false;
    }
  }
  return true;
}

// The chord errors around v on its own level's cut and on the deepest one.
bool ChordsWithin(const Context& c, const std::vector<vtkMIMeshLevelCut>& levels, int level, int k,
  vtkIdType v, const Place& from, const Uv& fromUv, const Place& to, const Uv& toUv, double growth,
  double& sum)
{
  sum = 0.0;
  for (size_t l : { static_cast<size_t>(level), levels.size() - 1 })
  {
    const std::array<double, 2> after = ChordError(c, levels[l], k, v, to, toUv);
    if (!WithinChord(after, ChordError(c, levels[l], k, v, from, fromUv), growth))
    {
      return false;
    }
    sum += after[1];
  }
  return true;
}

int MoveVertex(Context& c, const std::vector<vtkMIMeshLevelCut>& levels, int level, size_t index,
  double regularity, double chordGrowth)
{
  const vtkMIMeshLevelCut& m = levels[level];
  const vtkIdType v = m.Movable[index];
  const std::vector<vtkIdType>& ring = m.Rings[index];
  const int K = static_cast<int>(c.Inputs.size());
  const size_t n = ring.size();
  // Most vertices have no violation: they are counted from what is stored, and only those with
  // one are located and given a target.
  std::vector<int> before(K);
  std::vector<std::vector<char>> beforeFlags(K);
  std::vector<char> afterFlags;
  bool any = false;
  for (int k = 0; k < K; ++k)
  {
    const InputState& s = c.Inputs[k];
    Place stored;
    std::copy_n(s.Positions + 3 * v, 3, stored.P.begin());
    stored.N = s.Normals[v];
    before[k] = CountAllViolations(c, levels, level, k, v, stored, s.Params[v], beforeFlags[k]);
    any = any || before[k] > 0;
  }
  if (!any)
  {
    return 0;
  }
  std::vector<double> consensus(n, regularity / static_cast<double>(n)), w;
  for (int j = 0; j < K; ++j)
  {
    vtkMIMeshSurfaceWalk::MeanValueWeights(c.Inputs[j].Positions, v, ring, w);
    for (size_t i = 0; i < n; ++i)
    {
      consensus[i] += (1.0 - regularity) * w[i] / K;
    }
  }
  int steps = 0;
  for (int k = 0; k < K; ++k)
  {
    if (before[k] == 0)
    {
      continue;
    }
    InputState& s = c.Inputs[k];
    const Uv uv = s.Params[v];
    double* p = s.Positions + 3 * v;
    const Place here = c.Locate(k, v, uv);
    Vec3 target{ 0.0, 0.0, 0.0 };
    for (size_t i = 0; i < n; ++i)
    {
      const double* q = s.Positions + 3 * ring[i];
      for (int j = 0; j < 3; ++j)
      {
        target[j] += consensus[i] * q[j];
      }
    }
    Uv step = ParameterStep(c, v, here, Sub(target, Vec3{ p[0], p[1], p[2] }));
    // At most half way to the nearest neighbour in the parameter domain: the Jacobian holds
    // near v only (a long step through a compressed region would land far from the target).
    const double reach = 0.5 * NearestNeighbour(c, s, v, ring);
    const double length = std::hypot(step[0], step[1]);
    if (length > reach)
    {
      step = { step[0] * reach / length, step[1] * reach / length };
    }
    // Towards the target first; where no step that way removes a violation, eight other
    // directions. Each way, the shortest of the steps 1/8 .. 1 of the way that removes one:
    // the fit's sampling, which its surface error rests on, moves as little as it can; of the
    // ways that do, the one leaving the fewest violations, then the smallest chord errors.
    std::array<Uv, 9> ways;
    ways[0] = step;
    for (int d = 0; d < 8; ++d)
    {
      const double angle = 0.78539816339744831 * d;
      ways[d + 1] = { reach * std::cos(angle), reach * std::sin(angle) };
    }
    bool found = false;
    int bestViolations = before[k];
    double bestChord = 0.0;
    Uv best{};
    Place bestPlace;
    for (size_t way = 0; way < ways.size() && !(found && way == 1); ++way)
    {
      const double feasible = FeasibleFraction(uv, ways[way]);
      for (int attempt = 0; attempt < 4 && feasible > 0.0; ++attempt)
      {
        Uv candidate{ uv[0] + feasible * ways[way][0] / (8 >> attempt),
          uv[1] + feasible * ways[way][1] / (8 >> attempt) };
        if (c.H->GetVertexBaseKind(v) == vtkMIMeshHierarchy::ON_BASE_EDGE)
        {
          candidate = c.OnEdge(v, candidate);
        }
        const Place there = c.Locate(k, v, candidate);
        if (!there.OnSurface)
        {
          continue;
        }
        const int after = CountAllViolations(c, levels, level, k, v, there, candidate, afterFlags);
        double chordThere = 0.0;
        if (after < before[k] && NoNewViolation(beforeFlags[k], afterFlags) &&
            ChordsWithin(
              c, levels, level, k, v, here, uv, there, candidate, chordGrowth, chordThere))
        {
          if (!found || after < bestViolations ||
              (after == bestViolations && chordThere < bestChord))
          {
            found = true;
            bestViolations = after;
            bestChord = chordThere;
            best = candidate;
            bestPlace = there;
          }
          break;
        }
      }
    }
    if (found)
    {
      s.Params[v] = best;
      std::copy(bestPlace.P.begin(), bestPlace.P.end(), p);
      s.Normals[v] = bestPlace.N;
      ++steps;
    }
  }
  return steps;
}

vtkIdType CountLevelViolations(const Context& c, const vtkMIMeshLevelCut& m, int k)
{
  std::atomic<vtkIdType> count(0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(m.Triangles.size()),
    [&](vtkIdType first, vtkIdType last)
    {
      vtkIdType local = 0;
      for (vtkIdType t = first; t < last; ++t)
      {
        local += Violates(c, m, k, t, -1, Place{}, Uv{}) ? 1 : 0;
      }
      count += local;
    });
  return count;
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshOptimizeCorrespondence::vtkMIMeshOptimizeCorrespondence()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

vtkMIMeshOptimizeCorrespondence::~vtkMIMeshOptimizeCorrespondence() = default;

vtkMIMeshHierarchy* vtkMIMeshOptimizeCorrespondence::GetOutput()
{
  return vtkMIMeshHierarchy::SafeDownCast(this->GetOutputDataObject(0));
}

int vtkMIMeshOptimizeCorrespondence::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMIMeshHierarchy");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkMIMeshOptimizeCorrespondence::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkMIMeshHierarchy");
  return 1;
}

int vtkMIMeshOptimizeCorrespondence::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMIMeshHierarchy::MakeOutput(outputVector);
  return 1;
}

vtkIdType vtkMIMeshOptimizeCorrespondence::GetNumberOfViolations(int level, int k) const
{
  const size_t i = static_cast<size_t>((level - 1) * this->K + k);
  return level >= 1 && k >= 0 && k < this->K && i < this->Violations.size() ? this->Violations[i]
                                                                            : 0;
}

vtkIdType vtkMIMeshOptimizeCorrespondence::GetNumberOfInitialViolations(int level, int k) const
{
  const size_t i = static_cast<size_t>((level - 1) * this->K + k);
  return level >= 1 && k >= 0 && k < this->K && i < this->InitialViolations.size()
           ? this->InitialViolations[i]
           : 0;
}

//------------------------------------------------------------------------------
int vtkMIMeshOptimizeCorrespondence::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto start = std::chrono::steady_clock::now();
  vtkMIMeshHierarchy* input = vtkMIMeshHierarchy::GetData(inputVector[0], 0);
  vtkMIMeshHierarchy* output = vtkMIMeshHierarchy::GetData(outputVector, 0);
  this->LastError.clear();
  this->Violations.clear();
  this->InitialViolations.clear();
  this->Steps = 0;
  this->Time = 0.0;
  this->K = 0;
  auto refuse = [this, output](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return refuse(badIds);
  }
  if (!input || input->GetNumberOfInputs() < 1 || !input->GetBaseTopology())
  {
    return refuse("no MIMesh on input port 0");
  }
  const int K = inputVector[1]->GetNumberOfInformationObjects();
  if (K != input->GetNumberOfInputs())
  {
    return refuse("the MIMesh has " + std::to_string(input->GetNumberOfInputs()) + " inputs, " +
                  std::to_string(K) + " parameterized inputs are connected");
  }
  std::vector<vtkPolyData*> meshes(K);
  for (int k = 0; k < K; ++k)
  {
    meshes[k] = vtkPolyData::GetData(inputVector[1], k);
  }
  std::vector<InputLocator> locators;
  const std::string error =
    vtkMIMeshInputLocator::Build(meshes, input->GetBaseTopology(), locators);
  if (!error.empty())
  {
    return refuse(error);
  }
  output->DeepCopy(input);
  this->K = K;
  const int maxLevel = output->GetMaxLevel();
  std::vector<vtkMIMeshLevelCut> levels(std::max(maxLevel, 0) + 1);
  for (int level = 1; level <= maxLevel; ++level)
  {
    // AGREE and APPROXIMATE move every vertex of each cut, UNFOLD the level's own.
    levels[level].Build(output, level, this->Objective != UNFOLD);
  }
  if (this->Objective != UNFOLD)
  {
    vtkMIMeshSurfaceWalk::MoveCounts counts;
    const auto progress = [this](double done)
    {
      this->UpdateProgress(done);
      return !this->GetAbortExecute();
    };
    const std::string failed =
      this->Objective == AGREE ? vtkMIMeshAgreeMaps::Run(output, locators, levels, this->Iterations,
                                   std::min(this->Reference, K - 1), counts, progress)
                               : vtkMIMeshApproximateInputs::Run(output, locators, levels,
                                   this->Iterations, this->AgreementWeight, counts, progress);
    if (!failed.empty())
    {
      return refuse(failed);
    }
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
    this->InitialViolations = counts.Initial;
    this->Violations = counts.Final;
    this->Steps = counts.Steps;
    this->Time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return 1;
  }
  Context c;
  c.H = output;
  c.Base = output->GetBaseTopology();
  c.Inputs.resize(K);
  const vtkIdType V = output->GetNumberOfVertices();
  for (int k = 0; k < K; ++k)
  {
    InputState& s = c.Inputs[k];
    s.In = &locators[k];
    s.PointNormals = vtkMIMeshSurfaceWalk::PointNormals(*s.In);
    s.Positions = output->GetPositions(k)->GetPointer(0);
    s.Params.resize(V);
    s.Normals.resize(V);
    for (vtkIdType v = 0; v < V; ++v)
    {
      output->GetVertexInputParameter(k, v, s.Params[v].data());
      s.Normals[v] = c.Locate(k, v, s.Params[v]).N;
    }
  }
  for (int k = 0; k < K; ++k)
  {
    // This mode keeps every parameter on its vertex's base face.
    output->GetFieldData()->RemoveArray(vtkMIMeshArrayNames::InputParameterFace(k).c_str());
  }
  for (int level = 1; level <= maxLevel; ++level)
  {
    for (int k = 0; k < K; ++k)
    {
      this->InitialViolations.push_back(CountLevelViolations(c, levels[level], k));
    }
  }
  for (int level = 1; level <= maxLevel; ++level)
  {
    std::atomic<vtkIdType> steps(0);
    const bool moving = this->RepairCoarseLevels || level == maxLevel;
    vtkIdType taken = 1;
    for (int round = 0; round < (moving ? this->Iterations : 0) && taken > 0; ++round)
    {
      const vtkIdType previous = steps;
      for (const auto& colour : levels[level].Colours)
      {
        vtkSMPTools::For(0, static_cast<vtkIdType>(colour.size()),
          [&](vtkIdType first, vtkIdType last)
          {
            vtkIdType local = 0;
            for (vtkIdType i = first; i < last; ++i)
            {
              local += MoveVertex(c, levels, level, colour[i], this->Regularity, this->ChordGrowth);
            }
            steps += local;
          });
      }
      taken = steps - previous; // a round without a step ends the level
    }
    this->Steps += steps;
    this->UpdateProgress(static_cast<double>(level) / maxLevel);
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
  }
  for (int level = 1; level <= maxLevel; ++level)
  {
    for (int k = 0; k < K; ++k)
    {
      this->Violations.push_back(CountLevelViolations(c, levels[level], k));
    }
  }
  for (int k = 0; k < K; ++k)
  {
    vtkNew<vtkDoubleArray> params;
    params->SetName(vtkMIMeshArrayNames::InputParameter(k).c_str());
    params->SetNumberOfComponents(2);
    params->SetNumberOfTuples(V);
    for (vtkIdType v = 0; v < V; ++v)
    {
      params->SetTypedTuple(v, c.Inputs[k].Params[v].data());
    }
    output->GetFieldData()->AddArray(params);
  }
  for (int k = 0; k < K; ++k)
  {
    output->GetPositions(k)->Modified();
  }
  this->Time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return 1;
}

//------------------------------------------------------------------------------
void vtkMIMeshOptimizeCorrespondence::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Objective: "
     << (this->Objective == AGREE ? "AGREE"
                                  : (this->Objective == APPROXIMATE ? "APPROXIMATE" : "UNFOLD"))
     << "\n";
  os << indent << "AgreementWeight: " << this->AgreementWeight << "\n";
  os << indent << "Reference: " << this->Reference << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "Regularity: " << this->Regularity << "\n";
  os << indent << "Steps: " << this->Steps << "\n";
  os << indent << "Time: " << this->Time << " s\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
