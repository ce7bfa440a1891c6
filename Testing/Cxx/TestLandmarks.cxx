// Base meshes from landmarks (paper section 3.1): the landmark file and its refusals, the
// proposal that keeps exactly the landmarks, and the authored quadruped base mesh
// (Data/quadrupeds.json): reproducible from its landmarks, valid on cow, bull and triceratops,
// with curves close to the exact geodesics.
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseMeshReader.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshExactGeodesic.h"
#include "vtkMIMeshLandmarkReader.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshUntangleBaseMesh.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>

using namespace mimesh_test;

namespace
{
std::string DataFile(const std::string& name)
{
  return std::string(MIMESH_MESH_DIR) + "/../" + name;
}

// The landmark file's error for `landmarks` (the JSON list), or "" if it reads.
std::string LandmarkError(const std::string& landmarks, const std::string& head = "")
{
  static int counter = 0;
  const std::string file = ScratchDirectory() + "/landmarks" + std::to_string(counter++) + ".json";
  WriteText(file,
    head.empty()
      ? "{\"format\": \"mimesh-landmarks\", \"version\": 1, \"inputs\": [\"a.off\", \"b.off\"],\n"
        " \"landmarks\": " +
          landmarks + "}\n"
      : head);
  vtkNew<vtkMIMeshLandmarkReader> reader;
  reader->SetFileName(file.c_str());
  MessageCollector messages(reader);
  const bool ok = reader->Read();
  EXPECT_EQ(ok, reader->GetLastError().empty());
  EXPECT_EQ(messages.Errors.size(), ok ? 0u : 1u) << "exactly one error";
  if (ok)
  {
    return "";
  }
  EXPECT_EQ(reader->GetIds()->GetNumberOfTuples(), 0) << "nothing passes a refusal";
  const std::string prefix = file + ": ";
  EXPECT_EQ(reader->GetLastError().compare(0, prefix.size(), prefix), 0) << reader->GetLastError();
  return reader->GetLastError().substr(prefix.size());
}

const char* const FourLandmarks = R"([
  {"name": "a", "ids": [0, 10]}, {"name": "b", "ids": [1, 11], "how": "by hand"},
  {"name": "c", "ids": [2, 12]}, {"name": "d", "ids": [3, 13]}])";

struct Proposal
{
  int Status;
  std::string Error;
  std::vector<std::string> Errors;
  vtkSmartPointer<vtkPolyData> Base;
};

// Proposes a base mesh for `meshes` with the given landmarks (tuples of K ids, names).
Proposal Propose(const std::vector<std::string>& meshes,
  const std::vector<std::vector<vtkIdType>>& ids, const std::vector<std::string>& names,
  const char* source = nullptr)
{
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  std::vector<vtkSmartPointer<vtkMIMeshReader>> readers;
  for (const auto& m : meshes)
  {
    auto reader = vtkSmartPointer<vtkMIMeshReader>::New();
    reader->SetFileName(Mesh(m).c_str());
    propose->AddInputConnection(reader->GetOutputPort());
    readers.push_back(reader);
  }
  vtkNew<vtkIdTypeArray> idArray;
  idArray->SetNumberOfComponents(ids.empty() ? 1 : static_cast<int>(ids[0].size()));
  for (const auto& tuple : ids)
  {
    idArray->InsertNextTypedTuple(tuple.data());
  }
  vtkNew<vtkStringArray> nameArray;
  for (const auto& n : names)
  {
    nameArray->InsertNextValue(n);
  }
  propose->SetLandmarks(idArray, nameArray);
  propose->SetLandmarkSource(source);
  MessageCollector messages(propose);
  const int status = propose->GetExecutive()->Update();
  return { status, propose->GetLastError(), messages.Errors, propose->GetOutput() };
}

std::vector<vtkIdType> Triangle(vtkPolyData* base, vtkIdType f)
{
  vtkIdType npts;
  const vtkIdType* pts;
  base->GetPolys()->GetCellAtId(f, npts, pts);
  return { pts[0], pts[1], pts[2] };
}
} // namespace

TEST(Landmarks, ReadsIdsNamesAndInputs)
{
  const std::string file = ScratchDirectory() + "/landmarks.json";
  WriteText(
    file, std::string("{\"format\": \"mimesh-landmarks\", \"version\": 1, // comments are allowed\n"
                      " \"inputs\": [\"meshes/a.off\", \"/abs/b.off\"], \"landmarks\": ") +
            FourLandmarks + "}\n");
  vtkNew<vtkMIMeshLandmarkReader> reader;
  reader->SetFileName(file.c_str());
  ASSERT_TRUE(reader->Read()) << reader->GetLastError();
  ASSERT_EQ(reader->GetIds()->GetNumberOfTuples(), 4);
  EXPECT_EQ(reader->GetIds()->GetNumberOfComponents(), 2);
  EXPECT_EQ(reader->GetIds()->GetTypedComponent(1, 0), 1);
  EXPECT_EQ(reader->GetIds()->GetTypedComponent(3, 1), 13);
  EXPECT_EQ(reader->GetNames()->GetValue(1), "b");
  EXPECT_EQ(reader->GetInputs(), (std::vector<std::string>{ "meshes/a.off", "/abs/b.off" }));
  EXPECT_EQ(reader->CheckInputs({ "x/a.off", "b.off" }), "");
  EXPECT_EQ(reader->CheckInputs({ "b.off", "a.off" }),
    file + ": input 0 of the landmarks is meshes/a.off, but the mesh given is b.off");
  EXPECT_EQ(reader->CheckInputs({ "a.off" }),
    file + ": the landmarks are for 2 inputs, but 1 meshes were given");
}

TEST(Landmarks, EveryDefectOfTheFileIsNamed)
{
  EXPECT_EQ(LandmarkError(FourLandmarks), "");
  EXPECT_EQ(LandmarkError("", "{\"format\": \"mimesh-base\", \"version\": 1}"),
    "not a landmark file: 'format' must be \"mimesh-landmarks\"");
  EXPECT_EQ(LandmarkError("", "{\"format\": \"mimesh-landmarks\", \"version\": 2}"),
    "version 2 is newer than this reader, which reads version 1");
  EXPECT_EQ(LandmarkError("", "{\"format\": \"mimesh-landmarks\",\n \"version\": 1,,}"),
    "not valid JSON at line 2, column 15: syntax error while parsing object key - unexpected ','; "
    "expected "
    "string literal");
  EXPECT_EQ(LandmarkError(
              "", "{\"format\": \"mimesh-landmarks\", \"version\": 1, \"inputs\": [\"a.off\"]}"),
    "'inputs' must list at least 2 mesh files (the method morphs K >= 2)");
  EXPECT_EQ(LandmarkError("[]"), "'landmarks' must list at least 4 landmarks (a tetrahedron)");
  EXPECT_EQ(LandmarkError(R"([{"name": "a", "ids": [0, 10]}, {"name": "b", "ids": [1, 11]},
    {"name": "c", "ids": [2, 12]}, [3, 13]])"),
    "landmark 3 must be an object with 'name' and 'ids'");
  EXPECT_EQ(LandmarkError(R"([{"name": "a", "ids": [0, 10]}, {"name": "b", "ids": [1, 11]},
    {"name": "c", "ids": [2]}, {"name": "d", "ids": [3, 13]}])"),
    "landmark 2 (c) has 1 ids, but there are 2 inputs");
  EXPECT_EQ(LandmarkError(R"([{"name": "a", "ids": [0, 10]}, {"name": "b", "ids": [1, -11]},
    {"name": "c", "ids": [2, 12]}, {"name": "d", "ids": [3, 13]}])"),
    "landmark 1 (b): the id on input 1 is negative (-11)");
  EXPECT_EQ(LandmarkError(R"([{"name": "a", "ids": [0, 10]}, {"name": "b", "ids": [1, 1.5]},
    {"name": "c", "ids": [2, 12]}, {"name": "d", "ids": [3, 13]}])"),
    "landmark 1 (b): the id on input 1 must be an integer, found 1.5");
  EXPECT_EQ(LandmarkError(R"([{"name": "a", "ids": [0, 10]}, {"name": "b", "ids": [1, 11]},
    {"name": "a", "ids": [2, 12]}, {"name": "d", "ids": [3, 13]}])"),
    "landmarks 0 and 2 are both named 'a'");
  EXPECT_EQ(LandmarkError(R"([{"name": "a", "ids": [0, 10]}, {"name": "b", "ids": [1, 11]},
    {"name": "c", "ids": [2, 12]}, {"ids": [3, 13]}])"),
    "landmark 3 has no 'name'");
  EXPECT_EQ(LandmarkError(R"([{"name": "a", "ids": [0, 10]}, {"name": "b", "idz": [1, 11]},
    {"name": "c", "ids": [2, 12]}, {"name": "d", "ids": [3, 13]}])"),
    "landmark 1: unknown key 'idz' (expected 'name', 'ids', 'how')");
  EXPECT_EQ(
    LandmarkError(R"([{"name": "a", "ids": [0, 10]}, {"name": "b", "ids": [1, 11], "how": 3},
    {"name": "c", "ids": [2, 12]}, {"name": "d", "ids": [3, 13]}])"),
    "landmark 1 (b): 'how' must be a string");
  EXPECT_EQ(LandmarkError("", "{}").substr(0, 14), "not a landmark");
  vtkNew<vtkMIMeshLandmarkReader> missing;
  missing->SetFileName("/nonexistent/landmarks.json");
  MessageCollector messages(missing);
  EXPECT_FALSE(missing->Read());
  EXPECT_EQ(missing->GetLastError(), "/nonexistent/landmarks.json: cannot open the file");
}

// The base vertices are exactly the landmarks, in their order, with their ids and names on
// every input; the connectivity is S^1 simplified onto them: a closed genus-0 surface.
TEST(Landmarks, ProposalKeepsExactlyTheLandmarks)
{
  vtkNew<vtkMIMeshLandmarkReader> reader;
  reader->SetFileName(DataFile("quadrupeds-landmarks.json").c_str());
  ASSERT_TRUE(reader->Read()) << reader->GetLastError();
  const vtkIdType n = reader->GetIds()->GetNumberOfTuples();
  ASSERT_EQ(n, 52);
  std::vector<std::vector<vtkIdType>> ids;
  std::vector<std::string> names;
  for (vtkIdType l = 0; l < n; ++l)
  {
    ids.push_back({ reader->GetIds()->GetTypedComponent(l, 0),
      reader->GetIds()->GetTypedComponent(l, 1), reader->GetIds()->GetTypedComponent(l, 2) });
    names.push_back(reader->GetNames()->GetValue(l));
  }
  const Proposal p = Propose({ "cow", "bull", "triceratops" }, ids, names);
  ASSERT_EQ(p.Status, 1) << p.Error;
  ASSERT_EQ(p.Base->GetNumberOfPoints(), n);
  EXPECT_EQ(p.Base->GetNumberOfPolys(), 2 * n - 4);
  auto* corresponding = vtkIdTypeArray::SafeDownCast(
    p.Base->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  auto* vertexNames = vtkStringArray::SafeDownCast(
    p.Base->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::VertexName()));
  ASSERT_TRUE(corresponding && vertexNames);
  vtkNew<vtkMIMeshReader> cow;
  cow->SetFileName(Mesh("cow").c_str());
  cow->Update();
  for (vtkIdType b = 0; b < n; ++b)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(corresponding->GetTypedComponent(b, k), ids[b][k]) << names[b] << " on input " << k;
    }
    EXPECT_EQ(vertexNames->GetValue(b), names[b]);
    double a[3], c[3];
    p.Base->GetPoint(b, a);
    cow->GetOutput()->GetPoint(ids[b][0], c);
    EXPECT_EQ(a[0], c[0]); // S^1's own positions
    EXPECT_EQ(a[1], c[1]);
  }
  vtkNew<vtkMIMeshBaseTopology> topology;
  ASSERT_TRUE(topology->Build(p.Base));
  EXPECT_EQ(topology->GetNumberOfEdges(), 3 * n - 6);
}

TEST(Landmarks, EveryDefectOfTheLandmarksIsNamed)
{
  const std::vector<std::string> names = { "nose", "tail", "hoof", "back", "belly" };
  std::vector<std::vector<vtkIdType>> ids = { { 0, 10 }, { 100, 110 }, { 200, 210 }, { 300, 310 },
    { 400, 410 } };
  auto error = [&](const std::vector<std::vector<vtkIdType>>& i, const std::vector<std::string>& n,
                 const char* source = "lm.json")
  {
    const Proposal p = Propose({ "cow", "bull" }, i, n, source);
    EXPECT_EQ(p.Status, p.Error.empty() ? 1 : 0);
    EXPECT_EQ(p.Errors.size(), p.Error.empty() ? 0u : 1u) << "exactly one error";
    if (!p.Error.empty())
    {
      EXPECT_EQ(p.Base->GetNumberOfPoints(), 0) << "nothing passes a refusal";
    }
    return p.Error;
  };
  EXPECT_EQ(error(ids, names), "");
  auto outOfRange = ids;
  outOfRange[2][1] = 6200;
  EXPECT_EQ(error(outOfRange, names), "lm.json: landmark 2 (hoof): id 6200 on input 1 (" +
                                        Mesh("bull") + ") is out of range (6200 vertices)");
  auto twice = ids;
  twice[3][0] = 100;
  EXPECT_EQ(error(twice, names),
    "lm.json: landmark 1 (tail) and landmark 3 (back) are both vertex 100 of input 0 (" +
      Mesh("cow") + ")");
  EXPECT_EQ(error(ids, { "a", "b" }), "lm.json: 2 landmark names for 5 landmarks");
  EXPECT_EQ(error({ ids[0], ids[1], ids[2] }, {}, nullptr),
    "a base mesh needs at least 4 landmarks (a tetrahedron), got 3");
  EXPECT_EQ(error({ { 0, 10, 20 }, { 100, 110, 120 }, { 200, 210, 220 }, { 300, 310, 320 } }, {}),
    "lm.json: landmark 0 has 3 ids, but there are 2 inputs");
}

// Data/quadrupeds.json is what `mimesh base ... --landmarks quadrupeds-landmarks.json` makes
// (Data/README.md), so that it can be made again.
TEST(Landmarks, QuadrupedBaseMeshIsReproducibleFromItsLandmarks)
{
  vtkNew<vtkMIMeshLandmarkReader> landmarks;
  landmarks->SetFileName(DataFile("quadrupeds-landmarks.json").c_str());
  ASSERT_TRUE(landmarks->Read()) << landmarks->GetLastError();
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  std::vector<vtkSmartPointer<vtkMIMeshReader>> readers;
  for (const auto& input : landmarks->GetInputs())
  {
    auto reader = vtkSmartPointer<vtkMIMeshReader>::New();
    reader->SetFileName(DataFile(input).c_str());
    propose->AddInputConnection(reader->GetOutputPort());
    readers.push_back(reader);
  }
  propose->SetLandmarks(landmarks->GetIds(), landmarks->GetNames());
  // Then, as `mimesh base` does, base edges whose curves detour are flipped.
  vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
  untangle->SetBaseConnection(propose->GetOutputPort());
  for (const auto& reader : readers)
  {
    untangle->AddMeshConnection(reader->GetOutputPort());
  }
  untangle->Update();
  ASSERT_EQ(propose->GetLastError(), "");
  ASSERT_EQ(untangle->GetLastError(), "");
  // Curves detoured on the simplified cow's connectivity (on the bull and the triceratops);
  // the flips leave none. How many is the tool's business (23 and 15 today, printed); what
  // must hold is that none is left and that the result is the committed file.
  std::cout << untangle->GetNumberOfDetoursBefore() << " curves detoured, "
            << untangle->GetFlips().size() << " base edges flipped\n";
  EXPECT_TRUE(untangle->GetDetours().empty());
  vtkNew<vtkMIMeshBaseMeshReader> committed;
  committed->SetFileName(DataFile("quadrupeds.json").c_str());
  committed->Update();
  ASSERT_EQ(committed->GetLastError(), "");
  vtkPolyData* a = untangle->GetOutput();
  vtkPolyData* b = committed->GetOutput();
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetNumberOfPolys(), b->GetNumberOfPolys());
  for (vtkIdType f = 0; f < a->GetNumberOfPolys(); ++f)
  {
    EXPECT_EQ(Triangle(a, f), Triangle(b, f)) << "triangle " << f;
  }
  auto* ia = vtkIdTypeArray::SafeDownCast(
    a->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  auto* ib = vtkIdTypeArray::SafeDownCast(
    b->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  ASSERT_TRUE(ia && ib);
  for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(ia->GetTypedComponent(v, k), ib->GetTypedComponent(v, k)) << "vertex " << v;
    }
  }
}

// The authored base mesh partitions all three quadrupeds into disks without flipped parameter
// triangles, and its curves stay within 1% of the exact geodesics: a curve much longer than
// the geodesic between its corners detours around a feature that does not correspond (the
// proposal matched by position had detours up to 9.5 times).
TEST(Landmarks, QuadrupedBaseMeshPartitionsEveryInput)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(DataFile("quadrupeds.json"));
  ASSERT_TRUE(pipeline->Update()) << pipeline->GetLastError();
  ASSERT_EQ(pipeline->GetNumberOfInputs(), 3);
  const double medianBound[] = { 1.005, 1.005, 1.005 };
  const double maxBound[] = { 1.01, 1.01, 1.01 };
  for (int k = 0; k < 3; ++k)
  {
    vtkMIMeshPatchPartition* p = pipeline->GetPartition(k);
    EXPECT_EQ(p->GetNumberOfPatches(), 100) << "input " << k;
    EXPECT_EQ(p->GetNumberOfCurves(), 150) << "input " << k;
    EXPECT_EQ(p->GetNumberOfProblems(), 0) << p->GetValidationReport();
    // Curves whose search along the mesh edges was closed off (traced across faces instead).
    const int repairs[] = { 17, 19, 18 };
    EXPECT_EQ(p->GetNumberOfRepairs(), repairs[k]) << p->GetRepairReport();
    EXPECT_EQ(pipeline->GetParameterization(k)->GetNumberOfFlippedTriangles(), 0) << "input " << k;
    EXPECT_TRUE(pipeline->GetParameterization(k)->GetIsBijective()) << "input " << k;
    vtkNew<vtkMIMeshExactGeodesic> exact;
    exact->SetMesh(pipeline->GetInputReader(k)->GetOutput());
    std::vector<double> r = exact->CurveRatios(pipeline->GetBaseReader()->GetOutput(), k, p);
    ASSERT_EQ(r.size(), 150u);
    std::sort(r.begin(), r.end());
    std::cout << "input " << k << ": curve length / exact geodesic min " << r.front() << ", median "
              << r[r.size() / 2] << ", 90th percentile " << r[r.size() * 9 / 10] << ", max "
              << r.back() << "\n";
    EXPECT_GE(r.front(), 1.0 - 1e-9) << "no curve is shorter than the geodesic";
    EXPECT_LT(r[r.size() / 2], medianBound[k]) << "input " << k;
    EXPECT_LE(r.back(), maxBound[k]) << "input " << k;
  }
}

// vtkMIMeshUntangleBaseMesh refuses what it cannot measure, each time with one error, and
// leaves a base mesh whose curves do not detour unchanged.
TEST(Landmarks, UntangleRefusesMismatchesAndKeepsAnUntangledMesh)
{
  vtkNew<vtkMIMeshBaseMeshReader> base;
  base->SetFileName(DataFile("quadrupeds.json").c_str());
  std::vector<vtkSmartPointer<vtkMIMeshReader>> readers;
  for (const char* name : { "cow", "bull", "triceratops" })
  {
    auto reader = vtkSmartPointer<vtkMIMeshReader>::New();
    reader->SetFileName(Mesh(name).c_str());
    readers.push_back(reader);
  }
  {
    vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
    untangle->SetBaseConnection(base->GetOutputPort());
    untangle->AddMeshConnection(readers[0]->GetOutputPort());
    untangle->AddMeshConnection(readers[1]->GetOutputPort());
    MessageCollector messages(untangle);
    EXPECT_EQ(untangle->GetExecutive()->Update(), 0);
    ASSERT_EQ(messages.Errors.size(), 1u);
    EXPECT_EQ(untangle->GetLastError(),
      "the base mesh names vertices on 3 inputs but 2 inputs are connected");
    EXPECT_EQ(untangle->GetOutput()->GetNumberOfPolys(), 0);
  }
  {
    // The bull in the cow's place: the cow's ids partition it into nothing valid.
    vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
    untangle->SetBaseConnection(base->GetOutputPort());
    untangle->AddMeshConnection(readers[2]->GetOutputPort());
    untangle->AddMeshConnection(readers[1]->GetOutputPort());
    untangle->AddMeshConnection(readers[2]->GetOutputPort());
    MessageCollector messages(untangle);
    EXPECT_EQ(untangle->GetExecutive()->Update(), 0);
    ASSERT_EQ(messages.Errors.size(), 1u) << untangle->GetLastError();
    EXPECT_EQ(
      untangle->GetLastError().rfind("the base mesh does not partition every input: ", 0), 0u)
      << untangle->GetLastError();
  }
  {
    // The committed mesh is already untangled: nothing detours, nothing is flipped.
    vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
    untangle->SetBaseConnection(base->GetOutputPort());
    for (const auto& reader : readers)
    {
      untangle->AddMeshConnection(reader->GetOutputPort());
    }
    untangle->Update();
    ASSERT_EQ(untangle->GetLastError(), "");
    EXPECT_EQ(untangle->GetNumberOfDetoursBefore(), 0);
    EXPECT_TRUE(untangle->GetFlips().empty());
    vtkPolyData* in = base->GetOutput();
    vtkPolyData* out = untangle->GetOutput();
    ASSERT_EQ(in->GetNumberOfPolys(), out->GetNumberOfPolys());
    for (vtkIdType f = 0; f < in->GetNumberOfPolys(); ++f)
    {
      EXPECT_EQ(Triangle(in, f), Triangle(out, f)) << "triangle " << f;
    }
  }
}
