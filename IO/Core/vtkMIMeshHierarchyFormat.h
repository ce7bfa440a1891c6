// The .mimesh format's constants and checksum, shared by vtkMIMeshHierarchyWriter and
// vtkMIMeshHierarchyReader (private to MIMesh::IOCore).
#ifndef vtkMIMeshHierarchyFormat_h
#define vtkMIMeshHierarchyFormat_h

#include <cstddef>
#include <cstdint>

namespace vtkMIMeshHierarchyFormat
{
constexpr const char* BinaryHeader = "MIMESH 1 binary\n";
constexpr const char* TextHeader = "MIMESH 1 text\n";
constexpr const char* Magic = "MIMESH ";
constexpr int Version = 1;

// Attribute types.
constexpr std::uint8_t DoubleArray = 'd';
constexpr std::uint8_t IntegerArray = 'i';
constexpr std::uint8_t StringArray = 's';

// 64-bit FNV-1a of a byte range.
inline std::uint64_t Checksum(const unsigned char* data, std::size_t size)
{
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < size; ++i)
  {
    h ^= data[i];
    h *= 1099511628211ull;
  }
  return h;
}
} // namespace vtkMIMeshHierarchyFormat

#endif
