/**
 * @class   vtkMIMeshPolyDataWriter
 * @brief   writes a mesh (.vtp, .obj, .ply, .stl or .off by extension) whole or not at all
 *
 * Input: a vtkPolyData. The extension of FileName (case-insensitive) picks the format:
 * .vtp (vtkXMLPolyDataWriter) keeps every array; .obj, .ply and .stl (VTK's writers) and
 * .off (ASCII, 17 significant digits, the polygons) keep geometry and faces (and what the
 * format itself stores). The data goes to a temporary name beside FileName and is renamed
 * into place only when complete (vtkMIMeshFileWriter, vtkMIMeshAtomicFile). Write() returns
 * 1 on success, 0 on failure with one error, kept in GetLastError(), naming the file; an
 * unknown extension is refused: "FILE: unknown mesh format 'EXT', expected .vtp, .obj,
 * .ply, .stl or .off".
 *
 * @sa vtkMIMeshFileWriter vtkMIMeshReader vtkMIMeshExtractLevel vtkMIMeshBlend
 */
#ifndef vtkMIMeshPolyDataWriter_h
#define vtkMIMeshPolyDataWriter_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkMIMeshFileWriter.h"

class MIMESHIOCORE_EXPORT vtkMIMeshPolyDataWriter : public vtkMIMeshFileWriter
{
public:
  /// No file name.
  static vtkMIMeshPolyDataWriter* New();
  vtkTypeMacro(vtkMIMeshPolyDataWriter, vtkMIMeshFileWriter);

protected:
  vtkMIMeshPolyDataWriter();
  ~vtkMIMeshPolyDataWriter() override = default;

  void WriteData() override;

private:
  vtkMIMeshPolyDataWriter(const vtkMIMeshPolyDataWriter&) = delete;
  void operator=(const vtkMIMeshPolyDataWriter&) = delete;
};

#endif
