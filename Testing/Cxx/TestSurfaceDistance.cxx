// The Metro-style error measurement (paper Table 1): exact answers where geometry gives them
// (a mesh against itself, a sphere against its 1.01 scaled copy within a tessellation bound
// computed from the mesh, planes offset along and across their normal), the cow against a
// decimated cow with every vertex's distance checked against VTK's own closest-point search,
// reproducibility, and every refusal's message word for word.
#include "TestSupport.h"

#include "vtkMIMeshOFFReader.h"
#include "vtkMIMeshSurfaceDistance.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImplicitPolyDataDistance.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkQuadricDecimation.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

using namespace mimesh_test;

namespace
{
struct Outcome
{
  bool Succeeded = false;
  std::vector<std::string> Errors;
};

Outcome Execute(vtkMIMeshSurfaceDistance* filter, vtkPolyData* a, vtkPolyData* s)
{
  filter->SetApproximationData(a);
  filter->SetReferenceData(s);
  MessageCollector messages(filter);
  Outcome o;
  o.Succeeded = filter->GetExecutive()->Update() == 1;
  o.Errors = messages.Errors;
  return o;
}

vtkSmartPointer<vtkPolyData> Moved(vtkPolyData* input, vtkTransform* transform)
{
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(input);
  move->SetTransform(transform);
  move->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  move->Update();
  return move->GetOutput();
}

vtkSmartPointer<vtkPolyData> Read(const std::string& name)
{
  vtkNew<vtkMIMeshOFFReader> reader;
  reader->SetFileName(Mesh(name).c_str());
  reader->Update();
  return reader->GetOutput();
}

/// The unit square [0, 1]^2 at z = 0, in 2 x 20 x 20 triangles, double precision points (so
/// that offsets are exact to 1e-12).
vtkSmartPointer<vtkPolyData> Square()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(0, 0, 0);
  plane->SetPoint1(1, 0, 0);
  plane->SetPoint2(0, 1, 0);
  plane->SetResolution(20, 20);
  plane->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}

double Diagonal(vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

vtkDoubleArray* Distances(vtkPolyData* output)
{
  return vtkDoubleArray::SafeDownCast(
    output->GetPointData()->GetArray(vtkMIMeshSurfaceDistance::DistanceArrayName()));
}

/// Every per-direction and symmetric value, to compare two executions bit for bit.
std::vector<double> AllValues(vtkMIMeshSurfaceDistance* f)
{
  return { f->GetForwardRMS(), f->GetForwardMax(), f->GetBackwardRMS(), f->GetBackwardMax(),
    f->GetRMS(), f->GetMax(), static_cast<double>(f->GetForwardNumberOfSamples()),
    static_cast<double>(f->GetBackwardNumberOfSamples()) };
}

/// The percentages are the values over S's bounding-box diagonal; the symmetric values follow
/// the documented conventions.
void ExpectConventions(vtkMIMeshSurfaceDistance* f, double diagonal)
{
  EXPECT_NEAR(f->GetReferenceDiagonal(), diagonal, 1e-12 * diagonal);
  EXPECT_DOUBLE_EQ(
    f->GetForwardRMSPercent(), 100.0 * f->GetForwardRMS() / f->GetReferenceDiagonal());
  EXPECT_DOUBLE_EQ(
    f->GetForwardMaxPercent(), 100.0 * f->GetForwardMax() / f->GetReferenceDiagonal());
  EXPECT_DOUBLE_EQ(
    f->GetBackwardRMSPercent(), 100.0 * f->GetBackwardRMS() / f->GetReferenceDiagonal());
  EXPECT_DOUBLE_EQ(
    f->GetBackwardMaxPercent(), 100.0 * f->GetBackwardMax() / f->GetReferenceDiagonal());
  EXPECT_DOUBLE_EQ(f->GetRMSPercent(), 100.0 * f->GetRMS() / f->GetReferenceDiagonal());
  EXPECT_DOUBLE_EQ(f->GetMaxPercent(), 100.0 * f->GetMax() / f->GetReferenceDiagonal());
  EXPECT_DOUBLE_EQ(f->GetMax(), std::max(f->GetForwardMax(), f->GetBackwardMax()));
  EXPECT_NEAR(f->GetRMS(),
    std::sqrt(
      (f->GetForwardRMS() * f->GetForwardRMS() + f->GetBackwardRMS() * f->GetBackwardRMS()) / 2),
    1e-14 * f->GetMax());
  EXPECT_EQ(
    f->GetNumberOfSamples(), f->GetForwardNumberOfSamples() + f->GetBackwardNumberOfSamples());
}
}

TEST(SurfaceDistance, MeshAgainstItselfIsZero)
{
  auto cow = Read("cow");
  ASSERT_GT(cow->GetNumberOfCells(), 5000);
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(cow);
  vtkNew<vtkMIMeshSurfaceDistance> filter;
  for (vtkPolyData* s : { cow.Get(), copy.Get() })
  {
    const Outcome o = Execute(filter, cow, s);
    ASSERT_TRUE(o.Succeeded);
    EXPECT_TRUE(o.Errors.empty());
    const double diagonal = Diagonal(cow);
    ExpectConventions(filter, diagonal);
    // A sample on a triangle is its own closest point, up to rounding.
    EXPECT_LE(filter->GetForwardMax(), 1e-12 * diagonal);
    EXPECT_LE(filter->GetBackwardMax(), 1e-12 * diagonal);
    EXPECT_LE(filter->GetRMS(), 1e-12 * diagonal);
    EXPECT_GE(filter->GetRMS(), 0.0);
    EXPECT_EQ(filter->GetNumberOfAreaSamples(), 10 * cow->GetNumberOfCells());
    EXPECT_GE(
      filter->GetForwardNumberOfSamples(), 10 * cow->GetNumberOfCells() + cow->GetNumberOfPoints());
    EXPECT_EQ(filter->GetForwardNumberOfSamples(), filter->GetBackwardNumberOfSamples());
  }
}

TEST(SurfaceDistance, SphereAgainstItsScaledCopyIsOnePercentAway)
{
  const double centre[3] = { 0.3, -0.2, 0.5 };
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(centre[0], centre[1], centre[2]);
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(256);
  sphere->SetPhiResolution(128);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  vtkPolyData* a = sphere->GetOutput();
  vtkNew<vtkTransform> scale;
  scale->Translate(centre);
  scale->Scale(1.01, 1.01, 1.01);
  scale->Translate(-centre[0], -centre[1], -centre[2]);
  auto s = Moved(a, scale);

  // Tessellation bound. A lies in the unit ball about the centre (its vertices are on the
  // sphere), and every point of S is at least 1.01 * hMin from the centre, hMin being the
  // smallest distance from the centre to the plane of a triangle of A. Scaling maps A onto
  // S point by point, by at most 0.01. So every distance, either way, is in
  // [1.01 * hMin - 1, 0.01], and so are the RMS and the max.
  double hMin = 1.0;
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    a->GetCellPoints(c, n, ids);
    ASSERT_EQ(n, 3);
    double p[3][3], u[3], v[3], normal[3], r[3];
    for (int j = 0; j < 3; ++j)
    {
      a->GetPoint(ids[j], p[j]);
    }
    vtkMath::Subtract(p[1], p[0], u);
    vtkMath::Subtract(p[2], p[0], v);
    vtkMath::Cross(u, v, normal);
    vtkMath::Normalize(normal);
    vtkMath::Subtract(p[0], centre, r);
    hMin = std::min(hMin, std::abs(vtkMath::Dot(normal, r)));
  }
  const double lo = 1.01 * hMin - 1.0, hi = 0.01 + 1e-12;
  std::cout << "sphere: " << a->GetNumberOfCells() << " triangles, distances in [" << lo << ", "
            << hi << "]\n";
  ASSERT_GT(lo, 0.0098); // the bound is tight enough to mean something

  // The bound holds for every sample: a fifth of the default density (still 130k area
  // samples each way) keeps the test fast.
  vtkNew<vtkMIMeshSurfaceDistance> filter;
  filter->SetSamplesFactor(2);
  const Outcome o = Execute(filter, a, s);
  ASSERT_TRUE(o.Succeeded);
  EXPECT_EQ(filter->GetNumberOfAreaSamples(), 2 * a->GetNumberOfCells());
  for (double d : { filter->GetForwardRMS(), filter->GetForwardMax(), filter->GetBackwardRMS(),
         filter->GetBackwardMax(), filter->GetRMS(), filter->GetMax() })
  {
    EXPECT_GE(d, lo);
    EXPECT_LE(d, hi);
  }
  std::cout << "sphere: RMS " << filter->GetForwardRMS() << " / " << filter->GetBackwardRMS()
            << ", max " << filter->GetForwardMax() << " / " << filter->GetBackwardMax() << "\n";
  ExpectConventions(filter, Diagonal(s));
  for (int port = 0; port < 2; ++port)
  {
    vtkDoubleArray* d = Distances(filter->GetOutput(port));
    ASSERT_NE(d, nullptr);
    ASSERT_EQ(d->GetNumberOfValues(), a->GetNumberOfPoints());
    EXPECT_GE(d->GetRange()[0], lo);
    EXPECT_LE(d->GetRange()[1], hi);
  }
  EXPECT_GE(filter->GetForwardNumberOfSamples(), 2 * a->GetNumberOfCells());
}

TEST(SurfaceDistance, PlaneOffsetAlongItsNormalIsAtThatOffsetEverywhere)
{
  auto s = Square();
  vtkNew<vtkTransform> lift;
  lift->Translate(0, 0, 0.05);
  auto a = Moved(s, lift);
  vtkNew<vtkMIMeshSurfaceDistance> filter;
  ASSERT_TRUE(Execute(filter, a, s).Succeeded);
  for (double d : { filter->GetForwardRMS(), filter->GetForwardMax(), filter->GetBackwardRMS(),
         filter->GetBackwardMax(), filter->GetRMS(), filter->GetMax() })
  {
    EXPECT_NEAR(d, 0.05, 1e-12);
  }
  for (int port = 0; port < 2; ++port)
  {
    const double* range = Distances(filter->GetOutput(port))->GetRange();
    EXPECT_NEAR(range[0], 0.05, 1e-12);
    EXPECT_NEAR(range[1], 0.05, 1e-12);
  }
  ExpectConventions(filter, std::sqrt(2.0));
  EXPECT_NEAR(filter->GetRMSPercent(), 5.0 / std::sqrt(2.0), 1e-9);
}

// A square lifted 1e30 above another (over 2^53 of its diagonals, where every point of the
// reference is as far as the others to the last bit): every distance is the lift, and the
// fold test finds no nearest triangle to compare with (the far-field answer of
// Surface::FarDistance, which the tree could only give by visiting every box).
TEST(SurfaceDistance, AFarAwaySurfaceIsAtItsDistanceToTheLastBit)
{
  auto s = Square();
  vtkNew<vtkTransform> lift;
  lift->Translate(0, 0, 1e30);
  auto a = Moved(s, lift);
  vtkNew<vtkMIMeshSurfaceDistance> filter;
  ASSERT_TRUE(Execute(filter, a, s).Succeeded);
  EXPECT_EQ(filter->GetForwardMax(), 1e30);
  EXPECT_NEAR(filter->GetForwardRMS(), 1e30, 1e18); // a mean of many squares, rounded
  const double* range = Distances(filter->GetOutput(0))->GetRange();
  EXPECT_EQ(range[0], 1e30);
  EXPECT_EQ(range[1], 1e30);
}

TEST(SurfaceDistance, PlaneShiftedSidewaysHasTheAnalyticRMSAndMax)
{
  // A = S moved by t along x and h along z. Over 1 - t of either square the distance is h;
  // over the strip of width t that overhangs, it is sqrt(x^2 + h^2), x uniform in [0, t]:
  // mean square h^2 + t^3 / 3, max sqrt(t^2 + h^2) at the overhanging corners (vertex
  // samples). The mean distance (0.08374) and the RMS (0.10724) differ by 22%; the sampled
  // RMS is held to 0.5%.
  const double t = 0.3, h = 0.05;
  auto s = Square();
  vtkNew<vtkTransform> shift;
  shift->Translate(t, 0, h);
  auto a = Moved(s, shift);
  vtkNew<vtkMIMeshSurfaceDistance> filter;
  ASSERT_TRUE(Execute(filter, a, s).Succeeded);
  const double rms = std::sqrt(h * h + t * t * t / 3), max = std::sqrt(t * t + h * h);
  std::cout << "shifted plane: RMS " << filter->GetForwardRMS() << " / " << filter->GetBackwardRMS()
            << " (analytic " << rms << "), max " << filter->GetForwardMax() << " / "
            << filter->GetBackwardMax() << " (analytic " << max << ")\n";
  for (double d : { filter->GetForwardRMS(), filter->GetBackwardRMS(), filter->GetRMS() })
  {
    EXPECT_NEAR(d, rms, 0.005 * rms);
  }
  for (double d : { filter->GetForwardMax(), filter->GetBackwardMax(), filter->GetMax() })
  {
    EXPECT_NEAR(d, max, 1e-12);
  }
  ExpectConventions(filter, std::sqrt(2.0));
}

TEST(SurfaceDistance, CowAgainstDecimatedCow)
{
  auto cow = Read("cow");
  vtkNew<vtkQuadricDecimation> decimate;
  decimate->SetInputData(cow);
  decimate->SetTargetReduction(0.75);
  decimate->Update();
  vtkPolyData* a = decimate->GetOutput();
  const vtkIdType maxFaces = std::max(a->GetNumberOfCells(), cow->GetNumberOfCells());
  ASSERT_LT(a->GetNumberOfCells(), cow->GetNumberOfCells() / 3);

  vtkNew<vtkMIMeshSurfaceDistance> filter;
  const Outcome o = Execute(filter, a, cow);
  ASSERT_TRUE(o.Succeeded);
  EXPECT_TRUE(o.Errors.empty());
  std::cout << "cow (" << cow->GetNumberOfCells() << " triangles) vs decimated ("
            << a->GetNumberOfCells() << "): A->S RMS " << filter->GetForwardRMSPercent() << "% max "
            << filter->GetForwardMaxPercent() << "%, S->A RMS " << filter->GetBackwardRMSPercent()
            << "% max " << filter->GetBackwardMaxPercent() << "%, both RMS "
            << filter->GetRMSPercent() << "% max " << filter->GetMaxPercent()
            << "% of the diagonal " << filter->GetReferenceDiagonal() << "; "
            << filter->GetForwardNumberOfSamples() << " + " << filter->GetBackwardNumberOfSamples()
            << " samples\n";

  ExpectConventions(filter, Diagonal(cow));
  EXPECT_GT(filter->GetForwardRMS(), 0.0);
  EXPECT_GT(filter->GetBackwardRMS(), 0.0);
  EXPECT_GE(filter->GetForwardMax(), filter->GetForwardRMS());
  EXPECT_GE(filter->GetBackwardMax(), filter->GetBackwardRMS());
  EXPECT_GE(filter->GetMax(), filter->GetRMS());
  // A quarter of the faces of a 5.8k-face cow by quadric error: well under 1% RMS.
  EXPECT_LT(filter->GetRMSPercent(), 0.5);
  EXPECT_LT(filter->GetMaxPercent(), 5.0);
  EXPECT_EQ(filter->GetNumberOfAreaSamples(), 10 * maxFaces);
  EXPECT_GE(filter->GetForwardNumberOfSamples(), 10 * maxFaces);
  EXPECT_GE(filter->GetBackwardNumberOfSamples(), 10 * maxFaces);

  // Every point's distance agrees with VTK's own closest-point search on the other surface,
  // and the vertex samples are among the samples, so none exceeds the direction's max.
  const double diagonal = filter->GetReferenceDiagonal();
  vtkPolyData* surfaces[2] = { a, cow };
  const double maxima[2] = { filter->GetForwardMax(), filter->GetBackwardMax() };
  for (int port = 0; port < 2; ++port)
  {
    vtkPolyData* out = filter->GetOutput(port);
    vtkDoubleArray* d = Distances(out);
    ASSERT_NE(d, nullptr);
    ASSERT_EQ(d->GetNumberOfValues(), surfaces[port]->GetNumberOfPoints());
    EXPECT_EQ(out->GetNumberOfCells(), surfaces[port]->GetNumberOfCells());
    vtkNew<vtkImplicitPolyDataDistance> other; // VTK's closest point, by cell locator
    other->SetInput(surfaces[1 - port]);
    double worst = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const double exact = std::abs(other->EvaluateFunction(out->GetPoint(i)));
      worst = std::max(worst, std::abs(d->GetValue(i) - exact));
    }
    EXPECT_LE(worst, 1e-9 * diagonal) << "output " << port;
    EXPECT_LE(d->GetRange()[1], maxima[port]);
    EXPECT_GT(d->GetRange()[1], 0.0);
  }

  // Reproducible: the same numbers bit for bit when executed again, and on one thread.
  const std::vector<double> first = AllValues(filter);
  filter->Modified();
  filter->Update();
  EXPECT_EQ(AllValues(filter), first);
  vtkSMPTools::Initialize(1);
  filter->Modified();
  filter->Update();
  EXPECT_EQ(AllValues(filter), first);
  vtkSMPTools::Initialize();

  // Twice the density: more samples, and the same error to within a few percent.
  filter->SetSamplesFactor(20);
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfAreaSamples(), 20 * maxFaces);
  EXPECT_NEAR(filter->GetRMS(), first[4], 0.03 * first[4]);
  EXPECT_GE(filter->GetMax(), first[5] * 0.97);
}

TEST(SurfaceDistance, Refusals)
{
  auto good = Square();
  auto expectRefused = [&](vtkPolyData* a, vtkPolyData* s, const std::string& message)
  {
    SCOPED_TRACE(message);
    vtkNew<vtkMIMeshSurfaceDistance> filter;
    const Outcome o = Execute(filter, a, s);
    EXPECT_FALSE(o.Succeeded);
    ASSERT_EQ(o.Errors.size(), 1u);
    EXPECT_EQ(o.Errors[0], message);
    EXPECT_EQ(filter->GetLastError(), message);
    EXPECT_EQ(filter->GetOutput(0)->GetNumberOfPoints(), 0);
    EXPECT_EQ(filter->GetOutput(1)->GetNumberOfPoints(), 0);
    EXPECT_TRUE(std::isnan(filter->GetRMS()));
    EXPECT_TRUE(std::isnan(filter->GetMaxPercent()));
    EXPECT_TRUE(std::isnan(filter->GetForwardMax()));
    EXPECT_EQ(filter->GetNumberOfSamples(), 0);

    // The same filter measures once given good inputs.
    const Outcome again = Execute(filter, good, good);
    EXPECT_TRUE(again.Succeeded);
    EXPECT_TRUE(again.Errors.empty());
    EXPECT_EQ(filter->GetLastError(), "");
    EXPECT_LE(filter->GetMax(), 1e-12);
  };

  expectRefused(good, nullptr, "no reference surface on input port 1");
  expectRefused(nullptr, good, "no approximation on input port 0");

  vtkNew<vtkPlaneSource> quads;
  quads->Update();
  expectRefused(quads->GetOutput(), good,
    "cell 0 of the approximation (input 0) has 4 points: only triangles are measured");

  vtkNew<vtkPolyData> withLines;
  withLines->DeepCopy(good);
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell({ 0, 1 });
  lines->InsertNextCell({ 1, 2 });
  withLines->SetLines(lines);
  expectRefused(
    good, withLines, "the reference surface (input 1) has 2 lines: only triangles are measured");

  vtkNew<vtkPolyData> withVertex;
  withVertex->DeepCopy(good);
  vtkNew<vtkCellArray> verts;
  verts->InsertNextCell({ 3 });
  withVertex->SetVerts(verts);
  expectRefused(
    withVertex, good, "the approximation (input 0) has 1 vertex cell: only triangles are measured");

  vtkNew<vtkPolyData> empty;
  expectRefused(empty, good, "the approximation (input 0) has no triangles");
  vtkNew<vtkPolyData> pointsOnly;
  pointsOnly->SetPoints(good->GetPoints());
  expectRefused(good, pointsOnly, "the reference surface (input 1) has no triangles");

  vtkNew<vtkPoints> three;
  three->InsertNextPoint(0, 0, 0);
  three->InsertNextPoint(1, 0, 0);
  three->InsertNextPoint(0, 1, 0);
  vtkNew<vtkPolyData> badId;
  badId->SetPoints(three);
  vtkNew<vtkCellArray> badPolys;
  badPolys->InsertNextCell({ 0, 1, 2 });
  badPolys->InsertNextCell({ 0, 1, 7 });
  badId->SetPolys(badPolys);
  expectRefused(
    good, badId, "cell 1 of the reference surface (input 1) uses point 7, but there are 3 points");

  vtkNew<vtkPolyData> notFinite;
  notFinite->DeepCopy(good);
  notFinite->GetPoints()->SetPoint(5, 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  expectRefused(
    notFinite, good, "point 5 of the approximation (input 0) has a non-finite coordinate");

  vtkNew<vtkPoints> collinear;
  collinear->InsertNextPoint(0, 0, 0);
  collinear->InsertNextPoint(1, 0, 0);
  collinear->InsertNextPoint(2, 0, 0);
  vtkNew<vtkPolyData> flat;
  flat->SetPoints(collinear);
  vtkNew<vtkCellArray> flatPolys;
  flatPolys->InsertNextCell({ 0, 1, 2 });
  flat->SetPolys(flatPolys);
  expectRefused(
    good, flat, "the reference surface (input 1) has zero area (every triangle is degenerate)");
}

TEST(SurfaceDistance, AbortEmptiesTheOutputsWithoutAnError)
{
  auto s = Square();
  vtkNew<vtkMIMeshSurfaceDistance> filter;
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  const Outcome o = Execute(filter, s, s);
  EXPECT_TRUE(o.Errors.empty());
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetOutput(1)->GetNumberOfPoints(), 0);
  EXPECT_TRUE(std::isnan(filter->GetRMS()));
  EXPECT_EQ(filter->GetLastError(), "");
}

TEST(SurfaceDistance, DegenerateTriangleCoversAllOfItsLongestEdge)
{
  // CGAL 5.5 projects onto a degenerate triangle's "longest" edge chosen by the largest
  // signed coordinate difference, not by length: for (0,0,0), (-1,0,0), (-2,0,0) it takes
  // (-1,0,0)-(-2,0,0) and misses the unit segment next to the origin. Here nothing else
  // covers that segment, so the distances above its middle must come from the whole edge.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const double coordinates[][3] = { { 10, 0, 0 }, { 11, 0, 0 }, { 10, 1, 0 }, { 0, 0, 0 },
    { -1, 0, 0 }, { -2, 0, 0 } };
  for (const auto& p : coordinates)
  {
    points->InsertNextPoint(p);
  }
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell({ 0, 1, 2 });
  polys->InsertNextCell({ 3, 4, 5 });
  vtkNew<vtkPolyData> s;
  s->SetPoints(points);
  s->SetPolys(polys);

  vtkNew<vtkPoints> near;
  near->SetDataTypeToDouble();
  near->InsertNextPoint(-0.5, 0.1, 0);
  near->InsertNextPoint(-0.49, 0.1, 0);
  near->InsertNextPoint(-0.5, 0.11, 0);
  vtkNew<vtkCellArray> one;
  one->InsertNextCell({ 0, 1, 2 });
  vtkNew<vtkPolyData> a;
  a->SetPoints(near);
  a->SetPolys(one);

  vtkNew<vtkMIMeshSurfaceDistance> filter;
  ASSERT_TRUE(Execute(filter, a, s).Succeeded);
  const double* range = Distances(filter->GetOutput(0))->GetRange();
  EXPECT_NEAR(range[0], 0.1, 1e-15);
  EXPECT_NEAR(range[1], 0.11, 1e-15);
  EXPECT_NEAR(filter->GetForwardMax(), 0.11, 1e-15);
}

TEST(SurfaceDistance, ModifiedInputsAreMeasuredAgain)
{
  // The trees are kept between executions; moving the points of either input in place must
  // rebuild that input's tree, and changing only SamplesFactor must not change the geometry.
  auto s = Square();
  vtkNew<vtkPolyData> a;
  a->DeepCopy(s);
  auto lift = [](vtkPolyData* mesh, double z)
  {
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      mesh->GetPoints()->SetPoint(i, p[0], p[1], z);
    }
    mesh->GetPoints()->Modified();
  };
  lift(a, 0.05);
  vtkNew<vtkMIMeshSurfaceDistance> filter;
  ASSERT_TRUE(Execute(filter, a, s).Succeeded);
  EXPECT_NEAR(filter->GetMax(), 0.05, 1e-12);

  lift(a, 0.2);
  filter->Update();
  EXPECT_NEAR(filter->GetForwardMax(), 0.2, 1e-12);
  EXPECT_NEAR(filter->GetBackwardRMS(), 0.2, 1e-12);

  lift(s, 0.15);
  filter->Update();
  EXPECT_NEAR(filter->GetForwardMax(), 0.05, 1e-12);
  EXPECT_NEAR(filter->GetBackwardRMS(), 0.05, 1e-12);
  EXPECT_NEAR(Distances(filter->GetOutput(1))->GetRange()[1], 0.05, 1e-12);

  const vtkIdType before = filter->GetNumberOfAreaSamples();
  filter->SetSamplesFactor(5);
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfAreaSamples(), before / 2);
  EXPECT_NEAR(filter->GetRMS(), 0.05, 1e-12);
}

TEST(SurfaceDistance, PatchInsideTheReferenceIsZeroForwardOnly)
{
  // A = [0.4, 0.6]^2 inside S = [0, 1]^2, both at z = 0: every point of A is on S (forward
  // 0), while a point of S is sqrt(dx^2 + dy^2) from A, dx = max(0, |x - 0.5| - 0.1): the
  // backward max is 0.4 sqrt(2) (the corners of S, vertex samples) and the mean of d^2 is
  // 2 * (2 * 0.4^3 / 3). The directions cannot be swapped unnoticed.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(0.4, 0.4, 0);
  plane->SetPoint1(0.6, 0.4, 0);
  plane->SetPoint2(0.4, 0.6, 0);
  plane->SetResolution(4, 4);
  plane->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  auto s = Square();
  vtkNew<vtkMIMeshSurfaceDistance> filter;
  ASSERT_TRUE(Execute(filter, triangles->GetOutput(), s).Succeeded);
  const double rms = std::sqrt(4 * 0.4 * 0.4 * 0.4 / 3), max = 0.4 * std::sqrt(2.0);
  std::cout << "patch in square: backward RMS " << filter->GetBackwardRMS() << " (analytic " << rms
            << "), max " << filter->GetBackwardMax() << " (analytic " << max << ")\n";
  EXPECT_LE(filter->GetForwardMax(), 1e-12);
  EXPECT_LE(filter->GetForwardRMS(), 1e-12);
  EXPECT_NEAR(filter->GetBackwardMax(), max, 1e-12);
  EXPECT_NEAR(filter->GetBackwardRMS(), rms, 0.005 * rms);
  EXPECT_NEAR(filter->GetRMS(), rms / std::sqrt(2.0), 0.005 * rms);
  EXPECT_NEAR(filter->GetMax(), max, 1e-12);
  EXPECT_LE(Distances(filter->GetOutput(0))->GetRange()[1], 1e-12);
  EXPECT_NEAR(Distances(filter->GetOutput(1))->GetRange()[1], max, 1e-12);
  EXPECT_EQ(filter->GetNumberOfAreaSamples(), 10 * s->GetNumberOfCells());
  ExpectConventions(filter, std::sqrt(2.0));
}

TEST(SurfaceDistance, FoldedFacesAreThoseFacingAgainstTheReference)
{
  // The cow against itself: no face folded. Against itself with some faces turned over
  // (their corners' order reversed): exactly those. Everything reversed: all of them.
  auto cow = Read("cow");
  vtkNew<vtkMIMeshSurfaceDistance> filter;
  filter->SetSamplesFactor(0.1);
  ASSERT_TRUE(Execute(filter, cow, cow).Succeeded);
  EXPECT_EQ(filter->GetNumberOfFoldedFaces(), 0);
  vtkNew<vtkPolyData> turned;
  turned->DeepCopy(cow);
  vtkNew<vtkCellArray> polys;
  vtkIdType turnedOver = 0;
  for (vtkIdType c = 0; c < cow->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* p;
    cow->GetCellPoints(c, n, p);
    const bool turn = c % 7 == 0;
    const vtkIdType q[3] = { p[0], turn ? p[2] : p[1], turn ? p[1] : p[2] };
    polys->InsertNextCell(3, q);
    turnedOver += turn ? 1 : 0;
  }
  turned->SetPolys(polys);
  ASSERT_TRUE(Execute(filter, turned, cow).Succeeded);
  EXPECT_EQ(filter->GetNumberOfFoldedFaces(), turnedOver);
  EXPECT_EQ(turnedOver, (cow->GetNumberOfCells() + 6) / 7);
}

TEST(SurfaceDistance, FaceThroughAThinWallIsNotFoldedButATurnedOneIs)
{
  // S: a pipe with a thin wall (radii 1 and 0.9, height 1, 64 sides, closed by two rings,
  // oriented outward). A: a hexagonal prism on the outer wall, its corners on it (z = 0.2
  // and 0.8). Each face is a fine, coarse approximation of the outer wall, facing out like
  // S at its three corners; but its centroid, sqrt(7) / 3 = 0.88 from the axis, is nearer
  // the inner wall, which faces the axis. The centroid's nearest triangle alone called every
  // face folded, and missed the two faces turned over here.
  constexpr int sides = 64;
  vtkNew<vtkPoints> pipePoints;
  for (double r : { 1.0, 0.9 })
  {
    for (double z : { 0.0, 1.0 })
    {
      for (int i = 0; i < sides; ++i)
      {
        const double a = 2.0 * vtkMath::Pi() * i / sides;
        pipePoints->InsertNextPoint(r * std::cos(a), r * std::sin(a), z);
      }
    }
  }
  // Rings of points: outer bottom, outer top, inner bottom, inner top.
  auto at = [](int ring, int i) -> vtkIdType { return ring * sides + (i % sides); };
  vtkNew<vtkCellArray> pipeFaces;
  auto quad = [&](vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType d)
  {
    const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d };
    pipeFaces->InsertNextCell(3, t0);
    pipeFaces->InsertNextCell(3, t1);
  };
  for (int i = 0; i < sides; ++i)
  {
    quad(at(0, i), at(0, i + 1), at(1, i + 1), at(1, i)); // outer wall, facing out
    quad(at(2, i), at(3, i), at(3, i + 1), at(2, i + 1)); // inner wall, facing the axis
    quad(at(1, i), at(1, i + 1), at(3, i + 1), at(3, i)); // top ring, facing up
    quad(at(0, i), at(2, i), at(2, i + 1), at(0, i + 1)); // bottom ring, facing down
  }
  vtkNew<vtkPolyData> pipe;
  pipe->SetPoints(pipePoints);
  pipe->SetPolys(pipeFaces);

  vtkNew<vtkPoints> prismPoints;
  for (double z : { 0.2, 0.8 })
  {
    for (int i = 0; i < 6; ++i)
    {
      const double a = vtkMath::Pi() * (i / 3.0 + 0.01);
      prismPoints->InsertNextPoint(std::cos(a), std::sin(a), z);
    }
  }
  auto prism = [&](const std::vector<int>& turned)
  {
    vtkNew<vtkCellArray> faces;
    for (int i = 0; i < 6; ++i)
    {
      const vtkIdType b0 = i, b1 = (i + 1) % 6, t0 = 6 + i, t1 = 6 + (i + 1) % 6;
      const bool turn = std::find(turned.begin(), turned.end(), i) != turned.end();
      const vtkIdType f0[3] = { b0, turn ? t1 : b1, turn ? b1 : t1 };
      const vtkIdType f1[3] = { b0, turn ? t0 : t1, turn ? t1 : t0 };
      faces->InsertNextCell(3, f0);
      faces->InsertNextCell(3, f1);
    }
    vtkNew<vtkPolyData> mesh;
    mesh->SetPoints(prismPoints);
    mesh->SetPolys(faces);
    return vtkSmartPointer<vtkPolyData>(mesh);
  };
  vtkNew<vtkMIMeshSurfaceDistance> filter;
  filter->SetSamplesFactor(0.1);
  ASSERT_TRUE(Execute(filter, pipe, pipe).Succeeded);
  EXPECT_EQ(filter->GetNumberOfFoldedFaces(), 0);
  ASSERT_TRUE(Execute(filter, prism({}), pipe).Succeeded);
  EXPECT_EQ(filter->GetNumberOfFoldedFaces(), 0);
  ASSERT_TRUE(Execute(filter, prism({ 0, 3 }), pipe).Succeeded);
  EXPECT_EQ(filter->GetNumberOfFoldedFaces(), 4);
}
