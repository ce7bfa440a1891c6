/**
 * @class   vtkMIMeshPatchPartition
 * @brief   cuts one input surface S^k into patches, one per base face (paper section 3.2)
 *
 * Input port 0: the input mesh S^k (a closed, manifold, genus-0 triangle mesh).
 * Input port 1: the base interpolation mesh, as vtkMIMeshBaseMeshReader makes it (its
 * CorrespondingVertex array names each base vertex's vertex on every input; EdgeMidPoints
 * its optional mid-points). InputIndex selects k, the component of those arrays to use.
 *
 * Steps:
 * 1. Order the base edges: a minimum spanning tree of the base mesh first (by straight-line
 *    length between the corners on S^k), then the other edges, shortest first. Tracing the
 *    tree first leaves one disk-shaped region; each later curve splits a region in two.
 * 2. Trace each curve between its corners (through its mid-points, if any) with the
 *    approximate shortest paths of Kanai and Suzuki (the paper's reference [12]), made exact
 *    where they can be (both searches are weighted A*, see CoarseHeuristicWeight): A* on the
 *    mesh edges (one Steiner point per edge where that is closed off), the path then
 *    shortened exactly inside its strip of faces (unfolded, funnel algorithm, with wedge flips
 *    at free vertices where the other side is shorter); then A* on a graph refined with
 *    SteinerPoints per edge of mean length (more on longer edges) in a corridor of
 *    CorridorRings around that, shortened the same way; the shorter is kept, and while the
 *    refined path runs within two rings of the corridor's rim the refined search is repeated
 *    around it (up to four times). Curves cross faces. While tracing, curves already traced,
 *    other corners and other curves' mid-points are blocked, and at each corner the curve
 *    must leave in the sector between the curves that neighbour it in the base mesh's cyclic
 *    order (as Praun et al. 2001 do): curves can neither cross nor touch, and they keep the
 *    cyclic order. How close the curves come to the exact geodesics is measured in
 *    Testing/Benchmarks/README.md (and asserted, within 1%, by TestPatchPartition).
 * 3. Cut: where a curve crosses an edge a vertex is inserted, and the faces are split so that
 *    every curve runs along mesh edges.
 * 4. Repair: where a curve finds no path along the mesh edges (a corner's sector or the gap
 *    between two curves is closed off by curve vertices), its search graph gains one point
 *    inside every edge and the curve crosses faces there; each such curve is listed in the
 *    repair report. A curve that finds no path even so is not retried (every later curve
 *    only blocks more): the execution fails naming it. No mid-points are inserted: with the
 *    spanning tree first and the corners' cyclic order kept, each later curve runs in one
 *    face of what is traced (a disk on a sphere) between the right sectors, so a valid
 *    curve always exists; curves that detour around each other are a matter of the base
 *    mesh's connectivity (vtkMIMeshUntangleBaseMesh).
 * 5. Gather the patches (faces connected across non-curve edges), give each the id of its base
 *    face, and validate everything: two curves crossing, sharing an edge or a vertex other
 *    than a common endpoint, a wrong cyclic order at a corner, a region that is not one base
 *    face's patch or not bounded by exactly its three curves; then the patch layout of the
 *    cut mesh (vtkMIMeshPatchLayout: every patch a disk, its corners in the base face's
 *    order, each side the curve of its face edge), which is kept with the output, so that the
 *    parameterization and the fit read it instead of checking again. Any of these fails the
 *    execution with a report that names the base edge or vertex and the input k; an invalid
 *    partition is never output.
 *
 * Steps 1-4 are in the module's private files vtkMIMeshCurveNetwork (order, sectors, the
 * tracing of every curve), vtkMIMeshCurveTracer (the searches, Steiner points, corridors),
 * vtkMIMeshCurveStraightener (the exact shortening) and vtkMIMeshCutMesh (cutting); step 5 in
 * vtkMIMeshPartitionValidator.
 *
 * Output 0: the cut mesh: S^k's vertices first (same ids), then the inserted ones; cell data
 * PatchId; point data CornerId and CurveId (names in vtkMIMeshArrayNames); field data
 * InputIndex. Output 1: the curves as polylines from the smaller to the larger base vertex,
 * with cell data BaseEdgeId and CurveLength (vtkMIMeshArrayNames).
 *
 * ConstructValidity off traces plain independent shortest paths (no blocking, no sectors, no
 * ordering, no repairs); the validation still runs. It exists to show what the construction
 * prevents, and for tests of the validation (which set both heuristic weights to 1, so that
 * the paths are the graphs' shortest before shortening).
 *
 * Units: curve lengths are in the input mesh's units; the corridor is counted in rings of
 * faces, and the Steiner points per edge of the mesh's mean edge length.
 *
 * @sa vtkMIMeshBaseMeshReader vtkMIMeshParameterize vtkMIMeshUntangleBaseMesh
 * vtkMIMeshExactGeodesic
 */
#ifndef vtkMIMeshPatchPartition_h
#define vtkMIMeshPatchPartition_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <functional> // for std::function
#include <string>     // for std::string
#include <utility>    // for std::pair
#include <vector>     // for std::vector

class MIMESHFILTERSCORE_EXPORT vtkMIMeshPatchPartition : public vtkPolyDataAlgorithm
{
public:
  /// Defaults: InputIndex 0, ConstructValidity on, SteinerPoints 3, CorridorRings 8,
  /// CoarseHeuristicWeight 1.2, RefinedHeuristicWeight 1.03, StraightenCurves on.
  static vtkMIMeshPatchPartition* New();
  vtkTypeMacro(vtkMIMeshPatchPartition, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The base mesh on port 1.
  void SetBaseConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// Which input k (0-based) this partition is for: the component of the base mesh's
  /// CorrespondingVertex and the input column of its EdgeMidPoints to use. Default 0.
  vtkSetClampMacro(InputIndex, int, 0, VTK_INT_MAX);
  vtkGetMacro(InputIndex, int);
  ///@}

  ///@{
  /// Build a valid partition (blocking, sectors, order, repairs; steps 1 and 4 and the
  /// constraints of step 2). Off: independent shortest paths, validated all the same. Default on.
  vtkSetMacro(ConstructValidity, vtkTypeBool);
  vtkGetMacro(ConstructValidity, vtkTypeBool);
  vtkBooleanMacro(ConstructValidity, vtkTypeBool);
  ///@}

  ///@{
  /// Steiner points per edge of mean length in the refined search (longer edges get
  /// proportionally more, up to four times as many), 0 to 32. 0: no refined search.
  /// Default 3.
  vtkSetClampMacro(SteinerPoints, int, 0, 32);
  vtkGetMacro(SteinerPoints, int);
  ///@}

  ///@{
  /// Rings of faces around the first (shortened) path that the refined search may use, 1 to
  /// 20 (in rings of faces). A refined path that comes within two rings of the rim is searched
  /// around again (up to four times). Too narrow a corridor can keep a curve in a longer
  /// valley than the geodesic's. Default 8 (Testing/Benchmarks/README.md: how it was chosen).
  vtkSetClampMacro(CorridorRings, int, 1, 20);
  vtkGetMacro(CorridorRings, int);
  ///@}

  ///@{
  /// Weights on the searches' A* heuristic, the straight-line distance to the target, 1 to 2
  /// (no unit: a factor): with weight w the path found is at most w times as long as its
  /// graph's shortest (weighted A*, Pohl 1970; the bound holds without reopening closed nodes,
  /// Likhachev et al. 2003), and the search visits fewer nodes. 1 is plain A*. Each path is
  /// shortened exactly afterwards. The coarse search, on the mesh edges (and its repair with a
  /// point per edge), only places the refined search's corridor and offers a candidate, so it
  /// may be greedier: default 1.2. The refined search's path is the curve: default 1.03.
  /// Testing/Benchmarks/README.md has what the defaults cost and save.
  vtkSetClampMacro(CoarseHeuristicWeight, double, 1.0, 2.0);
  vtkGetMacro(CoarseHeuristicWeight, double);
  vtkSetClampMacro(RefinedHeuristicWeight, double, 1.0, 2.0);
  vtkGetMacro(RefinedHeuristicWeight, double);
  ///@}

  ///@{
  /// Shorten each traced path exactly inside the strip of faces it runs through (funnel
  /// algorithm, with wedge flips at free vertices); off keeps the search graphs' paths.
  /// Default on.
  vtkSetMacro(StraightenCurves, vtkTypeBool);
  vtkGetMacro(StraightenCurves, vtkTypeBool);
  vtkBooleanMacro(StraightenCurves, vtkTypeBool);
  ///@}

  ///@{
  /// Results of the last execution.
  std::string GetLastError() const { return this->LastError; }
  /// One line per repair ("base edge 12 (3-17) on input 1: no path along the mesh edges ...").
  std::string GetRepairReport() const;
  int GetNumberOfRepairs() const { return static_cast<int>(this->Repairs.size()); }
  /// Problems found by the validation, one per line (empty when valid).
  std::string GetValidationReport() const;
  int GetNumberOfProblems() const { return static_cast<int>(this->Problems.size()); }
  /// Pairs of base edges (smaller id first, each pair once) whose curves cross, touch, share
  /// a mesh edge or leave a common corner out of the base mesh's cyclic order: what the
  /// validation found, as data (with ConstructValidity off: which shortest paths are in each
  /// other's way).
  const std::vector<std::pair<vtkIdType, vtkIdType>>& GetConflicts() const
  {
    return this->Conflicts;
  }
  vtkIdType GetNumberOfPatches() const { return this->NumberOfPatches; }
  vtkIdType GetNumberOfCurves() const { return static_cast<vtkIdType>(this->CurveLengths.size()); }
  /// Length of the curve of base edge e on the cut mesh, in the input's units (also after a
  /// failed validation).
  double GetCurveLength(vtkIdType e) const { return this->CurveLengths[e]; }
  /// Seconds spent tracing all curves, and cutting and gathering.
  double GetTraceTime() const { return this->TraceTime; }
  double GetCutTime() const { return this->CutTime; }
  ///@}

#if !defined(__VTK_WRAP__)
  /**
   * Called after each curve is traced, with its base edge and its length (final: later
   * curves cannot cross it); returning true stops the execution, which fails ("stopped by
   * its curve observer"). vtkMIMeshUntangleBaseMesh stops a candidate's partition as soon as
   * its detours show it cannot beat the current one. Not wrapped. Default none.
   */
  void SetCurveObserver(std::function<bool(vtkIdType, double)> observer)
  {
    this->CurveObserver = std::move(observer);
  }
#endif

protected:
  vtkMIMeshPatchPartition();
  ~vtkMIMeshPatchPartition() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int InputIndex;
  vtkTypeBool ConstructValidity;
  int SteinerPoints;
  int CorridorRings;
  double CoarseHeuristicWeight;
  double RefinedHeuristicWeight;
  vtkTypeBool StraightenCurves;

  std::string LastError;
  std::vector<std::string> Repairs;
  std::vector<std::string> Problems;
  std::vector<std::pair<vtkIdType, vtkIdType>> Conflicts;
  std::vector<double> CurveLengths;
  vtkIdType NumberOfPatches = 0;
  double TraceTime = 0.0;
  double CutTime = 0.0;
  int CutFailures = 0; // segments that did not become edges (never, if all is well)
  std::function<bool(vtkIdType, double)> CurveObserver;

private:
  void ClearResults();

  vtkMIMeshPatchPartition(const vtkMIMeshPatchPartition&) = delete;
  void operator=(const vtkMIMeshPatchPartition&) = delete;
};

#endif
