#include "vtkMIMeshBaseMeshReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshJSONSupport.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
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
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshBaseMeshReader::vtkMIMeshBaseMeshReader()
  : FileName(nullptr)
  , PositionInput(0)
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
  if (!this->FileName || !*this->FileName)
  {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, "No file name given.");
  }
  const std::string fileName = this->FileName;

  try
  {
    const json doc = vtkMIMeshJSONSupport::Parse(fileName);
    vtkMIMeshJSONSupport::CheckFormat(
      doc, "mimesh-base", "a base interpolation mesh", "'inputs', 'vertices' and 'triangles'");

    // Inputs, relative to the file's directory.
    const json& inputs = Member(doc, "inputs", "the file");
    if (!inputs.is_array() || inputs.size() < 2)
    {
      throw BaseMeshError("'inputs' must list at least 2 mesh files (the method morphs K >= 2)");
    }
    const fs::path directory = fs::absolute(fs::path(fileName)).parent_path();
    const vtkIdType K = static_cast<vtkIdType>(inputs.size());
    std::vector<std::string> inputFiles;
    std::vector<std::string> inputNames;
    std::vector<vtkSmartPointer<vtkPolyData>> meshes;
    for (vtkIdType k = 0; k < K; ++k)
    {
      if (!inputs[k].is_string() || inputs[k].get<std::string>().empty())
      {
        throw BaseMeshError("input " + std::to_string(k) + " must be a file name");
      }
      const fs::path given = inputs[k].get<std::string>();
      const fs::path resolved = (given.is_absolute() ? given : directory / given).lexically_normal();
      inputFiles.push_back(resolved.string());
      inputNames.push_back("input " + std::to_string(k) + " (" + given.string() + ")");
      vtkNew<vtkMIMeshReader> reader;
      reader->SetFileName(resolved.c_str());
      vtkNew<vtkMIMeshCheck> check;
      check->RequireMorphableOff();
      check->SetInputConnection(reader->GetOutputPort());
      // The inner messages become this reader's one message, so they are not printed.
      vtkNew<vtkCallbackCommand> quiet;
      for (vtkObject* o : { static_cast<vtkObject*>(reader), static_cast<vtkObject*>(check),
             static_cast<vtkObject*>(reader->GetExecutive()),
             static_cast<vtkObject*>(check->GetExecutive()) })
      {
        o->AddObserver(vtkCommand::ErrorEvent, quiet);
        o->AddObserver(vtkCommand::WarningEvent, quiet);
      }
      check->Update();
      if (!reader->GetLastError().empty())
      {
        throw BaseMeshError(inputNames.back() + ": " + reader->GetLastError());
      }
      if (!check->GetIsMorphable())
      {
        throw BaseMeshError(inputNames.back() + ": " + check->GetReport());
      }
      meshes.emplace_back(check->GetOutput());
    }
    if (this->PositionInput >= K)
    {
      throw BaseMeshError("PositionInput " + std::to_string(this->PositionInput) +
        " is not an input (there are " + std::to_string(K) + ")");
    }

    // Vertices: K ids each, in range, no two on the same input vertex.
    const json& vertices = Member(doc, "vertices", "the file");
    if (!vertices.is_array() || vertices.size() < 4)
    {
      throw BaseMeshError("'vertices' must list at least 4 base vertices (a tetrahedron)");
    }
    const vtkIdType nv = static_cast<vtkIdType>(vertices.size());
    vtkNew<vtkIdTypeArray> corresponding;
    corresponding->SetName(vtkMIMeshArrayNames::CorrespondingVertex());
    corresponding->SetNumberOfComponents(static_cast<int>(K));
    corresponding->SetNumberOfTuples(nv);
    vtkNew<vtkStringArray> names;
    names->SetName(vtkMIMeshArrayNames::VertexName());
    names->SetNumberOfValues(nv);
    std::vector<std::map<vtkIdType, vtkIdType>> owner(K); // input vertex -> base vertex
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
          names->SetValue(v, name->get<std::string>());
        }
      }
      if (!ids->is_array())
      {
        throw BaseMeshError(where + " must be a list of one vertex id per input, or an object with 'ids'");
      }
      if (static_cast<vtkIdType>(ids->size()) != K)
      {
        throw BaseMeshError(where + " has " + std::to_string(ids->size()) + " ids, but there are " +
          std::to_string(K) + " inputs");
      }
      for (vtkIdType k = 0; k < K; ++k)
      {
        const vtkIdType id = ToId((*ids)[k], where + ": the id on " + inputNames[k]);
        const vtkIdType n = meshes[k]->GetNumberOfPoints();
        if (id < 0 || id >= n)
        {
          throw BaseMeshError(where + ": id " + std::to_string(id) + " on " + inputNames[k] +
            " is out of range (the mesh has " + std::to_string(n) + " vertices)");
        }
        const auto [it, fresh] = owner[k].emplace(id, v);
        if (!fresh)
        {
          throw BaseMeshError("vertices " + std::to_string(it->second) + " and " +
            std::to_string(v) + " both sit on vertex " + std::to_string(id) + " of " +
            inputNames[k]);
        }
        corresponding->SetTypedComponent(v, static_cast<int>(k), id);
      }
    }

    // Triangles.
    const json& triangles = Member(doc, "triangles", "the file");
    if (!triangles.is_array() || triangles.size() < 4)
    {
      throw BaseMeshError("'triangles' must list at least 4 base triangles");
    }
    vtkNew<vtkCellArray> polys;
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
          throw BaseMeshError(where + " refers to vertex " + std::to_string(ids[i]) + ", but there are " +
            std::to_string(nv) + " base vertices");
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

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(nv);
    vtkPolyData* positions = meshes[this->PositionInput];
    for (vtkIdType v = 0; v < nv; ++v)
    {
      points->SetPoint(v, positions->GetPoint(corresponding->GetTypedComponent(v, this->PositionInput)));
    }
    vtkNew<vtkPolyData> base;
    base->SetPoints(points);
    base->SetPolys(polys);

    // The base mesh itself must be a closed, manifold, connected genus-0 surface.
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
      throw BaseMeshError("base mesh is not closed: " + topo.FirstBoundaryEdge + " is in only one triangle (" +
        std::to_string(topo.BoundaryEdges) + " such edges)");
    }
    if (topo.MisorientedEdges > 0)
    {
      throw BaseMeshError("base triangles are oriented inconsistently across " + topo.FirstMisorientedEdge +
        ": both run it the same way");
    }
    if (topo.Components != 1)
    {
      throw BaseMeshError("base mesh has " + std::to_string(topo.Components) +
        " connected components, it must be one");
    }
    if (topo.Genus != 0)
    {
      throw BaseMeshError("base mesh has genus " + std::to_string(topo.Genus) + " (V - E + F = " +
        std::to_string(topo.EulerCharacteristic) + "), it must be genus 0");
    }

    // Mid-points: on a base edge, on a real input vertex that is no base corner.
    std::set<std::pair<vtkIdType, vtkIdType>> edges;
    for (const auto& [key, f] : seen)
    {
      (void)f;
      edges.insert({ key[0], key[1] });
      edges.insert({ key[1], key[2] });
      edges.insert({ key[0], key[2] });
    }
    vtkNew<vtkIdTypeArray> midpoints;
    midpoints->SetName(vtkMIMeshArrayNames::EdgeMidPoints());
    midpoints->SetNumberOfComponents(4);
    const auto mp = doc.find("midpoints");
    if (mp != doc.end())
    {
      if (!mp->is_array())
      {
        throw BaseMeshError("'midpoints' must be a list");
      }
      std::map<std::array<vtkIdType, 3>, size_t> given; // (a, b, k) -> entry
      std::vector<std::map<vtkIdType, size_t>> used(K);  // input vertex -> entry
      for (size_t m = 0; m < mp->size(); ++m)
      {
        const std::string where = "midpoint entry " + std::to_string(m);
        const json& entry = (*mp)[m];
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
        const auto [it, fresh] = given.emplace(std::array<vtkIdType, 3>{ std::min(a, b), std::max(a, b), k }, m);
        if (!fresh)
        {
          throw BaseMeshError("midpoint entries " + std::to_string(it->second) + " and " +
            std::to_string(m) + " both give edge " + std::to_string(a) + "-" + std::to_string(b) +
            " on input " + std::to_string(k));
        }
        const json& ids = Member(entry, "vertices", where);
        if (!ids.is_array() || ids.empty())
        {
          throw BaseMeshError(where + ": 'vertices' must list at least one input vertex id");
        }
        for (const json& value : ids)
        {
          const vtkIdType id = ToId(value, where + ": a mid-point vertex id");
          const vtkIdType n = meshes[k]->GetNumberOfPoints();
          if (id < 0 || id >= n)
          {
            throw BaseMeshError(where + ": id " + std::to_string(id) + " on " + inputNames[k] +
              " is out of range (the mesh has " + std::to_string(n) + " vertices)");
          }
          const auto corner = owner[k].find(id);
          if (corner != owner[k].end())
          {
            throw BaseMeshError(where + ": vertex " + std::to_string(id) + " of " + inputNames[k] +
              " is base vertex " + std::to_string(corner->second) + ", not a mid-point");
          }
          const auto [u, unused] = used[k].emplace(id, m);
          if (!unused)
          {
            throw BaseMeshError(where + ": vertex " + std::to_string(id) + " of " + inputNames[k] +
              " is already a mid-point in entry " + std::to_string(u->second));
          }
          const vtkIdType tuple[4] = { a, b, k, id };
          midpoints->InsertNextTypedTuple(tuple);
        }
      }
    }

    vtkNew<vtkStringArray> files;
    files->SetName(vtkMIMeshArrayNames::InputFiles());
    for (const auto& f : inputFiles)
    {
      files->InsertNextValue(f);
    }
    vtkNew<vtkIntArray> positionInput;
    positionInput->SetName(vtkMIMeshArrayNames::PositionInput());
    positionInput->InsertNextValue(this->PositionInput);
    base->GetPointData()->AddArray(corresponding);
    base->GetPointData()->AddArray(names);
    base->GetFieldData()->AddArray(files);
    base->GetFieldData()->AddArray(midpoints);
    base->GetFieldData()->AddArray(positionInput);
    vtkNew<vtkStringArray> source;
    source->SetName(vtkMIMeshArrayNames::SourceFile());
    source->InsertNextValue(fileName);
    base->GetFieldData()->AddArray(source);
    output->ShallowCopy(base);
  }
  catch (const BaseMeshError& e)
  {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, fileName + ": " + e.what());
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMIMeshBaseMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "PositionInput: " << this->PositionInput << "\n";
}
