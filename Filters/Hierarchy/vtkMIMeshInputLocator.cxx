#include "vtkMIMeshInputLocator.h"

#include "vtkMIMeshPatchTriangles.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPatchLayout.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

namespace vtkMIMeshInputLocator
{
namespace
{
std::string Id(vtkIdType i)
{
  return std::to_string(i);
}

vtkIdTypeArray* IdArray(vtkFieldData* data, const char* name)
{
  auto* a = vtkIdTypeArray::SafeDownCast(data->GetAbstractArray(name));
  return a && a->GetNumberOfComponents() == 1 ? a : nullptr;
}

// Gathers input k's points, corners, curves and patch triangles, from its patch
// layout (vtkMIMeshPatchLayout, which checked the patches) and its parameters; the grids are
// built afterwards, in parallel. Returns an error message, or empty.
std::string GatherInput(vtkPolyData* mesh, int k, vtkMIMeshBaseTopology* base, InputLocator& in)
{
  const std::string input = "input " + std::to_string(k);
  if (!mesh)
  {
    return input + " is not a vtkPolyData";
  }
  auto* faceIds = IdArray(mesh->GetPointData(), vtkMIMeshArrayNames::BaseFace());
  auto* coordinates = vtkDoubleArray::SafeDownCast(
    mesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::BaseCoordinates()));
  auto* cornerIds = IdArray(mesh->GetPointData(), vtkMIMeshArrayNames::CornerId());
  auto* curveIds = IdArray(mesh->GetPointData(), vtkMIMeshArrayNames::CurveId());
  auto* patchIds = IdArray(mesh->GetCellData(), vtkMIMeshArrayNames::PatchId());
  if (!faceIds || !coordinates || coordinates->GetNumberOfComponents() != 2 || !cornerIds ||
      !curveIds || !patchIds)
  {
    return input + " is not parameterized: it needs the point arrays " +
           vtkMIMeshArrayNames::BaseFace() + ", " + vtkMIMeshArrayNames::BaseCoordinates() + ", " +
           vtkMIMeshArrayNames::CornerId() + ", " + vtkMIMeshArrayNames::CurveId() +
           " and the cell array " + vtkMIMeshArrayNames::PatchId() +
           " (as vtkMIMeshParameterize writes them)";
  }
  std::string error;
  vtkMIMeshPatchLayout* layout = vtkMIMeshPatchLayout::Get(mesh, base, error);
  if (!layout)
  {
    return input + ": " + error;
  }
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  const vtkIdType numFaces = base->GetNumberOfFaces();
  in.Points.resize(numPoints);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    mesh->GetPoint(i, in.Points[i].data());
    const vtkIdType face = faceIds->GetValue(i);
    double uv[2];
    coordinates->GetTypedTuple(i, uv);
    if (face < -1 || face >= numFaces)
    {
      return input + ": point " + Id(i) + " has BaseFace " + Id(face) +
             ", out of the base mesh's range";
    }
    if (face >= 0 && !(std::isfinite(uv[0]) && std::isfinite(uv[1])))
    {
      return input + ": point " + Id(i) + " has a parameter that is not a finite number";
    }
  }
  in.Corner.resize(base->GetNumberOfVertices());
  for (vtkIdType v = 0; v < base->GetNumberOfVertices(); ++v)
  {
    in.Corner[v] = layout->GetCornerPoint(v);
  }
  // Each curve's points in order from Edge(e).first, with t their parameter: the weight of
  // Edge(e).second in their base face.
  in.Curves.assign(base->GetNumberOfEdges(), {});
  for (vtkIdType e = 0; e < base->GetNumberOfEdges(); ++e)
  {
    const std::vector<vtkIdType>& curve = layout->GetCurve(e);
    CurveSamples& c = in.Curves[e];
    c.Points = curve;
    c.T.assign(curve.size(), 0.0);
    c.T.back() = 1.0;
    for (size_t j = 1; j + 1 < curve.size(); ++j)
    {
      const vtkIdType i = curve[j], face = faceIds->GetValue(i);
      double uv[2];
      coordinates->GetTypedTuple(i, uv);
      c.T[j] = face < 0 ? std::numeric_limits<double>::quiet_NaN()
                        : CornerWeight(*base, face, uv, base->Edge(e).second);
      if (!std::isfinite(c.T[j]))
      {
        return input + ": point " + Id(i) + " on the curve of base edge " + Id(e) +
               " has its parameter in base face " + Id(face) + ", which does not have that edge";
      }
    }
  }

  // Triangles, each corner's (u, v) in the triangle's own patch.
  return mimesh::hierarchy::GatherPatchTriangles(
    layout, base, faceIds, coordinates, input, in.Patches);
}
} // namespace

double CornerWeight(
  const vtkMIMeshBaseTopology& base, vtkIdType face, const double uv[2], vtkIdType corner)
{
  const auto& c = base.Face(face);
  const double w[3] = { (1.0 - uv[0]) - uv[1], uv[0], uv[1] };
  for (int i = 0; i < 3; ++i)
  {
    if (c[i] == corner)
    {
      return w[i];
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::string Build(const std::vector<vtkPolyData*>& meshes, vtkMIMeshBaseTopology* topology,
  std::vector<InputLocator>& inputs, int firstIndex)
{
  const int K = static_cast<int>(meshes.size());
  inputs.resize(K);
  // The inputs at once (each reads its own mesh); the first error in the inputs' order.
  std::vector<std::string> errors(K);
  vtkSMPTools::For(0, K, 1,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType k = first; k < last; ++k)
      {
        errors[k] = GatherInput(meshes[k], firstIndex + static_cast<int>(k), topology, inputs[k]);
      }
    });
  for (const std::string& error : errors)
  {
    if (!error.empty())
    {
      return error;
    }
  }
  const vtkIdType numFaces = topology->GetNumberOfFaces();
  vtkSMPTools::For(0, K * numFaces,
    [&inputs, numFaces](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = first; i < last; ++i)
      {
        inputs[i / numFaces].Patches[i % numFaces].Build();
      }
    });
  for (int k = 0; k < K; ++k)
  {
    for (vtkIdType f = 0; f < numFaces; ++f)
    {
      if (!inputs[k].Patches[f].Usable)
      {
        return "input " + std::to_string(firstIndex + k) + ": every parameter triangle of patch " +
               Id(f) + " is flat (a degenerate parameterization has no inverse for eq. (2))";
      }
    }
  }
  return {};
}
} // namespace vtkMIMeshInputLocator
