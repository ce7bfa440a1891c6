// The mesh check on every real mesh and on hand-made defective meshes: each refusal's
// message is checked word for word, and a refusal fails the pipeline.
#include "TestSupport.h"

#include "vtkMIMeshCheck.h"
#include "vtkMIMeshReader.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

using namespace mimesh_test;

namespace
{
struct Checked
{
  bool Succeeded;
  std::string Report;
  vtkMIMeshCheck::Result Result;
  std::vector<std::string> Errors, Warnings;
  vtkIdType OutputFaces;
};

Checked Check(const std::string& file, bool require = true)
{
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkMIMeshCheck> check;
  check->SetRequireMorphable(require);
  check->SetInputConnection(reader->GetOutputPort());
  MessageCollector messages(check);
  const int ok = check->GetExecutive()->Update();
  return { ok == 1, check->GetReport(), check->GetResult(), messages.Errors, messages.Warnings,
    check->GetOutput()->GetNumberOfPolys() };
}
} // namespace

TEST(MeshCheck, RealGenusZeroMeshesPass)
{
  struct Expected
  {
    const char* Name;
    vtkIdType Points, Faces, Edges;
  };
  // E = 3F/2 for a closed triangle mesh; V - E + F = 2 for genus 0.
  for (const Expected& e : { Expected{ "cow", 2904, 5804, 8706 }, Expected{ "bull", 6200, 12396, 18594 },
         Expected{ "triceratops", 2832, 5660, 8490 }, Expected{ "homer", 4930, 9856, 14784 },
         Expected{ "hand", 1197, 2390, 3585 }, Expected{ "cactus", 620, 1236, 1854 } })
  {
    const Checked c = Check(Mesh(e.Name));
    EXPECT_TRUE(c.Succeeded) << e.Name << ": " << c.Report;
    EXPECT_TRUE(c.Errors.empty()) << e.Name;
    const auto& r = c.Result;
    EXPECT_EQ(r.Points, e.Points) << e.Name;
    EXPECT_EQ(r.Faces, e.Faces) << e.Name;
    EXPECT_EQ(r.Edges, e.Edges) << e.Name;
    EXPECT_EQ(r.EulerCharacteristic, 2) << e.Name;
    EXPECT_EQ(r.Genus, 0) << e.Name;
    EXPECT_EQ(r.Components, 1) << e.Name;
    EXPECT_EQ(r.BoundaryEdges, 0) << e.Name;
    EXPECT_EQ(r.NonManifoldEdges + r.NonManifoldVertices + r.MisorientedEdges, 0) << e.Name;
    EXPECT_EQ(r.DegenerateFaces, 0) << e.Name;
    EXPECT_EQ(c.OutputFaces, e.Faces) << e.Name;
  }
  EXPECT_EQ(Check(Mesh("bull")).Report,
    "bull.off: ok: 6200 vertices, 12396 triangles, closed, manifold, 1 component, genus 0");
}

TEST(MeshCheck, CowsDuplicateVertexIsAWarningNotARefusal)
{
  const Checked c = Check(Mesh("cow"));
  EXPECT_TRUE(c.Succeeded);
  EXPECT_EQ(c.Result.DuplicatePoints, 1);
  EXPECT_EQ(c.Report,
    "cow.off: ok: 2904 vertices, 5804 triangles, closed, manifold, 1 component, genus 0; "
    "warning: 1 duplicate vertex (first: vertices 44 and 2903 at the same position)");
  ASSERT_EQ(c.Warnings.size(), 1u);
}

TEST(MeshCheck, RealMeshesThatMustBeRefused)
{
  struct Expected
  {
    const char* Name;
    const char* Report;
  };
  for (const Expected& e : {
         Expected{ "elephant", "elephant.off: genus 3, the method needs genus 0" },
         Expected{ "elk", "elk.off: genus 1, the method needs genus 0" },
         Expected{ "mushroom",
           "mushroom.off: 64 boundary edges in 1 loop (first: edge 137-2048), the method needs a "
           "closed surface" },
         Expected{ "pig",
           "pig.off: 55 boundary edges in 7 loops (first: edge 0-2), the method needs a closed "
           "surface" } })
  {
    const Checked c = Check(Mesh(e.Name));
    EXPECT_FALSE(c.Succeeded) << e.Name;
    EXPECT_EQ(c.Report, e.Report);
    ASSERT_EQ(c.Errors.size(), 1u) << e.Name << ": exactly one error";
    EXPECT_EQ(c.Errors[0], e.Report);
    EXPECT_EQ(c.OutputFaces, 0) << e.Name << ": nothing passes a refusal";
  }
  EXPECT_EQ(Check(Mesh("elephant")).Result.EulerCharacteristic, -4);
}

TEST(MeshCheck, HandMadeDefects)
{
  struct Expected
  {
    const char* File;
    const char* Report;
  };
  for (const Expected& e : {
         Expected{ "nonmanifold_edge.off",
           "nonmanifold_edge.off: 1 non-manifold edge (first: edge 0-1 in 3 faces), the method "
           "needs a manifold surface; 2 boundary edges in 1 loop (first: edge 0-4), the method needs "
           "a closed surface" },
         Expected{ "bowtie_vertex.off",
           "bowtie_vertex.off: 1 non-manifold vertex (first: vertex 0, where 2 fans of faces meet), "
           "the method needs a manifold surface" },
         Expected{ "two_components.off",
           "two_components.off: 2 connected components, the method needs one connected surface" },
         Expected{ "degenerate_face.off",
           "degenerate_face.off: 1 degenerate face (first: face 3, zero area), the method needs "
           "non-degenerate triangles" },
         Expected{ "misoriented_face.off",
           "misoriented_face.off: 3 edges whose two faces are oriented inconsistently (first: edge "
           "0-2), the method needs a consistently oriented surface" },
         Expected{ "open_triangle_fan.off",
           "open_triangle_fan.off: 3 boundary edges in 1 loop (first: edge 1-2), the method needs a "
           "closed surface" },
         Expected{ "torus_4x4.off", "torus_4x4.off: genus 1, the method needs genus 0" } })
  {
    const Checked c = Check(TestData(std::string("Meshes/") + e.File));
    EXPECT_FALSE(c.Succeeded) << e.File;
    EXPECT_EQ(c.Report, e.Report);
    ASSERT_EQ(c.Errors.size(), 1u) << e.File;
    EXPECT_EQ(c.Errors[0], e.Report);
  }
}

TEST(MeshCheck, ReportOnlyModeDoesNotFail)
{
  const Checked c = Check(TestData("Meshes/torus_4x4.off"), /*require=*/false);
  EXPECT_TRUE(c.Succeeded);
  EXPECT_TRUE(c.Errors.empty());
  EXPECT_EQ(c.Result.Genus, 1);
  EXPECT_EQ(c.OutputFaces, 32);
}

TEST(MeshCheck, PolygonsAreTriangulatedWithAWarning)
{
  const Checked c = Check(TestData("Meshes/ok_cube_quads.off"));
  EXPECT_TRUE(c.Succeeded) << c.Report;
  EXPECT_EQ(c.Result.NonTriangles, 6);
  EXPECT_EQ(c.Result.Faces, 12);
  EXPECT_EQ(c.OutputFaces, 12);
  ASSERT_EQ(c.Warnings.size(), 1u);
  EXPECT_EQ(c.Warnings[0], "ok_cube_quads.off: 6 faces were not triangles and got triangulated");
}

TEST(MeshCheck, TetrahedronCounts)
{
  const Checked c = Check(TestData("Meshes/ok_tetrahedron.off"));
  EXPECT_TRUE(c.Succeeded);
  EXPECT_EQ(c.Report, "ok_tetrahedron.off: ok: 4 vertices, 4 triangles, closed, manifold, 1 component, genus 0");
  EXPECT_EQ(c.Result.Edges, 6);
  EXPECT_TRUE(c.Warnings.empty());
}

TEST(MeshCheck, MeshNameOverridesTheFileName)
{
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(TestData("Meshes/torus_4x4.off").c_str());
  vtkNew<vtkMIMeshCheck> check;
  check->SetMeshName("my torus");
  check->SetInputConnection(reader->GetOutputPort());
  MessageCollector messages(check);
  check->Update();
  EXPECT_EQ(check->GetReport(), "my torus: genus 1, the method needs genus 0");
}

// Analyze keeps its result with the mesh's arrays: a shallow copy is not checked again, and
// a change to the points or the polys (with Modified, as VTK asks) is checked again.
TEST(MeshCheck, AnalyzeKeepsItsResultOnlyWhileTheArraysAreUnchanged)
{
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(Mesh("cow").c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  const vtkMIMeshCheck::Result first = vtkMIMeshCheck::Analyze(mesh);
  ASSERT_TRUE(first.IsMorphable());
  EXPECT_TRUE(mesh->GetPoints()->GetData()->GetInformation()->Has(vtkMIMeshCheck::ANALYSIS()));

  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(mesh);
  const vtkMIMeshCheck::Result again = vtkMIMeshCheck::Analyze(copy);
  EXPECT_EQ(again.Summary(), first.Summary());
  EXPECT_EQ(again.DuplicatePoints, first.DuplicatePoints);
  // Topology only is a check of its own.
  EXPECT_EQ(vtkMIMeshCheck::Analyze(copy, false).DuplicatePoints, 0);

  // Point 1 moved onto point 0: one more pair of duplicate points.
  double p[3];
  copy->GetPoint(0, p);
  copy->GetPoints()->SetPoint(1, p);
  copy->GetPoints()->Modified();
  EXPECT_EQ(vtkMIMeshCheck::Analyze(copy).DuplicatePoints, first.DuplicatePoints + 1);
  EXPECT_EQ(vtkMIMeshCheck::Analyze(mesh).DuplicatePoints, first.DuplicatePoints + 1)
    << "the original shares the moved point";

  // One face turned over: no longer a consistently oriented surface.
  vtkNew<vtkPolyData> turned;
  turned->DeepCopy(mesh);
  vtkIdType npts;
  const vtkIdType* pts;
  turned->GetPolys()->GetCellAtId(0, npts, pts);
  const vtkIdType flipped[3] = { pts[0], pts[2], pts[1] };
  turned->GetPolys()->ReplaceCellAtId(0, 3, flipped);
  turned->GetPolys()->Modified();
  EXPECT_FALSE(vtkMIMeshCheck::Analyze(turned).IsMorphable());
}
