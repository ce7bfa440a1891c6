/**
 * @class   vtkMIMeshReader
 * @brief   reads a surface mesh from OFF, OBJ, PLY, STL or VTP, chosen by file extension
 *
 * The one entry point for input meshes. The extension (case-insensitive) picks
 * vtkMIMeshOFFReader (.off), vtkOBJReader (.obj), vtkPLYReader (.ply), vtkSTLReader (.stl)
 * or vtkXMLPolyDataReader (.vtp). Vertex ids are those of the file (base meshes refer to
 * them), so nothing is merged or cleaned here; STL, which stores no shared vertices, is read
 * with VTK's point merging. The output carries the file name in the field data array
 * vtkMIMeshArrayNames::SourceFile(), which vtkMIMeshCheck uses in its messages.
 *
 * Errors (unknown extension, missing file, the format reader's own complaint, a file
 * with no faces) are reported once, prefixed with the file name, and fail the execution.
 *
 * @sa vtkMIMeshOFFReader vtkMIMeshCheck (the stage after) vtkMIMeshPolyDataWriter
 */
#ifndef vtkMIMeshReader_h
#define vtkMIMeshReader_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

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

protected:
  vtkMIMeshReader();
  ~vtkMIMeshReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName;
  std::string LastError;

private:
  vtkMIMeshReader(const vtkMIMeshReader&) = delete;
  void operator=(const vtkMIMeshReader&) = delete;
};

#endif
