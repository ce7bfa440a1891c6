// vtkMIMeshSelfIntersections: the triangles of a mesh that cross another, counted exactly on
// hand-made cases (crossing, touching, folded, degenerate), none on closed clean surfaces, the
// same on real meshes in any face order, and each refusal with its reason.
#include "TestSupport.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshSelfIntersections.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

using namespace mimesh_test;

namespace
{
vtkSmartPointer<vtkPolyData> Soup(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::vector<vtkIdType>>& polygons)
{
  vtkNew<vtkPoints> p;
  for (const auto& x : points)
  {
    p->InsertNextPoint(x.data());
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& ids : polygons)
  {
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(p);
  mesh->SetPolys(cells);
  return mesh;
}

vtkIdType Count(vtkPolyData* mesh, vtkDataArray* points = nullptr)
{
  vtkNew<vtkMIMeshSelfIntersections> test;
  const vtkIdType n = test->Count(mesh, points);
  EXPECT_EQ(n < 0, !test->GetLastError().empty()) << test->GetLastError();
  return n;
}
}

TEST(SelfIntersections, CountsTheTrianglesThatCrossAnotherExactly)
{
  // A triangle in z = 0 and one piercing it: both count.
  EXPECT_EQ(Count(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.2, 0.2, -1 }, { 0.2, 0.2, 1 },
                         { 0.3, 0.3, 1 } },
              { { 0, 1, 2 }, { 3, 4, 5 } })),
    2);
  // The same two apart, and a third piercing only the first: two of three count.
  EXPECT_EQ(Count(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 5, 5, -1 }, { 5, 5, 1 },
                         { 5.1, 5.1, 1 }, { 0.2, 0.2, -1 }, { 0.2, 0.2, 1 }, { 0.3, 0.3, 1 } },
              { { 0, 1, 2 }, { 3, 4, 5 }, { 6, 7, 8 } })),
    2);
  // Two triangles on a shared edge, at an angle (a fan, a fold that does not overlap) and on a
  // shared vertex only: touching is not crossing.
  EXPECT_EQ(Count(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0.5 } },
              { { 0, 1, 2 }, { 1, 0, 3 } })),
    0);
  EXPECT_EQ(Count(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { -1, 0, 0.1 }, { 0, -1, 0.2 } },
              { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 3, 4 } })),
    0);
  // A shared edge folded flat onto itself (the second triangle lies over the first): both.
  EXPECT_EQ(Count(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.5, 0.5, 0 } },
              { { 0, 1, 2 }, { 1, 0, 3 } })),
    2);
  // A degenerate triangle (three points on a line) counts, alone.
  EXPECT_EQ(Count(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } }, { { 0, 1, 2 } })), 1);
}

TEST(SelfIntersections, ClosedSurfacesCrossNowhereUntilAPointIsPushedThrough)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  vtkPolyData* mesh = sphere->GetOutput();
  EXPECT_EQ(Count(mesh), 0);
  EXPECT_EQ(Count(OctahedronMesh()), 0);
  // The north pole (point 0) pushed through the south side: its fan crosses it.
  vtkNew<vtkDoubleArray> moved;
  moved->DeepCopy(mesh->GetPoints()->GetData());
  moved->SetTuple3(0, 0.0, 0.0, -0.9);
  const vtkIdType crossing = Count(mesh, moved);
  EXPECT_GT(crossing, 0);
  EXPECT_LE(crossing, mesh->GetNumberOfPolys());
  // The real inputs are not all clean (the cow's mouth and legs touch): whatever a mesh's
  // count, it is the count of its triangles, in whatever order they come.
  for (const char* name : { "cow", "bull", "triceratops" })
  {
    vtkNew<vtkMIMeshReader> reader;
    reader->SetFileName(Mesh(name).c_str());
    reader->Update();
    vtkPolyData* input = reader->GetOutput();
    vtkNew<vtkCellArray> reversed;
    for (vtkIdType c = input->GetNumberOfPolys() - 1; c >= 0; --c)
    {
      vtkIdType size;
      const vtkIdType* ids;
      input->GetPolys()->GetCellAtId(c, size, ids);
      const vtkIdType turned[3] = { ids[1], ids[2], ids[0] };
      reversed->InsertNextCell(3, turned);
    }
    vtkNew<vtkPolyData> shuffled;
    shuffled->SetPoints(input->GetPoints());
    shuffled->SetPolys(reversed);
    const vtkIdType n = Count(input);
    EXPECT_GE(n, 0) << name;
    EXPECT_LT(n, input->GetNumberOfPolys() / 20) << name;
    EXPECT_EQ(Count(shuffled), n) << name;
  }
}

TEST(SelfIntersections, RefusesWhatIsNotAnOrientedTriangleMeshSayingWhy)
{
  auto refusal = [](vtkPolyData* mesh, vtkDataArray* points = nullptr)
  {
    vtkNew<vtkMIMeshSelfIntersections> test;
    EXPECT_EQ(test->Count(mesh, points), -1);
    return test->GetLastError();
  };
  EXPECT_EQ(refusal(nullptr), "no mesh");
  EXPECT_EQ(
    refusal(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } }, { { 0, 1, 2, 3 } })),
    "polygon 0 has 4 vertices, not 3");
  const std::string nonManifold =
    "the triangles do not form an oriented manifold mesh (an edge shared by more than two "
    "triangles, or by two of opposite orientations)";
  EXPECT_EQ(refusal(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
              { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } })),
    nonManifold);
  EXPECT_EQ(refusal(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 } },
              { { 0, 1, 2 }, { 0, 1, 3 } })),
    nonManifold);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(Soup({ { 0, 0, 0 }, { 1, nan, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 } })),
    "point 1 is not finite");
  EXPECT_EQ(refusal(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 5 } })),
    "triangle 0 uses point 5, which does not exist");
  vtkNew<vtkDoubleArray> two;
  two->SetNumberOfComponents(3);
  two->SetNumberOfTuples(2);
  EXPECT_EQ(refusal(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 } }), two),
    "the points are not 3 components for each of the mesh's 3 points");
}
