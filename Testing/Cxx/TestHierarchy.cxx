// The MIMesh (paper section 3.3): the hierarchy's data structure on an octahedron, then the
// uniform fit of cow, bull and triceratops through the committed quadruped base mesh: exact
// counts at every level, a closed manifold oriented like the inputs, aligned onto a target.
// The fit's other checks are in TestFit.cxx, the extract's in TestExtractLevel.cxx, the
// blend's in TestBlend.cxx, which stages a change re-executes in TestPipeline.cxx.
#include "TestFitSupport.h"
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPolyDataWriter.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

using namespace mimesh_test;
using Names = vtkMIMeshArrayNames;

TEST(Hierarchy, QuadTreesSharedVerticesAndLeavesAtDifferentLevels)
{
  vtkNew<vtkMIMeshHierarchy> h;
  EXPECT_EQ(h->GetCompleteLevel(), -1);
  EXPECT_FALSE(h->InitializeBase(OctahedronMesh(), 0));
  EXPECT_EQ(h->GetLastError(), "a MIMesh needs 1 to 65536 inputs, 0 were given");
  ASSERT_TRUE(h->InitializeBase(OctahedronMesh(), 2)) << h->GetLastError();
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

  vtkMIMeshExtractLevel* extract = f.Pipeline->GetExtract();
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
  vtkMIMeshBlend* blend = f.Pipeline->GetBlend(0);
  const double third[3] = { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 };
  blend->SetWeights(3, third);
  vtkNew<vtkMIMeshPolyDataWriter> writer;
  writer->SetInputConnection(blend->GetOutputPort());
  const std::string file = ScratchDirectory() + "/level4_centroid_aligned.vtp";
  writer->SetFileName(file.c_str());
  EXPECT_EQ(writer->Write(), 1) << writer->GetLastError();
  std::cout << "wrote " << file << "\n";
}
