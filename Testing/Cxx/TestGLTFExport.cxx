// vtkMIMeshGLTFWriter: VTK's own glTF reader (vtkGLTFReader, which applies mesh.weights to the
// morph targets) gives back our blend (vtkMIMeshBlend, eq. (6)) for several weights; the
// Khronos validator finds no error and no warning in any file written here; the document's
// names, bounds, sparse accessors and animation; the tangent-space normal map as
// normalTexture (read back as the blend too, on the atlas's vertices); the refusals, word for word,
// with no file left behind.
#include "TestFitSupport.h"
#include "TestSupport.h"

#include "vtkMIMeshBlend.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshGLTFWriter.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshNormalMapBake.h"
#include "vtkMIMeshPathSet.h"
#include "vtkMIMeshPipeline.h"

#include "vtkCompositeDataIterator.h"
#include "vtkGLTFReader.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

using namespace mimesh_test;

namespace
{
// Runs Testing/Scripts/validate_gltf.js (the Khronos validator, installed by .ci/build.sh) on
// `file`; its report line. Fails when node or the validator is missing.
void ExpectValid(const std::string& file)
{
  const std::string command =
    "NODE_PATH=" MIMESH_NODE_MODULES " node " MIMESH_VALIDATE_GLTF " '" + file + "' 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char chunk[4096];
  while (size_t n = std::fread(chunk, 1, sizeof(chunk), pipe))
  {
    output.append(chunk, n);
  }
  const int status = ::pclose(pipe);
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find(": 0 errors, 0 warnings"), std::string::npos) << output;
}

std::string ReadFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The first polydata VTK's glTF reader makes of `file`, with mesh.weights applied.
vtkSmartPointer<vtkPolyData> ReadBack(const std::string& file)
{
  vtkNew<vtkGLTFReader> reader;
  reader->SetFileName(file.c_str());
  reader->ApplyDeformationsToGeometryOn();
  reader->Update();
  auto it = vtk::TakeSmartPointer(reader->GetOutput()->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    if (auto* mesh = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
    {
      return mesh;
    }
  }
  return nullptr;
}

// A writer of `h`'s `level` to `file`, the other parameters at their defaults.
vtkSmartPointer<vtkMIMeshGLTFWriter> NewWriter(
  vtkMIMeshHierarchy* h, const std::string& file, int level)
{
  auto writer = vtkSmartPointer<vtkMIMeshGLTFWriter>::New();
  writer->SetInputData(h);
  writer->SetFileName(file.c_str());
  writer->SetLevel(level);
  return writer;
}

// Writes `h`'s `level` to `file` with default weights `w` (one a morph target), with or
// without sparse accessors, reads it back and compares with the blend of weights
// (1 - sum w, w...), both in `alignment`.
void ExpectReadBackIsTheBlend(vtkMIMeshHierarchy* h, int level, const std::string& file,
  const std::vector<double>& w, int alignment = vtkMIMeshExtractLevel::ALIGN_NONE,
  bool sparse = true)
{
  auto writer = NewWriter(h, file, level);
  writer->SetSparseAccessors(sparse);
  writer->SetAlignment(alignment);
  writer->SetDefaultWeights(static_cast<int>(w.size()), w.data());
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  std::vector<double> t = { 1.0 };
  for (double x : w)
  {
    t[0] -= x;
    t.push_back(x);
  }
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputData(h);
  extract->SetLevel(level);
  extract->SetAlignment(alignment);
  vtkNew<vtkMIMeshBlend> blend;
  blend->SetInputConnection(extract->GetOutputPort());
  blend->SetWeights(static_cast<int>(t.size()), t.data());
  blend->Update();
  vtkPolyData* blended = blend->GetOutput();
  vtkSmartPointer<vtkPolyData> read = ReadBack(file);
  ASSERT_NE(read, nullptr) << file;
  ASSERT_EQ(read->GetNumberOfPoints(), blended->GetNumberOfPoints());
  EXPECT_EQ(read->GetNumberOfPolys(), blended->GetNumberOfPolys());
  EXPECT_LT(MaxPointDistance(read, blended), 1e-5 * Diagonal(blended)) << file;
  ExpectValid(file);
}

// The floats accessor `index` of a .gltf gives (its view, then its sparse rows), decoded here
// independently of the writer and of VTK's reader.
std::vector<float> AccessorFloats(const nlohmann::json& doc, const std::string& bin, int index)
{
  const nlohmann::json& a = doc["accessors"][index];
  const std::string type = a["type"];
  const size_t components = type == "VEC3" ? 3 : (type == "VEC2" ? 2 : 1);
  std::vector<float> values(a["count"].get<size_t>() * components, 0.0f);
  auto at = [&](const nlohmann::json& view, size_t offset)
  { return bin.data() + doc["bufferViews"][view.get<int>()].value("byteOffset", 0) + offset; };
  if (a.contains("bufferView"))
  {
    std::memcpy(values.data(), at(a["bufferView"], a.value("byteOffset", 0)), 4 * values.size());
  }
  if (a.contains("sparse"))
  {
    const nlohmann::json& sparse = a["sparse"];
    const char* indices =
      at(sparse["indices"]["bufferView"], sparse["indices"].value("byteOffset", 0));
    const char* rows = at(sparse["values"]["bufferView"], sparse["values"].value("byteOffset", 0));
    const bool shorts = sparse["indices"]["componentType"] == 5123;
    for (int i = 0; i < sparse["count"].get<int>(); ++i)
    {
      std::uint32_t row = 0;
      std::memcpy(&row, indices + (shorts ? 2 : 4) * i, shorts ? 2 : 4);
      std::memcpy(&values[row * components], rows + 4 * components * i, 4 * components);
    }
  }
  return values;
}

// The MIMesh a chain's extract reads (the extract updated).
vtkMIMeshHierarchy* HierarchyOf(Morph& chain)
{
  chain.Extract->Update();
  return vtkMIMeshHierarchy::SafeDownCast(chain.Extract->GetInputDataObject(0, 0));
}

nlohmann::json GltfJson(const std::string& file)
{
  return nlohmann::json::parse(ReadFile(file));
}
}

TEST(GLTFExport, ReadBackWithWeightsIsTheBlendOnTheQuadrupeds)
{
  Morph chain = MorphChain(MainQuadrupedBaseFile(), 3);
  vtkMIMeshHierarchy* h = HierarchyOf(chain);
  const std::string dir = ScratchDirectory();
  const std::vector<std::vector<double>> weights = { { 0, 0 }, { 1, 0 }, { 0, 1 }, { 0.25, 0.5 },
    { 1.0 / 3, 1.0 / 3 } };
  for (size_t i = 0; i < weights.size(); ++i)
  {
    ExpectReadBackIsTheBlend(h, 3, dir + "/q" + std::to_string(i) + ".glb", weights[i]);
  }
  // The .gltf + .bin form, and the inputs mapped onto the base (similarity) as render does.
  ExpectReadBackIsTheBlend(h, 3, dir + "/q.gltf", { 0.2, 0.3 });
  ExpectReadBackIsTheBlend(
    h, 3, dir + "/aligned.glb", { 0.5, 0.5 }, vtkMIMeshExtractLevel::ALIGN_SIMILARITY);
  EXPECT_EQ(Listing(dir), (std::vector<std::string>{ "aligned.glb", "q.bin", "q.gltf", "q0.glb",
                            "q1.glb", "q2.glb", "q3.glb", "q4.glb" }));
}

TEST(GLTFExport, TheDocumentNamesTheTargetsAndBoundsEveryPosition)
{
  Morph chain = MorphChain(MainQuadrupedBaseFile(), 2);
  const std::string dir = ScratchDirectory();
  const std::string file = dir + "/q.gltf";
  auto writer = NewWriter(HierarchyOf(chain), file, 2);
  const int targets[3] = { 2, 0, 1 }; // triceratops as the base
  writer->SetTargets(3, targets);
  writer->TextureCoordinatesOn();
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  const nlohmann::json doc = GltfJson(file);
  const nlohmann::json& mesh = doc["meshes"][0];
  EXPECT_EQ(mesh["extras"]["targetNames"], (nlohmann::json{ "cow", "bull" }));
  EXPECT_EQ(mesh["weights"], (nlohmann::json{ 0.0, 0.0 }));
  const nlohmann::json& primitive = mesh["primitives"][0];
  ASSERT_EQ(primitive["targets"].size(), 2u);
  std::vector<int> positions = { primitive["attributes"]["POSITION"].get<int>() };
  for (const auto& target : primitive["targets"])
  {
    positions.push_back(target["POSITION"]);
    EXPECT_TRUE(target.contains("NORMAL"));
  }
  for (int a : positions)
  {
    EXPECT_EQ(doc["accessors"][a]["min"].size(), 3u) << a;
    EXPECT_EQ(doc["accessors"][a]["max"].size(), 3u) << a;
  }
  EXPECT_TRUE(primitive["attributes"].contains("TEXCOORD_0"));
  EXPECT_EQ(writer->GetNumberOfMorphTargets(), 2);
  // With atlas coordinates the vertices on base edges are copied per face: more vertices than
  // the level has, the same faces (M2 of a 100-face base: 1,600).
  EXPECT_EQ(writer->GetNumberOfFaces(), 1600);
  EXPECT_EQ(writer->GetNumberOfBytesWritten(),
    static_cast<vtkTypeInt64>(ReadFile(file).size() + ReadFile(dir + "/q.bin").size()));
  ExpectValid(file);
}

TEST(GLTFExport, DeltasThatAreMostlyZeroAreSparse)
{
  // The hands: input 2 is input 0 again (all deltas zero); in a copy of the MIMesh three of
  // its vertices are then moved (three rows of deltas).
  Morph chain = MorphChain(HandTripleBaseFile(), 3);
  vtkNew<vtkMIMeshHierarchy> h;
  h->DeepCopy(HierarchyOf(chain));
  const std::string dir = ScratchDirectory();
  const std::string file = dir + "/hands.gltf";
  auto writer = NewWriter(h, file, 3);
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  EXPECT_EQ(writer->GetNumberOfSparseAccessors(), 2); // the copy's positions and normals
  nlohmann::json doc = GltfJson(file);
  auto copyPositions = [&doc]() -> const nlohmann::json&
  {
    const int a = doc["meshes"][0]["primitives"][0]["targets"][1]["POSITION"];
    return doc["accessors"][a];
  };
  EXPECT_EQ(copyPositions()["sparse"]["count"], 1); // one row of zeros (sparse.count >= 1)
  EXPECT_EQ(copyPositions()["min"], (nlohmann::json{ 0.0, 0.0, 0.0 }));
  EXPECT_EQ(copyPositions()["max"], (nlohmann::json{ 0.0, 0.0, 0.0 }));
  ExpectValid(file);

  for (vtkIdType v : { 5, 40, 77 })
  {
    double p[3];
    h->GetPosition(2, v, p);
    p[1] += 0.01 * v;
    h->SetPosition(2, v, p);
  }
  h->Modified();
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  doc = GltfJson(file);
  EXPECT_EQ(copyPositions()["sparse"]["count"], 3);
  EXPECT_FALSE(copyPositions().contains("bufferView"));
  EXPECT_EQ(copyPositions()["max"][1], static_cast<double>(static_cast<float>(0.01 * 77)));
  ExpectValid(file);

  // The same numbers as the dense form, accessor by accessor; the dense form read back by VTK
  // is the blend. (VTK 9.1's reader reads a sparse accessor without a view as an empty array:
  // DISABLED_VTKReadsSparseTargets.)
  const std::string dense = dir + "/dense.gltf";
  writer->SetFileName(dense.c_str());
  writer->SparseAccessorsOff();
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  EXPECT_EQ(writer->GetNumberOfSparseAccessors(), 0);
  ExpectValid(dense);
  const nlohmann::json denseDoc = GltfJson(dense);
  const auto& targets = doc["meshes"][0]["primitives"][0]["targets"];
  const auto& denseTargets = denseDoc["meshes"][0]["primitives"][0]["targets"];
  for (size_t i = 0; i < targets.size(); ++i)
  {
    for (const char* attribute : { "POSITION", "NORMAL" })
    {
      EXPECT_EQ(AccessorFloats(doc, ReadFile(dir + "/hands.bin"), targets[i][attribute]),
        AccessorFloats(denseDoc, ReadFile(dir + "/dense.bin"), denseTargets[i][attribute]))
        << i << " " << attribute;
    }
  }
  ExpectReadBackIsTheBlend(h, 3, dir + "/hands_far.glb", { 0.0, 1.0 }, 0, false);
  ExpectReadBackIsTheBlend(h, 3, dir + "/hands_mid.glb", { 0.3, 0.6 }, 0, false);
}

TEST(GLTFExport, DISABLED_VTKReadsSparseTargets)
{
  // The target: vtkGLTFReader applies sparse morph targets (VTK 9.1 reads a sparse accessor
  // without a buffer view as an empty array, and its morphing then reads past it).
  Morph chain = MorphChain(HandTripleBaseFile(), 3);
  vtkNew<vtkMIMeshHierarchy> h;
  h->DeepCopy(HierarchyOf(chain));
  double p[3];
  h->GetPosition(2, 5, p);
  p[1] += 0.05;
  h->SetPosition(2, 5, p);
  ExpectReadBackIsTheBlend(h, 3, ScratchDirectory() + "/sparse.glb", { 0.3, 0.6 });
}

TEST(GLTFExport, AnimationKeysTheSequenceAndSamplesEditedPaths)
{
  Morph chain = MorphChain(MainQuadrupedBaseFile(), 2);
  const std::string dir = ScratchDirectory();
  const std::string file = dir + "/keys.gltf";
  auto writer = NewWriter(HierarchyOf(chain), file, 2);
  const int keys[4] = { 0, 1, 2, 0 };
  writer->SetAnimationKeys(4, keys);
  writer->SetAnimationSeconds(3);
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  nlohmann::json doc = GltfJson(file);
  ASSERT_EQ(doc["animations"].size(), 1u);
  const nlohmann::json& sampler = doc["animations"][0]["samplers"][0];
  EXPECT_EQ(doc["accessors"][sampler["input"].get<int>()]["count"], 4);
  EXPECT_EQ(doc["accessors"][sampler["input"].get<int>()]["max"], (nlohmann::json{ 3.0 }));
  EXPECT_EQ(doc["accessors"][sampler["output"].get<int>()]["count"], 4 * 2);
  EXPECT_EQ(doc["animations"][0]["channels"][0]["target"]["path"], "weights");
  ExpectValid(file);

  // An edited path on leg 1 -> 2: 3 in-betweens become morph targets, keyed in between.
  vtkMIMeshHierarchy* h = HierarchyOf(chain);
  ASSERT_NE(h, nullptr);
  vtkNew<vtkMIMeshPathSet> paths;
  paths->SetNumberOfBaseVertices(h->GetNumberOfBaseVertices());
  paths->SetFrom(1);
  paths->SetTo(2);
  const double c1[3] = { 0, 0.05, 0 }, c2[3] = { 0, 0.05, 0 };
  paths->SetControlOffsets(0, c1, c2);
  writer->SetAnimationPaths(1, paths);
  writer->SetAnimationSamples(4);
  const std::string sampled = dir + "/sampled.glb";
  writer->SetFileName(sampled.c_str());
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  EXPECT_EQ(writer->GetNumberOfMorphTargets(), 2 + 3);
  ExpectValid(sampled);
}

TEST(GLTFExport, RefusalsNameTheDefectAndLeaveNoFile)
{
  Morph chain = MorphChain(HandTripleBaseFile(), 1);
  const std::string dir = ScratchDirectory();
  const std::string file = dir + "/out.glb";
  auto writer = NewWriter(HierarchyOf(chain), file, 3);
  ExpectWriteRefused(
    writer.GetPointer(), file + ": level 3 was not built: the MIMesh has levels 0..1", dir, {});
  writer->SetLevel(1);
  const int bad[2] = { 0, 3 };
  writer->SetTargets(2, bad);
  ExpectWriteRefused(
    writer.GetPointer(), file + ": target 3 does not exist: the MIMesh has 3 inputs", dir, {});
  const int twice[2] = { 1, 1 };
  writer->SetTargets(2, twice);
  ExpectWriteRefused(writer.GetPointer(), file + ": target 1 is named twice", dir, {});
  writer->SetTargets(0, nullptr);
  const std::string missing = dir + "/no/such/folder/out.gltf";
  writer->SetFileName(missing.c_str());
  ExpectWriteRefused(writer.GetPointer(),
    missing + ": the folder " + dir + "/no/such/folder does not exist", dir, {});
  const std::string obj = dir + "/out.obj";
  writer->SetFileName(obj.c_str());
  ExpectWriteRefused(
    writer.GetPointer(), obj + ": unknown glTF form '.obj', expected .glb or .gltf", dir, {});
  writer->SetFileName(file.c_str());
  const double w[1] = { 0.5 };
  writer->SetDefaultWeights(1, w);
  ExpectWriteRefused(
    writer.GetPointer(), file + ": 1 default weights for 2 morph targets", dir, {});
  writer->SetDefaultWeights(0, nullptr);
  const int keys[2] = { 0, 5 };
  writer->SetAnimationKeys(2, keys);
  ExpectWriteRefused(writer.GetPointer(),
    file + ": animation key 5 does not exist: the MIMesh has 3 inputs", dir, {});
  const int one[1] = { 0 };
  writer->SetAnimationKeys(1, one);
  ExpectWriteRefused(writer.GetPointer(), file + ": an animation needs at least 2 keys", dir, {});
  const int fine[2] = { 0, 1 };
  writer->SetAnimationKeys(2, fine);
  writer->SetAnimationSeconds(0);
  ExpectWriteRefused(
    writer.GetPointer(), file + ": the animation's length 0 s is not > 0", dir, {});
  writer->SetAnimationSeconds(1);
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  EXPECT_EQ(Listing(dir), (std::vector<std::string>{ "out.glb" }));
}

// The tangent-space map of target 0 at M2 as normalTexture: VTK's reader reads the file, with
// weights its geometry is the blend on the atlas's vertices (seams copied per face, as the bake's
// tangent level has them) to 1e-5 of the diagonal, with TEXCOORD_0 the bake's and unit TANGENT;
// the validator finds nothing in the .glb or the .gltf; a map baked against another level, or
// too small, is refused with no file.
TEST(GLTFExport, TheTangentSpaceNormalMapIsTheNormalTexture)
{
  const int L = 2, size = 128;
  Morph chain = MorphChain(MainQuadrupedBaseFile(), L);
  vtkMIMeshHierarchy* h = HierarchyOf(chain);
  vtkMIMeshPipeline* p = chain.Fit.Pipeline;
  vtkNew<vtkMIMeshNormalMapBake> bake;
  bake->SetMIMeshConnection(p->GetHierarchyPort());
  bake->SetParameterizationConnection(p->GetOutputPort(0));
  bake->SetInputMeshConnection(p->GetInputReader(0)->GetOutputPort());
  bake->SetInput(0);
  bake->SetSize(size);
  bake->SetSpaceToTangent();
  bake->SetLevel(L);
  bake->Update();
  ASSERT_EQ(bake->GetLastError(), "");
  vtkPolyData* tangentLevel = bake->GetTangentLevel();
  const std::string dir = ScratchDirectory();
  const std::vector<double> w = { 0.25, 0.5 };
  for (const std::string name : { "nm.glb", "nm.gltf" })
  {
    auto writer = NewWriter(h, dir + "/" + name, L);
    writer->SetNormalMap(bake->GetOutput(), tangentLevel);
    writer->SetDefaultWeights(2, w.data());
    ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
    EXPECT_EQ(writer->GetNumberOfVertices(), tangentLevel->GetNumberOfPoints());
    ExpectValid(dir + "/" + name);
  }
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputData(h);
  extract->SetLevel(L);
  extract->AtlasCoordinatesOn();
  extract->SetAtlasSize(size);
  vtkNew<vtkMIMeshBlend> blend;
  blend->SetInputConnection(extract->GetOutputPort());
  const double t[3] = { 0.25, 0.25, 0.5 };
  blend->SetWeights(3, t);
  blend->Update();
  vtkPolyData* blended = blend->GetOutput();
  vtkSmartPointer<vtkPolyData> read = ReadBack(dir + "/nm.glb");
  ASSERT_NE(read, nullptr);
  ASSERT_EQ(read->GetNumberOfPoints(), blended->GetNumberOfPoints());
  EXPECT_EQ(read->GetNumberOfPolys(), blended->GetNumberOfPolys());
  EXPECT_LT(MaxPointDistance(read, blended), 1e-5 * Diagonal(blended));

  // The .gltf's document: one image in the .bin, the normalTexture, TEXCOORD_0 the bake's
  // (v flipped), TANGENT unit with w = +-1.
  const nlohmann::json doc = GltfJson(dir + "/nm.gltf");
  const std::string bin = ReadFile(dir + "/nm.bin");
  ASSERT_EQ(doc["images"].size(), 1u);
  EXPECT_FALSE(doc["images"][0].contains("uri"));
  EXPECT_EQ(doc["materials"][0]["normalTexture"]["index"], 0);
  const nlohmann::json& attributes = doc["meshes"][0]["primitives"][0]["attributes"];
  const std::vector<float> uv = AccessorFloats(doc, bin, attributes["TEXCOORD_0"]);
  vtkDataArray* st = tangentLevel->GetPointData()->GetTCoords();
  ASSERT_EQ(uv.size(), 2u * st->GetNumberOfTuples());
  const nlohmann::json& tangents = doc["accessors"][attributes["TANGENT"].get<int>()];
  ASSERT_EQ(tangents["type"], "VEC4");
  ASSERT_EQ(tangents["count"], st->GetNumberOfTuples());
  std::vector<float> xyzw(4 * st->GetNumberOfTuples());
  std::memcpy(xyzw.data(),
    bin.data() + doc["bufferViews"][tangents["bufferView"].get<int>()].value("byteOffset", 0),
    4 * xyzw.size());
  for (vtkIdType i = 0; i < st->GetNumberOfTuples(); ++i)
  {
    EXPECT_NEAR(uv[2 * i], st->GetComponent(i, 0), 1e-6);
    EXPECT_NEAR(uv[2 * i + 1], 1.0 - st->GetComponent(i, 1), 1e-6);
    const float* q = &xyzw[4 * i];
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2], 1.0, 1e-5);
    EXPECT_EQ(std::fabs(q[3]), 1.0f);
  }

  // Another level than the bake's, and a map under 64 texels: refused, no file.
  const std::string other = dir + "/other.glb";
  auto writer = NewWriter(h, other, 1);
  writer->SetNormalMap(bake->GetOutput(), tangentLevel);
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_EQ(
    writer->GetLastError().rfind(other + ": the normal map was not baked against level 1 (", 0), 0u)
    << writer->GetLastError();
  vtkNew<vtkImageData> small;
  small->SetDimensions(32, 32, 1);
  small->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  writer->SetNormalMap(small, tangentLevel);
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_EQ(writer->GetLastError(),
    other + ": the normal map is not a square 8-bit RGB image of at least 64 texels");
  EXPECT_EQ(Listing(dir), (std::vector<std::string>{ "nm.bin", "nm.glb", "nm.gltf" }));
}
