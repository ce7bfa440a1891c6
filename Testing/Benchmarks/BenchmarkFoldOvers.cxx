// The fold-overs of a MIMesh: the faces of M^L folded over on each input, as `mimesh error`
// counts them (vtkMIMeshSurfaceDistance::GetNumberOfFoldedFaces), for every level 1..LEVEL.
// The target is none (the unit suite's DISABLED_QuadrupedsNoFoldOversAtM3AndM4, a known gap
// until the correspondence issue, #13); this table says how far from it the method is today.
//
//   build/bin/mimesh_benchmark_foldovers [BASE.json] [LEVEL]   ("" for the default base)
//
// Default: the main job's quadruped base mesh (build/Data/quadrupeds.json, 100 faces), level 4.
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshSurfaceDistance.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  const std::string base =
    argc > 1 && argv[1][0] != '\0' ? argv[1] : std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json";
  const int maxLevel = argc > 2 ? std::atoi(argv[2]) : 4;
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(base);
  pipeline->GetFit()->SetLevel(maxLevel);
  if (!pipeline->UpdateFit())
  {
    std::fprintf(stderr, "%s\n", pipeline->GetLastError().c_str());
    return 1;
  }
  vtkMIMeshExtractLevel* extract = pipeline->GetExtract();
  vtkNew<vtkMIMeshSurfaceDistance> distance;
  distance->SetSamplesFactor(0.01); // the count needs no samples
  distance->SetApproximationConnection(extract->GetOutputPort());
  std::printf("%s: folded faces of M^L on each input\n%5s %9s", base.c_str(), "level", "faces");
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    std::printf(" %9s", ("input " + std::to_string(k)).c_str());
  }
  std::printf("\n");
  for (int level = 1; level <= maxLevel; ++level)
  {
    extract->SetLevel(level);
    vtkIdType faces = 0;
    std::string row;
    for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
    {
      extract->SetTarget(k);
      distance->SetReferenceData(pipeline->GetInputReader(k)->GetOutput());
      distance->Update();
      if (!distance->GetLastError().empty())
      {
        std::fprintf(stderr, "%s\n", distance->GetLastError().c_str());
        return 1;
      }
      faces = extract->GetOutput()->GetNumberOfPolys();
      char cell[32];
      std::snprintf(
        cell, sizeof cell, " %9lld", static_cast<long long>(distance->GetNumberOfFoldedFaces()));
      row += cell;
    }
    std::printf("%5d %9lld%s\n", level, static_cast<long long>(faces), row.c_str());
  }
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    std::printf("input %d: %s\n", k, pipeline->GetInputReader(k)->GetFileName());
  }
  return 0;
}
