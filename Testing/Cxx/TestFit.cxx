// The uniform fit (paper section 3.3) of cow, bull and triceratops through the quadruped base
// meshes: every vertex on its input, curve vertices on the curves and shared, error decreasing
// with the level, Table 1 at M^4, the fold-over target (a known gap); and the fit's abort and
// refusals. Every MIMesh comes from the one pipeline (vtkMIMeshPipeline), except where a test
// connects the fit by hand on purpose.
#include "TestFitSupport.h"
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPolyDataWriter.h"
#include "vtkMIMeshSurfaceDistance.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <set>

using namespace mimesh_test;
using Names = vtkMIMeshArrayNames;

namespace
{
// Every vertex of M^n on S^k (the extract's output), within 1e-6 of the diagonal.
void ExpectEveryVertexOnTheInput(vtkPolyData* m, vtkPolyData* surface, int k, int n)
{
  const double diagonal = Diagonal(surface);
  vtkNew<vtkStaticCellLocator> onSurface;
  onSurface->SetDataSet(surface);
  onSurface->BuildLocator();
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
}

// Inside the patches, eq. (2) as a linear scan would place them: the triangle of the patch
// (in the parameterization's own coordinates) that holds the vertex's parameter.
void ExpectInnerVerticesWhereALinearScanPlacesThem(const Fitted& f, int k)
{
  vtkMIMeshHierarchy* h = f.Fit->GetOutput();
  vtkMIMeshBaseTopology* base = h->GetBaseTopology();
  const double diagonal = Diagonal(f.Pipeline->GetInputReader(k)->GetOutput());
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
        ASSERT_TRUE(
          f.Pipeline->GetParameterization(k)->GetPatchCoordinates(face, cutTriangles[t][j], q[j]));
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
    worstScan = std::max(worstScan, std::sqrt(vtkMath::Distance2BetweenPoints(p, scan)) / diagonal);
  }
  EXPECT_EQ(checked, 76 * 7 * 6 / 2) << "the inner vertices of levels 1..3";
  EXPECT_EQ(outside, 0) << Inputs[k];
  EXPECT_LT(worstScan, 1e-12) << Inputs[k];
  std::cout << Inputs[k] << ": " << checked
            << " inner vertices of M^3 against a linear scan: " << outside
            << " in no triangle, farthest " << worstScan << " of the diagonal\n";
}

// Vertices on a base edge lie on that edge's curve on S^k, 2^n - 1 per edge, and are one
// vertex of the faces of both patches beside it (m: M^n on input k).
void ExpectEdgeVerticesOnTheirCurvesAndShared(const Fitted& f, vtkPolyData* m, int k, int n)
{
  vtkMIMeshHierarchy* h = f.Fit->GetOutput();
  vtkMIMeshBaseTopology* base = h->GetBaseTopology();
  const double diagonal = Diagonal(f.Pipeline->GetInputReader(k)->GetOutput());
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
}

// RMS distance from S^k's vertices to M^L, in % of the diagonal (the paper's Table 1),
// decreasing with L = 0..n; returns M^n's.
double ExpectErrorDecreasing(vtkMIMeshExtractLevel* extract, vtkPolyData* surface, int k, int n)
{
  const double diagonal = Diagonal(surface);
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
  return previous;
}

// The centroid blend (eq. (6), t = 1/3 each) of the extract's level is the mean of the three
// positions, with unit normals outward on the whole.
void ExpectCentroidBlendIsTheMean(vtkMIMeshBlend* blend, vtkMIMeshExtractLevel* extract)
{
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
}
} // namespace

TEST(Hierarchy, QuadrupedsEveryVertexOnItsInputCurvesSharedAndErrorDecreasing)
{
  constexpr int n = 4;
  Fitted f = Fit(QuadrupedBaseFile(), n);
  const std::string dir = ScratchDirectory();
  vtkMIMeshExtractLevel* extract = f.Pipeline->GetExtract();
  for (int k = 0; k < 3; ++k)
  {
    vtkPolyData* surface = f.Pipeline->GetInputReader(k)->GetOutput();
    extract->SetLevel(n);
    extract->SetTarget(k);
    extract->Update();
    vtkPolyData* m = extract->GetOutput();
    ExpectEveryVertexOnTheInput(m, surface, k, n);
    ExpectInnerVerticesWhereALinearScanPlacesThem(f, k);
    ExpectEdgeVerticesOnTheirCurvesAndShared(f, m, k, n);
    // The error falls from level to level (its values, with the main base mesh's, are
    // mimesh_benchmark_fit's and `mimesh error`'s to print, not this test's to pin).
    ExpectErrorDecreasing(extract, surface, k, n);

    // For looking at: M^n on each input.
    extract->SetLevel(n);
    extract->Update();
    vtkNew<vtkMIMeshPolyDataWriter> writer;
    writer->SetInputConnection(extract->GetOutputPort());
    writer->SetFileName((dir + "/level" + std::to_string(n) + "_" + Inputs[k] + ".vtp").c_str());
    EXPECT_EQ(writer->Write(), 1);
  }
  vtkMIMeshBlend* blend = f.Pipeline->GetBlend(0);
  ExpectCentroidBlendIsTheMean(blend, extract);
  vtkNew<vtkMIMeshPolyDataWriter> writer;
  writer->SetInputConnection(blend->GetOutputPort());
  writer->SetFileName((dir + "/level" + std::to_string(n) + "_centroid.vtp").c_str());
  EXPECT_EQ(writer->Write(), 1);
  std::cout << "wrote the levels and the centroid blend to " << dir << "\n";
}

// The target: no folded face at M^1..M^4 on any input of the main job's MIMesh
// (Data/quadrupeds.json, 100 base faces), as `mimesh error` counts them, with the
// correspondence stage (vtkMIMeshOptimizeCorrespondence, issue 13). A known gap: without the
// stage every vertex is at the surface point of its shared parameter (eq. (2);
// QuadrupedsEveryVertexOnItsInput...), and the folded faces are slivers where one input's
// parameterization shears within a face; the stage removes part of them (about 40% at M^4),
// none of it adding a fold at any level. The counts with and without it are a table of
// mimesh_benchmark_foldovers (Testing/Benchmarks/README.md, "Fold-overs").
TEST(Hierarchy, DISABLED_QuadrupedsNoFoldOversAtM1ToM4)
{
  constexpr int n = 4;
  Fitted f = Fit(MainQuadrupedBaseFile(), n);
  f.Pipeline->SetOptimizeCorrespondence(true);
  ASSERT_TRUE(f.Pipeline->UpdateFit()) << f.Pipeline->GetLastError();
  vtkMIMeshExtractLevel* extract = f.Pipeline->GetExtract();
  vtkNew<vtkMIMeshSurfaceDistance> distance;
  distance->SetSamplesFactor(0.01); // the count needs no samples
  distance->SetApproximationConnection(extract->GetOutputPort());
  for (int k = 0; k < 3; ++k)
  {
    extract->SetTarget(k);
    distance->SetReferenceData(f.Pipeline->GetInputReader(k)->GetOutput());
    for (int L = 1; L <= n; ++L)
    {
      extract->SetLevel(L);
      distance->Update();
      ASSERT_EQ(distance->GetLastError(), "");
      EXPECT_EQ(distance->GetNumberOfFoldedFaces(), 0) << Inputs[k] << ": M^" << L;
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
  Fitted f = Fit(MainQuadrupedBaseFile(), n);
  vtkMIMeshExtractLevel* extract = f.Pipeline->GetExtract();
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
    std::cout << Inputs[k] << ": RMS at M^4 " << reduced[k] << "% with stretch reduction, " << alone
              << "% with eq. (1) alone\n";
    EXPECT_LT(reduced[k], 0.75 * alone) << Inputs[k];
  }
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

TEST(Hierarchy, FitRefusesInputsThatDoNotMatchTheBaseMesh)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(HandTripleBaseFile());
  ASSERT_TRUE(pipeline->Update()) << pipeline->GetLastError();
  using Errors = std::vector<std::string>;
  // Fits connected by hand, not the pipeline's: the point is connections it never makes
  // (too few inputs, out of order, unparameterized, edited copies).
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
