// Benchmark of the glTF export (vtkMIMeshGLTFWriter) of the quadrupeds (Data/quadrupeds.json:
// cow as the mesh, bull and triceratops as morph targets) at M4 and M5, with normals (and
// without): the median of ROUNDS writes of a .glb (extraction, normals, deltas, serialization
// and the atomic write, all of Write()), and the file sizes against the .mimesh file of the
// same fit (vtkMIMeshHierarchyWriter, binary, single precision) and against K separate OBJ
// files of the level (vtkMIMeshPolyDataWriter, one input's shape each: what `mimesh extract
// --target k` writes). Files go to DIR (default /tmp).
//
//   build/bin/mimesh_benchmark_export [ROUNDS] [DIR]
#include "BenchmarkTiming.h"

#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshGLTFWriter.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshHierarchyWriter.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshPolyDataWriter.h"

#include "vtkNew.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

using namespace mimesh_benchmark;

namespace
{
double Megabytes(const std::string& file)
{
  return static_cast<double>(std::filesystem::file_size(file)) / 1e6;
}
}

int main(int argc, char** argv)
{
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 20;
  const std::string dir = argc > 2 ? argv[2] : "/tmp";
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json");
  std::printf(
    "glTF export of the quadrupeds (cow + 2 morph targets), median of %d writes:\n", rounds);
  std::printf(
    "| level | faces | vertices | normals | write ms | .glb MB | .mimesh MB | 3 OBJ MB |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int level : { 4, 5 })
  {
    pipeline->GetFit()->SetLevel(level);
    if (!pipeline->UpdateFit())
    {
      std::fprintf(stderr, "%s\n", pipeline->GetLastError().c_str());
      return 1;
    }
    const std::string stem = dir + "/mimesh_benchmark_export_M" + std::to_string(level);
    vtkNew<vtkMIMeshHierarchyWriter> mimesh;
    mimesh->SetInputConnection(pipeline->GetHierarchyPort());
    mimesh->SetFileName((stem + ".mimesh").c_str());
    vtkMIMeshExtractLevel* extract = pipeline->GetExtract();
    extract->SetLevel(level);
    double objs = 0;
    const int K = pipeline->GetNumberOfInputs();
    for (int k = 0; k < K; ++k)
    {
      extract->SetTarget(k);
      vtkNew<vtkMIMeshPolyDataWriter> obj;
      obj->SetInputConnection(extract->GetOutputPort());
      const std::string file = stem + "_" + std::to_string(k) + ".obj";
      obj->SetFileName(file.c_str());
      if (!obj->Write())
      {
        return 1;
      }
      objs += Megabytes(file);
    }
    if (!mimesh->Write())
    {
      return 1;
    }
    for (bool normals : { true, false })
    {
      vtkNew<vtkMIMeshGLTFWriter> gltf;
      gltf->SetInputConnection(pipeline->GetHierarchyPort());
      gltf->SetLevel(level);
      gltf->SetNormals(normals);
      const std::string file = stem + ".glb";
      gltf->SetFileName(file.c_str());
      std::vector<double> times;
      for (int r = 0; r < rounds; ++r)
      {
        gltf->Modified();
        times.push_back(Seconds([&] { gltf->Write(); }));
        if (!gltf->GetLastError().empty())
        {
          std::fprintf(stderr, "%s\n", gltf->GetLastError().c_str());
          return 1;
        }
      }
      std::printf("| M%d | %lld | %lld | %s | %.1f | %.2f | %.2f | %.2f |\n", level,
        static_cast<long long>(gltf->GetNumberOfFaces()),
        static_cast<long long>(gltf->GetNumberOfVertices()), normals ? "yes" : "no",
        1000.0 * Median(times), Megabytes(file), Megabytes(stem + ".mimesh"), objs);
    }
  }
  return 0;
}
