#include "vtkMIMeshHierarchyParser.h"

#include "vtkMIMeshHierarchyFormat.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace
{
namespace format = vtkMIMeshHierarchyFormat;
using vtkMIMeshHierarchyParser::Attribute;
using vtkMIMeshHierarchyParser::FormatError;
using vtkMIMeshHierarchyParser::Parsed;

// Counts must fit what is left of the file before anything is allocated for them.
void CheckFits(
  std::uint64_t count, std::uint64_t bytesEach, std::uint64_t left, const std::string& what)
{
  if (bytesEach > 0 && count > left / bytesEach)
  {
    throw FormatError(what + ": " + std::to_string(count) + " elements do not fit in the " +
                      std::to_string(left) + " bytes left (truncated or corrupt)");
  }
}

//------------------------------------------------------------------------------
class BinaryParser
{
public:
  BinaryParser(const unsigned char* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }

  template <typename T>
  T Get(const char* what)
  {
    if (this->Size - this->At < sizeof(T))
    {
      throw FormatError(std::string("the file ends inside ") + what + " (truncated)");
    }
    T value;
    std::memcpy(&value, this->Data + this->At, sizeof(T));
    this->At += sizeof(T);
    return value;
  }

  std::string GetString(const char* what)
  {
    const auto n = this->Get<std::uint32_t>(what);
    CheckFits(n, 1, this->Left(), what);
    std::string s(reinterpret_cast<const char*>(this->Data + this->At), n);
    this->At += n;
    return s;
  }

  std::uint64_t Left() const { return this->Size - this->At; }

  Parsed Parse()
  {
    Parsed p;
    p.K = this->Get<std::uint32_t>("the counts");
    p.V0 = this->Get<std::uint32_t>("the counts");
    p.F0 = this->Get<std::uint32_t>("the counts");
    p.S = this->Get<std::uint32_t>("the counts");
    p.V = this->Get<std::uint32_t>("the counts");
    const auto positionBytes = this->Get<std::uint32_t>("the counts");
    const auto attributes = this->Get<std::uint32_t>("the counts");
    if (positionBytes != 4 && positionBytes != 8)
    {
      throw FormatError(
        "positions of " + std::to_string(positionBytes) + " bytes (4 or 8 expected)");
    }
    CheckFits(p.F0, 12, this->Left(), "base triangles");
    for (std::uint64_t f = 0; f < p.F0; ++f)
    {
      std::array<std::uint64_t, 3> t;
      for (auto& v : t)
      {
        v = this->Get<std::uint32_t>("the base triangles");
      }
      p.Triangles.push_back(t);
    }
    CheckFits(p.S, 4, this->Left(), "splits");
    for (std::uint64_t i = 0; i < p.S; ++i)
    {
      p.Splits.push_back(this->Get<std::uint32_t>("the splits"));
    }
    CheckFits(p.K, 1, this->Left(), "position sets");
    CheckFits(p.V, 3 * positionBytes * std::max<std::uint64_t>(p.K, 1), this->Left(), "positions");
    for (std::uint64_t k = 0; k < p.K; ++k)
    {
      std::vector<double> xyz(3 * p.V);
      for (auto& x : xyz)
      {
        x = positionBytes == 8 ? this->Get<double>("the positions")
                               : static_cast<double>(this->Get<float>("the positions"));
      }
      p.Positions.push_back(std::move(xyz));
    }
    CheckFits(attributes, 16, this->Left(), "attributes");
    for (std::uint32_t i = 0; i < attributes; ++i)
    {
      p.Attributes.push_back(this->GetAttribute());
    }
    if (this->Left() != 0)
    {
      throw FormatError(std::to_string(this->Left()) + " bytes after the last attribute");
    }
    return p;
  }

private:
  // An attribute: its name, type, components and tuples, then its values.
  Attribute GetAttribute()
  {
    Attribute a;
    a.Name = this->GetString("an attribute's name");
    a.Type = this->Get<std::uint32_t>("an attribute's type");
    a.Components = this->Get<std::uint32_t>("an attribute's size");
    a.Tuples = this->Get<std::uint64_t>("an attribute's size");
    const std::string what = "attribute '" + a.Name + "'";
    if (a.Components == 0 || a.Components > 1024)
    {
      throw FormatError(what + ": " + std::to_string(a.Components) + " components");
    }
    CheckFits(a.Tuples, a.Components, this->Left(), what); // at least a byte each
    const std::uint64_t n = a.Tuples * a.Components;
    if (a.Type == format::DoubleArray || a.Type == format::IntegerArray)
    {
      CheckFits(n, 8, this->Left(), what);
      for (std::uint64_t j = 0; j < n; ++j)
      {
        if (a.Type == format::DoubleArray)
        {
          a.Doubles.push_back(this->Get<double>(what.c_str()));
        }
        else
        {
          a.Integers.push_back(this->Get<std::int64_t>(what.c_str()));
        }
      }
    }
    else if (a.Type == format::StringArray)
    {
      CheckFits(n, 4, this->Left(), what);
      for (std::uint64_t j = 0; j < n; ++j)
      {
        a.Strings.push_back(this->GetString(what.c_str()));
      }
    }
    else
    {
      throw FormatError(what + ": unknown type " + std::to_string(a.Type));
    }
    return a;
  }

  const unsigned char* Data;
  std::size_t Size;
  std::size_t At = 0;
};

//------------------------------------------------------------------------------
class TextParser
{
public:
  explicit TextParser(const std::string& text)
    : Text(text)
  {
  }

  Parsed Parse()
  {
    Parsed p;
    p.K = this->Count("inputs");
    p.V0 = this->Count("base_vertices");
    p.F0 = this->Count("base_faces");
    p.S = this->Count("splits");
    p.V = this->Count("vertices");
    this->Keyword("triangles");
    CheckFits(p.F0, 6, this->Left(), "base triangles");
    for (std::uint64_t f = 0; f < p.F0; ++f)
    {
      std::istringstream line(this->Line("base triangle " + std::to_string(f)));
      std::array<std::uint64_t, 3> t;
      for (auto& v : t)
      {
        v = this->Integer(line, "base triangle " + std::to_string(f));
      }
      this->End(line, "base triangle " + std::to_string(f));
      p.Triangles.push_back(t);
    }
    this->Keyword("split_faces");
    CheckFits(p.S, 2, this->Left(), "splits");
    while (p.Splits.size() < p.S)
    {
      std::istringstream line(this->Line("the split faces"));
      std::string token;
      while (line >> token)
      {
        p.Splits.push_back(this->Parse(token, "split " + std::to_string(p.Splits.size())));
      }
    }
    if (p.Splits.size() != p.S)
    {
      throw FormatError(
        std::to_string(p.Splits.size()) + " split faces, " + std::to_string(p.S) + " expected");
    }
    CheckFits(p.K, 12, this->Left(), "position sets");
    CheckFits(p.V, 6 * std::max<std::uint64_t>(p.K, 1), this->Left(), "positions");
    for (std::uint64_t k = 0; k < p.K; ++k)
    {
      const std::string head = this->Line("positions " + std::to_string(k));
      if (head != "positions " + std::to_string(k))
      {
        throw FormatError(
          this->Where() + ": 'positions " + std::to_string(k) + "' expected, got '" + head + "'");
      }
      std::vector<double> xyz;
      xyz.reserve(3 * p.V);
      for (std::uint64_t v = 0; v < p.V; ++v)
      {
        const std::string what = "vertex " + std::to_string(v) + " on input " + std::to_string(k);
        std::istringstream line(this->Line(what));
        for (int c = 0; c < 3; ++c)
        {
          xyz.push_back(this->Real(line, what));
        }
        this->End(line, what);
      }
      p.Positions.push_back(std::move(xyz));
    }
    for (Attribute a; this->NextAttribute(a); a = Attribute())
    {
      p.Attributes.push_back(std::move(a));
    }
    if (this->At < this->Text.size() &&
        this->Text.find_first_not_of(" \t\r\n", this->At) != std::string::npos)
    {
      throw FormatError("line " + std::to_string(this->LineNumber + 1) + ": text after 'end'");
    }
    return p;
  }

private:
  // The next attribute into a; false at 'end'. Its line holds the quoted name (it may hold
  // spaces and escaped quotes), the type and the sizes; its values follow.
  bool NextAttribute(Attribute& a)
  {
    const std::string head = this->Line("'attribute' or 'end'");
    if (head == "end")
    {
      return false;
    }
    if (head.rfind("attribute \"", 0) != 0)
    {
      throw FormatError(
        this->Where() + ": 'attribute \"NAME\" ...' or 'end' expected, got '" + head + "'");
    }
    size_t close = 11;
    while (close < head.size() && head[close] != '"')
    {
      close += head[close] == '\\' ? 2 : 1;
    }
    const std::string name = head.substr(10, close + 1 - 10);
    std::istringstream line(close < head.size() ? head.substr(close + 1) : std::string());
    std::string type;
    try
    {
      a.Name = nlohmann::json::parse(name).get<std::string>();
    }
    catch (const std::exception&)
    {
      throw FormatError(
        this->Where() + ": an attribute's name must be a quoted string, got " + name);
    }
    const std::string what = "attribute '" + a.Name + "'";
    line >> type;
    a.Type = type.size() == 1 ? static_cast<std::uint8_t>(type[0]) : 0;
    a.Components = static_cast<std::uint32_t>(this->Integer(line, what));
    a.Tuples = this->Integer(line, what);
    this->End(line, what);
    if (a.Components == 0 || a.Components > 1024)
    {
      throw FormatError(
        this->Where() + ": " + what + " has " + std::to_string(a.Components) + " components");
    }
    CheckFits(a.Tuples, 2 * a.Components, this->Left(), what);
    if (a.Type == format::StringArray)
    {
      this->StringValues(a, what);
    }
    else if (a.Type == format::DoubleArray || a.Type == format::IntegerArray)
    {
      this->NumberValues(a, what);
    }
    else
    {
      throw FormatError(this->Where() + ": " + what + ": unknown type '" + type + "'");
    }
    return true;
  }

  // A string attribute's values: one quoted (JSON) string per line.
  void StringValues(Attribute& a, const std::string& what)
  {
    const std::uint64_t n = a.Tuples * a.Components;
    for (std::uint64_t j = 0; j < n; ++j)
    {
      const std::string value = this->Line(what);
      try
      {
        a.Strings.push_back(nlohmann::json::parse(value).get<std::string>());
      }
      catch (const std::exception&)
      {
        throw FormatError(this->Where() + ": " + what + ": a quoted string expected, got " + value);
      }
    }
  }

  // A number attribute's values: one tuple per line.
  void NumberValues(Attribute& a, const std::string& what)
  {
    for (std::uint64_t t = 0; t < a.Tuples; ++t)
    {
      std::istringstream values(this->Line(what));
      for (std::uint32_t c = 0; c < a.Components; ++c)
      {
        if (a.Type == format::DoubleArray)
        {
          a.Doubles.push_back(this->Real(values, what));
        }
        else
        {
          a.Integers.push_back(static_cast<std::int64_t>(this->SignedInteger(values, what)));
        }
      }
      this->End(values, what);
    }
  }

  std::uint64_t Left() const { return this->Text.size() - this->At; }
  std::string Where() const { return "line " + std::to_string(this->LineNumber); }

  std::string Line(const std::string& what)
  {
    if (this->At >= this->Text.size())
    {
      throw FormatError("the file ends before " + what + " (truncated)");
    }
    size_t end = this->Text.find('\n', this->At);
    if (end == std::string::npos)
    {
      end = this->Text.size();
    }
    std::string line = this->Text.substr(this->At, end - this->At);
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    this->At = end + 1;
    this->LineNumber++;
    return line;
  }

  void Keyword(const std::string& word)
  {
    const std::string line = this->Line("'" + word + "'");
    if (line != word)
    {
      throw FormatError(this->Where() + ": '" + word + "' expected, got '" + line + "'");
    }
  }

  std::uint64_t Count(const std::string& word)
  {
    std::istringstream line(this->Line("'" + word + "'"));
    std::string w;
    line >> w;
    if (w != word)
    {
      throw FormatError(this->Where() + ": '" + word + " N' expected");
    }
    const std::uint64_t n = this->Integer(line, word);
    this->End(line, word);
    return n;
  }

  std::uint64_t Parse(const std::string& token, const std::string& what)
  {
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(token.c_str(), &end, 10);
    if (token.empty() || token[0] == '-' || *end != '\0' || errno == ERANGE)
    {
      throw FormatError(this->Where() + ": " + what + ": '" + token + "' is not a count or id");
    }
    return v;
  }

  std::uint64_t Integer(std::istringstream& line, const std::string& what)
  {
    std::string token;
    if (!(line >> token))
    {
      throw FormatError(this->Where() + ": " + what + ": a number is missing");
    }
    return this->Parse(token, what);
  }

  long long SignedInteger(std::istringstream& line, const std::string& what)
  {
    std::string token;
    char* end = nullptr;
    if (!(line >> token))
    {
      throw FormatError(this->Where() + ": " + what + ": a number is missing");
    }
    errno = 0;
    const long long v = std::strtoll(token.c_str(), &end, 10);
    if (*end != '\0' || errno == ERANGE)
    {
      throw FormatError(this->Where() + ": " + what + ": '" + token + "' is not an integer");
    }
    return v;
  }

  double Real(std::istringstream& line, const std::string& what)
  {
    std::string token;
    char* end = nullptr;
    if (!(line >> token))
    {
      throw FormatError(this->Where() + ": " + what + ": a number is missing");
    }
    const double v = std::strtod(token.c_str(), &end);
    if (*end != '\0')
    {
      throw FormatError(this->Where() + ": " + what + ": '" + token + "' is not a number");
    }
    return v;
  }

  void End(std::istringstream& line, const std::string& what)
  {
    std::string extra;
    if (line >> extra)
    {
      throw FormatError(this->Where() + ": " + what + ": unexpected '" + extra + "'");
    }
  }

  const std::string& Text;
  size_t At = 0;
  int LineNumber = 1; // the header line was read
};
} // namespace

//------------------------------------------------------------------------------
// A binary payload is checked whole (size, then checksum) before any of it is parsed.
Parsed vtkMIMeshHierarchyParser::Parse(const std::string& bytes, std::string& encoding)
{
  const size_t eol = bytes.find('\n');
  const std::string header =
    bytes.substr(0, eol == std::string::npos ? std::min<size_t>(bytes.size(), 64) : eol + 1);
  if (header.rfind(format::Magic, 0) != 0)
  {
    throw FormatError("not a .mimesh file (it does not start with 'MIMESH')");
  }
  if (header == format::BinaryHeader)
  {
    encoding = "binary";
    const size_t start = header.size();
    if (bytes.size() < start + 16)
    {
      throw FormatError("the file ends inside its size and checksum (truncated)");
    }
    std::uint64_t size, checksum;
    std::memcpy(&size, bytes.data() + start, 8);
    std::memcpy(&checksum, bytes.data() + start + 8, 8);
    const std::uint64_t actual = bytes.size() - start - 16;
    if (size != actual)
    {
      throw FormatError("the payload should have " + std::to_string(size) +
                        " bytes, the file has " + std::to_string(actual) +
                        (actual < size ? " (truncated)" : " (extra bytes)"));
    }
    const auto* payload = reinterpret_cast<const unsigned char*>(bytes.data() + start + 16);
    if (format::Checksum(payload, actual) != checksum)
    {
      throw FormatError("the checksum does not match (the file is corrupt)");
    }
    return BinaryParser(payload, actual).Parse();
  }
  if (header == format::TextHeader)
  {
    encoding = "text";
    const std::string body = bytes.substr(header.size());
    return TextParser(body).Parse();
  }
  std::string shown = header;
  while (!shown.empty() && (shown.back() == '\n' || shown.back() == '\r'))
  {
    shown.pop_back();
  }
  throw FormatError(
    "unknown header '" + shown + "' (this reader knows 'MIMESH 1 binary' and 'MIMESH 1 text')");
}
