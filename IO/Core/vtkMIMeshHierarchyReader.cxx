#include "vtkMIMeshHierarchyReader.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshHierarchyFormat.h"
#include "vtkMIMeshHierarchyParser.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMIMeshHierarchyReader);

namespace
{
namespace fs = std::filesystem;
namespace format = vtkMIMeshHierarchyFormat;

using vtkMIMeshHierarchyParser::Attribute;
using vtkMIMeshHierarchyParser::FormatError;
using vtkMIMeshHierarchyParser::Parsed;

// The base mesh M^0 from the counts and the base triangles (its points are placeholders:
// the positions come later, for every vertex at once).
vtkSmartPointer<vtkMIMeshHierarchy> BuildBase(const Parsed& p)
{
  if (p.K < 1 || p.V0 < 4 || p.F0 < 4)
  {
    throw FormatError("a MIMesh needs at least 1 input and a base mesh of 4 vertices and 4 faces; "
                      "the file has " +
                      std::to_string(p.K) + ", " + std::to_string(p.V0) + " and " +
                      std::to_string(p.F0));
  }
  if (p.V0 > 3 * p.F0)
  {
    throw FormatError(std::to_string(p.V0) + " base vertices cannot all be in " +
                      std::to_string(p.F0) + " triangles");
  }
  vtkNew<vtkPolyData> base;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(static_cast<vtkIdType>(p.V0));
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(p.V0); ++v)
  {
    points->SetPoint(v, 0.0, 0.0, 0.0);
  }
  vtkNew<vtkCellArray> polys;
  for (std::uint64_t f = 0; f < p.F0; ++f)
  {
    vtkIdType t[3];
    for (int i = 0; i < 3; ++i)
    {
      if (p.Triangles[f][i] >= p.V0)
      {
        throw FormatError("base triangle " + std::to_string(f) + ": vertex " +
                          std::to_string(p.Triangles[f][i]) + " is out of range (" +
                          std::to_string(p.V0) + " base vertices)");
      }
      t[i] = static_cast<vtkIdType>(p.Triangles[f][i]);
    }
    polys->InsertNextCell(3, t);
  }
  base->SetPoints(points);
  base->SetPolys(polys);
  auto h = vtkSmartPointer<vtkMIMeshHierarchy>::New();
  if (!h->InitializeBase(base, static_cast<int>(p.K)))
  {
    throw FormatError(h->GetLastError());
  }
  return h;
}

// The splits replayed in the file's order give back the writer's face and vertex ids; each
// must split a face that exists and is still a leaf, and together they must make exactly
// the vertices the file has positions for.
void ReplaySplits(const Parsed& p, vtkMIMeshHierarchy* h)
{
  if (p.V < p.V0 || p.S > (std::uint64_t(1) << 31) / 4)
  {
    throw FormatError(std::to_string(p.V) + " vertices for " + std::to_string(p.V0) +
                      " base vertices and " + std::to_string(p.S) + " splits");
  }
  h->Reserve(static_cast<vtkIdType>(p.V), static_cast<vtkIdType>(p.F0 + 4 * p.S));
  for (std::uint64_t i = 0; i < p.S; ++i)
  {
    const auto f = static_cast<vtkIdType>(p.Splits[i]);
    if (f < 0 || f >= h->GetNumberOfFaces() || h->GetFaceNumberOfChildren(f) != 0 ||
        h->Subdivide(f) < 0)
    {
      throw FormatError(
        "split " + std::to_string(i) + ": face " + std::to_string(p.Splits[i]) +
        (f >= 0 && f < h->GetNumberOfFaces() ? " is split already" : " does not exist yet"));
    }
    if (h->GetNumberOfVertices() > static_cast<vtkIdType>(p.V))
    {
      throw FormatError("split " + std::to_string(i) + " makes more vertices than the " +
                        std::to_string(p.V) + " the file has");
    }
  }
  if (h->GetNumberOfVertices() != static_cast<vtkIdType>(p.V))
  {
    throw FormatError("the splits make " + std::to_string(h->GetNumberOfVertices()) +
                      " vertices, the file has positions for " + std::to_string(p.V));
  }
}

// The K positions of every vertex, which must be finite.
void SetPositions(const Parsed& p, vtkMIMeshHierarchy* h)
{
  for (std::uint64_t k = 0; k < p.K; ++k)
  {
    for (vtkIdType v = 0; v < static_cast<vtkIdType>(p.V); ++v)
    {
      const double* x = p.Positions[k].data() + 3 * v;
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
      {
        throw FormatError("vertex " + std::to_string(v) + " on input " + std::to_string(k) +
                          " has a position that is not a finite number");
      }
      h->SetPosition(static_cast<int>(k), v, x);
    }
  }
}

// A string attribute as a field array. The input file names (one per input) are resolved
// against the file's directory (CheckInputs says whether they exist).
vtkSmartPointer<vtkStringArray> StringArray(
  const Attribute& a, std::uint64_t K, const fs::path& dir)
{
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(a.Name.c_str());
  array->SetNumberOfComponents(static_cast<int>(a.Components));
  const bool paths = a.Name == vtkMIMeshArrayNames::InputFiles();
  if (paths && (a.Strings.size() != K || a.Components != 1))
  {
    throw FormatError("attribute '" + a.Name + "' has " + std::to_string(a.Strings.size()) +
                      " names for " + std::to_string(K) + " inputs");
  }
  for (size_t k = 0; k < a.Strings.size(); ++k)
  {
    std::string value = a.Strings[k];
    if (paths)
    {
      const fs::path given(value);
      const fs::path resolved = (given.is_absolute() ? given : dir / given).lexically_normal();
      value = resolved.string();
    }
    array->InsertNextValue(value);
  }
  return array;
}

// A number attribute as a field array: doubles, or integers as vtkIdType.
vtkSmartPointer<vtkDataArray> NumberArray(const Attribute& a)
{
  vtkSmartPointer<vtkDataArray> array;
  if (a.Type == format::DoubleArray)
  {
    array = vtkSmartPointer<vtkDoubleArray>::New();
  }
  else
  {
    array = vtkSmartPointer<vtkIdTypeArray>::New();
  }
  array->SetName(a.Name.c_str());
  array->SetNumberOfComponents(static_cast<int>(a.Components));
  array->SetNumberOfTuples(static_cast<vtkIdType>(a.Tuples));
  for (std::uint64_t j = 0; j < a.Tuples * a.Components; ++j)
  {
    const double x =
      a.Type == format::DoubleArray ? a.Doubles[j] : static_cast<double>(a.Integers[j]);
    array->SetComponent(
      static_cast<vtkIdType>(j / a.Components), static_cast<int>(j % a.Components), x);
  }
  return array;
}

// Every attribute into the hierarchy's field data, in the file's order; the input file
// names must be among them.
void AddAttributes(
  const Parsed& p, vtkMIMeshHierarchy* h, const fs::path& dir, bool checkInputFiles)
{
  bool haveInputs = false;
  for (const Attribute& a : p.Attributes)
  {
    if (a.Type == format::StringArray)
    {
      h->GetFieldData()->AddArray(StringArray(a, p.K, dir));
      haveInputs = haveInputs || a.Name == vtkMIMeshArrayNames::InputFiles();
    }
    else
    {
      h->GetFieldData()->AddArray(NumberArray(a));
    }
  }
  if (!haveInputs)
  {
    throw FormatError(
      std::string("no input file names (attribute ") + vtkMIMeshArrayNames::InputFiles() + ")");
  }
  const std::string changed = checkInputFiles ? vtkMIMeshHierarchyReader::CheckInputs(h) : "";
  if (!changed.empty())
  {
    throw FormatError(changed);
  }
}
} // namespace

std::string vtkMIMeshHierarchyReader::CheckInputs(vtkMIMeshHierarchy* h)
{
  vtkFieldData* field = h ? h->GetFieldData() : nullptr;
  auto* files =
    field ? vtkStringArray::SafeDownCast(field->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()))
          : nullptr;
  if (!files)
  {
    return std::string("no input file names (attribute ") + vtkMIMeshArrayNames::InputFiles() + ")";
  }
  auto* sizes = vtkDataArray::SafeDownCast(field->GetAbstractArray(format::InputSizes));
  auto* hashes = vtkStringArray::SafeDownCast(field->GetAbstractArray(format::InputHashes));
  const vtkIdType K = files->GetNumberOfValues();
  const bool recorded =
    sizes && hashes && sizes->GetNumberOfTuples() == K && hashes->GetNumberOfValues() == K;
  for (vtkIdType k = 0; k < K; ++k)
  {
    const std::string file = files->GetValue(k);
    const std::string input = "input " + std::to_string(k) + ", " + file + ",";
    if (!fs::exists(file))
    {
      return input + " is missing";
    }
    std::uint64_t size = 0;
    std::string hash;
    if (!recorded)
    {
      continue; // written before the inputs' sizes and hashes were recorded
    }
    const std::string remedy = ": rebuild the MIMesh, or restore the input";
    const auto then = static_cast<std::uint64_t>(sizes->GetComponent(k, 0));
    if (!format::Fingerprint(file, size, hash))
    {
      return input + " cannot be read";
    }
    if (size != then)
    {
      return input + " has changed since the MIMesh was built (" + std::to_string(then) +
             " bytes then, " + std::to_string(size) + " now)" + remedy;
    }
    if (hash != hashes->GetValue(k))
    {
      return input + " has changed since the MIMesh was built (same size, content hash " +
             hashes->GetValue(k) + " then, " + hash + " now)" + remedy;
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
vtkMIMeshHierarchyReader::vtkMIMeshHierarchyReader()
  : FileName(nullptr)
  , CheckInputFiles(1)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

vtkMIMeshHierarchyReader::~vtkMIMeshHierarchyReader()
{
  this->SetFileName(nullptr);
}

int vtkMIMeshHierarchyReader::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkMIMeshHierarchy");
  return 1;
}

int vtkMIMeshHierarchyReader::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMIMeshHierarchy::MakeOutput(outputVector);
  return 1;
}

vtkMIMeshHierarchy* vtkMIMeshHierarchyReader::GetOutput()
{
  return vtkMIMeshHierarchy::SafeDownCast(this->GetOutputDataObject(0));
}

//------------------------------------------------------------------------------
int vtkMIMeshHierarchyReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->LastError.clear();
  this->Encoding.clear();
  this->FileSize = 0;
  vtkMIMeshHierarchy* output = vtkMIMeshHierarchy::GetData(outputVector);
  const std::string file = this->FileName ? this->FileName : "";
  auto fail = [&](const std::string& message)
  {
    this->LastError = file.empty() ? message : file + ": " + message;
    vtkErrorMacro(<< this->LastError);
    if (output)
    {
      output->Initialize();
    }
    return 0;
  };
  if (file.empty())
  {
    return fail("no file name given");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in)
  {
    return fail("cannot open the file");
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  this->FileSize = static_cast<vtkTypeInt64>(bytes.size());

  // The whole file is parsed, then the MIMesh is rebuilt as the writer made it: the base
  // mesh, the splits replayed in their order, the positions, the field arrays. Nothing
  // reaches the output until all of it has been checked.
  try
  {
    const Parsed p = vtkMIMeshHierarchyParser::Parse(bytes, this->Encoding);
    vtkSmartPointer<vtkMIMeshHierarchy> h = BuildBase(p);
    ReplaySplits(p, h);
    SetPositions(p, h);
    AddAttributes(p, h, fs::absolute(fs::path(file)).parent_path(), this->CheckInputFiles != 0);
    output->ShallowCopy(h);
  }
  catch (const FormatError& e)
  {
    return fail(e.what());
  }
  return 1;
}

void vtkMIMeshHierarchyReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "CheckInputFiles: " << this->CheckInputFiles << "\n";
}
