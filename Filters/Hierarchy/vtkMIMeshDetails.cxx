#include "vtkMIMeshDetails.h"

#include "vtkDoubleArray.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMIMeshDetails);

vtkSmartPointer<vtkDoubleArray> vtkMIMeshDetails::Compute(vtkMIMeshHierarchy* hierarchy, int k)
{
  vtkDoubleArray* positions = hierarchy ? hierarchy->GetPositions(k) : nullptr;
  if (!positions)
  {
    return nullptr;
  }
  const vtkIdType n = hierarchy->GetNumberOfVertices();
  auto details = vtkSmartPointer<vtkDoubleArray>::New();
  details->SetNumberOfComponents(3);
  details->SetNumberOfTuples(n);
  const double* p = positions->GetPointer(0);
  double* d = details->GetPointer(0);
  vtkSMPTools::For(0, n,
    [hierarchy, p, d](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        vtkIdType parents[2];
        hierarchy->GetVertexParents(v, parents);
        for (int j = 0; j < 3; ++j)
        {
          // eq. (5): D = p - 1/2 (p_s + p_e); a base vertex keeps its position.
          d[3 * v + j] = parents[0] < 0
                           ? p[3 * v + j]
                           : p[3 * v + j] - 0.5 * (p[3 * parents[0] + j] + p[3 * parents[1] + j]);
        }
      }
    });
  return details;
}

vtkSmartPointer<vtkDoubleArray> vtkMIMeshDetails::Reconstruct(
  vtkMIMeshHierarchy* hierarchy, vtkDoubleArray* details)
{
  if (!hierarchy || !details || details->GetNumberOfComponents() != 3 ||
      details->GetNumberOfTuples() != hierarchy->GetNumberOfVertices())
  {
    return nullptr;
  }
  auto positions = vtkSmartPointer<vtkDoubleArray>::New();
  positions->DeepCopy(details); // the base vertices' positions, the others' details
  vtkMIMeshDetails::Propagate(vtkMIMeshDetails::MakeRefinement(hierarchy), 3,
    positions->GetPointer(0), details->GetPointer(0));
  return positions;
}

vtkMIMeshDetails::Refinement vtkMIMeshDetails::MakeRefinement(
  vtkMIMeshHierarchy* hierarchy, const std::vector<vtkIdType>& vertices)
{
  Refinement r;
  const bool all = vertices.empty();
  const vtkIdType n =
    all ? hierarchy->GetNumberOfVertices() : static_cast<vtkIdType>(vertices.size());
  // The set's number of each hierarchy vertex in it.
  std::vector<vtkIdType> local;
  if (!all)
  {
    local.assign(hierarchy->GetNumberOfVertices(), -1);
    for (vtkIdType i = 0; i < n; ++i)
    {
      local[vertices[i]] = i;
    }
  }
  r.Parents.resize(n);
  std::vector<vtkIdType> perLevel;
  std::vector<int> level(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType v = all ? i : vertices[i];
    vtkIdType parents[2];
    hierarchy->GetVertexParents(v, parents);
    for (int j = 0; j < 2; ++j)
    {
      r.Parents[i][j] = parents[j] < 0 || all ? parents[j] : local[parents[j]];
    }
    level[i] = hierarchy->GetVertexLevel(v);
    if (parents[0] >= 0)
    {
      perLevel.resize(std::max<size_t>(perLevel.size(), level[i]), 0);
      ++perLevel[level[i] - 1];
    }
  }
  // The corners opposite each midpoint's edge in the faces that split it.
  std::vector<std::array<vtkIdType, 2>> opposite(hierarchy->GetNumberOfVertices(), { -1, -1 });
  for (vtkIdType f = 0; f < hierarchy->GetNumberOfFaces(); ++f)
  {
    if (hierarchy->GetFaceNumberOfChildren(f) != 4)
    {
      continue;
    }
    vtkIdType c[3];
    hierarchy->GetFaceVertices(f, c);
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType m = hierarchy->FindMidpoint(c[i], c[(i + 1) % 3]);
      auto& o = opposite[m];
      o[o[0] < 0 ? 0 : 1] = c[(i + 2) % 3];
    }
  }
  r.Opposite.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const auto& o = opposite[all ? i : vertices[i]];
    for (int j = 0; j < 2; ++j)
    {
      r.Opposite[i][j] = o[j] < 0 || all ? o[j] : local[o[j]];
    }
  }
  // A counting sort by level: each level's vertices in the set's order.
  r.LevelStart.assign(perLevel.size() + 1, 0);
  for (size_t l = 0; l < perLevel.size(); ++l)
  {
    r.LevelStart[l + 1] = r.LevelStart[l] + perLevel[l];
  }
  r.Order.resize(r.LevelStart.back());
  std::vector<vtkIdType> fill(r.LevelStart.begin(), r.LevelStart.end() - 1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (r.Parents[i][0] >= 0)
    {
      r.Order[fill[level[i] - 1]++] = i;
    }
  }
  return r;
}

void vtkMIMeshDetails::Propagate(
  const Refinement& refinement, int components, double* values, const double* add)
{
  const vtkIdType* order = refinement.Order.data();
  const auto* parents = refinement.Parents.data();
  for (size_t l = 0; l + 1 < refinement.LevelStart.size(); ++l)
  {
    // One level's vertices depend on coarser ones only.
    vtkSMPTools::For(refinement.LevelStart[l], refinement.LevelStart[l + 1],
      [=](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType i = first; i < last; ++i)
        {
          const vtkIdType v = order[i];
          const double* s = values + components * parents[v][0];
          const double* e = values + components * parents[v][1];
          double* out = values + components * v;
          for (int j = 0; j < components; ++j)
          {
            out[j] = 0.5 * (s[j] + e[j]) + (add ? add[components * v + j] : 0.0);
          }
        }
      });
  }
}

namespace
{
double Norm(const double a[3])
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

void Cross(const double a[3], const double b[3], double out[3])
{
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// The frame of vertex v of the refinement on `values`; false when it has none.
bool VertexFrame(
  const vtkMIMeshDetails::Refinement& r, const double* values, vtkIdType v, double frame[9])
{
  const auto& p = r.Parents[v];
  const auto& o = r.Opposite[v];
  if (o[0] < 0)
  {
    return false;
  }
  return vtkMIMeshDetails::EdgeFrame(values + 3 * p[0], values + 3 * p[1], values + 3 * o[0],
    o[1] < 0 ? nullptr : values + 3 * o[1], frame);
}
}

bool vtkMIMeshDetails::EdgeFrame(
  const double s[3], const double e[3], const double c[3], const double* d, double frame[9])
{
  double t[3], u[3], normal[3];
  for (int j = 0; j < 3; ++j)
  {
    t[j] = e[j] - s[j];
    u[j] = c[j] - s[j];
  }
  Cross(t, u, normal); // face (s, e, c)
  if (d)
  {
    // Face (e, s, d): (s - e) x (d - e) = (d - e) x (e - s), oriented like (s, e, c).
    double w[3], n2[3];
    for (int j = 0; j < 3; ++j)
    {
      w[j] = d[j] - e[j];
    }
    Cross(w, t, n2);
    for (int j = 0; j < 3; ++j)
    {
      normal[j] += n2[j];
    }
  }
  const double length = Norm(t);
  if (!(length > 0.0))
  {
    return false;
  }
  double x[3] = { t[0] / length, t[1] / length, t[2] / length };
  const double along = normal[0] * x[0] + normal[1] * x[1] + normal[2] * x[2];
  double y[3] = { normal[0] - along * x[0], normal[1] - along * x[1], normal[2] - along * x[2] };
  const double ny = Norm(y);
  // A normal shorter than a millionth of the squared edge: the faces are degenerate.
  if (!(ny > 1e-6 * length * length))
  {
    return false;
  }
  for (int j = 0; j < 3; ++j)
  {
    y[j] /= ny;
  }
  double z[3];
  Cross(x, y, z);
  for (int j = 0; j < 3; ++j)
  {
    frame[j] = x[j];
    frame[3 + j] = y[j];
    frame[6 + j] = z[j];
  }
  return true;
}

void vtkMIMeshDetails::ToLocalFrames(const Refinement& r, const double* positions, double* local,
  double* world, std::vector<char>& valid)
{
  const vtkIdType n = static_cast<vtkIdType>(r.Parents.size());
  valid.assign(n, 0);
  std::copy(positions, positions + 3 * n, local);
  std::copy(positions, positions + 3 * n, world);
  char* ok = valid.data();
  vtkSMPTools::For(0, n,
    [&r, positions, local, world, ok](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        const auto& p = r.Parents[v];
        if (p[0] < 0)
        {
          continue;
        }
        double D[3], frame[9];
        for (int j = 0; j < 3; ++j)
        {
          D[j] = positions[3 * v + j] - 0.5 * (positions[3 * p[0] + j] + positions[3 * p[1] + j]);
          world[3 * v + j] = local[3 * v + j] = D[j];
        }
        if (VertexFrame(r, positions, v, frame))
        {
          ok[v] = 1;
          for (int i = 0; i < 3; ++i)
          {
            local[3 * v + i] =
              frame[3 * i] * D[0] + frame[3 * i + 1] * D[1] + frame[3 * i + 2] * D[2];
          }
        }
      }
    });
}

void vtkMIMeshDetails::PropagateInLocalFrames(const Refinement& r, double* values,
  const double* localA, const double* worldA, const std::vector<char>& validA, const double* localB,
  const double* worldB, const std::vector<char>& validB, double t)
{
  for (size_t l = 0; l + 1 < r.LevelStart.size(); ++l)
  {
    vtkSMPTools::For(r.LevelStart[l], r.LevelStart[l + 1],
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType i = first; i < last; ++i)
        {
          const vtkIdType v = r.Order[i];
          const auto& p = r.Parents[v];
          double frame[9], D[3];
          const bool local = validA[v] && validB[v] && VertexFrame(r, values, v, frame);
          for (int j = 0; j < 3; ++j)
          {
            D[j] = local ? (1.0 - t) * localA[3 * v + j] + t * localB[3 * v + j]
                         : (1.0 - t) * worldA[3 * v + j] + t * worldB[3 * v + j];
          }
          for (int j = 0; j < 3; ++j)
          {
            const double offset =
              local ? frame[j] * D[0] + frame[3 + j] * D[1] + frame[6 + j] * D[2] : D[j];
            values[3 * v + j] = 0.5 * (values[3 * p[0] + j] + values[3 * p[1] + j]) + offset;
          }
        }
      });
  }
}
