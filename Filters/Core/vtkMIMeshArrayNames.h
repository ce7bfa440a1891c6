/**
 * @class   vtkMIMeshArrayNames
 * @brief   the names of the arrays and field data that the MIMesh stages exchange
 *
 * Stages never include each other: a downstream filter reads the named arrays an upstream
 * one wrote. Every such name is declared here, once, and nowhere else.
 *
 * @sa vtkMIMeshBaseMeshReader vtkMIMeshPatchPartition vtkMIMeshParameterize vtkMIMeshFit
 * vtkMIMeshExtractLevel vtkMIMeshBlend vtkMIMeshSyntheticPair
 */
#ifndef vtkMIMeshArrayNames_h
#define vtkMIMeshArrayNames_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class MIMESHFILTERSCORE_EXPORT vtkMIMeshArrayNames : public vtkObject
{
public:
  static vtkMIMeshArrayNames* New();
  vtkTypeMacro(vtkMIMeshArrayNames, vtkObject);

  /// Field data (vtkStringArray, 1 value): the file a mesh was read from.
  static const char* SourceFile() { return "mimesh.SourceFile"; }

  ///@{
  /// Base interpolation mesh (paper section 3.1), as written by vtkMIMeshBaseMeshReader.
  /// Point data, vtkIdTypeArray with K components: the corresponding vertex on each input.
  static const char* CorrespondingVertex() { return "mimesh.CorrespondingVertex"; }
  /// Point data of a base mesh, vtkStringArray: an optional label per base vertex ("nose"), may
  /// be empty; a MIMesh keeps it in its field data (one value per base vertex).
  static const char* VertexName() { return "mimesh.VertexName"; }
  /// Point data of landmarks (vtkMIMeshSuggestLandmarks), vtkStringArray: how each was found,
  /// the landmark file's "how" (vtkMIMeshBaseMeshWriter::Landmarks).
  static const char* LandmarkHow() { return "mimesh.LandmarkHow"; }
  /// Field data, vtkStringArray with K values: absolute paths of the input meshes.
  static const char* InputFiles() { return "mimesh.InputFiles"; }
  /// Field data, vtkIdTypeArray with 4 components (base vertex a, base vertex b, input k,
  /// vertex id on input k): the mid-points of base edge (a, b) on input k, in order from a
  /// to b (paper section 3.2).
  static const char* EdgeMidPoints() { return "mimesh.EdgeMidPoints"; }
  /// Field data, vtkIntArray (1 value): the input whose positions are the points.
  static const char* PositionInput() { return "mimesh.PositionInput"; }
  ///@}

  ///@{
  /// Patch partition of input S^k (paper section 3.2), as vtkMIMeshPatchPartition writes it.
  /// The cut mesh keeps S^k's vertices first, with their ids; vertices made where a curve
  /// crosses an edge or face come after them.
  /// Cell data, vtkIdTypeArray: the patch of each triangle = the id of its base face.
  static const char* PatchId() { return "mimesh.PatchId"; }
  /// Point data, vtkIdTypeArray: the base vertex a point is the corner of, or -1.
  static const char* CornerId() { return "mimesh.CornerId"; }
  /// Point data, vtkIdTypeArray: the base edge (vtkMIMeshBaseTopology numbering) whose curve
  /// passes through a point that is not a corner, or -1.
  static const char* CurveId() { return "mimesh.CurveId"; }
  /// Cell data of the curves output (polylines), vtkIdTypeArray: the base edge of a curve.
  static const char* BaseEdgeId() { return "mimesh.BaseEdgeId"; }
  /// Cell data of the curves output, vtkDoubleArray: the length of a curve on S^k, in the
  /// input's units (the sum of its segments' Euclidean lengths).
  static const char* CurveLength() { return "mimesh.CurveLength"; }
  /// Field data, vtkIntArray (1 value): which input k (0-based) a partition belongs to.
  static const char* InputIndex() { return "mimesh.InputIndex"; }
  ///@}

  ///@{
  /// Parameterization (paper eq. (1)), as vtkMIMeshParameterize writes it: every point of
  /// the cut mesh is mapped to a point of the base mesh M^0, given as a base face and
  /// barycentric coordinates (u, v) on it: p = (1 - u - v) c0 + u c1 + v c2 for the face's
  /// corners (c0, c1, c2) in the base mesh's order. Points on a curve lie on the base edge
  /// (weight 0 on the third corner) and corners on the corner, so the same point is
  /// expressed exactly in every base face around it.
  /// Point data, vtkIdTypeArray: the base face.
  static const char* BaseFace() { return "mimesh.BaseFace"; }
  /// Point data, vtkDoubleArray with 2 components: (u, v) on that base face.
  static const char* BaseCoordinates() { return "mimesh.BaseCoordinates"; }
  ///@}

  ///@{
  /// A level of the MIMesh (paper section 3.3), as vtkMIMeshExtractLevel writes it, and the
  /// blend of its positions (eq. (6)), as vtkMIMeshBlend writes it. The points are one
  /// input's positions (field data PositionInput names which); BaseFace and BaseCoordinates
  /// (above) give each vertex's place on M^0, cell data PatchId each face's base face.
  /// Point data, vtkDoubleArray with 3 components, one array per input k = 0..K-1: the
  /// vertex's position on S^k, named Position(k) = "mimesh.Position0", "mimesh.Position1"...
  static const char* PositionPrefix() { return "mimesh.Position"; }
  static std::string Position(int k) { return PositionPrefix() + std::to_string(k); }
  /// Point data, vtkIdTypeArray: the vertex's id in the MIMesh hierarchy (the same id at
  /// every level it is part of).
  static const char* HierarchyVertex() { return "mimesh.HierarchyVertex"; }
  /// Field data, vtkIntArray (1 value): the subdivision level of the extracted mesh.
  static const char* Level() { return "mimesh.Level"; }
  /// Field data, vtkDoubleArray with 16 components, one tuple per input: the row-major 4 x 4
  /// transform that took input k's positions into the target's frame (vtkMIMeshExtractLevel).
  static const char* Alignment() { return "mimesh.Alignment"; }
  /// Field data, vtkDoubleArray with K values: the weights t_1..t_K of a blend (eq. (6)).
  static const char* BlendWeights() { return "mimesh.BlendWeights"; }
  /// Field data of a MIMesh hierarchy made by local fitting (vtkMIMeshFit's LocalFitting),
  /// vtkDoubleArray, 1 tuple of 5 components: the fit's Epsilon, MaximumLevel,
  /// MaximumNumberOfFaces (0: no face budget), MinimumClosureAngle and TwoSidedError (1 or 0;
  /// files written before it have the first 4). Absent for a uniform fit; kept in the file.
  static const char* LocalFit() { return "mimesh.LocalFit"; }
  ///@}

  ///@{
  /// Normal maps (paper section 4.1), as vtkMIMeshNormalMapBake writes them, and the texture
  /// coordinates into their atlas (vtkMIMeshTextureAtlas), as vtkMIMeshExtractLevel writes them.
  /// Point data of the map (vtkImageData), vtkUnsignedCharArray with 3 components, its scalars:
  /// each texel's object-space unit normal n quantized as round(255 (n + 1) / 2).
  static const char* NormalMap() { return "mimesh.NormalMap"; }
  /// Point data of the map, vtkIntArray: the base face whose triangle a texel's centre lies in
  /// (a texel the bake interpolated), or -1 (a gutter texel, filled by dilation, or unused).
  static const char* AtlasFace() { return "mimesh.AtlasFace"; }
  /// Point data of an extracted level, vtkFloatArray with 2 components, its texture
  /// coordinates: each vertex's place in the atlas, in [0, 1]^2.
  static const char* AtlasCoordinates() { return "mimesh.AtlasCoordinates"; }
  /// Field data of a map and of a level with atlas coordinates, vtkIntArray with 3 values: the
  /// atlas layout (number of base faces, size in texels, padding in texels), so that a map
  /// and the coordinates into it can be checked to agree.
  static const char* AtlasLayout() { return "mimesh.AtlasLayout"; }
  /// Field data of a tangent-space normal map (vtkMIMeshNormalMapBake, Space TANGENT),
  /// vtkIntArray with 1 value: the level whose frames the map's normals are relative to.
  static const char* TangentSpaceLevel() { return "mimesh.TangentSpaceLevel"; }
  /// Field data of a vtkMIMeshHierarchy (and so of its .mimesh file), vtkDoubleArray with 2
  /// components, one tuple per vertex, one array per input k, named InputParameter(k) =
  /// "mimesh.InputParameter0", ...: the vertex's (u, v) on input k, on the vertex's base face
  /// (vtkMIMeshHierarchy::GetVertexInputParameter), where the correspondence stage moved it
  /// away from the shared parameter.
  static const char* InputParameterPrefix() { return "mimesh.InputParameter"; }
  static std::string InputParameter(int k) { return InputParameterPrefix() + std::to_string(k); }
  /// Field data of a vtkMIMeshHierarchy, vtkIdTypeArray, one value per vertex, one array per
  /// input k, named InputParameterFace(k) = "mimesh.InputFace0", ...: the base face that
  /// InputParameter(k)'s (u, v) is on, where the correspondence stage's agreement mode moved
  /// the vertex across a patch boundary (vtkMIMeshHierarchy::GetVertexInputFace). Without it,
  /// the vertex's own base face.
  static std::string InputParameterFace(int k) { return "mimesh.InputFace" + std::to_string(k); }
  ///@}

  ///@{
  /// Synthetic ground truth, as vtkMIMeshSyntheticPair writes it on S^2 (a remeshed,
  /// deformed copy of S^1). Point data, vtkDoubleArray with 3 components: each vertex's
  /// position before the deformation, a point on S^1.
  static const char* TruePreimage() { return "mimesh.TruePreimage"; }
  ///@}

protected:
  vtkMIMeshArrayNames() = default;
  ~vtkMIMeshArrayNames() override = default;

private:
  vtkMIMeshArrayNames(const vtkMIMeshArrayNames&) = delete;
  void operator=(const vtkMIMeshArrayNames&) = delete;
};

#endif
