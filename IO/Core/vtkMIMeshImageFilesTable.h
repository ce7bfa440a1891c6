// What libMIMeshOpenImageIO (IO/Core/OpenImageIO) gives vtkMIMeshImageFiles: a table of its
// functions, which it returns from its one exported symbol. Private to MIMesh::IOCore and that
// library, which are built together (one compiler and standard library: std::string crosses).
#ifndef vtkMIMeshImageFilesTable_h
#define vtkMIMeshImageFilesTable_h

#include <string>
#include <vector>

struct vtkMIMeshImageFilesTable
{
  /// Raised whenever a function's signature changes: a library of another build is refused.
  static constexpr int CurrentVersion = 1;
  int Version;
  // The meanings are vtkMIMeshImageFiles' functions of the same names.
  bool (*Write)(const std::string& format, const std::string& file, const unsigned char* pixels,
    int width, int height, int channels, int bitsPerChannel, std::string& error);
  bool (*EncodePNG)(
    const unsigned char* rgb, int width, int height, std::string& bytes, std::string& error);
  bool (*Inspect)(
    const std::string& file, int& width, int& height, int& channels, std::string& error);
  bool (*Read)(const std::string& file, int& width, int& height, int& channels,
    std::vector<unsigned char>& rgb, std::string& format, std::string& compression,
    std::string& error);
  bool (*Compare)(const unsigned char* a, int channelsOfA, const unsigned char* b, int width,
    int height, float tolerance, unsigned char* difference, long long& failing, double& largest,
    std::string& error);
};

/// The name of the library's exported function: `const vtkMIMeshImageFilesTable* f()`.
#define VTK_MIMESH_IMAGE_FILES_TABLE "vtkMIMeshImageFilesGetTable"
/// The library's file name, beside libMIMeshIOCore.
#define VTK_MIMESH_IMAGE_FILES_LIBRARY "libMIMeshOpenImageIO.so"

#endif
