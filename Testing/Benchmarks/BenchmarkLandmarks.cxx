// Landmark suggestions and the base meshes' self-check (issue 18, items 2 and 3c):
//
//   build/bin/mimesh_benchmark_landmarks [RUNS]      (default 3)
//
// 1. vtkMIMeshSuggestLandmarks on the quadrupeds, on each synthetic pair and on a few more
//    pairs of the repository: the tips per input, the landmarks (tips matched on every input),
//    the median time of RUNS runs; on the synthetic pairs, how far each landmark's vertex on
//    S^2 lies from the known map D of its vertex on S^1 (% of the diagonal, and in the
//    remeshing's target edge lengths).
// 2. vtkMIMeshCheckLandmarks step 4 (the 90th percentile of the base vertices' distance ratios
//    against input 0) for the repository's base meshes, and for the automatic proposal
//    (vtkMIMeshProposeBaseMesh, 40 vertices, matched by position) on alike and unlike pairs.
#include "BenchmarkTiming.h"
#include "GroundTruthSupport.h"
#include "vtkMIMeshBaseMeshReader.h"
#include "vtkMIMeshCheckLandmarks.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshSuggestLandmarks.h"
#include "vtkMIMeshSyntheticPair.h"

#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{
std::string MeshFile(const std::string& name)
{
  return std::string(MIMESH_MESH_DIR) + "/" + name + ".off";
}

std::vector<vtkSmartPointer<vtkMIMeshReader>> Read(const std::vector<std::string>& names)
{
  std::vector<vtkSmartPointer<vtkMIMeshReader>> readers;
  for (const auto& name : names)
  {
    auto r = vtkSmartPointer<vtkMIMeshReader>::New();
    r->SetFileName(MeshFile(name).c_str());
    r->Update();
    readers.push_back(r);
  }
  return readers;
}

void Suggestions(const std::vector<std::string>& names, int runs)
{
  const auto readers = Read(names);
  vtkNew<vtkMIMeshSuggestLandmarks> suggest;
  for (const auto& r : readers)
  {
    suggest->AddInputData(0, r->GetOutput());
  }
  std::vector<double> seconds;
  for (int i = 0; i < runs; ++i)
  {
    suggest->Modified();
    seconds.push_back(mimesh_benchmark::Seconds([&] { suggest->Update(); }));
  }
  std::string label, tips;
  for (size_t k = 0; k < names.size(); ++k)
  {
    label += (k ? " + " : "") + names[k];
    tips += (k ? " / " : "") + std::to_string(suggest->GetTips(static_cast<int>(k)).size());
  }
  vtkPolyData* out = suggest->GetOutput();
  std::printf("| %s | %s | %lld | %.3f |", label.c_str(), tips.c_str(),
    static_cast<long long>(out->GetNumberOfPoints()), mimesh_benchmark::Median(seconds));
  // A synthetic pair: each landmark against the known map.
  const std::string sidecar = std::string(MIMESH_MESH_DIR) + "/" + names.back() + ".json";
  std::ifstream in(sidecar);
  if (names.size() == 2 && in)
  {
    const nlohmann::json json = nlohmann::json::parse(in);
    const auto map = mimesh_ground_truth::ReadSidecar(sidecar);
    const double edge = json["target_edge_length"].get<double>();
    vtkPolyData* s1 = readers[0]->GetOutput();
    vtkPolyData* s2 = readers[1]->GetOutput();
    auto* ids = vtkIdTypeArray::SafeDownCast(
      out->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
    for (vtkIdType l = 0; l < out->GetNumberOfPoints(); ++l)
    {
      double p[3], image[3], q[3];
      s1->GetPoint(ids->GetTypedComponent(l, 0), p);
      vtkMIMeshSyntheticPair::ApplyDeformation(map.Deformation, map.Amount, map.Bounds, p, image);
      s2->GetPoint(ids->GetTypedComponent(l, 1), q);
      const double d = std::sqrt(vtkMath::Distance2BetweenPoints(image, q));
      std::printf(" %.1f%% (%.1f)", 100.0 * d / s2->GetLength(), d / edge);
    }
  }
  std::printf(" |\n");
}

// Step 4's value for every input k >= 1 of a base mesh on `readers`.
std::string Distortions(vtkAlgorithm* base, const std::vector<vtkMIMeshReader*>& readers)
{
  vtkNew<vtkMIMeshCheckLandmarks> check;
  check->SetInputConnection(0, base->GetOutputPort());
  for (auto* r : readers)
  {
    check->AddInputConnection(1, r->GetOutputPort());
  }
  check->SetMaximumDistortion(1000.0); // measure, never warn
  if (!check->GetExecutive()->Update())
  {
    return "refused: " + check->GetLastError();
  }
  std::string text;
  for (size_t k = 1; k < readers.size(); ++k)
  {
    char value[32];
    std::snprintf(value, sizeof(value), "%s%.2f", k > 1 ? " / " : "", check->GetDistortion(k));
    text += value;
  }
  return text;
}
}

int main(int argc, char** argv)
{
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::printf("Suggested landmarks (median of %d runs); synthetic pairs: each landmark's distance "
              "from the known map, %% of the diagonal (target edge lengths)\n\n",
    runs);
  std::printf("| inputs | tips per input | landmarks | seconds | against the known map |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const std::vector<std::string>& names :
    std::vector<std::vector<std::string>>{ { "cow", "bull", "triceratops" },
      { "hand", "hand_bent" }, { "homer", "homer_twisted" }, { "cactus", "cactus_scaled" },
      { "cow", "pig" }, { "elephant", "elk" }, { "hand", "homer" }, { "cow", "cactus" } })
  {
    Suggestions(names, runs);
  }

  std::printf("\nStep 4 of vtkMIMeshCheckLandmarks: the 90th percentile of max(r, 1/r) over the "
              "pairs of base vertices, r their distance ratio on input k against input 0 (each "
              "divided by its mean); refused by the automatic proposal over 2\n\n");
  std::printf("| base mesh | input 1 / input 2 |\n|---|---|\n");
  for (const char* file : { "quadrupeds.json", "quadrupeds-proposed.json", "hand_bent.base.json",
         "homer_twisted.base.json", "cactus_scaled.base.json" })
  {
    vtkNew<vtkMIMeshBaseMeshReader> reader;
    reader->SetFileName((std::string(MIMESH_MESH_DIR) + "/../" + file).c_str());
    reader->CheckLandmarksOff();
    reader->Update();
    auto* names = vtkStringArray::SafeDownCast(
      reader->GetOutput()->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
    std::vector<vtkSmartPointer<vtkMIMeshReader>> inputs;
    std::vector<vtkMIMeshReader*> raw;
    for (vtkIdType k = 0; names && k < names->GetNumberOfValues(); ++k)
    {
      inputs.push_back(vtkSmartPointer<vtkMIMeshReader>::New());
      inputs.back()->SetFileName(names->GetValue(k).c_str());
      raw.push_back(inputs.back());
    }
    std::printf("| %s | %s |\n", file, Distortions(reader, raw).c_str());
  }
  for (const std::vector<std::string>& names : std::vector<std::vector<std::string>>{
         { "cow", "bull", "triceratops" }, { "hand", "homer" }, { "cow", "cactus" } })
  {
    const auto readers = Read(names);
    vtkNew<vtkMIMeshProposeBaseMesh> propose;
    propose->SetTargetVertices(40);
    std::vector<vtkMIMeshReader*> raw;
    std::string label;
    for (const auto& r : readers)
    {
      propose->AddInputConnection(r->GetOutputPort());
      raw.push_back(r);
      label += (label.empty() ? "" : " + ") +
               std::string(r->GetFileName()).substr(std::string(MIMESH_MESH_DIR).size() + 1);
    }
    std::printf("| the automatic proposal, 40 vertices: %s | %s |\n", label.c_str(),
      Distortions(propose, raw).c_str());
  }
  return 0;
}
