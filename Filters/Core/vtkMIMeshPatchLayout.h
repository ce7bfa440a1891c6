/**
 * @class   vtkMIMeshPatchLayout
 * @brief   the patches of a cut mesh, checked once: the invariant every stage after the
 *          partition relies on
 *
 * A cut mesh (vtkMIMeshPatchPartition's output 0, and so vtkMIMeshParameterize's output) has
 * cell data PatchId (the base face of each triangle) and point data CornerId (the base vertex
 * a point is the corner of, or -1) and CurveId (the base edge whose curve passes through a
 * non-corner point, or -1); names in vtkMIMeshArrayNames. Build() reads them, groups the
 * triangles by patch, and checks, for every base face f of the vtkMIMeshBaseTopology:
 *
 * 1. f has a patch; the ids are in range; every cell is a triangle;
 * 2. the patch is a disk: connected, consistently oriented, every edge in at most two of its
 *    triangles, one boundary loop through no point twice, Euler characteristic 1, and the
 *    triangles around each interior point form one fan;
 * 3. its boundary meets f's corners (c0, c1, c2) in that counter-clockwise order, with the
 *    curve of face edge i (vtkMIMeshBaseTopology::FaceEdges) and nothing else between
 *    corners i and i + 1, and no corner or curve point inside;
 * 4. the two patches beside each curve see the same point sequence.
 *
 * The first defect found (in patch order, so that it does not depend on the threads) is
 * GetLastError(), one line naming the patch, point, edge or curve. The patches are built in
 * parallel (vtkSMPTools).
 *
 * What it gives the stages: per patch its triangles, its points (sorted cut-mesh ids, whose
 * positions are the local indices), its triangles in local indices, its boundary loop
 * counter-clockwise from c0 with the corners' positions, and the one-rings of its interior
 * points (counter-clockwise); per base vertex its corner point; per base edge its curve, from
 * the corner of Edge(e).first to that of Edge(e).second.
 *
 * Get() keeps the layout with the cut mesh (in the data object's vtkInformation) and builds
 * it only when the mesh's triangles or its three id arrays are others or were modified since,
 * or when the base topology is another: the partition, the parameterization (whose output
 * shares the cut mesh's cells and arrays) and the fit check the invariant once between them.
 *
 * @sa vtkMIMeshBaseTopology vtkMIMeshPatchPartition vtkMIMeshParameterize vtkMIMeshFit
 */
#ifndef vtkMIMeshPatchLayout_h
#define vtkMIMeshPatchLayout_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <array>  // for std::array
#include <string> // for std::string
#include <vector> // for std::vector

class vtkInformationObjectBaseKey;
class vtkMIMeshBaseTopology;
class vtkPolyData;

class MIMESHFILTERSCORE_EXPORT vtkMIMeshPatchLayout : public vtkObject
{
public:
  static vtkMIMeshPatchLayout* New();
  vtkTypeMacro(vtkMIMeshPatchLayout, vtkObject);

  /// Reads and checks `cutMesh` against `base`; false (and GetLastError) on the first defect.
  bool Build(vtkPolyData* cutMesh, vtkMIMeshBaseTopology* base);

  /**
   * The layout of `cutMesh`, kept with it and built only when out of date (see the class
   * doc); null when the mesh is refused, with the reason in `error`.
   */
  static vtkMIMeshPatchLayout* Get(
    vtkPolyData* cutMesh, vtkMIMeshBaseTopology* base, std::string& error);

  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }

#ifndef __VTK_WRAP__
  /// One patch, the part of the cut mesh over one base face.
  struct Patch
  {
    vtkIdType Face = -1;
    std::vector<vtkIdType> Cells;                // cut-mesh triangles of the patch
    std::vector<vtkIdType> Points;               // cut-mesh ids, sorted: position = local index
    std::vector<std::array<vtkIdType, 3>> Local; // the triangles in local indices
    std::vector<vtkIdType> Loop;                 // boundary, counter-clockwise, Loop[0] = c0
    std::array<size_t, 4> CornerAt{};            // Loop positions of c0, c1, c2, then Loop.size()
    std::vector<vtkIdType> Interior;             // local index -> interior row, -1 on the boundary
    std::vector<vtkIdType> RingStart, Ring;      // interior points' one-rings, counter-clockwise

    /// The local index of cut-mesh point `point`, or -1.
    vtkIdType LocalIndex(vtkIdType point) const;
    /// Cut-mesh ids from corner i to corner i + 1 (both included): the curve of face edge i.
    std::vector<vtkIdType> Side(int i) const;
  };

  vtkIdType GetNumberOfPatches() const
  {
    return static_cast<vtkIdType>(this->Patches.size());
  }
  /// The patch of base face f.
  const Patch& GetPatch(vtkIdType f) const
  {
    return this->Patches[f];
  }
  /// The cut-mesh point that is the corner of base vertex v.
  vtkIdType GetCornerPoint(vtkIdType v) const
  {
    return this->Corners[v];
  }
  /// The curve of base edge e, from the corner of Edge(e).first to that of Edge(e).second.
  const std::vector<vtkIdType>& GetCurve(vtkIdType e) const
  {
    return this->Curves[e];
  }
  /// The cut mesh's triangles, in cell order.
  const std::vector<std::array<vtkIdType, 3>>& GetTriangles() const
  {
    return this->Triangles;
  }
#endif

  /// The key under which Get() keeps the layout in a cut mesh's information.
  static vtkInformationObjectBaseKey* LAYOUT();

protected:
  vtkMIMeshPatchLayout() = default;
  ~vtkMIMeshPatchLayout() override = default;

  /// Whether this layout was built from `cutMesh` and `base` as they are now.
  bool IsCurrent(vtkPolyData* cutMesh, vtkMIMeshBaseTopology* base) const;

  std::string LastError;
#ifndef __VTK_WRAP__
  std::vector<std::array<vtkIdType, 3>> Triangles;
  std::vector<Patch> Patches;
  std::vector<vtkIdType> Corners;
  std::vector<std::vector<vtkIdType>> Curves;
  // What it was built from (see IsCurrent).
  std::vector<vtkSmartPointer<vtkObject>> Sources;
  std::vector<vtkMTimeType> SourceTimes;
  vtkSmartPointer<vtkMIMeshBaseTopology> BuiltFor;
  vtkMTimeType BuiltForTime = 0;
#endif

private:
  vtkMIMeshPatchLayout(const vtkMIMeshPatchLayout&) = delete;
  void operator=(const vtkMIMeshPatchLayout&) = delete;
};

#endif
