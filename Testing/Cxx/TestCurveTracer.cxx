// The patch partition's curve tracer (CurveTracer, TraceSegment) and straightener
// (CurveStraightener) on meshes built here whose shortest paths are known exactly: a flat grid
// (the straight segment), a prism around a cylinder (the helix, which the prism unrolls to a
// straight line) and a subdivided cube (the straight line of the two faces unfolded).
//
// Every case puts its ends on lattice points of a grid of unit cells (in the unfolded plane)
// with coprime offsets (dx, dy) and dx^2 + dy^2 < 300: the straight line then passes no other
// vertex, and every vertex is at least 1 / sqrt(dx^2 + dy^2) > 0.057 cells from it. That is
// more than the straightener's snapping distance (0.05 of the mean edge, 0.057 cells here:
// (1 + 1 + sqrt 2) / 3 = 1.14 cells), so the exact geodesic is what it must return, to
// rounding.
#include "vtkMIMeshCurveStraightener.h"
#include "vtkMIMeshCurveTracer.h"
#include "vtkMIMeshCutMesh.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

namespace
{
using namespace mimesh::partition;
constexpr double Pi = 3.14159265358979323846;

// A grid of cells (u, v), u < cols, v < rows, each two triangles counter-clockwise in (u, v);
// `vertex(u, v)` gives the id of each grid point (so that grids can share vertices).
void AddGrid(CutMesh& mesh, int cols, int rows, const std::function<vtkIdType(int, int)>& vertex)
{
  for (int u = 0; u < cols; ++u)
  {
    for (int v = 0; v < rows; ++v)
    {
      const vtkIdType p00 = vertex(u, v), p10 = vertex(u + 1, v);
      const vtkIdType p11 = vertex(u + 1, v + 1), p01 = vertex(u, v + 1);
      mesh.AddFace(p00, p10, p11);
      mesh.AddFace(p00, p11, p01);
    }
  }
}

// The flat n x n grid of cells of size h in the plane z = 0; vertex (i, j) is i * (n + 1) + j.
CutMesh FlatGrid(int n, double h)
{
  CutMesh mesh;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      mesh.AddVertex({ i * h, j * h, 0.0 });
    }
  }
  AddGrid(mesh, n, n, [n](int i, int j) { return vtkIdType(i * (n + 1) + j); });
  return mesh;
}

// An open tube: the prism of `sides` faces around the cylinder of radius r about the z axis,
// `rows` rows of height dz; vertex (column j, row i) is i * sides + j, at angle 2 pi j / sides.
CutMesh Tube(int sides, int rows, double r, double dz)
{
  CutMesh mesh;
  for (int i = 0; i <= rows; ++i)
  {
    for (int j = 0; j < sides; ++j)
    {
      const double theta = 2.0 * Pi * j / sides;
      mesh.AddVertex({ r * std::cos(theta), r * std::sin(theta), i * dz });
    }
  }
  AddGrid(mesh, sides, rows, [sides](int j, int i) { return vtkIdType(i * sides + j % sides); });
  return mesh;
}

// The cube [0, 1]^3 with each face a g x g grid, outward oriented; `id` maps lattice points
// (x, y, z in 0..g) to vertices.
CutMesh Cube(int g, std::map<std::array<int, 3>, vtkIdType>& id)
{
  CutMesh mesh;
  auto vertex = [&](std::array<int, 3> p)
  {
    const auto found = id.find(p);
    if (found != id.end())
    {
      return found->second;
    }
    const vtkIdType v = mesh.AddVertex({ double(p[0]) / g, double(p[1]) / g, double(p[2]) / g });
    id[p] = v;
    return v;
  };
  // Each face as (u, v) -> lattice point, with du x dv pointing out of the cube.
  const std::vector<std::function<std::array<int, 3>(int, int)>> faces = {
    [g](int u, int v) {
      return std::array<int, 3>{ u, v, g };
    },
    [](int u, int v) {
      return std::array<int, 3>{ v, u, 0 };
    },
    [g](int u, int v) {
      return std::array<int, 3>{ g, u, v };
    },
    [](int u, int v) {
      return std::array<int, 3>{ 0, v, u };
    },
    [g](int u, int v) {
      return std::array<int, 3>{ v, g, u };
    },
    [](int u, int v) {
      return std::array<int, 3>{ u, 0, v };
    },
  };
  for (const auto& face : faces)
  {
    AddGrid(mesh, g, g, [&](int u, int v) { return vertex(face(u, v)); });
  }
  return mesh;
}

double NodeLength(const CurveTracer& tracer, const std::vector<Node>& path)
{
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i)
  {
    length += Distance(tracer.Position(path[i - 1]), tracer.Position(path[i]));
  }
  return length;
}

std::vector<PathPoint> ToPoints(const std::vector<Node>& path)
{
  std::vector<PathPoint> points;
  for (const Node& n : path)
  {
    points.push_back({ n.A, n.B, CurveTracer::Fraction(n) });
  }
  return points;
}

// A search with nothing blocked and plain A* (so the graph's shortest path).
SearchRequest Unblocked(vtkIdType source, vtkIdType target, int steiner = 0)
{
  SearchRequest r;
  r.Source = source;
  r.Target = target;
  r.Block = false;
  r.Steiner = steiner;
  return r;
}

// What every case checks of one pair of ends: the coarse search (on the mesh edges), then
// its straightening, the refined search and TraceSegment are each no longer than the one
// before; the straightened and traced paths have the geodesic's length (to 1e-9 of it) and
// every point on it (offLine: a point's distance from the geodesic).
void CheckAgainstGeodesic(const CutMesh& mesh, vtkIdType source, vtkIdType target, double geodesic,
  const std::function<double(const Point&)>& offLine)
{
  const double mean = mesh.MeanEdgeLength();
  CurveTracer tracer(mesh, mean);
  const SearchRequest r = Unblocked(source, target);
  const std::vector<Node> coarse = tracer.Search(r);
  ASSERT_FALSE(coarse.empty());
  const double coarseLength = NodeLength(tracer, coarse);
  EXPECT_GE(coarseLength, geodesic * (1.0 - 1e-12));

  CurveStraightener straightener(mesh, r, mean);
  const std::vector<PathPoint> straight = straightener.Run(ToPoints(coarse));
  ASSERT_FALSE(straight.empty());
  EXPECT_LE(straightener.Length(straight), coarseLength);
  EXPECT_NEAR(straightener.Length(straight), geodesic, 1e-9 * geodesic);

  const std::vector<Node> refined = tracer.Search(Unblocked(source, target, 3));
  ASSERT_FALSE(refined.empty());
  const double refinedLength = NodeLength(tracer, refined);
  EXPECT_GE(refinedLength, geodesic * (1.0 - 1e-12));
  EXPECT_LE(straightener.Length(straightener.Run(ToPoints(refined))), refinedLength);

  RefineSettings settings;
  settings.MeanEdge = mean;
  std::vector<PathPoint> traced;
  bool repaired = true;
  ASSERT_TRUE(TraceSegment(tracer, r, settings, traced, repaired));
  EXPECT_FALSE(repaired);
  EXPECT_LE(straightener.Length(traced), coarseLength);
  EXPECT_NEAR(straightener.Length(traced), geodesic, 1e-9 * geodesic);
  ASSERT_GE(traced.size(), 2u);
  EXPECT_EQ(traced.front().A, source);
  EXPECT_EQ(traced.back().A, target);
  for (const std::vector<PathPoint>& path : { straight, traced })
  {
    for (const PathPoint& p : path)
    {
      EXPECT_LT(offLine(straightener.Position(p)), 1e-9 * geodesic);
    }
  }
}

// The distance of p from the segment a-b in the plane (x, y).
double OffSegment2D(double px, double py, double ax, double ay, double bx, double by)
{
  const double dx = bx - ax, dy = by - ay;
  const double t =
    std::max(0.0, std::min(1.0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)));
  return std::hypot(px - ax - t * dx, py - ay - t * dy);
}
} // namespace

TEST(CurveTracer, OnAFlatGridTheCoarseSearchIsTheGraphsShortestPath)
{
  // 20 x 20 cells of 0.1 with diagonals along (1, 1): from vertex (3, 5) to (16, 12), the
  // shortest path along the edges is 7 diagonals and 6 straight steps.
  const int n = 20;
  const double h = 0.1;
  const CutMesh mesh = FlatGrid(n, h);
  CurveTracer tracer(mesh, mesh.MeanEdgeLength());
  const vtkIdType source = 3 * (n + 1) + 5, target = 16 * (n + 1) + 12;
  const double shortest = (7.0 * std::sqrt(2.0) + 6.0) * h;
  EXPECT_NEAR(NodeLength(tracer, tracer.Search(Unblocked(source, target))), shortest, 1e-12);
  // Weighted A*: at most the weight times the shortest (Pohl 1970).
  SearchRequest greedy = Unblocked(source, target);
  greedy.HeuristicWeight = 1.5;
  const double greedyLength = NodeLength(tracer, tracer.Search(greedy));
  EXPECT_GE(greedyLength, shortest - 1e-12);
  EXPECT_LE(greedyLength, 1.5 * shortest);
  // With Steiner points the graph has shorter paths, never shorter than the straight line.
  const double refined = NodeLength(tracer, tracer.Search(Unblocked(source, target, 3)));
  EXPECT_LT(refined, shortest);
  EXPECT_GE(refined, std::hypot(13.0 * h, 7.0 * h));
}

TEST(CurveTracer, OnAFlatGridTheShortestPathIsTheStraightSegment)
{
  const int n = 20;
  const double h = 0.1;
  const CutMesh mesh = FlatGrid(n, h);
  const vtkIdType source = 3 * (n + 1) + 5, target = 16 * (n + 1) + 12;
  CheckAgainstGeodesic(mesh, source, target, std::hypot(13.0 * h, 7.0 * h),
    [&](const Point& p)
    { return std::hypot(OffSegment2D(p[0], p[1], 3 * h, 5 * h, 16 * h, 12 * h), p[2]); });
}

TEST(CurveTracer, OnACylinderTheShortestPathIsTheHelix)
{
  // A prism of 64 sides around the cylinder of radius 1, rows as high as a side is wide (c),
  // so that it unrolls to a grid of square cells: from column 0, row 3 to column 13, row 10.
  const int sides = 64, rows = 14, k = 13, m = 7;
  const double r = 1.0, c = 2.0 * r * std::sin(Pi / sides), dz = c;
  const CutMesh mesh = Tube(sides, rows, r, dz);
  const vtkIdType source = 3 * sides, target = (3 + m) * sides + k;
  // The prism is developable: its geodesic is the straight line of the unrolled strip.
  const double unrolled = std::hypot(k * c, m * dz);
  // The helix on the cylinder itself: the same rise h = m dz over the arc r dtheta instead of
  // k chords. Each chord is shorter than its arc by 2 r (pi/n - sin(pi/n)) <= r (pi/n)^3 / 3
  // (sin x >= x - x^3/6), and the length sqrt(h^2 + x^2) changes by at most the change of x:
  // |unrolled - helix| <= k r (pi/n)^3 / 3.
  const double dtheta = 2.0 * Pi * k / sides;
  const double helix = std::hypot(m * dz, r * dtheta);
  const double chordError = k * r * std::pow(Pi / sides, 3) / 3.0;
  EXPECT_LE(std::abs(unrolled - helix), chordError);
  // A point's place in the unrolled strip: its column's chord position (x) and height (z).
  auto offLine = [&](const Point& p)
  {
    double theta = std::atan2(p[1], p[0]);
    theta += theta < -1e-12 ? 2.0 * Pi : 0.0;
    const int j = std::max(
      0, std::min(k - 1, static_cast<int>(std::floor(theta / (2.0 * Pi / sides) + 1e-12))));
    const double a = 2.0 * Pi * j / sides;
    const double x = j * c + std::hypot(p[0] - r * std::cos(a), p[1] - r * std::sin(a));
    return OffSegment2D(x, p[2], 0.0, 3 * dz, k * c, (3 + m) * dz);
  };
  CheckAgainstGeodesic(mesh, source, target, unrolled, offLine);
  CurveTracer tracer(mesh, mesh.MeanEdgeLength());
  RefineSettings settings;
  settings.MeanEdge = mesh.MeanEdgeLength();
  std::vector<PathPoint> traced;
  bool repaired = false;
  ASSERT_TRUE(TraceSegment(tracer, Unblocked(source, target), settings, traced, repaired));
  CurveStraightener straightener(mesh, Unblocked(source, target), settings.MeanEdge);
  EXPECT_LE(std::abs(straightener.Length(traced) - helix), chordError);
}

TEST(CurveTracer, OnACubeTheShortestPathOverAnEdgeIsTheUnfoldedLine)
{
  // Faces of 12 x 12 cells; from (5, 3) on the top (z = 1) to (y, z) = (8, 6) on the face
  // x = 1. Unfolded over their common edge x = 1 (the side face's z = 1 - s lands at
  // x = 1 + s), the target is at (12 + 6, 8) cells: 13 by 5 cells from the source.
  const int g = 12;
  std::map<std::array<int, 3>, vtkIdType> id;
  const CutMesh mesh = Cube(g, id);
  ASSERT_EQ(mesh.P.size(), size_t(6 * g * g + 2));
  const vtkIdType source = id.at({ 5, 3, g }), target = id.at({ g, 8, 6 });
  auto offLine = [&](const Point& p)
  {
    const double x = p[2] >= 1.0 - 1e-12 ? p[0] * g : g + (1.0 - p[2]) * g;
    return OffSegment2D(x, p[1] * g, 5.0, 3.0, 18.0, 8.0) / g;
  };
  CheckAgainstGeodesic(mesh, source, target, std::hypot(13.0, 5.0) / g, offLine);
}

TEST(CurveTracer, ABlockedVertexIsNotPassed)
{
  // On the flat grid, the straight segment from (2, 10) to (18, 10) runs along the row
  // j = 10; with vertex (10, 10) reserved, neither the search nor the straightened path
  // passes it, and the path keeps the clearance (0.1 of the mean edge) from it.
  const int n = 20;
  const double h = 0.1;
  const CutMesh mesh = FlatGrid(n, h);
  const vtkIdType source = 2 * (n + 1) + 10, target = 18 * (n + 1) + 10,
                  blocked = 10 * (n + 1) + 10;
  std::vector<char> reserved(mesh.P.size(), 0);
  reserved[blocked] = 1;
  SearchRequest r = Unblocked(source, target);
  r.Block = true;
  r.Reserved = &reserved;
  const double mean = mesh.MeanEdgeLength();
  CurveTracer tracer(mesh, mean);
  RefineSettings settings;
  settings.MeanEdge = mean;
  std::vector<PathPoint> traced;
  bool repaired = false;
  ASSERT_TRUE(TraceSegment(tracer, r, settings, traced, repaired));
  CurveStraightener straightener(mesh, r, mean);
  for (const PathPoint& p : traced)
  {
    EXPECT_NE(p.B < 0 ? p.A : -1, blocked);
    EXPECT_GE(Distance(straightener.Position(p), mesh.P[blocked]), 0.1 * mean * (1.0 - 1e-9));
  }
  EXPECT_GT(straightener.Length(traced), 16.0 * h);
}
