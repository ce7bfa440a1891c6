// vtkMIMeshPatchLayout and vtkMIMeshBaseTopology::Get: the patch invariant checked once and
// the base topology built once, shared by the stages of one pipeline.
#include "TestSupport.h"

#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPatchLayout.h"
#include "vtkMIMeshPipeline.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace
{
using Names = vtkMIMeshArrayNames;

// The base files of every real input set this suite can reach: the quadrupeds and the
// synthetic pairs, all made at build time.
std::vector<std::string> BaseFiles()
{
  const std::string data = std::string(MIMESH_MESH_DIR) + "/../";
  return { data + "quadrupeds.json", data + "cactus_scaled.base.json", data + "hand_bent.base.json",
    data + "homer_twisted.base.json" };
}
}

// Every real input set: one layout per input, which satisfies the invariant it promises.
TEST(PatchLayout, EveryPatchOfEveryRealInputIsADiskBoundedByItsThreeCurvesInOrder)
{
  for (const std::string& file : BaseFiles())
  {
    SCOPED_TRACE(file);
    vtkNew<vtkMIMeshPipeline> pipeline;
    pipeline->SetBaseFileName(file);
    ASSERT_TRUE(pipeline->Update()) << pipeline->GetLastError();
    std::string error;
    vtkMIMeshBaseTopology* base =
      vtkMIMeshBaseTopology::Get(pipeline->GetBaseReader()->GetOutput(), error);
    ASSERT_NE(base, nullptr) << error;
    for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
    {
      SCOPED_TRACE("input " + std::to_string(k));
      vtkPolyData* cut = pipeline->GetParameterization(k)->GetOutput();
      vtkMIMeshPatchLayout* layout = vtkMIMeshPatchLayout::Get(cut, base, error);
      ASSERT_NE(layout, nullptr) << error;
      ASSERT_EQ(layout->GetNumberOfPatches(), base->GetNumberOfFaces());
      auto* corner = vtkIdTypeArray::SafeDownCast(cut->GetPointData()->GetArray(Names::CornerId()));
      auto* curve = vtkIdTypeArray::SafeDownCast(cut->GetPointData()->GetArray(Names::CurveId()));
      auto* patch = vtkIdTypeArray::SafeDownCast(cut->GetCellData()->GetArray(Names::PatchId()));
      vtkIdType cells = 0;
      for (vtkIdType f = 0; f < base->GetNumberOfFaces(); ++f)
      {
        const auto& p = layout->GetPatch(f);
        cells += static_cast<vtkIdType>(p.Cells.size());
        for (vtkIdType c : p.Cells)
        {
          EXPECT_EQ(patch->GetValue(c), f);
        }
        EXPECT_TRUE(std::is_sorted(p.Points.begin(), p.Points.end()));
        // V - E + F = 1, with E from the triangles and the boundary loop.
        const vtkIdType edges =
          (3 * static_cast<vtkIdType>(p.Local.size()) + static_cast<vtkIdType>(p.Loop.size())) / 2;
        EXPECT_EQ(
          static_cast<vtkIdType>(p.Points.size()) - edges + static_cast<vtkIdType>(p.Local.size()),
          1);
        EXPECT_EQ(p.CornerAt[0], 0u);
        EXPECT_LT(p.CornerAt[1], p.CornerAt[2]);
        EXPECT_EQ(p.CornerAt[3], p.Loop.size());
        for (int i = 0; i < 3; ++i)
        {
          const vtkIdType point = p.Points[p.Loop[p.CornerAt[i]]];
          EXPECT_EQ(corner->GetValue(point), base->Face(f)[i]);
          EXPECT_EQ(layout->GetCornerPoint(base->Face(f)[i]), point);
          // Side i is the curve of face edge i, one way or the other.
          std::vector<vtkIdType> side = p.Side(i);
          const vtkIdType e = base->FaceEdges(f)[i];
          if (base->Edge(e).first != base->Face(f)[i])
          {
            std::reverse(side.begin(), side.end());
          }
          EXPECT_EQ(side, layout->GetCurve(e));
        }
        vtkIdType interior = 0;
        for (vtkIdType v = 0; v < static_cast<vtkIdType>(p.Points.size()); ++v)
        {
          if (p.Interior[v] >= 0)
          {
            EXPECT_EQ(p.Interior[v], interior++);
            EXPECT_EQ(corner->GetValue(p.Points[v]), -1);
            EXPECT_EQ(curve->GetValue(p.Points[v]), -1);
          }
        }
        EXPECT_EQ(static_cast<vtkIdType>(p.RingStart.size()), interior + 1);
        EXPECT_EQ(interior + static_cast<vtkIdType>(p.Loop.size()),
          static_cast<vtkIdType>(p.Points.size()));
      }
      EXPECT_EQ(cells, cut->GetNumberOfCells());
      for (vtkIdType e = 0; e < base->GetNumberOfEdges(); ++e)
      {
        const auto& c = layout->GetCurve(e);
        ASSERT_GE(c.size(), 2u);
        EXPECT_EQ(c.front(), layout->GetCornerPoint(base->Edge(e).first));
        EXPECT_EQ(c.back(), layout->GetCornerPoint(base->Edge(e).second));
        for (size_t j = 1; j + 1 < c.size(); ++j)
        {
          EXPECT_EQ(curve->GetValue(c[j]), e);
        }
      }
    }
  }
}

// Built once: the parameterization passes its layout on with its output, the fit's hierarchy
// holds the base mesh's one topology, and a second Get builds nothing.
TEST(PatchLayout, OnePipelineBuildsOneTopologyAndOneLayoutPerInput)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(BaseFiles()[1]);
  pipeline->GetFit()->SetLevel(1);
  ASSERT_TRUE(pipeline->UpdateFit()) << pipeline->GetLastError();
  vtkPolyData* baseMesh = pipeline->GetBaseReader()->GetOutput();
  auto* kept = baseMesh->GetInformation()->Get(vtkMIMeshBaseTopology::TOPOLOGY());
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(pipeline->GetFit()->GetOutput()->GetBaseTopology(), kept);
  std::string error;
  vtkMIMeshBaseTopology* base = vtkMIMeshBaseTopology::Get(baseMesh, error);
  EXPECT_EQ(base, kept);
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    vtkPolyData* parameterized = pipeline->GetParameterization(k)->GetOutput();
    auto* layout = parameterized->GetInformation()->Get(vtkMIMeshPatchLayout::LAYOUT());
    ASSERT_NE(layout, nullptr);
    EXPECT_EQ(vtkMIMeshPatchLayout::Get(parameterized, base, error), layout);
  }
}

// Out of date: modified patch ids, or another base topology, make Get build again; a
// refused mesh keeps no layout.
TEST(PatchLayout, GetBuildsAgainWhenTheMeshOrTheBaseChanges)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(BaseFiles()[1]);
  ASSERT_TRUE(pipeline->Update()) << pipeline->GetLastError();
  std::string error;
  vtkPolyData* baseMesh = pipeline->GetBaseReader()->GetOutput();
  vtkMIMeshBaseTopology* base = vtkMIMeshBaseTopology::Get(baseMesh, error);
  vtkNew<vtkPolyData> cut;
  cut->DeepCopy(pipeline->GetParameterization(0)->GetOutput());
  vtkSmartPointer<vtkMIMeshPatchLayout> first = vtkMIMeshPatchLayout::Get(cut, base, error);
  ASSERT_NE(first, nullptr) << error;
  EXPECT_EQ(vtkMIMeshPatchLayout::Get(cut, base, error), first);

  vtkNew<vtkMIMeshBaseTopology> other;
  ASSERT_TRUE(other->Build(baseMesh));
  vtkMIMeshPatchLayout* forOther = vtkMIMeshPatchLayout::Get(cut, other, error);
  ASSERT_NE(forOther, nullptr) << error;
  EXPECT_NE(forOther, first.Get());

  auto* patch = vtkIdTypeArray::SafeDownCast(cut->GetCellData()->GetArray(Names::PatchId()));
  const vtkIdType was = patch->GetValue(0);
  patch->SetValue(0, (was + 1) % base->GetNumberOfFaces());
  patch->Modified(); // as VTK asks after editing an array in place
  EXPECT_EQ(vtkMIMeshPatchLayout::Get(cut, other, error), nullptr);
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(cut->GetInformation()->Get(vtkMIMeshPatchLayout::LAYOUT()), nullptr);
  patch->SetValue(0, was);
  patch->Modified();
  vtkMIMeshPatchLayout* again = vtkMIMeshPatchLayout::Get(cut, other, error);
  ASSERT_NE(again, nullptr) << error;
  EXPECT_EQ(again->GetNumberOfPatches(), base->GetNumberOfFaces());
}
