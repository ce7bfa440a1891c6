// How well base meshes made from a few landmarks correspond, on the synthetic pairs (whose map
// is known, Data/Synthetic.md), and how long `base` takes to make them (issue 18):
//
//   build/bin/mimesh_benchmark_base [VERTICES] [RUNS]      (defaults 40 and 3)
//
// For each pair S^1 -> S^2 and L = 8, 12, 16 landmarks: the landmarks are the L vertices the
// automatic proposal keeps of S^1 (its quadric simplification: tips and corners, as a user
// would pick), each named on S^2 by the vertex nearest its known image D(x). The base mesh on
// them (vtkMIMeshProposeBaseMesh, untangled) is completed to VERTICES vertices
// (vtkMIMeshCompleteBaseMesh) and untangled again, as `mimesh base --landmarks L.json
// --vertices VERTICES` does. Printed: the max and RMS over the added base vertices of
// |S^2(b) - D(S^1(b))| in % of S^2's diagonal, and the same for the automatic proposal with
// VERTICES vertices matched by normalised position (no landmarks), the peer; the RMS of the
// best any vertex of S^2 could do (the distance from D(S^1(b)) to the nearest one: the second
// shapes are coarse remeshes); the curves that still detour; the median time of RUNS runs of
// each.
#include "BenchmarkTiming.h"
#include "GroundTruthSupport.h"
#include "vtkMIMeshCompleteBaseMesh.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshSyntheticPair.h"
#include "vtkMIMeshUntangleBaseMesh.h"

#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
struct Result
{
  double Max = 0.0, RMS = 0.0;
  double FloorRMS = 0.0; // of the distance from D(S^1(b)) to the vertex of S^2 nearest it
  int Detours = 0;
  double Seconds = 0.0;
  bool Failed = false;
};

// Max and RMS of |S^2(b) - D(S^1(b))| over base vertices `first`.. of `base`.
void Measure(vtkPolyData* base, vtkIdType first, vtkPolyData* s1, vtkPolyData* s2,
  const mimesh_ground_truth::KnownMap& map, Result& r)
{
  auto* ids = base->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex());
  const double percent = 100.0 / s2->GetLength();
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(s2);
  locator->BuildLocator();
  double sum2 = 0.0, floor2 = 0.0;
  vtkIdType n = 0;
  for (vtkIdType b = first; b < base->GetNumberOfPoints(); ++b, ++n)
  {
    double p0[3], p1[3], image[3];
    s1->GetPoint(static_cast<vtkIdType>(ids->GetComponent(b, 0)), p0);
    s2->GetPoint(static_cast<vtkIdType>(ids->GetComponent(b, 1)), p1);
    vtkMIMeshSyntheticPair::ApplyDeformation(map.Deformation, map.Amount, map.Bounds, p0, image);
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(image, p1)) * percent;
    r.Max = std::max(r.Max, d);
    sum2 += d * d;
    double nearest[3];
    s2->GetPoint(locator->FindClosestPoint(image), nearest);
    floor2 += vtkMath::Distance2BetweenPoints(image, nearest) * percent * percent;
  }
  r.RMS = n > 0 ? std::sqrt(sum2 / static_cast<double>(n)) : 0.0;
  r.FloorRMS = n > 0 ? std::sqrt(floor2 / static_cast<double>(n)) : 0.0;
}

// The L landmarks: the automatic proposal's L vertices of S^1, each named on S^2 by the vertex
// nearest its known image.
vtkSmartPointer<vtkIdTypeArray> Landmarks(
  vtkMIMeshReader* r1, vtkMIMeshReader* r2, int L, const mimesh_ground_truth::KnownMap& map)
{
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  propose->SetTargetVertices(L);
  propose->AddInputConnection(r1->GetOutputPort());
  propose->AddInputConnection(r2->GetOutputPort());
  propose->Update();
  auto* ids =
    propose->GetOutput()->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex());
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(r2->GetOutput());
  locator->BuildLocator();
  auto out = vtkSmartPointer<vtkIdTypeArray>::New();
  out->SetNumberOfComponents(2);
  for (vtkIdType b = 0; b < ids->GetNumberOfTuples(); ++b)
  {
    const vtkIdType v = static_cast<vtkIdType>(ids->GetComponent(b, 0));
    double p[3], image[3];
    r1->GetOutput()->GetPoint(v, p);
    vtkMIMeshSyntheticPair::ApplyDeformation(map.Deformation, map.Amount, map.Bounds, p, image);
    const vtkIdType tuple[2] = { v, locator->FindClosestPoint(image) };
    out->InsertNextTypedTuple(tuple);
  }
  return out;
}

Result FromLandmarks(vtkMIMeshReader* r1, vtkMIMeshReader* r2, vtkIdTypeArray* landmarks,
  int vertices, const mimesh_ground_truth::KnownMap& map)
{
  Result r;
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  propose->SetLandmarks(landmarks, nullptr);
  vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
  untangle->SetBaseConnection(propose->GetOutputPort());
  vtkNew<vtkMIMeshCompleteBaseMesh> complete;
  complete->SetBaseConnection(untangle->GetOutputPort());
  complete->SetTargetVertices(vertices);
  vtkNew<vtkMIMeshUntangleBaseMesh> untangleCompleted;
  untangleCompleted->SetBaseConnection(complete->GetOutputPort());
  for (vtkMIMeshReader* reader : { r1, r2 })
  {
    propose->AddInputConnection(reader->GetOutputPort());
    untangle->AddMeshConnection(reader->GetOutputPort());
    complete->AddMeshConnection(reader->GetOutputPort());
    untangleCompleted->AddMeshConnection(reader->GetOutputPort());
  }
  r.Seconds =
    mimesh_benchmark::Seconds([&] { r.Failed = !untangleCompleted->GetExecutive()->Update(); });
  if (!r.Failed)
  {
    Measure(untangleCompleted->GetOutput(), landmarks->GetNumberOfTuples(), r1->GetOutput(),
      r2->GetOutput(), map, r);
    r.Detours = static_cast<int>(untangleCompleted->GetDetours().size());
  }
  return r;
}

Result Automatic(
  vtkMIMeshReader* r1, vtkMIMeshReader* r2, int vertices, const mimesh_ground_truth::KnownMap& map)
{
  Result r;
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  propose->SetTargetVertices(vertices);
  vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
  untangle->SetBaseConnection(propose->GetOutputPort());
  for (vtkMIMeshReader* reader : { r1, r2 })
  {
    propose->AddInputConnection(reader->GetOutputPort());
    untangle->AddMeshConnection(reader->GetOutputPort());
  }
  r.Seconds = mimesh_benchmark::Seconds([&] { r.Failed = !untangle->GetExecutive()->Update(); });
  if (!r.Failed)
  {
    Measure(untangle->GetOutput(), 0, r1->GetOutput(), r2->GetOutput(), map, r);
    r.Detours = static_cast<int>(untangle->GetDetours().size());
  }
  return r;
}

// The median run of `runs` (by time; the errors are the same every run).
template <class F>
Result MedianOf(int runs, F f)
{
  std::vector<Result> results;
  std::vector<double> times;
  for (int i = 0; i < runs; ++i)
  {
    results.push_back(f());
    times.push_back(results.back().Seconds);
  }
  Result r = results.front();
  r.Seconds = mimesh_benchmark::Median(times);
  return r;
}

void Print(const char* what, const Result& r, double peer)
{
  if (r.Failed)
  {
    std::printf("| %s | failed | | | | |\n", what);
    return;
  }
  std::printf("| %s | %.2f / %.2f | %.2f | %d | %.2f s | %.2f |\n", what, r.Max, r.RMS, r.FloorRMS,
    r.Detours, r.Seconds, peer > 0 ? r.Seconds / peer : 1.0);
}
}

int main(int argc, char** argv)
{
  const int vertices = argc > 1 ? std::max(8, std::atoi(argv[1])) : 40;
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const std::string dir = MIMESH_MESH_DIR;
  const char* pairs[][2] = { { "cactus", "cactus_scaled" }, { "hand", "hand_bent" },
    { "homer", "homer_twisted" } };
  std::printf("base meshes of %d vertices; added base vertices against the known map: max / RMS "
              "%% of the diagonal; median of %d runs; ratio to the automatic proposal's time\n",
    vertices, runs);
  for (const auto& pair : pairs)
  {
    const auto map = mimesh_ground_truth::ReadSidecar(dir + "/" + pair[1] + ".json");
    vtkNew<vtkMIMeshReader> r1, r2;
    r1->SetFileName((dir + "/" + pair[0] + ".off").c_str());
    r2->SetFileName((dir + "/" + pair[1] + ".off").c_str());
    r1->Update();
    r2->Update();
    if (!map.Valid || r1->GetOutput()->GetNumberOfPoints() == 0 ||
        r2->GetOutput()->GetNumberOfPoints() == 0)
    {
      std::printf("%s: missing (build the project first)\n", pair[1]);
      return 1;
    }
    std::printf("\n%s -> %s (%lld and %lld vertices)\n| base mesh | max / RMS %% | RMS %% of "
                "the nearest vertex | curves still detouring | time | time ratio "
                "|\n|---|---|---|---|---|---|\n",
      pair[0], pair[1], static_cast<long long>(r1->GetOutput()->GetNumberOfPoints()),
      static_cast<long long>(r2->GetOutput()->GetNumberOfPoints()));
    const Result automatic = MedianOf(runs, [&] { return Automatic(r1, r2, vertices, map); });
    Print("automatic (normalised position)", automatic, automatic.Seconds);
    for (int L : { 8, 12, 16 })
    {
      auto landmarks = Landmarks(r1, r2, L, map);
      const Result r =
        MedianOf(runs, [&] { return FromLandmarks(r1, r2, landmarks, vertices, map); });
      const std::string what = std::to_string(L) + " landmarks, completed";
      Print(what.c_str(), r, automatic.Seconds);
    }
  }
  return 0;
}
