// Private to MIMesh::FiltersHierarchy: each patch's cut-mesh triangles with their corners'
// parameters (u, v) in the patch's own base face, what vtkMIMeshFit locates parameters in
// (eq. (2)) and vtkMIMeshNormalMapBake rasterizes (Fig. 8).
#ifndef vtkMIMeshPatchTriangles_h
#define vtkMIMeshPatchTriangles_h

#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPatchLayout.h"

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace mimesh
{
namespace hierarchy
{
/// One patch's triangles (cut-mesh point ids) and the (u, v) of their three corners in the
/// patch's base face.
struct PatchTriangles
{
  std::vector<std::array<vtkIdType, 3>> Triangles;
  std::vector<std::array<double, 6>> Uv;
};

/// Fills patches[f] (a PatchTriangles or a type derived from it) for every base face f of
/// `base` with the triangles of `layout`'s patch f. A point kept in another face (a corner or
/// curve point) has the same barycentric weights on the shared base vertices
/// (vtkMIMeshHierarchy::MapWeights). Returns the refusal (`input` names the mesh), or empty.
template <typename Patch>
std::string GatherPatchTriangles(const vtkMIMeshPatchLayout* layout,
  const vtkMIMeshBaseTopology* base, vtkIdTypeArray* faceIds, vtkDoubleArray* coordinates,
  const std::string& input, std::vector<Patch>& patches)
{
  const vtkIdType numFaces = base->GetNumberOfFaces();
  patches.assign(numFaces, {});
  for (vtkIdType f = 0; f < numFaces; ++f)
  {
    patches[f].Triangles.reserve(layout->GetPatch(f).Cells.size()); // each grown once
    patches[f].Uv.reserve(layout->GetPatch(f).Cells.size());
    for (vtkIdType c : layout->GetPatch(f).Cells)
    {
      const auto& pts = layout->GetTriangles()[c];
      std::array<double, 6> uv;
      for (int j = 0; j < 3; ++j)
      {
        const vtkIdType g = faceIds->GetValue(pts[j]);
        double from[2];
        coordinates->GetTypedTuple(pts[j], from);
        if (g == f)
        {
          uv[2 * j] = from[0];
          uv[2 * j + 1] = from[1];
          continue;
        }
        const double wg[3] = { (1.0 - from[0]) - from[1], from[0], from[1] };
        double w[3];
        const double mapped = g < 0 ? 0.0 : vtkMIMeshHierarchy::MapWeights(base, g, wg, f, w);
        if (std::abs(mapped - 1.0) > 1e-9)
        {
          return input + ": point " + std::to_string(pts[j]) + " of a triangle of patch " +
                 std::to_string(f) + " has its parameter in base face " + std::to_string(g) +
                 ", not on that patch's base face";
        }
        uv[2 * j] = w[1];
        uv[2 * j + 1] = w[2];
      }
      patches[f].Triangles.push_back(pts);
      patches[f].Uv.push_back(uv);
    }
  }
  return {};
}
}
}

#endif
