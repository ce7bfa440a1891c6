#include "vtkMIMeshPartitionValidator.h"

#include "vtkMIMeshBaseTopology.h"

#include <algorithm>
#include <cstddef>
#include <set>

namespace mimesh
{
namespace partition
{
namespace
{
// Whether (u, w) is an edge of a curve; if so, adds its curves to `curves` (when given) and,
// for each, the base face on the side of the face (u, w, ...) to `sides` (when given).
bool CurveSides(const CutMesh& mesh, const vtkMIMeshBaseTopology* base, vtkIdType u, vtkIdType w,
  std::set<vtkIdType>* curves, std::set<vtkIdType>* sides)
{
  if (!mesh.OnCurve(u) || !mesh.OnCurve(w)) // both ends of a curve edge are on a curve
  {
    return false;
  }
  const auto curve = mesh.CurveEdges.find(EdgeKey(u, w));
  if (curve == mesh.CurveEdges.end())
  {
    return false;
  }
  for (vtkIdType e : curve->second)
  {
    if (curves)
    {
      curves->insert(e);
    }
    if (!sides)
    {
      continue;
    }
    const auto& seq = mesh.Curves[e];
    const auto at = std::find(seq.begin(), seq.end(), u) - seq.begin();
    const bool forward = at + 1 < static_cast<std::ptrdiff_t>(seq.size()) && seq[at + 1] == w;
    sides->insert(forward ? base->EdgeFaces(e).first : base->EdgeFaces(e).second);
  }
  return true;
}

// "1, 2, 3"
template <typename Ids>
std::string List(const Ids& ids)
{
  std::string s;
  for (vtkIdType x : ids)
  {
    s += (s.empty() ? "" : ", ") + std::to_string(x);
  }
  return s;
}

// Curves sharing vertices or edges.
void CheckSharedVertices(const CutMesh& mesh, const vtkMIMeshBaseTopology* base,
  const std::string& onInput, std::vector<std::string>& problems,
  std::vector<std::pair<vtkIdType, vtkIdType>>& conflicts)
{
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(mesh.P.size()); ++v)
  {
    const auto& c = mesh.VertexCurves[v];
    // Around v: the vertices before and after it on curve e.
    auto neighbours = [&](vtkIdType e)
    {
      const auto& seq = mesh.Curves[e];
      const auto at = std::find(seq.begin(), seq.end(), v) - seq.begin();
      return std::make_pair(seq[at - 1], seq[at + 1]);
    };
    for (size_t i = 0; c.size() >= 2 && i < c.size(); ++i)
    {
      for (size_t j = i + 1; j < c.size(); ++j)
      {
        // Do the neighbours of c[j] lie on both sides of c[i]?
        const auto [p1, n1] = neighbours(c[i]);
        const auto [p2, n2] = neighbours(c[j]);
        const std::string both = EdgeName(base, c[i]) + " and " + EdgeName(base, c[j]) + onInput;
        conflicts.emplace_back(std::min(c[i], c[j]), std::max(c[i], c[j]));
        if (p2 == p1 || p2 == n1 || n2 == p1 || n2 == n1)
        {
          problems.push_back(both + " share a mesh edge at vertex " + std::to_string(v));
          continue;
        }
        const auto ring = mesh.Ring(v, p1);
        int side = 0, sideP2 = -1, sideN2 = -1;
        for (const auto& f : ring)
        {
          side = f[1] == n1 ? 1 : side;
          sideP2 = f[1] == p2 ? side : sideP2;
          sideN2 = f[1] == n2 ? side : sideN2;
        }
        problems.push_back(both + (sideP2 != sideN2 ? " cross at vertex " : " touch at vertex ") +
                           std::to_string(v) + ", which is not a common endpoint");
      }
    }
  }
}

// Curves passing through other corners.
void CheckCornersPassed(const CutMesh& mesh, const vtkMIMeshBaseTopology* base,
  const std::string& onInput, std::vector<std::string>& problems)
{
  for (vtkIdType e = 0; e < static_cast<vtkIdType>(mesh.Curves.size()); ++e)
  {
    const auto& seq = mesh.Curves[e];
    for (size_t i = 1; i + 1 < seq.size(); ++i)
    {
      if (mesh.Corner[seq[i]] >= 0)
      {
        problems.push_back(EdgeName(base, e) + onInput +
                           " passes through the corner of base vertex " +
                           std::to_string(mesh.Corner[seq[i]]));
      }
    }
  }
}

// The base vertices that the curves at corner b lead to, counter-clockwise around it.
std::vector<vtkIdType> CurvesAround(
  const CutMesh& mesh, const vtkMIMeshBaseTopology* base, vtkIdType b, vtkIdType corner)
{
  std::vector<vtkIdType> found;
  for (const auto& f : mesh.Ring(corner))
  {
    const auto it = mesh.CurveEdges.find(EdgeKey(corner, f[1]));
    if (it == mesh.CurveEdges.end())
    {
      continue;
    }
    for (vtkIdType e : it->second)
    {
      if (base->Edge(e).first == b || base->Edge(e).second == b)
      {
        found.push_back(base->Edge(e).first == b ? base->Edge(e).second : base->Edge(e).first);
      }
    }
  }
  return found;
}

// Cyclic order at corners.
void CheckCyclicOrder(const CutMesh& mesh, const vtkMIMeshBaseTopology* base,
  const std::vector<vtkIdType>& cornerOf, const std::string& onInput,
  std::vector<std::string>& problems, std::vector<std::pair<vtkIdType, vtkIdType>>& conflicts)
{
  for (vtkIdType b = 0; b < base->GetNumberOfVertices(); ++b)
  {
    std::vector<vtkIdType> found = CurvesAround(mesh, base, b, cornerOf[b]);
    const std::vector<vtkIdType> expected = base->Ring(b);
    bool same = found.size() == expected.size();
    if (same && !found.empty())
    {
      const auto start = std::find(found.begin(), found.end(), expected[0]);
      same = start != found.end();
      if (same)
      {
        std::rotate(found.begin(), start, found.end());
        same = found == expected;
      }
    }
    if (same)
    {
      continue;
    }
    if (found.size() == expected.size())
    {
      // Curves out of place around b are in each other's way.
      std::vector<vtkIdType> misplaced;
      for (size_t i = 0; i < found.size(); ++i)
      {
        if (found[i] != expected[i])
        {
          misplaced.push_back(base->FindEdge(b, expected[i]));
        }
      }
      for (size_t i = 0; i < misplaced.size(); ++i)
      {
        for (size_t j = i + 1; j < misplaced.size(); ++j)
        {
          conflicts.emplace_back(
            std::min(misplaced[i], misplaced[j]), std::max(misplaced[i], misplaced[j]));
        }
      }
    }
    problems.push_back("at base vertex " + std::to_string(b) + onInput +
                       " the curves leave towards base vertices (" + List(found) +
                       ") counter-clockwise, but the base mesh has (" + List(expected) + ")");
  }
}
} // namespace

//------------------------------------------------------------------------------
std::string EdgeName(const vtkMIMeshBaseTopology* base, vtkIdType e)
{
  return "base edge " + std::to_string(e) + " (" + std::to_string(base->Edge(e).first) + "-" +
         std::to_string(base->Edge(e).second) + ")";
}

//------------------------------------------------------------------------------
void ValidateCurves(const CutMesh& mesh, const vtkMIMeshBaseTopology* base,
  const std::vector<vtkIdType>& cornerOf, const std::string& onInput,
  std::vector<std::string>& problems, std::vector<std::pair<vtkIdType, vtkIdType>>& conflicts)
{
  CheckSharedVertices(mesh, base, onInput, problems, conflicts);
  CheckCornersPassed(mesh, base, onInput, problems);
  CheckCyclicOrder(mesh, base, cornerOf, onInput, problems, conflicts);
  std::sort(conflicts.begin(), conflicts.end());
  conflicts.erase(std::unique(conflicts.begin(), conflicts.end()), conflicts.end());
}

//------------------------------------------------------------------------------
PatchRegions GatherPatches(const CutMesh& mesh, const vtkMIMeshBaseTopology* base)
{
  PatchRegions patches;
  std::vector<vtkIdType> compact(mesh.T.size(), -1); // face -> its entry in Faces
  for (vtkIdType f = 0; f < static_cast<vtkIdType>(mesh.T.size()); ++f)
  {
    if (mesh.Alive[f])
    {
      compact[f] = static_cast<vtkIdType>(patches.Faces.size());
      patches.Faces.push_back(f);
    }
  }
  patches.Region.assign(patches.Faces.size(), -1);
  std::vector<vtkIdType> stack, across; // kept from one face to the next
  for (size_t start = 0; start < patches.Faces.size(); ++start)
  {
    if (patches.Region[start] >= 0)
    {
      continue;
    }
    const vtkIdType id = static_cast<vtkIdType>(patches.Patch.size());
    stack.assign(1, static_cast<vtkIdType>(start));
    patches.Region[start] = id;
    std::set<vtkIdType> sides;
    while (!stack.empty())
    {
      const vtkIdType c = stack.back();
      stack.pop_back();
      const auto& t = mesh.T[patches.Faces[c]];
      for (int i = 0; i < 3; ++i)
      {
        const vtkIdType u = t[i], w = t[(i + 1) % 3];
        if (CurveSides(mesh, base, u, w, nullptr, &sides))
        {
          continue;
        }
        across.clear();
        mesh.AppendFacesOfEdge(u, w, across);
        for (vtkIdType g : across)
        {
          const vtkIdType cg = compact[g];
          if (cg >= 0 && patches.Region[cg] < 0)
          {
            patches.Region[cg] = id;
            stack.push_back(cg);
          }
        }
      }
    }
    patches.Patch.push_back(sides.size() == 1 ? *sides.begin() : -1);
  }
  return patches;
}

//------------------------------------------------------------------------------
void ValidatePatches(const CutMesh& mesh, const PatchRegions& patches,
  const vtkMIMeshBaseTopology* base, const std::string& onInput, std::vector<std::string>& problems)
{
  // The curves around each region and, for a region without a patch (the report names
  // them), the base faces on their inner sides. That a patch is a disk with its corners in
  // order is vtkMIMeshPatchLayout's check, made once on the output.
  struct Region
  {
    std::set<vtkIdType> Curves, Sides;
  };
  std::vector<Region> regions(patches.Patch.size());
  for (size_t c = 0; c < patches.Faces.size(); ++c)
  {
    Region& r = regions[patches.Region[c]];
    std::set<vtkIdType>* sides = patches.Patch[patches.Region[c]] < 0 ? &r.Sides : nullptr;
    const auto& t = mesh.T[patches.Faces[c]];
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType u = t[i], w = t[(i + 1) % 3];
      CurveSides(mesh, base, u, w, &r.Curves, sides);
    }
  }
  std::vector<char> hasPatch(base->GetNumberOfFaces(), 0);
  for (size_t id = 0; id < regions.size(); ++id)
  {
    const Region& r = regions[id];
    const vtkIdType patch = patches.Patch[id];
    const std::string curvesText = List(r.Curves);
    if (patch < 0)
    {
      problems.push_back(
        "a region" + onInput + " bounded by base edges (" + curvesText + ") belongs to " +
        (r.Sides.empty() ? std::string("no base face") : "base faces (" + List(r.Sides) + ")") +
        ": it must be one patch");
      continue;
    }
    const std::string named = "the patch of base face " + std::to_string(patch) + onInput;
    const auto& fe = base->FaceEdges(patch);
    if (r.Curves != std::set<vtkIdType>(fe.begin(), fe.end()))
    {
      problems.push_back(named + " is bounded by base edges (" + curvesText +
                         ") instead of its three (" + std::to_string(fe[0]) + ", " +
                         std::to_string(fe[1]) + ", " + std::to_string(fe[2]) + ")");
    }
    if (hasPatch[patch])
    {
      problems.push_back(
        "base face " + std::to_string(patch) + onInput + " has more than one patch");
    }
    hasPatch[patch] = 1;
  }
  for (vtkIdType f = 0; f < base->GetNumberOfFaces(); ++f)
  {
    if (!hasPatch[f])
    {
      problems.push_back("base face " + std::to_string(f) + onInput + " has no patch");
    }
  }
}
} // namespace partition
} // namespace mimesh
