// The base interpolation mesh file: reading, writing, the round trip, and every
// validation error with its message.
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseMeshReader.h"
#include "vtkMIMeshBaseMeshWriter.h"
#include "vtkMIMeshReader.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace mimesh_test;
namespace fs = std::filesystem;

namespace
{
// An octahedron (+x, -x, +y, -y, +z, -z), outward, on cow, bull and triceratops.
const char* const OctahedronVertices = R"(
    {"name": "right", "ids": [0, 10, 20]},
    [100, 110, 120],
    {"name": "top", "ids": [200, 210, 220]},
    [300, 310, 320],
    [400, 410, 420],
    [500, 510, 520])";
const char* const OctahedronTriangles = R"(
    [0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
    [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5])";

std::string Inputs(const std::vector<std::string>& names)
{
  std::string s;
  for (const auto& n : names)
  {
    s += (s.empty() ? "\"" : ", \"") + Mesh(n) + "\"";
  }
  return "[" + s + "]";
}

std::string BaseText(const std::string& vertices = OctahedronVertices,
  const std::string& triangles = OctahedronTriangles, const std::string& extra = "",
  const std::string& inputs = Inputs({ "cow", "bull", "triceratops" }))
{
  return "{\n  \"format\": \"mimesh-base\",\n  \"version\": 1,\n  // comments are allowed\n"
         "  \"inputs\": " +
    inputs + ",\n  \"vertices\": [" + vertices + "],\n  \"triangles\": [" + triangles + "]" + extra +
    "\n}\n";
}

struct ReadResult
{
  int Status;
  std::string Error;
  std::vector<std::string> Errors;
  vtkSmartPointer<vtkPolyData> Base;
};

ReadResult ReadBase(const std::string& file, int positionInput = 0)
{
  vtkNew<vtkMIMeshBaseMeshReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetPositionInput(positionInput);
  MessageCollector messages(reader);
  const int status = reader->GetExecutive()->Update();
  return { status, reader->GetLastError(), messages.Errors, reader->GetOutput() };
}

// Writes `text` to a fresh file and returns the reader's error (empty if none).
std::string ErrorFor(const std::string& text, int positionInput = 0)
{
  static int counter = 0;
  const std::string file = ScratchDirectory() + "/base" + std::to_string(counter++) + ".json";
  WriteText(file, text);
  const ReadResult r = ReadBase(file, positionInput);
  EXPECT_EQ(r.Status, r.Error.empty() ? 1 : 0);
  EXPECT_EQ(r.Errors.size(), r.Error.empty() ? 0u : 1u) << "exactly one error";
  if (!r.Error.empty())
  {
    EXPECT_EQ(r.Base->GetNumberOfPoints(), 0) << "nothing passes a refusal";
    const std::string prefix = file + ": ";
    EXPECT_EQ(r.Error.compare(0, prefix.size(), prefix), 0) << r.Error;
    return r.Error.substr(prefix.size());
  }
  return "";
}

std::string ReadText(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
} // namespace

TEST(BaseMesh, ReadsTheOctahedron)
{
  const std::string file = ScratchDirectory() + "/octahedron.json";
  WriteText(file, BaseText());
  const ReadResult r = ReadBase(file);
  ASSERT_EQ(r.Error, "");
  EXPECT_EQ(r.Base->GetNumberOfPoints(), 6);
  EXPECT_EQ(r.Base->GetNumberOfPolys(), 8);
  auto* ids = vtkIdTypeArray::SafeDownCast(
    r.Base->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  ASSERT_NE(ids, nullptr);
  EXPECT_EQ(ids->GetNumberOfComponents(), 3);
  EXPECT_EQ(ids->GetTypedComponent(5, 0), 500);
  EXPECT_EQ(ids->GetTypedComponent(5, 2), 520);
  auto* names = vtkStringArray::SafeDownCast(
    r.Base->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::VertexName()));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(0), "right");
  EXPECT_EQ(names->GetValue(1), "");
  auto* files = vtkStringArray::SafeDownCast(
    r.Base->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
  ASSERT_NE(files, nullptr);
  ASSERT_EQ(files->GetNumberOfValues(), 3);
  EXPECT_EQ(files->GetValue(1), Mesh("bull"));
  // Points are the corresponding vertices on input 0 (cow), or on the input asked for.
  double p[3];
  r.Base->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[0], 0.281526);
  const ReadResult onBull = ReadBase(file, 1);
  ASSERT_EQ(onBull.Error, "");
  vtkNew<vtkMIMeshReader> bull;
  bull->SetFileName(Mesh("bull").c_str());
  bull->Update();
  double q[3];
  bull->GetOutput()->GetPoint(10, q);
  onBull.Base->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[0], q[0]);
  EXPECT_DOUBLE_EQ(p[2], q[2]);
}

TEST(BaseMesh, RoundTripLosesNothing)
{
  const std::string dir = ScratchDirectory();
  const std::string first = dir + "/first.json";
  WriteText(first,
    BaseText(OctahedronVertices, OctahedronTriangles,
      ",\n  \"midpoints\": [{\"edge\": [0, 2], \"input\": 1, \"vertices\": [7, 8]},"
      " {\"edge\": [4, 1], \"input\": 0, \"vertices\": [9]}]"));
  const ReadResult a = ReadBase(first);
  ASSERT_EQ(a.Error, "");

  fs::create_directories(dir + "/elsewhere");
  const std::string second = dir + "/elsewhere/second.json";
  vtkNew<vtkMIMeshBaseMeshWriter> writer;
  writer->SetInputData(a.Base);
  writer->SetFileName(second.c_str());
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  const std::string text = ReadText(second);
  // Paths are written relative to the new file.
  EXPECT_NE(text.find("\"" + fs::path(Mesh("cow")).lexically_relative(dir + "/elsewhere").string() + "\""),
    std::string::npos)
    << text;

  const ReadResult b = ReadBase(second);
  ASSERT_EQ(b.Error, "");
  ASSERT_EQ(b.Base->GetNumberOfPoints(), a.Base->GetNumberOfPoints());
  ASSERT_EQ(b.Base->GetNumberOfPolys(), a.Base->GetNumberOfPolys());
  for (const char* name : { vtkMIMeshArrayNames::CorrespondingVertex() })
  {
    auto* x = vtkIdTypeArray::SafeDownCast(a.Base->GetPointData()->GetAbstractArray(name));
    auto* y = vtkIdTypeArray::SafeDownCast(b.Base->GetPointData()->GetAbstractArray(name));
    ASSERT_TRUE(x && y);
    for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
    {
      EXPECT_EQ(x->GetValue(i), y->GetValue(i));
    }
  }
  auto* ma = vtkIdTypeArray::SafeDownCast(a.Base->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::EdgeMidPoints()));
  auto* mb = vtkIdTypeArray::SafeDownCast(b.Base->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::EdgeMidPoints()));
  ASSERT_TRUE(ma && mb);
  ASSERT_EQ(ma->GetNumberOfTuples(), 3);
  ASSERT_EQ(mb->GetNumberOfTuples(), 3);
  for (vtkIdType i = 0; i < ma->GetNumberOfValues(); ++i)
  {
    EXPECT_EQ(ma->GetValue(i), mb->GetValue(i));
  }
  EXPECT_EQ(ma->GetTypedComponent(2, 0), 4); // the edge keeps its written direction (4 to 1)
  auto* na = vtkStringArray::SafeDownCast(a.Base->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::VertexName()));
  auto* nb = vtkStringArray::SafeDownCast(b.Base->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::VertexName()));
  for (vtkIdType i = 0; i < 6; ++i)
  {
    EXPECT_EQ(na->GetValue(i), nb->GetValue(i));
  }
  for (vtkIdType f = 0; f < 8; ++f)
  {
    vtkIdType n1, n2;
    const vtkIdType *p1, *p2;
    a.Base->GetPolys()->GetCellAtId(f, n1, p1);
    b.Base->GetPolys()->GetCellAtId(f, n2, p2);
    ASSERT_EQ(n1, 3);
    ASSERT_EQ(n2, 3);
    EXPECT_TRUE(p1[0] == p2[0] && p1[1] == p2[1] && p1[2] == p2[2]) << "triangle " << f;
  }
  // Writing what was read gives the same text again.
  const std::string third = dir + "/elsewhere/third.json";
  writer->SetInputData(b.Base);
  writer->SetFileName(third.c_str());
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_EQ(ReadText(third), text);
}

TEST(BaseMesh, RelativeInputPaths)
{
  const std::string dir = ScratchDirectory();
  const std::string rel = fs::path(Mesh("cow")).lexically_relative(dir).string();
  const std::string relBull = fs::path(Mesh("bull")).lexically_relative(dir).string();
  const std::string file = dir + "/relative.json";
  WriteText(file,
    BaseText("[0, 10], [100, 110], [200, 210], [300, 310], [400, 410], [500, 510]",
      OctahedronTriangles, "", "[\"" + rel + "\", \"" + relBull + "\"]"));
  const ReadResult r = ReadBase(file);
  ASSERT_EQ(r.Error, "");
  auto* files = vtkStringArray::SafeDownCast(r.Base->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
  EXPECT_EQ(files->GetValue(0), Mesh("cow"));
}

TEST(BaseMesh, FileLevelErrors)
{
  EXPECT_EQ(ErrorFor("{\"format\": \"mimesh-base\",\n \"version\": }"),
    "not valid JSON at line 2, column 13: syntax error while parsing value - unexpected '}'; "
    "expected '[', '{', or a literal");
  EXPECT_EQ(ErrorFor("[1, 2]"), "expected a JSON object with 'inputs', 'vertices' and 'triangles'");
  EXPECT_EQ(ErrorFor("{\"format\": \"obj\"}"),
    "not a base interpolation mesh: 'format' must be \"mimesh-base\"");
  EXPECT_EQ(ErrorFor("{\"format\": \"mimesh-base\", \"version\": 2}"),
    "version 2 is newer than this reader, which reads version 1");
  // A version beyond 32 bits is not narrowed to one this reader reads (2^32 + 1 is not 1).
  EXPECT_EQ(ErrorFor("{\"format\": \"mimesh-base\", \"version\": 4294967297}"),
    "version 4294967297 is newer than this reader, which reads version 1");
  EXPECT_EQ(ErrorFor("{\"format\": \"mimesh-base\", \"version\": 18446744073709551615}"),
    "version 18446744073709551615 is newer than this reader, which reads version 1");
  for (const char* bad : { "0", "-1", "-4294967295", "1.0", "\"1\"" })
  {
    EXPECT_EQ(ErrorFor(std::string("{\"format\": \"mimesh-base\", \"version\": ") + bad + "}"),
      "'version' must be a positive integer")
      << bad;
  }
  EXPECT_EQ(ErrorFor("{\"format\": \"mimesh-base\", \"version\": 1}"), "the file has no 'inputs'");
  EXPECT_EQ(ErrorFor(BaseText(OctahedronVertices, OctahedronTriangles, "", Inputs({ "cow" }))),
    "'inputs' must list at least 2 mesh files (the method morphs K >= 2)");
  const std::string missing = ReadBase("/nonexistent/base.json").Error;
  EXPECT_EQ(missing, "/nonexistent/base.json: cannot open the file");
}

TEST(BaseMesh, InputErrors)
{
  EXPECT_EQ(ErrorFor(BaseText(OctahedronVertices, OctahedronTriangles, "",
              "[\"" + Mesh("cow") + "\", \"/nonexistent/bull.off\", \"" + Mesh("triceratops") + "\"]")),
    "input 1 (/nonexistent/bull.off): /nonexistent/bull.off: cannot open the file");
  EXPECT_EQ(ErrorFor(BaseText(OctahedronVertices, OctahedronTriangles, "", Inputs({ "cow", "elk", "bull" }))),
    "input 1 (" + Mesh("elk") + "): elk.off: genus 1, the method needs genus 0");
  EXPECT_EQ(ErrorFor(BaseText(OctahedronVertices, OctahedronTriangles, "", Inputs({ "cow", "mushroom", "bull" }))),
    "input 1 (" + Mesh("mushroom") +
      "): mushroom.off: 64 boundary edges in 1 loop (first: edge 137-2048), the method needs a closed surface");
  EXPECT_EQ(ErrorFor(BaseText(), 5), "PositionInput 5 is not an input (there are 3)");
}

TEST(BaseMesh, VertexErrors)
{
  auto withVertices = [](const std::string& v) { return ErrorFor(BaseText(v)); };
  EXPECT_EQ(withVertices("[0, 10, 20], [1, 11, 21], [2, 12, 22]"),
    "'vertices' must list at least 4 base vertices (a tetrahedron)");
  EXPECT_EQ(withVertices("[0, 10, 20], [1, 11, 21], [2, 12], [3, 13, 23], [4, 14, 24], [5, 15, 25]"),
    "vertex 2 has 2 ids, but there are 3 inputs");
  EXPECT_EQ(withVertices("[0, 10, 20], [1, 11, 99999], [2, 12, 22], [3, 13, 23], [4, 14, 24], [5, 15, 25]"),
    "vertex 1: id 99999 on input 2 (" + Mesh("triceratops") + ") is out of range (the mesh has 2832 vertices)");
  EXPECT_EQ(withVertices("[0, 10, 20], [1, -1, 21], [2, 12, 22], [3, 13, 23], [4, 14, 24], [5, 15, 25]"),
    "vertex 1: id -1 on input 1 (" + Mesh("bull") + ") is out of range (the mesh has 6200 vertices)");
  EXPECT_EQ(withVertices("[0, 10, 20], [1, 11, 21], [2, \"a\", 22], [3, 13, 23], [4, 14, 24], [5, 15, 25]"),
    "vertex 2: the id on input 1 (" + Mesh("bull") + ") must be an integer, found \"a\"");
  EXPECT_EQ(withVertices("[0, 10, 20], [1, 11, 21], [2, 12, 22], [3, 13, 23], [4, 11, 24], [5, 15, 25]"),
    "vertices 1 and 4 both sit on vertex 11 of input 1 (" + Mesh("bull") + ")");
  EXPECT_EQ(withVertices("[0, 10, 20], {\"name\": 3, \"ids\": [1, 11, 21]}, [2, 12, 22], [3, 13, 23], [4, 14, 24], [5, 15, 25]"),
    "vertex 1: 'name' must be a string");
  EXPECT_EQ(withVertices("[0, 10, 20], {\"name\": \"x\"}, [2, 12, 22], [3, 13, 23], [4, 14, 24], [5, 15, 25]"),
    "vertex 1 has no 'ids'");
  EXPECT_EQ(withVertices("[0, 10, 20], 7, [2, 12, 22], [3, 13, 23], [4, 14, 24], [5, 15, 25]"),
    "vertex 1 must be a list of one vertex id per input, or an object with 'ids'");
}

TEST(BaseMesh, TriangleAndTopologyErrors)
{
  auto withTriangles = [](const std::string& t, const std::string& v = OctahedronVertices) {
    return ErrorFor(BaseText(v, t));
  };
  EXPECT_EQ(withTriangles("[0, 2, 4], [2, 1, 4], [1, 3, 4]"), "'triangles' must list at least 4 base triangles");
  EXPECT_EQ(withTriangles("[0, 2, 4], [2, 1, 4], [1, 3], [3, 0, 4], [2, 0, 5]"),
    "triangle 2 must be a list of 3 base vertex indices");
  EXPECT_EQ(withTriangles("[0, 2, 4], [2, 1, 9], [1, 3, 4], [3, 0, 4], [2, 0, 5]"),
    "triangle 1 refers to vertex 9, but there are 6 base vertices");
  EXPECT_EQ(withTriangles("[0, 2, 4], [2, 1, 4], [1, 3, 3], [3, 0, 4], [2, 0, 5]"),
    "triangle 2 repeats a vertex: [1,3,3]");
  EXPECT_EQ(withTriangles("[0, 2, 4], [2, 1, 4], [4, 0, 2], [3, 0, 4], [2, 0, 5]"),
    "triangles 0 and 2 have the same vertices");
  // One triangle reversed.
  EXPECT_EQ(withTriangles("[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 5, 3]"),
    "base triangles are oriented inconsistently across edge 0-3: both run it the same way");
  // One triangle missing.
  EXPECT_EQ(withTriangles("[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5]"),
    "base mesh is not closed: edge 0-3 is in only one triangle (3 such edges)");
  // A seventh vertex in no triangle.
  EXPECT_EQ(withTriangles(OctahedronTriangles, std::string(OctahedronVertices) + ", [600, 610, 620]"),
    "base vertex 6 is in no triangle");
  // A fin on edge 0-2.
  EXPECT_EQ(withTriangles(std::string(OctahedronTriangles) + ", [0, 2, 6]",
              std::string(OctahedronVertices) + ", [600, 610, 620]"),
    "base mesh is not manifold: edge 0-2 in 3 faces");
  // Two octahedra sharing vertex 0 only: a bow tie.
  EXPECT_EQ(withTriangles(std::string(OctahedronTriangles) +
                ", [0, 7, 9], [7, 6, 9], [6, 8, 9], [8, 0, 9], [7, 0, 10], [6, 7, 10], [8, 6, 10], [0, 8, 10]",
              std::string(OctahedronVertices) + ", [600, 610, 620], [700, 710, 720], [800, 810, 820], "
                                                "[900, 910, 920], [1000, 1010, 1020]"),
    "base mesh is not manifold at vertex 0, where 2 fans of faces meet");
  // Two tetrahedra.
  EXPECT_EQ(withTriangles("[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3], [4, 6, 5], [4, 5, 7], [4, 7, 6], [5, 6, 7]",
              std::string(OctahedronVertices) + ", [600, 610, 620], [700, 710, 720]"),
    "base mesh has 2 connected components, it must be one");
  // A 3x3 torus.
  std::string torusVertices, torusTriangles;
  for (int i = 0; i < 9; ++i)
  {
    torusVertices += (i ? ", [" : "[") + std::to_string(i) + ", " + std::to_string(i) + ", " + std::to_string(i) + "]";
  }
  auto at = [](int i, int j) { return ((i + 3) % 3) * 3 + (j + 3) % 3; };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      torusTriangles += std::string(torusTriangles.empty() ? "" : ", ") + "[" + std::to_string(a) + ", " +
        std::to_string(b) + ", " + std::to_string(c) + "], [" + std::to_string(a) + ", " + std::to_string(c) +
        ", " + std::to_string(d) + "]";
    }
  }
  EXPECT_EQ(withTriangles(torusTriangles, torusVertices),
    "base mesh has genus 1 (V - E + F = 0), it must be genus 0");
}

TEST(BaseMesh, MidpointErrors)
{
  auto withMidpoints = [](const std::string& m) {
    return ErrorFor(BaseText(OctahedronVertices, OctahedronTriangles, ",\n  \"midpoints\": " + m));
  };
  EXPECT_EQ(withMidpoints("{}"), "'midpoints' must be a list");
  EXPECT_EQ(withMidpoints("[{\"edge\": [0, 1], \"input\": 0, \"vertices\": [7]}]"),
    "midpoint entry 0: edge 0-1 is not an edge of the base mesh");
  EXPECT_EQ(withMidpoints("[{\"edge\": [0, 2, 4], \"input\": 0, \"vertices\": [7]}]"),
    "midpoint entry 0: 'edge' must be 2 base vertex indices");
  EXPECT_EQ(withMidpoints("[{\"edge\": [0, 2], \"input\": 3, \"vertices\": [7]}]"),
    "midpoint entry 0: input 3 does not exist (there are 3)");
  EXPECT_EQ(withMidpoints("[{\"edge\": [0, 2], \"vertices\": [7]}]"), "midpoint entry 0 has no 'input'");
  EXPECT_EQ(withMidpoints("[{\"edge\": [0, 2], \"input\": 2, \"vertices\": [7000]}]"),
    "midpoint entry 0: id 7000 on input 2 (" + Mesh("triceratops") +
      ") is out of range (the mesh has 2832 vertices)");
  EXPECT_EQ(withMidpoints("[{\"edge\": [0, 2], \"input\": 1, \"vertices\": [7, 210]}]"),
    "midpoint entry 0: vertex 210 of input 1 (" + Mesh("bull") + ") is base vertex 2, not a mid-point");
  EXPECT_EQ(withMidpoints("[{\"edge\": [0, 2], \"input\": 1, \"vertices\": [7]},"
                          " {\"edge\": [2, 0], \"input\": 1, \"vertices\": [8]}]"),
    "midpoint entries 0 and 1 both give edge 2-0 on input 1");
  EXPECT_EQ(withMidpoints("[{\"edge\": [0, 2], \"input\": 1, \"vertices\": [7]},"
                          " {\"edge\": [2, 4], \"input\": 1, \"vertices\": [7]}]"),
    "midpoint entry 1: vertex 7 of input 1 (" + Mesh("bull") + ") is already a mid-point in entry 0");
  EXPECT_EQ(withMidpoints("[{\"edge\": [0, 2], \"input\": 1, \"vertices\": []}]"),
    "midpoint entry 0: 'vertices' must list at least one input vertex id");
}

TEST(BaseMesh, WriterRefusesWhatIsNotABaseMesh)
{
  const std::string dir = ScratchDirectory();
  vtkNew<vtkPolyData> notBase;
  vtkNew<vtkMIMeshBaseMeshWriter> writer;
  writer->SetInputData(notBase);
  writer->SetFileName((dir + "/x.json").c_str());
  MessageCollector messages(writer);
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_EQ(writer->GetLastError(),
    dir + "/x.json: the base mesh needs the point array mimesh.CorrespondingVertex and the field array "
          "mimesh.InputFiles (as vtkMIMeshBaseMeshReader writes them)");
  EXPECT_FALSE(Exists(dir + "/x.json")) << "nothing half-written";
  EXPECT_EQ(messages.Errors.size(), 1u);
}
