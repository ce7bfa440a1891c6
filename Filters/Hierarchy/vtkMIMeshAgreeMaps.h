// The agreement mode of the correspondence stage (private to MIMesh::FiltersHierarchy; its one
// user is vtkMIMeshOptimizeCorrespondence, whose header describes the method): moves the MIMesh
// vertices over each input S^k (k != the reference) so that the map between the K images of
// every MIMesh triangle has the least symmetric Dirichlet energy, coarse to fine, crossing patch
// boundaries, never adding a folded face.
#ifndef vtkMIMeshAgreeMaps_h
#define vtkMIMeshAgreeMaps_h

#include "vtkMIMeshInputLocator.h" // for InputLocator
#include "vtkMIMeshSurfaceWalk.h"  // for Moving, Frame
#include "vtkType.h"

#include <functional>
#include <string>
#include <vector>

class vtkMIMeshHierarchy;
struct vtkMIMeshLevelCut;

namespace vtkMIMeshAgreeMaps
{
/// One face (v, a, b) around a moving vertex v: on each other input j its flattened image's
/// inverse edge matrix and area (scaled), the source of the map to the moving input.
struct Source
{
  double Inverse[4]; // S^-1, row major
  double Area;
};
struct RingFace
{
  vtkIdType A, B, Face;
  std::vector<Source> Sources;
};

/// The faces of cut m around v with each other input's flattened image (scaled).
std::vector<RingFace> Ring(const std::vector<vtkMIMeshSurfaceWalk::Moving>& inputs,
  const vtkMIMeshLevelCut& m, vtkIdType v, int k);

/// The agreement energy of vertex v on input k (the symmetric Dirichlet energy of the maps
/// from the other inputs' images of v's faces) as a function of v's offset in a tangent frame
/// at its place, in the input's scaled units (Moving::Scale); infinite where a face turns over.
struct Distortion
{
  std::vector<RingFace> Faces;
  std::vector<std::array<vtkMIMeshSurfaceWalk::Vec2, 2>> E;
  double operator()(const vtkMIMeshSurfaceWalk::Vec2& p) const;
};
Distortion MakeDistortion(const std::vector<vtkMIMeshSurfaceWalk::Moving>& inputs,
  const vtkMIMeshLevelCut& m, vtkIdType v, int k, const vtkMIMeshSurfaceWalk::Frame& frame);

/// Unfolds v's faces on input k (`before` their fold flags, `folded` how many): towards the
/// place the other inputs give v in its ring (the mean of their mean value weights), the first
/// of the fractions 1, 1/2, ... 1/8 of the way that folds fewer of v's faces and none that did
/// not fold. Returns 1 when v moved.
int Unfold(std::vector<vtkMIMeshSurfaceWalk::Moving>& inputs, const vtkMIMeshLevelCut& m,
  vtkIdType v, const std::vector<vtkIdType>& ring, int k, const std::vector<char>& before,
  int folded);

/**
 * Runs the agreement mode on `h` (its positions and per-input parameters are changed in
 * place) with `inputs[k]` each input's locator and `levels[l]` the cut of level l (1..L; entry
 * 0 unused). `reference` is the input whose vertices move only to unfold a face. `progress`
 * gets the share done after each level and returns false to stop. Returns the refusal, or
 * empty.
 */
std::string Run(vtkMIMeshHierarchy* h,
  const std::vector<vtkMIMeshInputLocator::InputLocator>& inputs,
  const std::vector<vtkMIMeshLevelCut>& levels, int iterations, int reference,
  vtkMIMeshSurfaceWalk::MoveCounts& counts, const std::function<bool(double)>& progress);
} // namespace vtkMIMeshAgreeMaps

#endif
