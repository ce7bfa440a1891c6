// mimesh info, extract, error and plot: the commands on a .mimesh file, each reading it
// through a vtkMIMeshPipeline (SetMIMeshFileName); error and plot print vtkMIMeshErrorTable.
#include "mimeshCommandLine.h"

#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshErrorTable.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshImageReader.h"
#include "vtkMIMeshMapDistortion.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshPolyDataWriter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#if MIMESH_CLI_RENDERING
#include "vtkDoubleArray.h"
#include "vtkImageAppend.h"
#include "vtkMIMeshChartImage.h"
#include "vtkMIMeshPNGWriter.h"
#endif

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace mimesh_cli
{
namespace
{
struct FileOptions
{
  std::string file;
  std::vector<std::string> files; // plot
  int level = -1;
  bool leaves = false; // --level leaves
  int target = 0;
  std::string weights;
  std::string align = "similarity";
  std::string output;
  std::string normalMap; // extract: the map an OBJ's material names
  bool json = false;
};

int RunInfo(const FileOptions& options)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetMIMeshFileName(options.file);
  vtkMIMeshHierarchyReader* reader = pipeline->GetMIMeshReader();
  reader->CheckInputFilesOff(); // say which are missing instead of refusing
  if (!pipeline->UpdateFit())
  {
    return 1; // the reader has printed its one error
  }
  vtkMIMeshHierarchy* h = reader->GetOutput();
  nlohmann::json out = { { "file", options.file }, { "encoding", reader->GetEncoding() },
    { "bytes", reader->GetFileSize() }, { "inputs", nlohmann::json::array() },
    { "base",
      { { "vertices", h->GetNumberOfBaseVertices() }, { "faces", h->GetNumberOfBaseFaces() } } },
    { "complete_level", h->GetCompleteLevel() }, { "max_level", h->GetMaxLevel() },
    { "levels", nlohmann::json::array() } };
  for (const std::string& file : InputFiles(h))
  {
    out["inputs"].push_back({ { "file", file }, { "exists", std::filesystem::exists(file) } });
  }
  // Each level's faces and the vertices they use: the extract's mesh of that level (for an
  // adaptive MIMesh, the cut at that level, with the closure's faces), and the leaves at it.
  std::vector<vtkIdType> leavesAt(h->GetMaxLevel() + 1, 0);
  for (vtkIdType f = 0; f < h->GetNumberOfFaces(); ++f)
  {
    leavesAt[h->GetFaceLevel(f)] += h->GetFaceNumberOfChildren(f) == 0 ? 1 : 0;
  }
  const bool adaptive = h->GetMaxLevel() > h->GetCompleteLevel();
  for (int l = 0; l <= h->GetMaxLevel(); ++l)
  {
    pipeline->GetExtract()->SetLevel(l);
    if (!pipeline->UpdateExtract())
    {
      return 1; // the extract has printed its one error
    }
    vtkPolyData* level = pipeline->GetExtract()->GetOutput();
    out["levels"].push_back({ { "level", l }, { "faces", level->GetNumberOfPolys() },
      { "vertices", level->GetNumberOfPoints() } });
    if (adaptive)
    {
      out["levels"].back()["leaves"] = leavesAt[l];
      out["levels"].back()["closure_faces"] = pipeline->GetExtract()->GetNumberOfClosureFaces();
    }
  }
  if (options.json)
  {
    std::cout << JsonText(out) << "\n";
    return 0;
  }
  std::cout << options.file << ": " << out["encoding"].get<std::string>() << ", "
            << reader->GetFileSize() << " bytes; base mesh " << h->GetNumberOfBaseVertices()
            << " vertices, " << h->GetNumberOfBaseFaces() << " faces; levels 0.."
            << h->GetMaxLevel()
            << (adaptive ? " (adaptive: complete to " + std::to_string(h->GetCompleteLevel()) +
                             ", --level leaves for the adaptive mesh)"
                         : "")
            << "\n";
  for (const auto& input : out["inputs"])
  {
    std::cout << "  input " << input["file"].get<std::string>()
              << (input["exists"].get<bool>() ? "" : " (missing)") << "\n";
  }
  for (const auto& level : out["levels"])
  {
    std::cout << "  M" << level["level"] << ": " << level["faces"] << " faces, "
              << level["vertices"] << " vertices";
    if (adaptive)
    {
      std::cout << " (" << level["leaves"] << " leaves at this level; " << level["closure_faces"]
                << " closure faces)";
    }
    std::cout << "\n";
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
  const bool blended = !weights.empty();
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetMIMeshFileName(options.file);
  vtkMIMeshExtractLevel* extract = pipeline->GetExtract();
  extract->SetLevel(options.level);
  extract->SetLeaves(options.leaves);
  extract->SetTarget(options.target);
  extract->SetAlignment(
    blended ? AlignmentFromName(options.align) : vtkMIMeshExtractLevel::ALIGN_NONE);
  if (!options.normalMap.empty())
  {
    // The atlas coordinates are for the map's size (a square, as the bake makes them).
    vtkNew<vtkMIMeshImageReader> map;
    map->SetFileName(options.normalMap.c_str());
    map->Update();
    if (!map->GetLastError().empty())
    {
      return 1; // the reader has printed its one error
    }
    int dims[3];
    map->GetOutput()->GetDimensions(dims);
    if (dims[0] != dims[1])
    {
      std::cerr << "mimesh: error: " << options.normalMap << ": the map is " << dims[0] << " x "
                << dims[1] << " texels, not square: not a map baked by `mimesh bake`\n";
      return 1;
    }
    extract->AtlasCoordinatesOn();
    extract->SetAtlasSize(dims[0]);
  }
  vtkPolyDataAlgorithm* last = extract;
  if (blended)
  {
    pipeline->GetBlend()->SetWeights(static_cast<int>(weights.size()), weights.data());
    last = pipeline->GetBlend();
  }
  if (!(blended ? pipeline->UpdateBlend() : pipeline->UpdateExtract()))
  {
    return 1; // the failing stage has printed its one error; nothing is written
  }
  std::vector<std::string> inputs = InputFiles(pipeline->GetMIMeshReader()->GetOutput());
  inputs.push_back(options.file);
  if (OutputIsAnInput(options.output, inputs))
  {
    return 1;
  }
  vtkNew<vtkMIMeshPolyDataWriter> writer;
  writer->SetInputConnection(last->GetOutputPort());
  writer->SetFileName(options.output.c_str());
  if (!options.normalMap.empty())
  {
    // The material names the map relative to the OBJ's directory.
    namespace fs = std::filesystem;
    const fs::path map =
      fs::relative(fs::absolute(options.normalMap), fs::absolute(options.output).parent_path());
    writer->SetNormalMapFileName(map.string().c_str());
  }
  if (!writer->Write())
  {
    return 1; // the failing stage has printed its one error
  }
  vtkPolyData* mesh = last->GetOutput();
  nlohmann::json out = { { "file", options.output },
    { "level", options.leaves ? nlohmann::json("leaves") : nlohmann::json(options.level) },
    { "vertices", mesh->GetNumberOfPoints() }, { "faces", mesh->GetNumberOfPolys() } };
  if (blended)
  {
    out["weights"] = weights;
    out["alignment"] = options.align;
  }
  else
  {
    out["target"] = options.target;
  }
  if (options.json)
  {
    std::cout << JsonText(out) << "\n";
  }
  else
  {
    std::cout << "wrote " << options.output << ": "
              << (options.leaves ? std::string("the leaves") : "M" + std::to_string(options.level))
              << ", " << mesh->GetNumberOfPolys() << " faces, " << mesh->GetNumberOfPoints()
              << " vertices\n";
  }
  return 0;
}

// A .mimesh file read through a pipeline, and the error table of its levels against the
// inputs it names.
struct MeasuredMIMesh
{
  vtkNew<vtkMIMeshPipeline> Pipeline;
  std::vector<vtkSmartPointer<vtkMIMeshReader>> Inputs;
  vtkNew<vtkMIMeshErrorTable> Errors;
  std::vector<std::string> Files;
  std::vector<std::string> Names; // the files' stems
  bool ShowProgress = true;       // a bar on a terminal (not with --json)

  // `level`: one level, or -1 for every level. False when a stage refused (it has printed its
  // one error).
  bool Measure(const std::string& file, int level, bool leaves = false)
  {
    return this->Read(file) && this->Measure(level, leaves);
  }

  // Reads the file (Files and Names), then measures what it read.
  bool Read(const std::string& file)
  {
    this->Pipeline->SetMIMeshFileName(file);
    if (!this->Pipeline->UpdateFit() || !this->Pipeline->CheckMIMeshInputs())
    {
      return false;
    }
    this->Files = InputFiles(this->Pipeline->GetMIMeshReader()->GetOutput());
    for (const std::string& input : this->Files)
    {
      this->Names.push_back(std::filesystem::path(input).stem().string());
    }
    return true;
  }
  bool Measure(int level, bool leaves)
  {
    this->Errors->SetMIMeshConnection(this->Pipeline->GetHierarchyPort());
    this->Inputs = ConnectReaders(this->Errors, this->Files, 1);
    this->Errors->SetLevel(level);
    this->Errors->SetLeaves(leaves);
    {
      ProgressBar bar(
        "measure " + std::filesystem::path(this->Pipeline->GetMIMeshFileName()).filename().string(),
        this->ShowProgress);
      bar.Watch(this->Errors);
      this->Errors->Update();
    }
    for (const auto& input : this->Inputs)
    {
      if (!input->GetLastError().empty())
      {
        return false;
      }
    }
    return this->Errors->GetLastError().empty();
  }

  vtkTable* Table() { return this->Errors->GetOutput(); }
  double Number(vtkIdType row, const char* column)
  {
    return this->Table()->GetValueByName(row, column).ToDouble();
  }
  vtkIdType Count(vtkIdType row, const char* column)
  {
    return this->Table()->GetValueByName(row, column).ToTypeInt64();
  }
};

constexpr const char* DistortionConvention =
  "map distortion: sigma1 / sigma2 (>= 1) of the affine map from each face's image on one input "
  "to its image on the other, over the faces of the level";

// The error table of one level (paper Table 1), with the quadric decimation as reference, and
// the inter-surface map's distortion per pair of inputs.
int RunError(const FileOptions& options)
{
  MeasuredMIMesh mimesh;
  mimesh.ShowProgress = !options.json;
  if (!mimesh.Measure(options.file, std::max(options.level, 0), options.leaves))
  {
    return 1;
  }
  using T = vtkMIMeshErrorTable;
  nlohmann::json out = { { "file", options.file },
    { "level", options.leaves ? nlohmann::json("leaves") : nlohmann::json(options.level) },
    { "convention", mimesh.Errors->GetConvention() }, { "inputs", nlohmann::json::array() } };
  std::vector<std::string> rows;
  for (vtkIdType k = 0; k < mimesh.Table()->GetNumberOfRows(); ++k) // one row per input
  {
    const vtkIdType faces = mimesh.Count(k, T::FacesColumnName());
    const double rms = mimesh.Number(k, T::RMSPercentColumnName());
    const double max = mimesh.Number(k, T::MaxPercentColumnName());
    const vtkIdType folded = mimesh.Count(k, T::FoldedFacesColumnName());
    nlohmann::json entry = { { "input", k }, { "file", mimesh.Files[k] }, { "faces", faces },
      { "rms_percent", rms }, { "max_percent", max }, { "folded_faces", folded } };
    const bool reference = faces < mimesh.Count(k, T::InputFacesColumnName());
    const vtkIdType decimatedFaces = mimesh.Count(k, T::DecimatedFacesColumnName());
    const double decimatedRMS = mimesh.Number(k, T::DecimatedRMSPercentColumnName());
    const double decimatedMax = mimesh.Number(k, T::DecimatedMaxPercentColumnName());
    if (reference)
    {
      entry["decimated"] = { { "faces", decimatedFaces }, { "rms_percent", decimatedRMS },
        { "max_percent", decimatedMax } };
    }
    std::ostringstream line;
    line << std::fixed << std::setprecision(3) << "| " << mimesh.Names[k] << " | " << faces << " | "
         << rms << " | " << max << " | " << folded << " | ";
    if (reference)
    {
      line << decimatedFaces << " | " << decimatedRMS << " | " << decimatedMax << " |";
    }
    else
    {
      line << "- | - | - |";
    }
    rows.push_back(line.str());
    out["inputs"].push_back(entry);
  }
  // The inter-surface map's distortion, per pair of inputs (vtkMIMeshMapDistortion).
  vtkMIMeshHierarchy* h = mimesh.Pipeline->GetMIMeshReader()->GetOutput();
  const int level = options.leaves ? h->GetMaxLevel() : options.level;
  out["distortion"] = { { "convention", DistortionConvention },
    { "pairs", nlohmann::json::array() } };
  std::vector<std::string> pairs;
  for (int i = 0; i < h->GetNumberOfInputs(); ++i)
  {
    for (int j = i + 1; j < h->GetNumberOfInputs(); ++j)
    {
      const auto q = vtkMIMeshMapDistortion::Quantiles(h, level, i, j);
      out["distortion"]["pairs"].push_back(
        { { "inputs", { i, j } }, { "median", q[0] }, { "p90", q[1] }, { "max", q[2] } });
      std::ostringstream line;
      line << std::fixed << std::setprecision(3) << "| " << mimesh.Names[i] << " -> "
           << mimesh.Names[j] << " | " << q[0] << " | " << q[1] << " | " << q[2] << " |";
      pairs.push_back(line.str());
    }
  }
  if (options.json)
  {
    std::cout << JsonText(out) << "\n";
    return 0;
  }
  std::cout << out["convention"].get<std::string>() << "\n"
            << "| input | faces | RMS % | max % | folded faces | quadric decimation: faces | RMS "
               "% | max % |\n"
            << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : rows)
  {
    std::cout << row << "\n";
  }
  std::cout << DistortionConvention << "\n| inputs | median | 90% | max |\n|---|---|---|---|\n";
  for (const auto& row : pairs)
  {
    std::cout << row << "\n";
  }
  return 0;
}

#if MIMESH_CLI_RENDERING
// How a .mimesh file's MIMesh was fitted (field data LocalFit), which decides what it adds to
// the plot: a uniform fit its levels, a local fit its leaves, as a point of the epsilon sweep
// or of the face-budget curve.
enum class FitKind
{
  Uniform,
  EpsilonSweep,
  FaceBudget,
  Decimation // the peer, at the face counts of all the others
};

const char* FitKindName(FitKind kind)
{
  switch (kind)
  {
    case FitKind::Uniform:
      return "MIMesh, uniform levels";
    case FitKind::EpsilonSweep:
      return "MIMesh, local fit (epsilon sweep)";
    case FitKind::FaceBudget:
      return "MIMesh, local fit (face budget)";
    default:
      return "quadric decimation";
  }
}

FitKind KindOf(vtkMIMeshHierarchy* h)
{
  auto* settings = vtkDataArray::SafeDownCast(
    h->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::LocalFit()));
  if (!settings || settings->GetNumberOfTuples() < 1 || settings->GetNumberOfComponents() < 3)
  {
    return FitKind::Uniform;
  }
  return settings->GetComponent(0, 2) > 0 ? FitKind::FaceBudget : FitKind::EpsilonSweep;
}

// RMS error against face count, one chart per input side by side: the levels of uniform
// fits, the leaves of local fits (an epsilon sweep and a face-budget curve when several
// files are given), and the quadric decimation of the input at all those face counts.
int RunPlot(const FileOptions& options)
{
  using T = vtkMIMeshErrorTable;
  using Points = std::map<vtkIdType, double>; // faces -> RMS %
  std::vector<std::string> inputs, names;
  std::vector<std::map<FitKind, Points>> series; // per input
  for (const std::string& file : options.files)
  {
    MeasuredMIMesh mimesh;
    if (!mimesh.Read(file))
    {
      return 1;
    }
    if (inputs.empty())
    {
      inputs = mimesh.Files;
      names = mimesh.Names;
      series.resize(inputs.size());
    }
    else if (mimesh.Files != inputs)
    {
      std::cerr << "mimesh: error: " << file << " names other inputs than " << options.files.front()
                << "; plot files of one set of inputs\n";
      return 1;
    }
    const FitKind kind = KindOf(mimesh.Pipeline->GetMIMeshReader()->GetOutput());
    if (!mimesh.Measure(kind == FitKind::Uniform ? -1 : 0, kind != FitKind::Uniform))
    {
      return 1;
    }
    // Rows input-major: input k's rows are k * rows .. (k + 1) * rows - 1.
    const vtkIdType rows =
      mimesh.Table()->GetNumberOfRows() / std::max<vtkIdType>(inputs.size(), 1);
    for (size_t k = 0; k < inputs.size(); ++k)
    {
      for (vtkIdType row = k * rows; row < static_cast<vtkIdType>(k + 1) * rows; ++row)
      {
        const vtkIdType inputFaces = mimesh.Count(row, T::InputFacesColumnName());
        const vtkIdType faces = mimesh.Count(row, T::FacesColumnName());
        series[k][kind][faces] = mimesh.Number(row, T::RMSPercentColumnName());
        const vtkIdType decimated = mimesh.Count(row, T::DecimatedFacesColumnName());
        if (faces < inputFaces && decimated < inputFaces) // else nothing to decimate
        {
          series[k][FitKind::Decimation][decimated] =
            mimesh.Number(row, T::DecimatedRMSPercentColumnName());
        }
      }
    }
  }
  // The same kinds, in the same order (hence colours), in every chart.
  std::set<FitKind> kinds;
  for (const auto& input : series)
  {
    for (const auto& kind : input)
    {
      kinds.insert(kind.first);
    }
  }
  nlohmann::json out = { { "file", options.output }, { "series", nlohmann::json::array() } };
  vtkNew<vtkImageAppend> strip;
  strip->SetAppendAxis(0);
  for (size_t k = 0; k < inputs.size(); ++k)
  {
    vtkNew<vtkMIMeshChartImage> chart;
    chart->SetXColumn("faces");
    chart->SetTitle((names[k] + ": RMS error (% of the diagonal) against faces").c_str());
    chart->SetXTitle("faces");
    chart->SetYTitle("RMS error (%)");
    chart->LogXOn();
    chart->LogYOn();
    chart->SetWidth(720);
    chart->SetHeight(540);
    for (FitKind kind : kinds)
    {
      vtkNew<vtkTable> table;
      vtkNew<vtkDoubleArray> faces, rms;
      faces->SetName("faces");
      rms->SetName(FitKindName(kind));
      nlohmann::json one = { { "input", names[k] }, { "kind", FitKindName(kind) },
        { "faces", nlohmann::json::array() }, { "rms_percent", nlohmann::json::array() } };
      for (const auto& point : series[k][kind])
      {
        faces->InsertNextValue(static_cast<double>(point.first));
        rms->InsertNextValue(point.second);
        one["faces"].push_back(point.first);
        one["rms_percent"].push_back(point.second);
      }
      table->AddColumn(faces);
      table->AddColumn(rms);
      out["series"].push_back(one);
      chart->AddInputData(table);
    }
    strip->AddInputConnection(chart->GetOutputPort());
  }
  vtkNew<vtkMIMeshPNGWriter> writer;
  writer->SetInputConnection(strip->GetOutputPort());
  writer->SetFileName(options.output.c_str());
  if (!writer->Write())
  {
    return 1;
  }
  if (options.json)
  {
    std::cout << JsonText(out) << "\n";
  }
  else
  {
    std::cout << "wrote " << options.output << " (RMS error against face count: " << inputs.size()
              << " inputs, " << out["series"].size() << " series)\n";
  }
  return 0;
}
#endif
// A command on a .mimesh file: the file, `more` options, --json.
template <void (*More)(CLI::App*, FileOptions&)>
void DeclareFileCommand(CLI::App* command, FileOptions& options)
{
  command->add_option("file", options.file, ".mimesh file")->required();
  More(command, options);
  AddJsonFlag(command, options.json);
}

void NoMoreOptions(CLI::App*, FileOptions&) {}

void AddLevelOption(CLI::App* command, FileOptions& options)
{
  mimesh_cli::AddLevelOption(command, options.level, options.leaves,
    "Level L (0: the base mesh), or 'leaves': the adaptive mesh of a local fit")
    ->required();
}

void AddExtractOptions(CLI::App* command, FileOptions& options)
{
  AddLevelOption(command, options);
  auto* target = command->add_option("--target", options.target, "Input whose shape is written")
                   ->check(InputIndex());
  command->add_option("--weights", options.weights, "Blend weights w1,...,wK (>= 0, sum 1)")
    ->check(NonEmpty())
    ->excludes(target);
  command
    ->add_option(
      "--align", options.align, "With --weights: none, rigid or similarity (onto input 0)")
    ->check(CLI::IsMember({ "none", "rigid", "similarity" }))
    ->capture_default_str();
  command->add_option("-o,--output", options.output, "Mesh to write (.obj .ply .stl .vtp .off)")
    ->required();
  command->add_option("--normal-map", options.normalMap,
    "A map of `mimesh bake` (the target's): the mesh gets its atlas coordinates (vt in an "
    "OBJ, vertices copied along the base edges) and an OBJ a material file naming the map");
}

void DeclarePlot(CLI::App* command, FileOptions& options)
{
  command
    ->add_option("files", options.files,
      ".mimesh files of one set of inputs: uniform fits give their levels, local fits their "
      "leaves (several local fits: an epsilon sweep, a face-budget curve)")
    ->required();
  command->add_option("-o,--output", options.output, "PNG file to write")->required();
  AddJsonFlag(command, options.json);
}
}

Subcommand AddInfo(CLI::App& app)
{
  return Declare<FileOptions>(app, "info",
    "Levels, face and vertex counts per level, inputs and bytes of a .mimesh file",
    DeclareFileCommand<NoMoreOptions>, RunInfo);
}

Subcommand AddExtract(CLI::App& app)
{
  return Declare<FileOptions>(app, "extract",
    "Write one level of a .mimesh file as a mesh: one input's shape (--target) or a blend "
    "(--weights)",
    DeclareFileCommand<AddExtractOptions>, RunExtract);
}

Subcommand AddError(CLI::App& app)
{
  return Declare<FileOptions>(app, "error",
    "Metro-style error of one level against every input (RMS and max, % of the bounding-box "
    "diagonal), next to a quadric decimation with as many faces",
    DeclareFileCommand<AddLevelOption>, RunError);
}

Subcommand AddPlot(CLI::App& app)
{
#if MIMESH_CLI_RENDERING
  int (*run)(const FileOptions&) = RunPlot;
#else
  int (*run)(const FileOptions&) = nullptr;
#endif
  return Declare<FileOptions>(app, "plot",
    "Plot RMS error against face count, one chart per input: the levels of uniform fits, the "
    "leaves of local fits, and quadric decimation at the same counts (log-log, offscreen, PNG)",
    DeclarePlot, run);
}
}
