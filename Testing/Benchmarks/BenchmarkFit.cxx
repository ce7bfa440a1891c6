// Benchmark of the uniform subdivision fitting (section 3.3) and of the blend (eq. (6)): the
// partition and parameterization run once, then the fit to each level 1..n, the best of RUNS
// executions: the whole fit, the location structures, and the split-and-place time of each
// level; then the blend of the deepest level (with and without normals), and, as the peer,
// vtkInterpolateDataSetAttributes blending two inputs' positions (made the active vectors,
// the only way it blends points) against vtkMIMeshBlend on the same two. The blends are timed
// over their RequestData (the median of the executions) and given in ns per vertex and target
// (input blended). THREADS 0 keeps vtkSMPTools' default; the peer is not threaded.
//
//   build/bin/mimesh_benchmark_fit [BASE.json] [LEVEL] [RUNS] [THREADS]   ("" for the default base)
//
// Default: the committed quadruped base mesh (cow, bull, triceratops; 76 faces), level 5,
// 5 runs.
#include "vtkMIMeshBlend.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPartitionPipeline.h"

#include "vtkDoubleArray.h"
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
#include <string>
#include <vector>

namespace
{
double Seconds(const std::function<void()>& f)
{
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The fastest of the runs: the machine is shared, and what others do only adds time.
double Best(const std::vector<double>& v)
{
  return *std::min_element(v.begin(), v.end());
}

double Median(std::vector<double> v)
{
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// A filter that times its own RequestData: the work of the execution, without the pipeline's
// requests around it, measured alike for vtkMIMeshBlend and its peer.
template <class Filter>
class Timed : public Filter
{
public:
  static Timed* New()
  {
    auto* f = new Timed;
    f->InitializeObjectBase();
    return f;
  }
  std::vector<double> Times;

protected:
  int RequestData(
    vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out) override
  {
    int status = 0;
    this->Times.push_back(Seconds([&] { status = Filter::RequestData(request, in, out); }));
    return status;
  }
};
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

  vtkNew<vtkMIMeshPartitionPipeline> pipeline;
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

  vtkNew<vtkMIMeshFit> fit;
  fit->SetBaseConnection(pipeline->GetBaseReader()->GetOutputPort());
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    fit->AddParameterizationConnection(pipeline->GetOutputPort(k));
  }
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

  // The blend of the deepest level: only the blend re-executes when the weights change. Every
  // Update executes it (two weight sets in turn, both unlike the last); the times are those of
  // its RequestData, the median of the executions.
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputConnection(fit->GetOutputPort());
  extract->SetLevel(maxLevel);
  extract->Update();
  vtkPolyData* level = extract->GetOutput();
  const vtkIdType numPoints = level->GetNumberOfPoints();
  const int K = pipeline->GetNumberOfInputs();
  auto perVertexAndTarget = [numPoints](double seconds, int targets)
  { return seconds * 1e9 / (static_cast<double>(numPoints) * targets); };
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
    std::printf("blend of level %d (%lld points, %d inputs)%s: %.1f us, %.2f ns per vertex and "
                "target\n",
      maxLevel, static_cast<long long>(numPoints), K, normals ? " with normals" : ", no normals",
      Median(blend->Times) * 1e6, perVertexAndTarget(Median(blend->Times), K));
  }

  // The peer on two inputs: the level's mesh with input k's positions as points and vectors
  // (vtkInterpolateDataSetAttributes blends coordinates only as the active vectors), against
  // vtkMIMeshBlend on the same mesh with the same two positions, with and without normals. Each
  // executes ten times in a row, as under a slider, and the three take turns for 40 rounds, so
  // that the machine's load falls on all of them alike.
  vtkNew<Timed<vtkInterpolateDataSetAttributes>> peer;
  for (int k = 0; k < 2; ++k)
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->CopyStructure(level);
    vtkNew<vtkPoints> points;
    vtkNew<vtkDoubleArray> positions;
    positions->DeepCopy(level->GetPointData()->GetArray(vtkMIMeshArrayNames::Position(k).c_str()));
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
  const double p = Median(peer->Times), with = Median(withNormals->Times),
               without = Median(withoutNormals->Times);
  std::printf("two inputs, level %d, ns per vertex and target (RequestData, median of %zu):\n"
              "  vtkInterpolateDataSetAttributes %.2f\n"
              "  vtkMIMeshBlend with normals     %.2f  (%.1fx)\n"
              "  vtkMIMeshBlend no normals       %.2f  (%.1fx)\n",
    maxLevel, peer->Times.size(), perVertexAndTarget(p, 2), perVertexAndTarget(with, 2), p / with,
    perVertexAndTarget(without, 2), p / without);
  return 0;
}
