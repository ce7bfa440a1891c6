#include "vtkMIMeshGLTFModel.h"

#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <limits>
#include <sstream>

namespace vtkMIMeshGLTFModel
{
namespace
{
constexpr int ArrayBuffer = TINYGLTF_TARGET_ARRAY_BUFFER;
constexpr int ElementArrayBuffer = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;

// Builds the one buffer and its views, 4-byte aligned as glTF requires of every accessor.
class BufferBuilder
{
public:
  explicit BufferBuilder(tinygltf::Model& model)
    : Model(model)
  {
    this->Model.buffers.emplace_back();
  }

  // A view of `bytes` bytes at `data`; `target` 0 for none (sparse parts, animation data).
  int AddView(const void* data, size_t bytes, int target)
  {
    std::vector<unsigned char>& buffer = this->Model.buffers[0].data;
    buffer.resize((buffer.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), begin, begin + bytes);
    this->Model.bufferViews.push_back(view);
    return static_cast<int>(this->Model.bufferViews.size() - 1);
  }

  // A dense float accessor of `components` (1 to 4) a tuple; min and max when asked.
  int AddFloats(const std::vector<float>& values, int components, int target, bool bounds)
  {
    tinygltf::Accessor accessor = FloatAccessor(values.size() / components, components);
    accessor.bufferView = this->AddView(values.data(), values.size() * sizeof(float), target);
    if (bounds)
    {
      Bounds(values, components, accessor);
    }
    return this->Push(accessor);
  }

  // Vertex deltas (3 floats a vertex): sparse (the rows that are not zero) when `sparse` and
  // that is smaller, else dense; min and max when asked, over the values the accessor gives.
  int AddDeltas(const std::vector<float>& deltas, bool sparse, bool bounds, int& sparseCount)
  {
    const size_t n = deltas.size() / 3;
    std::vector<std::uint32_t> rows;
    for (size_t i = 0; i < n; ++i)
    {
      if (deltas[3 * i] != 0.0f || deltas[3 * i + 1] != 0.0f || deltas[3 * i + 2] != 0.0f)
      {
        rows.push_back(static_cast<std::uint32_t>(i));
      }
    }
    if (rows.empty() && n > 0)
    {
      // All zero: one sparse row of zeros, rather than an accessor with neither view nor
      // sparse part, which the glTF spec allows but VTK 9.1's reader cannot read.
      rows.push_back(0);
    }
    const bool shortIndices = n <= std::numeric_limits<std::uint16_t>::max();
    const size_t indexBytes = shortIndices ? 2 : 4;
    if (!sparse || rows.size() * (indexBytes + 12) >= n * 12)
    {
      return this->AddFloats(deltas, 3, ArrayBuffer, bounds);
    }
    tinygltf::Accessor accessor = FloatAccessor(n, 3);
    std::vector<float> values;
    values.reserve(3 * rows.size());
    for (std::uint32_t i : rows)
    {
      values.insert(values.end(), &deltas[3 * i], &deltas[3 * i] + 3);
    }
    accessor.sparse.isSparse = true;
    accessor.sparse.count = static_cast<int>(rows.size());
    accessor.sparse.indices.byteOffset = 0;
    accessor.sparse.values.byteOffset = 0;
    if (shortIndices)
    {
      std::vector<std::uint16_t> narrow(rows.begin(), rows.end());
      accessor.sparse.indices.bufferView = this->AddView(narrow.data(), 2 * narrow.size(), 0);
      accessor.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    }
    else
    {
      accessor.sparse.indices.bufferView = this->AddView(rows.data(), 4 * rows.size(), 0);
      accessor.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    }
    accessor.sparse.values.bufferView =
      this->AddView(values.data(), values.size() * sizeof(float), 0);
    if (bounds)
    {
      if (rows.size() < n)
      {
        values.insert(values.end(), { 0.0f, 0.0f, 0.0f }); // the rows left at zero
      }
      Bounds(values, 3, accessor);
    }
    ++sparseCount;
    return this->Push(accessor);
  }

  // The triangles' indices: unsigned short when every index fits below 65535 (which is
  // primitive restart), else unsigned int.
  int AddIndices(const std::vector<std::uint32_t>& triangles, size_t vertices)
  {
    tinygltf::Accessor accessor;
    accessor.type = TINYGLTF_TYPE_SCALAR;
    accessor.count = triangles.size();
    if (vertices < std::numeric_limits<std::uint16_t>::max())
    {
      std::vector<std::uint16_t> narrow(triangles.begin(), triangles.end());
      accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
      accessor.bufferView = this->AddView(narrow.data(), 2 * narrow.size(), ElementArrayBuffer);
    }
    else
    {
      accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
      accessor.bufferView =
        this->AddView(triangles.data(), 4 * triangles.size(), ElementArrayBuffer);
    }
    return this->Push(accessor);
  }

private:
  static tinygltf::Accessor FloatAccessor(size_t count, int components)
  {
    tinygltf::Accessor accessor;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = count;
    const int types[4] = { TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_VEC3,
      TINYGLTF_TYPE_VEC4 };
    accessor.type = types[components - 1];
    return accessor;
  }

  static void Bounds(const std::vector<float>& values, int components, tinygltf::Accessor& a)
  {
    a.minValues.assign(components, std::numeric_limits<double>::infinity());
    a.maxValues.assign(components, -std::numeric_limits<double>::infinity());
    for (size_t i = 0; i < values.size(); ++i)
    {
      const size_t c = i % components;
      a.minValues[c] = std::min(a.minValues[c], static_cast<double>(values[i]));
      a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(values[i]));
    }
  }

  int Push(const tinygltf::Accessor& accessor)
  {
    this->Model.accessors.push_back(accessor);
    return static_cast<int>(this->Model.accessors.size() - 1);
  }

  tinygltf::Model& Model;
};

tinygltf::Value TargetNames(const std::vector<Target>& targets)
{
  tinygltf::Value::Array names;
  for (const Target& target : targets)
  {
    names.emplace_back(target.Name);
  }
  tinygltf::Value::Object extras;
  extras["targetNames"] = tinygltf::Value(names);
  return tinygltf::Value(extras);
}

// The normal map: its PNG in a view of the buffer, an image, a sampler and a texture; the
// texture's index.
int AddNormalTexture(const std::string& png, BufferBuilder& buffer, tinygltf::Model& model)
{
  tinygltf::Image image;
  image.name = "normal map";
  image.mimeType = "image/png";
  image.bufferView = buffer.AddView(png.data(), png.size(), 0);
  model.images.push_back(image);
  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
  sampler.wrapS = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  model.samplers.push_back(sampler);
  tinygltf::Texture texture;
  texture.sampler = 0;
  texture.source = 0;
  model.textures.push_back(texture);
  return 0;
}

void AddAnimation(const WeightAnimation& animation, BufferBuilder& buffer, tinygltf::Model& model)
{
  tinygltf::AnimationSampler sampler;
  sampler.input = buffer.AddFloats(animation.Times, 1, 0, true); // bounds: the validator's rule
  sampler.output = buffer.AddFloats(animation.Weights, 1, 0, false);
  sampler.interpolation = "LINEAR";
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 0;
  channel.target_path = "weights";
  tinygltf::Animation out;
  out.name = animation.Name;
  out.samplers.push_back(sampler);
  out.channels.push_back(channel);
  model.animations.push_back(out);
}

tinygltf::Model MakeModel(const MorphMesh& mesh, int& sparseCount)
{
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = mesh.Generator;
  BufferBuilder buffer(model);
  const size_t vertices = mesh.Positions.size() / 3;

  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = buffer.AddFloats(mesh.Positions, 3, ArrayBuffer, true);
  if (!mesh.Normals.empty())
  {
    primitive.attributes["NORMAL"] = buffer.AddFloats(mesh.Normals, 3, ArrayBuffer, false);
  }
  if (!mesh.TexCoords.empty())
  {
    primitive.attributes["TEXCOORD_0"] = buffer.AddFloats(mesh.TexCoords, 2, ArrayBuffer, false);
  }
  if (!mesh.Tangents.empty())
  {
    primitive.attributes["TANGENT"] = buffer.AddFloats(mesh.Tangents, 4, ArrayBuffer, false);
  }
  primitive.indices = buffer.AddIndices(mesh.Triangles, vertices);
  sparseCount = 0;
  for (const Target& target : mesh.Targets)
  {
    std::map<std::string, int> attributes;
    attributes["POSITION"] =
      buffer.AddDeltas(target.PositionDeltas, mesh.Sparse, true, sparseCount);
    if (!mesh.Normals.empty() && !target.NormalDeltas.empty())
    {
      attributes["NORMAL"] = buffer.AddDeltas(target.NormalDeltas, mesh.Sparse, false, sparseCount);
    }
    primitive.targets.push_back(attributes);
  }
  tinygltf::Material material;
  material.name = "mimesh";
  material.pbrMetallicRoughness.baseColorFactor = { 0.8, 0.8, 0.8, 1.0 };
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.7;
  if (!mesh.NormalTexturePNG.empty())
  {
    material.normalTexture.index = AddNormalTexture(mesh.NormalTexturePNG, buffer, model);
  }
  model.materials.push_back(material);
  primitive.material = 0;

  tinygltf::Mesh out;
  out.name = mesh.Name;
  out.primitives.push_back(primitive);
  if (!mesh.Targets.empty())
  {
    out.weights = mesh.DefaultWeights;
    out.extras = TargetNames(mesh.Targets);
  }
  model.meshes.push_back(out);
  tinygltf::Node node;
  node.name = mesh.Name;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  for (const WeightAnimation& animation : mesh.Animations)
  {
    AddAnimation(animation, buffer, model);
  }
  return model;
}
}

bool Serialize(const MorphMesh& mesh, bool binary, const std::string& bufferUri, Files& files,
  std::string& error)
{
  tinygltf::Model model = MakeModel(mesh, files.SparseAccessors);
  tinygltf::TinyGLTF gltf;
  std::ostringstream out;
  if (binary)
  {
    if (!gltf.WriteGltfSceneToStream(&model, out, false, true))
    {
      error = "tinygltf could not serialize the model";
      return false;
    }
    files.Main = out.str();
    files.Buffer.clear();
    return true;
  }
  // tinygltf's stream writer embeds the buffer as a data URI: the JSON is written without
  // it and the buffer entry then names the .bin file instead.
  std::vector<unsigned char> data;
  data.swap(model.buffers[0].data);
  if (!gltf.WriteGltfSceneToStream(&model, out, false, false))
  {
    error = "tinygltf could not serialize the model";
    return false;
  }
  nlohmann::json document = nlohmann::json::parse(out.str());
  document["buffers"][0] = { { "byteLength", data.size() }, { "uri", bufferUri } };
  files.Main = document.dump(1) + "\n";
  files.Buffer.assign(data.begin(), data.end());
  return true;
}
}
