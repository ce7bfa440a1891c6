// mimesh: the command line of MIMesh for VTK. It parses, builds a pipeline from the
// modules, and reports; the algorithms live in Filters/, IO/ and Rendering/. This file holds
// main(): the output window, the subcommands in the order of the help, and the dispatch;
// the subcommands are in the files mimeshCommandLine.h lists.
#include "mimeshCommandLine.h"

#include "vtkLogger.h"
#include "vtkMIMeshMessage.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#ifdef __GLIBC__
#include <malloc.h>
#include <sys/auxv.h>
#endif
#include <cstdlib>
#include <string>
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

// `render`, `plot` and `morph` run in mimesh_render, the same command line linked with the
// offscreen rendering (OSMesa, whose LLVM alone takes about 0.1 s to load): the other subcommands
// start without it.
int RunInRenderingBinary(char** argv)
{
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string binary =
    (ec ? std::filesystem::path(argv[0]) : self).parent_path() / "mimesh_render";
  execv(binary.c_str(), argv);
  std::cerr << "mimesh: error: " << argv[1] << " runs " << binary
            << ", which could not be started (" << std::strerror(errno) << ")\n";
  return 1;
}

#ifdef __GLIBC__
// The stages of a large input touch hundreds of megabytes, much of it in new arrays: in 4 KiB
// pages that is one page fault per page, and one TLB entry. glibc's tunable
// glibc.malloc.hugetlb=1 makes malloc ask for transparent huge pages (madvise) for its heap,
// which the kernel then maps 2 MiB at a time where it allows them (THP "always" or
// "madvise"). Tunables are read only when a process starts, so the program starts itself
// again, once, with it set (about 0.02 s): on the 1.5M-face build to M5, 3 times fewer page
// faults and 10% less time; on the quadrupeds the restart costs about what they gain
// (Testing/Benchmarks/README.md, "Start-up"). Nothing is done where the kernel gives no huge pages ("never"), for a setuid
// start (glibc ignores tunables there), or when GLIBC_TUNABLES names the tunable already (a
// user turns it off with glibc.malloc.hugetlb=0; the restarted process sees it too).
void RestartWithHugePages(char** argv)
{
  const char* given = std::getenv("GLIBC_TUNABLES");
  const std::string tunables = given ? given : "";
  if (getauxval(AT_SECURE) != 0 || tunables.find("glibc.malloc.hugetlb") != std::string::npos)
  {
    return;
  }
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  if (!std::getline(mode, modes) ||
      (modes.find("[always]") == std::string::npos && modes.find("[madvise]") == std::string::npos))
  {
    return;
  }
  const std::string value =
    (tunables.empty() ? "" : tunables + ":") + std::string("glibc.malloc.hugetlb=1");
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) == 0)
  {
    execv("/proc/self/exe", argv); // returns only when it failed: go on without
  }
}
#endif
}

int main(int argc, char** argv)
{
#ifdef __GLIBC__
  RestartWithHugePages(argv);
  // A large input's stages allocate and free arrays of tens of megabytes over and over. By
  // default glibc maps each from the kernel and gives it back when freed, so every new one
  // page-faults in zeroed memory again; kept in the heap, they are reused. On the 1.5M-face
  // build: 9% less time, the same peak (Testing/Benchmarks/README.md, "Start-up"). The build's
  // explicit malloc_trim still returns what the inputs' branches freed.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // The heap grows by at least 64 MiB at a time (M_TOP_PAD; glibc's default is 128 KiB), so
  // that each growth holds whole 2 MiB huge pages for the kernel to map (above): on the
  // 1.5M-face build 7 times fewer page faults again and 8% less time; the quadrupeds' peak
  // grows by 1.6 MiB (memory is resident only where touched).
  mallopt(M_TOP_PAD, 64 << 20);
#endif
  vtkNew<CommandLineOutputWindow> output;
  vtkOutputWindow::SetInstance(output);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // messages come through `output`

  CLI::App app{ "mimesh: multiresolution interpolation meshes for 3D morphing (VTK)" };
  app.require_subcommand(1);
  app.set_version_flag("--version", "mimesh 0.1.0");
  using namespace mimesh_cli;
  const Subcommand subcommands[] = { AddCheck(app), AddRender(app), AddBuild(app), AddInfo(app),
    AddExtract(app), AddError(app), AddLandmarks(app), AddBase(app), AddPartition(app),
    AddPlot(app), AddPaths(app), AddMorph(app), AddInspect(app), AddBake(app), AddExport(app) };
  CLI11_PARSE(app, argc, argv);
  for (const Subcommand& subcommand : subcommands)
  {
    if (subcommand.Command->parsed())
    {
      if (!subcommand.Run)
      {
        return RunInRenderingBinary(argv);
      }
      // No exception escapes: what a library or the standard library throws (a number out of
      // range, a file system error) is one line and a failed exit, never an abort.
      try
      {
        return subcommand.Run();
      }
      catch (const std::exception& e)
      {
        std::cerr << "mimesh: error: " << subcommand.Command->get_name() << ": " << e.what()
                  << "\n";
        return 1;
      }
    }
  }
  return 1;
}
