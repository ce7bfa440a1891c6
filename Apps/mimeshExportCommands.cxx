// mimesh export: one level of a .mimesh file as a glTF 2.0 mesh with morph targets (.glb, or
// .gltf + .bin) through vtkMIMeshGLTFWriter, for Blender shape keys, three.js and game
// engines; optionally with an animation of the weights along a key sequence (straight, or
// along a path file's paths, sampled); optionally with the base target's tangent-space normal
// map of the level, baked from the inputs, as normalTexture (--normal-map SIZE).
#include "mimeshCommandLine.h"

#include "vtkMIMeshGLTFWriter.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshNormalMapBake.h"
#include "vtkMIMeshPathReader.h"
#include "vtkMIMeshPathSet.h"
#include "vtkMIMeshPipeline.h"
#include "vtkNew.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace mimesh_cli
{
namespace
{
struct ExportOptions
{
  std::string file;
  std::string output;
  int level = 0;
  bool leaves = false; // --level leaves
  std::vector<int> targets;
  std::string align = "similarity";
  bool noNormals = false;
  int texcoords = 0;
  int normalMap = 0; // --normal-map SIZE; 0: none
  std::string weights;
  std::vector<int> animate;
  double seconds = 2.0;
  std::string paths;
  int samples = 8;
  bool dense = false;
  bool json = false;
};

// The path sets of the animation's legs from --paths (a leg the file lacks stays straight).
bool ReadPaths(const ExportOptions& options, vtkMIMeshHierarchy* h, vtkMIMeshPathReader* reader,
  vtkMIMeshGLTFWriter* writer)
{
  reader->SetFileName(options.paths.c_str());
  reader->SetNumberOfBaseVertices(h->GetNumberOfBaseVertices());
  reader->SetNumberOfInputs(h->GetNumberOfInputs());
  if (!reader->Read())
  {
    return false; // the reader has printed its one error
  }
  for (size_t leg = 0; leg + 1 < options.animate.size(); ++leg)
  {
    writer->SetAnimationPaths(
      static_cast<int>(leg), reader->FindPaths(options.animate[leg], options.animate[leg + 1]));
  }
  return true;
}

// Bakes the base target's tangent-space normal map of the level (--normal-map SIZE) through
// the pipeline's bake and hands it to the writer; false when the pipeline refuses (an input of
// the MIMesh missing or changed, a size the atlas refuses: it has printed its one error).
bool BakeNormalMap(const ExportOptions& options, vtkMIMeshHierarchy* h, vtkMIMeshPipeline* pipeline,
  vtkMIMeshGLTFWriter* writer)
{
  const int k = options.targets.empty() ? 0 : options.targets[0];
  if (k < 0 || k >= h->GetNumberOfInputs())
  {
    return true; // the writer refuses the target
  }
  if (!pipeline->BuildInputsFromMIMesh())
  {
    return false;
  }
  vtkMIMeshNormalMapBake* bake = pipeline->GetNormalMapBake(k);
  bake->SetSize(options.normalMap);
  bake->SetSpace(vtkMIMeshNormalMapBake::TANGENT);
  bake->SetLevel(std::max(options.level, 0));
  if (!pipeline->UpdateInput(k) || !pipeline->UpdateNormalMap(k))
  {
    return false;
  }
  writer->SetNormalMap(bake->GetOutput(), bake->GetTangentLevel());
  return true;
}

int RunExport(const ExportOptions& options)
{
  std::vector<double> weights;
  std::string error;
  if (!options.weights.empty() && !ParseWeights(options.weights, weights, error))
  {
    std::cerr << "mimesh: error: " << error << "\n";
    return 2;
  }
  if (options.normalMap != 0 && (options.normalMap < 64 || options.leaves))
  {
    std::cerr << "mimesh: error: --normal-map "
              << (options.leaves ? "needs a level L, not leaves (the map is baked against L)"
                                 : std::to_string(options.normalMap) +
                                     ": the map's size must be at least 64 texels")
              << "\n";
    return 2;
  }
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetMIMeshFileName(options.file);
  if (!pipeline->UpdateFit())
  {
    return 1; // the reader has printed its one error
  }
  if (OutputIsAnInput(options.output, { options.file }))
  {
    return 1;
  }
  vtkMIMeshHierarchy* h = pipeline->GetMIMeshReader()->GetOutput();
  vtkNew<vtkMIMeshGLTFWriter> writer;
  writer->SetInputConnection(pipeline->GetHierarchyPort());
  writer->SetFileName(options.output.c_str());
  writer->SetLevel(std::max(options.level, 0));
  writer->SetLeaves(options.leaves);
  writer->SetTargets(static_cast<int>(options.targets.size()), options.targets.data());
  writer->SetAlignment(AlignmentFromName(options.align));
  writer->SetNormals(!options.noNormals);
  writer->SetTextureCoordinates(options.texcoords > 0);
  writer->SetAtlasSize(options.texcoords > 0 ? options.texcoords : 512);
  writer->SetDefaultWeights(static_cast<int>(weights.size()), weights.data());
  writer->SetSparseAccessors(!options.dense);
  writer->SetAnimationKeys(static_cast<int>(options.animate.size()), options.animate.data());
  writer->SetAnimationSeconds(options.seconds);
  writer->SetAnimationSamples(options.samples);
  vtkNew<vtkMIMeshPathReader> reader;
  if (!options.paths.empty() && !ReadPaths(options, h, reader, writer))
  {
    return 1;
  }
  if (options.normalMap > 0 && !BakeNormalMap(options, h, pipeline, writer))
  {
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  if (!writer->Write())
  {
    return 1; // the writer has printed its one error; nothing is written
  }
  const double seconds = SecondsSince(start);
  const nlohmann::json out = { { "file", options.output },
    { "level", options.leaves ? nlohmann::json("leaves") : nlohmann::json(options.level) },
    { "vertices", writer->GetNumberOfVertices() }, { "faces", writer->GetNumberOfFaces() },
    { "morph_targets", writer->GetNumberOfMorphTargets() },
    { "sparse_accessors", writer->GetNumberOfSparseAccessors() },
    { "normal_map", options.normalMap }, { "bytes", writer->GetNumberOfBytesWritten() },
    { "seconds", seconds } };
  if (options.json)
  {
    std::cout << JsonText(out) << "\n";
    return 0;
  }
  std::cout << "wrote " << options.output << ": " << writer->GetNumberOfVertices() << " vertices, "
            << writer->GetNumberOfFaces() << " faces, " << writer->GetNumberOfMorphTargets()
            << " morph targets (" << writer->GetNumberOfSparseAccessors() << " sparse accessors), "
            << (options.normalMap > 0 ? "normal map " + std::to_string(options.normalMap) + " x " +
                                          std::to_string(options.normalMap) + ", "
                                      : std::string())
            << writer->GetNumberOfBytesWritten() << " bytes; " << 1000.0 * seconds << " ms\n";
  return 0;
}

void DeclareExport(CLI::App* command, ExportOptions& options)
{
  command->add_option("file", options.file, ".mimesh file")->required()->check(CLI::ExistingFile);
  AddLevelOption(command, options.level, options.leaves,
    "Level L (0: the base mesh), or 'leaves': the adaptive mesh of a local fit")
    ->required();
  command->add_option("-o,--output", options.output, "glTF file to write: .glb, or .gltf (+ .bin)")
    ->required();
  command
    ->add_option("--targets", options.targets,
      "Inputs to write, the first as the base, the others as morph targets (default all)")
    ->delimiter(',');
  command->add_option("--align", options.align, "none, rigid or similarity (onto the base)")
    ->check(CLI::IsMember({ "none", "rigid", "similarity" }))
    ->capture_default_str();
  command->add_flag("--no-normals", options.noNormals, "Write no NORMAL attributes");
  command->add_option("--texcoords", options.texcoords,
    "Write the atlas coordinates of maps of this size (texels; `mimesh bake --size`)");
  command->add_option("--normal-map", options.normalMap,
    "Bake the base target's tangent-space normal map of the level at this size (texels, >= 64) "
    "and write it as the material's normalTexture, with TEXCOORD_0 and TANGENT");
  command
    ->add_option(
      "--weights", options.weights, "Default morph weights, one per morph target (default all 0)")
    ->check(NonEmpty());
  auto* animate = command
                    ->add_option("--animate", options.animate,
                      "Key sequence A,B,C (inputs among the targets): an animation of the weights")
                    ->delimiter(',');
  command->add_option("--seconds", options.seconds, "The animation's length (seconds)")
    ->check(FiniteNumber())
    ->capture_default_str();
  command
    ->add_option("--paths", options.paths,
      "Path file (mimesh paths): legs with edited paths are sampled into extra morph targets")
    ->needs(animate);
  command->add_option("--samples", options.samples, "Samples of a leg with edited paths")
    ->check(CLI::Range(2, 1000))
    ->capture_default_str();
  command->add_flag("--dense", options.dense, "No sparse accessors");
  AddJsonFlag(command, options.json);
}
}

Subcommand AddExport(CLI::App& app)
{
  return Declare<ExportOptions>(app, "export",
    "Write one level of a .mimesh file as glTF 2.0 (.glb or .gltf): the first target as the "
    "mesh, the others as morph targets (Blender shape keys, three.js, game engines)",
    DeclareExport, RunExport);
}
}
