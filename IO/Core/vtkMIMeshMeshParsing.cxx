#include "vtkMIMeshMeshParsing.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <charconv>
#include <cstdlib>
#include <cstring>

namespace
{
// Copies `text` into a NUL-terminated buffer and runs `parse` (strtof or strtod) on it: the
// number must take the whole token. A real number longer than 400 characters is refused.
template <typename Real, typename Parse>
bool ParseReal(std::string_view text, Real& value, Parse parse)
{
  char buffer[401];
  if (text.empty() || text.size() >= sizeof(buffer))
  {
    return false;
  }
  std::memcpy(buffer, text.data(), text.size());
  buffer[text.size()] = '\0';
  char* end = nullptr;
  value = parse(buffer, &end);
  return end == buffer + text.size();
}
}

bool vtkMIMeshMeshParsing::ParseInteger(std::string_view text, long long& value)
{
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  return !text.empty() && result.ec == std::errc() && result.ptr == end;
}

bool vtkMIMeshMeshParsing::ParseFloat(std::string_view text, float& value)
{
  return ParseReal(text, value, [](const char* s, char** end) { return std::strtof(s, end); });
}

bool vtkMIMeshMeshParsing::ParseDouble(std::string_view text, double& value)
{
  return ParseReal(text, value, [](const char* s, char** end) { return std::strtod(s, end); });
}

void vtkMIMeshMeshParsing::Tokenize(
  std::string_view line, bool comments, std::vector<std::string_view>& tokens)
{
  tokens.clear();
  size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && IsBlank(line[i]))
    {
      ++i;
    }
    if (i == line.size() || (comments && line[i] == '#'))
    {
      return;
    }
    const size_t start = i;
    while (i < line.size() && !IsBlank(line[i]) && !(comments && line[i] == '#'))
    {
      ++i;
    }
    tokens.push_back(line.substr(start, i - start));
  }
}

vtkSmartPointer<vtkPolyData> vtkMIMeshMeshParsing::MakeMesh(std::vector<float>& coordinates,
  std::vector<vtkIdType>& offsets, std::vector<vtkIdType>& connectivity)
{
  vtkNew<vtkFloatArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(static_cast<vtkIdType>(coordinates.size() / 3));
  std::copy(coordinates.begin(), coordinates.end(), xyz->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(xyz);

  vtkNew<vtkIdTypeArray> offsetArray;
  offsetArray->SetNumberOfValues(static_cast<vtkIdType>(offsets.size()));
  std::copy(offsets.begin(), offsets.end(), offsetArray->GetPointer(0));
  vtkNew<vtkIdTypeArray> connectivityArray;
  connectivityArray->SetNumberOfValues(static_cast<vtkIdType>(connectivity.size()));
  std::copy(connectivity.begin(), connectivity.end(), connectivityArray->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsetArray, connectivityArray);

  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}
