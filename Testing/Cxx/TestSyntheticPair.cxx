// Synthetic ground-truth pairs: the three meshes the build makes (Data/SyntheticMeshes.cmake)
// and vtkMIMeshSyntheticPair itself. S^2 must be a closed genus-0 mesh tessellated unlike
// S^1, every true preimage must lie on S^1, D must map it onto its S^2 vertex, the sidecar
// alone must be enough to apply D, and two runs must agree bit for bit. Each pair's base
// mesh (NAME.base.json) must match its vertices through the truth and partition both inputs.
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseMeshReader.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshExactGeodesic.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshSyntheticPair.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

using namespace mimesh_test;

namespace
{
struct Case
{
  const char* Name;  // the generated mesh, NAME.off with NAME.json
  const char* Input; // S^1
  int Deformation;
  double Amount;
};

// The cases of Data/SyntheticMeshes.cmake.
const Case Cases[] = { { "hand_bent", "hand", vtkMIMeshSyntheticPair::BEND, 40.0 },
  { "homer_twisted", "homer", vtkMIMeshSyntheticPair::TWIST, 45.0 },
  { "cactus_scaled", "cactus", vtkMIMeshSyntheticPair::SCALE, 30.0 } };

vtkSmartPointer<vtkPolyData> Read(const std::string& file)
{
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  return reader->GetOutput();
}

struct Made
{
  vtkSmartPointer<vtkPolyData> S1, S2;
  vtkSmartPointer<vtkMIMeshSyntheticPair> Pair;
};

nlohmann::json Sidecar(const Case& c);

// The filter as the build ran it: the same parameters and the same kept vertices (the base
// mesh's corners, chosen on S^1 first; recorded in the sidecar).
Made MakePair(const Case& c)
{
  Made m;
  m.S1 = Read(Mesh(c.Input));
  m.Pair = vtkSmartPointer<vtkMIMeshSyntheticPair>::New();
  m.Pair->SetInputData(m.S1);
  m.Pair->SetDeformation(c.Deformation);
  m.Pair->SetAmount(c.Amount);
  const nlohmann::json sidecar = Sidecar(c);
  if (sidecar.is_object() && sidecar.contains("kept_vertices"))
  {
    m.Pair->SetKeptVertices(sidecar["kept_vertices"].get<std::vector<vtkIdType>>());
  }
  m.Pair->Update();
  m.S2 = m.Pair->GetOutput();
  return m;
}

double Diagonal(vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  const double lo[3] = { b[0], b[2], b[4] }, hi[3] = { b[1], b[3], b[5] };
  return std::sqrt(vtkMath::Distance2BetweenPoints(lo, hi));
}

std::vector<vtkIdType> Connectivity(vtkPolyData* mesh)
{
  vtkNew<vtkIdTypeArray> ids;
  mesh->GetPolys()->ExportLegacyFormat(ids);
  return std::vector<vtkIdType>(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfValues());
}

std::vector<double> Coordinates(vtkDataArray* array)
{
  std::vector<double> out(array->GetNumberOfValues());
  for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
  {
    out[i] = array->GetComponent(
      i / array->GetNumberOfComponents(), static_cast<int>(i % array->GetNumberOfComponents()));
  }
  return out;
}

vtkDataArray* Preimages(vtkPolyData* s2)
{
  return s2->GetPointData()->GetArray(vtkMIMeshArrayNames::TruePreimage());
}

std::string BaseMeshFile(const Case& c)
{
  return std::string(MIMESH_MESH_DIR) + "/../" + c.Name + ".base.json";
}

nlohmann::json Sidecar(const Case& c)
{
  std::ifstream in(std::string(MIMESH_MESH_DIR) + "/" + c.Name + ".json");
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

void ExpectMorphable(vtkPolyData* mesh, const std::string& what)
{
  const vtkMIMeshCheck::Result r = vtkMIMeshCheck::Analyze(mesh);
  EXPECT_TRUE(r.IsMorphable()) << what << ": " << r.Defects();
  EXPECT_EQ(r.Genus, 0) << what;
  EXPECT_EQ(r.Components, 1) << what;
  EXPECT_EQ(r.BoundaryEdges, 0) << what;
  EXPECT_EQ(r.NonManifoldEdges + r.NonManifoldVertices + r.MisorientedEdges, 0) << what;
  EXPECT_EQ(r.EulerCharacteristic, 2) << what;
  EXPECT_EQ(r.UnusedPoints, 0) << what;
}
} // namespace

TEST(SyntheticPair, GeneratedFilesAreWhatTheFilterMakes)
{
  for (const Case& c : Cases)
  {
    const std::string file = Mesh(c.Name);
    ASSERT_TRUE(Exists(file)) << file << " is missing: build the target mimesh_synthetic_meshes";
    const vtkSmartPointer<vtkPolyData> generated = Read(file);
    const Made m = MakePair(c);
    ASSERT_TRUE(m.Pair->GetHasReferenceFrame()) << c.Name;
    EXPECT_EQ(Connectivity(generated), Connectivity(m.S2)) << c.Name;
    // 17 significant digits in the OFF file: the coordinates read back exactly.
    EXPECT_EQ(
      Coordinates(generated->GetPoints()->GetData()), Coordinates(m.S2->GetPoints()->GetData()))
      << c.Name;

    const nlohmann::json sidecar = Sidecar(c);
    ASSERT_TRUE(sidecar.is_object()) << c.Name << ".json does not parse";
    EXPECT_EQ(sidecar.value("source", ""), std::string(c.Input) + ".off");
    EXPECT_EQ(
      sidecar.value("deformation", ""), vtkMIMeshSyntheticPair::GetDeformationName(c.Deformation));
    EXPECT_EQ(sidecar.value("amount", 0.0), c.Amount);
    EXPECT_EQ(sidecar.value("edge_length_factor", 0.0), 1.3);
    EXPECT_EQ(sidecar.value("iterations", 0), 3);
    EXPECT_EQ(sidecar.value("cgal_version", ""), vtkMIMeshSyntheticPair::GetCGALVersion());
    EXPECT_EQ(sidecar.value("output_vertices", vtkIdType(-1)), generated->GetNumberOfPoints());
    double bounds[6];
    m.Pair->GetReferenceBounds(bounds);
    ASSERT_EQ(sidecar["reference_bounds"].size(), 6u) << c.Name;
    for (int i = 0; i < 6; ++i)
    {
      EXPECT_EQ(sidecar["reference_bounds"][i].get<double>(), bounds[i]) << c.Name << " " << i;
    }
  }
}

TEST(SyntheticPair, OutputIsClosedManifoldGenusZero)
{
  for (const Case& c : Cases)
  {
    const Made m = MakePair(c);
    ExpectMorphable(m.S2, std::string(c.Name) + " (filter)");
    ExpectMorphable(Read(Mesh(c.Name)), std::string(c.Name) + ".off");
  }
}

TEST(SyntheticPair, TessellationDiffersByAtLeastTenPercent)
{
  for (const Case& c : Cases)
  {
    const Made m = MakePair(c);
    const double v1 = static_cast<double>(m.S1->GetNumberOfPoints());
    const double v2 = static_cast<double>(m.S2->GetNumberOfPoints());
    EXPECT_GE(std::abs(v2 - v1), 0.1 * v1) << c.Name << ": " << v1 << " and " << v2 << " vertices";
    // The remeshing really ran: the target is 1.3 times S^1's mean edge length, and S^2's
    // edges are close to it.
    EXPECT_NEAR(m.Pair->GetTargetEdgeLength(), 1.3 * m.Pair->GetInputMeanEdgeLength(), 1e-12);
    double sum = 0.0;
    const vtkIdType nf = m.S2->GetNumberOfPolys();
    vtkDataArray* pre = Preimages(m.S2);
    for (vtkIdType f = 0; f < nf; ++f)
    {
      const vtkIdType* pts;
      vtkIdType npts;
      m.S2->GetPolys()->GetCellAtId(f, npts, pts);
      for (int i = 0; i < 3; ++i)
      {
        double a[3], b[3];
        pre->GetTuple(pts[i], a);
        pre->GetTuple(pts[(i + 1) % 3], b);
        sum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      }
    }
    const double meanOnS1 = sum / (3.0 * static_cast<double>(nf));
    EXPECT_NEAR(meanOnS1 / m.Pair->GetTargetEdgeLength(), 1.0, 0.25) << c.Name;
  }
}

TEST(SyntheticPair, TruePreimagesLieOnTheInput)
{
  for (const Case& c : Cases)
  {
    const Made m = MakePair(c);
    vtkDataArray* pre = Preimages(m.S2);
    ASSERT_NE(pre, nullptr) << c.Name;
    ASSERT_EQ(pre->GetNumberOfComponents(), 3) << c.Name;
    ASSERT_EQ(pre->GetNumberOfTuples(), m.S2->GetNumberOfPoints()) << c.Name;
    EXPECT_STREQ(pre->GetClassName(), "vtkDoubleArray");
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(m.S1);
    locator->BuildLocator();
    vtkNew<vtkGenericCell> cell;
    double worst = 0.0;
    for (vtkIdType v = 0; v < pre->GetNumberOfTuples(); ++v)
    {
      double x[3], closest[3], d2;
      vtkIdType cellId;
      int subId;
      pre->GetTuple(v, x);
      locator->FindClosestPoint(x, closest, cell, cellId, subId, d2);
      worst = std::max(worst, std::sqrt(d2));
    }
    EXPECT_LT(worst, 1e-6 * Diagonal(m.S1)) << c.Name << ": worst distance " << worst;
  }
}

TEST(SyntheticPair, DeformingTheTruePreimageGivesTheVertex)
{
  for (const Case& c : Cases)
  {
    const Made m = MakePair(c);
    // D from the filter, and D from the sidecar's parameters alone, on the file's points.
    const vtkSmartPointer<vtkPolyData> generated = Read(Mesh(c.Name));
    const nlohmann::json sidecar = Sidecar(c);
    ASSERT_TRUE(sidecar.is_object()) << c.Name;
    double bounds[6];
    for (int i = 0; i < 6; ++i)
    {
      bounds[i] = sidecar["reference_bounds"][i].get<double>();
    }
    const int deformation = vtkMIMeshSyntheticPair::GetDeformationFromName(
      sidecar["deformation"].get<std::string>().c_str());
    const double amount = sidecar["amount"].get<double>();
    ASSERT_EQ(generated->GetNumberOfPoints(), m.S2->GetNumberOfPoints()) << c.Name;

    vtkDataArray* pre = Preimages(m.S2);
    const double tolerance = 1e-9 * Diagonal(m.S1);
    double worst = 0.0, worstFile = 0.0, moved = 0.0;
    for (vtkIdType v = 0; v < m.S2->GetNumberOfPoints(); ++v)
    {
      double x[3], y[3], ySidecar[3], p[3], q[3];
      pre->GetTuple(v, x);
      ASSERT_TRUE(m.Pair->Deform(x, y));
      ASSERT_TRUE(
        vtkMIMeshSyntheticPair::ApplyDeformation(deformation, amount, bounds, x, ySidecar));
      m.S2->GetPoint(v, p);
      generated->GetPoint(v, q);
      worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(y, p)));
      worstFile = std::max(worstFile, std::sqrt(vtkMath::Distance2BetweenPoints(ySidecar, q)));
      moved = std::max(moved, std::sqrt(vtkMath::Distance2BetweenPoints(x, p)));
    }
    EXPECT_LE(worst, tolerance) << c.Name;
    EXPECT_LE(worstFile, tolerance) << c.Name;
    // D is not the identity: the largest displacement is a visible part of the diagonal
    // (homer, thin about its twist axis, moves least: 4.7%).
    EXPECT_GT(moved, 0.02 * Diagonal(m.S1)) << c.Name;
  }
}

TEST(SyntheticPair, TwoRunsGiveIdenticalOutput)
{
  for (const Case& c : Cases)
  {
    const Made a = MakePair(c);
    const Made b = MakePair(c);
    EXPECT_EQ(Connectivity(a.S2), Connectivity(b.S2)) << c.Name;
    EXPECT_EQ(Coordinates(a.S2->GetPoints()->GetData()), Coordinates(b.S2->GetPoints()->GetData()))
      << c.Name;
    EXPECT_EQ(Coordinates(Preimages(a.S2)), Coordinates(Preimages(b.S2))) << c.Name;
    // The same filter again, after a change that forces re-execution.
    const std::vector<double> first = Coordinates(a.S2->GetPoints()->GetData());
    a.Pair->Modified();
    a.Pair->Update();
    EXPECT_EQ(Coordinates(a.Pair->GetOutput()->GetPoints()->GetData()), first) << c.Name;
  }
}

TEST(SyntheticPair, DeformationFormulas)
{
  using P = vtkMIMeshSyntheticPair;
  // Box [0,4] x [0,2] x [0,1]: longest axis x, middle y, shortest z; centre (2, 1, 0.5).
  const double box[6] = { 0, 4, 0, 2, 0, 1 };
  int axes[3];
  P::SortAxesByExtent(box, axes);
  EXPECT_EQ(axes[0], 0);
  EXPECT_EQ(axes[1], 1);
  EXPECT_EQ(axes[2], 2);
  const double tie[6] = { 0, 1, 0, 3, 0, 3 };
  P::SortAxesByExtent(tie, axes);
  EXPECT_EQ(axes[0], 1) << "ties go to the lower index";
  EXPECT_EQ(axes[1], 2);
  EXPECT_EQ(axes[2], 0);

  const double pi = vtkMath::Pi();
  const double centre[3] = { 2, 1, 0.5 };
  double y[3];
  for (int d = P::BEND; d <= P::SCALE; ++d)
  {
    ASSERT_TRUE(P::ApplyDeformation(d, 30.0, box, centre, y));
    EXPECT_DOUBLE_EQ(y[0], 2.0) << "the centre stays";
    EXPECT_DOUBLE_EQ(y[1], 1.0);
    EXPECT_DOUBLE_EQ(y[2], 0.5);
  }
  // BEND 40: the end x = 4 of the centre line turns by +20 degrees about z through the centre.
  const double end[3] = { 4, 1, 0.5 };
  ASSERT_TRUE(P::ApplyDeformation(P::BEND, 40.0, box, end, y));
  EXPECT_NEAR(y[0], 2 + 2 * std::cos(20 * pi / 180), 1e-15);
  EXPECT_NEAR(y[1], 1 + 2 * std::sin(20 * pi / 180), 1e-15);
  EXPECT_NEAR(y[2], 0.5, 1e-15);
  const double start[3] = { 0, 1, 0.5 };
  ASSERT_TRUE(P::ApplyDeformation(P::BEND, 40.0, box, start, y));
  EXPECT_NEAR(y[0], 2 - 2 * std::cos(20 * pi / 180), 1e-15);
  EXPECT_NEAR(y[1], 1 + 2 * std::sin(20 * pi / 180), 1e-15) << "both ends bend the same way";
  // TWIST 90: at x = 4 the cross-section turns by +45 degrees about x.
  const double corner[3] = { 4, 2, 0.5 };
  ASSERT_TRUE(P::ApplyDeformation(P::TWIST, 90.0, box, corner, y));
  EXPECT_NEAR(y[0], 4, 1e-15);
  EXPECT_NEAR(y[1], 1 + std::cos(45 * pi / 180), 1e-15);
  EXPECT_NEAR(y[2], 0.5 + std::sin(45 * pi / 180), 1e-15);
  // SCALE 30: 1.3 along x, 0.85 across.
  const double far[3] = { 4, 2, 1 };
  ASSERT_TRUE(P::ApplyDeformation(P::SCALE, 30.0, box, far, y));
  EXPECT_DOUBLE_EQ(y[0], 2 + 1.3 * 2);
  EXPECT_DOUBLE_EQ(y[1], 1 + 0.85 * 1);
  EXPECT_DOUBLE_EQ(y[2], 0.5 + 0.85 * 0.5);

  // Refused: amounts out of range, a flat box; the point is copied.
  const double flat[6] = { 0, 4, 0, 2, 1, 1 };
  EXPECT_FALSE(P::ApplyDeformation(P::SCALE, 200.0, box, far, y));
  EXPECT_FALSE(P::ApplyDeformation(P::BEND, 91.0, box, far, y));
  EXPECT_FALSE(P::ApplyDeformation(P::TWIST, 30.0, flat, far, y));
  EXPECT_EQ(y[0], 4.0);
  EXPECT_EQ(y[2], 1.0);
  EXPECT_EQ(P::ValidateParameters(P::TWIST, -360.0), "");
  EXPECT_EQ(P::ValidateParameters(P::TWIST, 361.0),
    "Amount 361 is out of range for twist: it needs |Amount| <= 360 (degrees)");
  EXPECT_EQ(P::ValidateParameters(P::SCALE, -100.0),
    "Amount -100 is out of range for scale: it needs -100 < Amount < 200 (percent)");
  EXPECT_EQ(P::ValidateParameters(P::BEND, std::nan("")),
    "Amount nan is out of range for bend: it needs a finite Amount");
  EXPECT_EQ(P::ValidateParameters(7, 0.0), "unknown deformation 7");
  EXPECT_EQ(P::GetDeformationFromName("twist"), P::TWIST);
  EXPECT_EQ(P::GetDeformationFromName("Twist"), -1);
  EXPECT_EQ(P::GetDeformationName(P::SCALE), std::string("scale"));
}

TEST(SyntheticPair, DeformNeedsAnExecution)
{
  vtkNew<vtkMIMeshSyntheticPair> pair;
  const double x[3] = { 1, 2, 3 };
  double y[3];
  EXPECT_FALSE(pair->Deform(x, y));
  EXPECT_FALSE(pair->GetHasReferenceFrame());
  EXPECT_EQ(y[0], 1.0);
  EXPECT_EQ(y[1], 2.0);
  EXPECT_EQ(y[2], 3.0);
}

TEST(SyntheticPair, Refusals)
{
  struct Expected
  {
    const char* File; // under Testing/Data/Meshes, or empty for an empty mesh
    int Deformation;
    double Amount;
    const char* Message;
  };
  for (const Expected& e : { Expected{ "torus_4x4.off", vtkMIMeshSyntheticPair::BEND, 40,
                               "torus_4x4.off: genus 1, the method needs genus 0" },
         Expected{ "open_triangle_fan.off", vtkMIMeshSyntheticPair::TWIST, 40,
           "open_triangle_fan.off: 3 boundary edges in 1 loop (first: edge 1-2), the method needs "
           "a closed surface" },
         Expected{ "ok_cube_quads.off", vtkMIMeshSyntheticPair::SCALE, 30,
           "ok_cube_quads.off: 6 faces are not triangles, triangulate first (vtkMIMeshCheck "
           "does)" },
         Expected{ "ok_tetrahedron.off", vtkMIMeshSyntheticPair::SCALE, 250,
           "Amount 250 is out of range for scale: it needs -100 < Amount < 200 (percent)" },
         Expected{ "ok_tetrahedron.off", vtkMIMeshSyntheticPair::BEND, -100,
           "Amount -100 is out of range for bend: it needs |Amount| <= 90 (degrees)" },
         Expected{ "", vtkMIMeshSyntheticPair::BEND, 40,
           "mesh: no triangles, the method needs a triangle mesh" } })
  {
    vtkNew<vtkMIMeshSyntheticPair> pair;
    vtkNew<vtkMIMeshReader> reader;
    vtkNew<vtkPolyData> empty;
    if (*e.File)
    {
      reader->SetFileName(TestData(std::string("Meshes/") + e.File).c_str());
      pair->SetInputConnection(reader->GetOutputPort());
    }
    else
    {
      pair->SetInputData(empty);
    }
    pair->SetDeformation(e.Deformation);
    pair->SetAmount(e.Amount);
    MessageCollector messages(pair);
    EXPECT_EQ(pair->GetExecutive()->Update(), 0) << e.Message;
    ASSERT_EQ(messages.Errors.size(), 1u) << e.Message;
    EXPECT_EQ(messages.Errors[0], e.Message);
    EXPECT_FALSE(pair->GetHasReferenceFrame()) << e.Message;
    EXPECT_EQ(pair->GetOutput()->GetNumberOfPoints(), 0) << e.Message;
  }
}

// The base mesh of each pair: 44 vertices proposed on S^1 (84 faces, 2V - 4), each matched on
// S^2 through the truth: the free S^2 vertex whose true preimage is nearest (Data/Synthetic.md).
// S^2 kept those vertices through the remeshing, so the match is exact: the preimage is the
// base vertex itself and its S^2 vertex is D of it.
TEST(SyntheticPair, BaseMeshMatchesThroughTheTruePreimages)
{
  for (const Case& c : Cases)
  {
    vtkNew<vtkMIMeshBaseMeshReader> base;
    base->SetFileName(BaseMeshFile(c).c_str());
    base->Update();
    ASSERT_EQ(base->GetLastError(), "") << c.Name;
    vtkPolyData* b = base->GetOutput();
    ASSERT_EQ(b->GetNumberOfPoints(), 44) << c.Name;
    EXPECT_EQ(b->GetNumberOfPolys(), 84) << c.Name;
    auto* ids = vtkIdTypeArray::SafeDownCast(
      b->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
    ASSERT_TRUE(ids && ids->GetNumberOfComponents() == 2);
    const Made m = MakePair(c);
    vtkDataArray* pre = Preimages(m.S2);
    const double edge = m.Pair->GetTargetEdgeLength();
    std::vector<char> taken(m.S2->GetNumberOfPoints(), 0);
    double worstPreimage = 0.0, worstImage = 0.0;
    for (vtkIdType v = 0; v < b->GetNumberOfPoints(); ++v)
    {
      double p[3], x[3], y[3], q[3];
      m.S1->GetPoint(ids->GetTypedComponent(v, 0), p);
      const vtkIdType w = ids->GetTypedComponent(v, 1);
      pre->GetTuple(w, x);
      const double d = std::sqrt(vtkMath::Distance2BetweenPoints(p, x));
      for (vtkIdType u = 0; u < m.S2->GetNumberOfPoints(); ++u)
      {
        double z[3];
        pre->GetTuple(u, z);
        ASSERT_TRUE(taken[u] || u == w || std::sqrt(vtkMath::Distance2BetweenPoints(p, z)) >= d)
          << c.Name << ": S^2 vertex " << u << " has a nearer preimage than " << w
          << " for base vertex " << v;
      }
      taken[w] = 1;
      ASSERT_TRUE(m.Pair->Deform(p, y));
      m.S2->GetPoint(w, q);
      worstPreimage = std::max(worstPreimage, d);
      worstImage = std::max(worstImage, std::sqrt(vtkMath::Distance2BetweenPoints(y, q)));
    }
    std::cout << c.Name << ": base vertex to the preimage of its S^2 vertex at most "
              << worstPreimage / edge
              << " edge lengths of S^2; D(base vertex) to that vertex at most " << worstImage / edge
              << "\n";
    EXPECT_LE(worstPreimage, 1e-12 * edge) << c.Name;
    EXPECT_LE(worstImage, 1e-9 * edge) << c.Name;
  }
}

// Both inputs of each pair's base mesh partition into 84 disks (one per base face) with the
// repairs pinned below and no flipped parameter triangles, and every curve is within 1% of the exact geodesic
// between its corners (CGAL: about 10 s for all six inputs). (Before vtkMIMeshUntangleBaseMesh flipped 8 of its edges, cactus_scaled's S^2 had
// 20 curves detouring around others, up to 4.2 times the geodesic: the anisotropic scale makes
// geodesics of the proposed connectivity cross.)
TEST(SyntheticPair, BaseMeshPartitionsBothInputs)
{
  for (const Case& c : Cases)
  {
    vtkNew<vtkMIMeshPipeline> pipeline;
    pipeline->SetBaseFileName(BaseMeshFile(c));
    ASSERT_TRUE(pipeline->Update()) << c.Name << ": " << pipeline->GetLastError();
    ASSERT_EQ(pipeline->GetNumberOfInputs(), 2);
    for (int k = 0; k < 2; ++k)
    {
      const std::string what = std::string(c.Name) + " input " + std::to_string(k);
      vtkMIMeshPatchPartition* p = pipeline->GetPartition(k);
      EXPECT_EQ(p->GetNumberOfPatches(), 84) << what;
      EXPECT_EQ(p->GetNumberOfCurves(), 126) << what;
      EXPECT_EQ(p->GetNumberOfProblems(), 0) << what << ": " << p->GetValidationReport();
      // Curves whose search along the mesh edges was closed off (traced across faces).
      const std::map<std::string, std::array<int, 2>> repairs{ { "hand_bent", { 7, 7 } },
        { "homer_twisted", { 7, 4 } }, { "cactus_scaled", { 11, 17 } } };
      EXPECT_EQ(p->GetNumberOfRepairs(), repairs.at(c.Name)[k]) << what << ": " << p->GetRepairReport();
      const auto chi = PatchEulerCharacteristics(p->GetOutput(0));
      EXPECT_EQ(chi.size(), 84u) << what;
      for (const auto& [patch, x] : chi)
      {
        EXPECT_EQ(x, 1) << what << ": patch " << patch << " is not a disk";
      }
      EXPECT_EQ(pipeline->GetParameterization(k)->GetNumberOfFlippedTriangles(), 0) << what;
      EXPECT_TRUE(pipeline->GetParameterization(k)->GetIsBijective()) << what;
      vtkNew<vtkMIMeshExactGeodesic> exact;
      exact->SetMesh(pipeline->GetInputReader(k)->GetOutput());
      std::vector<double> r = exact->CurveRatios(pipeline->GetBaseReader()->GetOutput(), k, p);
      ASSERT_EQ(r.size(), 126u) << what;
      std::sort(r.begin(), r.end());
      std::cout << what << ": curve length / exact geodesic min " << r.front() << ", median "
                << r[r.size() / 2] << ", 90th percentile " << r[r.size() * 9 / 10] << ", max "
                << r.back() << "\n";
      EXPECT_GE(r.front(), 1.0 - 1e-9) << what;
      EXPECT_LT(r[r.size() / 2], 1.005) << what;
      EXPECT_LE(r.back(), 1.01) << what; // every curve: the bar
    }
  }
}

// S^2 read back from its OFF file has no preimages: matching through them is refused.
TEST(SyntheticPair, MatchingThroughPreimagesNeedsThem)
{
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  propose->SetPreimageArrayName(vtkMIMeshArrayNames::TruePreimage());
  std::vector<vtkSmartPointer<vtkMIMeshReader>> readers;
  for (const char* name : { "hand", "hand_bent" })
  {
    auto reader = vtkSmartPointer<vtkMIMeshReader>::New();
    reader->SetFileName(Mesh(name).c_str());
    propose->AddInputConnection(reader->GetOutputPort());
    readers.push_back(reader);
  }
  MessageCollector messages(propose);
  EXPECT_EQ(propose->GetExecutive()->Update(), 0);
  ASSERT_EQ(messages.Errors.size(), 1u);
  EXPECT_EQ(messages.Errors[0],
    "input 1 (" + Mesh("hand_bent") +
      ") has no point-data array 'mimesh.TruePreimage' of 3 components (PreimageArrayName)");
  EXPECT_EQ(propose->GetOutput()->GetNumberOfPoints(), 0);
}
