/**
 * @class   vtkMIMeshLandmarkReader
 * @brief   reads a landmark file: base vertices chosen by hand, one vertex id on each input
 *
 * A landmark names one corresponding vertex on each of K inputs (paper section 3.1: "the
 * user selects a vertex from each input mesh to create a vertex of the base interpolation
 * mesh"). vtkMIMeshProposeBaseMesh::SetLandmarks builds a base mesh whose vertices are
 * exactly the landmarks (`mimesh base ... --landmarks FILE`). The file is JSON (comments
 * allowed), ids 0-based:
 *
 * @code{.json}
 * {
 *   "format": "mimesh-landmarks",
 *   "version": 1,
 *   "inputs": ["meshes/cow.off", "meshes/bull.off"],   // the inputs the ids refer to
 *   "landmarks": [
 *     {"name": "nose", "ids": [1021, 3310], "how": "frontmost vertex of the muzzle"}
 *   ]
 * }
 * @endcode
 *
 * Every landmark has a non-empty, unique name, K integer ids >= 0 and optionally "how" (a
 * string saying how it was found); other keys are refused, as are fewer than 4 landmarks.
 * Ids out of range or shared by two landmarks are found by vtkMIMeshProposeBaseMesh, which
 * has the meshes. Each error names the file and the landmark.
 *
 * @sa vtkMIMeshProposeBaseMesh (which takes the landmarks) vtkMIMeshBaseMeshReader
 */
#ifndef vtkMIMeshLandmarkReader_h
#define vtkMIMeshLandmarkReader_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <string> // for std::string
#include <vector> // for std::vector

class vtkIdTypeArray;
class vtkStringArray;

class MIMESHIOCORE_EXPORT vtkMIMeshLandmarkReader : public vtkObject
{
public:
  /// No file name.
  static vtkMIMeshLandmarkReader* New();
  vtkTypeMacro(vtkMIMeshLandmarkReader, vtkObject);

  ///@{
  /// The landmark file (.json). Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// Reads and checks the file; false with GetLastError() (also raised as an error).
  bool Read();

  /// After Read(): one tuple per landmark, K components (its vertex on each input).
  vtkIdTypeArray* GetIds();
  /// After Read(): one name per landmark.
  vtkStringArray* GetNames();
  /// After Read(): the inputs as the file lists them.
  const std::vector<std::string>& GetInputs() const { return this->Inputs; }

  /**
   * Empty if `files` are the file's inputs in the same order (compared by file name, since
   * the paths may be relative to different directories); otherwise the error that says which
   * input differs.
   */
  std::string CheckInputs(const std::vector<std::string>& files) const;

  /// The message of the last failed Read(), or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshLandmarkReader();
  ~vtkMIMeshLandmarkReader() override;

  char* FileName;
  vtkSmartPointer<vtkIdTypeArray> Ids;
  vtkSmartPointer<vtkStringArray> Names;
  std::vector<std::string> Inputs;
  std::string LastError;

private:
  vtkMIMeshLandmarkReader(const vtkMIMeshLandmarkReader&) = delete;
  void operator=(const vtkMIMeshLandmarkReader&) = delete;
};

#endif
