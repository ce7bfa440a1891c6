/**
 * @class   vtkMIMeshCheckLandmarks
 * @brief   checks that a base mesh's corresponding vertices make sense on every input, before
 *          anything is built from them: no input mirrored, no landmarks swapped or moved
 *
 * A base mesh (from a landmark file or a base-mesh file) names one vertex per input for every
 * base vertex. Nothing in the partition notices when those vertices are in the wrong places on
 * one input: it traces curves between them and builds a shredded morph. This filter compares
 * every input k >= 1 with input 0, in four steps, and refuses (one error naming the source
 * file, the input and the landmarks) or warns:
 *
 * 1. Orientation (a mirrored input): for each base triangle (a, b, c) and input k, the sign of
 *    ((b - a) x (c - a)) . (n_a + n_b + n_c), n the area-weighted vertex normals of input k
 *    (pointing out: the sign of each input's volume is taken into account). Only triangles
 *    whose three corner normals lie on the same side of the triangle's plane on both inputs
 *    vote: their corners are near on the surface; a triangle across a leg has no reliable
 *    sign. When more voters turn the other way on input k than the same way (and at least a
 *    quarter of all base triangles vote), input k is mirrored (left and right swapped over
 *    the whole set): refused, with the counts, and with the pair of base vertices whose
 *    swap would make input k agree again if there is one.
 * 2. A swapped pair: a single swapped pair (two hooves) leaves too few triangles of reliable
 *    sign to outvote the rest, and its triangles mostly lose their sign instead of flipping.
 *    Its stars do change: base vertex a's star cost on input k, put at the place of base
 *    vertex x, is the mean over a's base edges (a, b) of |log(d_k(x, b) / d_0(a, b))|, d the
 *    surface distance (Dijkstra along the mesh edges, divided by the input's bounding-box
 *    diagonal). A pair (a, b) is swapped on input k when the two stars cost more than
 *    MinimumSwapCost in place and SwapFactor times less exchanged: refused, naming both (the
 *    pair that gains most). Defaults 0.5 and 3: a base vertex's star fits its own place best
 *    on a sensible correspondence (on the quadrupeds no exchange gains more than 1.8 times;
 *    swapped hooves gain 3.7 to 7), and below a summed cost of 0.5 (each star within about
 *    1.3 times its lengths on input 0) there is nothing to repair. Limitation: a swapped pair
 *    whose neighbours are about as far from either place (two ears or hips, either side of
 *    the midline) changes its stars too little to be seen, by this step or by step 1.
 * 3. Stretched base edges: base edge e has length d_k(e) on input k (surface distance divided
 *    by the diagonal). An edge that is longer than FarDistance on one input j and more than
 *    StretchFactor times shorter on another input i is reported (a warning, one line per edge,
 *    naming the edge and both inputs): its corners are far apart on one input and close on
 *    the other. The defaults: StretchFactor 5 and FarDistance 0.2. The proportions of
 *    corresponding parts of unlike shapes (a cow's neck and a triceratops', a thin arm and a
 *    thick one) change an edge's share of the diagonal by up to a few times; five times, on
 *    an edge that spans a fifth of the shape, is more than proportions explain. Shorter
 *    edges (a ring of landmarks round a thin leg) are not reported: between neighbours a few
 *    hundredths of the diagonal apart, their ratio says where in a small feature the user
 *    clicked, not that a landmark left it. Warnings are kept in GetWarnings() and raised
 *    (vtkWarningMacro). An edge stretched twice as much (10 times, over 0.4 of the diagonal:
 *    a short edge on one input that runs across half the shape on another) is clearly
 *    implausible, a landmark on the wrong limb: refused, naming the edge and both inputs.
 *
 * 4. Distortion (beyond the three faults of a hand, a correspondence that does not hold as a
 *    whole, such as an automatic proposal for unlike shapes): the surface distances between
 *    all pairs of base vertices on input k, each divided by their mean on that input, against
 *    input 0's. Bending keeps geodesic distances, and alike shapes of other proportions (a cow
 *    and a triceratops) change them by part; when a tenth of all pairs or more are more than
 *    MaximumDistortion times farther apart on one input than on the other (the 90th
 *    percentile of max(r, 1/r) over the pairs is over it), the base vertices do not
 *    correspond as a whole: warned about, or refused with RefuseDistortion on (what `mimesh
 *    base` does for its automatic proposal). The measured values are in
 *    Testing/Benchmarks/README.md ("Landmark suggestions and the proposal's self-check").
 *
 * Base meshes with fewer than MinimumBaseVertices (default 12) vertices pass unchecked: a
 * coarse layout (a tetrahedron or an octahedron over the whole shape) has triangles and edges
 * that span the shape, whose signs and lengths say little about where their corners are; a
 * landmark set worth checking has a dozen landmarks or more (tips and a few joints).
 *
 * Input port 0: a base mesh as vtkMIMeshBaseMeshReader or vtkMIMeshProposeBaseMesh make it
 * (CorrespondingVertex, VertexName). Input port 1 (repeatable): the K inputs in order. Output:
 * the base mesh, unchanged (a shallow copy), or empty after a refusal.
 *
 * Cost: one Dijkstra per base vertex and input, stopped when it has reached every base vertex
 * after it (the distances are symmetric), in parallel (vtkSMPTools). On an input of more than
 * MaximumGraphVertices vertices (default 50,000; a scan, a subdivided mesh) the searches run
 * on a coarse graph of about that many nodes instead of the mesh's edges: the base vertices
 * and one vertex in every cube of side sqrt(area / MaximumGraphVertices) are its nodes, each
 * mesh vertex belongs to its nearest node along the edges, and two nodes whose regions touch
 * are joined by the shortest path node - edge - node across the border. Its distances are
 * those of paths on the mesh, through the nodes: a few percent longer than the edge graph's
 * (measured in Testing/Benchmarks/README.md, "Scanned-size inputs"), the same for every input,
 * which the checks compare by ratios of 3 and more.
 *
 * @sa vtkMIMeshProposeBaseMesh vtkMIMeshBaseMeshReader (which runs this check on every base
 * file it reads) vtkMIMeshUntangleBaseMesh (the stage after, in `mimesh base`)
 */
#ifndef vtkMIMeshCheckLandmarks_h
#define vtkMIMeshCheckLandmarks_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string
#include <vector> // for std::vector

class MIMESHFILTERSCORE_EXPORT vtkMIMeshCheckLandmarks : public vtkPolyDataAlgorithm
{
public:
  /// StretchFactor 5, FarDistance 0.2, SwapFactor 3, MinimumSwapCost 0.5, MinimumBaseVertices 12,
  /// no Source.
  static vtkMIMeshCheckLandmarks* New();
  vtkTypeMacro(vtkMIMeshCheckLandmarks, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The base mesh on port 0.
  void SetBaseConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  /// One input S^k on port 1, in order k = 0, 1, ...
  void AddMeshConnection(vtkAlgorithmOutput* output) { this->AddInputConnection(1, output); }

  ///@{
  /// Step 3: an edge is reported when it is more than StretchFactor times longer on one input
  /// than on another (a ratio, clamped to [1, 1000]; default 5) ...
  vtkSetClampMacro(StretchFactor, double, 1.0, 1000.0);
  vtkGetMacro(StretchFactor, double);
  ///@}

  ///@{
  /// ... and longer than FarDistance there (a fraction of that input's bounding-box diagonal,
  /// clamped to [0, 10]; default 0.2).
  vtkSetClampMacro(FarDistance, double, 0.0, 10.0);
  vtkGetMacro(FarDistance, double);
  ///@}

  ///@{
  /**
   * Step 2 judges only pairs with one of the first PlacedVertices base vertices (placed by
   * hand: the landmarks); the others, added and matched through a map by
   * vtkMIMeshCompleteBaseMesh, cannot be swapped by a slip of the hand, and where the map
   * distorts (unlike heads) their stars can favour an exchange without a fault. -1 (default):
   * every vertex.
   */
  vtkSetClampMacro(PlacedVertices, vtkIdType, -1, VTK_ID_MAX);
  vtkGetMacro(PlacedVertices, vtkIdType);
  ///@}

  ///@{
  /// Step 2: a pair is swapped when exchanging it makes its two stars this many times cheaper
  /// (a ratio, clamped to [1, 1000]; default 3) ...
  vtkSetClampMacro(SwapFactor, double, 1.0, 1000.0);
  vtkGetMacro(SwapFactor, double);
  ///@}

  ///@{
  /// ... and they cost more than this in place (summed mean |log| of the length ratios,
  /// clamped to [0, 100]; default 0.5).
  vtkSetClampMacro(MinimumSwapCost, double, 0.0, 100.0);
  vtkGetMacro(MinimumSwapCost, double);
  ///@}

  ///@{
  /// Step 4: the limit on the 90th percentile of the pairs' distance ratios (clamped to
  /// [1, 1000]; default 2) ...
  vtkSetClampMacro(MaximumDistortion, double, 1.0, 1000.0);
  vtkGetMacro(MaximumDistortion, double);
  ///@}

  ///@{
  /// ... and whether going over it is refused (on) or warned about (off, the default).
  vtkSetMacro(RefuseDistortion, bool);
  vtkGetMacro(RefuseDistortion, bool);
  vtkBooleanMacro(RefuseDistortion, bool);
  ///@}

  ///@{
  /// Inputs with more vertices are searched on a coarse graph of about this many nodes (see
  /// the class doc; clamped to [1000, VTK_ID_MAX]; default 50,000).
  vtkSetClampMacro(MaximumGraphVertices, vtkIdType, 1000, VTK_ID_MAX);
  vtkGetMacro(MaximumGraphVertices, vtkIdType);
  ///@}
  ///@{
  /// Base meshes with fewer vertices pass unchecked (a count, clamped to [4, VTK_INT_MAX];
  /// default 12).
  vtkSetClampMacro(MinimumBaseVertices, int, 4, VTK_INT_MAX);
  vtkGetMacro(MinimumBaseVertices, int);
  ///@}

  ///@{
  /// Where the correspondences came from (a file name); every message begins with it.
  /// Default none.
  vtkSetStringMacro(Source);
  vtkGetStringMacro(Source);
  ///@}

  /// The warnings of the last execution (steps 3 and 4), one line each.
  const std::vector<std::string>& GetWarnings() const { return this->Warnings; }
  /// Of the last execution, for input k >= 1: base triangles of reliable sign on inputs 0 and
  /// k that turn the same way, and the other way (step 1); 0 for input 0 or after a refusal.
  int GetNumberOfAgreeingTriangles(int k) const;
  int GetNumberOfFlippedTriangles(int k) const;
  /// Of the last execution that got to step 2: the surface distance between base vertices a
  /// and b on input k, divided by its bounding-box diagonal, as the checks measured it (on the
  /// coarse graph for a large input); -1 out of range or when step 2 did not run.
  double GetSurfaceDistance(int k, vtkIdType a, vtkIdType b) const;
  /// Of the last execution that got to step 4, for input k >= 1: the 90th percentile of the
  /// base-vertex pairs' distance ratios against input 0 (>= 1; see step 4); 0 otherwise.
  double GetDistortion(int k) const;
  /// The message of the last failed execution, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshCheckLandmarks();
  ~vtkMIMeshCheckLandmarks() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MaximumDistortion = 2.0;
  bool RefuseDistortion = false;
  std::vector<double> Distortion;
  double StretchFactor;
  double FarDistance;
  double SwapFactor;
  double MinimumSwapCost;
  vtkIdType PlacedVertices = -1;
  vtkIdType MaximumGraphVertices = 50000;
  int MinimumBaseVertices;
  char* Source;
  std::vector<std::string> Warnings;
  std::vector<int> Agreeing;
  std::vector<int> Flipped;
  std::vector<std::vector<std::vector<double>>> Distance; // [input][a][b], step 2
  std::string LastError;

private:
  vtkMIMeshCheckLandmarks(const vtkMIMeshCheckLandmarks&) = delete;
  void operator=(const vtkMIMeshCheckLandmarks&) = delete;
};

#endif
