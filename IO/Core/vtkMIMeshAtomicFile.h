/**
 * @class   vtkMIMeshAtomicFile
 * @brief   writes a file under a temporary name and renames it into place
 *
 * Every writer in this project goes through here, so that a failed or interrupted write
 * never leaves a half-written file under the name the user asked for: the data goes to a
 * temporary file in the same directory (`NAME.tmp.PID.N`), which is renamed over NAME only
 * when it is complete (rename(2) within one file system is atomic). A NAME that is a device
 * or a pipe (/dev/null, /dev/stdout, a FIFO) is written into instead of replaced.
 *
 * @sa vtkMIMeshFileWriter vtkMIMeshBaseMeshWriter vtkMIMeshHierarchyWriter
 */
#ifndef vtkMIMeshAtomicFile_h
#define vtkMIMeshAtomicFile_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class MIMESHIOCORE_EXPORT vtkMIMeshAtomicFile : public vtkObject
{
public:
  static vtkMIMeshAtomicFile* New();
  vtkTypeMacro(vtkMIMeshAtomicFile, vtkObject);

  /// A fresh temporary name beside `path`.
  static std::string TemporaryName(const std::string& path);

  /// Renames `temporary` to `path`; on failure removes `temporary`, sets `error` (when
  /// given) to a message naming `path` and the reason, and returns false.
  static bool Commit(const std::string& temporary, const std::string& path, std::string* error);

  /// Writes `text` under a temporary name beside `path` and commits it. On failure nothing
  /// is left behind, `error` (when given) gets a message naming `path`, and it returns false.
  static bool WriteText(const std::string& path, const std::string& text, std::string* error);

  /// Removes `temporary` if it exists.
  static void Discard(const std::string& temporary);

protected:
  vtkMIMeshAtomicFile() = default;
  ~vtkMIMeshAtomicFile() override = default;

private:
  vtkMIMeshAtomicFile(const vtkMIMeshAtomicFile&) = delete;
  void operator=(const vtkMIMeshAtomicFile&) = delete;
};

#endif
