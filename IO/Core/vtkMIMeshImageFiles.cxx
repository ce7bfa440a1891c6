#include "vtkMIMeshImageFiles.h"

#include "vtkMIMeshImageFilesTable.h"

#include <dlfcn.h>

#include <atomic>
#include <mutex>

namespace
{
std::once_flag LoadOnce;
std::atomic<const vtkMIMeshImageFilesTable*> Table{ nullptr }; // set once, by Load
std::string LoadError;

// The directory of the library this function is in (libMIMeshIOCore), with its slash; "" if
// unknown.
std::string OwnDirectory()
{
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&OwnDirectory), &info) == 0 || !info.dli_fname)
  {
    return "";
  }
  const std::string path = info.dli_fname;
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

void Load()
{
  const std::string path = OwnDirectory() + VTK_MIMESH_IMAGE_FILES_LIBRARY;
  void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library)
  {
    const char* why = dlerror();
    LoadError = "OpenImageIO is not available: cannot load " + path + " (" +
                (why ? why : "unknown reason") + ")";
    return;
  }
  using GetTable = const vtkMIMeshImageFilesTable* (*)();
  auto get = reinterpret_cast<GetTable>(dlsym(library, VTK_MIMESH_IMAGE_FILES_TABLE));
  const vtkMIMeshImageFilesTable* table = get ? get() : nullptr;
  if (!table || table->Version != vtkMIMeshImageFilesTable::CurrentVersion)
  {
    LoadError =
      "OpenImageIO is not available: " + path + " is not the image library of this build of MIMesh";
    return; // the library stays loaded: unloading C++ libraries is not safe
  }
  Table = table;
}

// The table, or null with `error` set.
const vtkMIMeshImageFilesTable* Get(std::string& error)
{
  std::call_once(LoadOnce, Load);
  const vtkMIMeshImageFilesTable* table = Table;
  if (!table)
  {
    error = LoadError;
  }
  return table;
}
} // namespace

namespace vtkMIMeshImageFiles
{
bool Write(const std::string& format, const std::string& file, const unsigned char* pixels,
  int width, int height, int channels, int bitsPerChannel, std::string& error)
{
  const vtkMIMeshImageFilesTable* t = Get(error);
  return t && t->Write(format, file, pixels, width, height, channels, bitsPerChannel, error);
}

bool EncodePNG(
  const unsigned char* rgb, int width, int height, std::string& bytes, std::string& error)
{
  const vtkMIMeshImageFilesTable* t = Get(error);
  return t && t->EncodePNG(rgb, width, height, bytes, error);
}

bool Inspect(const std::string& file, int& width, int& height, int& channels, std::string& error)
{
  const vtkMIMeshImageFilesTable* t = Get(error);
  return t && t->Inspect(file, width, height, channels, error);
}

bool Read(const std::string& file, int& width, int& height, int& channels,
  std::vector<unsigned char>& rgb, std::string& format, std::string& compression,
  std::string& error)
{
  const vtkMIMeshImageFilesTable* t = Get(error);
  return t && t->Read(file, width, height, channels, rgb, format, compression, error);
}

bool Compare(const unsigned char* a, int channelsOfA, const unsigned char* b, int width, int height,
  float tolerance, unsigned char* difference, long long& failing, double& largest,
  std::string& error)
{
  const vtkMIMeshImageFilesTable* t = Get(error);
  return t && t->Compare(
                a, channelsOfA, b, width, height, tolerance, difference, failing, largest, error);
}

bool IsLoaded()
{
  return Table != nullptr;
}
} // namespace vtkMIMeshImageFiles
