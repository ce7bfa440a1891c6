// mimesh base, partition and build: propose a base mesh, cut every input into patches, build
// the MIMesh; the last two through a vtkMIMeshPipeline built from the base-mesh file.
#include "mimeshCommandLine.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkExecutive.h"
#include "vtkMIMeshBaseMeshWriter.h"
#include "vtkMIMeshCheckLandmarks.h"
#include "vtkMIMeshCompleteBaseMesh.h"
#include "vtkMIMeshExactGeodesic.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshHierarchyWriter.h"
#include "vtkMIMeshLandmarkReader.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshPolyDataWriter.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMIMeshUntangleBaseMesh.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <regex>
#include <sstream>

namespace mimesh_cli
{
namespace
{
// The untangling's own cap of flips, the default of `base --max-flips`.
int DefaultMaximumFlips()
{
  vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
  return untangle->GetMaximumFlips();
}

struct BaseOptions
{
  std::vector<std::string> meshes;
  std::string output;
  int vertices = 0; // not given: 40, or the landmarks alone
  std::vector<std::string> rotations;
  std::string landmarks;
  bool keepConnectivity = false;
  int maxFlips = DefaultMaximumFlips();
  bool json = false;
};

// Curve length / exact geodesic (CGAL) for every base edge of input k without mid-points.
nlohmann::json GeodesicStatistics(vtkMIMeshPipeline* pipeline, int k)
{
  vtkNew<vtkMIMeshExactGeodesic> exact;
  exact->SetMesh(pipeline->GetInputReader(k)->GetOutput());
  std::vector<double> ratios;
  size_t skipped = 0;
  for (double r :
    exact->CurveRatios(pipeline->GetBaseReader()->GetOutput(), k, pipeline->GetPartition(k)))
  {
    if (std::isnan(r))
    {
      ++skipped; // an edge with mid-points
    }
    else
    {
      ratios.push_back(r);
    }
  }
  std::sort(ratios.begin(), ratios.end());
  if (ratios.empty())
  {
    return { { "curves", 0 } };
  }
  return { { "curves", ratios.size() }, { "skipped_with_mid_points", skipped },
    { "min", ratios.front() }, { "median", ratios[ratios.size() / 2] },
    { "p90", ratios[ratios.size() * 9 / 10] }, { "max", ratios.back() },
    { "over_1_percent",
      std::count_if(ratios.begin(), ratios.end(), [](double r) { return r > 1.01; }) } };
}

// What `partition` and `build` set on every input's partition and parameterization (after
// Build()): the rounds of stretch reduction, and the A* heuristic weights (coarse, refined;
// none given: the filter's defaults).
struct PartitionSettings
{
  int stretchIterations = 3;
  std::vector<double> heuristicWeights;

  void ApplyTo(vtkMIMeshPipeline* pipeline) const
  {
    for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
    {
      pipeline->GetParameterization(k)->SetStretchIterations(this->stretchIterations);
      if (this->heuristicWeights.size() == 2)
      {
        pipeline->GetPartition(k)->SetCoarseHeuristicWeight(this->heuristicWeights[0]);
        pipeline->GetPartition(k)->SetRefinedHeuristicWeight(this->heuristicWeights[1]);
      }
    }
  }
};

// Partitions every input of a base-mesh file; prints one line per input, or collects JSON.
int ReportPartitions(vtkMIMeshPipeline* pipeline, bool json, nlohmann::json& out,
  const std::string& directory = "", bool checkGeodesic = false)
{
  int status = 0;
  out["inputs"] = nlohmann::json::array();
  // Every input's branch, at once; then each one's report.
  const auto start = std::chrono::steady_clock::now();
  pipeline->Update();
  out["seconds_inputs"] = SecondsSince(start);
#ifdef __GLIBC__
  // What the branches freed on their worker threads stays in those threads' malloc arenas,
  // where the fit (on other threads) does not reuse it: return it to the system first (about
  // 45 MB less at the peak of a 1.5M-face build).
  malloc_trim(0);
#endif
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    const std::string error = pipeline->GetInputError(k);
    const bool ok = error.empty();
    const double seconds = pipeline->GetInputUpdateTime(k);
    vtkMIMeshPatchPartition* p = pipeline->GetPartition(k);
    vtkMIMeshParameterize* param = pipeline->GetParameterization(k);
    const std::string file = pipeline->GetInputReader(k)->GetFileName();
    nlohmann::json entry = { { "input", k }, { "file", file }, { "ok", ok } };
    if (!ok)
    {
      status = 1;
      entry["error"] = error;
    }
    else
    {
      entry["patches"] = p->GetNumberOfPatches();
      entry["curves"] = p->GetNumberOfCurves();
      entry["repairs"] = p->GetNumberOfRepairs();
      entry["heuristic_weights"] = { p->GetCoarseHeuristicWeight(),
        p->GetRefinedHeuristicWeight() };
      entry["repair_report"] = p->GetRepairReport();
      entry["cut_mesh_vertices"] = p->GetOutput()->GetNumberOfPoints();
      entry["cut_mesh_triangles"] = p->GetOutput()->GetNumberOfPolys();
      if (checkGeodesic)
      {
        const auto start = std::chrono::steady_clock::now();
        entry["curve_length_over_exact_geodesic"] = GeodesicStatistics(pipeline, k);
        entry["seconds_exact_geodesic"] = SecondsSince(start);
      }
      entry["flipped_parameter_triangles"] = param->GetNumberOfFlippedTriangles();
      entry["bijective"] = param->GetIsBijective();
      entry["stretch_iterations"] = param->GetNumberOfStretchIterations();
      entry["seconds"] = { { "trace", p->GetTraceTime() }, { "cut_and_gather", p->GetCutTime() },
        { "parameterize", param->GetSolveTime() }, { "total", seconds } };
      if (!directory.empty())
      {
        const std::string stem = std::filesystem::path(file).stem().string();
        const std::string cut = directory + "/" + stem + ".cut.vtp";
        const std::string curves = directory + "/" + stem + ".curves.vtp";
        for (const auto& [port, path] : { std::make_pair(0, cut), std::make_pair(1, curves) })
        {
          vtkNew<vtkMIMeshPolyDataWriter> writer;
          writer->SetInputConnection(port == 0 ? pipeline->GetOutputPort(k) : p->GetOutputPort(1));
          writer->SetFileName(path.c_str());
          if (!writer->Write())
          {
            return 1;
          }
        }
        entry["files"] = { cut, curves };
      }
    }
    if (!json)
    {
      if (ok)
      {
        std::cout << file << ": " << p->GetNumberOfPatches() << " patches, "
                  << p->GetNumberOfCurves() << " curves, " << p->GetNumberOfRepairs()
                  << " repairs, " << param->GetNumberOfFlippedTriangles()
                  << " flipped parameter triangles"
                  << (param->GetIsBijective() ? "" : " (not bijective)") << "; trace "
                  << 1000.0 * p->GetTraceTime() << " ms, cut and gather "
                  << 1000.0 * p->GetCutTime() << " ms, parameterize "
                  << 1000.0 * param->GetSolveTime() << " ms\n";
        if (!directory.empty()) // `partition` lists the repairs; `base` and `build` count them
        {
          std::istringstream lines(p->GetRepairReport());
          for (std::string line; std::getline(lines, line);)
          {
            std::cout << "  repaired: " << line << "\n";
          }
        }
        if (checkGeodesic)
        {
          const auto& g = entry["curve_length_over_exact_geodesic"];
          if (g["curves"].get<size_t>() > 0)
          {
            std::ostringstream line;
            line << std::fixed << std::setprecision(4) << "  curve length / exact geodesic over "
                 << g["curves"] << " curves: min " << g["min"].get<double>() << ", median "
                 << g["median"].get<double>() << ", 90th percentile " << g["p90"].get<double>()
                 << ", max " << g["max"].get<double>() << "; " << g["over_1_percent"]
                 << " over 1% (CGAL, " << std::setprecision(1)
                 << entry["seconds_exact_geodesic"].get<double>() << " s)\n";
            std::cout << line.str();
          }
        }
      }
      else
      {
        std::cout << file << ": " << pipeline->GetLastError() << "\n";
      }
    }
    out["inputs"].push_back(entry);
  }
  return status;
}

int RunBase(const BaseOptions& options)
{
  if (options.meshes.size() > 1000)
  {
    std::cerr << "mimesh: error: base takes at most 1000 mesh files, got " << options.meshes.size()
              << "\n";
    return 2;
  }
  std::vector<std::string> inputs = options.meshes;
  inputs.push_back(options.landmarks);
  if (OutputIsAnInput(options.output, inputs))
  {
    return 1;
  }
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  propose->SetTargetVertices(options.vertices > 0 ? options.vertices : 40);
  vtkNew<vtkMIMeshLandmarkReader> landmarks;
  if (!options.landmarks.empty())
  {
    landmarks->SetFileName(options.landmarks.c_str());
    if (!landmarks->Read())
    {
      return 1; // the reader has printed its one error
    }
    const std::string mismatch = landmarks->CheckInputs(options.meshes);
    if (!mismatch.empty())
    {
      std::cerr << "mimesh: error: " << mismatch << "\n";
      return 1;
    }
    propose->SetLandmarks(landmarks->GetIds(), landmarks->GetNames());
    propose->SetLandmarkSource(options.landmarks.c_str());
  }
  const auto readers = ConnectReaders(propose, options.meshes);
  static const std::regex rotation("([0-9]{1,6}):(-?[0-9]{1,6}(?:\\.[0-9]*)?):(-?[0-9]{1,6}(?:\\.["
                                   "0-9]*)?):(-?[0-9]{1,6}(?:\\.[0-9]*)?)");
  for (const auto& r : options.rotations)
  {
    std::smatch m;
    if (!std::regex_match(r, m, rotation))
    {
      std::cerr << "mimesh: error: --rotate '" << r
                << "' must be INPUT:X:Y:Z (degrees), for example 1:0:180:0\n";
      return 2;
    }
    propose->SetRotation(std::stoi(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4]));
  }
  // Then check the correspondences for sense (a mirrored input, a swapped pair, a landmark on
  // another limb) before anything is built from them, and flip base edges whose curves would
  // detour on some input (unless told not to). With landmarks and --vertices, the landmarks'
  // base mesh is completed (its map carries the added vertices to every input), and the
  // result checked and untangled again.
  const bool complete = !options.landmarks.empty() && options.vertices > 0;
  vtkNew<vtkMIMeshCheckLandmarks> check;
  check->SetBaseConnection(propose->GetOutputPort());
  check->SetSource(options.landmarks.empty() ? nullptr : options.landmarks.c_str());
  // The automatic proposal measures its own correspondence: matched by position, unlike
  // shapes get base vertices that do not correspond, which it refuses (vtkMIMeshCheckLandmarks,
  // step 4); hand-placed landmarks are only warned about.
  check->SetRefuseDistortion(options.landmarks.empty());
  vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
  untangle->SetBaseConnection(check->GetOutputPort());
  untangle->SetMaximumFlips(options.maxFlips);
  vtkAlgorithm* checked = options.keepConnectivity ? static_cast<vtkAlgorithm*>(check) : untangle;
  vtkNew<vtkMIMeshCompleteBaseMesh> completion;
  completion->SetBaseConnection(checked->GetOutputPort());
  completion->SetTargetVertices(std::max(4, options.vertices));
  vtkNew<vtkMIMeshCheckLandmarks> checkCompleted;
  checkCompleted->SetBaseConnection(completion->GetOutputPort());
  checkCompleted->SetSource(options.landmarks.c_str());
  checkCompleted->SetPlacedVertices(
    landmarks->GetIds() ? landmarks->GetIds()->GetNumberOfTuples() : 0);
  vtkNew<vtkMIMeshUntangleBaseMesh> untangleCompleted;
  untangleCompleted->SetBaseConnection(checkCompleted->GetOutputPort());
  untangleCompleted->SetMaximumFlips(options.maxFlips);
  // The flips change the base vertices' stars, which the swap test reads: what is written is
  // checked once more, so that it is a file the base-mesh reader takes.
  vtkNew<vtkMIMeshCheckLandmarks> checkUntangled;
  checkUntangled->SetSource(options.landmarks.empty() ? nullptr : options.landmarks.c_str());
  checkUntangled->SetPlacedVertices(complete ? checkCompleted->GetPlacedVertices() : -1);
  for (const auto& reader : readers)
  {
    check->AddMeshConnection(reader->GetOutputPort());
    untangle->AddMeshConnection(reader->GetOutputPort());
    completion->AddMeshConnection(reader->GetOutputPort());
    checkCompleted->AddMeshConnection(reader->GetOutputPort());
    untangleCompleted->AddMeshConnection(reader->GetOutputPort());
    checkUntangled->AddMeshConnection(reader->GetOutputPort());
  }
  // Each stage runs under its own progress bar (on a terminal), and is timed.
  const auto start = std::chrono::steady_clock::now();
  nlohmann::json seconds = nlohmann::json::object();
  std::vector<std::string> stages; // in the order they ran
  auto run = [&](const char* stage, vtkAlgorithm* algorithm)
  {
    stages.push_back(stage);
    const auto stageStart = std::chrono::steady_clock::now();
    ProgressBar bar(stage, !options.json);
    bar.Watch(algorithm);
    const bool ok = algorithm->GetExecutive()->Update() != 0;
    seconds[stage] = SecondsSince(stageStart);
    return ok;
  };
  if (!run("propose", propose) || !run("check", check) ||
      (!options.keepConnectivity && !run("untangle", untangle)))
  {
    return 1; // the failing stage has printed its one error
  }
  if (complete && (!run("complete", completion) || !run("check completed", checkCompleted) ||
                    (!options.keepConnectivity && !run("untangle completed", untangleCompleted))))
  {
    return 1;
  }
  // What the last untangling and check did is what is reported.
  vtkMIMeshUntangleBaseMesh* untangled = complete ? untangleCompleted.Get() : untangle.Get();
  vtkAlgorithm* last =
    complete
      ? (options.keepConnectivity ? static_cast<vtkAlgorithm*>(checkCompleted) : untangleCompleted)
      : checked;
  std::vector<std::string> warnings = check->GetWarnings();
  if (complete)
  {
    warnings.insert(
      warnings.end(), checkCompleted->GetWarnings().begin(), checkCompleted->GetWarnings().end());
  }
  if (!options.keepConnectivity)
  {
    // Its messages are printed here, without the ones the checks before it printed already.
    vtkMIMeshRefusal::Quiet(checkUntangled);
    checkUntangled->SetBaseConnection(last->GetOutputPort());
    if (!run("check untangled", checkUntangled))
    {
      std::cerr << "mimesh: error: after untangling, " << checkUntangled->GetLastError()
                << (options.landmarks.empty()
                       ? " (the automatic proposal matched them by position: give landmarks "
                         "instead, mimesh landmarks suggests the tips)"
                       : "")
                << "\n";
      return 1;
    }
    for (const auto& warning : checkUntangled->GetWarnings())
    {
      if (std::find(warnings.begin(), warnings.end(), warning) == warnings.end())
      {
        std::cerr << "mimesh: warning: " << warning << "\n";
        warnings.push_back(warning);
      }
    }
    last = checkUntangled;
  }
  vtkNew<vtkMIMeshBaseMeshWriter> writer;
  writer->SetInputConnection(last->GetOutputPort());
  writer->SetFileName(options.output.c_str());
  if (!writer->Write())
  {
    return 1;
  }
  nlohmann::json out = { { "file", options.output } };
  if (!options.keepConnectivity)
  {
    out["untangle"] = { { "detours_before", untangled->GetNumberOfDetoursBefore() },
      { "flips", untangled->GetFlips() }, { "detours_after", untangled->GetDetours() } };
  }
  if (!options.json)
  {
    auto* written = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));
    std::cout << "wrote " << options.output << " (" << written->GetNumberOfPoints()
              << " base vertices, " << written->GetNumberOfPolys() << " triangles)\n";
    if (!options.keepConnectivity)
    {
      std::cout << untangled->GetNumberOfDetoursBefore() << " curves detoured; "
                << untangled->GetFlips().size() << " base edges flipped, "
                << untangled->GetDetours().size() << " curves still detour\n";
      for (const auto& line : untangled->GetFlips())
      {
        std::cout << "  " << line << "\n";
      }
      for (const auto& line : untangled->GetDetours())
      {
        std::cout << "  still: " << line << "\n";
      }
    }
    std::cout << "checking its partition of each input:\n";
  }
  out["warnings"] = warnings;
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(options.output);
  pipeline->GetBaseReader()->CheckLandmarksOff(); // checked above, before it was written
  int status = 0;
  const auto partitionStart = std::chrono::steady_clock::now();
  if (!pipeline->Build())
  {
    return 1; // the base reader has printed its one error
  }
  status = ReportPartitions(pipeline, options.json, out); // updates every branch
  seconds["partition"] = SecondsSince(partitionStart);
  seconds["total"] = SecondsSince(start);
  out["seconds"] = seconds;
  if (options.json)
  {
    std::cout << JsonText(out) << "\n";
  }
  else
  {
    std::ostringstream line;
    line << std::fixed << std::setprecision(2) << "base:";
    for (const auto& stage : stages)
    {
      line << " " << stage << " " << seconds[stage].get<double>() << " s,";
    }
    line << " partition of every input " << seconds["partition"].get<double>() << " s; total "
         << seconds["total"].get<double>() << " s\n";
    std::cout << line.str();
  }
  return status;
}

struct PartitionOptions
{
  std::string base;
  std::string output;
  bool json = false;
  bool checkGeodesic = false;
  PartitionSettings settings;
};

int RunPartition(const PartitionOptions& options)
{
  if (!MakeDirectory(options.output))
  {
    return 1;
  }
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(options.base);
  nlohmann::json out = { { "file", options.base } };
  pipeline->Build();
  options.settings.ApplyTo(pipeline);
  if (pipeline->GetNumberOfInputs() == 0)
  {
    return 1; // the base reader has printed its one error
  }
  const int status =
    ReportPartitions(pipeline, options.json, out, options.output, options.checkGeodesic);
  if (options.json)
  {
    std::cout << JsonText(out) << "\n";
  }
  return status;
}

struct BuildOptions
{
  std::string base;
  std::string output;
  int level = 4;
  bool levelGiven = false;
  double epsilon = 0.0; // > 0: local fitting (vtkMIMeshFit::LocalFitting)
  bool local = false;
  bool epsilonGiven = false;
  int maxLevel = 8;
  long long maxFaces = 0;           // > 0: the local fitting's face budget
  double closureAngle = 0.0;        // vtkMIMeshFit::MinimumClosureAngle
  bool twoSided = false;            // vtkMIMeshFit::TwoSidedError
  bool correspondence = false;      // vtkMIMeshOptimizeCorrespondence after the fit
  std::string objective = "unfold"; // its objective
  bool text = false;
  bool full = false;
  int threads = 0;
  PartitionSettings settings;
  bool json = false;
};

// The local fitting's part of build's report (JSON): splits, and per input the E^k / B(S^k)
// distribution over the leaves and the splits it alone asked for.
nlohmann::json LocalFitReport(vtkMIMeshFit* fit, vtkMIMeshHierarchy* h)
{
  nlohmann::json local = { { "seconds", fit->GetLocalTime() },
    { "error_splits", fit->GetNumberOfErrorSplits() },
    { "closure_splits", fit->GetNumberOfClosureSplits() },
    { "angle_splits", fit->GetNumberOfAngleSplits() }, { "max_level", h->GetMaxLevel() },
    { "inputs", nlohmann::json::array() } };
  for (int k = 0; k < h->GetNumberOfInputs(); ++k)
  {
    local["inputs"].push_back({ { "leaf_error_median", fit->GetLeafInputErrorQuantile(k, 0.5) },
      { "leaf_error_p90", fit->GetLeafInputErrorQuantile(k, 0.9) },
      { "leaf_error_max", fit->GetLeafInputErrorQuantile(k, 1.0) },
      { "splits_asked_by_it_alone", fit->GetNumberOfSplitsAskedByInputAlone(k) } });
  }
  return local;
}

// The local fitting's part of build's line of text.
void PrintLocalFit(vtkMIMeshFit* fit, vtkMIMeshHierarchy* h)
{
  std::cout << ", local fitting (epsilon " << fit->GetEpsilon()
            << (fit->GetMaximumNumberOfFaces() > 0
                   ? ", budget " + std::to_string(fit->GetMaximumNumberOfFaces()) + " faces"
                   : "")
            << (fit->GetTwoSidedError() ? ", two-sided error" : "") << ") "
            << 1000.0 * fit->GetLocalTime() << " ms: " << fit->GetNumberOfErrorSplits()
            << " faces over epsilon split, " << fit->GetNumberOfClosureSplits() << " by the closure"
            << (fit->GetMinimumClosureAngle() > 0
                   ? " (" + std::to_string(fit->GetNumberOfAngleSplits()) +
                       " of them instead of a bisection with an angle under " +
                       std::to_string(fit->GetMinimumClosureAngle()) + " degrees)"
                   : std::string())
            << ", leaves to level " << h->GetMaxLevel();
}

// The local fitting's lines per input (of LocalFitReport's `local`).
void PrintLocalFitInputs(vtkMIMeshFit* fit, const nlohmann::json& local)
{
  for (size_t k = 0; k < local["inputs"].size(); ++k)
  {
    const auto& input = local["inputs"][k];
    std::cout << "  input " << k << ": leaves' E^k / diagonal median "
              << input["leaf_error_median"].get<double>() << ", 90% "
              << input["leaf_error_p90"].get<double>() << ", max "
              << input["leaf_error_max"].get<double>() << "; "
              << input["splits_asked_by_it_alone"].get<vtkIdType>() << " of the "
              << fit->GetNumberOfErrorSplits() << " splits asked by it alone\n";
  }
}

int RunBuild(const BuildOptions& options)
{
  if (options.twoSided && !options.local)
  {
    std::cerr << "mimesh: error: --two-sided is a setting of the local fitting: give --epsilon "
                 "or --max-faces too\n";
    return 1;
  }
  if (options.threads > 0)
  {
    vtkSMPTools::Initialize(options.threads);
  }
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(options.base);
  // With --epsilon the local fitting starts from --level, by default from M^0.
  const int level = options.local && !options.levelGiven ? 0 : options.level;
  pipeline->GetFit()->SetLevel(level);
  pipeline->GetFit()->SetLocalFitting(options.local);
  // A face budget alone refines until the budget (epsilon only stops it where every leaf is
  // within 1e-12 of its input points).
  pipeline->GetFit()->SetEpsilon(options.epsilonGiven ? options.epsilon : 1e-12);
  pipeline->GetFit()->SetMaximumLevel(options.maxLevel);
  pipeline->GetFit()->SetMaximumNumberOfFaces(options.maxFaces);
  pipeline->GetFit()->SetMinimumClosureAngle(options.closureAngle);
  pipeline->GetFit()->SetTwoSidedError(options.twoSided);
  pipeline->SetOptimizeCorrespondence(options.correspondence);
  pipeline->GetCorrespondence()->SetObjective(
    options.objective == "unfold"
      ? vtkMIMeshOptimizeCorrespondence::UNFOLD
      : (options.objective == "approximate" ? vtkMIMeshOptimizeCorrespondence::APPROXIMATE
                                            : vtkMIMeshOptimizeCorrespondence::AGREE));
  nlohmann::json out = { { "file", options.base }, { "level", level } };
  if (options.local)
  {
    out["epsilon"] = pipeline->GetFit()->GetEpsilon();
    out["max_level"] = options.maxLevel;
    out["closure_angle"] = options.closureAngle;
    out["two_sided"] = options.twoSided;
    if (options.maxFaces > 0)
    {
      out["max_faces"] = options.maxFaces;
    }
  }
  pipeline->Build();
  options.settings.ApplyTo(pipeline);
  if (pipeline->GetNumberOfInputs() == 0)
  {
    return 1; // the base reader has printed its one error
  }
  std::vector<std::string> inputs{ options.base };
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    if (const char* file = pipeline->GetInputReader(k)->GetFileName())
    {
      inputs.push_back(file);
    }
  }
  if (OutputIsAnInput(options.output, inputs))
  {
    return 1;
  }
  if (ReportPartitions(pipeline, options.json, out) != 0)
  {
    if (options.json)
    {
      std::cout << JsonText(out) << "\n";
    }
    return 1;
  }
  // Progress: a bar on a terminal, nothing between the plain lines otherwise.
  const auto fitStart = std::chrono::steady_clock::now();
  bool fitted = false;
  {
    ProgressBar bar("fit", !options.json);
    bar.Watch(pipeline->GetFit());
    fitted = pipeline->UpdateFit();
  }
  const double fitSeconds = SecondsSince(fitStart);
  if (!fitted)
  {
    return 1; // the fit has printed its one error
  }
  vtkMIMeshFit* fit = pipeline->GetFit();
  vtkNew<vtkMIMeshHierarchyWriter> writer;
  writer->SetInputConnection(pipeline->GetHierarchyPort());
  writer->SetFileName(options.output.c_str());
  writer->SetEncoding(
    options.text ? vtkMIMeshHierarchyWriter::TEXT : vtkMIMeshHierarchyWriter::BINARY);
  writer->SetDoublePrecision(options.full);
  const auto writeStart = std::chrono::steady_clock::now();
  if (!writer->Write())
  {
    return 1;
  }
  const double writeSeconds = SecondsSince(writeStart);
  auto* h = vtkMIMeshHierarchy::SafeDownCast(
    pipeline->GetHierarchyPort()->GetProducer()->GetOutputDataObject(0));
  const double total = SecondsSince(start);
  nlohmann::json levels = nlohmann::json::array();
  for (int l = 1; l <= level; ++l)
  {
    levels.push_back(fit->GetLevelTime(l));
  }
  out["fit"] = { { "seconds", fitSeconds }, { "locators", fit->GetLocatorTime() },
    { "levels", levels }, { "vertices", h->GetNumberOfVertices() },
    { "faces", h->GetNumberOfFaces() } };
  if (options.local)
  {
    out["fit"]["local"] = LocalFitReport(fit, h);
  }
  vtkMIMeshOptimizeCorrespondence* correspondence = pipeline->GetCorrespondence();
  if (options.correspondence)
  {
    out["correspondence"] = { { "seconds", correspondence->GetTime() },
      { "steps", correspondence->GetNumberOfSteps() } };
  }
  out["output"] = { { "file", options.output }, { "bytes", writer->GetNumberOfBytesWritten() },
    { "seconds", writeSeconds } };
  out["seconds_total"] = total;
  if (options.json)
  {
    std::cout << JsonText(out) << "\n";
    return 0;
  }
  std::cout << "fit to level " << level << ": " << 1000.0 * fitSeconds << " ms (locators "
            << 1000.0 * fit->GetLocatorTime() << " ms";
  for (int l = 1; l <= level; ++l)
  {
    std::cout << ", level " << l << " " << 1000.0 * fit->GetLevelTime(l) << " ms";
  }
  if (options.local)
  {
    PrintLocalFit(fit, h);
  }
  if (options.correspondence)
  {
    std::cout << ", correspondence " << 1000.0 * correspondence->GetTime() << " ms ("
              << correspondence->GetNumberOfSteps() << " steps)";
  }
  std::cout << "); " << h->GetNumberOfVertices() << " vertices, " << h->GetNumberOfFaces()
            << " faces in all levels\nwrote " << options.output << " ("
            << writer->GetNumberOfBytesWritten() << " bytes, " << 1000.0 * writeSeconds
            << " ms); total " << 1000.0 * total << " ms\n";
  if (options.local)
  {
    PrintLocalFitInputs(fit, out["fit"]["local"]);
  }
  return 0;
}

// The help of --heuristic-weights, with the partition filter's defaults (one filter asked,
// once, for both subcommands).
const std::string& HeuristicWeightsHelp()
{
  static const std::string help = []
  {
    vtkNew<vtkMIMeshPatchPartition> defaults;
    std::ostringstream text;
    text << "A* heuristic weights of the coarse and the refined search (vtkMIMeshPatchPartition; "
         << "each path at most w times its graph's shortest, then shortened exactly; 1,1: plain "
         << "A*; default " << defaults->GetCoarseHeuristicWeight() << ","
         << defaults->GetRefinedHeuristicWeight() << ")";
    return text.str();
  }();
  return help;
}

// The options of build and partition that PartitionSettings applies.
void AddPartitionSettings(CLI::App* command, PartitionSettings& settings)
{
  command
    ->add_option("--stretch-iterations", settings.stretchIterations,
      "Rounds of stretch reduction after eq. (1) (vtkMIMeshParameterize; 0: eq. (1) alone)")
    ->capture_default_str();
  command->add_option("--heuristic-weights", settings.heuristicWeights, HeuristicWeightsHelp())
    ->delimiter(',')
    ->expected(2)
    ->check(FiniteNumber() & CLI::Range(1.0, 2.0));
}
}

Subcommand AddBuild(CLI::App& app)
{
  return Declare<BuildOptions>(
    app, "build",
    "Partition, parameterize and fit every input of a base-mesh file to a level; write the "
    "MIMesh (.mimesh)",
    [](CLI::App* command, BuildOptions& options)
    {
      command->add_option("base", options.base, "Base-mesh file (.json)")->required();
      auto* level = command->add_option("--level", options.level, "Subdivision level n (0-8)")
                      ->check(CLI::Range(0, 8))
                      ->capture_default_str();
      level->each([&options](const std::string&) { options.levelGiven = true; });
      command
        ->add_option("--epsilon", options.epsilon,
          "Local fitting (paper section 3.3): from --level (default 0), split every face whose "
          "error E(f) of eq. (4) is over EPSILON (a fraction of each input's bounding-box "
          "diagonal, > 0), with the red-green closure")
        ->each(
          [&options](const std::string&)
          {
            options.local = true;
            options.epsilonGiven = true;
          });
      command
        ->add_option("--max-faces", options.maxFaces,
          "Local fitting to a face budget (beyond the paper): split the face with the largest "
          "E(f) first, with its closure, until the mesh has this many faces (a few more at the "
          "last split); with --epsilon, also stop where no face is over it")
        ->check(CLI::PositiveNumber)
        ->each([&options](const std::string&) { options.local = true; });
      command
        ->add_option("--closure-angle", options.closureAngle,
          "Local fitting: the closure splits a face 4-to-1 instead of bisecting it when a half "
          "would have an angle under this many degrees that the face has not (0: always "
          "bisect, the paper's closure)")
        ->check(CLI::Range(0.0, 30.0))
        ->capture_default_str();
      command->add_flag("--two-sided", options.twoSided,
        "Local fitting (beyond the paper): a face's error is also the distance from its edge "
        "midpoints and centroid to the input, so that faces bridging a gap of the surface "
        "(between a horn and an ear) are split too (default: eq. (3) alone, from the input's "
        "points to the face)");
      command
        ->add_option("--max-level", options.maxLevel,
          "With --epsilon: the deepest level the local fitting may split to (0-16, >= --level)")
        ->check(CLI::Range(0, 16))
        ->capture_default_str();
      command->add_flag("--correspondence", options.correspondence,
        "Beyond the paper: after the fit, move the vertices over each input, to unfold the "
        "folded faces, so that the maps between the inputs agree, or so that the mesh lies "
        "closer to each input "
        "(--correspondence-objective; vtkMIMeshOptimizeCorrespondence; default: off, the "
        "paper's method alone)");
      command
        ->add_option("--correspondence-objective", options.objective,
          "With --correspondence: agree (the maps between the inputs have the least distortion, "
          "vertices cross patch boundaries), approximate (each input's vertices move over it so "
          "that the mesh lies closer to it: a lower surface error, a more distorted map) or "
          "unfold (each input's folded faces only)")
        ->check(CLI::IsMember({ "agree", "approximate", "unfold" }))
        ->capture_default_str();
      command->add_option("-o,--output", options.output, ".mimesh file to write")->required();
      command->add_flag(
        "--text", options.text, "Write the readable text form (default: compact binary)");
      command->add_flag("--double", options.full, "Positions in double precision (default: float)");
      AddPartitionSettings(command, options.settings);
      command
        ->add_option("--threads", options.threads, "Threads for the parallel stages (default: all)")
        ->check(CLI::Range(1, 1024));
      AddJsonFlag(command, options.json);
    },
    RunBuild);
}

Subcommand AddBase(CLI::App& app)
{
  return Declare<BaseOptions>(
    app, "base",
    "Propose a base interpolation mesh for K >= 2 inputs (simplify the first, match the others "
    "by normalised position, or keep a landmark file's landmarks), check it for sense, untangle "
    "it, write it, and check its partition of every input",
    [](CLI::App* command, BaseOptions& options)
    {
      command
        ->add_option("meshes", options.meshes,
          "K >= 2 mesh files (at most 1000), in the order of the landmark file's inputs; the "
          "first is simplified into the base mesh")
        ->required()
        ->expected(2, CLI::detail::expected_max_vector_size);
      command->add_option("-o,--output", options.output, "Base-mesh file to write (.json)")
        ->required();
      command
        ->add_option("--vertices", options.vertices,
          "Base vertices wanted (4 or more; default 40). With --landmarks: the landmarks and "
          "more vertices, carried to every input through the landmarks' own base mesh "
          "(vtkMIMeshCompleteBaseMesh), up to this many; default: the landmarks alone")
        ->check(CLI::Range(4, 1000000));
      command->add_option("--rotate", options.rotations,
        "INPUT:X:Y:Z: before matching, turn input INPUT (0-based) by X degrees about the x "
        "axis, then Y about the y axis, then Z about the z axis (fixed axes, right-handed: "
        "counter-clockwise seen from the axis' positive end; repeatable)");
      command->add_option("--landmarks", options.landmarks,
        "Landmark file (.json): the base vertices are its landmarks, with their ids on every "
        "input, and with --vertices more (--rotate is then not used)");
      command->add_flag("--keep-connectivity", options.keepConnectivity,
        "Do not flip base edges whose curves would detour around each other on some input");
      command
        ->add_option("--max-flips", options.maxFlips,
          "The untangling's cap: at most this many base edges flipped "
          "(vtkMIMeshUntangleBaseMesh::MaximumFlips; each flip is tried by partitioning every "
          "input, so a larger cap can take much longer; 0: check the detours, flip none)")
        ->check(CLI::Range(0, 100000))
        ->capture_default_str();
      AddJsonFlag(command, options.json);
    },
    RunBase);
}

Subcommand AddPartition(CLI::App& app)
{
  return Declare<PartitionOptions>(
    app, "partition",
    "Cut every input of a base-mesh file into patches; write DIR/NAME.cut.vtp and "
    "NAME.curves.vtp",
    [](CLI::App* command, PartitionOptions& options)
    {
      command->add_option("base", options.base, "Base-mesh file (.json)")->required();
      command->add_option("-o,--output", options.output, "Output directory")->required();
      AddPartitionSettings(command, options.settings);
      AddJsonFlag(command, options.json);
      command->add_flag("--check-geodesic", options.checkGeodesic,
        "Compare each curve with the exact geodesic between its corners (CGAL; slow: about "
        "0.1-1.5 s per base vertex)");
    },
    RunPartition);
}
}
