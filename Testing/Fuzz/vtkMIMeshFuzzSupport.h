/**
 * What every fuzz target shares (Testing/Fuzz/README.md): VTK's messages silenced (a refusal
 * is the expected answer to most inputs, and printing it would slow the fuzzer down), and
 * the input's bytes written to a file in a directory of this process under /tmp, which the
 * target's reader then reads. The directory is removed when the process exits.
 */
#ifndef vtkMIMeshFuzzSupport_h
#define vtkMIMeshFuzzSupport_h

#include "vtkNew.h"
#include "vtkObject.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace vtkMIMeshFuzz
{
/// This process's directory, /tmp/mimesh-fuzz-PID (made, and VTK silenced, on the first call).
inline const std::string& Directory()
{
  static const std::string directory = []
  {
    vtkObject::GlobalWarningDisplayOff();
    const std::string d = "/tmp/mimesh-fuzz-" + std::to_string(getpid());
    std::filesystem::create_directories(d);
    std::atexit(
      []
      {
        std::error_code ignored;
        std::filesystem::remove_all("/tmp/mimesh-fuzz-" + std::to_string(getpid()), ignored);
      });
    return d;
  }();
  return directory;
}

/// Writes `size` bytes to `name` in Directory() and returns the file's path.
inline std::string WriteFile(const std::string& name, const uint8_t* data, size_t size)
{
  const std::string path = Directory() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// The same for a text.
inline std::string WriteFile(const std::string& name, const std::string& text)
{
  return WriteFile(name, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

/// A target's body: the bytes written to `name`, a new Reader given that file name, and `read`
/// called on it (set options, then Update() or Read()); the result is discarded. Returns 0.
template <typename Reader, typename Read>
int ReadBytes(const std::string& name, const uint8_t* data, size_t size, Read read)
{
  const std::string path = WriteFile(name, data, size);
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  read(reader.Get());
  return 0;
}
}

#endif
