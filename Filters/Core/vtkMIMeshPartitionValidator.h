// Private to MIMesh::FiltersCore: vtkMIMeshPatchPartition's patches, gathered from the cut
// mesh, and the checks of its curves and patches.
//
// A partition is valid when no two curves cross, touch or share a mesh edge (they may meet
// only at a common corner), no curve passes through another corner, the curves leave each
// corner in the base mesh's cyclic order, and each base face has exactly one patch, a disk
// bounded by exactly that face's three curves. The checks are combinatorial (exact) and
// report each problem in words that name the base edge, vertex or face and the input; an
// invalid partition is never output.
#ifndef vtkMIMeshPartitionValidator_h
#define vtkMIMeshPartitionValidator_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkMIMeshCutMesh.h"        // for CutMesh

#include <string>  // for std::string
#include <utility> // for std::pair
#include <vector>  // for std::vector

class vtkMIMeshBaseTopology;

namespace mimesh
{
namespace partition
{
/// "base edge 12 (3-17)": how reports name base edge e.
MIMESHFILTERSCORE_EXPORT std::string EdgeName(const vtkMIMeshBaseTopology* base, vtkIdType e);

/// The cut mesh's faces grouped into regions: faces connected across edges that are no curve.
struct PatchRegions
{
  std::vector<vtkIdType> Faces;  // the live faces of the cut mesh, in id order
  std::vector<vtkIdType> Region; // per entry of Faces: its region, numbered from 0
  /// Per region: its base face (the one face on the inner side of every curve around it),
  /// or -1 when the curves around it name none or several.
  std::vector<vtkIdType> Patch;
};

/// Gathers the regions of `mesh` (its curves in mesh.Curves and mesh.CurveEdges), each
/// region's base face read from the sides of the curves that bound it.
MIMESHFILTERSCORE_EXPORT PatchRegions GatherPatches(
  const CutMesh& mesh, const vtkMIMeshBaseTopology* base);

/// Checks the curves of `mesh` (cornerOf: each base vertex's mesh vertex): curves that share
/// a vertex other than a common endpoint (crossing, touching or sharing a mesh edge there),
/// that pass through another corner, or that leave a corner out of the base mesh's
/// counter-clockwise order. Appends one line per problem to `problems` ("onInput" ends the
/// names, e.g. " on input 1"), and the pairs of base edges in each other's way to `conflicts`
/// (smaller id first, sorted, each pair once).
MIMESHFILTERSCORE_EXPORT void ValidateCurves(const CutMesh& mesh, const vtkMIMeshBaseTopology* base,
  const std::vector<vtkIdType>& cornerOf, const std::string& onInput,
  std::vector<std::string>& problems, std::vector<std::pair<vtkIdType, vtkIdType>>& conflicts);

/// Checks the regions: every region belongs to one base face and is bounded by exactly its
/// base face's three curves, and every base face has exactly one region. Appends one line per
/// problem to `problems`. (That each patch is a disk, its corners in order and its sides its
/// face edges' curves, is vtkMIMeshPatchLayout's check, which the partition makes on its
/// output.)
MIMESHFILTERSCORE_EXPORT void ValidatePatches(const CutMesh& mesh, const PatchRegions& patches,
  const vtkMIMeshBaseTopology* base, const std::string& onInput,
  std::vector<std::string>& problems);
} // namespace partition
} // namespace mimesh

#endif
