/**
 * @class   vtkMIMeshPNGWriter
 * @brief   writes a PNG without ever leaving a half-written file
 *
 * Input: a vtkImageData (8-bit, 1 to 4 channels: RGB or RGBA as vtkMIMeshRenderImage and
 * vtkMIMeshChartImage make it). OpenImageIO (vtkMIMeshImageFiles) writes it to a temporary
 * name beside FileName, which is renamed into place only when complete (vtkMIMeshFileWriter,
 * vtkMIMeshAtomicFile), whatever FileName's extension. Write() returns 1 on success, 0 on
 * failure with one error, kept in GetLastError(), naming the file.
 *
 * @sa vtkMIMeshFileWriter vtkMIMeshRenderImage vtkMIMeshChartImage vtkMIMeshImageCompare
 * vtkMIMeshImageFiles
 */
#ifndef vtkMIMeshPNGWriter_h
#define vtkMIMeshPNGWriter_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkMIMeshFileWriter.h"

class MIMESHIOCORE_EXPORT vtkMIMeshPNGWriter : public vtkMIMeshFileWriter
{
public:
  /// No file name.
  static vtkMIMeshPNGWriter* New();
  vtkTypeMacro(vtkMIMeshPNGWriter, vtkMIMeshFileWriter);

protected:
  vtkMIMeshPNGWriter();
  ~vtkMIMeshPNGWriter() override = default;

  void WriteData() override;

private:
  vtkMIMeshPNGWriter(const vtkMIMeshPNGWriter&) = delete;
  void operator=(const vtkMIMeshPNGWriter&) = delete;
};

#endif
