// Benchmark of one in-between frame along interpolation paths (vtkMIMeshInterpolate, paper
// section 4.2) against the plain blend of eq. (6) (vtkMIMeshBlend, with and without its
// normals; the interpolation makes none) on the same extracted level, at M4 and M5 of the
// quadrupeds (Data/quadrupeds.json, cow -> bull): straight paths, and the left horn's path
// edited (Data/quadrupeds-paths.json's edit: the offsets carried down every level), and that in
// local frames (DetailsFrame LOCAL_FRAMES: the recursion of eq. (5) itself). Each filter
// executes ROUNDS times with a new t each time, as under a slider, taking turns; the times are
// their RequestData's, the median. THREADS 0 keeps vtkSMPTools' default.
//
//   build/bin/mimesh_benchmark_interpolate [ROUNDS] [THREADS]
#include "BenchmarkTiming.h"

#include "vtkMIMeshBlend.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshInterpolate.h"
#include "vtkMIMeshPathSet.h"
#include "vtkMIMeshPipeline.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace mimesh_benchmark;

int main(int argc, char** argv)
{
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 100;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 0;
  if (threads > 0)
  {
    vtkSMPTools::Initialize(threads);
  }
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json");
  pipeline->GetFit()->SetLevel(5);
  if (!pipeline->UpdateFit())
  {
    std::fprintf(stderr, "%s\n", pipeline->GetLastError().c_str());
    return 1;
  }
  std::printf("one frame cow -> bull, median of %d executions (RequestData), %d threads (%s):\n",
    rounds, vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend());
  for (int level : { 4, 5 })
  {
    vtkMIMeshExtractLevel* extract = pipeline->GetExtract();
    extract->SetLevel(level);
    extract->Update();
    vtkNew<Timed<vtkMIMeshBlend>> blend, blendNoNormals;
    blendNoNormals->ComputeNormalsOff();
    vtkNew<Timed<vtkMIMeshInterpolate>> straight, edited, local;
    vtkNew<vtkMIMeshPathSet> paths;
    paths->SetNumberOfBaseVertices(pipeline->GetFit()->GetOutput()->GetNumberOfBaseVertices());
    const double c[3] = { 0.05, 0.12, 0.0 };
    paths->SetControlOffsets(3, c, c);
    edited->SetPaths(0, paths);
    local->SetPaths(0, paths);
    local->SetDetailsFrameToLocal();
    for (vtkPolyDataAlgorithm* f : { static_cast<vtkPolyDataAlgorithm*>(blend),
           static_cast<vtkPolyDataAlgorithm*>(blendNoNormals),
           static_cast<vtkPolyDataAlgorithm*>(straight), static_cast<vtkPolyDataAlgorithm*>(edited),
           static_cast<vtkPolyDataAlgorithm*>(local) })
    {
      f->SetInputConnection(extract->GetOutputPort());
    }
    straight->SetHierarchyConnection(pipeline->GetHierarchyPort());
    edited->SetHierarchyConnection(pipeline->GetHierarchyPort());
    local->SetHierarchyConnection(pipeline->GetHierarchyPort());
    for (int r = 0; r < rounds; ++r)
    {
      const double t = (r % 50 + 0.5) / 50.0;
      const double w[3] = { 1.0 - t, t, 0.0 };
      blend->SetWeights(3, w);
      blendNoNormals->SetWeights(3, w);
      straight->SetTime(t);
      edited->SetTime(t);
      local->SetTime(t);
      blend->Update();
      blendNoNormals->Update();
      straight->Update();
      edited->Update();
      local->Update();
    }
    const double plain = Median(blendNoNormals->Times);
    std::printf(
      "  M%d (%lld vertices): blend %.3f ms, blend without normals %.3f ms; "
      "interpolate, straight paths %.3f ms (%.2fx), one edited path %.3f ms (%.2fx), the same "
      "in local frames %.3f ms (%.2fx)\n",
      level, static_cast<long long>(extract->GetOutput()->GetNumberOfPoints()),
      Median(blend->Times) * 1e3, plain * 1e3, Median(straight->Times) * 1e3,
      Median(straight->Times) / plain, Median(edited->Times) * 1e3, Median(edited->Times) / plain,
      Median(local->Times) * 1e3, Median(local->Times) / plain);
  }
  return 0;
}
