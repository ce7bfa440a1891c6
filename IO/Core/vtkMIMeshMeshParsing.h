// Private to MIMesh::IOCore: what the OBJ and PLY parsers (vtkMIMeshOBJParser,
// vtkMIMeshPLYParser) share. A defect throws FormatError with a message that names the element
// (and, in text, the line) and the defect; vtkMIMeshReader prefixes the file name. Numbers are
// parsed from the file's bytes without relying on a terminating NUL inside them, and without
// the locale (std::from_chars for integers; strtof/strtod on a bounded copy for reals).
#ifndef vtkMIMeshMeshParsing_h
#define vtkMIMeshMeshParsing_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkSmartPointer.h"
#include "vtkType.h" // for vtkIdType

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

class vtkPolyData;

namespace vtkMIMeshMeshParsing
{
struct MIMESHIOCORE_EXPORT FormatError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// True for the blanks between a text file's tokens (space, tab, CR, vertical tab, form feed).
inline bool IsBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// `text` as one whole integer (optional '-', decimal digits); false otherwise or on overflow.
bool ParseInteger(std::string_view text, long long& value);

/// `text` as one whole real number as strtof reads it (so as VTK 9.1's OBJ reader read it:
/// an overflow gives an infinity, an underflow zero or a subnormal); false when it is not one.
bool ParseFloat(std::string_view text, float& value);

/// `text` as one whole real number as strtod reads it; false when it is not one.
bool ParseDouble(std::string_view text, double& value);

/// The whitespace-separated tokens of `line`, up to a '#' when `comments` is set.
void Tokenize(std::string_view line, bool comments, std::vector<std::string_view>& tokens);

/// A mesh of the points (3 floats a vertex, the precision VTK 9.1's OBJ and PLY readers
/// give) and the polygons (offsets: faces + 1 entries from 0; connectivity: the vertex ids).
vtkSmartPointer<vtkPolyData> MakeMesh(std::vector<float>& coordinates,
  std::vector<vtkIdType>& offsets, std::vector<vtkIdType>& connectivity);
}

#endif
