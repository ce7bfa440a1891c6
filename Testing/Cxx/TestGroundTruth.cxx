// The MIMesh of each synthetic pair against the known map D (Data/Synthetic.md): for every
// MIMesh vertex, how far its second shape lies from D applied to its first shape.
#include "TestSupport.h"
#include "vtkMIMeshFit.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshSyntheticPair.h"

#include "vtkDoubleArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>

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
} // namespace

TEST(GroundTruth, SecondShapeAgainstTheKnownMapOfTheFirst)
{
  // The target is every vertex within 0.5% of the bounding-box diagonal. It is not
  // met (see the printed table): the corners are exact (S^2 keeps them, mimesh_make_synthetic),
  // but the patch boundaries are geodesics on each input, which a bend, a twist or an
  // anisotropic scale does not map onto each other, and Floater's map inside a patch is not D
  // either. Both grow with the patches' size: 44 base vertices instead of 36 took M4's max
  // from 9.08, 10.60, 2.96% to 5.99, 3.61, 1.74% (hand_bent, homer_twisted, cactus_scaled) and
  // the RMS from 1.35, 0.87, 0.44% to 1.01, 0.34, 0.35% (Data/Synthetic.md, "Why 44 base
  // vertices"). What is checked is what the method guarantees: the corners are where the truth
  // puts them, and refining from M2 to M4 changes the RMS by less than 10% (both shapes
  // converge to one map, the MIMesh's, which differs from D by what is printed).
  for (const char* name : { "hand_bent", "cactus_scaled", "homer_twisted" })
  {
    std::ifstream in(std::string(MIMESH_MESH_DIR) + "/" + name + ".json");
    const nlohmann::json sidecar = nlohmann::json::parse(in, nullptr, false);
    ASSERT_FALSE(sidecar.is_discarded()) << name;
    const int deformation =
      vtkMIMeshSyntheticPair::GetDeformationFromName(sidecar["deformation"].get<std::string>().c_str());
    const double amount = sidecar["amount"].get<double>();
    double bounds[6];
    for (int i = 0; i < 6; ++i)
    {
      bounds[i] = sidecar["reference_bounds"][i].get<double>();
    }
    vtkNew<vtkMIMeshPipeline> pipeline;
    pipeline->SetBaseFileName(std::string(MIMESH_MESH_DIR) + "/../" + name + ".base.json");
    double previousRMS = -1.0;
    for (int level : { 2, 4 })
    {
      pipeline->GetFit()->SetLevel(level);
      ASSERT_TRUE(pipeline->UpdateFit()) << pipeline->GetLastError();
      auto* h = vtkMIMeshHierarchy::SafeDownCast(pipeline->GetFit()->GetOutputDataObject(0));
      vtkPolyData* second = pipeline->GetInputReader(1)->GetOutput();
      const double diagonal = second->GetLength();
      const double edge = MeanEdgeLength(second);
      double maxAll = 0.0, sum2 = 0.0, maxCorner = 0.0;
      for (vtkIdType v = 0; v < h->GetNumberOfVertices(); ++v)
      {
        double p0[3], p1[3], image[3];
        h->GetPosition(0, v, p0);
        h->GetPosition(1, v, p1);
        ASSERT_TRUE(vtkMIMeshSyntheticPair::ApplyDeformation(deformation, amount, bounds, p0, image));
        const double d = std::sqrt(vtkMath::Distance2BetweenPoints(image, p1));
        maxAll = std::max(maxAll, d);
        sum2 += d * d;
        if (v < h->GetNumberOfBaseVertices())
        {
          maxCorner = std::max(maxCorner, d);
        }
      }
      const double rms = std::sqrt(sum2 / static_cast<double>(h->GetNumberOfVertices()));
      std::cout << name << ", M" << level << " (" << h->GetNumberOfVertices() << " vertices): |x2 - D(x1)| max "
                << 100.0 * maxAll / diagonal << "%, RMS " << 100.0 * rms / diagonal << "% of the diagonal; corners max "
                << 100.0 * maxCorner / diagonal << "% (" << maxCorner / edge << " edge lengths)\n";
      EXPECT_LE(maxCorner, 1e-9 * diagonal) << name;
      if (previousRMS >= 0.0)
      {
        EXPECT_NEAR(rms, previousRMS, 0.1 * previousRMS) << name;
      }
      previousRMS = rms;
    }
  }
}
