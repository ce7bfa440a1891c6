// libFuzzer target: the bytes as an OFF file, read by vtkMIMeshOFFReader (IO/Core). A refusal
// is an answer; only a sanitizer finding or a crash is a failure.
#include "vtkMIMeshFuzzSupport.h"
#include "vtkMIMeshOFFReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  return vtkMIMeshFuzz::ReadBytes<vtkMIMeshOFFReader>(
    "input.off", data, size, [](vtkMIMeshOFFReader* reader) { reader->Update(); });
}
