// The parameterization (paper section 3.2, eq. (1)) on cut meshes built here, since the
// partition does not exist yet: an octahedron whose faces are subdivided into n x n
// triangles, flat, on the unit sphere, jittered, or stretched. Exact counts where they are
// exact, invariants (no flips, areas add up) over every fixture and weight, and every
// refusal's message word for word.
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshParameterize.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace mimesh_test;
using Names = vtkMIMeshArrayNames;

namespace
{
using Vec3 = std::array<double, 3>;

enum class Shape
{
  Flat,      ///< the octahedron itself: every patch a flat equilateral triangle
  Sphere,    ///< points projected to the unit sphere
  Jittered,  ///< on the sphere, moved tangentially by up to a fifth of the grid step
  Stretched, ///< on the sphere, x scaled by up to 3 in a random cap
};

const char* ShapeName(Shape s)
{
  switch (s)
  {
    case Shape::Flat:
      return "flat";
    case Shape::Sphere:
      return "sphere";
    case Shape::Jittered:
      return "jittered";
    default:
      return "stretched";
  }
}

const char* WeightName(int w)
{
  const char* names[] = { "shape-preserving", "mean value", "uniform" };
  return names[w];
}

double Norm(const Vec3& a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

Vec3 Normalized(const Vec3& a)
{
  const double n = Norm(a);
  return { a[0] / n, a[1] / n, a[2] / n };
}

// The octahedron's faces, outward: face k has the signs of bits 0, 1, 2 of k on x, y, z;
// vertices 0/1 = +-x, 2/3 = +-y, 4/5 = +-z. Face 0 = (0, 2, 4).
struct Octahedron
{
  int N = 0;
  vtkSmartPointer<vtkPolyData> Cut;
  vtkSmartPointer<vtkPolyData> Base;
  vtkSmartPointer<vtkMIMeshBaseTopology> Topology;
  /// Grid[f][i * (N + 1) + j]: the point at A + i/N (B - A) + j/N (C - A) of face (A, B, C).
  std::vector<std::vector<vtkIdType>> Grid;
  /// Curves[e]: the points of base edge e, from its smaller vertex to its larger.
  std::vector<std::vector<vtkIdType>> Curves;

  vtkIdType At(vtkIdType f, int i, int j) const { return this->Grid[f][i * (this->N + 1) + j]; }
};

Octahedron MakeOctahedron(int n, Shape shape, unsigned seed = 7)
{
  Octahedron o;
  o.N = n;
  const Vec3 vertex[6] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 } };
  o.Base = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> basePoints;
  for (const auto& v : vertex)
  {
    basePoints->InsertNextPoint(v.data());
  }
  vtkNew<vtkCellArray> baseFaces;
  for (int k = 0; k < 8; ++k)
  {
    const vtkIdType x = k & 1 ? 1 : 0, y = k & 2 ? 3 : 2, z = k & 4 ? 5 : 4;
    const bool even = ((k & 1) + ((k >> 1) & 1) + ((k >> 2) & 1)) % 2 == 0;
    const vtkIdType face[3] = { x, even ? y : z, even ? z : y };
    baseFaces->InsertNextCell(3, face);
  }
  o.Base->SetPoints(basePoints);
  o.Base->SetPolys(baseFaces);
  o.Topology = vtkSmartPointer<vtkMIMeshBaseTopology>::New();
  EXPECT_TRUE(o.Topology->Build(o.Base)) << o.Topology->GetLastError();
  const auto& topo = *o.Topology;

  // Points are shared through keys: a corner by its base vertex, an edge point by its base
  // edge and its step from the smaller vertex, an interior point by its face and grid node.
  std::map<std::array<vtkIdType, 3>, vtkIdType> ids;
  std::vector<Vec3> xyz;
  std::vector<vtkIdType> cornerId, curveId;
  o.Grid.assign(8, std::vector<vtkIdType>((n + 1) * (n + 1), -1));
  o.Curves.assign(topo.GetNumberOfEdges(), std::vector<vtkIdType>(n + 1, -1));
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdTypeArray> patchId;
  patchId->SetName(Names::PatchId());
  for (vtkIdType f = 0; f < 8; ++f)
  {
    const auto& c = topo.Face(f);
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; i + j <= n; ++j)
      {
        std::array<vtkIdType, 3> key = { 2, f, i * (n + 1) + j };
        vtkIdType corner = -1, curve = -1, a = -1, b = -1;
        int step = 0;
        if (i + j == 0 || i == n || j == n)
        {
          corner = i == n ? c[1] : (j == n ? c[2] : c[0]);
          key = { 0, corner, 0 };
        }
        else if (j == 0 || i == 0 || i + j == n)
        {
          a = j == 0 ? c[0] : (i == 0 ? c[2] : c[1]);
          b = j == 0 ? c[1] : (i == 0 ? c[0] : c[2]);
          step = j == 0 ? i : (i == 0 ? n - j : j); // from a towards b
          curve = topo.FindEdge(a, b);
          key = { 1, curve, a < b ? step : n - step };
        }
        auto [it, added] = ids.emplace(key, static_cast<vtkIdType>(xyz.size()));
        if (added)
        {
          const double s = static_cast<double>(i) / n, t = static_cast<double>(j) / n;
          Vec3 p;
          for (int d = 0; d < 3; ++d)
          {
            p[d] = vertex[c[0]][d] + s * (vertex[c[1]][d] - vertex[c[0]][d]) +
                   t * (vertex[c[2]][d] - vertex[c[0]][d]);
          }
          xyz.push_back(p);
          cornerId.push_back(corner);
          curveId.push_back(curve);
          if (curve >= 0)
          {
            o.Curves[curve][key[2]] = it->second;
          }
        }
        o.Grid[f][i * (n + 1) + j] = it->second;
      }
    }
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; i + j < n; ++j)
      {
        const vtkIdType up[3] = { o.At(f, i, j), o.At(f, i + 1, j), o.At(f, i, j + 1) };
        polys->InsertNextCell(3, up);
        patchId->InsertNextValue(f);
        if (i + j + 1 < n)
        {
          const vtkIdType down[3] = { o.At(f, i + 1, j), o.At(f, i + 1, j + 1), o.At(f, i, j + 1) };
          polys->InsertNextCell(3, down);
          patchId->InsertNextValue(f);
        }
      }
    }
  }
  for (vtkIdType e = 0; e < topo.GetNumberOfEdges(); ++e)
  {
    o.Curves[e].front() = ids.at({ 0, topo.Edge(e).first, 0 });
    o.Curves[e].back() = ids.at({ 0, topo.Edge(e).second, 0 });
  }

  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double step = 0.5 * 3.14159265358979 / n; // grid step on the sphere, about
  Vec3 centre = Normalized({ uniform(random), uniform(random), uniform(random) });
  for (size_t k = 0; k < xyz.size(); ++k)
  {
    Vec3& p = xyz[k];
    if (shape == Shape::Flat)
    {
      continue;
    }
    p = Normalized(p);
    if (shape == Shape::Jittered && cornerId[k] < 0)
    {
      Vec3 r = { uniform(random), uniform(random), uniform(random) };
      const double along = r[0] * p[0] + r[1] * p[1] + r[2] * p[2];
      for (int d = 0; d < 3; ++d)
      {
        r[d] -= along * p[d];
      }
      const double length = 0.2 * step * std::abs(uniform(random)) / Norm(r);
      p = Normalized({ p[0] + length * r[0], p[1] + length * r[1], p[2] + length * r[2] });
    }
    if (shape == Shape::Stretched)
    {
      // x *= 3 within 40 degrees of a random centre, blending smoothly to 1 at 80 degrees.
      const double c = p[0] * centre[0] + p[1] * centre[1] + p[2] * centre[2];
      const double w = std::clamp(
        (c - std::cos(80 * 3.14159265358979 / 180)) /
          (std::cos(40 * 3.14159265358979 / 180) - std::cos(80 * 3.14159265358979 / 180)),
        0.0, 1.0);
      p[0] *= 1.0 + 2.0 * w * w * (3.0 - 2.0 * w);
    }
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> corners, curves;
  corners->SetName(Names::CornerId());
  curves->SetName(Names::CurveId());
  for (size_t k = 0; k < xyz.size(); ++k)
  {
    points->InsertNextPoint(xyz[k].data());
    corners->InsertNextValue(cornerId[k]);
    curves->InsertNextValue(curveId[k]);
  }
  o.Cut = vtkSmartPointer<vtkPolyData>::New();
  o.Cut->SetPoints(points);
  o.Cut->SetPolys(polys);
  o.Cut->GetCellData()->AddArray(patchId);
  o.Cut->GetPointData()->AddArray(corners);
  o.Cut->GetPointData()->AddArray(curves);
  return o;
}

// A copy of the cut mesh whose arrays can be changed without touching the fixture's.
vtkSmartPointer<vtkPolyData> DeepCopy(vtkPolyData* mesh)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(mesh);
  return copy;
}

vtkIdTypeArray* Ids(vtkDataSetAttributes* data, const char* name)
{
  return vtkIdTypeArray::SafeDownCast(data->GetArray(name));
}

// The cut mesh without the triangles for which `drop(cell)` holds (cell data follows).
vtkSmartPointer<vtkPolyData> WithoutCells(
  vtkPolyData* mesh, const std::function<bool(vtkIdType)>& drop)
{
  auto copy = DeepCopy(mesh);
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdTypeArray> patch;
  patch->SetName(Names::PatchId());
  vtkIdTypeArray* old = Ids(mesh->GetCellData(), Names::PatchId());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    if (!drop(c))
    {
      vtkIdType npts;
      const vtkIdType* pts;
      mesh->GetCellPoints(c, npts, pts);
      polys->InsertNextCell(npts, pts);
      patch->InsertNextValue(old->GetValue(c));
    }
  }
  copy->SetPolys(polys);
  copy->GetCellData()->Initialize();
  copy->GetCellData()->AddArray(patch);
  return copy;
}

struct Parameterized
{
  vtkSmartPointer<vtkMIMeshParameterize> Filter;
  bool Succeeded = false;
  std::vector<std::string> Errors, Warnings;

  vtkPolyData* Output() const { return this->Filter->GetOutput(); }
  vtkIdTypeArray* Face() const { return Ids(this->Output()->GetPointData(), Names::BaseFace()); }
  vtkDoubleArray* Coordinates() const
  {
    return vtkDoubleArray::SafeDownCast(
      this->Output()->GetPointData()->GetArray(Names::BaseCoordinates()));
  }
};

Parameterized Parameterize(vtkPolyData* cut, vtkPolyData* base,
  int weights = vtkMIMeshParameterize::FLOATER_SHAPE_PRESERVING, bool failOnFlips = false,
  int solver = vtkMIMeshParameterize::SOLVER_ITERATIVE, int stretchIterations = -1)
{
  Parameterized r;
  r.Filter = vtkSmartPointer<vtkMIMeshParameterize>::New();
  if (stretchIterations >= 0)
  {
    r.Filter->SetStretchIterations(stretchIterations);
  }
  r.Filter->SetInputData(0, cut);
  r.Filter->SetBaseData(base);
  r.Filter->SetWeights(weights);
  r.Filter->SetFailOnFlips(failOnFlips);
  r.Filter->SetSolver(solver);
  MessageCollector messages(r.Filter);
  r.Succeeded = r.Filter->GetExecutive()->Update() == 1;
  r.Errors = messages.Errors;
  r.Warnings = messages.Warnings;
  return r;
}

// Barycentric weights (w0, w1, w2) of (u, v), as the contract defines them.
std::array<double, 3> Weights(const double uv[2])
{
  return { 1.0 - uv[0] - uv[1], uv[0], uv[1] };
}

// (w0, w1, w2) of grid node (i, j) of face f, as patch f's own solve put it.
std::array<double, 3> NodeWeights(
  const Parameterized& r, const Octahedron& o, vtkIdType f, int i, int j)
{
  double uv[2] = { -1, -1 };
  EXPECT_TRUE(r.Filter->GetPatchCoordinates(f, o.At(f, i, j), uv));
  return Weights(uv);
}

// The largest difference between patch f's (u, v) and the regular grid's (i / n, j / n).
double DistanceFromGrid(const Parameterized& r, const Octahedron& o, vtkIdType f)
{
  double worst = 0.0;
  for (int i = 0; i <= o.N; ++i)
  {
    for (int j = 0; i + j <= o.N; ++j)
    {
      const auto w = NodeWeights(r, o, f, i, j);
      worst = std::max({ worst, std::abs(w[1] - static_cast<double>(i) / o.N),
        std::abs(w[2] - static_cast<double>(j) / o.N) });
    }
  }
  return worst;
}

// Sander et al.'s L2 stretch of patch f's map from the base triangle (laid out equilateral,
// as the filter's reference) onto the surface, over the grid's triangles, scaled by the
// areas so that 1 is the least possible.
double PatchStretch(const Parameterized& r, const Octahedron& o, vtkIdType f)
{
  auto layout = [&](int i, int j)
  {
    const auto w = NodeWeights(r, o, f, i, j);
    return std::array<double, 2>{ w[1] + 0.5 * w[2], 0.8660254037844386 * w[2] };
  };
  auto point = [&](int i, int j)
  {
    std::array<double, 3> p;
    o.Cut->GetPoint(o.At(f, i, j), p.data());
    return p;
  };
  double sum = 0.0, surface = 0.0, parameter = 0.0;
  auto add = [&](int i0, int j0, int i1, int j1, int i2, int j2)
  {
    const auto a = layout(i0, j0), b = layout(i1, j1), c = layout(i2, j2);
    const auto pa = point(i0, j0), pb = point(i1, j1), pc = point(i2, j2);
    const double area2 = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    double ds2 = 0.0, dt2 = 0.0, cross[3];
    for (int k = 0; k < 3; ++k)
    {
      const double ds = (pa[k] * (b[1] - c[1]) + pb[k] * (c[1] - a[1]) + pc[k] * (a[1] - b[1]));
      const double dt = (pa[k] * (c[0] - b[0]) + pb[k] * (a[0] - c[0]) + pc[k] * (b[0] - a[0]));
      ds2 += ds * ds / (area2 * area2);
      dt2 += dt * dt / (area2 * area2);
    }
    cross[0] = (pb[1] - pa[1]) * (pc[2] - pa[2]) - (pb[2] - pa[2]) * (pc[1] - pa[1]);
    cross[1] = (pb[2] - pa[2]) * (pc[0] - pa[0]) - (pb[0] - pa[0]) * (pc[2] - pa[2]);
    cross[2] = (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]);
    const double a3 = 0.5 * std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
    sum += a3 * 0.5 * (ds2 + dt2);
    surface += a3;
    parameter += 0.5 * area2;
  };
  for (int i = 0; i < o.N; ++i)
  {
    for (int j = 0; i + j < o.N; ++j)
    {
      add(i, j, i + 1, j, i, j + 1);
      if (i + j + 1 < o.N)
      {
        add(i + 1, j, i + 1, j + 1, i, j + 1);
      }
    }
  }
  return std::sqrt(sum / surface * parameter / surface);
}

// t of a curve point from its coordinates on face f: the weight of the edge's larger vertex.
double CurveT(const vtkMIMeshBaseTopology& topo, vtkIdType f, vtkIdType e, const double uv[2])
{
  const auto& c = topo.Face(f);
  const auto w = Weights(uv);
  return w[std::find(c.begin(), c.end(), topo.Edge(e).second) - c.begin()];
}

// The weight of the corner of f that is not on base edge e.
double ThirdWeight(const vtkMIMeshBaseTopology& topo, vtkIdType f, vtkIdType e, const double uv[2])
{
  const auto& c = topo.Face(f);
  const auto [a, b] = topo.Edge(e);
  for (int i = 0; i < 3; ++i)
  {
    if (c[i] != a && c[i] != b)
    {
      return Weights(uv)[i];
    }
  }
  return -1.0;
}

// A refusal: no success, one error, equal to GetLastError, and nothing in the output.
void ExpectRefusal(const Parameterized& r, const std::string& message)
{
  EXPECT_FALSE(r.Succeeded) << message;
  ASSERT_EQ(r.Errors.size(), 1u) << message;
  EXPECT_EQ(r.Errors[0], message);
  EXPECT_EQ(r.Filter->GetLastError(), message);
  EXPECT_EQ(r.Output()->GetNumberOfPoints(), 0) << message;
  EXPECT_EQ(r.Filter->GetNumberOfPatches(), 0) << message;
}

const int AllWeights[] = { vtkMIMeshParameterize::FLOATER_SHAPE_PRESERVING,
  vtkMIMeshParameterize::MEAN_VALUE, vtkMIMeshParameterize::UNIFORM };
} // namespace

TEST(Parameterize, DefaultsAndOptions)
{
  vtkNew<vtkMIMeshParameterize> filter;
  EXPECT_EQ(filter->GetWeights(), vtkMIMeshParameterize::FLOATER_SHAPE_PRESERVING);
  EXPECT_EQ(filter->GetFailOnFlips(), 0);
  filter->SetWeightsToUniform();
  EXPECT_EQ(filter->GetWeights(), vtkMIMeshParameterize::UNIFORM);
  filter->SetWeightsToMeanValue();
  EXPECT_EQ(filter->GetWeights(), vtkMIMeshParameterize::MEAN_VALUE);
  filter->SetWeights(7);
  EXPECT_EQ(filter->GetWeights(), vtkMIMeshParameterize::UNIFORM) << "clamped";
  filter->SetWeightsToShapePreserving();
  EXPECT_EQ(filter->GetWeights(), vtkMIMeshParameterize::FLOATER_SHAPE_PRESERVING);
  filter->FailOnFlipsOn();
  EXPECT_EQ(filter->GetFailOnFlips(), 1);
  EXPECT_EQ(filter->GetSolver(), vtkMIMeshParameterize::SOLVER_ITERATIVE);
  filter->SetSolverToDirect();
  EXPECT_EQ(filter->GetSolver(), vtkMIMeshParameterize::SOLVER_DIRECT);
  EXPECT_EQ(filter->GetStretchIterations(), 3);
  filter->SetStretchIterations(-1);
  EXPECT_EQ(filter->GetStretchIterations(), 0) << "clamped";
  EXPECT_EQ(filter->GetNumberOfPatches(), 0) << "nothing before an execution";
  double uv[2];
  EXPECT_FALSE(filter->GetPatchCoordinates(0, 0, uv));
}

TEST(Parameterize, IterativeAndDirectSolvesAgree)
{
  const Octahedron o = MakeOctahedron(20, Shape::Stretched);
  for (int w : AllWeights)
  {
    const Parameterized iterative = Parameterize(o.Cut, o.Base, w);
    const Parameterized direct =
      Parameterize(o.Cut, o.Base, w, false, vtkMIMeshParameterize::SOLVER_DIRECT);
    ASSERT_TRUE(iterative.Succeeded && direct.Succeeded);
    EXPECT_EQ(iterative.Filter->GetNumberOfDirectSolves(), 0) << WeightName(w);
    EXPECT_EQ(direct.Filter->GetNumberOfDirectSolves(), 8) << WeightName(w);
    double worst = 0.0;
    for (vtkIdType p = 0; p < o.Cut->GetNumberOfPoints(); ++p)
    {
      for (int c = 0; c < 2; ++c)
      {
        worst = std::max(worst, std::abs(iterative.Coordinates()->GetComponent(p, c) -
                                         direct.Coordinates()->GetComponent(p, c)));
      }
    }
    EXPECT_LT(worst, 1e-11) << WeightName(w);
  }
}

TEST(Parameterize, OctahedralSphereCounts)
{
  const int n = 16;
  const Octahedron o = MakeOctahedron(n, Shape::Sphere);
  const auto& topo = *o.Topology;
  ASSERT_EQ(o.Cut->GetNumberOfCells(), 8 * n * n);
  ASSERT_EQ(o.Cut->GetNumberOfPoints(), 4 * n * n + 2); // V = F / 2 + 2 on a closed sphere
  const Parameterized r = Parameterize(o.Cut, o.Base);
  ASSERT_TRUE(r.Succeeded) << r.Filter->GetLastError();
  EXPECT_TRUE(r.Errors.empty());
  EXPECT_TRUE(r.Warnings.empty());
  EXPECT_EQ(r.Filter->GetNumberOfPatches(), 8);
  EXPECT_EQ(r.Filter->GetNumberOfInteriorPoints(), 8 * (n - 1) * (n - 2) / 2);
  EXPECT_EQ(r.Filter->GetNumberOfFlippedTriangles(), 0);
  EXPECT_TRUE(r.Filter->GetIsBijective());
  EXPECT_EQ(r.Filter->GetNumberOfWeightFallbacks(), 0);
  EXPECT_GT(r.Filter->GetSolveTime(), 0.0);

  // Everything of the input passes, and the two arrays are added.
  vtkPolyData* out = r.Output();
  EXPECT_EQ(out->GetNumberOfPoints(), o.Cut->GetNumberOfPoints());
  EXPECT_EQ(out->GetNumberOfCells(), o.Cut->GetNumberOfCells());
  EXPECT_NE(Ids(out->GetCellData(), Names::PatchId()), nullptr);
  EXPECT_NE(Ids(out->GetPointData(), Names::CornerId()), nullptr);
  EXPECT_NE(Ids(out->GetPointData(), Names::CurveId()), nullptr);
  vtkIdTypeArray* face = r.Face();
  vtkDoubleArray* uv = r.Coordinates();
  ASSERT_NE(face, nullptr);
  ASSERT_NE(uv, nullptr);
  ASSERT_EQ(uv->GetNumberOfComponents(), 2);

  // The smallest patch that holds each point, from the grid.
  std::vector<vtkIdType> expected(o.Cut->GetNumberOfPoints(), -1);
  for (vtkIdType f = 7; f >= 0; --f)
  {
    for (vtkIdType id : o.Grid[f])
    {
      if (id >= 0)
      {
        expected[id] = f;
      }
    }
  }
  vtkIdTypeArray* corner = Ids(o.Cut->GetPointData(), Names::CornerId());
  vtkIdTypeArray* curve = Ids(o.Cut->GetPointData(), Names::CurveId());
  vtkIdType corners = 0, curvePoints = 0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    ASSERT_EQ(face->GetValue(p), expected[p]) << "point " << p;
    const vtkIdType f = face->GetValue(p);
    const double* c = uv->GetTuple2(p);
    if (corner->GetValue(p) >= 0)
    {
      ++corners;
      const auto& fc = topo.Face(f);
      const int i =
        static_cast<int>(std::find(fc.begin(), fc.end(), corner->GetValue(p)) - fc.begin());
      EXPECT_EQ(c[0], i == 1 ? 1.0 : 0.0) << "corner point " << p;
      EXPECT_EQ(c[1], i == 2 ? 1.0 : 0.0) << "corner point " << p;
    }
    else if (curve->GetValue(p) >= 0)
    {
      ++curvePoints;
      EXPECT_EQ(ThirdWeight(topo, f, curve->GetValue(p), c), 0.0) << "curve point " << p;
      EXPECT_GT(CurveT(topo, f, curve->GetValue(p), c), 0.0);
      EXPECT_LT(CurveT(topo, f, curve->GetValue(p), c), 1.0);
    }
    else
    {
      const auto w = Weights(c);
      EXPECT_GT(*std::min_element(w.begin(), w.end()), 0.0) << "interior point " << p;
    }
  }
  EXPECT_EQ(corners, 6);
  EXPECT_EQ(curvePoints, 12 * (n - 1));
}

TEST(Parameterize, CurvePointsGetTheSameTFromBothPatches)
{
  for (Shape shape : { Shape::Jittered, Shape::Stretched })
  {
    const Octahedron o = MakeOctahedron(20, shape);
    const auto& topo = *o.Topology;
    const Parameterized r = Parameterize(o.Cut, o.Base);
    ASSERT_TRUE(r.Succeeded) << r.Filter->GetLastError();
    vtkIdType checked = 0;
    for (vtkIdType e = 0; e < topo.GetNumberOfEdges(); ++e)
    {
      // Recompute t: 3D arc length from the smaller vertex over the whole length.
      const auto& curve = o.Curves[e];
      std::vector<double> length(curve.size(), 0.0);
      for (size_t k = 1; k < curve.size(); ++k)
      {
        double a[3], b[3];
        o.Cut->GetPoint(curve[k - 1], a);
        o.Cut->GetPoint(curve[k], b);
        length[k] = length[k - 1] + std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      }
      const auto [f1, f2] = topo.EdgeFaces(e);
      for (size_t k = 1; k + 1 < curve.size(); ++k)
      {
        const vtkIdType p = curve[k];
        double uv1[2], uv2[2];
        ASSERT_TRUE(r.Filter->GetPatchCoordinates(f1, p, uv1));
        ASSERT_TRUE(r.Filter->GetPatchCoordinates(f2, p, uv2));
        const double t1 = CurveT(topo, f1, e, uv1), t2 = CurveT(topo, f2, e, uv2);
        EXPECT_EQ(t1, t2) << ShapeName(shape) << ": point " << p << " of edge " << e;
        EXPECT_NEAR(t1, length[k] / length.back(), 1e-12) << ShapeName(shape) << ": point " << p;
        EXPECT_EQ(ThirdWeight(topo, f1, e, uv1), 0.0);
        EXPECT_EQ(ThirdWeight(topo, f2, e, uv2), 0.0);
        // The output keeps the smaller patch's coordinates.
        EXPECT_EQ(r.Face()->GetValue(p), std::min(f1, f2));
        const double* out = r.Coordinates()->GetTuple2(p);
        const double* kept = f1 < f2 ? uv1 : uv2;
        EXPECT_EQ(out[0], kept[0]);
        EXPECT_EQ(out[1], kept[1]);
        ++checked;
      }
    }
    EXPECT_EQ(checked, 12 * 19);
  }
}

TEST(Parameterize, NoFlipsAndAreasAddUpOnEveryFixtureWithEveryWeight)
{
  const int n = 20;
  for (Shape shape : { Shape::Flat, Shape::Sphere, Shape::Jittered, Shape::Stretched })
  {
    const Octahedron o = MakeOctahedron(n, shape);
    std::vector<std::vector<double>> uvs;
    for (int w : AllWeights)
    {
      const std::string what = std::string(ShapeName(shape)) + ", " + WeightName(w);
      const Parameterized r = Parameterize(o.Cut, o.Base, w);
      ASSERT_TRUE(r.Succeeded) << what << ": " << r.Filter->GetLastError();
      EXPECT_TRUE(r.Warnings.empty()) << what;
      EXPECT_EQ(r.Filter->GetNumberOfPatches(), 8) << what;
      EXPECT_EQ(r.Filter->GetNumberOfFlippedTriangles(), 0) << what;
      EXPECT_EQ(r.Filter->GetNumberOfWeightFallbacks(), 0) << what;
      EXPECT_EQ(r.Filter->GetNumberOfDirectSolves(), 0) << what << ": BiCGSTAB converged";
      for (vtkIdType p = 0; p < 8; ++p)
      {
        EXPECT_EQ(r.Filter->GetPatchFlippedTriangles(p), 0) << what << ", patch " << p;
        EXPECT_LE(std::abs(r.Filter->GetPatchAreaError(p)), 1e-9) << what << ", patch " << p;
        EXPECT_TRUE(r.Filter->GetPatchIsBijective(p)) << what << ", patch " << p;
      }
      EXPECT_TRUE(r.Filter->GetIsBijective()) << what;
      vtkDoubleArray* uv = r.Coordinates();
      uvs.emplace_back(uv->GetPointer(0), uv->GetPointer(0) + 2 * uv->GetNumberOfTuples());
    }
    // The weights did make a difference (the option reached the solve), except on flat
    // patches, which every one of them reproduces.
    double differs = 0.0;
    for (size_t k = 0; k < uvs[0].size(); ++k)
    {
      differs = std::max(differs, std::abs(uvs[0][k] - uvs[2][k]));
    }
    if (shape == Shape::Flat)
    {
      EXPECT_LT(differs, 1e-12);
    }
    else
    {
      EXPECT_GT(differs, 1e-3) << ShapeName(shape);
    }
  }
}

TEST(Parameterize, FlatPatchesReproduceTheRegularGrid)
{
  // Planar one-rings are reproduced exactly by all three weights (the regular grid's
  // neighbours average to the centre even with uniform weights), and chord length along a
  // straight, evenly divided edge is the grid's own spacing.
  const int n = 12;
  const Octahedron o = MakeOctahedron(n, Shape::Flat);
  for (int w : AllWeights)
  {
    const Parameterized r = Parameterize(o.Cut, o.Base, w);
    ASSERT_TRUE(r.Succeeded);
    double worst = 0.0;
    for (vtkIdType f = 0; f < 8; ++f)
    {
      worst = std::max(worst, DistanceFromGrid(r, o, f));
    }
    EXPECT_LT(worst, 1e-12) << WeightName(w);
  }
}

TEST(Parameterize, SpherePatchKeepsItsSymmetryAndStaysNearTheGrid)
{
  // Face 0 = (+x, +y, +z): cycling the coordinates turns it by 120 degrees about its centre
  // (grid node (i, j) -> (n - i - j, i)) and swapping y and z mirrors it ((i, j) -> (j, i)).
  // The parameterization must turn and mirror with it, with and without the stretch
  // reduction; eq. (1) alone (0 rounds) stays near the grid, and the rounds lower the stretch.
  const int n = 16;
  const Octahedron o = MakeOctahedron(n, Shape::Sphere);
  for (int w : AllWeights)
  {
    const Parameterized alone =
      Parameterize(o.Cut, o.Base, w, false, vtkMIMeshParameterize::SOLVER_ITERATIVE, 0);
    const Parameterized reduced = Parameterize(o.Cut, o.Base, w);
    ASSERT_TRUE(alone.Succeeded);
    ASSERT_TRUE(reduced.Succeeded);
    EXPECT_EQ(alone.Filter->GetNumberOfStretchIterations(), 0);
    EXPECT_GT(reduced.Filter->GetNumberOfStretchIterations(), 0) << WeightName(w);
    EXPECT_TRUE(reduced.Filter->GetIsBijective()) << WeightName(w);
    for (const Parameterized* r : { &alone, &reduced })
    {
      double asymmetry = 0.0;
      for (int i = 0; i <= n; ++i)
      {
        for (int j = 0; i + j <= n; ++j)
        {
          const auto p = NodeWeights(*r, o, 0, i, j);
          const auto turned = NodeWeights(*r, o, 0, n - i - j, i);
          const auto mirrored = NodeWeights(*r, o, 0, j, i);
          for (int k = 0; k < 3; ++k)
          {
            asymmetry = std::max({ asymmetry, std::abs(turned[(k + 1) % 3] - p[k]),
              std::abs(mirrored[(3 - k) % 3] - p[k]) });
          }
        }
      }
      EXPECT_LT(asymmetry, 1e-9) << WeightName(w);
    }
    const double offGrid = DistanceFromGrid(alone, o, 0);
    // The boundary alone is off the grid by up to 0.045: projected to the sphere, the
    // edge's even steps are uneven in arc length (atan(1/3) / (pi/2) = 0.205 at 1/4).
    // Measured overall: 0.055 shape-preserving, 0.057 mean value, 0.045 uniform.
    EXPECT_LT(offGrid, 0.06) << WeightName(w);
    const double before = PatchStretch(alone, o, 0), after = PatchStretch(reduced, o, 0);
    EXPECT_LT(after, before) << WeightName(w);
    std::cout << "sphere n=" << n << ", " << WeightName(w) << ": largest distance from the grid "
              << offGrid << " (barycentric); L2 stretch " << before << " -> " << after << " after "
              << reduced.Filter->GetNumberOfStretchIterations() << " rounds over 8 patches\n";
  }
}

TEST(Parameterize, FlippedTrianglesWarnOrFail)
{
  // Give patch 4 (across base edge 0-2 from patch 0) the triangle of patch 0 at grid node
  // (n/2, 0): the curve now bends round it, and its three points lie on that one curve, so
  // it is flat in patch 4's parameterization.
  const int n = 12;
  const Octahedron o = MakeOctahedron(n, Shape::Sphere);
  const vtkIdType edge = o.Topology->FindEdge(0, 2);
  ASSERT_EQ(o.Topology->EdgeFaces(edge).second, 4);
  auto cut = DeepCopy(o.Cut);
  const vtkIdType a = o.At(0, n / 2, 0), b = o.At(0, n / 2 + 1, 0), c = o.At(0, n / 2, 1);
  vtkIdType moved = -1;
  for (vtkIdType cell = 0; cell < cut->GetNumberOfCells(); ++cell)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    cut->GetCellPoints(cell, npts, pts);
    if (pts[0] == a && pts[1] == b && pts[2] == c)
    {
      moved = cell;
    }
  }
  ASSERT_GE(moved, 0);
  Ids(cut->GetCellData(), Names::PatchId())->SetValue(moved, 4);
  Ids(cut->GetPointData(), Names::CurveId())->SetValue(c, edge);

  const Parameterized warned = Parameterize(cut, o.Base);
  EXPECT_TRUE(warned.Succeeded) << warned.Filter->GetLastError();
  ASSERT_EQ(warned.Warnings.size(), 1u);
  EXPECT_EQ(warned.Warnings[0], "1 flipped parameter triangle in patch 4");
  EXPECT_EQ(warned.Filter->GetNumberOfFlippedTriangles(), 1);
  EXPECT_EQ(warned.Filter->GetPatchFlippedTriangles(4), 1);
  EXPECT_EQ(warned.Filter->GetPatchFlippedTriangles(0), 0);
  EXPECT_FALSE(warned.Filter->GetPatchIsBijective(4));
  EXPECT_TRUE(warned.Filter->GetPatchIsBijective(0));
  EXPECT_FALSE(warned.Filter->GetIsBijective());
  EXPECT_EQ(warned.Output()->GetNumberOfPoints(), cut->GetNumberOfPoints()) << "kept to look at";

  const Parameterized failed = Parameterize(cut, o.Base, 0, /*failOnFlips=*/true);
  EXPECT_FALSE(failed.Succeeded);
  ASSERT_EQ(failed.Errors.size(), 1u);
  EXPECT_EQ(failed.Errors[0], "1 flipped parameter triangle in patch 4");
  EXPECT_EQ(failed.Output()->GetNumberOfPoints(), 0);
  EXPECT_EQ(failed.Filter->GetPatchFlippedTriangles(4), 1) << "the counts stay to be read";
}

TEST(Parameterize, RefusesMissingArrays)
{
  const Octahedron o = MakeOctahedron(4, Shape::Sphere);
  {
    auto cut = DeepCopy(o.Cut);
    cut->GetCellData()->RemoveArray(Names::PatchId());
    ExpectRefusal(Parameterize(cut, o.Base), "the cut mesh has no cell data array mimesh.PatchId");
  }
  {
    auto cut = DeepCopy(o.Cut);
    cut->GetPointData()->RemoveArray(Names::CurveId());
    ExpectRefusal(Parameterize(cut, o.Base), "the cut mesh has no point data array mimesh.CurveId");
  }
  {
    auto cut = DeepCopy(o.Cut);
    vtkNew<vtkDoubleArray> wrong;
    wrong->SetName(Names::CornerId());
    wrong->SetNumberOfValues(cut->GetNumberOfPoints());
    cut->GetPointData()->AddArray(wrong);
    ExpectRefusal(Parameterize(cut, o.Base), "the cut mesh's point data array mimesh.CornerId must "
                                             "be a vtkIdTypeArray with one value per point");
  }
}

TEST(Parameterize, RefusesAPatchInTwoPieces)
{
  // A triangle in the middle of face 6 relabelled as patch 1: patch 1 has two components
  // (and patch 6 a hole; the smaller patch is the one reported).
  const int n = 12;
  const Octahedron o = MakeOctahedron(n, Shape::Sphere);
  auto cut = DeepCopy(o.Cut);
  const vtkIdType inner = o.At(6, n / 3, n / 3);
  for (vtkIdType cell = 0; cell < cut->GetNumberOfCells(); ++cell)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    cut->GetCellPoints(cell, npts, pts);
    if (pts[0] == inner && pts[1] == o.At(6, n / 3 + 1, n / 3))
    {
      Ids(cut->GetCellData(), Names::PatchId())->SetValue(cell, 1);
    }
  }
  ExpectRefusal(
    Parameterize(cut, o.Base), "patch 1 is not a disk: its triangles form 2 connected components");
}

TEST(Parameterize, RefusesAnAnnulus)
{
  const int n = 12;
  const Octahedron o = MakeOctahedron(n, Shape::Sphere);
  const vtkIdType inner = o.At(0, n / 3, n / 3);
  auto cut = WithoutCells(o.Cut,
    [&](vtkIdType cell)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      o.Cut->GetCellPoints(cell, npts, pts);
      return std::find(pts, pts + npts, inner) != pts + npts;
    });
  ASSERT_EQ(cut->GetNumberOfCells(), o.Cut->GetNumberOfCells() - 6);
  ExpectRefusal(Parameterize(cut, o.Base), "patch 0 is not a disk: its boundary has 2 loops");
}

TEST(Parameterize, RefusesAPatchWithoutACorner)
{
  const Octahedron o = MakeOctahedron(8, Shape::Sphere);
  auto cut = DeepCopy(o.Cut);
  Ids(cut->GetPointData(), Names::CornerId())->SetValue(o.At(0, 0, 0), -1); // base vertex 0
  ExpectRefusal(Parameterize(cut, o.Base),
    "patch 0: its boundary does not pass through the corner of base vertex 0");
}

TEST(Parameterize, RefusesCornersInTheWrongOrder)
{
  // Every triangle reversed: each boundary then runs clockwise.
  const Octahedron o = MakeOctahedron(8, Shape::Sphere);
  auto cut = DeepCopy(o.Cut);
  for (vtkIdType cell = 0; cell < cut->GetNumberOfCells(); ++cell)
  {
    cut->GetPolys()->ReverseCellAtId(cell);
  }
  ExpectRefusal(Parameterize(cut, o.Base),
    "patch 0: its boundary meets the corners of base vertices 0, 4, 2 in this order, base face 0 "
    "runs 0, 2, 4 (counter-clockwise)");
}

TEST(Parameterize, RefusesABoundaryPointOfAnotherCurve)
{
  const Octahedron o = MakeOctahedron(8, Shape::Sphere);
  auto cut = DeepCopy(o.Cut);
  const vtkIdType point = o.At(0, 3, 0); // on base edge 0-2, numbered 0
  Ids(cut->GetPointData(), Names::CurveId())->SetValue(point, 5);
  ExpectRefusal(Parameterize(cut, o.Base),
    "patch 0: point " + std::to_string(point) +
      " on its boundary between the corners of base vertices 0 and 2 has CurveId 5, base edge 0 "
      "expected");
}

TEST(Parameterize, RefusesABaseFaceWithoutPatch)
{
  const Octahedron o = MakeOctahedron(4, Shape::Sphere);
  auto cut = DeepCopy(o.Cut);
  vtkIdTypeArray* patch = Ids(cut->GetCellData(), Names::PatchId());
  for (vtkIdType c = 0; c < patch->GetNumberOfValues(); ++c)
  {
    if (patch->GetValue(c) == 5)
    {
      patch->SetValue(c, 4);
    }
  }
  ExpectRefusal(Parameterize(cut, o.Base), "base face 5 has no patch (no triangle has PatchId 5)");
}

TEST(Parameterize, ReportsProgressAndHonoursAbort)
{
  const Octahedron o = MakeOctahedron(8, Shape::Sphere);
  struct Observer
  {
    std::vector<double> Progress;
    bool Abort = false;
  } seen;
  vtkNew<vtkMIMeshParameterize> filter;
  filter->SetInputData(0, o.Cut);
  filter->SetBaseData(o.Base);
  vtkNew<vtkCallbackCommand> command;
  command->SetClientData(&seen);
  command->SetCallback(
    [](vtkObject* caller, unsigned long, void* clientData, void* callData)
    {
      auto* s = static_cast<Observer*>(clientData);
      s->Progress.push_back(*static_cast<double*>(callData));
      if (s->Abort && s->Progress.back() > 0.1)
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      }
    });
  filter->AddObserver(vtkCommand::ProgressEvent, command);
  MessageCollector messages(filter);
  EXPECT_EQ(filter->GetExecutive()->Update(), 1);
  ASSERT_GE(seen.Progress.size(), 4u);
  EXPECT_TRUE(std::is_sorted(seen.Progress.begin(), seen.Progress.end()));
  EXPECT_EQ(seen.Progress.back(), 1.0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), o.Cut->GetNumberOfPoints());

  // Aborted during the solves: an empty output, and no error.
  seen = Observer{ {}, true };
  filter->Modified();
  filter->GetExecutive()->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetNumberOfPatches(), 0);
  EXPECT_LT(seen.Progress.back(), 1.0);
  EXPECT_TRUE(messages.Errors.empty());
}

TEST(Parameterize, MedianTimeOnTheLargestFixture)
{
  // 8 n^2 = 34,848 triangles for n = 66. Update() is timed five times per weight.
  const int n = 66;
  const Octahedron o = MakeOctahedron(n, Shape::Jittered);
  for (int solver :
    { vtkMIMeshParameterize::SOLVER_ITERATIVE, vtkMIMeshParameterize::SOLVER_DIRECT })
    for (int w : AllWeights)
    {
      vtkNew<vtkMIMeshParameterize> filter;
      filter->SetInputData(0, o.Cut);
      filter->SetBaseData(o.Base);
      filter->SetWeights(w);
      filter->SetSolver(solver);
      std::vector<double> update, solve;
      for (int run = 0; run < 5; ++run)
      {
        filter->Modified();
        const auto start = std::chrono::steady_clock::now();
        filter->Update();
        update.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        solve.push_back(filter->GetSolveTime());
        ASSERT_EQ(filter->GetNumberOfFlippedTriangles(), 0) << WeightName(w);
        ASSERT_TRUE(filter->GetIsBijective()) << WeightName(w);
      }
      std::sort(update.begin(), update.end());
      std::sort(solve.begin(), solve.end());
      std::cout << "n=" << n << ", " << o.Cut->GetNumberOfCells() << " triangles, "
                << filter->GetNumberOfInteriorPoints() << " unknowns, " << WeightName(w) << ", "
                << (solver == vtkMIMeshParameterize::SOLVER_DIRECT ? "SparseLU" : "BiCGSTAB")
                << ": median Update() " << 1e3 * update[2] << " ms (weights and solves "
                << 1e3 * solve[2] << " ms), 5 runs\n";
    }
}
