#include "vtkMIMeshAtomicFile.h"

#include <csignal>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "vtkObjectFactory.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <system_error>

vtkStandardNewMacro(vtkMIMeshAtomicFile);

namespace
{
namespace fs = std::filesystem;

// The temporaries being written, for the signal handler to remove: a fixed table, since a
// handler may neither allocate nor lock. A slot is free (0), being filled (1) or live (2).
constexpr int Slots = 64;
constexpr size_t NameSize = 4096;
struct Slot
{
  std::atomic<int> State{ 0 };
  char Name[NameSize];
};
Slot Live[Slots];

extern "C" void RemoveTemporariesAndDie(int sig)
{
  for (Slot& s : Live)
  {
    if (s.State.load() == 2)
    {
      ::unlink(s.Name); // async-signal-safe
    }
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// SIGINT, SIGTERM and SIGHUP remove the live temporaries, then end the process as they would
// have; a handler someone else installed (Python's SIGINT) is left alone.
void InstallHandlers()
{
  static std::once_flag once;
  std::call_once(once,
    []
    {
      for (int sig : { SIGINT, SIGTERM, SIGHUP })
      {
        struct sigaction old;
        if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL &&
            !(old.sa_flags & SA_SIGINFO))
        {
          struct sigaction action = {};
          action.sa_handler = RemoveTemporariesAndDie;
          sigemptyset(&action.sa_mask);
          ::sigaction(sig, &action, nullptr);
        }
      }
    });
}

void Track(const std::string& name)
{
  InstallHandlers();
  if (name.size() >= NameSize)
  {
    return; // too long to track; removed on failure as always, not on a signal
  }
  for (Slot& s : Live)
  {
    int expected = 0;
    if (s.State.compare_exchange_strong(expected, 1))
    {
      std::memcpy(s.Name, name.c_str(), name.size() + 1);
      s.State.store(2);
      return;
    }
  }
}

void Untrack(const std::string& name)
{
  for (Slot& s : Live)
  {
    int expected = 2;
    if (s.State.load() == 2 && name == s.Name && s.State.compare_exchange_strong(expected, 1))
    {
      s.State.store(0);
      return;
    }
  }
}

// The file `path` names once symbolic links are followed (a dangling link: the file it would
// create); `path` itself when it is no link.
fs::path Resolve(const std::string& path)
{
  fs::path p(path);
  for (int hops = 0; hops < 40; ++hops)
  {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec)))
    {
      return p;
    }
    const fs::path target = fs::read_symlink(p, ec);
    if (ec)
    {
      return p;
    }
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  return p;
}

// Whether `path` exists and is something written into rather than replaced: a device, a pipe
// or a socket.
bool IsSpecial(const fs::path& path)
{
  struct stat target;
  return ::stat(path.c_str(), &target) == 0 && !S_ISREG(target.st_mode) && !S_ISDIR(target.st_mode);
}

// Removes the temporaries of `file` (NAME.tmp.PID.N...) left in its directory by processes
// that no longer run (killed by SIGKILL, say).
void RemoveStaleTemporaries(const fs::path& file)
{
  const std::string prefix = file.filename().string() + ".tmp.";
  std::error_code ec;
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
  {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0)
    {
      continue;
    }
    char* rest = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &rest, 10);
    if (pid > 0 && rest && *rest == '.' && pid != static_cast<long>(::getpid()) &&
        ::kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH)
    {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}
}

std::string vtkMIMeshAtomicFile::TemporaryName(const std::string& path, const std::string& suffix)
{
  static std::atomic<unsigned> counter{ 0 };
  const fs::path file = Resolve(path);
  const std::string tail = ".tmp." + std::to_string(static_cast<long>(::getpid())) + "." +
                           std::to_string(counter++) + suffix;
  std::string name;
  if (IsSpecial(file))
  {
    // Written into at the end: the data waits in the temporary directory, not beside a device
    // (which may be in a directory nobody may write, /dev).
    std::error_code ec;
    fs::path dir = fs::temp_directory_path(ec);
    name = ((ec ? fs::path("/tmp") : dir) / (file.filename().string() + tail)).string();
  }
  else
  {
    RemoveStaleTemporaries(file);
    name = file.string() + tail;
  }
  Track(name);
  return name;
}

bool vtkMIMeshAtomicFile::Commit(
  const std::string& temporary, const std::string& path, std::string* error)
{
  const fs::path file = Resolve(path);
  // A device or a pipe (/dev/null, /dev/stdout, a FIFO) is written into, not replaced.
  if (IsSpecial(file))
  {
    std::ifstream in(temporary, std::ios::binary);
    std::ofstream out(file, std::ios::binary);
    out << in.rdbuf();
    out.close();
    const bool ok = static_cast<bool>(out);
    Discard(temporary);
    if (!ok && error)
    {
      *error = path + ": cannot write to it";
    }
    return ok;
  }
  // A file replaced keeps its permissions.
  struct stat old;
  if (::stat(file.c_str(), &old) == 0 && S_ISREG(old.st_mode))
  {
    ::chmod(temporary.c_str(), old.st_mode & 07777);
  }
  if (std::rename(temporary.c_str(), file.c_str()) == 0)
  {
    Untrack(temporary);
    return true;
  }
  const int code = errno;
  Discard(temporary);
  if (error)
  {
    *error = path + ": cannot write the file (" + std::strerror(code) + ")";
  }
  return false;
}

bool vtkMIMeshAtomicFile::WriteText(
  const std::string& path, const std::string& text, std::string* error)
{
  const std::string temporary = TemporaryName(path);
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    if (!out)
    {
      const int code = errno;
      Discard(temporary);
      if (error)
      {
        *error = path + ": cannot write the file (" +
                 (code ? std::strerror(code) : "the write failed") + ")";
      }
      return false;
    }
  }
  return Commit(temporary, path, error);
}

void vtkMIMeshAtomicFile::Discard(const std::string& temporary)
{
  std::remove(temporary.c_str());
  Untrack(temporary);
}
