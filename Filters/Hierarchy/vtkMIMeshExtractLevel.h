/**
 * @class   vtkMIMeshExtractLevel
 * @brief   one level M^L of a MIMesh as a plain vtkPolyData carrying all K positions
 *
 * Input: a vtkMIMeshHierarchy (vtkMIMeshFit's output). Output: the faces of level L
 * (vtkMIMeshHierarchy::GetLevelFaces) as triangles, oriented like the base mesh and so like
 * the inputs, on the vertices they use, renumbered 0..V_L-1 in hierarchy order (for a
 * uniform fit, the first V_L hierarchy vertices: those of levels 0..L). Every edge is in
 * exactly two faces (the quad-trees are complete to level L), so the mesh is a closed
 * manifold like M^0. Arrays (names in vtkMIMeshArrayNames):
 *
 * - points: the positions on input Target;
 * - point data Position(k), k = 0..K-1 (3 components; vtkDoubleArray, or vtkFloatArray with
 *   OutputPointsPrecision SINGLE_PRECISION): the positions on every input (mapped into the
 *   target's frame when Alignment asks for it, see below), what vtkMIMeshBlend blends
 *   (eq. (6)). Position(Target) is the points' own array;
 * - point data BaseFace and BaseCoordinates: each vertex's place on M^0 (the parameter);
 *   HierarchyVertex: its id in the hierarchy;
 * - cell data PatchId: the base face each face lies in;
 * - field data Level, PositionInput (= Target) and Alignment.
 *
 * Alignment. The inputs are used where they are: an input many times smaller than another,
 * or facing the other way, makes the blend of eq. (6) a shape dominated by one input or folded
 * through itself. Alignment ALIGN_RIGID or ALIGN_SIMILARITY maps every input's positions into
 * the target's frame first, by the rotation and translation (and uniform scale) that best
 * map all the hierarchy's vertices on input k onto the same vertices on the target, in the
 * least-squares sense (Umeyama 1991). The transforms depend on the hierarchy only, not on
 * the level, so that switching levels does not move the shape; field data Alignment holds
 * them (16 components, row-major 4 x 4, one tuple per input; the identity for the target).
 *
 * Adaptive hierarchies (vtkMIMeshFit's local fitting): a level is the tree cut at that
 * depth (every face at that level and every leaf above it), and Leaves gives the deepest cut;
 * where a face has one T-vertex, the midpoint made by its finer neighbour, it is bisected
 * into two triangles (the red-green closure, vtkMIMeshHierarchy::GetConformingFaces), so that
 * the output is conforming at every level: every edge in exactly two faces. PatchId is the
 * bisected face's. On a uniform hierarchy no face is bisected.
 *
 * Atlas coordinates (AtlasCoordinates on; paper section 4.1): texture coordinates into the
 * atlas of the normal maps (vtkMIMeshTextureAtlas with AtlasSize and AtlasPadding, as
 * vtkMIMeshNormalMapBake bakes them), the active TCoords, named AtlasCoordinates (float, 2
 * components), and field data AtlasLayout. The atlas is discontinuous across base edges, so
 * a vertex on a base edge or a base vertex is copied for every base face its triangles lie
 * in: the level's own vertices come first as without the option (each with its parameter in
 * its own face), then the copies, each with BaseFace and BaseCoordinates in the face it is
 * for, the same positions and the same HierarchyVertex. Normals stay smooth across these
 * seams because the copies keep their hierarchy vertex: vtkMIMeshBlend welds the points with
 * one HierarchyVertex when it sums the faces around a vertex, so that the copies of one vertex
 * get one normal, of all its faces. Without the option the output is exactly as before.
 *
 * Nothing is recomputed to change the level or target: the positions are the fit's.
 * A level beyond the hierarchy's deepest level, or a target that is not one of its
 * inputs, is refused with an error and an empty output.
 *
 * @sa vtkMIMeshFit (the stage before) vtkMIMeshBlend (the stage after) vtkMIMeshHierarchy
 * vtkMIMeshHierarchyReader vtkMIMeshSurfaceDistance vtkMIMeshArrayNames
 */
#ifndef vtkMIMeshExtractLevel_h
#define vtkMIMeshExtractLevel_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshExtractLevel : public vtkPolyDataAlgorithm
{
public:
  /// Level 0, Target 0, Alignment ALIGN_NONE, OutputPointsPrecision DEFAULT_PRECISION,
  /// AtlasCoordinates off (AtlasSize 512, AtlasPadding 0).
  static vtkMIMeshExtractLevel* New();
  vtkTypeMacro(vtkMIMeshExtractLevel, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The subdivision level L to extract (0 = the base mesh; at most the hierarchy's complete
  /// level, see the class doc). Default 0.
  vtkSetClampMacro(Level, int, 0, VTK_INT_MAX);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /// Extract the leaves (the adaptive mesh of the local fitting: the cut at the deepest
  /// level) whatever Level is. Default off.
  vtkSetMacro(Leaves, vtkTypeBool);
  vtkGetMacro(Leaves, vtkTypeBool);
  vtkBooleanMacro(Leaves, vtkTypeBool);
  ///@}

  /// Faces of the last output that are halves of a bisected face (the red-green closure's;
  /// twice the number of bisected faces).
  vtkIdType GetNumberOfClosureFaces() const { return 2 * this->NumberOfClosureFaces; }

  ///@{
  /// The input k (0-based, below the hierarchy's number of inputs) whose positions are the
  /// output's points. Default 0.
  vtkSetClampMacro(Target, int, 0, VTK_INT_MAX);
  vtkGetMacro(Target, int);
  ///@}

  enum AlignmentType
  {
    ALIGN_NONE = 0,      ///< every input where it is (eq. (6) on the inputs as given)
    ALIGN_RIGID = 1,     ///< rotation and translation onto the target
    ALIGN_SIMILARITY = 2 ///< rotation, translation and uniform scale onto the target
  };

  ///@{
  /// How the inputs' positions are mapped into the target's frame. Default ALIGN_NONE.
  vtkSetClampMacro(Alignment, int, ALIGN_NONE, ALIGN_SIMILARITY);
  vtkGetMacro(Alignment, int);
  void SetAlignmentToNone() { this->SetAlignment(ALIGN_NONE); }
  void SetAlignmentToRigid() { this->SetAlignment(ALIGN_RIGID); }
  void SetAlignmentToSimilarity() { this->SetAlignment(ALIGN_SIMILARITY); }
  ///@}

  ///@{
  /// The type of the points and of the Position(k) arrays: vtkAlgorithm::SINGLE_PRECISION
  /// (vtkFloatArray: half the memory, and what vtkMIMeshBlend blends fastest),
  /// DOUBLE_PRECISION (vtkDoubleArray) or DEFAULT_PRECISION, the hierarchy's (vtkDoubleArray).
  /// The positions are mapped by the Alignment in double either way, then rounded. The other
  /// arrays keep their types. Default DEFAULT_PRECISION.
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

  ///@{
  /// Give the points atlas coordinates, copying the vertices on base edges and vertices per
  /// face (see the class doc). Default off.
  vtkSetMacro(AtlasCoordinates, vtkTypeBool);
  vtkGetMacro(AtlasCoordinates, vtkTypeBool);
  vtkBooleanMacro(AtlasCoordinates, vtkTypeBool);
  ///@}

  ///@{
  /// The size (texels) and padding (texels; 0 automatic) of the atlas the coordinates are
  /// for: those of the maps they will look up (vtkMIMeshNormalMapBake's Size and Padding).
  /// A size the atlas refuses (vtkMIMeshTextureAtlas::Check) is refused at execution.
  /// Defaults 512 and 0.
  vtkSetMacro(AtlasSize, int);
  vtkGetMacro(AtlasSize, int);
  vtkSetClampMacro(AtlasPadding, int, 0, 16);
  vtkGetMacro(AtlasPadding, int);
  ///@}

  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshExtractLevel();
  ~vtkMIMeshExtractLevel() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Level;
  int Target;
  int Alignment;
  int OutputPointsPrecision;
  vtkTypeBool Leaves;
  vtkTypeBool AtlasCoordinates = 0;
  int AtlasSize = 512;
  int AtlasPadding = 0;
  vtkIdType NumberOfClosureFaces = 0;
  std::string LastError;

private:
  vtkMIMeshExtractLevel(const vtkMIMeshExtractLevel&) = delete;
  void operator=(const vtkMIMeshExtractLevel&) = delete;
};

#endif
