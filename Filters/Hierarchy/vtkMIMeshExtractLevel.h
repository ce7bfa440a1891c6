/**
 * @class   vtkMIMeshExtractLevel
 * @brief   one level M^L of a MIMesh as a plain vtkPolyData carrying all K positions
 *
 * Input: a vtkMIMeshHierarchy (vtkMIMeshFit's output). Output: the faces of level L
 * (vtkMIMeshHierarchy::GetLevelFaces) as triangles, oriented like the base mesh and so like
 * the inputs, on the vertices they use, renumbered 0..V_L-1 in hierarchy order (for a
 * uniform fit, the first V_L hierarchy vertices: those of levels 0..L). Every edge is in
 * exactly two faces (the quad-trees are complete to level L), so the mesh is a closed
 * manifold like M^0. Arrays (names in vtkMIMeshArrayNames):
 *
 * - points: the positions on input Target;
 * - point data Position(k), k = 0..K-1 (vtkDoubleArray, 3 components): the positions on
 *   every input, what vtkMIMeshBlend blends (eq. (6)). Position(Target) is the points' own
 *   array;
 * - point data BaseFace and BaseCoordinates: each vertex's place on M^0 (the parameter);
 *   HierarchyVertex: its id in the hierarchy;
 * - cell data PatchId: the base face each face lies in;
 * - field data Level and PositionInput (= Target).
 *
 * Nothing is recomputed to change the level or target: the positions are the fit's.
 * A level beyond the hierarchy's complete level, or a target that is not one of its
 * inputs, is refused with an error and an empty output.
 */
#ifndef vtkMIMeshExtractLevel_h
#define vtkMIMeshExtractLevel_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshExtractLevel : public vtkPolyDataAlgorithm
{
public:
  /// Level 0, Target 0.
  static vtkMIMeshExtractLevel* New();
  vtkTypeMacro(vtkMIMeshExtractLevel, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The subdivision level L to extract (0 = the base mesh). Default 0.
  vtkSetClampMacro(Level, int, 0, VTK_INT_MAX);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /// The input k whose positions are the output's points. Default 0.
  vtkSetClampMacro(Target, int, 0, VTK_INT_MAX);
  vtkGetMacro(Target, int);
  ///@}

  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshExtractLevel();
  ~vtkMIMeshExtractLevel() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Level;
  int Target;
  std::string LastError;

private:
  vtkMIMeshExtractLevel(const vtkMIMeshExtractLevel&) = delete;
  void operator=(const vtkMIMeshExtractLevel&) = delete;
};

#endif
