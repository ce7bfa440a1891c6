/**
 * @class   vtkMIMeshReader
 * @brief   reads a surface mesh from OFF, OBJ, PLY, STL or VTP, chosen by file extension
 *
 * The one entry point for input meshes. The extension (case-insensitive) picks the reader:
 * .off vtkMIMeshOFFReader, .obj and .ply parsers of our own (private to this module:
 * vtkMIMeshOBJParser.h, vtkMIMeshPLYParser.h; VTK 9.1's vtkOBJReader and vtkPLYReader crash
 * on malformed files, which cannot be guarded against from outside them), .stl vtkSTLReader,
 * .vtp vtkXMLPolyDataReader. Vertex ids are those of the file (base meshes refer to them), so
 * nothing is merged or cleaned here; STL, which stores no shared vertices, is read with VTK's
 * point merging. The output carries the file name in the field data array
 * vtkMIMeshArrayNames::SourceFile(), which vtkMIMeshCheck uses in its messages.
 *
 * One gate for every format: the file must be a regular file (not a directory, pipe or
 * device); our parsers bound every count by the file's size before allocating and refuse
 * every defect with the line or element; a .vtp file first passes vtkMIMeshVTPCheck.h, which
 * bounds what vtkXMLPolyDataReader will allocate by the file's size; and whatever reader
 * read it, the mesh must have finite coordinates and every cell's ids in range. Errors
 * (unknown extension, missing file, the format reader's own complaint, a file with no faces,
 * a defect of the gate) are reported once, prefixed with the file name, and fail the
 * execution with an empty output.
 *
 * @sa vtkMIMeshOFFReader vtkMIMeshCheck (the stage after) vtkMIMeshPolyDataWriter
 */
#ifndef vtkMIMeshReader_h
#define vtkMIMeshReader_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // for the preloaded mesh

#include <string> // for std::string

class MIMESHIOCORE_EXPORT vtkMIMeshReader : public vtkPolyDataAlgorithm
{
public:
  /// No file name.
  static vtkMIMeshReader* New();
  vtkTypeMacro(vtkMIMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// True when the extension of `fileName` is one this reader knows.
  static bool CanReadFile(const std::string& fileName);

  /// The message of the last failed execution, or empty.
  std::string GetLastError() const { return this->LastError; }

  /**
   * A mesh this reader's FileName was already read into, by a vtkMIMeshReader (for instance
   * inside vtkMIMeshBaseMeshReader, which reads every input of a base file to check it), with
   * the file's Stamp at that time. The next execution passes it on (a shallow copy) instead
   * of reading the file again, if FileName is `fileName` and the file's stamp is still
   * `stamp`; otherwise it reads the file. nullptr: none (the default). Giving another mesh of
   * the same file and stamp does not modify the reader (it is the same content).
   */
  void SetPreloaded(vtkPolyData* mesh, const std::string& fileName, const std::string& stamp);

  /// The identity of a file's contents as the file system tells it (device, inode, size and
  /// modification time), or empty when it cannot be read.
  static std::string Stamp(const std::string& fileName);

protected:
  vtkMIMeshReader();
  ~vtkMIMeshReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName;
  std::string LastError;
  vtkSmartPointer<vtkPolyData> Preloaded;
  std::string PreloadedFile, PreloadedStamp;

private:
  vtkMIMeshReader(const vtkMIMeshReader&) = delete;
  void operator=(const vtkMIMeshReader&) = delete;
};

#endif
