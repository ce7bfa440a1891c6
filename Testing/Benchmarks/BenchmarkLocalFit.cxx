// Benchmark of the local subdivision fitting (paper section 3.3, Table 1's epsilon columns):
// for each epsilon, the adaptive mesh (the leaves, with the red-green closure) of every input:
// faces, RMS and max distance to the input (Metro-style, % of the input's bounding-box
// diagonal), folded faces; next to it the peers measured in the same run: the uniform level
// with the nearest face count, and quadric decimation of the input to the same face count
// (all through vtkMIMeshErrorTable, as `mimesh error` measures them). Times, one thread
// (partition and parameterization run once): RUNS rounds, each fitting locally, then uniformly to
// the two levels whose face counts bracket the adaptive mesh's (the nearest level's time is the
// "uniform fit s" column); "ratio" is the median over the rounds of the local fit's time over the
// uniform time interpolated linearly in faces between those two levels (issue 12's speed target:
// at most 2 at epsilon 0.001), so that the machine's drift touches both sides of each ratio.
//
//   build/bin/mimesh_benchmark_local_fit [BASE.json] [RUNS] [EPSILON...]   ("" for the default)
//
// Default: the committed quadruped base mesh (cow, bull, triceratops), 3 runs, epsilon 0.01,
// 0.003, 0.002 and 0.001 (the paper's 0.01 and 0.001 and two between), then face budgets of
// 1,600 and 6,400 (vtkMIMeshFit::MaximumNumberOfFaces). MIMESH_BENCH_CLOSURE_ANGLE=DEGREES
// sets vtkMIMeshFit::MinimumClosureAngle (default 0, the paper's closure); MIMESH_BENCH_TWO_SIDED=1
// turns vtkMIMeshFit::TwoSidedError on (default off: eq. (3) as in the paper).
#include "vtkMIMeshErrorTable.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPipeline.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace
{
double Median(std::vector<double> v)
{
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The error of the pipeline's MIMesh on every input (vtkMIMeshErrorTable, what `mimesh error`
// prints): the leaves, or level `level`; with quadric decimation to the same face count.
vtkSmartPointer<vtkTable> Errors(vtkMIMeshPipeline* pipeline, bool leaves, int level)
{
  vtkNew<vtkMIMeshErrorTable> errors;
  errors->SetMIMeshConnection(pipeline->GetHierarchyPort());
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    errors->AddMeshConnection(pipeline->GetInputReader(k)->GetOutputPort());
  }
  errors->SetLeaves(leaves);
  errors->SetLevel(level);
  errors->Update();
  return errors->GetOutput();
}

double Number(vtkTable* table, vtkIdType row, const char* column)
{
  return table->GetValueByName(row, column).ToDouble();
}

// One fit, as set: seconds.
double Fit(vtkMIMeshPipeline* pipeline)
{
  pipeline->GetFit()->Modified();
  const auto t0 = std::chrono::steady_clock::now();
  if (!pipeline->UpdateFit())
  {
    std::fprintf(stderr, "mimesh_benchmark_local_fit: %s\n", pipeline->GetLastError().c_str());
    std::exit(1);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void SetLocal(vtkMIMeshFit* fit, double epsilon, vtkIdType budget)
{
  fit->SetLevel(0);
  fit->LocalFittingOn();
  fit->SetEpsilon(epsilon);
  fit->SetMaximumLevel(8);
  fit->SetMaximumNumberOfFaces(budget);
}

void SetUniform(vtkMIMeshFit* fit, int level)
{
  fit->LocalFittingOff();
  fit->SetMaximumNumberOfFaces(0);
  fit->SetLevel(level);
}

struct Times
{
  double Local, Uniform, Ratio; // medians: local fit, the nearest level, local / interpolated
};

// Rounds of (local fit, uniform fit to `below`, uniform fit to `below` + 1); see the file doc.
Times Time(vtkMIMeshPipeline* pipeline, double epsilon, vtkIdType budget, vtkIdType faces,
  vtkIdType baseFaces, int below, int nearest, int runs)
{
  vtkMIMeshFit* fit = pipeline->GetFit();
  std::vector<double> local, uniform, ratio;
  const double lowFaces = static_cast<double>(baseFaces << (2 * below));
  const double t = (static_cast<double>(faces) - lowFaces) / (3.0 * lowFaces);
  for (int r = 0; r < runs; ++r)
  {
    SetLocal(fit, epsilon, budget);
    local.push_back(Fit(pipeline));
    SetUniform(fit, below);
    const double low = Fit(pipeline);
    SetUniform(fit, below + 1);
    const double high = Fit(pipeline);
    uniform.push_back(nearest == below ? low : high);
    ratio.push_back(local.back() / (low + t * (high - low)));
  }
  return { Median(local), Median(uniform), Median(ratio) };
}
}

int main(int argc, char** argv)
{
  const std::string base =
    argc > 1 && argv[1][0] ? argv[1] : std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json";
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  std::vector<double> epsilons;
  for (int i = 3; i < argc; ++i)
  {
    epsilons.push_back(std::atof(argv[i]));
  }
  if (epsilons.empty())
  {
    epsilons = { 0.01, 0.003, 0.002, 0.001 };
  }
  const char* angle = std::getenv("MIMESH_BENCH_CLOSURE_ANGLE");
  vtkSMPTools::Initialize(1);
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(base);
  if (!pipeline->Update())
  {
    std::fprintf(stderr, "mimesh_benchmark_local_fit: %s\n", pipeline->GetLastError().c_str());
    return 1;
  }
  const int K = pipeline->GetNumberOfInputs();
  vtkMIMeshFit* fit = pipeline->GetFit();
  vtkMIMeshExtractLevel* extract = pipeline->GetExtract();
  fit->SetMinimumClosureAngle(angle ? std::atof(angle) : 0.0);
  const char* twoSided = std::getenv("MIMESH_BENCH_TWO_SIDED");
  fit->SetTwoSidedError(twoSided && std::atoi(twoSided) != 0);
  std::printf("local fitting of %s, one thread, median of %d runs, minimum closure angle %g "
              "degrees, %s error; distances in %% of each input's bounding-box diagonal\n",
    base.c_str(), runs, fit->GetMinimumClosureAngle(),
    fit->GetTwoSidedError() ? "two-sided" : "eq. (3)'s one-sided");
  std::printf(
    "| epsilon | input | faces | closure faces | RMS %% | max %% | folded | uniform M^L: L, "
    "faces | RMS %% | max %% | folded | decimation: RMS %% | max %% | local fit s | "
    "uniform fit s | ratio |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  // The epsilons, then the face budgets of the comparison with decimation (1,600 and
  // 6,400 faces, epsilon 1e-12: refined until the budget), as rows "budget N".
  std::vector<std::pair<double, vtkIdType>> runsOf;
  for (double epsilon : epsilons)
  {
    runsOf.emplace_back(epsilon, 0);
  }
  runsOf.emplace_back(1e-12, 1600);
  runsOf.emplace_back(1e-12, 6400);
  for (const auto& [epsilon, budget] : runsOf)
  {
    SetLocal(fit, epsilon, budget);
    const std::string row =
      budget > 0 ? "budget " + std::to_string(budget) : std::to_string(epsilon).substr(0, 6);
    Fit(pipeline);
    // The leaves' faces and closure (one extract), and their error on every input.
    extract->LeavesOn();
    pipeline->UpdateExtract();
    const vtkIdType faces = extract->GetOutput()->GetNumberOfCells();
    const vtkIdType closure = extract->GetNumberOfClosureFaces();
    const vtkIdType baseFaces = fit->GetOutput()->GetNumberOfBaseFaces();
    const vtkSmartPointer<vtkTable> adaptive = Errors(pipeline, true, -1);
    // The uniform peer: the level whose face count is nearest (its fit timed too).
    int level = 0;
    for (int l = 1; l <= 8; ++l)
    {
      const double a = std::abs(std::log(static_cast<double>(baseFaces << (2 * l)) / faces));
      const double b = std::abs(std::log(static_cast<double>(baseFaces << (2 * level)) / faces));
      level = a < b ? l : level;
    }
    int below = 0;
    while (below < 7 && (baseFaces << (2 * (below + 1))) <= faces)
    {
      ++below;
    }
    const Times times = Time(pipeline, epsilon, budget, faces, baseFaces, below, level, runs);
    SetUniform(fit, level);
    Fit(pipeline);
    const vtkSmartPointer<vtkTable> peer = Errors(pipeline, false, level);
    using T = vtkMIMeshErrorTable;
    for (int k = 0; k < K; ++k)
    {
      // Decimation has no peer at the input's own face count or more (the table's 0 faces).
      char decimated[64] = "- | -";
      if (Number(adaptive, k, T::DecimatedFacesColumnName()) > 0)
      {
        std::snprintf(decimated, sizeof(decimated), "%.4f | %.4f",
          Number(adaptive, k, T::DecimatedRMSPercentColumnName()),
          Number(adaptive, k, T::DecimatedMaxPercentColumnName()));
      }
      std::printf("| %s | %d | %lld | %lld | %.4f | %.4f | %.0f | %d, %.0f | %.4f | %.4f | %.0f | "
                  "%s | %.3f | %.3f | %.2f |\n",
        row.c_str(), k, static_cast<long long>(faces), static_cast<long long>(closure),
        Number(adaptive, k, T::RMSPercentColumnName()),
        Number(adaptive, k, T::MaxPercentColumnName()),
        Number(adaptive, k, T::FoldedFacesColumnName()), level,
        Number(peer, k, T::FacesColumnName()), Number(peer, k, T::RMSPercentColumnName()),
        Number(peer, k, T::MaxPercentColumnName()), Number(peer, k, T::FoldedFacesColumnName()),
        decimated, times.Local, times.Uniform, times.Ratio);
    }
  }
  return 0;
}
