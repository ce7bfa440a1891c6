/**
 * @class   vtkMIMeshPathWriter
 * @brief   writes interpolation paths as a path file (the format vtkMIMeshPathReader reads)
 *
 * One leg per path set added (AddPaths), in order, each with its targets and, by default,
 * every base vertex's path, straight ones included (offsets [0, 0, 0]): the default set that
 * `mimesh paths` writes for a user to edit. With WriteStraightPaths off only the edited paths
 * are listed. One path a line, with the base vertex's name when SetVertexNames gave one. The
 * file is written through vtkMIMeshAtomicFile (a failed write leaves nothing).
 *
 * Refusals (one error, GetLastError, no file): no file name, no path set, path sets of
 * different base vertex counts, a control offset that is not finite.
 *
 * @sa vtkMIMeshPathReader vtkMIMeshPathSet vtkMIMeshAtomicFile
 */
#ifndef vtkMIMeshPathWriter_h
#define vtkMIMeshPathWriter_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for the path sets

#include <string> // for std::string
#include <vector> // for std::vector

class vtkMIMeshPathSet;

class MIMESHIOCORE_EXPORT vtkMIMeshPathWriter : public vtkObject
{
public:
  /// No file name, no path sets, WriteStraightPaths on.
  static vtkMIMeshPathWriter* New();
  vtkTypeMacro(vtkMIMeshPathWriter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The path file (.json). Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The legs to write, in order.
  void AddPaths(vtkMIMeshPathSet* paths);
  void RemoveAllPaths();
  ///@}

  /// Optional base vertex names (one per base vertex, "" for none), written next to each path.
  void SetVertexNames(const std::vector<std::string>& names) { this->VertexNames = names; }

  ///@{
  /// List the straight paths too (the default set to edit). Default on.
  vtkSetMacro(WriteStraightPaths, vtkTypeBool);
  vtkGetMacro(WriteStraightPaths, vtkTypeBool);
  vtkBooleanMacro(WriteStraightPaths, vtkTypeBool);
  ///@}

  /// Writes the file; false (one error, GetLastError, no file) on a refusal.
  bool Write();

  /// The message of the last failed Write, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshPathWriter();
  ~vtkMIMeshPathWriter() override;

  char* FileName;
  vtkTypeBool WriteStraightPaths;
  std::vector<vtkSmartPointer<vtkMIMeshPathSet>> Legs;
  std::vector<std::string> VertexNames;
  std::string LastError;

private:
  vtkMIMeshPathWriter(const vtkMIMeshPathWriter&) = delete;
  void operator=(const vtkMIMeshPathWriter&) = delete;
};

#endif
