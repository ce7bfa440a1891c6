/**
 * Small fixed-size vector helpers on std::array, shared by the parameterization's files, the
 * base-mesh proposal and the landmark filters (private to MIMesh::FiltersCore; inline, so
 * that the solvers' loops keep them inlined).
 */
#ifndef vtkMIMeshVectorMath_h
#define vtkMIMeshVectorMath_h

#include <array>
#include <cmath>

namespace vtkMIMeshVectorMath
{
using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

inline Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}

/// a x b
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

/// |a x b|
inline double CrossNorm(const Vec3& a, const Vec3& b)
{
  return Norm(Cross(a, b));
}

inline double Cross2(const Vec2& a, const Vec2& b)
{
  return a[0] * b[1] - a[1] * b[0];
}

/// Twice the signed area of the 2D triangle (a, b, c): positive when counter-clockwise.
inline double SignedArea2(const Vec2& a, const Vec2& b, const Vec2& c)
{
  return Cross2({ b[0] - a[0], b[1] - a[1] }, { c[0] - a[0], c[1] - a[1] });
}

/// The squared distance between a and b.
inline double Length2(const Vec2& a, const Vec2& b)
{
  return (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
}
}

#endif
