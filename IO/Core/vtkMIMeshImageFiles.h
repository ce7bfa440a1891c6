/**
 * @file    vtkMIMeshImageFiles.h
 * @brief   the project's image files through OpenImageIO, loaded on first use
 *
 * Every image file MIMesh writes, reads or compares goes through OpenImageIO (the normal maps,
 * the rendered pictures, the baselines of the image tests). OpenImageIO brings about 260 shared
 * libraries, whose loading takes about 0.4 s: linked into MIMesh::IOCore it made every program
 * and every `import mimesh` start that much slower, also those that never touch an image. So
 * the calls to OpenImageIO live in a library of their own, libMIMeshOpenImageIO.so beside
 * libMIMeshIOCore, which these functions load (dlopen) the first time one of them is called,
 * from any thread. If it cannot be loaded, each function fails with an error that says why.
 *
 * Pixels are 8 bits a channel, rows in VTK's order (row 0 at the bottom; files store the top
 * row first), channels interleaved.
 *
 * @sa vtkMIMeshImageWriter vtkMIMeshImageReader vtkMIMeshPNGWriter vtkMIMeshGLTFWriter
 * vtkMIMeshImageCompare
 */
#ifndef vtkMIMeshImageFiles_h
#define vtkMIMeshImageFiles_h

#include "MIMeshIOCoreModule.h" // for export macro

#include <string> // for std::string
#include <vector> // for std::vector

namespace vtkMIMeshImageFiles
{
/// Writes `pixels` (width x height, 1 to 4 channels) to `file` (any name: a temporary one) in
/// `format`: "png" with 8 or (bitsPerChannel 16) 16 bits a channel, "tga" run-length encoded
/// as in the paper, "exr" in half floats with zip compression. False with `error` on failure:
/// "OpenImageIO cannot write it (...)" for a format it has no writer for, else "cannot write
/// the file (...)", with OpenImageIO's words.
MIMESHIOCORE_EXPORT bool Write(const std::string& format, const std::string& file,
  const unsigned char* pixels, int width, int height, int channels, int bitsPerChannel,
  std::string& error);
/// An 8-bit RGB image as the bytes of a PNG file, in memory.
MIMESHIOCORE_EXPORT bool EncodePNG(
  const unsigned char* rgb, int width, int height, std::string& bytes, std::string& error);
/// The size and channel count of the image in `file`, read from its header.
MIMESHIOCORE_EXPORT bool Inspect(
  const std::string& file, int& width, int& height, int& channels, std::string& error);
/// The image in `file`: its size, its channel count, its first three channels as 8 bits each
/// (none read when it has fewer), its format's name and its compression (OpenImageIO's
/// "compression" attribute, "" if none).
MIMESHIOCORE_EXPORT bool Read(const std::string& file, int& width, int& height, int& channels,
  std::vector<unsigned char>& rgb, std::string& format, std::string& compression,
  std::string& error);
/// OpenImageIO's comparison of the R, G and B channels of `a` (`channelsOfA` a pixel, 3 or 4)
/// and `b` (3): `failing` counts the pixels where a channel differs by more than `tolerance`
/// (in [0, 1]), `largest` is the largest difference (in [0, 1]), and `difference` (3 channels,
/// width x height, or null) gets 4 |a - b|.
MIMESHIOCORE_EXPORT bool Compare(const unsigned char* a, int channelsOfA, const unsigned char* b,
  int width, int height, float tolerance, unsigned char* difference, long long& failing,
  double& largest, std::string& error);
/// Whether OpenImageIO is loaded now (it is only after the first call above).
MIMESHIOCORE_EXPORT bool IsLoaded();
}

#endif
// VTK-HeaderTest-Exclude: vtkMIMeshImageFiles.h
