/**
 * @class   vtkMIMeshPathReader
 * @brief   reads and validates a path file: the interpolation paths of a morph's legs (paper
 *          section 4.2, Fig. 10)
 *
 * A path file holds one path set (vtkMIMeshPathSet) per leg of a key sequence, for the MIMesh
 * of one base mesh; only the edited paths need be listed, every other one is straight. JSON
 * with comments, ids 0-based:
 *
 * @code{.json}
 * {
 *   "format": "mimesh-paths",
 *   "version": 1,
 *   "base_vertices": 84,                     // M^0's vertex count
 *   "legs": [
 *     {"from": 0, "to": 1,                   // targets (input indices)
 *      "paths": [
 *        {"vertex": 7, "name": "ear_left",   // name optional
 *         "c1": [0.0, 0.08, 0.02],           // the inner control points' offsets from the
 *         "c2": [0.0, 0.06, -0.02]}          // straight path's thirds
 *      ]}
 *   ]
 * }
 * @endcode
 *
 * Read() checks the format and version, then, in the file's order, that 'base_vertices' is
 * the MIMesh's (NumberOfBaseVertices, when set), that each leg's 'from' and 'to' are targets
 * of the MIMesh (below NumberOfInputs, when set) and differ, and that each path names a base
 * vertex once per leg, with the name the MIMesh gives that vertex if the path has a name and
 * the MIMesh one (VertexNames, when set: the base mesh's names, which the MIMesh keeps), and
 * has offsets of 3 finite numbers each. The first defect fails the
 * read with one error (vtkErrorMacro, and GetLastError) naming the file, the leg and path, and
 * the defect; nothing is kept then.
 *
 * @sa vtkMIMeshPathWriter vtkMIMeshPathSet vtkMIMeshInterpolate vtkMIMeshBaseMeshReader
 */
#ifndef vtkMIMeshPathReader_h
#define vtkMIMeshPathReader_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for the path sets

#include <string> // for std::string
#include <vector> // for std::vector

class vtkMIMeshPathSet;

class MIMESHIOCORE_EXPORT vtkMIMeshPathReader : public vtkObject
{
public:
  /// No file name, no expectations (NumberOfBaseVertices and NumberOfInputs 0: not checked).
  static vtkMIMeshPathReader* New();
  vtkTypeMacro(vtkMIMeshPathReader, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The path file (.json). Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The MIMesh the paths are for: its base mesh's vertex count and its number of inputs
  /// (vtkMIMeshHierarchy). 0: not checked. Default 0.
  vtkSetClampMacro(NumberOfBaseVertices, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(NumberOfBaseVertices, vtkIdType);
  vtkSetClampMacro(NumberOfInputs, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfInputs, int);
  ///@}

  ///@{
  /// The MIMesh's base vertex names (one per base vertex, "" for a vertex without one), which
  /// a path's optional name must match. Empty (default): names not checked.
  void SetVertexNames(const std::vector<std::string>& names) { this->VertexNames = names; }
  const std::vector<std::string>& GetVertexNames() const { return this->VertexNames; }
  ///@}

  /// Reads the file; false (one error, GetLastError) on the first defect.
  bool Read();

  ///@{
  /// The legs of the last successful Read, in the file's order.
  int GetNumberOfLegs() const { return static_cast<int>(this->Legs.size()); }
  vtkMIMeshPathSet* GetPaths(int leg) const;
  /// The leg from target `from` to target `to`, or null.
  vtkMIMeshPathSet* FindPaths(int from, int to) const;
  ///@}

  /// The message of the last failed Read, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshPathReader();
  ~vtkMIMeshPathReader() override;

  char* FileName;
  vtkIdType NumberOfBaseVertices;
  int NumberOfInputs;
  std::vector<vtkSmartPointer<vtkMIMeshPathSet>> Legs;
  std::vector<std::string> VertexNames;
  std::string LastError;

private:
  vtkMIMeshPathReader(const vtkMIMeshPathReader&) = delete;
  void operator=(const vtkMIMeshPathReader&) = delete;
};

#endif
