// Private to MIMesh::IOCore: the check vtkMIMeshReader makes on a .vtp file before VTK 9.1's
// vtkXMLPolyDataReader reads it. That reader allocates what the file claims before it reads
// the data: every array at its piece's NumberOfPoints or cell count times its components,
// the connectivity at the last value of the offsets array, a compressed array's block table
// at the header's block count and a block buffer at its block size. A fuzzed file of 2,500
// bytes asked it for 16 GB this way (Testing/Fuzz/reproducers/vtk). This check reads the
// same header values, and the last offset (decoding base64 and decompressing one block with
// VTK's own compressors), and refuses a file whose claims its bytes cannot back:
// - ascii data: a value takes at least two characters;
// - binary (base64) and appended (raw or base64) data without compression: the size in the
//   array's header and the array's values must fit in the bytes left in the file;
// - compressed data: the block table must fit in the bytes left, the compressed blocks too,
//   the uncompressed size must hold the array's values, and no compressor turns a byte into
//   more than 1032 (zlib's limit; an LZ4 or LZMA file compressing better is refused);
// - all arrays together: at most 1032 times the file's size (8 times without compression);
// - the points: 3 components (VTK's reader otherwise reports through the output window, so a
//   second message, and leaks the array).
// It does not validate the rest (VTK's reader still reports malformed XML, wrong types and
// short data itself); it only makes what VTK allocates bounded by the file's size.
#ifndef vtkMIMeshVTPCheck_h
#define vtkMIMeshVTPCheck_h

#include "MIMeshIOCoreModule.h" // for export macro

#include <string>

namespace vtkMIMeshVTPCheck
{
/// Throws vtkMIMeshMeshParsing::FormatError naming the piece, the array and the defect when
/// `bytes` (a whole .vtp file) claims more than it can hold.
MIMESHIOCORE_EXPORT void Check(const std::string& bytes);
}

#endif
