// libFuzzer target: the bytes as an input mesh with the extension MIMESH_FUZZ_EXTENSION (obj,
// ply, stl or vtp: one target each), read through the mesh gate, vtkMIMeshReader (IO/Core): OBJ
// and PLY by our own parsers, STL by VTK's reader, VTP by VTK's reader after our pre-check
// (vtkMIMeshVTPCheck), VTK's readers not instrumented; then the gate checks what they return.
#include "vtkMIMeshFuzzSupport.h"
#include "vtkMIMeshReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  return vtkMIMeshFuzz::ReadBytes<vtkMIMeshReader>(
    "input." MIMESH_FUZZ_EXTENSION, data, size, [](vtkMIMeshReader* reader) { reader->Update(); });
}
