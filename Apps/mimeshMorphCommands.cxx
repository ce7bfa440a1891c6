// mimesh paths and morph: the interpolation paths of a .mimesh file (paper section 4.2). paths
// writes the default (straight) path set of every leg 0 -> 1 -> ... -> K-1 to edit; morph
// writes the in-betweens of one leg along a path file's paths (vtkMIMeshPipeline's
// vtkMIMeshInterpolate) as OBJ frames or as a PNG strip.
#include "mimeshCommandLine.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshInBetweenQuality.h"
#include "vtkMIMeshPathReader.h"
#include "vtkMIMeshPathSet.h"
#include "vtkMIMeshPathWriter.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshPolyDataWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#if MIMESH_CLI_RENDERING
#include "vtkImageAppend.h"
#include "vtkMIMeshOffscreenRenderWindow.h"
#include "vtkMIMeshPNGWriter.h"
#include "vtkMIMeshRenderImage.h"
#endif

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace mimesh_cli
{
namespace
{
struct PathsOptions
{
  std::string file;
  std::string output;
  bool json = false;
};

int RunPaths(const PathsOptions& options)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetMIMeshFileName(options.file);
  if (!pipeline->UpdateFit())
  {
    return 1; // the reader has printed its one error
  }
  vtkMIMeshHierarchy* h = pipeline->GetMIMeshReader()->GetOutput();
  vtkNew<vtkMIMeshPathWriter> writer;
  writer->SetFileName(options.output.c_str());
  for (int k = 0; k + 1 < h->GetNumberOfInputs(); ++k)
  {
    vtkNew<vtkMIMeshPathSet> paths;
    paths->SetNumberOfBaseVertices(h->GetNumberOfBaseVertices());
    paths->SetFrom(k);
    paths->SetTo(k + 1);
    writer->AddPaths(paths);
  }
  if (!writer->Write())
  {
    return 1; // the writer has printed its one error
  }
  const int legs = h->GetNumberOfInputs() - 1;
  if (options.json)
  {
    std::cout << nlohmann::json{
      { "file", options.output }, { "legs", legs },
      { "base_vertices", h->GetNumberOfBaseVertices() }
    }.dump(2) << "\n";
  }
  else
  {
    std::cout << "wrote " << options.output << ": " << legs << (legs == 1 ? " leg" : " legs")
              << " (0 -> 1" << (legs > 1 ? " -> ..." : "") << "), straight paths for "
              << h->GetNumberOfBaseVertices() << " base vertices\n";
  }
  return 0;
}

struct MorphOptions
{
  std::string file;
  int from = 0;
  int to = 1;
  std::string paths;
  int frames = 5;
  std::string framesDir;
  std::string output;
  int level = -1;
  bool leaves = false; // --level leaves
  std::string align = "similarity";
  std::string size = "200x150";
  std::string details = "world";
  bool json = false;
};

#if MIMESH_CLI_RENDERING
// The strip of the frames, side by side, through the renderer, each with the edited paths
// drawn as lines (Fig. 10) when there are.
bool WriteStrip(const std::vector<vtkSmartPointer<vtkPolyData>>& frames, vtkPolyData* paths,
  const MorphOptions& options, int width, int height)
{
  vtkNew<vtkImageAppend> strip;
  strip->SetAppendAxis(0);
  std::vector<vtkSmartPointer<vtkMIMeshRenderImage>> renders;
  for (const auto& frame : frames)
  {
    auto render = vtkSmartPointer<vtkMIMeshRenderImage>::New();
    render->AddInputData(frame);
    if (paths->GetNumberOfLines() > 0)
    {
      render->AddInputData(paths);
    }
    render->SetWidth(width);
    render->SetHeight(height);
    strip->AddInputConnection(render->GetOutputPort());
    renders.push_back(render);
  }
  vtkNew<vtkMIMeshPNGWriter> writer;
  writer->SetInputConnection(strip->GetOutputPort());
  writer->SetFileName(options.output.c_str());
  return writer->Write() != 0;
}

// The frames' files: DIR/frame_000.obj, ...
std::string FrameName(const std::string& dir, int i)
{
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%03d.obj", i);
  return (std::filesystem::path(dir) / name).string();
}

int RunMorph(const MorphOptions& options)
{
  int width = 0, height = 0;
  if (!ParseImageSize(options.size, width, height))
  {
    std::cerr << "mimesh: error: --size '" << options.size
              << "' must be WIDTHxHEIGHT, each 1 to 8192, for example 200x150\n";
    return 2;
  }
  if (options.from == options.to)
  {
    std::cerr << "mimesh: error: --from and --to are both target " << options.from
              << ": a morph runs between two targets\n";
    return 2;
  }
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetMIMeshFileName(options.file);
  if (!pipeline->UpdateFit())
  {
    return 1; // the reader has printed its one error
  }
  vtkMIMeshHierarchy* h = pipeline->GetMIMeshReader()->GetOutput();
  vtkMIMeshExtractLevel* extract = pipeline->GetExtract();
  extract->SetLevel(std::max(options.level, 0));
  extract->SetLeaves(options.leaves);
  extract->SetTarget(options.from >= 0 && options.from < h->GetNumberOfInputs() ? options.from : 0);
  extract->SetAlignment(AlignmentFromName(options.align));
  vtkMIMeshInterpolate* interpolate = pipeline->GetInterpolate();
  const int keys[2] = { options.from, options.to };
  interpolate->SetKeys(2, keys);
  interpolate->SetDetailsFrame(options.details == "local" ? vtkMIMeshInterpolate::LOCAL_FRAMES
                                                          : vtkMIMeshInterpolate::WORLD_FRAMES);
  vtkNew<vtkMIMeshPathReader> reader;
  std::vector<vtkIdType> edited;
  if (!options.paths.empty())
  {
    reader->SetFileName(options.paths.c_str());
    reader->SetNumberOfBaseVertices(h->GetNumberOfBaseVertices());
    reader->SetNumberOfInputs(h->GetNumberOfInputs());
    if (!reader->Read())
    {
      return 1; // the reader has printed its one error
    }
    vtkMIMeshPathSet* paths = reader->FindPaths(options.from, options.to);
    if (!paths)
    {
      std::cerr << "mimesh: error: " << options.paths << " has no leg from target " << options.from
                << " to " << options.to << "\n";
      return 1;
    }
    interpolate->SetPaths(0, paths);
    edited = paths->GetEditedVertices();
  }
  std::vector<vtkSmartPointer<vtkPolyData>> frames;
  nlohmann::json out = { { "file", options.file }, { "from", options.from }, { "to", options.to },
    { "edited_paths", edited.size() }, { "frames", nlohmann::json::array() } };
  for (int i = 0; i < options.frames; ++i)
  {
    const double t = static_cast<double>(i) / (options.frames - 1);
    interpolate->SetTime(t);
    if (!pipeline->UpdateInterpolate())
    {
      return 1; // the failing stage has printed its one error
    }
    auto frame = vtkSmartPointer<vtkPolyData>::New();
    frame->DeepCopy(interpolate->GetOutput());
    frames.push_back(frame);
    // How the frame keeps its shape against the two targets (Position(from), Position(to)).
    vtkDataArray* a =
      frame->GetPointData()->GetArray(vtkMIMeshArrayNames::Position(options.from).c_str());
    vtkDataArray* b =
      frame->GetPointData()->GetArray(vtkMIMeshArrayNames::Position(options.to).c_str());
    nlohmann::json entry = {
      { "t", t }, { "volume_ratio", vtkMIMeshInBetweenQuality::VolumeRatio(frame, a, b) },
      { "edge_ratio_p05", vtkMIMeshInBetweenQuality::EdgeLengthRatioQuantile(frame, a, b, t, 0.05) }
    };
    if (!options.framesDir.empty())
    {
      std::filesystem::create_directories(options.framesDir);
      vtkNew<vtkMIMeshPolyDataWriter> writer;
      writer->SetInputData(frame);
      writer->SetFileName(FrameName(options.framesDir, i).c_str());
      if (!writer->Write())
      {
        return 1;
      }
      entry["file"] = FrameName(options.framesDir, i);
    }
    out["frames"].push_back(entry);
  }
  out["details"] = options.details;
  out["faces"] = frames.back()->GetNumberOfPolys();
  out["vertices"] = frames.back()->GetNumberOfPoints();
  vtkNew<vtkPolyData> lines; // the edited paths, the same at every t
  lines->DeepCopy(interpolate->GetOutput(1));
  if (!options.output.empty() && !WriteStrip(frames, lines, options, width, height))
  {
    return 1; // the failing stage has printed its one error
  }
  if (!options.output.empty())
  {
    out["strip"] = options.output;
  }
  if (options.json)
  {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "wrote " << options.frames << " frames of target " << options.from << " -> "
            << options.to << " (" << edited.size() << " edited paths, " << options.details
            << " details, " << frames.back()->GetNumberOfPolys() << " faces) to "
            << (options.output.empty() ? options.framesDir : options.output) << "\n";
  for (const auto& f : out["frames"])
  {
    std::cout << "  t = " << f["t"].get<double>() << ": volume / mean of the targets' "
              << f["volume_ratio"].get<double>() << ", 5th percentile of edge length ratio "
              << f["edge_ratio_p05"].get<double>() << "\n";
  }
  return 0;
}
#endif

void DeclareMorph(CLI::App* command, MorphOptions& options)
{
  command->add_option("file", options.file, ".mimesh file")->required();
  command->add_option("--from", options.from, "The target the morph starts at (input index)")
    ->capture_default_str();
  command->add_option("--to", options.to, "The target the morph ends at (input index)")
    ->capture_default_str();
  command->add_option("--paths", options.paths,
    "Path file (mimesh paths writes one to edit); default: straight paths");
  command->add_option("--frames", options.frames, "Number of frames, t = 0 .. 1 evenly")
    ->check(CLI::Range(2, 1000))
    ->capture_default_str();
  CLI::Option_group* where = command->add_option_group("output", "one of");
  where->add_option("--frames-dir", options.framesDir, "Write the frames as OBJ files here");
  where->add_option("-o,--output", options.output, "Write the frames as a PNG strip");
  where->require_option(1);
  AddLevelOption(command, options.level, options.leaves,
    "Level L (0: the base mesh), or 'leaves': the adaptive mesh of a local fit")
    ->required();
  command->add_option("--align", options.align, "none, rigid or similarity (onto --from)")
    ->check(CLI::IsMember({ "none", "rigid", "similarity" }))
    ->capture_default_str();
  command
    ->add_option("--details", options.details,
      "world (eq. (5)) or local: details in the frames of their parent edges")
    ->check(CLI::IsMember({ "world", "local" }))
    ->capture_default_str();
  command->add_option("--size", options.size, "With -o: each frame's size WIDTHxHEIGHT")
    ->capture_default_str();
  AddJsonFlag(command, options.json);
}
}

Subcommand AddPaths(CLI::App& app)
{
  return Declare<PathsOptions>(
    app, "paths",
    "Write the default (straight) interpolation paths of a .mimesh file's legs 0 -> 1 -> ... to "
    "edit (a path file for morph --paths)",
    [](CLI::App* command, PathsOptions& options)
    {
      command->add_option("file", options.file, ".mimesh file")->required();
      command->add_option("-o,--output", options.output, "Path file to write (.json)")->required();
      AddJsonFlag(command, options.json);
    },
    RunPaths);
}

Subcommand AddMorph(CLI::App& app)
{
#if MIMESH_CLI_RENDERING
  int (*run)(const MorphOptions&) = RunMorph;
#else
  int (*run)(const MorphOptions&) = nullptr;
#endif
  return Declare<MorphOptions>(app, "morph",
    "Write the in-betweens of a .mimesh file from one target to another along interpolation "
    "paths (section 4.2) as OBJ frames or a PNG strip",
    DeclareMorph, run);
}
}
