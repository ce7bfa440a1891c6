#include "vtkMIMeshSuggestLandmarks.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshEdgeGraph.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMIMeshVectorMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMIMeshSuggestLandmarks);

namespace
{
using mimesh::Graph;
using mimesh::Search;
using vtkMIMeshVectorMath::Cross;
using vtkMIMeshVectorMath::CrossNorm;
using vtkMIMeshVectorMath::Dot;
using vtkMIMeshVectorMath::Norm;
using vtkMIMeshVectorMath::Sub;
using vtkMIMeshVectorMath::Vec3;

constexpr double Infinity = std::numeric_limits<double>::infinity();

std::string Number(double x, const char* format = "%.3f")
{
  char text[32];
  std::snprintf(text, sizeof(text), format, x);
  return text;
}

// |x - y| as a fraction of the larger (0 when both are 0).
double Relative(double x, double y)
{
  const double larger = std::max(std::abs(x), std::abs(y));
  return larger > 0.0 ? std::abs(x - y) / larger : 0.0;
}

// The tips of one input (step 1) and what the matching needs of them.
struct Tips
{
  std::string Name; // "input k (FILE)"
  std::vector<Vec3> P;
  Vec3 Centroid{ 0.0, 0.0, 0.0 };
  double Area = 0.0;
  double MeanAGD = 1.0;
  std::vector<vtkIdType> Ids;         // most protruding first
  std::vector<double> Protrusion;     // divided by sqrt(Area)
  std::vector<double> AGD;            // of each tip, divided by MeanAGD
  std::vector<std::vector<double>> D; // between tips, divided by MeanAGD
  std::vector<signed char> Turn;      // Turn[(a * n + b) * n + c]: the triple's sign, 0 unclear

  size_t Size() const { return this->Ids.size(); }
  int TurnOf(size_t a, size_t b, size_t c) const
  {
    const size_t n = this->Size();
    return this->Turn[(a * n + b) * n + c];
  }
};

// Positions, the area of each vertex (a third of its faces'), the area and its centroid.
void ReadGeometry(vtkPolyData* mesh, Tips& t, std::vector<double>& vertexArea)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  t.P.resize(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    mesh->GetPoint(v, t.P[v].data());
  }
  vertexArea.assign(n, 0.0);
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    for (vtkIdType i = 1; i + 1 < npts; ++i) // a fan
    {
      const Vec3 &a = t.P[pts[0]], &b = t.P[pts[i]], &c = t.P[pts[i + 1]];
      const double area = 0.5 * CrossNorm(Sub(b, a), Sub(c, a));
      t.Area += area;
      for (int d = 0; d < 3; ++d)
      {
        t.Centroid[d] += area * (a[d] + b[d] + c[d]) / 3.0;
      }
      for (vtkIdType v : { pts[0], pts[i], pts[i + 1] })
      {
        vertexArea[v] += area / 3.0;
      }
    }
  }
  for (double& x : t.Centroid)
  {
    x = t.Area > 0.0 ? x / t.Area : 0.0;
  }
}

// AGD(v) for every vertex (step 1): `samples` sources by farthest-point sampling, each
// weighted by its Voronoi region's area. "" or why it cannot be estimated.
std::string AverageGeodesicDistance(
  const Graph& g, const std::vector<double>& vertexArea, int samples, std::vector<double>& agd)
{
  const vtkIdType n = g.Size();
  vtkIdType first = -1;
  for (vtkIdType v = 0; v < n && first < 0; ++v)
  {
    first = vertexArea[v] > 0.0 ? v : -1;
  }
  if (first < 0)
  {
    return "it has no faces of non-zero area";
  }
  Search search;
  const std::vector<double> fromFirst = search.All(g, { first });
  vtkIdType next = first; // the first source: the vertex farthest from `first`, a tip itself
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (vertexArea[v] > 0.0 && !std::isfinite(fromFirst[v]))
    {
      return "it is not one connected surface (vertex " + std::to_string(v) +
             " cannot be reached from vertex " + std::to_string(first) +
             "): give each piece on its own";
    }
    next = vertexArea[v] > 0.0 && fromFirst[v] > fromFirst[next] ? v : next;
  }
  std::vector<double> nearest(n, Infinity);
  std::vector<vtkIdType> sources, label(n, -1);
  for (int s = 0; s < samples; ++s)
  {
    const std::vector<double> d = search.All(g, { next });
    sources.push_back(next);
    vtkIdType far = next;
    for (vtkIdType v = 0; v < n; ++v)
    {
      if (d[v] < nearest[v])
      {
        nearest[v] = d[v];
        label[v] = s;
      }
      far = vertexArea[v] > 0.0 && nearest[v] > nearest[far] ? v : far;
    }
    if (nearest[far] <= 0.0)
    {
      break; // every vertex is a source
    }
    next = far;
  }
  std::vector<double> weight(sources.size(), 0.0);
  for (vtkIdType v = 0; v < n; ++v)
  {
    weight[label[v] >= 0 ? label[v] : 0] += vertexArea[v];
  }
  const double total = std::accumulate(weight.begin(), weight.end(), 0.0);
  // The weighted sum in a fixed order of blocks of sources (in parallel), so that AGD does not
  // depend on the threads.
  const vtkIdType blocks = std::min<vtkIdType>(8, static_cast<vtkIdType>(sources.size()));
  std::vector<std::vector<double>> sums(blocks);
  vtkSMPThreadLocal<Search> searches;
  vtkSMPTools::For(0, blocks, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        std::vector<double>& sum = sums[b];
        sum.assign(n, 0.0);
        for (size_t s = b; s < sources.size(); s += blocks)
        {
          const std::vector<double> d = searches.Local().All(g, { sources[s] });
          for (vtkIdType v = 0; v < n; ++v)
          {
            sum[v] += weight[s] * (std::isfinite(d[v]) ? d[v] : 0.0);
          }
        }
      }
    });
  agd.assign(n, 0.0);
  for (const std::vector<double>& sum : sums)
  {
    for (vtkIdType v = 0; v < n; ++v)
    {
      agd[v] += sum[v] / total;
    }
  }
  return "";
}

// The persistence of every maximum of `agd` over the vertices with area (the superlevel sets'
// merge tree on g): the maximum's vertex and its persistence, the global maximum's being
// the whole range.
std::vector<std::pair<vtkIdType, double>> Maxima(
  const Graph& g, const std::vector<double>& agd, const std::vector<double>& vertexArea)
{
  std::vector<vtkIdType> order;
  for (vtkIdType v = 0; v < g.Size(); ++v)
  {
    if (vertexArea[v] > 0.0)
    {
      order.push_back(v);
    }
  }
  std::sort(order.begin(), order.end(),
    [&](vtkIdType a, vtkIdType b) { return agd[a] > agd[b] || (agd[a] == agd[b] && a < b); });
  std::vector<vtkIdType> parent(g.Size(), -1), top(g.Size(), -1); // top: a root's maximum
  auto root = [&](vtkIdType v)
  {
    while (parent[v] != v)
    {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  };
  std::vector<std::pair<vtkIdType, double>> maxima;
  std::vector<vtkIdType> roots; // of the regions v's processed neighbours are in
  for (vtkIdType v : order)
  {
    parent[v] = v;
    top[v] = v;
    vtkIdType elder = -1;
    roots.clear();
    for (vtkIdType i = g.Start[v]; i < g.Start[v + 1]; ++i)
    {
      const vtkIdType w = g.Next[i];
      if (parent[w] >= 0)
      {
        const vtkIdType r = root(w);
        if (std::find(roots.begin(), roots.end(), r) == roots.end())
        {
          roots.push_back(r);
        }
      }
    }
    for (vtkIdType r : roots) // the oldest region (highest maximum; order breaks ties)
    {
      elder = elder < 0 || agd[top[r]] > agd[top[elder]] ||
                  (agd[top[r]] == agd[top[elder]] && top[r] < top[elder])
                ? r
                : elder;
    }
    if (elder < 0)
    {
      continue; // a maximum: v starts its own region
    }
    for (vtkIdType r : roots)
    {
      if (r != elder)
      {
        maxima.push_back({ top[r], agd[top[r]] - agd[v] }); // r's maximum dies at v
        parent[r] = elder;
      }
    }
    parent[v] = elder;
  }
  if (!order.empty())
  {
    maxima.push_back({ order.front(), agd[order.front()] - agd[order.back()] });
  }
  return maxima;
}

// Step 1 for one input; "" or why it has no tips.
std::string FindTips(
  vtkPolyData* mesh, double minimumProtrusion, int maximumTips, int samples, Tips& t)
{
  std::vector<double> vertexArea, agd;
  ReadGeometry(mesh, t, vertexArea);
  const Graph g = mimesh::EdgeGraph(mesh, t.P);
  const std::string error = AverageGeodesicDistance(g, vertexArea, samples, agd);
  if (!error.empty())
  {
    return error;
  }
  double mean = 0.0;
  for (size_t v = 0; v < agd.size(); ++v)
  {
    mean += vertexArea[v] * agd[v];
  }
  t.MeanAGD = mean > 0.0 ? mean / t.Area : 1.0;
  auto maxima = Maxima(g, agd, vertexArea);
  std::stable_sort(
    maxima.begin(), maxima.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  const double scale = std::sqrt(t.Area);
  for (const auto& [v, persistence] : maxima)
  {
    if (persistence >= minimumProtrusion * scale && static_cast<int>(t.Size()) < maximumTips)
    {
      t.Ids.push_back(v);
      t.Protrusion.push_back(persistence / scale);
      t.AGD.push_back(agd[v] / t.MeanAGD);
    }
  }
  // The distances between tips, one search from each (in parallel).
  const size_t n = t.Size();
  t.D.assign(n, std::vector<double>(n, 0.0));
  vtkSMPThreadLocal<Search> searches;
  vtkSMPTools::For(0, static_cast<vtkIdType>(n),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        searches.Local().Run(
          g, t.Ids[i], t.Ids, Infinity, [&](size_t j, double d) { t.D[i][j] = d / t.MeanAGD; });
      }
    });
  // Each triple's turn about the centroid, where it is clear (see the class doc).
  t.Turn.assign(n * n * n, 0);
  for (size_t a = 0; a < n; ++a)
  {
    for (size_t b = 0; b < n; ++b)
    {
      for (size_t c = 0; c < n; ++c)
      {
        const Vec3 x = Sub(t.P[t.Ids[a]], t.Centroid), y = Sub(t.P[t.Ids[b]], t.Centroid),
                   z = Sub(t.P[t.Ids[c]], t.Centroid);
        const double det = Dot(x, Cross(y, z));
        if (std::abs(det) >= 0.25 * Norm(x) * Norm(y) * Norm(z) && det != 0.0)
        {
          t.Turn[(a * n + b) * n + c] = det > 0.0 ? 1 : -1;
        }
      }
    }
  }
  return "";
}

// Step 2: for each tip of `a`, its tip on `b` or -1 (a branch-and-bound search under the
// ordering of the class doc, exhaustive within Budget steps).
class Matching
{
public:
  Matching(const Tips& a, const Tips& b, double tolerance)
    : A(a)
    , B(b)
    , Tolerance(tolerance)
    , Current(a.Size(), -1)
    , Used(b.Size(), 0)
  {
  }

  std::vector<int> Run()
  {
    this->Best = Candidate();
    this->Best.Tips = -1;
    this->Search(0, Candidate());
    return this->Best.Of;
  }

  // Whether the search stopped at its budget (the best found until then is kept).
  bool Stopped() const { return this->Steps > Budget; }

  // Search steps at most: a few seconds; the same steps on every machine.
  static constexpr long long Budget = 2000000;

private:
  struct Candidate
  {
    int Tips = 0;
    int Disagree = 0;
    double Error = 0.0;
    std::vector<int> Of;
  };

  // c's cost: the squared relative differences, and Tolerance^2 (a difference as large as
  // allowed) for each matched triple that turns the other way.
  double Cost(const Candidate& c) const
  {
    return c.Error + this->Tolerance * this->Tolerance * c.Disagree;
  }

  // True when c, completed to `tips` tips, would be better than the best found so far.
  bool AtLeast(const Candidate& c, int tips) const
  {
    if (tips != this->Best.Tips)
    {
      return tips > this->Best.Tips;
    }
    return this->Cost(c) < this->Cost(this->Best);
  }

  void Search(size_t i, const Candidate& c)
  {
    if (++this->Steps > Budget)
    {
      return;
    }
    const size_t n = this->A.Size();
    // c's counts only grow: no completion beats the best if even matching every tip left
    // would not.
    if (!this->AtLeast(c, c.Tips + static_cast<int>(n - i)))
    {
      return;
    }
    if (i == n)
    {
      this->Best = c;
      this->Best.Of = this->Current;
      return;
    }
    struct Option
    {
      int J;
      double Error;
      int Disagree;
    };
    std::vector<Option> options;
    for (size_t j = 0; j < this->B.Size(); ++j)
    {
      if (this->Used[j])
      {
        continue;
      }
      double e = Relative(this->A.AGD[i], this->B.AGD[j]);
      bool fits = e <= this->Tolerance;
      double error = e * e;
      int disagree = 0;
      for (size_t p = 0; p < i && fits; ++p)
      {
        const int q = this->Current[p];
        if (q < 0)
        {
          continue;
        }
        e = Relative(this->A.D[i][p], this->B.D[j][q]);
        fits = e <= this->Tolerance;
        error += e * e;
        for (size_t r = 0; r < p; ++r)
        {
          const int s = this->Current[r];
          if (s >= 0)
          {
            const int ta = this->A.TurnOf(r, p, i), tb = this->B.TurnOf(s, q, j);
            disagree += ta != 0 && tb != 0 && ta != tb ? 1 : 0;
          }
        }
      }
      if (fits)
      {
        options.push_back({ static_cast<int>(j), error, disagree });
      }
    }
    const double t2 = this->Tolerance * this->Tolerance;
    std::sort(options.begin(), options.end(),
      [t2](const Option& x, const Option& y)
      { return x.Error + t2 * x.Disagree < y.Error + t2 * y.Disagree; });
    for (const Option& o : options)
    {
      Candidate next = c;
      next.Tips += 1;
      next.Error += o.Error;
      next.Disagree += o.Disagree;
      this->Current[i] = o.J;
      this->Used[o.J] = 1;
      this->Search(i + 1, next);
      this->Used[o.J] = 0;
      this->Current[i] = -1;
    }
    this->Search(i + 1, c); // tip i unmatched
  }

  const Tips& A;
  const Tips& B;
  double Tolerance;
  std::vector<int> Current;
  std::vector<char> Used;
  Candidate Best;
  long long Steps = 0;
};

// The file a reader read `mesh` from (its SourceFile field), or "".
std::string SourceFile(vtkPolyData* mesh)
{
  auto* source = vtkStringArray::SafeDownCast(
    mesh->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::SourceFile()));
  return source && source->GetNumberOfValues() > 0 ? source->GetValue(0) : std::string();
}
}

vtkMIMeshSuggestLandmarks::vtkMIMeshSuggestLandmarks()
{
  this->SetNumberOfInputPorts(1);
}

vtkMIMeshSuggestLandmarks::~vtkMIMeshSuggestLandmarks() = default;

int vtkMIMeshSuggestLandmarks::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

int vtkMIMeshSuggestLandmarks::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Tips.clear();
  this->Protrusions.clear();
  this->LandmarkOf.clear();
  this->LastError.clear();
  auto fail = [&](const std::string& m)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, m); };
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return fail(badIds);
  }
  const int K = inputVector[0]->GetNumberOfInformationObjects();
  if (K < 2)
  {
    return fail("landmarks are suggested for K >= 2 inputs, got " + std::to_string(K));
  }
  std::vector<::Tips> tips(K);
  for (int k = 0; k < K; ++k)
  {
    vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0], k);
    const std::string file = mesh ? SourceFile(mesh) : std::string();
    tips[k].Name = "input " + std::to_string(k) + (file.empty() ? "" : " (" + file + ")");
    if (!mesh || mesh->GetNumberOfPolys() == 0)
    {
      return fail(tips[k].Name + ": it has no faces");
    }
    const std::string error = FindTips(
      mesh, this->MinimumProtrusion, this->MaximumNumberOfTips, this->NumberOfSamples, tips[k]);
    if (!error.empty())
    {
      return fail(tips[k].Name + ": " + error);
    }
    this->UpdateProgress(0.9 * (k + 1) / K);
  }
  // Step 2: every input against input 0; step 3: the tips matched on all of them.
  std::vector<std::vector<int>> of(K);
  for (int k = 1; k < K; ++k)
  {
    Matching matching(tips[0], tips[k], this->Tolerance);
    of[k] = matching.Run();
    if (matching.Stopped())
    {
      vtkWarningMacro(<< tips[k].Name << ": the matching of its tips to " << tips[0].Name
                      << "'s stopped after " << Matching::Budget
                      << " steps, keeping the best found; fewer tips (MaximumNumberOfTips) make "
                         "it exhaustive");
    }
  }
  this->Tips.resize(K);
  this->Protrusions.resize(K);
  this->LandmarkOf.resize(K);
  for (int k = 0; k < K; ++k)
  {
    this->Tips[k] = tips[k].Ids;
    this->Protrusions[k] = tips[k].Protrusion;
    this->LandmarkOf[k].assign(tips[k].Size(), -1);
  }
  std::vector<size_t> kept;
  for (size_t i = 0; i < tips[0].Size(); ++i)
  {
    bool everywhere = true;
    for (int k = 1; k < K; ++k)
    {
      everywhere = everywhere && of[k][i] >= 0;
    }
    if (everywhere)
    {
      kept.push_back(i);
    }
  }
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(vtkMIMeshArrayNames::CorrespondingVertex());
  ids->SetNumberOfComponents(K);
  vtkNew<vtkStringArray> names, how;
  names->SetName(vtkMIMeshArrayNames::VertexName());
  how->SetName(vtkMIMeshArrayNames::LandmarkHow());
  for (size_t l = 0; l < kept.size(); ++l)
  {
    const size_t i = kept[l];
    double worst = 0.0; // the largest relative difference of its distances to the others
    for (int k = 1; k < K; ++k)
    {
      for (size_t m : kept)
      {
        worst = std::max(worst, Relative(tips[0].D[i][m], tips[k].D[of[k][i]][of[k][m]]));
      }
    }
    const vtkIdType vertex = static_cast<vtkIdType>(l);
    verts->InsertNextCell(1, &vertex);
    points->InsertNextPoint(tips[0].P[tips[0].Ids[i]].data());
    std::vector<vtkIdType> tuple(K);
    for (int k = 0; k < K; ++k)
    {
      const size_t t = k == 0 ? i : static_cast<size_t>(of[k][i]);
      tuple[k] = tips[k].Ids[t];
      this->LandmarkOf[k][t] = static_cast<int>(l);
    }
    ids->InsertNextTypedTuple(tuple.data());
    names->InsertNextValue("tip_" + std::to_string(l + 1));
    how->InsertNextValue("suggested: a maximum of the average geodesic distance on every input "
                         "(protrusion " +
                         Number(tips[0].Protrusion[i]) +
                         " of sqrt(area) on input 0); its distances to the other " +
                         "tips agree within " + Number(100.0 * worst, "%.0f") + "%");
  }
  vtkNew<vtkStringArray> files; // for vtkMIMeshBaseMeshWriter's landmark file
  files->SetName(vtkMIMeshArrayNames::InputFiles());
  for (int k = 0; k < K; ++k)
  {
    const std::string file = SourceFile(vtkPolyData::GetData(inputVector[0], k));
    files->InsertNextValue(file.empty() ? "input" + std::to_string(k) : file);
  }
  output->GetFieldData()->AddArray(files);
  output->SetPoints(points);
  output->SetVerts(verts);
  output->GetPointData()->AddArray(ids);
  output->GetPointData()->AddArray(names);
  output->GetPointData()->AddArray(how);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMIMeshSuggestLandmarks::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumProtrusion: " << this->MinimumProtrusion << "\n";
  os << indent << "MaximumNumberOfTips: " << this->MaximumNumberOfTips << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
}
