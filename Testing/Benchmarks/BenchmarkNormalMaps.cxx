// Benchmark of the normal maps (paper section 4.1, issue 14's speed targets) on the quadrupeds
// (Data/quadrupeds.json: cow, bull, triceratops):
//
// - the bake: the three 512 x 512 maps (vtkMIMeshNormalMapBake), one thread, the median over
//   RUNS of the three bakes' RequestData together (target: at most 0.3 s);
// - the blend: the three maps baked at 1024 x 1024, blended for a new weight vector each time
//   (vtkMIMeshNormalMapBlend), two threads, the median RequestData over 20 RUNS (target: at
//   most 5 ms);
// - the rendering: one normal-mapped frame of M3 (vtkMIMeshRenderImage, 400 x 300, offscreen
//   through OSMesa: a software rasterizer here, not a GPU), the blend re-run for a new weight
//   vector each frame, its RequestData median over RUNS, next to the same frame without a map.
//
//   build/bin/mimesh_benchmark_normal_maps [RUNS]
#include "BenchmarkTiming.h"

#include "vtkMIMeshBlend.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshNormalMapBake.h"
#include "vtkMIMeshNormalMapBlend.h"
#include "vtkMIMeshOffscreenRenderWindow.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshRenderImage.h"

#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace mimesh_benchmark;

namespace
{
constexpr int K = 3;

// The weights of round r: a point moving over the triangle of the three inputs.
void RoundWeights(int r, double w[K])
{
  const double t = (r % 50 + 0.5) / 50.0;
  w[0] = 0.5 * (1.0 - t);
  w[1] = 0.5 * t;
  w[2] = 0.5;
}
}

int main(int argc, char** argv)
{
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json");
  pipeline->GetFit()->SetLevel(3);
  if (!pipeline->UpdateFit())
  {
    std::fprintf(stderr, "%s\n", pipeline->GetLastError().c_str());
    return 1;
  }
  vtkNew<Timed<vtkMIMeshNormalMapBake>> bakes[K];
  for (int k = 0; k < K; ++k)
  {
    bakes[k]->SetMIMeshConnection(pipeline->GetHierarchyPort());
    bakes[k]->SetParameterizationConnection(pipeline->GetOutputPort(k));
    bakes[k]->SetInputMeshConnection(pipeline->GetInputReader(k)->GetOutputPort());
    bakes[k]->SetInput(k);
  }

  // The bake, one thread.
  vtkSMPTools::Initialize(1);
  std::vector<double> bakeTimes, bakeCpu;
  for (int r = 0; r < runs; ++r)
  {
    double total = 0.0, cpu = 0.0;
    for (auto& bake : bakes)
    {
      bake->Modified();
      bake->Update();
      if (!bake->GetLastError().empty())
      {
        std::fprintf(stderr, "%s\n", bake->GetLastError().c_str());
        return 1;
      }
      total += bake->Times.back();
      cpu += bake->CpuTimes.back();
    }
    bakeTimes.push_back(total);
    bakeCpu.push_back(cpu);
  }
  std::printf("bake, three 512 x 512 maps, 1 thread (%s): median %.3f s, best %.3f s of %d "
              "(target <= 0.3 s); CPU time: median %.3f s\n",
    vtkSMPTools::GetBackend(), Median(bakeTimes), Best(bakeTimes), runs, Median(bakeCpu));

  // The blend of three 1024 x 1024 maps, two threads.
  vtkSMPTools::Initialize(2);
  vtkNew<Timed<vtkMIMeshNormalMapBlend>> blend;
  for (auto& bake : bakes)
  {
    bake->SetSize(1024);
    bake->Update();
    blend->AddInputConnection(bake->GetOutputPort());
  }
  for (int r = 0; r < 20 * runs; ++r)
  {
    double w[K];
    RoundWeights(r, w);
    blend->SetWeights(K, w);
    blend->Update();
  }
  const int threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  std::printf("blend, three 1024 x 1024 maps, a new weight vector each time, %d threads: median "
              "%.3f ms, best %.3f ms of %d (target <= 5 ms); CPU time over the threads / %d: "
              "median %.3f ms\n",
    threads, Median(blend->Times) * 1e3, Best(blend->Times) * 1e3, 20 * runs, threads,
    Median(blend->CpuTimes) * 1e3 / threads);

  // A normal-mapped frame of M3: the blend's map (512 texels) feeds the shader's texture.
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputConnection(pipeline->GetHierarchyPort());
  extract->SetLevel(3);
  extract->AtlasCoordinatesOn();
  vtkNew<vtkMIMeshBlend> geometry;
  geometry->SetInputConnection(extract->GetOutputPort());
  vtkNew<Timed<vtkMIMeshNormalMapBlend>> maps;
  for (auto& bake : bakes)
  {
    bake->SetSize(512);
    maps->AddInputConnection(bake->GetOutputPort());
  }
  vtkNew<Timed<vtkMIMeshRenderImage>> mapped, plain;
  for (vtkMIMeshRenderImage* render : { mapped.Get(), plain.Get() })
  {
    render->SetInputConnection(0, geometry->GetOutputPort());
    render->SetWidth(400);
    render->SetHeight(300);
    render->ColorByPatchOff();
  }
  mapped->SetInputConnection(1, maps->GetOutputPort());
  for (int r = 0; r < runs + 1; ++r)
  {
    double w[K];
    RoundWeights(r, w);
    geometry->SetWeights(K, w);
    maps->SetWeights(K, w);
    mapped->Update();
    plain->Update();
    if (!mapped->GetLastError().empty())
    {
      std::fprintf(stderr, "%s\n", mapped->GetLastError().c_str());
      return 1;
    }
  }
  // The first frame compiles the shaders: left out.
  for (auto* times : { &mapped->Times, &plain->Times, &maps->Times })
  {
    times->erase(times->begin());
  }
  std::printf("frame of M3 at 400 x 300 (%s, 2 threads), a new weight vector each frame: "
              "median %.1f ms drawing with the map plus %.3f ms blending the three 512 x 512 "
              "maps, against %.1f ms drawing without a map, of %d\n",
    mapped->GetRenderWindow()->GetRendererString().c_str(), Median(mapped->Times) * 1e3,
    Median(maps->Times) * 1e3, Median(plain->Times) * 1e3, runs);
  return 0;
}
