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
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshPatchPartition.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <functional>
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

// What one scoring learnt of curves traced alone (see Scorer): per input where it traced them,
// the pairs of the connectivity's edges that conflict and the lengths it took from that
// tracing (of the edges not kept before).
struct Learnt
{
  struct Run
  {
    int K = 0;
    std::vector<std::pair<VertexPair, double>> Own;
    std::vector<std::pair<VertexPair, VertexPair>> Conflicts;
  };
  std::vector<Run> Runs;
  int Partitions = 0;
};

// Scores connectivities of one base mesh by partitioning every input with them. Each edge's
// curve traced alone on each input, and which of those cross, touch or overlap, depend (up to
// the last digits) on nothing else in the connectivity, so both are kept as first found, for
// every later candidate: a candidate's curves traced alone are traced only when one of its
// edges is new, and only the new ones take the lengths found then.
// Candidates are scored in parallel (each thread slot partitions its own copies of the
// inputs), and what each learnt is merged in the order they were tried, as if one at a time:
// a scoring that traced what the ones before it had kept already adds nothing, and one that
// used a length they kept otherwise is scored again (Merge), so the flips made do not depend
// on the threads.
class Scorer
{
public:
  Scorer(vtkPolyData* base, const std::vector<vtkSmartPointer<vtkPolyData>>& inputs,
    double tolerance, int slots)
    : Base(base)
    , Tolerance(tolerance)
    , Conflicts(inputs.size())
  {
    this->Inputs.resize(std::max(1, slots));
    this->Inputs[0] = inputs;
    for (size_t slot = 1; slot < this->Inputs.size(); ++slot)
    {
      for (const auto& input : inputs)
      {
        auto copy = vtkSmartPointer<vtkPolyData>::New();
        copy->DeepCopy(input);
        this->Inputs[slot].push_back(copy);
      }
    }
  }

  int GetNumberOfSlots() const { return static_cast<int>(this->Inputs.size()); }

  // The score of connectivity `t`, partitioning the inputs of thread slot `slot`; with a
  // `bound`, it stops (invalid) as soon as it cannot be better than that, measuring input
  // `first` first. What it learnt goes to `learnt`, for Merge.
  Score Evaluate(
    const std::vector<Triangle>& t, const Score* bound, int first, int slot, Learnt& learnt) const
  {
    const int K = static_cast<int>(this->Conflicts.size());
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
      // The curves traced alone first, so that each curve of the partition is judged as soon
      // as it is traced: with a bound, the partition stops where the detours so far (which
      // only grow) show the candidate cannot be better.
      const std::vector<double> alone = this->TraceAlone(candidate, k, topology, slot, learnt);
      // Edge e's curve against its curve traced alone (1 where that has no length).
      auto ratioOf = [&alone](vtkIdType e, double length)
      { return alone[e] > 0.0 ? length / alone[e] : 1.0; };
      size_t count = s.Detours.size();
      double excess = s.Excess;
      auto worse = [&]()
      {
        return bound && (count > bound->Detours.size() ||
                          (count == bound->Detours.size() && excess >= bound->Excess - 1e-9));
      };
      const auto [error, lengths] =
        this->Partition(candidate, k, true, topology, slot, learnt, nullptr,
          [&](vtkIdType e, double length)
          {
            const double ratio = ratioOf(e, length);
            if (ratio > 1.0 + this->Tolerance)
            {
              ++count;
              excess += ratio - 1.0 - this->Tolerance;
            }
            return worse();
          });
      if (worse())
      {
        s.Error = "not better";
        return s;
      }
      if (!error.empty() || lengths.size() != static_cast<size_t>(topology->GetNumberOfEdges()))
      {
        s.Error = error;
        return s;
      }
      for (vtkIdType e = 0; e < topology->GetNumberOfEdges(); ++e)
      {
        const double ratio = ratioOf(e, lengths[e]);
        if (ratio > 1.0 + this->Tolerance)
        {
          s.Detours.push_back({ k, topology->Edge(e), ratio });
          s.Excess += ratio - 1.0 - this->Tolerance;
        }
      }
    }
    std::sort(s.Detours.begin(), s.Detours.end(),
      [](const Detour& a, const Detour& b) { return a.Ratio > b.Ratio; });
    s.Valid = true;
    return s;
  }

  // Keeps what a scoring learnt that the scorings merged before it had not; false (nothing
  // kept) when it took a length of its own for an edge they kept with another length: scored
  // after them, it would have used theirs.
  bool Merge(const Learnt& learnt)
  {
    for (const Learnt::Run& run : learnt.Runs)
    {
      for (const auto& [edge, length] : run.Own)
      {
        const auto kept = this->Alone.find({ run.K, edge });
        if (kept != this->Alone.end() && kept->second != length)
        {
          return false;
        }
      }
    }
    this->Partitions += learnt.Partitions;
    for (const Learnt::Run& run : learnt.Runs)
    {
      bool traced = false; // one at a time, would it have traced them?
      for (const auto& own : run.Own)
      {
        traced = this->Alone.emplace(std::make_pair(run.K, own.first), own.second).second || traced;
      }
      for (const auto& [a, b] : traced ? run.Conflicts : decltype(run.Conflicts)())
      {
        this->Conflicts[run.K].insert({ a, b });
        this->Conflicts[run.K].insert({ b, a });
      }
    }
    return true;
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
  // existed, and their conflicts are recorded in `run`.
  std::pair<std::string, std::vector<double>> Partition(vtkPolyData* candidate, int k,
    bool construct, vtkMIMeshBaseTopology* topology, int slot, Learnt& learnt, Learnt::Run* run,
    std::function<bool(vtkIdType, double)> observer = nullptr) const
  {
    vtkNew<vtkMIMeshPatchPartition> p;
    p->SetCurveObserver(std::move(observer));
    p->SetInputData(0, this->Inputs[slot][k]);
    p->SetInputData(1, candidate);
    p->SetInputIndex(k);
    p->SetConstructValidity(construct);
    // Its messages become this filter's one message (or are expected: the curves traced
    // alone cross), so they are not printed.
    vtkMIMeshRefusal::Quiet(p);
    p->GetExecutive()->Update();
    ++learnt.Partitions;
    std::vector<double> lengths;
    for (vtkIdType e = 0; e < p->GetNumberOfCurves(); ++e)
    {
      lengths.push_back(p->GetCurveLength(e));
    }
    if (run)
    {
      for (const auto& [e1, e2] : p->GetConflicts())
      {
        run->Conflicts.push_back({ topology->Edge(e1), topology->Edge(e2) });
      }
    }
    return std::make_pair(p->GetLastError(), lengths);
  }

  // The lengths of the candidate's curves traced alone on input k: the kept ones, and when an
  // edge is new, all traced (and learnt) for the new ones.
  std::vector<double> TraceAlone(
    vtkPolyData* candidate, int k, vtkMIMeshBaseTopology* topology, int slot, Learnt& learnt) const
  {
    const vtkIdType n = topology->GetNumberOfEdges();
    std::vector<double> lengths(n, -1.0);
    bool known = true;
    for (vtkIdType e = 0; e < n; ++e)
    {
      const auto kept = this->Alone.find({ k, topology->Edge(e) });
      if (kept != this->Alone.end())
      {
        lengths[e] = kept->second;
      }
      known = known && kept != this->Alone.end();
    }
    if (known)
    {
      return lengths;
    }
    Learnt::Run run;
    run.K = k;
    const auto free = this->Partition(candidate, k, false, topology, slot, learnt, &run);
    for (vtkIdType e = 0; e < n; ++e)
    {
      if (lengths[e] < 0.0)
      {
        lengths[e] = e < static_cast<vtkIdType>(free.second.size()) ? free.second[e] : 0.0;
        run.Own.push_back({ topology->Edge(e), lengths[e] });
      }
    }
    learnt.Runs.push_back(std::move(run));
    return lengths;
  }

  vtkPolyData* Base;
  std::vector<std::vector<vtkSmartPointer<vtkPolyData>>> Inputs; // per thread slot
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
  // detours worst first; appends its description to `flips`. False when no flip helps. The
  // candidates of a detour are scored a few at a time in parallel, and taken in their order:
  // the first better one is the flip, as if they were scored one at a time.
  bool FlipOnce(
    Scorer& scorer, const std::vector<std::string>& names, std::vector<std::string>& flips)
  {
    for (const Detour& d : this->Current.Detours)
    {
      if (this->IsStuck(d))
      {
        continue;
      }
      struct Try
      {
        VertexPair Edge, Made;
        std::vector<Triangle> Tris;
        Score Result;
        Learnt What;
      };
      std::vector<Try> tries;
      std::set<std::vector<Triangle>> listed;
      for (const VertexPair& edge : this->Candidates(d, scorer))
      {
        if (this->Fixed.count(edge))
        {
          continue;
        }
        Try t;
        t.Edge = edge;
        t.Tris = this->Tris;
        t.Made = Flip(t.Tris, edge);
        if (t.Made.first >= 0 && !this->Seen.count(t.Tris) && listed.insert(t.Tris).second)
        {
          tries.push_back(std::move(t));
        }
      }
      const size_t slots = static_cast<size_t>(scorer.GetNumberOfSlots());
      for (size_t first = 0; first < tries.size(); first += slots)
      {
        const size_t last = std::min(tries.size(), first + slots);
        vtkSMPTools::For(static_cast<vtkIdType>(first), static_cast<vtkIdType>(last), 1,
          [&](vtkIdType begin, vtkIdType end)
          {
            for (vtkIdType i = begin; i < end; ++i)
            {
              Try& t = tries[i];
              t.Result = scorer.Evaluate(t.Tris, &this->Current, d.K,
                static_cast<int>(static_cast<size_t>(i) - first), t.What);
            }
          });
        for (size_t i = first; i < last; ++i)
        {
          Try& t = tries[i];
          this->Seen.insert(t.Tris);
          if (!scorer.Merge(t.What))
          {
            t.What = Learnt(); // scored against what the candidates before it kept
            t.Result = scorer.Evaluate(t.Tris, &this->Current, d.K, 0, t.What);
            scorer.Merge(t.What);
          }
          if (!t.Result.Better(this->Current))
          {
            continue;
          }
          flips.push_back("base edge " + PairName(t.Edge) + " flipped to " + PairName(t.Made) +
                          ": on " + names[d.K] + " the curve of " + PairName(d.Edge) + " was " +
                          Ratio(d.Ratio) + " times its length traced alone; curves detouring " +
                          std::to_string(this->Current.Detours.size()) + " -> " +
                          std::to_string(t.Result.Detours.size()));
          this->FlipCorners.push_back({ t.Edge.first, t.Edge.second, t.Made.first, t.Made.second });
          this->Tris.swap(t.Tris);
          this->Current = t.Result;
          return true;
        }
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
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return fail(badIds);
  }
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

  Scorer scorer(base, inputs, this->Tolerance, vtkSMPTools::GetEstimatedNumberOfThreads());
  Learnt first;
  search.Current = scorer.Evaluate(search.Tris, nullptr, 0, 0, first);
  scorer.Merge(first);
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
