// vtkMIMeshCheckLandmarks: a mirrored input, a swapped pair and a landmark moved to another
// limb are refused by name before anything is built; the repository's base meshes pass.
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseMeshReader.h"
#include "vtkMIMeshCheckLandmarks.h"
#include "vtkMIMeshLandmarkReader.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshUntangleBaseMesh.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>

using namespace mimesh_test;

namespace
{
std::string DataFile(const std::string& name)
{
  return std::string(MIMESH_MESH_DIR) + "/../" + name;
}

// The quadruped base mesh and its three inputs, read once.
struct Quadrupeds
{
  vtkNew<vtkMIMeshBaseMeshReader> Base;
  std::vector<vtkSmartPointer<vtkMIMeshReader>> Inputs;
  std::map<std::string, vtkIdType> Index; // base vertex name -> index

  Quadrupeds()
  {
    this->Base->SetFileName(DataFile("quadrupeds.json").c_str());
    this->Base->Update();
    for (const char* name : { "cow", "bull", "triceratops" })
    {
      auto reader = vtkSmartPointer<vtkMIMeshReader>::New();
      reader->SetFileName(Mesh(name).c_str());
      reader->Update();
      this->Inputs.push_back(reader);
    }
    auto* names = vtkStringArray::SafeDownCast(
      this->Base->GetOutput()->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::VertexName()));
    for (vtkIdType v = 0; names && v < names->GetNumberOfValues(); ++v)
    {
      this->Index[names->GetValue(v)] = v;
    }
  }

  // A copy of the base mesh whose ids can be edited.
  vtkSmartPointer<vtkPolyData> Copy() const
  {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(this->Base->GetOutput());
    return copy;
  }
  static vtkIdTypeArray* Ids(vtkPolyData* base)
  {
    return vtkIdTypeArray::SafeDownCast(
      base->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  }
  void Swap(vtkPolyData* base, const std::string& a, const std::string& b, int k) const
  {
    vtkIdTypeArray* ids = Ids(base);
    const vtkIdType ia = this->Index.at(a), ib = this->Index.at(b);
    const vtkIdType va = ids->GetTypedComponent(ia, k);
    ids->SetTypedComponent(ia, k, ids->GetTypedComponent(ib, k));
    ids->SetTypedComponent(ib, k, va);
  }
};

struct Result
{
  int Status;
  std::string Error;
  size_t Errors;
  std::vector<std::string> Warnings;
  vtkSmartPointer<vtkMIMeshCheckLandmarks> Check;
};

Result RunCheck(const Quadrupeds& q, vtkPolyData* base, const char* source = "lm.json",
  vtkIdType graphVertices = 50000)
{
  auto check = vtkSmartPointer<vtkMIMeshCheckLandmarks>::New();
  check->SetMaximumGraphVertices(graphVertices);
  check->SetInputData(0, base);
  for (const auto& reader : q.Inputs)
  {
    check->AddInputConnection(1, reader->GetOutputPort());
  }
  check->SetSource(source);
  MessageCollector messages(check);
  const int status = check->GetExecutive()->Update();
  return { status, check->GetLastError(), messages.Errors.size(), check->GetWarnings(), check };
}
} // namespace

// The repository's base meshes pass: the hand-made quadrupeds, the unedited proposal and the
// synthetic pairs (whose correspondence is known). Only the proposal is warned about: one edge
// of its bull's legs, which matching by position put on the wrong features (Data/README.md).
TEST(CheckLandmarks, RepositoryBaseMeshesPass)
{
  for (const char* file : { "quadrupeds.json", "quadrupeds-proposed.json", "hand_bent.base.json",
         "homer_twisted.base.json", "cactus_scaled.base.json" })
  {
    vtkNew<vtkMIMeshBaseMeshReader> reader;
    reader->SetFileName(DataFile(file).c_str());
    reader->CheckLandmarksOff();
    reader->Update();
    ASSERT_EQ(reader->GetLastError(), "") << file;
    auto* names = vtkStringArray::SafeDownCast(
      reader->GetOutput()->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
    ASSERT_TRUE(names);
    vtkNew<vtkMIMeshCheckLandmarks> check;
    check->SetInputConnection(0, reader->GetOutputPort());
    std::vector<vtkSmartPointer<vtkMIMeshReader>> inputs;
    for (vtkIdType k = 0; k < names->GetNumberOfValues(); ++k)
    {
      auto input = vtkSmartPointer<vtkMIMeshReader>::New();
      input->SetFileName(names->GetValue(k).c_str());
      check->AddInputConnection(1, input->GetOutputPort());
      inputs.push_back(input);
    }
    MessageCollector messages(check);
    EXPECT_EQ(check->GetExecutive()->Update(), 1) << file << ": " << check->GetLastError();
    EXPECT_TRUE(messages.Errors.empty()) << file;
    const size_t warnings = std::string(file) == "quadrupeds-proposed.json" ? 1 : 0;
    ASSERT_EQ(check->GetWarnings().size(), warnings) << file;
    EXPECT_EQ(messages.Warnings.size(), warnings) << file;
    for (vtkIdType k = 1; k < names->GetNumberOfValues(); ++k)
    {
      EXPECT_GT(check->GetNumberOfAgreeingTriangles(k), 2 * check->GetNumberOfFlippedTriangles(k))
        << file << ", input " << k;
    }
    EXPECT_EQ(check->GetOutput()->GetNumberOfPolys(), reader->GetOutput()->GetNumberOfPolys());
  }
}

// Left and right swapped over the whole set on one input: nearly every triangle turns the other
// way; refused, naming the file and the input.
TEST(CheckLandmarks, MirroredInputIsRefused)
{
  Quadrupeds q;
  for (int k = 1; k < 3; ++k)
  {
    auto base = q.Copy();
    for (const auto& [name, v] : q.Index)
    {
      (void)v;
      const size_t left = name.find("left");
      if (left != std::string::npos)
      {
        const std::string right = name.substr(0, left) + "right" + name.substr(left + 4);
        if (q.Index.count(right))
        {
          q.Swap(base, name, right, k);
        }
      }
    }
    const Result r = RunCheck(q, base);
    EXPECT_EQ(r.Status, 0);
    EXPECT_EQ(r.Errors, 1u);
    const std::string prefix = "lm.json: input " + std::to_string(k) + " (" +
                               Mesh(k == 1 ? "bull" : "triceratops") +
                               ") is mirrored against input 0 (" + Mesh("cow") + "): ";
    EXPECT_EQ(r.Error.rfind(prefix, 0), 0u) << r.Error;
    EXPECT_NE(r.Error.find("(left and right swapped?)"), std::string::npos) << r.Error;
    EXPECT_GT(
      r.Check->GetNumberOfFlippedTriangles(k), 4 * r.Check->GetNumberOfAgreeingTriangles(k));
    EXPECT_EQ(r.Check->GetOutput()->GetNumberOfPoints(), 0) << "nothing passes a refusal";
  }
}

// One left/right pair swapped on one input (the front hooves): refused, naming the file, the
// input and the pair.
TEST(CheckLandmarks, SwappedPairIsRefusedByName)
{
  Quadrupeds q;
  for (int k = 1; k < 3; ++k)
  {
    auto base = q.Copy();
    q.Swap(base, "front_left_hoof", "front_right_hoof", k);
    const Result r = RunCheck(q, base);
    EXPECT_EQ(r.Status, 0);
    EXPECT_EQ(r.Errors, 1u);
    EXPECT_EQ(r.Error.rfind("lm.json: front_left_hoof and front_right_hoof are swapped on input " +
                              std::to_string(k) + " (" + Mesh(k == 1 ? "bull" : "triceratops") +
                              "): each sits where the other is on input 0 (" + Mesh("cow") + ")",
                0),
      0u)
      << r.Error;
  }
}

// One landmark moved to another limb (the front left leg's outer ring landmark to the hind
// left leg's) on one input: its edges run across the body there; refused, naming the edge and
// both inputs.
TEST(CheckLandmarks, LandmarkOnAnotherLimbIsRefused)
{
  Quadrupeds q;
  auto base = q.Copy();
  vtkIdTypeArray* ids = Quadrupeds::Ids(base);
  // A vertex next to hind_left_outer on the bull that is no base vertex.
  const vtkIdType target = ids->GetTypedComponent(q.Index.at("hind_left_outer"), 1);
  vtkPolyData* bull = q.Inputs[1]->GetOutput();
  bull->BuildLinks();
  vtkIdType ncells;
  vtkIdType* cells;
  bull->GetPointCells(target, ncells, cells);
  vtkIdType npts;
  const vtkIdType* pts;
  bull->GetCellPoints(cells[0], npts, pts);
  const vtkIdType moved = pts[0] == target ? pts[1] : pts[0];
  ids->SetTypedComponent(q.Index.at("front_left_outer"), 1, moved);
  const Result r = RunCheck(q, base);
  EXPECT_EQ(r.Status, 0);
  EXPECT_EQ(r.Errors, 1u);
  EXPECT_EQ(
    r.Error.rfind("lm.json: base edge front_left_front - front_left_outer: its corners are ", 0),
    0u)
    << r.Error;
  EXPECT_NE(
    r.Error.find("of the diagonal apart on input 1 (" + Mesh("bull") + ") but "), std::string::npos)
    << r.Error;
  EXPECT_NE(r.Error.find("is one of them on another part (limb) there?"), std::string::npos)
    << r.Error;
}

// On the coarse graph that large inputs are searched on (MaximumGraphVertices 1000 here, so
// that the repository's quadrupeds of 2.9k-6k vertices use it): every distance is that of a
// path on the mesh, so never shorter than the edge graph's and finite where it is, and the
// verdicts stand: the hand-made set passes, swapped hooves and a landmark on another limb are
// refused with the same messages' beginnings.
TEST(CheckLandmarks, TheCoarseGraphOfLargeInputsKeepsTheVerdicts)
{
  Quadrupeds q;
  const Result exact = RunCheck(q, q.Base->GetOutput());
  const Result coarse = RunCheck(q, q.Base->GetOutput(), "lm.json", 1000);
  ASSERT_EQ(exact.Status, 1);
  ASSERT_EQ(coarse.Status, 1) << coarse.Error;
  const vtkIdType V = q.Base->GetOutput()->GetNumberOfPoints();
  for (int k = 0; k < 3; ++k)
  {
    for (vtkIdType a = 0; a < V; ++a)
    {
      for (vtkIdType b = a + 1; b < V; ++b)
      {
        const double e = exact.Check->GetSurfaceDistance(k, a, b);
        const double c = coarse.Check->GetSurfaceDistance(k, a, b);
        ASSERT_GT(e, 0.0);
        ASSERT_TRUE(std::isfinite(c));
        EXPECT_GE(c, e * (1.0 - 1e-12)) << "input " << k << ", base vertices " << a << ", " << b;
      }
    }
  }
  EXPECT_EQ(exact.Check->GetSurfaceDistance(3, 0, 1), -1.0);

  for (int k = 1; k < 3; ++k)
  {
    auto base = q.Copy();
    q.Swap(base, "front_left_hoof", "front_right_hoof", k);
    const Result r = RunCheck(q, base, "lm.json", 1000);
    EXPECT_EQ(r.Status, 0);
    EXPECT_EQ(r.Error.rfind("lm.json: front_left_hoof and front_right_hoof are swapped on input " +
                              std::to_string(k),
                0),
      0u)
      << r.Error;
  }
}

// The inputs' distances are computed at once, or input by input when a progress observer
// watches the check: the same distances either way, on the coarse graph too.
TEST(CheckLandmarks, TheInputsAtOnceGiveTheDistancesOfOneAfterTheOther)
{
  Quadrupeds q;
  const Result atOnce = RunCheck(q, q.Base->GetOutput(), "lm.json", 1000);
  ASSERT_EQ(atOnce.Status, 1) << atOnce.Error;
  auto check = vtkSmartPointer<vtkMIMeshCheckLandmarks>::New();
  check->SetMaximumGraphVertices(1000);
  check->SetInputData(0, q.Base->GetOutput());
  for (const auto& reader : q.Inputs)
  {
    check->AddInputConnection(1, reader->GetOutputPort());
  }
  ProgressRecorder progress(check);
  ASSERT_EQ(check->GetExecutive()->Update(), 1) << check->GetLastError();
  EXPECT_GE(progress.Values.size(), 4u) << "progress after each input";
  const vtkIdType V = q.Base->GetOutput()->GetNumberOfPoints();
  for (int k = 0; k < 3; ++k)
  {
    for (vtkIdType a = 0; a < V; ++a)
    {
      for (vtkIdType b = a + 1; b < V; ++b)
      {
        ASSERT_EQ(atOnce.Check->GetSurfaceDistance(k, a, b), check->GetSurfaceDistance(k, a, b))
          << "input " << k << ", base vertices " << a << ", " << b;
      }
    }
  }
}

// `mimesh base` draws a progress bar per stage: propose, check and untangle each report
// progress, ending at 1; the untangling says what it has done in its progress text, and with
// MaximumFlips 0 it measures the detours but flips nothing.
TEST(CheckLandmarks, EveryStageOfBaseReportsProgress)
{
  Quadrupeds q;
  vtkNew<vtkMIMeshLandmarkReader> landmarks;
  landmarks->SetFileName(DataFile("quadrupeds-landmarks.json").c_str());
  ASSERT_TRUE(landmarks->Read()) << landmarks->GetLastError();
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  vtkNew<vtkMIMeshCheckLandmarks> check;
  vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
  propose->SetLandmarks(landmarks->GetIds(), landmarks->GetNames());
  check->SetBaseConnection(propose->GetOutputPort());
  untangle->SetBaseConnection(check->GetOutputPort());
  untangle->SetMaximumFlips(0);
  for (const auto& reader : q.Inputs)
  {
    propose->AddInputConnection(reader->GetOutputPort());
    check->AddMeshConnection(reader->GetOutputPort());
    untangle->AddMeshConnection(reader->GetOutputPort());
  }
  struct Seen
  {
    std::vector<double> Progress;
    std::string Text;
  };
  std::map<vtkObject*, Seen> seen;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(&seen);
  callback->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void* data)
    {
      auto& s = (*static_cast<std::map<vtkObject*, Seen>*>(client))[caller];
      s.Progress.push_back(*static_cast<double*>(data));
      if (const char* text = vtkAlgorithm::SafeDownCast(caller)->GetProgressText())
      {
        s.Text = text;
      }
    });
  for (vtkAlgorithm* a : { static_cast<vtkAlgorithm*>(propose), static_cast<vtkAlgorithm*>(check),
         static_cast<vtkAlgorithm*>(untangle) })
  {
    a->AddObserver(vtkCommand::ProgressEvent, callback);
  }
  untangle->Update();
  ASSERT_EQ(untangle->GetLastError(), "");
  for (vtkAlgorithm* a : { static_cast<vtkAlgorithm*>(propose), static_cast<vtkAlgorithm*>(check),
         static_cast<vtkAlgorithm*>(untangle) })
  {
    const Seen& s = seen[a];
    ASSERT_GE(s.Progress.size(), 3u) << a->GetClassName();
    EXPECT_TRUE(std::is_sorted(s.Progress.begin(), s.Progress.end())) << a->GetClassName();
    EXPECT_EQ(s.Progress.back(), 1.0) << a->GetClassName();
  }
  EXPECT_TRUE(untangle->GetFlips().empty());
  EXPECT_EQ(static_cast<int>(untangle->GetDetours().size()), untangle->GetNumberOfDetoursBefore());
  EXPECT_GT(untangle->GetNumberOfDetoursBefore(), 0);
  EXPECT_EQ(seen[untangle].Text,
    "0 flips, " + std::to_string(untangle->GetNumberOfDetoursBefore()) + " curves detour");
}

// Step 4: the automatic proposal for a fist and a man (matched by position) gives base
// vertices whose surface distances differ more than twice for over a tenth of the pairs: one
// warning, or with RefuseDistortion one refusal naming both inputs. The base meshes above,
// alike shapes and known maps, stay under the limit (they pass without a warning).
TEST(CheckLandmarks, AProposalForUnlikeShapesIsWarnedOrRefused)
{
  std::vector<vtkSmartPointer<vtkMIMeshReader>> inputs;
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  propose->SetTargetVertices(40);
  for (const char* name : { "hand", "homer" })
  {
    auto reader = vtkSmartPointer<vtkMIMeshReader>::New();
    reader->SetFileName(Mesh(name).c_str());
    propose->AddInputConnection(reader->GetOutputPort());
    inputs.push_back(reader);
  }
  for (bool refuse : { false, true })
  {
    vtkNew<vtkMIMeshCheckLandmarks> check;
    check->SetBaseConnection(propose->GetOutputPort());
    check->SetRefuseDistortion(refuse);
    for (const auto& reader : inputs)
    {
      check->AddMeshConnection(reader->GetOutputPort());
    }
    MessageCollector messages(check);
    EXPECT_EQ(check->GetExecutive()->Update(), refuse ? 0 : 1) << check->GetLastError();
    const std::string text = "the base vertices' surface distances on input 1 (" + Mesh("homer") +
                             ") differ from those on input 0 (" + Mesh("hand") +
                             ") by more than 2.0 times for ";
    if (refuse)
    {
      ASSERT_EQ(messages.Errors.size(), 1u);
      EXPECT_EQ(check->GetLastError().rfind(text, 0), 0u) << check->GetLastError();
      EXPECT_NE(
        check->GetLastError().find("they do not correspond as a whole; give landmarks instead"),
        std::string::npos);
      EXPECT_EQ(check->GetOutput()->GetNumberOfPoints(), 0);
    }
    else
    {
      ASSERT_EQ(check->GetWarnings().size(), 1u);
      EXPECT_EQ(check->GetWarnings()[0].rfind(text, 0), 0u) << check->GetWarnings()[0];
      EXPECT_GT(check->GetDistortion(1), check->GetMaximumDistortion());
      EXPECT_EQ(check->GetOutput()->GetNumberOfPoints(), 40);
    }
  }
}
