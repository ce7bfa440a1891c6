#include "TestFitSupport.h"

#include "TestSupport.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkGenericCell.h"
#include "vtkMath.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace mimesh_test
{
const char* const Inputs[3] = { "cow", "bull", "triceratops" };

std::string QuadrupedBaseFile()
{
  return std::string(MIMESH_MESH_DIR) + "/../quadrupeds-proposed.json";
}

std::string MainQuadrupedBaseFile()
{
  return std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json";
}

std::string HandTripleBaseFile()
{
  const std::string file = ScratchDirectory() + "/hands.json";
  WriteText(
    file, "{\"format\": \"mimesh-base\", \"version\": 1,\n \"inputs\": [\"" + Mesh("hand") +
            "\", \"" + Mesh("hand_bent") + "\", \"" + Mesh("hand") +
            "\"],\n \"vertices\": [[0, 0, 0], [300, 100, 300], [600, 200, 600], [900, 300, 900]],\n"
            " \"triangles\": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]}\n");
  return file;
}

Fitted Fit(const std::string& baseFile, int level)
{
  Fitted f;
  f.Pipeline = vtkSmartPointer<vtkMIMeshPipeline>::New();
  f.Pipeline->SetBaseFileName(baseFile);
  f.Fit = f.Pipeline->GetFit();
  f.Fit->SetLevel(level);
  EXPECT_TRUE(f.Pipeline->UpdateFit()) << f.Pipeline->GetLastError();
  return f;
}

Morph MorphChain(const std::string& baseFile, int level)
{
  Morph m{ Fit(baseFile, level) };
  m.Extract = m.Fit.Pipeline->GetExtract();
  m.Extract->SetLevel(level);
  m.Blend = m.Fit.Pipeline->GetBlend(0);
  return m;
}

double Diagonal(vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

double MaxPointDistance(vtkPolyData* a, vtkPolyData* b)
{
  double worst = 0.0;
  for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v)
  {
    double p[3], q[3];
    a->GetPoint(v, p);
    b->GetPoint(v, q);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return worst;
}

double Distance2(vtkStaticCellLocator* locator, const double p[3], vtkIdType* cellId)
{
  static thread_local vtkNew<vtkGenericCell> cell;
  double closest[3], d2;
  vtkIdType c;
  int sub;
  locator->FindClosestPoint(p, closest, cell, c, sub, d2);
  if (cellId)
  {
    *cellId = c;
  }
  return d2;
}

std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* mesh)
{
  std::vector<std::array<vtkIdType, 3>> t;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  vtkIdType n;
  const vtkIdType* p;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, p);
    EXPECT_EQ(n, 3);
    t.push_back({ p[0], p[1], p[2] });
  }
  return t;
}

double SignedVolume(vtkPolyData* mesh)
{
  double volume = 0.0;
  for (const auto& t : Triangles(mesh))
  {
    double a[3], b[3], c[3];
    mesh->GetPoint(t[0], a);
    mesh->GetPoint(t[1], b);
    mesh->GetPoint(t[2], c);
    volume += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
              a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return volume;
}

Topology EdgeCheck(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> undirected, directed;
  for (const auto& t : Triangles(mesh))
  {
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType a = t[i], b = t[(i + 1) % 3];
      ++undirected[{ std::min(a, b), std::max(a, b) }];
      ++directed[{ a, b }];
    }
  }
  Topology topo;
  topo.Edges = static_cast<vtkIdType>(undirected.size());
  for (const auto& [e, n] : undirected)
  {
    topo.EdgesNotInTwoFaces += n != 2 ? 1 : 0;
  }
  for (const auto& [e, n] : directed)
  {
    topo.DirectedEdgesTwice += n != 1 ? 1 : 0;
  }
  return topo;
}

ExecutionCounter::ExecutionCounter(vtkAlgorithm* algorithm, unsigned long event)
{
  this->Command->SetClientData(this);
  this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { ++static_cast<ExecutionCounter*>(self)->Count; });
  algorithm->AddObserver(event, this->Command);
}
}
