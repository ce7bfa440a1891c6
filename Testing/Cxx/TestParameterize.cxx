// The parameterization (paper section 3.2, eq. (1)) on cut meshes built here (the octahedron
// fixtures of TestParameterizeFixture.h), since the partition does not exist yet: an
// octahedron whose faces are subdivided into n x n triangles, flat, on the unit sphere,
// jittered, or stretched. Exact counts where they are exact, invariants (no flips, areas add
// up) over every fixture and weight. Its refusals, progress and abort are in
// TestParameterizeRefusals.cxx.
#include "TestParameterizeFixture.h"
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <vector>

using namespace mimesh_test;
using Names = vtkMIMeshArrayNames;

TEST(Parameterize, DefaultsAndOptions)
{
  vtkNew<vtkMIMeshParameterize> filter;
  EXPECT_EQ(filter->GetWeights(), vtkMIMeshParameterize::FLOATER_SHAPE_PRESERVING);
  EXPECT_EQ(filter->GetFailOnFlips(), 0);
  filter->SetWeightsToUniform();
  EXPECT_EQ(filter->GetWeights(), vtkMIMeshParameterize::UNIFORM);
  filter->SetWeightsToMeanValue();
  EXPECT_EQ(filter->GetWeights(), vtkMIMeshParameterize::MEAN_VALUE);
  filter->SetWeights(7);
  EXPECT_EQ(filter->GetWeights(), vtkMIMeshParameterize::UNIFORM) << "clamped";
  filter->SetWeightsToShapePreserving();
  EXPECT_EQ(filter->GetWeights(), vtkMIMeshParameterize::FLOATER_SHAPE_PRESERVING);
  filter->FailOnFlipsOn();
  EXPECT_EQ(filter->GetFailOnFlips(), 1);
  EXPECT_EQ(filter->GetSolver(), vtkMIMeshParameterize::SOLVER_ITERATIVE);
  filter->SetSolverToDirect();
  EXPECT_EQ(filter->GetSolver(), vtkMIMeshParameterize::SOLVER_DIRECT);
  EXPECT_EQ(filter->GetStretchIterations(), 3);
  filter->SetStretchIterations(-1);
  EXPECT_EQ(filter->GetStretchIterations(), 0) << "clamped";
  EXPECT_EQ(filter->GetNumberOfPatches(), 0) << "nothing before an execution";
  double uv[2];
  EXPECT_FALSE(filter->GetPatchCoordinates(0, 0, uv));
}

TEST(Parameterize, IterativeAndDirectSolvesAgree)
{
  const Octahedron o = MakeOctahedron(20, Shape::Stretched);
  for (int w : AllWeights)
  {
    const Parameterized iterative = Parameterize(o.Cut, o.Base, w);
    const Parameterized direct =
      Parameterize(o.Cut, o.Base, w, false, vtkMIMeshParameterize::SOLVER_DIRECT);
    ASSERT_TRUE(iterative.Succeeded && direct.Succeeded);
    EXPECT_EQ(iterative.Filter->GetNumberOfDirectSolves(), 0) << WeightName(w);
    EXPECT_EQ(direct.Filter->GetNumberOfDirectSolves(), 8) << WeightName(w);
    double worst = 0.0;
    for (vtkIdType p = 0; p < o.Cut->GetNumberOfPoints(); ++p)
    {
      for (int c = 0; c < 2; ++c)
      {
        worst = std::max(worst, std::abs(iterative.Coordinates()->GetComponent(p, c) -
                                         direct.Coordinates()->GetComponent(p, c)));
      }
    }
    EXPECT_LT(worst, 1e-11) << WeightName(w);
  }
}

// Patches of 2,485 unknowns, past the size from which BiCGSTAB is preconditioned by the
// multigrid (vtkMIMeshMultigrid.h), with the stretch rounds on.
TEST(Parameterize, LargePatchesSolvedWithTheMultigridAgreeWithTheDirectSolve)
{
  const Octahedron o = MakeOctahedron(72, Shape::Stretched);
  const Parameterized iterative = Parameterize(o.Cut, o.Base, vtkMIMeshParameterize::MEAN_VALUE);
  const Parameterized direct = Parameterize(
    o.Cut, o.Base, vtkMIMeshParameterize::MEAN_VALUE, false, vtkMIMeshParameterize::SOLVER_DIRECT);
  ASSERT_TRUE(iterative.Succeeded && direct.Succeeded);
  EXPECT_EQ(iterative.Filter->GetNumberOfDirectSolves(), 0);
  EXPECT_EQ(iterative.Filter->GetNumberOfFlippedTriangles(), 0);
  double worst = 0.0;
  for (vtkIdType p = 0; p < o.Cut->GetNumberOfPoints(); ++p)
  {
    for (int c = 0; c < 2; ++c)
    {
      worst = std::max(worst, std::abs(iterative.Coordinates()->GetComponent(p, c) -
                                       direct.Coordinates()->GetComponent(p, c)));
    }
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(Parameterize, OctahedralSphereCounts)
{
  const int n = 16;
  const Octahedron o = MakeOctahedron(n, Shape::Sphere);
  const auto& topo = *o.Topology;
  ASSERT_EQ(o.Cut->GetNumberOfCells(), 8 * n * n);
  ASSERT_EQ(o.Cut->GetNumberOfPoints(), 4 * n * n + 2); // V = F / 2 + 2 on a closed sphere
  const Parameterized r = Parameterize(o.Cut, o.Base);
  ASSERT_TRUE(r.Succeeded) << r.Filter->GetLastError();
  EXPECT_TRUE(r.Errors.empty());
  EXPECT_TRUE(r.Warnings.empty());
  EXPECT_EQ(r.Filter->GetNumberOfPatches(), 8);
  EXPECT_EQ(r.Filter->GetNumberOfInteriorPoints(), 8 * (n - 1) * (n - 2) / 2);
  EXPECT_EQ(r.Filter->GetNumberOfFlippedTriangles(), 0);
  EXPECT_TRUE(r.Filter->GetIsBijective());
  EXPECT_EQ(r.Filter->GetNumberOfWeightFallbacks(), 0);
  EXPECT_GT(r.Filter->GetSolveTime(), 0.0);

  // Everything of the input passes, and the two arrays are added.
  vtkPolyData* out = r.Output();
  EXPECT_EQ(out->GetNumberOfPoints(), o.Cut->GetNumberOfPoints());
  EXPECT_EQ(out->GetNumberOfCells(), o.Cut->GetNumberOfCells());
  EXPECT_NE(Ids(out->GetCellData(), Names::PatchId()), nullptr);
  EXPECT_NE(Ids(out->GetPointData(), Names::CornerId()), nullptr);
  EXPECT_NE(Ids(out->GetPointData(), Names::CurveId()), nullptr);
  vtkIdTypeArray* face = r.Face();
  vtkDoubleArray* uv = r.Coordinates();
  ASSERT_NE(face, nullptr);
  ASSERT_NE(uv, nullptr);
  ASSERT_EQ(uv->GetNumberOfComponents(), 2);

  // The smallest patch that holds each point, from the grid.
  std::vector<vtkIdType> expected(o.Cut->GetNumberOfPoints(), -1);
  for (vtkIdType f = 7; f >= 0; --f)
  {
    for (vtkIdType id : o.Grid[f])
    {
      if (id >= 0)
      {
        expected[id] = f;
      }
    }
  }
  vtkIdTypeArray* corner = Ids(o.Cut->GetPointData(), Names::CornerId());
  vtkIdTypeArray* curve = Ids(o.Cut->GetPointData(), Names::CurveId());
  vtkIdType corners = 0, curvePoints = 0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    ASSERT_EQ(face->GetValue(p), expected[p]) << "point " << p;
    const vtkIdType f = face->GetValue(p);
    const double* c = uv->GetTuple2(p);
    if (corner->GetValue(p) >= 0)
    {
      ++corners;
      const auto& fc = topo.Face(f);
      const int i =
        static_cast<int>(std::find(fc.begin(), fc.end(), corner->GetValue(p)) - fc.begin());
      EXPECT_EQ(c[0], i == 1 ? 1.0 : 0.0) << "corner point " << p;
      EXPECT_EQ(c[1], i == 2 ? 1.0 : 0.0) << "corner point " << p;
    }
    else if (curve->GetValue(p) >= 0)
    {
      ++curvePoints;
      EXPECT_EQ(ThirdWeight(topo, f, curve->GetValue(p), c), 0.0) << "curve point " << p;
      EXPECT_GT(CurveT(topo, f, curve->GetValue(p), c), 0.0);
      EXPECT_LT(CurveT(topo, f, curve->GetValue(p), c), 1.0);
    }
    else
    {
      const auto w = Weights(c);
      EXPECT_GT(*std::min_element(w.begin(), w.end()), 0.0) << "interior point " << p;
    }
  }
  EXPECT_EQ(corners, 6);
  EXPECT_EQ(curvePoints, 12 * (n - 1));
}

TEST(Parameterize, CurvePointsGetTheSameTFromBothPatches)
{
  for (Shape shape : { Shape::Jittered, Shape::Stretched })
  {
    const Octahedron o = MakeOctahedron(20, shape);
    const auto& topo = *o.Topology;
    const Parameterized r = Parameterize(o.Cut, o.Base);
    ASSERT_TRUE(r.Succeeded) << r.Filter->GetLastError();
    vtkIdType checked = 0;
    for (vtkIdType e = 0; e < topo.GetNumberOfEdges(); ++e)
    {
      // Recompute t: 3D arc length from the smaller vertex over the whole length.
      const auto& curve = o.Curves[e];
      std::vector<double> length(curve.size(), 0.0);
      for (size_t k = 1; k < curve.size(); ++k)
      {
        double a[3], b[3];
        o.Cut->GetPoint(curve[k - 1], a);
        o.Cut->GetPoint(curve[k], b);
        length[k] = length[k - 1] + std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      }
      const auto [f1, f2] = topo.EdgeFaces(e);
      for (size_t k = 1; k + 1 < curve.size(); ++k)
      {
        const vtkIdType p = curve[k];
        double uv1[2], uv2[2];
        ASSERT_TRUE(r.Filter->GetPatchCoordinates(f1, p, uv1));
        ASSERT_TRUE(r.Filter->GetPatchCoordinates(f2, p, uv2));
        const double t1 = CurveT(topo, f1, e, uv1), t2 = CurveT(topo, f2, e, uv2);
        EXPECT_EQ(t1, t2) << ShapeName(shape) << ": point " << p << " of edge " << e;
        EXPECT_NEAR(t1, length[k] / length.back(), 1e-12) << ShapeName(shape) << ": point " << p;
        EXPECT_EQ(ThirdWeight(topo, f1, e, uv1), 0.0);
        EXPECT_EQ(ThirdWeight(topo, f2, e, uv2), 0.0);
        // The output keeps the smaller patch's coordinates.
        EXPECT_EQ(r.Face()->GetValue(p), std::min(f1, f2));
        const double* out = r.Coordinates()->GetTuple2(p);
        const double* kept = f1 < f2 ? uv1 : uv2;
        EXPECT_EQ(out[0], kept[0]);
        EXPECT_EQ(out[1], kept[1]);
        ++checked;
      }
    }
    EXPECT_EQ(checked, 12 * 19);
  }
}

TEST(Parameterize, NoFlipsAndAreasAddUpOnEveryFixtureWithEveryWeight)
{
  const int n = 20;
  for (Shape shape : { Shape::Flat, Shape::Sphere, Shape::Jittered, Shape::Stretched })
  {
    const Octahedron o = MakeOctahedron(n, shape);
    std::vector<std::vector<double>> uvs;
    for (int w : AllWeights)
    {
      const std::string what = std::string(ShapeName(shape)) + ", " + WeightName(w);
      const Parameterized r = Parameterize(o.Cut, o.Base, w);
      ASSERT_TRUE(r.Succeeded) << what << ": " << r.Filter->GetLastError();
      EXPECT_TRUE(r.Warnings.empty()) << what;
      EXPECT_EQ(r.Filter->GetNumberOfPatches(), 8) << what;
      EXPECT_EQ(r.Filter->GetNumberOfFlippedTriangles(), 0) << what;
      EXPECT_EQ(r.Filter->GetNumberOfWeightFallbacks(), 0) << what;
      EXPECT_EQ(r.Filter->GetNumberOfDirectSolves(), 0) << what << ": BiCGSTAB converged";
      for (vtkIdType p = 0; p < 8; ++p)
      {
        EXPECT_EQ(r.Filter->GetPatchFlippedTriangles(p), 0) << what << ", patch " << p;
        EXPECT_LE(std::abs(r.Filter->GetPatchAreaError(p)), 1e-9) << what << ", patch " << p;
        EXPECT_TRUE(r.Filter->GetPatchIsBijective(p)) << what << ", patch " << p;
      }
      EXPECT_TRUE(r.Filter->GetIsBijective()) << what;
      vtkDoubleArray* uv = r.Coordinates();
      uvs.emplace_back(uv->GetPointer(0), uv->GetPointer(0) + 2 * uv->GetNumberOfTuples());
    }
    // The weights did make a difference (the option reached the solve), except on flat
    // patches, which every one of them reproduces.
    double differs = 0.0;
    for (size_t k = 0; k < uvs[0].size(); ++k)
    {
      differs = std::max(differs, std::abs(uvs[0][k] - uvs[2][k]));
    }
    if (shape == Shape::Flat)
    {
      EXPECT_LT(differs, 1e-12);
    }
    else
    {
      EXPECT_GT(differs, 1e-3) << ShapeName(shape);
    }
  }
}

TEST(Parameterize, FlatPatchesReproduceTheRegularGrid)
{
  // Planar one-rings are reproduced exactly by all three weights (the regular grid's
  // neighbours average to the centre even with uniform weights), and chord length along a
  // straight, evenly divided edge is the grid's own spacing.
  const int n = 12;
  const Octahedron o = MakeOctahedron(n, Shape::Flat);
  for (int w : AllWeights)
  {
    const Parameterized r = Parameterize(o.Cut, o.Base, w);
    ASSERT_TRUE(r.Succeeded);
    double worst = 0.0;
    for (vtkIdType f = 0; f < 8; ++f)
    {
      worst = std::max(worst, DistanceFromGrid(r, o, f));
    }
    EXPECT_LT(worst, 1e-12) << WeightName(w);
  }
}

TEST(Parameterize, SpherePatchKeepsItsSymmetryAndStaysNearTheGrid)
{
  // Face 0 = (+x, +y, +z): cycling the coordinates turns it by 120 degrees about its centre
  // (grid node (i, j) -> (n - i - j, i)) and swapping y and z mirrors it ((i, j) -> (j, i)).
  // The parameterization must turn and mirror with it, with and without the stretch
  // reduction; eq. (1) alone (0 rounds) stays near the grid, and the rounds lower the stretch.
  const int n = 16;
  const Octahedron o = MakeOctahedron(n, Shape::Sphere);
  for (int w : AllWeights)
  {
    const Parameterized alone =
      Parameterize(o.Cut, o.Base, w, false, vtkMIMeshParameterize::SOLVER_ITERATIVE, 0);
    const Parameterized reduced = Parameterize(o.Cut, o.Base, w);
    ASSERT_TRUE(alone.Succeeded);
    ASSERT_TRUE(reduced.Succeeded);
    EXPECT_EQ(alone.Filter->GetNumberOfStretchIterations(), 0);
    EXPECT_GT(reduced.Filter->GetNumberOfStretchIterations(), 0) << WeightName(w);
    EXPECT_TRUE(reduced.Filter->GetIsBijective()) << WeightName(w);
    for (const Parameterized* r : { &alone, &reduced })
    {
      double asymmetry = 0.0;
      for (int i = 0; i <= n; ++i)
      {
        for (int j = 0; i + j <= n; ++j)
        {
          const auto p = NodeWeights(*r, o, 0, i, j);
          const auto turned = NodeWeights(*r, o, 0, n - i - j, i);
          const auto mirrored = NodeWeights(*r, o, 0, j, i);
          for (int k = 0; k < 3; ++k)
          {
            asymmetry = std::max({ asymmetry, std::abs(turned[(k + 1) % 3] - p[k]),
              std::abs(mirrored[(3 - k) % 3] - p[k]) });
          }
        }
      }
      EXPECT_LT(asymmetry, 1e-9) << WeightName(w);
    }
    const double offGrid = DistanceFromGrid(alone, o, 0);
    // The boundary alone is off the grid by up to 0.045: projected to the sphere, the
    // edge's even steps are uneven in arc length (atan(1/3) / (pi/2) = 0.205 at 1/4).
    // Measured overall: 0.055 shape-preserving, 0.057 mean value, 0.045 uniform.
    EXPECT_LT(offGrid, 0.06) << WeightName(w);
    const double before = PatchStretch(alone, o, 0), after = PatchStretch(reduced, o, 0);
    EXPECT_LT(after, before) << WeightName(w);
    std::cout << "sphere n=" << n << ", " << WeightName(w) << ": largest distance from the grid "
              << offGrid << " (barycentric); L2 stretch " << before << " -> " << after << " after "
              << reduced.Filter->GetNumberOfStretchIterations() << " rounds over 8 patches\n";
  }
}
