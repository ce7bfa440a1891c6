// The fold-overs and the correspondence of a MIMesh, without and with the correspondence stage
// (vtkMIMeshOptimizeCorrespondence, issue 13), in the same run:
// - the faces of M^L folded over on each input, as `mimesh error` counts them
//   (vtkMIMeshSurfaceDistance's FoldedFace), for every level 1..LEVEL;
// - without the stage, where the folded faces of M^LEVEL are: with a corner on a base vertex,
//   else with one on a base edge (a patch boundary), else inside a patch; how many are folded
//   on another input too; and the smallest angle of their images against all faces';
// - M^LEVEL's RMS and max distance to each input (vtkMIMeshErrorTable, what `mimesh error`
//   prints), and the stage's time; the stage as its defaults are (every level, coarse to
//   fine) and with RepairCoarseLevels off (the deepest level only);
// - with SYNTHETIC (default on), the three synthetic pairs at M^LEVEL (the stage's defaults): each
// vertex's second
//   shape against the known map of its first (max and RMS in % of the second's diagonal, as
//   TestGroundTruth measures), and their folds.
// The targets are none folded (Hierarchy.DISABLED_QuadrupedsNoFoldOversAtM1ToM4) and the
// ground truth within 0.5% (GroundTruth.DISABLED_EveryVertexWithinHalfAPercentOfTheKnownMap).
//
//   build/bin/mimesh_benchmark_foldovers [BASE.json] [LEVEL] [SYNTHETIC]   ("" for the default)
//
// Default: the main job's quadruped base mesh (build/Data/quadrupeds.json, 100 faces), level 4.
#include "GroundTruthSupport.h"
#include "vtkMIMeshErrorTable.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshMapDistortion.h"
#include "vtkMIMeshOptimizeCorrespondence.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshSurfaceDistance.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
// Per level 1..L and input: the folded flags of M^level's faces (FoldedFace).
using Folds = std::vector<std::vector<std::vector<char>>>;

Folds MeasureFolds(vtkMIMeshPipeline* pipeline, int maxLevel)
{
  vtkMIMeshExtractLevel* extract = pipeline->GetExtract();
  vtkNew<vtkMIMeshSurfaceDistance> distance;
  distance->SetSamplesFactor(0.01); // the count needs no samples
  distance->SetApproximationConnection(extract->GetOutputPort());
  Folds folds(maxLevel + 1);
  for (int level = 1; level <= maxLevel; ++level)
  {
    extract->SetLevel(level);
    for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
    {
      extract->SetTarget(k);
      distance->SetReferenceData(pipeline->GetInputReader(k)->GetOutput());
      distance->Update();
      vtkDataArray* flags = distance->GetOutput(0)->GetCellData()->GetArray(
        vtkMIMeshSurfaceDistance::FoldedArrayName());
      std::vector<char> f(flags ? flags->GetNumberOfTuples() : 0);
      for (size_t t = 0; t < f.size(); ++t)
      {
        f[t] = flags->GetTuple1(static_cast<vtkIdType>(t)) != 0.0 ? 1 : 0;
      }
      folds[level].push_back(std::move(f));
    }
  }
  return folds;
}

long long Count(const std::vector<char>& f)
{
  return std::count(f.begin(), f.end(), 1);
}

void PrintFolds(const char* title, const Folds& folds)
{
  std::printf("%s\n%5s", title, "level");
  for (size_t k = 0; k < folds.back().size(); ++k)
  {
    std::printf(" %9s", ("input " + std::to_string(k)).c_str());
  }
  std::printf("\n");
  for (size_t level = 1; level < folds.size(); ++level)
  {
    std::printf("%5zu", level);
    for (const auto& f : folds[level])
    {
      std::printf(" %9lld", Count(f));
    }
    std::printf("\n");
  }
}

// The smallest angle (degrees) of triangle c of `mesh`.
double SmallestAngle(vtkPolyData* mesh, vtkIdType c)
{
  vtkIdType n;
  const vtkIdType* p;
  mesh->GetCellPoints(c, n, p);
  double x[3][3];
  for (int i = 0; i < 3; ++i)
  {
    mesh->GetPoint(p[i], x[i]);
  }
  double smallest = 180.0;
  for (int i = 0; i < 3; ++i)
  {
    double a[3], b[3];
    vtkMath::Subtract(x[(i + 1) % 3], x[i], a);
    vtkMath::Subtract(x[(i + 2) % 3], x[i], b);
    smallest = std::min(smallest, vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(a, b)));
  }
  return smallest;
}

double Median(std::vector<double> x)
{
  if (x.empty())
  {
    return std::nan("");
  }
  std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
  return x[x.size() / 2];
}

// Where the folded faces of M^level are (step 1 of issue 13), on the paper's MIMesh.
void Classify(vtkMIMeshPipeline* pipeline, const Folds& folds, int level)
{
  vtkMIMeshExtractLevel* extract = pipeline->GetExtract();
  extract->SetLevel(level);
  vtkMIMeshHierarchy* h = pipeline->GetFit()->GetOutput();
  std::printf("where M^%d's folded faces are (without the stage): corner on a base vertex / "
              "else a corner on a base edge / inside a patch; folded on another input too; "
              "median smallest angle of the image, folded faces and all faces (degrees)\n",
    level);
  const int K = pipeline->GetNumberOfInputs();
  for (int k = 0; k < K; ++k)
  {
    extract->SetTarget(k);
    extract->Update();
    vtkPolyData* mesh = extract->GetOutput();
    auto* ids = vtkIdTypeArray::SafeDownCast(
      mesh->GetPointData()->GetArray(vtkMIMeshArrayNames::HierarchyVertex()));
    long long onVertex = 0, onEdge = 0, inside = 0, shared = 0;
    std::vector<double> foldedAngles, allAngles;
    const std::vector<char>& f = folds[level][k];
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      const double angle = SmallestAngle(mesh, c);
      allAngles.push_back(angle);
      if (!f[c])
      {
        continue;
      }
      foldedAngles.push_back(angle);
      vtkIdType n;
      const vtkIdType* p;
      mesh->GetCellPoints(c, n, p);
      int kind = vtkMIMeshHierarchy::IN_BASE_FACE;
      for (vtkIdType i = 0; i < n; ++i)
      {
        kind = std::min(kind, h->GetVertexBaseKind(ids->GetValue(p[i])));
      }
      onVertex += kind == vtkMIMeshHierarchy::ON_BASE_VERTEX;
      onEdge += kind == vtkMIMeshHierarchy::ON_BASE_EDGE;
      inside += kind == vtkMIMeshHierarchy::IN_BASE_FACE;
      bool other = false;
      for (int j = 0; j < K; ++j)
      {
        other = other || (j != k && folds[level][j][c]);
      }
      shared += other;
    }
    std::printf("input %d: %lld folded: %lld / %lld / %lld; %lld on another input too; "
                "smallest angle %.1f, all %.1f\n",
      k, Count(f), onVertex, onEdge, inside, shared, Median(foldedAngles), Median(allAngles));
  }
}

// M^level's RMS and max on each input (what `mimesh error --level` prints).
std::vector<std::pair<double, double>> MeasureErrors(vtkMIMeshPipeline* pipeline, int level)
{
  vtkNew<vtkMIMeshErrorTable> errors;
  errors->SetMIMeshConnection(pipeline->GetHierarchyPort());
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    errors->AddMeshConnection(pipeline->GetInputReader(k)->GetOutputPort());
  }
  errors->SetLevel(level);
  errors->CompareWithDecimationOff();
  errors->Update();
  std::vector<std::pair<double, double>> e;
  vtkTable* t = errors->GetOutput();
  for (vtkIdType row = 0; row < t->GetNumberOfRows(); ++row)
  {
    e.emplace_back(t->GetValueByName(row, vtkMIMeshErrorTable::RMSPercentColumnName()).ToDouble(),
      t->GetValueByName(row, vtkMIMeshErrorTable::MaxPercentColumnName()).ToDouble());
  }
  return e;
}

// Each vertex's second shape against the known map of its first (TestGroundTruth's measure):
// max and RMS in % of the second input's diagonal.
std::pair<double, double> GroundTruth(vtkMIMeshPipeline* pipeline, const std::string& name)
{
  const mimesh_ground_truth::KnownMap map =
    mimesh_ground_truth::ReadSidecar(std::string(MIMESH_MESH_DIR) + "/" + name + ".json");
  if (!map.Valid)
  {
    return { std::nan(""), std::nan("") };
  }
  auto* h = vtkMIMeshHierarchy::SafeDownCast(
    pipeline->GetHierarchyPort()->GetProducer()->GetOutputDataObject(0));
  const mimesh_ground_truth::Error e =
    mimesh_ground_truth::Measure(h, pipeline->GetInputReader(1)->GetOutput(), map);
  return { e.Max, e.RMS };
}

// The stage off (-1), or on with this objective.
// sigma1 / sigma2 of the map between every pair of inputs at `level` (what `mimesh error`
// prints): median, 90th percentile, max.
void PrintDistortion(vtkMIMeshPipeline* pipeline, int level)
{
  auto* h = vtkMIMeshHierarchy::SafeDownCast(
    pipeline->GetHierarchyPort()->GetProducer()->GetOutputDataObject(0));
  std::printf("map distortion at M^%d (median / 90th percentile / max):", level);
  for (int i = 0; i < h->GetNumberOfInputs(); ++i)
  {
    for (int j = i + 1; j < h->GetNumberOfInputs(); ++j)
    {
      const auto q = vtkMIMeshMapDistortion::Quantiles(h, level, i, j);
      std::printf(" %d -> %d %.3f / %.3f / %.1f;", i, j, q[0], q[1], q[2]);
    }
  }
  std::printf("\n");
}

bool Run(vtkMIMeshPipeline* pipeline, int objective, bool coarse = true)
{
  pipeline->SetOptimizeCorrespondence(objective >= 0);
  pipeline->GetCorrespondence()->SetObjective(std::max(objective, 0));
  pipeline->GetCorrespondence()->SetRepairCoarseLevels(coarse);
  if (!pipeline->UpdateFit())
  {
    std::fprintf(stderr, "%s\n", pipeline->GetLastError().c_str());
    return false;
  }
  return true;
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string base =
    argc > 1 && argv[1][0] != '\0' ? argv[1] : std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json";
  const int maxLevel = argc > 2 ? std::atoi(argv[2]) : 4;
  const bool synthetic = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(base);
  pipeline->GetFit()->SetLevel(maxLevel);
  std::printf("%s, level %d\n", base.c_str(), maxLevel);
  if (!Run(pipeline, -1))
  {
    return 1;
  }
  const Folds paper = MeasureFolds(pipeline, maxLevel);
  const auto paperErrors = MeasureErrors(pipeline, maxLevel);
  Classify(pipeline, paper, maxLevel);
  PrintFolds("folded faces of M^L on each input, without the stage", paper);
  PrintDistortion(pipeline, maxLevel);
  const int unfold = vtkMIMeshOptimizeCorrespondence::UNFOLD;
  const int agree = vtkMIMeshOptimizeCorrespondence::AGREE;
  const int approximate = vtkMIMeshOptimizeCorrespondence::APPROXIMATE;
  for (const auto& [objective, coarse] : std::vector<std::pair<int, bool>>{
         { approximate, true }, { agree, true }, { unfold, true }, { unfold, false } })
  {
    if (!Run(pipeline, objective, coarse))
    {
      return 1;
    }
    const Folds optimized = MeasureFolds(pipeline, maxLevel);
    const auto optimizedErrors = MeasureErrors(pipeline, maxLevel);
    const std::string title = std::string("folded faces of M^L on each input, with the stage (") +
                              (objective == agree          ? "AGREE"
                                : objective == approximate ? "APPROXIMATE"
                                : coarse                   ? "UNFOLD, every level"
                                         : "UNFOLD, RepairCoarseLevels off: the deepest level") +
                              ")";
    PrintFolds(title.c_str(), optimized);
    PrintDistortion(pipeline, maxLevel);
    vtkMIMeshOptimizeCorrespondence* stage = pipeline->GetCorrespondence();
    std::printf("the stage: %.3f s, %lld steps; its own count of violations at M^%d, before -> "
                "after:",
      stage->GetTime(), static_cast<long long>(stage->GetNumberOfSteps()), maxLevel);
    for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
    {
      std::printf(" %lld -> %lld",
        static_cast<long long>(stage->GetNumberOfInitialViolations(maxLevel, k)),
        static_cast<long long>(stage->GetNumberOfViolations(maxLevel, k)));
    }
    std::printf(
      "\nM^%d RMS / max %% of each input's diagonal, without -> with the stage\n", maxLevel);
    for (size_t k = 0; k < paperErrors.size() && k < optimizedErrors.size(); ++k)
    {
      std::printf("input %zu (%s): %.5f / %.3f -> %.5f / %.3f\n", k,
        pipeline->GetInputReader(static_cast<int>(k))->GetFileName(), paperErrors[k].first,
        paperErrors[k].second, optimizedErrors[k].first, optimizedErrors[k].second);
    }
  }
  if (!synthetic)
  {
    return 0;
  }
  std::printf("synthetic pairs at M^%d: |x2 - D(x1)| max / RMS %% of the diagonal, folds on "
              "each input; without the stage | UNFOLD | AGREE | APPROXIMATE (stage time), then "
              "the map's distortion (90th percentile) without the stage and with APPROXIMATE\n",
    maxLevel);
  for (const char* name : { "hand_bent", "cactus_scaled", "homer_twisted" })
  {
    vtkNew<vtkMIMeshPipeline> pair;
    pair->SetBaseFileName(std::string(MIMESH_MESH_DIR) + "/../" + name + ".base.json");
    pair->GetFit()->SetLevel(maxLevel);
    std::printf("%s:", name);
    double distortion[2] = { 0.0, 0.0 };
    for (int objective : { -1, unfold, agree, approximate })
    {
      if (!Run(pair, objective))
      {
        return 1;
      }
      const std::pair<double, double> e = GroundTruth(pair, name);
      const Folds f = MeasureFolds(pair, maxLevel);
      std::printf(" %s %.3f / %.3f, folds %lld, %lld", objective < 0 ? "" : "|", e.first, e.second,
        Count(f[maxLevel][0]), Count(f[maxLevel][1]));
      if (objective >= 0)
      {
        std::printf(" (%.3f s)", pair->GetCorrespondence()->GetTime());
      }
      if (objective < 0 || objective == approximate)
      {
        vtkMIMeshHierarchy* h =
          objective < 0 ? pair->GetFit()->GetOutput() : pair->GetCorrespondence()->GetOutput();
        distortion[objective < 0 ? 0 : 1] = vtkMIMeshMapDistortion::Quantiles(h, maxLevel, 0, 1)[1];
      }
    }
    std::printf("; distortion %.3f -> %.3f\n", distortion[0], distortion[1]);
  }
  return 0;
}
