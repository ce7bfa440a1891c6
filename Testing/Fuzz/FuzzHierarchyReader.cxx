// libFuzzer target: the bytes as a .mimesh file (binary or text: its header line says which),
// read by vtkMIMeshHierarchyReader without checking the input files (there are none).
#include "vtkMIMeshFuzzSupport.h"
#include "vtkMIMeshHierarchyReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  return vtkMIMeshFuzz::ReadBytes<vtkMIMeshHierarchyReader>("input.mimesh", data, size,
    [](vtkMIMeshHierarchyReader* reader)
    {
      reader->CheckInputFilesOff();
      reader->Update();
    });
}
