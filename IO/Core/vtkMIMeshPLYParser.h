// Private to MIMesh::IOCore: the PLY reader of vtkMIMeshReader, in place of VTK 9.1's
// vtkPLYReader, which crashes on fuzzed files (SEGV in vtkPLY::add_property, in ply_close's
// free, in vtkCell::Initialize on face ids out of range: Testing/Fuzz) and loops for minutes
// on a header claiming billions of elements; nothing outside it can guard against that.
//
// Reads the formats ascii, binary_little_endian and binary_big_endian. The header's elements
// and properties may be in any order, of the scalar types char/int8, uchar/uint8,
// short/int16, ushort/uint16, int/int32, uint/uint32, float/float32 and double/float64, and
// lists of them. Of the element "vertex" the properties x, y and z are read (of any scalar
// type; as floats, the precision vtkPLYReader gave); of "face" the list vertex_indices (or
// vertex_index) of integers with an integer count. Every other element and property is
// skipped by its declared size (binary) or its values (ascii, one element a line); bytes after
// the last element are ignored. Faces are kept as the polygons they are (vtkMIMeshCheck
// triangulates).
//
// Before anything is allocated, the header's counts are checked against the file's size:
// every element takes at least its properties' bytes (binary: the scalars' sizes and each
// list's count; a face list at least 3 ids; ascii: two characters per value).
//
// Refused, naming the element (0-based, and in ascii the line) and the defect: a header that
// is not PLY, has an unknown format or type, counts the file cannot hold, no x, y or z on the
// vertices, a face list that is not of integers, an element declared twice; a vertex without
// three finite coordinates, a face with fewer than 3 vertices or an id outside the vertices,
// a negative list count, a value that is not a number, an ascii line with fewer or more
// values than its element's properties, a file that ends early.
#ifndef vtkMIMeshPLYParser_h
#define vtkMIMeshPLYParser_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace vtkMIMeshPLYParser
{
/// The mesh in `bytes` (a whole PLY file); throws vtkMIMeshMeshParsing::FormatError.
MIMESHIOCORE_EXPORT vtkSmartPointer<vtkPolyData> Parse(const std::string& bytes);
}

#endif
