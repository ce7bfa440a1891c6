// The parameterization's refusals word for word (vtkMIMeshParameterize), its warning or
// failure on flipped triangles, its progress and abort, on the octahedron fixtures of
// TestParameterizeFixture.h.
#include "TestParameterizeFixture.h"
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace mimesh_test;
using Names = vtkMIMeshArrayNames;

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
