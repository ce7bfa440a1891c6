#include "vtkMIMeshCheck.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <numeric>
#include <sstream>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkMIMeshCheck);

namespace
{
struct UnionFind
{
  std::vector<vtkIdType> Parent;
  explicit UnionFind(vtkIdType n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), vtkIdType(0));
  }
  vtkIdType Find(vtkIdType x)
  {
    while (this->Parent[x] != x)
    {
      this->Parent[x] = this->Parent[this->Parent[x]];
      x = this->Parent[x];
    }
    return x;
  }
  void Union(vtkIdType a, vtkIdType b) { this->Parent[this->Find(a)] = this->Find(b); }
};

// One side of an undirected edge: the face, and whether it runs the edge from low to high id.
struct EdgeUse
{
  vtkIdType Low, High, Face;
  bool Forward;
};

std::string EdgeName(vtkIdType a, vtkIdType b)
{
  return "edge " + std::to_string(a) + "-" + std::to_string(b);
}

std::string Plural(vtkIdType n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string BaseName(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

using Face = std::array<vtkIdType, 3>;
using Result = vtkMIMeshCheck::Result;

// The triangles among `polys`; the others are counted in r.NonTriangles.
std::vector<Face> Triangles(vtkCellArray* polys, Result& r)
{
  std::vector<Face> faces;
  faces.reserve(polys->GetNumberOfCells());
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType npts;
  const vtkIdType* pts;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, pts);
    if (npts != 3)
    {
      ++r.NonTriangles;
      continue;
    }
    faces.push_back({ pts[0], pts[1], pts[2] });
  }
  return faces;
}

// A face that repeats a vertex, or (with points) whose area is zero relative to its longest
// edge.
bool IsDegenerate(const Face& t, vtkPoints* points)
{
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
  {
    return true;
  }
  if (!points)
  {
    return false;
  }
  double p[3][3];
  for (int i = 0; i < 3; ++i)
  {
    points->GetPoint(t[i], p[i]);
  }
  double e[3][3], lmax2 = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    double l2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      e[i][c] = p[(i + 1) % 3][c] - p[i][c];
      l2 += e[i][c] * e[i][c];
    }
    lmax2 = std::max(lmax2, l2);
  }
  const double cx = e[0][1] * e[2][2] - e[0][2] * e[2][1];
  const double cy = e[0][2] * e[2][0] - e[0][0] * e[2][2];
  const double cz = e[0][0] * e[2][1] - e[0][1] * e[2][0];
  return std::sqrt(cx * cx + cy * cy + cz * cz) <= 1e-10 * lmax2;
}

// The 3F edge uses, sorted so that the uses of one undirected edge are adjacent: in the total
// order (Low, High, Face, Forward) (a degenerate face can use one edge twice), so that the
// result depends on nothing but the faces. A counting sort by Low (the ids are those of
// `numPoints` points; any id beyond is sorted by comparison), then each vertex's few uses by
// the rest.
std::vector<EdgeUse> SortedEdgeUses(const std::vector<Face>& faces, vtkIdType numPoints)
{
  // Each use of each face, in order: f(a, b, face, forward) for its edges of two ends.
  auto eachUse = [&faces](auto&& f)
  {
    for (vtkIdType face = 0; face < static_cast<vtkIdType>(faces.size()); ++face)
    {
      for (int i = 0; i < 3; ++i)
      {
        const vtkIdType a = faces[face][i], b = faces[face][(i + 1) % 3];
        if (a != b)
        {
          f(std::min(a, b), std::max(a, b), face, a < b);
        }
      }
    }
  };
  auto before = [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.Low, x.High, x.Face, x.Forward) < std::tie(y.Low, y.High, y.Face, y.Forward);
  };
  std::vector<vtkIdType> start(numPoints + 1, 0);
  bool inRange = true;
  eachUse(
    [&](vtkIdType low, vtkIdType, vtkIdType, bool)
    {
      inRange = inRange && low >= 0 && low < numPoints;
      if (inRange)
      {
        ++start[low + 1];
      }
    });
  std::vector<EdgeUse> uses;
  if (!inRange)
  {
    uses.reserve(3 * faces.size());
    eachUse(
      [&](vtkIdType low, vtkIdType high, vtkIdType face, bool forward) {
        uses.push_back({ low, high, face, forward });
      });
    std::sort(uses.begin(), uses.end(), before);
    return uses;
  }
  for (vtkIdType v = 0; v < numPoints; ++v)
  {
    start[v + 1] += start[v];
  }
  uses.resize(start[numPoints]);
  {
    std::vector<vtkIdType> at(start.begin(), start.end() - 1);
    eachUse(
      [&](vtkIdType low, vtkIdType high, vtkIdType face, bool forward) {
        uses[at[low]++] = { low, high, face, forward };
      });
  }
  for (vtkIdType v = 0; v < numPoints; ++v)
  {
    std::sort(uses.begin() + start[v], uses.begin() + start[v + 1], before);
  }
  return uses;
}

// What the edges join: the corners (face, vertex) joined across shared edges form the fans
// around each vertex; the vertices joined by edges, the components; by boundary edges, the
// boundary loops.
struct Joins
{
  UnionFind Fans, Components, Boundary;
  std::vector<char> OnBoundary;
  explicit Joins(vtkIdType numFaces, vtkIdType numPoints)
    : Fans(3 * numFaces)
    , Components(numPoints)
    , Boundary(numPoints)
    , OnBoundary(numPoints, 0)
  {
  }
};

// Counts the edges and their defects (boundary, non-manifold, misoriented) into r, and joins
// what they join.
void ScanEdges(
  const std::vector<Face>& faces, const std::vector<EdgeUse>& uses, Result& r, Joins& joins)
{
  auto corner = [&faces](vtkIdType f, vtkIdType v)
  {
    const auto& t = faces[f];
    return 3 * f + (t[0] == v ? 0 : (t[1] == v ? 1 : 2));
  };
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i;
    int forward = 0;
    while (j < uses.size() && uses[j].Low == uses[i].Low && uses[j].High == uses[i].High)
    {
      forward += uses[j].Forward ? 1 : 0;
      ++j;
    }
    const vtkIdType count = static_cast<vtkIdType>(j - i);
    const vtkIdType a = uses[i].Low, b = uses[i].High;
    ++r.Edges;
    joins.Components.Union(a, b);
    if (count == 1)
    {
      if (r.BoundaryEdges++ == 0)
      {
        r.FirstBoundaryEdge = EdgeName(a, b);
      }
      joins.Boundary.Union(a, b);
      joins.OnBoundary[a] = joins.OnBoundary[b] = 1;
    }
    else if (count > 2)
    {
      if (r.NonManifoldEdges++ == 0)
      {
        r.FirstNonManifoldEdge = EdgeName(a, b) + " in " + std::to_string(count) + " faces";
      }
    }
    else if (forward != 1 && r.MisorientedEdges++ == 0)
    {
      r.FirstMisorientedEdge = EdgeName(a, b);
    }
    for (size_t k = i + 1; k < j; ++k)
    {
      joins.Fans.Union(corner(uses[i].Face, a), corner(uses[k].Face, a));
      joins.Fans.Union(corner(uses[i].Face, b), corner(uses[k].Face, b));
    }
    i = j;
  }
}

// Per vertex, the root of its first fan (-1 for a vertex in no face); counts into r the unused
// vertices and the non-manifold ones (where more than one fan meets).
std::vector<vtkIdType> CountFans(const std::vector<Face>& faces, Joins& joins, Result& r)
{
  const vtkIdType nf = static_cast<vtkIdType>(faces.size());
  std::vector<vtkIdType> firstFan(r.Points, -1);
  std::vector<vtkIdType> fanCount(r.Points, 0);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType v = faces[f][i];
      const vtkIdType root = joins.Fans.Find(3 * f + i);
      if (firstFan[v] == -1)
      {
        firstFan[v] = root;
        fanCount[v] = 1;
      }
      else if (firstFan[v] != root)
      {
        fanCount[v] = -1; // more than one fan: counted exactly below (rare)
      }
    }
  }
  for (vtkIdType v = 0; v < r.Points; ++v)
  {
    if (firstFan[v] == -1 && r.UnusedPoints++ == 0)
    {
      r.FirstUnusedPoint = "vertex " + std::to_string(v);
    }
  }
  if (std::none_of(fanCount.begin(), fanCount.end(), [](vtkIdType c) { return c < 0; }))
  {
    return firstFan;
  }
  std::vector<std::vector<vtkIdType>> roots(r.Points);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (fanCount[faces[f][i]] < 0)
      {
        roots[faces[f][i]].push_back(joins.Fans.Find(3 * f + i));
      }
    }
  }
  for (vtkIdType v = 0; v < r.Points; ++v)
  {
    if (fanCount[v] >= 0)
    {
      continue;
    }
    auto& rv = roots[v];
    std::sort(rv.begin(), rv.end());
    const auto n = std::unique(rv.begin(), rv.end()) - rv.begin();
    if (r.NonManifoldVertices++ == 0)
    {
      r.FirstNonManifoldVertex =
        "vertex " + std::to_string(v) + ", where " + std::to_string(n) + " fans of faces meet";
    }
  }
  return firstFan;
}

// Components, boundary loops, Euler characteristic and (on a manifold) genus, from
// chi = V - E + F = 2 C - 2 g - B.
void CountTopology(const std::vector<vtkIdType>& firstFan, Joins& joins, vtkIdType nf, Result& r)
{
  vtkIdType usedPoints = 0;
  for (vtkIdType v = 0; v < r.Points; ++v)
  {
    usedPoints += firstFan[v] != -1 ? 1 : 0;
    if (firstFan[v] != -1 && joins.Components.Find(v) == v)
    {
      ++r.Components;
    }
    if (joins.OnBoundary[v] && joins.Boundary.Find(v) == v)
    {
      ++r.BoundaryLoops;
    }
  }
  r.EulerCharacteristic = usedPoints - r.Edges + nf;
  if (r.NonManifoldEdges == 0 && r.NonManifoldVertices == 0 && nf > 0)
  {
    r.Genus = (2 * r.Components - r.EulerCharacteristic - r.BoundaryLoops) / 2;
  }
}

// Duplicate points: identical coordinates.
void CountDuplicatePoints(vtkPoints* points, Result& r)
{
  std::vector<vtkIdType> order(r.Points);
  std::iota(order.begin(), order.end(), vtkIdType(0));
  std::vector<std::array<double, 3>> xyz(r.Points);
  for (vtkIdType v = 0; v < r.Points; ++v)
  {
    points->GetPoint(v, xyz[v].data());
  }
  vtkSMPTools::Sort(order.begin(), order.end(),
    [&xyz](vtkIdType a, vtkIdType b) { return std::tie(xyz[a], a) < std::tie(xyz[b], b); });
  for (vtkIdType i = 1; i < r.Points; ++i)
  {
    if (xyz[order[i]] == xyz[order[i - 1]] && r.DuplicatePoints++ == 0)
    {
      r.FirstDuplicatePoint = "vertices " + std::to_string(std::min(order[i], order[i - 1])) +
                              " and " + std::to_string(std::max(order[i], order[i - 1]));
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshCheck::vtkMIMeshCheck()
  : RequireMorphable(1)
  , MeshName(nullptr)
{
}

vtkMIMeshCheck::~vtkMIMeshCheck()
{
  this->SetMeshName(nullptr);
}

//------------------------------------------------------------------------------
namespace
{
// What Analyze's result is of: the polys and the points' data array at their modification
// times, and whether the geometry was checked.
struct AnalysisStamp
{
  vtkCellArray* Polys = nullptr;
  vtkMTimeType PolysTime = 0, PointsTime = 0;
  vtkIdType NumberOfPoints = 0;
  bool Geometry = false;

  AnalysisStamp() = default;
  AnalysisStamp(vtkPolyData* mesh, bool geometry)
    : Polys(mesh->GetPolys())
    , PolysTime(mesh->GetPolys()->GetMTime())
    , PointsTime(std::max(mesh->GetPoints()->GetMTime(), mesh->GetPoints()->GetData()->GetMTime()))
    , NumberOfPoints(mesh->GetNumberOfPoints())
    , Geometry(geometry)
  {
  }
  bool operator==(const AnalysisStamp& o) const
  {
    return std::tie(this->Polys, this->PolysTime, this->PointsTime, this->NumberOfPoints,
             this->Geometry) ==
           std::tie(o.Polys, o.PolysTime, o.PointsTime, o.NumberOfPoints, o.Geometry);
  }
};

// Analyze's result for one mesh, and what it was of.
class AnalysisRecord : public vtkObject
{
public:
  static AnalysisRecord* New();
  vtkTypeMacro(AnalysisRecord, vtkObject);
  vtkMIMeshCheck::Result R;
  AnalysisStamp Of;

protected:
  AnalysisRecord() = default;
  ~AnalysisRecord() override = default;
};
vtkStandardNewMacro(AnalysisRecord);

// Serializes the records' lookups and stores (two branches may share one input's arrays).
std::mutex RecordsMutex;
} // namespace

vtkInformationKeyMacro(vtkMIMeshCheck, ANALYSIS, ObjectBase);

std::string vtkMIMeshCheck::CheckPointIds(vtkPolyData* mesh, const std::string& what)
{
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  vtkIdType n;
  const vtkIdType* ids;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, ids);
    for (vtkIdType j = 0; j < n; ++j)
    {
      if (ids[j] < 0 || ids[j] >= numPoints)
      {
        return "cell " + std::to_string(it->GetCurrentCellId()) + " of " + what + " uses point " +
               std::to_string(ids[j]) + ", but there are " + std::to_string(numPoints) + " points";
      }
    }
  }
  return std::string();
}

std::string vtkMIMeshCheck::CheckInputPointIds(
  vtkAlgorithm* algorithm, vtkInformationVector** inputVector)
{
  const int ports = algorithm->GetNumberOfInputPorts();
  for (int port = 0; port < ports; ++port)
  {
    const bool repeatable =
      algorithm->GetInputPortInformation(port)->Get(vtkAlgorithm::INPUT_IS_REPEATABLE()) != 0;
    const int connections = inputVector[port]->GetNumberOfInformationObjects();
    for (int c = 0; c < connections; ++c)
    {
      vtkPolyData* mesh = vtkPolyData::GetData(inputVector[port], c);
      if (!mesh)
      {
        continue;
      }
      const std::string onPort = ports > 1 ? " on port " + std::to_string(port) : std::string();
      const std::string what = repeatable  ? "input " + std::to_string(c) + onPort
                               : ports > 1 ? "the mesh" + onPort
                                           : std::string("the input");
      std::string error = CheckPointIds(mesh, what);
      if (!error.empty())
      {
        return error;
      }
    }
  }
  return std::string();
}

vtkMIMeshCheck::Result vtkMIMeshCheck::Analyze(vtkPolyData* mesh, bool checkGeometry)
{
  vtkPoints* points = mesh->GetPoints();
  // The array's information is made on first use: it is asked for under the lock too.
  vtkDataArray* data = points && mesh->GetPolys() ? points->GetData() : nullptr;
  if (!data)
  {
    return Compute(mesh, checkGeometry);
  }
  const AnalysisStamp stamp(mesh, checkGeometry);
  {
    const std::lock_guard<std::mutex> lock(RecordsMutex);
    auto* kept = AnalysisRecord::SafeDownCast(data->GetInformation()->Get(ANALYSIS()));
    if (kept && kept->Of == stamp)
    {
      return kept->R;
    }
  }
  vtkNew<AnalysisRecord> record;
  record->R = Compute(mesh, checkGeometry);
  record->Of = stamp;
  const std::lock_guard<std::mutex> lock(RecordsMutex);
  data->GetInformation()->Set(ANALYSIS(), record);
  return record->R;
}

vtkMIMeshCheck::Result vtkMIMeshCheck::Compute(vtkPolyData* mesh, bool checkGeometry)
{
  Result r;
  r.Points = mesh->GetNumberOfPoints();
  const std::vector<Face> faces = Triangles(mesh->GetPolys(), r);
  r.Faces = static_cast<vtkIdType>(faces.size());
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType f = 0; f < r.Faces; ++f)
  {
    if (IsDegenerate(faces[f], checkGeometry ? points : nullptr) && r.DegenerateFaces++ == 0)
    {
      r.FirstDegenerateFace = "face " + std::to_string(f);
    }
  }
  Joins joins(r.Faces, r.Points);
  ScanEdges(faces, SortedEdgeUses(faces, r.Points), r, joins);
  const std::vector<vtkIdType> firstFan = CountFans(faces, joins, r);
  CountTopology(firstFan, joins, r.Faces, r);
  if (checkGeometry && points && r.Points > 1)
  {
    CountDuplicatePoints(points, r);
  }
  return r;
}

//------------------------------------------------------------------------------
bool vtkMIMeshCheck::Result::IsMorphable() const
{
  return this->Defects().empty();
}

std::string vtkMIMeshCheck::Result::Defects() const
{
  std::vector<std::string> d;
  if (this->Faces == 0)
  {
    d.push_back("no triangles, the method needs a triangle mesh");
  }
  if (this->NonManifoldEdges > 0)
  {
    d.push_back(Plural(this->NonManifoldEdges, "non-manifold edge", "non-manifold edges") +
                " (first: " + this->FirstNonManifoldEdge +
                "), the method needs a manifold surface");
  }
  if (this->NonManifoldVertices > 0)
  {
    d.push_back(Plural(this->NonManifoldVertices, "non-manifold vertex", "non-manifold vertices") +
                " (first: " + this->FirstNonManifoldVertex +
                "), the method needs a manifold surface");
  }
  if (this->BoundaryEdges > 0)
  {
    d.push_back(Plural(this->BoundaryEdges, "boundary edge", "boundary edges") + " in " +
                Plural(this->BoundaryLoops, "loop", "loops") +
                " (first: " + this->FirstBoundaryEdge + "), the method needs a closed surface");
  }
  if (this->Components > 1)
  {
    d.push_back(Plural(this->Components, "connected component", "connected components") +
                ", the method needs one connected surface");
  }
  if (this->Genus > 0)
  {
    d.push_back("genus " + std::to_string(this->Genus) + ", the method needs genus 0");
  }
  if (this->MisorientedEdges > 0)
  {
    d.push_back(Plural(this->MisorientedEdges, "edge whose", "edges whose") +
                " two faces are oriented inconsistently (first: " + this->FirstMisorientedEdge +
                "), the method needs a consistently oriented surface");
  }
  if (this->DegenerateFaces > 0)
  {
    d.push_back(Plural(this->DegenerateFaces, "degenerate face", "degenerate faces") +
                " (first: " + this->FirstDegenerateFace +
                ", zero area), the method needs non-degenerate triangles");
  }
  std::string out;
  for (const auto& s : d)
  {
    out += (out.empty() ? "" : "; ") + s;
  }
  return out;
}

std::string vtkMIMeshCheck::Result::Warnings() const
{
  std::vector<std::string> w;
  if (this->NonTriangles > 0)
  {
    w.push_back(Plural(this->NonTriangles, "face was not a triangle", "faces were not triangles") +
                " and got triangulated");
  }
  if (this->DuplicatePoints > 0)
  {
    w.push_back(Plural(this->DuplicatePoints, "duplicate vertex", "duplicate vertices") +
                " (first: " + this->FirstDuplicatePoint + " at the same position)");
  }
  if (this->UnusedPoints > 0)
  {
    w.push_back(Plural(this->UnusedPoints, "vertex", "vertices") +
                " in no face (first: " + this->FirstUnusedPoint + ")");
  }
  std::string out;
  for (const auto& s : w)
  {
    out += (out.empty() ? "" : "; ") + s;
  }
  return out;
}

std::string vtkMIMeshCheck::Result::Summary() const
{
  std::ostringstream s;
  s << Plural(this->Points, "vertex", "vertices") << ", "
    << Plural(this->Faces, "triangle", "triangles") << ", "
    << (this->BoundaryEdges == 0 ? "closed" : "open") << ", "
    << (this->NonManifoldEdges + this->NonManifoldVertices == 0 ? "manifold" : "non-manifold")
    << ", " << Plural(this->Components, "component", "components");
  if (this->Genus >= 0)
  {
    s << ", genus " << this->Genus;
  }
  return s.str();
}

//------------------------------------------------------------------------------
int vtkMIMeshCheck::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input)
  {
    vtkErrorMacro("No input mesh.");
    return 0;
  }
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    vtkErrorMacro(<< badIds);
    return 0;
  }

  std::string name = this->MeshName ? this->MeshName : "";
  if (name.empty())
  {
    auto* source = vtkStringArray::SafeDownCast(
      input->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::SourceFile()));
    name = source && source->GetNumberOfValues() > 0 ? BaseName(source->GetValue(0)) : "mesh";
  }

  // Non-triangles (polygons, strips) are triangulated; verts and lines are dropped.
  vtkIdType nonTriangles = 0;
  {
    auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
    vtkIdType npts;
    const vtkIdType* pts;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      it->GetCurrentCell(npts, pts);
      nonTriangles += npts != 3 ? 1 : 0;
    }
  }
  nonTriangles += input->GetNumberOfStrips();
  if (nonTriangles > 0 || input->GetNumberOfVerts() > 0 || input->GetNumberOfLines() > 0)
  {
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(input);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    output->ShallowCopy(triangulate->GetOutput());
  }
  else
  {
    output->ShallowCopy(input);
  }

  this->LastResult = Analyze(output, true);
  this->LastResult.NonTriangles = nonTriangles;
  const std::string defects = this->LastResult.Defects();
  const std::string warnings = this->LastResult.Warnings();
  if (defects.empty())
  {
    this->LastReport = name + ": ok: " + this->LastResult.Summary();
    if (!warnings.empty())
    {
      this->LastReport += "; warning: " + warnings;
    }
  }
  else
  {
    this->LastReport = name + ": " + defects;
  }
  if (!warnings.empty())
  {
    vtkWarningMacro(<< name << ": " << warnings);
  }
  if (!defects.empty() && this->RequireMorphable)
  {
    vtkErrorMacro(<< this->LastReport);
    output->Initialize();
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMIMeshCheck::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RequireMorphable: " << this->RequireMorphable << "\n";
  os << indent << "MeshName: " << (this->MeshName ? this->MeshName : "(none)") << "\n";
  os << indent << "Report: " << this->LastReport << "\n";
}
