// mimesh: the command line of MIMesh for VTK. It parses, builds a pipeline from the
// modules, and reports; the algorithms live in Filters/, IO/ and Rendering/.
#include "vtkMIMeshCheck.h"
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

#include <iostream>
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
    std::string message = text ? text : "";
    if (message.find("returned failure for request") != std::string::npos)
    {
      return;
    }
    // "ERROR: In file.cxx, line 12\nvtkClass (0x1234): message\n\n" -> "message"
    const auto objectEnd = message.find("): ");
    if (message.compare(0, 3, "ERR") == 0 || message.compare(0, 3, "War") == 0)
    {
      if (objectEnd != std::string::npos)
      {
        message = message.substr(objectEnd + 3);
      }
    }
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    {
      message.pop_back();
    }
    std::cerr << "mimesh: " << kind << ": " << message << "\n";
  }
};
vtkStandardNewMacro(CommandLineOutputWindow);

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
  std::string mesh;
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
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(options.mesh.c_str());
  vtkNew<vtkMIMeshRenderImage> render;
  render->SetInputConnection(reader->GetOutputPort());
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
  auto* renderCommand = app.add_subcommand("render", "Render a mesh offscreen to a PNG");
  renderCommand->add_option("mesh", render.mesh, "Mesh file")->required();
  renderCommand->add_option("-o,--output", render.output, "PNG file to write")->required();
  renderCommand->add_option("--size", render.size, "Image size WIDTHxHEIGHT")
    ->capture_default_str();
  renderCommand->add_option("--azimuth", render.azimuth, "View azimuth in degrees")
    ->capture_default_str();
  renderCommand->add_option("--elevation", render.elevation, "View elevation in degrees")
    ->capture_default_str();
  renderCommand->add_flag("--json", render.json, "Machine-readable output");

  CLI11_PARSE(app, argc, argv);
  if (checkCommand->parsed())
  {
    return RunCheck(check);
  }
  return RunRender(render);
}
