#include "vtkMIMeshSurfaceDistance.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMIMeshSurfaceDistance);

namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using Point3 = Kernel::Point_3;
using Triangle3 = Kernel::Triangle_3;
using Segment3 = Kernel::Segment_3;
template <typename Primitive>
using TreeOf = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using TriangleTree =
  TreeOf<CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle3>::const_iterator>>;
using SegmentTree =
  TreeOf<CGAL::AABB_segment_primitive<Kernel, std::vector<Segment3>::const_iterator>>;
using Vec3 = std::array<double, 3>;

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
// The R2 sequence (Roberts 2018): steps 1/g and 1/g^2, g the plastic number (g^3 = g + 1).
constexpr double R2Step[2] = { 0.7548776662466927, 0.5698402909980532 };

double Length(const Vec3& a, const Vec3& b)
{
  return std::sqrt(
    (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
}

/// One input, ready to be sampled and to answer distance queries.
struct Surface
{
  std::vector<Vec3> Points;
  std::vector<std::array<vtkIdType, 3>> Triangles;
  std::vector<std::array<vtkIdType, 2>> Edges; ///< each edge once, smaller point id first
  std::vector<char> Used;                      ///< per point: in a triangle
  std::vector<double> CumulativeArea;          ///< per triangle: area of triangles 0..t
  double EdgeLength = 0.0;                     ///< of all edges
  double Diagonal = 0.0;                       ///< of the bounding box of the used points
  Vec3 Low{}, High{};                          ///< that bounding box

  /// The distance from p to the bounding box when it is so much larger than the box that
  /// every point of the surface is at that distance to the last bit (over 2^53 diagonals
  /// away), or -1. There the tree cannot tell its boxes apart (their distances round alike)
  /// and would visit every one of them for each query: a far outlier (a vertex at 3e38)
  /// would make a measurement run for minutes.
  double FarDistance(const Vec3& p) const
  {
    double d2 = 0.0;
    for (int j = 0; j < 3; ++j)
    {
      const double out = std::max({ this->Low[j] - p[j], 0.0, p[j] - this->High[j] });
      d2 += out * out;
    }
    const double d = std::sqrt(d2);
    return d > 0x1p53 * this->Diagonal ? d : -1.0;
  }
  // The trees point into these two: never resized once the trees are built. A triangle
  // whose supporting plane CGAL finds degenerate goes in as its longest edge instead: CGAL
  // 5.5 projects onto such a triangle's edge with the largest signed coordinate difference,
  // which need not be the longest one, and would miss part of it.
  std::vector<Triangle3> Triangles3;
  std::vector<Segment3> Slivers;
  TriangleTree TriangleSearch; ///< declared after what it points into: destroyed first
  SegmentTree SliverSearch;

  double Area() const { return this->CumulativeArea.back(); }
  /// The unit normal of the triangle nearest to p (zero when the nearest is a sliver).
  Vec3 NormalNear(const Vec3& p) const
  {
    const Point3 q(p[0], p[1], p[2]);
    if (this->Triangles3.empty() || this->FarDistance(p) >= 0.0)
    {
      return { 0.0, 0.0, 0.0 }; // none, or every triangle as near as the others
    }
    const auto hit = this->TriangleSearch.closest_point_and_primitive(q);
    if (!this->Slivers.empty() &&
        this->SliverSearch.squared_distance(q) < CGAL::squared_distance(q, hit.first))
    {
      return { 0.0, 0.0, 0.0 };
    }
    const auto n = hit.second->supporting_plane().orthogonal_vector();
    const double length = std::sqrt(n.squared_length());
    return { n.x() / length, n.y() / length, n.z() / length };
  }
  double Distance(const Vec3& p) const
  {
    const double far = this->FarDistance(p);
    if (far >= 0.0)
    {
      return far;
    }
    const Point3 q(p[0], p[1], p[2]);
    double d2 = std::numeric_limits<double>::infinity();
    if (!this->Triangles3.empty())
    {
      d2 = this->TriangleSearch.squared_distance(q);
    }
    if (!this->Slivers.empty())
    {
      d2 = std::min(d2, this->SliverSearch.squared_distance(q));
    }
    return std::sqrt(d2);
  }
};

/// Built before any query: the queries then only read the tree, from any thread.
template <typename Primitives, typename Tree>
void BuildTree(const Primitives& primitives, Tree& tree)
{
  if (!primitives.empty())
  {
    tree.insert(primitives.cbegin(), primitives.cend());
    tree.build();
    tree.accelerate_distance_queries();
  }
}

/// Reads and checks `data`; on success `error` stays empty.
std::unique_ptr<Surface> LoadSurface(vtkPolyData* data, const std::string& what, std::string& error)
{
  const std::pair<vtkIdType, const char*> others[] = { { data->GetNumberOfVerts(), "vertex cell" },
    { data->GetNumberOfLines(), "line" }, { data->GetNumberOfStrips(), "triangle strip" } };
  for (const auto& other : others)
  {
    if (other.first > 0)
    {
      error = what + " has " + std::to_string(other.first) + " " + other.second +
              (other.first > 1 ? "s" : "") + ": only triangles are measured";
      return nullptr;
    }
  }
  auto s = std::make_unique<Surface>();
  const vtkIdType numPoints = data->GetNumberOfPoints();
  s->Points.resize(numPoints);
  s->Used.assign(numPoints, 0);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    data->GetPoint(i, s->Points[i].data());
    if (!std::isfinite(s->Points[i][0]) || !std::isfinite(s->Points[i][1]) ||
        !std::isfinite(s->Points[i][2]))
    {
      error = "point " + std::to_string(i) + " of " + what + " has a non-finite coordinate";
      return nullptr;
    }
  }
  auto it = vtk::TakeSmartPointer(data->GetPolys()->NewIterator());
  vtkIdType n;
  const vtkIdType* ids;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, ids);
    const std::string cell = "cell " + std::to_string(it->GetCurrentCellId()) + " of " + what;
    if (n != 3)
    {
      error = cell + " has " + std::to_string(n) + " points: only triangles are measured";
      return nullptr;
    }
    for (int j = 0; j < 3; ++j)
    {
      if (ids[j] < 0 || ids[j] >= numPoints)
      {
        error = cell + " uses point " + std::to_string(ids[j]) + ", but there are " +
                std::to_string(numPoints) + " points";
        return nullptr;
      }
      s->Used[ids[j]] = 1;
    }
    s->Triangles.push_back({ ids[0], ids[1], ids[2] });
  }
  if (s->Triangles.empty())
  {
    error = what + " has no triangles";
    return nullptr;
  }

  double area = 0.0;
  std::vector<std::pair<vtkIdType, vtkIdType>> edges;
  for (const auto& t : s->Triangles)
  {
    const Vec3 &a = s->Points[t[0]], &b = s->Points[t[1]], &c = s->Points[t[2]];
    const Vec3 u{ b[0] - a[0], b[1] - a[1], b[2] - a[2] },
      v{ c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const Vec3 cross{ u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    area += 0.5 * std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
    s->CumulativeArea.push_back(area);
    const Triangle3 triangle(
      Point3(a[0], a[1], a[2]), Point3(b[0], b[1], b[2]), Point3(c[0], c[1], c[2]));
    if (!triangle.supporting_plane().is_degenerate())
    {
      s->Triangles3.push_back(triangle);
    }
    else
    {
      const double ab = Length(a, b), bc = Length(b, c), ca = Length(c, a);
      s->Slivers.push_back(ab >= bc && ab >= ca ? Segment3(triangle[0], triangle[1])
                                                : (bc >= ca ? Segment3(triangle[1], triangle[2])
                                                            : Segment3(triangle[2], triangle[0])));
    }
    for (int j = 0; j < 3; ++j)
    {
      edges.emplace_back(std::minmax(t[j], t[(j + 1) % 3]));
    }
  }
  if (!(area > 0.0))
  {
    error = what + " has zero area (every triangle is degenerate)";
    return nullptr;
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& e : edges)
  {
    s->Edges.push_back({ e.first, e.second });
    s->EdgeLength += Length(s->Points[e.first], s->Points[e.second]);
  }

  Vec3 lo{ VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX },
    hi{ -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    for (int j = 0; s->Used[i] && j < 3; ++j)
    {
      lo[j] = std::min(lo[j], s->Points[i][j]);
      hi[j] = std::max(hi[j], s->Points[i][j]);
    }
  }
  s->Diagonal = Length(lo, hi);
  s->Low = lo;
  s->High = hi;

  BuildTree(s->Triangles3, s->TriangleSearch);
  BuildTree(s->Slivers, s->SliverSearch);
  return s;
}

/// The results of one direction X -> Y.
struct Direction
{
  double SumSquares = 0.0; ///< over the area samples
  double Max = 0.0;        ///< over all samples
  vtkIdType Samples = 0;
  std::vector<double> PointDistances; ///< per point of X
};

/// Runs a loop in blocks, in parallel inside each, reporting progress and honouring
/// AbortExecute between blocks.
class BlockRunner
{
public:
  BlockRunner(vtkAlgorithm* filter, int stages)
    : Filter(filter)
    , Stages(stages)
  {
  }

  /// f(begin, end) over [0, n); false when aborted.
  template <typename F>
  bool Run(vtkIdType n, F&& f)
  {
    const vtkIdType block = std::max<vtkIdType>(1, (n + 9) / 10);
    for (vtkIdType begin = 0; begin < n; begin += block)
    {
      const vtkIdType end = std::min(n, begin + block);
      vtkSMPTools::For(begin, end, f);
      this->Filter->UpdateProgress((this->Done + static_cast<double>(end) / n) / this->Stages);
      if (this->Filter->GetAbortExecute())
      {
        return false;
      }
    }
    this->Done += 1.0;
    return true;
  }

private:
  vtkAlgorithm* Filter;
  int Stages;
  double Done = 0.0;
};

/// Samples `from` (step 3 of the class doc) and measures each sample's distance to `to`.
bool Measure(const Surface& from, const Surface& to, vtkIdType areaSamples, BlockRunner& runner,
  Direction& out)
{
  // Vertex samples (and the distance of every point, for the output array).
  const auto numPoints = static_cast<vtkIdType>(from.Points.size());
  out.PointDistances.assign(numPoints, 0.0);
  if (!runner.Run(numPoints,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType i = begin; i < end; ++i)
          {
            out.PointDistances[i] = to.Distance(from.Points[i]);
          }
        }))
  {
    return false;
  }
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    if (from.Used[i])
    {
      out.Max = std::max(out.Max, out.PointDistances[i]);
      ++out.Samples;
    }
  }

  // Edge samples, spaced like the area samples, and never more of them than area samples.
  const double h = std::max(std::sqrt(from.Area() / areaSamples), from.EdgeLength / areaSamples);
  const auto numEdges = static_cast<vtkIdType>(from.Edges.size());
  std::vector<double> edgeMax(numEdges, 0.0);
  std::vector<vtkIdType> edgeCount(numEdges, 0);
  if (!runner.Run(numEdges,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType e = begin; e < end; ++e)
          {
            const Vec3& a = from.Points[from.Edges[e][0]];
            const Vec3& b = from.Points[from.Edges[e][1]];
            const auto n = static_cast<vtkIdType>(std::floor(Length(a, b) / h));
            for (vtkIdType j = 1; j <= n; ++j)
            {
              const double t = static_cast<double>(j) / (n + 1);
              const Vec3 p{ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
                a[2] + t * (b[2] - a[2]) };
              edgeMax[e] = std::max(edgeMax[e], to.Distance(p));
            }
            edgeCount[e] = n;
          }
        }))
  {
    return false;
  }
  for (vtkIdType e = 0; e < numEdges; ++e)
  {
    out.Max = std::max(out.Max, edgeMax[e]);
    out.Samples += edgeCount[e];
  }

  // Area samples: counts by cumulative area, positions by the folded R2 sequence.
  const auto numTriangles = static_cast<vtkIdType>(from.Triangles.size());
  const double scale = static_cast<double>(areaSamples) / from.Area();
  auto upTo = [&](vtkIdType t) -> vtkIdType
  { return t < 0 ? 0 : static_cast<vtkIdType>(std::floor(scale * from.CumulativeArea[t] + 0.5)); };
  std::vector<double> faceSquares(numTriangles, 0.0), faceMax(numTriangles, 0.0);
  if (!runner.Run(numTriangles,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType t = begin; t < end; ++t)
          {
            const Vec3& a = from.Points[from.Triangles[t][0]];
            const Vec3& b = from.Points[from.Triangles[t][1]];
            const Vec3& c = from.Points[from.Triangles[t][2]];
            const vtkIdType n = upTo(t) - upTo(t - 1);
            for (vtkIdType j = 0; j < n; ++j)
            {
              double x = 1.0 / 3.0 + j * R2Step[0], y = 1.0 / 3.0 + j * R2Step[1];
              x -= std::floor(x);
              y -= std::floor(y);
              if (x + y > 1.0)
              {
                x = 1.0 - x;
                y = 1.0 - y;
              }
              Vec3 p;
              for (int k = 0; k < 3; ++k)
              {
                p[k] = a[k] + x * (b[k] - a[k]) + y * (c[k] - a[k]);
              }
              const double d = to.Distance(p);
              faceSquares[t] += d * d;
              faceMax[t] = std::max(faceMax[t], d);
            }
          }
        }))
  {
    return false;
  }
  for (vtkIdType t = 0; t < numTriangles; ++t)
  {
    out.SumSquares += faceSquares[t];
    out.Max = std::max(out.Max, faceMax[t]);
  }
  out.Samples += areaSamples;
  return true;
}

/// `input` shallow-copied into `output`, with the distance of each point.
void WriteOutput(vtkPolyData* input, const Direction& d, vtkPolyData* output)
{
  output->ShallowCopy(input);
  vtkNew<vtkDoubleArray> distances;
  distances->SetName(vtkMIMeshSurfaceDistance::DistanceArrayName());
  distances->SetNumberOfValues(static_cast<vtkIdType>(d.PointDistances.size()));
  std::copy(d.PointDistances.begin(), d.PointDistances.end(), distances->GetPointer(0));
  output->GetPointData()->AddArray(distances);
}

// Output 0's FoldedFace cell array: `folded` holds one flag per triangle of A, and A's polygons
// are exactly its triangles (step 1), in order.
void WriteFolded(const std::vector<char>& folded, vtkPolyData* output)
{
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetName(vtkMIMeshSurfaceDistance::FoldedArrayName());
  flags->SetNumberOfValues(static_cast<vtkIdType>(folded.size()));
  std::copy(folded.begin(), folded.end(), flags->GetPointer(0));
  output->GetCellData()->AddArray(flags);
}
}

struct vtkMIMeshSurfaceDistance::Internals
{
  /// A cached surface and what it was built from.
  struct Cache
  {
    std::unique_ptr<Surface> Data;
    vtkPolyData* Source = nullptr; ///< compared, never dereferenced
    vtkTimeStamp Built;
  };
  Cache Inputs[2];

  bool Valid = false;
  Direction Forward, Backward;
  vtkIdType AreaSamples = 0;
  vtkIdType FoldedFaces = 0;
  double Diagonal = NaN;

  double Percent(double value) const { return 100.0 * value / this->Diagonal; }
  double Value(double value) const { return this->Valid ? value : NaN; }
  double RMS(double sumSquares, vtkIdType samples) const
  {
    return this->Value(std::sqrt(sumSquares / samples));
  }
  vtkIdType Samples(const Direction& d) const { return this->Valid ? d.Samples : 0; }
};

vtkMIMeshSurfaceDistance::vtkMIMeshSurfaceDistance()
  : SamplesFactor(10.0)
  , Impl(new Internals)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkMIMeshSurfaceDistance::~vtkMIMeshSurfaceDistance() = default;

int vtkMIMeshSurfaceDistance::FillInputPortInformation(int vtkNotUsed(port), vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  // Optional, so that a missing input gets this filter's own message.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
double vtkMIMeshSurfaceDistance::GetForwardRMS() const
{
  return this->Impl->RMS(this->Impl->Forward.SumSquares, this->Impl->AreaSamples);
}

double vtkMIMeshSurfaceDistance::GetForwardMax() const
{
  return this->Impl->Value(this->Impl->Forward.Max);
}

double vtkMIMeshSurfaceDistance::GetBackwardRMS() const
{
  return this->Impl->RMS(this->Impl->Backward.SumSquares, this->Impl->AreaSamples);
}

double vtkMIMeshSurfaceDistance::GetBackwardMax() const
{
  return this->Impl->Value(this->Impl->Backward.Max);
}

double vtkMIMeshSurfaceDistance::GetRMS() const
{
  const Internals& r = *this->Impl;
  return r.RMS(r.Forward.SumSquares + r.Backward.SumSquares, 2 * r.AreaSamples);
}

double vtkMIMeshSurfaceDistance::GetMax() const
{
  return this->Impl->Value(std::max(this->Impl->Forward.Max, this->Impl->Backward.Max));
}

// clang-format off
double vtkMIMeshSurfaceDistance::GetForwardRMSPercent() const { return this->Impl->Percent(this->GetForwardRMS()); }
double vtkMIMeshSurfaceDistance::GetForwardMaxPercent() const { return this->Impl->Percent(this->GetForwardMax()); }
double vtkMIMeshSurfaceDistance::GetBackwardRMSPercent() const { return this->Impl->Percent(this->GetBackwardRMS()); }
double vtkMIMeshSurfaceDistance::GetBackwardMaxPercent() const { return this->Impl->Percent(this->GetBackwardMax()); }
double vtkMIMeshSurfaceDistance::GetRMSPercent() const { return this->Impl->Percent(this->GetRMS()); }
double vtkMIMeshSurfaceDistance::GetMaxPercent() const { return this->Impl->Percent(this->GetMax()); }
vtkIdType vtkMIMeshSurfaceDistance::GetForwardNumberOfSamples() const { return this->Impl->Samples(this->Impl->Forward); }
vtkIdType vtkMIMeshSurfaceDistance::GetBackwardNumberOfSamples() const { return this->Impl->Samples(this->Impl->Backward); }
// clang-format on

vtkIdType vtkMIMeshSurfaceDistance::GetNumberOfSamples() const
{
  return this->GetForwardNumberOfSamples() + this->GetBackwardNumberOfSamples();
}

vtkIdType vtkMIMeshSurfaceDistance::GetNumberOfFoldedFaces() const
{
  return this->Impl->Valid ? this->Impl->FoldedFaces : 0;
}

vtkIdType vtkMIMeshSurfaceDistance::GetNumberOfAreaSamples() const
{
  return this->Impl->Valid ? this->Impl->AreaSamples : 0;
}

double vtkMIMeshSurfaceDistance::GetReferenceDiagonal() const
{
  return this->Impl->Value(this->Impl->Diagonal);
}

//------------------------------------------------------------------------------
int vtkMIMeshSurfaceDistance::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* inputs[2] = { vtkPolyData::GetData(inputVector[0], 0),
    vtkPolyData::GetData(inputVector[1], 0) };
  vtkPolyData* outputs[2] = { vtkPolyData::GetData(outputVector, 0),
    vtkPolyData::GetData(outputVector, 1) };
  Internals& r = *this->Impl;
  r.Valid = false;
  r.Forward = Direction();
  r.Backward = Direction();
  r.AreaSamples = 0;
  r.FoldedFaces = 0;
  r.Diagonal = NaN;
  this->LastError.clear();
  auto stop = [&](const std::string& message)
  {
    this->LastError = message;
    if (!message.empty())
    {
      vtkErrorMacro(<< message);
    }
    r.Forward = Direction();
    r.Backward = Direction();
    outputs[0]->Initialize();
    outputs[1]->Initialize();
    return message.empty() ? 1 : 0;
  };

  // 1-2. Checks, and the trees (kept while the input is not modified).
  const char* what[2] = { "the approximation (input 0)", "the reference surface (input 1)" };
  for (int port = 0; port < 2; ++port)
  {
    Internals::Cache& cache = r.Inputs[port];
    if (!inputs[port])
    {
      cache = Internals::Cache();
      return stop(std::string("no ") + (port == 0 ? "approximation" : "reference surface") +
                  " on input port " + std::to_string(port));
    }
    if (cache.Data && cache.Source == inputs[port] &&
        inputs[port]->GetMTime() <= cache.Built.GetMTime())
    {
      continue;
    }
    cache = Internals::Cache();
    std::string error;
    cache.Data = LoadSurface(inputs[port], what[port], error);
    if (!cache.Data)
    {
      return stop(error);
    }
    cache.Source = inputs[port];
    cache.Built.Modified();
  }
  const Surface& a = *r.Inputs[0].Data;
  const Surface& s = *r.Inputs[1].Data;

  // 3-5. Samples and distances, both ways.
  r.AreaSamples = static_cast<vtkIdType>(std::ceil(
    this->SamplesFactor * static_cast<double>(std::max(a.Triangles.size(), s.Triangles.size()))));
  BlockRunner runner(this, 6);
  if (!Measure(a, s, r.AreaSamples, runner, r.Forward) ||
      !Measure(s, a, r.AreaSamples, runner, r.Backward))
  {
    return stop(""); // aborted: no error
  }
  r.Diagonal = s.Diagonal;
  // Fold-overs: each face of A against S's normal at the closest points of its centroid and
  // of its three corners (see GetNumberOfFoldedFaces). The corners decide alone when all
  // three disagree; the centroid's closest point counts only with a corner confirming it,
  // because a face cutting through a thin part (its corners on the outer side of an ear or
  // a tail) can have its centroid nearer the part's other side, facing the other way.
  std::vector<char> folded(a.Triangles.size(), 0);
  auto against = [](const Vec3& n, const Vec3& m)
  { return n[0] * m[0] + n[1] * m[1] + n[2] * m[2] < 0.0; };
  vtkSMPTools::For(0, static_cast<vtkIdType>(a.Triangles.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const Vec3& p0 = a.Points[a.Triangles[t][0]];
        const Vec3& p1 = a.Points[a.Triangles[t][1]];
        const Vec3& p2 = a.Points[a.Triangles[t][2]];
        const Vec3 u{ p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
        const Vec3 v{ p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
        const Vec3 n{ u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
          u[0] * v[1] - u[1] * v[0] };
        const Vec3 c{ (p0[0] + p1[0] + p2[0]) / 3.0, (p0[1] + p1[1] + p2[1]) / 3.0,
          (p0[2] + p1[2] + p2[2]) / 3.0 };
        const int corners = (against(n, s.NormalNear(p0)) ? 1 : 0) +
                            (against(n, s.NormalNear(p1)) ? 1 : 0) +
                            (against(n, s.NormalNear(p2)) ? 1 : 0);
        folded[t] = corners == 3 || (corners > 0 && against(n, s.NormalNear(c))) ? 1 : 0;
      }
    });
  r.FoldedFaces = std::count(folded.begin(), folded.end(), 1);
  r.Valid = true;

  // 6. The outputs.
  WriteOutput(inputs[0], r.Forward, outputs[0]);
  WriteOutput(inputs[1], r.Backward, outputs[1]);
  WriteFolded(folded, outputs[0]);
  r.Forward.PointDistances = std::vector<double>();
  r.Backward.PointDistances = std::vector<double>();
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMIMeshSurfaceDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SamplesFactor: " << this->SamplesFactor << "\n";
  os << indent << "AreaSamples (per direction): " << this->GetNumberOfAreaSamples() << "\n";
  os << indent << "Samples (A -> S, S -> A): " << this->GetForwardNumberOfSamples() << ", "
     << this->GetBackwardNumberOfSamples() << "\n";
  os << indent << "ReferenceDiagonal: " << this->GetReferenceDiagonal() << "\n";
  os << indent << "RMS (A -> S, S -> A, both): " << this->GetForwardRMS() << ", "
     << this->GetBackwardRMS() << ", " << this->GetRMS() << " (" << this->GetRMSPercent() << "%)\n";
  os << indent << "Max (A -> S, S -> A, both): " << this->GetForwardMax() << ", "
     << this->GetBackwardMax() << ", " << this->GetMax() << " (" << this->GetMaxPercent() << "%)\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
