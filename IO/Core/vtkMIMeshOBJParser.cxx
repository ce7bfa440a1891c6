#include "vtkMIMeshOBJParser.h"

#include "vtkMIMeshMeshParsing.h"
#include "vtkPolyData.h"

#include <cmath>
#include <string_view>
#include <vector>

using vtkMIMeshMeshParsing::FormatError;

namespace
{
// The file's logical lines: a line ending in a backslash continues on the next one. Each
// comes with the number of its first physical line.
class OBJLines
{
public:
  explicit OBJLines(const std::string& bytes)
    : Bytes(bytes)
  {
  }

  bool Next(std::string_view& line, size_t& number)
  {
    if (this->Pos >= this->Bytes.size())
    {
      return false;
    }
    number = this->Number + 1;
    this->Joined.clear();
    bool joined = false;
    while (true)
    {
      const size_t end = this->Bytes.find('\n', this->Pos);
      const size_t stop = end == std::string::npos ? this->Bytes.size() : end;
      std::string_view piece(this->Bytes.data() + this->Pos, stop - this->Pos);
      ++this->Number;
      this->Pos = stop + 1;
      size_t n = piece.size();
      while (n > 0 && vtkMIMeshMeshParsing::IsBlank(piece[n - 1]))
      {
        --n;
      }
      const bool continues = n > 0 && piece[n - 1] == '\\' && this->Pos < this->Bytes.size();
      if (!continues && !joined)
      {
        line = piece;
        return true;
      }
      this->Joined.append(piece.substr(0, continues ? n - 1 : piece.size()));
      this->Joined.push_back(' ');
      joined = true;
      if (!continues)
      {
        line = this->Joined;
        return true;
      }
    }
  }

private:
  const std::string& Bytes;
  size_t Pos = 0;
  size_t Number = 0;
  std::string Joined;
};

[[noreturn]] void Fail(size_t line, const std::string& what)
{
  throw FormatError("line " + std::to_string(line) + ": " + what);
}

// "v x y z [w | r g b [a]]": three finite coordinates, then at most four numbers (ignored).
void ReadVertex(
  const std::vector<std::string_view>& t, size_t line, std::vector<float>& coordinates)
{
  const std::string vertex = "vertex " + std::to_string(coordinates.size() / 3);
  float x[3];
  for (int c = 0; c < 3; ++c)
  {
    if (t.size() < 4 || !vtkMIMeshMeshParsing::ParseFloat(t[1 + c], x[c]) || !std::isfinite(x[c]))
    {
      Fail(line, vertex + " needs three finite coordinates");
    }
  }
  if (t.size() > 8)
  {
    Fail(line, vertex + " has " + std::to_string(t.size() - 1) +
                 " values: expected x y z, then w or a colour (at most 7 values)");
  }
  for (size_t i = 4; i < t.size(); ++i)
  {
    double ignored;
    if (!vtkMIMeshMeshParsing::ParseDouble(t[i], ignored))
    {
      Fail(line, vertex + " has a value that is not a number: '" + std::string(t[i]) + "'");
    }
  }
  coordinates.insert(coordinates.end(), x, x + 3);
}

// The vertex id of a face corner "v", "v/vt", "v/vt/vn" or "v//vn"; false when the corner is
// none of these (the texture and normal ids must be integers but are not used).
bool CornerVertex(std::string_view corner, long long& id)
{
  std::string_view parts[3];
  size_t count = 0;
  size_t start = 0;
  while (true)
  {
    const size_t slash = corner.find('/', start);
    if (count == 3)
    {
      return false;
    }
    parts[count++] = corner.substr(start, slash == std::string_view::npos ? slash : slash - start);
    if (slash == std::string_view::npos)
    {
      break;
    }
    start = slash + 1;
  }
  long long other;
  const bool textureOK = count < 2 || (count == 3 && parts[1].empty()) ||
                         vtkMIMeshMeshParsing::ParseInteger(parts[1], other);
  const bool normalOK = count < 3 || vtkMIMeshMeshParsing::ParseInteger(parts[2], other);
  return vtkMIMeshMeshParsing::ParseInteger(parts[0], id) && textureOK && normalOK;
}

// A vertex id beyond the vertices read so far: checked once the whole file is read.
struct ForwardReference
{
  size_t Line;
  size_t Face;
  long long Id;
};

// "f c1 c2 c3 ...": at least three corners, each id resolved to a 0-based vertex id.
void ReadFace(const std::vector<std::string_view>& t, size_t line, long long vertices,
  std::vector<vtkIdType>& offsets, std::vector<vtkIdType>& connectivity,
  std::vector<ForwardReference>& forward)
{
  const size_t faceNumber = offsets.size() - 1;
  const std::string face = "face " + std::to_string(faceNumber);
  if (t.size() < 4)
  {
    Fail(line, face + " needs at least 3 vertices");
  }
  for (size_t i = 1; i < t.size(); ++i)
  {
    long long id = 0;
    if (!CornerVertex(t[i], id))
    {
      Fail(line,
        face + " has a corner that is not v, v/vt, v/vt/vn or v//vn: '" + std::string(t[i]) + "'");
    }
    if (id == 0)
    {
      Fail(line, face + " refers to vertex 0: OBJ ids start at 1 (or count back from -1)");
    }
    if (id < 0 && id < -vertices)
    {
      Fail(line, face + " refers to vertex " + std::to_string(id) + ", but only " +
                   std::to_string(vertices) + " vertices come before it");
    }
    if (id > vertices)
    {
      forward.push_back({ line, faceNumber, id });
    }
    connectivity.push_back(static_cast<vtkIdType>(id < 0 ? vertices + id : id - 1));
  }
  offsets.push_back(static_cast<vtkIdType>(connectivity.size()));
}
} // namespace

vtkSmartPointer<vtkPolyData> vtkMIMeshOBJParser::Parse(const std::string& bytes)
{
  std::vector<float> coordinates;
  std::vector<vtkIdType> offsets{ 0 };
  std::vector<vtkIdType> connectivity;
  std::vector<ForwardReference> forward;
  OBJLines lines(bytes);
  std::string_view line;
  size_t number = 0;
  std::vector<std::string_view> t;
  while (lines.Next(line, number))
  {
    vtkMIMeshMeshParsing::Tokenize(line, true, t);
    if (t.empty())
    {
      continue;
    }
    if (t[0] == "v")
    {
      ReadVertex(t, number, coordinates);
    }
    else if (t[0] == "f")
    {
      const auto vertices = static_cast<long long>(coordinates.size() / 3);
      ReadFace(t, number, vertices, offsets, connectivity, forward);
    }
  }
  const auto vertices = static_cast<long long>(coordinates.size() / 3);
  for (const ForwardReference& f : forward)
  {
    if (f.Id > vertices)
    {
      Fail(f.Line, "face " + std::to_string(f.Face) + " refers to vertex " + std::to_string(f.Id) +
                     ", but the file has " + std::to_string(vertices) + " vertices");
    }
  }
  return vtkMIMeshMeshParsing::MakeMesh(coordinates, offsets, connectivity);
}
