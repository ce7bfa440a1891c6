/**
 * @class   vtkMIMeshBaseMeshReader
 * @brief   reads and fully validates a base interpolation mesh file (paper section 3.1)
 *
 * The base interpolation mesh M^0 is a coarse closed genus-0 triangle mesh whose every
 * vertex names one corresponding vertex on each of K >= 2 input meshes S^1..S^K. It lives
 * in a human-editable JSON file (ids are 0-based, as in OFF files):
 *
 * @code{.json}
 * {
 *   "format": "mimesh-base",
 *   "version": 1,
 *   "inputs": ["cow.off", "bull.off"],          // relative to this file, or absolute
 *   "vertices": [
 *     {"name": "nose", "ids": [1021, 3310]},    // one vertex id per input
 *     [17, 452]                                  // the same without a name
 *   ],
 *   "triangles": [[0, 1, 2], [0, 2, 3]],        // consistently oriented
 *   "midpoints": [                               // optional (paper section 3.2)
 *     {"edge": [0, 1], "input": 1, "vertices": [880, 1203]}  // in order from 0 to 1
 *   ]
 * }
 * @endcode
 *
 * The reader reads every input (vtkMIMeshReader) and checks it (vtkMIMeshCheck), then
 * checks that K is the same everywhere, that every id is in range, that no two base vertices
 * sit on the same input vertex, that the triangles are valid, consistently oriented and form
 * a closed, manifold, connected genus-0 surface using every base vertex, and that each
 * mid-point lies on a base edge, on an existing input vertex that is no base corner. The
 * first problem fails the execution with one error naming the file and the vertex, triangle,
 * edge or input concerned. Last, unless CheckLandmarks is off, vtkMIMeshCheckLandmarks
 * compares the corresponding vertices across the inputs: a mirrored input, a swapped pair or a
 * base edge that is clearly implausible (a landmark on another limb) is refused the same way,
 * and stretched base edges are warned about (one warning each, the file name first).
 *
 * Output: a vtkPolyData of the base triangles whose points are the corresponding vertices'
 * positions on input PositionInput, with the arrays named in vtkMIMeshArrayNames:
 * CorrespondingVertex and VertexName (point data), InputFiles, EdgeMidPoints and
 * PositionInput (field data).
 *
 * @sa vtkMIMeshBaseMeshWriter vtkMIMeshReader vtkMIMeshCheck vtkMIMeshBaseTopology
 * vtkMIMeshPatchPartition (the stage after) vtkMIMeshProposeBaseMesh vtkMIMeshCheckLandmarks
 */
#ifndef vtkMIMeshBaseMeshReader_h
#define vtkMIMeshBaseMeshReader_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include "vtkSmartPointer.h" // for the inputs read

#include <string> // for std::string
#include <vector> // for std::vector

class MIMESHIOCORE_EXPORT vtkMIMeshBaseMeshReader : public vtkPolyDataAlgorithm
{
public:
  /// No file name, PositionInput 0, CheckLandmarks on.
  static vtkMIMeshBaseMeshReader* New();
  vtkTypeMacro(vtkMIMeshBaseMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The base-mesh file (.json). Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Which input's positions become the output points (0-based). Default 0.
  vtkSetClampMacro(PositionInput, int, 0, VTK_INT_MAX);
  vtkGetMacro(PositionInput, int);
  ///@}

  ///@{
  /// Whether the corresponding vertices are checked for sense across the inputs
  /// (vtkMIMeshCheckLandmarks) after the file itself. Default on.
  vtkSetMacro(CheckLandmarks, vtkTypeBool);
  vtkGetMacro(CheckLandmarks, vtkTypeBool);
  vtkBooleanMacro(CheckLandmarks, vtkTypeBool);
  ///@}

  /// The message of the last failed execution, or empty.
  std::string GetLastError() const { return this->LastError; }

  /// Of the last execution that read the inputs: input k as vtkMIMeshReader read it, its file
  /// and the file's vtkMIMeshReader::Stamp before it was read (for
  /// vtkMIMeshReader::SetPreloaded, so that a pipeline reads each input once); nullptr and
  /// empty strings for another k.
  vtkPolyData* GetInputMesh(int k) const;
  std::string GetInputFile(int k) const;
  std::string GetInputStamp(int k) const;

protected:
  vtkMIMeshBaseMeshReader();
  ~vtkMIMeshBaseMeshReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName;
  int PositionInput;
  vtkTypeBool CheckLandmarks;
  std::string LastError;
  struct ReadInput
  {
    vtkSmartPointer<vtkPolyData> Mesh;
    std::string File, Stamp;
  };
  std::vector<ReadInput> InputsRead;

private:
  vtkMIMeshBaseMeshReader(const vtkMIMeshBaseMeshReader&) = delete;
  void operator=(const vtkMIMeshBaseMeshReader&) = delete;
};

#endif
