// The fixtures of the parameterization's suites (TestParameterize, TestParameterizeRefusals)
// and of mimesh_benchmark_parameterize: cut meshes of an octahedron whose faces are subdivided
// into n x n triangles, flat, on the unit sphere, jittered or stretched, and the checks run on
// their parameterizations.
#ifndef TestParameterizeFixture_h
#define TestParameterizeFixture_h

#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshParameterize.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

class vtkDataSetAttributes;

namespace mimesh_test
{
using Vec3 = std::array<double, 3>;

enum class Shape
{
  Flat,      ///< the octahedron itself: every patch a flat equilateral triangle
  Sphere,    ///< points projected to the unit sphere
  Jittered,  ///< on the sphere, moved tangentially by up to a fifth of the grid step
  Stretched, ///< on the sphere, x scaled by up to 3 in a random cap
};

const char* ShapeName(Shape s);
const char* WeightName(int w);
double Norm(const Vec3& a);
Vec3 Normalized(const Vec3& a);

// The octahedron's faces, outward: face k has the signs of bits 0, 1, 2 of k on x, y, z;
// vertices 0/1 = +-x, 2/3 = +-y, 4/5 = +-z. Face 0 = (0, 2, 4).
struct Octahedron
{
  int N = 0;
  vtkSmartPointer<vtkPolyData> Cut;
  vtkSmartPointer<vtkPolyData> Base;
  vtkSmartPointer<vtkMIMeshBaseTopology> Topology;
  /// Grid[f][i * (N + 1) + j]: the point at A + i/N (B - A) + j/N (C - A) of face (A, B, C).
  std::vector<std::vector<vtkIdType>> Grid;
  /// Curves[e]: the points of base edge e, from its smaller vertex to its larger.
  std::vector<std::vector<vtkIdType>> Curves;

  vtkIdType At(vtkIdType f, int i, int j) const { return this->Grid[f][i * (this->N + 1) + j]; }
};

Octahedron MakeOctahedron(int n, Shape shape, unsigned seed = 7);

/// A copy of the cut mesh whose arrays can be changed without touching the fixture's.
vtkSmartPointer<vtkPolyData> DeepCopy(vtkPolyData* mesh);
vtkIdTypeArray* Ids(vtkDataSetAttributes* data, const char* name);
/// The cut mesh without the triangles for which `drop(cell)` holds (cell data follows).
vtkSmartPointer<vtkPolyData> WithoutCells(
  vtkPolyData* mesh, const std::function<bool(vtkIdType)>& drop);

struct Parameterized
{
  vtkSmartPointer<vtkMIMeshParameterize> Filter;
  bool Succeeded = false;
  std::vector<std::string> Errors, Warnings;

  vtkPolyData* Output() const { return this->Filter->GetOutput(); }
  vtkIdTypeArray* Face() const
  {
    return Ids(this->Output()->GetPointData(), vtkMIMeshArrayNames::BaseFace());
  }
  vtkDoubleArray* Coordinates() const
  {
    return vtkDoubleArray::SafeDownCast(
      this->Output()->GetPointData()->GetArray(vtkMIMeshArrayNames::BaseCoordinates()));
  }
};

Parameterized Parameterize(vtkPolyData* cut, vtkPolyData* base,
  int weights = vtkMIMeshParameterize::FLOATER_SHAPE_PRESERVING, bool failOnFlips = false,
  int solver = vtkMIMeshParameterize::SOLVER_ITERATIVE, int stretchIterations = -1);

/// Barycentric weights (w0, w1, w2) of (u, v), as the contract defines them.
std::array<double, 3> Weights(const double uv[2]);
/// (w0, w1, w2) of grid node (i, j) of face f, as patch f's own solve put it.
std::array<double, 3> NodeWeights(
  const Parameterized& r, const Octahedron& o, vtkIdType f, int i, int j);
/// The largest difference between patch f's (u, v) and the regular grid's (i / n, j / n).
double DistanceFromGrid(const Parameterized& r, const Octahedron& o, vtkIdType f);
/// Sander et al.'s L2 stretch of patch f's map (1 is the least possible).
double PatchStretch(const Parameterized& r, const Octahedron& o, vtkIdType f);
/// t of a curve point from its coordinates on face f: the weight of the edge's larger vertex.
double CurveT(const vtkMIMeshBaseTopology& topo, vtkIdType f, vtkIdType e, const double uv[2]);
/// The weight of the corner of f that is not on base edge e.
double ThirdWeight(const vtkMIMeshBaseTopology& topo, vtkIdType f, vtkIdType e, const double uv[2]);
/// A refusal: no success, one error, equal to GetLastError, and nothing in the output.
void ExpectRefusal(const Parameterized& r, const std::string& message);

/// The three weightings of eq. (1).
extern const int AllWeights[3];
}

#endif
