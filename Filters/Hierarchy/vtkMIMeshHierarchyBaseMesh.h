/**
 * @class   vtkMIMeshHierarchyBaseMesh
 * @brief   the base interpolation mesh M^0 a MIMesh was fitted over, as the base-mesh reader
 *          gives it
 *
 * Input: a vtkMIMeshHierarchy (vtkMIMeshFit's output or a .mimesh file's). Output: its base
 * mesh as vtkMIMeshBaseMeshReader writes one, so that the stages after that reader (the patch
 * partition, the parameterization) can run again from a MIMesh file alone: the base triangles;
 * the points, each base vertex's position on input 0 (its corner point there); point data
 * CorrespondingVertex (each base vertex's vertex on every input), field data InputFiles,
 * EdgeMidPoints (when the MIMesh has them) and PositionInput (0). The fit keeps all of them
 * with the MIMesh, and the .mimesh file with it.
 *
 * Refusals (one error, GetLastError(), an empty output): no MIMesh; one without the
 * corresponding vertices or the input files (K names and V0 x K ids).
 *
 * @sa vtkMIMeshBaseMeshReader vtkMIMeshHierarchyReader vtkMIMeshPipeline
 */
#ifndef vtkMIMeshHierarchyBaseMesh_h
#define vtkMIMeshHierarchyBaseMesh_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshHierarchyBaseMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkMIMeshHierarchyBaseMesh* New();
  vtkTypeMacro(vtkMIMeshHierarchyBaseMesh, vtkPolyDataAlgorithm);

  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshHierarchyBaseMesh() = default;
  ~vtkMIMeshHierarchyBaseMesh() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string LastError;

private:
  vtkMIMeshHierarchyBaseMesh(const vtkMIMeshHierarchyBaseMesh&) = delete;
  void operator=(const vtkMIMeshHierarchyBaseMesh&) = delete;
};

#endif
