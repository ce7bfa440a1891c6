#include "vtkMIMeshJSONSupport.h"

#include <algorithm>
#include <cstdint>

#include <fstream>
#include <sstream>

namespace vtkMIMeshJSONSupport
{
std::string LineAndColumn(const std::string& text, size_t byte)
{
  size_t line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i)
  {
    if (text[i] == '\n')
    {
      ++line;
      column = 1;
    }
    else
    {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

json Parse(const std::string& fileName)
{
  std::ifstream in(fileName);
  if (!in)
  {
    throw Error("cannot open the file");
  }
  std::stringstream text;
  text << in.rdbuf();
  try
  {
    return json::parse(text.str(), nullptr, true, /*ignore_comments=*/true);
  }
  catch (const json::parse_error& e)
  {
    std::string what = e.what();
    const auto colon = what.rfind(": ");
    throw Error("not valid JSON at " + LineAndColumn(text.str(), e.byte ? e.byte - 1 : 0) +
                (colon == std::string::npos ? "" : ": " + what.substr(colon + 2)));
  }
  catch (const json::out_of_range& e)
  {
    // A number beyond double's range (1e999): no finite value to read.
    const std::string what = e.what();
    const auto bracket = what.find("] ");
    throw Error(
      "not valid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)));
  }
}

void CheckFormat(
  const json& doc, const std::string& format, const std::string& what, const std::string& members)
{
  if (!doc.is_object())
  {
    throw Error("expected a JSON object with " + members);
  }
  const auto f = doc.find("format");
  if (f == doc.end() || *f != format)
  {
    throw Error("not " + what + ": 'format' must be \"" + format + "\"");
  }
  // Read as the JSON number it is (a signed or unsigned 64-bit integer), never narrowed: a
  // version of 2^32 + 1 is not version 1.
  const auto version = doc.find("version");
  const bool integer = version != doc.end() && version->is_number_integer();
  const std::uint64_t value =
    !integer ? 0
    : version->is_number_unsigned()
      ? version->get<std::uint64_t>()
      : static_cast<std::uint64_t>(std::max<std::int64_t>(0, version->get<std::int64_t>()));
  if (value < 1)
  {
    throw Error("'version' must be a positive integer");
  }
  if (value > 1)
  {
    throw Error(
      "version " + std::to_string(value) + " is newer than this reader, which reads version 1");
  }
}

vtkIdType ToId(const json& value, const std::string& what)
{
  if (!value.is_number_integer())
  {
    throw Error(what + " must be an integer, found " + value.dump());
  }
  return value.get<vtkIdType>();
}

const json& Member(const json& object, const char* key, const std::string& where)
{
  const auto it = object.find(key);
  if (it == object.end())
  {
    throw Error(where + " has no '" + key + "'");
  }
  return *it;
}
}
