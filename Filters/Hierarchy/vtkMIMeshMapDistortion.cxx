#include "vtkMIMeshMapDistortion.h"

#include "vtkMIMeshHierarchy.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkMIMeshMapDistortion);

namespace
{
// The triangle's edges p1 - p0 and p2 - p0 in an orthonormal frame of its plane (x along the
// first): the columns (m[0], m[1]) and (m[2], m[3]). False when it is flat.
bool PlanarFrame(const double p[3][3], double m[4])
{
  double e1[3], e2[3];
  for (int j = 0; j < 3; ++j)
  {
    e1[j] = p[1][j] - p[0][j];
    e2[j] = p[2][j] - p[0][j];
  }
  const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  if (!(l1 > 0.0))
  {
    return false;
  }
  const double x = (e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]) / l1;
  const double c[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
    e1[0] * e2[1] - e1[1] * e2[0] };
  const double y = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / l1;
  m[0] = l1;
  m[1] = 0.0;
  m[2] = x;
  m[3] = y;
  return y > 0.0;
}
}

double vtkMIMeshMapDistortion::ConformalDistortion(const double a[3][3], const double b[3][3])
{
  double A[4], B[4];
  if (!PlanarFrame(a, A) || !PlanarFrame(b, B))
  {
    return std::numeric_limits<double>::infinity();
  }
  // M = B A^-1 (2 x 2, column-major like A and B).
  const double det = A[0] * A[3] - A[2] * A[1];
  const double inv[4] = { A[3] / det, -A[1] / det, -A[2] / det, A[0] / det };
  const double M[4] = { B[0] * inv[0] + B[2] * inv[1], B[1] * inv[0] + B[3] * inv[1],
    B[0] * inv[2] + B[2] * inv[3], B[1] * inv[2] + B[3] * inv[3] };
  // Singular values of a 2 x 2 matrix: sigma1^2 + sigma2^2 = |M|_F^2, sigma1 sigma2 = |det M|.
  const double f = M[0] * M[0] + M[1] * M[1] + M[2] * M[2] + M[3] * M[3];
  const double d = std::abs(M[0] * M[3] - M[2] * M[1]);
  const double root = std::sqrt(std::max(0.0, f * f - 4.0 * d * d));
  const double s1 = std::sqrt(0.5 * (f + root)), s2 = std::sqrt(std::max(0.0, 0.5 * (f - root)));
  return s2 > 0.0 ? s1 / s2 : std::numeric_limits<double>::infinity();
}

std::array<double, 3> vtkMIMeshMapDistortion::Quantiles(
  vtkMIMeshHierarchy* h, int level, int i, int j)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!h || level < 0 || level > h->GetMaxLevel() || i < 0 || j < 0 ||
      i >= h->GetNumberOfInputs() || j >= h->GetNumberOfInputs())
  {
    return { nan, nan, nan };
  }
  std::vector<std::array<vtkIdType, 3>> triangles;
  std::vector<vtkIdType> faceOf;
  h->GetConformingFaces(level, triangles, faceOf);
  std::vector<double> ratios;
  ratios.reserve(triangles.size());
  for (const auto& t : triangles)
  {
    double a[3][3], b[3][3];
    for (int c = 0; c < 3; ++c)
    {
      h->GetPosition(i, t[c], a[c]);
      h->GetPosition(j, t[c], b[c]);
    }
    ratios.push_back(ConformalDistortion(a, b));
  }
  if (ratios.empty())
  {
    return { nan, nan, nan };
  }
  std::sort(ratios.begin(), ratios.end());
  auto at = [&ratios](double q)
  { return ratios[static_cast<size_t>(std::lround(q * static_cast<double>(ratios.size() - 1)))]; };
  return { at(0.5), at(0.9), ratios.back() };
}
