// libFuzzer target: the bytes as a base mesh file (JSON), read by vtkMIMeshBaseMeshReader.
// Two small valid inputs, a.off and b.off (an icosahedron, 12 vertices), are written beside
// it once, so that a file naming them gets past the inputs to the id, triangle, topology and
// mid-point checks (the seeds name them; Testing/Fuzz/README.md).
#include "vtkMIMeshBaseMeshReader.h"
#include "vtkMIMeshFuzzSupport.h"

namespace
{
const char* const Icosahedron = R"(OFF
12 20 0
0 -0.525731 0.850651
0.850651 0 0.525731
0.850651 0 -0.525731
-0.850651 0 -0.525731
-0.850651 0 0.525731
-0.525731 0.850651 0
0.525731 0.850651 0
0.525731 -0.850651 0
-0.525731 -0.850651 0
0 -0.525731 -0.850651
0 0.525731 -0.850651
0 0.525731 0.850651
3 1 2 6
3 1 7 2
3 3 4 5
3 4 3 8
3 6 5 11
3 5 6 10
3 9 10 2
3 10 9 3
3 7 8 9
3 8 7 0
3 11 0 1
3 0 11 4
3 6 2 10
3 1 6 11
3 3 5 10
3 5 4 11
3 2 7 9
3 7 1 0
3 3 9 8
3 4 8 0
)";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool inputsWritten = []
  {
    vtkMIMeshFuzz::WriteFile("a.off", Icosahedron);
    vtkMIMeshFuzz::WriteFile("b.off", Icosahedron);
    return true;
  }();
  (void)inputsWritten;
  return vtkMIMeshFuzz::ReadBytes<vtkMIMeshBaseMeshReader>(
    "base.json", data, size, [](vtkMIMeshBaseMeshReader* reader) { reader->Update(); });
}
