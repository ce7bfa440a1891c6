#include "vtkMIMeshAtomicFile.h"

#include <sys/stat.h>

#include "vtkObjectFactory.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <unistd.h>

vtkStandardNewMacro(vtkMIMeshAtomicFile);

std::string vtkMIMeshAtomicFile::TemporaryName(const std::string& path)
{
  static std::atomic<unsigned> counter{ 0 };
  return path + ".tmp." + std::to_string(static_cast<long>(::getpid())) + "." +
    std::to_string(counter++);
}

bool vtkMIMeshAtomicFile::Commit(
  const std::string& temporary, const std::string& path, std::string* error)
{
  // A device or a pipe (/dev/null, /dev/stdout, a FIFO) is written into, not replaced.
  struct stat target;
  if (::stat(path.c_str(), &target) == 0 && !S_ISREG(target.st_mode) && !S_ISDIR(target.st_mode))
  {
    std::ifstream in(temporary, std::ios::binary);
    std::ofstream out(path, std::ios::binary);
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
  if (std::rename(temporary.c_str(), path.c_str()) == 0)
  {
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
      Discard(temporary);
      if (error)
      {
        *error = path + ": cannot write the file";
      }
      return false;
    }
  }
  return Commit(temporary, path, error);
}

void vtkMIMeshAtomicFile::Discard(const std::string& temporary)
{
  std::remove(temporary.c_str());
}
