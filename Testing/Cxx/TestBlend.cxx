// The blend of eq. (6) (vtkMIMeshBlend) on the one pipeline's extract: which stages a change
// of weights re-executes, its refusals word for word, its normals, and its float output.
#include "TestFitSupport.h"
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshHierarchy.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

using namespace mimesh_test;
using Names = vtkMIMeshArrayNames;

TEST(Hierarchy, ChangingWeightsReExecutesOnlyTheBlend)
{
  Morph chain = MorphChain(HandTripleBaseFile(), 2);
  Fitted& f = chain.Fit;
  vtkMIMeshExtractLevel* extract = chain.Extract;
  vtkMIMeshBlend* blend = chain.Blend;
  ExecutionCounter parameterize(f.Pipeline->GetParameterization(0)), fit(f.Fit), ex(extract),
    bl(blend);
  auto counts = [&]() {
    return std::array<int, 4>{ parameterize.Count, fit.Count, ex.Count, bl.Count };
  };

  const double w1[3] = { 1.0, 0.0, 0.0 };
  blend->SetWeights(3, w1);
  blend->Update();
  ASSERT_EQ(blend->GetLastError(), "");
  EXPECT_EQ(counts(), (std::array<int, 4>{ 0, 0, 1, 1 }));
  // t = (1, 0, 0) gives input 0's positions exactly.
  vtkPolyData* m = extract->GetOutput();
  for (vtkIdType v = 0; v < m->GetNumberOfPoints(); v += 7)
  {
    double p[3], q[3];
    blend->GetOutput()->GetPoint(v, p);
    m->GetPoint(v, q);
    EXPECT_EQ(p[0], q[0]);
    EXPECT_EQ(p[2], q[2]);
  }
  for (int i = 0; i < 3; ++i)
  {
    const double w[3] = { 0.2 + 0.1 * i, 0.3, 0.5 - 0.1 * i };
    blend->SetWeights(3, w);
    blend->Update();
  }
  EXPECT_EQ(counts(), (std::array<int, 4>{ 0, 0, 1, 4 }));
  blend->SetWeight(0, 0.4); // unchanged: (0.4, 0.3, 0.3) was the last
  blend->Update();
  EXPECT_EQ(counts(), (std::array<int, 4>{ 0, 0, 1, 4 }));
  extract->SetTarget(2);
  blend->Update();
  EXPECT_EQ(counts(), (std::array<int, 4>{ 0, 0, 2, 5 }));
  extract->SetLevel(1);
  blend->Update();
  EXPECT_EQ(counts(), (std::array<int, 4>{ 0, 0, 3, 6 }));
  EXPECT_EQ(blend->GetOutput()->GetNumberOfPolys(), 4 * 4);
  // The fit reports its progress: after the locators, then after each level.
  ProgressRecorder progress(f.Fit);
  f.Fit->SetLevel(3);
  blend->Update();
  EXPECT_EQ(counts(), (std::array<int, 4>{ 0, 1, 4, 7 }));
  EXPECT_EQ(f.Fit->GetOutput()->GetCompleteLevel(), 3);
  ASSERT_GE(progress.Values.size(), 4u);
  EXPECT_TRUE(std::is_sorted(progress.Values.begin(), progress.Values.end()));
  EXPECT_EQ(progress.Values.back(), 1.0);
}

TEST(Hierarchy, BlendRefusesWeightsThatAreNotConvex)
{
  Morph chain = MorphChain(HandTripleBaseFile(), 1);
  Fitted& f = chain.Fit;
  vtkMIMeshBlend* blend = chain.Blend;
  auto run = [&](std::vector<double> w) -> std::vector<std::string>
  {
    blend->SetWeights(static_cast<int>(w.size()), w.data());
    MessageCollector messages(blend);
    const int status = blend->GetExecutive()->Update();
    EXPECT_EQ(status == 1, messages.Errors.empty());
    if (status != 1)
    {
      EXPECT_EQ(blend->GetOutput()->GetNumberOfPoints(), 0) << "a refusal leaves an empty output";
      EXPECT_EQ(messages.Errors.size(), 1u);
      EXPECT_EQ(blend->GetLastError(), messages.Errors.empty() ? "" : messages.Errors[0]);
    }
    return messages.Errors;
  };
  using Errors = std::vector<std::string>;
  EXPECT_EQ(run({}), Errors{ "3 weights are needed (one per input), 0 were given" });
  EXPECT_EQ(run({ 0.5, 0.5 }), Errors{ "3 weights are needed (one per input), 2 were given" });
  EXPECT_EQ(run({ 0.25, 0.25, 0.25, 0.25 }),
    Errors{ "3 weights are needed (one per input), 4 were given" });
  EXPECT_EQ(run({ 0.75, -0.25, 0.5 }),
    Errors{ "weight 1 is negative (-0.25): eq. (6) blends with weights >= 0; "
            "AllowExtrapolation accepts it" });
  EXPECT_EQ(run({ 0.5, 0.5, 0.1 }),
    Errors{ "the weights sum to 1.1, not 1 (eq. (6) needs a sum of 1 within 1e-9)" });
  EXPECT_EQ(run({ 0.5, 0.5, 2e-9 }),
    Errors{ "the weights sum to 1.000000002, not 1 (eq. (6) needs a sum of 1 within 1e-9)" });
  EXPECT_EQ(run({ 0.5, 0.5, std::nan("") }), Errors{ "weight 2 is not a finite number (nan)" });
  EXPECT_EQ(run({ 0.5, 0.5, 5e-10 }), Errors{}) << "within 1e-9 of 1";
  EXPECT_EQ(run({ 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 }), Errors{});
  EXPECT_GT(blend->GetOutput()->GetNumberOfPoints(), 0);

  // Extrapolation lifts the sign condition only.
  blend->AllowExtrapolationOn();
  EXPECT_EQ(run({ 1.5, -0.25, -0.25 }), Errors{});
  EXPECT_EQ(run({ 1.5, -0.25, 0.25 }),
    Errors{ "the weights sum to 1.5, not 1 (eq. (6) needs a sum of 1 within 1e-9)" });
  EXPECT_EQ(run({ 1.0, 0.0 }), Errors{ "3 weights are needed (one per input), 2 were given" });

  // Position arrays of two types (a filter on the way converted one), and one of neither.
  auto replaced = [&](vtkDataArray* array)
  {
    auto converted = vtkSmartPointer<vtkPolyData>::New();
    converted->DeepCopy(chain.Extract->GetOutput());
    array->DeepCopy(converted->GetPointData()->GetArray(Names::Position(1).c_str()));
    converted->GetPointData()->AddArray(array); // replaces the array of the same name
    auto b = vtkSmartPointer<vtkMIMeshBlend>::New();
    b->SetInputData(converted);
    b->SetWeights(3, std::vector<double>{ 0.2, 0.3, 0.5 }.data());
    MessageCollector collected(b);
    EXPECT_EQ(b->GetExecutive()->Update(), 0);
    EXPECT_EQ(b->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(b->GetLastError(), collected.Errors.empty() ? "" : collected.Errors[0]);
    return collected.Errors;
  };
  EXPECT_EQ(replaced(vtkNew<vtkFloatArray>()),
    Errors{ "the position arrays are not of one type: mimesh.Position0 is a vtkDoubleArray, "
            "mimesh.Position1 a vtkFloatArray (blend all in double or all in float)" });
  EXPECT_EQ(replaced(vtkNew<vtkIntArray>()),
    Errors{ "the array mimesh.Position1 is not one 3D position per point in a vtkDoubleArray or a "
            "vtkFloatArray" });

  // An input without position arrays (a blend connected by hand to a cut mesh, which the
  // pipeline never does).
  vtkNew<vtkMIMeshBlend> other;
  other->SetInputConnection(f.Pipeline->GetOutputPort(0));
  MessageCollector messages(other);
  EXPECT_EQ(other->GetExecutive()->Update(), 0);
  EXPECT_EQ(messages.Errors,
    Errors{ "the input has no position arrays (mimesh.Position0, ...): blend a level extracted "
            "by vtkMIMeshExtractLevel" });
}

namespace
{
// The largest angle (degrees) between the blend's normals and the normalized sums of the
// faces' (b - a) x (c - a), computed here from its points.
double WorstNormalAngle(vtkPolyData* blended)
{
  const vtkIdType n = blended->GetNumberOfPoints();
  std::vector<double> sums(3 * n, 0.0);
  auto faces = vtk::TakeSmartPointer(blended->GetPolys()->NewIterator());
  for (faces->GoToFirstCell(); !faces->IsDoneWithTraversal(); faces->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    faces->GetCurrentCell(size, ids);
    double a[3], b[3], c[3], u[3], v[3], cross[3];
    blended->GetPoint(ids[0], a);
    blended->GetPoint(ids[1], b);
    blended->GetPoint(ids[2], c);
    vtkMath::Subtract(b, a, u);
    vtkMath::Subtract(c, a, v);
    vtkMath::Cross(u, v, cross);
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        sums[3 * ids[i] + j] += cross[j];
      }
    }
  }
  vtkDataArray* normals = blended->GetPointData()->GetNormals();
  double worst = 0.0;
  for (vtkIdType v = 0; v < n; ++v)
  {
    double expected[3] = { sums[3 * v], sums[3 * v + 1], sums[3 * v + 2] }, got[3];
    vtkMath::Normalize(expected);
    normals->GetTuple(v, got);
    worst =
      std::max(worst, vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(expected, got)));
  }
  return worst;
}
}

TEST(Hierarchy, BlendNormalsAreTheAreaWeightedNormalsOfTheBlendedSurface)
{
  Morph chain = MorphChain(HandTripleBaseFile(), 2);
  vtkMIMeshBlend* blend = chain.Blend;
  // K = 3: the per-vertex terms, computed at the first execution and weighted at each.
  for (const auto& w : { std::vector<double>{ 1.0, 0.0, 0.0 }, std::vector<double>{ 0.2, 0.3, 0.5 },
         std::vector<double>{ 0.0, 0.6, 0.4 } })
  {
    blend->SetWeights(3, w.data());
    blend->Update();
    ASSERT_EQ(blend->GetLastError(), "");
    EXPECT_LT(WorstNormalAngle(blend->GetOutput()), 1e-3) << w[0] << " " << w[1] << " " << w[2];
  }
  // The terms follow the input: another target's points, the same cells.
  chain.Extract->SetTarget(1);
  blend->Update();
  EXPECT_LT(WorstNormalAngle(blend->GetOutput()), 1e-3) << "after the input changed";

  // K = 5 (two more position arrays, moved copies): extrapolating, and past the terms' limit,
  // the normals from the blended points.
  vtkNew<vtkPolyData> five;
  five->DeepCopy(chain.Extract->GetOutput());
  for (int k = 3; k < 5; ++k)
  {
    vtkNew<vtkDoubleArray> moved;
    moved->DeepCopy(five->GetPointData()->GetArray(Names::Position(k - 3).c_str()));
    moved->SetName(Names::Position(k).c_str());
    for (vtkIdType v = 0; v < moved->GetNumberOfTuples(); ++v)
    {
      moved->SetComponent(v, k - 3, 1.5 * moved->GetComponent(v, k - 3) + 0.1 * k);
    }
    five->GetPointData()->AddArray(moved);
  }
  for (int numInputs : { 4, 5 })
  {
    vtkNew<vtkPolyData> input;
    input->ShallowCopy(five);
    if (numInputs == 4)
    {
      input->GetPointData()->RemoveArray(Names::Position(4).c_str());
    }
    vtkNew<vtkMIMeshBlend> many;
    many->SetInputData(input);
    many->AllowExtrapolationOn();
    const std::vector<double> w = numInputs == 4 ? std::vector<double>{ 0.4, 0.3, -0.1, 0.4 }
                                                 : std::vector<double>{ 0.4, 0.3, -0.1, 0.2, 0.2 };
    many->SetWeights(numInputs, w.data());
    many->Update();
    ASSERT_EQ(many->GetLastError(), "");
    EXPECT_LT(WorstNormalAngle(many->GetOutput()), 1e-3) << numInputs << " inputs";
  }
}

TEST(Hierarchy, BlendInFloatGivesTheDoublePointsWithinFloatPrecision)
{
  Morph chain = MorphChain(HandTripleBaseFile(), 2);
  // A second extract and blend of the same MIMesh, in float, beside the pipeline's in double
  // (the pipeline has one extract).
  vtkNew<vtkMIMeshExtractLevel> extractFloat;
  extractFloat->SetInputConnection(chain.Fit.Pipeline->GetHierarchyPort());
  extractFloat->SetLevel(2);
  extractFloat->SetOutputPointsPrecision(vtkAlgorithm::SINGLE_PRECISION);
  vtkNew<vtkMIMeshBlend> blendFloat;
  blendFloat->SetInputConnection(extractFloat->GetOutputPort());
  for (const auto& w : { std::vector<double>{ 1.0, 0.0, 0.0 }, std::vector<double>{ 0.2, 0.3, 0.5 },
         std::vector<double>{ 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 } })
  {
    for (vtkMIMeshBlend* b : { chain.Blend, blendFloat.Get() })
    {
      b->SetWeights(3, w.data());
      b->Update();
      ASSERT_EQ(b->GetLastError(), "");
    }
    vtkPolyData* doubles = chain.Blend->GetOutput();
    vtkPolyData* floats = blendFloat->GetOutput();
    EXPECT_EQ(doubles->GetPoints()->GetDataType(), VTK_DOUBLE);
    ASSERT_EQ(floats->GetPoints()->GetDataType(), VTK_FLOAT);
    ASSERT_EQ(floats->GetNumberOfPoints(), doubles->GetNumberOfPoints());
    EXPECT_LT(MaxPointDistance(floats, doubles), 1e-6 * Diagonal(doubles)) << w[0] << " " << w[1];
    EXPECT_LT(WorstNormalAngle(floats), 1e-3) << w[0] << " " << w[1];
  }

  // Five inputs in float (past the terms' limit: the normals from the blended float points).
  vtkNew<vtkPolyData> five;
  five->DeepCopy(extractFloat->GetOutput());
  for (int k = 3; k < 5; ++k)
  {
    vtkNew<vtkFloatArray> moved;
    moved->DeepCopy(five->GetPointData()->GetArray(Names::Position(k - 3).c_str()));
    moved->SetName(Names::Position(k).c_str());
    five->GetPointData()->AddArray(moved);
  }
  vtkNew<vtkMIMeshBlend> many;
  many->SetInputData(five);
  const std::vector<double> w = { 0.1, 0.2, 0.3, 0.2, 0.2 };
  many->SetWeights(5, w.data());
  many->Update();
  ASSERT_EQ(many->GetLastError(), "");
  EXPECT_EQ(many->GetOutput()->GetPoints()->GetDataType(), VTK_FLOAT);
  EXPECT_LT(WorstNormalAngle(many->GetOutput()), 1e-3);
  // Position(3), Position(4) are copies of 0 and 1: the blend of three with (0.3, 0.4, 0.3).
  const double three[3] = { 0.3, 0.4, 0.3 };
  blendFloat->SetWeights(3, three);
  blendFloat->Update();
  EXPECT_LT(MaxPointDistance(many->GetOutput(), blendFloat->GetOutput()),
    1e-6 * Diagonal(blendFloat->GetOutput()));
}
