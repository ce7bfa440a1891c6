/**
 * The convex-combination weights lambda_ij of eq. (1) for one interior point's one-ring
 * (private to MIMesh::FiltersCore; vtkMIMeshParameterize is their one user):
 * Floater's shape-preserving weights (Floater 1997, the paper's choice), mean value weights
 * (Floater 2003) and uniform (Tutte) weights.
 */
#ifndef vtkMIMeshRingWeights_h
#define vtkMIMeshRingWeights_h

#include <array>
#include <vector>

namespace vtkMIMeshRingWeights
{
/// The kinds, numbered as vtkMIMeshParameterize::WeightType.
enum Kind
{
  SHAPE_PRESERVING = 0,
  MEAN_VALUE = 1,
  UNIFORM = 2
};

/**
 * The weights of the ring `e` (each neighbour minus the centre, counter-clockwise; at least
 * three) into `w` (one per neighbour, >= 0, summing to 1). False where the requested kind fell
 * back: shape-preserving to mean value where the geodesic polar map has a scaled angle of pi
 * or more (no triangle of the map holds the centre), either to uniform where a weight is not
 * finite (coincident points).
 */
bool Compute(const std::vector<std::array<double, 3>>& e, int kind, std::vector<double>& w);
}

#endif
