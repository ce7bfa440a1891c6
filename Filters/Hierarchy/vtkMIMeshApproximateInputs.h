// The approximation mode of the correspondence stage (private to MIMesh::FiltersHierarchy; its
// one user is vtkMIMeshOptimizeCorrespondence, whose header describes the method): moves the
// MIMesh vertices over each input S^k so that the cut's triangles lie closer to S^k (the least
// squares distance from points spread over S^k to the triangles), coarse to fine, crossing
// patch boundaries, never adding a folded face.
#ifndef vtkMIMeshApproximateInputs_h
#define vtkMIMeshApproximateInputs_h

#include "vtkMIMeshInputLocator.h" // for InputLocator
#include "vtkMIMeshSurfaceWalk.h"  // for MoveCounts
#include "vtkType.h"

#include <functional>
#include <string>
#include <vector>

class vtkMIMeshHierarchy;
struct vtkMIMeshLevelCut;

namespace vtkMIMeshApproximateInputs
{

/**
 * Runs the approximation mode on `h` (its positions and per-input parameters are changed in
 * place) with `inputs[k]` each input's locator and `levels[l]` the cut of level l (1..L; entry 0
 * unused), each with its movable vertices. `agreement` weighs the relative change of the
 * agreement energy against that of the distance (0: the distance alone). `progress` gets the share
 * done after each level and returns false to stop. Returns the refusal, or empty.
 */
std::string Run(vtkMIMeshHierarchy* h,
  const std::vector<vtkMIMeshInputLocator::InputLocator>& inputs,
  const std::vector<vtkMIMeshLevelCut>& levels, int iterations, double agreement,
  vtkMIMeshSurfaceWalk::MoveCounts& counts, const std::function<bool(double)>& progress);
} // namespace vtkMIMeshApproximateInputs

#endif
