#include "vtkMIMeshRingWeights.h"
#include "vtkMIMeshVectorMath.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace
{
using namespace vtkMIMeshVectorMath;
constexpr double Pi = 3.14159265358979323846;

// Floater 1997: lay the one-ring out by its geodesic polar map (angles scaled to add up to
// 2 pi, lengths kept); for each neighbour l, the barycentric coordinates of the centre in
// the map's triangle (l, k, k + 1) that holds it; the weights are their average over l.
// False where no triangle holds the centre (a scaled angle of pi or more).
bool ShapePreservingWeights(const std::vector<Vec3>& e, std::vector<double>& w)
{
  const size_t d = e.size();
  std::vector<double> angle(d), phi(d + 1, 0.0);
  for (size_t k = 0; k < d; ++k)
  {
    angle[k] = std::atan2(CrossNorm(e[k], e[(k + 1) % d]), Dot(e[k], e[(k + 1) % d]));
  }
  const double total = std::accumulate(angle.begin(), angle.end(), 0.0);
  if (!(total > 0.0))
  {
    return false;
  }
  for (size_t k = 0; k < d; ++k)
  {
    angle[k] *= 2.0 * Pi / total;
  }
  std::vector<Vec2> q(d);
  for (size_t k = 0; k < d; ++k)
  {
    const double r = Norm(e[k]);
    q[k] = { r * std::cos(phi[k]), r * std::sin(phi[k]) };
    phi[k + 1] = phi[k] + angle[k];
  }
  w.assign(d, 0.0);
  for (size_t l = 0; l < d; ++l)
  {
    // The ray from q_l through the centre leaves the polygon through side (k, k + 1): the
    // first k at which the angle swept from q_l reaches pi.
    double swept = 0.0;
    size_t m = 0;
    while (m < d && swept + angle[(l + m) % d] < Pi)
    {
      swept += angle[(l + m) % d];
      ++m;
    }
    if (m == 0 || m >= d - 1)
    {
      return false;
    }
    const size_t k = (l + m) % d, k1 = (l + m + 1) % d;
    const double area = SignedArea2(q[l], q[k], q[k1]);
    if (!(area > 0.0))
    {
      return false;
    }
    double tau[3] = { Cross2(q[k], q[k1]) / area, Cross2(q[k1], q[l]) / area,
      Cross2(q[l], q[k]) / area };
    for (double& t : tau)
    {
      if (t < -1e-12)
      {
        return false;
      }
      t = std::max(t, 0.0);
    }
    const double sum = tau[0] + tau[1] + tau[2];
    w[l] += tau[0] / sum;
    w[k] += tau[1] / sum;
    w[k1] += tau[2] / sum;
  }
  for (double& x : w)
  {
    x /= static_cast<double>(d);
  }
  return true;
}

// Floater 2003: w_k = (tan(a_{k-1} / 2) + tan(a_k / 2)) / |e_k|, a_k the angle between
// e_k and e_{k+1}; tan(a / 2) = |a x b| / (|a||b| + a . b) stays accurate for small angles.
void MeanValueWeights(const std::vector<Vec3>& e, std::vector<double>& w)
{
  const size_t d = e.size();
  std::vector<double> tanHalf(d);
  for (size_t k = 0; k < d; ++k)
  {
    const Vec3& a = e[k];
    const Vec3& b = e[(k + 1) % d];
    tanHalf[k] = CrossNorm(a, b) / (Norm(a) * Norm(b) + Dot(a, b));
  }
  w.resize(d);
  for (size_t k = 0; k < d; ++k)
  {
    w[k] = (tanHalf[(k + d - 1) % d] + tanHalf[k]) / Norm(e[k]);
  }
  const double sum = std::accumulate(w.begin(), w.end(), 0.0);
  for (double& x : w)
  {
    x /= sum;
  }
}

bool AllFinitePositive(const std::vector<double>& w)
{
  return std::all_of(w.begin(), w.end(), [](double x) { return std::isfinite(x) && x >= 0.0; });
}

} // namespace

namespace vtkMIMeshRingWeights
{
// The lambda_ij of eq. (1) for the ring `e` (neighbours minus centre, counter-clockwise);
// false where the requested kind fell back (shape-preserving to mean value, to uniform).
bool Compute(const std::vector<Vec3>& e, int type, std::vector<double>& w)
{
  if (type == SHAPE_PRESERVING && ShapePreservingWeights(e, w) && AllFinitePositive(w))
  {
    return true;
  }
  if (type != UNIFORM)
  {
    MeanValueWeights(e, w);
    if (AllFinitePositive(w))
    {
      return type == MEAN_VALUE;
    }
  }
  w.assign(e.size(), 1.0 / static_cast<double>(e.size()));
  return type == UNIFORM;
}

}
