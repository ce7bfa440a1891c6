// libFuzzer target: the bytes as a landmark file (JSON), read by vtkMIMeshLandmarkReader.
#include "vtkMIMeshFuzzSupport.h"
#include "vtkMIMeshLandmarkReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  return vtkMIMeshFuzz::ReadBytes<vtkMIMeshLandmarkReader>(
    "landmarks.json", data, size, [](vtkMIMeshLandmarkReader* reader) { reader->Read(); });
}
