#include "TestParameterizeFixture.h"

#include "TestSupport.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkExecutive.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

using Names = vtkMIMeshArrayNames;

namespace mimesh_test
{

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

Octahedron MakeOctahedron(int n, Shape shape, unsigned seed)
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

Parameterized Parameterize(vtkPolyData* cut, vtkPolyData* base, int weights, bool failOnFlips,
  int solver, int stretchIterations)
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
    const double a3 =
      0.5 * std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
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

const int AllWeights[3] = { vtkMIMeshParameterize::FLOATER_SHAPE_PRESERVING,
  vtkMIMeshParameterize::MEAN_VALUE, vtkMIMeshParameterize::UNIFORM };
}
