// What the files of the mimesh command line share: how a subcommand is declared and run,
// and the few helpers several subcommands use. Each subcommand parses its options, calls
// the library (a vtkMIMeshPipeline for anything MIMesh) and prints; the algorithms live in
// Filters/, IO/ and Rendering/.
//
// The files: mimesh.cxx (main: the subcommands in the order of the help, and the dispatch),
// mimeshMeshCommands.cxx (check, render, landmarks), mimeshBuildCommands.cxx (base, partition,
// build), mimeshFileCommands.cxx (info, extract, error, plot on a .mimesh file),
// mimeshMorphCommands.cxx (paths, morph, inspect), mimeshBakeCommands.cxx (bake: the normal maps),
// mimeshExportCommands.cxx (export: glTF 2.0 with morph targets). All are compiled
// twice: with MIMESH_CLI_RENDERING=1 into mimesh_render, with 0 into mimesh, which runs
// `render`, `plot`, `landmarks` and the others that draw by executing mimesh_render.
#ifndef mimeshCommandLine_h
#define mimeshCommandLine_h

#include "vtkMIMeshReader.h"
#include "vtkSmartPointer.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json_fwd.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkCommand;
class vtkMIMeshHierarchy;
class vtkObject;

namespace mimesh_cli
{
/// A subcommand: its parser, the options it parses into, and what runs it once it is parsed
/// (exit status). An empty Run means the subcommand runs in mimesh_render (see mimesh.cxx).
struct Subcommand
{
  CLI::App* Command = nullptr;
  std::shared_ptr<void> Options;
  std::function<int()> Run;
};

///@{
/// Each adds one subcommand (its options) to `app`; main() adds them in the order of the help.
Subcommand AddCheck(CLI::App& app);
Subcommand AddRender(CLI::App& app);
Subcommand AddLandmarks(CLI::App& app);
Subcommand AddBuild(CLI::App& app);
Subcommand AddInfo(CLI::App& app);
Subcommand AddExtract(CLI::App& app);
Subcommand AddError(CLI::App& app);
Subcommand AddBase(CLI::App& app);
Subcommand AddPartition(CLI::App& app);
Subcommand AddPlot(CLI::App& app);
Subcommand AddPaths(CLI::App& app);
Subcommand AddMorph(CLI::App& app);
Subcommand AddInspect(CLI::App& app);
Subcommand AddBake(CLI::App& app);
Subcommand AddExport(CLI::App& app);
///@}

/// Adds subcommand `name` to `app`: `declare` adds its options, `run` (null: run in
/// mimesh_render) runs it on them.
template <typename Options>
Subcommand Declare(CLI::App& app, const std::string& name, const std::string& description,
  void (*declare)(CLI::App*, Options&), int (*run)(const Options&))
{
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(name, description);
  declare(command, *options);
  Subcommand subcommand{ command, options, {} };
  if (run)
  {
    subcommand.Run = [options, run] { return run(*options); };
  }
  return subcommand;
}

/// The --json flag every subcommand has.
inline void AddJsonFlag(CLI::App* command, bool& json)
{
  command->add_flag("--json", json, "Machine-readable output");
}

/// One reader per file, each connected to `consumer`'s input port `port`; the readers live as
/// long as the returned vector.
std::vector<vtkSmartPointer<vtkMIMeshReader>> ConnectReaders(
  vtkAlgorithm* consumer, const std::vector<std::string>& files, int port = 0);

/// The input files a MIMesh names (field data vtkMIMeshArrayNames::InputFiles()), in the order k.
std::vector<std::string> InputFiles(vtkMIMeshHierarchy* h);

/// "0.2,0.3,0.5" -> weights; false (with a message) for anything that is not numbers.
bool ParseWeights(const std::string& text, std::vector<double>& weights, std::string& error);

/// "800x600" -> 800, 600: WIDTHxHEIGHT, each 1 to 8192 (vtkMIMeshRenderImage's range); false
/// for anything else.
bool ParseImageSize(const std::string& text, int& width, int& height);

/// "none", "rigid" or "similarity" -> vtkMIMeshExtractLevel's Alignment.
int AlignmentFromName(const std::string& name);

/// Adds `--level` to `command`: a level L >= 0 of a .mimesh file, or `leaves` (the adaptive
/// mesh of a local fit: vtkMIMeshExtractLevel's Leaves), into `level` (-1 for leaves) and
/// `leaves`. Anything else is refused by the parser, naming the value.
CLI::Option* AddLevelOption(CLI::App* command, int& level, bool& leaves, const std::string& help);

/// Whether `output` is the same file as one of `inputs` (same device and inode, whatever the
/// names; a file that does not exist yet is none). If so prints one error naming both.
bool OutputIsAnInput(const std::string& output, const std::vector<std::string>& inputs);

///@{
/// Option checks CLI11 lacks: a value that is not empty, a number that is finite (CLI::Range
/// lets NaN through, since every comparison with it is false), a count from 0 (an input's
/// index, a level: CLI::NonNegativeNumber's refusal names a range up to the largest double),
/// `what` naming it in the refusal ("an input's index (0 for the first input, 1, 2, ...)").
CLI::Validator NonEmpty();
CLI::Validator FiniteNumber();
CLI::Validator CountFromZero(const std::string& what);
/// CountFromZero for an input's index (--target).
CLI::Validator InputIndex();
///@}

/// `value` as JSON text (indented by 2) for --json: always valid UTF-8, since every byte of its
/// strings (file names, echoed file contents) that is not part of valid UTF-8 is written as the
/// four characters \xHH instead (a file name in another encoding stays readable).
std::string JsonText(const nlohmann::json& value);

/**
 * A progress bar on stderr for the algorithms it watches (their ProgressEvent), drawn only
 * when stderr is a terminal and `enabled` (--json output has none): "LABEL [####    ]  42%",
 * followed by the algorithm's progress text when it sets one.
 * The line is ended when the bar goes out of scope.
 */
class ProgressBar
{
public:
  ProgressBar(const std::string& label, bool enabled);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  void Watch(vtkObject* algorithm);

private:
  std::string Label;
  bool Terminal;
  bool Drawn = false;
  vtkSmartPointer<vtkCommand> Callback; // a vtkCallbackCommand
};

/// Creates directory `dir` (and its parents) unless it exists; false, with one error naming it
/// and the reason, when it cannot.
bool MakeDirectory(const std::string& dir);

/// Seconds since `start` (steady clock).
double SecondsSince(std::chrono::steady_clock::time_point start);
}

#endif
