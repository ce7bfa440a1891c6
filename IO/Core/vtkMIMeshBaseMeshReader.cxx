#include "vtkMIMeshBaseMeshReader.h"

#include "vtkCellArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshCheckLandmarks.h"
#include "vtkMIMeshJSONSupport.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <set>
#include <vector>

vtkStandardNewMacro(vtkMIMeshBaseMeshReader);

namespace
{
using json = nlohmann::json;
namespace fs = std::filesystem;
using BaseMeshError = vtkMIMeshJSONSupport::Error;
using vtkMIMeshJSONSupport::Member;
using vtkMIMeshJSONSupport::ToId;

// The K input meshes S^k as the file lists them, each read and checked.
struct Inputs
{
  std::vector<std::string> Files; // resolved, for the InputFiles array
  std::vector<std::string> Names; // "input k (as given)", for messages
  std::vector<vtkSmartPointer<vtkPolyData>> Meshes;
  // As vtkMIMeshReader made them, with their files' stamps before reading (GetInputMesh).
  std::vector<vtkSmartPointer<vtkPolyData>> ReaderOutputs;
  std::vector<std::string> Stamps;

  vtkIdType Count() const { return static_cast<vtkIdType>(this->Meshes.size()); }
};

// The base vertices: K input vertex ids each, and which base vertex owns each input vertex.
struct BaseVertices
{
  vtkNew<vtkIdTypeArray> Corresponding;
  vtkNew<vtkStringArray> Names;
  std::vector<std::map<vtkIdType, vtkIdType>> Owner; // per input: input vertex -> base vertex
};

// Input k as read and checked (ReadInput), or why it was refused.
struct ReadResult
{
  vtkSmartPointer<vtkPolyData> Checked, Read;
  std::string Stamp, Error;
};

// Reads input k and checks it is morphable; its readers' and checker's own messages are
// silenced because they become part of this reader's one message.
ReadResult ReadInput(const std::string& file, const std::string& name)
{
  ReadResult result;
  result.Stamp = vtkMIMeshReader::Stamp(file);
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkMIMeshCheck> check;
  check->RequireMorphableOff();
  check->SetInputConnection(reader->GetOutputPort());
  vtkMIMeshRefusal::Quiet(reader);
  vtkMIMeshRefusal::Quiet(check);
  check->Update();
  if (!reader->GetLastError().empty())
  {
    result.Error = name + ": " + reader->GetLastError();
  }
  else if (!check->GetIsMorphable())
  {
    result.Error = name + ": " + check->GetReport();
  }
  result.Checked = check->GetOutput();
  result.Read = reader->GetOutput();
  return result;
}

// Reads the files in parallel (vtkSMPTools; each with readers of its own) and adds them to
// `inputs` in order; the first refusal in the files' order is thrown.
void ReadFiles(
  const std::vector<std::string>& files, const std::vector<std::string>& names, Inputs& inputs)
{
  std::vector<ReadResult> results(files.size());
  vtkSMPTools::For(0, static_cast<vtkIdType>(files.size()), 1,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType k = first; k < last; ++k)
      {
        results[k] = ReadInput(files[k], names[k]);
      }
    });
  for (const ReadResult& r : results)
  {
    if (!r.Error.empty())
    {
      throw BaseMeshError(r.Error);
    }
    inputs.Meshes.push_back(r.Checked);
    inputs.ReaderOutputs.push_back(r.Read);
    inputs.Stamps.push_back(r.Stamp);
  }
}

// 'inputs': at least 2 file names, relative to the base file's directory. The names are
// checked in order and the files read up to the first bad name, so that the first defect in
// the file's order is the one reported.
Inputs ReadInputs(const json& doc, const std::string& fileName)
{
  const json& inputs = Member(doc, "inputs", "the file");
  if (!inputs.is_array() || inputs.size() < 2)
  {
    throw BaseMeshError("'inputs' must list at least 2 mesh files (the method morphs K >= 2)");
  }
  const fs::path directory = fs::absolute(fs::path(fileName)).parent_path();
  Inputs result;
  for (size_t k = 0; k < inputs.size(); ++k)
  {
    if (!inputs[k].is_string() || inputs[k].get<std::string>().empty())
    {
      ReadFiles(result.Files, result.Names, result);
      throw BaseMeshError("input " + std::to_string(k) + " must be a file name");
    }
    const fs::path given = inputs[k].get<std::string>();
    const fs::path resolved = (given.is_absolute() ? given : directory / given).lexically_normal();
    result.Files.push_back(resolved.string());
    result.Names.push_back("input " + std::to_string(k) + " (" + given.string() + ")");
  }
  ReadFiles(result.Files, result.Names, result);
  return result;
}

// The id of an input vertex on input k, refused when the input has no such vertex.
void CheckInputVertex(vtkIdType id, const Inputs& inputs, vtkIdType k, const std::string& where)
{
  const vtkIdType n = inputs.Meshes[k]->GetNumberOfPoints();
  if (id < 0 || id >= n)
  {
    throw BaseMeshError(where + ": id " + std::to_string(id) + " on " + inputs.Names[k] +
                        " is out of range (the mesh has " + std::to_string(n) + " vertices)");
  }
}

// 'vertices': K ids each (or an object with 'ids' and an optional 'name'), in range, no
// two base vertices on the same input vertex.
void ReadVertices(const json& doc, const Inputs& inputs, BaseVertices& out)
{
  const json& vertices = Member(doc, "vertices", "the file");
  if (!vertices.is_array() || vertices.size() < 4)
  {
    throw BaseMeshError("'vertices' must list at least 4 base vertices (a tetrahedron)");
  }
  const vtkIdType K = inputs.Count();
  const vtkIdType nv = static_cast<vtkIdType>(vertices.size());
  out.Corresponding->SetName(vtkMIMeshArrayNames::CorrespondingVertex());
  out.Corresponding->SetNumberOfComponents(static_cast<int>(K));
  out.Corresponding->SetNumberOfTuples(nv);
  out.Names->SetName(vtkMIMeshArrayNames::VertexName());
  out.Names->SetNumberOfValues(nv);
  out.Owner.assign(K, {});
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const std::string where = "vertex " + std::to_string(v);
    const json& entry = vertices[v];
    const json* ids = &entry;
    if (entry.is_object())
    {
      ids = &Member(entry, "ids", where);
      const auto name = entry.find("name");
      if (name != entry.end())
      {
        if (!name->is_string())
        {
          throw BaseMeshError(where + ": 'name' must be a string");
        }
        out.Names->SetValue(v, name->get<std::string>());
      }
    }
    if (!ids->is_array())
    {
      throw BaseMeshError(
        where + " must be a list of one vertex id per input, or an object with 'ids'");
    }
    if (static_cast<vtkIdType>(ids->size()) != K)
    {
      throw BaseMeshError(where + " has " + std::to_string(ids->size()) + " ids, but there are " +
                          std::to_string(K) + " inputs");
    }
    for (vtkIdType k = 0; k < K; ++k)
    {
      const vtkIdType id = ToId((*ids)[k], where + ": the id on " + inputs.Names[k]);
      CheckInputVertex(id, inputs, k, where);
      const auto [it, fresh] = out.Owner[k].emplace(id, v);
      if (!fresh)
      {
        throw BaseMeshError("vertices " + std::to_string(it->second) + " and " + std::to_string(v) +
                            " both sit on vertex " + std::to_string(id) + " of " + inputs.Names[k]);
      }
      out.Corresponding->SetTypedComponent(v, static_cast<int>(k), id);
    }
  }
}

// 'triangles': 3 distinct base vertex indices each, no two with the same vertices. Also
// gives the base edges (sorted ends), which the mid-points refer to.
void ReadTriangles(const json& doc, vtkIdType nv, vtkCellArray* polys,
  std::set<std::pair<vtkIdType, vtkIdType>>& edges)
{
  const json& triangles = Member(doc, "triangles", "the file");
  if (!triangles.is_array() || triangles.size() < 4)
  {
    throw BaseMeshError("'triangles' must list at least 4 base triangles");
  }
  std::map<std::array<vtkIdType, 3>, vtkIdType> seen;
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    const std::string where = "triangle " + std::to_string(f);
    const json& tri = triangles[f];
    if (!tri.is_array() || tri.size() != 3)
    {
      throw BaseMeshError(where + " must be a list of 3 base vertex indices");
    }
    vtkIdType ids[3];
    for (int i = 0; i < 3; ++i)
    {
      ids[i] = ToId(tri[i], where + ": a vertex index");
      if (ids[i] < 0 || ids[i] >= nv)
      {
        throw BaseMeshError(where + " refers to vertex " + std::to_string(ids[i]) +
                            ", but there are " + std::to_string(nv) + " base vertices");
      }
    }
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2])
    {
      throw BaseMeshError(where + " repeats a vertex: " + tri.dump());
    }
    std::array<vtkIdType, 3> key = { ids[0], ids[1], ids[2] };
    std::sort(key.begin(), key.end());
    const auto [it, fresh] = seen.emplace(key, static_cast<vtkIdType>(f));
    if (!fresh)
    {
      throw BaseMeshError("triangles " + std::to_string(it->second) + " and " + std::to_string(f) +
                          " have the same vertices");
    }
    polys->InsertNextCell(3, ids);
  }
  for (const auto& [key, f] : seen)
  {
    (void)f;
    edges.insert({ key[0], key[1] });
    edges.insert({ key[1], key[2] });
    edges.insert({ key[0], key[2] });
  }
}

// The base mesh itself must be a closed, manifold, connected genus-0 surface.
void CheckBaseTopology(vtkPolyData* base)
{
  const vtkMIMeshCheck::Result topo = vtkMIMeshCheck::Analyze(base, /*checkGeometry=*/false);
  if (topo.UnusedPoints > 0)
  {
    throw BaseMeshError("base " + topo.FirstUnusedPoint + " is in no triangle");
  }
  if (topo.NonManifoldEdges > 0)
  {
    throw BaseMeshError("base mesh is not manifold: " + topo.FirstNonManifoldEdge);
  }
  if (topo.NonManifoldVertices > 0)
  {
    throw BaseMeshError("base mesh is not manifold at " + topo.FirstNonManifoldVertex);
  }
  if (topo.BoundaryEdges > 0)
  {
    throw BaseMeshError("base mesh is not closed: " + topo.FirstBoundaryEdge +
                        " is in only one triangle (" + std::to_string(topo.BoundaryEdges) +
                        " such edges)");
  }
  if (topo.MisorientedEdges > 0)
  {
    throw BaseMeshError("base triangles are oriented inconsistently across " +
                        topo.FirstMisorientedEdge + ": both run it the same way");
  }
  if (topo.Components != 1)
  {
    throw BaseMeshError(
      "base mesh has " + std::to_string(topo.Components) + " connected components, it must be one");
  }
  if (topo.Genus != 0)
  {
    throw BaseMeshError("base mesh has genus " + std::to_string(topo.Genus) + " (V - E + F = " +
                        std::to_string(topo.EulerCharacteristic) + "), it must be genus 0");
  }
}

// One 'midpoints' entry: a base edge, an input, and the input vertices given as that
// edge's mid-points there; each becomes an (a, b, k, id) tuple.
void ReadMidPointEntry(const json& entry, size_t m,
  const std::set<std::pair<vtkIdType, vtkIdType>>& edges, const Inputs& inputs,
  const BaseVertices& vertices, std::map<std::array<vtkIdType, 3>, size_t>& given,
  std::vector<std::map<vtkIdType, size_t>>& used, vtkIdTypeArray* midpoints)
{
  const vtkIdType K = inputs.Count();
  const std::string where = "midpoint entry " + std::to_string(m);
  if (!entry.is_object())
  {
    throw BaseMeshError(where + " must be an object with 'edge', 'input' and 'vertices'");
  }
  const json& edge = Member(entry, "edge", where);
  if (!edge.is_array() || edge.size() != 2)
  {
    throw BaseMeshError(where + ": 'edge' must be 2 base vertex indices");
  }
  const vtkIdType a = ToId(edge[0], where + ": an edge end");
  const vtkIdType b = ToId(edge[1], where + ": an edge end");
  if (!edges.count({ std::min(a, b), std::max(a, b) }))
  {
    throw BaseMeshError(where + ": edge " + std::to_string(a) + "-" + std::to_string(b) +
                        " is not an edge of the base mesh");
  }
  const vtkIdType k = ToId(Member(entry, "input", where), where + ": 'input'");
  if (k < 0 || k >= K)
  {
    throw BaseMeshError(where + ": input " + std::to_string(k) + " does not exist (there are " +
                        std::to_string(K) + ")");
  }
  const auto [it, fresh] =
    given.emplace(std::array<vtkIdType, 3>{ std::min(a, b), std::max(a, b), k }, m);
  if (!fresh)
  {
    throw BaseMeshError("midpoint entries " + std::to_string(it->second) + " and " +
                        std::to_string(m) + " both give edge " + std::to_string(a) + "-" +
                        std::to_string(b) + " on input " + std::to_string(k));
  }
  const json& ids = Member(entry, "vertices", where);
  if (!ids.is_array() || ids.empty())
  {
    throw BaseMeshError(where + ": 'vertices' must list at least one input vertex id");
  }
  for (const json& value : ids)
  {
    const vtkIdType id = ToId(value, where + ": a mid-point vertex id");
    CheckInputVertex(id, inputs, k, where);
    const auto corner = vertices.Owner[k].find(id);
    if (corner != vertices.Owner[k].end())
    {
      throw BaseMeshError(where + ": vertex " + std::to_string(id) + " of " + inputs.Names[k] +
                          " is base vertex " + std::to_string(corner->second) +
                          ", not a mid-point");
    }
    const auto [u, unused] = used[k].emplace(id, m);
    if (!unused)
    {
      throw BaseMeshError(where + ": vertex " + std::to_string(id) + " of " + inputs.Names[k] +
                          " is already a mid-point in entry " + std::to_string(u->second));
    }
    const vtkIdType tuple[4] = { a, b, k, id };
    midpoints->InsertNextTypedTuple(tuple);
  }
}

// The optional 'midpoints': on a base edge, on a real input vertex that is no base corner,
// each edge given at most once per input and each input vertex used at most once.
vtkSmartPointer<vtkIdTypeArray> ReadMidPoints(const json& doc,
  const std::set<std::pair<vtkIdType, vtkIdType>>& edges, const Inputs& inputs,
  const BaseVertices& vertices)
{
  auto midpoints = vtkSmartPointer<vtkIdTypeArray>::New();
  midpoints->SetName(vtkMIMeshArrayNames::EdgeMidPoints());
  midpoints->SetNumberOfComponents(4);
  const auto mp = doc.find("midpoints");
  if (mp == doc.end())
  {
    return midpoints;
  }
  if (!mp->is_array())
  {
    throw BaseMeshError("'midpoints' must be a list");
  }
  std::map<std::array<vtkIdType, 3>, size_t> given;              // (a, b, k) -> entry
  std::vector<std::map<vtkIdType, size_t>> used(inputs.Count()); // input vertex -> entry
  for (size_t m = 0; m < mp->size(); ++m)
  {
    ReadMidPointEntry((*mp)[m], m, edges, inputs, vertices, given, used, midpoints);
  }
  return midpoints;
}

// The corresponding vertices checked for sense across the inputs (vtkMIMeshCheckLandmarks):
// its refusal becomes this reader's one error, its warnings are returned.
std::vector<std::string> CheckCorrespondence(vtkPolyData* base, const Inputs& inputs)
{
  vtkNew<vtkMIMeshCheckLandmarks> check;
  check->SetInputData(0, base);
  for (const auto& mesh : inputs.Meshes)
  {
    check->AddInputData(1, mesh);
  }
  vtkMIMeshRefusal::Quiet(check);
  check->Update();
  if (!check->GetLastError().empty())
  {
    throw BaseMeshError(check->GetLastError());
  }
  return check->GetWarnings();
}

// The base mesh's points are its vertices' positions on the input PositionInput.
vtkSmartPointer<vtkPoints> PositionsOn(const BaseVertices& vertices, vtkPolyData* input, int k)
{
  const vtkIdType nv = vertices.Corresponding->GetNumberOfTuples();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    points->SetPoint(v, input->GetPoint(vertices.Corresponding->GetTypedComponent(v, k)));
  }
  return points;
}

// Field data that says where the base mesh came from (its inputs' files, the file itself
// and which input gave its positions) next to the mid-points, in the order the .mimesh
// writer keeps.
void AddFieldArrays(vtkFieldData* field, const std::string& fileName, const Inputs& inputs,
  vtkIdTypeArray* midpoints, int positionInput)
{
  vtkNew<vtkStringArray> files;
  files->SetName(vtkMIMeshArrayNames::InputFiles());
  for (const auto& f : inputs.Files)
  {
    files->InsertNextValue(f);
  }
  vtkNew<vtkIntArray> position;
  position->SetName(vtkMIMeshArrayNames::PositionInput());
  position->InsertNextValue(positionInput);
  vtkNew<vtkStringArray> source;
  source->SetName(vtkMIMeshArrayNames::SourceFile());
  source->InsertNextValue(fileName);
  field->AddArray(files);
  field->AddArray(midpoints);
  field->AddArray(position);
  field->AddArray(source);
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshBaseMeshReader::vtkMIMeshBaseMeshReader()
  : FileName(nullptr)
  , PositionInput(0)
  , CheckLandmarks(1)
{
  this->SetNumberOfInputPorts(0);
}

vtkMIMeshBaseMeshReader::~vtkMIMeshBaseMeshReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMIMeshBaseMeshReader::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  this->InputsRead.clear();
  if (!this->FileName || !*this->FileName)
  {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, "No file name given.");
  }
  const std::string fileName = this->FileName;

  // The file is read in its own order (inputs, vertices, triangles, the base surface,
  // mid-points), so that the first defect found is the one a user fixes first.
  try
  {
    const json doc = vtkMIMeshJSONSupport::Parse(fileName);
    vtkMIMeshJSONSupport::CheckFormat(
      doc, "mimesh-base", "a base interpolation mesh", "'inputs', 'vertices' and 'triangles'");
    const Inputs inputs = ReadInputs(doc, fileName);
    if (this->PositionInput >= inputs.Count())
    {
      throw BaseMeshError("PositionInput " + std::to_string(this->PositionInput) +
                          " is not an input (there are " + std::to_string(inputs.Count()) + ")");
    }
    BaseVertices vertices;
    ReadVertices(doc, inputs, vertices);
    vtkNew<vtkCellArray> polys;
    std::set<std::pair<vtkIdType, vtkIdType>> edges;
    ReadTriangles(doc, vertices.Corresponding->GetNumberOfTuples(), polys, edges);

    vtkNew<vtkPolyData> base;
    base->SetPoints(PositionsOn(vertices, inputs.Meshes[this->PositionInput], this->PositionInput));
    base->SetPolys(polys);
    CheckBaseTopology(base);
    vtkSmartPointer<vtkIdTypeArray> midpoints = ReadMidPoints(doc, edges, inputs, vertices);

    base->GetPointData()->AddArray(vertices.Corresponding);
    base->GetPointData()->AddArray(vertices.Names);
    AddFieldArrays(base->GetFieldData(), fileName, inputs, midpoints, this->PositionInput);
    if (this->CheckLandmarks)
    {
      for (const std::string& warning : CheckCorrespondence(base, inputs))
      {
        vtkWarningMacro(<< fileName << ": " << warning);
      }
    }
    output->ShallowCopy(base);
    for (vtkIdType k = 0; k < inputs.Count(); ++k)
    {
      this->InputsRead.push_back({ inputs.ReaderOutputs[k], inputs.Files[k], inputs.Stamps[k] });
    }
  }
  catch (const BaseMeshError& e)
  {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, fileName + ": " + e.what());
  }
  return 1;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkMIMeshBaseMeshReader::GetInputMesh(int k) const
{
  return k >= 0 && k < static_cast<int>(this->InputsRead.size()) ? this->InputsRead[k].Mesh.Get()
                                                                 : nullptr;
}

std::string vtkMIMeshBaseMeshReader::GetInputFile(int k) const
{
  return k >= 0 && k < static_cast<int>(this->InputsRead.size()) ? this->InputsRead[k].File
                                                                 : std::string();
}

std::string vtkMIMeshBaseMeshReader::GetInputStamp(int k) const
{
  return k >= 0 && k < static_cast<int>(this->InputsRead.size()) ? this->InputsRead[k].Stamp
                                                                 : std::string();
}

//------------------------------------------------------------------------------
void vtkMIMeshBaseMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "PositionInput: " << this->PositionInput << "\n";
  os << indent << "CheckLandmarks: " << this->CheckLandmarks << "\n";
}
