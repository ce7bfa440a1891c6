#include "vtkMIMeshPLYParser.h"

#include "vtkMIMeshMeshParsing.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

using vtkMIMeshMeshParsing::FormatError;

namespace
{
enum class Scalar
{
  None,
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

Scalar ScalarType(std::string_view name)
{
  struct Named
  {
    const char* Name;
    Scalar Type;
  };
  static const Named types[] = { { "char", Scalar::Int8 }, { "int8", Scalar::Int8 },
    { "uchar", Scalar::UInt8 }, { "uint8", Scalar::UInt8 }, { "short", Scalar::Int16 },
    { "int16", Scalar::Int16 }, { "ushort", Scalar::UInt16 }, { "uint16", Scalar::UInt16 },
    { "int", Scalar::Int32 }, { "int32", Scalar::Int32 }, { "uint", Scalar::UInt32 },
    { "uint32", Scalar::UInt32 }, { "float", Scalar::Float32 }, { "float32", Scalar::Float32 },
    { "double", Scalar::Float64 }, { "float64", Scalar::Float64 } };
  for (const Named& t : types)
  {
    if (name == t.Name)
    {
      return t.Type;
    }
  }
  return Scalar::None;
}

size_t SizeOf(Scalar type)
{
  switch (type)
  {
    case Scalar::Int8:
    case Scalar::UInt8:
      return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
      return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
      return 4;
    case Scalar::Float64:
      return 8;
    default:
      return 0;
  }
}

bool IsInteger(Scalar type)
{
  return type != Scalar::None && type != Scalar::Float32 && type != Scalar::Float64;
}

// What a property is read for: skipped, one of the vertex coordinates, or the face's ids.
enum class Role
{
  Skip,
  X,
  Y,
  Z,
  FaceIds
};

struct Property
{
  std::string Name;
  Scalar Type = Scalar::None;
  bool IsList = false;
  Scalar CountType = Scalar::None;
  Role Use = Role::Skip;
};

struct Element
{
  std::string Name;
  long long Count = 0;
  std::vector<Property> Properties;
};

enum class Format
{
  None,
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

struct Header
{
  Format Form = Format::None;
  std::vector<Element> Elements;
  size_t DataStart = 0;   // the byte after end_header's line
  size_t HeaderLines = 0; // the number of the end_header line
  long long Vertices = 0;
  long long Faces = 0;
};

[[noreturn]] void Fail(const std::string& what)
{
  throw FormatError(what);
}

// One "property ..." header line, added to the last element.
void ReadProperty(const std::vector<std::string_view>& t, const std::string& line, Header& header)
{
  if (header.Elements.empty())
  {
    Fail("the PLY header line '" + line + "' comes before any element");
  }
  Property p;
  size_t at = 1;
  if (t.size() > 1 && t[1] == "list")
  {
    p.IsList = true;
    const std::string_view count = t.size() > 2 ? t[2] : std::string_view();
    p.CountType = ScalarType(count);
    if (p.CountType == Scalar::None)
    {
      Fail("the PLY header line '" + line + "' has an unknown property type '" +
           std::string(count) + "'");
    }
    at = 3;
  }
  const std::string_view type = t.size() > at ? t[at] : std::string_view();
  p.Type = ScalarType(type);
  if (p.Type == Scalar::None)
  {
    Fail("the PLY header line '" + line + "' has an unknown property type '" + std::string(type) +
         "'");
  }
  if (t.size() != at + 2)
  {
    Fail("the PLY header line '" + line + "' needs a type and a name");
  }
  p.Name = std::string(t[at + 1]);
  header.Elements.back().Properties.push_back(p);
}

// Which properties are read: x, y, z of "vertex", the id list of "face".
void AssignRoles(Header& header)
{
  for (Element& e : header.Elements)
  {
    if (e.Name == "vertex")
    {
      header.Vertices = e.Count;
      const Role roles[3] = { Role::X, Role::Y, Role::Z };
      const char* names[3] = { "x", "y", "z" };
      for (int c = 0; c < 3; ++c)
      {
        auto it = std::find_if(e.Properties.begin(), e.Properties.end(),
          [&](const Property& p) { return p.Name == names[c]; });
        if (it == e.Properties.end() || it->IsList)
        {
          Fail(std::string("the PLY vertex element has no scalar property '") + names[c] + "'");
        }
        it->Use = roles[c];
      }
    }
    else if (e.Name == "face")
    {
      header.Faces = e.Count;
      auto it = std::find_if(e.Properties.begin(), e.Properties.end(),
        [](const Property& p) { return p.Name == "vertex_indices" || p.Name == "vertex_index"; });
      if (it == e.Properties.end())
      {
        Fail("the PLY face element has no vertex_indices list");
      }
      if (!it->IsList || !IsInteger(it->CountType) || !IsInteger(it->Type))
      {
        Fail("the PLY face element's " + it->Name + " is not a list of integers");
      }
      it->Use = Role::FaceIds;
    }
  }
}

// Every element takes at least its properties' bytes: counts beyond what the file's size
// allows are refused before anything is allocated for them.
void CheckCounts(const Header& header, size_t fileSize)
{
  const bool ascii = header.Form == Format::Ascii;
  double least = static_cast<double>(header.DataStart);
  for (const Element& e : header.Elements)
  {
    double bytes = 0;
    for (const Property& p : e.Properties)
    {
      const double values = p.IsList ? (p.Use == Role::FaceIds ? 3 : 0) : 1;
      bytes += ascii ? 2 * (values + (p.IsList ? 1 : 0))
                     : values * SizeOf(p.Type) + (p.IsList ? SizeOf(p.CountType) : 0);
    }
    least += static_cast<double>(e.Count) * bytes;
    if (least > static_cast<double>(fileSize))
    {
      Fail("the PLY header's " + std::to_string(e.Count) + " " + e.Name +
           " elements are impossible for a file of " + std::to_string(fileSize) + " bytes");
    }
  }
}

// The header's lines up to end_header (at most 1 MB of them).
Header ReadHeader(const std::string& bytes)
{
  Header header;
  std::vector<std::string_view> t;
  size_t pos = 0;
  for (size_t number = 1; pos < bytes.size(); ++number)
  {
    if (pos > (1 << 20))
    {
      Fail("the PLY header has no end_header in its first megabyte");
    }
    const size_t end = std::min(bytes.find('\n', pos), bytes.size());
    std::string_view view(bytes.data() + pos, end - pos);
    while (!view.empty() && vtkMIMeshMeshParsing::IsBlank(view.back()))
    {
      view.remove_suffix(1);
    }
    const std::string line(view);
    pos = end + 1;
    if (number == 1)
    {
      if (line != "ply")
      {
        Fail("not a PLY file: the first line is not 'ply'");
      }
      continue;
    }
    vtkMIMeshMeshParsing::Tokenize(view, false, t);
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info")
    {
      continue;
    }
    if (t[0] == "end_header")
    {
      if (header.Form == Format::None)
      {
        Fail("the PLY header has no format line");
      }
      header.DataStart = std::min(pos, bytes.size());
      header.HeaderLines = number;
      AssignRoles(header);
      CheckCounts(header, bytes.size());
      return header;
    }
    if (t[0] == "format")
    {
      const std::string format = t.size() > 1 ? std::string(t[1]) : std::string();
      header.Form = format == "ascii"                  ? Format::Ascii
                    : format == "binary_little_endian" ? Format::BinaryLittleEndian
                    : format == "binary_big_endian"    ? Format::BinaryBigEndian
                                                       : Format::None;
      if (header.Form == Format::None)
      {
        Fail("the PLY format '" + format +
             "' is not ascii, binary_little_endian or binary_big_endian");
      }
    }
    else if (t[0] == "element")
    {
      Element e;
      if (t.size() != 3 || !vtkMIMeshMeshParsing::ParseInteger(t[2], e.Count) || e.Count < 0)
      {
        Fail("the PLY header line '" + line + "' has no element count");
      }
      e.Name = std::string(t[1]);
      for (const Element& other : header.Elements)
      {
        if ((e.Name == "vertex" || e.Name == "face") && other.Name == e.Name)
        {
          Fail("the PLY header declares the element '" + e.Name + "' twice");
        }
      }
      header.Elements.push_back(e);
    }
    else if (t[0] == "property")
    {
      ReadProperty(t, line, header);
    }
    else
    {
      Fail("the PLY header line '" + line +
           "' is not a format, element, property, comment or end_header line");
    }
  }
  Fail("the PLY header has no end_header");
}

// Where the elements' values go: the coordinates (3 a vertex) and the faces' ids.
struct Output
{
  std::vector<float> Coordinates;
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;
};

std::string Ordinal(const Element& e, long long i)
{
  return e.Name + " " + std::to_string(i);
}

void CheckListLength(const Element& e, long long i, long long count)
{
  if (count < 0)
  {
    Fail(Ordinal(e, i) + " has a negative list length " + std::to_string(count));
  }
}

void AddFaceId(const Element& e, long long i, long long id, long long vertices, Output& out)
{
  if (id < 0 || id >= vertices)
  {
    Fail(Ordinal(e, i) + " refers to vertex " + std::to_string(id) + ", but the file has " +
         std::to_string(vertices) + " vertices");
  }
  out.Connectivity.push_back(static_cast<vtkIdType>(id));
}

void CheckVertex(const Element& e, long long i, const Output& out)
{
  const float* x = out.Coordinates.data() + 3 * i;
  if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
  {
    Fail(Ordinal(e, i) + " needs three finite coordinates");
  }
}

// The binary body: each value in the header's type and the file's byte order.
class BinaryBody
{
public:
  BinaryBody(const std::string& bytes, const Header& header)
    : Bytes(bytes)
    , Pos(header.DataStart)
  {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    const bool hostLittle = first == 1;
    this->Swap = hostLittle != (header.Form == Format::BinaryLittleEndian);
  }

  // Throws, naming the element, when fewer than `n` bytes are left.
  void Need(size_t n, const Element& e, long long i) const
  {
    if (this->Bytes.size() - this->Pos < n)
    {
      Fail("the file ends in " + Ordinal(e, i) + " (of " + std::to_string(e.Count) + ")");
    }
  }

  void Skip(size_t n) { this->Pos += n; }

  double Real(Scalar type)
  {
    switch (type)
    {
      case Scalar::Float32:
        return this->Load<float>();
      case Scalar::Float64:
        return this->Load<double>();
      default:
        return static_cast<double>(this->Integer(type));
    }
  }

  long long Integer(Scalar type)
  {
    switch (type)
    {
      case Scalar::Int8:
        return this->Load<std::int8_t>();
      case Scalar::UInt8:
        return this->Load<std::uint8_t>();
      case Scalar::Int16:
        return this->Load<std::int16_t>();
      case Scalar::UInt16:
        return this->Load<std::uint16_t>();
      case Scalar::Int32:
        return this->Load<std::int32_t>();
      case Scalar::UInt32:
        return this->Load<std::uint32_t>();
      default:
        return 0; // not reached: the header accepts only integer counts and ids
    }
  }

private:
  template <typename T>
  T Load()
  {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, this->Bytes.data() + this->Pos, sizeof(T));
    if (this->Swap)
    {
      std::reverse(raw, raw + sizeof(T));
    }
    this->Pos += sizeof(T);
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }

  const std::string& Bytes;
  size_t Pos;
  bool Swap = false;
};

void ReadBinaryElement(
  BinaryBody& in, const Element& e, long long i, long long vertices, Output& out)
{
  for (const Property& p : e.Properties)
  {
    const size_t size = SizeOf(p.Type);
    if (p.IsList)
    {
      in.Need(SizeOf(p.CountType), e, i);
      const long long count = in.Integer(p.CountType);
      CheckListLength(e, i, count);
      in.Need(static_cast<size_t>(count) * size, e, i);
      if (p.Use != Role::FaceIds)
      {
        in.Skip(static_cast<size_t>(count) * size);
        continue;
      }
      if (count < 3)
      {
        Fail(Ordinal(e, i) + " needs at least 3 vertices");
      }
      for (long long j = 0; j < count; ++j)
      {
        AddFaceId(e, i, in.Integer(p.Type), vertices, out);
      }
      out.Offsets.push_back(static_cast<vtkIdType>(out.Connectivity.size()));
      continue;
    }
    in.Need(size, e, i);
    if (p.Use == Role::Skip || p.Use == Role::FaceIds)
    {
      in.Skip(size);
      continue;
    }
    out.Coordinates[3 * i + static_cast<int>(p.Use) - static_cast<int>(Role::X)] =
      static_cast<float>(in.Real(p.Type));
  }
}

// The ascii body: one element a line, its values in the order of the properties.
void ReadAsciiElement(const std::vector<std::string_view>& t, const Element& e, long long i,
  long long vertices, Output& out)
{
  size_t k = 0;
  auto next = [&]() -> std::string_view
  {
    if (k == t.size())
    {
      Fail(Ordinal(e, i) + " has fewer values than its properties declare");
    }
    return t[k++];
  };
  for (const Property& p : e.Properties)
  {
    if (p.IsList)
    {
      const std::string_view token = next();
      long long count = 0;
      if (!vtkMIMeshMeshParsing::ParseInteger(token, count))
      {
        Fail(Ordinal(e, i) + " has a list length that is not an integer: '" + std::string(token) +
             "'");
      }
      CheckListLength(e, i, count);
      if (p.Use == Role::FaceIds && count < 3)
      {
        Fail(Ordinal(e, i) + " needs at least 3 vertices");
      }
      for (long long j = 0; j < count; ++j)
      {
        const std::string_view value = next();
        long long id = 0;
        if (p.Use == Role::FaceIds && !vtkMIMeshMeshParsing::ParseInteger(value, id))
        {
          Fail(Ordinal(e, i) + " has a vertex id that is not an integer: '" + std::string(value) +
               "'");
        }
        if (p.Use == Role::FaceIds)
        {
          AddFaceId(e, i, id, vertices, out);
        }
      }
      if (p.Use == Role::FaceIds)
      {
        out.Offsets.push_back(static_cast<vtkIdType>(out.Connectivity.size()));
      }
      continue;
    }
    const std::string_view token = next();
    if (p.Use == Role::X || p.Use == Role::Y || p.Use == Role::Z)
    {
      double x = 0;
      if (!vtkMIMeshMeshParsing::ParseDouble(token, x))
      {
        Fail(
          Ordinal(e, i) + " has a coordinate that is not a number: '" + std::string(token) + "'");
      }
      out.Coordinates[3 * i + static_cast<int>(p.Use) - static_cast<int>(Role::X)] =
        static_cast<float>(x);
    }
  }
  if (k != t.size())
  {
    Fail(Ordinal(e, i) + " has more values than its properties declare");
  }
}

void ReadAscii(const std::string& bytes, const Header& header, Output& out)
{
  size_t pos = header.DataStart;
  size_t number = header.HeaderLines;
  std::vector<std::string_view> t;
  for (const Element& e : header.Elements)
  {
    for (long long i = 0; i < e.Count; ++i)
    {
      t.clear();
      while (t.empty() && pos < bytes.size())
      {
        const size_t end = std::min(bytes.find('\n', pos), bytes.size());
        vtkMIMeshMeshParsing::Tokenize(std::string_view(bytes.data() + pos, end - pos), false, t);
        pos = end + 1;
        ++number;
      }
      if (t.empty())
      {
        Fail("the file ends after " + std::to_string(i) + " of " + std::to_string(e.Count) + " " +
             e.Name + " elements");
      }
      try
      {
        ReadAsciiElement(t, e, i, header.Vertices, out);
        if (e.Name == "vertex")
        {
          CheckVertex(e, i, out);
        }
      }
      catch (const FormatError& error)
      {
        Fail("line " + std::to_string(number) + ": " + error.what());
      }
    }
  }
}

void ReadBinary(const std::string& bytes, const Header& header, Output& out)
{
  BinaryBody in(bytes, header);
  for (const Element& e : header.Elements)
  {
    for (long long i = 0; i < e.Count; ++i)
    {
      ReadBinaryElement(in, e, i, header.Vertices, out);
      if (e.Name == "vertex")
      {
        CheckVertex(e, i, out);
      }
    }
  }
}
} // namespace

vtkSmartPointer<vtkPolyData> vtkMIMeshPLYParser::Parse(const std::string& bytes)
{
  const Header header = ReadHeader(bytes);
  Output out;
  out.Coordinates.resize(static_cast<size_t>(3 * header.Vertices));
  out.Offsets.reserve(static_cast<size_t>(header.Faces + 1));
  if (header.Form == Format::Ascii)
  {
    ReadAscii(bytes, header, out);
  }
  else
  {
    ReadBinary(bytes, header, out);
  }
  return vtkMIMeshMeshParsing::MakeMesh(out.Coordinates, out.Offsets, out.Connectivity);
}
