// The local subdivision fitting (paper section 3.3, eq. (3), (4), Fig. 6): the red-green
// closure on hand-made hierarchies with exact counts, and the local fit on the real meshes
// (conforming output, every leaf within epsilon or at the maximum level), and its refusals.
#include "TestSupport.h"

#include "vtkCellArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshHierarchyWriter.h"
#include "vtkMIMeshLocalFit.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshSurfaceDistance.h"
#include "vtkMIMeshSurfaceWalk.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

using mimesh_test::MessageCollector;
using mimesh_test::OctahedronMesh;

namespace
{
// Conforming and oriented: every directed edge once, with its reverse once; no T-vertex (a
// vertex inside another triangle's edge cannot happen then on a closed surface). Returns the
// first defect, or empty.
std::string Conforming(const std::vector<std::array<vtkIdType, 3>>& triangles)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  for (const auto& t : triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (t[i] == t[(i + 1) % 3])
      {
        return "a degenerate triangle";
      }
      if (++directed[{ t[i], t[(i + 1) % 3] }] > 1)
      {
        return "edge " + std::to_string(t[i]) + "-" + std::to_string(t[(i + 1) % 3]) +
               " run twice the same way";
      }
    }
  }
  for (const auto& [edge, count] : directed)
  {
    if (!directed.count({ edge.second, edge.first }))
    {
      return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
             " in one triangle only (a T-vertex or a hole)";
    }
  }
  return {};
}

// Restricted (vtkMIMeshHierarchy::Restrict): every leaf has at most one T-vertex and no
// neighbour two levels finer.
void ExpectRestricted(vtkMIMeshHierarchy* h)
{
  for (vtkIdType f = 0; f < h->GetNumberOfFaces(); ++f)
  {
    if (h->GetFaceNumberOfChildren(f) == 0)
    {
      vtkIdType m[3];
      bool gap = true;
      EXPECT_LE(h->GetFaceTVertices(f, h->GetMaxLevel(), m, &gap), 1) << "leaf " << f;
      EXPECT_FALSE(gap) << "leaf " << f;
    }
  }
}

std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* mesh);

// Every level 0..deepest of the pipeline's MIMesh extracts conforming (leaves off after).
void ExpectEveryLevelConforming(vtkMIMeshPipeline* pipeline, int deepest)
{
  pipeline->GetExtract()->LeavesOff();
  for (int level = 0; level <= deepest; ++level)
  {
    pipeline->GetExtract()->SetLevel(level);
    ASSERT_TRUE(pipeline->UpdateExtract()) << pipeline->GetLastError();
    EXPECT_EQ(Conforming(Triangles(pipeline->GetExtract()->GetOutput())), "") << "level " << level;
  }
}

std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* mesh)
{
  std::vector<std::array<vtkIdType, 3>> out;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    out.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2) });
  }
  return out;
}
}

// Fig. 6: one face split makes one T-vertex in each of its three neighbours, which the
// closure bisects: 7 + 4 leaves, 3 of them bisected, 14 triangles.
TEST(LocalFit, ClosureBisectsTheNeighboursOfOneSplitFace)
{
  vtkNew<vtkMIMeshHierarchy> h;
  ASSERT_TRUE(h->InitializeBase(OctahedronMesh(), 1));
  std::vector<std::array<vtkIdType, 3>> triangles;
  std::vector<vtkIdType> faceOf;
  EXPECT_EQ(h->GetConformingFaces(0, triangles, faceOf), 0);
  EXPECT_EQ(triangles.size(), 8u);
  ASSERT_EQ(h->Subdivide(0), 8);
  EXPECT_TRUE(h->Restrict().empty()) << "one T-vertex per neighbour needs no split";
  EXPECT_EQ(h->GetConformingFaces(1, triangles, faceOf), 3);
  EXPECT_EQ(triangles.size(), 14u);
  EXPECT_EQ(Conforming(triangles), "");
  // The cut at level 0 is the base mesh, with nothing bisected.
  EXPECT_EQ(h->GetConformingFaces(0, triangles, faceOf), 0);
  EXPECT_EQ(triangles.size(), 8u);
  EXPECT_EQ(Conforming(triangles), "");
}

// Two T-vertices in a face: it is split 4-to-1 (green) instead, and so on (the closure
// propagates); and a corner child split next to an unsplit face (a neighbour two levels
// finer) makes the closure split that face.
TEST(LocalFit, ClosureSplitsFacesWithTwoTVerticesOrAGap)
{
  vtkNew<vtkMIMeshHierarchy> h;
  ASSERT_TRUE(h->InitializeBase(OctahedronMesh(), 1));
  // Face 0 split, and a face two steps away across n0 (face 0's neighbour across its edge
  // 0): n0 then has two T-vertices.
  vtkMIMeshBaseTopology* base = h->GetBaseTopology();
  const auto neighbour = [&](vtkIdType f, int i)
  {
    const vtkIdType e = base->FaceEdges(f)[i];
    const auto [a, b] = base->EdgeFaces(e);
    return a == f ? b : a;
  };
  const vtkIdType n0 = neighbour(0, 0);
  // Another neighbour of n0 than face 0.
  vtkIdType other = -1;
  for (int i = 0; i < 3; ++i)
  {
    other = neighbour(n0, i) != 0 ? neighbour(n0, i) : other;
  }
  const vtkIdType twoT = n0;
  h->Subdivide(0);
  h->Subdivide(other);
  const std::vector<vtkIdType> closure = h->Restrict();
  ASSERT_FALSE(closure.empty());
  EXPECT_EQ(std::count(closure.begin(), closure.end(), twoT), 1)
    << "a face between two split faces";
  std::vector<std::array<vtkIdType, 3>> triangles;
  std::vector<vtkIdType> faceOf;
  h->GetConformingFaces(h->GetMaxLevel(), triangles, faceOf);
  EXPECT_EQ(Conforming(triangles), "");
  ExpectRestricted(h);

  // A corner child of face 0 split: its two outer edges lie on face 0's edges, whose
  // neighbours (level 0) then have a neighbour two levels finer.
  vtkNew<vtkMIMeshHierarchy> g;
  ASSERT_TRUE(g->InitializeBase(OctahedronMesh(), 1));
  const vtkIdType first = g->Subdivide(0);
  g->Subdivide(first); // child 0, at corner 0
  const std::vector<vtkIdType> gapSplits = g->Restrict();
  const std::set<vtkIdType> split(gapSplits.begin(), gapSplits.end());
  EXPECT_TRUE(split.count(neighbour(0, 0)));
  EXPECT_TRUE(split.count(neighbour(0, 2)));
  g->GetConformingFaces(g->GetMaxLevel(), triangles, faceOf);
  EXPECT_EQ(Conforming(triangles), "");
  // Every cut of a restricted hierarchy is conforming.
  for (int level = 0; level <= g->GetMaxLevel(); ++level)
  {
    g->GetConformingFaces(level, triangles, faceOf);
    EXPECT_EQ(Conforming(triangles), "") << "level " << level;
  }
}

TEST(LocalFit, PointTriangleDistanceInEveryVoronoiRegion)
{
  const double a[3] = { 0, 0, 0 }, b[3] = { 2, 0, 0 }, c[3] = { 0, 2, 0 };
  auto d = [&](double x, double y, double z)
  {
    const double p[3] = { x, y, z };
    return vtkMIMeshLocalFit::PointTriangleDistance(p, a, b, c);
  };
  EXPECT_DOUBLE_EQ(d(0.5, 0.5, 3), 3.0);               // inside
  EXPECT_DOUBLE_EQ(d(-1, -1, 0), std::sqrt(2.0));      // corner a
  EXPECT_DOUBLE_EQ(d(3, 0, 0), 1.0);                   // corner b
  EXPECT_DOUBLE_EQ(d(0, 3, 4), std::sqrt(1.0 + 16.0)); // corner c
  EXPECT_DOUBLE_EQ(d(1, -2, 0), 2.0);                  // edge ab
  EXPECT_DOUBLE_EQ(d(-2, 1, 0), 2.0);                  // edge ac
  EXPECT_DOUBLE_EQ(d(2, 2, 0), std::sqrt(2.0));        // edge bc
}

namespace
{
// The base meshes of every real input set in the repository.
std::vector<std::string> RealInputSets()
{
  const std::string data = std::string(MIMESH_MESH_DIR) + "/../";
  return { data + "quadrupeds.json", data + "cactus_scaled.base.json", data + "hand_bent.base.json",
    data + "homer_twisted.base.json" };
}

// A pipeline of `file` set to fit locally from M^0 at epsilon 0.01, to level 5 at most.
vtkSmartPointer<vtkMIMeshPipeline> LocalFitAtOnePercent(const std::string& file)
{
  auto pipeline = vtkSmartPointer<vtkMIMeshPipeline>::New();
  pipeline->SetBaseFileName(file);
  vtkMIMeshFit* fit = pipeline->GetFit();
  fit->SetLevel(0);
  fit->LocalFittingOn();
  fit->SetEpsilon(0.01);
  fit->SetMaximumLevel(5);
  return pipeline;
}
} // namespace

// The local fit on every real input set: the leaves' extraction is conforming, every leaf
// below the maximum level has E(f) <= epsilon, and the refined mesh has fewer faces than the
// uniform level as deep as its deepest leaf.
TEST(LocalFit, EveryLeafWithinEpsilonAndTheOutputConformingOnTheRealMeshes)
{
  for (const std::string& file : RealInputSets())
  {
    SCOPED_TRACE(file);
    const vtkSmartPointer<vtkMIMeshPipeline> pipeline = LocalFitAtOnePercent(file);
    vtkMIMeshFit* fit = pipeline->GetFit();
    pipeline->GetExtract()->LeavesOn();
    ASSERT_TRUE(pipeline->UpdateExtract()) << pipeline->GetLastError();
    vtkMIMeshHierarchy* h = fit->GetOutput();
    EXPECT_GT(fit->GetNumberOfErrorSplits(), 0);
    for (vtkIdType f = 0; f < h->GetNumberOfFaces(); ++f)
    {
      if (h->GetFaceNumberOfChildren(f) == 0 && h->GetFaceLevel(f) < fit->GetMaximumLevel())
      {
        EXPECT_LE(fit->GetFaceError(f), fit->GetEpsilon()) << "leaf " << f;
      }
      double worst = 0.0;
      for (int k = 0; k < h->GetNumberOfInputs(); ++k)
      {
        worst = std::max(worst, fit->GetFaceInputError(f, k));
      }
      if (!std::isnan(fit->GetFaceError(f)))
      {
        EXPECT_EQ(worst, fit->GetFaceError(f)) << "eq. (4) is the maximum over the inputs";
      }
    }
    // The per-input report: quantiles in order, and the splits one input asked for alone are
    // some of the splits.
    vtkIdType alone = 0;
    for (int k = 0; k < h->GetNumberOfInputs(); ++k)
    {
      EXPECT_LE(fit->GetLeafInputErrorQuantile(k, 0.0), fit->GetLeafInputErrorQuantile(k, 0.5));
      EXPECT_LE(fit->GetLeafInputErrorQuantile(k, 0.5), fit->GetLeafInputErrorQuantile(k, 0.9));
      EXPECT_LE(fit->GetLeafInputErrorQuantile(k, 0.9), fit->GetLeafInputErrorQuantile(k, 1.0));
      alone += fit->GetNumberOfSplitsAskedByInputAlone(k);
    }
    EXPECT_LE(alone, fit->GetNumberOfErrorSplits());
    vtkPolyData* leaves = pipeline->GetExtract()->GetOutput();
    EXPECT_EQ(Conforming(Triangles(leaves)), "");
    const vtkIdType uniform = h->GetNumberOfBaseFaces() * (vtkIdType(1) << (2 * h->GetMaxLevel()));
    EXPECT_LT(leaves->GetNumberOfCells(), uniform);
    // Every cut is conforming too.
    ExpectEveryLevelConforming(pipeline, h->GetMaxLevel());
  }
}

// The two-sided error (vtkMIMeshFit::TwoSidedError) on every real input set: every leaf below
// the maximum level has its edge midpoints and centroid on every input within epsilon of that
// input (measured here with a locator of the input as read), and it splits at least the faces
// eq. (3) alone splits (its error is at least eq. (3)'s on every face).
TEST(LocalFit, TwoSidedErrorKeepsEveryLeafsMidpointsWithinEpsilonOfEveryInput)
{
  for (const std::string& file : RealInputSets())
  {
    SCOPED_TRACE(file);
    const vtkSmartPointer<vtkMIMeshPipeline> pipeline = LocalFitAtOnePercent(file);
    vtkMIMeshFit* fit = pipeline->GetFit();
    ASSERT_TRUE(pipeline->UpdateFit()) << pipeline->GetLastError();
    const vtkIdType oneSided = fit->GetNumberOfErrorSplits();
    fit->TwoSidedErrorOn();
    ASSERT_TRUE(pipeline->UpdateFit()) << pipeline->GetLastError();
    EXPECT_GE(fit->GetNumberOfErrorSplits(), oneSided);
    vtkMIMeshHierarchy* h = fit->GetOutput();
    for (int k = 0; k < h->GetNumberOfInputs(); ++k)
    {
      vtkPolyData* input = pipeline->GetInputReader(k)->GetOutput();
      vtkNew<vtkStaticCellLocator> locator;
      locator->SetDataSet(input);
      locator->BuildLocator();
      vtkNew<vtkGenericCell> cell;
      const double bound = fit->GetEpsilon() * input->GetLength() * (1.0 + 1e-9);
      vtkIdType over = 0;
      for (vtkIdType f = 0; f < h->GetNumberOfFaces(); ++f)
      {
        if (h->GetFaceNumberOfChildren(f) != 0 || h->GetFaceLevel(f) >= fit->GetMaximumLevel())
        {
          continue;
        }
        vtkIdType v[3];
        h->GetFaceVertices(f, v);
        double p[3][3];
        for (int i = 0; i < 3; ++i)
        {
          h->GetPosition(k, v[i], p[i]);
        }
        for (int j = 0; j < 4; ++j)
        {
          double q[3], closest[3], d2;
          for (int d = 0; d < 3; ++d)
          {
            q[d] = j < 3 ? 0.5 * (p[j][d] + p[(j + 1) % 3][d]) : (p[0][d] + p[1][d] + p[2][d]) / 3;
          }
          vtkIdType id;
          int sub;
          locator->FindClosestPoint(q, closest, cell, id, sub, d2);
          over += std::sqrt(d2) > bound ? 1 : 0;
        }
      }
      EXPECT_EQ(over, 0) << "input " << k << ": points farther than epsilon";
    }
  }
}

// The two-sided error's closest points (a grid of the triangles) against every triangle, on a
// real input, a flat square (one cube thick), one triangle and a degenerate one, at points
// inside, on and around each: the same distances.
TEST(LocalFit, TheTwoSidedErrorsGridFindsTheClosestTriangle)
{
  std::vector<vtkSmartPointer<vtkPolyData>> surfaces;
  vtkNew<vtkMIMeshReader> cow;
  cow->SetFileName((std::string(MIMESH_MESH_DIR) + "/cow.off").c_str());
  cow->Update();
  ASSERT_GT(cow->GetOutput()->GetNumberOfCells(), 1000);
  surfaces.push_back(cow->GetOutput());
  auto make =
    [](const std::vector<std::array<double, 3>>& p, const std::vector<std::array<vtkIdType, 3>>& t)
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    for (const auto& x : p)
    {
      points->InsertNextPoint(x.data());
    }
    vtkNew<vtkCellArray> polys;
    for (const auto& c : t)
    {
      polys->InsertNextCell({ c[0], c[1], c[2] });
    }
    mesh->SetPoints(points);
    mesh->SetPolys(polys);
    return mesh;
  };
  surfaces.push_back(
    make({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 }, { 0, 2, 3 } }));
  surfaces.push_back(make({ { 0, 0, 0 }, { 2, 0, 1 }, { 0, 3, 0 } }, { { 0, 1, 2 } }));
  surfaces.push_back(make({ { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2, 2 } }, { { 0, 1, 2 } }));
  for (const auto& surface : surfaces)
  {
    double b[6];
    surface->GetBounds(b);
    std::vector<std::array<double, 3>> points;
    unsigned state = 12345u;
    auto uniform = [&state]()
    {
      state = state * 1664525u + 1013904223u;
      return static_cast<double>(state >> 8) / static_cast<double>(1u << 24);
    };
    for (int i = 0; i < 2000; ++i)
    {
      std::array<double, 3> p;
      for (int d = 0; d < 3; ++d)
      {
        const double margin = 0.2 * (b[2 * d + 1] - b[2 * d]) + 0.1;
        p[d] = b[2 * d] - margin + (b[2 * d + 1] - b[2 * d] + 2 * margin) * uniform();
      }
      points.push_back(p);
    }
    for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
    {
      std::array<double, 3> p;
      surface->GetPoint(v, p.data());
      points.push_back(p);
    }
    const std::vector<double> found = vtkMIMeshLocalFit::SquaredDistancesToSurface(surface, points);
    ASSERT_EQ(found.size(), points.size());
    vtkIdType wrong = 0;
    for (size_t i = 0; i < points.size(); ++i)
    {
      double best = std::numeric_limits<double>::infinity();
      for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
      {
        vtkIdType n;
        const vtkIdType* ids;
        surface->GetPolys()->GetCellAtId(c, n, ids);
        std::array<double, 3> q[3];
        for (int j = 0; j < 3; ++j)
        {
          surface->GetPoint(ids[j], q[j].data());
        }
        best = std::min(best, vtkMIMeshSurfaceWalk::SquaredDistance(points[i], q[0], q[1], q[2]));
      }
      wrong += found[i] == best ? 0 : 1;
    }
    EXPECT_EQ(wrong, 0) << surface->GetNumberOfCells() << " triangles";
  }
}

TEST(LocalFit, RefusesAnEpsilonThatIsNoPositiveNumberAndAMaximumLevelUnderTheUniformOne)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(std::string(MIMESH_MESH_DIR) + "/../cactus_scaled.base.json");
  ASSERT_TRUE(pipeline->Update()) << pipeline->GetLastError();
  vtkMIMeshFit* fit = pipeline->GetFit();
  fit->LocalFittingOn();
  for (double epsilon : { 0.0, -0.01, std::nan("") })
  {
    fit->SetEpsilon(epsilon);
    MessageCollector messages(fit);
    EXPECT_FALSE(pipeline->UpdateFit());
    ASSERT_EQ(messages.Errors.size(), 1u);
    EXPECT_NE(messages.Errors[0].find("the local fitting's epsilon is "), std::string::npos);
    EXPECT_NE(messages.Errors[0].find(": it must be a number greater than 0"), std::string::npos);
    EXPECT_EQ(fit->GetOutput()->GetNumberOfFaces(), 0);
  }
  fit->SetEpsilon(0.01);
  fit->SetLevel(3);
  fit->SetMaximumLevel(2);
  MessageCollector messages(fit);
  EXPECT_FALSE(pipeline->UpdateFit());
  EXPECT_EQ(messages.Errors,
    std::vector<std::string>{
      "the local fitting's maximum level 2 is under the uniform level 3 it starts from" });
}

// The file keeps the splits (faces stay implicit, the closure is made again when a level is
// extracted): an adaptive MIMesh read back has the same faces, vertices and positions, and
// its leaves extract to the same mesh.
TEST(LocalFit, AnAdaptiveMIMeshFileReadsBackTheSameLeaves)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(std::string(MIMESH_MESH_DIR) + "/../cactus_scaled.base.json");
  vtkMIMeshFit* fit = pipeline->GetFit();
  fit->SetLevel(1);
  fit->LocalFittingOn();
  fit->SetEpsilon(0.005);
  pipeline->GetExtract()->LeavesOn();
  ASSERT_TRUE(pipeline->UpdateExtract()) << pipeline->GetLastError();
  vtkMIMeshHierarchy* built = fit->GetOutput();
  ASSERT_GT(built->GetMaxLevel(), built->GetCompleteLevel()) << "leaves at several levels";
  const std::string file = mimesh_test::ScratchDirectory() + "/adaptive.mimesh";
  vtkNew<vtkMIMeshHierarchyWriter> writer;
  writer->SetInputConnection(fit->GetOutputPort());
  writer->SetFileName(file.c_str());
  writer->DoublePrecisionOn();
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();

  vtkNew<vtkMIMeshPipeline> again;
  again->SetMIMeshFileName(file);
  again->GetExtract()->LeavesOn();
  ASSERT_TRUE(again->UpdateExtract()) << again->GetLastError();
  vtkMIMeshHierarchy* read = again->GetMIMeshReader()->GetOutput();
  ASSERT_EQ(read->GetNumberOfFaces(), built->GetNumberOfFaces());
  ASSERT_EQ(read->GetNumberOfVertices(), built->GetNumberOfVertices());
  for (vtkIdType f = 0; f < built->GetNumberOfFaces(); ++f)
  {
    vtkIdType a[3], b[3];
    built->GetFaceVertices(f, a);
    read->GetFaceVertices(f, b);
    ASSERT_TRUE(std::equal(a, a + 3, b)) << "face " << f;
  }
  for (int k = 0; k < built->GetNumberOfInputs(); ++k)
  {
    for (vtkIdType v = 0; v < built->GetNumberOfVertices(); ++v)
    {
      double p[3], q[3];
      built->GetPosition(k, v, p);
      read->GetPosition(k, v, q);
      ASSERT_TRUE(std::equal(p, p + 3, q)) << "vertex " << v << " on input " << k;
    }
  }
  EXPECT_EQ(
    Triangles(again->GetExtract()->GetOutput()), Triangles(pipeline->GetExtract()->GetOutput()));
  EXPECT_EQ(again->GetExtract()->GetNumberOfClosureFaces(),
    pipeline->GetExtract()->GetNumberOfClosureFaces());
}

// The target of the local fitting (issue 12), a known gap: at some epsilon, on every
// quadruped, the leaves' RMS is at most M^4's and their max at most 0.5% of the diagonal,
// with at most 40% of M^4's faces (the paper: 36.5%). Today the RMS of M^4 needs about 94%
// of its faces (mimesh_benchmark_local_fit), the thin parts' parameterization being the limit.
TEST(LocalFit, DISABLED_SomeEpsilonReachesTheErrorOfM4WithFortyPercentOfItsFaces)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json");
  ASSERT_TRUE(pipeline->Update()) << pipeline->GetLastError();
  const int K = pipeline->GetNumberOfInputs();
  auto measure = [&](int k)
  {
    pipeline->GetExtract()->SetTarget(k);
    EXPECT_TRUE(pipeline->UpdateExtract()) << pipeline->GetLastError();
    vtkNew<vtkMIMeshSurfaceDistance> d;
    d->SetApproximationData(pipeline->GetExtract()->GetOutput());
    d->SetReferenceConnection(pipeline->GetInputReader(k)->GetOutputPort());
    d->Update();
    return std::make_pair(d->GetRMSPercent(), d->GetMaxPercent());
  };
  pipeline->GetFit()->SetLevel(4);
  pipeline->GetExtract()->SetLevel(4);
  std::vector<double> uniformRMS;
  for (int k = 0; k < K; ++k)
  {
    uniformRMS.push_back(measure(k).first);
  }
  const vtkIdType uniformFaces = pipeline->GetExtract()->GetOutput()->GetNumberOfCells();
  bool reached = false;
  for (double epsilon : { 0.01, 0.007, 0.005, 0.004, 0.003, 0.002 })
  {
    pipeline->GetFit()->SetLevel(0);
    pipeline->GetFit()->LocalFittingOn();
    pipeline->GetFit()->SetEpsilon(epsilon);
    pipeline->GetExtract()->LeavesOn();
    bool all = true;
    for (int k = 0; k < K && all; ++k)
    {
      const auto [rms, max] = measure(k);
      all = rms <= uniformRMS[k] && max <= 0.5 &&
            pipeline->GetExtract()->GetOutput()->GetNumberOfCells() <= 0.4 * uniformFaces;
    }
    reached = reached || all;
  }
  EXPECT_TRUE(reached);
}

// The face budget: the worst leaf first, one split at a time with its closure, until the
// conforming mesh has the faces asked for; the hierarchy stays restricted and every cut
// conforming; a budget under the base mesh's face count is refused.
TEST(LocalFit, AFaceBudgetGivesAConformingMeshOfAtLeastThatManyFaces)
{
  const std::string data = std::string(MIMESH_MESH_DIR) + "/../";
  for (const std::string& file : { data + "quadrupeds.json", data + "cactus_scaled.base.json" })
  {
    SCOPED_TRACE(file);
    for (vtkIdType budget : { 1600, 6400 })
    {
      vtkNew<vtkMIMeshPipeline> pipeline;
      pipeline->SetBaseFileName(file);
      vtkMIMeshFit* fit = pipeline->GetFit();
      fit->SetLevel(0);
      fit->LocalFittingOn();
      fit->SetEpsilon(1e-12);
      fit->SetMaximumNumberOfFaces(budget);
      pipeline->GetExtract()->LeavesOn();
      ASSERT_TRUE(pipeline->UpdateExtract()) << pipeline->GetLastError();
      vtkPolyData* leaves = pipeline->GetExtract()->GetOutput();
      EXPECT_GE(leaves->GetNumberOfCells(), budget);
      EXPECT_EQ(Conforming(Triangles(leaves)), "");
      vtkMIMeshHierarchy* h = fit->GetOutput();
      ExpectRestricted(h);
      ExpectEveryLevelConforming(pipeline, h->GetMaxLevel());
    }
  }
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(data + "cactus_scaled.base.json");
  pipeline->GetFit()->LocalFittingOn();
  pipeline->GetFit()->SetLevel(0);
  pipeline->GetFit()->SetMaximumNumberOfFaces(10);
  MessageCollector messages(pipeline->GetFit());
  EXPECT_FALSE(pipeline->UpdateFit());
  EXPECT_EQ(
    messages.Errors, std::vector<std::string>{
                       "the local fitting's face budget 10 is under the base mesh's 84 faces" });
}

namespace
{
// The smallest angle of triangle (a, b, c), in degrees.
double MinAngleDegrees(const double a[3], const double b[3], const double c[3])
{
  const double* p[3] = { a, b, c };
  double smallest = 180.0;
  for (int i = 0; i < 3; ++i)
  {
    const double* o = p[i];
    const double* u = p[(i + 1) % 3];
    const double* v = p[(i + 2) % 3];
    double du[3], dv[3];
    for (int j = 0; j < 3; ++j)
    {
      du[j] = u[j] - o[j];
      dv[j] = v[j] - o[j];
    }
    const double dot = du[0] * dv[0] + du[1] * dv[1] + du[2] * dv[2];
    double cross[3] = { du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2],
      du[0] * dv[1] - du[1] * dv[0] };
    const double sine = std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
    smallest = std::min(smallest, std::atan2(sine, dot) * 180.0 / M_PI);
  }
  return smallest;
}
}

// With vtkMIMeshFit::MinimumClosureAngle 10 degrees the closure never makes a sliver of its
// own: on every input, a bisected face's halves have an angle under 10 degrees only where the
// face itself has one; in every cut of the tree, by epsilon and by face budget. By default
// (0) the closure is the paper's: no angle splits.
TEST(LocalFit, NoClosureTriangleHasAnAngleUnderTenDegreesItsFaceHasNot)
{
  const std::string data = std::string(MIMESH_MESH_DIR) + "/../";
  for (const std::string& file : { data + "quadrupeds.json", data + "cactus_scaled.base.json",
         data + "hand_bent.base.json", data + "homer_twisted.base.json" })
  {
    for (const vtkIdType budget : { 0, 1600 })
    {
      SCOPED_TRACE(file + (budget ? ", face budget" : ", epsilon"));
      vtkNew<vtkMIMeshPipeline> pipeline;
      pipeline->SetBaseFileName(file);
      vtkMIMeshFit* fit = pipeline->GetFit();
      fit->SetLevel(0);
      fit->LocalFittingOn();
      fit->SetEpsilon(budget ? 1e-12 : 0.01);
      fit->SetMaximumNumberOfFaces(budget);
      ASSERT_TRUE(pipeline->UpdateFit()) << pipeline->GetLastError();
      EXPECT_EQ(fit->GetNumberOfAngleSplits(), 0);
      fit->SetMinimumClosureAngle(10.0);
      ASSERT_TRUE(pipeline->UpdateFit()) << pipeline->GetLastError();
      vtkMIMeshHierarchy* h = fit->GetOutput();
      vtkIdType bisected = 0;
      for (int level = 0; level <= h->GetMaxLevel(); ++level)
      {
        std::vector<std::array<vtkIdType, 3>> triangles;
        std::vector<vtkIdType> faceOf;
        bisected += h->GetConformingFaces(level, triangles, faceOf);
        for (size_t t = 0; t < triangles.size(); ++t)
        {
          const bool half = (t > 0 && faceOf[t - 1] == faceOf[t]) ||
                            (t + 1 < triangles.size() && faceOf[t + 1] == faceOf[t]);
          vtkIdType corners[3];
          h->GetFaceVertices(faceOf[t], corners);
          for (int k = 0; half && k < h->GetNumberOfInputs(); ++k)
          {
            double p[3][3], q[3][3];
            for (int i = 0; i < 3; ++i)
            {
              h->GetPosition(k, triangles[t][i], p[i]);
              h->GetPosition(k, corners[i], q[i]);
            }
            if (MinAngleDegrees(p[0], p[1], p[2]) < 10.0)
            {
              EXPECT_LT(MinAngleDegrees(q[0], q[1], q[2]), 10.0)
                << "level " << level << ", half of face " << faceOf[t] << ", input " << k;
            }
          }
        }
      }
      EXPECT_GT(bisected, 0);
    }
  }
}
