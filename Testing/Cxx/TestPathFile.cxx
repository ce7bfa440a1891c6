// The path file (vtkMIMeshPathReader, vtkMIMeshPathWriter): a written set reads back the same
// offsets, bit for bit, and every defect is refused with the file, the element and the defect.
#include "TestSupport.h"

#include "vtkMIMeshPathReader.h"
#include "vtkMIMeshPathSet.h"
#include "vtkMIMeshPathWriter.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

using namespace mimesh_test;

TEST(PathFile, WrittenPathsReadBackBitForBit)
{
  const std::string dir = ScratchDirectory();
  vtkNew<vtkMIMeshPathSet> a, b;
  a->SetNumberOfBaseVertices(6);
  b->SetNumberOfBaseVertices(6);
  b->SetFrom(1);
  b->SetTo(2);
  const double c1[3] = { 0.1, -2.5e-7, 1.0 / 3.0 }, c2[3] = { 0.0, 1e300, -0.0 };
  a->SetControlOffsets(4, c1, c2);
  vtkNew<vtkMIMeshPathWriter> writer;
  writer->SetFileName((dir + "/p.json").c_str());
  writer->AddPaths(a);
  writer->AddPaths(b);
  writer->SetVertexNames({ "", "", "", "", "ear_left", "" });
  ASSERT_TRUE(writer->Write()) << writer->GetLastError();
  for (bool straight : { true, false })
  {
    writer->SetWriteStraightPaths(straight);
    ASSERT_TRUE(writer->Write()) << writer->GetLastError();
    vtkNew<vtkMIMeshPathReader> reader;
    reader->SetFileName((dir + "/p.json").c_str());
    reader->SetNumberOfBaseVertices(6);
    reader->SetNumberOfInputs(3);
    ASSERT_TRUE(reader->Read()) << reader->GetLastError();
    ASSERT_EQ(reader->GetNumberOfLegs(), 2);
    EXPECT_EQ(reader->FindPaths(1, 2), reader->GetPaths(1));
    EXPECT_EQ(reader->FindPaths(2, 1), nullptr);
    vtkMIMeshPathSet* read = reader->FindPaths(0, 1);
    ASSERT_NE(read, nullptr);
    EXPECT_EQ(read->GetEditedVertices(), std::vector<vtkIdType>{ 4 });
    double r1[3], r2[3];
    read->GetControlOffsets(4, r1, r2);
    for (int j = 0; j < 3; ++j)
    {
      EXPECT_EQ(r1[j], c1[j]);
      EXPECT_EQ(r2[j], c2[j]);
    }
    EXPECT_TRUE(reader->GetPaths(1)->GetEditedVertices().empty());
  }
  EXPECT_EQ(Listing(dir), std::vector<std::string>{ "p.json" });
}

TEST(PathFile, RefusesEachDefectNamingTheFileTheElementAndTheDefect)
{
  const std::string dir = ScratchDirectory();
  const std::string file = dir + "/p.json";
  auto refusal = [&](const std::string& legs, vtkIdType nv = 4) -> std::string
  {
    WriteText(file, "{\"format\": \"mimesh-paths\", \"version\": 1, \"base_vertices\": " +
                      std::to_string(nv) + ", \"legs\": " + legs + "}");
    vtkNew<vtkMIMeshPathReader> reader;
    reader->SetFileName(file.c_str());
    reader->SetNumberOfBaseVertices(4);
    reader->SetNumberOfInputs(3);
    reader->SetVertexNames({ "nose", "", "ear_left", "tail" });
    MessageCollector messages(reader);
    if (reader->Read())
    {
      return "";
    }
    EXPECT_EQ(messages.Errors.size(), 1u);
    EXPECT_EQ(reader->GetNumberOfLegs(), 0) << "nothing is kept";
    EXPECT_EQ(messages.Errors.empty() ? "" : messages.Errors[0], reader->GetLastError());
    return reader->GetLastError().substr(file.size() + 2);
  };
  const std::string ok = "[{\"from\": 0, \"to\": 1, \"paths\": [{\"vertex\": 2, "
                         "\"c1\": [0, 0, 1], \"c2\": [0, 0, 0]}]}]";
  EXPECT_EQ(refusal(ok), "");
  EXPECT_EQ(refusal(ok, 52),
    "the paths are for a base mesh of 52 vertices, the MIMesh's has 4 (a path file of another "
    "base mesh)");
  // A path's name must be the MIMesh's name of its vertex, where both have one.
  const auto named = [](int vertex, const std::string& name)
  {
    return "[{\"from\": 0, \"to\": 1, \"paths\": [{\"vertex\": " + std::to_string(vertex) +
           ", \"name\": " + name + ", \"c1\": [0, 0, 1], \"c2\": [0, 0, 0]}]}]";
  };
  EXPECT_EQ(refusal(named(2, "\"ear_left\"")), "");
  EXPECT_EQ(refusal(named(1, "\"ear_right\"")), "") << "vertex 1 has no name in the MIMesh";
  EXPECT_EQ(refusal(named(3, "\"ear_left\"")),
    "leg 0, path 0: base vertex 3 is 'ear_left' in the path file but 'tail' in the MIMesh (a "
    "path file of another base mesh)");
  EXPECT_EQ(refusal(named(3, "7")), "leg 0, path 0: 'name' must be a string, found 7");
  EXPECT_EQ(refusal("[{\"from\": 0, \"to\": 3, \"paths\": []}]"),
    "leg 0: 'to' is target 3, which does not exist: the MIMesh has 3 inputs (0..2)");
  EXPECT_EQ(
    refusal("[{\"from\": 1, \"to\": 1, \"paths\": []}]"), "leg 0 runs from target 1 to itself");
  EXPECT_EQ(refusal("[{\"from\": 0, \"to\": 1, \"paths\": [{\"vertex\": 2, \"c1\": [0, 0, 1e999], "
                    "\"c2\": [0, 0, 0]}]}]"),
    "not valid JSON: number overflow parsing '1e999'");
  EXPECT_EQ(refusal("[{\"from\": 0, \"to\": 1, \"paths\": [{\"vertex\": 2, \"c1\": [0, 0, 1], "
                    "\"c2\": [0, null, 0]}]}]"),
    "leg 0, path 0 (base vertex 2): 'c2' must be 3 finite numbers, found [0,null,0]");
  EXPECT_EQ(refusal("[{\"from\": 0, \"to\": 1, \"paths\": [{\"vertex\": 4, \"c1\": [0, 0, 1], "
                    "\"c2\": [0, 0, 0]}]}]"),
    "leg 0, path 0: base vertex 4 does not exist (the base mesh has 4 vertices)");
  EXPECT_EQ(refusal("[{\"from\": 0, \"to\": 1, \"paths\": [{\"vertex\": 1, \"c1\": [0, 0, 1], "
                    "\"c2\": [0, 0, 0]}, {\"vertex\": 1, \"c1\": [0, 0, 1], \"c2\": [0, 0, 0]}]}]"),
    "leg 0, path 1: base vertex 1 has a path already in this leg");
  EXPECT_EQ(refusal("[{\"from\": 0, \"to\": 1, \"paths\": []}, {\"from\": 0, \"to\": 1, "
                    "\"paths\": []}]"),
    "legs 0 and 1 both run from target 0 to 1");
  EXPECT_EQ(refusal("[]"), "'legs' must list at least one leg");
  WriteText(file, "{\"format\": \"mimesh-base\", \"version\": 1}");
  vtkNew<vtkMIMeshPathReader> reader;
  reader->SetFileName(file.c_str());
  MessageCollector messages(reader);
  EXPECT_FALSE(reader->Read());
  EXPECT_EQ(reader->GetLastError(), file + ": not a path file: 'format' must be \"mimesh-paths\"");

  // The writer refuses what the reader would.
  vtkNew<vtkMIMeshPathSet> paths;
  paths->SetNumberOfBaseVertices(4);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double bad[3] = { nan, 0.0, 0.0 }, zero[3] = { 0.0, 0.0, 0.0 };
  paths->SetControlOffsets(3, bad, zero);
  vtkNew<vtkMIMeshPathWriter> writer;
  writer->SetFileName((dir + "/w.json").c_str());
  MessageCollector writerMessages(writer);
  EXPECT_FALSE(writer->Write());
  EXPECT_EQ(writer->GetLastError(), dir + "/w.json: no path set to write");
  writer->AddPaths(paths);
  EXPECT_FALSE(writer->Write());
  EXPECT_EQ(writer->GetLastError(),
    dir + "/w.json: leg 0: base vertex 3 has a control offset that is not a finite number");
  EXPECT_EQ(writerMessages.Errors.size(), 2u);
  EXPECT_EQ(Listing(dir), std::vector<std::string>{ "p.json" }) << "a refused write leaves no file";
}
