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
 * An OBJ with a NormalMapFileName: its texture coordinates (the active TCoords, e.g.
 * vtkMIMeshExtractLevel's atlas coordinates) are written as `vt` lines, as vtkOBJWriter does,
 * and the OBJ names a material file beside it (`mtllib STEM.mtl`, `usemtl mimesh_normal_map`)
 * that holds one material whose `norm` map is NormalMapFileName, as given (relative to the
 * OBJ's directory, or absolute): an object-space normal map in the mesh's frame, RGB =
 * (n + 1) / 2 (vtkMIMeshNormalMapBake). The material file is written atomically too, before
 * the OBJ is put in place.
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

  ///@{
  /// For an OBJ: the normal map its material file names (see the class doc). Default none.
  vtkSetStringMacro(NormalMapFileName);
  vtkGetStringMacro(NormalMapFileName);
  ///@}

protected:
  vtkMIMeshPolyDataWriter();
  ~vtkMIMeshPolyDataWriter() override;

  void WriteData() override;
  /// The OBJ's material: prepends its lines to `temporary` and writes the material file.
  bool AddMaterial(const std::string& temporary);

  char* NormalMapFileName = nullptr;

private:
  vtkMIMeshPolyDataWriter(const vtkMIMeshPolyDataWriter&) = delete;
  void operator=(const vtkMIMeshPolyDataWriter&) = delete;
};

#endif
