// mimesh paths, morph and inspect: the interpolation paths of a .mimesh file (paper section
// 4.2). paths writes the default (straight) path set of every leg 0 -> 1 -> ... -> K-1 to
// edit; morph writes the in-betweens of one leg along a path file's paths (vtkMIMeshPipeline's
// vtkMIMeshInterpolate) as OBJ frames or as a PNG strip; inspect reports how in-betweens keep
// their shape (volume, edge lengths, self-intersections) for linear blending and for details
// in world and local frames, along straight or edited paths.
#include "mimeshCommandLine.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshInBetweenQuality.h"
#include "vtkMIMeshPathReader.h"
#include "vtkMIMeshPathSet.h"
#include "vtkMIMeshPathWriter.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshPolyDataWriter.h"
#include "vtkMIMeshSelfIntersections.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#if MIMESH_CLI_RENDERING
#include "vtkImageAppend.h"
#include "vtkMIMeshOffscreenRenderWindow.h"
#include "vtkMIMeshPNGWriter.h"
#include "vtkMIMeshRenderImage.h"
#endif

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace mimesh_cli
{
namespace
{
// The base vertices' names the MIMesh keeps from its base mesh ("" for a vertex without one),
// or none.
std::vector<std::string> BaseVertexNames(vtkMIMeshHierarchy* h)
{
  std::vector<std::string> names;
  if (auto* array = vtkStringArray::SafeDownCast(
        h->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::VertexName())))
  {
    for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
    {
      names.push_back(array->GetValue(i));
    }
  }
  return names;
}

// The MIMesh of .mimesh file `file`, read by `pipeline`; null once the reader has printed its
// one error.
vtkMIMeshHierarchy* ReadMIMesh(vtkMIMeshPipeline* pipeline, const std::string& file)
{
  pipeline->SetMIMeshFileName(file);
  return pipeline->UpdateFit() ? pipeline->GetMIMeshReader()->GetOutput() : nullptr;
}

// Reads path file `file` for the MIMesh `h` (its base vertex count, inputs and names checked);
// false once the reader has printed its one error.
bool ReadPathFile(const std::string& file, vtkMIMeshHierarchy* h, vtkMIMeshPathReader* reader)
{
  reader->SetFileName(file.c_str());
  reader->SetNumberOfBaseVertices(h->GetNumberOfBaseVertices());
  reader->SetNumberOfInputs(h->GetNumberOfInputs());
  reader->SetVertexNames(BaseVertexNames(h));
  return reader->Read();
}

// The pipeline's extract set up for in-betweens starting at target `from`: level `level` (or
// the leaves), aligned onto `from` by `align`.
void SetUpExtract(
  vtkMIMeshPipeline* pipeline, int level, bool leaves, int from, const std::string& align)
{
  vtkMIMeshHierarchy* h = pipeline->GetMIMeshReader()->GetOutput();
  vtkMIMeshExtractLevel* extract = pipeline->GetExtract();
  extract->SetLevel(std::max(level, 0));
  extract->SetLeaves(leaves);
  extract->SetTarget(from >= 0 && from < h->GetNumberOfInputs() ? from : 0);
  extract->SetAlignment(AlignmentFromName(align));
}

// How a frame at time t of a morph from target `from` to `to` keeps its shape against the two
// (its Position(from) and Position(to) arrays): volume and edge-length ratios, and the number
// of triangles that cross another (-1 when the test refuses the mesh).
nlohmann::json InBetweenQuality(vtkPolyData* frame, int from, int to, double t)
{
  vtkDataArray* a = frame->GetPointData()->GetArray(vtkMIMeshArrayNames::Position(from).c_str());
  vtkDataArray* b = frame->GetPointData()->GetArray(vtkMIMeshArrayNames::Position(to).c_str());
  vtkNew<vtkMIMeshSelfIntersections> crossing;
  return { { "t", t }, { "volume_ratio", vtkMIMeshInBetweenQuality::VolumeRatio(frame, a, b) },
    { "edge_ratio_p05", vtkMIMeshInBetweenQuality::EdgeLengthRatioQuantile(frame, a, b, t, 0.05) },
    { "self_intersecting_triangles", crossing->Count(frame) } };
}

struct PathsOptions
{
  std::string file;
  std::string output;
  bool json = false;
};

int RunPaths(const PathsOptions& options)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  vtkMIMeshHierarchy* h = ReadMIMesh(pipeline, options.file);
  if (!h)
  {
    return 1; // the reader has printed its one error
  }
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
  writer->SetVertexNames(BaseVertexNames(h));
  if (!writer->Write())
  {
    return 1; // the writer has printed its one error
  }
  const int legs = h->GetNumberOfInputs() - 1;
  if (options.json)
  {
    std::cout << JsonText(nlohmann::json{ { "file", options.output }, { "legs", legs },
                   { "base_vertices", h->GetNumberOfBaseVertices() } })
              << "\n";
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
  vtkMIMeshHierarchy* h = ReadMIMesh(pipeline, options.file);
  if (!h)
  {
    return 1; // the reader has printed its one error
  }
  SetUpExtract(pipeline, options.level, options.leaves, options.from, options.align);
  vtkMIMeshInterpolate* interpolate = pipeline->GetInterpolate();
  const int keys[2] = { options.from, options.to };
  interpolate->SetKeys(2, keys);
  interpolate->SetDetailsFrame(options.details == "local" ? vtkMIMeshInterpolate::LOCAL_FRAMES
                                                          : vtkMIMeshInterpolate::WORLD_FRAMES);
  vtkNew<vtkMIMeshPathReader> reader;
  std::vector<vtkIdType> edited;
  if (!options.paths.empty())
  {
    if (!ReadPathFile(options.paths, h, reader))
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
    nlohmann::json entry = InBetweenQuality(frame, options.from, options.to, t);
    if (!options.framesDir.empty())
    {
      // Made once the first frame exists, so that a refused morph leaves no directory.
      if (i == 0 && !MakeDirectory(options.framesDir))
      {
        return 1;
      }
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
    std::cout << JsonText(out) << "\n";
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
              << f["edge_ratio_p05"].get<double>() << ", "
              << f["self_intersecting_triangles"].get<vtkIdType>()
              << " self-intersecting triangles\n";
  }
  return 0;
}
#endif

struct InspectOptions
{
  std::string file;
  std::string morphs; // "0:1,1:2"; empty: 0 -> 1 -> ... -> K-1
  std::string paths;
  std::string times = "0,0.25,0.5,0.75,1";
  int level = -1;
  bool leaves = false;
  std::string align = "similarity";
  bool json = false;
};

// "0:1,1:2" -> the morphs (from, to), each an input of a MIMesh of K inputs and not one target
// to itself; empty text: 0 -> 1, 1 -> 2, ..., K-2 -> K-1. False with a message otherwise.
bool ParseMorphs(
  const std::string& text, int K, std::vector<std::pair<int, int>>& morphs, std::string& error)
{
  morphs.clear();
  if (text.empty())
  {
    for (int k = 0; k + 1 < K; ++k)
    {
      morphs.emplace_back(k, k + 1);
    }
    return true;
  }
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ','))
  {
    int from = -1, to = -1;
    char colon = 0, rest = 0;
    std::istringstream in(item);
    if (!(in >> from >> colon >> to) || colon != ':' || (in >> rest))
    {
      error = "'" + item + "' is not FROM:TO (two target indices, for example 0:1)";
      return false;
    }
    if (from < 0 || to < 0 || from >= K || to >= K || from == to)
    {
      error = "'" + item + "' is not a morph between two targets of this MIMesh (0.." +
              std::to_string(K - 1) + ")";
      return false;
    }
    morphs.emplace_back(from, to);
  }
  if (morphs.empty())
  {
    error = "no morph given";
    return false;
  }
  return true;
}

// The ways inspect runs a morph: eq. (6) (straight paths, details in world frames, which is the
// linear blend), details in local frames, and the same two along the path file's edited paths.
struct InspectMode
{
  const char* Name;
  bool Paths;
  int Frame;
};

int RunInspect(const InspectOptions& options)
{
  std::vector<double> times;
  std::string error;
  if (!ParseWeights(options.times, times, error) ||
      !std::all_of(times.begin(), times.end(), [](double t) { return t >= 0.0 && t <= 1.0; }))
  {
    std::cerr << "mimesh: error: --times '" << options.times
              << "' must be times in [0, 1] separated by commas, for example 0,0.5,1\n";
    return 2;
  }
  vtkNew<vtkMIMeshPipeline> pipeline;
  vtkMIMeshHierarchy* h = ReadMIMesh(pipeline, options.file);
  if (!h)
  {
    return 1; // the reader has printed its one error
  }
  std::vector<std::pair<int, int>> morphs;
  if (!ParseMorphs(options.morphs, h->GetNumberOfInputs(), morphs, error))
  {
    std::cerr << "mimesh: error: --morphs: " << error << "\n";
    return 2;
  }
  vtkNew<vtkMIMeshPathReader> reader;
  if (!options.paths.empty() && !ReadPathFile(options.paths, h, reader))
  {
    return 1; // the reader has printed its one error
  }
  const InspectMode modes[] = { { "linear", false, vtkMIMeshInterpolate::WORLD_FRAMES },
    { "local frames", false, vtkMIMeshInterpolate::LOCAL_FRAMES },
    { "paths, world frames", true, vtkMIMeshInterpolate::WORLD_FRAMES },
    { "paths, local frames", true, vtkMIMeshInterpolate::LOCAL_FRAMES } };
  vtkMIMeshInterpolate* interpolate = pipeline->GetInterpolate();
  nlohmann::json out = { { "file", options.file },
    { "level", options.leaves ? nlohmann::json("leaves") : nlohmann::json(options.level) },
    { "align", options.align }, { "morphs", nlohmann::json::array() } };
  for (const auto& [from, to] : morphs)
  {
    SetUpExtract(pipeline, options.level, options.leaves, from, options.align);
    const int keys[2] = { from, to };
    interpolate->SetKeys(2, keys);
    vtkMIMeshPathSet* edited = options.paths.empty() ? nullptr : reader->FindPaths(from, to);
    nlohmann::json morph = { { "from", from }, { "to", to }, { "modes", nlohmann::json::array() } };
    for (const InspectMode& mode : modes)
    {
      if (mode.Paths && !edited)
      {
        continue; // no edited paths for this morph: the same as the straight ones
      }
      interpolate->SetPaths(0, mode.Paths ? edited : nullptr);
      interpolate->SetDetailsFrame(mode.Frame);
      nlohmann::json frames = nlohmann::json::array();
      for (double t : times)
      {
        interpolate->SetTime(t);
        if (!pipeline->UpdateInterpolate())
        {
          return 1; // the failing stage has printed its one error
        }
        frames.push_back(InBetweenQuality(interpolate->GetOutput(), from, to, t));
      }
      morph["modes"].push_back({ { "mode", mode.Name }, { "frames", frames } });
    }
    morph["faces"] = interpolate->GetOutput()->GetNumberOfPolys();
    out["morphs"].push_back(morph);
  }
  if (options.json)
  {
    std::cout << JsonText(out) << "\n";
    return 0;
  }
  std::cout << "in-betweens of " << options.file << " at "
            << (options.leaves ? std::string("the leaves") : "M" + std::to_string(options.level))
            << " (aligned onto each morph's start: " << options.align << ")\n";
  for (const auto& morph : out["morphs"])
  {
    std::cout << "morph " << morph["from"].get<int>() << " -> " << morph["to"].get<int>() << " ("
              << morph["faces"].get<vtkIdType>() << " faces)\n"
              << "  " << std::left << std::setw(22) << "mode" << std::right << std::setw(6) << "t"
              << std::setw(9) << "volume" << std::setw(10) << "edge p05" << std::setw(19)
              << "self-intersecting"
              << "\n";
    for (const auto& mode : morph["modes"])
    {
      for (const auto& f : mode["frames"])
      {
        std::cout << "  " << std::left << std::setw(22) << mode["mode"].get<std::string>()
                  << std::right << std::fixed << std::setprecision(2) << std::setw(6)
                  << f["t"].get<double>() << std::setprecision(3) << std::setw(9)
                  << f["volume_ratio"].get<double>() << std::setw(10)
                  << f["edge_ratio_p05"].get<double>() << std::setw(19)
                  << f["self_intersecting_triangles"].get<vtkIdType>() << "\n";
      }
    }
  }
  std::cout << "  volume: the in-between's over the mean of the two targets'; edge p05: 5th "
               "percentile of edge length over (1 - t) l_from + t l_to; self-intersecting: "
               "triangles crossing another\n";
  return 0;
}

void DeclareInspect(CLI::App* command, InspectOptions& options)
{
  command->add_option("file", options.file, ".mimesh file")->required();
  AddLevelOption(command, options.level, options.leaves,
    "Level L (0: the base mesh), or 'leaves': the adaptive mesh of a local fit")
    ->required();
  command->add_option("--morphs", options.morphs,
    "Morphs FROM:TO separated by commas (target indices); default 0:1,1:2,... along the inputs");
  command->add_option("--paths", options.paths,
    "Path file: also measure along its edited paths (mimesh paths writes one to edit)");
  command->add_option("--times", options.times, "Times t in [0, 1], separated by commas")
    ->capture_default_str();
  command->add_option("--align", options.align, "none, rigid or similarity (onto FROM)")
    ->check(CLI::IsMember({ "none", "rigid", "similarity" }))
    ->capture_default_str();
  AddJsonFlag(command, options.json);
}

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

Subcommand AddInspect(CLI::App& app)
{
  return Declare<InspectOptions>(app, "inspect",
    "Report how a .mimesh file's in-betweens keep their shape (section 4.2): volume, edge "
    "lengths and self-intersecting triangles at several times, for linear blending and details "
    "in world or local frames, along straight or edited paths",
    DeclareInspect, RunInspect);
}
}
