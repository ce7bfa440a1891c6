#include "vtkMIMeshPatchLayout.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <initializer_list>
#include <numeric>

vtkStandardNewMacro(vtkMIMeshPatchLayout);
vtkInformationKeyMacro(vtkMIMeshPatchLayout, LAYOUT, ObjectBase);

namespace
{
using Patch = vtkMIMeshPatchLayout::Patch;

std::string Id(vtkIdType id)
{
  return std::to_string(id);
}

// The id array `name` of `data`, one value per tuple; else null and `error` says why.
vtkIdTypeArray* IdArray(vtkDataSetAttributes* data, const char* name, const std::string& where,
  const std::string& item, vtkIdType tuples, std::string& error)
{
  vtkAbstractArray* any = data->GetAbstractArray(name);
  auto* ids = vtkIdTypeArray::SafeDownCast(any);
  if (!any)
  {
    error = "the cut mesh has no " + where + " array " + name;
  }
  else if (!ids || ids->GetNumberOfComponents() != 1 || ids->GetNumberOfTuples() != tuples)
  {
    error = "the cut mesh's " + where + " array " + name +
            " must be a vtkIdTypeArray with one value per " + item;
    ids = nullptr;
  }
  return ids;
}

// The fans of a patch's points: at corner a of triangle (a, b, c) the fan (b, c), the ring
// running from b to c; Fans[Start[v]..Start[v + 1]) are point v's.
struct Fans
{
  std::vector<vtkIdType> Start;
  std::vector<std::array<vtkIdType, 2>> Fan;
};

// The patch's points (sorted cut-mesh ids) and its triangles in local indices. `localOf` (one
// entry per cut-mesh point, all -1 on entry and on return) maps points to local indices
// meanwhile, in place of a binary search in Points per triangle corner.
void GatherLocalMesh(
  Patch& p, const std::vector<std::array<vtkIdType, 3>>& triangles, std::vector<vtkIdType>& localOf)
{
  for (vtkIdType cell : p.Cells)
  {
    for (vtkIdType point : triangles[cell])
    {
      if (localOf[point] == -1)
      {
        localOf[point] = 0;
        p.Points.push_back(point);
      }
    }
  }
  std::sort(p.Points.begin(), p.Points.end());
  const vtkIdType nv = static_cast<vtkIdType>(p.Points.size());
  for (vtkIdType k = 0; k < nv; ++k)
  {
    localOf[p.Points[k]] = k;
  }
  p.Local.reserve(p.Cells.size());
  for (vtkIdType cell : p.Cells)
  {
    const auto& t = triangles[cell];
    p.Local.push_back({ localOf[t[0]], localOf[t[1]], localOf[t[2]] });
  }
  for (vtkIdType point : p.Points)
  {
    localOf[point] = -1;
  }
}

Fans GatherFans(const Patch& p)
{
  const vtkIdType nv = static_cast<vtkIdType>(p.Points.size());
  std::vector<vtkIdType> fanStart(nv + 1, 0);
  for (const auto& t : p.Local)
  {
    for (vtkIdType v : t)
    {
      ++fanStart[v + 1];
    }
  }
  std::partial_sum(fanStart.begin(), fanStart.end(), fanStart.begin());
  std::vector<std::array<vtkIdType, 2>> fans(fanStart[nv]);
  {
    std::vector<vtkIdType> fill(fanStart.begin(), fanStart.end() - 1);
    for (const auto& t : p.Local)
    {
      for (int i = 0; i < 3; ++i)
      {
        fans[fill[t[i]]++] = { t[(i + 1) % 3], t[(i + 2) % 3] };
      }
    }
  }

  return { std::move(fanStart), std::move(fans) };
}

// Step 2: the patch is a disk with one simple boundary loop (into p.Loop, in its order).
std::string CheckDisk(Patch& p, const Fans& f, const std::string& notDisk)
{
  const vtkIdType nv = static_cast<vtkIdType>(p.Points.size());
  const std::vector<vtkIdType>& fanStart = f.Start;
  const std::vector<std::array<vtkIdType, 2>>& fans = f.Fan;
  // Edges, from the fans: fan (b, c) at a runs edge a-b outwards and c-a inwards. An edge
  // run outwards once and never back is a boundary edge, the loop running it that way.
  std::vector<vtkIdType> next(nv, -1);
  vtkIdType boundaryEdges = 0, pinched = -1;
  for (vtkIdType a = 0; a < nv; ++a)
  {
    for (vtkIdType k = fanStart[a]; k < fanStart[a + 1]; ++k)
    {
      const vtkIdType b = fans[k][0];
      vtkIdType out = 0, back = 0;
      for (vtkIdType m = fanStart[a]; m < fanStart[a + 1]; ++m)
      {
        out += fans[m][0] == b ? 1 : 0;
        back += fans[m][1] == b ? 1 : 0;
      }
      auto edge = [&]()
      {
        return "edge " + Id(std::min(p.Points[a], p.Points[b])) + "-" +
               Id(std::max(p.Points[a], p.Points[b]));
      };
      if (out + back > 2)
      {
        return notDisk + edge() + " is in " + Id(out + back) + " of its triangles";
      }
      if (out > 1)
      {
        return notDisk + "its two triangles at " + edge() + " are oriented inconsistently";
      }
      if (back == 0)
      {
        ++boundaryEdges;
        pinched = next[a] != -1 && pinched == -1 ? a : pinched;
        next[a] = b;
      }
    }
  }
  const vtkIdType edges = (3 * static_cast<vtkIdType>(p.Local.size()) + boundaryEdges) / 2;

  // Connected components of points, across the triangles' edges.
  {
    std::vector<char> seen(nv, 0);
    std::vector<vtkIdType> stack;
    vtkIdType components = 0;
    for (vtkIdType s = 0; s < nv; ++s)
    {
      if (seen[s])
      {
        continue;
      }
      ++components;
      seen[s] = 1;
      stack.push_back(s);
      while (!stack.empty())
      {
        const vtkIdType v = stack.back();
        stack.pop_back();
        for (vtkIdType k = fanStart[v]; k < fanStart[v + 1]; ++k)
        {
          for (vtkIdType w : fans[k])
          {
            if (!seen[w])
            {
              seen[w] = 1;
              stack.push_back(w);
            }
          }
        }
      }
    }
    if (components != 1)
    {
      return notDisk + "its triangles form " + std::to_string(components) + " connected components";
    }
  }

  // The boundary: one simple loop.
  const auto start = std::find_if(next.begin(), next.end(), [](vtkIdType n) { return n != -1; });
  if (start == next.end())
  {
    return notDisk + "it has no boundary";
  }
  if (pinched != -1)
  {
    return notDisk + "its boundary passes twice through point " + Id(p.Points[pinched]);
  }
  {
    std::vector<char> onLoop(nv, 0);
    vtkIdType loops = 0;
    for (vtkIdType s = 0; s < nv; ++s)
    {
      if (next[s] == -1 || onLoop[s])
      {
        continue;
      }
      ++loops;
      for (vtkIdType v = s; !onLoop[v]; v = next[v])
      {
        onLoop[v] = 1;
        if (loops == 1)
        {
          p.Loop.push_back(v);
        }
      }
    }
    if (loops != 1)
    {
      return notDisk + "its boundary has " + std::to_string(loops) + " loops";
    }
  }
  const vtkIdType euler = nv - edges + static_cast<vtkIdType>(p.Local.size());
  if (euler != 1)
  {
    return notDisk + "its Euler characteristic is " + std::to_string(euler) + ", a disk's is 1";
  }

  return {};
}

// Step 3: the boundary meets the base face's corners in order (p.Loop rotated to start at
// c0, p.CornerAt set), with each face edge's curve, and nothing else, between them.
std::string CheckCorners(Patch& p, const vtkIdType* cornerOf, const vtkIdType* curveOf,
  const vtkMIMeshBaseTopology& base, const std::string& name)
{
  // Corners: exactly the base face's three, in its counter-clockwise order.
  const auto& face = base.Face(p.Face);
  std::array<vtkIdType, 3> cornerPoint = { -1, -1, -1 };
  std::array<size_t, 3> cornerAt{};
  for (size_t k = 0; k < p.Loop.size(); ++k)
  {
    const vtkIdType point = p.Points[p.Loop[k]];
    const vtkIdType corner = cornerOf[point];
    if (corner < 0)
    {
      continue;
    }
    const auto i = std::find(face.begin(), face.end(), corner) - face.begin();
    if (i == 3)
    {
      return name + ": its boundary passes through point " + Id(point) +
             ", the corner of base vertex " + Id(corner) + ", which is not a corner of base face " +
             Id(p.Face);
    }
    if (cornerPoint[i] != -1)
    {
      return name + ": its boundary passes through two corners of base vertex " + Id(corner) +
             " (points " + Id(cornerPoint[i]) + " and " + Id(point) + ")";
    }
    cornerPoint[i] = point;
    cornerAt[i] = k;
  }
  for (int i = 0; i < 3; ++i)
  {
    if (cornerPoint[i] == -1)
    {
      return name + ": its boundary does not pass through the corner of base vertex " + Id(face[i]);
    }
  }
  std::rotate(p.Loop.begin(), p.Loop.begin() + cornerAt[0], p.Loop.end());
  const size_t n = p.Loop.size();
  p.CornerAt = { 0, (cornerAt[1] + n - cornerAt[0]) % n, (cornerAt[2] + n - cornerAt[0]) % n, n };
  if (p.CornerAt[1] > p.CornerAt[2])
  {
    return name + ": its boundary meets the corners of base vertices " + Id(face[0]) + ", " +
           Id(face[2]) + ", " + Id(face[1]) + " in this order, base face " + Id(p.Face) + " runs " +
           Id(face[0]) + ", " + Id(face[1]) + ", " + Id(face[2]) + " (counter-clockwise)";
  }

  // Between corners i and i + 1 runs the curve of face edge i, and nothing else.
  const auto& faceEdges = base.FaceEdges(p.Face);
  for (int i = 0; i < 3; ++i)
  {
    for (size_t k = p.CornerAt[i] + 1; k < p.CornerAt[i + 1]; ++k)
    {
      const vtkIdType point = p.Points[p.Loop[k]];
      if (curveOf[point] != faceEdges[i])
      {
        return name + ": point " + Id(point) +
               " on its boundary between the corners of base vertices " + Id(face[i]) + " and " +
               Id(face[(i + 1) % 3]) + " has CurveId " + Id(curveOf[point]) + ", base edge " +
               Id(faceEdges[i]) + " expected";
      }
    }
  }

  return {};
}

// Interior points carry no marks, and their triangles form one fan each: their one-rings, in
// order (the rows of eq. (1)).
std::string GatherInteriorRings(Patch& p, const Fans& f, const vtkIdType* cornerOf,
  const vtkIdType* curveOf, const std::string& name, const std::string& notDisk)
{
  const vtkIdType nv = static_cast<vtkIdType>(p.Points.size());
  const std::vector<vtkIdType>& fanStart = f.Start;
  const std::vector<std::array<vtkIdType, 2>>& fans = f.Fan;
  p.Interior.assign(nv, 0);
  for (vtkIdType v : p.Loop)
  {
    p.Interior[v] = -1;
  }
  vtkIdType unknowns = 0;
  p.RingStart.assign(1, 0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (p.Interior[v] == -1)
    {
      continue;
    }
    const vtkIdType point = p.Points[v];
    if (cornerOf[point] >= 0)
    {
      return name + ": point " + Id(point) + ", the corner of base vertex " + Id(cornerOf[point]) +
             ", is inside the patch";
    }
    if (curveOf[point] >= 0)
    {
      return name + ": point " + Id(point) + ", on the curve of base edge " + Id(curveOf[point]) +
             ", is inside the patch";
    }
    p.Interior[v] = unknowns++;
    const vtkIdType first = fanStart[v], degree = fanStart[v + 1] - first;
    vtkIdType w = fans[first][0];
    for (vtkIdType step = 0; step < degree; ++step)
    {
      p.Ring.push_back(w);
      const auto found = std::find_if(fans.begin() + first, fans.begin() + first + degree,
        [w](const std::array<vtkIdType, 2>& f) { return f[0] == w; });
      w = found != fans.begin() + first + degree ? (*found)[1] : -1;
      if (w == -1 || (w == fans[first][0]) != (step == degree - 1))
      {
        return notDisk + "its triangles around point " + Id(point) + " do not form one fan";
      }
    }
    p.RingStart.push_back(static_cast<vtkIdType>(p.Ring.size()));
  }
  return {};
}

// Steps 2 and 3 of the class doc for one patch: local mesh, disk check, corners and curves
// on the boundary, interior one-rings. Returns the refusal, or empty.
std::string BuildPatch(Patch& p, const std::vector<std::array<vtkIdType, 3>>& triangles,
  const vtkIdType* cornerOf, const vtkIdType* curveOf, const vtkMIMeshBaseTopology& base,
  std::vector<vtkIdType>& localOf)
{
  const std::string name = "patch " + Id(p.Face);
  const std::string notDisk = name + " is not a disk: ";
  GatherLocalMesh(p, triangles, localOf);
  const Fans fans = GatherFans(p);
  std::string error = CheckDisk(p, fans, notDisk);
  if (error.empty())
  {
    error = CheckCorners(p, cornerOf, curveOf, base, name);
  }
  if (error.empty())
  {
    error = GatherInteriorRings(p, fans, cornerOf, curveOf, name, notDisk);
  }
  return error;
}

// The cut mesh's cells, each of which must be a triangle. Returns the refusal, or empty.
std::string ReadTriangles(vtkPolyData* input, std::vector<std::array<vtkIdType, 3>>& triangles)
{
  triangles.reserve(input->GetNumberOfCells());
  auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  vtkIdType npts;
  const vtkIdType* pts;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, pts);
    if (npts != 3)
    {
      return "cell " + Id(it->GetCurrentCellId()) + " of the cut mesh is not a triangle";
    }
    triangles.push_back({ pts[0], pts[1], pts[2] });
  }
  return {};
}

struct BuildPatches
{
  std::vector<Patch>& Patches;
  std::vector<std::string>& Errors;
  const std::vector<std::array<vtkIdType, 3>>& Triangles;
  const vtkIdType* CornerOf;
  const vtkIdType* CurveOf;
  const vtkMIMeshBaseTopology& Base;
  vtkIdType NumberOfPoints;
  mutable vtkSMPThreadLocal<std::vector<vtkIdType>> LocalOf; // BuildPatch's map, per thread
  void operator()(vtkIdType begin, vtkIdType end) const
  {
    std::vector<vtkIdType>& localOf = this->LocalOf.Local();
    localOf.resize(this->NumberOfPoints, -1);
    for (vtkIdType f = begin; f < end; ++f)
    {
      this->Errors[f] = BuildPatch(
        this->Patches[f], this->Triangles, this->CornerOf, this->CurveOf, this->Base, localOf);
    }
  }
};
} // namespace

//------------------------------------------------------------------------------
vtkIdType vtkMIMeshPatchLayout::Patch::LocalIndex(vtkIdType point) const
{
  const auto found = std::lower_bound(this->Points.begin(), this->Points.end(), point);
  return found != this->Points.end() && *found == point ? found - this->Points.begin() : -1;
}

std::vector<vtkIdType> vtkMIMeshPatchLayout::Patch::Side(int i) const
{
  std::vector<vtkIdType> side;
  for (size_t k = this->CornerAt[i]; k <= this->CornerAt[i + 1]; ++k)
  {
    side.push_back(this->Points[this->Loop[k % this->Loop.size()]]);
  }
  return side;
}

//------------------------------------------------------------------------------
bool vtkMIMeshPatchLayout::Build(vtkPolyData* input, vtkMIMeshBaseTopology* base)
{
  this->LastError.clear();
  this->Triangles.clear();
  this->Patches.clear();
  this->Corners.clear();
  this->Curves.clear();
  this->Sources.clear();
  this->SourceTimes.clear();
  this->BuiltFor = nullptr;
  auto refuse = [this](const std::string& message)
  {
    this->LastError = message;
    this->Patches.clear();
    return false;
  };
  if (!input || !base)
  {
    return refuse(!input ? "no cut mesh" : "no base mesh");
  }

  // 1. Arrays, triangles, patches.
  const vtkIdType numPoints = input->GetNumberOfPoints();
  const vtkIdType numCells = input->GetNumberOfCells();
  std::string error;
  vtkIdTypeArray* patchIds = IdArray(
    input->GetCellData(), vtkMIMeshArrayNames::PatchId(), "cell data", "cell", numCells, error);
  vtkIdTypeArray* cornerIds = patchIds
                                ? IdArray(input->GetPointData(), vtkMIMeshArrayNames::CornerId(),
                                    "point data", "point", numPoints, error)
                                : nullptr;
  vtkIdTypeArray* curveIds = cornerIds
                               ? IdArray(input->GetPointData(), vtkMIMeshArrayNames::CurveId(),
                                   "point data", "point", numPoints, error)
                               : nullptr;
  if (!curveIds)
  {
    return refuse(error);
  }
  if (input->GetNumberOfPolys() != numCells)
  {
    return refuse("the cut mesh has " + Id(numCells - input->GetNumberOfPolys()) +
                  " cells that are not polygons, the parameterization needs triangles only");
  }
  error = ReadTriangles(input, this->Triangles);
  if (!error.empty())
  {
    return refuse(error);
  }
  const vtkIdType* patchOf = patchIds->GetPointer(0);
  const vtkIdType* cornerOf = cornerIds->GetPointer(0);
  const vtkIdType* curveOf = curveIds->GetPointer(0);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    if (cornerOf[i] < -1 || cornerOf[i] >= base->GetNumberOfVertices())
    {
      return refuse("point " + Id(i) + " has CornerId " + Id(cornerOf[i]) + ", the base mesh has " +
                    Id(base->GetNumberOfVertices()) + " vertices");
    }
    if (curveOf[i] < -1 || curveOf[i] >= base->GetNumberOfEdges())
    {
      return refuse("point " + Id(i) + " has CurveId " + Id(curveOf[i]) + ", the base mesh has " +
                    Id(base->GetNumberOfEdges()) + " edges");
    }
  }
  const vtkIdType numFaces = base->GetNumberOfFaces();
  this->Patches.assign(numFaces, {});
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (patchOf[c] < 0 || patchOf[c] >= numFaces)
    {
      return refuse("triangle " + Id(c) + " has PatchId " + Id(patchOf[c]) +
                    ", the base mesh has " + Id(numFaces) + " faces");
    }
    this->Patches[patchOf[c]].Cells.push_back(c);
  }
  for (vtkIdType f = 0; f < numFaces; ++f)
  {
    this->Patches[f].Face = f;
    if (this->Patches[f].Cells.empty())
    {
      return refuse("base face " + Id(f) + " has no patch (no triangle has PatchId " + Id(f) + ")");
    }
  }

  // 2-3. Every patch a disk with the right corners and curves.
  std::vector<std::string> errors(numFaces);
  vtkSMPTools::For(0, numFaces, 1,
    BuildPatches{
      this->Patches, errors, this->Triangles, cornerOf, curveOf, *base, numPoints, {} });
  for (const std::string& e : errors)
  {
    if (!e.empty())
    {
      return refuse(e);
    }
  }

  // 4. Corners, and each curve the same in its two patches.
  this->Corners.assign(base->GetNumberOfVertices(), -1);
  for (const Patch& p : this->Patches)
  {
    for (int i = 0; i < 3; ++i)
    {
      this->Corners[base->Face(p.Face)[i]] = p.Points[p.Loop[p.CornerAt[i]]];
    }
  }
  this->Curves.resize(base->GetNumberOfEdges());
  for (vtkIdType e = 0; e < base->GetNumberOfEdges(); ++e)
  {
    const auto [a, b] = base->Edge(e);
    const auto [f1, f2] = base->EdgeFaces(e);
    const auto side = [&](vtkIdType f)
    {
      const auto& edges = base->FaceEdges(f);
      return this->Patches[f].Side(
        static_cast<int>(std::find(edges.begin(), edges.end(), e) - edges.begin()));
    };
    std::vector<vtkIdType> forward = side(f1);
    std::vector<vtkIdType> backward = side(f2);
    std::reverse(backward.begin(), backward.end());
    if (forward != backward)
    {
      return refuse("the curve of base edge " + Id(e) + " (base vertices " + Id(a) + "-" + Id(b) +
                    ") is not the same in patches " + Id(f1) + " and " + Id(f2));
    }
    this->Curves[e] = std::move(forward);
  }

  for (vtkObject* source :
    std::initializer_list<vtkObject*>{ input->GetPolys(), patchIds, cornerIds, curveIds })
  {
    this->Sources.emplace_back(source);
    this->SourceTimes.push_back(source->GetMTime());
  }
  this->SourceTimes.push_back(static_cast<vtkMTimeType>(numPoints));
  this->BuiltFor = base;
  this->BuiltForTime = base->GetMTime();
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkMIMeshPatchLayout::IsCurrent(vtkPolyData* cutMesh, vtkMIMeshBaseTopology* base) const
{
  if (this->Patches.empty() || base != this->BuiltFor || base->GetMTime() != this->BuiltForTime)
  {
    return false;
  }
  vtkObject* now[4] = { cutMesh->GetPolys(),
    cutMesh->GetCellData()->GetAbstractArray(vtkMIMeshArrayNames::PatchId()),
    cutMesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::CornerId()),
    cutMesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::CurveId()) };
  for (int i = 0; i < 4; ++i)
  {
    if (now[i] != this->Sources[i] || now[i]->GetMTime() != this->SourceTimes[i])
    {
      return false;
    }
  }
  return static_cast<vtkMTimeType>(cutMesh->GetNumberOfPoints()) == this->SourceTimes[4];
}

vtkMIMeshPatchLayout* vtkMIMeshPatchLayout::Get(
  vtkPolyData* cutMesh, vtkMIMeshBaseTopology* base, std::string& error)
{
  error.clear();
  if (!cutMesh || !base)
  {
    error = !cutMesh ? "no cut mesh" : "no base mesh";
    return nullptr;
  }
  auto* kept = vtkMIMeshPatchLayout::SafeDownCast(cutMesh->GetInformation()->Get(LAYOUT()));
  if (kept && kept->IsCurrent(cutMesh, base))
  {
    return kept;
  }
  vtkNew<vtkMIMeshPatchLayout> layout;
  if (!layout->Build(cutMesh, base))
  {
    error = layout->GetLastError();
    cutMesh->GetInformation()->Remove(LAYOUT());
    return nullptr;
  }
  cutMesh->GetInformation()->Set(LAYOUT(), layout);
  return layout;
}
