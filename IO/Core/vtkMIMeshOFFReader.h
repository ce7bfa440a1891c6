/**
 * @class   vtkMIMeshOFFReader
 * @brief   reads Object File Format meshes (OFF, COFF, NOFF, STOFF and combinations)
 *
 * VTK 9.1 has no OFF reader. This one reads the ASCII variants of the Geomview format:
 * the keyword (`[ST][C][N]OFF`, on its own or followed by the counts), the counts
 * `nV nF nE`, nV vertex lines (x y z, then normals, colours and texture coordinates as the
 * keyword says) and nF face lines (`n i1 ... in`, then an optional colour). `#` starts a
 * comment. Vertex colours (COFF) become the RGBA point array "Colors"; polygons with more
 * than three vertices are kept as they are (vtkMIMeshCheck triangulates them).
 *
 * Errors name the file, the line and the element: a bad keyword (binary OFF, 4OFF and
 * nOFF are refused), counts that are negative or larger than the file can hold, a vertex
 * with missing or non-finite coordinates, a face with fewer than three vertices or an id
 * out of range, and a file that ends early. The output is then empty and the execution
 * fails. Counts are checked against the file's size before anything is allocated.
 *
 * @sa vtkMIMeshReader (which picks it for .off) vtkMIMeshPolyDataWriter (which writes .off)
 */
#ifndef vtkMIMeshOFFReader_h
#define vtkMIMeshOFFReader_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class MIMESHIOCORE_EXPORT vtkMIMeshOFFReader : public vtkPolyDataAlgorithm
{
public:
  /// No file name.
  static vtkMIMeshOFFReader* New();
  vtkTypeMacro(vtkMIMeshOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkMIMeshOFFReader();
  ~vtkMIMeshOFFReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName;

private:
  vtkMIMeshOFFReader(const vtkMIMeshOFFReader&) = delete;
  void operator=(const vtkMIMeshOFFReader&) = delete;
};

#endif
