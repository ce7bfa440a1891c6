/**
 * @class   vtkMIMeshHierarchyWriter
 * @brief   writes a MIMesh (vtkMIMeshHierarchy) as a .mimesh file (paper section 4.2)
 *
 * The file keeps what cannot be derived and nothing else: faces are implicit, given by the
 * base mesh M^0 and the subdivision structure (which faces were split, in the order their
 * children were made, so that replaying the splits gives the same face and vertex ids);
 * vertex parameters are implicit too (midpoints of midpoints). It holds:
 * - a versioned header line, `MIMESH 1 binary` or `MIMESH 1 text`;
 * - the counts: inputs K, base vertices and faces, splits, vertices;
 * - the base triangles, the split faces;
 * - the K position sets, 3 numbers per vertex each (float, or double with DoublePrecision);
 * - every field array of the MIMesh as a named attribute (numbers as doubles or 64-bit
 *   integers, or strings): among them the input file names (InputFiles, written relative to
 *   the file's directory) and the base vertices' CorrespondingVertex ids;
 * - the inputs' provenance: the size in bytes (mimesh.InputSizes) and a content hash
 *   (mimesh.InputHashes: 64-bit FNV-1a of the file, 16 hex digits) of each input file as it
 *   is when the MIMesh is written, or, for a MIMesh read from a file, as that file recorded
 *   them (re-writing never blesses an input that changed); not written when an input cannot
 *   be read. vtkMIMeshHierarchyReader::CheckInputs compares them with the files.
 *
 * BINARY (the default) is little-endian: after the header line, the payload's size and a
 * 64-bit FNV-1a checksum of it, then the payload; a truncated or corrupt file is refused by
 * the reader before anything is built from it. TEXT is the same content, one element per
 * line, readable and editable (no checksum). See vtkMIMeshHierarchyReader for the exact
 * layout and for what is validated.
 *
 * Only 4-to-1 splits are written (format version 1); a face with another number of
 * children is refused. Writing goes to a temporary name and is renamed into place
 * (vtkMIMeshAtomicFile), so a failed write leaves no partial file.
 *
 * @sa vtkMIMeshHierarchyReader vtkMIMeshHierarchy vtkMIMeshFit (the stage before)
 */
#ifndef vtkMIMeshHierarchyWriter_h
#define vtkMIMeshHierarchyWriter_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkMIMeshHierarchy;

class MIMESHIOCORE_EXPORT vtkMIMeshHierarchyWriter : public vtkWriter
{
public:
  /// No file name, binary, single precision positions.
  static vtkMIMeshHierarchyWriter* New();
  vtkTypeMacro(vtkMIMeshHierarchyWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Encodings
  {
    BINARY = 0,
    TEXT = 1
  };

  ///@{
  /// The .mimesh file to write. Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// BINARY (compact, checksummed) or TEXT (readable; see the class doc). Default BINARY.
  vtkSetClampMacro(Encoding, int, BINARY, TEXT);
  vtkGetMacro(Encoding, int);
  void SetEncodingToBinary() { this->SetEncoding(BINARY); }
  void SetEncodingToText() { this->SetEncoding(TEXT); }
  ///@}

  ///@{
  /// Positions as doubles (exact) instead of floats (half the size). Default off.
  vtkSetMacro(DoublePrecision, vtkTypeBool);
  vtkGetMacro(DoublePrecision, vtkTypeBool);
  vtkBooleanMacro(DoublePrecision, vtkTypeBool);
  ///@}

  /// Writes the file; 1 on success, 0 on failure (see GetLastError).
  int Write() override;

  /// The message of the last failed write, or empty.
  std::string GetLastError() const { return this->LastError; }
  /// Bytes of the last file written.
  vtkTypeInt64 GetNumberOfBytesWritten() const { return this->BytesWritten; }

protected:
  vtkMIMeshHierarchyWriter();
  ~vtkMIMeshHierarchyWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName;
  int Encoding;
  vtkTypeBool DoublePrecision;
  std::string LastError;
  vtkTypeInt64 BytesWritten = 0;

private:
  vtkMIMeshHierarchyWriter(const vtkMIMeshHierarchyWriter&) = delete;
  void operator=(const vtkMIMeshHierarchyWriter&) = delete;
};

#endif
