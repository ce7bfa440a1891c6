/**
 * @class   vtkMIMeshUntangleBaseMesh
 * @brief   flips base edges until every curve of the partition is a geodesic on every input
 *
 * The partition (vtkMIMeshPatchPartition) makes its curves valid by construction: a curve may
 * not cross or touch one traced before it. Where the exact geodesics of two base edges cross
 * on some input S^k (the correspondence is not an isometry, so a triangulation of the base
 * vertices that is Delaunay-like on S^1 need not be on S^k), one of the two curves must
 * detour, and its patches are stretched. This filter changes the base mesh's connectivity,
 * never its vertices or their correspondences, so that no curve has to: it is the base-mesh
 * counterpart of the paper's hand-fixed boundary curves (section 3.2), and what `mimesh base`
 * runs after proposing a mesh.
 *
 * Each base edge's curve is measured on every input against the same curve traced alone
 * (ConstructValidity off: within 1% of the exact geodesic, see the partition's tests). A
 * curve longer than (1 + Tolerance) times that detours. Repeatedly, for the worst detour
 * first, the filter tries to flip the detouring edge, then each edge whose curve traced alone
 * crosses, touches or overlaps the detouring one's on that input; it keeps the first flip
 * after which every input still partitions and fewer curves detour (or as many, by less in
 * total). It stops when no curve detours, when no flip helps, or after MaximumFlips flips.
 * Edges with mid-points are never flipped, and no flip leaves a base vertex with fewer than
 * three neighbours or makes an edge twice. A flip of edge (a, b) between the triangles
 * (a, b, c) and (b, a, d) gives (a, d, c) and (d, b, c): the orientation is kept.
 *
 * Cost: each candidate is scored by partitioning the inputs (the curves alone first, where an
 * edge is new; an edge's length alone is kept as first found), input by input, and a
 * partition stops as soon as its detours so far show that the candidate cannot be better
 * (vtkMIMeshPatchPartition::SetCurveObserver). A detour's candidates are scored a few at a
 * time in parallel (vtkSMPTools, one copy of the inputs per thread), and taken in their order
 * as if scored one at a time: the flips made do not depend on the number of threads.
 *
 * Progress: after the first scoring, the flips made (of MaximumFlips) or the detours removed,
 * whichever is further; the progress text says how many flips were made and how many curves
 * still detour.
 *
 * Input port 0: a base mesh, as vtkMIMeshBaseMeshReader or vtkMIMeshProposeBaseMesh make it.
 * Input port 1 (repeatable): the K inputs S^1..S^K, in order. Output: the base mesh with the
 * flipped triangles (points, point data and field data unchanged). The execution fails with
 * one error when the given base mesh does not partition some input.
 *
 * @sa vtkMIMeshProposeBaseMesh (the stage before, in `mimesh base`) vtkMIMeshPatchPartition
 * (which it runs on every input) vtkMIMeshBaseMeshWriter vtkMIMeshBaseTopology
 */
#ifndef vtkMIMeshUntangleBaseMesh_h
#define vtkMIMeshUntangleBaseMesh_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string
#include <vector> // for std::vector

class MIMESHFILTERSCORE_EXPORT vtkMIMeshUntangleBaseMesh : public vtkPolyDataAlgorithm
{
public:
  /// Tolerance 0.01 (the partition's 1% bar), MaximumFlips 40.
  static vtkMIMeshUntangleBaseMesh* New();
  vtkTypeMacro(vtkMIMeshUntangleBaseMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The base mesh on port 0.
  void SetBaseConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  /// One input S^k on port 1, in order k = 0, 1, ...
  void AddMeshConnection(vtkAlgorithmOutput* output) { this->AddInputConnection(1, output); }

  ///@{
  /// A curve detours when it is more than (1 + Tolerance) times its length traced alone.
  /// A fraction of that length, clamped to [0, 10]. Default 0.01.
  vtkSetClampMacro(Tolerance, double, 0.0, 10.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * At most this many flips (a count, clamped to [0, 100000]; `mimesh base --max-flips`).
   * Default 40. Each flip is chosen by partitioning every input with candidate connectivities,
   * so the untangling's time grows with the flips made; when the cap stops it, the curves that
   * still detour are listed (GetDetours). 0: measure the detours, flip nothing.
   */
  vtkSetClampMacro(MaximumFlips, int, 0, 100000);
  vtkGetMacro(MaximumFlips, int);
  ///@}

  /// The flips made, one line each: the old edge, the new one, the detour it removed.
  const std::vector<std::string>& GetFlips() const { return this->Flips; }
  /// Curves that still detour after the last execution, one line each (input, edge, ratio).
  const std::vector<std::string>& GetDetours() const { return this->Detours; }
  /// Curves that detoured before the first flip (summed over the inputs).
  int GetNumberOfDetoursBefore() const { return this->DetoursBefore; }
  /// The message of the last failed execution, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshUntangleBaseMesh();
  ~vtkMIMeshUntangleBaseMesh() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Tolerance;
  int MaximumFlips;
  std::vector<std::string> Flips;
  std::vector<std::string> Detours;
  int DetoursBefore = 0;
  std::string LastError;

private:
  vtkMIMeshUntangleBaseMesh(const vtkMIMeshUntangleBaseMesh&) = delete;
  void operator=(const vtkMIMeshUntangleBaseMesh&) = delete;
};

#endif
