// Benchmark of the uniform subdivision fitting (section 3.3) and of the blend (eq. (6)): the
// partition and parameterization run once, then the fit to each level 1..n, the best of RUNS
// executions: the whole fit, the location structures, and the split-and-place time of each
// level; then the blend of the deepest level (with and without normals), and, as the peer,
// vtkInterpolateDataSetAttributes blending two inputs' positions (made the active vectors,
// the only way it blends points) against vtkMIMeshBlend on the same two. THREADS 0 keeps
// vtkSMPTools' default.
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

  // The blend of the deepest level: only the blend re-executes when the weights change.
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputConnection(fit->GetOutputPort());
  extract->SetLevel(maxLevel);
  vtkNew<vtkMIMeshBlend> blend;
  blend->SetInputConnection(extract->GetOutputPort());
  const int K = pipeline->GetNumberOfInputs();
  std::vector<double> w(K, 1.0 / K);
  blend->SetWeights(K, w.data());
  blend->Update();
  for (int normals = 1; normals >= 0; --normals)
  {
    blend->SetComputeNormals(normals);
    std::vector<double> times;
    for (int r = 0; r < 2000; ++r)
    {
      // Two weight sets in turn, both unlike the last: every Update executes the blend.
      const double d = r % 2 == 0 ? 1e-12 : -1e-12;
      w[0] = 1.0 / K + d;
      w[1] = 1.0 / K - d;
      blend->SetWeights(K, w.data());
      times.push_back(Seconds([&] { blend->Update(); }));
    }
    std::printf("blend of level %d (%lld points, %d inputs)%s: %.1f us\n", maxLevel,
      static_cast<long long>(blend->GetOutput()->GetNumberOfPoints()), K,
      normals ? " with normals" : ", no normals", Best(times) * 1e6);
  }

  // The peer on two inputs: the level's mesh with input k's positions as points and vectors.
  vtkPolyData* level = extract->GetOutput();
  vtkNew<vtkInterpolateDataSetAttributes> peer;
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
  vtkNew<vtkMIMeshBlend> blendTwo;
  blendTwo->SetInputData(two);
  blendTwo->SetComputeNormals(false);
  std::vector<double> peerTimes, ours;
  for (int r = 0; r < 200; ++r)
  {
    const double t = r % 2 == 0 ? 0.5 : 0.5 + 1e-12;
    peer->SetT(t);
    peerTimes.push_back(Seconds([&] { peer->Update(); }));
    const double tw[2] = { 1.0 - t, t };
    blendTwo->SetWeights(2, tw);
    ours.push_back(Seconds([&] { blendTwo->Update(); }));
  }
  std::printf("two inputs, level %d: vtkInterpolateDataSetAttributes %.1f us, vtkMIMeshBlend "
              "(no normals) %.1f us: %.1fx\n",
    maxLevel, Best(peerTimes) * 1e6, Best(ours) * 1e6, Best(peerTimes) / Best(ours));
  return 0;
}
