#include "vtkMIMeshVTPCheck.h"

#include "vtkDataCompressor.h"
#include "vtkLZ4DataCompressor.h"
#include "vtkLZMADataCompressor.h"
#include "vtkMIMeshMeshParsing.h"
#include "vtkSmartPointer.h"
#include "vtkZLibDataCompressor.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using vtkMIMeshMeshParsing::FormatError;

namespace
{
// zlib's deflate turns a byte into at most 1032 (its documented limit).
constexpr double MaximumRatio = 1032;

[[noreturn]] void Fail(const std::string& what)
{
  throw FormatError(what);
}

// One XML tag: its name, attributes and the byte after its '>'.
struct Tag
{
  std::string Name;
  std::map<std::string, std::string> Attributes;
  bool Closing = false;
  bool SelfClosing = false;
  size_t End = 0;

  std::string Get(const std::string& key, const std::string& fallback = "") const
  {
    const auto it = this->Attributes.find(key);
    return it == this->Attributes.end() ? fallback : it->second;
  }
};

bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// The next tag at or after `pos`, skipping the prolog, comments and declarations; false at
// the end of the file.
bool NextTag(const std::string& b, size_t& pos, Tag& tag)
{
  while (true)
  {
    const size_t lt = b.find('<', pos);
    if (lt == std::string::npos)
    {
      return false;
    }
    const char* skips[][2] = { { "<!--", "-->" }, { "<?", "?>" }, { "<![CDATA[", "]]>" },
      { "<!", ">" } };
    bool skipped = false;
    for (const auto& s : skips)
    {
      if (b.compare(lt, std::char_traits<char>::length(s[0]), s[0]) == 0)
      {
        const size_t end = b.find(s[1], lt);
        if (end == std::string::npos)
        {
          Fail("the XML markup at byte " + std::to_string(lt) + " is not closed");
        }
        pos = end + std::char_traits<char>::length(s[1]);
        skipped = true;
        break;
      }
    }
    if (skipped)
    {
      continue;
    }
    tag = Tag();
    size_t i = lt + 1;
    tag.Closing = i < b.size() && b[i] == '/';
    i += tag.Closing ? 1 : 0;
    const size_t nameStart = i;
    while (i < b.size() && !IsSpace(b[i]) && b[i] != '>' && b[i] != '/')
    {
      ++i;
    }
    tag.Name = b.substr(nameStart, i - nameStart);
    while (true)
    {
      while (i < b.size() && IsSpace(b[i]))
      {
        ++i;
      }
      if (i >= b.size())
      {
        Fail("the XML tag at byte " + std::to_string(lt) + " is not closed");
      }
      if (b[i] == '>' || b.compare(i, 2, "/>") == 0)
      {
        tag.SelfClosing = b[i] == '/';
        tag.End = i + (tag.SelfClosing ? 2 : 1);
        pos = tag.End;
        return true;
      }
      const size_t keyStart = i;
      while (i < b.size() && !IsSpace(b[i]) && b[i] != '=' && b[i] != '>')
      {
        ++i;
      }
      const std::string key = b.substr(keyStart, i - keyStart);
      while (i < b.size() && IsSpace(b[i]))
      {
        ++i;
      }
      const bool equals = i < b.size() && b[i] == '=';
      i += equals ? 1 : 0;
      while (i < b.size() && IsSpace(b[i]))
      {
        ++i;
      }
      const char quote = equals && i < b.size() ? b[i] : '\0';
      const size_t close = quote == '"' || quote == '\'' ? b.find(quote, i + 1) : std::string::npos;
      if (close == std::string::npos)
      {
        Fail(
          "the XML tag at byte " + std::to_string(lt) + " has a malformed attribute '" + key + "'");
      }
      tag.Attributes[key] = b.substr(i + 1, close - i - 1);
      i = close + 1;
    }
  }
}

// One DataArray: where it is and what the header says it holds.
struct Array
{
  std::string Name;
  std::string Section; // the parent element: Points, PointData, CellData, Polys, ...
  int Piece = -1;      // -1: field data outside a piece
  std::string Type;
  double Components = 1;
  double Tuples = -1; // NumberOfTuples, when given
  std::string Format;
  size_t Begin = 0; // the data's first byte (inline: the text; appended: the block)
  size_t End = 0;   // one past the data's last byte available
  bool Base64 = false;
};

struct Piece
{
  double Points = 0;
  double Cells = 0;
  std::map<std::string, double> Counts; // Verts, Lines, Strips, Polys
};

// What the VTKFile element says about every array's encoding.
struct FileLayout
{
  size_t HeaderWord = 4;
  bool BigEndian = false;
  std::string Compressor;
};

size_t WordSize(const std::string& type)
{
  static const std::map<std::string, size_t> sizes = { { "Int8", 1 }, { "UInt8", 1 },
    { "Int16", 2 }, { "UInt16", 2 }, { "Int32", 4 }, { "UInt32", 4 }, { "Int64", 8 },
    { "UInt64", 8 }, { "Float32", 4 }, { "Float64", 8 } };
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

std::string Describe(const Array& a)
{
  return (a.Piece >= 0 ? "piece " + std::to_string(a.Piece) + ", " : std::string()) + a.Section +
         " array '" + a.Name + "'";
}

double Count(
  const Tag& tag, const std::string& key, const std::string& what, const char* fallback = "0")
{
  const std::string text = tag.Get(key, fallback);
  long long value = 0;
  if (!vtkMIMeshMeshParsing::ParseInteger(text, value) || value < 0)
  {
    Fail(what + " has " + key + "=\"" + text + "\", not a count");
  }
  return static_cast<double>(value);
}

// The bytes of an array's data as stored: raw, or base64 decoded on demand.
class Stored
{
public:
  Stored(const std::string& bytes, size_t begin, size_t end, bool base64)
    : Bytes(bytes)
    , Begin(begin)
    , End(end)
    , Base64(base64)
  {
  }

  // The bytes stored (base64: less the final padding).
  size_t Size() const
  {
    if (!this->Base64)
    {
      return this->End - this->Begin;
    }
    const size_t groups = (this->End - this->Begin) / 4;
    size_t padding = 0;
    for (size_t i = 1; groups > 0 && i <= 2 && this->Bytes[this->Begin + 4 * groups - i] == '=';
         ++i)
    {
      ++padding;
    }
    return groups * 3 - padding;
  }

  // `n` bytes from byte `at`; false when they are not there (or not base64).
  bool Get(size_t at, size_t n, unsigned char* out) const
  {
    if (at > this->Size() || n > this->Size() - at)
    {
      return false;
    }
    if (!this->Base64)
    {
      std::copy_n(this->Bytes.data() + this->Begin + at, n, out);
      return true;
    }
    for (size_t k = 0; k < n; ++k)
    {
      const size_t byte = at + k;
      const size_t group = this->Begin + byte / 3 * 4;
      int sextets[4];
      for (int j = 0; j < 4; ++j)
      {
        sextets[j] = Sextet(this->Bytes[group + j]);
      }
      const int index = static_cast<int>(byte % 3);
      if (sextets[index] < 0 || sextets[index + 1] < 0)
      {
        return false;
      }
      // Only sextets index and index + 1 make this byte (checked above); the others may be
      // padding or not base64 at all, and count as 0 (never a negative value shifted).
      const int bits = (std::max(sextets[0], 0) << 18) | (std::max(sextets[1], 0) << 12) |
                       (std::max(sextets[2], 0) << 6) | std::max(sextets[3], 0);
      out[k] = static_cast<unsigned char>((bits >> (16 - 8 * index)) & 0xff);
    }
    return true;
  }

  // The stored data after the first `decoded` bytes, as a chunk of its own (base64: after
  // their characters, padding included: VTK encodes a compression header separately).
  Stored After(size_t decoded) const
  {
    const size_t skip = this->Base64 ? (decoded + 2) / 3 * 4 : decoded;
    return Stored(this->Bytes, std::min(this->End, this->Begin + skip), this->End, this->Base64);
  }

private:
  static int Sextet(char c)
  {
    if (c >= 'A' && c <= 'Z')
      return c - 'A';
    if (c >= 'a' && c <= 'z')
      return c - 'a' + 26;
    if (c >= '0' && c <= '9')
      return c - '0' + 52;
    if (c == '+')
      return 62;
    if (c == '/')
      return 63;
    return -1;
  }

  const std::string& Bytes;
  size_t Begin, End;
  bool Base64;
};

// A count for a message (doubles hold what the file claims, which may exceed any integer).
std::string Number(double x)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.0f", x);
  return text;
}

std::uint64_t Word(const unsigned char* p, size_t size, bool bigEndian)
{
  std::uint64_t value = 0;
  for (size_t i = 0; i < size; ++i)
  {
    value |= static_cast<std::uint64_t>(p[bigEndian ? size - 1 - i : i]) << (8 * i);
  }
  return value;
}

// A compressed array's block table, checked against the bytes left.
struct Blocks
{
  std::vector<std::uint64_t> Compressed;
  std::uint64_t BlockSize = 0;
  std::uint64_t LastSize = 0;
  double Uncompressed = 0;
};

Blocks ReadBlocks(const Stored& data, const FileLayout& layout, const std::string& what)
{
  const size_t w = layout.HeaderWord;
  unsigned char word[8];
  Blocks blocks;
  std::uint64_t values[3];
  for (int i = 0; i < 3; ++i)
  {
    if (!data.Get(i * w, w, word))
    {
      Fail(what + ": the file ends in its compression header");
    }
    values[i] = Word(word, w, layout.BigEndian);
  }
  const double room = static_cast<double>(data.Size());
  if ((3.0 + static_cast<double>(values[0])) * w > room)
  {
    Fail(what + ": the compression header claims " + std::to_string(values[0]) +
         " blocks, more than the " + std::to_string(data.Size()) + " bytes left can hold");
  }
  blocks.BlockSize = values[1];
  blocks.LastSize = values[2];
  double compressed = 0;
  for (std::uint64_t k = 0; k < values[0]; ++k)
  {
    if (!data.Get((3 + k) * w, w, word))
    {
      Fail(what + ": its compression header is not valid base64");
    }
    blocks.Compressed.push_back(Word(word, w, layout.BigEndian));
    compressed += static_cast<double>(blocks.Compressed.back());
  }
  const Stored body = data.After((3 + values[0]) * w);
  if (compressed > static_cast<double>(body.Size()))
  {
    Fail(what + ": its compressed blocks claim " + Number(compressed) + " bytes, more than the " +
         std::to_string(body.Size()) + " bytes left");
  }
  const double n = static_cast<double>(values[0]);
  blocks.Uncompressed =
    n == 0 ? 0
           : (n - 1) * static_cast<double>(blocks.BlockSize) +
               static_cast<double>(blocks.LastSize ? blocks.LastSize : blocks.BlockSize);
  const double largest =
    blocks.Compressed.empty()
      ? 0
      : static_cast<double>(*std::max_element(blocks.Compressed.begin(), blocks.Compressed.end()));
  if (blocks.Uncompressed > MaximumRatio * compressed + 64 * n ||
      static_cast<double>(blocks.BlockSize) > MaximumRatio * largest + 65536 ||
      blocks.LastSize > blocks.BlockSize)
  {
    Fail(what + ": its compression header claims " + Number(blocks.Uncompressed) +
         " bytes (blocks of " + std::to_string(blocks.BlockSize) + ") from " + Number(compressed) +
         " compressed: more than 1032 to 1");
  }
  return blocks;
}

vtkSmartPointer<vtkDataCompressor> MakeCompressor(const std::string& name)
{
  if (name == "vtkZLibDataCompressor")
  {
    return vtkSmartPointer<vtkZLibDataCompressor>::New();
  }
  if (name == "vtkLZ4DataCompressor")
  {
    return vtkSmartPointer<vtkLZ4DataCompressor>::New();
  }
  return vtkSmartPointer<vtkLZMADataCompressor>::New();
}

// How many bytes of values the array's data can give (checked against the bytes left), and
// the value at `last` (offsets' last value) when `last` >= 0.
struct Checked
{
  double Values = 0;
  bool HasLast = false;
  long long Last = 0;
};

Checked CheckBinary(const Stored& data, const Array& a, const FileLayout& layout, double last)
{
  const std::string what = Describe(a);
  const size_t w = WordSize(a.Type);
  Checked result;
  std::vector<unsigned char> value(std::max<size_t>(w, 1));
  if (layout.Compressor.empty())
  {
    unsigned char word[8];
    if (!data.Get(0, layout.HeaderWord, word))
    {
      Fail(what + ": the file ends in its size header");
    }
    const double size = static_cast<double>(Word(word, layout.HeaderWord, layout.BigEndian));
    const double room = static_cast<double>(data.Size() - layout.HeaderWord);
    if (size > room)
    {
      Fail(what + ": its header claims " + Number(size) + " bytes, more than the " + Number(room) +
           " left in the file");
    }
    result.Values = w > 0 ? size / static_cast<double>(w) : size;
    if (last >= 0 && w > 0 && (last + 1) * w <= size &&
        data.Get(layout.HeaderWord + static_cast<size_t>(last) * w, w, value.data()))
    {
      result.HasLast = true;
      result.Last = static_cast<long long>(Word(value.data(), w, layout.BigEndian));
    }
    return result;
  }
  const Blocks blocks = ReadBlocks(data, layout, what);
  result.Values = w > 0 ? blocks.Uncompressed / static_cast<double>(w) : blocks.Uncompressed;
  if (last < 0 || w == 0 || (last + 1) * w > blocks.Uncompressed || blocks.BlockSize == 0)
  {
    return result;
  }
  // The block that holds the last value, decompressed by the file's compressor.
  const std::uint64_t at = static_cast<std::uint64_t>(last) * w;
  const size_t k = static_cast<size_t>(at / blocks.BlockSize);
  if ((at + w - 1) / blocks.BlockSize != k)
  {
    return result; // a value across two blocks: VTK's writers never make one
  }
  std::uint64_t start = 0;
  for (size_t j = 0; j < k; ++j)
  {
    start += blocks.Compressed[j];
  }
  const size_t header = (3 + blocks.Compressed.size()) * layout.HeaderWord;
  const Stored body = data.After(header);
  std::vector<unsigned char> compressed(static_cast<size_t>(blocks.Compressed[k]));
  const size_t size = static_cast<size_t>(
    k + 1 == blocks.Compressed.size() && blocks.LastSize ? blocks.LastSize : blocks.BlockSize);
  std::vector<unsigned char> block(size);
  auto compressor = MakeCompressor(layout.Compressor);
  if (!body.Get(static_cast<size_t>(start), compressed.size(), compressed.data()) ||
      compressor->Uncompress(compressed.data(), compressed.size(), block.data(), size) != size)
  {
    Fail(what + ": block " + std::to_string(k) + " does not decompress");
  }
  result.HasLast = true;
  result.Last =
    static_cast<long long>(Word(block.data() + (at - k * blocks.BlockSize), w, layout.BigEndian));
  return result;
}

Checked CheckAscii(const std::string& bytes, const Array& a, double last)
{
  std::vector<std::string_view> tokens;
  Checked result;
  const std::string_view text(bytes.data() + a.Begin, a.End - a.Begin);
  // A value takes at least two characters (itself and a separator).
  result.Values = (static_cast<double>(text.size()) + 1) / 2;
  if (last >= 0)
  {
    vtkMIMeshMeshParsing::Tokenize(text, false, tokens);
    result.HasLast =
      static_cast<double>(tokens.size()) > last &&
      vtkMIMeshMeshParsing::ParseInteger(tokens[static_cast<size_t>(last)], result.Last);
  }
  return result;
}

// Where the file's arrays are, what its pieces count and how its data are encoded.
struct Layout
{
  FileLayout File;
  std::vector<Piece> Pieces;
  std::vector<Array> Arrays;
  size_t Appended = std::string::npos; // the first byte after AppendedData's '_'
  bool AppendedBase64 = false;
  bool IsVTKFile = false;
};

void ReadVTKFileTag(const Tag& tag, FileLayout& file)
{
  const std::string header = tag.Get("header_type", "UInt32");
  if (header != "UInt32" && header != "UInt64")
  {
    Fail("the VTKFile header_type '" + header + "' is not UInt32 or UInt64");
  }
  file.HeaderWord = header == "UInt64" ? 8 : 4;
  file.BigEndian = tag.Get("byte_order") == "BigEndian";
  file.Compressor = tag.Get("compressor");
  if (!file.Compressor.empty() && file.Compressor != "vtkZLibDataCompressor" &&
      file.Compressor != "vtkLZ4DataCompressor" && file.Compressor != "vtkLZMADataCompressor")
  {
    Fail("the compressor '" + file.Compressor +
         "' is not vtkZLibDataCompressor, vtkLZ4DataCompressor or vtkLZMADataCompressor");
  }
}

Array ReadDataArrayTag(const std::string& bytes, const Tag& tag,
  const std::vector<std::string>& stack, const std::vector<Piece>& pieces)
{
  Array a;
  a.Name = tag.Get("Name");
  a.Section = stack.empty() ? std::string("VTKFile") : stack.back();
  a.Piece = std::find(stack.begin(), stack.end(), "Piece") != stack.end()
              ? static_cast<int>(pieces.size()) - 1
              : -1;
  a.Type = tag.Get("type");
  const std::string what = Describe(a);
  a.Components = Count(tag, "NumberOfComponents", what, "1");
  if (a.Components < 1)
  {
    Fail(what + " has NumberOfComponents=\"0\"");
  }
  // vtkPoints takes 3 components only; VTK's reader reports another count through the output
  // window and then leaks the array it was reading.
  if (a.Section == "Points" && a.Components != 3)
  {
    Fail(what + " has NumberOfComponents=\"" + Number(a.Components) + "\", not 3");
  }
  if (tag.Attributes.count("NumberOfTuples"))
  {
    a.Tuples = Count(tag, "NumberOfTuples", what);
  }
  a.Format = tag.Get("format", "ascii");
  if (a.Format == "appended")
  {
    a.Begin = static_cast<size_t>(std::min(Count(tag, "offset", what), 1e18));
    return a;
  }
  if (a.Format != "ascii" && a.Format != "binary")
  {
    Fail(what + " has the format '" + a.Format + "', not ascii, binary or appended");
  }
  a.Base64 = a.Format == "binary";
  a.Begin = a.End = tag.End;
  if (!tag.SelfClosing)
  {
    a.End = std::min(bytes.find('<', tag.End), bytes.size());
    while (a.Begin < a.End && IsSpace(bytes[a.Begin]))
    {
      ++a.Begin;
    }
    while (a.End > a.Begin && IsSpace(bytes[a.End - 1]))
    {
      --a.End;
    }
  }
  return a;
}

// The tags up to AppendedData (whose raw data are no XML).
Layout ReadLayout(const std::string& bytes)
{
  Layout layout;
  std::vector<std::string> stack;
  size_t pos = 0;
  Tag tag;
  while (NextTag(bytes, pos, tag))
  {
    if (tag.Closing)
    {
      if (!stack.empty())
      {
        stack.pop_back();
      }
      continue;
    }
    if (tag.Name == "VTKFile")
    {
      layout.IsVTKFile = true;
      ReadVTKFileTag(tag, layout.File);
    }
    else if (tag.Name == "Piece")
    {
      Piece p;
      const std::string what = "piece " + std::to_string(layout.Pieces.size());
      p.Points = Count(tag, "NumberOfPoints", what);
      for (const char* kind : { "Verts", "Lines", "Strips", "Polys" })
      {
        p.Counts[kind] = Count(tag, std::string("NumberOf") + kind, what);
        p.Cells += p.Counts[kind];
      }
      layout.Pieces.push_back(p);
    }
    else if (tag.Name == "DataArray")
    {
      layout.Arrays.push_back(ReadDataArrayTag(bytes, tag, stack, layout.Pieces));
    }
    else if (tag.Name == "AppendedData")
    {
      layout.AppendedBase64 = tag.Get("encoding") == "base64";
      const size_t underscore = bytes.find('_', tag.End);
      if (underscore == std::string::npos)
      {
        Fail("the AppendedData element has no '_' before its data");
      }
      layout.Appended = underscore + 1;
      break;
    }
    if (!tag.SelfClosing)
    {
      stack.push_back(tag.Name);
    }
  }
  return layout;
}

// The array's data checked against the bytes left; `last` as in CheckBinary.
Checked CheckData(const std::string& bytes, const Layout& layout, const Array& a, double last)
{
  if (a.Format == "ascii")
  {
    return CheckAscii(bytes, a, last);
  }
  if (a.Format == "binary")
  {
    return CheckBinary(Stored(bytes, a.Begin, a.End, true), a, layout.File, last);
  }
  if (layout.Appended == std::string::npos)
  {
    Fail(Describe(a) + " is appended, but the file has no AppendedData");
  }
  // The offset counts the stored bytes (base64: characters) after the '_'.
  if (a.Begin > bytes.size() - layout.Appended)
  {
    Fail(
      Describe(a) + ": its offset " + std::to_string(a.Begin) + " is beyond the end of the file");
  }
  const Stored data(bytes, layout.Appended + a.Begin, bytes.size(), layout.AppendedBase64);
  return CheckBinary(data, a, layout.File, last);
}

// How many values VTK allocates for the array: from its piece's counts (piece 0's point and
// cell arrays at the total over all pieces), or for a connectivity from its offsets' last
// value; -1 when nothing says.
double ExpectedValues(const Layout& layout, const Array& a, bool total,
  const std::map<std::pair<int, std::string>, long long>& lastOffsets)
{
  if (a.Piece < 0)
  {
    return a.Tuples >= 0 ? a.Tuples * a.Components : -1;
  }
  const Piece& p = layout.Pieces[static_cast<size_t>(a.Piece)];
  double points = p.Points, cells = p.Cells;
  if (total)
  {
    points = cells = 0;
    for (const Piece& q : layout.Pieces)
    {
      points += q.Points;
      cells += q.Cells;
    }
  }
  if (a.Section == "Points" || a.Section == "PointData")
  {
    return points * a.Components;
  }
  if (a.Section == "CellData")
  {
    return cells * a.Components;
  }
  const auto kind = p.Counts.find(a.Section);
  if (kind == p.Counts.end())
  {
    return -1;
  }
  if (a.Name == "offsets")
  {
    return kind->second * a.Components;
  }
  if (a.Name == "connectivity")
  {
    const auto last = lastOffsets.find({ a.Piece, a.Section });
    return last == lastOffsets.end() ? 0 : static_cast<double>(last->second) * a.Components;
  }
  return -1;
}
} // namespace

void vtkMIMeshVTPCheck::Check(const std::string& bytes)
{
  const Layout layout = ReadLayout(bytes);
  if (!layout.IsVTKFile)
  {
    return; // not a VTK XML file: vtkXMLPolyDataReader says so
  }
  // The offsets first: their last value sizes the connectivity.
  std::map<std::pair<int, std::string>, long long> lastOffsets;
  for (const Array& a : layout.Arrays)
  {
    if (a.Name != "offsets" || a.Piece < 0)
    {
      continue;
    }
    const Piece& p = layout.Pieces[static_cast<size_t>(a.Piece)];
    const auto kind = p.Counts.find(a.Section);
    if (kind == p.Counts.end() || kind->second == 0)
    {
      continue;
    }
    if (a.Type.find("Int") == std::string::npos)
    {
      Fail(Describe(a) + " is of type '" + a.Type + "', not an integer type");
    }
    const Checked c = CheckData(bytes, layout, a, kind->second - 1);
    if (!c.HasLast)
    {
      Fail(Describe(a) + ": its last value (the connectivity's size) cannot be read");
    }
    if (c.Last < 0)
    {
      Fail(Describe(a) + ": its last value (the connectivity's size) is negative");
    }
    lastOffsets[{ a.Piece, a.Section }] = c.Last;
  }
  const double cap = (layout.File.Compressor.empty() ? 8 : MaximumRatio) *
                     static_cast<double>(std::max<size_t>(bytes.size(), 1));
  double allocated = 0;
  for (const Array& a : layout.Arrays)
  {
    const double expected = ExpectedValues(layout, a, false, lastOffsets);
    const Checked c = CheckData(bytes, layout, a, -1);
    if (expected > c.Values)
    {
      Fail(Describe(a) + " claims " + Number(expected) + " values, more than its data can hold (" +
           Number(c.Values) + ")");
    }
    const bool total = a.Piece == 0 && layout.Pieces.size() > 1;
    allocated += std::max(0.0, ExpectedValues(layout, a, total, lastOffsets)) *
                 static_cast<double>(std::max<size_t>(WordSize(a.Type), 1));
    if (allocated > cap)
    {
      Fail("the arrays claim " + Number(allocated) + " bytes, more than " +
           (layout.File.Compressor.empty() ? "8" : "1032") + " times the file's " +
           std::to_string(bytes.size()) + " bytes");
    }
  }
}
