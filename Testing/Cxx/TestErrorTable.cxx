// vtkMIMeshErrorTable: the error of every level of a MIMesh against its inputs, on the hand
// and its bent copy (K = 2) fitted to M2 through vtkMIMeshPipeline. Invariants (distances
// >= 0, RMS <= max, M0 has the base mesh's faces, a decimation only where a level has fewer
// faces than its input), agreement with vtkMIMeshSurfaceDistance run directly, one level
// alone, and the refusals with their messages.
#include "TestSupport.h"

#include "vtkMIMeshErrorTable.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshSurfaceDistance.h"

#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mimesh_test;

namespace
{
using T = vtkMIMeshErrorTable;
constexpr int FitLevel = 2;

// The synthetic pair hand, hand_bent and its generated base mesh (Data/SyntheticMeshes.cmake),
// fitted to M2.
vtkSmartPointer<vtkMIMeshPipeline> HandPair()
{
  const std::string file = std::string(MIMESH_MESH_DIR) + "/../hand_bent.base.json";
  auto pipeline = vtkSmartPointer<vtkMIMeshPipeline>::New();
  pipeline->SetBaseFileName(file);
  pipeline->GetFit()->SetLevel(FitLevel);
  EXPECT_TRUE(pipeline->UpdateFit()) << pipeline->GetLastError();
  return pipeline;
}

// The table over the pipeline's MIMesh and its input readers.
vtkSmartPointer<vtkMIMeshErrorTable> ErrorTable(vtkMIMeshPipeline* pipeline, int inputs)
{
  auto table = vtkSmartPointer<vtkMIMeshErrorTable>::New();
  table->SetMIMeshConnection(pipeline->GetHierarchyPort());
  for (int k = 0; k < inputs; ++k)
  {
    table->AddMeshConnection(pipeline->GetInputReader(k)->GetOutputPort());
  }
  return table;
}

double Number(vtkTable* t, vtkIdType row, const char* column)
{
  return t->GetValueByName(row, column).ToDouble();
}
}

TEST(ErrorTable, EveryLevelAndInputHoldsTheInvariants)
{
  auto pipeline = HandPair();
  const int K = pipeline->GetNumberOfInputs();
  ASSERT_EQ(K, 2);
  auto errors = ErrorTable(pipeline, K);
  errors->Update();
  ASSERT_EQ(errors->GetLastError(), "");
  vtkTable* t = errors->GetOutput();
  ASSERT_EQ(t->GetNumberOfColumns(), 10);
  ASSERT_EQ(t->GetNumberOfRows(), K * (FitLevel + 1));
  const vtkIdType baseFaces = pipeline->GetBaseReader()->GetOutput()->GetNumberOfPolys();
  for (vtkIdType row = 0; row < t->GetNumberOfRows(); ++row)
  {
    SCOPED_TRACE("row " + std::to_string(row));
    const int k = t->GetValueByName(row, T::InputColumnName()).ToInt();
    const int level = t->GetValueByName(row, T::LevelColumnName()).ToInt();
    EXPECT_EQ(k, row / (FitLevel + 1)) << "input-major";
    EXPECT_EQ(level, row % (FitLevel + 1));
    const vtkIdType faces = t->GetValueByName(row, T::FacesColumnName()).ToTypeInt64();
    const vtkIdType inputFaces = t->GetValueByName(row, T::InputFacesColumnName()).ToTypeInt64();
    EXPECT_EQ(faces, baseFaces << (2 * level)) << "M^L has 4^L faces per base face";
    EXPECT_EQ(inputFaces, pipeline->GetInputReader(k)->GetOutput()->GetNumberOfPolys());
    const double rms = Number(t, row, T::RMSPercentColumnName());
    const double max = Number(t, row, T::MaxPercentColumnName());
    EXPECT_TRUE(std::isfinite(rms) && std::isfinite(max));
    EXPECT_GE(rms, 0.0);
    EXPECT_LE(rms, max);
    EXPECT_GE(t->GetValueByName(row, T::FoldedFacesColumnName()).ToTypeInt64(), 0);
    if (faces >= inputFaces)
    {
      EXPECT_EQ(t->GetValueByName(row, T::DecimatedFacesColumnName()).ToTypeInt64(), 0);
      continue; // nothing to decimate
    }
    const vtkIdType decimated = t->GetValueByName(row, T::DecimatedFacesColumnName()).ToTypeInt64();
    const double decimatedRMS = Number(t, row, T::DecimatedRMSPercentColumnName());
    EXPECT_GT(decimated, 0);
    EXPECT_LT(decimated, inputFaces);
    EXPECT_GE(decimatedRMS, 0.0);
    EXPECT_LE(decimatedRMS, Number(t, row, T::DecimatedMaxPercentColumnName()));
  }
  EXPECT_NE(errors->GetConvention().find("at least 10 x max(face counts)"), std::string::npos);
}

TEST(ErrorTable, AgreesWithTheSurfaceDistanceRunDirectlyAndMeasuresOneLevelAlone)
{
  auto pipeline = HandPair();
  const int K = pipeline->GetNumberOfInputs();
  const int level = 1, k = 1;
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputConnection(pipeline->GetHierarchyPort());
  extract->SetLevel(level);
  extract->SetTarget(k);
  vtkNew<vtkMIMeshSurfaceDistance> distance;
  distance->SetApproximationConnection(extract->GetOutputPort());
  distance->SetReferenceConnection(pipeline->GetInputReader(k)->GetOutputPort());
  distance->Update();
  ASSERT_EQ(distance->GetLastError(), "");

  auto errors = ErrorTable(pipeline, K);
  errors->SetLevel(level);
  errors->CompareWithDecimationOff();
  errors->Update();
  vtkTable* t = errors->GetOutput();
  ASSERT_EQ(t->GetNumberOfRows(), K) << "one row per input";
  EXPECT_EQ(t->GetValueByName(k, T::LevelColumnName()).ToInt(), level);
  EXPECT_EQ(t->GetValueByName(k, T::FacesColumnName()).ToTypeInt64(),
    extract->GetOutput()->GetNumberOfPolys());
  EXPECT_DOUBLE_EQ(Number(t, k, T::RMSPercentColumnName()), distance->GetRMSPercent());
  EXPECT_DOUBLE_EQ(Number(t, k, T::MaxPercentColumnName()), distance->GetMaxPercent());
  EXPECT_EQ(t->GetValueByName(k, T::FoldedFacesColumnName()).ToTypeInt64(),
    distance->GetNumberOfFoldedFaces());
  EXPECT_EQ(t->GetValueByName(k, T::DecimatedFacesColumnName()).ToTypeInt64(), 0);
  EXPECT_TRUE(std::isnan(Number(t, k, T::DecimatedRMSPercentColumnName())));

  // The same level in the table of every level: the same numbers.
  auto all = ErrorTable(pipeline, K);
  all->Update();
  const vtkIdType row = k * (FitLevel + 1) + level;
  EXPECT_EQ(Number(all->GetOutput(), row, T::RMSPercentColumnName()),
    Number(t, k, T::RMSPercentColumnName()));
}

TEST(ErrorTable, RefusesALevelThatWasNotBuiltAndMissingInputs)
{
  auto pipeline = HandPair();
  auto errors = ErrorTable(pipeline, pipeline->GetNumberOfInputs());
  errors->SetLevel(7);
  {
    MessageCollector messages(errors);
    EXPECT_EQ(errors->GetExecutive()->Update(), 0);
    EXPECT_EQ(messages.Errors,
      std::vector<std::string>{ "level 7 was not built: the MIMesh has levels 0..2" })
      << "one message, the extract's";
    EXPECT_EQ(errors->GetLastError(), "level 7 was not built: the MIMesh has levels 0..2");
    EXPECT_EQ(errors->GetOutput()->GetNumberOfRows(), 0);
  }
  auto one = ErrorTable(pipeline, 1);
  MessageCollector messages(one);
  EXPECT_EQ(one->GetExecutive()->Update(), 0);
  EXPECT_EQ(
    messages.Errors, std::vector<std::string>{ "the MIMesh has 2 inputs, 1 mesh was given" });
  EXPECT_EQ(one->GetOutput()->GetNumberOfRows(), 0);
}
