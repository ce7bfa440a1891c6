// The filter's recipe and its VTK side (inputs, outputs, reports). The method's parts are
// private files of this module, in namespace mimesh::partition: the mesh the curves are cut
// into (vtkMIMeshCutMesh), the search (vtkMIMeshCurveTracer), the exact shortening
// (vtkMIMeshCurveStraightener), the order and construction of all curves
// (vtkMIMeshCurveNetwork), and the patches and their checks (vtkMIMeshPartitionValidator).
#include "vtkMIMeshPatchPartition.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshCurveNetwork.h"
#include "vtkMIMeshCutMesh.h"
#include "vtkMIMeshPartitionValidator.h"
#include "vtkMIMeshPatchLayout.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMIMeshPatchPartition);

namespace
{
using namespace mimesh::partition;

// The input's name in messages: its SourceFile field, or "input k".
std::string InputName(vtkPolyData* input, int k)
{
  if (auto* source = vtkStringArray::SafeDownCast(
        input->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::SourceFile())))
  {
    return source->GetValue(0);
  }
  return "input " + std::to_string(k);
}

// Checks both inputs and builds the base topology; the refusal's message, or "".
std::string CheckInputs(
  vtkPolyData* input, vtkPolyData* baseMesh, int k, vtkMIMeshBaseTopology*& base, std::string& name)
{
  if (!input || !baseMesh)
  {
    return "the partition needs an input mesh (port 0) and a base mesh (port 1)";
  }
  auto* corresponding = vtkIdTypeArray::SafeDownCast(
    baseMesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  if (!corresponding)
  {
    return std::string("the base mesh has no ") + vtkMIMeshArrayNames::CorrespondingVertex() +
           " array (read it with vtkMIMeshBaseMeshReader)";
  }
  if (k >= corresponding->GetNumberOfComponents())
  {
    return "input " + std::to_string(k) + " does not exist: the base mesh has " +
           std::to_string(corresponding->GetNumberOfComponents()) + " inputs";
  }
  name = InputName(input, k);
  const vtkMIMeshCheck::Result check = vtkMIMeshCheck::Analyze(input);
  if (!check.IsMorphable() || check.NonTriangles > 0)
  {
    return name + ": " +
           (check.NonTriangles ? "faces are not all triangles (triangulate first)"
                               : check.Defects());
  }
  std::string error;
  base = vtkMIMeshBaseTopology::Get(baseMesh, error); // the one topology of this base mesh
  if (!base)
  {
    return "the base mesh is not valid: " + error;
  }
  return "";
}

// Each base vertex's vertex on S^k (CorrespondingVertex, component k), marked on the mesh.
std::string PlaceCorners(vtkPolyData* baseMesh, int k, const std::string& name,
  const vtkMIMeshBaseTopology* base, CutMesh& mesh, CurveEnds& ends)
{
  auto* corresponding = vtkIdTypeArray::SafeDownCast(
    baseMesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::CorrespondingVertex()));
  const std::string onInput = " on input " + std::to_string(k);
  const vtkIdType n0 = static_cast<vtkIdType>(mesh.P.size());
  ends.CornerOf.assign(base->GetNumberOfVertices(), -1);
  for (vtkIdType b = 0; b < base->GetNumberOfVertices(); ++b)
  {
    const vtkIdType v = corresponding->GetTypedComponent(b, k);
    if (v < 0 || v >= n0)
    {
      return "base vertex " + std::to_string(b) + onInput + ": vertex id " + std::to_string(v) +
             " is out of range (" + name + " has " + std::to_string(n0) + " vertices)";
    }
    if (mesh.Corner[v] >= 0)
    {
      return "base vertices " + std::to_string(mesh.Corner[v]) + " and " + std::to_string(b) +
             " both sit on vertex " + std::to_string(v) + onInput;
    }
    mesh.Corner[v] = b;
    ends.CornerOf[b] = v;
  }
  return "";
}

// Each base edge's waypoints on S^k: corner, mid-points (EdgeMidPoints rows for input k),
// corner, smaller base vertex first; the mid-points reserved for their own curve.
std::string ReadWaypoints(vtkPolyData* baseMesh, int k, const vtkMIMeshBaseTopology* base,
  const CutMesh& mesh, CurveEnds& ends)
{
  const vtkIdType ne = base->GetNumberOfEdges(), n0 = static_cast<vtkIdType>(mesh.P.size());
  std::vector<std::vector<vtkIdType>> given(ne);
  std::vector<char> reversed(ne, 0);
  ends.Reserved.assign(n0, 0);
  if (auto* mid = vtkIdTypeArray::SafeDownCast(
        baseMesh->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::EdgeMidPoints())))
  {
    for (vtkIdType i = 0; i < mid->GetNumberOfTuples(); ++i)
    {
      vtkIdType t[4];
      mid->GetTypedTuple(i, t);
      if (t[2] != k)
      {
        continue;
      }
      const vtkIdType e = base->FindEdge(t[0], t[1]);
      if (e < 0 || t[3] < 0 || t[3] >= n0 || mesh.Corner[t[3]] >= 0 || ends.Reserved[t[3]])
      {
        return "mid-point " + std::to_string(t[3]) + " of base edge " + std::to_string(t[0]) + "-" +
               std::to_string(t[1]) + " on input " + std::to_string(k) + " is not valid";
      }
      given[e].push_back(t[3]);
      reversed[e] = t[0] > t[1];
      ends.Reserved[t[3]] = 1;
    }
  }
  ends.Waypoints.assign(ne, {});
  for (vtkIdType e = 0; e < ne; ++e)
  {
    if (reversed[e])
    {
      std::reverse(given[e].begin(), given[e].end());
    }
    ends.Waypoints[e] = { ends.CornerOf[base->Edge(e).first] };
    ends.Waypoints[e].insert(ends.Waypoints[e].end(), given[e].begin(), given[e].end());
    ends.Waypoints[e].push_back(ends.CornerOf[base->Edge(e).second]);
  }
  return "";
}

// Checks the inputs; makes S^k the mesh to cut, with its corners and each base edge's
// waypoints. The refusal's message, or "".
std::string ReadInputs(vtkPolyData* input, vtkPolyData* baseMesh, int k,
  vtkMIMeshBaseTopology*& base, std::string& name, CutMesh& mesh, CurveEnds& ends)
{
  std::string error = CheckInputs(input, baseMesh, k, base, name);
  if (!error.empty())
  {
    return error;
  }
  mesh.Assign(input);
  error = PlaceCorners(baseMesh, k, name, base, mesh, ends);
  return error.empty() ? ReadWaypoints(baseMesh, k, base, mesh, ends) : error;
}

// What TraceCurves needs of the filter's parameters.
TraceSettings SettingsOf(vtkMIMeshPatchPartition* self, const CutMesh& mesh)
{
  TraceSettings settings;
  settings.Construct = self->GetConstructValidity() != 0;
  settings.CoarseHeuristicWeight = self->GetCoarseHeuristicWeight();
  settings.Refine.SteinerPoints = self->GetSteinerPoints();
  settings.Refine.CorridorRings = self->GetCorridorRings();
  settings.Refine.HeuristicWeight = self->GetRefinedHeuristicWeight();
  settings.Refine.Straighten = self->GetStraightenCurves() != 0;
  // Steiner points are spread by length: an edge longer than the mean gets more of them.
  settings.Refine.MeanEdge = mesh.MeanEdgeLength();
  return settings;
}

// One line per repaired segment, in the order traced.
std::vector<std::string> RepairReport(
  const vtkMIMeshBaseTopology* base, const TraceOutcome& traced, const std::string& onInput)
{
  std::vector<std::string> lines;
  for (vtkIdType e : traced.Repaired)
  {
    lines.push_back(
      EdgeName(base, e) + onInput +
      ": no path along the mesh edges (closed off by other curves), traced across faces");
  }
  return lines;
}

// The refusal when a segment could not be cut or a curve found no valid region, or "".
// `where`: the input's name and " on input k".
std::string TraceRefusal(const vtkMIMeshBaseTopology* base, const CurveEnds& ends,
  const TraceOutcome& traced, const std::string& where)
{
  if (traced.CutFailures > 0)
  {
    return where + ": " + std::to_string(traced.CutFailures) +
           " curve segments could not be cut into the mesh (an internal error; please report it)";
  }
  if (traced.Failed.empty())
  {
    return "";
  }
  std::string s;
  bool throughMidPoints = false;
  for (vtkIdType e : traced.Failed)
  {
    s += (s.empty() ? "" : "; ") + EdgeName(base, e);
    throughMidPoints = throughMidPoints || ends.Waypoints[e].size() > 2;
  }
  return where + ": no valid curve for " + s +
         ": the region where it must run is closed off by other curves" +
         (throughMidPoints
             ? " (check that its mid-points lie between the patches on either side of it)"
             : " (add mid-points to this edge or move its corners)");
}

// The refusal of an invalid partition: its first problem and how many more.
std::string InvalidRefusal(const std::string& name, const std::vector<std::string>& problems)
{
  return name + ": the partition is not valid: " + problems[0] +
         (problems.size() > 1 ? " (and " + std::to_string(problems.size() - 1) + " more problems)"
                              : "");
}

// Output 0: the cut mesh with PatchId per cell, CornerId and CurveId per point, and the
// input's field data plus InputIndex.
void WriteCutMesh(
  const CutMesh& mesh, const PatchRegions& patches, vtkPolyData* input, int k, vtkPolyData* output)
{
  const vtkIdType np = static_cast<vtkIdType>(mesh.P.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  vtkNew<vtkIdTypeArray> cornerIds, curveIds;
  cornerIds->SetName(vtkMIMeshArrayNames::CornerId());
  curveIds->SetName(vtkMIMeshArrayNames::CurveId());
  cornerIds->SetNumberOfTuples(np);
  curveIds->SetNumberOfTuples(np);
  for (vtkIdType v = 0; v < np; ++v)
  {
    points->SetPoint(v, mesh.P[v].data());
    cornerIds->SetValue(v, mesh.Corner[v]);
    curveIds->SetValue(
      v, mesh.Corner[v] < 0 && !mesh.VertexCurves[v].empty() ? mesh.VertexCurves[v][0] : -1);
  }
  const vtkIdType nf = static_cast<vtkIdType>(patches.Faces.size());
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(nf + 1);
  connectivity->SetNumberOfValues(3 * nf);
  vtkNew<vtkIdTypeArray> patchIds;
  patchIds->SetName(vtkMIMeshArrayNames::PatchId());
  patchIds->SetNumberOfTuples(nf);
  for (vtkIdType c = 0; c < nf; ++c)
  {
    const auto& t = mesh.T[patches.Faces[c]];
    offsets->SetValue(c, 3 * c);
    for (int i = 0; i < 3; ++i)
    {
      connectivity->SetValue(3 * c + i, t[i]);
    }
    patchIds->SetValue(c, patches.Patch[patches.Region[c]]);
  }
  offsets->SetValue(nf, 3 * nf);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetCellData()->AddArray(patchIds);
  output->GetPointData()->AddArray(cornerIds);
  output->GetPointData()->AddArray(curveIds);
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(input->GetFieldData());
  vtkNew<vtkIntArray> inputIndex;
  inputIndex->SetName(vtkMIMeshArrayNames::InputIndex());
  inputIndex->InsertNextValue(k);
  fieldData->AddArray(inputIndex);
  output->SetFieldData(fieldData);
}

// Output 1: the curves as polylines with BaseEdgeId and CurveLength per cell.
void WriteCurves(const CutMesh& mesh, const std::vector<double>& lengths, vtkPolyData* curves)
{
  vtkNew<vtkPoints> curvePoints;
  curvePoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> edgeIds;
  edgeIds->SetName(vtkMIMeshArrayNames::BaseEdgeId());
  vtkNew<vtkDoubleArray> lengthArray;
  lengthArray->SetName(vtkMIMeshArrayNames::CurveLength());
  for (vtkIdType e = 0; e < static_cast<vtkIdType>(mesh.Curves.size()); ++e)
  {
    const auto& seq = mesh.Curves[e];
    lines->InsertNextCell(static_cast<vtkIdType>(seq.size()));
    for (size_t i = 0; i < seq.size(); ++i)
    {
      lines->InsertCellPoint(curvePoints->InsertNextPoint(mesh.P[seq[i]].data()));
    }
    edgeIds->InsertNextValue(e);
    lengthArray->InsertNextValue(lengths[e]);
  }
  curves->SetPoints(curvePoints);
  curves->SetLines(lines);
  curves->GetCellData()->AddArray(edgeIds);
  curves->GetCellData()->AddArray(lengthArray);
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshPatchPartition::vtkMIMeshPatchPartition()
  : InputIndex(0)
  , ConstructValidity(1)
  , SteinerPoints(3)
  , CorridorRings(8)
  , CoarseHeuristicWeight(1.2)
  , RefinedHeuristicWeight(1.03)
  , StraightenCurves(1)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkMIMeshPatchPartition::~vtkMIMeshPatchPartition() = default;

int vtkMIMeshPatchPartition::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

std::string vtkMIMeshPatchPartition::GetRepairReport() const
{
  std::string s;
  for (const auto& r : this->Repairs)
  {
    s += r + "\n";
  }
  return s;
}

std::string vtkMIMeshPatchPartition::GetValidationReport() const
{
  std::string s;
  for (const auto& p : this->Problems)
  {
    s += p + "\n";
  }
  return s;
}

void vtkMIMeshPatchPartition::ClearResults()
{
  this->LastError.clear();
  this->Repairs.clear();
  this->Problems.clear();
  this->Conflicts.clear();
  this->CurveLengths.clear();
  this->NumberOfPatches = 0;
  this->TraceTime = this->CutTime = 0.0;
  this->CutFailures = 0;
}

//------------------------------------------------------------------------------
int vtkMIMeshPatchPartition::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->ClearResults();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* baseMesh = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* curvesOut = vtkPolyData::GetData(outputVector, 1);
  const int k = this->InputIndex;
  const std::string onInput = " on input " + std::to_string(k);
  auto fail = [&](const std::string& message)
  {
    curvesOut->Initialize();
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message);
  };
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return fail(badIds);
  }

  // Inputs: S^k as the mesh to cut, the corners on it and each base edge's waypoints.
  vtkMIMeshBaseTopology* base = nullptr;
  std::string name; // for messages: the input's file, or "input k"
  CutMesh mesh;
  CurveEnds ends;
  const std::string error = ReadInputs(input, baseMesh, k, base, name, mesh, ends);
  if (!error.empty())
  {
    return fail(error);
  }

  // Steps 1-4: order the base edges, then trace, cut and repair each curve in turn.
  const std::vector<vtkIdType> order = OrderEdges(mesh, base, ends, this->ConstructValidity != 0);
  const TraceOutcome traced = TraceCurves(mesh, base, ends, order, SettingsOf(this, mesh),
    [this, &mesh](double done, vtkIdType e)
    {
      this->UpdateProgress(done);
      return this->GetAbortExecute() != 0 ||
             (this->CurveObserver &&
               this->CurveObserver(e, mimesh::partition::CurveLength(mesh, e)));
    });
  this->Repairs = RepairReport(base, traced, onInput);
  this->CutFailures = traced.CutFailures;
  if (traced.Aborted)
  {
    return fail(this->GetAbortExecute() ? "aborted" : "stopped by its curve observer");
  }
  this->TraceTime = traced.TraceSeconds;
  const std::string refusal = TraceRefusal(base, ends, traced, name + onInput);
  if (!refusal.empty())
  {
    return fail(refusal);
  }
  this->CurveLengths = mimesh::partition::CurveLengths(mesh); // also for an invalid partition

  // Step 5: validate the curves, gather the patches and validate them.
  const auto gatherStart = std::chrono::steady_clock::now();
  ValidateCurves(mesh, base, ends.CornerOf, onInput, this->Problems, this->Conflicts);
  const PatchRegions patches = GatherPatches(mesh, base);
  ValidatePatches(mesh, patches, base, onInput, this->Problems);
  this->CutTime =
    traced.CutSeconds +
    std::chrono::duration<double>(std::chrono::steady_clock::now() - gatherStart).count();
  if (!this->Problems.empty())
  {
    return fail(InvalidRefusal(name, this->Problems));
  }
  this->NumberOfPatches = base->GetNumberOfFaces();

  // Outputs. The patches' layout (vtkMIMeshPatchLayout: each a disk, its corners in order,
  // its sides the curves of its face edges) is checked once, here, and kept with the cut
  // mesh for the parameterization and the fit.
  WriteCutMesh(mesh, patches, input, k, output);
  std::string layoutError;
  if (!vtkMIMeshPatchLayout::Get(output, base, layoutError))
  {
    this->Problems.push_back(layoutError + onInput);
    this->NumberOfPatches = 0;
    return fail(InvalidRefusal(name, this->Problems));
  }
  WriteCurves(mesh, this->CurveLengths, curvesOut);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMIMeshPatchPartition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InputIndex: " << this->InputIndex << "\n";
  os << indent << "ConstructValidity: " << this->ConstructValidity << "\n";
  os << indent << "SteinerPoints: " << this->SteinerPoints << "\n";
  os << indent << "CorridorRings: " << this->CorridorRings << "\n";
  os << indent << "CoarseHeuristicWeight: " << this->CoarseHeuristicWeight << "\n";
  os << indent << "RefinedHeuristicWeight: " << this->RefinedHeuristicWeight << "\n";
  os << indent << "StraightenCurves: " << this->StraightenCurves << "\n";
}
