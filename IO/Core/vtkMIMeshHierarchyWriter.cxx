#include "vtkMIMeshHierarchyWriter.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshHierarchyFormat.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMIMeshHierarchyWriter);

namespace
{
namespace fs = std::filesystem;
namespace format = vtkMIMeshHierarchyFormat;

// What the file holds, gathered from the hierarchy once for both encodings.
struct Content
{
  int K = 0;
  vtkIdType V0 = 0, F0 = 0, V = 0;
  std::vector<std::array<vtkIdType, 3>> Triangles;
  std::vector<vtkIdType> Splits;
  std::vector<vtkDoubleArray*> Positions; // K arrays of 3V, owned by the hierarchy
  struct Attribute
  {
    std::string Name;
    std::uint8_t Type;
    int Components;
    vtkIdType Tuples;
    std::vector<double> Doubles;
    std::vector<std::int64_t> Integers;
    std::vector<std::string> Strings;
  };
  std::vector<Attribute> Attributes;
};

bool IsIntegral(int type)
{
  switch (type)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_LONG_LONG:
    case VTK_ID_TYPE:
      return true;
    default:
      return false;
  }
}

template <typename T>
void Put(std::string& out, T value)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

void PutString(std::string& out, const std::string& s)
{
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}

std::string Number(double x, bool full)
{
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), full ? "%.17g" : "%.9g", x);
  return buffer;
}

// The counts, the base triangles, the positions and the splits. Replaying the splits in
// the order their children were made (by their first child's id) gives the reader the same
// face and vertex ids. Returns why the hierarchy cannot be written, or an empty string.
std::string GatherStructure(vtkMIMeshHierarchy* h, Content& c)
{
  c.K = h->GetNumberOfInputs();
  c.V0 = h->GetNumberOfBaseVertices();
  c.F0 = h->GetNumberOfBaseFaces();
  c.V = h->GetNumberOfVertices();
  for (vtkIdType f = 0; f < c.F0; ++f)
  {
    vtkIdType t[3];
    h->GetFaceVertices(f, t);
    c.Triangles.push_back({ t[0], t[1], t[2] });
  }
  std::vector<std::pair<vtkIdType, vtkIdType>> splits;
  for (vtkIdType f = 0; f < h->GetNumberOfFaces(); ++f)
  {
    const int children = h->GetFaceNumberOfChildren(f);
    if (children == 4)
    {
      splits.push_back({ h->GetFaceChild(f, 0), f });
    }
    else if (children != 0)
    {
      return "face " + std::to_string(f) + " has " + std::to_string(children) +
             " children; format version 1 has only 4-to-1 splits";
    }
  }
  std::sort(splits.begin(), splits.end());
  for (const auto& s : splits)
  {
    c.Splits.push_back(s.second);
  }
  for (int k = 0; k < c.K; ++k)
  {
    c.Positions.push_back(h->GetPositions(k));
  }
  return std::string();
}

// One field array as an attribute; false when it is neither numbers nor strings (not kept).
// Input file names are made relative to the file's directory, so that a MIMesh moved with
// its inputs still finds them.
bool ToAttribute(vtkAbstractArray* array, const fs::path& dir, Content::Attribute& a)
{
  a.Name = array->GetName();
  a.Components = array->GetNumberOfComponents();
  a.Tuples = array->GetNumberOfTuples();
  if (auto* strings = vtkStringArray::SafeDownCast(array))
  {
    a.Type = format::StringArray;
    const bool paths = a.Name == vtkMIMeshArrayNames::InputFiles();
    for (vtkIdType j = 0; j < strings->GetNumberOfValues(); ++j)
    {
      std::string value = strings->GetValue(j);
      if (paths)
      {
        const fs::path p = fs::absolute(fs::path(value)).lexically_normal();
        const fs::path rel = p.lexically_relative(dir);
        value = rel.empty() ? p.string() : rel.string();
      }
      a.Strings.push_back(value);
    }
    return true;
  }
  auto* numbers = vtkDataArray::SafeDownCast(array);
  if (!numbers)
  {
    return false;
  }
  const bool integral = IsIntegral(numbers->GetDataType());
  a.Type = integral ? format::IntegerArray : format::DoubleArray;
  for (vtkIdType t = 0; t < a.Tuples; ++t)
  {
    for (int k = 0; k < a.Components; ++k)
    {
      const double x = numbers->GetComponent(t, k);
      if (integral)
      {
        a.Integers.push_back(static_cast<std::int64_t>(x));
      }
      else
      {
        a.Doubles.push_back(x);
      }
    }
  }
  return true;
}

// Every named field array as an attribute, in the field data's order. Returns whether the
// input file names were among them.
bool GatherAttributes(vtkFieldData* field, const fs::path& dir, Content& c)
{
  bool haveInputs = false;
  for (int i = 0; field && i < field->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = field->GetAbstractArray(i);
    if (!array || !array->GetName() || !*array->GetName())
    {
      continue;
    }
    Content::Attribute a;
    if (ToAttribute(array, dir, a))
    {
      haveInputs = haveInputs ||
                   (a.Type == format::StringArray && a.Name == vtkMIMeshArrayNames::InputFiles());
      c.Attributes.push_back(std::move(a));
    }
  }
  return haveInputs;
}

// The inputs' sizes and content hashes (format::InputSizes, InputHashes), unless the MIMesh
// has them already (it was read from a file: they describe the inputs it was built from) or an
// input cannot be read now.
void RecordProvenance(vtkFieldData* field, Content& c)
{
  auto* files =
    vtkStringArray::SafeDownCast(field->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
  if (!files || field->GetAbstractArray(format::InputHashes))
  {
    return;
  }
  Content::Attribute sizes{ format::InputSizes, format::IntegerArray, 1, files->GetNumberOfValues(),
    {}, {}, {} };
  Content::Attribute hashes{ format::InputHashes, format::StringArray, 1,
    files->GetNumberOfValues(), {}, {}, {} };
  // The files at once (each hash is a serial pass over its bytes).
  const vtkIdType K = files->GetNumberOfValues();
  std::vector<std::string> names(K), hashOf(K);
  std::vector<std::uint64_t> sizeOf(K, 0);
  std::vector<char> read(K, 0);
  for (vtkIdType k = 0; k < K; ++k)
  {
    names[k] = files->GetValue(k);
  }
  vtkSMPTools::For(0, K, 1,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType k = first; k < last; ++k)
      {
        read[k] = format::Fingerprint(names[k], sizeOf[k], hashOf[k]) ? 1 : 0;
      }
    });
  for (vtkIdType k = 0; k < K; ++k)
  {
    if (!read[k])
    {
      return;
    }
    sizes.Integers.push_back(static_cast<std::int64_t>(sizeOf[k]));
    hashes.Strings.push_back(hashOf[k]);
  }
  c.Attributes.push_back(std::move(sizes));
  c.Attributes.push_back(std::move(hashes));
}

// BINARY: the header line, the payload's size and checksum, then the payload (all
// little-endian; the caller has checked this machine is).
std::string EncodeBinary(const Content& c, bool full)
{
  std::string payload;
  Put<std::uint32_t>(payload, static_cast<std::uint32_t>(c.K));
  Put<std::uint32_t>(payload, static_cast<std::uint32_t>(c.V0));
  Put<std::uint32_t>(payload, static_cast<std::uint32_t>(c.F0));
  Put<std::uint32_t>(payload, static_cast<std::uint32_t>(c.Splits.size()));
  Put<std::uint32_t>(payload, static_cast<std::uint32_t>(c.V));
  Put<std::uint32_t>(payload, full ? 8u : 4u);
  Put<std::uint32_t>(payload, static_cast<std::uint32_t>(c.Attributes.size()));
  for (const auto& t : c.Triangles)
  {
    for (vtkIdType v : t)
    {
      Put<std::uint32_t>(payload, static_cast<std::uint32_t>(v));
    }
  }
  for (vtkIdType f : c.Splits)
  {
    Put<std::uint32_t>(payload, static_cast<std::uint32_t>(f));
  }
  for (vtkDoubleArray* p : c.Positions)
  {
    for (vtkIdType i = 0; i < 3 * c.V; ++i)
    {
      if (full)
      {
        Put<double>(payload, p->GetValue(i));
      }
      else
      {
        Put<float>(payload, static_cast<float>(p->GetValue(i)));
      }
    }
  }
  for (const auto& a : c.Attributes)
  {
    PutString(payload, a.Name);
    Put<std::uint32_t>(payload, a.Type);
    Put<std::uint32_t>(payload, static_cast<std::uint32_t>(a.Components));
    Put<std::uint64_t>(payload, static_cast<std::uint64_t>(a.Tuples));
    for (double x : a.Doubles)
    {
      Put<double>(payload, x);
    }
    for (std::int64_t x : a.Integers)
    {
      Put<std::int64_t>(payload, x);
    }
    for (const auto& s : a.Strings)
    {
      PutString(payload, s);
    }
  }
  std::string bytes = format::BinaryHeader;
  Put<std::uint64_t>(bytes, payload.size());
  Put<std::uint64_t>(bytes,
    format::Checksum(reinterpret_cast<const unsigned char*>(payload.data()), payload.size()));
  bytes += payload;
  return bytes;
}

// One attribute in TEXT: its line of name, type and sizes, then its values (strings one
// per line, numbers one tuple per line).
void EncodeTextAttribute(std::ostringstream& out, const Content::Attribute& a)
{
  out << "attribute " << nlohmann::json(a.Name).dump() << " " << a.Type << " " << a.Components
      << " " << a.Tuples << "\n";
  const size_t n = a.Doubles.size() + a.Integers.size() + a.Strings.size();
  for (size_t i = 0; i < n; ++i)
  {
    if (!a.Doubles.empty())
    {
      out << Number(a.Doubles[i], true);
    }
    else if (!a.Integers.empty())
    {
      out << a.Integers[i];
    }
    else
    {
      out << nlohmann::json(a.Strings[i]).dump();
    }
    const bool endOfLine = a.Type == format::StringArray ||
                           (i + 1) % static_cast<size_t>(std::max(1, a.Components)) == 0;
    out << (endOfLine ? "\n" : " ");
  }
}

// TEXT: the same content one element per line, with no checksum, so that it can be edited.
std::string EncodeText(const Content& c, bool full)
{
  std::ostringstream out;
  out << format::TextHeader;
  out << "inputs " << c.K << "\nbase_vertices " << c.V0 << "\nbase_faces " << c.F0 << "\nsplits "
      << c.Splits.size() << "\nvertices " << c.V << "\n";
  out << "triangles\n";
  for (const auto& t : c.Triangles)
  {
    out << t[0] << " " << t[1] << " " << t[2] << "\n";
  }
  out << "split_faces\n";
  for (size_t i = 0; i < c.Splits.size(); ++i)
  {
    out << c.Splits[i] << ((i + 1) % 16 == 0 || i + 1 == c.Splits.size() ? "\n" : " ");
  }
  for (int k = 0; k < c.K; ++k)
  {
    out << "positions " << k << "\n";
    vtkDoubleArray* p = c.Positions[k];
    for (vtkIdType v = 0; v < c.V; ++v)
    {
      const double x = p->GetValue(3 * v), y = p->GetValue(3 * v + 1), z = p->GetValue(3 * v + 2);
      out << (full ? Number(x, true) : Number(static_cast<float>(x), false)) << " "
          << (full ? Number(y, true) : Number(static_cast<float>(y), false)) << " "
          << (full ? Number(z, true) : Number(static_cast<float>(z), false)) << "\n";
    }
  }
  for (const auto& a : c.Attributes)
  {
    EncodeTextAttribute(out, a);
  }
  out << "end\n";
  return out.str();
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshHierarchyWriter::vtkMIMeshHierarchyWriter()
  : FileName(nullptr)
  , Encoding(BINARY)
  , DoublePrecision(0)
{
}

vtkMIMeshHierarchyWriter::~vtkMIMeshHierarchyWriter()
{
  this->SetFileName(nullptr);
}

int vtkMIMeshHierarchyWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMIMeshHierarchy");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMIMeshHierarchyWriter::Write()
{
  this->LastError = "nothing was written (the MIMesh could not be made)";
  this->Modified(); // a Write() always writes, even when nothing upstream changed
  this->Superclass::Write();
  return this->LastError.empty() ? 1 : 0;
}

void vtkMIMeshHierarchyWriter::WriteData()
{
  this->LastError.clear();
  this->BytesWritten = 0;
  const std::string file = this->FileName ? this->FileName : "";
  auto fail = [&](const std::string& message)
  {
    this->LastError = file.empty() ? message : file + ": " + message;
    vtkErrorMacro(<< this->LastError);
  };
  auto* h = vtkMIMeshHierarchy::SafeDownCast(this->GetInput());
  if (file.empty())
  {
    return fail("no file name given");
  }
  if (!h || h->GetNumberOfBaseFaces() == 0)
  {
    return fail("no MIMesh to write (the input is empty)");
  }
  const std::uint16_t probe = 1;
  if (*reinterpret_cast<const unsigned char*>(&probe) != 1)
  {
    return fail("this machine is big-endian; the .mimesh binary form is little-endian");
  }

  // Everything is gathered and checked before a byte is written, so a refused MIMesh
  // leaves no file behind.
  Content c;
  const std::string refused = GatherStructure(h, c);
  if (!refused.empty())
  {
    return fail(refused);
  }
  const fs::path dir = fs::absolute(fs::path(file)).parent_path().lexically_normal();
  if (!GatherAttributes(h->GetFieldData(), dir, c))
  {
    return fail(std::string("the MIMesh has no input file names (field array ") +
                vtkMIMeshArrayNames::InputFiles() +
                ", which vtkMIMeshFit copies from the base mesh)");
  }
  RecordProvenance(h->GetFieldData(), c);
  const bool full = this->DoublePrecision != 0;
  const std::string bytes = this->Encoding == BINARY ? EncodeBinary(c, full) : EncodeText(c, full);

  // A temporary file renamed into place: a failed write leaves no partial file.
  const std::string temporary = vtkMIMeshAtomicFile::TemporaryName(file);
  {
    std::ofstream out(temporary, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out)
    {
      vtkMIMeshAtomicFile::Discard(temporary);
      return fail("cannot write the file");
    }
  }
  std::string error;
  if (!vtkMIMeshAtomicFile::Commit(temporary, file, &error))
  {
    this->LastError = error;
    vtkErrorMacro(<< error);
    return;
  }
  this->BytesWritten = static_cast<vtkTypeInt64>(bytes.size());
}

void vtkMIMeshHierarchyWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Encoding: " << (this->Encoding == BINARY ? "binary" : "text") << "\n";
  os << indent << "DoublePrecision: " << this->DoublePrecision << "\n";
}
