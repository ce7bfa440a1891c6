// Our own OBJ and PLY parsers (private to MIMesh::IOCore), which replace VTK 9.1's readers in
// the mesh gate: on good files they read the same points and faces as vtkOBJReader and
// vtkPLYReader (every PLY file of the libcgal-demo archive, the cow written by VTK's writers,
// each OBJ face form); every defect is one refusal naming file, element and defect; and every
// fuzz reproducer (Testing/Fuzz/reproducers) and every input case of issue 16 for these formats
// is one clear refusal, never a crash.
#include "TestSupport.h"

#include "vtkMIMeshMeshParsing.h"
#include "vtkMIMeshOBJParser.h"
#include "vtkMIMeshPLYParser.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshVTPCheck.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

using namespace mimesh_test;

namespace
{
std::string ReadBytes(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Reads `file` through the gate; `error` is its one refusal (or empty).
vtkSmartPointer<vtkPolyData> Read(const std::string& file, std::string& error)
{
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(file.c_str());
  MessageCollector messages(reader);
  reader->Update();
  error = reader->GetLastError();
  EXPECT_EQ(messages.Errors.size(), error.empty() ? 0u : 1u) << file << ": one error a failure";
  return reader->GetOutput();
}

template <typename VTKReader>
vtkSmartPointer<vtkPolyData> ReadWithVTK(const std::string& file)
{
  vtkNew<VTKReader> reader;
  reader->SetFileName(file.c_str());
  MessageCollector quiet(reader);
  reader->Update();
  return reader->GetOutput();
}

// The same points (exactly: both are floats) and the same polygons, vertex for vertex.
void ExpectSameMesh(vtkPolyData* ours, vtkPolyData* theirs, const std::string& what)
{
  ASSERT_EQ(ours->GetNumberOfPoints(), theirs->GetNumberOfPoints()) << what;
  for (vtkIdType i = 0; i < ours->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    ours->GetPoint(i, p);
    theirs->GetPoint(i, q);
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_EQ(p[c], q[c]) << what << ": vertex " << i;
    }
  }
  ASSERT_EQ(ours->GetNumberOfPolys(), theirs->GetNumberOfPolys()) << what;
  auto a = vtk::TakeSmartPointer(ours->GetPolys()->NewIterator());
  auto b = vtk::TakeSmartPointer(theirs->GetPolys()->NewIterator());
  vtkIdType face = 0;
  for (a->GoToFirstCell(), b->GoToFirstCell(); !a->IsDoneWithTraversal();
       a->GoToNextCell(), b->GoToNextCell(), ++face)
  {
    vtkIdType n, m;
    const vtkIdType *x, *y;
    a->GetCurrentCell(n, x);
    b->GetCurrentCell(m, y);
    ASSERT_EQ(std::vector<vtkIdType>(x, x + n), std::vector<vtkIdType>(y, y + m))
      << what << ": face " << face;
  }
}

struct Refusal
{
  const char* Name;
  std::string Bytes;
  const char* Message; // after "<file>: "
};

// Each case through the gate: exactly `Message`, one error, an empty output.
void ExpectRefusals(const std::vector<Refusal>& cases)
{
  const std::string dir = ScratchDirectory();
  for (const Refusal& c : cases)
  {
    const std::string file = dir + "/" + c.Name;
    WriteText(file, c.Bytes);
    std::string error;
    auto mesh = Read(file, error);
    EXPECT_EQ(error, file + ": " + c.Message) << c.Name << ":\n" << c.Bytes;
    EXPECT_EQ(mesh->GetNumberOfPoints(), 0) << c.Name;
  }
}

template <typename T>
void Append(std::string& bytes, T value, bool bigEndian = false)
{
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (bigEndian)
  {
    std::reverse(raw, raw + sizeof(T));
  }
  bytes.append(raw, sizeof(T));
}

const std::string Tetrahedron = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
} // namespace

TEST(OwnMeshReaders, PLYReadsLikeVTKOnEveryFileOfTheCGALArchive)
{
  const std::filesystem::path dir = MIMESH_PLY_DIR;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
  {
    files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 13u) << "the archive's 3 PLY meshes and 10 point clouds";
  vtkIdType faces = 0;
  for (const std::string& file : files)
  {
    vtkSmartPointer<vtkPolyData> ours;
    ASSERT_NO_THROW(ours = vtkMIMeshPLYParser::Parse(ReadBytes(file))) << file;
    ExpectSameMesh(ours, ReadWithVTK<vtkPLYReader>(file), file);
    faces += ours->GetNumberOfPolys();
  }
  EXPECT_EQ(faces, 4 + 320) << "colored_tetra and sphere have faces, b9 has none";
}

TEST(OwnMeshReaders, OBJAndPLYReadLikeVTKOnTheCowWrittenByVTK)
{
  const std::string dir = ScratchDirectory();
  std::string error;
  auto cow = Read(Mesh("cow"), error);
  ASSERT_EQ(error, "");
  {
    vtkNew<vtkOBJWriter> w;
    w->SetInputData(cow);
    w->SetFileName((dir + "/cow.obj").c_str());
    ASSERT_EQ(w->Write(), 1);
  }
  struct PLY
  {
    const char* Name;
    int Type;
    int Order;
  };
  for (const PLY& p : { PLY{ "ascii.ply", VTK_ASCII, VTK_LITTLE_ENDIAN },
         PLY{ "little.ply", VTK_BINARY, VTK_LITTLE_ENDIAN },
         PLY{ "big.ply", VTK_BINARY, VTK_BIG_ENDIAN } })
  {
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(cow);
    w->SetFileType(p.Type);
    w->SetDataByteOrder(p.Order);
    w->SetFileName((dir + "/" + p.Name).c_str());
    ASSERT_EQ(w->Write(), 1);
  }
  for (const char* name : { "cow.obj", "ascii.ply", "little.ply", "big.ply" })
  {
    const std::string file = dir + "/" + name;
    auto mesh = Read(file, error);
    ASSERT_EQ(error, "") << name;
    EXPECT_EQ(mesh->GetNumberOfPoints(), 2904) << name;
    EXPECT_EQ(mesh->GetNumberOfPolys(), 5804) << name;
    if (std::string(name) == "cow.obj")
    {
      ExpectSameMesh(mesh, ReadWithVTK<vtkOBJReader>(file), name);
    }
    else
    {
      ExpectSameMesh(mesh, ReadWithVTK<vtkPLYReader>(file), name);
    }
  }
}

// Every face form, negative ids, polygons, comments, CRLF, skipped statements: as vtkOBJReader
// reads them where it keeps the file's vertex ids (texture and normal ids equal to them).
TEST(OwnMeshReaders, OBJFormsReadLikeVTK)
{
  const std::string dir = ScratchDirectory();
  const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0.5\nv 0 1 0.25\n";
  const std::pair<const char*, std::string> cases[] = {
    { "plain.obj", Tetrahedron + "f 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n" },
    { "quad.obj", square + "f 1 2 3 4\n" },
    { "negative.obj", square + "f -4 -3 -2\nf -4 -2 -1\n" },
    { "texture.obj", square + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n" },
    { "normals.obj", square + "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf 1//1 2//2 3//3\n" },
    { "both.obj", square + "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
                           "f 1/1/1 2/2/2 3/3/3\n" },
    { "statements.obj",
      "# a comment\nmtllib a.mtl\no thing\ng group\ns 1\nusemtl red\n" + square + "f 1 2 3\n" },
    { "crlf.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n" },
    { "precision.obj", "v 0.1 0.2 0.3\nv 1e-50 1 0.333333333333333333\nv 0 1 -7.25e3\nf 1 2 3\n" },
    { "colour.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n" },
  };
  for (const auto& [name, text] : cases)
  {
    const std::string file = dir + "/" + name;
    WriteText(file, text);
    std::string error;
    auto mesh = Read(file, error);
    EXPECT_EQ(error, "") << name;
    ExpectSameMesh(mesh, ReadWithVTK<vtkOBJReader>(file), name);
  }
}

TEST(OwnMeshReaders, OBJContinuationForwardIdsAndFileIdsWhereVTKDuplicated)
{
  // A line ending in a backslash continues; a face may name a vertex given after it.
  auto mesh = vtkMIMeshOBJParser::Parse("f 1 2 \\\n 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
  ASSERT_EQ(mesh->GetNumberOfPolys(), 1);
  EXPECT_EQ(mesh->GetPolys()->GetCellSize(0), 3);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 3);
  // Texture ids that differ from the vertex ids: vtkOBJReader made 6 vertices of these 4 (one
  // per corner); base meshes refer to the file's ids, which are kept.
  mesh = vtkMIMeshOBJParser::Parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                   "vt 1 1\nvt 0.5 0.5\nf 1/1 2/2 3/3\nf 2/5 4/4 3/3\n");
  EXPECT_EQ(mesh->GetNumberOfPoints(), 4);
  vtkIdType n;
  const vtkIdType* ids;
  mesh->GetPolys()->GetCellAtId(1, n, ids);
  EXPECT_EQ(std::vector<vtkIdType>(ids, ids + n), std::vector<vtkIdType>({ 1, 3, 2 }));
}

TEST(OwnMeshReaders, OBJRefusalsNameLineElementAndDefect)
{
  ExpectRefusals({
    { "zero.obj", Tetrahedron + "f 0 1 2\n",
      "line 5: face 0 refers to vertex 0: OBJ ids start at 1 (or count back from -1)" },
    { "big.obj", Tetrahedron + "f 1 2 3\nf 1 2 9\n",
      "line 6: face 1 refers to vertex 9, but the file has 4 vertices" },
    { "before.obj", Tetrahedron + "f -1 -2 -5\n",
      "line 5: face 0 refers to vertex -5, but only 4 vertices come before it" },
    { "nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n",
      "line 2: vertex 1 needs three finite coordinates" },
    { "inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1 1e400\nf 1 2 3\n",
      "line 3: vertex 2 needs three finite coordinates" },
    { "floatmax.obj", "v 0 0 0\nv 1 0 0\nv 0 1 1e39\nf 1 2 3\n",
      "line 3: vertex 2 needs three finite coordinates" },
    { "short.obj", "v 0 0\n", "line 1: vertex 0 needs three finite coordinates" },
    { "word.obj", "v 0 0 zero\n", "line 1: vertex 0 needs three finite coordinates" },
    { "extra.obj", "v 0 0 0 1 x\n", "line 1: vertex 0 has a value that is not a number: 'x'" },
    { "many.obj", "v 0 0 0 1 1 1 1 1\n",
      "line 1: vertex 0 has 8 values: expected x y z, then w or a colour (at most 7 values)" },
    { "edge.obj", Tetrahedron + "f 1 2\n", "line 5: face 0 needs at least 3 vertices" },
    { "slashes.obj", Tetrahedron + "f 1/1/1/1 2 3\n",
      "line 5: face 0 has a corner that is not v, v/vt, v/vt/vn or v//vn: '1/1/1/1'" },
    { "trailing.obj", Tetrahedron + "f 1/ 2 3\n",
      "line 5: face 0 has a corner that is not v, v/vt, v/vt/vn or v//vn: '1/'" },
    { "text.obj", Tetrahedron + "f 1 2 three\n",
      "line 5: face 0 has a corner that is not v, v/vt, v/vt/vn or v//vn: 'three'" },
    { "overflow.obj", Tetrahedron + "f 1 2 99999999999999999999\n",
      "line 5: face 0 has a corner that is not v, v/vt, v/vt/vn or v//vn: "
      "'99999999999999999999'" },
    { "nofaces.obj", Tetrahedron + "l 1 2\np 3\n", "the file holds no faces" },
    { "empty.obj", "", "the file holds no faces" },
  });
}

TEST(OwnMeshReaders, PLYRefusalsNameElementAndDefect)
{
  const std::string vertex3 = "element vertex 3\nproperty float x\nproperty float y\n"
                              "property float z\n";
  const std::string face1 = "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string ascii = "ply\nformat ascii 1.0\n" + vertex3 + face1 + "end_header\n";
  const std::string points = "0 0 0\n1 0 0\n0 1 0\n";
  // Blank lines after the elements, so that a short element is not already refused by the
  // header's counts against the file's size.
  const std::string padding(40, '\n');
  // A binary file: the header, three vertices, one face with `count` ids `ids`.
  auto binary = [&](bool big, unsigned char count, std::vector<int> ids)
  {
    std::string b = std::string("ply\nformat binary_") + (big ? "big" : "little") +
                    "_endian 1.0\n" + vertex3 + face1 + "end_header\n";
    for (float x : { 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f })
    {
      Append(b, x, big);
    }
    Append(b, count);
    for (int id : ids)
    {
      Append(b, id, big);
    }
    return b;
  };
  std::string nanBinary = binary(false, 3, { 0, 1, 2 });
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nanBinary.data() + nanBinary.find("end_header\n") + 11 + 16, &nan, 4);
  ExpectRefusals({
    { "negative.ply", ascii + points + "3 0 1 -5\n",
      "line 13: face 0 refers to vertex -5, but the file has 3 vertices" },
    { "big.ply", ascii + points + "3 0 1 3\n",
      "line 13: face 0 refers to vertex 3, but the file has 3 vertices" },
    { "nan.ply", ascii + "0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n",
      "line 11: vertex 1 needs three finite coordinates" },
    { "word.ply", ascii + "0 0 0\n1 0 x\n0 1 0\n3 0 1 2\n",
      "line 11: vertex 1 has a coordinate that is not a number: 'x'" },
    { "few.ply", ascii + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n" + padding,
      "line 11: vertex 1 has fewer values than its properties declare" },
    { "more.ply", ascii + points + "3 0 1 2 3\n",
      "line 13: face 0 has more values than its properties declare" },
    { "two.ply", ascii + points + "2 0 1\n" + padding,
      "line 13: face 0 needs at least 3 vertices" },
    { "minus.ply", ascii + points + "-3 0 1 2\n", "line 13: face 0 has a negative list length -3" },
    { "ends.ply", ascii + "0 0 0\n1 0 0\n" + padding,
      "the file ends after 2 of 3 vertex elements" },
    { "huge.ply",
      "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n0 0 0\n",
      "the PLY header's 2000000000 vertex elements are impossible for a file of 115 bytes" },
    { "noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n",
      "the PLY header has no end_header" },
    { "notply.ply", "PLY\n", "not a PLY file: the first line is not 'ply'" },
    { "format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n",
      "the PLY format 'binary_middle_endian' is not ascii, binary_little_endian or "
      "binary_big_endian" },
    { "noformat.ply", "ply\nend_header\n", "the PLY header has no format line" },
    { "type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n",
      "the PLY header line 'property real x' has an unknown property type 'real'" },
    { "orphan.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n",
      "the PLY header line 'property float x' comes before any element" },
    { "count.ply", "ply\nformat ascii 1.0\nelement vertex -1\nend_header\n",
      "the PLY header line 'element vertex -1' has no element count" },
    { "noz.ply",
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "end_header\n0 0\n",
      "the PLY vertex element has no scalar property 'z'" },
    { "floatids.ply",
      "ply\nformat ascii 1.0\n" + vertex3 +
        "element face 1\nproperty list uchar float vertex_indices\nend_header\n" + points +
        "3 0 1 2\n",
      "the PLY face element's vertex_indices is not a list of integers" },
    { "twice.ply", "ply\nformat ascii 1.0\n" + vertex3 + vertex3 + "end_header\n",
      "the PLY header declares the element 'vertex' twice" },
    { "keyword.ply", "ply\nformat ascii 1.0\nelephant 3\nend_header\n",
      "the PLY header line 'elephant 3' is not a format, element, property, comment or "
      "end_header line" },
    { "little.ply", binary(false, 3, { 0, 1, 7 }),
      "face 0 refers to vertex 7, but the file has 3 vertices" },
    { "bigendian.ply", binary(true, 3, { 0, -1, 2 }),
      "face 0 refers to vertex -1, but the file has 3 vertices" },
    { "short.ply", binary(false, 200, { 0, 1, 2 }), "the file ends in face 0 (of 1)" },
    { "nanbinary.ply", nanBinary, "vertex 1 needs three finite coordinates" },
    { "points.ply", "ply\nformat ascii 1.0\n" + vertex3 + "end_header\n" + points,
      "the file holds no faces" },
  });
}

// Every reproducer the fuzzers found (Testing/Fuzz/reproducers: crashes and out-of-memory
// inside VTK 9.1's readers) is one refusal through the gate: the file named, a reason given,
// an empty output.
TEST(MeshGate, ReplaysEveryFuzzReproducerAsOneRefusal)
{
  int replayed = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(MIMESH_FUZZ_REPRODUCERS))
  {
    if (!entry.is_regular_file())
    {
      continue;
    }
    const std::string file = entry.path().string();
    std::string error;
    auto mesh = Read(file, error);
    ASSERT_EQ(error.rfind(file + ": ", 0), 0u) << file << ": " << error;
    EXPECT_GT(error.size(), file.size() + 10) << "a reason: " << error;
    EXPECT_EQ(mesh->GetNumberOfPoints(), 0) << file;
    ++replayed;
  }
  EXPECT_GE(replayed, 3);
}

// The input cases of issue 16's "Why" for mesh files that the tables above do not hold: a
// device and a FIFO named as meshes, the PLY garbage VTK's reader crashed on, a NaN in a .vtp.
TEST(MeshGate, IssueCasesForMeshFilesAreOneRefusalEach)
{
  const std::string dir = ScratchDirectory();
  std::string error;
  const std::string zero = dir + "/zero.ply";
  std::filesystem::create_symlink("/dev/zero", zero);
  Read(zero, error);
  EXPECT_EQ(
    error, zero + ": is not a regular file (a pipe, a socket or a device): give a mesh file");
  const std::string fifo = dir + "/fifo.ply";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  Read(fifo, error);
  EXPECT_EQ(
    error, fifo + ": is not a regular file (a pipe, a socket or a device): give a mesh file");
  // Binary garbage after a PLY header, and a header whose element count is not a number.
  std::string garbage = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                        "property float x\nproperty float y\nproperty float z\nelement face 2\n"
                        "property list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 64; ++i)
  {
    garbage.push_back(static_cast<char>(0x9d * i + 0x41));
  }
  ExpectRefusals({
    { "garbage.ply", garbage, "the file ends in face 0 (of 2)" },
  });
  // A NaN coordinate in a .vtp (VTK's reader takes it; the gate does not).
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, std::numeric_limits<double>::quiet_NaN(), 0);
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, ids);
  vtkNew<vtkPolyData> nan;
  nan->SetPoints(points);
  nan->SetPolys(polys);
  const std::string vtp = dir + "/nan.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(nan);
  writer->SetFileName(vtp.c_str());
  ASSERT_EQ(writer->Write(), 1);
  auto mesh = Read(vtp, error);
  EXPECT_EQ(error, vtp + ": vertex 1 needs three finite coordinates");
  EXPECT_EQ(mesh->GetNumberOfPoints(), 0);
}

// Every way VTK writes a .vtp (ascii, inline base64, appended raw or base64; no compression,
// zlib, LZ4, LZMA; 32- or 64-bit headers) passes the pre-check and reads as VTK reads it.
TEST(VTPCheck, EveryEncodingVTKWritesPasses)
{
  const std::string dir = ScratchDirectory();
  std::string error;
  auto cow = Read(Mesh("cow"), error);
  ASSERT_EQ(error, "");
  int written = 0;
  for (int mode : { vtkXMLWriter::Ascii, vtkXMLWriter::Binary, vtkXMLWriter::Appended })
  {
    for (int compressor :
      { vtkXMLWriter::NONE, vtkXMLWriter::ZLIB, vtkXMLWriter::LZ4, vtkXMLWriter::LZMA })
    {
      for (bool encode : { false, true })
      {
        for (int header : { vtkXMLWriter::UInt32, vtkXMLWriter::UInt64 })
        {
          const std::string file = dir + "/cow" + std::to_string(written++) + ".vtp";
          vtkNew<vtkXMLPolyDataWriter> w;
          w->SetInputData(cow);
          w->SetDataMode(mode);
          w->SetCompressorType(compressor);
          w->SetEncodeAppendedData(encode);
          w->SetHeaderType(header);
          w->SetFileName(file.c_str());
          ASSERT_EQ(w->Write(), 1);
          EXPECT_NO_THROW(vtkMIMeshVTPCheck::Check(ReadBytes(file))) << file;
          auto mesh = Read(file, error);
          EXPECT_EQ(error, "") << file;
          ExpectSameMesh(mesh, ReadWithVTK<vtkXMLPolyDataReader>(file), file);
        }
      }
    }
  }
}

TEST(VTPCheck, ClaimsBeyondTheFileAreRefusedBeforeVTKAllocates)
{
  const std::string head = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
                           "byte_order=\"LittleEndian\" header_type=\"UInt32\"";
  auto piece = [](const std::string& points, const std::string& polys)
  { return "<PolyData><Piece NumberOfPoints=\"" + points + "\" NumberOfPolys=\"" + polys + "\">"; };
  const std::string ascii3 =
    "<Points><DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" "
    "format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points>";
  auto polys = [](const std::string& offsets)
  {
    return "<Polys><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2"
           "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" +
           offsets + "</DataArray></Polys>";
  };
  const std::string tail = "</Piece></PolyData></VTKFile>\n";
  // "AQAAAACAAAD/////RAAAAA==": 1 block of 32768 bytes, the last of 4294967295.
  const std::string compressedHead = head + " compressor=\"vtkZLibDataCompressor\">";
  ExpectRefusals({
    { "points.vtp", head + ">" + piece("1000000000", "1") + ascii3 + polys("3") + tail,
      "piece 0, Points array 'Points' claims 3000000000 values, more than its data can hold "
      "(9)" },
    { "connectivity.vtp", head + ">" + piece("3", "1") + ascii3 + polys("4000000000") + tail,
      "piece 0, Polys array 'connectivity' claims 4000000000 values, more than its data can "
      "hold (3)" },
    { "header.vtp",
      head + ">" + piece("3", "1") +
        "<Points><DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" "
        "format=\"binary\">/////wAAAAAAAAAAAAAAAA==</DataArray></Points>" +
        polys("3") + tail,
      "piece 0, Points array 'Points': its header claims 4294967295 bytes, more than the 12 left "
      "in the file" },
    { "blocks.vtp",
      compressedHead + piece("3", "1") +
        "<Points><DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" "
        "format=\"binary\">/////wCAAAAAAAAA</DataArray></Points>" +
        polys("3") + tail,
      "piece 0, Points array 'Points': the compression header claims 4294967295 blocks, more "
      "than the 12 bytes left can hold" },
    { "ratio.vtp",
      compressedHead + piece("3", "1") +
        "<Points><DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" "
        "format=\"binary\">AQAAAACAAAD/////RAAAAA==eJw7e0bHgQEBwGxjY2P7tLRl9ljE94Pos2h6QOpBDHQ9"
        "IPVAtQeQxA4gmb8fizhIrAFJTwNIDmp+A5IemPh+AK6KH5k=</DataArray></Points>" +
        polys("3") + tail,
      "piece 0, Points array 'Points': its compression header claims 4294967295 bytes (blocks "
      "of 32768) from 68 compressed: more than 1032 to 1" },
    { "appended.vtp",
      head + ">" + piece("3", "1") +
        "<Points><DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" "
        "format=\"appended\" offset=\"5000\"/></Points>" +
        polys("3") +
        "</Piece></PolyData><AppendedData encoding=\"raw\">_abc</AppendedData>"
        "</VTKFile>\n",
      "piece 0, Points array 'Points': its offset 5000 is beyond the end of the file" },
    { "components.vtp",
      head + ">" + piece("3", "1") +
        "<Points><DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"2\" "
        "format=\"ascii\">0 0 1 0 0 1</DataArray></Points>" +
        polys("3") + tail,
      "piece 0, Points array 'Points' has NumberOfComponents=\"2\", not 3" },
    { "compressor.vtp", head + " compressor=\"vtkZstdDataCompressor\">" + tail,
      "the compressor 'vtkZstdDataCompressor' is not vtkZLibDataCompressor, "
      "vtkLZ4DataCompressor or vtkLZMADataCompressor" },
  });
}
