// Detail coefficients (eq. (5), vtkMIMeshDetails): known answers on an octahedron, and the
// MIMesh as M^0 plus details, losslessly, on every level and input of the quadrupeds, uniform
// and adaptive.
#include "TestFitSupport.h"
#include "TestSupport.h"

#include "vtkDoubleArray.h"
#include "vtkMIMeshDetails.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

using namespace mimesh_test;

TEST(Details, KnownAnswersOnAnOctahedron)
{
  vtkNew<vtkMIMeshHierarchy> h;
  ASSERT_TRUE(h->InitializeBase(OctahedronMesh(), 1)) << h->GetLastError();
  h->Subdivide(0);
  h->Subdivide(h->GetFaceChild(0, 3)); // level 2 vertices, parents at level 1
  for (vtkIdType v = 0; v < 6; ++v)
  {
    double p[3] = { double(v), 2.0 * v, -1.0 * v };
    h->SetPosition(0, v, p);
  }
  for (vtkIdType v = 6; v < h->GetNumberOfVertices(); ++v)
  {
    vtkIdType parents[2];
    h->GetVertexParents(v, parents);
    double a[3], b[3], p[3];
    h->GetPosition(0, parents[0], a);
    h->GetPosition(0, parents[1], b);
    for (int j = 0; j < 3; ++j)
    {
      p[j] = 0.5 * (a[j] + b[j]) + (j == 2 ? 0.25 * v : 0.0);
    }
    h->SetPosition(0, v, p);
  }
  vtkSmartPointer<vtkDoubleArray> d = vtkMIMeshDetails::Compute(h, 0);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(vtkMIMeshDetails::Compute(h, 1), nullptr) << "no input 1";
  ASSERT_EQ(d->GetNumberOfTuples(), h->GetNumberOfVertices());
  for (vtkIdType v = 0; v < h->GetNumberOfVertices(); ++v)
  {
    double dv[3], p[3];
    d->GetTypedTuple(v, dv);
    h->GetPosition(0, v, p);
    if (v < 6)
    {
      EXPECT_EQ(dv[0], p[0]) << "a base vertex's entry is its position";
      EXPECT_EQ(dv[2], p[2]);
    }
    else
    {
      EXPECT_EQ(dv[0], 0.0) << v;
      EXPECT_EQ(dv[1], 0.0) << v;
      EXPECT_EQ(dv[2], 0.25 * v) << v;
    }
  }
  vtkSmartPointer<vtkDoubleArray> rebuilt = vtkMIMeshDetails::Reconstruct(h, d);
  ASSERT_NE(rebuilt, nullptr);
  for (vtkIdType v = 0; v < h->GetNumberOfVertices(); ++v)
  {
    for (int j = 0; j < 3; ++j)
    {
      EXPECT_EQ(rebuilt->GetComponent(v, j), h->GetPositions(0)->GetComponent(v, j)) << v;
    }
  }
  // The refinement orders level 1's three midpoints before level 2's three.
  const vtkMIMeshDetails::Refinement r = vtkMIMeshDetails::MakeRefinement(h);
  EXPECT_EQ(r.LevelStart, (std::vector<vtkIdType>{ 0, 3, 6 }));
  EXPECT_EQ(r.Order, (std::vector<vtkIdType>{ 6, 7, 8, 9, 10, 11 }));
  vtkNew<vtkDoubleArray> wrong;
  wrong->SetNumberOfComponents(3);
  wrong->SetNumberOfTuples(3);
  EXPECT_EQ(vtkMIMeshDetails::Reconstruct(h, wrong), nullptr);
}

namespace
{
// The largest distance between the rebuilt and the fitted positions of the vertices of each
// level, over the bounding-box diagonal of the input's positions.
std::vector<double> RelativeErrorPerLevel(vtkMIMeshHierarchy* h, int k)
{
  vtkSmartPointer<vtkDoubleArray> rebuilt =
    vtkMIMeshDetails::Reconstruct(h, vtkMIMeshDetails::Compute(h, k));
  vtkDoubleArray* fitted = h->GetPositions(k);
  double lo[3], hi[3];
  for (int j = 0; j < 3; ++j)
  {
    double range[2];
    fitted->GetRange(range, j);
    lo[j] = range[0];
    hi[j] = range[1];
  }
  const double diagonal =
    std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
              (hi[2] - lo[2]) * (hi[2] - lo[2]));
  std::vector<double> worst(h->GetMaxLevel() + 1, 0.0);
  for (vtkIdType v = 0; v < h->GetNumberOfVertices(); ++v)
  {
    double a[3], b[3];
    fitted->GetTypedTuple(v, a);
    rebuilt->GetTypedTuple(v, b);
    const double e = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                               (a[2] - b[2]) * (a[2] - b[2]));
    double& w = worst[h->GetVertexLevel(v)];
    w = std::max(w, std::isfinite(e) ? e / diagonal : std::numeric_limits<double>::infinity());
  }
  return worst;
}

void ExpectLossless(vtkMIMeshHierarchy* h)
{
  ASSERT_EQ(h->GetNumberOfInputs(), 3);
  for (int k = 0; k < h->GetNumberOfInputs(); ++k)
  {
    const std::vector<double> worst = RelativeErrorPerLevel(h, k);
    for (size_t l = 0; l < worst.size(); ++l)
    {
      EXPECT_LE(worst[l], 1e-12) << Inputs[k] << ", level " << l;
    }
    EXPECT_EQ(worst[0], 0.0) << "M^0 is stored as it is";
    std::cout << Inputs[k] << ": max relative error of the rebuilt positions "
              << *std::max_element(worst.begin(), worst.end()) << " (levels 0.." << worst.size() - 1
              << ")\n";
  }
}
}

// The paper's re-definition: M^0 and the details give every level's positions back.
TEST(Details, QuadrupedsRebuiltFromTheBaseMeshAndTheDetailsUniformAndAdaptive)
{
  Fitted f = Fit(MainQuadrupedBaseFile(), 4);
  vtkMIMeshHierarchy* h = f.Fit->GetOutput();
  ASSERT_EQ(h->GetCompleteLevel(), 4);
  {
    SCOPED_TRACE("uniform M4");
    ExpectLossless(h);
  }
  f.Fit->SetLevel(0);
  f.Fit->LocalFittingOn();
  f.Fit->SetEpsilon(0.01);
  f.Fit->SetMaximumLevel(5);
  ASSERT_TRUE(f.Pipeline->UpdateFit()) << f.Pipeline->GetLastError();
  h = f.Fit->GetOutput();
  ASSERT_GT(h->GetMaxLevel(), h->GetCompleteLevel()) << "an adaptive hierarchy";
  {
    SCOPED_TRACE("adaptive, epsilon 0.01");
    ExpectLossless(h);
  }
}
