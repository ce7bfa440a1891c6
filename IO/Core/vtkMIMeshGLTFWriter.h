/**
 * @class   vtkMIMeshGLTFWriter
 * @brief   writes one level of a MIMesh as a glTF 2.0 mesh with K-1 morph targets (.glb, or
 *          .gltf + .bin), for Blender shape keys, three.js, Godot and game engines
 *
 * Input: a MIMesh (vtkMIMeshHierarchy: vtkMIMeshFit's or vtkMIMeshHierarchyReader's output).
 * The writer extracts Level (or the Leaves, the adaptive mesh of a local fit) with
 * vtkMIMeshExtractLevel and writes, through tinygltf (vtkMIMeshGLTFModel):
 *
 * 1. the base: the positions on the first of Targets (default all the inputs, in order) as
 *    POSITION, with the vertex normals of that input's surface as NORMAL (vtkMIMeshBlend's:
 *    area-weighted, welded across the atlas seams) unless Normals is off;
 * 2. one morph target for each further target k, with POSITION deltas p^k - p^base and NORMAL
 *    deltas n^k - n^base, each a sparse accessor where that is smaller. With weights w (one a
 *    morph target) a glTF viewer shows p^base + sum_k w_k (p^k - p^base): eq. (6) with
 *    t_base = 1 - sum w and t_k = w_k, exactly the blend vtkMIMeshBlend computes (to float
 *    rounding; the normals are the deltas' sum, normalized by the viewer, not the blended
 *    surface's normals);
 * 3. min and max on every POSITION accessor, the DefaultWeights as mesh.weights, and the
 *    targets' names in mesh.extras.targetNames: the stems of the input files the MIMesh
 *    records (field data InputFiles: "cow", "bull", ...); the mesh and its node are named
 *    after the base;
 * 4. with TextureCoordinates, the atlas coordinates of the normal maps as TEXCOORD_0
 *    (vtkMIMeshExtractLevel's AtlasCoordinates for AtlasSize, v flipped to glTF's top-left
 *    origin; the vertices on base edges are copied per face as the extract does);
 * 4b. with a normal map (SetNormalMap: a tangent-space vtkMIMeshNormalMapBake of the base
 *    target at Level, and its GetTangentLevel()), the map as the material's normalTexture: one
 *    PNG image (8-bit RGB, Size x Size, top row first) stored in the buffer (in the .glb, or in
 *    the .gltf's .bin: no image file of its own), a texture with a clamped, linearly filtered
 *    sampler, TEXCOORD_0 the atlas coordinates the bake used (the tangent level's, which must
 *    be those of the level written: the same vertices, seams copied per face, and the same
 *    coordinates to 1e-6, else a refusal) and TANGENT (VEC4 float) on the base: the tangent
 *    level's tangents (vtkPolyDataTangents'), normalized, w = +1 (the bake's bitangent is
 *    N x T, glTF's convention; `mimesh export --normal-map SIZE` bakes and sets both). The morph
 * targets keep POSITION and NORMAL deltas only: the in-betweens are shaded with the base target's
 * map in the base's tangent frames, morphed (glTF has no per-target maps);
 * 5. with AnimationKeys a -> b -> c ... (targets among Targets) and AnimationSeconds S, an
 *    animation of the node's weights: a keyframe at each key, S / (keys - 1) seconds apart,
 *    linear in between, which is the straight path of eq. (6) on every leg. A leg with a path
 *    set (SetAnimationPaths, vtkMIMeshPathSet, paper section 4.2) is sampled instead:
 *    AnimationSamples - 1 in-betweens of vtkMIMeshInterpolate become extra morph targets
 *    (named "a->b 0.25", ...), each keyed to weight 1 at its time, so that the viewer plays
 *    the curved path as a polyline through them.
 *
 * Alignment maps the inputs into the base target's frame first (vtkMIMeshExtractLevel's).
 * The extension of FileName picks the form: .glb (one binary file) or .gltf (JSON) with its
 * buffer in STEM.bin beside it. Every file is written under a temporary name and renamed into
 * place (vtkMIMeshAtomicFile), the .bin before the .gltf.
 *
 * Refusals (one error naming the file and the defect, kept for GetLastError(); no file
 * written): no file name; an extension other than .glb or .gltf; a folder that does not
 * exist; no MIMesh; a level that was not built; a target, or an animation key, that is not an
 * input of the MIMesh (or, for a key, not among Targets); a target named twice; DefaultWeights
 * not one a morph target or not finite; fewer than 2 keys or a key twice in a row; seconds
 * not > 0; a path set for another leg or another base mesh; a normal map that is not a square
 * 8-bit RGB image of at least 64 texels, or whose tangent level has no tangents or texture
 * coordinates, or is not the level written (with Leaves too).
 *
 * @sa vtkMIMeshExtractLevel vtkMIMeshBlend vtkMIMeshInterpolate vtkMIMeshPathSet
 * vtkMIMeshPolyDataWriter vtkMIMeshAtomicFile vtkGLTFReader
 */
#ifndef vtkMIMeshGLTFWriter_h
#define vtkMIMeshGLTFWriter_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkMIMeshFileWriter.h"
#include "vtkSmartPointer.h"  // for the path sets
#include "vtkWrappingHints.h" // for VTK_SIZEHINT

#include <string>  // for std::string
#include <utility> // for std::pair
#include <vector>  // for std::vector

class vtkDataArray;
class vtkImageData;
class vtkMIMeshHierarchy;
class vtkMIMeshPathSet;
class vtkPolyData;
namespace vtkMIMeshGLTFModel
{
struct MorphMesh; // the private model (vtkMIMeshGLTFModel.h)
}

class MIMESHIOCORE_EXPORT vtkMIMeshGLTFWriter : public vtkMIMeshFileWriter
{
public:
  /// No file name; Level 0, all the inputs as targets, Alignment none, Normals on, no texture
  /// coordinates (AtlasSize 512), default weights 0, sparse accessors where smaller, no
  /// animation (AnimationSeconds 2, AnimationSamples 8).
  static vtkMIMeshGLTFWriter* New();
  vtkTypeMacro(vtkMIMeshGLTFWriter, vtkMIMeshFileWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The level L to write (0 = the base mesh), as vtkMIMeshExtractLevel's. Default 0.
  vtkSetClampMacro(Level, int, 0, VTK_INT_MAX);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /// Write the leaves (the adaptive mesh of a local fit) whatever Level is. Default off.
  vtkSetMacro(Leaves, vtkTypeBool);
  vtkGetMacro(Leaves, vtkTypeBool);
  vtkBooleanMacro(Leaves, vtkTypeBool);
  ///@}

  ///@{
  /// The inputs (0-based) to write, the first as the base, the others as morph targets in
  /// this order. Default none: every input, 0 first.
  void SetTargets(int n, const int* targets) VTK_SIZEHINT(targets, n);
  int GetNumberOfTargets() const { return static_cast<int>(this->Targets.size()); }
  int GetTarget(int i) const { return this->Targets[i]; }
  ///@}

  ///@{
  /// vtkMIMeshExtractLevel's Alignment (ALIGN_NONE, ALIGN_RIGID, ALIGN_SIMILARITY): how the
  /// inputs are mapped into the base's frame. Default 0 (none).
  vtkSetClampMacro(Alignment, int, 0, 2);
  vtkGetMacro(Alignment, int);
  ///@}

  ///@{
  /// Write NORMAL on the base and NORMAL deltas on the targets. Default on.
  vtkSetMacro(Normals, vtkTypeBool);
  vtkGetMacro(Normals, vtkTypeBool);
  vtkBooleanMacro(Normals, vtkTypeBool);
  ///@}

  ///@{
  /// Write the atlas coordinates as TEXCOORD_0, for an atlas of AtlasSize texels (the maps'
  /// size, vtkMIMeshNormalMapBake's Size). Defaults off, 512.
  vtkSetMacro(TextureCoordinates, vtkTypeBool);
  vtkGetMacro(TextureCoordinates, vtkTypeBool);
  vtkBooleanMacro(TextureCoordinates, vtkTypeBool);
  vtkSetMacro(AtlasSize, int);
  vtkGetMacro(AtlasSize, int);
  ///@}

  ///@{
  /// The tangent-space normal map to write as normalTexture (vtkMIMeshNormalMapBake's output
  /// with Space TANGENT, Level this Level and Input the base target) and the level it was baked
  /// against (its GetTangentLevel(): Normals, Tangents, TCoords). The atlas coordinates are
  /// then written as TEXCOORD_0 whatever TextureCoordinates is. Default none (null, null).
  void SetNormalMap(vtkImageData* map, vtkPolyData* tangentLevel);
  vtkImageData* GetNormalMap() const;
  ///@}

  ///@{
  /// The morph weights a viewer starts with (mesh.weights), one per morph target (numbers,
  /// no unit). Default none: all 0 (the base shape).
  void SetDefaultWeights(int n, const double* weights) VTK_SIZEHINT(weights, n);
  ///@}

  ///@{
  /// Store a target's deltas as a sparse accessor where that is smaller. Default on.
  vtkSetMacro(SparseAccessors, vtkTypeBool);
  vtkGetMacro(SparseAccessors, vtkTypeBool);
  vtkBooleanMacro(SparseAccessors, vtkTypeBool);
  ///@}

  ///@{
  /// The animation's key sequence (inputs among Targets, at least 2), its length in seconds
  /// (> 0), and the samples a leg with a path set is cut into (>= 2). Defaults: no animation,
  /// 2 s, 8 samples.
  void SetAnimationKeys(int n, const int* keys) VTK_SIZEHINT(keys, n);
  int GetNumberOfAnimationKeys() const { return static_cast<int>(this->AnimationKeys.size()); }
  vtkSetMacro(AnimationSeconds, double);
  vtkGetMacro(AnimationSeconds, double);
  vtkSetClampMacro(AnimationSamples, int, 2, 1000);
  vtkGetMacro(AnimationSamples, int);
  ///@}

  ///@{
  /// The path set of animation leg i (key i -> key i + 1); null: the straight path. Default
  /// none.
  void SetAnimationPaths(int leg, vtkMIMeshPathSet* paths);
  ///@}

  ///@{
  /// What the last successful write wrote: vertices, triangles, morph targets (with the path
  /// samples), sparse accessors, and bytes (the .glb, or the .gltf and its .bin).
  vtkIdType GetNumberOfVertices() const { return this->WrittenVertices; }
  vtkIdType GetNumberOfFaces() const { return this->WrittenFaces; }
  int GetNumberOfMorphTargets() const { return this->WrittenTargets; }
  int GetNumberOfSparseAccessors() const { return this->WrittenSparse; }
  vtkTypeInt64 GetNumberOfBytesWritten() const { return this->WrittenBytes; }
  ///@}

protected:
  vtkMIMeshGLTFWriter();
  ~vtkMIMeshGLTFWriter() override;

  void WriteData() override;

  /// A key of the animation: its time (seconds) and the morph target at weight 1 then (the
  /// others at 0; -1: the base, every weight 0).
  struct Keyframe
  {
    double Time;
    int MorphTarget;
  };
  /// The sampled in-betweens of the legs with edited paths: names and points.
  using Samples = std::vector<std::pair<std::string, vtkSmartPointer<vtkDataArray>>>;

  /// For WriteData: the checks of the class doc against `h` ("" or the refusal), the inputs
  /// to write (base first) and each input's morph target (-1 the base, -2 none).
  std::string CheckRequest(
    vtkMIMeshHierarchy* h, std::vector<int>& targets, std::vector<int>& morphIndex) const;
  /// For WriteData: the animation's keyframes over `level` (numbering the samples' morph
  /// targets from `morphTargets` on), or the refusal of vtkMIMeshInterpolate.
  /// For WriteData: the normal map's checks against `level` ("" or the refusal), then its
  /// PNG bytes, TEXCOORD_0 and TANGENT into `mesh` (the model's MorphMesh).
  std::string AddNormalMap(vtkPolyData* level, vtkMIMeshGLTFModel::MorphMesh& mesh) const;
  std::string SampleAnimation(vtkMIMeshHierarchy* h, vtkPolyData* level,
    const std::vector<int>& morphIndex, int morphTargets, std::vector<Keyframe>& keyframes,
    Samples& samples) const;

  int Level = 0;
  vtkTypeBool Leaves = 0;
  std::vector<int> Targets;
  int Alignment = 0;
  vtkTypeBool Normals = 1;
  vtkTypeBool TextureCoordinates = 0;
  int AtlasSize = 512;
  std::vector<double> DefaultWeights;
  vtkTypeBool SparseAccessors = 1;
  std::vector<int> AnimationKeys;
  double AnimationSeconds = 2.0;
  int AnimationSamples = 8;
  std::vector<vtkSmartPointer<vtkMIMeshPathSet>> AnimationPaths;
  vtkSmartPointer<vtkImageData> NormalMap;
  vtkSmartPointer<vtkPolyData> TangentLevel;

  vtkIdType WrittenVertices = 0;
  vtkIdType WrittenFaces = 0;
  int WrittenTargets = 0;
  int WrittenSparse = 0;
  vtkTypeInt64 WrittenBytes = 0;

private:
  vtkMIMeshGLTFWriter(const vtkMIMeshGLTFWriter&) = delete;
  void operator=(const vtkMIMeshGLTFWriter&) = delete;
};

#endif
