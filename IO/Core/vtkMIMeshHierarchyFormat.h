// The .mimesh format's constants and checksum, shared by vtkMIMeshHierarchyWriter and
// vtkMIMeshHierarchyReader (private to MIMesh::IOCore).
#ifndef vtkMIMeshHierarchyFormat_h
#define vtkMIMeshHierarchyFormat_h

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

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

// 64-bit FNV-1a of a byte range (`h`: the hash of what came before, to hash in pieces).
inline std::uint64_t Checksum(
  const unsigned char* data, std::size_t size, std::uint64_t h = 1469598103934665603ull)
{
  for (std::size_t i = 0; i < size; ++i)
  {
    h ^= data[i];
    h *= 1099511628211ull;
  }
  return h;
}

// Provenance: the size in bytes and the content hash of each input mesh file when the MIMesh
// was written (attributes of K values), so that a reader can tell an input that changed.
constexpr const char* InputSizes = "mimesh.InputSizes";
constexpr const char* InputHashes = "mimesh.InputHashes";

// The size and content hash (FNV-1a, 16 hex digits) of file `path`; false when it cannot be
// read.
inline bool Fingerprint(const std::string& path, std::uint64_t& size, std::string& hash)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return false;
  }
  std::uint64_t h = 1469598103934665603ull;
  size = 0;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0)
  {
    const auto n = static_cast<std::size_t>(in.gcount());
    h = Checksum(reinterpret_cast<const unsigned char*>(buffer), n, h);
    size += n;
  }
  if (in.bad())
  {
    return false;
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h));
  hash = hex;
  return true;
}
} // namespace vtkMIMeshHierarchyFormat

#endif
