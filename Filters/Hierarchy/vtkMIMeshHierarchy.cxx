#include "vtkMIMeshHierarchy.h"

#include "vtkNew.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

vtkStandardNewMacro(vtkMIMeshHierarchy);

struct vtkMIMeshHierarchy::Storage
{
  int NumberOfInputs = 0;
  vtkSmartPointer<vtkMIMeshBaseTopology> Base;

  // Faces (quad-tree nodes).
  std::vector<std::array<vtkIdType, 3>> FaceVertices;
  std::vector<vtkIdType> FaceParent;
  std::vector<vtkIdType> FaceFirstChild;
  std::vector<vtkIdType> FaceBase;
  std::vector<unsigned char> FaceLevel;
  std::vector<unsigned char> FaceChildren;

  // Vertices.
  std::vector<vtkIdType> VertexFace;
  std::vector<std::array<double, 2>> VertexUV;
  std::vector<std::array<vtkIdType, 2>> VertexParents;
  std::vector<unsigned char> VertexLevel;
  std::vector<unsigned char> VertexKind;
  std::vector<vtkIdType> VertexElement;
  std::vector<vtkSmartPointer<vtkDoubleArray>> Positions;

  // Edge (smaller vertex, larger vertex) -> its midpoint: open addressing with linear probing
  // (key 0, the edge (0, 0), marks an empty slot), half full at most. Faster than
  // std::unordered_map's node per entry on the fit's and the closure's many look-ups.
  struct EdgeMap
  {
    std::vector<std::pair<std::uint64_t, vtkIdType>> Slots;
    size_t Count = 0;

    size_t size() const { return this->Count; }
    size_t Slot(std::uint64_t key) const
    {
      return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & (this->Slots.size() - 1);
    }
    vtkIdType Find(std::uint64_t key) const
    {
      if (this->Slots.empty())
      {
        return -1;
      }
      for (size_t i = this->Slot(key);; i = (i + 1) & (this->Slots.size() - 1))
      {
        if (this->Slots[i].first == key)
        {
          return this->Slots[i].second;
        }
        if (this->Slots[i].first == 0)
        {
          return -1;
        }
      }
    }
    void Insert(std::uint64_t key, vtkIdType value)
    {
      if (2 * (this->Count + 1) > this->Slots.size())
      {
        this->Rehash(std::max<size_t>(64, 2 * this->Slots.size()));
      }
      size_t i = this->Slot(key);
      while (this->Slots[i].first != 0 && this->Slots[i].first != key)
      {
        i = (i + 1) & (this->Slots.size() - 1);
      }
      this->Count += this->Slots[i].first == 0 ? 1 : 0;
      this->Slots[i] = { key, value };
    }
    void reserve(size_t n)
    {
      size_t capacity = 64;
      while (capacity < 2 * n)
      {
        capacity *= 2;
      }
      if (capacity > this->Slots.size())
      {
        this->Rehash(capacity);
      }
    }
    void Rehash(size_t capacity)
    {
      std::vector<std::pair<std::uint64_t, vtkIdType>> old(capacity, { 0, -1 });
      old.swap(this->Slots);
      this->Count = 0;
      for (const auto& e : old)
      {
        if (e.first != 0)
        {
          this->Insert(e.first, e.second);
        }
      }
    }
  };
  EdgeMap Midpoints;

  static std::uint64_t Key(vtkIdType a, vtkIdType b)
  {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b));
    const auto hi = static_cast<std::uint64_t>(std::max(a, b));
    return (hi << 32) | lo;
  }

  // The weights of vertex v on the corners of base face f; false when v is not on f.
  bool WeightsIn(vtkIdType v, vtkIdType f, double w[3]) const
  {
    const vtkIdType g = this->VertexFace[v];
    const auto& uv = this->VertexUV[v];
    // (1 - u) - v in this order: exactly 0 for a point on the edge u + v = 1 (dyadic u, v).
    const double wg[3] = { (1.0 - uv[0]) - uv[1], uv[0], uv[1] };
    return vtkMIMeshHierarchy::MapWeights(this->Base, g, wg, f, w) == 1.0;
  }

  vtkIdType AddVertex(
    vtkIdType face, const double w[3], const std::array<vtkIdType, 2>& parents, int level)
  {
    const auto& corners = this->Base->Face(face);
    const auto& edges = this->Base->FaceEdges(face);
    int zeros = 0, zero = -1, one = -1;
    for (int i = 0; i < 3; ++i)
    {
      zeros += w[i] == 0.0 ? 1 : 0;
      zero = w[i] == 0.0 ? i : zero;
      one = w[i] == 1.0 ? i : one;
    }
    unsigned char kind = IN_BASE_FACE;
    vtkIdType element = face, keep = face;
    if (zeros == 2)
    {
      kind = ON_BASE_VERTEX;
      element = corners[one];
      keep = this->SmallestFaceAround(element);
    }
    else if (zeros == 1)
    {
      // Edge i joins corners i and i + 1: the one without corner `zero` is edge zero + 1.
      kind = ON_BASE_EDGE;
      element = edges[(zero + 1) % 3];
      const auto [f1, f2] = this->Base->EdgeFaces(element);
      keep = std::min(f1, f2);
    }
    const vtkIdType id = static_cast<vtkIdType>(this->VertexFace.size());
    std::array<double, 2> uv = { w[1], w[2] };
    if (keep != face)
    {
      double wk[3];
      vtkMIMeshHierarchy::MapWeights(this->Base, face, w, keep, wk);
      uv = { wk[1], wk[2] };
    }
    this->VertexFace.push_back(keep);
    this->VertexUV.push_back(uv);
    this->VertexParents.push_back(parents);
    this->VertexLevel.push_back(static_cast<unsigned char>(level));
    this->VertexKind.push_back(kind);
    this->VertexElement.push_back(element);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double none[3] = { nan, nan, nan };
    for (auto& positions : this->Positions)
    {
      positions->InsertNextTypedTuple(none);
    }
    return id;
  }

  vtkIdType SmallestFaceAround(vtkIdType baseVertex) const
  {
    for (vtkIdType f = 0; f < this->Base->GetNumberOfFaces(); ++f)
    {
      const auto& c = this->Base->Face(f);
      if (std::find(c.begin(), c.end(), baseVertex) != c.end())
      {
        return f;
      }
    }
    return -1;
  }
};

double vtkMIMeshHierarchy::MapWeights(
  const vtkMIMeshBaseTopology* base, vtkIdType from, const double w[3], vtkIdType to, double out[3])
{
  const auto& source = base->Face(from);
  const auto& target = base->Face(to);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const auto at = std::find(source.begin(), source.end(), target[i]);
    out[i] = at == source.end() ? 0.0 : w[at - source.begin()];
    sum += out[i];
  }
  return sum;
}

vtkMIMeshHierarchy::vtkMIMeshHierarchy()
  : Data(std::make_shared<Storage>())
{
}

vtkMIMeshHierarchy::~vtkMIMeshHierarchy() = default;

vtkMIMeshHierarchy* vtkMIMeshHierarchy::GetData(vtkInformation* info)
{
  return info ? vtkMIMeshHierarchy::SafeDownCast(info->Get(DATA_OBJECT())) : nullptr;
}

vtkMIMeshHierarchy* vtkMIMeshHierarchy::GetData(vtkInformationVector* v, int i)
{
  return vtkMIMeshHierarchy::GetData(v->GetInformationObject(i));
}

void vtkMIMeshHierarchy::MakeOutput(vtkInformationVector* outputVector, int port)
{
  vtkInformation* info = outputVector->GetInformationObject(port);
  if (!vtkMIMeshHierarchy::GetData(info))
  {
    vtkNew<vtkMIMeshHierarchy> output;
    info->Set(vtkDataObject::DATA_OBJECT(), output);
  }
}

void vtkMIMeshHierarchy::Initialize()
{
  this->Superclass::Initialize();
  this->Data = std::make_shared<Storage>();
  this->LastError.clear();
}

void vtkMIMeshHierarchy::ShallowCopy(vtkDataObject* source)
{
  if (auto* other = vtkMIMeshHierarchy::SafeDownCast(source))
  {
    this->Data = other->Data;
  }
  this->Superclass::ShallowCopy(source);
}

void vtkMIMeshHierarchy::DeepCopy(vtkDataObject* source)
{
  if (auto* other = vtkMIMeshHierarchy::SafeDownCast(source))
  {
    auto copy = std::make_shared<Storage>(*other->Data);
    for (auto& positions : copy->Positions)
    {
      auto deep = vtkSmartPointer<vtkDoubleArray>::New();
      deep->DeepCopy(positions);
      positions = deep;
    }
    // The base topology is not changed after InitializeBase: sharing it is a copy.
    this->Data = copy;
  }
  this->Superclass::DeepCopy(source);
}

unsigned long vtkMIMeshHierarchy::GetActualMemorySize()
{
  const Storage& s = *this->Data;
  std::size_t bytes =
    s.FaceVertices.size() * (sizeof(s.FaceVertices[0]) + 3 * sizeof(vtkIdType) + 2);
  bytes += s.VertexFace.size() * (sizeof(vtkIdType) * 4 + sizeof(double) * 2 + 2);
  bytes += s.Midpoints.Slots.size() * (sizeof(std::uint64_t) + sizeof(vtkIdType));
  unsigned long kib =
    this->Superclass::GetActualMemorySize() + static_cast<unsigned long>(bytes / 1024);
  for (const auto& positions : s.Positions)
  {
    kib += positions->GetActualMemorySize();
  }
  return kib;
}

bool vtkMIMeshHierarchy::InitializeBase(vtkPolyData* base, int numberOfInputs)
{
  this->Initialize();
  if (numberOfInputs < 1 || numberOfInputs > GetMaximumNumberOfInputs())
  {
    this->LastError = "a MIMesh needs 1 to " + std::to_string(GetMaximumNumberOfInputs()) +
                      " inputs, " + std::to_string(numberOfInputs) + " were given";
    return false;
  }
  // The topology every stage fed by this base mesh reads (Get keeps it with the mesh).
  std::string error;
  vtkSmartPointer<vtkMIMeshBaseTopology> topology = vtkMIMeshBaseTopology::Get(base, error);
  if (!topology)
  {
    this->LastError = "the base mesh: " + error;
    return false;
  }
  Storage& s = *this->Data;
  s.Base = topology;
  s.NumberOfInputs = numberOfInputs;
  for (int k = 0; k < numberOfInputs; ++k)
  {
    auto positions = vtkSmartPointer<vtkDoubleArray>::New();
    positions->SetNumberOfComponents(3);
    s.Positions.push_back(positions);
  }
  for (vtkIdType v = 0; v < topology->GetNumberOfVertices(); ++v)
  {
    const vtkIdType f = s.SmallestFaceAround(v);
    if (f < 0)
    {
      this->Initialize();
      this->LastError = "base vertex " + std::to_string(v) + " is in no face";
      return false;
    }
    const auto& c = topology->Face(f);
    double w[3];
    for (int i = 0; i < 3; ++i)
    {
      w[i] = c[i] == v ? 1.0 : 0.0;
    }
    s.AddVertex(f, w, { -1, -1 }, 0);
  }
  for (vtkIdType f = 0; f < topology->GetNumberOfFaces(); ++f)
  {
    const auto& c = topology->Face(f);
    s.FaceVertices.push_back({ c[0], c[1], c[2] });
    s.FaceParent.push_back(-1);
    s.FaceFirstChild.push_back(-1);
    s.FaceBase.push_back(f);
    s.FaceLevel.push_back(0);
    s.FaceChildren.push_back(0);
  }
  this->Modified();
  return true;
}

vtkIdType vtkMIMeshHierarchy::Subdivide(vtkIdType face)
{
  Storage& s = *this->Data;
  if (face < 0 || face >= this->GetNumberOfFaces() || s.FaceChildren[face] != 0)
  {
    return -1;
  }
  if (s.FaceLevel[face] == std::numeric_limits<unsigned char>::max())
  {
    return -1;
  }
  const auto v = s.FaceVertices[face];
  const vtkIdType f = s.FaceBase[face];
  const int level = s.FaceLevel[face] + 1;
  vtkIdType m[3];
  for (int i = 0; i < 3; ++i)
  {
    const vtkIdType a = v[i], b = v[(i + 1) % 3];
    const vtkIdType found = s.Midpoints.Find(Storage::Key(a, b));
    if (found >= 0)
    {
      m[i] = found;
      continue;
    }
    double wa[3], wb[3], w[3];
    s.WeightsIn(a, f, wa);
    s.WeightsIn(b, f, wb);
    for (int j = 0; j < 3; ++j)
    {
      w[j] = 0.5 * (wa[j] + wb[j]); // section 3.3: the midpoint of the edge's two parameters
    }
    m[i] = s.AddVertex(f, w, { a, b }, level);
    s.Midpoints.Insert(Storage::Key(a, b), m[i]);
  }
  const vtkIdType first = this->GetNumberOfFaces();
  const std::array<vtkIdType, 3> children[4] = { { v[0], m[0], m[2] }, { m[0], v[1], m[1] },
    { m[2], m[1], v[2] }, { m[0], m[1], m[2] } };
  for (const auto& c : children)
  {
    s.FaceVertices.push_back(c);
    s.FaceParent.push_back(face);
    s.FaceFirstChild.push_back(-1);
    s.FaceBase.push_back(f);
    s.FaceLevel.push_back(static_cast<unsigned char>(level));
    s.FaceChildren.push_back(0);
  }
  s.FaceFirstChild[face] = first;
  s.FaceChildren[face] = 4;
  this->Modified();
  return first;
}

bool vtkMIMeshHierarchy::Reserve(vtkIdType numberOfVertices, vtkIdType numberOfFaces)
{
  this->LastError.clear();
  if (numberOfVertices < 0 || numberOfFaces < 0)
  {
    this->LastError = "Reserve: negative counts (" + std::to_string(numberOfVertices) +
                      " vertices, " + std::to_string(numberOfFaces) + " faces)";
    vtkErrorMacro(<< this->LastError);
    return false;
  }
  Storage& s = *this->Data;
  const auto v = static_cast<size_t>(numberOfVertices);
  const auto f = static_cast<size_t>(numberOfFaces);
  try
  {
    auto reserve = [](size_t n, auto&... vectors) { (vectors.reserve(n), ...); };
    reserve(
      f, s.FaceVertices, s.FaceParent, s.FaceFirstChild, s.FaceBase, s.FaceLevel, s.FaceChildren);
    reserve(
      v, s.VertexFace, s.VertexUV, s.VertexParents, s.VertexLevel, s.VertexKind, s.VertexElement);
    s.Midpoints.reserve(v);
  }
  catch (const std::exception&)
  {
    this->LastError = "Reserve: cannot allocate room for " + std::to_string(numberOfVertices) +
                      " vertices and " + std::to_string(numberOfFaces) + " faces";
    vtkErrorMacro(<< this->LastError);
    return false;
  }
  for (auto& positions : s.Positions)
  {
    // Resize keeps the tuples there are (and the count) when it grows the array.
    if (numberOfVertices > positions->GetNumberOfTuples() && !positions->Resize(numberOfVertices))
    {
      this->LastError =
        "Reserve: cannot allocate positions for " + std::to_string(numberOfVertices) + " vertices";
      vtkErrorMacro(<< this->LastError);
      return false;
    }
  }
  return true;
}

int vtkMIMeshHierarchy::GetNumberOfInputs() const
{
  return this->Data->NumberOfInputs;
}

vtkIdType vtkMIMeshHierarchy::GetNumberOfVertices() const
{
  return static_cast<vtkIdType>(this->Data->VertexFace.size());
}

vtkIdType vtkMIMeshHierarchy::GetNumberOfFaces() const
{
  return static_cast<vtkIdType>(this->Data->FaceVertices.size());
}

vtkIdType vtkMIMeshHierarchy::GetNumberOfBaseVertices() const
{
  return this->Data->Base ? this->Data->Base->GetNumberOfVertices() : 0;
}

vtkIdType vtkMIMeshHierarchy::GetNumberOfBaseFaces() const
{
  return this->Data->Base ? this->Data->Base->GetNumberOfFaces() : 0;
}

int vtkMIMeshHierarchy::GetMaxLevel() const
{
  int level = -1;
  for (vtkIdType f = 0; f < this->GetNumberOfFaces(); ++f)
  {
    level = std::max(level, static_cast<int>(this->Data->FaceLevel[f]));
  }
  return level;
}

int vtkMIMeshHierarchy::GetCompleteLevel() const
{
  const Storage& s = *this->Data;
  int level = this->GetNumberOfFaces() > 0 ? std::numeric_limits<int>::max() : -1;
  for (vtkIdType f = 0; f < this->GetNumberOfFaces(); ++f)
  {
    if (s.FaceChildren[f] == 0)
    {
      level = std::min(level, static_cast<int>(s.FaceLevel[f]));
    }
  }
  return level;
}

vtkMIMeshBaseTopology* vtkMIMeshHierarchy::GetBaseTopology() const
{
  return this->Data->Base;
}

bool vtkMIMeshHierarchy::IsFace(vtkIdType face, const char* method) const
{
  if (face >= 0 && face < this->GetNumberOfFaces())
  {
    return true;
  }
  vtkErrorWithObjectMacro(const_cast<vtkMIMeshHierarchy*>(this),
    << method << ": face " << face << " does not exist (the MIMesh has " << this->GetNumberOfFaces()
    << ")");
  return false;
}

bool vtkMIMeshHierarchy::IsVertex(vtkIdType vertex, const char* method) const
{
  if (vertex >= 0 && vertex < this->GetNumberOfVertices())
  {
    return true;
  }
  vtkErrorWithObjectMacro(const_cast<vtkMIMeshHierarchy*>(this),
    << method << ": vertex " << vertex << " does not exist (the MIMesh has "
    << this->GetNumberOfVertices() << ")");
  return false;
}

bool vtkMIMeshHierarchy::IsInputVertex(int k, vtkIdType vertex, const char* method) const
{
  if (k < 0 || k >= this->GetNumberOfInputs())
  {
    vtkErrorWithObjectMacro(const_cast<vtkMIMeshHierarchy*>(this),
      << method << ": input " << k << " does not exist (the MIMesh has "
      << this->GetNumberOfInputs() << ")");
    return false;
  }
  return this->IsVertex(vertex, method);
}

void vtkMIMeshHierarchy::GetFaceVertices(vtkIdType face, vtkIdType vertices[3]) const
{
  if (!this->IsFace(face, "GetFaceVertices"))
  {
    std::fill_n(vertices, 3, -1);
    return;
  }
  std::copy_n(this->Data->FaceVertices[face].begin(), 3, vertices);
}

int vtkMIMeshHierarchy::GetFaceLevel(vtkIdType face) const
{
  return this->IsFace(face, "GetFaceLevel") ? this->Data->FaceLevel[face] : -1;
}

vtkIdType vtkMIMeshHierarchy::GetFaceParent(vtkIdType face) const
{
  return this->IsFace(face, "GetFaceParent") ? this->Data->FaceParent[face] : -1;
}

vtkIdType vtkMIMeshHierarchy::GetFaceBaseFace(vtkIdType face) const
{
  return this->IsFace(face, "GetFaceBaseFace") ? this->Data->FaceBase[face] : -1;
}

int vtkMIMeshHierarchy::GetFaceNumberOfChildren(vtkIdType face) const
{
  return this->IsFace(face, "GetFaceNumberOfChildren") ? this->Data->FaceChildren[face] : -1;
}

vtkIdType vtkMIMeshHierarchy::GetFaceChild(vtkIdType face, int i) const
{
  const Storage& s = *this->Data;
  return this->IsFace(face, "GetFaceChild") && i >= 0 && i < s.FaceChildren[face]
           ? s.FaceFirstChild[face] + i
           : -1;
}

std::vector<vtkIdType> vtkMIMeshHierarchy::GetLevelFaces(int level) const
{
  const Storage& s = *this->Data;
  std::vector<vtkIdType> faces, stack;
  for (vtkIdType root = 0; root < this->GetNumberOfBaseFaces(); ++root)
  {
    stack.push_back(root);
    while (!stack.empty())
    {
      const vtkIdType f = stack.back();
      stack.pop_back();
      if (s.FaceLevel[f] == level || s.FaceChildren[f] == 0)
      {
        faces.push_back(f);
        continue;
      }
      // Pushed in reverse so that child 0 comes out first.
      for (int i = s.FaceChildren[f] - 1; i >= 0; --i)
      {
        stack.push_back(s.FaceFirstChild[f] + i);
      }
    }
  }
  return faces;
}

void vtkMIMeshHierarchy::GetLevelFaces(int level, vtkIdList* faces) const
{
  const std::vector<vtkIdType> list = this->GetLevelFaces(level);
  faces->SetNumberOfIds(static_cast<vtkIdType>(list.size()));
  std::copy(list.begin(), list.end(), faces->GetPointer(0));
}

int vtkMIMeshHierarchy::GetFaceTVertices(
  vtkIdType face, int level, vtkIdType midpoints[3], bool* gap) const
{
  const Storage& s = *this->Data;
  if (!this->IsFace(face, "GetFaceTVertices"))
  {
    std::fill_n(midpoints, 3, -1);
    return 0;
  }
  const auto& v = s.FaceVertices[face];
  int count = 0;
  bool finer = false;
  for (int i = 0; i < 3; ++i)
  {
    midpoints[i] = -1;
    // A face on the cut, or split above it, has no T-vertex in the cut.
    if (s.FaceLevel[face] >= level || s.FaceChildren[face] != 0)
    {
      continue;
    }
    const vtkIdType a = v[i], b = v[(i + 1) % 3];
    const vtkIdType m = this->FindMidpoint(a, b);
    if (m < 0)
    {
      continue;
    }
    midpoints[i] = m;
    ++count;
    // The halves' midpoints are made by faces one level finer than the face; they are in
    // the cut when those faces are above it.
    if (s.FaceLevel[face] + 1 < level &&
        (this->FindMidpoint(a, m) >= 0 || this->FindMidpoint(m, b) >= 0))
    {
      finer = true;
    }
  }
  if (gap)
  {
    *gap = finer;
  }
  return count;
}

bool vtkMIMeshHierarchy::NeedsClosureSplit(vtkIdType face) const
{
  if (!this->IsFace(face, "NeedsClosureSplit"))
  {
    return false;
  }
  vtkIdType m[3];
  bool gap = false;
  return this->GetFaceTVertices(face, std::numeric_limits<int>::max(), m, &gap) >= 2 || gap;
}

std::vector<vtkIdType> vtkMIMeshHierarchy::Restrict()
{
  const Storage& s = *this->Data;
  std::vector<vtkIdType> split;
  // Each pass looks at every leaf; a split can only make its neighbours worse, so passes go
  // on until one splits nothing.
  for (bool changed = true; changed;)
  {
    changed = false;
    const vtkIdType faces = this->GetNumberOfFaces();
    for (vtkIdType f = 0; f < faces; ++f)
    {
      if (s.FaceChildren[f] != 0)
      {
        continue;
      }
      if (this->NeedsClosureSplit(f))
      {
        this->Subdivide(f);
        split.push_back(f);
        changed = true;
      }
    }
  }
  return split;
}

vtkIdType vtkMIMeshHierarchy::GetConformingFaces(
  int level, std::vector<std::array<vtkIdType, 3>>& triangles, std::vector<vtkIdType>& faceOf) const
{
  const Storage& s = *this->Data;
  triangles.clear();
  faceOf.clear();
  vtkIdType bisected = 0;
  for (vtkIdType f : this->GetLevelFaces(level))
  {
    const auto& v = s.FaceVertices[f];
    vtkIdType m[3];
    int edge = -1;
    if (this->GetFaceTVertices(f, level, m) == 1)
    {
      edge = m[0] >= 0 ? 0 : (m[1] >= 0 ? 1 : 2);
    }
    if (edge < 0)
    {
      triangles.push_back(v);
      faceOf.push_back(f);
      continue;
    }
    // Bisection from the T-vertex on edge (v_i, v_i+1) to the opposite corner v_i+2.
    const vtkIdType a = v[edge], b = v[(edge + 1) % 3], c = v[(edge + 2) % 3];
    triangles.push_back({ a, m[edge], c });
    triangles.push_back({ m[edge], b, c });
    faceOf.push_back(f);
    faceOf.push_back(f);
    ++bisected;
  }
  return bisected;
}

int vtkMIMeshHierarchy::GetVertexLevel(vtkIdType vertex) const
{
  return this->IsVertex(vertex, "GetVertexLevel") ? this->Data->VertexLevel[vertex] : -1;
}

void vtkMIMeshHierarchy::GetVertexParents(vtkIdType vertex, vtkIdType parents[2]) const
{
  const bool ok = this->IsVertex(vertex, "GetVertexParents");
  parents[0] = ok ? this->Data->VertexParents[vertex][0] : -1;
  parents[1] = ok ? this->Data->VertexParents[vertex][1] : -1;
}

vtkIdType vtkMIMeshHierarchy::GetVertexBaseFace(vtkIdType vertex) const
{
  return this->IsVertex(vertex, "GetVertexBaseFace") ? this->Data->VertexFace[vertex] : -1;
}

void vtkMIMeshHierarchy::GetVertexParameter(vtkIdType vertex, double uv[2]) const
{
  const bool ok = this->IsVertex(vertex, "GetVertexParameter");
  uv[0] = ok ? this->Data->VertexUV[vertex][0] : std::numeric_limits<double>::quiet_NaN();
  uv[1] = ok ? this->Data->VertexUV[vertex][1] : std::numeric_limits<double>::quiet_NaN();
}

namespace
{
vtkDoubleArray* InputParameterArray(vtkFieldData* field, int k)
{
  auto* a = vtkDoubleArray::SafeDownCast(
    field->GetAbstractArray(vtkMIMeshArrayNames::InputParameter(k).c_str()));
  return a && a->GetNumberOfComponents() == 2 ? a : nullptr;
}
}

void vtkMIMeshHierarchy::GetVertexInputParameter(int k, vtkIdType vertex, double uv[2]) const
{
  if (!this->IsInputVertex(k, vertex, "GetVertexInputParameter"))
  {
    uv[0] = uv[1] = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  vtkDoubleArray* a = InputParameterArray(this->FieldData, k);
  if (a && vertex < a->GetNumberOfTuples())
  {
    a->GetTypedTuple(vertex, uv);
    return;
  }
  this->GetVertexParameter(vertex, uv);
}

vtkIdType vtkMIMeshHierarchy::GetVertexInputFace(int k, vtkIdType vertex) const
{
  if (!this->IsInputVertex(k, vertex, "GetVertexInputFace"))
  {
    return -1;
  }
  auto* a = vtkIdTypeArray::SafeDownCast(
    this->FieldData->GetAbstractArray(vtkMIMeshArrayNames::InputParameterFace(k).c_str()));
  if (a && a->GetNumberOfComponents() == 1 && vertex < a->GetNumberOfTuples())
  {
    const vtkIdType f = a->GetValue(vertex);
    if (f >= 0 && f < this->GetNumberOfBaseFaces())
    {
      return f;
    }
  }
  return this->GetVertexBaseFace(vertex);
}

void vtkMIMeshHierarchy::SetVertexInputParameter(int k, vtkIdType vertex, const double uv[2])
{
  if (!this->IsInputVertex(k, vertex, "SetVertexInputParameter"))
  {
    return;
  }
  vtkDoubleArray* a = InputParameterArray(this->FieldData, k);
  const vtkIdType n = this->GetNumberOfVertices();
  if (!a || a->GetNumberOfTuples() != n)
  {
    vtkNew<vtkDoubleArray> made;
    made->SetName(vtkMIMeshArrayNames::InputParameter(k).c_str());
    made->SetNumberOfComponents(2);
    made->SetNumberOfTuples(n);
    for (vtkIdType v = 0; v < n; ++v)
    {
      double shared[2];
      this->GetVertexInputParameter(k, v, shared);
      made->SetTypedTuple(v, shared);
    }
    this->FieldData->AddArray(made);
    a = made;
  }
  a->SetTypedTuple(vertex, uv);
}

bool vtkMIMeshHierarchy::HasInputParameters() const
{
  for (int k = 0; k < this->GetNumberOfInputs(); ++k)
  {
    if (InputParameterArray(this->FieldData, k))
    {
      return true;
    }
  }
  return false;
}

bool vtkMIMeshHierarchy::GetVertexParameterInFace(
  vtkIdType vertex, vtkIdType face, double uv[2]) const
{
  double w[3];
  if (!this->IsVertex(vertex, "GetVertexParameterInFace") || face < 0 ||
      face >= this->GetNumberOfBaseFaces() || !this->Data->WeightsIn(vertex, face, w))
  {
    return false;
  }
  uv[0] = w[1];
  uv[1] = w[2];
  return true;
}

int vtkMIMeshHierarchy::GetVertexBaseKind(vtkIdType vertex) const
{
  return this->IsVertex(vertex, "GetVertexBaseKind") ? this->Data->VertexKind[vertex] : -1;
}

vtkIdType vtkMIMeshHierarchy::GetVertexBaseElement(vtkIdType vertex) const
{
  return this->IsVertex(vertex, "GetVertexBaseElement") ? this->Data->VertexElement[vertex] : -1;
}

vtkIdType vtkMIMeshHierarchy::FindMidpoint(vtkIdType a, vtkIdType b) const
{
  return this->Data->Midpoints.Find(Storage::Key(a, b));
}

vtkDoubleArray* vtkMIMeshHierarchy::GetPositions(int k) const
{
  return k >= 0 && k < this->Data->NumberOfInputs ? this->Data->Positions[k].Get() : nullptr;
}

void vtkMIMeshHierarchy::GetPosition(int k, vtkIdType vertex, double p[3]) const
{
  if (!this->IsInputVertex(k, vertex, "GetPosition"))
  {
    std::fill_n(p, 3, std::numeric_limits<double>::quiet_NaN());
    return;
  }
  this->Data->Positions[k]->GetTypedTuple(vertex, p);
}

void vtkMIMeshHierarchy::SetPosition(int k, vtkIdType vertex, const double p[3])
{
  if (this->IsInputVertex(k, vertex, "SetPosition"))
  {
    this->Data->Positions[k]->SetTypedTuple(vertex, p);
  }
}

void vtkMIMeshHierarchy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfInputs: " << this->GetNumberOfInputs() << "\n";
  os << indent << "BaseVertices: " << this->GetNumberOfBaseVertices() << "\n";
  os << indent << "BaseFaces: " << this->GetNumberOfBaseFaces() << "\n";
  os << indent << "Vertices: " << this->GetNumberOfVertices() << "\n";
  os << indent << "Faces: " << this->GetNumberOfFaces() << "\n";
  os << indent << "MaxLevel: " << this->GetMaxLevel() << "\n";
  os << indent << "CompleteLevel: " << this->GetCompleteLevel() << "\n";
}
