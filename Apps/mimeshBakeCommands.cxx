// mimesh bake: the normal maps of a .mimesh file's inputs (paper section 4.1), one image per
// input, through the pipeline's bakes (vtkMIMeshPipeline::GetNormalMapBake) and
// vtkMIMeshImageWriter.
#include "mimeshCommandLine.h"

#include "vtkImageData.h"
#include "vtkMIMeshImageWriter.h"
#include "vtkMIMeshPipeline.h"
#include "vtkNew.h"

#include <nlohmann/json.hpp>

#include <filesystem>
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
  bool json = false;
};

// The map file of input k: DIR/<input file's stem>.<format>.
std::string MapFile(const BakeOptions& options, vtkMIMeshPipeline* pipeline, int k)
{
  const std::string stem =
    std::filesystem::path(pipeline->GetInputReader(k)->GetFileName()).stem().string();
  return (std::filesystem::path(options.output) / (stem + "." + options.format)).string();
}

int RunBake(const BakeOptions& options)
{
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
  std::error_code ec;
  std::filesystem::create_directories(options.output, ec);
  if (ec)
  {
    std::cerr << "mimesh: error: " << options.output << ": cannot create the directory ("
              << ec.message() << ")\n";
    return 1;
  }
  nlohmann::json out = { { "file", options.file }, { "size", options.size },
    { "format", options.format }, { "maps", nlohmann::json::array() } };
  for (int k = 0; k < K; ++k)
  {
    vtkMIMeshNormalMapBake* bake = pipeline->GetNormalMapBake(k);
    vtkNew<vtkMIMeshImageWriter> writer;
    writer->SetInputConnection(bake->GetOutputPort());
    writer->SetBitsPerChannel(options.bits);
    const std::string path = MapFile(options, pipeline, k);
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
                << 100.0 * bake->GetInterpolatedFraction() << "% of the texels interpolated, "
                << 100.0 * bake->GetGutterFraction() << "% gutters; bake " << 1000.0 * seconds[k]
                << " ms\n";
    }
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
  AddJsonFlag(command, options.json);
}
}

Subcommand AddBake(CLI::App& app)
{
  return Declare<BakeOptions>(app, "bake",
    "Bake one object-space normal map per input of a .mimesh file (paper section 4.1), over "
    "the atlas of its base faces; the inputs' partitions and parameterizations are derived "
    "again with the defaults of `mimesh build`",
    DeclareBake, RunBake);
}
}
