#include "vtkMIMeshJSONSupport.h"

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
  const auto version = doc.find("version");
  if (version == doc.end() || !version->is_number_integer() || version->get<int>() < 1)
  {
    throw Error("'version' must be a positive integer");
  }
  if (version->get<int>() > 1)
  {
    throw Error("version " + std::to_string(version->get<int>()) +
                " is newer than this reader, which reads version 1");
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
