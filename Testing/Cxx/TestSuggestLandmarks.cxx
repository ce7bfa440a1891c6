// vtkMIMeshSuggestLandmarks: the tips it finds and matches are the hand-placed tips of the
// quadrupeds and lie on the known map of the synthetic pairs; left and right follow the
// shapes, not the ids; turning or scaling an input changes nothing; refusals are one error;
// the landmark file it is written to reads back.
#include "GroundTruthSupport.h"
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseMeshWriter.h"
#include "vtkMIMeshLandmarkReader.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshSuggestLandmarks.h"

#include "vtkAppendPolyData.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

using namespace mimesh_test;

namespace
{
vtkSmartPointer<vtkPolyData> Read(const std::string& file)
{
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(reader->GetOutput());
  return mesh;
}

// The landmarks suggested for `meshes`: per landmark, its vertex on each mesh.
std::vector<std::vector<vtkIdType>> Suggest(
  const std::vector<vtkSmartPointer<vtkPolyData>>& meshes, vtkMIMeshSuggestLandmarks* suggest)
{
  for (const auto& mesh : meshes)
  {
    suggest->AddInputData(0, mesh);
  }
  suggest->Update();
  EXPECT_EQ(suggest->GetLastError(), "");
  auto* ids = vtkIdTypeArray::SafeDownCast(
    suggest->GetOutput()->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  std::vector<std::vector<vtkIdType>> landmarks;
  for (vtkIdType l = 0; ids && l < ids->GetNumberOfTuples(); ++l)
  {
    landmarks.emplace_back();
    for (int k = 0; k < ids->GetNumberOfComponents(); ++k)
    {
      landmarks.back().push_back(ids->GetTypedComponent(l, k));
    }
  }
  return landmarks;
}

double Distance(vtkPolyData* mesh, vtkIdType a, vtkIdType b)
{
  double p[3], q[3];
  mesh->GetPoint(a, p);
  mesh->GetPoint(b, q);
  return std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
}

// `mesh` moved by `transform` (its ids kept).
vtkSmartPointer<vtkPolyData> Moved(vtkPolyData* mesh, vtkTransform* transform)
{
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(mesh);
  move->SetTransform(transform);
  move->Update();
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->ShallowCopy(move->GetOutput());
  return moved;
}

struct Quadrupeds
{
  std::vector<vtkSmartPointer<vtkPolyData>> Meshes;
  vtkNew<vtkMIMeshLandmarkReader> Hand; // Data/quadrupeds-landmarks.json: 52 by hand
  Quadrupeds()
  {
    for (const char* name : { "cow", "bull", "triceratops" })
    {
      this->Meshes.push_back(Read(Mesh(name)));
    }
    this->Hand->SetFileName(
      (std::string(MIMESH_MESH_DIR) + "/../quadrupeds-landmarks.json").c_str());
    EXPECT_TRUE(this->Hand->Read()) << this->Hand->GetLastError();
  }
  // The hand-placed landmark nearest vertex v of input k, and how far it is (a fraction of
  // the input's diagonal).
  std::pair<std::string, double> NearestHand(int k, vtkIdType v) const
  {
    std::pair<std::string, double> best{ "", 1e300 };
    vtkIdTypeArray* ids = this->Hand->GetIds();
    for (vtkIdType l = 0; l < ids->GetNumberOfTuples(); ++l)
    {
      const double d =
        Distance(this->Meshes[k], v, ids->GetTypedComponent(l, k)) / this->Meshes[k]->GetLength();
      if (d < best.second)
      {
        best = { this->Hand->GetNames()->GetValue(l), d };
      }
    }
    return best;
  }
};
}

// Every suggested landmark sits at the same hand-placed landmark (a hoof, the tail tip) on
// cow, bull and triceratops, within 5% of the diagonal (about a hoof's width): the left
// hooves on the left on every input.
TEST(SuggestLandmarks, QuadrupedTipsAreTheSameHandPlacedLandmarksOnEveryInput)
{
  Quadrupeds q;
  vtkNew<vtkMIMeshSuggestLandmarks> suggest;
  const auto landmarks = Suggest(q.Meshes, suggest);
  ASSERT_GE(landmarks.size(), 4u); // a landmark file needs 4
  for (const auto& landmark : landmarks)
  {
    const auto first = q.NearestHand(0, landmark[0]);
    for (int k = 0; k < 3; ++k)
    {
      const auto nearest = q.NearestHand(k, landmark[k]);
      EXPECT_EQ(nearest.first, first.first) << "input " << k << ", vertex " << landmark[k];
      EXPECT_LT(nearest.second, 0.05) << nearest.first << " on input " << k;
    }
  }
  // What the user is shown: every input's tips, each landmark on each input once.
  for (int k = 0; k < 3; ++k)
  {
    int matched = 0;
    for (int l : suggest->GetLandmarkOfTips(k))
    {
      matched += l >= 0 ? 1 : 0;
    }
    EXPECT_EQ(matched, static_cast<int>(landmarks.size()));
    EXPECT_EQ(suggest->GetTips(k).size(), suggest->GetProtrusions(k).size());
  }
}

// On each synthetic pair, S^2 a remeshed, bent, twisted or stretched copy of S^1 with the
// known map D (Data/Synthetic.md): every landmark's vertex on S^2 is the same tip as its
// vertex on S^1, that is nearer to D of it than to D of any other landmark's vertex on S^1.
// (How near: a blunt tip's maximum of AGD can move by a few edges of the coarse remeshed
// copy; the distances are printed, and given in Testing/Benchmarks/README.md.)
TEST(SuggestLandmarks, SyntheticPairsTipsLieOnTheKnownMap)
{
  for (const char* name : { "hand_bent", "homer_twisted", "cactus_scaled" })
  {
    SCOPED_TRACE(name);
    const std::string sidecar = std::string(MIMESH_MESH_DIR) + "/" + name + ".json";
    const auto map = mimesh_ground_truth::ReadSidecar(sidecar);
    ASSERT_TRUE(map.Valid);
    std::ifstream in(sidecar);
    const std::string file = nlohmann::json::parse(in)["source"].get<std::string>(); // NAME.off
    const auto source = Read(Mesh(file.substr(0, file.rfind('.'))));
    const auto second = Read(Mesh(name));
    vtkNew<vtkMIMeshSuggestLandmarks> suggest;
    const auto landmarks = Suggest({ source, second }, suggest);
    EXPECT_GE(landmarks.size(), 2u);
    std::vector<std::array<double, 3>> images;
    for (const auto& landmark : landmarks)
    {
      double p[3];
      std::array<double, 3> image;
      source->GetPoint(landmark[0], p);
      ASSERT_TRUE(vtkMIMeshSyntheticPair::ApplyDeformation(
        map.Deformation, map.Amount, map.Bounds, p, image.data()));
      images.push_back(image);
    }
    for (size_t l = 0; l < landmarks.size(); ++l)
    {
      double q[3];
      second->GetPoint(landmarks[l][1], q);
      const double d = std::sqrt(vtkMath::Distance2BetweenPoints(images[l].data(), q));
      std::printf("%s: landmark %zu off the known map by %.2f%% of the diagonal\n", name, l + 1,
        100.0 * d / second->GetLength());
      for (size_t m = 0; m < landmarks.size(); ++m)
      {
        EXPECT_TRUE(m == l || d < std::sqrt(vtkMath::Distance2BetweenPoints(images[m].data(), q)))
          << "landmark " << l + 1 << " is nearer the image of landmark " << m + 1;
      }
    }
  }
}

// Distances cannot tell left from right; the turn of the tips can. Mirrored (x -> -x), the
// bull's hoof that matches the cow's left front hoof is the one that was its right front hoof:
// on the mirrored bull that hoof is on the left.
TEST(SuggestLandmarks, LeftAndRightFollowTheShapesNotTheIds)
{
  Quadrupeds q;
  vtkNew<vtkMIMeshSuggestLandmarks> plain, mirrored;
  const auto straight = Suggest(q.Meshes, plain);
  vtkNew<vtkTransform> mirror;
  mirror->Scale(-1.0, 1.0, 1.0);
  auto meshes = q.Meshes;
  meshes[1] = Moved(q.Meshes[1], mirror);
  const auto flipped = Suggest(meshes, mirrored);
  int hooves = 0;
  for (const auto& a : straight)
  {
    const std::string name = q.NearestHand(0, a[0]).first;
    if (name.find("hoof") == std::string::npos)
    {
      continue;
    }
    for (const auto& b : flipped)
    {
      if (b[0] == a[0])
      {
        ++hooves;
        std::string other = name;
        const bool left = name.find("left") != std::string::npos;
        other.replace(other.find(left ? "left" : "right"), left ? 4 : 5, left ? "right" : "left");
        EXPECT_EQ(q.NearestHand(1, b[1]).first, other) << name;
      }
    }
  }
  EXPECT_GE(hooves, 2);
}

// Turning an input (any rotation) and scaling it change no landmark.
TEST(SuggestLandmarks, TurningOrScalingAnInputChangesNothing)
{
  Quadrupeds q;
  vtkNew<vtkMIMeshSuggestLandmarks> plain, moved;
  const auto straight = Suggest(q.Meshes, plain);
  vtkNew<vtkTransform> turn;
  turn->RotateWXYZ(117.0, 0.3, -0.8, 0.5);
  turn->Scale(10.0, 10.0, 10.0);
  auto meshes = q.Meshes;
  meshes[2] = Moved(q.Meshes[2], turn);
  EXPECT_EQ(Suggest(meshes, moved), straight);
}

// The file vtkMIMeshBaseMeshWriter writes in its landmark mode reads back as the suggestion.
TEST(SuggestLandmarks, TheLandmarkFileReadsBack)
{
  Quadrupeds q;
  vtkNew<vtkMIMeshSuggestLandmarks> suggest;
  for (const char* name : { "cow", "bull", "triceratops" })
  {
    vtkNew<vtkMIMeshReader> reader; // with its SourceFile, which the file lists as input
    reader->SetFileName(Mesh(name).c_str());
    reader->Update();
    suggest->AddInputData(0, reader->GetOutput());
  }
  suggest->Update();
  const std::string file = ScratchDirectory() + "/tips.json";
  vtkNew<vtkMIMeshBaseMeshWriter> writer;
  writer->LandmarksOn();
  writer->SetInputConnection(suggest->GetOutputPort());
  writer->SetFileName(file.c_str());
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  vtkNew<vtkMIMeshLandmarkReader> reader;
  reader->SetFileName(file.c_str());
  ASSERT_TRUE(reader->Read()) << reader->GetLastError();
  EXPECT_EQ(reader->CheckInputs({ Mesh("cow"), Mesh("bull"), Mesh("triceratops") }), "");
  vtkPolyData* out = suggest->GetOutput();
  auto* ids = vtkIdTypeArray::SafeDownCast(
    out->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  auto* names = vtkStringArray::SafeDownCast(
    out->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::VertexName()));
  ASSERT_EQ(reader->GetIds()->GetNumberOfTuples(), ids->GetNumberOfTuples());
  for (vtkIdType l = 0; l < ids->GetNumberOfTuples(); ++l)
  {
    EXPECT_EQ(reader->GetNames()->GetValue(l), names->GetValue(l));
    EXPECT_EQ(reader->GetNames()->GetValue(l), "tip_" + std::to_string(l + 1));
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(reader->GetIds()->GetTypedComponent(l, k), ids->GetTypedComponent(l, k));
    }
  }
}

// Each refusal is one error naming the input and the defect, and an empty output.
TEST(SuggestLandmarks, EveryRefusalIsOneError)
{
  auto refused = [](const std::vector<vtkSmartPointer<vtkPolyData>>& meshes)
  {
    vtkNew<vtkMIMeshSuggestLandmarks> suggest;
    MessageCollector messages(suggest);
    for (const auto& mesh : meshes)
    {
      suggest->AddInputData(0, mesh);
    }
    suggest->Update();
    EXPECT_EQ(messages.Errors.size(), 1u);
    EXPECT_EQ(suggest->GetOutput()->GetNumberOfPoints(), 0);
    return suggest->GetLastError();
  };
  const auto cow = Read(Mesh("cow"));
  EXPECT_EQ(refused({ cow }), "landmarks are suggested for K >= 2 inputs, got 1");
  vtkNew<vtkTransform> away;
  away->Translate(10.0, 0.0, 0.0);
  vtkNew<vtkAppendPolyData> two;
  two->AddInputData(OctahedronMesh());
  two->AddInputData(Moved(OctahedronMesh(), away));
  two->Update();
  auto pieces = vtkSmartPointer<vtkPolyData>::New();
  pieces->ShallowCopy(two->GetOutput());
  EXPECT_EQ(refused({ cow, pieces }),
    "input 1: it is not one connected surface (vertex 6 cannot be reached from vertex 0): give "
    "each piece on its own");
  auto points = vtkSmartPointer<vtkPolyData>::New();
  points->SetPoints(cow->GetPoints());
  EXPECT_EQ(refused({ cow, points }), "input 1: it has no faces");
}

// The matching's work is bounded: 24 tips a side (every maximum, MinimumProtrusion 0) on the
// cow and the bull stops at the search's budget with one warning naming both inputs, and keeps
// the best matching found by then.
TEST(SuggestLandmarks, ManyTipsStopAtTheSearchBudgetWithAWarning)
{
  Quadrupeds q;
  vtkNew<vtkMIMeshSuggestLandmarks> suggest;
  suggest->SetMaximumNumberOfTips(24);
  suggest->SetMinimumProtrusion(0.0);
  MessageCollector messages(suggest);
  const auto landmarks = Suggest({ q.Meshes[0], q.Meshes[1] }, suggest);
  EXPECT_EQ(suggest->GetTips(0).size(), 24u);
  ASSERT_EQ(messages.Warnings.size(), 1u);
  EXPECT_EQ(messages.Warnings[0].rfind("input 1 (" + Mesh("bull") +
                                         "): the matching of its tips to input 0 (" + Mesh("cow") +
                                         ")'s stopped after 2000000 steps, keeping the best found",
              0),
    0u)
    << messages.Warnings[0];
  EXPECT_GE(landmarks.size(), 4u);
}
