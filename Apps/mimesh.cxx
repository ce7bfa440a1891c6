// mimesh: the command line of MIMesh for VTK. It parses, builds a pipeline from the
// modules, and reports; the algorithms live in Filters/, IO/ and Rendering/.
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseMeshWriter.h"
#include "vtkMIMeshBlend.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshHierarchyReader.h"
#include "vtkMIMeshHierarchyWriter.h"
#include "vtkMIMeshSurfaceDistance.h"
#include "vtkMIMeshUntangleBaseMesh.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshExactGeodesic.h"
#include "vtkMIMeshLandmarkReader.h"
#include "vtkMIMeshMessage.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshPolyDataWriter.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshPNGWriter.h"
#include "vtkMIMeshReader.h"

#include "vtkCallbackCommand.h"
#include "vtkFieldData.h"
#include "vtkImageAppend.h"
#include "vtkPolyData.h"
#include "vtkQuadricDecimation.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkDoubleArray.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkObjectFactory.h"

#if MIMESH_CLI_RENDERING
#include "vtkMIMeshChartImage.h"
#include "vtkMIMeshOffscreenRenderWindow.h"
#include "vtkMIMeshRenderImage.h"
#endif

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <regex>
#include <string>
#include <vector>

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace
{
// Prints VTK's messages as one plain line each ("mimesh: error: cow.off: ..."), without
// VTK's source-file prefix, and drops the pipeline's echo of a failure already reported.
class CommandLineOutputWindow : public vtkOutputWindow
{
public:
  static CommandLineOutputWindow* New();
  vtkTypeMacro(CommandLineOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override { Print("error", text); }
  void DisplayWarningText(const char* text) override { Print("warning", text); }
  void DisplayGenericWarningText(const char* text) override { Print("warning", text); }
  void DisplayText(const char* text) override { std::cerr << text; }
  void DisplayDebugText(const char*) override {}

private:
  static void Print(const char* kind, const char* text)
  {
    const std::string message = vtkMIMeshMessage::Text(text);
    if (message.find("returned failure for request") != std::string::npos)
    {
      return;
    }
    std::cerr << "mimesh: " << kind << ": " << message << "\n";
  }
};
vtkStandardNewMacro(CommandLineOutputWindow);

// One reader per file, each connected to `consumer`'s port 0; the readers live as long as
// the returned vector.
std::vector<vtkSmartPointer<vtkMIMeshReader>> ConnectReaders(
  vtkAlgorithm* consumer, const std::vector<std::string>& files)
{
  std::vector<vtkSmartPointer<vtkMIMeshReader>> readers;
  for (const auto& file : files)
  {
    auto reader = vtkSmartPointer<vtkMIMeshReader>::New();
    reader->SetFileName(file.c_str());
    consumer->AddInputConnection(reader->GetOutputPort());
    readers.push_back(reader);
  }
  return readers;
}

struct CheckOptions
{
  std::vector<std::string> meshes;
  bool json = false;
};

int RunCheck(const CheckOptions& options)
{
  int status = 0;
  nlohmann::json results = nlohmann::json::array();
  for (const auto& file : options.meshes)
  {
    vtkNew<vtkMIMeshReader> reader;
    reader->SetFileName(file.c_str());
    vtkNew<vtkMIMeshCheck> check;
    check->RequireMorphableOff(); // report every mesh; the exit status says which failed
    check->SetMeshName(file.c_str());
    check->SetInputConnection(reader->GetOutputPort());
    vtkNew<vtkCallbackCommand> quiet; // the report line below carries the warnings
    check->AddObserver(vtkCommand::WarningEvent, quiet);
    check->Update();
    nlohmann::json entry = { { "file", file } };
    if (!reader->GetLastError().empty())
    {
      status = 1;
      entry["ok"] = false;
      entry["error"] = reader->GetLastError();
    }
    else
    {
      const auto& r = check->GetResult();
      const bool ok = r.IsMorphable();
      status = ok ? status : 1;
      entry["ok"] = ok;
      entry["report"] = check->GetReport();
      entry["vertices"] = r.Points;
      entry["triangles"] = r.Faces;
      entry["non_triangles"] = r.NonTriangles;
      entry["boundary_edges"] = r.BoundaryEdges;
      entry["boundary_loops"] = r.BoundaryLoops;
      entry["non_manifold_edges"] = r.NonManifoldEdges;
      entry["non_manifold_vertices"] = r.NonManifoldVertices;
      entry["misoriented_edges"] = r.MisorientedEdges;
      entry["components"] = r.Components;
      entry["euler_characteristic"] = r.EulerCharacteristic;
      entry["genus"] = r.Genus;
      entry["degenerate_faces"] = r.DegenerateFaces;
      entry["duplicate_vertices"] = r.DuplicatePoints;
      entry["unused_vertices"] = r.UnusedPoints;
      if (!options.json)
      {
        std::cout << check->GetReport() << "\n";
      }
    }
    results.push_back(entry);
  }
  if (options.json)
  {
    std::cout << results.dump(2) << "\n";
  }
  return status;
}


// ---- The MIMesh: build, info, extract, error -------------------------------------------

// "0.2,0.3,0.5" -> weights; false (with a message) for anything that is not numbers.
bool ParseWeights(const std::string& text, std::vector<double>& weights, std::string& error)
{
  weights.clear();
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    char* end = nullptr;
    const double w = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(w))
    {
      error = "--weights '" + text + "': '" + item + "' is not a number";
      return false;
    }
    weights.push_back(w);
  }
  if (weights.empty())
  {
    error = "--weights is empty";
    return false;
  }
  return true;
}

// A chain from a .mimesh file: reader -> extract (level, target, alignment) -> blend.
struct Morph
{
  vtkSmartPointer<vtkMIMeshHierarchyReader> Reader = vtkSmartPointer<vtkMIMeshHierarchyReader>::New();
  vtkSmartPointer<vtkMIMeshExtractLevel> Extract = vtkSmartPointer<vtkMIMeshExtractLevel>::New();
  vtkSmartPointer<vtkMIMeshBlend> Blend = vtkSmartPointer<vtkMIMeshBlend>::New();
  bool Blended = false;

  Morph(const std::string& file, int level, int target, const std::vector<double>& weights, int alignment)
  {
    this->Reader->SetFileName(file.c_str());
    this->Extract->SetInputConnection(this->Reader->GetOutputPort());
    this->Extract->SetLevel(level);
    this->Extract->SetTarget(target);
    this->Extract->SetAlignment(alignment);
    this->Blend->SetInputConnection(this->Extract->GetOutputPort());
    this->Blended = !weights.empty();
    if (this->Blended)
    {
      this->Blend->SetWeights(static_cast<int>(weights.size()), weights.data());
    }
  }
  vtkAlgorithmOutput* GetOutputPort()
  {
    return this->Blended ? this->Blend->GetOutputPort() : this->Extract->GetOutputPort();
  }
  vtkAlgorithm* Last() { return this->Blended ? static_cast<vtkAlgorithm*>(this->Blend) : this->Extract; }
};

int AlignmentFromName(const std::string& name)
{
  return name == "rigid" ? vtkMIMeshExtractLevel::ALIGN_RIGID
    : name == "similarity" ? vtkMIMeshExtractLevel::ALIGN_SIMILARITY
                           : vtkMIMeshExtractLevel::ALIGN_NONE;
}


struct RenderOptions
{
  std::vector<std::string> meshes;
  std::string output;
  std::string size = "800x600";
  double azimuth = 30.0;
  double elevation = 15.0;
  int level = -1;           // for .mimesh files
  int target = 0;           // for .mimesh files
  std::string weights;      // for .mimesh files: "w1,...,wK", several separated by ';'
  std::string align = "similarity";
  bool json = false;
};

#if MIMESH_CLI_RENDERING
int RunRender(const RenderOptions& options)
{
  std::smatch m;
  static const std::regex sizePattern("([0-9]{1,4})x([0-9]{1,4})");
  if (!std::regex_match(options.size, m, sizePattern) || std::stoi(m[1]) < 1 ||
    std::stoi(m[2]) < 1 || std::stoi(m[1]) > 8192 || std::stoi(m[2]) > 8192)
  {
    std::cerr << "mimesh: error: --size '" << options.size
              << "' must be WIDTHxHEIGHT, each 1 to 8192, for example 800x600\n";
    return 2;
  }
  // One picture per weight vector, side by side; a .mimesh file is drawn at --level, as
  // --target or blended with the vector's weights.
  std::vector<std::vector<double>> vectors;
  std::stringstream list(options.weights);
  for (std::string item; std::getline(list, item, ';');)
  {
    std::string error;
    vectors.emplace_back();
    if (!ParseWeights(item, vectors.back(), error))
    {
      std::cerr << "mimesh: error: " << error << "\n";
      return 2;
    }
  }
  if (vectors.empty())
  {
    vectors.emplace_back(); // no weights: one picture
  }
  const bool anyMIMesh = std::any_of(options.meshes.begin(), options.meshes.end(),
    [](const std::string& f) { return std::filesystem::path(f).extension() == ".mimesh"; });
  if (anyMIMesh && options.level < 0)
  {
    std::cerr << "mimesh: error: a .mimesh file is drawn at a level: give --level\n";
    return 2;
  }
  std::vector<vtkSmartPointer<vtkMIMeshRenderImage>> renders;
  std::vector<std::unique_ptr<Morph>> morphs;
  std::vector<vtkSmartPointer<vtkMIMeshReader>> readers;
  vtkNew<vtkImageAppend> strip;
  strip->SetAppendAxis(0);
  for (const auto& weights : vectors)
  {
    auto render = vtkSmartPointer<vtkMIMeshRenderImage>::New();
    for (const auto& file : options.meshes)
    {
      if (std::filesystem::path(file).extension() == ".mimesh")
      {
        morphs.push_back(std::make_unique<Morph>(file, options.level, options.target, weights,
          weights.empty() ? vtkMIMeshExtractLevel::ALIGN_NONE : AlignmentFromName(options.align)));
        render->AddInputConnection(morphs.back()->GetOutputPort());
      }
      else
      {
        auto more = ConnectReaders(render, { file });
        readers.insert(readers.end(), more.begin(), more.end());
      }
    }
    render->SetWidth(std::stoi(m[1]));
    render->SetHeight(std::stoi(m[2]));
    render->SetAzimuth(options.azimuth);
    render->SetElevation(options.elevation);
    strip->AddInputConnection(render->GetOutputPort());
    renders.push_back(render);
  }
  vtkMIMeshRenderImage* render = renders.front();
  vtkNew<vtkMIMeshPNGWriter> writer;
  writer->SetInputConnection(renders.size() == 1 ? render->GetOutputPort() : strip->GetOutputPort());
  writer->SetFileName(options.output.c_str());
  if (!writer->Write())
  {
    return 1; // the failing stage has printed its one error
  }
  if (options.json)
  {
    std::cout << nlohmann::json{ { "file", options.output },
                   { "width", render->GetWidth() * static_cast<int>(renders.size()) },
                   { "height", render->GetHeight() }, { "pictures", renders.size() },
                   { "renderer", render->GetRenderWindow()->GetRendererString() } }
                   .dump(2)
              << "\n";
  }
  else
  {
    std::cout << "wrote " << options.output << " (" << render->GetWidth() * static_cast<int>(renders.size()) << "x"
              << render->GetHeight() << ", " << render->GetRenderWindow()->GetRendererString()
              << ")\n";
  }
  return 0;
}
#endif

struct BaseOptions
{
  std::vector<std::string> meshes;
  std::string output;
  int vertices = 40;
  std::vector<std::string> rotations;
  std::string landmarks;
  bool keepConnectivity = false;
  bool json = false;
};

// Curve length / exact geodesic (CGAL) for every base edge of input k without mid-points.
nlohmann::json GeodesicStatistics(vtkMIMeshPipeline* pipeline, int k)
{
  vtkNew<vtkMIMeshExactGeodesic> exact;
  exact->SetMesh(pipeline->GetInputReader(k)->GetOutput());
  std::vector<double> ratios;
  size_t skipped = 0;
  for (double r : exact->CurveRatios(pipeline->GetBaseReader()->GetOutput(), k, pipeline->GetPartition(k)))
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
    { "over_1_percent", std::count_if(ratios.begin(), ratios.end(), [](double r) { return r > 1.01; }) } };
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
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    const auto start = std::chrono::steady_clock::now();
    const bool ok = pipeline->UpdateInput(k);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    vtkMIMeshPatchPartition* p = pipeline->GetPartition(k);
    vtkMIMeshParameterize* param = pipeline->GetParameterization(k);
    const std::string file = pipeline->GetInputReader(k)->GetFileName();
    nlohmann::json entry = { { "input", k }, { "file", file }, { "ok", ok } };
    if (!ok)
    {
      status = 1;
      entry["error"] = pipeline->GetLastError();
    }
    else
    {
      entry["patches"] = p->GetNumberOfPatches();
      entry["curves"] = p->GetNumberOfCurves();
      entry["repairs"] = p->GetNumberOfRepairs();
      entry["heuristic_weights"] = { p->GetCoarseHeuristicWeight(), p->GetRefinedHeuristicWeight() };
      entry["repair_report"] = p->GetRepairReport();
      entry["cut_mesh_vertices"] = p->GetOutput()->GetNumberOfPoints();
      entry["cut_mesh_triangles"] = p->GetOutput()->GetNumberOfPolys();
      if (checkGeodesic)
      {
        const auto start = std::chrono::steady_clock::now();
        entry["curve_length_over_exact_geodesic"] = GeodesicStatistics(pipeline, k);
        entry["seconds_exact_geodesic"] =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
        std::cout << file << ": " << p->GetNumberOfPatches() << " patches, " << p->GetNumberOfCurves()
                  << " curves, " << p->GetNumberOfRepairs() << " repairs, "
                  << param->GetNumberOfFlippedTriangles() << " flipped parameter triangles"
                  << (param->GetIsBijective() ? "" : " (not bijective)") << "; trace "
                  << 1000.0 * p->GetTraceTime() << " ms, cut and gather " << 1000.0 * p->GetCutTime()
                  << " ms, parameterize " << 1000.0 * param->GetSolveTime() << " ms\n";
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
            line << std::fixed << std::setprecision(4) << "  curve length / exact geodesic over " << g["curves"]
                 << " curves: min " << g["min"].get<double>() << ", median " << g["median"].get<double>()
                 << ", 90th percentile " << g["p90"].get<double>() << ", max " << g["max"].get<double>() << "; "
                 << g["over_1_percent"] << " over 1% (CGAL, " << std::setprecision(1)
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
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  propose->SetTargetVertices(options.vertices);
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
  static const std::regex rotation("([0-9]+):(-?[0-9.]+):(-?[0-9.]+):(-?[0-9.]+)");
  for (const auto& r : options.rotations)
  {
    std::smatch m;
    if (!std::regex_match(r, m, rotation))
    {
      std::cerr << "mimesh: error: --rotate '" << r << "' must be INPUT:X:Y:Z (degrees), for example 1:0:180:0\n";
      return 2;
    }
    propose->SetRotation(std::stoi(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4]));
  }
  // Then flip base edges whose curves would detour on some input (unless told not to).
  vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
  untangle->SetBaseConnection(propose->GetOutputPort());
  for (const auto& reader : readers)
  {
    untangle->AddMeshConnection(reader->GetOutputPort());
  }
  vtkAlgorithm* last = options.keepConnectivity ? static_cast<vtkAlgorithm*>(propose) : untangle;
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
    out["untangle"] = { { "detours_before", untangle->GetNumberOfDetoursBefore() },
      { "flips", untangle->GetFlips() }, { "detours_after", untangle->GetDetours() } };
  }
  if (!options.json)
  {
    auto* written = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));
    std::cout << "wrote " << options.output << " (" << written->GetNumberOfPoints() << " base vertices, "
              << written->GetNumberOfPolys() << " triangles)\n";
    if (!options.keepConnectivity)
    {
      std::cout << untangle->GetNumberOfDetoursBefore() << " curves detoured; " << untangle->GetFlips().size()
                << " base edges flipped, " << untangle->GetDetours().size() << " curves still detour\n";
      for (const auto& line : untangle->GetFlips())
      {
        std::cout << "  " << line << "\n";
      }
      for (const auto& line : untangle->GetDetours())
      {
        std::cout << "  still: " << line << "\n";
      }
    }
    std::cout << "checking its partition of each input:\n";
  }
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(options.output);
  int status = 0;
  if (!pipeline->Update() && pipeline->GetNumberOfInputs() == 0)
  {
    return 1; // the base reader has printed its one error
  }
  status = ReportPartitions(pipeline, options.json, out);
  if (options.json)
  {
    std::cout << out.dump(2) << "\n";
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
  std::error_code ec;
  std::filesystem::create_directories(options.output, ec);
  if (ec)
  {
    std::cerr << "mimesh: error: " << options.output << ": cannot create the directory (" << ec.message() << ")\n";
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
  const int status = ReportPartitions(pipeline, options.json, out, options.output, options.checkGeodesic);
  if (options.json)
  {
    std::cout << out.dump(2) << "\n";
  }
  return status;
}
struct BuildOptions
{
  std::string base;
  std::string output;
  int level = 4;
  bool text = false;
  bool full = false;
  int threads = 0;
  PartitionSettings settings;
  bool json = false;
};

int RunBuild(const BuildOptions& options)
{
  if (options.threads > 0)
  {
    vtkSMPTools::Initialize(options.threads);
  }
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(options.base);
  pipeline->GetFit()->SetLevel(options.level);
  nlohmann::json out = { { "file", options.base }, { "level", options.level } };
  pipeline->Build();
  options.settings.ApplyTo(pipeline);
  if (pipeline->GetNumberOfInputs() == 0)
  {
    return 1; // the base reader has printed its one error
  }
  if (ReportPartitions(pipeline, options.json, out) != 0)
  {
    if (options.json)
    {
      std::cout << out.dump(2) << "\n";
    }
    return 1;
  }
  // Progress: a bar on a terminal, nothing between the plain lines otherwise.
  vtkNew<vtkCallbackCommand> progress;
  const bool terminal = !options.json && isatty(STDERR_FILENO);
  progress->SetCallback([](vtkObject*, unsigned long, void*, void* data) {
    const double p = *static_cast<double*>(data);
    const int filled = static_cast<int>(std::lround(30.0 * p));
    std::cerr << "\rfit [" << std::string(filled, '#') << std::string(30 - filled, ' ') << "] "
              << std::setw(3) << static_cast<int>(std::lround(100.0 * p)) << "%" << std::flush;
  });
  if (terminal)
  {
    pipeline->GetFit()->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  const auto fitStart = std::chrono::steady_clock::now();
  const bool fitted = pipeline->UpdateFit();
  const double fitSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - fitStart).count();
  if (terminal)
  {
    std::cerr << "\n";
  }
  if (!fitted)
  {
    return 1; // the fit has printed its one error
  }
  vtkMIMeshFit* fit = pipeline->GetFit();
  vtkNew<vtkMIMeshHierarchyWriter> writer;
  writer->SetInputConnection(fit->GetOutputPort());
  writer->SetFileName(options.output.c_str());
  writer->SetEncoding(options.text ? vtkMIMeshHierarchyWriter::TEXT : vtkMIMeshHierarchyWriter::BINARY);
  writer->SetDoublePrecision(options.full);
  const auto writeStart = std::chrono::steady_clock::now();
  if (!writer->Write())
  {
    return 1;
  }
  const double writeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - writeStart).count();
  auto* h = vtkMIMeshHierarchy::SafeDownCast(fit->GetOutputDataObject(0));
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json levels = nlohmann::json::array();
  for (int l = 1; l <= options.level; ++l)
  {
    levels.push_back(fit->GetLevelTime(l));
  }
  out["fit"] = { { "seconds", fitSeconds }, { "locators", fit->GetLocatorTime() }, { "levels", levels },
    { "vertices", h->GetNumberOfVertices() }, { "faces", h->GetNumberOfFaces() } };
  out["output"] = { { "file", options.output }, { "bytes", writer->GetNumberOfBytesWritten() },
    { "seconds", writeSeconds } };
  out["seconds_total"] = total;
  if (options.json)
  {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "fit to level " << options.level << ": " << 1000.0 * fitSeconds << " ms (locators "
            << 1000.0 * fit->GetLocatorTime() << " ms";
  for (int l = 1; l <= options.level; ++l)
  {
    std::cout << ", level " << l << " " << 1000.0 * fit->GetLevelTime(l) << " ms";
  }
  std::cout << "); " << h->GetNumberOfVertices() << " vertices, " << h->GetNumberOfFaces()
            << " faces in all levels\nwrote " << options.output << " (" << writer->GetNumberOfBytesWritten()
            << " bytes, " << 1000.0 * writeSeconds << " ms); total " << 1000.0 * total << " ms\n";
  return 0;
}

struct FileOptions
{
  std::string file;
  int level = -1;
  int target = 0;
  std::string weights;
  std::string align = "similarity";
  std::string output;
  bool json = false;
};

int RunInfo(const FileOptions& options)
{
  vtkNew<vtkMIMeshHierarchyReader> reader;
  reader->SetFileName(options.file.c_str());
  reader->CheckInputFilesOff(); // say which are missing instead of refusing
  reader->Update();
  if (!reader->GetLastError().empty())
  {
    return 1;
  }
  vtkMIMeshHierarchy* h = reader->GetOutput();
  nlohmann::json out = { { "file", options.file }, { "encoding", reader->GetEncoding() },
    { "bytes", reader->GetFileSize() }, { "inputs", nlohmann::json::array() },
    { "base", { { "vertices", h->GetNumberOfBaseVertices() }, { "faces", h->GetNumberOfBaseFaces() } } },
    { "complete_level", h->GetCompleteLevel() }, { "max_level", h->GetMaxLevel() },
    { "levels", nlohmann::json::array() } };
  auto* files = vtkStringArray::SafeDownCast(h->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
  for (vtkIdType k = 0; files && k < files->GetNumberOfValues(); ++k)
  {
    out["inputs"].push_back(
      { { "file", files->GetValue(k) }, { "exists", std::filesystem::exists(std::string(files->GetValue(k))) } });
  }
  for (int l = 0; l <= h->GetCompleteLevel(); ++l)
  {
    const std::vector<vtkIdType> faces = h->GetLevelFaces(l);
    std::vector<char> used(h->GetNumberOfVertices(), 0);
    vtkIdType vertices = 0;
    for (vtkIdType f : faces)
    {
      vtkIdType t[3];
      h->GetFaceVertices(f, t);
      for (vtkIdType v : t)
      {
        vertices += used[v] ? 0 : 1;
        used[v] = 1;
      }
    }
    out["levels"].push_back({ { "level", l }, { "faces", faces.size() }, { "vertices", vertices } });
  }
  if (options.json)
  {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << options.file << ": " << out["encoding"].get<std::string>() << ", " << reader->GetFileSize()
            << " bytes; base mesh " << h->GetNumberOfBaseVertices() << " vertices, " << h->GetNumberOfBaseFaces()
            << " faces; levels 0.." << h->GetCompleteLevel() << "\n";
  for (const auto& input : out["inputs"])
  {
    std::cout << "  input " << input["file"].get<std::string>() << (input["exists"].get<bool>() ? "" : " (missing)")
              << "\n";
  }
  for (const auto& level : out["levels"])
  {
    std::cout << "  M" << level["level"] << ": " << level["faces"] << " faces, " << level["vertices"]
              << " vertices\n";
  }
  return 0;
}

int RunExtract(const FileOptions& options)
{
  std::vector<double> weights;
  std::string error;
  if (!options.weights.empty() && !ParseWeights(options.weights, weights, error))
  {
    std::cerr << "mimesh: error: " << error << "\n";
    return 2;
  }
  Morph morph(options.file, options.level, options.target, weights,
    weights.empty() ? vtkMIMeshExtractLevel::ALIGN_NONE : AlignmentFromName(options.align));
  morph.Last()->Update();
  if (!morph.Reader->GetLastError().empty() || !morph.Extract->GetLastError().empty() ||
    (morph.Blended && !morph.Blend->GetLastError().empty()))
  {
    return 1; // the failing stage has printed its one error; nothing is written
  }
  vtkNew<vtkMIMeshPolyDataWriter> writer;
  writer->SetInputConnection(morph.GetOutputPort());
  writer->SetFileName(options.output.c_str());
  if (!writer->Write())
  {
    return 1; // the failing stage has printed its one error
  }
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(morph.Last()->GetOutputDataObject(0));
  nlohmann::json out = { { "file", options.output }, { "level", options.level },
    { "vertices", mesh->GetNumberOfPoints() }, { "faces", mesh->GetNumberOfPolys() } };
  if (weights.empty())
  {
    out["target"] = options.target;
  }
  else
  {
    out["weights"] = weights;
    out["alignment"] = options.align;
  }
  if (options.json)
  {
    std::cout << out.dump(2) << "\n";
  }
  else
  {
    std::cout << "wrote " << options.output << ": M" << options.level << ", " << mesh->GetNumberOfPolys()
              << " faces, " << mesh->GetNumberOfPoints() << " vertices\n";
  }
  return 0;
}

struct Measured
{
  vtkIdType Faces = 0;
  double RMS = 0.0, Max = 0.0;
  vtkIdType Folded = 0;
};

// A .mimesh file with a reader for each of its inputs and one distance filter per input,
// whose reference S^k stays connected, so that S^k's search tree is built once for every
// measurement against it.
struct OpenedMIMesh
{
  vtkNew<vtkMIMeshHierarchyReader> Reader;
  std::vector<vtkSmartPointer<vtkMIMeshReader>> Inputs;
  std::vector<vtkSmartPointer<vtkMIMeshSurfaceDistance>> Distances;
  std::vector<std::string> Names;

  // False when the file is refused (the reader has printed why).
  bool Open(const std::string& file)
  {
    this->Reader->SetFileName(file.c_str());
    this->Reader->Update();
    if (!this->Reader->GetLastError().empty())
    {
      return false;
    }
    auto* files = vtkStringArray::SafeDownCast(
      this->Reader->GetOutput()->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
    for (vtkIdType k = 0; k < files->GetNumberOfValues(); ++k)
    {
      auto input = vtkSmartPointer<vtkMIMeshReader>::New();
      input->SetFileName(files->GetValue(k).c_str());
      auto distance = vtkSmartPointer<vtkMIMeshSurfaceDistance>::New();
      distance->SetReferenceConnection(input->GetOutputPort());
      this->Inputs.push_back(input);
      this->Distances.push_back(distance);
      this->Names.push_back(std::filesystem::path(std::string(files->GetValue(k))).stem().string());
    }
    return true;
  }

  // Level `level` of input k measured against S^k (Metro-style), or, with `decimated`, a
  // quadric decimation of S^k to that level's face count. False when a stage failed (it has
  // printed its one error).
  bool Measure(int k, int level, bool decimated, Measured& m)
  {
    vtkMIMeshReader* input = this->Inputs[k];
    vtkNew<vtkMIMeshExtractLevel> extract;
    extract->SetInputConnection(this->Reader->GetOutputPort());
    extract->SetLevel(level);
    extract->SetTarget(k);
    extract->Update();
    input->Update();
    if (!extract->GetLastError().empty() || !input->GetLastError().empty())
    {
      return false;
    }
    const vtkIdType faces = vtkPolyData::SafeDownCast(extract->GetOutputDataObject(0))->GetNumberOfPolys();
    vtkNew<vtkQuadricDecimation> decimate;
    decimate->SetInputConnection(input->GetOutputPort());
    decimate->SetTargetReduction(1.0 - double(faces) / double(input->GetOutput()->GetNumberOfPolys()));
    vtkMIMeshSurfaceDistance* distance = this->Distances[k];
    distance->SetApproximationConnection(decimated ? decimate->GetOutputPort() : extract->GetOutputPort());
    distance->Update();
    if (!distance->GetLastError().empty())
    {
      return false;
    }
    m.Faces = decimated ? decimate->GetOutput()->GetNumberOfPolys() : faces;
    m.RMS = distance->GetRMSPercent();
    m.Max = distance->GetMaxPercent();
    m.Folded = distance->GetNumberOfFoldedFaces();
    return true;
  }
};

// The error table of one level (paper Table 1), with the quadric decimation as reference.
int RunError(const FileOptions& options)
{
  OpenedMIMesh mimesh;
  if (!mimesh.Open(options.file))
  {
    return 1;
  }
  const auto& inputs = mimesh.Inputs;
  const auto& names = mimesh.Names;
  nlohmann::json out = { { "file", options.file }, { "level", options.level },
    { "convention",
      "Metro-style: vertices, edges and faces of both surfaces sampled (at least 10 x max(face counts) "
      "samples per direction), exact closest points; RMS and max (Hausdorff) over both directions, in "
      "% of the input's bounding-box diagonal; folded faces: normal more than 90 degrees from the "
      "input's nearest triangle's at all three corners, or at the centroid and one corner" },
    { "inputs", nlohmann::json::array() } };
  std::vector<std::string> rows; // printed once every input is measured (or nothing, on an error)
  for (size_t k = 0; k < inputs.size(); ++k)
  {
    Measured m, d;
    if (!mimesh.Measure(static_cast<int>(k), options.level, false, m))
    {
      return 1;
    }
    nlohmann::json entry = { { "input", k }, { "file", inputs[k]->GetFileName() }, { "faces", m.Faces },
      { "rms_percent", m.RMS }, { "max_percent", m.Max }, { "folded_faces", m.Folded } };
    const bool reference = m.Faces < inputs[k]->GetOutput()->GetNumberOfPolys();
    if (reference)
    {
      if (!mimesh.Measure(static_cast<int>(k), options.level, true, d))
      {
        return 1;
      }
      entry["decimated"] = { { "faces", d.Faces }, { "rms_percent", d.RMS }, { "max_percent", d.Max } };
    }
    if (!options.json)
    {
      std::ostringstream line;
      line << std::fixed << std::setprecision(3) << "| " << names[k] << " | " << m.Faces << " | " << m.RMS << " | "
           << m.Max << " | " << m.Folded << " | ";
      if (reference)
      {
        line << d.Faces << " | " << d.RMS << " | " << d.Max << " |";
      }
      else
      {
        line << "- | - | - |";
      }
      rows.push_back(line.str());
    }
    out["inputs"].push_back(entry);
  }
  if (options.json)
  {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << out["convention"].get<std::string>() << "\n"
            << "| input | faces | RMS % | max % | folded faces | quadric decimation: faces | RMS % | max % |\n"
            << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : rows)
  {
    std::cout << row << "\n";
  }
  return 0;
}

#if MIMESH_CLI_RENDERING
// RMS error against face count for every level and input, and the quadric decimation of
// each input at the same counts, as a log-log chart.
int RunPlot(const FileOptions& options)
{
  OpenedMIMesh mimesh;
  if (!mimesh.Open(options.file))
  {
    return 1;
  }
  const auto& inputs = mimesh.Inputs;
  const auto& names = mimesh.Names;
  vtkNew<vtkMIMeshChartImage> chart;
  chart->SetXColumn("faces");
  chart->SetTitle("RMS error against face count (Metro-style, % of the bounding-box diagonal)");
  chart->SetXTitle("faces");
  chart->SetYTitle("RMS error (%)");
  chart->LogXOn();
  chart->LogYOn();
  chart->SetWidth(900);
  chart->SetHeight(600);
  nlohmann::json out = { { "file", options.output }, { "series", nlohmann::json::array() } };
  std::vector<vtkSmartPointer<vtkTable>> tables;
  const int levels = mimesh.Reader->GetOutput()->GetCompleteLevel();
  for (size_t k = 0; k < inputs.size(); ++k)
  {
    for (bool decimated : { false, true })
    {
      auto table = vtkSmartPointer<vtkTable>::New();
      vtkNew<vtkDoubleArray> faces, rms;
      faces->SetName("faces");
      rms->SetName((names[k] + (decimated ? ", quadric decimation" : ", MIMesh")).c_str());
      nlohmann::json series = { { "name", rms->GetName() }, { "faces", nlohmann::json::array() },
        { "rms_percent", nlohmann::json::array() } };
      for (int level = 0; level <= levels; ++level)
      {
        Measured m;
        if (!mimesh.Measure(static_cast<int>(k), level, decimated, m))
        {
          return 1;
        }
        if (decimated && m.Faces >= inputs[k]->GetOutput()->GetNumberOfPolys())
        {
          break; // as many faces as the input: nothing to decimate
        }
        faces->InsertNextValue(static_cast<double>(m.Faces));
        rms->InsertNextValue(m.RMS);
        series["faces"].push_back(m.Faces);
        series["rms_percent"].push_back(m.RMS);
      }
      table->AddColumn(faces);
      table->AddColumn(rms);
      out["series"].push_back(series);
      chart->AddInputData(table);
      tables.push_back(table);
    }
  }
  vtkNew<vtkMIMeshPNGWriter> writer;
  writer->SetInputConnection(chart->GetOutputPort());
  writer->SetFileName(options.output.c_str());
  if (!writer->Write())
  {
    return 1;
  }
  if (options.json)
  {
    std::cout << out.dump(2) << "\n";
  }
  else
  {
    std::cout << "wrote " << options.output << " (RMS error against face count, " << out["series"].size()
              << " series)\n";
  }
  return 0;
}
#else
// `render` and `plot` run in mimesh_render, the same command line linked with the offscreen
// rendering (OSMesa, whose LLVM alone takes about 0.1 s to load): the other subcommands
// start without it.
int RunInRenderingBinary(char** argv)
{
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string binary = (ec ? std::filesystem::path(argv[0]) : self).parent_path() / "mimesh_render";
  execv(binary.c_str(), argv);
  std::cerr << "mimesh: error: " << argv[1] << " runs " << binary << ", which could not be started ("
            << std::strerror(errno) << ")\n";
  return 1;
}
#endif
} // namespace

int main(int argc, char** argv)
{
  vtkNew<CommandLineOutputWindow> output;
  vtkOutputWindow::SetInstance(output);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // messages come through `output`

  CLI::App app{ "mimesh: multiresolution interpolation meshes for 3D morphing (VTK)" };
  app.require_subcommand(1);
  app.set_version_flag("--version", "mimesh 0.1.0");

  CheckOptions check;
  auto* checkCommand = app.add_subcommand("check",
    "Check meshes: one line each; exit status 1 if any is not a closed, manifold, connected, "
    "genus-0 triangle mesh");
  checkCommand->add_option("meshes", check.meshes, "Mesh files (.off .obj .ply .stl .vtp)")
    ->required();
  checkCommand->add_flag("--json", check.json, "Machine-readable output");

  RenderOptions render;
  auto* renderCommand = app.add_subcommand("render",
    "Render meshes offscreen to a PNG (several: drawn together, e.g. a cut mesh and its curves)");
  renderCommand->add_option("meshes", render.meshes, "Mesh files")->required();
  renderCommand->add_option("-o,--output", render.output, "PNG file to write")->required();
  renderCommand->add_option("--size", render.size, "Image size WIDTHxHEIGHT")
    ->capture_default_str();
  renderCommand->add_option("--azimuth", render.azimuth, "View azimuth in degrees")
    ->capture_default_str();
  renderCommand->add_option("--elevation", render.elevation, "View elevation in degrees")
    ->capture_default_str();
  renderCommand->add_option("--level", render.level, "For a .mimesh file: the level to draw");
  renderCommand->add_option("--target", render.target, "For a .mimesh file: the input whose shape is drawn")
    ->capture_default_str();
  renderCommand->add_option("--weights", render.weights,
    "For a .mimesh file: blend weights w1,...,wK (>= 0, sum 1); several vectors separated by ';' make "
    "a strip of pictures");
  renderCommand->add_option("--align", render.align, "With --weights: none, rigid or similarity (onto --target)")
    ->check(CLI::IsMember({ "none", "rigid", "similarity" }))
    ->capture_default_str();
  renderCommand->add_flag("--json", render.json, "Machine-readable output");

  BuildOptions build;
  // The options of build and partition that PartitionSettings applies, with the partition
  // filter's default weights in the help.
  vtkNew<vtkMIMeshPatchPartition> partitionDefaults;
  auto addPartitionSettings = [&partitionDefaults](CLI::App* command, PartitionSettings& settings) {
    command->add_option("--stretch-iterations", settings.stretchIterations,
      "Rounds of stretch reduction after eq. (1) (vtkMIMeshParameterize; 0: eq. (1) alone)")
      ->capture_default_str();
    std::ostringstream help;
    help << "A* heuristic weights of the coarse and the refined search (vtkMIMeshPatchPartition; "
         << "each path at most w times its graph's shortest, then shortened exactly; 1,1: plain "
         << "A*; default " << partitionDefaults->GetCoarseHeuristicWeight() << ","
         << partitionDefaults->GetRefinedHeuristicWeight() << ")";
    command->add_option("--heuristic-weights", settings.heuristicWeights, help.str())
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::Range(1.0, 2.0));
  };

  auto* buildCommand = app.add_subcommand("build",
    "Partition, parameterize and fit every input of a base-mesh file to a level; write the MIMesh (.mimesh)");
  buildCommand->add_option("base", build.base, "Base-mesh file (.json)")->required();
  buildCommand->add_option("--level", build.level, "Subdivision level n (0-8)")
    ->check(CLI::Range(0, 8))
    ->capture_default_str();
  buildCommand->add_option("-o,--output", build.output, ".mimesh file to write")->required();
  buildCommand->add_flag("--text", build.text, "Write the readable text form (default: compact binary)");
  buildCommand->add_flag("--double", build.full, "Positions in double precision (default: float)");
  addPartitionSettings(buildCommand, build.settings);
  buildCommand->add_option("--threads", build.threads, "Threads for the parallel stages (default: all)")
    ->check(CLI::Range(1, 1024));
  buildCommand->add_flag("--json", build.json, "Machine-readable output");

  FileOptions info;
  auto* infoCommand = app.add_subcommand("info", "Levels, face and vertex counts per level, inputs and bytes of a .mimesh file");
  infoCommand->add_option("file", info.file, ".mimesh file")->required();
  infoCommand->add_flag("--json", info.json, "Machine-readable output");

  FileOptions extract;
  auto* extractCommand = app.add_subcommand("extract",
    "Write one level of a .mimesh file as a mesh: one input's shape (--target) or a blend (--weights)");
  extractCommand->add_option("file", extract.file, ".mimesh file")->required();
  extractCommand->add_option("--level", extract.level, "Level")->required();
  auto* targetOption = extractCommand->add_option("--target", extract.target, "Input whose shape is written");
  extractCommand->add_option("--weights", extract.weights, "Blend weights w1,...,wK (>= 0, sum 1)")
    ->excludes(targetOption);
  extractCommand->add_option("--align", extract.align, "With --weights: none, rigid or similarity (onto input 0)")
    ->check(CLI::IsMember({ "none", "rigid", "similarity" }))
    ->capture_default_str();
  extractCommand->add_option("-o,--output", extract.output, "Mesh to write (.obj .ply .stl .vtp .off)")->required();
  extractCommand->add_flag("--json", extract.json, "Machine-readable output");

  FileOptions error;
  auto* errorCommand = app.add_subcommand("error",
    "Metro-style error of one level against every input (RMS and max, % of the bounding-box diagonal), "
    "next to a quadric decimation with as many faces");
  errorCommand->add_option("file", error.file, ".mimesh file")->required();
  errorCommand->add_option("--level", error.level, "Level")->required();
  errorCommand->add_flag("--json", error.json, "Machine-readable output");

  BaseOptions base;
  auto* baseCommand = app.add_subcommand("base",
    "Propose a base interpolation mesh for K inputs (simplify the first, match the others by "
    "normalised position), write it, and check its partition of every input");
  baseCommand->add_option("meshes", base.meshes, "K >= 2 mesh files")->required()->expected(2, 1000);
  baseCommand->add_option("-o,--output", base.output, "Base-mesh file to write (.json)")->required();
  baseCommand->add_option("--vertices", base.vertices, "Base vertices wanted")->capture_default_str();
  baseCommand->add_option("--rotate", base.rotations,
    "INPUT:X:Y:Z, degrees about x, y, z applied to that input before matching (repeatable)");
  baseCommand->add_option("--landmarks", base.landmarks,
    "Landmark file (.json): the base vertices are exactly its landmarks, with their ids on every input "
    "(--vertices and --rotate are then not used)");
  baseCommand->add_flag("--keep-connectivity", base.keepConnectivity,
    "Do not flip base edges whose curves would detour around each other on some input");
  baseCommand->add_flag("--json", base.json, "Machine-readable output");

  PartitionOptions partition;
  auto* partitionCommand = app.add_subcommand("partition",
    "Cut every input of a base-mesh file into patches; write DIR/NAME.cut.vtp and NAME.curves.vtp");
  partitionCommand->add_option("base", partition.base, "Base-mesh file (.json)")->required();
  partitionCommand->add_option("-o,--output", partition.output, "Output directory")->required();
  addPartitionSettings(partitionCommand, partition.settings);
  partitionCommand->add_flag("--json", partition.json, "Machine-readable output");
  partitionCommand->add_flag("--check-geodesic", partition.checkGeodesic,
    "Compare each curve with the exact geodesic between its corners (CGAL; slow: about 0.1-1.5 s "
    "per base vertex)");

  FileOptions plot;
  auto* plotCommand = app.add_subcommand("plot",
    "Plot the RMS error of every level against its face count, per input, next to quadric decimation "
    "(log-log, offscreen, PNG)");
  plotCommand->add_option("file", plot.file, ".mimesh file")->required();
  plotCommand->add_option("-o,--output", plot.output, "PNG file to write")->required();
  plotCommand->add_flag("--json", plot.json, "Machine-readable output");

  CLI11_PARSE(app, argc, argv);
#if !MIMESH_CLI_RENDERING
  if (plotCommand->parsed() || renderCommand->parsed())
  {
    return RunInRenderingBinary(argv);
  }
#else
  if (plotCommand->parsed())
  {
    return RunPlot(plot);
  }
#endif
  if (checkCommand->parsed())
  {
    return RunCheck(check);
  }
  if (baseCommand->parsed())
  {
    return RunBase(base);
  }
  if (partitionCommand->parsed())
  {
    return RunPartition(partition);
  }
  if (buildCommand->parsed())
  {
    return RunBuild(build);
  }
  if (infoCommand->parsed())
  {
    return RunInfo(info);
  }
  if (extractCommand->parsed())
  {
    return RunExtract(extract);
  }
  if (errorCommand->parsed())
  {
    return RunError(error);
  }
#if MIMESH_CLI_RENDERING
  return RunRender(render);
#else
  return 1;
#endif
}
