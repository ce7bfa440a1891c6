// Readers on real meshes (counts pinned) and every OFF parse error (message checked).
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshOFFReader.h"
#include "vtkMIMeshPolyDataWriter.h"
#include "vtkMIMeshReader.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLWriter.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <string>
#include <sys/stat.h>
#include <vector>

using namespace mimesh_test;

namespace
{
struct Counts
{
  const char* Name;
  vtkIdType Points;
  vtkIdType Faces;
};

// Vertex and face counts as the files' headers give them (shared/notes/data.md).
const Counts RealMeshes[] = { { "cow", 2904, 5804 }, { "bull", 6200, 12396 },
  { "triceratops", 2832, 5660 }, { "homer", 4930, 9856 }, { "hand", 1197, 2390 },
  { "cactus", 620, 1236 }, { "elephant", 2775, 5558 }, { "elk", 1645, 3290 },
  { "mushroom", 2337, 4608 }, { "pig", 468, 891 } };

vtkSmartPointer<vtkPolyData> Read(const std::string& file, std::string* error = nullptr)
{
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(file.c_str());
  MessageCollector messages(reader);
  reader->Update();
  if (error)
  {
    *error = reader->GetLastError();
    EXPECT_EQ(messages.Errors.size(), error->empty() ? 0u : 1u) << "one error per failure";
  }
  return reader->GetOutput();
}
} // namespace

TEST(MeshReaders, OFFCountsOnEveryRealMesh)
{
  for (const auto& m : RealMeshes)
  {
    std::string error;
    auto mesh = Read(Mesh(m.Name), &error);
    EXPECT_EQ(error, "") << m.Name;
    EXPECT_EQ(mesh->GetNumberOfPoints(), m.Points) << m.Name;
    EXPECT_EQ(mesh->GetNumberOfPolys(), m.Faces) << m.Name;
    auto* source = vtkStringArray::SafeDownCast(
      mesh->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::SourceFile()));
    ASSERT_NE(source, nullptr) << m.Name;
    EXPECT_EQ(source->GetValue(0), Mesh(m.Name));
  }
}

TEST(MeshReaders, COFFColours)
{
  auto mesh = Read(Mesh("cactus"));
  auto* colors = vtkUnsignedCharArray::SafeDownCast(mesh->GetPointData()->GetScalars());
  ASSERT_NE(colors, nullptr);
  EXPECT_STREQ(colors->GetName(), "Colors");
  EXPECT_EQ(colors->GetNumberOfComponents(), 4);
  EXPECT_EQ(colors->GetNumberOfTuples(), 620);
  unsigned char rgba[4];
  colors->GetTypedTuple(0, rgba);
  EXPECT_EQ(rgba[0], 192);
  EXPECT_EQ(rgba[3], 255);
}

TEST(MeshReaders, OFFCoordinatesAndLastFace)
{
  auto mesh = Read(Mesh("cow"));
  double p[3];
  mesh->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[0], 0.281526);
  EXPECT_DOUBLE_EQ(p[1], 0.266379);
  EXPECT_DOUBLE_EQ(p[2], -1.55991e-008);
  vtkIdType n;
  const vtkIdType* ids;
  mesh->GetPolys()->GetCellAtId(5803, n, ids); // the file's last line: "3  961 970 966"
  ASSERT_EQ(n, 3);
  EXPECT_EQ(ids[0], 961);
  EXPECT_EQ(ids[1], 970);
  EXPECT_EQ(ids[2], 966);
}

TEST(MeshReaders, EveryFormatByExtension)
{
  const std::string dir = ScratchDirectory();
  auto cow = Read(Mesh("cow"));
  {
    vtkNew<vtkOBJWriter> w;
    w->SetInputData(cow);
    w->SetFileName((dir + "/cow.obj").c_str());
    ASSERT_EQ(w->Write(), 1);
  }
  {
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(cow);
    w->SetFileName((dir + "/cow.ply").c_str());
    ASSERT_EQ(w->Write(), 1);
    // Extensions are case-insensitive.
    std::filesystem::rename(dir + "/cow.ply", dir + "/cow.PLY");
  }
  {
    vtkNew<vtkSTLWriter> w;
    w->SetInputData(cow);
    w->SetFileName((dir + "/cow.stl").c_str());
    ASSERT_EQ(w->Write(), 1);
  }
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(cow);
    w->SetFileName((dir + "/cow.vtp").c_str());
    ASSERT_EQ(w->Write(), 1);
  }
  for (const char* ext : { "obj", "PLY", "vtp" })
  {
    std::string error;
    auto mesh = Read(dir + "/cow." + ext, &error);
    EXPECT_EQ(error, "") << ext;
    ASSERT_EQ(mesh->GetNumberOfPoints(), 2904) << ext;
    EXPECT_EQ(mesh->GetNumberOfPolys(), 5804) << ext;
    double p[3];
    mesh->GetPoint(961, p);
    double q[3];
    cow->GetPoint(961, q);
    EXPECT_NEAR(p[0], q[0], 1e-6) << ext << ": vertex ids are kept";
  }
  // STL stores triangles only; its points are merged, so cow's one duplicate vertex
  // (44 and 2903 at the same position) becomes one.
  std::string error;
  auto stl = Read(dir + "/cow.stl", &error);
  EXPECT_EQ(error, "");
  EXPECT_EQ(stl->GetNumberOfPoints(), 2903);
  EXPECT_EQ(stl->GetNumberOfPolys(), 5804);
}

TEST(MeshReaders, RefusesUnknownExtensionAndMissingFile)
{
  std::string error;
  auto mesh = Read("/nonexistent/dir/cow.off", &error);
  EXPECT_EQ(error, "/nonexistent/dir/cow.off: cannot open the file");
  EXPECT_EQ(mesh->GetNumberOfPoints(), 0);
  Read(TestData("Meshes/README.md"), &error);
  EXPECT_EQ(error, TestData("Meshes/README.md") +
                     ": unknown mesh format 'md', expected .off, .obj, .ply, .stl or .vtp");
}

TEST(MeshReaders, OFFErrorsNameFileLineAndElement)
{
  const std::string dir = ScratchDirectory();
  struct Case
  {
    const char* Text;
    const char* Message; // after "<file>: "
  };
  const Case cases[] = {
    { "", "empty file, expected an OFF header" },
    { "PLY\n3 1 0\n", "line 1: expected the keyword OFF (or COFF, NOFF, STOFF), found 'PLY'" },
    { "4OFF\n",
      "line 1: the OFF variant '4OFF' is not supported (4OFF and nOFF are not 3D surfaces)" },
    { "OFF BINARY\n", "line 1: binary OFF is not supported" },
    { "OFF\n", "line 1: the file ends before the vertex and face counts" },
    { "OFF\nthree 1 0\n", "line 2: expected the counts 'vertices faces edges'" },
    { "OFF\n-3 1 0\n",
      "line 2: counts of -3 vertices and 1 faces are impossible for a file of 11 bytes" },
    { "OFF\n999999999 1 0\n0 0 0\n",
      "line 2: counts of 999999999 vertices and 1 faces are impossible for a file of 24 bytes" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n", "the file ends after 2 of 3 vertices" },
    { "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
      "line 4: vertex 1 needs three finite coordinates" },
    { "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
      "line 4: vertex 1 needs three finite coordinates" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n", "the file ends after 0 of 1 faces" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
      "line 6: face 0 needs a vertex count of at least 3 and that many ids" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
      "line 6: face 0 refers to vertex 7, but the file has 3 vertices" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 x\n",
      "line 6: face 0 has a vertex id that is not an integer: 'x'" },
    { "COFF\n3 1 0\n0 0 0 255\n1 0 0 1 2 3\n0 1 0 1 2 3\n3 0 1 2\n",
      "line 3: vertex 0 needs a colour of 3 or 4 values" },
  };
  int i = 0;
  for (const auto& c : cases)
  {
    const std::string file = dir + "/bad" + std::to_string(i++) + ".off";
    WriteText(file, c.Text);
    std::string error;
    auto mesh = Read(file, &error);
    EXPECT_EQ(error, file + ": " + c.Message) << "input:\n" << c.Text;
    EXPECT_EQ(mesh->GetNumberOfPoints(), 0);
  }
}

TEST(MeshReaders, OFFAcceptsCommentsCountsOnHeaderLineAndPolygons)
{
  const std::string dir = ScratchDirectory();
  const std::string file = dir + "/square.off";
  WriteText(file, "# a comment before the header\nOFF 4 1 4 # counts on the header line\n"
                  "0 0 0\n1 0 0 # a comment\n\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  std::string error;
  auto mesh = Read(file, &error);
  EXPECT_EQ(error, "");
  EXPECT_EQ(mesh->GetNumberOfPoints(), 4);
  ASSERT_EQ(mesh->GetNumberOfPolys(), 1);
  EXPECT_EQ(mesh->GetPolys()->GetCellSize(0), 4);
}

// The OFF reader reads most numbers with std::from_chars and hands the rest to strtod and
// strtoll: every coordinate must be what strtod makes of it, and a range error (overflow or
// underflow) must stay a refusal, whichever path read it.
TEST(MeshReaders, OFFNumbersAreStrtodsOnEitherPath)
{
  const std::string dir = ScratchDirectory();
  const char* numbers[] = { "0", "-0", "0.0", "1", "-2.5", "+1.5", ".5", "1.", "3e2", "1E-3",
    "0x1p3", "0.1", "2.2250738585072014e-308", "1.7976931348623157e308", "123456789.123456789",
    "-7.000000000000001", "1e-300" };
  std::string text = "OFF\n" + std::to_string(std::size(numbers)) + " 1 0\n";
  for (const char* x : numbers)
  {
    text += std::string(x) + " " + x + " " + x + "\n";
  }
  text += "+3 0 +1 2\n";
  const std::string file = dir + "/numbers.off";
  WriteText(file, text);
  std::string error;
  auto mesh = Read(file, &error);
  ASSERT_EQ(error, "");
  ASSERT_EQ(mesh->GetNumberOfPoints(), static_cast<vtkIdType>(std::size(numbers)));
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    const double expected = std::strtod(numbers[v], nullptr);
    EXPECT_EQ(mesh->GetPoint(v)[0], expected) << numbers[v];
    EXPECT_EQ(std::signbit(mesh->GetPoint(v)[2]), std::signbit(expected)) << numbers[v];
  }
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  mesh->GetPolys()->GetCellAtId(0, npts, ids);
  ASSERT_EQ(npts, 3);
  EXPECT_EQ(ids[1], 1);
  for (const char* bad : { "1e400", "-1e400", "1e-400", "inf", "1e5x", "1e" })
  {
    WriteText(file, std::string("OFF\n3 1 0\n0 0 0\n1 ") + bad + " 0\n0 1 0\n3 0 1 2\n");
    Read(file, &error);
    EXPECT_EQ(error, file + ": line 4: vertex 1 needs three finite coordinates") << bad;
  }
  WriteText(file, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99999999999999999999\n");
  Read(file, &error);
  EXPECT_EQ(error,
    file + ": line 6: face 0 has a vertex id that is not an integer: '99999999999999999999'");
}

TEST(MeshWriters, PolyDataWriterWritesEveryFormatWholeOrRefusesWithOneMessage)
{
  const std::string dir = ScratchDirectory();
  auto cow = Read(Mesh("cow"));
  vtkNew<vtkMIMeshPolyDataWriter> writer;
  writer->SetInputData(cow);
  for (const char* ext : { "OFF", "obj", "off", "ply", "stl", "vtp" })
  {
    const std::string file = dir + "/cow." + ext;
    writer->SetFileName(file.c_str());
    ASSERT_EQ(writer->Write(), 1) << ext << ": " << writer->GetLastError();
    EXPECT_EQ(writer->GetLastError(), "");
    std::string error;
    auto back = Read(file, &error);
    EXPECT_EQ(error, "") << ext;
    EXPECT_EQ(back->GetNumberOfPolys(), 5804) << ext;
  }
  const std::vector<std::string> written = Listing(dir);
  EXPECT_EQ(written,
    std::vector<std::string>({ "cow.OFF", "cow.obj", "cow.off", "cow.ply", "cow.stl", "cow.vtp" }));

  // Each refusal is one error, kept for GetLastError(), and leaves no file behind.
  auto expectRefusal = [&](const std::string& expected)
  { ExpectWriteRefused(writer.Get(), expected, dir, written); };
  writer->SetFileName((dir + "/cow.xyz").c_str());
  expectRefusal(
    dir + "/cow.xyz: unknown mesh format 'xyz', expected .vtp, .obj, .ply, .stl or .off");
  writer->SetFileName((dir + "/no/such/dir/cow.vtp").c_str());
  expectRefusal(dir + "/no/such/dir/cow.vtp: cannot write the file (the directory " + dir +
                "/no/such/dir does not exist)");
  writer->SetFileName(nullptr);
  expectRefusal("No file name given.");
  writer->SetFileName((dir + "/empty.vtp").c_str());
  vtkNew<vtkPolyData> empty;
  writer->SetInputData(empty);
  expectRefusal(dir + "/empty.vtp: no mesh to write (the pipeline above failed)");
  vtkNew<vtkMIMeshReader> missing;
  missing->SetFileName("/nonexistent/cow.off");
  writer->SetInputConnection(missing->GetOutputPort());
  expectRefusal(dir + "/empty.vtp: no mesh to write (the pipeline above failed)");
  writer->RemoveAllInputConnections(0);
  expectRefusal(dir + "/empty.vtp: no mesh to write");
}

// One gate for every format (vtkMIMeshReader): ids in range, finite coordinates, regular files
// only; each refusal names file, element and defect, and nothing is output.
TEST(MeshReaders, EveryFormatPassesOneGateWithOneClearRefusal)
{
  // OBJ and PLY refusals: TestOwnMeshReaders.cxx (our own parsers of those formats).
  const std::string dir = ScratchDirectory();
  // A .vtp (through VTK's XML writer) with an id out of range.
  {
    vtkNew<vtkPolyData> bad;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0, 1, 0);
    bad->SetPoints(points);
    vtkNew<vtkCellArray> polys;
    const vtkIdType ids[3] = { 0, 1, 7 };
    polys->InsertNextCell(3, ids);
    bad->SetPolys(polys);
    const std::string file = dir + "/bad.vtp";
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(bad);
    writer->SetFileName(file.c_str());
    ASSERT_EQ(writer->Write(), 1);
    std::string error;
    auto mesh = Read(file, &error);
    EXPECT_EQ(error, file + ": face 0 refers to vertex 7, but the file has 3 vertices");
    EXPECT_EQ(mesh->GetNumberOfPoints(), 0);
  }
  // Not a regular file: a directory, a pipe.
  const std::string directory = dir + "/folder.off";
  std::filesystem::create_directories(directory);
  std::string error;
  Read(directory, &error);
  EXPECT_EQ(error, directory + ": is a directory, not a mesh file");
  const std::string fifo = dir + "/pipe.obj";
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  Read(fifo, &error);
  EXPECT_EQ(
    error, fifo + ": is not a regular file (a pipe, a socket or a device): give a mesh file");
}

// A mesh already read (vtkMIMeshReader::SetPreloaded, as vtkMIMeshPipeline gives its readers
// the base reader's meshes) is passed on while the file is the same and unchanged; another
// file, or the same file rewritten, is read.
TEST(MeshReaders, APreloadedMeshIsPassedOnOnlyForItsUnchangedFile)
{
  const std::string dir = ScratchDirectory();
  const std::string file = dir + "/tet.off";
  WriteText(file, "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  vtkNew<vtkMIMeshReader> first;
  first->SetFileName(file.c_str());
  first->Update();
  vtkPolyData* mesh = first->GetOutput();
  const std::string stamp = vtkMIMeshReader::Stamp(file);
  ASSERT_FALSE(stamp.empty());
  EXPECT_TRUE(vtkMIMeshReader::Stamp(dir + "/none.off").empty());

  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetPreloaded(mesh, file, stamp);
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetPoints()->GetData(), mesh->GetPoints()->GetData())
    << "passed on, not read";
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 4);

  const vtkMTimeType before = reader->GetMTime();
  reader->SetPreloaded(mesh, file, stamp);
  EXPECT_EQ(reader->GetMTime(), before) << "the same preload does not modify the reader";

  reader->SetPreloaded(mesh, file, stamp + "x"); // the file changed since it was read
  reader->Update();
  EXPECT_NE(reader->GetOutput()->GetPoints()->GetData(), mesh->GetPoints()->GetData());
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 4);

  const std::string other = dir + "/other.off";
  WriteText(other, "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n");
  reader->SetFileName(other.c_str());
  reader->SetPreloaded(mesh, file, stamp);
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 1) << "another file is read";
}
