/**
 * @class   vtkMIMeshParameterCheckerboard
 * @brief   colours a parameterized cut mesh so that one patch shows its parameterization
 *
 * Input: a cut mesh as vtkMIMeshParameterize makes it (cell data PatchId, point data BaseFace
 * and BaseCoordinates) and, on port 1, the base mesh. Output 0: the triangles of patch Patch,
 * with texture coordinates Squares * (u, v), (u, v) being the barycentric coordinates on the
 * patch's base face; vtkMIMeshRenderImage draws such a mesh with a checkerboard texture (one
 * square per unit). Output 1: the other triangles, without arrays (drawn plain). A good
 * parameterization shows even squares, bent smoothly; a flipped one shows torn squares.
 *
 * @sa vtkMIMeshParameterize (the stage before) vtkMIMeshRenderImage (the stage after)
 */
#ifndef vtkMIMeshParameterCheckerboard_h
#define vtkMIMeshParameterCheckerboard_h

#include "MIMeshRenderingOffscreenModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class MIMESHRENDERINGOFFSCREEN_EXPORT vtkMIMeshParameterCheckerboard : public vtkPolyDataAlgorithm
{
public:
  /// Patch 0, 8 squares per side.
  static vtkMIMeshParameterCheckerboard* New();
  vtkTypeMacro(vtkMIMeshParameterCheckerboard, vtkPolyDataAlgorithm);

  /// The base mesh on port 1.
  void SetBaseConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// The patch (base face id) to show. Default 0.
  vtkSetClampMacro(Patch, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(Patch, vtkIdType);
  ///@}

  ///@{
  /// The number of squares along each side of the base triangle (clamped to [1, 1000]).
  /// Default 8.
  vtkSetClampMacro(Squares, int, 1, 1000);
  vtkGetMacro(Squares, int);
  ///@}

protected:
  vtkMIMeshParameterCheckerboard();
  ~vtkMIMeshParameterCheckerboard() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType Patch;
  int Squares;

private:
  vtkMIMeshParameterCheckerboard(const vtkMIMeshParameterCheckerboard&) = delete;
  void operator=(const vtkMIMeshParameterCheckerboard&) = delete;
};

#endif
