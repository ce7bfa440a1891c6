#include "vtkMIMeshProposeBaseMesh.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMIMeshVectorMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <set>
#include <vector>

vtkStandardNewMacro(vtkMIMeshProposeBaseMesh);

namespace
{
using Vec = vtkMIMeshVectorMath::Vec3;
using vtkMIMeshVectorMath::Cross;
using vtkMIMeshVectorMath::Dot;
using vtkMIMeshVectorMath::Sub;

// Symmetric 4x4 quadric, upper triangle (Garland-Heckbert).
struct Quadric
{
  double Q[10] = { 0 };
  void AddPlane(const Vec& n, double d, double w)
  {
    const double p[4] = { n[0], n[1], n[2], d };
    int k = 0;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i; j < 4; ++j)
      {
        this->Q[k++] += w * p[i] * p[j];
      }
    }
  }
  void Add(const Quadric& o)
  {
    for (int i = 0; i < 10; ++i)
    {
      this->Q[i] += o.Q[i];
    }
  }
  double Error(const Vec& x) const
  {
    const double p[4] = { x[0], x[1], x[2], 1.0 };
    double e = 0.0;
    int k = 0;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i; j < 4; ++j)
      {
        e += (i == j ? 1.0 : 2.0) * this->Q[k++] * p[i] * p[j];
      }
    }
    return e;
  }
};

class Simplifier
{
public:
  std::vector<Vec> P;
  std::vector<std::array<vtkIdType, 3>> T;
  std::vector<char> FaceAlive, VertexAlive, Kept;
  std::vector<std::set<vtkIdType>> VF;
  std::vector<Quadric> Q;
  std::vector<unsigned> Stamp;

  std::set<vtkIdType> Neighbours(vtkIdType v) const
  {
    std::set<vtkIdType> n;
    for (vtkIdType f : this->VF[v])
    {
      for (vtkIdType w : this->T[f])
      {
        if (w != v)
        {
          n.insert(w);
        }
      }
    }
    return n;
  }

  // Can u collapse into v (u disappears)?
  bool Allowed(vtkIdType u, vtkIdType v, bool allowFolds = false) const
  {
    const auto nu = this->Neighbours(u), nv = this->Neighbours(v);
    if (!nu.count(v))
    {
      return false;
    }
    int common = 0;
    for (vtkIdType w : nu)
    {
      common += nv.count(w) ? 1 : 0;
    }
    if (common != 2 || nu.size() + nv.size() - 2 - 2 < 3 + 0)
    {
      return false; // link condition; the merged vertex keeps at least 3 neighbours
    }
    for (vtkIdType w : nu)
    {
      if (nv.count(w) && this->Neighbours(w).size() <= 3)
      {
        return false; // a common neighbour would drop below 3 neighbours
      }
    }
    for (vtkIdType f : this->VF[u])
    {
      const auto& t = this->T[f];
      if (allowFolds || t[0] == v || t[1] == v || t[2] == v)
      {
        continue; // dies, or folds are allowed
      }
      Vec a = this->P[t[0]], b = this->P[t[1]], c = this->P[t[2]];
      const Vec before = Cross(Sub(b, a), Sub(c, a));
      (t[0] == u ? a : (t[1] == u ? b : c)) = this->P[v];
      const Vec after = Cross(Sub(b, a), Sub(c, a));
      if (Dot(before, after) <= 0.0 || Dot(after, after) <= 1e-24 * Dot(before, before))
      {
        return false;
      }
    }
    return true;
  }

  void Collapse(vtkIdType u, vtkIdType v)
  {
    const std::set<vtkIdType> faces = this->VF[u];
    for (vtkIdType f : faces)
    {
      auto& t = this->T[f];
      if (t[0] == v || t[1] == v || t[2] == v)
      {
        this->FaceAlive[f] = 0;
        for (vtkIdType w : t)
        {
          this->VF[w].erase(f);
        }
        continue;
      }
      for (auto& w : t)
      {
        w = w == u ? v : w;
      }
      this->VF[v].insert(f);
    }
    this->VF[u].clear();
    this->VertexAlive[u] = 0;
    this->Q[v].Add(this->Q[u]);
    ++this->Stamp[v];
    for (vtkIdType w : this->Neighbours(v))
    {
      ++this->Stamp[w];
    }
  }
};

// Dijkstra along the mesh's edges from `sources` (distance 0) over the distances already in
// `distance`: every vertex that gets nearer takes its new source's `nearest`.
void Grow(const Simplifier& s, const std::vector<vtkIdType>& sources, std::vector<double>& distance,
  std::vector<vtkIdType>& nearest)
{
  using Item = std::pair<double, vtkIdType>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> front;
  for (vtkIdType v : sources)
  {
    distance[v] = 0.0;
    nearest[v] = v;
    front.push({ 0.0, v });
  }
  while (!front.empty())
  {
    const auto [d, u] = front.top();
    front.pop();
    if (d > distance[u])
    {
      continue;
    }
    for (vtkIdType w : s.Neighbours(u))
    {
      const Vec e = Sub(s.P[w], s.P[u]);
      const double dw = d + std::sqrt(Dot(e, e));
      if (dw < distance[w])
      {
        distance[w] = dw;
        nearest[w] = nearest[u];
        front.push({ dw, w });
      }
    }
  }
}

std::vector<vtkIdType> FirstIds(const std::vector<std::vector<vtkIdType>>& landmarks)
{
  std::vector<vtkIdType> ids;
  for (const auto& landmark : landmarks)
  {
    ids.push_back(landmark[0]);
  }
  return ids;
}

// For every vertex, the landmark (its vertex on input 0) nearest along the mesh's edges:
// Dijkstra from all landmarks at once.
std::vector<vtkIdType> NearestLandmark(
  const Simplifier& s, const std::vector<std::vector<vtkIdType>>& landmarks)
{
  std::vector<double> distance(s.P.size(), std::numeric_limits<double>::infinity());
  std::vector<vtkIdType> nearest(s.P.size(), -1);
  Grow(s, FirstIds(landmarks), distance, nearest);
  return nearest;
}

// `count` more vertices of S^1, each in turn the one farthest along the edges from the
// landmarks and the vertices taken before it (farthest-point sampling; ties to the smaller
// id): evenly spread over the surface, whatever the landmarks left uncovered.
std::vector<vtkIdType> FarthestPoints(
  const Simplifier& s, const std::vector<std::vector<vtkIdType>>& landmarks, vtkIdType count)
{
  std::vector<double> distance(s.P.size(), std::numeric_limits<double>::infinity());
  std::vector<vtkIdType> nearest(s.P.size(), -1);
  Grow(s, FirstIds(landmarks), distance, nearest);
  std::vector<vtkIdType> added;
  for (vtkIdType i = 0; i < count; ++i)
  {
    vtkIdType far = -1;
    for (vtkIdType v = 0; v < static_cast<vtkIdType>(s.P.size()); ++v)
    {
      if (!s.VF[v].empty() && std::isfinite(distance[v]) && distance[v] > 0.0 &&
          (far < 0 || distance[v] > distance[far]))
      {
        far = v;
      }
    }
    if (far < 0)
    {
      break; // every vertex is taken
    }
    added.push_back(far);
    Grow(s, { far }, distance, nearest);
  }
  return added;
}

// The name an input goes by in messages and in the base file: its source file, or else one
// made up from its index.
std::string InputName(vtkPolyData* input, int k)
{
  auto* source = vtkStringArray::SafeDownCast(
    input->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::SourceFile()));
  return source && source->GetNumberOfValues() > 0 ? source->GetValue(0)
                                                   : "input" + std::to_string(k) + ".off";
}

// The landmarks as the filter holds them, and how messages name them.
struct LandmarkSet
{
  const std::vector<std::vector<vtkIdType>>& Ids; // [landmark][input]
  const std::vector<std::string>& Names;          // empty, or one per landmark
  std::string Source;                             // "FILE: " before every message, or ""

  vtkIdType Size() const { return static_cast<vtkIdType>(this->Ids.size()); }
  std::string Name(vtkIdType l) const
  {
    const bool named = l < static_cast<vtkIdType>(this->Names.size()) && !this->Names[l].empty();
    return "landmark " + std::to_string(l) + (named ? " (" + this->Names[l] + ")" : std::string());
  }
};

// At least two inputs, each with faces: "" or why not.
std::string GetInputs(vtkInformationVector* inputVector, std::vector<vtkPolyData*>& inputs)
{
  const int K = inputVector->GetNumberOfInformationObjects();
  if (K < 2)
  {
    return "a base mesh needs at least 2 inputs, got " + std::to_string(K);
  }
  inputs.assign(K, nullptr);
  for (int k = 0; k < K; ++k)
  {
    inputs[k] = vtkPolyData::GetData(inputVector, k);
    if (!inputs[k] || inputs[k]->GetNumberOfPolys() == 0)
    {
      return "input " + std::to_string(k) + " has no faces";
    }
  }
  return "";
}

// Every input but the first carries its preimages (a point of S^1 per vertex) in `arrayName`:
// "" or the first that does not.
std::string GetPreimages(const std::vector<vtkPolyData*>& inputs, const char* arrayName,
  std::vector<vtkDataArray*>& preimages)
{
  for (int k = 1; k < static_cast<int>(inputs.size()); ++k)
  {
    preimages[k] = inputs[k]->GetPointData()->GetArray(arrayName);
    if (!preimages[k] || preimages[k]->GetNumberOfComponents() != 3 ||
        preimages[k]->GetNumberOfTuples() != inputs[k]->GetNumberOfPoints())
    {
      return "input " + std::to_string(k) + " (" + InputName(inputs[k], k) +
             ") has no point-data array '" + arrayName + "' of 3 components (PreimageArrayName)";
    }
  }
  return "";
}

// The landmarks against the inputs, before anything is computed: at least a tetrahedron's, one
// id per input, in range, and no vertex two landmarks. "" or the first problem.
std::string CheckLandmarks(const LandmarkSet& landmarks, const std::vector<vtkPolyData*>& inputs)
{
  const vtkIdType nl = landmarks.Size();
  const int K = static_cast<int>(inputs.size());
  if (nl < 4)
  {
    return landmarks.Source + "a base mesh needs at least 4 landmarks (a tetrahedron), got " +
           std::to_string(nl);
  }
  if (!landmarks.Names.empty() && static_cast<vtkIdType>(landmarks.Names.size()) != nl)
  {
    return landmarks.Source + std::to_string(landmarks.Names.size()) + " landmark names for " +
           std::to_string(nl) + " landmarks";
  }
  for (int k = 0; k < K; ++k)
  {
    std::vector<vtkIdType> owner(inputs[k]->GetNumberOfPoints(), -1);
    for (vtkIdType l = 0; l < nl; ++l)
    {
      if (static_cast<int>(landmarks.Ids[l].size()) != K)
      {
        return landmarks.Source + landmarks.Name(l) + " has " +
               std::to_string(landmarks.Ids[l].size()) + " ids, but there are " +
               std::to_string(K) + " inputs";
      }
      const vtkIdType id = landmarks.Ids[l][k];
      if (id < 0 || id >= inputs[k]->GetNumberOfPoints())
      {
        return landmarks.Source + landmarks.Name(l) + ": id " + std::to_string(id) + " on input " +
               std::to_string(k) + " (" + InputName(inputs[k], k) + ") is out of range (" +
               std::to_string(inputs[k]->GetNumberOfPoints()) + " vertices)";
      }
      if (owner[id] >= 0)
      {
        return landmarks.Source + landmarks.Name(owner[id]) + " and " + landmarks.Name(l) +
               " are both vertex " + std::to_string(id) + " of input " + std::to_string(k) + " (" +
               InputName(inputs[k], k) + ")";
      }
      owner[id] = l;
    }
  }
  return "";
}

// S^1 (input 0) loaded into `s`, each vertex with the quadric of its faces' planes (weighted
// by area) and the landmarks kept: "" or why not.
std::string LoadSimplifier(
  vtkPolyData* first, const std::vector<std::vector<vtkIdType>>& landmarks, Simplifier& s)
{
  const vtkIdType n = first->GetNumberOfPoints();
  s.P.resize(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    first->GetPoint(v, s.P[v].data());
  }
  auto it = vtk::TakeSmartPointer(first->GetPolys()->NewIterator());
  vtkIdType npts;
  const vtkIdType* pts;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, pts);
    if (npts != 3)
    {
      return "input 0 is not triangulated";
    }
    s.T.push_back({ pts[0], pts[1], pts[2] });
  }
  s.FaceAlive.assign(s.T.size(), 1);
  s.VertexAlive.assign(n, 1);
  s.Kept.assign(n, 0);
  for (const auto& landmark : landmarks)
  {
    s.Kept[landmark[0]] = 1;
  }
  s.VF.assign(n, {});
  s.Q.assign(n, {});
  s.Stamp.assign(n, 0);
  for (vtkIdType f = 0; f < static_cast<vtkIdType>(s.T.size()); ++f)
  {
    const auto& t = s.T[f];
    const Vec nrm = Cross(Sub(s.P[t[1]], s.P[t[0]]), Sub(s.P[t[2]], s.P[t[0]]));
    const double len = std::sqrt(Dot(nrm, nrm));
    if (len > 0)
    {
      const Vec u = { nrm[0] / len, nrm[1] / len, nrm[2] / len };
      for (vtkIdType v : t)
      {
        s.Q[v].AddPlane(u, -Dot(u, s.P[t[0]]), 0.5 * len);
      }
    }
    for (vtkIdType v : t)
    {
      s.VF[v].insert(f);
    }
  }
  return "";
}

// A half-edge collapse of U into V and its quadric cost; the stamps tell whether U and V have
// changed since it was queued. Ties go to the smaller ids, so that the order is reproducible.
struct Candidate
{
  double Cost;
  vtkIdType U, V;
  unsigned SU, SV;
  bool operator>(const Candidate& o) const
  {
    return this->Cost != o.Cost ? this->Cost > o.Cost
                                : (this->U != o.U ? this->U > o.U : this->V > o.V);
  }
};

// Collapses the cheapest allowed half-edges of `s` until `target` vertices are left or no
// collapse is allowed; returns the number of vertices left.
//
// With landmarks every other vertex must go, in up to three stages. First a vertex only
// collapses into a neighbour nearest (along edges) to the same landmark, so that each
// landmark's region shrinks onto it and the base edges join landmarks whose regions touch
// (the dual of the geodesic Voronoi diagram, as a Delaunay triangulation of the landmarks).
// Whatever that leaves (a region that is not a disk) may then collapse across regions, and
// last, if each collapse left would turn a face by more than 90 degrees, with that test off
// (the partition uses only the connectivity; a folded base face is a poor picture, not an
// error).
// `progress` is told the fraction of the collapses done, every 1024 collapses.
vtkIdType Simplify(Simplifier& s, vtkIdType target,
  const std::vector<std::vector<vtkIdType>>& landmarkIds,
  const std::function<void(double)>& progress)
{
  const vtkIdType n = static_cast<vtkIdType>(s.P.size());
  const bool landmarks = !landmarkIds.empty();
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue;
  auto push = [&](vtkIdType u, vtkIdType v)
  {
    Quadric q = s.Q[u];
    q.Add(s.Q[v]);
    queue.push({ q.Error(s.P[v]), u, v, s.Stamp[u], s.Stamp[v] });
  };
  for (vtkIdType u = 0; u < n; ++u)
  {
    for (vtkIdType v : s.Neighbours(u))
    {
      push(u, v);
    }
  }
  vtkIdType alive = n;
  std::vector<vtkIdType> region;
  if (landmarks)
  {
    region = NearestLandmark(s, landmarkIds);
  }
  int stage = 0;
  while (alive > target && (!queue.empty() || (landmarks && stage < 2)))
  {
    if (queue.empty())
    {
      ++stage;
      for (vtkIdType u = 0; u < n; ++u)
      {
        for (vtkIdType v : s.VertexAlive[u] && !s.Kept[u] ? s.Neighbours(u) : std::set<vtkIdType>())
        {
          push(u, v);
        }
      }
      continue;
    }
    const Candidate c = queue.top();
    queue.pop();
    if (!s.VertexAlive[c.U] || !s.VertexAlive[c.V] || c.SU != s.Stamp[c.U] || c.SV != s.Stamp[c.V])
    {
      continue;
    }
    if (s.Kept[c.U] || (landmarks && stage == 0 && region[c.U] != region[c.V]) ||
        !s.Allowed(c.U, c.V, stage == 2))
    {
      continue;
    }
    s.Collapse(c.U, c.V);
    --alive;
    if ((n - alive) % 1024 == 0)
    {
      progress(double(n - alive) / double(std::max<vtkIdType>(1, n - target)));
    }
    for (vtkIdType w : s.Neighbours(c.V))
    {
      push(w, c.V);
      push(c.V, w);
      for (vtkIdType x : s.Neighbours(w))
      {
        if (x != c.V)
        {
          push(w, x);
        }
      }
    }
  }
  return alive;
}

// Why S^1 kept `alive` vertices, more than it should.
std::string SimplificationFailure(
  const Simplifier& s, vtkIdType alive, const LandmarkSet& landmarks, const std::string& firstName)
{
  if (landmarks.Size() == 0)
  {
    return "input 0 could not be simplified below " + std::to_string(alive) + " vertices";
  }
  vtkIdType first = 0;
  while (!s.VertexAlive[first] || s.Kept[first])
  {
    ++first;
  }
  return landmarks.Source + "input 0 (" + firstName + ") could not be simplified to its " +
         std::to_string(landmarks.Size()) +
         " landmarks: " + std::to_string(alive - landmarks.Size()) +
         " other vertices remain (the first: " + std::to_string(first) +
         "); every remaining collapse would break the surface";
}

// The base vertices (their ids on S^1) in landmark order, or else in S^1 id order; baseIndex
// maps an S^1 vertex to its base vertex, or -1.
std::vector<vtkIdType> BaseVertices(const Simplifier& s,
  const std::vector<std::vector<vtkIdType>>& landmarks, std::vector<vtkIdType>& baseIndex)
{
  const vtkIdType n = static_cast<vtkIdType>(s.P.size());
  std::vector<vtkIdType> kept;
  baseIndex.assign(n, -1);
  for (vtkIdType v = 0; v < n && landmarks.empty(); ++v)
  {
    if (s.VertexAlive[v] && !s.VF[v].empty())
    {
      kept.push_back(v);
    }
  }
  for (const auto& landmark : landmarks)
  {
    kept.push_back(landmark[0]);
  }
  for (size_t b = 0; b < kept.size(); ++b)
  {
    baseIndex[kept[b]] = static_cast<vtkIdType>(b);
  }
  return kept;
}

// The points of `mesh` rotated by `rotation` (degrees about x, then y, then z) and scaled
// into [-1, 1] per axis, where inputs of different poses and sizes can be compared.
std::vector<Vec> Normalised(vtkPolyData* mesh, const std::array<double, 3>& rotation)
{
  std::vector<Vec> out(mesh->GetNumberOfPoints());
  Vec lo = { 1e300, 1e300, 1e300 }, hi = { -1e300, -1e300, -1e300 };
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    Vec p;
    mesh->GetPoint(v, p.data());
    for (int axis = 0; axis < 3; ++axis)
    {
      const double a = rotation[axis] * M_PI / 180.0, c = std::cos(a), sn = std::sin(a);
      const int i = (axis + 1) % 3, j = (axis + 2) % 3;
      const double pi = p[i], pj = p[j];
      p[i] = c * pi - sn * pj;
      p[j] = sn * pi + c * pj;
    }
    out[v] = p;
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = std::min(lo[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }
  }
  for (auto& p : out)
  {
    for (int c = 0; c < 3; ++c)
    {
      p[c] = hi[c] > lo[c] ? 2.0 * (p[c] - lo[c]) / (hi[c] - lo[c]) - 1.0 : 0.0;
    }
  }
  return out;
}

// An input's vertex positions.
std::vector<Vec> Positions(vtkPolyData* mesh)
{
  std::vector<Vec> out(mesh->GetNumberOfPoints());
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(out.size()); ++v)
  {
    mesh->GetPoint(v, out[v].data());
  }
  return out;
}

// The preimages of an input's vertices (points of S^1, so S^1's own positions meet them).
std::vector<Vec> Preimages(vtkDataArray* preimages)
{
  std::vector<Vec> out(preimages->GetNumberOfTuples());
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(out.size()); ++v)
  {
    preimages->GetTuple(v, out[v].data());
  }
  return out;
}

// Component k of `corresponding` from base vertex `first` on: for each base vertex in turn,
// the vertex of `target` nearest to its reference position that no earlier base vertex took.
void MatchNearest(const std::vector<Vec>& reference, const std::vector<vtkIdType>& kept,
  vtkIdType first, const std::vector<Vec>& target, int k, vtkIdTypeArray* corresponding)
{
  std::vector<char> taken(target.size(), 0);
  for (vtkIdType b = 0; b < first; ++b)
  {
    taken[corresponding->GetTypedComponent(b, k)] = 1;
  }
  for (vtkIdType b = first; b < static_cast<vtkIdType>(kept.size()); ++b)
  {
    const Vec& p = reference[kept[b]];
    vtkIdType best = -1;
    double bestD = 1e300;
    for (vtkIdType v = 0; v < static_cast<vtkIdType>(target.size()); ++v)
    {
      const Vec d = Sub(target[v], p);
      const double dd = Dot(d, d);
      if (!taken[v] && dd < bestD)
      {
        bestD = dd;
        best = v;
      }
    }
    taken[best] = 1;
    corresponding->SetTypedComponent(b, k, best);
  }
}

// The base mesh: the vertices S^1 kept, in base order, and its faces left alive.
void BuildBaseMesh(const Simplifier& s, const std::vector<vtkIdType>& kept,
  const std::vector<vtkIdType>& baseIndex, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType v : kept)
  {
    points->InsertNextPoint(s.P[v].data());
  }
  vtkNew<vtkCellArray> polys;
  for (vtkIdType f = 0; f < static_cast<vtkIdType>(s.T.size()); ++f)
  {
    if (s.FaceAlive[f])
    {
      const auto& t = s.T[f];
      polys->InsertNextCell({ baseIndex[t[0]], baseIndex[t[1]], baseIndex[t[2]] });
    }
  }
  output->SetPoints(points);
  output->SetPolys(polys);
}

// The base vertices' names (the landmarks', or empty) and the inputs' file names.
void AddNames(const std::vector<std::string>& landmarkNames, vtkIdType nb,
  const std::vector<vtkPolyData*>& inputs, vtkPolyData* output)
{
  vtkNew<vtkStringArray> names;
  names->SetName(vtkMIMeshArrayNames::VertexName());
  names->SetNumberOfValues(nb);
  for (vtkIdType b = 0; b < std::min(nb, static_cast<vtkIdType>(landmarkNames.size())); ++b)
  {
    names->SetValue(b, landmarkNames[b]);
  }
  vtkNew<vtkStringArray> files;
  files->SetName(vtkMIMeshArrayNames::InputFiles());
  for (int k = 0; k < static_cast<int>(inputs.size()); ++k)
  {
    files->InsertNextValue(InputName(inputs[k], k));
  }
  output->GetPointData()->AddArray(names);
  output->GetFieldData()->AddArray(files);
}
} // namespace

vtkMIMeshProposeBaseMesh::vtkMIMeshProposeBaseMesh()
  : TargetVertices(40)
  , LandmarksOnly(true)
  , LandmarkSource(nullptr)
  , PreimageArrayName(nullptr)
  , ImageArrayName(nullptr)
{
  this->SetNumberOfInputPorts(1);
}

vtkMIMeshProposeBaseMesh::~vtkMIMeshProposeBaseMesh()
{
  this->SetLandmarkSource(nullptr);
  this->SetPreimageArrayName(nullptr);
  this->SetImageArrayName(nullptr);
}

int vtkMIMeshProposeBaseMesh::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

void vtkMIMeshProposeBaseMesh::SetLandmarks(vtkIdTypeArray* ids, vtkStringArray* names)
{
  this->Landmarks.clear();
  this->LandmarkNames.clear();
  if (ids)
  {
    const int K = ids->GetNumberOfComponents();
    for (vtkIdType l = 0; l < ids->GetNumberOfTuples(); ++l)
    {
      std::vector<vtkIdType> tuple(K);
      for (int k = 0; k < K; ++k)
      {
        tuple[k] = ids->GetTypedComponent(l, k);
      }
      this->Landmarks.push_back(tuple);
    }
    for (vtkIdType l = 0; names && l < names->GetNumberOfValues(); ++l)
    {
      this->LandmarkNames.push_back(names->GetValue(l));
    }
  }
  this->Modified();
}

vtkIdType vtkMIMeshProposeBaseMesh::GetNumberOfLandmarks() const
{
  return static_cast<vtkIdType>(this->Landmarks.size());
}

void vtkMIMeshProposeBaseMesh::SetRotation(int k, double x, double y, double z)
{
  if (k < 0)
  {
    return;
  }
  if (static_cast<int>(this->Rotations.size()) <= k)
  {
    this->Rotations.resize(k + 1, { 0.0, 0.0, 0.0 });
  }
  this->Rotations[k] = { x, y, z };
  this->Modified();
}

int vtkMIMeshProposeBaseMesh::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  auto fail = [&](const std::string& m)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, m); };
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return fail(badIds);
  }

  // Everything is checked before anything is computed.
  std::vector<vtkPolyData*> inputs;
  std::string error = GetInputs(inputVector[0], inputs);
  if (!error.empty())
  {
    return fail(error);
  }
  const int K = static_cast<int>(inputs.size());
  const bool byPreimage = this->PreimageArrayName && *this->PreimageArrayName;
  vtkDataArray* images = nullptr;
  if (this->ImageArrayName && *this->ImageArrayName)
  {
    images = inputs[0]->GetPointData()->GetArray(this->ImageArrayName);
    if (!images || images->GetNumberOfComponents() != 3 * K ||
        images->GetNumberOfTuples() != inputs[0]->GetNumberOfPoints())
    {
      return fail("input 0 (" + InputName(inputs[0], 0) + ") has no point-data array '" +
                  this->ImageArrayName + "' of " + std::to_string(3 * K) +
                  " components (ImageArrayName)");
    }
  }
  std::vector<vtkDataArray*> preimages(K, nullptr);
  if (byPreimage && !(error = GetPreimages(inputs, this->PreimageArrayName, preimages)).empty())
  {
    return fail(error);
  }
  const LandmarkSet landmarks{ this->Landmarks, this->LandmarkNames,
    this->LandmarkSource ? std::string(this->LandmarkSource) + ": " : "" };
  const bool byLandmarks = landmarks.Size() > 0;
  if (byLandmarks && !(error = CheckLandmarks(landmarks, inputs)).empty())
  {
    return fail(error);
  }

  // 1. Simplify S^1 by half-edge collapses.
  Simplifier s;
  if (!(error = LoadSimplifier(inputs[0], this->Landmarks, s)).empty())
  {
    return fail(error);
  }
  // Without LandmarksOnly, the vertices added to the landmarks are spread evenly over S^1 and
  // then kept as landmarks are: the base mesh is the dual of their geodesic Voronoi regions.
  std::vector<std::vector<vtkIdType>> kept1 = this->Landmarks;
  if (byLandmarks && !this->LandmarksOnly)
  {
    for (vtkIdType v : FarthestPoints(s, this->Landmarks, this->TargetVertices - landmarks.Size()))
    {
      kept1.push_back({ v });
      s.Kept[v] = 1;
    }
  }
  const LandmarkSet all{ kept1, this->LandmarkNames, landmarks.Source };
  const vtkIdType target = byLandmarks ? all.Size() : this->TargetVertices;
  this->UpdateProgress(0.0);
  const vtkIdType alive =
    Simplify(s, target, kept1, [this](double done) { this->UpdateProgress(std::min(0.99, done)); });
  if (alive > target)
  {
    return fail(SimplificationFailure(s, alive, all, InputName(inputs[0], 0)));
  }
  std::vector<vtkIdType> baseIndex;
  const std::vector<vtkIdType> kept = BaseVertices(s, kept1, baseIndex);
  const vtkIdType nb = static_cast<vtkIdType>(kept.size());

  // 2. Correspondence: the landmarks' own ids; every other base vertex takes, on each other
  // input, the vertex nearest to it: nearest its image there, or whose preimage is nearest
  // its point of S^1, or nearest in normalised space.
  vtkNew<vtkIdTypeArray> corresponding;
  corresponding->SetName(vtkMIMeshArrayNames::CorrespondingVertex());
  corresponding->SetNumberOfComponents(K);
  corresponding->SetNumberOfTuples(nb);
  for (vtkIdType b = 0; b < nb; ++b)
  {
    corresponding->SetTypedComponent(b, 0, kept[b]);
    for (int k = 1; k < K && b < landmarks.Size(); ++k)
    {
      corresponding->SetTypedComponent(b, k, this->Landmarks[b][k]);
    }
  }
  auto rotation = [this](int k)
  {
    return k < static_cast<int>(this->Rotations.size()) ? this->Rotations[k]
                                                        : std::array<double, 3>{ 0, 0, 0 };
  };
  if (nb > landmarks.Size())
  {
    // What a base vertex's place on S^1 is compared with on input k: its image there
    // (ImageArrayName; against that input's positions), or, for every input alike, S^1's
    // position (against the preimages) or S^1's normalised position.
    const std::vector<Vec> first =
      images ? std::vector<Vec>() : (byPreimage ? s.P : Normalised(inputs[0], rotation(0)));
    for (int k = 1; k < K; ++k)
    {
      std::vector<Vec> image;
      if (images)
      {
        image.resize(s.P.size());
        for (vtkIdType v = 0; v < static_cast<vtkIdType>(s.P.size()); ++v)
        {
          for (int j = 0; j < 3; ++j)
          {
            image[v][j] = images->GetComponent(v, 3 * k + j);
          }
        }
      }
      MatchNearest(images ? image : first, kept, landmarks.Size(),
        images ? Positions(inputs[k])
               : (byPreimage ? Preimages(preimages[k]) : Normalised(inputs[k], rotation(k))),
        k, corresponding);
    }
  }

  BuildBaseMesh(s, kept, baseIndex, output);
  output->GetPointData()->AddArray(corresponding);
  AddNames(this->LandmarkNames, nb, inputs, output);
  this->UpdateProgress(1.0);
  return 1;
}
