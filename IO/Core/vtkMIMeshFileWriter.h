/**
 * @class   vtkMIMeshFileWriter
 * @brief   the base of the writers that hand their input to a VTK format writer, whole
 *          files or none
 *
 * What vtkMIMeshPNGWriter and vtkMIMeshPolyDataWriter share: FileName; Write(), which
 * updates the input and writes it, returning 1 on success and 0 on failure; the refusal
 * rule (vtkMIMeshRefusal: one error message, raised on the writer and kept for
 * GetLastError()); and the atomic write: a subclass's WriteData has the format writer write
 * to a temporary name beside FileName (vtkMIMeshAtomicFile::TemporaryName), with that
 * writer's own errors silenced, and CommitFile() renames it into place, or removes it and
 * refuses with "FILE: cannot write the file". A failed write leaves no file behind.
 *
 * Refusals, in the order they are checked: "No file name given."; "FILE: no NOUN to write"
 * (no input connection); "FILE: no NOUN to write (the pipeline above failed)" (the input is
 * missing or has no points), NOUN being the subclass's "image" or "mesh".
 *
 * @sa vtkMIMeshAtomicFile vtkMIMeshRefusal vtkMIMeshPNGWriter vtkMIMeshPolyDataWriter
 */
#ifndef vtkMIMeshFileWriter_h
#define vtkMIMeshFileWriter_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkDataObject;
class vtkDataSet;
class vtkImageData;
class vtkUnsignedCharArray;

class MIMESHIOCORE_EXPORT vtkMIMeshFileWriter : public vtkWriter
{
public:
  vtkTypeMacro(vtkMIMeshFileWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write. Default none (Write() refuses).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// Updates the input and writes it; 1 on success, 0 on failure (see GetLastError).
  int Write() override;

  /// The message of the last failed write, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  /// `dataType` is the input's required type ("vtkImageData"), `noun` names it in messages
  /// ("image").
  vtkMIMeshFileWriter(const char* dataType, const char* noun);
  ~vtkMIMeshFileWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  /// For WriteData: the input, or null, after refusing, when it is missing or has no points.
  vtkDataSet* GetInputToWrite();
  /// For WriteData of a subclass whose input is no vtkDataSet: the input (null when missing:
  /// the subclass refuses, e.g. with RefuseMissingInput).
  vtkDataObject* GetInputObjectToWrite();
  /// Refuses with "FILE: no NOUN to write (the pipeline above failed)".
  void RefuseMissingInput();
  /// For WriteData: silences `formatWriter`'s errors (its complaint becomes this writer's
  /// one message).
  static void Silence(vtkObject* formatWriter);
  /// For WriteData: renames `temporary` to FileName when `written`; otherwise, or when the
  /// rename fails, removes it and refuses, with the reason: the directory's (missing, not a
  /// directory, not writable) or else `why` (the format writer's, when it gives one). Returns
  /// whether the file is in place.
  bool CommitFile(bool written, const std::string& temporary, const std::string& why = "");
  /// Raises and keeps `message` (vtkMIMeshRefusal::Refuse); returns 0.
  int Refuse(const std::string& message);
  /// For WriteData of an image writer: `image`'s 8-bit pixels when they have between
  /// `fewest` and `most` channels and the image is one slice; else null, after refusing
  /// with "FILE: the image is not 8-bit `what` (its scalars)".
  vtkUnsignedCharArray* GetPixelsToWrite(
    vtkImageData* image, int fewest, int most, const std::string& what);
  /// For WriteData of an image writer: writes `pixels` (GetPixelsToWrite's, of `image`) as
  /// `format` with `bits` per channel (vtkMIMeshImageFiles::Write) to a temporary file beside
  /// FileName, named in `temporary` for CommitFile. Returns whether it did; `why` says why not.
  bool WriteImageToTemporary(vtkImageData* image, vtkUnsignedCharArray* pixels,
    const std::string& format, int bits, std::string& temporary, std::string& why);

  char* FileName;
  std::string LastError;

private:
  const std::string DataType;
  const std::string Noun;
  bool InputChecked = false;

  vtkMIMeshFileWriter(const vtkMIMeshFileWriter&) = delete;
  void operator=(const vtkMIMeshFileWriter&) = delete;
};

#endif
