/**
 * @class   vtkMIMeshHierarchyReader
 * @brief   reads and validates a .mimesh file into a MIMesh (vtkMIMeshHierarchy)
 *
 * Reads what vtkMIMeshHierarchyWriter writes, in either encoding (the header line says which):
 *
 * Binary (little-endian), after the line `MIMESH 1 binary`: u64 payload size, u64 FNV-1a
 * checksum of the payload, then the payload: u32 K, base vertices V0, base faces F0, splits
 * S, vertices V, position bytes (4 or 8), attributes A; F0 x 3 u32 base triangles; S u32
 * split faces; K x V x 3 positions; A attributes (u32 name length + name, u32 type 'd', 'i'
 * or 's', u32 components, u64 tuples, then the values: doubles, int64s, or per string a u32
 * length and the bytes).
 *
 * Text, after the line `MIMESH 1 text`: `inputs K`, `base_vertices V0`, `base_faces F0`,
 * `splits S`, `vertices V`, then `triangles` and F0 lines, `split_faces` and S ids,
 * `positions k` and V lines of x y z for each k, `attribute "NAME" TYPE COMPONENTS TUPLES`
 * and its values (strings JSON-quoted), and `end`.
 *
 * What is validated, each failure one error naming the file and the element, and an empty
 * output; no count is used to allocate before it is checked against the file's size:
 * - the header (a foreign file, an unknown version or encoding);
 * - binary: the payload size against the file size (truncated or extended), the checksum
 *   (corrupt), and every section's bounds;
 * - text: every keyword, number and count, and nothing after `end`;
 * - the base triangles (ids in range; a closed, consistently oriented manifold: the
 *   hierarchy's own check);
 * - each split: the face exists and is a leaf when its turn comes; the vertex count that the
 *   splits make equals V;
 * - every position finite;
 * - attributes: a known type, tuples x components values; InputFiles has K names;
 * - the input files exist (names relative to the .mimesh file's directory) and, where the
 *   file records their sizes and content hashes (mimesh.InputSizes, mimesh.InputHashes, which
 *   vtkMIMeshHierarchyWriter writes), are the files the MIMesh was built from, unless
 *   CheckInputFiles is off (what reads only the MIMesh, such as extracting a level, needs no
 *   input).
 *
 * Output: the vtkMIMeshHierarchy, with every attribute as a field array (InputFiles with the
 * resolved paths).
 *
 * @sa vtkMIMeshHierarchyWriter vtkMIMeshHierarchy vtkMIMeshExtractLevel (the stage after)
 */
#ifndef vtkMIMeshHierarchyReader_h
#define vtkMIMeshHierarchyReader_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkDataObjectAlgorithm.h"

#include <string> // for std::string

class vtkMIMeshHierarchy;

class MIMESHIOCORE_EXPORT vtkMIMeshHierarchyReader : public vtkDataObjectAlgorithm
{
public:
  /// No file name; input files are checked.
  static vtkMIMeshHierarchyReader* New();
  vtkTypeMacro(vtkMIMeshHierarchyReader, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .mimesh file to read. Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Whether the inputs of MIMesh `h` (its InputFiles) are there and, where its file recorded
   * their sizes and content hashes, are the files it was built from: an empty string, or the
   * first defect ("input 1, /x/bull.off, has changed since the MIMesh was built (...)").
   */
  static std::string CheckInputs(vtkMIMeshHierarchy* h);

  /// Refuse a file whose input meshes are missing or changed since it was written (CheckInputs).
  /// Default on.
  vtkSetMacro(CheckInputFiles, vtkTypeBool);
  vtkGetMacro(CheckInputFiles, vtkTypeBool);
  vtkBooleanMacro(CheckInputFiles, vtkTypeBool);
  ///@}

  /// The output (after Update()).
  vtkMIMeshHierarchy* GetOutput();

  /// The message of the last failed read, or empty.
  std::string GetLastError() const { return this->LastError; }
  /// "binary" or "text", from the last file read.
  std::string GetEncoding() const { return this->Encoding; }
  /// Bytes of the last file read.
  vtkTypeInt64 GetFileSize() const { return this->FileSize; }

protected:
  vtkMIMeshHierarchyReader();
  ~vtkMIMeshHierarchyReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName;
  vtkTypeBool CheckInputFiles;
  std::string LastError;
  std::string Encoding;
  vtkTypeInt64 FileSize = 0;

private:
  vtkMIMeshHierarchyReader(const vtkMIMeshHierarchyReader&) = delete;
  void operator=(const vtkMIMeshHierarchyReader&) = delete;
};

#endif
