// The agreement mode of the correspondence stage (private to MIMesh::FiltersHierarchy; its one
// user is vtkMIMeshOptimizeCorrespondence, whose header describes the method): moves the MIMesh
// vertices over each input S^k (k != the reference) so that the map between the K images of
// every MIMesh triangle has the least symmetric Dirichlet energy, coarse to fine, crossing patch
// boundaries, never adding a folded face.
#ifndef vtkMIMeshAgreeMaps_h
#define vtkMIMeshAgreeMaps_h

#include "vtkMIMeshInputLocator.h" // for InputLocator
#include "vtkType.h"

#include <functional>
#include <string>
#include <vector>

class vtkMIMeshHierarchy;
struct vtkMIMeshLevelCut;

namespace vtkMIMeshAgreeMaps
{
/// What a run did: per level l (1..L) and input k, at (l - 1) * K + k, the faces of cut l that
/// fold on input k (the stage's criterion) before and after; the steps taken.
struct Counts
{
  std::vector<vtkIdType> Initial, Final;
  vtkIdType Steps = 0;
};

/**
 * Runs the agreement mode on `h` (its positions and per-input parameters are changed in
 * place) with `inputs[k]` each input's locator and `levels[l]` the cut of level l (1..L; entry
 * 0 unused). `reference` is the input whose vertices move only to unfold a face. `progress`
 * gets the share done after each level and returns false to stop. Returns the refusal, or
 * empty.
 */
std::string Run(vtkMIMeshHierarchy* h,
  const std::vector<vtkMIMeshInputLocator::InputLocator>& inputs,
  const std::vector<vtkMIMeshLevelCut>& levels, int iterations, int reference, Counts& counts,
  const std::function<bool(double)>& progress);
} // namespace vtkMIMeshAgreeMaps

#endif
