// Interpolation paths (vtkMIMeshInterpolate, vtkMIMeshPathSet; paper section 4.2, Fig. 10):
// only the interpolation re-executes when the time or a path changes, unedited paths are
// eq. (6) bit for bit, edited paths move only the in-betweens and only around the edited base
// vertices, as the literal recursion of eq. (5) says, a key sequence runs leg by leg, and the
// refusals word for word.
#include "TestFitSupport.h"
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshDetails.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshInBetweenQuality.h"
#include "vtkMIMeshInterpolate.h"
#include "vtkMIMeshPathSet.h"

#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <vector>

using namespace mimesh_test;
using Names = vtkMIMeshArrayNames;

namespace
{
// The one pipeline's extract feeding its interpolation, besides blend 0.
struct PathMorph
{
  Morph Chain;
  vtkMIMeshInterpolate* Interpolate;
  PathMorph(const std::string& baseFile, int level)
    : Chain(MorphChain(baseFile, level))
    , Interpolate(Chain.Fit.Pipeline->GetInterpolate())
  {
  }
  vtkMIMeshHierarchy* Hierarchy() { return this->Chain.Fit.Fit->GetOutput(); }
};

// Expects the points of `a` and `b` to be the same numbers.
void ExpectSamePoints(vtkPolyData* a, vtkPolyData* b, const std::string& what)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints()) << what;
  vtkIdType differ = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    differ += p[0] == q[0] && p[1] == q[1] && p[2] == q[2] ? 0 : 1;
  }
  EXPECT_EQ(differ, 0) << what;
}

vtkSmartPointer<vtkMIMeshPathSet> StraightPaths(vtkMIMeshHierarchy* h, int from, int to)
{
  auto paths = vtkSmartPointer<vtkMIMeshPathSet>::New();
  paths->SetNumberOfBaseVertices(h->GetNumberOfBaseVertices());
  paths->SetFrom(from);
  paths->SetTo(to);
  return paths;
}
}

TEST(Interpolate, ChangingTimeOrPathsReExecutesOnlyTheInterpolation)
{
  PathMorph m(HandTripleBaseFile(), 2);
  ExecutionCounter fit(m.Chain.Fit.Fit), extract(m.Chain.Extract), interpolate(m.Interpolate);
  auto counts = [&]() { return std::array<int, 3>{ fit.Count, extract.Count, interpolate.Count }; };
  m.Interpolate->Update();
  ASSERT_EQ(m.Interpolate->GetLastError(), "");
  EXPECT_EQ(counts(), (std::array<int, 3>{ 0, 1, 1 }));
  for (double t : { 0.25, 0.5, 0.75 })
  {
    m.Interpolate->SetTime(t);
    m.Interpolate->Update();
  }
  EXPECT_EQ(counts(), (std::array<int, 3>{ 0, 1, 4 }));
  m.Interpolate->Update(); // nothing changed
  EXPECT_EQ(counts(), (std::array<int, 3>{ 0, 1, 4 }));
  vtkSmartPointer<vtkMIMeshPathSet> paths = StraightPaths(m.Hierarchy(), 0, 1);
  m.Interpolate->SetPaths(0, paths);
  m.Interpolate->Update();
  EXPECT_EQ(counts(), (std::array<int, 3>{ 0, 1, 5 }));
  const double c1[3] = { 1.0, 2.0, 3.0 }, c2[3] = { 0.0, 0.0, -1.0 };
  paths->SetControlOffsets(2, c1, c2); // an edit of the path set itself
  m.Interpolate->Update();
  EXPECT_EQ(counts(), (std::array<int, 3>{ 0, 1, 6 }));
  ASSERT_EQ(m.Interpolate->GetLastError(), "");
  m.Chain.Extract->SetLevel(1);
  m.Interpolate->Update();
  EXPECT_EQ(counts(), (std::array<int, 3>{ 0, 2, 7 }));
  EXPECT_EQ(m.Interpolate->GetOutput()->GetNumberOfPolys(), 4 * 4);
}

// Straight paths are eq. (6) with weights (1 - t, t), bit for bit, on every leg direction, in
// double and float.
TEST(Interpolate, UneditedPathsAreEquationSixExactly)
{
  PathMorph m(HandTripleBaseFile(), 2);
  for (int precision : { vtkAlgorithm::DEFAULT_PRECISION, vtkAlgorithm::SINGLE_PRECISION })
  {
    m.Chain.Extract->SetOutputPointsPrecision(precision);
    for (const auto& leg : std::vector<std::array<int, 2>>{ { 0, 1 }, { 1, 2 }, { 2, 0 } })
    {
      m.Interpolate->SetKeys(2, leg.data());
      m.Interpolate->SetPaths(0, StraightPaths(m.Hierarchy(), leg[0], leg[1]));
      for (double t : { 0.0, 0.1, 0.25, 0.5, 0.9, 1.0 })
      {
        std::vector<double> w(3, 0.0);
        w[leg[0]] += 1.0 - t;
        w[leg[1]] += t;
        m.Chain.Blend->SetWeights(3, w.data());
        m.Chain.Blend->Update();
        m.Interpolate->SetTime(t);
        m.Interpolate->Update();
        ASSERT_EQ(m.Interpolate->GetLastError(), "");
        ExpectSamePoints(m.Interpolate->GetOutput(), m.Chain.Blend->GetOutput(),
          "leg " + std::to_string(leg[0]) + " -> " + std::to_string(leg[1]) +
            ", t = " + std::to_string(t) + ", precision " + std::to_string(precision));
      }
    }
  }
  EXPECT_EQ(m.Interpolate->GetOutput()->GetPoints()->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(m.Interpolate->GetOutput(1)->GetNumberOfLines(), 0) << "no edited path to draw";
  EXPECT_EQ(
    m.Interpolate->GetOutput()->GetFieldData()->GetAbstractArray(Names::PositionInput()), nullptr);
  EXPECT_NE(
    m.Interpolate->GetOutput()->GetPointData()->GetArray(Names::HierarchyVertex()), nullptr);
}

// Fig. 10: the control points of two base vertices (the left ear and horn) edited on cow ->
// bull. The targets stay; an in-between moves only over the base faces around the two; and it
// is what eq. (5) says, p(t) = 1/2 (p_s(t) + p_e(t)) + (1 - t) D^a + t D^b from the base
// vertices on their curves, computed here from the details over the whole hierarchy.
TEST(Interpolate, EditedPathsMoveOnlyTheInBetweensAroundTheEditedVertices)
{
  PathMorph m(MainQuadrupedBaseFile(), 3);
  vtkMIMeshHierarchy* h = m.Hierarchy();
  vtkSmartPointer<vtkMIMeshPathSet> paths = StraightPaths(h, 0, 1);
  const vtkIdType edited[2] = { 7, 3 }; // ear_left, horn_left in Data/quadrupeds.json
  const double c1[2][3] = { { 0.0, 0.08, 0.02 }, { 0.05, 0.05, 0.0 } };
  const double c2[2][3] = { { 0.0, 0.06, -0.02 }, { 0.0, 0.1, 0.03 } };
  for (int i = 0; i < 2; ++i)
  {
    paths->SetControlOffsets(edited[i], c1[i], c2[i]);
  }
  EXPECT_EQ(paths->GetEditedVertices(), (std::vector<vtkIdType>{ 3, 7 }));
  m.Interpolate->SetPaths(0, paths);
  // The base faces around the edited vertices: where the in-betweens may move.
  std::set<vtkIdType> around;
  for (vtkIdType f = 0; f < h->GetNumberOfBaseFaces(); ++f)
  {
    vtkIdType c[3];
    h->GetFaceVertices(f, c);
    for (vtkIdType v : edited)
    {
      around.insert(c[0] == v || c[1] == v || c[2] == v ? f : -1);
    }
  }
  around.erase(-1);
  vtkSmartPointer<vtkDoubleArray> da = vtkMIMeshDetails::Compute(h, 0);
  vtkSmartPointer<vtkDoubleArray> db = vtkMIMeshDetails::Compute(h, 1);
  const vtkMIMeshDetails::Refinement all = vtkMIMeshDetails::MakeRefinement(h);
  const double diagonal = Diagonal(m.Chain.Extract->GetOutput());
  for (double t : { 0.0, 0.25, 0.5, 0.75, 1.0 })
  {
    SCOPED_TRACE("t = " + std::to_string(t));
    const double w[3] = { 1.0 - t, t, 0.0 };
    m.Chain.Blend->SetWeights(3, w);
    m.Chain.Blend->Update();
    m.Interpolate->SetTime(t);
    m.Interpolate->Update();
    ASSERT_EQ(m.Interpolate->GetLastError(), "");
    vtkPolyData* out = m.Interpolate->GetOutput();
    vtkPolyData* straight = m.Chain.Blend->GetOutput();
    // Output 1: the two edited paths as lines (Fig. 10), from the vertex on cow to it on bull.
    vtkPolyData* lines = m.Interpolate->GetOutput(1);
    ASSERT_EQ(lines->GetNumberOfLines(), 2);
    EXPECT_EQ(lines->GetNumberOfPoints(), 2 * m.Interpolate->GetPathSamples());
    double first[3], last[3], onA[3], onB[3];
    lines->GetPoint(0, first);
    lines->GetPoint(m.Interpolate->GetPathSamples() - 1, last);
    const vtkIdType horn = 3; // the first line: base vertices come first, in order
    out->GetPointData()->GetArray(Names::Position(0).c_str())->GetTuple(horn, onA);
    out->GetPointData()->GetArray(Names::Position(1).c_str())->GetTuple(horn, onB);
    for (int j = 0; j < 3; ++j)
    {
      EXPECT_EQ(first[j], onA[j]);
      EXPECT_EQ(last[j], onB[j]);
    }
    if (t == 0.0 || t == 1.0)
    {
      ExpectSamePoints(out, straight, "the targets do not move");
      continue;
    }
    // The literal recursion of eq. (5), over the whole hierarchy.
    std::vector<double> oracle(3 * h->GetNumberOfVertices()), add(oracle.size());
    for (vtkIdType v = 0; v < h->GetNumberOfVertices(); ++v)
    {
      double offset[3] = { 0.0, 0.0, 0.0 };
      if (v < h->GetNumberOfBaseVertices())
      {
        paths->EvaluateOffset(v, t, offset);
      }
      for (int j = 0; j < 3; ++j)
      {
        add[3 * v + j] = (1.0 - t) * da->GetComponent(v, j) + t * db->GetComponent(v, j);
        oracle[3 * v + j] = add[3 * v + j] + offset[j]; // a base vertex: B(t)
      }
    }
    vtkMIMeshDetails::Propagate(all, 3, oracle.data(), add.data());
    auto* ids =
      vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray(Names::HierarchyVertex()));
    double worst = 0.0;
    vtkIdType moved = 0, movedOutside = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3];
      out->GetPoint(i, p);
      straight->GetPoint(i, q);
      const vtkIdType v = ids->GetValue(i);
      for (int j = 0; j < 3; ++j)
      {
        worst = std::max(worst, std::abs(p[j] - oracle[3 * v + j]) / diagonal);
      }
      if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
      {
        ++moved;
        // A vertex on a base edge or vertex is kept in one of its faces; it lies in the
        // faces around an edited vertex when any of its faces does.
        double uv[2];
        bool inside = false;
        for (vtkIdType f : around)
        {
          inside = inside || h->GetVertexParameterInFace(v, f, uv);
        }
        movedOutside += inside ? 0 : 1;
      }
    }
    EXPECT_LE(worst, 1e-12) << "eq. (5), relative to the diagonal";
    EXPECT_GT(moved, 0);
    EXPECT_EQ(movedOutside, 0);
    // A base vertex on its curve: 3 (1 - t)^2 t c1 + 3 (1 - t) t^2 c2 off the straight path.
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      if (ids->GetValue(i) == edited[0])
      {
        double p[3], q[3];
        out->GetPoint(i, p);
        straight->GetPoint(i, q);
        const double b1 = 3 * (1 - t) * (1 - t) * t, b2 = 3 * (1 - t) * t * t;
        EXPECT_NEAR(p[1] - q[1], b1 * c1[0][1] + b2 * c2[0][1], 1e-14);
      }
    }
  }
}

// K = 3: cow -> bull -> triceratops, one path set per leg; Time runs over both legs.
TEST(Interpolate, AKeySequenceRunsLegByLeg)
{
  PathMorph m(HandTripleBaseFile(), 2);
  const int keys[3] = { 0, 1, 2 };
  m.Interpolate->SetKeys(3, keys);
  EXPECT_EQ(m.Interpolate->GetNumberOfLegs(), 2);
  m.Interpolate->SetPaths(0, StraightPaths(m.Hierarchy(), 0, 1));
  m.Interpolate->SetPaths(1, StraightPaths(m.Hierarchy(), 1, 2));
  const std::vector<std::pair<double, std::array<double, 3>>> expected = { { 0.0, { 1, 0, 0 } },
    { 0.25, { 0.5, 0.5, 0 } }, { 0.5, { 0, 1, 0 } }, { 0.75, { 0, 0.5, 0.5 } },
    { 1.0, { 0, 0, 1 } } };
  for (const auto& [time, w] : expected)
  {
    m.Interpolate->SetTime(time);
    m.Interpolate->Update();
    ASSERT_EQ(m.Interpolate->GetLastError(), "");
    m.Chain.Blend->SetWeights(3, w.data());
    m.Chain.Blend->Update();
    ExpectSamePoints(
      m.Interpolate->GetOutput(), m.Chain.Blend->GetOutput(), "time " + std::to_string(time));
  }
  int leg;
  double t;
  m.Interpolate->SetTime(0.6);
  m.Interpolate->GetLegTime(leg, t);
  EXPECT_EQ(leg, 1);
  EXPECT_NEAR(t, 0.2, 1e-15);
}

TEST(Interpolate, RefusesBadTimesKeysAndPathSetsWordForWord)
{
  PathMorph m(HandTripleBaseFile(), 1);
  vtkMIMeshInterpolate* f = m.Interpolate;
  auto run = [&]() -> std::string
  {
    MessageCollector messages(f);
    const int status = f->GetExecutive()->Update();
    if (status == 1)
    {
      return "";
    }
    EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 0) << "a refusal leaves an empty output";
    EXPECT_EQ(messages.Errors.size(), 1u);
    EXPECT_EQ(f->GetLastError(), messages.Errors.empty() ? "" : messages.Errors[0]);
    return f->GetLastError();
  };
  f->SetTime(1.5);
  EXPECT_EQ(run(), "time 1.5 is not in [0, 1]");
  f->SetTime(-0.01);
  EXPECT_EQ(run(), "time -0.01 is not in [0, 1]");
  f->SetTime(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(run(), "time nan is not in [0, 1]");
  f->SetTime(0.5);
  EXPECT_EQ(run(), "");
  const int one[1] = { 0 }, unknown[2] = { 0, 3 };
  f->SetKeys(1, one);
  EXPECT_EQ(run(), "a morph needs at least 2 keys, 1 were given");
  f->SetKeys(2, unknown);
  EXPECT_EQ(run(), "key 1: target 3 does not exist: the MIMesh has 3 inputs (0..2)");
  const int keys[2] = { 0, 1 };
  f->SetKeys(2, keys);
  auto paths = vtkSmartPointer<vtkMIMeshPathSet>::New();
  paths->SetNumberOfBaseVertices(100);
  f->SetPaths(0, paths);
  EXPECT_EQ(run(), "the path set of leg 0 (target 0 -> 1) is for a base mesh of 100 vertices, "
                   "the MIMesh's has 4");
  paths->SetNumberOfBaseVertices(4);
  paths->SetTo(2);
  EXPECT_EQ(run(), "the path set of leg 0 (target 0 -> 1) runs from target 0 to 2");
  paths->SetTo(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double bad[3] = { 0.0, nan, 0.0 }, zero[3] = { 0.0, 0.0, 0.0 };
  paths->SetControlOffsets(2, zero, bad);
  EXPECT_EQ(run(), "the path set of leg 0 (target 0 -> 1): base vertex 2 has a control offset "
                   "that is not a finite number");
  paths->SetControlOffsets(2, zero, zero);
  EXPECT_EQ(run(), "");
  // A level that is no extract's.
  vtkNew<vtkMIMeshInterpolate> bare;
  bare->SetInputData(m.Chain.Fit.Pipeline->GetBaseReader()->GetOutput());
  bare->SetHierarchyConnection(m.Chain.Fit.Pipeline->GetHierarchyPort());
  MessageCollector messages(bare);
  EXPECT_EQ(bare->GetExecutive()->Update(), 0);
  EXPECT_EQ(bare->GetLastError(), "the input has no mimesh.HierarchyVertex array: interpolate a "
                                  "level extracted by vtkMIMeshExtractLevel");
}

// Details in local frames: the targets come back (to rounding), and on a rigid rotation between
// the targets (input 1 made input 0 turned a quarter round) the in-between's short edges keep
// more of their length than the straight blend's, which shrinks them by up to cos 45 degrees
// (the base vertices still run straight, so the coarse shape shrinks either way).
TEST(Interpolate, LocalFramesKeepTheTargetsAndCarryDetailsRoundARotation)
{
  PathMorph m(HandTripleBaseFile(), 3);
  vtkMIMeshHierarchy* h = m.Hierarchy();
  for (vtkIdType v = 0; v < h->GetNumberOfVertices(); ++v)
  {
    double p[3];
    h->GetPosition(0, v, p);
    const double turned[3] = { -p[1], p[0], p[2] };
    h->SetPosition(1, v, turned);
  }
  h->Modified();
  m.Chain.Extract->Update(); // its first execution: the turned positions (no alignment)
  const double diagonal = Diagonal(m.Chain.Extract->GetOutput());
  double p05[2];
  for (double t : { 0.0, 0.5, 1.0 })
  {
    m.Interpolate->SetDetailsFrameToLocal();
    m.Interpolate->SetTime(t);
    m.Interpolate->Update();
    ASSERT_EQ(m.Interpolate->GetLastError(), "");
    vtkPolyData* out = m.Interpolate->GetOutput();
    vtkDataArray* a = out->GetPointData()->GetArray(Names::Position(0).c_str());
    vtkDataArray* b = out->GetPointData()->GetArray(Names::Position(1).c_str());
    if (t != 0.5)
    {
      double worst = 0.0;
      for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
      {
        double p[3], q[3];
        out->GetPoint(i, p);
        (t == 0.0 ? a : b)->GetTuple(i, q);
        for (int j = 0; j < 3; ++j)
        {
          worst = std::max(worst, std::abs(p[j] - q[j]) / diagonal);
        }
      }
      EXPECT_LE(worst, 1e-12) << "t = " << t;
      continue;
    }
    p05[1] = vtkMIMeshInBetweenQuality::EdgeLengthRatioQuantile(out, a, b, t, 0.05);
    m.Interpolate->SetDetailsFrameToWorld();
    m.Interpolate->Update();
    p05[0] =
      vtkMIMeshInBetweenQuality::EdgeLengthRatioQuantile(m.Interpolate->GetOutput(), a, b, t, 0.05);
  }
  EXPECT_GT(p05[0], std::sqrt(0.5) - 1e-9) << "the straight blend of a quarter turn";
  EXPECT_LT(p05[0], 0.8) << "the straight blend of a quarter turn";
  EXPECT_GT(p05[1], p05[0]) << "local frames keep the edges' lengths better";
  std::cout << "quarter turn, 5th percentile of edge length ratio at t = 0.5: world " << p05[0]
            << ", local " << p05[1] << "\n";
}
