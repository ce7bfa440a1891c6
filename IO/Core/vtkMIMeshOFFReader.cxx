#include "vtkMIMeshOFFReader.h"

#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkMIMeshOFFReader);

namespace
{
// The characters std::isspace takes for white space in the "C" locale.
inline bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

// Splits the file into lines of tokens, comments removed, and remembers line numbers. A
// token is a view into the text, which ends in a '\0' (so that strtod and strtoll can read a
// token in place: they stop at the white space, '#' or '\0' that ends it).
class OFFTokens
{
public:
  explicit OFFTokens(std::string text)
    : Text(std::move(text))
  {
  }

  // Next non-empty line as tokens; false at end of file.
  bool NextLine(std::vector<std::string_view>& tokens)
  {
    tokens.clear();
    const char* text = this->Text.c_str();
    while (tokens.empty() && this->Pos < this->Text.size())
    {
      const size_t end = this->Text.find('\n', this->Pos);
      const size_t stop = end == std::string::npos ? this->Text.size() : end;
      ++this->Line;
      size_t i = this->Pos;
      while (i < stop && text[i] != '#')
      {
        while (i < stop && IsSpace(text[i]))
        {
          ++i;
        }
        const size_t start = i;
        while (i < stop && text[i] != '#' && !IsSpace(text[i]))
        {
          ++i;
        }
        if (i > start)
        {
          tokens.emplace_back(text + start, i - start);
        }
      }
      this->Pos = stop + 1;
    }
    return !tokens.empty();
  }

  size_t LineNumber() const { return this->Line; }
  size_t Size() const { return this->Text.size(); }

private:
  std::string Text;
  size_t Pos = 0;
  size_t Line = 0;
};

struct OFFError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// A token read in place (see OFFTokens): the whole token must be the number. A '\0' inside
// the token stops the parse early and so refuses it. std::from_chars reads the common tokens
// (an integer; a normal, finite decimal) several times faster than strtoll and strtod and to
// the same value (both round correctly); whatever it does not take, or takes differently (a
// leading '+', hexadecimal, inf and nan, zero and subnormal values, where strtod's range error
// decides), goes to strtoll or strtod as before.
bool ParseInt(std::string_view s, long long& value)
{
  const char* last = s.data() + s.size();
  const auto [end, error] = std::from_chars(s.data(), last, value);
  if (error == std::errc() && end == last && !s.empty())
  {
    return true;
  }
  errno = 0;
  char* stop = nullptr;
  value = std::strtoll(s.data(), &stop, 10);
  return errno == 0 && stop == last && !s.empty();
}

bool ParseDouble(std::string_view s, double& value)
{
  const char* last = s.data() + s.size();
  const auto [end, error] = std::from_chars(s.data(), last, value);
  if (error == std::errc() && end == last && !s.empty() && std::isnormal(value))
  {
    return true;
  }
  errno = 0;
  char* stop = nullptr;
  value = std::strtod(s.data(), &stop);
  return stop == last && !s.empty() && errno != ERANGE;
}

// A refusal that names the line it was found on.
[[noreturn]] void FailAtLine(
  const OFFTokens& tokens, const std::string& fileName, const std::string& what)
{
  throw OFFError(fileName + ": line " + std::to_string(tokens.LineNumber()) + ": " + what);
}

// What the header line says: the optional per-vertex fields and the counts.
struct OFFHeader
{
  bool HasTex = false;
  bool HasColor = false;
  bool HasNormal = false;
  long long Vertices = 0;
  long long Faces = 0;
};

OFFHeader ReadHeader(OFFTokens& tokens, const std::string& fileName)
{
  std::vector<std::string_view> t;
  if (!tokens.NextLine(t))
  {
    throw OFFError(fileName + ": empty file, expected an OFF header");
  }
  // Keyword: [ST][C][N][4][n]OFF; the counts may follow on the same line.
  OFFHeader header;
  const std::string key(t[0]);
  if (key.size() < 3 || key.compare(key.size() - 3, 3, "OFF") != 0)
  {
    FailAtLine(
      tokens, fileName, "expected the keyword OFF (or COFF, NOFF, STOFF), found '" + key + "'");
  }
  std::string flags = key.substr(0, key.size() - 3);
  if (flags.compare(0, 2, "ST") == 0)
  {
    header.HasTex = true;
    flags.erase(0, 2);
  }
  if (!flags.empty() && flags[0] == 'C')
  {
    header.HasColor = true;
    flags.erase(0, 1);
  }
  if (!flags.empty() && flags[0] == 'N')
  {
    header.HasNormal = true;
    flags.erase(0, 1);
  }
  if (!flags.empty())
  {
    FailAtLine(tokens, fileName,
      "the OFF variant '" + key + "' is not supported (4OFF and nOFF are not 3D surfaces)");
  }
  t.erase(t.begin());
  if (!t.empty() && t[0] == "BINARY")
  {
    FailAtLine(tokens, fileName, "binary OFF is not supported");
  }
  if (t.empty() && !tokens.NextLine(t))
  {
    FailAtLine(tokens, fileName, "the file ends before the vertex and face counts");
  }
  long long& nv = header.Vertices;
  long long& nf = header.Faces;
  if (t.size() < 2 || !ParseInt(t[0], nv) || !ParseInt(t[1], nf))
  {
    FailAtLine(tokens, fileName, "expected the counts 'vertices faces edges'");
  }
  // Each vertex takes at least 6 characters ("0 0 0\n"), each face at least 8: counts
  // beyond that cannot be in the file, and nothing is allocated from them.
  if (nv < 0 || nf < 0 || static_cast<unsigned long long>(nv) > tokens.Size() / 6 ||
      static_cast<unsigned long long>(nf) > tokens.Size() / 8)
  {
    FailAtLine(tokens, fileName,
      "counts of " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
        " faces are impossible for a file of " + std::to_string(tokens.Size()) + " bytes");
  }
  return header;
}

// Colours come as 3 or 4 integers 0..255 or floats 0..1, after the normal and before
// the texture coordinates; a missing alpha is opaque.
void ReadColor(const std::vector<std::string_view>& t, const OFFHeader& header, long long v,
  const OFFTokens& tokens, const std::string& fileName, unsigned char rgba[4])
{
  const size_t first = 3 + (header.HasNormal ? 3 : 0);
  const size_t last = t.size() - (header.HasTex ? 2 : 0);
  if (last < first + 3 || last > first + 4)
  {
    FailAtLine(
      tokens, fileName, "vertex " + std::to_string(v) + " needs a colour of 3 or 4 values");
  }
  bool isFloat = false;
  double c[4] = { 0, 0, 0, 1 };
  for (size_t i = first; i < last; ++i)
  {
    if (!ParseDouble(t[i], c[i - first]))
    {
      FailAtLine(tokens, fileName,
        "vertex " + std::to_string(v) + " has a colour value that is not a number");
    }
    isFloat = isFloat || t[i].find_first_of(".eE") != std::string::npos;
  }
  if (last == first + 3)
  {
    c[3] = isFloat ? 1.0 : 255.0;
  }
  for (int i = 0; i < 4; ++i)
  {
    const double scaled = isFloat ? c[i] * 255.0 : c[i];
    rgba[i] = static_cast<unsigned char>(std::min(255.0, std::max(0.0, std::round(scaled))));
  }
}

// The vertex lines: the position, and the colour when the header announced one.
void ReadVertices(OFFTokens& tokens, const OFFHeader& header, const std::string& fileName,
  vtkPoints* points, vtkUnsignedCharArray* colors)
{
  const long long nv = header.Vertices;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  colors->SetName("Colors");
  colors->SetNumberOfComponents(4);
  if (header.HasColor)
  {
    colors->SetNumberOfTuples(nv);
  }
  std::vector<std::string_view> t;
  for (long long v = 0; v < nv; ++v)
  {
    if (!tokens.NextLine(t))
    {
      throw OFFError(fileName + ": the file ends after " + std::to_string(v) + " of " +
                     std::to_string(nv) + " vertices");
    }
    double x[3];
    for (int c = 0; c < 3; ++c)
    {
      if (t.size() < 3 || !ParseDouble(t[c], x[c]) || !std::isfinite(x[c]))
      {
        FailAtLine(
          tokens, fileName, "vertex " + std::to_string(v) + " needs three finite coordinates");
      }
    }
    points->SetPoint(v, x);
    if (header.HasColor)
    {
      unsigned char rgba[4] = { 255, 255, 255, 255 };
      ReadColor(t, header, v, tokens, fileName, rgba);
      colors->SetTypedTuple(v, rgba);
    }
  }
}

// The face lines: a vertex count of at least 3, then that many ids of vertices read above.
void ReadFaces(
  OFFTokens& tokens, const OFFHeader& header, const std::string& fileName, vtkCellArray* polys)
{
  const long long nv = header.Vertices;
  const long long nf = header.Faces;
  polys->AllocateEstimate(nf, 3);
  std::vector<std::string_view> t;
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < nf; ++f)
  {
    if (!tokens.NextLine(t))
    {
      throw OFFError(fileName + ": the file ends after " + std::to_string(f) + " of " +
                     std::to_string(nf) + " faces");
    }
    long long n = 0;
    if (!ParseInt(t[0], n) || n < 3 || static_cast<size_t>(n) + 1 > t.size())
    {
      FailAtLine(tokens, fileName,
        "face " + std::to_string(f) + " needs a vertex count of at least 3 and that many ids");
    }
    ids.resize(static_cast<size_t>(n));
    for (long long i = 0; i < n; ++i)
    {
      long long id = 0;
      if (!ParseInt(t[1 + i], id))
      {
        FailAtLine(tokens, fileName,
          "face " + std::to_string(f) + " has a vertex id that is not an integer: '" +
            std::string(t[1 + i]) + "'");
      }
      if (id < 0 || id >= nv)
      {
        FailAtLine(tokens, fileName,
          "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
            ", but the file has " + std::to_string(nv) + " vertices");
      }
      ids[i] = static_cast<vtkIdType>(id);
    }
    polys->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshOFFReader::vtkMIMeshOFFReader()
  : FileName(nullptr)
{
  this->SetNumberOfInputPorts(0);
}

vtkMIMeshOFFReader::~vtkMIMeshOFFReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMIMeshOFFReader::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No file name given.");
    return 0;
  }
  const std::string fileName = this->FileName;
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    vtkErrorMacro(<< fileName << ": cannot open the file");
    return 0;
  }
  // Read in blocks into one string (a stream's rdbuf copy goes through a stringbuf that
  // grows by doubling, and str() copies it once more), room for a regular file's size made
  // first, so that the string does not grow by doubling either.
  std::string text;
  {
    std::error_code ec;
    const auto size = std::filesystem::file_size(fileName, ec);
    if (!ec && std::filesystem::is_regular_file(fileName, ec) && !ec && size < (size_t(1) << 40))
    {
      text.reserve(static_cast<size_t>(size));
    }
    std::vector<char> block(1 << 20);
    while (in.read(block.data(), static_cast<std::streamsize>(block.size())) || in.gcount() > 0)
    {
      text.append(block.data(), static_cast<size_t>(in.gcount()));
    }
  }
  OFFTokens tokens(std::move(text));

  // Read in the file's order, so that the first defect in the file is the one reported.
  try
  {
    const OFFHeader header = ReadHeader(tokens, fileName);
    vtkNew<vtkPoints> points;
    vtkNew<vtkUnsignedCharArray> colors;
    ReadVertices(tokens, header, fileName, points, colors);
    vtkNew<vtkCellArray> polys;
    ReadFaces(tokens, header, fileName, polys);

    output->SetPoints(points);
    output->SetPolys(polys);
    if (header.HasColor)
    {
      output->GetPointData()->SetScalars(colors);
    }
  }
  catch (const OFFError& e)
  {
    vtkErrorMacro(<< e.what());
    output->Initialize();
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMIMeshOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
