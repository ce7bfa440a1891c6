// A full base mesh from a few landmarks (issue 18, vtkMIMeshCompleteBaseMesh): the quadrupeds'
// 16 tips and joints (Data/quadrupeds-tips.json) completed to 52 vertices that keep the
// landmarks, carry the added ones to every input through the landmarks' own map, and partition
// every input; and the refusals.
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseMeshWriter.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshCompleteBaseMesh.h"
#include "vtkMIMeshErrorTable.h"
#include "vtkMIMeshExactGeodesic.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshLandmarkReader.h"
#include "vtkMIMeshParameterize.h"
#include "vtkMIMeshPatchPartition.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshUntangleBaseMesh.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace mimesh_test;

namespace
{
const char* const Quadrupeds[] = { "cow", "bull", "triceratops" };

struct Chain
{
  vtkNew<vtkMIMeshLandmarkReader> Landmarks;
  std::vector<vtkSmartPointer<vtkMIMeshReader>> Readers;
  vtkNew<vtkMIMeshProposeBaseMesh> Propose;
  vtkNew<vtkMIMeshUntangleBaseMesh> Untangle;
  vtkNew<vtkMIMeshCompleteBaseMesh> Complete;

  // `mimesh base --landmarks quadrupeds-tips.json --vertices N`, up to the completion.
  explicit Chain(int vertices)
  {
    this->Landmarks->SetFileName(
      (std::string(MIMESH_MESH_DIR) + "/../quadrupeds-tips.json").c_str());
    this->Landmarks->Read();
    this->Propose->SetLandmarks(this->Landmarks->GetIds(), this->Landmarks->GetNames());
    this->Untangle->SetBaseConnection(this->Propose->GetOutputPort());
    this->Complete->SetBaseConnection(this->Untangle->GetOutputPort());
    this->Complete->SetTargetVertices(vertices);
    for (const char* name : Quadrupeds)
    {
      auto reader = vtkSmartPointer<vtkMIMeshReader>::New();
      reader->SetFileName(Mesh(name).c_str());
      this->Propose->AddInputConnection(reader->GetOutputPort());
      this->Untangle->AddMeshConnection(reader->GetOutputPort());
      this->Complete->AddMeshConnection(reader->GetOutputPort());
      this->Readers.push_back(reader);
    }
  }
};

// Input k's cut mesh parameterized by `base`.
vtkSmartPointer<vtkPolyData> Parameterized(vtkPolyData* mesh, vtkPolyData* base, int k)
{
  vtkNew<vtkMIMeshPatchPartition> partition;
  partition->SetInputData(0, mesh);
  partition->SetInputData(1, base);
  partition->SetInputIndex(k);
  vtkNew<vtkMIMeshParameterize> parameterize;
  parameterize->SetInputConnection(0, partition->GetOutputPort(0));
  parameterize->SetInputData(1, base);
  parameterize->Update();
  EXPECT_EQ(parameterize->GetNumberOfFlippedTriangles(), 0) << "input " << k;
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(parameterize->GetOutput());
  return out;
}
}

TEST(CompleteBaseMesh, SixteenTipsBecomeFiftyTwoVerticesCarriedThroughTheirMap)
{
  Chain chain(52);
  ASSERT_EQ(chain.Landmarks->GetIds()->GetNumberOfTuples(), 16);
  chain.Untangle->Update();
  vtkSmartPointer<vtkPolyData> coarse = chain.Untangle->GetOutput();
  ASSERT_EQ(coarse->GetNumberOfPoints(), 16) << chain.Untangle->GetLastError();
  MessageCollector messages(chain.Complete);
  chain.Complete->Update();
  ASSERT_EQ(chain.Complete->GetLastError(), "");
  EXPECT_TRUE(messages.Errors.empty());
  vtkPolyData* base = chain.Complete->GetOutput();

  // 52 vertices of a closed genus-0 triangulation: 2 V - 4 faces, 3 V - 6 edges.
  ASSERT_EQ(base->GetNumberOfPoints(), 52);
  EXPECT_EQ(base->GetNumberOfPolys(), 100);
  vtkNew<vtkMIMeshBaseTopology> topology;
  ASSERT_TRUE(topology->Build(base)) << topology->GetLastError();
  EXPECT_EQ(topology->GetNumberOfEdges(), 150);

  // The landmarks first, with their ids and names; the added vertices unnamed, every vertex
  // distinct and in range on every input.
  auto* ids = vtkIdTypeArray::SafeDownCast(
    base->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  auto* names = vtkStringArray::SafeDownCast(
    base->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::VertexName()));
  ASSERT_TRUE(ids && names);
  ASSERT_EQ(ids->GetNumberOfComponents(), 3);
  for (vtkIdType b = 0; b < 52; ++b)
  {
    for (int k = 0; k < 3 && b < 16; ++k)
    {
      EXPECT_EQ(ids->GetTypedComponent(b, k), chain.Landmarks->GetIds()->GetTypedComponent(b, k));
    }
    EXPECT_EQ(names->GetValue(b), b < 16 ? chain.Landmarks->GetNames()->GetValue(b) : "");
  }
  for (int k = 0; k < 3; ++k)
  {
    std::set<vtkIdType> distinct;
    for (vtkIdType b = 0; b < 52; ++b)
    {
      const vtkIdType id = ids->GetTypedComponent(b, k);
      EXPECT_GE(id, 0);
      EXPECT_LT(id, chain.Readers[k]->GetOutput()->GetNumberOfPoints());
      distinct.insert(id);
    }
    EXPECT_EQ(distinct.size(), 52u) << "input " << k;
  }

  // Carried through the map: each added vertex lies, on every input, in the landmarks' patch
  // it lies in on the cow, or in one that touches it (its nearest vertex can be across a curve).
  std::vector<vtkSmartPointer<vtkPolyData>> cuts;
  for (int k = 0; k < 3; ++k)
  {
    cuts.push_back(Parameterized(chain.Readers[k]->GetOutput(), coarse, k));
  }
  vtkNew<vtkMIMeshBaseTopology> coarseTopology;
  ASSERT_TRUE(coarseTopology->Build(coarse));
  auto corners = [&](vtkIdType f)
  {
    const auto& c = coarseTopology->Face(f);
    return std::set<vtkIdType>(c.begin(), c.end());
  };
  for (vtkIdType b = 16; b < 52; ++b)
  {
    auto* face0 = cuts[0]->GetPointData()->GetArray(vtkMIMeshArrayNames::BaseFace());
    const auto f0 =
      corners(static_cast<vtkIdType>(face0->GetComponent(ids->GetTypedComponent(b, 0), 0)));
    for (int k = 1; k < 3; ++k)
    {
      auto* face = cuts[k]->GetPointData()->GetArray(vtkMIMeshArrayNames::BaseFace());
      const auto fk =
        corners(static_cast<vtkIdType>(face->GetComponent(ids->GetTypedComponent(b, k), 0)));
      int shared = 0;
      for (vtkIdType c : fk)
      {
        shared += static_cast<int>(f0.count(c));
      }
      EXPECT_GE(shared, 1) << "added base vertex " << b << " on input " << k;
    }
  }

  // And the completed base mesh partitions every input (before any untangling).
  for (int k = 0; k < 3; ++k)
  {
    vtkNew<vtkMIMeshPatchPartition> partition;
    partition->SetInputData(0, chain.Readers[k]->GetOutput());
    partition->SetInputData(1, base);
    partition->SetInputIndex(k);
    partition->Update();
    EXPECT_EQ(partition->GetLastError(), "") << "input " << k;
    EXPECT_EQ(partition->GetNumberOfPatches(), 100) << "input " << k;
  }
}

TEST(CompleteBaseMesh, FewerVerticesThanLandmarksKeepTheLandmarksAlone)
{
  Chain chain(10);
  chain.Complete->Update();
  ASSERT_EQ(chain.Complete->GetLastError(), "");
  EXPECT_EQ(chain.Complete->GetOutput()->GetNumberOfPoints(), 16);
  EXPECT_EQ(chain.Complete->GetOutput()->GetNumberOfPolys(), 28);
}

TEST(CompleteBaseMesh, EveryRefusalIsOneError)
{
  // A base mesh without correspondences.
  {
    vtkNew<vtkMIMeshCompleteBaseMesh> complete;
    complete->SetInputData(0, OctahedronMesh());
    complete->AddInputData(1, OctahedronMesh());
    complete->AddInputData(1, OctahedronMesh());
    MessageCollector messages(complete);
    complete->Update();
    EXPECT_EQ(complete->GetLastError(),
      "the landmarks' base mesh has no mimesh.CorrespondingVertex array of ids");
    EXPECT_EQ(messages.Errors.size(), 1u);
    EXPECT_EQ(complete->GetOutput()->GetNumberOfPoints(), 0);
  }
  // Correspondences on three inputs, two connected.
  Chain chain(52);
  chain.Untangle->Update();
  vtkNew<vtkMIMeshCompleteBaseMesh> complete;
  complete->SetInputData(0, chain.Untangle->GetOutput());
  complete->AddInputConnection(1, chain.Readers[0]->GetOutputPort());
  complete->AddInputConnection(1, chain.Readers[1]->GetOutputPort());
  MessageCollector messages(complete);
  complete->Update();
  EXPECT_EQ(complete->GetLastError(), "the landmarks' base mesh names vertices on 3 inputs but 2 "
                                      "inputs are connected (at least 2 are needed)");
  EXPECT_EQ(messages.Errors.size(), 1u);
  EXPECT_EQ(complete->GetOutput()->GetNumberOfPoints(), 0);

  // The proposal asked to match through images that input 0 does not carry.
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  propose->SetLandmarks(chain.Landmarks->GetIds(), chain.Landmarks->GetNames());
  propose->LandmarksOnlyOff();
  propose->SetImageArrayName("images");
  for (const auto& reader : chain.Readers)
  {
    propose->AddInputConnection(reader->GetOutputPort());
  }
  MessageCollector proposeMessages(propose);
  propose->Update();
  EXPECT_EQ(propose->GetLastError(),
    "input 0 (" + Mesh("cow") +
      ") has no point-data array 'images' of 9 components (ImageArrayName)");
  EXPECT_EQ(proposeMessages.Errors.size(), 1u);
}

namespace
{
// M4's RMS error (% of the diagonal) on each input, built from base-mesh file `file`.
std::vector<double> RMSAtM4(const std::string& file, vtkMIMeshPipeline* pipeline)
{
  pipeline->SetBaseFileName(file);
  pipeline->GetFit()->SetLevel(4);
  EXPECT_TRUE(pipeline->UpdateFit()) << pipeline->GetLastError();
  vtkNew<vtkMIMeshErrorTable> table;
  table->SetMIMeshConnection(pipeline->GetHierarchyPort());
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    table->AddMeshConnection(pipeline->GetInputReader(k)->GetOutputPort());
  }
  table->SetLevel(4);
  table->CompareWithDecimationOff();
  table->Update();
  std::vector<double> rms;
  for (vtkIdType row = 0; row < table->GetOutput()->GetNumberOfRows(); ++row)
  {
    rms.push_back(table->GetOutput()
                    ->GetValueByName(row, vtkMIMeshErrorTable::RMSPercentColumnName())
                    .ToDouble());
  }
  return rms;
}
}

// Issue 18's target, not met yet (Testing/Benchmarks/README.md, "Base meshes from a few
// landmarks"): 16 landmarks completed to 52 vertices and untangled build a MIMesh whose M4 RMS
// is within 10% of the 52 hand-placed landmarks' (Data/quadrupeds.json) on every input, with
// no curve over 1.01 times its exact geodesic.
TEST(CompleteBaseMesh, DISABLED_SixteenLandmarksBuildAsWellAsFiftyTwoByHand)
{
  Chain chain(52);
  vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
  untangle->SetBaseConnection(chain.Complete->GetOutputPort());
  for (const auto& reader : chain.Readers)
  {
    untangle->AddMeshConnection(reader->GetOutputPort());
  }
  const std::string file = ScratchDirectory() + "/tips52.json";
  vtkNew<vtkMIMeshBaseMeshWriter> writer;
  writer->SetInputConnection(untangle->GetOutputPort());
  writer->SetFileName(file.c_str());
  ASSERT_TRUE(writer->Write()) << untangle->GetLastError();

  vtkNew<vtkMIMeshPipeline> completed, byHand;
  const std::vector<double> rms = RMSAtM4(file, completed);
  const std::vector<double> hand =
    RMSAtM4(std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json", byHand);
  ASSERT_EQ(rms.size(), 3u);
  ASSERT_EQ(hand.size(), 3u);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_LE(rms[k], 1.1 * hand[k]) << Quadrupeds[k];
    vtkNew<vtkMIMeshExactGeodesic> exact;
    exact->SetMesh(completed->GetInputReader(k)->GetOutput());
    std::vector<double> r =
      exact->CurveRatios(completed->GetBaseReader()->GetOutput(), k, completed->GetPartition(k));
    ASSERT_EQ(r.size(), 150u);
    EXPECT_LE(*std::max_element(r.begin(), r.end()), 1.01) << Quadrupeds[k];
  }
}
