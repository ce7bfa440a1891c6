#include "vtkMIMeshApproximateInputs.h"

#include "vtkMIMeshAgreeMaps.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshLevelCut.h"
#include "vtkMIMeshSurfaceWalk.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtkMIMeshApproximateInputs
{
namespace
{
using vtkMIMeshSurfaceWalk::Frame;
using vtkMIMeshSurfaceWalk::Hit;
using vtkMIMeshSurfaceWalk::Moving;
using vtkMIMeshSurfaceWalk::Vec2;
using vtkMIMeshSurfaceWalk::Vec3;

// Points spread over S^k, each standing for an equal share of its triangle's area: triangle t
// split r x r (r from its share of the area, so that the cut's triangles get about
// `PerTriangle` each), one sample at the centre of each small triangle (r = 1: t's centroid).
struct Samples
{
  std::vector<Vec3> P;
  std::vector<double> W;
};

constexpr double PerTriangle = 4.0;

Samples Spread(const vtkMIMeshSurfaceWalk::Surface& s, vtkIdType cutTriangles)
{
  Samples out;
  const double wanted = PerTriangle * static_cast<double>(cutTriangles);
  const auto& p = s.In->Points;
  for (const auto& tri : s.Triangles)
  {
    const Vec3& a = p[tri[0]];
    const Vec3& b = p[tri[1]];
    const Vec3& c = p[tri[2]];
    const Vec3 n =
      vtkMIMeshSurfaceWalk::Cross(vtkMIMeshSurfaceWalk::Sub(b, a), vtkMIMeshSurfaceWalk::Sub(c, a));
    const double area = 0.5 * std::sqrt(vtkMIMeshSurfaceWalk::Dot(n, n));
    if (!(area > 0.0))
    {
      continue;
    }
    const int r = std::max(1, static_cast<int>(std::ceil(std::sqrt(wanted * area / s.Area))));
    const double w = area / (r * r);
    auto add = [&](double u, double v)
    {
      const double t = 1.0 - u - v;
      out.P.push_back({ t * a[0] + u * b[0] + v * c[0], t * a[1] + u * b[1] + v * c[1],
        t * a[2] + u * b[2] + v * c[2] });
      out.W.push_back(w);
    };
    for (int i = 0; i < r; ++i)
    {
      for (int j = 0; i + j < r; ++j)
      {
        add((i + 1.0 / 3.0) / r, (j + 1.0 / 3.0) / r);
        if (i + j + 2 <= r)
        {
          add((i + 2.0 / 3.0) / r, (j + 2.0 / 3.0) / r);
        }
      }
    }
  }
  return out;
}

// Each sample's closest triangle of cut m on input k, as lists per triangle (CSR).
struct Assignment
{
  std::vector<vtkIdType> Start, Samples;
};

// Cut m as a vtkPolyData over input k's positions of `h` (shared, not copied: the moves show).
vtkSmartPointer<vtkPolyData> CutMesh(vtkMIMeshHierarchy* h, int k, const vtkMIMeshLevelCut& m)
{
  vtkNew<vtkPoints> points;
  points->SetData(h->GetPositions(k));
  vtkNew<vtkCellArray> polys;
  for (const auto& t : m.Triangles)
  {
    polys->InsertNextCell({ t[0], t[1], t[2] });
  }
  auto cut = vtkSmartPointer<vtkPolyData>::New();
  cut->SetPoints(points);
  cut->SetPolys(polys);
  cut->BuildCells();
  return cut;
}

// Each sample's closest triangle of `cut` (CutMesh of cut m, its positions as they are now).
Assignment Assign(const Samples& s, vtkPolyData* cut, const vtkMIMeshLevelCut& m)
{
  cut->GetPoints()->Modified(); // the vertices moved since the last round
  const vtkIdType n = static_cast<vtkIdType>(s.P.size());
  std::vector<vtkIdType> of(n);
  std::vector<double> d2(n);
  const double* xyz = vtkDoubleArray::SafeDownCast(cut->GetPoints()->GetData())->GetPointer(0);
  const double tolerance = 1e-12 * cut->GetLength();
  // One locator per chunk: VTK does not promise that one locator answers threads at once.
  const vtkIdType chunks = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  vtkSMPTools::For(0, chunks, 1,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType c = first; c < last; ++c)
      {
        vtkNew<vtkStaticCellLocator> locator;
        locator->SetDataSet(cut);
        locator->BuildLocator();
        vtkNew<vtkGenericCell> cell;
        for (vtkIdType i = c * n / chunks; i < (c + 1) * n / chunks; ++i)
        {
          double closest[3];
          int sub;
          locator->FindClosestPoint(s.P[i].data(), closest, cell, of[i], sub, d2[i]);
          // The same triangle and distance on any number of threads.
          if (of[i] >= 0)
          {
            of[i] = vtkMIMeshSurfaceWalk::FirstOfTheClosest(
              xyz, m.Triangles, m.Start, m.Incident, of[i], s.P[i], tolerance, d2[i]);
          }
        }
      }
    });
  Assignment a;
  a.Start.assign(m.Triangles.size() + 1, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    a.Start[of[i] + 1] += of[i] >= 0 ? 1 : 0; // (none: an empty cut)
  }
  for (size_t t = 0; t < m.Triangles.size(); ++t)
  {
    a.Start[t + 1] += a.Start[t];
  }
  a.Samples.resize(a.Start.back());
  std::vector<vtkIdType> fill(a.Start.begin(), a.Start.end() - 1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (of[i] >= 0)
    {
      a.Samples[fill[of[i]]++] = i;
    }
  }
  return a;
}

struct Approximation : vtkMIMeshSurfaceWalk::Mode
{
  vtkMIMeshHierarchy* H = nullptr;
  double Weight = 1.0; // of the agreement energy's relative change
  // Per level and input, which triangles of the cut fold in the fit: the stage unfolds only
  // those it folds.
  std::vector<std::vector<std::vector<char>>> FitFolds;
  std::vector<Samples> Points;                    // per input, spread for the current level's cut
  std::vector<vtkSmartPointer<vtkPolyData>> Cuts; // per input, the current level's cut

  // The weighted squared distances from the samples of v's triangles to them, v at y.
  static double Energy(const Samples& s, const Assignment& a, const Moving& in,
    const vtkMIMeshLevelCut& m, vtkIdType v, const Vec3& y)
  {
    double sum = 0.0;
    for (vtkIdType i = m.Start[v]; i < m.Start[v + 1]; ++i)
    {
      const vtkIdType t = m.Incident[i];
      Vec3 c[3];
      for (int j = 0; j < 3; ++j)
      {
        c[j] = m.Triangles[t][j] == v ? y : in.P(m.Triangles[t][j]);
      }
      for (vtkIdType j = a.Start[t]; j < a.Start[t + 1]; ++j)
      {
        const vtkIdType q = a.Samples[j];
        sum += s.W[q] * vtkMIMeshSurfaceWalk::SquaredDistance(s.P[q], c[0], c[1], c[2]);
      }
    }
    return sum;
  }

  // One vertex on input k: the step of least energy that lowers it on the surface and folds no
  // face of v that did not fold (nor more of them).
  int Move(const Samples& s, const Assignment& a, const vtkMIMeshLevelCut& m,
    const std::vector<char>& fitFolds, size_t index, int k)
  {
    const vtkIdType v = m.Movable[index];
    Moving& in = this->Inputs[k];
    const Hit from = in.At[v];
    std::vector<char> before, after;
    const int folded = vtkMIMeshSurfaceWalk::FoldFlags(in, m, v, from, before);
    bool introduced = false; // a face of v folds that did not in the fit
    for (vtkIdType i = m.Start[v]; i < m.Start[v + 1]; ++i)
    {
      introduced = introduced || (before[i - m.Start[v]] && !fitFolds[m.Incident[i]]);
    }
    if (introduced)
    {
      // Unfold first: towards the centre of v's ring on this input (Laplacian smoothing), the
      // first of 1, 1/2, ... 1/8 of the way that folds fewer of v's faces and none that did not.
      Vec3 centre{ 0.0, 0.0, 0.0 };
      for (vtkIdType n : m.Rings[index])
      {
        const Vec3 q = in.P(n);
        for (int j = 0; j < 3; ++j)
        {
          centre[j] += q[j] / static_cast<double>(m.Rings[index].size());
        }
      }
      for (double fraction = 1.0; fraction > 0.1; fraction *= 0.5)
      {
        Vec3 y;
        for (int j = 0; j < 3; ++j)
        {
          y[j] = from.P[j] + fraction * (centre[j] - from.P[j]);
        }
        const Hit h = in.S.Project(y, from.Triangle);
        if (vtkMIMeshSurfaceWalk::FoldFlags(in, m, v, h, after) < folded &&
            vtkMIMeshSurfaceWalk::NoNewFold(before, after))
        {
          in.Set(v, h);
          return 1;
        }
      }
    }
    const double current = Energy(s, a, in, m, v, from.P);
    if (!(current > 0.0))
    {
      return 0;
    }
    double reach = std::numeric_limits<double>::infinity();
    for (vtkIdType n : m.Rings[index])
    {
      const Vec3 d = vtkMIMeshSurfaceWalk::Sub(in.P(n), from.P);
      reach = std::min(reach, std::sqrt(vtkMIMeshSurfaceWalk::Dot(d, d)));
    }
    const Frame frame(in.S.Normal(from));
    auto at = [&](const Vec2& p, double fraction)
    {
      Vec3 y = from.P;
      for (int j = 0; j < 3; ++j)
      {
        y[j] += fraction * (p[0] * frame.T1[j] + p[1] * frame.T2[j]);
      }
      return y;
    };
    // Both energies relative to their value here, so that neither's units matter: a step
    // must gain more closeness than it costs agreement (the AGREE energy: no sliver, no
    // drift of the map).
    const vtkMIMeshAgreeMaps::Distortion distortion =
      vtkMIMeshAgreeMaps::MakeDistortion(this->Inputs, m, v, k, frame);
    const double agree0 = distortion({ 0.0, 0.0 });
    const bool useAgree = std::isfinite(agree0) && agree0 > 0.0 && this->Weight > 0.0;
    auto total = [&](const Vec2& q, const Vec3& y)
    {
      const double e = Energy(s, a, in, m, v, y) / current;
      return useAgree ? e + this->Weight * distortion({ q[0] * in.Scale, q[1] * in.Scale }) / agree0
                      : e;
    };
    const Vec2 p =
      vtkMIMeshSurfaceWalk::Minimize([&](const Vec2& q) { return total(q, at(q, 1.0)); }, reach, 2);
    if (p[0] == 0.0 && p[1] == 0.0)
    {
      return 0;
    }
    const double here = useAgree ? 1.0 + this->Weight : 1.0;

    for (double fraction = 1.0; fraction > 0.2; fraction *= 0.5)
    {
      const Hit h = in.S.Project(at(p, fraction), from.Triangle);
      const Vec2 q = frame.Of(vtkMIMeshSurfaceWalk::Sub(h.P, from.P), 1.0);
      if (total(q, h.P) < here && vtkMIMeshSurfaceWalk::FoldFlags(in, m, v, h, after) <= folded &&
          vtkMIMeshSurfaceWalk::NoNewFold(before, after))
      {
        in.Set(v, h);
        return 1;
      }
    }
    return 0;
  }

  void Begin(const std::vector<vtkMIMeshLevelCut>& levels) override
  {
    const int K = static_cast<int>(this->Inputs.size());
    this->FitFolds.assign(levels.size(), {});
    for (size_t level = 1; level < levels.size(); ++level)
    {
      this->FitFolds[level].resize(K);
      for (int k = 0; k < K; ++k)
      {
        auto& flags = this->FitFolds[level][k];
        flags.resize(levels[level].Triangles.size());
        for (size_t t = 0; t < flags.size(); ++t)
        {
          flags[t] = vtkMIMeshSurfaceWalk::Folds(
            this->Inputs[k], levels[level], static_cast<vtkIdType>(t), -1, nullptr);
        }
      }
    }
    this->Points.resize(K);
    this->Cuts.resize(K);
  }

  // Level l's new vertices follow their parents, each keeping the fit's place where that folds
  // more of its faces (judged with every other new vertex carried, then applied, so that the
  // result does not depend on the order); the points spread for cut m.
  void StartLevel(const vtkMIMeshLevelCut& m, int level) override
  {
    for (size_t k = 0; k < this->Inputs.size(); ++k)
    {
      Moving& in = this->Inputs[k];
      std::vector<Hit> fit(in.At);
      in.Carry(this->H, m, level);
      std::vector<char> back(m.Movable.size(), 0);
      vtkSMPTools::For(0, static_cast<vtkIdType>(m.Movable.size()),
        [&](vtkIdType first, vtkIdType last)
        {
          std::vector<char> a, b;
          for (vtkIdType i = first; i < last; ++i)
          {
            const vtkIdType v = m.Movable[i];
            back[i] = this->H->GetVertexLevel(v) == level &&
                      vtkMIMeshSurfaceWalk::FoldFlags(in, m, v, in.At[v], a) >
                        vtkMIMeshSurfaceWalk::FoldFlags(in, m, v, fit[v], b);
          }
        });
      for (size_t i = 0; i < back.size(); ++i)
      {
        if (back[i])
        {
          in.Set(m.Movable[i], fit[m.Movable[i]]);
        }
      }
      this->Points[k] = Spread(in.S, static_cast<vtkIdType>(m.Triangles.size()));
      this->Cuts[k] = CutMesh(this->H, static_cast<int>(k), m);
    }
  }

  // Each input in turn: its points assigned to the cut's triangles, then every movable vertex.
  vtkIdType Round(const vtkMIMeshLevelCut& m, int level) override
  {
    vtkIdType steps = 0;
    for (int k = 0; k < static_cast<int>(this->Inputs.size()); ++k)
    {
      const Assignment a = Assign(this->Points[k], this->Cuts[k], m);
      steps += vtkMIMeshSurfaceWalk::MoveByColour(m, [&](size_t index)
        { return this->Move(this->Points[k], a, m, this->FitFolds[level][k], index, k); });
    }
    return steps;
  }
};
} // namespace

std::string Run(vtkMIMeshHierarchy* h,
  const std::vector<vtkMIMeshInputLocator::InputLocator>& inputs,
  const std::vector<vtkMIMeshLevelCut>& levels, int iterations, double agreement,
  vtkMIMeshSurfaceWalk::MoveCounts& counts, const std::function<bool(double)>& progress)
{
  Approximation r;
  r.H = h;
  r.Weight = agreement;
  return r.Run(h, inputs, levels, iterations, counts, progress);
}
} // namespace vtkMIMeshApproximateInputs
