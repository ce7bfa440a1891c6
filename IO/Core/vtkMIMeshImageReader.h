/**
 * @class   vtkMIMeshImageReader
 * @brief   reads an RGB image (a normal map) through OpenImageIO into 8-bit RGB
 *
 * Reads any format OpenImageIO reads (the maps vtkMIMeshImageWriter writes: PNG of 8 or 16
 * bits, TGA, EXR) into a vtkImageData of 3 unsigned chars a pixel, the scalars, named
 * vtkMIMeshArrayNames::NormalMap(), with the file's bottom row as row 0 (VTK's order): 16-bit
 * values are rounded to 8 bits, floats in [0, 1] to round(255 v) (clamped). GetFormat() gives
 * OpenImageIO's name of the format read and GetCompression() its compression ("rle" for a
 * run-length encoded TGA).
 *
 * Refusals (one error, GetLastError(), an empty output), naming the file: no file name; a
 * file that does not exist; one OpenImageIO cannot read (with its message); an image that is
 * not RGB (its number of channels named: a normal map has three).
 *
 * @sa vtkMIMeshImageWriter vtkMIMeshNormalMapBake
 */
#ifndef vtkMIMeshImageReader_h
#define vtkMIMeshImageReader_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <string> // for std::string

class MIMESHIOCORE_EXPORT vtkMIMeshImageReader : public vtkImageAlgorithm
{
public:
  /// No file name.
  static vtkMIMeshImageReader* New();
  vtkTypeMacro(vtkMIMeshImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The image file. Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Of the last file read: OpenImageIO's format name ("png", "targa", "openexr") and the
  /// file's compression attribute (may be empty).
  std::string GetFormat() const { return this->Format; }
  std::string GetCompression() const { return this->Compression; }
  ///@}

  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshImageReader();
  ~vtkMIMeshImageReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  std::string Format;
  std::string Compression;
  std::string LastError;

private:
  vtkMIMeshImageReader(const vtkMIMeshImageReader&) = delete;
  void operator=(const vtkMIMeshImageReader&) = delete;
};

#endif
