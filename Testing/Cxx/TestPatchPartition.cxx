// The patch partition on real meshes: valid patches by construction, curves within 1% of the
// exact geodesic (CGAL as the oracle), and every kind of invalidity reported when the
// construction is switched off or the input is bad.
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseMeshReader.h"
#include "vtkMIMeshBaseMeshWriter.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshExactGeodesic.h"
#include "vtkMIMeshParameterize.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshPatchPartition.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshReader.h"

#include "vtkCellData.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <iostream>
#include <map>
#include <set>

using namespace mimesh_test;

namespace
{
// A base mesh proposed for cow, bull and triceratops (bull turned to face the same way),
// written once per test binary.
std::string QuadrupedBase()
{
  static std::string file;
  if (file.empty())
  {
    file = std::string(MIMESH_TEST_OUTPUT) + "/TestPatchPartition.quadrupeds.json";
    vtkNew<vtkMIMeshProposeBaseMesh> propose;
    propose->SetTargetVertices(40);
    propose->SetRotation(1, 0, 180, 0);
    std::vector<vtkSmartPointer<vtkMIMeshReader>> readers;
    for (const char* m : { "cow", "bull", "triceratops" })
    {
      auto r = vtkSmartPointer<vtkMIMeshReader>::New();
      r->SetFileName(Mesh(m).c_str());
      propose->AddInputConnection(r->GetOutputPort());
      readers.push_back(r);
    }
    vtkNew<vtkMIMeshBaseMeshWriter> writer;
    writer->SetInputConnection(propose->GetOutputPort());
    writer->SetFileName(file.c_str());
    EXPECT_EQ(writer->Write(), 1) << writer->GetLastError();
  }
  return file;
}

struct Partitioned
{
  vtkSmartPointer<vtkMIMeshPatchPartition> Filter;
  vtkSmartPointer<vtkMIMeshReader> Reader;
  vtkSmartPointer<vtkMIMeshBaseMeshReader> Base;
  int Status;
  std::vector<std::string> Errors;
};

// With construction off the searches are plain A* (weights 1), unless `defaultWeights`:
// independent shortest paths, as the validation tests construct their invalid cases with.
// `straighten` off: the search graphs' paths as they are (StraightenCurves off).
Partitioned Partition(const std::string& baseFile, const std::string& mesh, int k, bool construct = true,
  bool defaultWeights = false, bool straighten = true, bool checkLandmarks = true)
{
  Partitioned p;
  p.Reader = vtkSmartPointer<vtkMIMeshReader>::New();
  p.Reader->SetFileName(Mesh(mesh).c_str());
  p.Base = vtkSmartPointer<vtkMIMeshBaseMeshReader>::New();
  p.Base->SetFileName(baseFile.c_str());
  p.Base->SetCheckLandmarks(checkLandmarks);
  p.Filter = vtkSmartPointer<vtkMIMeshPatchPartition>::New();
  p.Filter->SetInputConnection(0, p.Reader->GetOutputPort());
  p.Filter->SetBaseConnection(p.Base->GetOutputPort());
  p.Filter->SetInputIndex(k);
  p.Filter->SetConstructValidity(construct);
  p.Filter->SetStraightenCurves(straighten);
  if (!construct && !defaultWeights)
  {
    p.Filter->SetCoarseHeuristicWeight(1.0);
    p.Filter->SetRefinedHeuristicWeight(1.0);
  }

  MessageCollector messages(p.Filter);
  p.Status = p.Filter->GetExecutive()->Update();
  p.Errors = messages.Errors;
  return p;
}
} // namespace

TEST(PatchPartition, ProposedBaseMeshHas40VerticesAnd76Faces)
{
  vtkNew<vtkMIMeshBaseMeshReader> base;
  base->SetFileName(QuadrupedBase().c_str());
  base->Update();
  ASSERT_EQ(base->GetLastError(), "");
  EXPECT_EQ(base->GetOutput()->GetNumberOfPoints(), 40);
  EXPECT_EQ(base->GetOutput()->GetNumberOfPolys(), 76); // 2V - 4 for genus 0
}

TEST(PatchPartition, EveryPatchIsADiskOnEveryQuadruped)
{
  const char* meshes[] = { "cow", "bull", "triceratops" };
  for (int k = 0; k < 3; ++k)
  {
    Partitioned p = Partition(QuadrupedBase(), meshes[k], k);
    ASSERT_EQ(p.Status, 1) << meshes[k] << ": " << p.Filter->GetLastError();
    EXPECT_TRUE(p.Errors.empty());
    EXPECT_EQ(p.Filter->GetNumberOfPatches(), 76) << meshes[k];
    EXPECT_EQ(p.Filter->GetNumberOfCurves(), 114) << meshes[k];
    EXPECT_EQ(p.Filter->GetNumberOfProblems(), 0) << p.Filter->GetValidationReport();
    vtkPolyData* cut = p.Filter->GetOutput(0);
    // The cut mesh is still a closed genus-0 surface with S^k's vertices first.
    const auto check = vtkMIMeshCheck::Analyze(cut);
    EXPECT_EQ(check.Genus, 0);
    EXPECT_EQ(check.BoundaryEdges, 0);
    EXPECT_EQ(check.DegenerateFaces, 0) << meshes[k];
    vtkPolyData* original = p.Reader->GetOutput();
    ASSERT_GE(cut->GetNumberOfPoints(), original->GetNumberOfPoints());
    for (vtkIdType v = 0; v < original->GetNumberOfPoints(); v += 97)
    {
      double a[3], b[3];
      original->GetPoint(v, a);
      cut->GetPoint(v, b);
      EXPECT_EQ(a[0], b[0]);
      EXPECT_EQ(a[2], b[2]);
    }
    // Every patch is one disk (V - E + F = 1), with its base face's three corners.
    auto* patch = vtkIdTypeArray::SafeDownCast(cut->GetCellData()->GetArray(vtkMIMeshArrayNames::PatchId()));
    auto* corner = vtkIdTypeArray::SafeDownCast(cut->GetPointData()->GetArray(vtkMIMeshArrayNames::CornerId()));
    ASSERT_TRUE(patch && corner);
    vtkNew<vtkMIMeshBaseTopology> topo;
    ASSERT_TRUE(topo->Build(p.Base->GetOutput()));
    std::map<vtkIdType, std::set<vtkIdType>> verts, corners;
    std::map<vtkIdType, std::set<std::pair<vtkIdType, vtkIdType>>> edges;
    std::map<vtkIdType, vtkIdType> faces;
    for (vtkIdType c = 0; c < cut->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      cut->GetCellPoints(c, n, ids);
      const vtkIdType f = patch->GetValue(c);
      ++faces[f];
      for (int i = 0; i < 3; ++i)
      {
        verts[f].insert(ids[i]);
        edges[f].insert({ std::min(ids[i], ids[(i + 1) % 3]), std::max(ids[i], ids[(i + 1) % 3]) });
        if (corner->GetValue(ids[i]) >= 0)
        {
          corners[f].insert(corner->GetValue(ids[i]));
        }
      }
    }
    ASSERT_EQ(faces.size(), 76u);
    for (const auto& [f, count] : faces)
    {
      const vtkIdType chi = static_cast<vtkIdType>(verts[f].size()) - static_cast<vtkIdType>(edges[f].size()) + count;
      EXPECT_EQ(chi, 1) << meshes[k] << " patch " << f;
      const auto& t = topo->Face(f);
      EXPECT_EQ(corners[f], std::set<vtkIdType>(t.begin(), t.end())) << meshes[k] << " patch " << f;
    }
  }
}

namespace
{
// Curve length / exact geodesic length for every base edge of input k.
std::vector<double> GeodesicRatios(const Partitioned& p, int k, size_t curves = 114)
{
  vtkNew<vtkMIMeshExactGeodesic> oracle;
  oracle->SetMesh(p.Reader->GetOutput());
  const auto ratios = oracle->CurveRatios(p.Base->GetOutput(), k, p.Filter);
  EXPECT_EQ(ratios.size(), curves);
  return ratios;
}

void PrintStatistics(const char* what, std::vector<double> ratios)
{
  std::sort(ratios.begin(), ratios.end());
  const auto over = std::count_if(ratios.begin(), ratios.end(), [](double r) { return r > 1.01; });
  std::cout << what << ": curve length / exact geodesic over " << ratios.size() << " curves: min "
            << ratios.front() << ", median " << ratios[ratios.size() / 2] << ", 90th percentile "
            << ratios[ratios.size() * 9 / 10] << ", max " << ratios.back() << "; " << over
            << " over 1%\n";
}
} // namespace

TEST(PatchPartition, ShortestPathsAgainstTheExactGeodesic)
{
  // The shortest paths themselves, each curve traced alone (no blocking, no sectors), against
  // CGAL's exact geodesic between the same corners: never shorter, and every curve within
  // the 1%, with plain A* in both searches (today the worst of 342 is 0.9%, the median
  // 0.001%) and with the default heuristic weights, which may return a graph path up to
  // their weight longer before the exact shortening.
  const char* meshes[] = { "cow", "bull", "triceratops" };
  for (int k = 0; k < 3; ++k)
  {
    Partitioned p = Partition(QuadrupedBase(), meshes[k], k, /*construct=*/false);
    auto ratios = GeodesicRatios(p, k);
    Partitioned weighted = Partition(QuadrupedBase(), meshes[k], k, /*construct=*/false, /*defaultWeights=*/true);
    EXPECT_GT(weighted.Filter->GetCoarseHeuristicWeight(), 1.0);
    EXPECT_GT(weighted.Filter->GetRefinedHeuristicWeight(), 1.0);
    ASSERT_EQ(weighted.Filter->GetNumberOfCurves(), static_cast<vtkIdType>(ratios.size()));
    std::vector<double> weightedRatios;
    for (size_t e = 0; e < ratios.size(); ++e)
    {
      EXPECT_GE(ratios[e], 1.0 - 1e-9) << meshes[k] << " edge " << e << ": shorter than the geodesic";
      EXPECT_LE(ratios[e], 1.01) << meshes[k] << " edge " << e;
      const double exact = p.Filter->GetCurveLength(e) / ratios[e];
      weightedRatios.push_back(weighted.Filter->GetCurveLength(e) / exact);
      EXPECT_GE(weightedRatios.back(), 1.0 - 1e-9) << meshes[k] << " edge " << e << ", weighted";
      EXPECT_LE(weightedRatios.back(), 1.01) << meshes[k] << " edge " << e << ", weighted";
    }
    PrintStatistics((std::string(meshes[k]) + ", each curve alone, plain A*").c_str(), ratios);
    PrintStatistics((std::string(meshes[k]) + ", each curve alone, default weights").c_str(), weightedRatios);
  }
}

TEST(PatchPartition, StraighteningMakesTheSearchGraphPathsGeodesic)
{
  // Without the exact shortening (funnel and flips), the refined graph's paths are a few
  // tenths of a percent long; with it the total of all 114 curves on the cow drops by 0.4%
  // (required: more than 0.1%). Single curves are not compared: each is traced on a mesh
  // already cut by the ones before, which differ between the two runs.
  // Both with plain A*, as the helper traces construction-off partitions (the unconstrained
  // partitions are not valid: the helper collects their errors).
  Partitioned with = Partition(QuadrupedBase(), "cow", 0, /*construct=*/false);
  Partitioned without =
    Partition(QuadrupedBase(), "cow", 0, /*construct=*/false, /*defaultWeights=*/false, /*straighten=*/false);
  ASSERT_EQ(with.Filter->GetNumberOfCurves(), without.Filter->GetNumberOfCurves());
  double totalWith = 0.0, totalWithout = 0.0;
  for (vtkIdType e = 0; e < with.Filter->GetNumberOfCurves(); ++e)
  {
    totalWith += with.Filter->GetCurveLength(e);
    totalWithout += without.Filter->GetCurveLength(e);
  }
  std::cout << "cow, all curves alone: " << totalWithout << " without straightening, " << totalWith << " with\n";
  EXPECT_LT(totalWith, totalWithout * (1.0 - 1e-3));
}

TEST(PatchPartition, ConstructedCurvesOnTheMeshTheBaseWasMadeFrom)
{
  // With blocking and sectors, a curve that would cross an earlier one detours around it.
  // On the cow (the base mesh is its simplification) the median stays within 0.5% of the
  // geodesic; the detours are listed by PrintStatistics (see the closing note of the issue).
  Partitioned p = Partition(QuadrupedBase(), "cow", 0);
  ASSERT_EQ(p.Status, 1);
  auto ratios = GeodesicRatios(p, 0);
  for (double r : ratios)
  {
    EXPECT_GE(r, 1.0 - 1e-9);
  }
  PrintStatistics("cow, constructed partition", ratios);
  std::sort(ratios.begin(), ratios.end());
  EXPECT_LE(ratios[ratios.size() / 2], 1.005);
  for (const char* m : { "bull", "triceratops" })
  {
    Partitioned q = Partition(QuadrupedBase(), m, m[0] == 'b' ? 1 : 2);
    ASSERT_EQ(q.Status, 1);
    PrintStatistics((std::string(m) + ", constructed partition").c_str(), GeodesicRatios(q, m[0] == 'b' ? 1 : 2));
  }
}

TEST(PatchPartition, WithoutConstructionSharedCurvesAreReported)
{
  // Independent shortest paths on the cow meet near the corners: the validation names them.
  Partitioned p = Partition(QuadrupedBase(), "cow", 0, /*construct=*/false);
  EXPECT_EQ(p.Status, 0);
  ASSERT_GT(p.Filter->GetNumberOfProblems(), 0);
  const std::string report = p.Filter->GetValidationReport();
  EXPECT_NE(report.find("on input 0 share a mesh edge at vertex"), std::string::npos) << report;
  ASSERT_EQ(p.Errors.size(), 1u);
  EXPECT_NE(p.Errors[0].find("cow.off: the partition is not valid: base edge"), std::string::npos) << p.Errors[0];
  EXPECT_EQ(p.Filter->GetOutput(0)->GetNumberOfPoints(), 0) << "an invalid partition is never output";
}

TEST(PatchPartition, RefusesBadInput)
{
  const std::string dir = ScratchDirectory();
  // Input index beyond the base mesh's inputs.
  Partitioned p = Partition(QuadrupedBase(), "cow", 3);
  EXPECT_EQ(p.Status, 0);
  EXPECT_EQ(p.Filter->GetLastError(), "input 3 does not exist: the base mesh has 3 inputs");
  // An input that is not genus 0 (the base mesh's ids are in range of elk too).
  p = Partition(QuadrupedBase(), "elk", 0);
  EXPECT_EQ(p.Status, 0);
  EXPECT_EQ(p.Filter->GetLastError(), Mesh("elk") + ": genus 1, the method needs genus 0");
  ASSERT_EQ(p.Errors.size(), 1u);
}

TEST(PatchPartition, ParameterizationOfEveryRealPatchHasNoFlipsAndIsBijective)
{
  // The whole chain through vtkMIMeshPipeline, the wiring the command line uses.
  for (int weights : { vtkMIMeshParameterize::FLOATER_SHAPE_PRESERVING, vtkMIMeshParameterize::MEAN_VALUE,
         vtkMIMeshParameterize::UNIFORM })
  {
    vtkNew<vtkMIMeshPipeline> pipeline;
    pipeline->SetBaseFileName(QuadrupedBase());
    ASSERT_TRUE(pipeline->Update()) << pipeline->GetLastError();
    ASSERT_EQ(pipeline->GetNumberOfInputs(), 3);
    for (int k = 0; k < 3; ++k)
    {
      vtkMIMeshParameterize* param = pipeline->GetParameterization(k);
      param->SetWeights(weights);
      ASSERT_TRUE(pipeline->UpdateInput(k)) << pipeline->GetLastError();
      EXPECT_EQ(param->GetNumberOfPatches(), 76);
      EXPECT_EQ(param->GetNumberOfFlippedTriangles(), 0) << "input " << k << ", weights " << weights;
      EXPECT_TRUE(param->GetIsBijective()) << "input " << k << ", weights " << weights;
      for (vtkIdType f = 0; f < 76; ++f)
      {
        EXPECT_EQ(param->GetPatchFlippedTriangles(f), 0) << "input " << k << " patch " << f;
        EXPECT_TRUE(param->GetPatchIsBijective(f)) << "input " << k << " patch " << f;
      }
      // Every point of the cut mesh is mapped onto the base mesh.
      vtkPolyData* out = param->GetOutput();
      auto* face = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray(vtkMIMeshArrayNames::BaseFace()));
      ASSERT_NE(face, nullptr);
      EXPECT_EQ(face->GetNumberOfTuples(), out->GetNumberOfPoints());
      EXPECT_GE(*std::min_element(face->Begin(), face->End()), 0);
    }
  }
}

namespace
{
// The cow twice, with base vertices 0 and 1 trading places on input 1: a correspondence whose
// independent shortest paths tangle.
std::string SwappedBase()
{
  vtkNew<vtkMIMeshBaseMeshReader> quadrupeds;
  quadrupeds->SetFileName(QuadrupedBase().c_str());
  quadrupeds->Update();
  vtkNew<vtkPolyData> base;
  base->DeepCopy(quadrupeds->GetOutput());
  auto* ids = vtkIdTypeArray::SafeDownCast(base->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  vtkNew<vtkIdTypeArray> two;
  two->SetName(vtkMIMeshArrayNames::CorrespondingVertex());
  two->SetNumberOfComponents(2);
  two->SetNumberOfTuples(ids->GetNumberOfTuples());
  for (vtkIdType v = 0; v < ids->GetNumberOfTuples(); ++v)
  {
    const vtkIdType swapped = v == 0 ? 1 : (v == 1 ? 0 : v);
    two->SetTypedComponent(v, 0, ids->GetTypedComponent(v, 0));
    two->SetTypedComponent(v, 1, ids->GetTypedComponent(swapped, 0));
  }
  base->GetPointData()->AddArray(two);
  auto* files = vtkStringArray::SafeDownCast(base->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
  files->SetNumberOfValues(2);
  files->SetValue(0, Mesh("cow"));
  files->SetValue(1, Mesh("cow"));
  const std::string file = ScratchDirectory() + "/swapped.json";
  vtkNew<vtkMIMeshBaseMeshWriter> writer;
  writer->SetInputData(base);
  writer->SetFileName(file.c_str());
  EXPECT_EQ(writer->Write(), 1) << writer->GetLastError();
  return file;
}
} // namespace

TEST(PatchPartition, EveryKindOfInvalidityIsReported)
{
  // Independent shortest paths (construction off) for the tangled correspondence: the
  // validation finds every kind of problem, each naming base edges or vertices and input 1.
  const std::string base = SwappedBase();
  // The base-mesh reader refuses it by name (vtkMIMeshCheckLandmarks); the partition's own
  // validation is what this test is about, so the reader's check is off from here on.
  Partitioned refused = Partition(base, "cow", 1);
  EXPECT_EQ(refused.Base->GetLastError().rfind(base + ": base vertex 0 and base vertex 1 are swapped on input 1 (", 0), 0u)
    << refused.Base->GetLastError();
  Partitioned p = Partition(base, "cow", 1, /*construct=*/false, false, true, /*checkLandmarks=*/false);
  EXPECT_EQ(p.Status, 0);
  const std::string report = p.Filter->GetValidationReport();
  for (const char* kind : {
         " on input 1 cross at vertex ",                 // two curves crossing
         " on input 1 touch at vertex ",                 // sharing a vertex that is no endpoint
         " on input 1 share a mesh edge at vertex ",     // sharing an edge
         " on input 1 passes through the corner of base vertex ",
         " on input 1 the curves leave towards base vertices ", // wrong cyclic order at a corner
         " is bounded by base edges (",                  // a patch not bounded by its three curves
         ": it must be one patch",                        // a region spanning several base faces
         " on input 1 has no patch" })
  {
    EXPECT_NE(report.find(kind), std::string::npos) << "no '" << kind << "' in the report";
  }
  EXPECT_NE(report.find("counter-clockwise, but the base mesh has ("), std::string::npos);
  ASSERT_EQ(p.Errors.size(), 1u);
  EXPECT_EQ(p.Errors[0].rfind(Mesh("cow") + ": the partition is not valid: base edge ", 0), 0u) << p.Errors[0];
  EXPECT_EQ(p.Filter->GetOutput(0)->GetNumberOfPoints(), 0);

  // The same correspondence with the construction on: a valid partition.
  Partitioned q = Partition(base, "cow", 1, true, false, true, /*checkLandmarks=*/false);
  EXPECT_EQ(q.Status, 1) << q.Filter->GetLastError();
  EXPECT_EQ(q.Filter->GetNumberOfPatches(), 76);
  EXPECT_EQ(q.Filter->GetNumberOfProblems(), 0);
}

namespace
{
// The quadruped base mesh with its input paths made absolute and `extra` JSON members added.
std::string QuadrupedBaseWith(const std::string& extra)
{
  std::ifstream in(QuadrupedBase());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (size_t at; (at = text.find("\"../../Data/meshes/")) != std::string::npos;)
  {
    text.replace(at, std::string("\"../../Data/meshes/").size(), "\"" + std::string(MIMESH_MESH_DIR) + "/");
  }
  const size_t end = text.rfind('}');
  text.insert(end, ",\n  " + extra + "\n");
  const std::string file = ScratchDirectory() + "/base.json";
  WriteText(file, text);
  return file;
}
} // namespace

TEST(PatchPartition, ACurveThatCannotBeMadeValidIsRefused)
{
  // A mid-point of base edge 0 put deep inside a patch that edge 0 does not border: the
  // curve would have to enter that patch's region, which its own three curves close. The
  // partition retries it after the others (one repair), then fails with one error that names
  // the edge and the input, and outputs nothing.
  Partitioned valid = Partition(QuadrupedBase(), "cow", 0);
  ASSERT_EQ(valid.Status, 1);
  vtkNew<vtkMIMeshBaseTopology> topo;
  topo->Build(valid.Base->GetOutput());
  const auto edge = topo->Edge(0);
  vtkPolyData* cut = valid.Filter->GetOutput(0);
  auto* patch = vtkIdTypeArray::SafeDownCast(cut->GetCellData()->GetArray(vtkMIMeshArrayNames::PatchId()));
  ASSERT_NE(patch, nullptr);
  // A patch away from both ends of edge 0, and an original vertex whose two rings are in it.
  vtkIdType far = -1;
  for (vtkIdType f = 0; f < topo->GetNumberOfFaces() && far < 0; ++f)
  {
    const auto& t = topo->Face(f);
    if (std::find(t.begin(), t.end(), edge.first) == t.end() && std::find(t.begin(), t.end(), edge.second) == t.end())
    {
      far = f;
    }
  }
  ASSERT_GE(far, 0);
  cut->BuildLinks();
  const vtkIdType n0 = valid.Reader->GetOutput()->GetNumberOfPoints();
  auto inside = [&](vtkIdType v) {
    vtkIdType n;
    vtkIdType* cells;
    cut->GetPointCells(v, n, cells);
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (patch->GetValue(cells[i]) != far)
      {
        return false;
      }
    }
    return n > 0;
  };
  vtkIdType deep = -1;
  for (vtkIdType v = 0; v < n0 && deep < 0; ++v)
  {
    if (!inside(v))
    {
      continue;
    }
    bool ringInside = true;
    vtkIdType n;
    vtkIdType* cells;
    cut->GetPointCells(v, n, cells);
    for (vtkIdType i = 0; i < n && ringInside; ++i)
    {
      const vtkIdType* pts;
      vtkIdType np;
      cut->GetCellPoints(cells[i], np, pts);
      for (vtkIdType j = 0; j < np; ++j)
      {
        ringInside = ringInside && inside(pts[j]);
      }
    }
    deep = ringInside ? v : -1;
  }
  ASSERT_GE(deep, 0);
  const std::string file = QuadrupedBaseWith("\"midpoints\": [{\"edge\": [" + std::to_string(edge.first) + ", " +
    std::to_string(edge.second) + "], \"input\": 0, \"vertices\": [" + std::to_string(deep) + "]}]");
  Partitioned p = Partition(file, "cow", 0);
  EXPECT_EQ(p.Status, 0);
  ASSERT_EQ(p.Errors.size(), 1u);
  const std::string name = "base edge 0 (" + std::to_string(edge.first) + "-" + std::to_string(edge.second) + ")";
  EXPECT_EQ(p.Filter->GetLastError(), Mesh("cow") + " on input 0: no valid curve for " + name +
      ": the region where it must run is closed off by other curves (check that its mid-points lie "
      "between the patches on either side of it)");
  // No repair helps it: it found no path even across faces, and it is not retried.
  EXPECT_EQ(p.Filter->GetRepairReport().find(name), std::string::npos) << p.Filter->GetRepairReport();
  EXPECT_EQ(p.Filter->GetOutput(0)->GetNumberOfPoints(), 0);
  EXPECT_EQ(p.Filter->GetOutput(1)->GetNumberOfPoints(), 0);
}

TEST(PatchPartition, RefusesTwoBaseVerticesOnOneInputVertex)
{
  // The base reader refuses this already; a base mesh made in memory reaches the partition,
  // which refuses it too, naming both base vertices, the mesh vertex and the input.
  Partitioned valid = Partition(QuadrupedBase(), "bull", 1);
  vtkNew<vtkPolyData> base;
  base->DeepCopy(valid.Base->GetOutput());
  auto* ids = vtkIdTypeArray::SafeDownCast(base->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  ASSERT_NE(ids, nullptr);
  ids->SetComponent(5, 1, ids->GetComponent(2, 1));
  vtkNew<vtkMIMeshPatchPartition> partition;
  partition->SetInputConnection(0, valid.Reader->GetOutputPort());
  partition->SetInputData(1, base);
  partition->SetInputIndex(1);
  MessageCollector messages(partition);
  EXPECT_EQ(partition->GetExecutive()->Update(), 0);
  ASSERT_EQ(messages.Errors.size(), 1u);
  EXPECT_EQ(partition->GetLastError(), "base vertices 2 and 5 both sit on vertex " +
      std::to_string(static_cast<vtkIdType>(ids->GetComponent(2, 1))) + " on input 1");
  EXPECT_EQ(partition->GetOutput(0)->GetNumberOfPoints(), 0);
}

TEST(PatchPartition, OnTheAuthoredBaseMeshEveryCurveIsWithinOnePercent)
{
  // Data/quadrupeds.json (52 landmarks, 150 base edges), as vtkMIMeshUntangleBaseMesh left it:
  // every curve is within 1% of the exact geodesic between its corners, both as constructed
  // (blocking, sectors, order) and traced alone. (On the simplified cow's connectivity 23
  // curves had to detour, because their geodesics cross on the
  // bull or the triceratops; Data/README.md.)
  const std::string base = std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json";
  const char* meshes[] = { "cow", "bull", "triceratops" };
  for (int k = 0; k < 3; ++k)
  {
    Partitioned constructed = Partition(base, meshes[k], k);
    ASSERT_EQ(constructed.Status, 1) << constructed.Filter->GetLastError();
    EXPECT_EQ(constructed.Filter->GetNumberOfPatches(), 100);
    Partitioned alone = Partition(base, meshes[k], k, /*construct=*/false);
    const auto withConstruction = GeodesicRatios(constructed, k, 150);
    std::vector<double> traceAlone; // the same exact geodesics: d = length / ratio
    for (size_t e = 0; e < withConstruction.size(); ++e)
    {
      const double geodesic = constructed.Filter->GetCurveLength(static_cast<vtkIdType>(e)) / withConstruction[e];
      traceAlone.push_back(alone.Filter->GetCurveLength(static_cast<vtkIdType>(e)) / geodesic);
    }
    for (size_t e = 0; e < withConstruction.size(); ++e)
    {
      EXPECT_LE(traceAlone[e], 1.01) << meshes[k] << " edge " << e << ", traced alone";
      EXPECT_LE(withConstruction[e], 1.01) << meshes[k] << " edge " << e << ", constructed";
    }
    PrintStatistics((std::string(meshes[k]) + ", authored base, constructed").c_str(), withConstruction);
    PrintStatistics((std::string(meshes[k]) + ", authored base, each curve alone").c_str(), traceAlone);
  }
}
