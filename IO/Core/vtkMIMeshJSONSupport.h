// Private to MIMesh::IOCore: the JSON helpers its file readers share (nlohmann stays private
// to this module). Every helper throws vtkMIMeshJSONSupport::Error with a message that says
// what is wrong; the reader prefixes its file name.
#ifndef vtkMIMeshJSONSupport_h
#define vtkMIMeshJSONSupport_h

#include "vtkType.h"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace vtkMIMeshJSONSupport
{
using json = nlohmann::json;

struct Error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// "line L, column C" of byte `byte` in `text`.
std::string LineAndColumn(const std::string& text, size_t byte);

/// Reads `fileName` as JSON with comments; throws "cannot open the file" or "not valid JSON
/// at line L, column C: ...".
json Parse(const std::string& fileName);

/// Checks that `doc` is an object whose 'format' is `format` and whose 'version' is 1.
void CheckFormat(
  const json& doc, const std::string& format, const std::string& what, const std::string& members);

/// An integer id, or "`what` must be an integer, found ...".
vtkIdType ToId(const json& value, const std::string& what);

/// The member `key` of `object`, or "`where` has no 'key'".
const json& Member(const json& object, const char* key, const std::string& where);
}

#endif
