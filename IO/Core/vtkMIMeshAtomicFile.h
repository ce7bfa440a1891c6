/**
 * @class   vtkMIMeshAtomicFile
 * @brief   writes a file under a temporary name and renames it into place
 *
 * Every writer in this project goes through here, so that a failed or interrupted write
 * never leaves a half-written file under the name the user asked for: the data goes to a
 * temporary file in the same directory (`NAME.tmp.PID.N`), which is renamed over NAME only
 * when it is complete (rename(2) within one file system is atomic). Besides:
 * - a NAME that is a symbolic link is written through: the file it points to is replaced (its
 *   temporary beside it), the link stays;
 * - a file replaced keeps its permission bits (a 600 file stays 600);
 * - a NAME that is a device, a pipe or a socket (/dev/null, /dev/stdout, a FIFO) is written
 *   into instead of replaced, its temporary in the temporary directory ($TMPDIR or /tmp);
 * - SIGINT, SIGTERM and SIGHUP remove the temporaries being written before the process ends
 *   as the signal would have ended it (installed on the first temporary, only where the
 *   signal has its default action: a handler of the host, such as Python's SIGINT, stays);
 * - temporaries of NAME left by a process that no longer runs (SIGKILL) are removed by the
 *   next write of NAME.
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

  /// A fresh temporary name for writing `path` (beside the file it names, or in the temporary
  /// directory for a device), ending in `suffix`; tracked until Commit or Discard.
  static std::string TemporaryName(const std::string& path, const std::string& suffix = "");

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
