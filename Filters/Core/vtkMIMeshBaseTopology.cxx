#include "vtkMIMeshBaseTopology.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <map>

vtkStandardNewMacro(vtkMIMeshBaseTopology);
vtkInformationKeyMacro(vtkMIMeshBaseTopology, TOPOLOGY, ObjectBase);

bool vtkMIMeshBaseTopology::Build(vtkPolyData* base)
{
  this->Modified();
  this->Polys = nullptr;
  this->LastError.clear();
  this->EdgeList.clear();
  this->Faces.clear();
  this->FaceEdgeList.clear();
  this->EdgeFaceList.clear();
  this->Rings.clear();
  if (!base || !base->GetPolys())
  {
    this->LastError = "no base mesh";
    return false;
  }
  this->NumberOfVertices = base->GetNumberOfPoints();
  auto it = vtk::TakeSmartPointer(base->GetPolys()->NewIterator());
  vtkIdType n;
  const vtkIdType* p;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, p);
    if (n != 3)
    {
      this->LastError =
        "base face " + std::to_string(it->GetCurrentCellId()) + " is not a triangle";
      return false;
    }
    for (int i = 0; i < 3; ++i)
    {
      if (p[i] < 0 || p[i] >= this->NumberOfVertices)
      {
        this->LastError = "base face " + std::to_string(it->GetCurrentCellId()) + " uses point " +
                          std::to_string(p[i]) + ", but there are " +
                          std::to_string(this->NumberOfVertices) + " points";
        return false;
      }
    }
    this->Faces.push_back({ p[0], p[1], p[2] });
  }
  // Directed edge (a, b) -> face that runs it.
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> directed;
  for (vtkIdType f = 0; f < this->GetNumberOfFaces(); ++f)
  {
    for (int i = 0; i < 3; ++i)
    {
      const auto key = std::make_pair(this->Faces[f][i], this->Faces[f][(i + 1) % 3]);
      if (!directed.emplace(key, f).second)
      {
        this->LastError = "base edge " + std::to_string(key.first) + "-" +
                          std::to_string(key.second) + " is run the same way by two faces";
        return false;
      }
    }
  }
  for (const auto& [key, f] : directed)
  {
    (void)f;
    if (key.first < key.second)
    {
      if (!directed.count({ key.second, key.first }))
      {
        this->LastError = "base edge " + std::to_string(key.first) + "-" +
                          std::to_string(key.second) + " is in one face only";
        return false;
      }
      this->EdgeList.push_back(key);
    }
  }
  std::sort(this->EdgeList.begin(), this->EdgeList.end());
  this->EdgeFaceList.resize(this->EdgeList.size());
  for (size_t e = 0; e < this->EdgeList.size(); ++e)
  {
    const auto [a, b] = this->EdgeList[e];
    this->EdgeFaceList[e] = { directed.at({ a, b }), directed.at({ b, a }) };
  }
  this->FaceEdgeList.resize(this->Faces.size());
  for (vtkIdType f = 0; f < this->GetNumberOfFaces(); ++f)
  {
    for (int i = 0; i < 3; ++i)
    {
      this->FaceEdgeList[f][i] = this->FindEdge(this->Faces[f][i], this->Faces[f][(i + 1) % 3]);
    }
  }
  // Around v, face (v, a, b) runs from neighbour a to neighbour b counter-clockwise.
  this->Rings.assign(this->NumberOfVertices, {});
  std::vector<std::map<vtkIdType, vtkIdType>> next(this->NumberOfVertices);
  for (const auto& t : this->Faces)
  {
    for (int i = 0; i < 3; ++i)
    {
      next[t[i]][t[(i + 1) % 3]] = t[(i + 2) % 3];
    }
  }
  for (vtkIdType v = 0; v < this->NumberOfVertices; ++v)
  {
    if (next[v].empty())
    {
      continue;
    }
    vtkIdType start = next[v].begin()->first, u = start;
    do
    {
      this->Rings[v].push_back(u);
      const auto found = next[v].find(u);
      if (found == next[v].end() || this->Rings[v].size() > next[v].size())
      {
        this->LastError = "base vertex " + std::to_string(v) + " is not manifold";
        return false;
      }
      u = found->second;
    } while (u != start);
  }
  this->Polys = base->GetPolys();
  this->PolysTime = this->Polys->GetMTime();
  this->NumberOfPointsBuilt = base->GetNumberOfPoints();
  return true;
}

vtkMIMeshBaseTopology* vtkMIMeshBaseTopology::Get(vtkPolyData* base, std::string& error)
{
  error.clear();
  if (!base || !base->GetPolys())
  {
    error = "no base mesh";
    return nullptr;
  }
  auto* kept = vtkMIMeshBaseTopology::SafeDownCast(base->GetInformation()->Get(TOPOLOGY()));
  if (kept && kept->Polys == base->GetPolys() && kept->PolysTime == base->GetPolys()->GetMTime() &&
      kept->NumberOfPointsBuilt == base->GetNumberOfPoints())
  {
    return kept;
  }
  vtkNew<vtkMIMeshBaseTopology> topology;
  if (!topology->Build(base))
  {
    error = topology->GetLastError();
    base->GetInformation()->Remove(TOPOLOGY());
    return nullptr;
  }
  base->GetInformation()->Set(TOPOLOGY(), topology);
  return topology;
}

vtkIdType vtkMIMeshBaseTopology::FindEdge(vtkIdType a, vtkIdType b) const
{
  const auto key = std::make_pair(std::min(a, b), std::max(a, b));
  const auto found = std::lower_bound(this->EdgeList.begin(), this->EdgeList.end(), key);
  return found != this->EdgeList.end() && *found == key ? found - this->EdgeList.begin() : -1;
}
