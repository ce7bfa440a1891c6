// The point location structures of the parameter domain of one parameterized input (private
// to MIMesh::FiltersHierarchy): per patch its parameter triangles binned in a uniform grid, per
// base edge its curve in order of t. vtkMIMeshFit places the MIMesh vertices with them (eq.
// (2)); vtkMIMeshOptimizeCorrespondence moves vertices in the parameter domain and locates
// them again. Built once per execution from vtkMIMeshParameterize's arrays and the input's
// patch layout (vtkMIMeshPatchLayout).
#ifndef vtkMIMeshInputLocator_h
#define vtkMIMeshInputLocator_h

#include "vtkMIMeshPatchTriangles.h" // for PatchTriangles
#include "vtkType.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

class vtkMIMeshBaseTopology;
class vtkPolyData;

namespace vtkMIMeshInputLocator
{
using Vec3 = std::array<double, 3>;

/// The weight of base vertex `corner` in the barycentric (u, v) of base face `face`, or NaN
/// when it is not a corner of that face.
double CornerWeight(
  const vtkMIMeshBaseTopology& base, vtkIdType face, const double uv[2], vtkIdType corner);

// The triangles of one patch in its base face's parameter domain, binned in a uniform grid
// over [0, 1]^2 (the domain u, v >= 0, u + v <= 1 fills half of it).
struct PatchLocator : mimesh::hierarchy::PatchTriangles
{
  int Grid = 1;
  std::vector<vtkIdType> CellStart;
  std::vector<vtkIdType> CellTriangles;
  bool Usable = false; // some triangle is not flat, so that Locate always finds one

  int Cell(double x) const
  {
    return std::min(this->Grid - 1, std::max(0, static_cast<int>(std::floor(x * this->Grid))));
  }

  // Bins every triangle into the cells it overlaps, row by row: in each row of cells, the
  // x-extent of the triangle clipped to the row's slab. Not merely the cells of its bounding
  // box: a distorted patch has long slivers whose boxes cover much of the domain. Slabs and
  // extents are grown by a rounding margin, so that a point on a triangle's edge finds it.
  void Build()
  {
    constexpr double margin = 1e-12;
    const vtkIdType n = static_cast<vtkIdType>(this->Triangles.size());
    this->Grid = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
    const int g = this->Grid;
    std::vector<std::pair<vtkIdType, vtkIdType>> entries; // (cell, triangle)
    entries.reserve(4 * n);
    for (vtkIdType t = 0; t < n; ++t)
    {
      const auto& p = this->Uv[t];
      const int y0 = this->Cell(std::min({ p[1], p[3], p[5] }) - margin);
      const int y1 = this->Cell(std::max({ p[1], p[3], p[5] }) + margin);
      for (int y = y0; y <= y1; ++y)
      {
        const double slab[2] = { static_cast<double>(y) / g - margin,
          static_cast<double>(y + 1) / g + margin };
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (int i = 0; i < 3; ++i)
        {
          const double xi = p[2 * i], yi = p[2 * i + 1];
          if (yi >= slab[0] && yi <= slab[1])
          {
            lo = std::min(lo, xi);
            hi = std::max(hi, xi);
          }
          const int j = (i + 1) % 3;
          const double xj = p[2 * j], yj = p[2 * j + 1];
          for (double line : slab)
          {
            if ((yi - line) * (yj - line) < 0.0)
            {
              const double x = xi + (line - yi) * (xj - xi) / (yj - yi);
              lo = std::min(lo, x);
              hi = std::max(hi, x);
            }
          }
        }
        if (lo > hi)
        {
          continue;
        }
        for (int x = this->Cell(lo - margin); x <= this->Cell(hi + margin); ++x)
        {
          entries.emplace_back(static_cast<vtkIdType>(y) * g + x, t);
        }
      }
    }
    this->CellStart.assign(static_cast<size_t>(g) * g + 1, 0);
    for (const auto& [cell, t] : entries)
    {
      ++this->CellStart[cell + 1];
    }
    for (size_t c = 1; c < this->CellStart.size(); ++c)
    {
      this->CellStart[c] += this->CellStart[c - 1];
    }
    this->CellTriangles.resize(entries.size());
    std::vector<vtkIdType> fill(this->CellStart.begin(), this->CellStart.end() - 1);
    for (const auto& [cell, t] : entries)
    {
      this->CellTriangles[fill[cell]++] = t;
    }
    double b[3];
    this->Usable = false;
    for (vtkIdType t = 0; t < n && !this->Usable; ++t)
    {
      this->Usable = this->Barycentric(t, 0.0, 0.0, b);
    }
  }

  // Barycentric coordinates of (u, v) in triangle t; false when it is flat.
  bool Barycentric(vtkIdType t, double u, double v, double b[3]) const
  {
    const auto& p = this->Uv[t];
    const double x1 = p[2] - p[0], y1 = p[3] - p[1], x2 = p[4] - p[0], y2 = p[5] - p[1];
    const double d = x1 * y2 - x2 * y1;
    if (!(std::abs(d) > 1e-300))
    {
      return false;
    }
    const double du = u - p[0], dv = v - p[1];
    b[1] = (du * y2 - x2 * dv) / d;
    b[2] = (x1 * dv - du * y1) / d;
    b[0] = 1.0 - b[1] - b[2];
    return true;
  }

  // The triangle that holds (u, v) and the barycentric coordinates there (eq. (2)); when no
  // triangle holds it, the nearest one of the 3 x 3 cells around (every triangle if those
  // are empty) with clamped coordinates, and `fallback` set. Needs a triangle that is not
  // flat (Usable).
  vtkIdType Locate(double u, double v, double b[3], bool& fallback, vtkIdType& tested) const
  {
    constexpr double inside = -1e-12;
    const int cx = this->Cell(u), cy = this->Cell(v);
    vtkIdType best = -1;
    double bestMin = -std::numeric_limits<double>::infinity();
    double trial[3];
    auto consider = [&](vtkIdType t)
    {
      ++tested;
      if (this->Barycentric(t, u, v, trial))
      {
        const double m = std::min({ trial[0], trial[1], trial[2] });
        if (m > bestMin)
        {
          bestMin = m;
          best = t;
          std::copy(trial, trial + 3, b);
        }
      }
    };
    const size_t c = static_cast<size_t>(cy) * this->Grid + cx;
    for (vtkIdType i = this->CellStart[c]; i < this->CellStart[c + 1]; ++i)
    {
      consider(this->CellTriangles[i]);
      if (bestMin >= inside)
      {
        fallback = false;
        return best;
      }
    }
    for (int y = std::max(0, cy - 1); y <= std::min(this->Grid - 1, cy + 1); ++y)
    {
      for (int x = std::max(0, cx - 1); x <= std::min(this->Grid - 1, cx + 1); ++x)
      {
        const size_t n = static_cast<size_t>(y) * this->Grid + x;
        for (vtkIdType i = this->CellStart[n]; i < this->CellStart[n + 1]; ++i)
        {
          consider(this->CellTriangles[i]);
        }
      }
    }
    if (best < 0)
    {
      for (vtkIdType t = 0; t < static_cast<vtkIdType>(this->Triangles.size()); ++t)
      {
        consider(t);
      }
    }
    fallback = bestMin < inside;
    if (fallback && best >= 0)
    {
      double sum = 0.0;
      for (int i = 0; i < 3; ++i)
      {
        b[i] = std::max(0.0, b[i]);
        sum += b[i];
      }
      for (int i = 0; i < 3; ++i)
      {
        b[i] /= sum;
      }
    }
    return best;
  }
};

// A base edge's curve on one input: its points in order of t (0 at the smaller base vertex).
struct CurveSamples
{
  std::vector<double> T;
  std::vector<vtkIdType> Points;
};

// What one input needs to place vertices.
struct InputLocator
{
  std::vector<Vec3> Points;
  std::vector<vtkIdType> Corner;
  std::vector<PatchLocator> Patches;
  std::vector<CurveSamples> Curves;

  // The segment of curve e that holds t: between its samples i and i + 1, at fraction a.
  size_t CurveSegment(vtkIdType e, double t, double& a) const
  {
    const CurveSamples& c = this->Curves[e];
    const size_t n = c.T.size();
    size_t i = std::upper_bound(c.T.begin(), c.T.end(), t) - c.T.begin();
    i = std::min(n - 2, i == 0 ? 0 : i - 1);
    const double span = c.T[i + 1] - c.T[i];
    a = span > 0.0 ? std::min(1.0, std::max(0.0, (t - c.T[i]) / span)) : 0.0;
    return i;
  }

  void PlaceOnCurve(vtkIdType e, double t, double p[3]) const
  {
    const CurveSamples& c = this->Curves[e];
    double a;
    const size_t i = this->CurveSegment(e, t, a);
    const Vec3& p0 = this->Points[c.Points[i]];
    const Vec3& p1 = this->Points[c.Points[i + 1]];
    for (int j = 0; j < 3; ++j)
    {
      p[j] = (1.0 - a) * p0[j] + a * p1[j];
    }
  }

  // eq. (2) in the patch of base face f; true when a fallback was needed.
  bool PlaceInPatch(vtkIdType f, const double uv[2], double p[3], vtkIdType& tested) const
  {
    const PatchLocator& patch = this->Patches[f];
    double b[3];
    bool fallback = false;
    const vtkIdType t = patch.Locate(uv[0], uv[1], b, fallback, tested);
    const auto& tri = patch.Triangles[t];
    for (int j = 0; j < 3; ++j)
    {
      p[j] = b[0] * this->Points[tri[0]][j] + b[1] * this->Points[tri[1]][j] +
             b[2] * this->Points[tri[2]][j];
    }
    return fallback;
  }
};

/// Each input's points, corners, curves and patch grids (the grids in parallel, vtkSMPTools),
/// from the parameterized cut meshes in the order k; messages call meshes[i] "input
/// firstIndex + i". Returns the refusal, or empty.
std::string Build(const std::vector<vtkPolyData*>& meshes, vtkMIMeshBaseTopology* topology,
  std::vector<InputLocator>& inputs, int firstIndex = 0);
} // namespace vtkMIMeshInputLocator

#endif
