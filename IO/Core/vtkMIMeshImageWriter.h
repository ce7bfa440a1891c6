/**
 * @class   vtkMIMeshImageWriter
 * @brief   writes an 8-bit RGB image (a normal map) through OpenImageIO: PNG, TGA or EXR
 *
 * Input: a vtkImageData whose scalars are 3 unsigned chars a pixel (vtkMIMeshNormalMapBake's
 * maps, vtkMIMeshRenderImage's pictures), row 0 at the bottom as VTK has it (written at the
 * bottom of the file). The format comes from FileName's extension:
 *
 * - `.png`: 8 bits a channel, or 16 with BitsPerChannel 16 (each value v written as
 *   257 v, so that reading back to 8 bits gives v);
 * - `.tga`: 8 bits, run-length encoded (the paper's "compressed TGA", Table 2);
 * - `.exr`: half floats, v / 255 (the same encoding as the other formats, in [0, 1]), ZIP
 *   compressed.
 *
 * The file is written under a temporary name and renamed into place (vtkMIMeshFileWriter,
 * vtkMIMeshAtomicFile): a failed write leaves none. Refusals (one error, GetLastError(), no
 * file), after vtkMIMeshFileWriter's own: an extension that is none of these; an image that
 * is not 3 unsigned chars a pixel, naming what it is; OpenImageIO's failure to write, with
 * its message.
 *
 * @sa vtkMIMeshImageReader vtkMIMeshNormalMapBake vtkMIMeshFileWriter vtkMIMeshPNGWriter
 */
#ifndef vtkMIMeshImageWriter_h
#define vtkMIMeshImageWriter_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkMIMeshFileWriter.h"

#include <string> // for std::string

class MIMESHIOCORE_EXPORT vtkMIMeshImageWriter : public vtkMIMeshFileWriter
{
public:
  /// No file name, BitsPerChannel 8.
  static vtkMIMeshImageWriter* New();
  vtkTypeMacro(vtkMIMeshImageWriter, vtkMIMeshFileWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Bits a channel of a PNG: 8 or 16 (other values are clamped to the nearer one; TGA is
  /// always 8, EXR half floats). Default 8.
  void SetBitsPerChannel(int bits);
  vtkGetMacro(BitsPerChannel, int);
  ///@}

  /// "png", "tga" or "exr" for a file name with that extension (any case), else "".
  static std::string FormatOf(const std::string& fileName);

protected:
  vtkMIMeshImageWriter();
  ~vtkMIMeshImageWriter() override = default;

  void WriteData() override;

  int BitsPerChannel = 8;

private:
  vtkMIMeshImageWriter(const vtkMIMeshImageWriter&) = delete;
  void operator=(const vtkMIMeshImageWriter&) = delete;
};

#endif
