// mimesh: the command line of MIMesh for VTK. It parses, builds a pipeline from the
// modules, and reports; the algorithms live in Filters/, IO/ and Rendering/.
#include "vtkMIMeshBaseMeshWriter.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshExactGeodesic.h"
#include "vtkMIMeshLandmarkReader.h"
#include "vtkMIMeshMessage.h"
#include "vtkMIMeshPartitionPipeline.h"
#include "vtkMIMeshPolyDataWriter.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshPNGWriter.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshRenderImage.h"
#include "vtkMIMeshOffscreenRenderWindow.h"

#include "vtkCallbackCommand.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkObjectFactory.h"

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

struct RenderOptions
{
  std::vector<std::string> meshes;
  std::string output;
  std::string size = "800x600";
  double azimuth = 30.0;
  double elevation = 15.0;
  bool json = false;
};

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
  vtkNew<vtkMIMeshRenderImage> render;
  const auto readers = ConnectReaders(render, options.meshes);
  render->SetWidth(std::stoi(m[1]));
  render->SetHeight(std::stoi(m[2]));
  render->SetAzimuth(options.azimuth);
  render->SetElevation(options.elevation);
  vtkNew<vtkMIMeshPNGWriter> writer;
  writer->SetInputConnection(render->GetOutputPort());
  writer->SetFileName(options.output.c_str());
  if (!writer->Write())
  {
    return 1; // the failing stage has printed its one error
  }
  if (options.json)
  {
    std::cout << nlohmann::json{ { "file", options.output }, { "width", render->GetWidth() },
                   { "height", render->GetHeight() },
                   { "renderer", render->GetRenderWindow()->GetRendererString() } }
                   .dump(2)
              << "\n";
  }
  else
  {
    std::cout << "wrote " << options.output << " (" << render->GetWidth() << "x"
              << render->GetHeight() << ", " << render->GetRenderWindow()->GetRendererString()
              << ")\n";
  }
  return 0;
}
struct BaseOptions
{
  std::vector<std::string> meshes;
  std::string output;
  int vertices = 40;
  std::vector<std::string> rotations;
  std::string landmarks;
  bool json = false;
};

// Curve length / exact geodesic (CGAL) for every base edge of input k without mid-points.
nlohmann::json GeodesicStatistics(vtkMIMeshPartitionPipeline* pipeline, int k)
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

// Partitions every input of a base-mesh file; prints one line per input, or collects JSON.
int ReportPartitions(vtkMIMeshPartitionPipeline* pipeline, bool json, nlohmann::json& out,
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
                  << " ms, parameterize " << 1000.0 * param->GetSolveTime() << " ms\n"
                  << p->GetRepairReport();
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
  vtkNew<vtkMIMeshBaseMeshWriter> writer;
  writer->SetInputConnection(propose->GetOutputPort());
  writer->SetFileName(options.output.c_str());
  if (!writer->Write())
  {
    return 1;
  }
  if (!options.json)
  {
    std::cout << "wrote " << options.output << " (" << propose->GetOutput()->GetNumberOfPoints()
              << " base vertices, " << propose->GetOutput()->GetNumberOfPolys()
              << " triangles); checking its partition of each input:\n";
  }
  vtkNew<vtkMIMeshPartitionPipeline> pipeline;
  pipeline->SetBaseFileName(options.output);
  nlohmann::json out = { { "file", options.output } };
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
  vtkNew<vtkMIMeshPartitionPipeline> pipeline;
  pipeline->SetBaseFileName(options.base);
  nlohmann::json out = { { "file", options.base } };
  pipeline->Update();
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
  renderCommand->add_flag("--json", render.json, "Machine-readable output");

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
  baseCommand->add_flag("--json", base.json, "Machine-readable output");

  PartitionOptions partition;
  auto* partitionCommand = app.add_subcommand("partition",
    "Cut every input of a base-mesh file into patches; write DIR/NAME.cut.vtp and NAME.curves.vtp");
  partitionCommand->add_option("base", partition.base, "Base-mesh file (.json)")->required();
  partitionCommand->add_option("-o,--output", partition.output, "Output directory")->required();
  partitionCommand->add_flag("--json", partition.json, "Machine-readable output");
  partitionCommand->add_flag("--check-geodesic", partition.checkGeodesic,
    "Compare each curve with the exact geodesic between its corners (CGAL; slow: about 0.1-1.5 s "
    "per base vertex)");

  CLI11_PARSE(app, argc, argv);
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
  return RunRender(render);
}
