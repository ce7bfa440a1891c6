#include "vtkMIMeshUntangleBaseMesh.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshPatchPartition.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <set>
#include <utility>

vtkStandardNewMacro(vtkMIMeshUntangleBaseMesh);

namespace
{
using Triangle = std::array<vtkIdType, 3>;
using VertexPair = std::pair<vtkIdType, vtkIdType>; // smaller first

VertexPair Pair(vtkIdType a, vtkIdType b)
{
  return { std::min(a, b), std::max(a, b) };
}

std::string PairName(const VertexPair& p)
{
  return std::to_string(p.first) + "-" + std::to_string(p.second);
}

std::string Ratio(double r)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.4f", r);
  return text;
}

// One curve that detours: on input K, base edge Edge is Ratio times its curve traced alone.
struct Detour
{
  int K;
  VertexPair Edge;
  double Ratio;
};

// How a connectivity partitions every input.
struct Score
{
  bool Valid = false;
  std::string Error;
  std::vector<Detour> Detours; // worst first
  double Excess = 0.0;         // sum over the detours of ratio - (1 + tolerance)
  bool Better(const Score& o) const
  {
    return this->Valid &&
           (this->Detours.size() < o.Detours.size() ||
             (this->Detours.size() == o.Detours.size() && this->Excess < o.Excess - 1e-9));
  }
};

// Flips edge (a, b) of `tris`: (a, b, c) and (b, a, d) become (a, d, c) and (d, b, c).
// Returns the new edge (c, d), or (-1, -1) when the flip is not allowed (a missing or
// boundary edge, an edge made twice, a vertex left with fewer than three neighbours).
VertexPair Flip(std::vector<Triangle>& tris, VertexPair edge)
{
  const VertexPair refused{ -1, -1 };
  int t1 = -1, t2 = -1, i1 = 0, i2 = 0;
  std::map<vtkIdType, int> degree;
  std::set<VertexPair> edges;
  for (int t = 0; t < static_cast<int>(tris.size()); ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType u = tris[t][i], w = tris[t][(i + 1) % 3];
      edges.insert(Pair(u, w));
      if (u == edge.first && w == edge.second)
      {
        t1 = t;
        i1 = i;
      }
      if (u == edge.second && w == edge.first)
      {
        t2 = t;
        i2 = i;
      }
    }
  }
  if (t1 < 0 || t2 < 0)
  {
    return refused;
  }
  for (const VertexPair& e : edges)
  {
    degree[e.first]++;
    degree[e.second]++;
  }
  const vtkIdType a = tris[t1][i1], b = tris[t1][(i1 + 1) % 3], c = tris[t1][(i1 + 2) % 3];
  const vtkIdType d = tris[t2][(i2 + 2) % 3];
  if (c == d || edges.count(Pair(c, d)) || degree[a] <= 3 || degree[b] <= 3)
  {
    return refused;
  }
  tris[t1] = { a, d, c };
  tris[t2] = { d, b, c };
  return Pair(c, d);
}

// The base mesh with the connectivity `tris` instead of its own (its points and arrays kept).
vtkSmartPointer<vtkPolyData> WithTriangles(vtkPolyData* base, const std::vector<Triangle>& tris)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(base);
  vtkNew<vtkCellArray> polys;
  for (const Triangle& tri : tris)
  {
    polys->InsertNextCell({ tri[0], tri[1], tri[2] });
  }
  mesh->SetPolys(polys);
  return mesh;
}

// Scores connectivities of one base mesh by partitioning every input with them. Each edge's
// curve traced alone on each input, and which of those cross, touch or overlap, depend on
// nothing else in the connectivity, so both are kept as found, for every later candidate.
class Scorer
{
public:
  Scorer(
    vtkPolyData* base, const std::vector<vtkSmartPointer<vtkPolyData>>& inputs, double tolerance)
    : Base(base)
    , Inputs(inputs)
    , Tolerance(tolerance)
    , Conflicts(inputs.size())
  {
  }

  // The score of connectivity `t`; with a `bound`, it stops (invalid) as soon as it cannot be
  // better than that, measuring input `first` first.
  Score Evaluate(const std::vector<Triangle>& t, const Score* bound, int first)
  {
    const int K = static_cast<int>(this->Inputs.size());
    Score s;
    vtkSmartPointer<vtkPolyData> candidate = WithTriangles(this->Base, t);
    vtkNew<vtkMIMeshBaseTopology> topology;
    if (!topology->Build(candidate))
    {
      s.Error = topology->GetLastError();
      return s;
    }
    for (int i = 0; i < K; ++i)
    {
      const int k = (first + i) % K;
      const auto [error, lengths] = this->Partition(candidate, k, true, topology);
      if (!error.empty() || lengths.size() != static_cast<size_t>(topology->GetNumberOfEdges()))
      {
        s.Error = error;
        return s;
      }
      this->TraceAlone(candidate, k, topology);
      for (vtkIdType e = 0; e < topology->GetNumberOfEdges(); ++e)
      {
        const double reference = this->Alone[{ k, topology->Edge(e) }];
        const double ratio = reference > 0.0 ? lengths[e] / reference : 1.0;
        if (ratio > 1.0 + this->Tolerance)
        {
          s.Detours.push_back({ k, topology->Edge(e), ratio });
          s.Excess += ratio - 1.0 - this->Tolerance;
        }
      }
      if (bound && i + 1 < K &&
          (s.Detours.size() > bound->Detours.size() ||
            (s.Detours.size() == bound->Detours.size() && s.Excess >= bound->Excess - 1e-9)))
      {
        s.Error = "not better";
        return s;
      }
    }
    std::sort(s.Detours.begin(), s.Detours.end(),
      [](const Detour& a, const Detour& b) { return a.Ratio > b.Ratio; });
    s.Valid = true;
    return s;
  }

  // The pairs of edges whose curves traced alone on input k cross, touch or overlap (both
  // orders).
  const std::set<std::pair<VertexPair, VertexPair>>& GetConflicts(int k) const
  {
    return this->Conflicts[k];
  }
  int GetNumberOfPartitions() const { return this->Partitions; }

private:
  // Input k partitioned by `candidate`: the partition's message ("" when it succeeded) and its
  // curves' lengths. Without `construct`, the curves are traced alone, each as if no other
  // existed, and their conflicts are recorded.
  std::pair<std::string, std::vector<double>> Partition(
    vtkPolyData* candidate, int k, bool construct, vtkMIMeshBaseTopology* topology)
  {
    vtkNew<vtkMIMeshPatchPartition> p;
    p->SetInputData(0, this->Inputs[k]);
    p->SetInputData(1, candidate);
    p->SetInputIndex(k);
    p->SetConstructValidity(construct);
    // Its messages become this filter's one message (or are expected: the curves traced
    // alone cross), so they are not printed.
    vtkMIMeshRefusal::Quiet(p);
    p->GetExecutive()->Update();
    ++this->Partitions;
    std::vector<double> lengths;
    for (vtkIdType e = 0; e < p->GetNumberOfCurves(); ++e)
    {
      lengths.push_back(p->GetCurveLength(e));
    }
    if (!construct)
    {
      for (const auto& [e1, e2] : p->GetConflicts())
      {
        const VertexPair a = topology->Edge(e1), b = topology->Edge(e2);
        this->Conflicts[k].insert({ a, b });
        this->Conflicts[k].insert({ b, a });
      }
    }
    return std::make_pair(p->GetLastError(), lengths);
  }

  // The curves of the candidate's edges traced alone on input k, unless all are known.
  void TraceAlone(vtkPolyData* candidate, int k, vtkMIMeshBaseTopology* topology)
  {
    bool known = true;
    for (vtkIdType e = 0; e < topology->GetNumberOfEdges() && known; ++e)
    {
      known = this->Alone.count({ k, topology->Edge(e) }) > 0;
    }
    if (!known)
    {
      const auto free = this->Partition(candidate, k, false, topology);
      for (vtkIdType e = 0; e < static_cast<vtkIdType>(free.second.size()); ++e)
      {
        this->Alone[{ k, topology->Edge(e) }] = free.second[e];
      }
    }
  }

  vtkPolyData* Base;
  const std::vector<vtkSmartPointer<vtkPolyData>>& Inputs;
  double Tolerance;
  std::map<std::pair<int, VertexPair>, double> Alone; // (input, edge) -> length traced alone
  std::vector<std::set<std::pair<VertexPair, VertexPair>>> Conflicts;
  int Partitions = 0;
};

// The search for flips that remove detours: the connectivity so far, its score, and what
// keeps it from trying the same thing twice.
struct FlipSearch
{
  std::vector<Triangle> Tris;
  Score Current;
  std::set<VertexPair> Fixed;                   // edges with mid-points: never flipped
  std::set<std::vector<Triangle>> Seen;         // every connectivity scored
  std::map<VertexPair, size_t> StuckAt;         // detour -> flips made when it got stuck
  std::vector<std::set<vtkIdType>> FlipCorners; // the corners of each flip's two triangles

  // A detour none of whose flips helped is tried again only once a later flip has changed a
  // triangle at one of its corners.
  bool IsStuck(const Detour& d) const
  {
    const auto stuck = this->StuckAt.find(d.Edge);
    if (stuck == this->StuckAt.end())
    {
      return false;
    }
    for (size_t f = stuck->second; f < this->FlipCorners.size(); ++f)
    {
      if (this->FlipCorners[f].count(d.Edge.first) || this->FlipCorners[f].count(d.Edge.second))
      {
        return false;
      }
    }
    return true;
  }

  // The edges whose flip might remove detour d, most promising first: its own, those whose
  // curves traced alone conflict with its curve, and last the other edges of its two
  // triangles.
  std::vector<VertexPair> Candidates(const Detour& d, const Scorer& scorer) const
  {
    std::vector<VertexPair> candidates{ d.Edge };
    for (const auto& [a, b] : scorer.GetConflicts(d.K))
    {
      if (a == d.Edge)
      {
        candidates.push_back(b);
      }
    }
    for (const Triangle& t : this->Tris)
    {
      if (std::count(t.begin(), t.end(), d.Edge.first) &&
          std::count(t.begin(), t.end(), d.Edge.second))
      {
        for (int i = 0; i < 3; ++i)
        {
          const VertexPair side = Pair(t[i], t[(i + 1) % 3]);
          if (side != d.Edge &&
              std::find(candidates.begin(), candidates.end(), side) == candidates.end())
          {
            candidates.push_back(side);
          }
        }
      }
    }
    return candidates;
  }

  // Makes the first flip that scores better than the current connectivity, trying the
  // detours worst first; appends its description to `flips`. False when no flip helps.
  bool FlipOnce(
    Scorer& scorer, const std::vector<std::string>& names, std::vector<std::string>& flips)
  {
    for (const Detour& d : this->Current.Detours)
    {
      if (this->IsStuck(d))
      {
        continue;
      }
      for (const VertexPair& edge : this->Candidates(d, scorer))
      {
        if (this->Fixed.count(edge))
        {
          continue;
        }
        std::vector<Triangle> next = this->Tris;
        const VertexPair made = Flip(next, edge);
        if (made.first < 0 || !this->Seen.insert(next).second)
        {
          continue;
        }
        const Score s = scorer.Evaluate(next, &this->Current, d.K);
        if (!s.Better(this->Current))
        {
          continue;
        }
        flips.push_back("base edge " + PairName(edge) + " flipped to " + PairName(made) + ": on " +
                        names[d.K] + " the curve of " + PairName(d.Edge) + " was " +
                        Ratio(d.Ratio) + " times its length traced alone; curves detouring " +
                        std::to_string(this->Current.Detours.size()) + " -> " +
                        std::to_string(s.Detours.size()));
        this->FlipCorners.push_back({ edge.first, edge.second, made.first, made.second });
        this->Tris.swap(next);
        this->Current = s;
        return true;
      }
      this->StuckAt[d.Edge] = this->FlipCorners.size();
    }
    return false;
  }
};

// The base mesh's triangles (`tris`) and the edges that carry mid-points (`fixed`): "" or why
// the base mesh cannot be untangled.
std::string ReadBase(vtkPolyData* base, std::vector<Triangle>& tris, std::set<VertexPair>& fixed)
{
  auto it = vtk::TakeSmartPointer(base->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* pts;
    it->GetCurrentCell(n, pts);
    if (n != 3)
    {
      return "base face " + std::to_string(it->GetCurrentCellId()) + " is not a triangle";
    }
    tris.push_back({ pts[0], pts[1], pts[2] });
  }
  if (auto* mid = vtkIdTypeArray::SafeDownCast(
        base->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::EdgeMidPoints())))
  {
    for (vtkIdType i = 0; i < mid->GetNumberOfTuples(); ++i)
    {
      fixed.insert(Pair(mid->GetValue(4 * i), mid->GetValue(4 * i + 1)));
    }
  }
  return "";
}
}

vtkMIMeshUntangleBaseMesh::vtkMIMeshUntangleBaseMesh()
  : Tolerance(0.01)
  , MaximumFlips(40)
{
  this->SetNumberOfInputPorts(2);
}

vtkMIMeshUntangleBaseMesh::~vtkMIMeshUntangleBaseMesh() = default;

int vtkMIMeshUntangleBaseMesh::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  }
  return 1;
}

int vtkMIMeshUntangleBaseMesh::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* base = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Flips.clear();
  this->Detours.clear();
  this->DetoursBefore = 0;
  this->LastError.clear();
  this->SetProgressText(nullptr); // the last execution's
  auto fail = [&](const std::string& m)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, m); };
  const int K = inputVector[1]->GetNumberOfInformationObjects();
  auto* corresponding =
    base ? base->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()) : nullptr;
  if (!base || !corresponding)
  {
    return fail(
      "the base mesh has no " + std::string(vtkMIMeshArrayNames::CorrespondingVertex()) + " array");
  }
  if (corresponding->GetNumberOfComponents() != K)
  {
    return fail("the base mesh names vertices on " +
                std::to_string(corresponding->GetNumberOfComponents()) + " inputs but " +
                std::to_string(K) + " inputs are connected");
  }
  std::vector<vtkSmartPointer<vtkPolyData>> inputs;
  std::vector<std::string> names;
  for (int k = 0; k < K; ++k)
  {
    vtkPolyData* in = vtkPolyData::GetData(inputVector[1], k);
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(in);
    inputs.push_back(copy);
    auto* source = vtkStringArray::SafeDownCast(
      in->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::SourceFile()));
    names.push_back(source && source->GetNumberOfValues() > 0 ? source->GetValue(0)
                                                              : "input " + std::to_string(k));
  }
  FlipSearch search;
  const std::string error = ReadBase(base, search.Tris, search.Fixed);
  if (!error.empty())
  {
    return fail(error);
  }

  Scorer scorer(base, inputs, this->Tolerance);
  search.Current = scorer.Evaluate(search.Tris, nullptr, 0);
  if (!search.Current.Valid)
  {
    return fail("the base mesh does not partition every input: " + search.Current.Error);
  }
  this->DetoursBefore = static_cast<int>(search.Current.Detours.size());
  search.Seen.insert(search.Tris);
  // Progress: the first scoring, then the flips made (of MaximumFlips) or the detours removed,
  // whichever is further; the text says how many of each.
  auto progress = [&]()
  {
    const double flips = double(this->Flips.size()) / double(std::max(1, this->MaximumFlips));
    const double removed = this->DetoursBefore > 0 ? 1.0 - double(search.Current.Detours.size()) /
                                                             double(this->DetoursBefore)
                                                   : 1.0;
    const std::string text = std::to_string(this->Flips.size()) +
                             (this->Flips.size() == 1 ? " flip, " : " flips, ") +
                             std::to_string(search.Current.Detours.size()) + " curves detour";
    this->SetProgressText(text.c_str());
    this->UpdateProgress(0.05 + 0.95 * std::min(1.0, std::max(flips, removed)));
  };
  progress();
  while (
    !search.Current.Detours.empty() && static_cast<int>(this->Flips.size()) < this->MaximumFlips)
  {
    const bool flipped = search.FlipOnce(scorer, names, this->Flips);
    progress();
    if (!flipped || this->GetAbortExecute())
    {
      break;
    }
  }
  for (const Detour& d : search.Current.Detours)
  {
    this->Detours.push_back(names[d.K] + ": base edge " + PairName(d.Edge) + " is " +
                            Ratio(d.Ratio) + " times its curve traced alone");
  }
  vtkDebugMacro(<< scorer.GetNumberOfPartitions() << " partitions");
  output->ShallowCopy(WithTriangles(base, search.Tris));
  return 1;
}

void vtkMIMeshUntangleBaseMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaximumFlips: " << this->MaximumFlips << "\n";
}
