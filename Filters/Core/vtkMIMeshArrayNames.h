/**
 * @class   vtkMIMeshArrayNames
 * @brief   the names of the arrays and field data that the MIMesh stages exchange
 *
 * Stages never include each other: a downstream filter reads the named arrays an upstream
 * one wrote. Every such name is declared here, once, and nowhere else.
 */
#ifndef vtkMIMeshArrayNames_h
#define vtkMIMeshArrayNames_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkObject.h"

class MIMESHFILTERSCORE_EXPORT vtkMIMeshArrayNames : public vtkObject
{
public:
  static vtkMIMeshArrayNames* New();
  vtkTypeMacro(vtkMIMeshArrayNames, vtkObject);

  /// Field data (vtkStringArray, 1 value): the file a mesh was read from.
  static const char* SourceFile() { return "mimesh.SourceFile"; }

  ///@{
  /// Base interpolation mesh (paper section 3.1), as written by vtkMIMeshBaseMeshReader.
  /// Point data, vtkIdTypeArray with K components: the corresponding vertex on each input.
  static const char* CorrespondingVertex() { return "mimesh.CorrespondingVertex"; }
  /// Point data, vtkStringArray: an optional label per base vertex ("nose"), may be empty.
  static const char* VertexName() { return "mimesh.VertexName"; }
  /// Field data, vtkStringArray with K values: absolute paths of the input meshes.
  static const char* InputFiles() { return "mimesh.InputFiles"; }
  /// Field data, vtkIdTypeArray with 4 components (base vertex a, base vertex b, input k,
  /// vertex id on input k): the mid-points of base edge (a, b) on input k, in order from a
  /// to b (paper section 3.2).
  static const char* EdgeMidPoints() { return "mimesh.EdgeMidPoints"; }
  /// Field data, vtkIntArray (1 value): the input whose positions are the points.
  static const char* PositionInput() { return "mimesh.PositionInput"; }
  ///@}

protected:
  vtkMIMeshArrayNames() = default;
  ~vtkMIMeshArrayNames() override = default;

private:
  vtkMIMeshArrayNames(const vtkMIMeshArrayNames&) = delete;
  void operator=(const vtkMIMeshArrayNames&) = delete;
};

#endif
