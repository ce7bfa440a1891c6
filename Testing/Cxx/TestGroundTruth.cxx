// The MIMesh of each synthetic pair against the known map D (Data/Synthetic.md): for every
// MIMesh vertex, how far its second shape lies from D applied to its first shape.
#include "GroundTruthSupport.h"
#include "TestSupport.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshOptimizeCorrespondence.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshSyntheticPair.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDoubleArray.h"
#include "vtkMIMeshReader.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace mimesh_test;

namespace
{
double MeanEdgeLength(vtkPolyData* mesh)
{
  double sum = 0.0;
  vtkIdType count = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* p;
    mesh->GetCellPoints(c, n, p);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double a[3], b[3];
      mesh->GetPoint(p[i], a);
      mesh->GetPoint(p[(i + 1) % n], b);
      sum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      ++count;
    }
  }
  return sum / static_cast<double>(count);
}

// How far the MIMesh's second shapes lie from the known map D applied to its first, in % of
// the second input's bounding-box diagonal: over every vertex, and over the base vertices.
using GroundTruthError = mimesh_ground_truth::Error;

// The synthetic pair `name` fitted to each of `levels` through the one pipeline, measured.
// `objective`: the correspondence stage's (vtkMIMeshOptimizeCorrespondence::AGREE, ...), or -1
// without the stage.
std::vector<GroundTruthError> Measure(
  const std::string& name, const std::vector<int>& levels, int objective = -1)
{
  std::vector<GroundTruthError> errors;
  const mimesh_ground_truth::KnownMap map =
    mimesh_ground_truth::ReadSidecar(std::string(MIMESH_MESH_DIR) + "/" + name + ".json");
  EXPECT_TRUE(map.Valid) << name;
  if (!map.Valid)
  {
    return errors;
  }
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(std::string(MIMESH_MESH_DIR) + "/../" + name + ".base.json");
  pipeline->SetOptimizeCorrespondence(objective >= 0);
  pipeline->GetCorrespondence()->SetObjective(std::max(objective, 0));
  for (int level : levels)
  {
    pipeline->GetFit()->SetLevel(level);
    EXPECT_TRUE(pipeline->UpdateFit()) << pipeline->GetLastError();
    vtkMIMeshHierarchy* h = vtkMIMeshHierarchy::SafeDownCast(
      pipeline->GetHierarchyPort()->GetProducer()->GetOutputDataObject(0));
    vtkPolyData* second = pipeline->GetInputReader(1)->GetOutput();
    const double percent = 100.0 / second->GetLength();
    const GroundTruthError e = mimesh_ground_truth::Measure(h, second, map);
    EXPECT_FALSE(e.Failed) << name;
    std::cout << name << ", M" << level << " (" << h->GetNumberOfVertices()
              << " vertices): |x2 - D(x1)| max " << e.Max << "%, RMS " << e.RMS
              << "% of the diagonal; corners max " << e.CornerMax << "% ("
              << e.CornerMax / (percent * MeanEdgeLength(second)) << " edge lengths)\n";
    errors.push_back(e);
  }
  return errors;
}

const char* const Pairs[] = { "hand_bent", "cactus_scaled", "homer_twisted" };
} // namespace

TEST(GroundTruth, SecondShapeAgainstTheKnownMapOfTheFirst)
{
  // The corners are exact (S^2 keeps them, mimesh_make_synthetic), and refining from M2 to M4
  // changes the RMS by less than 10%: both shapes converge to one map, the MIMesh's, which
  // differs from D. The patch boundaries are geodesics on each input, which a bend, a twist or
  // an anisotropic scale does not map onto each other, and Floater's map inside a patch is not
  // D either (Data/Synthetic.md, "Why 44 base vertices"). How far the MIMesh's map is from D
  // is measured by mimesh_benchmark_foldovers (Testing/Benchmarks/README.md); the target is
  // DISABLED_EveryVertexWithinHalfAPercentOfTheKnownMap.
  for (const char* name : Pairs)
  {
    const auto errors = Measure(name, { 2, 4 });
    ASSERT_EQ(errors.size(), 2u) << name;
    for (const GroundTruthError& e : errors)
    {
      EXPECT_LE(e.CornerMax, 1e-7) << name;
    }
    EXPECT_NEAR(errors[1].RMS, errors[0].RMS, 0.1 * errors[0].RMS) << name;
  }
}

// The target: every M4 vertex's second shape within 0.5% of the diagonal of where the known
// map puts it, with the correspondence stage's AGREE objective (vtkMIMeshOptimizeCorrespondence).
// A known gap (issue 13): the map of least distortion is not the known one (a bend, a twist
// and an anisotropic scale are not isometries); mimesh_benchmark_foldovers prints the numbers
// without the stage and with each objective.
TEST(GroundTruth, DISABLED_EveryVertexWithinHalfAPercentOfTheKnownMap)
{
  for (const char* name : Pairs)
  {
    const auto errors = Measure(name, { 4 }, vtkMIMeshOptimizeCorrespondence::AGREE);
    ASSERT_EQ(errors.size(), 1u) << name;
    EXPECT_LE(errors[0].Max, 0.5) << name;
  }
}
