// The MIMesh (paper section 3.3) and its uses (section 4.3): the hierarchy's data structure on
// an octahedron, then the uniform fit of cow, bull and triceratops through the committed
// quadruped base mesh: exact counts at every level, a closed manifold oriented like the
// inputs, every vertex on its input, curve vertices on the curves, error decreasing with the
// level; the blend of eq. (6) and its refusals, and which stages a change re-executes.
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshBlend.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshPolyDataWriter.h"
#include "vtkMIMeshSurfaceDistance.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <set>

using namespace mimesh_test;
using Names = vtkMIMeshArrayNames;

namespace
{
const char* Inputs[] = { "cow", "bull", "triceratops" };

std::string QuadrupedBaseFile()
{
  return std::string(MIMESH_MESH_DIR) + "/../quadrupeds-proposed.json";
}

// A tetrahedron over the hand, its synthetic bent copy and the hand again (K = 3, 4 patches):
// for the tests about the pipeline rather than shapes, at a tenth of the quadrupeds' cost.
std::string HandTripleBaseFile()
{
  const std::string file = ScratchDirectory() + "/hands.json";
  WriteText(
    file, "{\"format\": \"mimesh-base\", \"version\": 1,\n \"inputs\": [\"" + Mesh("hand") +
            "\", \"" + Mesh("hand_bent") + "\", \"" + Mesh("hand") +
            "\"],\n \"vertices\": [[0, 0, 0], [300, 100, 300], [600, 200, 600], [900, 300, 900]],\n"
            " \"triangles\": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]}\n");
  return file;
}

struct Fitted
{
  vtkSmartPointer<vtkMIMeshPipeline> Pipeline;
  vtkSmartPointer<vtkMIMeshFit> Fit;
};

// Partition, parameterize and fit every input of `baseFile` to `level`.
Fitted Fit(const std::string& baseFile, int level)
{
  Fitted f;
  f.Pipeline = vtkSmartPointer<vtkMIMeshPipeline>::New();
  f.Pipeline->SetBaseFileName(baseFile);
  EXPECT_TRUE(f.Pipeline->Update()) << f.Pipeline->GetLastError();
  f.Fit = vtkSmartPointer<vtkMIMeshFit>::New();
  f.Fit->SetBaseConnection(f.Pipeline->GetBaseReader()->GetOutputPort());
  for (int k = 0; k < f.Pipeline->GetNumberOfInputs(); ++k)
  {
    f.Fit->AddParameterizationConnection(f.Pipeline->GetOutputPort(k));
  }
  f.Fit->SetLevel(level);
  const auto start = std::chrono::steady_clock::now();
  f.Fit->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(f.Fit->GetLastError(), "");
  std::cout << "fit to level " << level << ": " << seconds * 1e3 << " ms (locators "
            << f.Fit->GetLocatorTime() * 1e3 << " ms";
  for (int l = 1; l <= level; ++l)
  {
    std::cout << ", level " << l << " " << f.Fit->GetLevelTime(l) * 1e3 << " ms";
  }
  std::cout << ")\n";
  return f;
}

// fit -> extract (at the fit's level) -> blend, not executed yet beyond the fit.
struct Morph
{
  Fitted Fit;
  vtkSmartPointer<vtkMIMeshExtractLevel> Extract;
  vtkSmartPointer<vtkMIMeshBlend> Blend;
};

Morph MorphChain(const std::string& baseFile, int level)
{
  Morph m{ Fit(baseFile, level), vtkSmartPointer<vtkMIMeshExtractLevel>::New(),
    vtkSmartPointer<vtkMIMeshBlend>::New() };
  m.Extract->SetInputConnection(m.Fit.Fit->GetOutputPort());
  m.Extract->SetLevel(level);
  m.Blend->SetInputConnection(m.Extract->GetOutputPort());
  return m;
}

double Diagonal(vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

// The squared distance from p to the cells of `locator`'s data set.
double Distance2(vtkStaticCellLocator* locator, const double p[3], vtkIdType* cellId = nullptr)
{
  static thread_local vtkNew<vtkGenericCell> cell;
  double closest[3], d2;
  vtkIdType c;
  int sub;
  locator->FindClosestPoint(p, closest, cell, c, sub, d2);
  if (cellId)
  {
    *cellId = c;
  }
  return d2;
}

std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* mesh)
{
  std::vector<std::array<vtkIdType, 3>> t;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  vtkIdType n;
  const vtkIdType* p;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, p);
    EXPECT_EQ(n, 3);
    t.push_back({ p[0], p[1], p[2] });
  }
  return t;
}

// Six times the signed volume enclosed: > 0 for outward-oriented closed meshes.
double SignedVolume(vtkPolyData* mesh)
{
  double volume = 0.0;
  for (const auto& t : Triangles(mesh))
  {
    double a[3], b[3], c[3];
    mesh->GetPoint(t[0], a);
    mesh->GetPoint(t[1], b);
    mesh->GetPoint(t[2], c);
    volume += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
              a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return volume;
}

struct Topology
{
  vtkIdType Edges = 0;
  vtkIdType EdgesNotInTwoFaces = 0;
  vtkIdType DirectedEdgesTwice = 0; // a directed edge run by two faces: orientation flips there
};

Topology EdgeCheck(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> undirected, directed;
  for (const auto& t : Triangles(mesh))
  {
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType a = t[i], b = t[(i + 1) % 3];
      ++undirected[{ std::min(a, b), std::max(a, b) }];
      ++directed[{ a, b }];
    }
  }
  Topology topo;
  topo.Edges = static_cast<vtkIdType>(undirected.size());
  for (const auto& [e, n] : undirected)
  {
    topo.EdgesNotInTwoFaces += n != 2 ? 1 : 0;
  }
  for (const auto& [e, n] : directed)
  {
    topo.DirectedEdgesTwice += n != 1 ? 1 : 0;
  }
  return topo;
}

// Counts the RequestData executions of an algorithm (its executive fires StartEvent there).
struct ExecutionCounter
{
  int Count = 0;
  vtkNew<vtkCallbackCommand> Command;
  explicit ExecutionCounter(vtkAlgorithm* algorithm)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void*)
      { ++static_cast<ExecutionCounter*>(self)->Count; });
    algorithm->AddObserver(vtkCommand::StartEvent, this->Command);
  }
};

// The octahedron, outward (faces as in TestParameterize's fixture).
vtkSmartPointer<vtkPolyData> Octahedron()
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  const double v[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 } };
  for (const auto& p : v)
  {
    points->InsertNextPoint(p);
  }
  vtkNew<vtkCellArray> faces;
  for (int k = 0; k < 8; ++k)
  {
    const vtkIdType x = k & 1 ? 1 : 0, y = k & 2 ? 3 : 2, z = k & 4 ? 5 : 4;
    const bool even = ((k & 1) + ((k >> 1) & 1) + ((k >> 2) & 1)) % 2 == 0;
    const vtkIdType face[3] = { x, even ? y : z, even ? z : y };
    faces->InsertNextCell(3, face);
  }
  mesh->SetPoints(points);
  mesh->SetPolys(faces);
  return mesh;
}
} // namespace

TEST(Hierarchy, QuadTreesSharedVerticesAndLeavesAtDifferentLevels)
{
  vtkNew<vtkMIMeshHierarchy> h;
  EXPECT_EQ(h->GetCompleteLevel(), -1);
  EXPECT_FALSE(h->InitializeBase(Octahedron(), 0));
  EXPECT_EQ(h->GetLastError(), "a MIMesh needs at least one input, 0 were given");
  ASSERT_TRUE(h->InitializeBase(Octahedron(), 2)) << h->GetLastError();
  EXPECT_EQ(h->GetNumberOfVertices(), 6);
  EXPECT_EQ(h->GetNumberOfFaces(), 8);
  EXPECT_EQ(h->GetCompleteLevel(), 0);
  EXPECT_EQ(h->GetPositions(1)->GetNumberOfTuples(), 6);
  EXPECT_EQ(h->GetPositions(2), nullptr);
  vtkMIMeshBaseTopology* base = h->GetBaseTopology();
  for (vtkIdType v = 0; v < 6; ++v)
  {
    EXPECT_EQ(h->GetVertexBaseKind(v), vtkMIMeshHierarchy::ON_BASE_VERTEX);
    EXPECT_EQ(h->GetVertexBaseElement(v), v);
  }

  // One face split (leaves at levels 0 and 1): three edge midpoints, four children.
  const vtkIdType first = h->Subdivide(0);
  EXPECT_EQ(first, 8);
  EXPECT_EQ(h->Subdivide(0), -1) << "a face that is not a leaf";
  EXPECT_EQ(h->GetNumberOfVertices(), 9);
  EXPECT_EQ(h->GetNumberOfFaces(), 12);
  EXPECT_EQ(h->GetFaceNumberOfChildren(0), 4);
  EXPECT_EQ(h->GetMaxLevel(), 1);
  EXPECT_EQ(h->GetCompleteLevel(), 0);
  vtkIdType v0[3];
  h->GetFaceVertices(0, v0);
  for (int i = 0; i < 3; ++i)
  {
    const vtkIdType m = h->FindMidpoint(v0[i], v0[(i + 1) % 3]);
    ASSERT_GE(m, 6);
    EXPECT_EQ(h->GetVertexLevel(m), 1);
    EXPECT_EQ(h->GetVertexBaseKind(m), vtkMIMeshHierarchy::ON_BASE_EDGE);
    const vtkIdType e = base->FindEdge(v0[i], v0[(i + 1) % 3]);
    EXPECT_EQ(h->GetVertexBaseElement(m), e);
    // Kept in the smaller face of its edge, at exactly 1/2 on both faces.
    const auto [f1, f2] = base->EdgeFaces(e);
    EXPECT_EQ(h->GetVertexBaseFace(m), std::min(f1, f2));
    for (vtkIdType f : { f1, f2 })
    {
      double uv[2];
      ASSERT_TRUE(h->GetVertexParameterInFace(m, f, uv));
      const double w[3] = { 1.0 - uv[0] - uv[1], uv[0], uv[1] };
      const auto& c = base->Face(f);
      for (int j = 0; j < 3; ++j)
      {
        const bool end = c[j] == v0[i] || c[j] == v0[(i + 1) % 3];
        EXPECT_EQ(w[j], end ? 0.5 : 0.0);
      }
    }
    vtkIdType parents[2];
    h->GetVertexParents(m, parents);
    EXPECT_EQ(std::min(parents[0], parents[1]), std::min(v0[i], v0[(i + 1) % 3]));
  }
  // Children in the documented order, oriented like the parent.
  vtkIdType c[3];
  h->GetFaceVertices(h->GetFaceChild(0, 3), c);
  EXPECT_EQ(c[0], h->FindMidpoint(v0[0], v0[1]));
  EXPECT_EQ(c[1], h->FindMidpoint(v0[1], v0[2]));
  EXPECT_EQ(c[2], h->FindMidpoint(v0[2], v0[0]));
  h->GetFaceVertices(h->GetFaceChild(0, 1), c);
  EXPECT_EQ(c[1], v0[1]);
  EXPECT_EQ(h->GetFaceParent(h->GetFaceChild(0, 2)), 0);
  EXPECT_EQ(h->GetFaceChild(0, 4), -1);
  // The faces of level 1 with leaves above it: 4 + 7.
  vtkNew<vtkIdList> faces;
  h->GetLevelFaces(1, faces);
  EXPECT_EQ(faces->GetNumberOfIds(), 11);

  // A neighbour across a split edge reuses its midpoint: 2 new vertices, not 3.
  const vtkIdType e01 = base->FindEdge(v0[0], v0[1]);
  const auto [g1, g2] = base->EdgeFaces(e01);
  const vtkIdType neighbour = g1 == 0 ? g2 : g1;
  h->Subdivide(neighbour);
  EXPECT_EQ(h->GetNumberOfVertices(), 11);
  // A level-2 midpoint inside face 0 (of the middle child's edge).
  h->Subdivide(h->GetFaceChild(0, 3));
  const vtkIdType inner =
    h->FindMidpoint(h->FindMidpoint(v0[0], v0[1]), h->FindMidpoint(v0[1], v0[2]));
  ASSERT_GE(inner, 0);
  EXPECT_EQ(h->GetVertexBaseKind(inner), vtkMIMeshHierarchy::IN_BASE_FACE);
  EXPECT_EQ(h->GetVertexLevel(inner), 2);

  // ShallowCopy shares, DeepCopy does not.
  vtkNew<vtkMIMeshHierarchy> shallow, deep;
  shallow->ShallowCopy(h);
  deep->DeepCopy(h);
  const double p[3] = { 1, 2, 3 };
  h->SetPosition(1, 0, p);
  double q[3];
  shallow->GetPosition(1, 0, q);
  EXPECT_EQ(q[2], 3.0);
  deep->GetPosition(1, 0, q);
  EXPECT_TRUE(std::isnan(q[2]));
  EXPECT_EQ(deep->GetNumberOfFaces(), h->GetNumberOfFaces());
}

TEST(Hierarchy, QuadrupedsFitIsAClosedOrientedManifoldAtEveryLevelAndAlignsOntoATarget)
{
  constexpr int n = 4;
  Fitted f = Fit(QuadrupedBaseFile(), n);
  vtkMIMeshHierarchy* h = f.Fit->GetOutput();
  ASSERT_EQ(h->GetNumberOfInputs(), 3);
  vtkMIMeshBaseTopology* base = h->GetBaseTopology();
  const vtkIdType V0 = base->GetNumberOfVertices(), E0 = base->GetNumberOfEdges(),
                  F0 = base->GetNumberOfFaces();
  ASSERT_EQ(V0, 40);
  ASSERT_EQ(E0, 114);
  ASSERT_EQ(F0, 76);
  EXPECT_EQ(h->GetCompleteLevel(), n);
  EXPECT_EQ(h->GetMaxLevel(), n);
  EXPECT_EQ(f.Fit->GetNumberOfLocateFallbacks(), 0);
  // Point location tests a few triangles, not a patch's (277 on average: a scan tests half).
  EXPECT_LT(f.Fit->GetMeanTrianglesTested(), 20.0);
  std::cout << "triangles tested per located vertex and input: " << f.Fit->GetMeanTrianglesTested()
            << "\n";

  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputConnection(f.Fit->GetOutputPort());
  vtkIdType nodes = 0;
  for (int L = 0; L <= n; ++L)
  {
    const vtkIdType s = vtkIdType(1) << L; // 2^L
    const vtkIdType faces = F0 * s * s;
    const vtkIdType vertices = V0 + E0 * (s - 1) + F0 * (s - 1) * (s - 2) / 2;
    nodes += faces;
    for (int k = 0; k < 3; ++k)
    {
      extract->SetLevel(L);
      extract->SetTarget(k);
      extract->Update();
      ASSERT_EQ(extract->GetLastError(), "");
      vtkPolyData* m = extract->GetOutput();
      EXPECT_EQ(m->GetNumberOfPolys(), faces) << "level " << L;
      EXPECT_EQ(m->GetNumberOfPoints(), vertices) << "level " << L;
      const Topology topo = EdgeCheck(m);
      EXPECT_EQ(topo.Edges, 3 * faces / 2);
      EXPECT_EQ(m->GetNumberOfPoints() - topo.Edges + m->GetNumberOfPolys(), 2) << "Euler";
      EXPECT_EQ(topo.EdgesNotInTwoFaces, 0) << "level " << L << " on " << Inputs[k];
      EXPECT_EQ(topo.DirectedEdgesTwice, 0) << "level " << L << " on " << Inputs[k];
      const double volume = SignedVolume(m);
      EXPECT_GT(volume, 0.0) << "level " << L << " on " << Inputs[k] << " is not outward";
      for (int j = 0; j < 3; ++j)
      {
        ASSERT_NE(m->GetPointData()->GetArray(Names::Position(j).c_str()), nullptr);
      }
      EXPECT_EQ(m->GetPoints()->GetData(), m->GetPointData()->GetArray(Names::Position(k).c_str()));
      if (L == n)
      {
        // The input is outward too, and the fit's volume is close to the input's.
        vtkPolyData* input = f.Pipeline->GetInputReader(k)->GetOutput();
        const double inputVolume = SignedVolume(input);
        EXPECT_GT(inputVolume, 0.0);
        // Bounds from the measured 0.987 (cow), 0.969 (bull), 0.937 (triceratops, whose legs
        // the base mesh leaves to few samples, see Data/README.md).
        EXPECT_NEAR(volume / inputVolume, 1.0, 0.08) << Inputs[k];
        std::cout << Inputs[k] << ": volume of M^" << n
                  << " / volume of the input = " << volume / inputVolume << "\n";
      }
    }
  }
  EXPECT_EQ(h->GetNumberOfFaces(), nodes);
  EXPECT_EQ(h->GetNumberOfVertices(), V0 + E0 * 15 + F0 * 15 * 14 / 2); // level 4: 9730
  EXPECT_EQ(h->GetNumberOfVertices(), 9730);

  // Aligned onto the cow: the bull faces the other way (its rotation is about 180 degrees
  // about y), the triceratops is 17 times larger; the same transforms at every level.
  auto transform = [](vtkPolyData* m, int k)
  {
    auto* a = vtkDoubleArray::SafeDownCast(m->GetFieldData()->GetArray(Names::Alignment()));
    EXPECT_NE(a, nullptr);
    std::array<double, 16> t{};
    if (a)
    {
      a->GetTypedTuple(k, t.data());
    }
    return t;
  };
  extract->SetTarget(0);
  extract->SetLevel(2);
  extract->SetAlignmentToSimilarity();
  extract->Update();
  ASSERT_EQ(extract->GetLastError(), "");
  vtkNew<vtkPolyData> level2;
  level2->ShallowCopy(extract->GetOutput());
  extract->SetLevel(n);
  extract->Update();
  vtkPolyData* m = extract->GetOutput();
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(transform(m, k), transform(level2, k)) << Inputs[k];
  }
  const std::array<double, 16> identity = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  EXPECT_EQ(transform(m, 0), identity);
  const auto bull = transform(m, 1), triceratops = transform(m, 2);
  EXPECT_LT(bull[0], -0.8);
  EXPECT_GT(bull[5], 0.8);
  EXPECT_LT(bull[10], -0.8);
  auto scale = [](const std::array<double, 16>& t)
  {
    return std::cbrt(t[0] * (t[5] * t[10] - t[6] * t[9]) - t[1] * (t[4] * t[10] - t[6] * t[8]) +
                     t[2] * (t[4] * t[9] - t[5] * t[8]));
  };
  const double diagonalRatio = Diagonal(f.Pipeline->GetInputReader(0)->GetOutput()) /
                               Diagonal(f.Pipeline->GetInputReader(2)->GetOutput());
  EXPECT_NEAR(scale(triceratops) / diagonalRatio, 1.0, 0.2);
  std::cout << "similarity onto the cow: bull scale " << scale(bull) << ", triceratops scale "
            << scale(triceratops) << " (diagonal ratio " << diagonalRatio << ")\n";
  // Position(k) is the transform applied to the fit's positions; the cow's are its own.
  auto* hv = vtkIdTypeArray::SafeDownCast(m->GetPointData()->GetArray(Names::HierarchyVertex()));
  double rmsAligned = 0.0, rmsRaw = 0.0;
  for (vtkIdType v = 0; v < m->GetNumberOfPoints(); ++v)
  {
    double raw[3], aligned[3], cow[3];
    h->GetPosition(1, hv->GetValue(v), raw);
    m->GetPointData()->GetArray(Names::Position(1).c_str())->GetTuple(v, aligned);
    m->GetPoint(v, cow);
    for (int i = 0; i < 3; ++i)
    {
      const double expected = bull[4 * i] * raw[0] + bull[4 * i + 1] * raw[1] +
                              bull[4 * i + 2] * raw[2] + bull[4 * i + 3];
      EXPECT_NEAR(aligned[i], expected, 1e-12);
    }
    h->GetPosition(0, hv->GetValue(v), raw);
    EXPECT_EQ(cow[0], raw[0]);
    rmsAligned += vtkMath::Distance2BetweenPoints(aligned, cow);
    h->GetPosition(1, hv->GetValue(v), raw);
    rmsRaw += vtkMath::Distance2BetweenPoints(raw, cow);
  }
  EXPECT_LT(rmsAligned, 0.25 * rmsRaw) << "the bull aligned is much nearer the cow";
  // Rigid: a rotation, no scale.
  extract->SetAlignmentToRigid();
  extract->Update();
  EXPECT_NEAR(scale(transform(extract->GetOutput(), 2)), 1.0, 1e-9);

  // For looking at: the centroid morph, aligned.
  extract->SetAlignmentToSimilarity();
  vtkNew<vtkMIMeshBlend> blend;
  blend->SetInputConnection(extract->GetOutputPort());
  const double third[3] = { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 };
  blend->SetWeights(3, third);
  vtkNew<vtkMIMeshPolyDataWriter> writer;
  writer->SetInputConnection(blend->GetOutputPort());
  const std::string file = ScratchDirectory() + "/level4_centroid_aligned.vtp";
  writer->SetFileName(file.c_str());
  EXPECT_EQ(writer->Write(), 1) << writer->GetLastError();
  std::cout << "wrote " << file << "\n";
}

TEST(Hierarchy, QuadrupedsEveryVertexOnItsInputCurvesSharedAndErrorDecreasing)
{
  constexpr int n = 4;
  Fitted f = Fit(QuadrupedBaseFile(), n);
  vtkMIMeshHierarchy* h = f.Fit->GetOutput();
  vtkMIMeshBaseTopology* base = h->GetBaseTopology();
  const std::string dir = ScratchDirectory();
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputConnection(f.Fit->GetOutputPort());
  for (int k = 0; k < 3; ++k)
  {
    vtkPolyData* surface = f.Pipeline->GetInputReader(k)->GetOutput();
    const double diagonal = Diagonal(surface);
    vtkNew<vtkStaticCellLocator> onSurface;
    onSurface->SetDataSet(surface);
    onSurface->BuildLocator();

    // Every vertex of M^n on S^k.
    extract->SetLevel(n);
    extract->SetTarget(k);
    extract->Update();
    vtkPolyData* m = extract->GetOutput();
    double worst = 0.0;
    for (vtkIdType v = 0; v < m->GetNumberOfPoints(); ++v)
    {
      double p[3];
      m->GetPoint(v, p);
      worst = std::max(worst, std::sqrt(Distance2(onSurface, p)) / diagonal);
    }
    EXPECT_LT(worst, 1e-6) << Inputs[k];
    std::cout << Inputs[k] << ": farthest vertex of M^" << n << " from the input: " << worst
              << " of the bounding box diagonal\n";

    // Inside the patches, eq. (2) as a linear scan would place them: the triangle of the patch
    // (in the parameterization's own coordinates) that holds the vertex's parameter.
    vtkPolyData* cut = f.Pipeline->GetParameterization(k)->GetOutput();
    auto* cutPatch = vtkIdTypeArray::SafeDownCast(cut->GetCellData()->GetArray(Names::PatchId()));
    ASSERT_NE(cutPatch, nullptr);
    const auto cutTriangles = Triangles(cut);
    std::vector<std::vector<vtkIdType>> trianglesOf(base->GetNumberOfFaces());
    for (size_t t = 0; t < cutTriangles.size(); ++t)
    {
      trianglesOf[cutPatch->GetValue(t)].push_back(static_cast<vtkIdType>(t));
    }
    vtkIdType checked = 0, outside = 0;
    double worstScan = 0.0;
    for (vtkIdType v = 0; v < h->GetNumberOfVertices(); ++v)
    {
      if (h->GetVertexLevel(v) > 3 || h->GetVertexBaseKind(v) != vtkMIMeshHierarchy::IN_BASE_FACE)
      {
        continue;
      }
      const vtkIdType face = h->GetVertexBaseFace(v);
      double uv[2];
      h->GetVertexParameter(v, uv);
      double best = -1.0, scan[3] = { 0, 0, 0 };
      for (vtkIdType t : trianglesOf[face])
      {
        double q[3][2];
        for (int j = 0; j < 3; ++j)
        {
          ASSERT_TRUE(f.Pipeline->GetParameterization(k)->GetPatchCoordinates(
            face, cutTriangles[t][j], q[j]));
        }
        const double d =
          (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[2][0] - q[0][0]) * (q[1][1] - q[0][1]);
        const double b1 =
          ((uv[0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[2][0] - q[0][0]) * (uv[1] - q[0][1])) / d;
        const double b2 =
          ((q[1][0] - q[0][0]) * (uv[1] - q[0][1]) - (uv[0] - q[0][0]) * (q[1][1] - q[0][1])) / d;
        const double b[3] = { 1.0 - b1 - b2, b1, b2 };
        const double m = std::min({ b[0], b[1], b[2] });
        if (m >= -1e-12 && m > best)
        {
          best = m;
          for (int i = 0; i < 3; ++i)
          {
            double pi[3];
            cut->GetPoint(cutTriangles[t][i], pi);
            for (int j = 0; j < 3; ++j)
            {
              scan[j] = (i == 0 ? 0.0 : scan[j]) + b[i] * pi[j];
            }
          }
        }
      }
      ++checked;
      if (best < -1e-12)
      {
        ++outside;
        continue;
      }
      double p[3];
      h->GetPosition(k, v, p);
      worstScan =
        std::max(worstScan, std::sqrt(vtkMath::Distance2BetweenPoints(p, scan)) / diagonal);
    }
    EXPECT_EQ(checked, 76 * 7 * 6 / 2) << "the inner vertices of levels 1..3";
    EXPECT_EQ(outside, 0) << Inputs[k];
    EXPECT_LT(worstScan, 1e-12) << Inputs[k];
    std::cout << Inputs[k] << ": " << checked
              << " inner vertices of M^3 against a linear scan: " << outside
              << " in no triangle, farthest " << worstScan << " of the diagonal\n";

    // Vertices on a base edge lie on that edge's curve on S^k, 2^n - 1 per edge, and are one
    // vertex of the faces of both patches beside it.
    vtkPolyData* curves = f.Pipeline->GetPartition(k)->GetOutput(1);
    auto* curveEdge =
      vtkIdTypeArray::SafeDownCast(curves->GetCellData()->GetArray(Names::BaseEdgeId()));
    ASSERT_NE(curveEdge, nullptr);
    std::map<vtkIdType, vtkSmartPointer<vtkPolyData>> curveOf;
    for (vtkIdType c = 0; c < curves->GetNumberOfCells(); ++c)
    {
      vtkNew<vtkIdList> pts;
      curves->GetCellPoints(c, pts);
      auto line = vtkSmartPointer<vtkPolyData>::New();
      line->SetPoints(curves->GetPoints());
      vtkNew<vtkCellArray> lines;
      lines->InsertNextCell(pts);
      line->SetLines(lines);
      curveOf[curveEdge->GetValue(c)] = line;
    }
    ASSERT_EQ(static_cast<vtkIdType>(curveOf.size()), base->GetNumberOfEdges());
    auto* hv = vtkIdTypeArray::SafeDownCast(m->GetPointData()->GetArray(Names::HierarchyVertex()));
    auto* patch = vtkIdTypeArray::SafeDownCast(m->GetCellData()->GetArray(Names::PatchId()));
    ASSERT_TRUE(hv && patch);
    std::map<vtkIdType, std::set<vtkIdType>> patchesAt;
    const auto triangles = Triangles(m);
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      for (vtkIdType v : triangles[t])
      {
        patchesAt[v].insert(patch->GetValue(t));
      }
    }
    std::map<vtkIdType, int> perEdge;
    std::map<vtkIdType, vtkSmartPointer<vtkStaticCellLocator>> curveLocator;
    double worstOnCurve = 0.0;
    for (vtkIdType v = 0; v < m->GetNumberOfPoints(); ++v)
    {
      const vtkIdType id = hv->GetValue(v);
      if (h->GetVertexBaseKind(id) != vtkMIMeshHierarchy::ON_BASE_EDGE)
      {
        if (h->GetVertexBaseKind(id) == vtkMIMeshHierarchy::IN_BASE_FACE)
        {
          EXPECT_EQ(patchesAt[v].size(), 1u);
        }
        continue;
      }
      const vtkIdType e = h->GetVertexBaseElement(id);
      ++perEdge[e];
      const auto [f1, f2] = base->EdgeFaces(e);
      EXPECT_EQ(patchesAt[v], (std::set<vtkIdType>{ f1, f2 })) << "vertex " << v;
      auto& onCurve = curveLocator[e];
      if (!onCurve)
      {
        onCurve = vtkSmartPointer<vtkStaticCellLocator>::New();
        onCurve->SetDataSet(curveOf[e]);
        onCurve->BuildLocator();
      }
      double p[3];
      m->GetPoint(v, p);
      worstOnCurve = std::max(worstOnCurve, std::sqrt(Distance2(onCurve, p)) / diagonal);
    }
    EXPECT_EQ(static_cast<vtkIdType>(perEdge.size()), base->GetNumberOfEdges());
    for (const auto& [e, count] : perEdge)
    {
      EXPECT_EQ(count, (1 << n) - 1) << "base edge " << e;
    }
    EXPECT_LT(worstOnCurve, 1e-9) << Inputs[k];

    // Faces of M^n folded over, counted as `mimesh error` counts them: where uniform samples
    // fall sparsely on a squeezed protrusion (QuadrupedsFoldOvers pins the main job's).
    {
      vtkNew<vtkMIMeshSurfaceDistance> distance;
      distance->SetSamplesFactor(0.01); // the count needs no samples
      distance->SetApproximationData(m);
      distance->SetReferenceData(surface);
      distance->Update();
      ASSERT_EQ(distance->GetLastError(), "");
      const vtkIdType folded = distance->GetNumberOfFoldedFaces();
      std::cout << Inputs[k] << ": folded faces of M^" << n << ": " << folded << " of "
                << m->GetNumberOfPolys() << "\n";
      if (k == 0)
      {
        // The cow, whose legs the base mesh has vertices on: 149 of 19,456 measured.
        EXPECT_LT(folded, m->GetNumberOfPolys() / 50);
      }
    }

    // RMS distance from S^k's vertices to M^L, in % of the diagonal (the paper's Table 1).
    double previous = std::numeric_limits<double>::infinity();
    std::cout << Inputs[k] << ": RMS distance from the input to M^L, % of the diagonal:";
    for (int L = 0; L <= n; ++L)
    {
      extract->SetLevel(L);
      extract->Update();
      vtkNew<vtkStaticCellLocator> onLevel;
      onLevel->SetDataSet(extract->GetOutput());
      onLevel->BuildLocator();
      double sum = 0.0;
      for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
      {
        double p[3];
        surface->GetPoint(v, p);
        sum += Distance2(onLevel, p);
      }
      const double rms = 100.0 * std::sqrt(sum / surface->GetNumberOfPoints()) / diagonal;
      std::cout << " L" << L << " " << rms;
      EXPECT_LT(rms, previous) << Inputs[k] << " level " << L;
      previous = rms;
    }
    std::cout << "\n";
    // Measured at level 4: 0.89 (cow), 2.57 (bull), 1.76 (triceratops). The bull's and the
    // triceratops' legs fall between samples: the proposed base mesh has no vertex on their
    // feet (Data/README.md), so their patches squeeze the legs into slivers of parameter space.
    const double bound[] = { 1.0, 3.0, 2.0 };
    EXPECT_LT(previous, bound[k]) << Inputs[k] << ": M^" << n;

    // For looking at: M^n on each input.
    extract->SetLevel(n);
    extract->Update();
    vtkNew<vtkMIMeshPolyDataWriter> writer;
    writer->SetInputConnection(extract->GetOutputPort());
    writer->SetFileName((dir + "/level" + std::to_string(n) + "_" + Inputs[k] + ".vtp").c_str());
    EXPECT_EQ(writer->Write(), 1);
  }

  // The centroid blend (eq. (6), t = 1/3 each) is the mean of the three positions.
  vtkNew<vtkMIMeshBlend> blend;
  blend->SetInputConnection(extract->GetOutputPort());
  const double third[3] = { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 };
  blend->SetWeights(3, third);
  blend->Update();
  ASSERT_EQ(blend->GetLastError(), "");
  vtkPolyData* b = blend->GetOutput();
  vtkPolyData* m = extract->GetOutput();
  ASSERT_EQ(b->GetNumberOfPoints(), m->GetNumberOfPoints());
  EXPECT_EQ(b->GetNumberOfPolys(), m->GetNumberOfPolys());
  double worstBlend = 0.0;
  for (vtkIdType v = 0; v < b->GetNumberOfPoints(); ++v)
  {
    double p[3], mean[3] = { 0, 0, 0 };
    b->GetPoint(v, p);
    for (int k = 0; k < 3; ++k)
    {
      double q[3];
      m->GetPointData()->GetArray(Names::Position(k).c_str())->GetTuple(v, q);
      for (int j = 0; j < 3; ++j)
      {
        mean[j] += q[j] / 3.0;
      }
    }
    for (int j = 0; j < 3; ++j)
    {
      worstBlend = std::max(worstBlend, std::abs(p[j] - mean[j]));
    }
  }
  EXPECT_LT(worstBlend, 1e-12);
  auto* normals = b->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  double outward = 0.0;
  double centre[3];
  b->GetCenter(centre);
  for (vtkIdType v = 0; v < b->GetNumberOfPoints(); ++v)
  {
    double nv[3], p[3];
    normals->GetTuple(v, nv);
    b->GetPoint(v, p);
    EXPECT_NEAR(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2], 1.0, 1e-6);
    outward += nv[0] * (p[0] - centre[0]) + nv[1] * (p[1] - centre[1]) + nv[2] * (p[2] - centre[2]);
  }
  EXPECT_GT(outward, 0.0) << "normals point outward on the whole";
  EXPECT_GT(SignedVolume(b), 0.0);
  EXPECT_EQ(EdgeCheck(b).DirectedEdgesTwice, 0);
  vtkNew<vtkMIMeshPolyDataWriter> writer;
  writer->SetInputConnection(blend->GetOutputPort());
  writer->SetFileName((dir + "/level" + std::to_string(n) + "_centroid.vtp").c_str());
  EXPECT_EQ(writer->Write(), 1);
  std::cout << "wrote the levels and the centroid blend to " << dir << "\n";
}

TEST(Hierarchy, QuadrupedsFoldOversAtM3AndM4)
{
  // The main job's MIMesh (Data/quadrupeds.json, 100 base faces) and its fold-overs as
  // `mimesh error` counts them. Not zero: every vertex is at the surface point of its
  // parameter (eq. (2); QuadrupedsEveryVertexOnItsInput...), and the folded faces are
  // slivers where the parameterization bends sharply within one face, mostly where the
  // tail, the legs and the neck meet the body; uniform fitting keeps them, about twice as
  // many per level (they lie along lines). The bounds are the counts measured, so that a
  // change that folds more faces fails here.
  constexpr int n = 4;
  Fitted f = Fit(std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json", n);
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputConnection(f.Fit->GetOutputPort());
  vtkNew<vtkMIMeshSurfaceDistance> distance;
  distance->SetSamplesFactor(0.01); // the count needs no samples
  distance->SetApproximationConnection(extract->GetOutputPort());
  // Measured (double positions; the float .mimesh file gives a few more or less), on the
  // 52 landmarks (100 base faces) with the parameterization's default 3 rounds of stretch
  // reduction and the partition's default heuristic weights (1.2, 1.03): M^3 cow 76, bull
  // 113, triceratops 36 of 6,400 faces; M^4 162, 252, 64 of 25,600. The counts follow the
  // curves' exact course: with plain A* (weights 1) they were 76, 109, 37 and 166, 239, 65;
  // across weights from 1.1 to 1.3 (coarse) and 1.02 to 1.05 (refined) the bull's ranged over
  // 110-117 and 227-252. (The 48 landmarks, 92 faces, with eq. (1) alone: M^3 67, 117, 40 of
  // 5,888; M^4 134, 216, 65 of 23,552.)
  const vtkIdType bound[2][3] = { { 76, 113, 36 }, { 162, 252, 64 } };
  for (int k = 0; k < 3; ++k)
  {
    extract->SetTarget(k);
    distance->SetReferenceData(f.Pipeline->GetInputReader(k)->GetOutput());
    for (int L = 3; L <= n; ++L)
    {
      extract->SetLevel(L);
      distance->Update();
      ASSERT_EQ(distance->GetLastError(), "");
      const vtkIdType folded = distance->GetNumberOfFoldedFaces();
      std::cout << Inputs[k] << ": folded faces of M^" << L << ": " << folded << " of "
                << extract->GetOutput()->GetNumberOfPolys() << "\n";
      EXPECT_LE(folded, bound[L - 3][k]) << Inputs[k] << ": M^" << L;
      EXPECT_GT(folded, 0) << Inputs[k] << ": M^" << L << " (the count ran)";
    }
  }
}

TEST(Hierarchy, QuadrupedsErrorAtM4WithAndWithoutStretchReduction)
{
  // The main job's Table 1 at M^4 (`mimesh error`'s Metro-style RMS, % of S^k's diagonal):
  // with the parameterization's default stretch reduction, and again with eq. (1) alone
  // (StretchIterations 0: only the parameterizations and the fit re-execute). Measured:
  // 0.059, 0.083, 0.048 with it; 0.109, 0.155, 0.081 without (the latter before the
  // partition's heuristic weights). The issue asks for 0.10% at
  // most on each input.
  constexpr int n = 4;
  Fitted f = Fit(std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json", n);
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputConnection(f.Fit->GetOutputPort());
  extract->SetLevel(n);
  vtkNew<vtkMIMeshSurfaceDistance> distance;
  distance->SetApproximationConnection(extract->GetOutputPort());
  auto rms = [&](int k)
  {
    extract->SetTarget(k);
    distance->SetReferenceData(f.Pipeline->GetInputReader(k)->GetOutput());
    distance->Update();
    EXPECT_EQ(distance->GetLastError(), "");
    return distance->GetRMSPercent();
  };
  const double bound[3] = { 0.10, 0.10, 0.10 };
  std::vector<double> reduced(3);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_GT(f.Pipeline->GetParameterization(k)->GetNumberOfStretchIterations(), 0);
    reduced[k] = rms(k);
    EXPECT_LE(reduced[k], bound[k]) << Inputs[k];
  }
  for (int k = 0; k < 3; ++k)
  {
    f.Pipeline->GetParameterization(k)->SetStretchIterations(0);
  }
  for (int k = 0; k < 3; ++k)
  {
    const double alone = rms(k);
    std::cout << Inputs[k] << ": RMS at M^4 " << reduced[k] << "% with stretch reduction, "
              << alone << "% with eq. (1) alone\n";
    EXPECT_LT(reduced[k], 0.75 * alone) << Inputs[k];
  }
}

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
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progress);
  onProgress->SetCallback([](vtkObject*, unsigned long, void* list, void* amount)
    { static_cast<std::vector<double>*>(list)->push_back(*static_cast<double*>(amount)); });
  f.Fit->AddObserver(vtkCommand::ProgressEvent, onProgress);
  f.Fit->SetLevel(3);
  blend->Update();
  EXPECT_EQ(counts(), (std::array<int, 4>{ 0, 1, 4, 7 }));
  EXPECT_EQ(f.Fit->GetOutput()->GetCompleteLevel(), 3);
  ASSERT_GE(progress.size(), 4u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_EQ(progress.back(), 1.0);
}

TEST(Hierarchy, AnAbortedFitLeavesAnEmptyMIMeshWithoutAnError)
{
  Fitted f = Fit(HandTripleBaseFile(), 1);
  vtkNew<vtkCallbackCommand> abortAfterTheLocators;
  abortAfterTheLocators->SetCallback(
    [](vtkObject* caller, unsigned long, void*, void* amount)
    {
      if (*static_cast<double*>(amount) > 0.0)
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      }
    });
  f.Fit->AddObserver(vtkCommand::ProgressEvent, abortAfterTheLocators);
  f.Fit->SetLevel(3);
  MessageCollector messages(f.Fit);
  EXPECT_EQ(f.Fit->GetExecutive()->Update(), 1);
  EXPECT_TRUE(messages.Errors.empty());
  EXPECT_EQ(f.Fit->GetOutput()->GetNumberOfFaces(), 0);
  EXPECT_EQ(f.Fit->GetLastError(), "");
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

  // An input without position arrays.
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
  vtkNew<vtkMIMeshExtractLevel> extractFloat;
  extractFloat->SetInputConnection(chain.Fit.Fit->GetOutputPort());
  extractFloat->SetLevel(2);
  extractFloat->SetOutputPointsPrecision(vtkAlgorithm::SINGLE_PRECISION);
  vtkNew<vtkMIMeshBlend> blendFloat;
  blendFloat->SetInputConnection(extractFloat->GetOutputPort());
  auto farthest = [](vtkPolyData* a, vtkPolyData* b)
  {
    double worst = 0.0;
    for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v)
    {
      double p[3], q[3];
      a->GetPoint(v, p);
      b->GetPoint(v, q);
      worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
    }
    return worst;
  };
  for (const auto& w : { std::vector<double>{ 1.0, 0.0, 0.0 }, std::vector<double>{ 0.2, 0.3, 0.5 },
         std::vector<double>{ 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 } })
  {
    for (vtkMIMeshBlend* b : { chain.Blend.Get(), blendFloat.Get() })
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
    EXPECT_LT(farthest(floats, doubles), 1e-6 * Diagonal(doubles)) << w[0] << " " << w[1];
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
  EXPECT_LT(
    farthest(many->GetOutput(), blendFloat->GetOutput()), 1e-6 * Diagonal(blendFloat->GetOutput()));
}

TEST(Hierarchy, ExtractRefusesALevelBeyondTheFitAndAMissingTarget)
{
  Fitted f = Fit(HandTripleBaseFile(), 2);
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputConnection(f.Fit->GetOutputPort());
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
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputConnection(f.Fit->GetOutputPort());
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

TEST(Hierarchy, FitRefusesInputsThatDoNotMatchTheBaseMesh)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(HandTripleBaseFile());
  ASSERT_TRUE(pipeline->Update()) << pipeline->GetLastError();
  using Errors = std::vector<std::string>;
  auto run = [&](std::vector<vtkAlgorithmOutput*> inputs)
  {
    vtkNew<vtkMIMeshFit> fit;
    fit->SetBaseConnection(pipeline->GetBaseReader()->GetOutputPort());
    for (auto* in : inputs)
    {
      fit->AddParameterizationConnection(in);
    }
    fit->SetLevel(1);
    MessageCollector messages(fit);
    const int status = fit->GetExecutive()->Update();
    EXPECT_EQ(status == 1, messages.Errors.empty());
    if (status != 1)
    {
      EXPECT_EQ(fit->GetOutput()->GetNumberOfFaces(), 0) << "a refusal leaves an empty MIMesh";
      EXPECT_EQ(fit->GetLastError(), messages.Errors.empty() ? "" : messages.Errors[0]);
      // and what is downstream refuses it in turn.
      vtkNew<vtkMIMeshExtractLevel> extract;
      extract->SetInputData(fit->GetOutput());
      MessageCollector downstream(extract);
      EXPECT_EQ(extract->GetExecutive()->Update(), 0);
      EXPECT_EQ(downstream.Errors,
        Errors{ "the input has no MIMesh (an empty hierarchy: did the fit fail?)" });
    }
    return messages.Errors;
  };
  auto* p0 = pipeline->GetOutputPort(0);
  auto* p1 = pipeline->GetOutputPort(1);
  auto* p2 = pipeline->GetOutputPort(2);
  EXPECT_EQ(run({ p0, p1, p2 }), Errors{});
  EXPECT_EQ(run({ p0, p1 }),
    Errors{
      "the base mesh has correspondences for 3 inputs, 2 parameterized inputs are connected" });
  EXPECT_EQ(run({ p0, p2, p1 }),
    Errors{
      "connection 1 on port 1 is input 2 (its mimesh.InputIndex): connect the inputs in order" });
  EXPECT_EQ(run({ p0, pipeline->GetPartition(1)->GetOutputPort(0), p2 }),
    Errors{ "input 1 is not parameterized: it needs the point arrays mimesh.BaseFace, "
            "mimesh.BaseCoordinates, mimesh.CornerId, mimesh.CurveId and the cell array "
            "mimesh.PatchId (as vtkMIMeshParameterize writes them)" });
  EXPECT_EQ(run({}), Errors{ "no parameterized input on port 1" });

  // Broken parameterizations: a parameter that is not a number, a curve point off its edge,
  // a patch of flat triangles only (each one made (c0, c0, c1) of its base face's corners),
  // which the patch layout (vtkMIMeshPatchLayout) refuses before any parameter is read.
  auto broken = [&](int k, auto&& edit)
  {
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(pipeline->GetParameterization(k)->GetOutput());
    edit(copy.Get());
    vtkNew<vtkMIMeshFit> fit;
    fit->SetBaseConnection(pipeline->GetBaseReader()->GetOutputPort());
    for (int j = 0; j < 3; ++j)
    {
      if (j == k)
      {
        fit->AddInputData(1, copy);
      }
      else
      {
        fit->AddParameterizationConnection(pipeline->GetOutputPort(j));
      }
    }
    MessageCollector messages(fit);
    EXPECT_EQ(fit->GetExecutive()->Update(), 0);
    EXPECT_EQ(fit->GetOutput()->GetNumberOfFaces(), 0);
    return messages.Errors;
  };
  auto* faceOf = vtkIdTypeArray::SafeDownCast(
    pipeline->GetParameterization(2)->GetOutput()->GetPointData()->GetArray(Names::BaseFace()));
  vtkIdType inner = -1; // a point inside patch 2, not on its boundary
  auto* corner = vtkIdTypeArray::SafeDownCast(
    pipeline->GetParameterization(2)->GetOutput()->GetPointData()->GetArray(Names::CornerId()));
  auto* curve = vtkIdTypeArray::SafeDownCast(
    pipeline->GetParameterization(2)->GetOutput()->GetPointData()->GetArray(Names::CurveId()));
  for (vtkIdType i = 0; i < faceOf->GetNumberOfValues() && inner < 0; ++i)
  {
    inner = faceOf->GetValue(i) == 2 && corner->GetValue(i) < 0 && curve->GetValue(i) < 0 ? i : -1;
  }
  ASSERT_GE(inner, 0);
  EXPECT_EQ(
    broken(2, [inner](vtkPolyData* m)
      { m->GetPointData()->GetArray(Names::BaseCoordinates())->SetComponent(inner, 1, NAN); }),
    Errors{
      "input 2: point " + std::to_string(inner) + " has a parameter that is not a finite number" });
  // A curve point moved off its base edge (here, with every parameter of patch 2 onto u = v).
  EXPECT_EQ(broken(1,
              [](vtkPolyData* m)
              {
                auto* uv = m->GetPointData()->GetArray(Names::BaseCoordinates());
                auto* face = m->GetPointData()->GetArray(Names::BaseFace());
                for (vtkIdType i = 0; i < uv->GetNumberOfTuples(); ++i)
                {
                  if (face->GetComponent(i, 0) == 2)
                  {
                    uv->SetComponent(i, 1, uv->GetComponent(i, 0));
                  }
                }
              }),
    Errors{ "input 1: point 608 of a triangle of patch 3 has its parameter in base face 2, not "
            "on that patch's base face" });
  vtkNew<vtkIdList> face2;
  pipeline->GetBaseReader()->GetOutput()->GetCellPoints(2, face2);
  const vtkIdType c0 = face2->GetId(0), c1 = face2->GetId(1);
  EXPECT_EQ(broken(0,
              [c0, c1](vtkPolyData* m)
              {
                auto* patch = m->GetCellData()->GetArray(Names::PatchId());
                auto* cornerOf = m->GetPointData()->GetArray(Names::CornerId());
                std::map<double, vtkIdType> pointOf; // base vertex -> its corner point
                for (vtkIdType i = 0; i < cornerOf->GetNumberOfTuples(); ++i)
                {
                  pointOf.emplace(cornerOf->GetComponent(i, 0), i);
                }
                vtkNew<vtkCellArray> polys;
                vtkNew<vtkIdList> ids;
                for (vtkIdType c = 0; c < m->GetNumberOfCells(); ++c)
                {
                  m->GetCellPoints(c, ids);
                  if (patch->GetComponent(c, 0) == 2)
                  {
                    const vtkIdType flat[3] = { pointOf[c0], pointOf[c0], pointOf[c1] };
                    polys->InsertNextCell(3, flat);
                    continue;
                  }
                  polys->InsertNextCell(ids);
                }
                m->SetPolys(polys);
              }),
    Errors{ "input 0: patch 2 is not a disk: edge 0-0 is in 200 of its triangles" });
}
