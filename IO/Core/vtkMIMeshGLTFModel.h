/**
 * The glTF 2.0 side of vtkMIMeshGLTFWriter (private to MIMesh::IOCore): a mesh with morph
 * targets as plain arrays, and its serialization through tinygltf (Debian's libtinygltf), so
 * that no VTK type reaches the file format and no tinygltf type reaches a public header.
 *
 * The document it makes: one buffer; one scene with one node holding one mesh of one
 * triangle primitive (POSITION, NORMAL and TEXCOORD_0 when given, unsigned short or int
 * indices, one grey PBR material); with a normal map, TANGENT on the primitive and the
 * material's normalTexture: a texture (clamped, linear, mipmapped sampler) of one PNG image
 * stored in a view of the buffer (in the .glb's, or the .gltf's .bin: no image file of its own);
 * one morph target per Target with POSITION and, when the
 * base has normals, NORMAL deltas, each a sparse accessor (indices and values of the rows
 * that are not zero) when that is smaller than the dense one; min and max on every POSITION
 * accessor (the sparse ones' over the values they produce, zeros included); mesh.weights the
 * default weights and mesh.extras.targetNames the targets' names (the convention three.js and
 * Blender read); and at most one animation whose sampler plays Times -> Weights (LINEAR) on
 * the node's "weights".
 *
 * @sa vtkMIMeshGLTFWriter
 */
#ifndef vtkMIMeshGLTFModel_h
#define vtkMIMeshGLTFModel_h

#include <cstdint>
#include <string>
#include <vector>

namespace vtkMIMeshGLTFModel
{
/// One morph target: its name and its deltas from the base (3 floats a vertex each; the
/// normals' may be empty when the base has no normals).
struct Target
{
  std::string Name;
  std::vector<float> PositionDeltas;
  std::vector<float> NormalDeltas;
};

/// An animation of the morph weights: Weights holds Times.size() rows of one weight per
/// target, linearly interpolated between the times (seconds, increasing).
struct WeightAnimation
{
  std::string Name;
  std::vector<float> Times;
  std::vector<float> Weights;
};

/// The mesh to write.
struct MorphMesh
{
  std::string Name;
  std::string Generator;
  std::vector<float> Positions;         // 3 a vertex
  std::vector<float> Normals;           // 3 a vertex (unit), or empty
  std::vector<float> TexCoords;         // 2 a vertex (glTF's: v down), or empty
  std::vector<float> Tangents;          // 4 a vertex (unit xyz, w = +-1), or empty
  std::string NormalTexturePNG;         // a tangent-space normal map's PNG bytes, or empty
  std::vector<std::uint32_t> Triangles; // 3 a face
  std::vector<Target> Targets;
  std::vector<double> DefaultWeights; // one per target
  std::vector<WeightAnimation> Animations;
  /// Use a sparse accessor for a target's deltas where that is smaller.
  bool Sparse = true;
};

/// What Serialize made.
struct Files
{
  std::string Main;        // the .glb, or the .gltf's JSON text
  std::string Buffer;      // the .bin (for .gltf; empty for .glb)
  int SparseAccessors = 0; // how many of the targets' accessors are sparse
};

/// Serializes `mesh` as a .glb (binary) or as a .gltf whose buffer is the file `bufferUri`
/// (relative to the .gltf). False, with `error`, only when tinygltf fails.
bool Serialize(const MorphMesh& mesh, bool binary, const std::string& bufferUri, Files& files,
  std::string& error);
}

#endif
