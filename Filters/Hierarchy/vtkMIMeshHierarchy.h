/**
 * @class   vtkMIMeshHierarchy
 * @brief   the multiresolution interpolation mesh (MIMesh): quad-trees of faces over M^0
 *
 * The data structure of paper section 3.3, with no pipeline code in it: vtkMIMeshFit builds
 * it, vtkMIMeshExtractLevel reads it, vtkMIMeshHierarchyWriter writes it as a .mimesh file
 * and vtkMIMeshHierarchyReader reads that back into one.
 *
 * Faces. Every face of the base interpolation mesh M^0 is the root of a quad-tree: faces
 * 0..F0-1 are the base faces (level 0) with their corners in the base mesh's order.
 * Subdivide(f) splits a leaf by the 4-to-1 split of Fig. 4 and appends its children as four
 * consecutive faces, all oriented like their parent:
 *
 *     child 0 = (v0, m01, m20)   child 1 = (m01, v1, m12)
 *     child 2 = (m20, m12, v2)   child 3 = (m01, m12, m20)   (the middle one)
 *
 * where m_ij is the midpoint of edge (v_i, v_j). A face knows its parent, level, base face and
 * its children (GetFaceNumberOfChildren: 0 for a leaf, 4 after a split). Leaves may sit at
 * different levels, so the local fitting of section 3.3 adds splits where it wants them;
 * the red-green closure it needs (Fig. 6) is meant to add faces with 2 children (a
 * bisection), which GetFaceNumberOfChildren already allows for.
 *
 * Vertices are shared across levels and across faces: vertices 0..V0-1 are the base
 * vertices, and a midpoint is made once per edge (FindMidpoint), whichever face splits that
 * edge first, so that neighbouring faces, also across a base edge, use the same vertex. Each
 * vertex keeps:
 * - its place on M^0: a base face and barycentric (u, v) on it,
 *   p = (1 - u - v) c0 + u c1 + v c2 for the face's corners, the parameter of section 3.3.
 *   A vertex on a base edge is kept in the smaller of the edge's two faces, a base vertex
 *   in the smallest face around it (the convention of vtkMIMeshParameterize);
 *   GetVertexParameterInFace gives it in any face it lies on. Parameters are midpoints of
 *   midpoints, dyadic numbers, so they are exact;
 * - what it lies on (GetVertexBaseKind): a base vertex, a base edge (numbered as in
 *   vtkMIMeshBaseTopology) or the inside of a base face;
 * - its level (the level of the faces it was made for; 0 for base vertices) and the two
 *   vertices whose edge it is the midpoint of (eq. (5));
 * - K positions, one on each input S^k (GetPositions(k), NaN until a fit places them);
 * - optionally, one parameter per input (GetVertexInputParameter): the fit places every
 *   input at the shared (u, v) above; vtkMIMeshOptimizeCorrespondence moves each input's
 *   parameter on its own: UNFOLD on the same base face or along the same base edge, AGREE
 *   anywhere on the input (GetVertexInputFace names the base face it ends on). They are kept as field data arrays
 *   (vtkMIMeshArrayNames::InputParameter(k)), so that the .mimesh file stores them; a
 *   hierarchy without them (an older file, a fit alone) has the shared parameter on every
 *   input.
 *
 * ShallowCopy shares the storage (as VTK's arrays are shared): a later Subdivide on either
 * object changes both. DeepCopy copies it.
 *
 * @sa vtkMIMeshFit vtkMIMeshExtractLevel vtkMIMeshHierarchyWriter vtkMIMeshHierarchyReader
 * vtkMIMeshBaseTopology
 */
#ifndef vtkMIMeshHierarchy_h
#define vtkMIMeshHierarchy_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkDataObject.h"
#include "vtkWrappingHints.h" // for VTK_WRAPEXCLUDE

#include <array>  // for std::array
#include <memory> // for std::shared_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkDoubleArray;
class vtkIdList;
class vtkInformation;
class vtkInformationVector;
class vtkMIMeshBaseTopology;
class vtkPolyData;

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshHierarchy : public vtkDataObject
{
public:
  /// An empty hierarchy (no base mesh, no inputs).
  static vtkMIMeshHierarchy* New();
  vtkTypeMacro(vtkMIMeshHierarchy, vtkDataObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// vtkDataObject's interface.
  void Initialize() override;
  void ShallowCopy(vtkDataObject* source) override;
  void DeepCopy(vtkDataObject* source) override;
  unsigned long GetActualMemorySize() override;
  static vtkMIMeshHierarchy* GetData(vtkInformation* info);
  static vtkMIMeshHierarchy* GetData(vtkInformationVector* v, int i = 0);
  /// For an algorithm's RequestDataObject: puts a new, empty hierarchy on output port
  /// `port` unless one is there.
  static void MakeOutput(vtkInformationVector* outputVector, int port = 0);
  ///@}

  /// What a vertex lies on in M^0 (GetVertexBaseKind).
  enum BaseKind
  {
    ON_BASE_VERTEX = 0,
    ON_BASE_EDGE = 1,
    IN_BASE_FACE = 2
  };

  ///@{
  /**
   * Starts the hierarchy over `base` (the base mesh M^0) for `numberOfInputs` inputs: level
   * 0, its vertices and faces. False, with GetLastError, when `base` is not a closed,
   * consistently oriented manifold triangle mesh or numberOfInputs is not 1 to
   * GetMaximumNumberOfInputs().
   */
  bool InitializeBase(vtkPolyData* base, int numberOfInputs);
  /// The most inputs a MIMesh may have (each has a position array per vertex): 65,536.
  static int GetMaximumNumberOfInputs() { return 65536; }
  /**
   * The 4-to-1 split of leaf `face`: makes the midpoints its edges do not have yet (with
   * NaN positions) and its four children. Returns the first child's id (the others follow),
   * or -1 when `face` does not exist or is not a leaf.
   */
  vtkIdType Subdivide(vtkIdType face);
  /// Makes room for this many vertices and faces in all (a builder that knows them saves the
  /// copies of growing). False, with GetLastError and the contents unchanged, for a negative
  /// count or more than this machine can allocate.
  bool Reserve(vtkIdType numberOfVertices, vtkIdType numberOfFaces);
  std::string GetLastError() const { return this->LastError; }
  ///@}

  /**
   * Barycentric weights `w` on the corners of base face `from`, expressed on the corners of
   * base face `to` of `base`: the same weight on each corner they share, 0 on the other.
   * Returns the sum of the weights carried over: 1 when the point lies on `to`.
   */
  static double MapWeights(const vtkMIMeshBaseTopology* base, vtkIdType from, const double w[3],
    vtkIdType to, double out[3]);

  ///@{
  /// Sizes.
  int GetNumberOfInputs() const;
  vtkIdType GetNumberOfVertices() const;
  /// Faces of every level (every node of the quad-trees).
  vtkIdType GetNumberOfFaces() const;
  vtkIdType GetNumberOfBaseVertices() const;
  vtkIdType GetNumberOfBaseFaces() const;
  /// The level of the deepest leaf; -1 when empty.
  int GetMaxLevel() const;
  /// The deepest level L at which every quad-tree is complete (every leaf at level >= L), so
  /// that GetLevelFaces(L) is a conforming mesh; -1 when empty.
  int GetCompleteLevel() const;
  /// The base mesh's combinatorics (edge numbering, faces); null when empty.
  vtkMIMeshBaseTopology* GetBaseTopology() const;
  ///@}

  ///@{
  /// Faces. An id that does not exist is an error (vtkErrorMacro), never a read out of bounds:
  /// the answer is then -1 (vertex ids, levels, counts), false or NaN.
  void GetFaceVertices(vtkIdType face, vtkIdType vertices[3]) const;
  int GetFaceLevel(vtkIdType face) const;
  /// -1 for a base face.
  vtkIdType GetFaceParent(vtkIdType face) const;
  vtkIdType GetFaceBaseFace(vtkIdType face) const;
  /// 0 for a leaf, 4 after a 4-to-1 split.
  int GetFaceNumberOfChildren(vtkIdType face) const;
  /// Child i (see the class doc for their order), or -1.
  vtkIdType GetFaceChild(vtkIdType face, int i) const;
  /**
   * The faces of level `level`: every face at that level, and every leaf above it, quad-tree
   * by quad-tree in base-face order (depth first), so each patch's faces are consecutive.
   */
  void GetLevelFaces(int level, vtkIdList* faces) const;
  VTK_WRAPEXCLUDE std::vector<vtkIdType> GetLevelFaces(int level) const;
  ///@}

  ///@{
  /**
   * Red-green closure (paper Fig. 6, Labsik et al. 2000). In the tree cut at `level` (the
   * faces of GetLevelFaces(level)), a T-vertex of a face is the midpoint of one of its edges
   * made by the finer neighbour across it. A hierarchy is *restricted* when, in every such
   * cut, each face has at most one T-vertex and no neighbour two levels finer (no midpoint on
   * the halves of its edges); then bisecting each face with one T-vertex (from the T-vertex to
   * the opposite corner: two triangles oriented like the face) makes the cut conforming:
   * every edge in exactly two triangles, no T-vertex. The bisections are the temporary
   * "red" faces of the closure: they are not stored, and a bisected face that is refined later
   * is split 4-to-1 like any leaf, so bisections never nest. The cut of a restricted
   * hierarchy at any level is restricted (a face's T-vertices in the cut are those of the
   * full tree when the face is above the cut, and none on it).
   *
   * GetFaceTVertices: the T-vertices of `face` in the cut at `level`: midpoints[i] the
   * midpoint on edge i (corner i to corner i + 1), or -1; returns how many. `gap` (if not
   * null) is set when a neighbour is two or more levels finer.
   */
  int GetFaceTVertices(
    vtkIdType face, int level, vtkIdType midpoints[3], bool* gap = nullptr) const;
  /**
   * Splits leaves 4-to-1 until the hierarchy is restricted (above): every leaf with two or
   * more T-vertices, or with a neighbour two levels finer, is split, and its neighbours
   * looked at again. New vertices have NaN positions (the fit places them). Returns the
   * faces split, in order.
   */
  VTK_WRAPEXCLUDE std::vector<vtkIdType> Restrict();
  /// Whether leaf `face` must be split for the hierarchy to be restricted (the rule Restrict
  /// applies): two or more T-vertices, or a neighbour two levels finer.
  bool NeedsClosureSplit(vtkIdType face) const;
  /**
   * The conforming triangles of the tree cut at `level` (use GetMaxLevel() for the leaves):
   * each face of GetLevelFaces(level), or its two halves where it has one T-vertex, as vertex
   * triples; `faceOf` gets the hierarchy face each triangle is or halves. Returns the number of
   * bisected faces (the closure). Expects a restricted hierarchy (a uniform one is).
   */
  VTK_WRAPEXCLUDE vtkIdType GetConformingFaces(int level,
    std::vector<std::array<vtkIdType, 3>>& triangles, std::vector<vtkIdType>& faceOf) const;
  ///@}

  ///@{
  /// Vertices. An id (or input) that does not exist is an error, as for faces: -1, false or
  /// NaN answers, and nothing set.
  int GetVertexLevel(vtkIdType vertex) const;
  /// The ends of the edge the vertex is the midpoint of; -1, -1 for a base vertex.
  void GetVertexParents(vtkIdType vertex, vtkIdType parents[2]) const;
  /// The base face the vertex's parameter is kept in (see the class doc).
  vtkIdType GetVertexBaseFace(vtkIdType vertex) const;
  /// (u, v) on GetVertexBaseFace(vertex).
  void GetVertexParameter(vtkIdType vertex, double uv[2]) const;
  /// (u, v) on base face `face`; false when the vertex does not lie on that face.
  bool GetVertexParameterInFace(vtkIdType vertex, vtkIdType face, double uv[2]) const;
  /**
   * (u, v) of the vertex on input k, on GetVertexInputFace(k, vertex): what
   * SetVertexInputParameter stored, else the shared GetVertexParameter (also for vertices
   * made after the per-input parameters were stored).
   */
  void GetVertexInputParameter(int k, vtkIdType vertex, double uv[2]) const;
  /// The base face GetVertexInputParameter's (u, v) is on: the vertex's own base face unless
  /// the correspondence stage moved it across a patch boundary on input k (field array
  /// vtkMIMeshArrayNames::InputParameterFace(k)); -1 for a bad k or vertex.
  vtkIdType GetVertexInputFace(int k, vtkIdType vertex) const;
  /// Stores the vertex's parameter on input k (the arrays are made on first use, holding the
  /// shared parameters). The caller keeps it on the vertex's base element (GetVertexBaseKind).
  void SetVertexInputParameter(int k, vtkIdType vertex, const double uv[2]);
  /// Whether some input has parameters of its own (SetVertexInputParameter, or a file).
  bool HasInputParameters() const;
  /// ON_BASE_VERTEX, ON_BASE_EDGE or IN_BASE_FACE.
  int GetVertexBaseKind(vtkIdType vertex) const;
  /// The base vertex, base edge or base face of GetVertexBaseKind.
  vtkIdType GetVertexBaseElement(vtkIdType vertex) const;
  /// The midpoint of edge (a, b) if some face has split it, else -1.
  vtkIdType FindMidpoint(vtkIdType a, vtkIdType b) const;
  /// Positions on input k: one 3-component tuple per vertex.
  vtkDoubleArray* GetPositions(int k) const;
  void GetPosition(int k, vtkIdType vertex, double p[3]) const;
  void SetPosition(int k, vtkIdType vertex, const double p[3]);
  ///@}

protected:
  vtkMIMeshHierarchy();
  ~vtkMIMeshHierarchy() override;

  struct Storage;
  std::shared_ptr<Storage> Data;
  std::string LastError;

private:
  // Whether the id exists; if not, an error naming `method` (the accessors' bounds checks).
  bool IsFace(vtkIdType face, const char* method) const;
  bool IsVertex(vtkIdType vertex, const char* method) const;
  bool IsInputVertex(int k, vtkIdType vertex, const char* method) const;

  vtkMIMeshHierarchy(const vtkMIMeshHierarchy&) = delete;
  void operator=(const vtkMIMeshHierarchy&) = delete;
};

#endif
