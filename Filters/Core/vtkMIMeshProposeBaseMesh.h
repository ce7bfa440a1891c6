/**
 * @class   vtkMIMeshProposeBaseMesh
 * @brief   proposes a base interpolation mesh for K inputs (a starting point to edit by hand)
 *
 * The paper (section 3.1) has the user build the base mesh; this filter proposes one, in two
 * documented, reproducible steps:
 *
 * 1. Simplify the first input S^1 by vertex removal down to TargetVertices vertices:
 *    repeated half-edge collapses (u into v: u disappears, v keeps its position, so the
 *    survivors are a subset of S^1's vertices), cheapest first by the quadric error of v's
 *    position against u's and v's planes (Garland and Heckbert 1997, the paper's [8]). A
 *    collapse is skipped when it would break the link condition (the surface stays a closed
 *    genus-0 manifold), leave a vertex with fewer than 3 neighbours, or turn a face by more
 *    than 90 degrees. The base triangles are the simplified mesh's triangles, oriented as S^1.
 * 2. For every other input S^k, each base vertex takes the vertex of S^k nearest to it after
 *    both meshes are normalised: rotated by the input's Rotation (degrees about x, then y,
 *    then z; default none), then translated and scaled per axis so that the bounding box
 *    becomes [-1, 1]^3. Two base vertices never take the same vertex: the later one (in base
 *    vertex order) takes the nearest free vertex.
 *
 * Input port 0 (repeatable): the K inputs, each a closed genus-0 triangle mesh with the
 * SourceFile field array vtkMIMeshReader writes. Output: a base mesh as
 * vtkMIMeshBaseMeshReader makes it (write it with vtkMIMeshBaseMeshWriter).
 */
#ifndef vtkMIMeshProposeBaseMesh_h
#define vtkMIMeshProposeBaseMesh_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <array>  // for std::array
#include <string> // for std::string
#include <vector> // for std::vector

class MIMESHFILTERSCORE_EXPORT vtkMIMeshProposeBaseMesh : public vtkPolyDataAlgorithm
{
public:
  /// TargetVertices 40, no rotations.
  static vtkMIMeshProposeBaseMesh* New();
  vtkTypeMacro(vtkMIMeshProposeBaseMesh, vtkPolyDataAlgorithm);

  ///@{
  /// Base vertices wanted (at least 4).
  vtkSetClampMacro(TargetVertices, int, 4, 100000);
  vtkGetMacro(TargetVertices, int);
  ///@}

  /// Rotation of input k before normalisation, degrees about x, y, z (applied in that order).
  void SetRotation(int k, double x, double y, double z);

  /// The message of the last failed execution, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshProposeBaseMesh();
  ~vtkMIMeshProposeBaseMesh() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TargetVertices;
  std::vector<std::array<double, 3>> Rotations;
  std::string LastError;

private:
  vtkMIMeshProposeBaseMesh(const vtkMIMeshProposeBaseMesh&) = delete;
  void operator=(const vtkMIMeshProposeBaseMesh&) = delete;
};

#endif
