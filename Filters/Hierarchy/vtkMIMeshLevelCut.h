// The tree cut of a MIMesh at one level, as the correspondence stage walks it (private to
// MIMesh::FiltersHierarchy; vtkMIMeshOptimizeCorrespondence is its one user): its conforming
// triangles (vtkMIMeshHierarchy::GetConformingFaces), each triangle's base face, the triangles
// around each vertex, and the vertices made at that level with their rings (counter-clockwise)
// and a colouring in which no two vertices of a colour share a triangle.
#ifndef vtkMIMeshLevelCut_h
#define vtkMIMeshLevelCut_h

#include "vtkType.h"

#include <array>
#include <vector>

class vtkMIMeshHierarchy;

struct vtkMIMeshLevelCut
{
  std::vector<std::array<vtkIdType, 3>> Triangles;
  std::vector<vtkIdType> BaseFace;
  std::vector<vtkIdType> Start, Incident;      // CSR: vertex -> triangles
  std::vector<vtkIdType> Movable;              // the level's vertices (not base vertices)
  std::vector<std::vector<vtkIdType>> Rings;   // counter-clockwise, per Movable
  std::vector<std::vector<vtkIdType>> Colours; // indices into Movable

  /// Fills everything for the cut of `h` at `level`; Movable holds the vertices made at that
  /// level, or with `coarser` also those of the levels above it.
  void Build(vtkMIMeshHierarchy* h, int level, bool coarser = false);
  /// v's neighbours in counter-clockwise order; false when its triangles do not close a fan.
  bool Ring(vtkIdType v, std::vector<vtkIdType>& ring) const;

private:
  void Colour(vtkMIMeshHierarchy* h);
};

#endif
