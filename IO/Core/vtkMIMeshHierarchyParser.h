// Private to MIMesh::IOCore: the .mimesh file parsed into its content (vtkMIMeshHierarchyReader
// then rebuilds the MIMesh from it). Both encodings give the same Parsed; nothing is
// allocated for a count before the bytes left in the file could hold it. Every defect throws
// vtkMIMeshHierarchyParser::FormatError with a message that says what is wrong and, in the
// text form, on which line; the reader prefixes its file name. The byte and line layout is
// documented in vtkMIMeshHierarchyReader.h.
#ifndef vtkMIMeshHierarchyParser_h
#define vtkMIMeshHierarchyParser_h

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace vtkMIMeshHierarchyParser
{
struct FormatError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// A field array as the file holds it: Type is vtkMIMeshHierarchyFormat's DoubleArray,
/// IntegerArray or StringArray, and exactly one of the value lists is filled (Tuples x
/// Components values).
struct Attribute
{
  std::string Name;
  std::uint32_t Type = 0;
  std::uint32_t Components = 0;
  std::uint64_t Tuples = 0;
  std::vector<double> Doubles;
  std::vector<std::int64_t> Integers;
  std::vector<std::string> Strings;
};

/// The file's content, as both encodings give it: K inputs, V0 base vertices, F0 base
/// triangles, S splits (face ids, in the order they were made), V vertices in all.
struct Parsed
{
  std::uint64_t K = 0, V0 = 0, F0 = 0, S = 0, V = 0;
  std::vector<std::array<std::uint64_t, 3>> Triangles; // F0 x 3 base vertex ids
  std::vector<std::uint64_t> Splits;                   // S face ids
  std::vector<std::vector<double>> Positions;          // K x 3V
  std::vector<Attribute> Attributes;
};

/// Parses a whole file. The header line picks the encoding, given back in `encoding`
/// ("binary" or "text") as soon as it is known, so that it is set even when the rest is
/// refused. Only the file's own structure is checked here (counts fit, sizes, checksum,
/// syntax); whether the base mesh and the splits make a MIMesh is for the reader.
Parsed Parse(const std::string& bytes, std::string& encoding);
}

#endif
