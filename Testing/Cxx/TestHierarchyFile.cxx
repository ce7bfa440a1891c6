// The .mimesh file (paper section 4.2): vtkMIMeshHierarchyWriter and vtkMIMeshHierarchyReader.
#include "TestSupport.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshHierarchyReader.h"
#include "vtkMIMeshHierarchyWriter.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshPolyDataWriter.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

using namespace mimesh_test;
namespace fs = std::filesystem;

namespace
{
// cow + bull + triceratops fitted to level 3, once per test binary.
vtkMIMeshPipeline* Quadrupeds()
{
  static vtkSmartPointer<vtkMIMeshPipeline> pipeline;
  if (!pipeline)
  {
    pipeline = vtkSmartPointer<vtkMIMeshPipeline>::New();
    pipeline->SetBaseFileName(std::string(MIMESH_MESH_DIR) + "/../quadrupeds-proposed.json");
    pipeline->GetFit()->SetLevel(3);
    EXPECT_TRUE(pipeline->UpdateFit()) << pipeline->GetLastError();
  }
  return pipeline;
}

vtkMIMeshHierarchy* Fitted()
{
  return vtkMIMeshHierarchy::SafeDownCast(Quadrupeds()->GetFit()->GetOutputDataObject(0));
}

std::string Write(const std::string& file, int encoding, bool full, vtkDataObject* mimesh = nullptr)
{
  vtkNew<vtkMIMeshHierarchyWriter> writer;
  writer->SetInputData(mimesh ? mimesh : Fitted());
  writer->SetFileName(file.c_str());
  writer->SetEncoding(encoding);
  writer->SetDoublePrecision(full);
  MessageCollector quiet(writer);
  writer->Write();
  return writer->GetLastError();
}

struct Read
{
  vtkSmartPointer<vtkMIMeshHierarchyReader> Reader = vtkSmartPointer<vtkMIMeshHierarchyReader>::New();
  std::vector<std::string> Errors;
  explicit Read(const std::string& file, bool checkInputs = true)
  {
    this->Reader->SetFileName(file.c_str());
    this->Reader->SetCheckInputFiles(checkInputs);
    MessageCollector messages(this->Reader);
    this->Reader->Update();
    this->Errors = messages.Errors;
  }
  std::string Error() const { return this->Reader->GetLastError(); }
};

std::string Slurp(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void Spit(const std::string& file, const std::string& bytes)
{
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The largest difference between the positions of two hierarchies (inf when they differ in shape).
double Compare(vtkMIMeshHierarchy* a, vtkMIMeshHierarchy* b)
{
  if (a->GetNumberOfInputs() != b->GetNumberOfInputs() || a->GetNumberOfFaces() != b->GetNumberOfFaces() ||
    a->GetNumberOfVertices() != b->GetNumberOfVertices() || a->GetMaxLevel() != b->GetMaxLevel())
  {
    return INFINITY;
  }
  for (vtkIdType f = 0; f < a->GetNumberOfFaces(); ++f)
  {
    vtkIdType ta[3], tb[3];
    a->GetFaceVertices(f, ta);
    b->GetFaceVertices(f, tb);
    if (ta[0] != tb[0] || ta[1] != tb[1] || ta[2] != tb[2] || a->GetFaceNumberOfChildren(f) != b->GetFaceNumberOfChildren(f))
    {
      return INFINITY;
    }
  }
  double worst = 0.0;
  for (int k = 0; k < a->GetNumberOfInputs(); ++k)
  {
    for (vtkIdType i = 0; i < 3 * a->GetNumberOfVertices(); ++i)
    {
      worst = std::max(worst, std::abs(a->GetPositions(k)->GetValue(i) - b->GetPositions(k)->GetValue(i)));
    }
  }
  for (vtkIdType v = 0; v < a->GetNumberOfVertices(); ++v)
  {
    double pa[2], pb[2];
    a->GetVertexParameter(v, pa);
    b->GetVertexParameter(v, pb);
    if (pa[0] != pb[0] || pa[1] != pb[1] || a->GetVertexBaseFace(v) != b->GetVertexBaseFace(v))
    {
      return INFINITY;
    }
  }
  return worst;
}
} // namespace

TEST(HierarchyFile, RoundTripsInBothEncodings)
{
  vtkMIMeshHierarchy* h = Fitted();
  ASSERT_EQ(h->GetMaxLevel(), 3);
  const std::string dir = ScratchDirectory();
  struct Case
  {
    const char* Name;
    int Encoding;
    bool Full;
    double Tolerance; // of positions, relative to 1 (the meshes' coordinates are O(1..20))
  };
  for (const Case& c : { Case{ "binary-double", vtkMIMeshHierarchyWriter::BINARY, true, 0.0 },
         Case{ "text-double", vtkMIMeshHierarchyWriter::TEXT, true, 0.0 },
         Case{ "binary-float", vtkMIMeshHierarchyWriter::BINARY, false, 2e-6 },
         Case{ "text-float", vtkMIMeshHierarchyWriter::TEXT, false, 2e-6 } })
  {
    const std::string file = dir + "/quadrupeds." + c.Name + ".mimesh";
    ASSERT_EQ(Write(file, c.Encoding, c.Full), "") << c.Name;
    Read r(file);
    ASSERT_EQ(r.Error(), "") << c.Name;
    EXPECT_EQ(r.Reader->GetEncoding(), c.Encoding == vtkMIMeshHierarchyWriter::BINARY ? "binary" : "text");
    vtkMIMeshHierarchy* back = r.Reader->GetOutput();
    // Faces, splits, parameters exactly; positions exactly in double, to float rounding else.
    const double difference = Compare(h, back);
    double scale = 0.0;
    for (int k = 0; k < h->GetNumberOfInputs(); ++k)
    {
      scale = std::max(scale, h->GetPositions(k)->GetMaxNorm());
    }
    EXPECT_LE(difference, c.Tolerance * scale) << c.Name;
    // The field arrays: input files (absolute again), correspondences.
    auto* files = vtkStringArray::SafeDownCast(back->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
    auto* original = vtkStringArray::SafeDownCast(h->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
    ASSERT_NE(files, nullptr);
    ASSERT_EQ(files->GetNumberOfValues(), 3);
    for (vtkIdType k = 0; k < 3; ++k)
    {
      EXPECT_EQ(fs::path(std::string(files->GetValue(k))), fs::absolute(fs::path(std::string(original->GetValue(k)))).lexically_normal());
    }
    auto* ids = vtkIdTypeArray::SafeDownCast(back->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::CorrespondingVertex()));
    auto* originalIds = vtkIdTypeArray::SafeDownCast(h->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::CorrespondingVertex()));
    ASSERT_NE(ids, nullptr);
    ASSERT_NE(originalIds, nullptr);
    ASSERT_EQ(ids->GetNumberOfTuples(), 40);
    ASSERT_EQ(ids->GetNumberOfComponents(), 3);
    for (vtkIdType i = 0; i < 120; ++i)
    {
      EXPECT_EQ(ids->GetValue(i), originalIds->GetValue(i));
    }
    // Written again, the same bytes.
    const std::string again = dir + "/again." + c.Name + ".mimesh";
    ASSERT_EQ(Write(again, c.Encoding, c.Full, back), "");
    if (c.Full)
    {
      EXPECT_EQ(Slurp(again), Slurp(file)) << c.Name;
    }
  }
}

TEST(HierarchyFile, StorageAgainstTheInputsAsOBJ)
{
  // Table 2 of the paper: the MIMesh (here to M3) against the K inputs saved as OBJ.
  const std::string dir = ScratchDirectory();
  vtkMIMeshPipeline* p = Quadrupeds();
  long long obj = 0;
  for (int k = 0; k < p->GetNumberOfInputs(); ++k)
  {
    vtkNew<vtkMIMeshPolyDataWriter> writer;
    writer->SetInputConnection(p->GetInputReader(k)->GetOutputPort());
    const std::string file = dir + "/input" + std::to_string(k) + ".obj";
    writer->SetFileName(file.c_str());
    ASSERT_EQ(writer->Write(), 1);
    obj += static_cast<long long>(fs::file_size(file));
  }
  long long sizes[4];
  int i = 0;
  for (int encoding : { vtkMIMeshHierarchyWriter::BINARY, vtkMIMeshHierarchyWriter::TEXT })
  {
    for (bool full : { false, true })
    {
      const std::string file = dir + "/m.mimesh";
      ASSERT_EQ(Write(file, encoding, full), "");
      sizes[i++] = static_cast<long long>(fs::file_size(file));
    }
  }
  vtkMIMeshHierarchy* h = Fitted();
  // 3 inputs x V x 3 floats, plus the base mesh, splits and attributes.
  EXPECT_GE(sizes[0], 3LL * h->GetNumberOfVertices() * 12);
  EXPECT_LE(sizes[0], 3LL * h->GetNumberOfVertices() * 12 + 16LL * h->GetNumberOfFaces());
  std::cout << "storage, cow + bull + triceratops: inputs as OBJ " << obj << " bytes; MIMesh to M3 ("
            << h->GetNumberOfVertices() << " vertices x 3 inputs): binary float " << sizes[0]
            << ", binary double " << sizes[1] << ", text float " << sizes[2] << ", text double "
            << sizes[3] << " bytes\n";
}

TEST(HierarchyFile, RefusesCorruptTruncatedForeignAndIncompleteFiles)
{
  const std::string dir = ScratchDirectory();
  const std::string good = dir + "/good.mimesh";
  ASSERT_EQ(Write(good, vtkMIMeshHierarchyWriter::BINARY, false), "");
  const std::string bytes = Slurp(good);
  auto refusal = [&](const std::string& name, const std::string& content) {
    const std::string file = dir + "/" + name;
    Spit(file, content);
    Read r(file);
    EXPECT_EQ(r.Errors.size(), 1u) << name;
    EXPECT_EQ(r.Reader->GetOutput()->GetNumberOfFaces(), 0) << name;
    const std::string prefix = file + ": ";
    EXPECT_EQ(r.Error().rfind(prefix, 0), 0u) << r.Error();
    return r.Error().substr(std::min(r.Error().size(), prefix.size()));
  };
  // Truncated: every cut is caught by the size line, before anything is parsed.
  EXPECT_EQ(refusal("truncated.mimesh", bytes.substr(0, bytes.size() - 100)),
    "the payload should have " + std::to_string(bytes.size() - 32) + " bytes, the file has " +
      std::to_string(bytes.size() - 132) + " (truncated)");
  EXPECT_EQ(refusal("header-only.mimesh", bytes.substr(0, 20)),
    "the file ends inside its size and checksum (truncated)");
  // One byte changed in the positions.
  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x10);
  EXPECT_EQ(refusal("corrupt.mimesh", flipped), "the checksum does not match (the file is corrupt)");
  // Foreign files and other versions.
  EXPECT_EQ(refusal("cow.mimesh", Slurp(Mesh("cow"))), "not a .mimesh file (it does not start with 'MIMESH')");
  EXPECT_EQ(refusal("empty.mimesh", ""), "not a .mimesh file (it does not start with 'MIMESH')");
  EXPECT_EQ(refusal("v2.mimesh", "MIMESH 2 binary\n" + bytes.substr(16)),
    "unknown header 'MIMESH 2 binary' (this reader knows 'MIMESH 1 binary' and 'MIMESH 1 text')");

  // The text form, edited by hand.
  const std::string textFile = dir + "/good.txt.mimesh";
  ASSERT_EQ(Write(textFile, vtkMIMeshHierarchyWriter::TEXT, false), "");
  const std::string text = Slurp(textFile);
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  };
  vtkMIMeshHierarchy* h = Fitted();
  const std::string V = std::to_string(h->GetNumberOfVertices());
  // A count that the file cannot hold: refused before anything is allocated for it.
  EXPECT_EQ(refusal("huge.mimesh", edited("vertices " + V + "\n", "vertices 4000000000\n")),
    "positions: 4000000000 elements do not fit in the " +
      std::to_string(text.size() - text.find("positions 0")) + " bytes left (truncated or corrupt)");
  // A split of a face that does not exist yet, and one that is split twice.
  EXPECT_EQ(refusal("split.mimesh", edited("split_faces\n0 ", "split_faces\n99999 ")),
    "split 0: face 99999 does not exist yet");
  EXPECT_EQ(refusal("split-twice.mimesh", edited("split_faces\n0 1 ", "split_faces\n0 0 ")),
    "split 1: face 0 is split already");
  // A base triangle with a vertex out of range.
  vtkIdType t[3];
  h->GetFaceVertices(0, t);
  const std::string first = std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]);
  EXPECT_EQ(refusal("triangle.mimesh", edited("triangles\n" + first, "triangles\n" + first + "0")),
    "base triangle 0: vertex " + std::to_string(t[2]) + "0 is out of range (40 base vertices)");
  // A position that is not finite, and one that is not a number.
  const size_t input1 = text.find("positions 1\n") + 12;
  const std::string line = text.substr(input1, text.find('\n', input1) - input1);
  EXPECT_EQ(refusal("nan.mimesh", edited("positions 1\n" + line, "positions 1\nnan 0 0")),
    "vertex 0 on input 1 has a position that is not a finite number");
  EXPECT_EQ(refusal("word.mimesh", edited("positions 1\n" + line, "positions 1\nfour 0 0")),
    "line " + std::to_string(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(input1), '\n') + 1) +
      ": vertex 0 on input 1: 'four' is not a number");
  // Text after the end.
  EXPECT_EQ(refusal("after.mimesh", text + "more\n"),
    "line " + std::to_string(std::count(text.begin(), text.end(), '\n') + 1) + ": text after 'end'");

  // An input file that is missing (the names are relative to the .mimesh file).
  const std::string moved = dir + "/sub/moved.mimesh";
  fs::create_directories(dir + "/sub");
  Spit(moved, text);
  Read r(moved);
  auto* files = vtkStringArray::SafeDownCast(h->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
  const fs::path relative = fs::absolute(fs::path(std::string(files->GetValue(0)))).lexically_normal().lexically_relative(fs::absolute(dir));
  EXPECT_EQ(r.Error(), moved + ": input 0, " + (fs::absolute(dir + "/sub") / relative).lexically_normal().string() + ", is missing");
  EXPECT_EQ(r.Reader->GetOutput()->GetNumberOfFaces(), 0);
  Read unchecked(moved, /*checkInputs=*/false);
  EXPECT_EQ(unchecked.Error(), "");
  EXPECT_EQ(unchecked.Reader->GetOutput()->GetNumberOfVertices(), h->GetNumberOfVertices());
}

TEST(HierarchyFile, WriterRefusesWithoutLeavingAFile)
{
  const std::string dir = ScratchDirectory();
  vtkNew<vtkMIMeshHierarchy> empty;
  const std::string file = dir + "/empty.mimesh";
  EXPECT_EQ(Write(file, vtkMIMeshHierarchyWriter::BINARY, false, empty),
    file + ": no MIMesh to write (the input is empty)");
  EXPECT_FALSE(Exists(file));
  // A MIMesh without input file names.
  vtkNew<vtkMIMeshHierarchy> bare;
  bare->DeepCopy(Fitted());
  bare->GetFieldData()->RemoveArray(vtkMIMeshArrayNames::InputFiles());
  EXPECT_EQ(Write(file, vtkMIMeshHierarchyWriter::TEXT, false, bare),
    file + ": the MIMesh has no input file names (field array " + std::string(vtkMIMeshArrayNames::InputFiles()) +
      ", which vtkMIMeshFit copies from the base mesh)");
  EXPECT_FALSE(Exists(file));
  EXPECT_TRUE(fs::is_empty(dir));
  // Into a directory that does not exist.
  const std::string nowhere = dir + "/no/such/dir/m.mimesh";
  EXPECT_NE(Write(nowhere, vtkMIMeshHierarchyWriter::BINARY, false), "");
  EXPECT_FALSE(Exists(nowhere));
}
