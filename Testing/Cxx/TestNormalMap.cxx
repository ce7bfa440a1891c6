// The normal maps of paper section 4.1 (vtkMIMeshNormalMapBake over vtkMIMeshTextureAtlas):
// the atlas layout, the baked maps' invariants on the quadrupeds (unit normals, the input's
// normals at sample points, every triangle covered, gutters filled) and the refusals.
#include "TestFitSupport.h"
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshHierarchyWriter.h"
#include "vtkMIMeshNormalMapBake.h"
#include "vtkMIMeshTextureAtlas.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

using namespace mimesh_test;
using Names = vtkMIMeshArrayNames;

namespace
{
double TwiceSignedArea(const double t[6])
{
  return (t[2] - t[0]) * (t[5] - t[1]) - (t[4] - t[0]) * (t[3] - t[1]);
}

// The signed distance from (x, y) to the triangle's edges, the smallest: > 0 inside.
double Inside(const double t[6], double x, double y)
{
  double d = VTK_DOUBLE_MAX;
  for (int i = 0; i < 3; ++i)
  {
    const double* a = t + 2 * i;
    const double* b = t + 2 * ((i + 1) % 3);
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    d = std::min(d, (ex * (y - a[1]) - ey * (x - a[0])) / std::hypot(ex, ey));
  }
  return d;
}

// The decoded normal of texel i (components in [-1, 1]).
std::array<double, 3> Decode(vtkUnsignedCharArray* rgb, vtkIdType i)
{
  std::array<double, 3> n;
  for (int c = 0; c < 3; ++c)
  {
    n[c] = rgb->GetTypedComponent(i, c) / 127.5 - 1.0;
  }
  return n;
}

// The bilinear lookup of the decoded map at (x, y) in texel units, as a GPU samples it.
std::array<double, 3> Sample(vtkImageData* map, double x, double y)
{
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(map->GetPointData()->GetScalars());
  const int size = map->GetDimensions()[0];
  const double fx = x - 0.5, fy = y - 0.5;
  const int i0 = static_cast<int>(std::floor(fx)), j0 = static_cast<int>(std::floor(fy));
  const double ax = fx - i0, ay = fy - j0;
  std::array<double, 3> n{ 0.0, 0.0, 0.0 };
  for (int dj = 0; dj < 2; ++dj)
  {
    for (int di = 0; di < 2; ++di)
    {
      const int i = std::min(size - 1, std::max(0, i0 + di));
      const int j = std::min(size - 1, std::max(0, j0 + dj));
      const double w = (di ? ax : 1.0 - ax) * (dj ? ay : 1.0 - ay);
      const auto t = Decode(rgb, vtkIdType(j) * size + i);
      for (int c = 0; c < 3; ++c)
      {
        n[c] += w * t[c];
      }
    }
  }
  vtkMath::Normalize(n.data());
  return n;
}

// The input's own smooth normal at p, computed here from its definition: the faces' unit
// normals weighted by their corner angles at each vertex, interpolated over the closest
// triangle.
struct SurfaceNormals
{
  vtkPolyData* Mesh;
  std::vector<std::array<double, 3>> Normals;
  vtkNew<vtkStaticCellLocator> Locator;
  explicit SurfaceNormals(vtkPolyData* mesh)
    : Mesh(mesh)
    , Normals(mesh->GetNumberOfPoints(), { 0.0, 0.0, 0.0 })
  {
    for (const auto& t : Triangles(mesh))
    {
      double p[3][3], e1[3], e2[3], n[3];
      for (int i = 0; i < 3; ++i)
      {
        mesh->GetPoint(t[i], p[i]);
      }
      vtkMath::Subtract(p[1], p[0], e1);
      vtkMath::Subtract(p[2], p[0], e2);
      vtkMath::Cross(e1, e2, n);
      if (vtkMath::Normalize(n) == 0.0)
      {
        continue;
      }
      for (int j = 0; j < 3; ++j)
      {
        double a[3], b[3];
        vtkMath::Subtract(p[(j + 1) % 3], p[j], a);
        vtkMath::Subtract(p[(j + 2) % 3], p[j], b);
        const double angle = vtkMath::AngleBetweenVectors(a, b);
        for (int c = 0; c < 3; ++c)
        {
          this->Normals[t[j]][c] += angle * n[c];
        }
      }
    }
    for (auto& n : this->Normals)
    {
      vtkMath::Normalize(n.data());
    }
    this->Locator->SetDataSet(mesh);
    this->Locator->BuildLocator();
  }
  std::array<double, 3> At(const double p[3])
  {
    double closest[3], d2, pc[3], w[3];
    vtkIdType cell;
    int sub;
    vtkNew<vtkGenericCell> generic;
    this->Locator->FindClosestPoint(p, closest, generic, cell, sub, d2);
    // The locator leaves in `generic` the last cell it looked at, not always `cell`.
    this->Mesh->GetCell(cell, generic);
    generic->EvaluatePosition(closest, nullptr, sub, pc, d2, w);
    std::array<double, 3> n{ 0.0, 0.0, 0.0 };
    for (int i = 0; i < 3; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        n[c] += w[i] * this->Normals[generic->GetPointId(i)][c];
      }
    }
    vtkMath::Normalize(n.data());
    return n;
  }
};

double Quantile(std::vector<double> v, double q)
{
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1))];
}

// The quadrupeds (Data/quadrupeds.json) fitted to level 3, built once for the suite.
Fitted& Quadrupeds()
{
  static Fitted f = Fit(MainQuadrupedBaseFile(), 3);
  return f;
}
}

TEST(NormalMap, AtlasPairsTheFacesInCellsAndKeepsTheirTrianglesApart)
{
  vtkNew<vtkMIMeshTextureAtlas> atlas;
  atlas->SetNumberOfFaces(100);
  EXPECT_EQ(atlas->Check(), "");
  EXPECT_EQ(atlas->GetNumberOfColumns(), 8);
  EXPECT_EQ(atlas->GetNumberOfRows(), 7);
  // Every triangle counter-clockwise, inside the image, at least 2 Padding from every other's
  // corners (the triangles are convex: corners apart and outside each other suffice here,
  // where they are shrunk copies of disjoint half cells).
  std::vector<std::array<double, 6>> t(100);
  for (vtkIdType f = 0; f < 100; ++f)
  {
    atlas->GetFaceTriangle(f, t[f].data());
    EXPECT_GT(TwiceSignedArea(t[f].data()), 0.0) << f;
    for (double x : t[f])
    {
      EXPECT_GE(x, atlas->GetPaddingTexels() - 1e-9);
      EXPECT_LE(x, 512 - atlas->GetPaddingTexels() + 1e-9);
    }
  }
  for (vtkIdType f = 0; f < 100; ++f)
  {
    for (vtkIdType g = 0; g < 100; ++g)
    {
      for (int i = 0; i < 3 && f != g; ++i)
      {
        EXPECT_LE(Inside(t[f].data(), t[g][2 * i], t[g][2 * i + 1]),
          -2.0 * atlas->GetPaddingTexels() + 1e-9)
          << f << " " << g;
      }
    }
  }
  // The corners map to the triangle's corners; the texture coordinate is texels / Size.
  const double uv[2] = { 1.0, 0.0 };
  double xy[2], st[2];
  atlas->MapToTexel(7, uv, xy);
  atlas->MapToTextureCoordinate(7, uv, st);
  EXPECT_DOUBLE_EQ(xy[0], t[7][2]);
  EXPECT_DOUBLE_EQ(st[1] * 512, t[7][3]);
  const double covered = atlas->GetCoveredFraction();
  RecordProperty("covered_percent", std::to_string(100.0 * covered));
  EXPECT_GT(covered, 0.7);
  EXPECT_LT(covered, 50.0 / 56.0);
  atlas->SetSize(63);
  EXPECT_EQ(
    atlas->Check(), "a normal map of 63 x 63 texels is refused: the size must be from 64 to 16384");
  atlas->SetSize(64);
  atlas->SetNumberOfFaces(2000);
  EXPECT_EQ(atlas->Check(), "a normal map of 64 x 64 texels is too small for 2000 base faces "
                            "with a padding of 1 texel: each face's triangle would be under a "
                            "texel across");
}

TEST(NormalMap, QuadrupedMapsAreUnitNormalsOfTheInputsCoveringTheirTrianglesWithGutters)
{
  Fitted& f = Quadrupeds();
  auto* hierarchy = vtkMIMeshHierarchy::SafeDownCast(f.Fit->GetOutputDataObject(0));
  for (int k = 0; k < 3; ++k)
  {
    SCOPED_TRACE(Inputs[k]);
    vtkNew<vtkMIMeshNormalMapBake> bake;
    bake->SetMIMeshConnection(f.Pipeline->GetHierarchyPort());
    bake->SetParameterizationConnection(f.Pipeline->GetOutputPort(k));
    bake->SetInputMeshConnection(f.Pipeline->GetInputReader(k)->GetOutputPort());
    bake->SetInput(k);
    ProgressRecorder progress(bake);
    bake->Update();
    ASSERT_EQ(bake->GetLastError(), "");
    EXPECT_GE(progress.Values.size(), 8u);
    EXPECT_EQ(progress.Values.back(), 1.0);
    vtkImageData* map = bake->GetOutput();
    ASSERT_EQ(map->GetDimensions()[0], 512);
    ASSERT_EQ(map->GetDimensions()[1], 512);
    auto* rgb = vtkUnsignedCharArray::SafeDownCast(map->GetPointData()->GetScalars());
    auto* face =
      vtkIntArray::SafeDownCast(map->GetPointData()->GetAbstractArray(Names::AtlasFace()));
    ASSERT_TRUE(rgb && face);
    ASSERT_EQ(rgb->GetNumberOfComponents(), 3);

    // Every interpolated texel decodes to a unit normal (within the quantization), and every
    // texel whose centre is a texel inside a face's triangle was interpolated from that face.
    vtkNew<vtkMIMeshTextureAtlas> atlas;
    atlas->SetNumberOfFaces(hierarchy->GetNumberOfBaseFaces());
    vtkIdType interpolated = 0, missed = 0, wrongFace = 0;
    for (vtkIdType i = 0; i < 512 * 512; ++i)
    {
      if (face->GetValue(i) >= 0)
      {
        ++interpolated;
        const auto n = Decode(rgb, i);
        EXPECT_NEAR(vtkMath::Norm(n.data()), 1.0, 0.01) << "texel " << i;
      }
    }
    for (vtkIdType g = 0; g < hierarchy->GetNumberOfBaseFaces(); ++g)
    {
      double t[6];
      atlas->GetFaceTriangle(g, t);
      for (int j = 0; j < 512; ++j)
      {
        for (int i = 0; i < 512; ++i)
        {
          if (Inside(t, i + 0.5, j + 0.5) >= 1.0)
          {
            const int got = face->GetValue(j * 512 + i);
            missed += got < 0 ? 1 : 0;
            wrongFace += got >= 0 && got != g ? 1 : 0;
          }
        }
      }
    }
    EXPECT_EQ(missed, 0);
    EXPECT_EQ(wrongFace, 0);
    EXPECT_NEAR(double(interpolated) / (512 * 512), bake->GetInterpolatedFraction(), 1e-12);
    RecordProperty(std::string(Inputs[k]) + "_interpolated_percent",
      std::to_string(100.0 * bake->GetInterpolatedFraction()));

    // Gutters: every texel within Padding + 1 texels (8-neighbourhood steps) of an
    // interpolated texel holds a unit normal.
    const int reach = 2 + 1; // the automatic padding at 512, and one
    vtkIdType unfilled = 0;
    for (int j = 0; j < 512; ++j)
    {
      for (int i = 0; i < 512; ++i)
      {
        if (face->GetValue(j * 512 + i) < 0)
        {
          continue;
        }
        for (int dj = -reach; dj <= reach; ++dj)
        {
          for (int di = -reach; di <= reach; ++di)
          {
            const int x = i + di, y = j + dj;
            if (x >= 0 && y >= 0 && x < 512 && y < 512)
            {
              const auto n = Decode(rgb, y * 512 + x);
              unfilled += std::abs(vtkMath::Norm(n.data()) - 1.0) > 0.01 ? 1 : 0;
            }
          }
        }
      }
    }
    EXPECT_EQ(unfilled, 0);
    EXPECT_GT(bake->GetGutterFraction(), 0.0);

    // At the MIMesh's vertices inside the patches (each on S^k, eq. (2)), the map looked up
    // bilinearly at the vertex's atlas point agrees with S^k's own interpolated normal there:
    // within the quantization (under half a degree) at most of them, and a tail of tens of
    // degrees at a few percent, where the normal turns within a texel or two.
    SurfaceNormals surface(f.Pipeline->GetInputReader(k)->GetOutput());
    std::vector<double> angles;
    for (vtkIdType v = hierarchy->GetNumberOfBaseVertices(); v < hierarchy->GetNumberOfVertices();
         ++v)
    {
      if (hierarchy->GetVertexBaseKind(v) != vtkMIMeshHierarchy::IN_BASE_FACE)
      {
        continue;
      }
      double uv[2], xy[2], p[3];
      hierarchy->GetVertexParameter(v, uv);
      atlas->MapToTexel(hierarchy->GetVertexBaseFace(v), uv, xy);
      hierarchy->GetPosition(k, v, p);
      const auto expected = surface.At(p);
      const auto got = Sample(map, xy[0], xy[1]);
      angles.push_back(vtkMath::DegreesFromRadians(
        std::acos(std::min(1.0, vtkMath::Dot(expected.data(), got.data())))));
    }
    ASSERT_GT(angles.size(), 1000u);
    RecordProperty(
      std::string(Inputs[k]) + "_median_degrees", std::to_string(Quantile(angles, 0.5)));
    RecordProperty(std::string(Inputs[k]) + "_p99_degrees", std::to_string(Quantile(angles, 0.99)));
    EXPECT_LT(Quantile(angles, 0.5), 1.0);
    EXPECT_LT(Quantile(angles, 0.9), 6.0);
    EXPECT_LT(Quantile(angles, 0.99), 30.0);
  }
}

TEST(NormalMap, BakeRefusesABadSizeAMissingInputAndTheWrongMesh)
{
  Fitted& f = Quadrupeds();
  vtkNew<vtkMIMeshNormalMapBake> bake;
  bake->SetMIMeshConnection(f.Pipeline->GetHierarchyPort());
  bake->SetParameterizationConnection(f.Pipeline->GetOutputPort(1));
  auto expectRefused = [&](const std::string& expected)
  {
    MessageCollector messages(bake);
    bake->Modified();
    bake->Update();
    EXPECT_EQ(bake->GetLastError(), expected);
    ASSERT_EQ(messages.Errors.size(), 1u) << expected;
    EXPECT_EQ(messages.Errors[0], expected);
    EXPECT_EQ(bake->GetOutput()->GetNumberOfPoints(), 0);
  };
  bake->SetSize(63);
  bake->SetInput(1);
  expectRefused("a normal map of 63 x 63 texels is refused: the size must be from 64 to 16384");
  bake->SetSize(64);
  bake->SetInput(3);
  expectRefused("input 3 does not exist: the MIMesh has 3 inputs");
  bake->SetInput(0); // the bull's parameterization is not input 0 (the cow)
  bake->Update();
  const std::string wrong = bake->GetLastError();
  EXPECT_EQ(
    wrong.rfind("the parameterized mesh is not input 0 of the MIMesh: base vertex 0 is ", 0), 0u)
    << wrong;
  expectRefused(wrong);
  bake->SetInputData(1, f.Pipeline->GetInputReader(1)->GetOutput());
  bake->SetInput(1);
  expectRefused("the mesh on port 1 is not parameterized: it needs the point arrays "
                "mimesh.BaseFace and mimesh.BaseCoordinates (as vtkMIMeshParameterize writes "
                "them)");
  bake->SetParameterizationConnection(f.Pipeline->GetOutputPort(1));
  bake->SetInputMeshConnection(f.Pipeline->GetInputReader(2)->GetOutputPort());
  expectRefused("the mesh on port 2 is not the input the cut mesh on port 1 was cut from (point "
                "0 differs)");
  bake->SetInputMeshConnection(f.Pipeline->GetInputReader(1)->GetOutputPort());
  // The smallest size bakes.
  bake->SetParameterizationConnection(f.Pipeline->GetOutputPort(1));
  bake->Update();
  EXPECT_EQ(bake->GetLastError(), "");
  EXPECT_EQ(bake->GetOutput()->GetDimensions()[0], 64);
}

namespace
{
// The atlas coordinates of `mesh` (vtkMIMeshExtractLevel with AtlasCoordinates, 512 texels):
// every triangle's corners have their parameter in the triangle's base face, and their
// texture coordinate is that parameter's point of the face's atlas triangle (a point of the
// triangle, within rounding). Returns the number of points that are copies of another's
// hierarchy vertex.
vtkIdType ExpectAtlasCoordinates(vtkPolyData* mesh, vtkIdType numBaseFaces)
{
  vtkPointData* pd = mesh->GetPointData();
  auto* st = vtkFloatArray::SafeDownCast(pd->GetTCoords());
  auto* baseFace = vtkIdTypeArray::SafeDownCast(pd->GetAbstractArray(Names::BaseFace()));
  auto* uv = vtkDoubleArray::SafeDownCast(pd->GetAbstractArray(Names::BaseCoordinates()));
  auto* patch = vtkIdTypeArray::SafeDownCast(mesh->GetCellData()->GetArray(Names::PatchId()));
  auto* vertex = vtkIdTypeArray::SafeDownCast(pd->GetAbstractArray(Names::HierarchyVertex()));
  EXPECT_TRUE(st && baseFace && uv && patch && vertex);
  if (!(st && baseFace && uv && patch && vertex))
  {
    return -1;
  }
  EXPECT_STREQ(st->GetName(), Names::AtlasCoordinates());
  vtkNew<vtkMIMeshTextureAtlas> atlas;
  atlas->SetNumberOfFaces(numBaseFaces);
  vtkIdType wrongFace = 0, outside = 0;
  const auto triangles = Triangles(mesh);
  for (size_t c = 0; c < triangles.size(); ++c)
  {
    const vtkIdType f = patch->GetValue(c);
    double t[6];
    atlas->GetFaceTriangle(f, t);
    for (vtkIdType p : triangles[c])
    {
      wrongFace += baseFace->GetValue(p) != f ? 1 : 0;
      double x[2], expected[2];
      st->GetTuple(p, x);
      atlas->MapToTextureCoordinate(f, uv->GetPointer(2 * p), expected);
      outside += std::abs(x[0] - expected[0]) > 1e-6 || std::abs(x[1] - expected[1]) > 1e-6 ||
                     Inside(t, 512 * x[0], 512 * x[1]) < -1e-3
                   ? 1
                   : 0;
    }
  }
  EXPECT_EQ(wrongFace, 0);
  EXPECT_EQ(outside, 0);
  std::vector<vtkIdType> ids(
    vertex->GetPointer(0), vertex->GetPointer(0) + vertex->GetNumberOfValues());
  std::sort(ids.begin(), ids.end());
  return static_cast<vtkIdType>(ids.size() - (std::unique(ids.begin(), ids.end()) - ids.begin()));
}

std::array<double, 3> Tuple(vtkDataArray* a, vtkIdType i)
{
  std::array<double, 3> t;
  a->GetTuple(i, t.data());
  return t;
}
}

TEST(NormalMap, ExtractedLevelsGetAtlasCoordinatesWithSeamCopiesWhoseNormalsAreWelded)
{
  Fitted& f = Quadrupeds();
  auto* hierarchy = vtkMIMeshHierarchy::SafeDownCast(f.Fit->GetOutputDataObject(0));
  vtkNew<vtkMIMeshExtractLevel> plain, atlas;
  for (vtkMIMeshExtractLevel* e : { plain.Get(), atlas.Get() })
  {
    e->SetInputConnection(f.Pipeline->GetHierarchyPort());
    e->SetLevel(3);
    e->SetTarget(1);
  }
  atlas->AtlasCoordinatesOn();
  plain->Update();
  atlas->Update();
  ASSERT_EQ(atlas->GetLastError(), "");
  vtkPolyData* p = plain->GetOutput();
  vtkPolyData* a = atlas->GetOutput();
  EXPECT_EQ(p->GetPointData()->GetTCoords(), nullptr);
  EXPECT_EQ(a->GetNumberOfPolys(), p->GetNumberOfPolys());
  // The level's own vertices first, as without the option, then one copy per vertex on a
  // base edge for its second face and per base vertex for each further face around it.
  const vtkIdType V = p->GetNumberOfPoints();
  const vtkIdType copies = ExpectAtlasCoordinates(a, hierarchy->GetNumberOfBaseFaces());
  vtkIdType expected = 0;
  for (vtkIdType v = 0; v < hierarchy->GetNumberOfVertices(); ++v)
  {
    if (hierarchy->GetVertexLevel(v) <= 3 &&
        hierarchy->GetVertexBaseKind(v) == vtkMIMeshHierarchy::ON_BASE_EDGE)
    {
      ++expected;
    }
  }
  const vtkIdType valences = 2 * 150; // each base vertex in (valence - 1) further faces: 2E - V
  expected += valences - hierarchy->GetNumberOfBaseVertices();
  EXPECT_EQ(copies, expected);
  EXPECT_EQ(a->GetNumberOfPoints(), V + copies);
  auto* vertex =
    vtkIdTypeArray::SafeDownCast(a->GetPointData()->GetAbstractArray(Names::HierarchyVertex()));
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    const vtkIdType own = i < V ? i : -1;
    double x[3], y[3];
    a->GetPoint(i, x);
    hierarchy->GetPosition(1, vertex->GetValue(i), y);
    ASSERT_EQ(vtkMath::Distance2BetweenPoints(x, y), 0.0) << i;
    if (own >= 0)
    {
      p->GetPoint(i, y);
      ASSERT_EQ(vtkMath::Distance2BetweenPoints(x, y), 0.0) << i;
    }
  }

  // The blend's normals: every copy of a vertex gets the normal the vertex has without the
  // seams (the sum over all its faces), so the shading is continuous across them.
  vtkNew<vtkMIMeshBlend> blendPlain, blendAtlas;
  blendPlain->SetInputConnection(plain->GetOutputPort());
  blendAtlas->SetInputConnection(atlas->GetOutputPort());
  const double w[3] = { 0.2, 0.5, 0.3 };
  blendPlain->SetWeights(3, w);
  blendAtlas->SetWeights(3, w);
  blendPlain->Update();
  blendAtlas->Update();
  vtkDataArray* np = blendPlain->GetOutput()->GetPointData()->GetNormals();
  vtkDataArray* na = blendAtlas->GetOutput()->GetPointData()->GetNormals();
  auto* plainVertex =
    vtkIdTypeArray::SafeDownCast(p->GetPointData()->GetAbstractArray(Names::HierarchyVertex()));
  std::vector<vtkIdType> index(hierarchy->GetNumberOfVertices(), -1);
  for (vtkIdType i = 0; i < V; ++i)
  {
    index[plainVertex->GetValue(i)] = i;
  }
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    const auto n1 = Tuple(na, i), n0 = Tuple(np, index[vertex->GetValue(i)]);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(n1.data(), n0.data())));
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(NormalMap, AdaptiveLeavesGetAtlasCoordinatesToo)
{
  Fitted f;
  f.Pipeline = vtkSmartPointer<vtkMIMeshPipeline>::New();
  f.Pipeline->SetBaseFileName(HandTripleBaseFile());
  f.Fit = f.Pipeline->GetFit();
  f.Fit->SetLevel(1);
  f.Fit->LocalFittingOn();
  f.Fit->SetEpsilon(0.01);
  f.Fit->SetMaximumLevel(4);
  ASSERT_TRUE(f.Pipeline->UpdateFit()) << f.Pipeline->GetLastError();
  vtkNew<vtkMIMeshExtractLevel> leaves;
  leaves->SetInputConnection(f.Pipeline->GetHierarchyPort());
  leaves->LeavesOn();
  leaves->AtlasCoordinatesOn();
  leaves->Update();
  ASSERT_EQ(leaves->GetLastError(), "");
  EXPECT_GT(leaves->GetNumberOfClosureFaces(), 0);
  EXPECT_GT(ExpectAtlasCoordinates(leaves->GetOutput(), 4), 0);
  // A size the atlas refuses is refused.
  leaves->SetAtlasSize(32);
  MessageCollector messages(leaves);
  leaves->Update();
  EXPECT_EQ(leaves->GetLastError(),
    "a normal map of 32 x 32 texels is refused: the size must be from 64 to 16384");
  EXPECT_EQ(messages.Errors.size(), 1u);
}

TEST(NormalMap, AMIMeshFileBakesTheSameMapsAsTheBuildThroughThePipeline)
{
  Fitted& f = Quadrupeds();
  const std::string file = ScratchDirectory() + "/quadrupeds.mimesh";
  vtkNew<vtkMIMeshHierarchyWriter> writer;
  writer->SetInputConnection(f.Pipeline->GetHierarchyPort());
  writer->SetFileName(file.c_str());
  ASSERT_EQ(writer->Write(), 1);
  vtkNew<vtkMIMeshPipeline> fromFile;
  fromFile->SetMIMeshFileName(file);
  ASSERT_TRUE(fromFile->BuildInputsFromMIMesh()) << fromFile->GetLastError();
  ASSERT_EQ(fromFile->GetNumberOfInputs(), 3);
  const int k = 2;
  fromFile->GetNormalMapBake(k)->SetSize(256);
  f.Pipeline->GetNormalMapBake(k)->SetSize(256);
  ASSERT_TRUE(fromFile->UpdateNormalMap(k)) << fromFile->GetLastError();
  ASSERT_TRUE(f.Pipeline->UpdateNormalMap(k)) << f.Pipeline->GetLastError();
  auto* a = vtkUnsignedCharArray::SafeDownCast(
    fromFile->GetNormalMapBake(k)->GetOutput()->GetPointData()->GetScalars());
  auto* b = vtkUnsignedCharArray::SafeDownCast(
    f.Pipeline->GetNormalMapBake(k)->GetOutput()->GetPointData()->GetScalars());
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->GetNumberOfValues(), 3 * 256 * 256);
  ASSERT_EQ(b->GetNumberOfValues(), a->GetNumberOfValues());
  EXPECT_TRUE(
    std::equal(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues(), b->GetPointer(0)));
}

// The bake gives the same map on one thread as on many: where a point the cut made is on an
// edge or at a vertex of S^k, as close to several of its triangles, the normal there does not
// depend on the order the threads leave things in.
TEST(NormalMap, TheBakeGivesTheSameMapOnOneThreadAsOnMany)
{
  if (vtkSMPTools::GetEstimatedNumberOfThreads() < 2)
  {
    GTEST_SKIP() << "one thread only: nothing to compare one thread with";
  }
  Fitted& f = Quadrupeds();
  const int k = 2;
  auto bake = [&]()
  {
    vtkNew<vtkMIMeshNormalMapBake> b;
    b->SetMIMeshConnection(f.Pipeline->GetHierarchyPort());
    b->SetParameterizationConnection(f.Pipeline->GetOutputPort(k));
    b->SetInputMeshConnection(f.Pipeline->GetInputReader(k)->GetOutputPort());
    b->SetInput(k);
    b->SetSize(256);
    b->Update();
    EXPECT_EQ(b->GetLastError(), "");
    vtkSmartPointer<vtkDataArray> rgb = b->GetOutput()->GetPointData()->GetScalars();
    return rgb;
  };
  const vtkSmartPointer<vtkDataArray> many = bake();
  vtkSmartPointer<vtkDataArray> one;
  vtkSMPTools::LocalScope(
    vtkSMPTools::Config{ std::string("Sequential") }, [&]() { one = bake(); });
  auto* a = vtkUnsignedCharArray::SafeDownCast(many);
  auto* b = vtkUnsignedCharArray::SafeDownCast(one);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->GetNumberOfValues(), 3 * 256 * 256);
  ASSERT_EQ(b->GetNumberOfValues(), a->GetNumberOfValues());
  vtkIdType differ = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    differ += a->GetValue(i) != b->GetValue(i) ? 1 : 0;
  }
  EXPECT_EQ(differ, 0);
}

// Beyond the paper: a tangent-space map relative to level L (Space TANGENT), decoded with that
// level's interpolated frames as a glTF viewer decodes it (n = x T + y B + z N, B = N x T),
// gives back the object-space map's normals: at the centroid of every triangle of the level,
// both maps looked up bilinearly, the median angle under 1 degree and the 90th percentile
// under 3 (the two lookups mix four texels whose frames differ a little).
TEST(NormalMap, TangentSpaceMapDecodedWithTheLevelsFramesIsTheObjectSpaceMap)
{
  Fitted& f = Quadrupeds();
  const int k = 1, L = 2;
  vtkNew<vtkMIMeshNormalMapBake> object, tangent;
  for (vtkMIMeshNormalMapBake* bake : { object.Get(), tangent.Get() })
  {
    bake->SetMIMeshConnection(f.Pipeline->GetHierarchyPort());
    bake->SetParameterizationConnection(f.Pipeline->GetOutputPort(k));
    bake->SetInputMeshConnection(f.Pipeline->GetInputReader(k)->GetOutputPort());
    bake->SetInput(k);
  }
  tangent->SetSpaceToTangent();
  tangent->SetLevel(L);
  object->Update();
  tangent->Update();
  ASSERT_EQ(tangent->GetLastError(), "");
  EXPECT_EQ(object->GetTangentLevel(), nullptr);
  vtkPolyData* level = tangent->GetTangentLevel();
  ASSERT_NE(level, nullptr);
  auto* layer = vtkIntArray::SafeDownCast(
    tangent->GetOutput()->GetFieldData()->GetArray(Names::TangentSpaceLevel()));
  ASSERT_TRUE(layer);
  EXPECT_EQ(layer->GetValue(0), L);
  EXPECT_EQ(level->GetNumberOfPolys(), 100 * (1 << (2 * L)));
  EXPECT_LT(tangent->GetUncoveredFraction(), 1e-3);
  vtkDataArray* st = level->GetPointData()->GetTCoords();
  vtkDataArray* normals = level->GetPointData()->GetNormals();
  vtkDataArray* tangents = level->GetPointData()->GetTangents();
  ASSERT_TRUE(st && normals && tangents);
  std::vector<double> angles, up;
  for (const auto& t : Triangles(level))
  {
    double x = 0.0, y = 0.0, N[3] = { 0.0, 0.0, 0.0 }, T[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType p : t)
    {
      x += 512.0 * st->GetComponent(p, 0) / 3.0;
      y += 512.0 * st->GetComponent(p, 1) / 3.0;
      for (int c = 0; c < 3; ++c)
      {
        N[c] += normals->GetComponent(p, c);
        T[c] += tangents->GetComponent(p, c);
      }
    }
    vtkMath::Normalize(N);
    const double d = vtkMath::Dot(T, N);
    for (int c = 0; c < 3; ++c)
    {
      T[c] -= d * N[c];
    }
    vtkMath::Normalize(T);
    double B[3];
    vtkMath::Cross(N, T, B);
    const auto expected = Sample(object->GetOutput(), x, y);
    const auto m = Sample(tangent->GetOutput(), x, y);
    double n[3];
    for (int c = 0; c < 3; ++c)
    {
      n[c] = m[0] * T[c] + m[1] * B[c] + m[2] * N[c];
    }
    vtkMath::Normalize(n);
    angles.push_back(
      vtkMath::DegreesFromRadians(std::acos(std::min(1.0, vtkMath::Dot(expected.data(), n)))));
    up.push_back(m[2]);
  }
  RecordProperty("median_degrees", std::to_string(Quantile(angles, 0.5)));
  RecordProperty("p90_degrees", std::to_string(Quantile(angles, 0.9)));
  std::printf("tangent-space map decoded against the object-space map at %zu centroids of M%d: "
              "median %.3f, 90th percentile %.3f, max %.3f degrees\n",
    angles.size(), L, Quantile(angles, 0.5), Quantile(angles, 0.9), Quantile(angles, 1.0));
  EXPECT_LT(Quantile(angles, 0.5), 1.0);
  EXPECT_LT(Quantile(angles, 0.9), 3.0);
  // Mostly the level's own normal: a bluish map, as tangent-space maps are.
  EXPECT_GT(Quantile(up, 0.5), 0.95);

  // A level the MIMesh does not have is refused, once.
  MessageCollector messages(tangent);
  tangent->SetLevel(9);
  tangent->Update();
  EXPECT_EQ(messages.Errors.size(), 1u);
  EXPECT_EQ(tangent->GetLastError(),
    "level 9 was not built: the MIMesh has levels 0..3 (for a tangent-space map)");
  EXPECT_EQ(tangent->GetOutput()->GetNumberOfPoints(), 0);
}
