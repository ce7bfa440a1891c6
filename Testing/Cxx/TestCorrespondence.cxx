// The correspondence stage (vtkMIMeshOptimizeCorrespondence, issue 13): vertices stay on their
// inputs, base vertices stay fixed, parameters stay on their base face or edge, the stage's
// violations only go down, the per-input parameters survive the .mimesh file (and a file
// without them reads the shared ones), the refusal, and the pipeline's switch.
#include "TestFitSupport.h"
#include "TestSupport.h"

#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshHierarchyReader.h"
#include "vtkMIMeshHierarchyWriter.h"
#include "vtkMIMeshMapDistortion.h"
#include "vtkMIMeshOptimizeCorrespondence.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshSurfaceDistance.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace mimesh_test;

namespace
{
// The hand triple fitted to level 3, with the stage on.
Fitted Optimized()
{
  Fitted f = Fit(HandTripleBaseFile(), 3);
  f.Pipeline->SetOptimizeCorrespondence(true);
  EXPECT_TRUE(f.Pipeline->UpdateFit()) << f.Pipeline->GetLastError();
  return f;
}

// `h` written to `file` and read back (its inputs not checked).
vtkSmartPointer<vtkMIMeshHierarchy> WriteAndRead(vtkMIMeshHierarchy* h, const std::string& file)
{
  vtkNew<vtkMIMeshHierarchyWriter> writer;
  writer->SetInputData(h);
  writer->SetFileName(file.c_str());
  EXPECT_EQ(writer->Write(), 1);
  vtkNew<vtkMIMeshHierarchyReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetCheckInputFiles(false);
  reader->Update();
  EXPECT_EQ(reader->GetLastError(), "");
  return reader->GetOutput();
}

// Every vertex of `moved` on input k lies on that input (within 1e-9 of its diagonal), and the
// base vertices where the fit put them.
void ExpectOnTheInputWithBaseVerticesFixed(
  Fitted& f, vtkMIMeshHierarchy* fitted, vtkMIMeshHierarchy* moved, int k)
{
  vtkPolyData* input = f.Pipeline->GetInputReader(k)->GetOutput();
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(input);
  locator->BuildLocator();
  const double tolerance = 1e-9 * Diagonal(input);
  for (vtkIdType v = 0; v < moved->GetNumberOfVertices(); ++v)
  {
    double p[3], q[3];
    moved->GetPosition(k, v, p);
    fitted->GetPosition(k, v, q);
    if (v < moved->GetNumberOfBaseVertices())
    {
      ASSERT_EQ(p[0], q[0]) << "input " << k << ", base vertex " << v;
      ASSERT_EQ(p[1], q[1]) << "input " << k << ", base vertex " << v;
      ASSERT_EQ(p[2], q[2]) << "input " << k << ", base vertex " << v;
    }
    ASSERT_LE(std::sqrt(Distance2(locator, p)), tolerance) << "input " << k << ", vertex " << v;
  }
}

// The barycentric weights of the vertex's parameter on input k, on its base face.
std::array<double, 3> Weights(vtkMIMeshHierarchy* h, int k, vtkIdType v)
{
  double uv[2];
  h->GetVertexInputParameter(k, v, uv);
  return { 1.0 - uv[0] - uv[1], uv[0], uv[1] };
}
}

TEST(Correspondence, VerticesStayOnTheirInputsAndInsideTheirBaseElements)
{
  Fitted f = Optimized();
  vtkMIMeshHierarchy* fitted = f.Fit->GetOutput();
  vtkMIMeshOptimizeCorrespondence* stage = f.Pipeline->GetCorrespondence();
  vtkMIMeshHierarchy* h = stage->GetOutput();
  ASSERT_EQ(h->GetNumberOfVertices(), fitted->GetNumberOfVertices());
  ASSERT_TRUE(h->HasInputParameters());
  EXPECT_GT(stage->GetNumberOfSteps(), 0);
  const vtkMIMeshBaseTopology& base = *h->GetBaseTopology();
  for (int k = 0; k < h->GetNumberOfInputs(); ++k)
  {
    vtkPolyData* input = f.Pipeline->GetInputReader(k)->GetOutput();
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(input);
    locator->BuildLocator();
    const double tolerance = 1e-9 * Diagonal(input);
    vtkIdType moved = 0;
    for (vtkIdType v = 0; v < h->GetNumberOfVertices(); ++v)
    {
      double p[3], q[3];
      h->GetPosition(k, v, p);
      fitted->GetPosition(k, v, q);
      if (v < h->GetNumberOfBaseVertices())
      {
        EXPECT_EQ(p[0], q[0]) << "base vertex " << v;
        EXPECT_EQ(p[1], q[1]) << "base vertex " << v;
        EXPECT_EQ(p[2], q[2]) << "base vertex " << v;
        continue;
      }
      moved += p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
      ASSERT_LE(std::sqrt(Distance2(locator, p)), tolerance) << "input " << k << ", vertex " << v;
      const auto w = Weights(h, k, v);
      const auto& corners = base.Face(h->GetVertexBaseFace(v));
      for (int i = 0; i < 3; ++i)
      {
        if (h->GetVertexBaseKind(v) == vtkMIMeshHierarchy::IN_BASE_FACE)
        {
          EXPECT_GT(w[i], 0.0) << "vertex " << v << " left its base face on input " << k;
        }
        else
        {
          const auto edge = base.Edge(h->GetVertexBaseElement(v));
          const bool onEdge = corners[i] == edge.first || corners[i] == edge.second;
          EXPECT_TRUE(onEdge ? w[i] > 0.0 : w[i] == 0.0)
            << "vertex " << v << " left its base edge on input " << k;
        }
      }
    }
    EXPECT_GT(moved, 0) << "input " << k;
    for (int level = 1; level <= h->GetMaxLevel(); ++level)
    {
      EXPECT_LE(
        stage->GetNumberOfViolations(level, k), stage->GetNumberOfInitialViolations(level, k))
        << "input " << k << ", level " << level;
    }
  }
}

TEST(Correspondence, ParametersSurviveTheFileAndAFileWithoutThemReadsTheSharedOnes)
{
  Fitted f = Optimized();
  const std::string dir = ScratchDirectory();
  for (bool optimized : { true, false })
  {
    vtkMIMeshHierarchy* h =
      optimized ? f.Pipeline->GetCorrespondence()->GetOutput() : f.Fit->GetOutput();
    const auto back = WriteAndRead(h, dir + (optimized ? "/optimized.mimesh" : "/paper.mimesh"));
    EXPECT_EQ(back->HasInputParameters(), optimized);
    for (int k = 0; k < h->GetNumberOfInputs(); ++k)
    {
      for (vtkIdType v = 0; v < h->GetNumberOfVertices(); ++v)
      {
        double a[2], b[2], shared[2];
        h->GetVertexInputParameter(k, v, a);
        back->GetVertexInputParameter(k, v, b);
        back->GetVertexParameter(v, shared);
        ASSERT_EQ(a[0], b[0]) << "vertex " << v;
        ASSERT_EQ(a[1], b[1]) << "vertex " << v;
        if (!optimized)
        {
          ASSERT_EQ(b[0], shared[0]) << "vertex " << v;
          ASSERT_EQ(b[1], shared[1]) << "vertex " << v;
        }
      }
    }
  }
}

TEST(Correspondence, RefusesAnotherNumberOfInputsThanTheMIMeshHas)
{
  Fitted f = Fit(HandTripleBaseFile(), 1);
  vtkNew<vtkMIMeshOptimizeCorrespondence> stage;
  stage->SetHierarchyConnection(f.Fit->GetOutputPort());
  stage->AddParameterizationConnection(f.Pipeline->GetOutputPort(0));
  MessageCollector messages(stage);
  stage->Update();
  EXPECT_EQ(stage->GetLastError(), "the MIMesh has 3 inputs, 1 parameterized inputs are connected");
  EXPECT_EQ(stage->GetOutput()->GetNumberOfVertices(), 0);
}

TEST(Correspondence, ThePipelineRunsTheStageOnlyWhenAsked)
{
  Fitted f = Fit(HandTripleBaseFile(), 1);
  EXPECT_FALSE(f.Pipeline->GetOptimizeCorrespondence());
  EXPECT_EQ(f.Pipeline->GetHierarchyPort(), f.Fit->GetOutputPort());
  EXPECT_EQ(f.Pipeline->GetExtract()->GetInputConnection(0, 0), f.Fit->GetOutputPort());
  ExecutionCounter runs(f.Pipeline->GetCorrespondence());
  ASSERT_TRUE(f.Pipeline->UpdateExtract());
  EXPECT_EQ(runs.Count, 0);
  f.Pipeline->SetOptimizeCorrespondence(true);
  EXPECT_EQ(f.Pipeline->GetHierarchyPort(), f.Pipeline->GetCorrespondence()->GetOutputPort());
  ASSERT_TRUE(f.Pipeline->UpdateExtract()) << f.Pipeline->GetLastError();
  EXPECT_EQ(runs.Count, 1);
  EXPECT_TRUE(f.Pipeline->GetCorrespondence()->GetOutput()->HasInputParameters());
}

// AGREE: vertices stay exactly on their inputs, base vertices stay fixed, vertices cross patch
// boundaries (their parameters name another base face), and the faces and parameters survive
// the .mimesh file.
TEST(Correspondence, AgreeKeepsVerticesOnTheirInputsAndCrossesPatchBoundaries)
{
  Fitted f = Fit(HandTripleBaseFile(), 3);
  f.Pipeline->SetOptimizeCorrespondence(true);
  f.Pipeline->GetCorrespondence()->SetObjective(vtkMIMeshOptimizeCorrespondence::AGREE);
  ASSERT_TRUE(f.Pipeline->UpdateFit()) << f.Pipeline->GetLastError();
  vtkMIMeshHierarchy* fitted = f.Fit->GetOutput();
  vtkMIMeshHierarchy* h = f.Pipeline->GetCorrespondence()->GetOutput();
  ASSERT_EQ(h->GetNumberOfVertices(), fitted->GetNumberOfVertices());
  EXPECT_GT(f.Pipeline->GetCorrespondence()->GetNumberOfSteps(), 0);
  const auto back = WriteAndRead(h, ScratchDirectory() + "/agree.mimesh");
  vtkIdType crossed = 0;
  for (int k = 0; k < h->GetNumberOfInputs(); ++k)
  {
    ASSERT_NO_FATAL_FAILURE(ExpectOnTheInputWithBaseVerticesFixed(f, fitted, h, k));
    for (vtkIdType v = 0; v < h->GetNumberOfVertices(); ++v)
    {
      const vtkIdType face = h->GetVertexInputFace(k, v);
      ASSERT_GE(face, 0);
      ASSERT_LT(face, h->GetNumberOfBaseFaces());
      ASSERT_EQ(back->GetVertexInputFace(k, v), face) << "input " << k << ", vertex " << v;
      double a[2], b[2];
      h->GetVertexInputParameter(k, v, a);
      back->GetVertexInputParameter(k, v, b);
      ASSERT_EQ(a[0], b[0]);
      ASSERT_EQ(a[1], b[1]);
      const int kind = h->GetVertexBaseKind(v);
      if (kind == vtkMIMeshHierarchy::IN_BASE_FACE && face != h->GetVertexBaseFace(v))
      {
        ++crossed;
      }
    }
  }
  EXPECT_GT(crossed, 0);
}

// AGREE lowers the 90th percentile of the map's distortion (sigma1 / sigma2, what `mimesh
// error` prints) between every pair of inputs, on the quadrupeds and the synthetic pairs.
TEST(Correspondence, AgreeLowersTheMapsDistortionBetweenEveryPairOfInputs)
{
  const int level = 3;
  for (const std::string& base :
    { MainQuadrupedBaseFile(), std::string(MIMESH_MESH_DIR) + "/../hand_bent.base.json",
      std::string(MIMESH_MESH_DIR) + "/../cactus_scaled.base.json",
      std::string(MIMESH_MESH_DIR) + "/../homer_twisted.base.json" })
  {
    Fitted f = Fit(base, level);
    f.Pipeline->SetOptimizeCorrespondence(true);
    f.Pipeline->GetCorrespondence()->SetObjective(vtkMIMeshOptimizeCorrespondence::AGREE);
    ASSERT_TRUE(f.Pipeline->UpdateFit()) << f.Pipeline->GetLastError();
    vtkMIMeshHierarchy* paper = f.Fit->GetOutput();
    vtkMIMeshHierarchy* agree = f.Pipeline->GetCorrespondence()->GetOutput();
    for (int i = 0; i < paper->GetNumberOfInputs(); ++i)
    {
      for (int j = i + 1; j < paper->GetNumberOfInputs(); ++j)
      {
        const auto before = vtkMIMeshMapDistortion::Quantiles(paper, level, i, j);
        const auto after = vtkMIMeshMapDistortion::Quantiles(agree, level, i, j);
        EXPECT_LT(after[1], before[1]) << base << ", inputs " << i << " and " << j;
        EXPECT_LE(after[0], before[0]) << base << ", inputs " << i << " and " << j;
      }
    }
  }
}

namespace
{
// The RMS distance (Metro-style, % of the input's diagonal) of level L of `h` to input k.
double LevelRMS(Fitted& f, vtkMIMeshHierarchy* h, int level, int k)
{
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputData(h);
  extract->SetLevel(level);
  extract->SetTarget(k);
  vtkNew<vtkMIMeshSurfaceDistance> distance;
  distance->SetApproximationConnection(extract->GetOutputPort());
  distance->SetReferenceConnection(f.Pipeline->GetInputReader(k)->GetOutputPort());
  distance->Update();
  return distance->GetRMSPercent();
}
}

// APPROXIMATE lowers the surface error on every input (its purpose), keeps every vertex on its
// input and the base vertices where they are, on the quadrupeds and the synthetic pairs. (What
// it costs the maps' agreement is measured, not asserted: mimesh_benchmark_foldovers.)
TEST(Correspondence, ApproximateLowersTheSurfaceErrorOnEveryInputAndKeepsVerticesOnThem)
{
  const int level = 3;
  for (const std::string& base :
    { MainQuadrupedBaseFile(), std::string(MIMESH_MESH_DIR) + "/../hand_bent.base.json",
      std::string(MIMESH_MESH_DIR) + "/../cactus_scaled.base.json",
      std::string(MIMESH_MESH_DIR) + "/../homer_twisted.base.json" })
  {
    SCOPED_TRACE(base);
    Fitted f = Fit(base, level);
    f.Pipeline->SetOptimizeCorrespondence(true);
    f.Pipeline->GetCorrespondence()->SetObjective(vtkMIMeshOptimizeCorrespondence::APPROXIMATE);
    ASSERT_TRUE(f.Pipeline->UpdateFit()) << f.Pipeline->GetLastError();
    EXPECT_GT(f.Pipeline->GetCorrespondence()->GetNumberOfSteps(), 0);
    vtkMIMeshHierarchy* paper = f.Fit->GetOutput();
    vtkMIMeshHierarchy* moved = f.Pipeline->GetCorrespondence()->GetOutput();
    for (int k = 0; k < paper->GetNumberOfInputs(); ++k)
    {
      const double before = LevelRMS(f, paper, level, k), after = LevelRMS(f, moved, level, k);
      EXPECT_LT(after, before) << "input " << k;
      ASSERT_NO_FATAL_FAILURE(ExpectOnTheInputWithBaseVerticesFixed(f, paper, moved, k));
    }
  }
}

TEST(MapDistortion, IsTheRatioOfTheAffineMapsSingularValues)
{
  const double a[3][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  // A similar copy (rotated, scaled by 3, moved): 1. Stretched by 2 along x: 2.
  const double similar[3][3] = { { 5, 5, 5 }, { 5, 5, 8 }, { 5, 8, 5 } };
  const double stretched[3][3] = { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 1, 0 } };
  const double flat[3][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } };
  EXPECT_NEAR(vtkMIMeshMapDistortion::ConformalDistortion(a, similar), 1.0, 1e-12);
  EXPECT_NEAR(vtkMIMeshMapDistortion::ConformalDistortion(a, stretched), 2.0, 1e-12);
  EXPECT_NEAR(vtkMIMeshMapDistortion::ConformalDistortion(stretched, a), 2.0, 1e-12);
  EXPECT_TRUE(std::isinf(vtkMIMeshMapDistortion::ConformalDistortion(a, flat)));
}

TEST(MapDistortion, TheSameInputTwiceHasNone)
{
  // The hand triple's inputs 0 and 2 are the same hand: the same partition and positions, so
  // every face's two images are the same triangle.
  Fitted f = Fit(HandTripleBaseFile(), 2);
  vtkMIMeshHierarchy* h = f.Fit->GetOutput();
  const auto same = vtkMIMeshMapDistortion::Quantiles(h, 2, 0, 2);
  EXPECT_NEAR(same[2], 1.0, 1e-9);
  const auto bent = vtkMIMeshMapDistortion::Quantiles(h, 2, 0, 1);
  EXPECT_GT(bent[2], bent[1]);
  EXPECT_GE(bent[1], bent[0]);
  EXPECT_GE(bent[0], 1.0);
  EXPECT_TRUE(std::isnan(vtkMIMeshMapDistortion::Quantiles(h, 3, 0, 1)[0]));
}

// APPROXIMATE moves the vertices to the same places on one thread as on many (its greedy
// descent turns any difference in a sample's closest triangle into other moves): every
// position of the quadrupeds at M3, bit for bit.
TEST(Correspondence, ApproximateGivesTheSameMIMeshOnOneThreadAsOnMany)
{
  if (vtkSMPTools::GetEstimatedNumberOfThreads() < 2)
  {
    GTEST_SKIP() << "one thread only: nothing to compare one thread with";
  }
  auto positions = []()
  {
    Fitted f = Fit(MainQuadrupedBaseFile(), 3);
    f.Pipeline->SetOptimizeCorrespondence(true);
    f.Pipeline->GetCorrespondence()->SetObjective(vtkMIMeshOptimizeCorrespondence::APPROXIMATE);
    EXPECT_TRUE(f.Pipeline->UpdateFit()) << f.Pipeline->GetLastError();
    vtkMIMeshHierarchy* moved = f.Pipeline->GetCorrespondence()->GetOutput();
    std::vector<double> all;
    for (int k = 0; k < moved->GetNumberOfInputs(); ++k)
    {
      for (vtkIdType v = 0; v < moved->GetNumberOfVertices(); ++v)
      {
        double p[3];
        moved->GetPosition(k, v, p);
        all.insert(all.end(), p, p + 3);
      }
    }
    return all;
  };
  const std::vector<double> many = positions();
  std::vector<double> one;
  vtkSMPTools::LocalScope(
    vtkSMPTools::Config{ std::string("Sequential") }, [&]() { one = positions(); });
  ASSERT_EQ(one.size(), many.size());
  ASSERT_GT(many.size(), 0u);
  size_t differ = 0;
  for (size_t i = 0; i < many.size(); ++i)
  {
    differ += one[i] != many[i] ? 1 : 0;
  }
  EXPECT_EQ(differ, 0u);
}
