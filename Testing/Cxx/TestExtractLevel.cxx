// The extract of one level (vtkMIMeshExtractLevel) from the one pipeline's MIMesh: its
// refusals word for word, and its single-precision output.
#include "TestFitSupport.h"
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshHierarchy.h"

#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

using namespace mimesh_test;
using Names = vtkMIMeshArrayNames;

TEST(Hierarchy, ExtractRefusesALevelBeyondTheFitAndAMissingTarget)
{
  Fitted f = Fit(HandTripleBaseFile(), 2);
  vtkMIMeshExtractLevel* extract = f.Pipeline->GetExtract();
  auto run = [&](int level, int target)
  {
    extract->SetLevel(level);
    extract->SetTarget(target);
    MessageCollector messages(extract);
    const int status = extract->GetExecutive()->Update();
    EXPECT_EQ(status == 1, messages.Errors.empty());
    if (status != 1)
    {
      EXPECT_EQ(extract->GetOutput()->GetNumberOfPoints(), 0);
    }
    return messages.Errors;
  };
  using Errors = std::vector<std::string>;
  EXPECT_EQ(run(2, 2), Errors{});
  EXPECT_EQ(extract->GetOutput()->GetNumberOfPolys(), 4 * 16);
  EXPECT_EQ(run(3, 0), Errors{ "level 3 was not built: the MIMesh has levels 0..2" });
  EXPECT_EQ(run(2, 3), Errors{ "target 3 does not exist: the MIMesh has 3 inputs" });
  EXPECT_EQ(run(0, 0), Errors{});
  EXPECT_EQ(extract->GetOutput()->GetNumberOfPolys(), 4);
  // A fit to level 0 is the base mesh with its K positions.
  f.Fit->SetLevel(0);
  EXPECT_EQ(run(1, 0), Errors{ "level 1 was not built: the MIMesh has levels 0..0" });
  EXPECT_EQ(run(0, 1), Errors{});
  EXPECT_EQ(extract->GetOutput()->GetNumberOfPoints(), 4);
}

TEST(Hierarchy, ExtractInSinglePrecisionRoundsTheDoublePositions)
{
  Fitted f = Fit(HandTripleBaseFile(), 2);
  vtkMIMeshExtractLevel* extract = f.Pipeline->GetExtract();
  extract->SetLevel(2);
  extract->SetTarget(1);
  extract->SetAlignmentToSimilarity(); // the mapped positions are rounded too
  EXPECT_EQ(extract->GetOutputPointsPrecision(), vtkAlgorithm::DEFAULT_PRECISION);
  auto run = [&](int precision)
  {
    extract->SetOutputPointsPrecision(precision);
    extract->Update();
    EXPECT_EQ(extract->GetLastError(), "");
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(extract->GetOutput());
    return copy;
  };
  vtkSmartPointer<vtkPolyData> byDefault = run(vtkAlgorithm::DEFAULT_PRECISION),
                               doubles = run(vtkAlgorithm::DOUBLE_PRECISION),
                               floats = run(vtkAlgorithm::SINGLE_PRECISION);
  EXPECT_EQ(byDefault->GetPoints()->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(doubles->GetPoints()->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(floats->GetPoints()->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(
    floats->GetPoints()->GetData(), floats->GetPointData()->GetArray(Names::Position(1).c_str()));
  for (int k = 0; k < 3; ++k)
  {
    const std::string name = Names::Position(k);
    auto* d = vtkDoubleArray::SafeDownCast(doubles->GetPointData()->GetArray(name.c_str()));
    auto* d0 = vtkDoubleArray::SafeDownCast(byDefault->GetPointData()->GetArray(name.c_str()));
    auto* s = vtkFloatArray::SafeDownCast(floats->GetPointData()->GetArray(name.c_str()));
    ASSERT_NE(d, nullptr) << name;
    ASSERT_NE(d0, nullptr) << name;
    ASSERT_NE(s, nullptr) << name;
    ASSERT_EQ(s->GetNumberOfValues(), d->GetNumberOfValues());
    vtkIdType different = 0, unrounded = 0;
    for (vtkIdType i = 0; i < d->GetNumberOfValues(); ++i)
    {
      different += d->GetValue(i) != d0->GetValue(i);
      unrounded += s->GetValue(i) != static_cast<float>(d->GetValue(i));
    }
    EXPECT_EQ(different, 0) << name;
    EXPECT_EQ(unrounded, 0) << name;
  }
  // The other arrays keep their types.
  EXPECT_NE(
    vtkDoubleArray::SafeDownCast(floats->GetPointData()->GetArray(Names::BaseCoordinates())),
    nullptr);
  EXPECT_NE(
    vtkDoubleArray::SafeDownCast(floats->GetFieldData()->GetArray(Names::Alignment())), nullptr);
}
