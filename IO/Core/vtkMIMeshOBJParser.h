// Private to MIMesh::IOCore: the Wavefront OBJ reader of vtkMIMeshReader, in place of VTK 9.1's
// vtkOBJReader, which dereferences a null pointer on faces without vertices and hands on face
// ids it never checked (found by Testing/Fuzz; nothing outside it can guard against that).
//
// Reads the polygonal part of the format: `v x y z` (optionally followed by w or an RGB[A]
// colour, which are ignored) and `f` lines whose corners are `v`, `v/vt`, `v/vt/vn` or `v//vn`,
// with 1-based ids or negative ones counting back from the last vertex before the line
// (-1 is that vertex). Faces are kept as the polygons they are (vtkMIMeshCheck triangulates);
// vertex ids are the file's, even where texture coordinates or normals are indexed
// differently (VTK's reader duplicated the vertices then). `#` starts a comment; a line
// ending in `\` continues on the next; CR LF line ends are read as LF. Every other statement
// (vt, vn, vp, g, o, s, usemtl, mtllib, l, p, free-form geometry) is skipped: nothing
// downstream reads attributes, lines or points.
//
// The points are floats, as vtkOBJReader gave them (parsed as strtof does), so that a mesh
// reads to the same numbers as before. Memory grows with the file's size only.
//
// Refused, with the line and the element (0-based vertex and face numbers; the ids quoted
// are the file's): a vertex without three finite coordinates or with other values than up
// to four numbers after them; a face with fewer than three corners, a corner that is none of
// the four forms, an id 0, a negative id reaching before the first vertex, a positive id
// beyond the file's last vertex (checked once the file is read, so that a face may refer to
// a vertex given after it).
#ifndef vtkMIMeshOBJParser_h
#define vtkMIMeshOBJParser_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace vtkMIMeshOBJParser
{
/// The mesh in `bytes` (a whole OBJ file); throws vtkMIMeshMeshParsing::FormatError.
MIMESHIOCORE_EXPORT vtkSmartPointer<vtkPolyData> Parse(const std::string& bytes);
}

#endif
