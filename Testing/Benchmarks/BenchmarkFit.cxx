// Benchmark of the uniform subdivision fitting (section 3.3) and of the blend (eq. (6)): the
// partition and parameterization run once, then the fit to each level 1..n, the best of RUNS
// executions: the whole fit, the location structures, and the split-and-place time of each
// level; then the blend of the deepest level (with and without normals), and, as the peer,
// vtkInterpolateDataSetAttributes blending two inputs' positions (made the active vectors,
// the only way it blends points) against vtkMIMeshBlend on the same two. Each blend is measured
// twice: on the level in double (vtkMIMeshExtractLevel's default) and in float
// (SINGLE_PRECISION; the peer then blends float arrays too). The blends are timed over their
// RequestData (the median of the executions) and given in ns per vertex and target (input
// blended). Last, the floor that memory sets: a plain loop making the same two-input blend
// into a new array, and into the same array again. THREADS 0 keeps vtkSMPTools' default; the
// peer is not threaded.
//
//   build/bin/mimesh_benchmark_fit [BASE.json] [LEVEL] [RUNS] [THREADS]   ("" for the default base)
//
// Default: the committed quadruped base mesh (cow, bull, triceratops; 76 faces), level 5,
// 5 runs.
#include "BenchmarkTiming.h"

#include "vtkMIMeshBlend.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPipeline.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInterpolateDataSetAttributes.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace
{
using namespace mimesh_benchmark;

// The median times (s) of vtkInterpolateDataSetAttributes and of vtkMIMeshBlend with and without
// normals on two inputs of `level`, and how many executions each.
struct TwoInputs
{
  double Peer, WithNormals, WithoutNormals;
  size_t Executions;
};

// The peer on two inputs: the level's mesh with input k's positions (of the level's type) as
// points and vectors (vtkInterpolateDataSetAttributes blends coordinates only as the active
// vectors), against vtkMIMeshBlend on the same mesh with the same two positions, with and
// without normals. Each executes ten times in a row, as under a slider, and the three take turns
// for 40 rounds, so that the machine's load falls on all of them alike.
TwoInputs BlendTwoInputs(vtkPolyData* level)
{
  vtkNew<Timed<vtkInterpolateDataSetAttributes>> peer;
  for (int k = 0; k < 2; ++k)
  {
    vtkDataArray* source =
      level->GetPointData()->GetArray(vtkMIMeshArrayNames::Position(k).c_str());
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->CopyStructure(level);
    vtkNew<vtkPoints> points;
    auto positions = vtk::TakeSmartPointer(source->NewInstance());
    positions->DeepCopy(source);
    points->SetData(positions);
    mesh->SetPoints(points);
    mesh->GetPointData()->SetVectors(positions);
    peer->AddInputData(mesh);
  }
  vtkNew<vtkPolyData> two;
  two->CopyStructure(level);
  for (int k = 0; k < 2; ++k)
  {
    two->GetPointData()->AddArray(
      level->GetPointData()->GetArray(vtkMIMeshArrayNames::Position(k).c_str()));
  }
  vtkNew<Timed<vtkMIMeshBlend>> withNormals, withoutNormals;
  withoutNormals->SetComputeNormals(false);
  for (vtkMIMeshBlend* b : { withNormals.Get(), withoutNormals.Get() })
  {
    b->SetInputData(two);
  }
  for (int round = 0; round < 40; ++round)
  {
    for (int r = 0; r < 10; ++r)
    {
      peer->SetT(r % 2 == 0 ? 0.5 : 0.5 + 1e-12);
      peer->Update();
    }
    for (vtkMIMeshBlend* b : { withNormals.Get(), withoutNormals.Get() })
    {
      for (int r = 0; r < 10; ++r)
      {
        const double t = r % 2 == 0 ? 0.5 : 0.5 + 1e-12;
        const double tw[2] = { 1.0 - t, t };
        b->SetWeights(2, tw);
        b->Update();
      }
    }
  }
  return { Median(peer->Times), Median(withNormals->Times), Median(withoutNormals->Times),
    peer->Times.size() };
}

// Nanoseconds per vertex and target (input blended) of `seconds` over `numPoints` vertices.
double PerVertexAndTarget(double seconds, vtkIdType numPoints, int targets)
{
  return seconds * 1e9 / (static_cast<double>(numPoints) * targets);
}

// The median time (s) of out = (1 - t) a + t b over the n 3D points of a and b in a plain loop,
// into a new array each time (as a filter that allocates its output) or into the same one.
template <typename T>
double PlainBlend(const T* a, const T* b, vtkIdType n, bool newArray)
{
  std::vector<T> kept(newArray ? 0 : 3 * n);
  std::vector<double> times;
  for (int r = 0; r < 400; ++r)
  {
    const T t = static_cast<T>(r % 2 == 0 ? 0.5 : 0.5 + 1e-7);
    times.push_back(Seconds(
      [&]
      {
        // Not zeroed, as vtkDataArray::SetNumberOfTuples leaves it.
        std::unique_ptr<T[]> made(newArray ? new T[3 * n] : nullptr);
        T* out = newArray ? made.get() : kept.data();
        for (vtkIdType j = 0; j < 3 * n; ++j)
        {
          out[j] = (1 - t) * a[j] + t * b[j];
        }
      }));
  }
  return Median(times);
}
}

int main(int argc, char* argv[])
{
  const std::string base = argc > 1 && argv[1][0] != '\0'
                             ? argv[1]
                             : std::string(MIMESH_MESH_DIR) + "/../quadrupeds-proposed.json";
  const int maxLevel = argc > 2 ? std::atoi(argv[2]) : 5;
  const int runs = std::max(1, argc > 3 ? std::atoi(argv[3]) : 5);
  const int threads = argc > 4 ? std::atoi(argv[4]) : 0;
  if (threads > 0)
  {
    vtkSMPTools::Initialize(threads);
  }
  std::printf("%s, levels 1..%d, %d runs, %d threads (%s)\n", base.c_str(), maxLevel, runs,
    vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend());

  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(base);
  bool ok = true;
  const double prepare = Seconds([&] { ok = pipeline->Update(); });
  if (!ok)
  {
    std::fprintf(stderr, "%s\n", pipeline->GetLastError().c_str());
    return 1;
  }
  std::printf("partition and parameterization of %d inputs: %.0f ms\n",
    pipeline->GetNumberOfInputs(), prepare * 1e3);

  vtkMIMeshFit* fit = pipeline->GetFit();
  std::printf("%5s %9s %9s %11s %11s  split and place per level (ms)\n", "level", "faces",
    "vertices", "fit (ms)", "locate (ms)");
  for (int n = 1; n <= maxLevel; ++n)
  {
    fit->SetLevel(n);
    std::vector<double> total, locators;
    std::vector<std::vector<double>> levels(n + 1);
    for (int r = 0; r < runs; ++r)
    {
      fit->Modified();
      total.push_back(Seconds([&] { fit->Update(); }));
      if (!fit->GetLastError().empty())
      {
        std::fprintf(stderr, "%s\n", fit->GetLastError().c_str());
        return 1;
      }
      locators.push_back(fit->GetLocatorTime());
      for (int l = 1; l <= n; ++l)
      {
        levels[l].push_back(fit->GetLevelTime(l));
      }
    }
    vtkMIMeshHierarchy* h = fit->GetOutput();
    std::printf("%5d %9lld %9lld %11.2f %11.2f ", n,
      static_cast<long long>(h->GetNumberOfBaseFaces()) << (2 * n),
      static_cast<long long>(h->GetNumberOfVertices()), Best(total) * 1e3, Best(locators) * 1e3);
    for (int l = 1; l <= n; ++l)
    {
      std::printf(" %.2f", Best(levels[l]) * 1e3);
    }
    std::printf("  (%.1f triangles tested per vertex and input)\n", fit->GetMeanTrianglesTested());
  }

  // The blend of the deepest level, in double and in float (the pipeline's extract in each
  // precision in turn, its level kept): only the blend re-executes when the weights change.
  // Every Update executes it (two weight sets in turn, both unlike the last); the times are
  // those of its RequestData, the median of the executions. The blend timed is a subclass of
  // vtkMIMeshBlend (Timed) on the pipeline's extract, not the pipeline's own blend.
  vtkMIMeshExtractLevel* extract = pipeline->GetExtract();
  extract->SetLevel(maxLevel);
  vtkNew<vtkPolyData> level, levelFloat;
  const int K = pipeline->GetNumberOfInputs();
  for (vtkPolyData* kept : { level.Get(), levelFloat.Get() })
  {
    const bool inFloat = kept == levelFloat.Get();
    extract->SetOutputPointsPrecision(
      inFloat ? vtkAlgorithm::SINGLE_PRECISION : vtkAlgorithm::DEFAULT_PRECISION);
    if (!pipeline->UpdateExtract())
    {
      std::fprintf(stderr, "%s\n", pipeline->GetLastError().c_str());
      return 1;
    }
    kept->DeepCopy(extract->GetOutput());
    const vtkIdType numPoints = kept->GetNumberOfPoints();
    vtkNew<Timed<vtkMIMeshBlend>> blend;
    blend->SetInputConnection(extract->GetOutputPort());
    for (int normals = 1; normals >= 0; --normals)
    {
      blend->SetComputeNormals(normals);
      blend->Times.clear();
      std::vector<double> w(K, 1.0 / K);
      for (int r = 0; r < 2000; ++r)
      {
        const double d = r % 2 == 0 ? 1e-12 : -1e-12;
        w[0] = 1.0 / K + d;
        w[1] = 1.0 / K - d;
        blend->SetWeights(K, w.data());
        blend->Update();
      }
      std::printf("blend of level %d (%lld points, %d inputs%s)%s: %.1f us, %.2f ns per vertex "
                  "and target\n",
        maxLevel, static_cast<long long>(numPoints), K, inFloat ? ", float" : "",
        normals ? " with normals" : ", no normals", Median(blend->Times) * 1e6,
        PerVertexAndTarget(Median(blend->Times), numPoints, K));
    }
  }
  const vtkIdType numPoints = level->GetNumberOfPoints();
  auto perVertexAndTarget = [numPoints](double seconds, int targets)
  { return PerVertexAndTarget(seconds, numPoints, targets); };

  for (vtkPolyData* mesh : { level.Get(), levelFloat.Get() })
  {
    const TwoInputs m = BlendTwoInputs(mesh);
    std::printf("two inputs, level %d%s, ns per vertex and target (RequestData, median of %zu):\n"
                "  vtkInterpolateDataSetAttributes %.2f\n"
                "  vtkMIMeshBlend with normals     %.2f  (%.1fx)\n"
                "  vtkMIMeshBlend no normals       %.2f  (%.1fx)\n",
      maxLevel, mesh == level.Get() ? "" : ", float positions (the peer's too)", m.Executions,
      perVertexAndTarget(m.Peer, 2), perVertexAndTarget(m.WithNormals, 2), m.Peer / m.WithNormals,
      perVertexAndTarget(m.WithoutNormals, 2), m.Peer / m.WithoutNormals);
  }

  // What memory allows: the same two-input blend in a plain loop, without a pipeline.
  auto positions = [](vtkPolyData* mesh, int k)
  { return mesh->GetPointData()->GetArray(vtkMIMeshArrayNames::Position(k).c_str()); };
  const double* a = vtkDoubleArray::FastDownCast(positions(level, 0))->GetPointer(0);
  const double* b = vtkDoubleArray::FastDownCast(positions(level, 1))->GetPointer(0);
  const float* af = vtkFloatArray::FastDownCast(positions(levelFloat, 0))->GetPointer(0);
  const float* bf = vtkFloatArray::FastDownCast(positions(levelFloat, 1))->GetPointer(0);
  std::printf("plain loop out = (1 - t) a + t b, level %d, ns per vertex and target (median of "
              "400), into a new array / the same array:\n"
              "  double %.2f / %.2f\n"
              "  float  %.2f / %.2f\n",
    maxLevel, perVertexAndTarget(PlainBlend(a, b, numPoints, true), 2),
    perVertexAndTarget(PlainBlend(a, b, numPoints, false), 2),
    perVertexAndTarget(PlainBlend(af, bf, numPoints, true), 2),
    perVertexAndTarget(PlainBlend(af, bf, numPoints, false), 2));
  return 0;
}
