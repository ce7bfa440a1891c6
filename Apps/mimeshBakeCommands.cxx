// mimesh bake: the normal maps of a .mimesh file's inputs (paper section 4.1), one image per
// input, through the pipeline's bakes (vtkMIMeshPipeline::GetNormalMapBake) and
// vtkMIMeshImageWriter.
#include "mimeshCommandLine.h"

#include "vtkImageData.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshImageWriter.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshStorageTable.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTypeInt64Array.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iomanip>
#include <iostream>

namespace mimesh_cli
{
namespace
{
struct BakeOptions
{
  std::string file;
  std::string output;
  int size = 512;
  std::string format = "png";
  int bits = 8;
  std::string space = "object";
  int level = -1;       // for --space tangent
  bool storage = false; // print the paper's Table 2 after the bake
  bool json = false;
};

// The map file of input k: DIR/<input file's stem>.<format>.
std::string MapFile(const BakeOptions& options, vtkMIMeshPipeline* pipeline, int k)
{
  const std::string stem =
    std::filesystem::path(pipeline->GetInputReader(k)->GetFileName()).stem().string();
  return (std::filesystem::path(options.output) / (stem + "." + options.format)).string();
}

// The paper's Table 2 for the MIMesh file and the maps just written: printed (one row a file,
// the totals and the ratio) or added to the JSON report. False (the table has said why) on a
// refusal.
bool PrintStorage(const BakeOptions& options, vtkMIMeshPipeline* pipeline,
  const std::vector<std::string>& maps, nlohmann::json& report)
{
  vtkNew<vtkMIMeshStorageTable> storage;
  storage->SetMIMeshFileName(options.file);
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    storage->AddMapFileName(maps[k]);
    storage->AddInput(
      pipeline->GetInputReader(k)->GetFileName(), pipeline->GetInputReader(k)->GetOutput());
  }
  if (!storage->Measure())
  {
    return false;
  }
  vtkTable* table = storage->GetTable();
  auto* part = vtkStringArray::SafeDownCast(table->GetColumnByName("Part"));
  auto* file = vtkStringArray::SafeDownCast(table->GetColumnByName("File"));
  auto* bytes = vtkTypeInt64Array::SafeDownCast(table->GetColumnByName("Bytes"));
  const int levels = pipeline->GetMIMeshReader()->GetOutput()->GetMaxLevel();
  const int K = pipeline->GetNumberOfInputs();
  if (options.json)
  {
    nlohmann::json rows = nlohmann::json::array();
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      rows.push_back({ { "part", part->GetValue(r) }, { "file", file->GetValue(r) },
        { "bytes", bytes->GetValue(r) } });
    }
    report["storage"] = { { "rows", rows }, { "max_level", levels },
      { "stored_bytes", storage->GetStoredBytes() }, { "input_bytes", storage->GetInputBytes() },
      { "ratio", storage->GetRatio() } };
    return true;
  }
  std::cout << "storage (paper Table 2), bytes:\n";
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    std::cout << "  " << std::left << std::setw(13) << part->GetValue(r) << std::right
              << std::setw(12) << bytes->GetValue(r) << "  " << file->GetValue(r) << "\n";
    if (r == K)
    {
      std::cout << "  " << std::left << std::setw(13) << "stored" << std::right << std::setw(12)
                << storage->GetStoredBytes() << "  the MIMesh (to M" << levels << ") and " << K
                << " maps\n";
    }
  }
  std::cout << "  " << std::left << std::setw(13) << "inputs" << std::right << std::setw(12)
            << storage->GetInputBytes() << "  the " << K << " inputs as OBJ\n";
  std::cout << "  ratio " << std::fixed << std::setprecision(3) << storage->GetRatio()
            << std::defaultfloat
            << " (stored / inputs; the paper's Table 2: 0.75, 811 of 1,078 kB)\n";
  return true;
}

int RunBake(const BakeOptions& options)
{
  const bool tangent = options.space == "tangent";
  if (tangent != (options.level >= 0))
  {
    std::cerr << "mimesh: error: "
              << (tangent ? "--space tangent needs --level L, the level whose normals and "
                            "tangents the maps are relative to"
                          : "--level is for --space tangent (an object-space map serves every "
                            "level)")
              << "\n";
    return 2;
  }
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetMIMeshFileName(options.file);
  if (!pipeline->BuildInputsFromMIMesh())
  {
    return 1; // the failing stage has printed its one error
  }
  // Every map is baked before any is written: a refusal leaves nothing behind.
  const int K = pipeline->GetNumberOfInputs();
  std::vector<double> seconds(K);
  for (int k = 0; k < K; ++k)
  {
    vtkMIMeshNormalMapBake* bake = pipeline->GetNormalMapBake(k);
    bake->SetSize(options.size);
    bake->SetSpace(tangent ? vtkMIMeshNormalMapBake::TANGENT : vtkMIMeshNormalMapBake::OBJECT);
    bake->SetLevel(std::max(0, options.level));
    if (!pipeline->UpdateInput(k))
    {
      return 1;
    }
    const auto start = std::chrono::steady_clock::now();
    if (!pipeline->UpdateNormalMap(k))
    {
      return 1;
    }
    seconds[k] = SecondsSince(start);
  }
  if (!MakeDirectory(options.output))
  {
    return 1;
  }
  nlohmann::json out = { { "file", options.file }, { "size", options.size },
    { "format", options.format }, { "space", options.space }, { "maps", nlohmann::json::array() } };
  if (tangent)
  {
    out["level"] = options.level;
  }
  std::vector<std::string> paths;
  for (int k = 0; k < K; ++k)
  {
    vtkMIMeshNormalMapBake* bake = pipeline->GetNormalMapBake(k);
    vtkNew<vtkMIMeshImageWriter> writer;
    writer->SetInputConnection(bake->GetOutputPort());
    writer->SetBitsPerChannel(options.bits);
    const std::string path = MapFile(options, pipeline, k);
    paths.push_back(path);
    writer->SetFileName(path.c_str());
    if (!writer->Write())
    {
      return 1;
    }
    out["maps"].push_back({ { "input", k }, { "file", path },
      { "interpolated_percent", 100.0 * bake->GetInterpolatedFraction() },
      { "gutter_percent", 100.0 * bake->GetGutterFraction() }, { "seconds", seconds[k] } });
    if (!options.json)
    {
      std::cout << "wrote " << path << ": " << options.size << " x " << options.size << ", "
                << (tangent ? "tangent space of M" + std::to_string(options.level) + ", " : "")
                << 100.0 * bake->GetInterpolatedFraction() << "% of the texels interpolated, "
                << 100.0 * bake->GetGutterFraction() << "% gutters; bake " << 1000.0 * seconds[k]
                << " ms\n";
    }
  }
  if (options.storage && !PrintStorage(options, pipeline, paths, out))
  {
    return 1;
  }
  if (options.json)
  {
    std::cout << JsonText(out) << "\n";
  }
  return 0;
}

void DeclareBake(CLI::App* command, BakeOptions& options)
{
  command->add_option("file", options.file, "MIMesh (.mimesh)")
    ->required()
    ->check(CLI::ExistingFile);
  command->add_option("-o,--output", options.output, "Directory to write the maps to")->required();
  command->add_option("--size", options.size, "Width and height of each map, in texels (>= 64)")
    ->capture_default_str();
  command->add_option("--format", options.format, "png, tga (run-length encoded) or exr")
    ->check(CLI::IsMember({ "png", "tga", "exr" }))
    ->capture_default_str();
  command->add_option("--bits", options.bits, "Bits a channel of a PNG: 8 or 16")
    ->check(CLI::IsMember({ 8, 16 }))
    ->capture_default_str();
  command
    ->add_option("--space", options.space,
      "object (one map for every level, blendable) or tangent (relative to --level's normals "
      "and tangents, glTF's normalTexture convention)")
    ->check(CLI::IsMember({ "object", "tangent" }))
    ->capture_default_str();
  command->add_option("--level", options.level, "For --space tangent: the level L (M^L)")
    ->check(CountFromZero("a level (0 for the base mesh, 1, 2, ...)"));
  command->add_flag("--storage", options.storage,
    "Then print the bytes stored, the MIMesh file and the maps, against the inputs written as "
    "OBJ (paper Table 2)");
  AddJsonFlag(command, options.json);
}
}

Subcommand AddBake(CLI::App& app)
{
  return Declare<BakeOptions>(app, "bake",
    "Bake one normal map per input of a .mimesh file (paper section 4.1), over the atlas of "
    "its base faces, in object space or (--space tangent --level L) relative to level L; the "
    "inputs' partitions and parameterizations are derived again with the defaults of `mimesh "
    "build`",
    DeclareBake, RunBake);
}
}
