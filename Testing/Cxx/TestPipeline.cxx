// The one pipeline (vtkMIMeshPipeline) is demand-driven: a change re-executes the stages that
// depend on it and no other. Executions are counted on every stage (EndEvent, fired after each
// RequestData) over the cactus and its synthetic scaled copy (Data/Synthetic.md), small meshes
// under 44 base vertices, fitted to level 2.
#include "TestFitSupport.h"
#include "TestSupport.h"

#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshReader.h"

#include "vtkCallbackCommand.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

using namespace mimesh_test;

namespace
{
constexpr int Level = 2;

// The cactus pair's base file (build/Data/cactus_scaled.base.json) with its inputs replaced
// by `inputs` (absolute paths; each vertex takes its ids from the input that `idsOf` names,
// so that an input may repeat another), written to `file`.
std::string CactusBaseFile(
  const std::string& file, const std::vector<std::string>& inputs, const std::vector<int>& idsOf)
{
  std::ifstream in(std::string(MIMESH_MESH_DIR) + "/../cactus_scaled.base.json");
  nlohmann::json base = nlohmann::json::parse(in, nullptr, true, true);
  EXPECT_FALSE(base.is_discarded());
  base["inputs"] = inputs;
  for (auto& vertex : base["vertices"])
  {
    nlohmann::json& ids = vertex.is_object() ? vertex["ids"] : vertex;
    const nlohmann::json given = ids;
    ids = nlohmann::json::array();
    for (int k : idsOf)
    {
      ids.push_back(given[k]);
    }
  }
  WriteText(file, base.dump(1) + "\n");
  return file;
}

std::string CactusPair(const std::string& dir)
{
  return CactusBaseFile(dir + "/pair.json", { Mesh("cactus"), Mesh("cactus_scaled") }, { 0, 1 });
}

// The scaled cactus moved by (1, 2, 3), written as VTP (the same vertex ids).
std::string MovedScaledCactus(const std::string& dir)
{
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(Mesh("cactus_scaled").c_str());
  vtkNew<vtkTransform> move;
  move->Translate(1.0, 2.0, 3.0);
  vtkNew<vtkTransformPolyDataFilter> moved;
  moved->SetInputConnection(reader->GetOutputPort());
  moved->SetTransform(move);
  const std::string file = dir + "/cactus_scaled_moved.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(moved->GetOutputPort());
  writer->SetFileName(file.c_str());
  EXPECT_EQ(writer->Write(), 1);
  return file;
}

// Execution counts of every stage of a pipeline, by name ("reader 1", "fit", "blend 0", ...),
// for the stages that exist when it is made (call Build() first).
class Executions
{
public:
  explicit Executions(vtkMIMeshPipeline* p)
  {
    this->Watch("base reader", p->GetBaseReader());
    for (int k = 0; k < p->GetNumberOfInputs(); ++k)
    {
      const std::string n = " " + std::to_string(k);
      this->Watch("reader" + n, p->GetInputReader(k));
      this->Watch("partition" + n, p->GetPartition(k));
      this->Watch("parameterization" + n, p->GetParameterization(k));
    }
    this->Watch("fit", p->GetFit());
    this->Watch("extract", p->GetExtract());
    for (int i = 0; i < p->GetNumberOfBlends(); ++i)
    {
      this->Watch("blend " + std::to_string(i), p->GetBlend(i));
    }
  }

  /// The stages that executed since the last call, with how often, as "name xN" lines.
  std::string Since()
  {
    std::ostringstream out;
    for (auto& [name, counter] : this->Counters)
    {
      const int n = counter->Count - this->Seen[name];
      this->Seen[name] = counter->Count;
      if (n > 0)
      {
        out << name << " x" << n << "\n";
      }
    }
    return out.str();
  }

private:
  void Watch(const std::string& name, vtkAlgorithm* stage)
  {
    this->Counters[name] = std::make_unique<ExecutionCounter>(stage, vtkCommand::EndEvent);
    this->Seen[name] = 0;
  }
  std::map<std::string, std::unique_ptr<ExecutionCounter>> Counters;
  std::map<std::string, int> Seen;
};

// A pipeline over `baseFile` with two blends, fitted and extracted at Level, both blended.
vtkSmartPointer<vtkMIMeshPipeline> TwoBlends(const std::string& baseFile)
{
  auto p = vtkSmartPointer<vtkMIMeshPipeline>::New();
  p->SetBaseFileName(baseFile);
  p->SetNumberOfBlends(2);
  p->GetFit()->SetLevel(Level);
  p->GetExtract()->SetLevel(Level);
  const double w0[2] = { 0.5, 0.5 }, w1[2] = { 0.25, 0.75 };
  p->GetBlend(0)->SetWeights(2, w0);
  p->GetBlend(1)->SetWeights(2, w1);
  EXPECT_TRUE(p->Build()) << p->GetLastError();
  return p;
}

bool UpdateBlends(vtkMIMeshPipeline* p)
{
  for (int i = 0; i < p->GetNumberOfBlends(); ++i)
  {
    if (!p->UpdateBlend(i))
    {
      return false;
    }
  }
  return true;
}

// The positions of input k at the extract's level, one 3-vector per point, in point order.
std::vector<double> Positions(vtkMIMeshPipeline* p, int k)
{
  p->GetExtract()->SetTarget(k);
  EXPECT_TRUE(p->UpdateExtract()) << p->GetLastError();
  vtkPolyData* m = p->GetExtract()->GetOutput();
  std::vector<double> xyz(3 * m->GetNumberOfPoints());
  for (vtkIdType v = 0; v < m->GetNumberOfPoints(); ++v)
  {
    m->GetPoint(v, &xyz[3 * v]);
  }
  return xyz;
}
} // namespace

TEST(Pipeline, ChangingOnePartitionReExecutesOnlyItsBranchAndWhatFollows)
{
  auto p = TwoBlends(CactusPair(ScratchDirectory()));
  Executions executions(p);
  ASSERT_TRUE(UpdateBlends(p)) << p->GetLastError();
  // Everything once, but the base reader: Build() (in TwoBlends) has read the base mesh.
  EXPECT_EQ(executions.Since(),
    "blend 0 x1\nblend 1 x1\nextract x1\nfit x1\nparameterization 0 x1\n"
    "parameterization 1 x1\npartition 0 x1\npartition 1 x1\nreader 0 x1\nreader 1 x1\n");
  ASSERT_TRUE(UpdateBlends(p));
  EXPECT_EQ(executions.Since(), "") << "nothing changed";

  p->GetPartition(1)->SetSteinerPoints(p->GetPartition(1)->GetSteinerPoints() + 2);
  ASSERT_TRUE(UpdateBlends(p)) << p->GetLastError();
  EXPECT_EQ(executions.Since(),
    "blend 0 x1\nblend 1 x1\nextract x1\nfit x1\nparameterization 1 x1\npartition 1 x1\n");

  // Updating one branch alone runs that branch only.
  p->GetParameterization(0)->SetStretchIterations(0);
  ASSERT_TRUE(p->UpdateInput(0)) << p->GetLastError();
  EXPECT_EQ(executions.Since(), "parameterization 0 x1\n");
}

TEST(Pipeline, ChangingABlendsWeightsReExecutesOnlyThatBlend)
{
  auto p = TwoBlends(CactusPair(ScratchDirectory()));
  Executions executions(p);
  ASSERT_TRUE(UpdateBlends(p)) << p->GetLastError();
  executions.Since();
  const double w[2] = { 0.9, 0.1 };
  p->GetBlend(1)->SetWeights(2, w);
  ASSERT_TRUE(UpdateBlends(p)) << p->GetLastError();
  EXPECT_EQ(executions.Since(), "blend 1 x1\n");
  p->GetBlend(0)->SetWeights(2, w);
  ASSERT_TRUE(p->UpdateBlend(0)) << p->GetLastError();
  EXPECT_EQ(executions.Since(), "blend 0 x1\n");
  // Both blends share the one extract: a new level re-executes it once.
  p->GetExtract()->SetLevel(1);
  ASSERT_TRUE(UpdateBlends(p)) << p->GetLastError();
  EXPECT_EQ(executions.Since(), "blend 0 x1\nblend 1 x1\nextract x1\n");
}

TEST(Pipeline, AChangedBaseFileReReadsOnlyTheChangedInputAndKeepsTheParameters)
{
  const std::string dir = ScratchDirectory();
  const std::string first = CactusPair(dir);
  const std::string moved = MovedScaledCactus(dir);
  const std::string second =
    CactusBaseFile(dir + "/moved.json", { Mesh("cactus"), moved }, { 0, 1 });
  auto p = TwoBlends(first);
  const int steiner = p->GetPartition(1)->GetSteinerPoints() + 1;
  p->GetPartition(1)->SetSteinerPoints(steiner);
  Executions executions(p);
  ASSERT_TRUE(UpdateBlends(p)) << p->GetLastError();
  executions.Since();
  const std::vector<double> before = Positions(p, 1);
  executions.Since();

  p->SetBaseFileName(second);
  ASSERT_TRUE(UpdateBlends(p)) << p->GetLastError();
  // The partitions depend on the base mesh, which was read again; input 0's reader did not.
  EXPECT_EQ(executions.Since(),
    "base reader x1\nblend 0 x1\nblend 1 x1\nextract x1\nfit x1\nparameterization 0 x1\n"
    "parameterization 1 x1\npartition 0 x1\npartition 1 x1\nreader 1 x1\n");
  ASSERT_EQ(p->GetNumberOfInputs(), 2);
  EXPECT_EQ(p->GetPartition(1)->GetSteinerPoints(), steiner) << "the parameter survives";
  EXPECT_EQ(std::string(p->GetInputReader(1)->GetFileName()), moved);

  // The same results as a fresh pipeline on the second file with the same parameter.
  auto fresh = TwoBlends(second);
  fresh->GetPartition(1)->SetSteinerPoints(steiner);
  ASSERT_TRUE(UpdateBlends(fresh)) << fresh->GetLastError();
  for (int k = 0; k < 2; ++k)
  {
    EXPECT_EQ(Positions(p, k), Positions(fresh, k)) << "input " << k;
  }
  const std::vector<double> after = Positions(p, 1);
  ASSERT_EQ(after.size(), before.size());
  EXPECT_NE(after, before) << "input 1 was read from the moved file";
}

// Each input is read once: the base reader reads every input to check it, and each branch's
// reader passes that mesh on (its arrays are the base reader's).
TEST(Pipeline, EachInputIsReadOnce)
{
  auto p = TwoBlends(CactusPair(ScratchDirectory()));
  ASSERT_TRUE(UpdateBlends(p)) << p->GetLastError();
  for (int k = 0; k < 2; ++k)
  {
    vtkPolyData* read = p->GetBaseReader()->GetInputMesh(k);
    ASSERT_NE(read, nullptr);
    EXPECT_EQ(
      p->GetInputReader(k)->GetOutput()->GetPoints()->GetData(), read->GetPoints()->GetData())
      << "input " << k;
  }
  EXPECT_EQ(p->GetBaseReader()->GetInputMesh(2), nullptr);
}

TEST(Pipeline, ABaseFileWithAnotherKAddsOrRemovesBranches)
{
  const std::string dir = ScratchDirectory();
  const std::string pair = CactusPair(dir);
  const std::string triple = CactusBaseFile(
    dir + "/triple.json", { Mesh("cactus"), Mesh("cactus_scaled"), Mesh("cactus") }, { 0, 1, 0 });
  vtkNew<vtkMIMeshPipeline> p;
  p->SetBaseFileName(pair);
  p->GetFit()->SetLevel(1);
  ASSERT_TRUE(p->UpdateFit()) << p->GetLastError();
  EXPECT_EQ(p->GetNumberOfInputs(), 2);
  vtkMIMeshPatchPartition* kept = p->GetPartition(1);
  kept->SetSteinerPoints(kept->GetSteinerPoints() + 1);
  const int steiner = kept->GetSteinerPoints();

  p->SetBaseFileName(triple);
  ASSERT_TRUE(p->UpdateFit()) << p->GetLastError();
  ASSERT_EQ(p->GetNumberOfInputs(), 3);
  EXPECT_EQ(p->GetFit()->GetNumberOfInputConnections(1), 3);
  EXPECT_EQ(p->GetFit()->GetOutput()->GetNumberOfInputs(), 3);
  EXPECT_EQ(p->GetPartition(1), kept) << "the branches of the pair stay";
  EXPECT_EQ(p->GetPartition(1)->GetSteinerPoints(), steiner);
  EXPECT_EQ(p->GetPartition(2)->GetInputIndex(), 2);
  EXPECT_EQ(std::string(p->GetInputReader(2)->GetFileName()), Mesh("cactus"));

  p->SetBaseFileName(pair);
  ASSERT_TRUE(p->UpdateFit()) << p->GetLastError();
  EXPECT_EQ(p->GetNumberOfInputs(), 2);
  EXPECT_EQ(p->GetFit()->GetNumberOfInputConnections(1), 2);
  EXPECT_EQ(p->GetFit()->GetOutput()->GetNumberOfInputs(), 2);
  EXPECT_EQ(p->GetPartition(1), kept);
}

// The branches share no stage, so Update() runs them at once; they give the MIMesh they give
// one after the other, which an observer on a stage of a branch asks for (its callback then
// runs on the thread that called Update()).
TEST(Pipeline, TheBranchesRunAtOnceAndGiveWhatTheyGiveOneAfterTheOther)
{
  const std::string base = MainQuadrupedBaseFile();
  vtkNew<vtkMIMeshPipeline> atOnce;
  atOnce->SetBaseFileName(base);
  atOnce->GetFit()->SetLevel(Level);
  atOnce->GetExtract()->SetLevel(Level);
  ASSERT_TRUE(atOnce->UpdateFit()) << atOnce->GetLastError();
  ASSERT_EQ(atOnce->GetNumberOfInputs(), 3);
  if (vtkSMPTools::GetEstimatedNumberOfThreads() > 1)
  {
    EXPECT_TRUE(atOnce->GetBranchesRanAtOnce());
  }
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_GT(atOnce->GetInputUpdateTime(k), 0.0) << "input " << k;
    EXPECT_EQ(atOnce->GetInputError(k), "") << "input " << k;
  }
  EXPECT_TRUE(std::isnan(atOnce->GetInputUpdateTime(3)));

  vtkNew<vtkMIMeshPipeline> inTurn;
  inTurn->SetBaseFileName(base);
  inTurn->GetFit()->SetLevel(Level);
  inTurn->GetExtract()->SetLevel(Level);
  ASSERT_TRUE(inTurn->Build()) << inTurn->GetLastError();
  const std::thread::id caller = std::this_thread::get_id();
  int calls = 0, elsewhere = 0;
  vtkNew<vtkCallbackCommand> watch;
  struct Seen
  {
    std::thread::id Caller;
    int* Calls;
    int* Elsewhere;
  } seen{ caller, &calls, &elsewhere };
  watch->SetClientData(&seen);
  watch->SetCallback(
    [](vtkObject*, unsigned long, void* data, void*)
    {
      auto* s = static_cast<Seen*>(data);
      ++*s->Calls;
      *s->Elsewhere += std::this_thread::get_id() != s->Caller ? 1 : 0;
    });
  inTurn->GetPartition(2)->AddObserver(vtkCommand::ProgressEvent, watch);
  ASSERT_TRUE(inTurn->UpdateFit()) << inTurn->GetLastError();
  EXPECT_FALSE(inTurn->GetBranchesRanAtOnce());
  EXPECT_GT(calls, 0);
  EXPECT_EQ(elsewhere, 0) << "an observer's callback runs on the caller's thread";
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(Positions(atOnce, k), Positions(inTurn, k)) << "input " << k;
  }
}

// Branches at once, one of them refused: Update() fails with that branch's error, which
// GetInputError names for that input alone, and the others still give their outputs.
TEST(Pipeline, ARefusedBranchAmongBranchesAtOnceIsReportedByItsInput)
{
  vtkNew<vtkMIMeshPipeline> p;
  p->SetBaseFileName(MainQuadrupedBaseFile());
  ASSERT_TRUE(p->Build()) << p->GetLastError();
  ASSERT_EQ(p->GetNumberOfInputs(), 3);
  p->GetPartition(1)->SetCurveObserver([](vtkIdType, double) { return true; });
  EXPECT_FALSE(p->Update());
  if (vtkSMPTools::GetEstimatedNumberOfThreads() > 1)
  {
    EXPECT_TRUE(p->GetBranchesRanAtOnce()) << "a curve observer is no event observer";
  }
  EXPECT_NE(p->GetLastError().find("stopped by its curve observer"), std::string::npos)
    << p->GetLastError();
  EXPECT_EQ(p->GetInputError(1), p->GetLastError());
  EXPECT_EQ(p->GetInputError(0), "");
  EXPECT_EQ(p->GetInputError(2), "");
  EXPECT_GT(p->GetParameterization(0)->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_GT(p->GetParameterization(2)->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(p->GetInputError(3), "");
}
