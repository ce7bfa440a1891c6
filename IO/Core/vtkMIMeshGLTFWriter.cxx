#include "vtkMIMeshGLTFWriter.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkMIMeshBlend.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshGLTFModel.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshImageFiles.h"
#include "vtkMIMeshInterpolate.h"
#include "vtkMIMeshPathSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkMIMeshGLTFWriter);

namespace
{
namespace fs = std::filesystem;

std::string Lowercase(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string InputsText(int K)
{
  return std::to_string(K) + (K == 1 ? " input" : " inputs");
}

// The name of input k: its file's stem (field data InputFiles), else "input k".
std::string InputName(vtkMIMeshHierarchy* h, int k)
{
  auto* files = vtkStringArray::SafeDownCast(
    h->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
  if (files && k < files->GetNumberOfValues() && !files->GetValue(k).empty())
  {
    return fs::path(std::string(files->GetValue(k))).stem().string();
  }
  return "input " + std::to_string(k);
}

std::vector<float> ToFloats(vtkDataArray* array)
{
  std::vector<float> values(static_cast<size_t>(3 * array->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      values[3 * i + c] = static_cast<float>(array->GetComponent(i, c));
    }
  }
  return values;
}

// (a - b), rounded to float after the subtraction in double.
std::vector<float> Differences(vtkDataArray* a, vtkDataArray* b)
{
  std::vector<float> values(static_cast<size_t>(3 * a->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      values[3 * i + c] = static_cast<float>(a->GetComponent(i, c) - b->GetComponent(i, c));
    }
  }
  return values;
}

std::vector<float> Differences(const std::vector<float>& a, const std::vector<float>& b)
{
  std::vector<float> values(a.size());
  for (size_t i = 0; i < a.size(); ++i)
  {
    values[i] = a[i] - b[i];
  }
  return values;
}

// Unit vertex normals of `level`'s surface with `points` as its positions: vtkMIMeshBlend on a
// copy of the level whose only position array is `points` (so that the normals are welded
// across the atlas seams as the blend's are). A zero normal (a vertex whose faces cancel)
// becomes +z, since glTF requires unit normals.
std::vector<float> SurfaceNormals(vtkPolyData* level, vtkDataArray* points, vtkMIMeshBlend* blend)
{
  vtkNew<vtkPolyData> surface;
  surface->CopyStructure(level);
  surface->GetPointData()->AddArray(
    level->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::HierarchyVertex()));
  vtkSmartPointer<vtkDataArray> position = vtk::TakeSmartPointer(points->NewInstance());
  position->ShallowCopy(points);
  position->SetName(vtkMIMeshArrayNames::Position(0).c_str());
  surface->GetPointData()->AddArray(position);
  const double one = 1.0;
  blend->SetWeights(1, &one);
  blend->SetInputData(surface);
  blend->Update();
  std::vector<float> normals = ToFloats(blend->GetOutput()->GetPointData()->GetNormals());
  for (size_t i = 0; i < normals.size(); i += 3)
  {
    if (normals[i] == 0.0f && normals[i + 1] == 0.0f && normals[i + 2] == 0.0f)
    {
      normals[i + 2] = 1.0f;
    }
  }
  return normals;
}

std::vector<std::uint32_t> Triangles(vtkPolyData* level)
{
  std::vector<std::uint32_t> triangles;
  triangles.reserve(static_cast<size_t>(3 * level->GetNumberOfPolys()));
  auto it = vtk::TakeSmartPointer(level->GetPolys()->NewIterator());
  vtkIdType n;
  const vtkIdType* ids;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, ids);
    triangles.insert(triangles.end(), ids, ids + n);
  }
  return triangles;
}

// The atlas coordinates (VTK's, origin bottom left) in glTF's (origin top left).
std::vector<float> TexCoords(vtkPolyData* level)
{
  vtkDataArray* tcoords = level->GetPointData()->GetTCoords();
  std::vector<float> uv(static_cast<size_t>(2 * tcoords->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    uv[2 * i] = static_cast<float>(tcoords->GetComponent(i, 0));
    uv[2 * i + 1] = 1.0f - static_cast<float>(tcoords->GetComponent(i, 1));
  }
  return uv;
}

// The unit tangents of `level` (vtkPolyDataTangents': 3 components, or 4 with the handedness)
// as glTF's TANGENT: xyz normalized, w = +-1 (+1 without a fourth component). A zero tangent
// becomes a unit vector orthogonal to the normal, since glTF requires unit tangents.
std::vector<float> UnitTangents(vtkPolyData* level)
{
  vtkDataArray* t = level->GetPointData()->GetTangents();
  vtkDataArray* n = level->GetPointData()->GetNormals();
  std::vector<float> out(static_cast<size_t>(4 * t->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < t->GetNumberOfTuples(); ++i)
  {
    double v[3] = { t->GetComponent(i, 0), t->GetComponent(i, 1), t->GetComponent(i, 2) };
    double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(length > 1e-12) && n)
    {
      // Any unit vector orthogonal to the normal: normal x (the axis it is least along).
      double a[3] = { n->GetComponent(i, 0), n->GetComponent(i, 1), n->GetComponent(i, 2) };
      const int axis = std::fabs(a[0]) < 0.5 ? 0 : (std::fabs(a[1]) < 0.5 ? 1 : 2);
      double e[3] = { 0, 0, 0 };
      e[axis] = 1.0;
      v[0] = a[1] * e[2] - a[2] * e[1];
      v[1] = a[2] * e[0] - a[0] * e[2];
      v[2] = a[0] * e[1] - a[1] * e[0];
      length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    }
    if (!(length > 1e-12))
    {
      v[0] = length = 1.0, v[1] = v[2] = 0.0;
    }
    for (int c = 0; c < 3; ++c)
    {
      out[4 * i + c] = static_cast<float>(v[c] / length);
    }
    out[4 * i + 3] = t->GetNumberOfComponents() > 3 && t->GetComponent(i, 3) < 0 ? -1.0f : 1.0f;
  }
  return out;
}

// `map` (8-bit RGB, VTK's row 0 at the bottom) as PNG bytes, top row first, through
// OpenImageIO into memory; "" with `error` set when OIIO fails.
std::string EncodePNG(vtkImageData* map, std::string& error)
{
  int dims[3];
  map->GetDimensions(dims);
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(map->GetPointData()->GetScalars());
  std::string bytes, why;
  if (!vtkMIMeshImageFiles::EncodePNG(pixels->GetPointer(0), dims[0], dims[1], bytes, why))
  {
    error = "cannot encode the normal map as PNG (" + why + ")";
    return "";
  }
  return bytes;
}

// Writes the .bin (for a .gltf) and then the main file, each atomically; "" or the error (which
// names the file). The .bin first, so that a .gltf in place always has its buffer; it is
// removed again when the .gltf fails.
std::string WriteFiles(const std::string& path, bool binary, const std::string& bin,
  const vtkMIMeshGLTFModel::Files& files)
{
  std::string error;
  if (!binary && !vtkMIMeshAtomicFile::WriteText(bin, files.Buffer, &error))
  {
    return error;
  }
  if (!vtkMIMeshAtomicFile::WriteText(path, files.Main, &error))
  {
    if (!binary)
    {
      vtkMIMeshAtomicFile::Discard(bin);
    }
    return error;
  }
  return "";
}

std::string LegName(const std::string& a, const std::string& b, double t)
{
  std::ostringstream name;
  name << a << "->" << b << " " << t;
  return name.str();
}
}

vtkMIMeshGLTFWriter::vtkMIMeshGLTFWriter()
  : vtkMIMeshFileWriter("vtkMIMeshHierarchy", "MIMesh")
{
}

vtkMIMeshGLTFWriter::~vtkMIMeshGLTFWriter() = default;

void vtkMIMeshGLTFWriter::SetTargets(int n, const int* targets)
{
  this->Targets.assign(targets, targets + std::max(n, 0));
  this->Modified();
}

void vtkMIMeshGLTFWriter::SetDefaultWeights(int n, const double* weights)
{
  this->DefaultWeights.assign(weights, weights + std::max(n, 0));
  this->Modified();
}

void vtkMIMeshGLTFWriter::SetNormalMap(vtkImageData* map, vtkPolyData* tangentLevel)
{
  this->NormalMap = map;
  this->TangentLevel = tangentLevel;
  this->Modified();
}

vtkImageData* vtkMIMeshGLTFWriter::GetNormalMap() const
{
  return this->NormalMap;
}

void vtkMIMeshGLTFWriter::SetAnimationKeys(int n, const int* keys)
{
  this->AnimationKeys.assign(keys, keys + std::max(n, 0));
  this->Modified();
}

void vtkMIMeshGLTFWriter::SetAnimationPaths(int leg, vtkMIMeshPathSet* paths)
{
  if (leg < 0)
  {
    return;
  }
  if (static_cast<int>(this->AnimationPaths.size()) <= leg)
  {
    this->AnimationPaths.resize(leg + 1);
  }
  this->AnimationPaths[leg] = paths;
  this->Modified();
}

//------------------------------------------------------------------------------
namespace
{
std::string CheckFile(const std::string& path, bool& binary)
{
  const std::string ext = Lowercase(fs::path(path).extension().string());
  if (ext != ".glb" && ext != ".gltf")
  {
    return "unknown glTF form '" + ext + "', expected .glb or .gltf";
  }
  binary = ext == ".glb";
  const fs::path folder = fs::absolute(fs::path(path)).parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
  {
    return "the folder " + folder.string() + " does not exist";
  }
  return "";
}
}

void vtkMIMeshGLTFWriter::WriteData()
{
  this->WrittenVertices = this->WrittenFaces = this->WrittenBytes = 0;
  this->WrittenTargets = this->WrittenSparse = 0;
  const std::string path = this->FileName;
  auto refuse = [&](const std::string& message) { this->Refuse(path + ": " + message); };
  auto* h = vtkMIMeshHierarchy::SafeDownCast(this->GetInputObjectToWrite());
  if (!h || h->GetNumberOfFaces() == 0)
  {
    this->RefuseMissingInput();
    return;
  }
  bool binary = true;
  std::string error = CheckFile(path, binary);
  if (error.empty() && this->NormalMap)
  {
    int dims[3];
    this->NormalMap->GetDimensions(dims);
    vtkDataArray* rgb = this->NormalMap->GetPointData()->GetScalars();
    if (!vtkUnsignedCharArray::SafeDownCast(rgb) || rgb->GetNumberOfComponents() != 3 ||
        dims[0] != dims[1] || dims[2] != 1 || dims[0] < 64)
    {
      error = "the normal map is not a square 8-bit RGB image of at least 64 texels";
    }
    else if (this->Leaves)
    {
      error = "a normal map is baked against a level, not the leaves";
    }
  }
  if (!error.empty())
  {
    return refuse(error);
  }
  std::vector<int> targets, morphIndex;
  if (!(error = this->CheckRequest(h, targets, morphIndex)).empty())
  {
    return refuse(error);
  }

  // The level, in the base's frame.
  vtkNew<vtkMIMeshExtractLevel> extract;
  Silence(extract);
  Silence(extract->GetExecutive()); // its "returned failure": the refusal below says why
  extract->SetInputData(h);
  extract->SetLevel(this->Level);
  extract->SetLeaves(this->Leaves);
  extract->SetTarget(targets[0]);
  extract->SetAlignment(this->Alignment);
  extract->SetAtlasCoordinates(this->TextureCoordinates || this->NormalMap);
  extract->SetAtlasSize(this->NormalMap ? this->NormalMap->GetDimensions()[0] : this->AtlasSize);
  extract->Update();
  if (!extract->GetLastError().empty())
  {
    return refuse(extract->GetLastError());
  }
  vtkPolyData* level = extract->GetOutput();
  vtkPointData* pd = level->GetPointData();
  auto position = [pd](int k) { return pd->GetArray(vtkMIMeshArrayNames::Position(k).c_str()); };

  vtkMIMeshGLTFModel::MorphMesh mesh;
  mesh.Name = InputName(h, targets[0]); // the base's name: the morph targets have theirs
  mesh.Generator = "MIMesh for VTK (vtkMIMeshGLTFWriter, tinygltf)";
  mesh.Sparse = this->SparseAccessors != 0;
  mesh.Positions = ToFloats(position(targets[0]));
  mesh.Triangles = Triangles(level);
  vtkNew<vtkMIMeshBlend> blend;
  Silence(blend);
  if (this->Normals)
  {
    mesh.Normals = SurfaceNormals(level, position(targets[0]), blend);
  }
  if (this->NormalMap)
  {
    if (!(error = this->AddNormalMap(level, mesh)).empty())
    {
      return refuse(error);
    }
  }
  else if (this->TextureCoordinates)
  {
    mesh.TexCoords = TexCoords(level);
  }
  auto addTarget = [&](const std::string& name, vtkDataArray* points)
  {
    vtkMIMeshGLTFModel::Target target;
    target.Name = name;
    target.PositionDeltas = Differences(points, position(targets[0]));
    if (this->Normals)
    {
      target.NormalDeltas = Differences(SurfaceNormals(level, points, blend), mesh.Normals);
    }
    mesh.Targets.push_back(std::move(target));
  };
  for (size_t i = 1; i < targets.size(); ++i)
  {
    addTarget(InputName(h, targets[i]), position(targets[i]));
  }
  mesh.DefaultWeights = this->DefaultWeights;
  mesh.DefaultWeights.resize(mesh.Targets.size(), 0.0);
  if (!this->AnimationKeys.empty())
  {
    std::vector<Keyframe> keyframes;
    Samples samples;
    error = this->SampleAnimation(
      h, level, morphIndex, static_cast<int>(mesh.Targets.size()), keyframes, samples);
    if (!error.empty())
    {
      return refuse(error);
    }
    for (const auto& sample : samples)
    {
      addTarget(sample.first, sample.second);
      mesh.DefaultWeights.push_back(0.0);
    }
    // glTF's sampler data: the times, and one row of weights a time.
    vtkMIMeshGLTFModel::WeightAnimation animation;
    animation.Name = "keys";
    for (const Keyframe& key : keyframes)
    {
      animation.Times.push_back(static_cast<float>(key.Time));
      for (size_t j = 0; j < mesh.Targets.size(); ++j)
      {
        animation.Weights.push_back(static_cast<int>(j) == key.MorphTarget ? 1.0f : 0.0f);
      }
    }
    mesh.Animations.push_back(animation);
  }

  vtkMIMeshGLTFModel::Files files;
  const fs::path bin = fs::path(path).parent_path() / (fs::path(path).stem().string() + ".bin");
  if (!vtkMIMeshGLTFModel::Serialize(mesh, binary, bin.filename().string(), files, error))
  {
    return refuse(error);
  }
  if (!(error = WriteFiles(path, binary, bin.string(), files)).empty())
  {
    this->Refuse(error); // the message names the file
    return;
  }
  this->WrittenVertices = level->GetNumberOfPoints();
  this->WrittenFaces = level->GetNumberOfPolys();
  this->WrittenTargets = static_cast<int>(mesh.Targets.size());
  this->WrittenSparse = files.SparseAccessors;
  this->WrittenBytes = static_cast<vtkTypeInt64>(files.Main.size() + files.Buffer.size());
}

std::string vtkMIMeshGLTFWriter::CheckRequest(
  vtkMIMeshHierarchy* h, std::vector<int>& targets, std::vector<int>& morphIndex) const
{
  const int K = h->GetNumberOfInputs();
  targets = this->Targets;
  if (targets.empty())
  {
    for (int k = 0; k < K; ++k)
    {
      targets.push_back(k);
    }
  }
  morphIndex.assign(K, -2);
  for (size_t i = 0; i < targets.size(); ++i)
  {
    const int k = targets[i];
    if (k < 0 || k >= K)
    {
      return "target " + std::to_string(k) + " does not exist: the MIMesh has " + InputsText(K);
    }
    if (morphIndex[k] != -2)
    {
      return "target " + std::to_string(k) + " is named twice";
    }
    morphIndex[k] = static_cast<int>(i) - 1;
  }
  const size_t morphs = targets.size() - 1;
  if (!this->DefaultWeights.empty() && this->DefaultWeights.size() != morphs)
  {
    return std::to_string(this->DefaultWeights.size()) + " default weights for " +
           std::to_string(morphs) + " morph targets";
  }
  for (double w : this->DefaultWeights)
  {
    if (!std::isfinite(w))
    {
      return "a default weight is not a finite number";
    }
  }
  if (this->AnimationKeys.empty())
  {
    return "";
  }
  const std::vector<int>& keys = this->AnimationKeys;
  if (keys.size() < 2)
  {
    return "an animation needs at least 2 keys";
  }
  for (size_t i = 0; i < keys.size(); ++i)
  {
    const std::string key = "animation key " + std::to_string(keys[i]);
    if (keys[i] < 0 || keys[i] >= K)
    {
      return key + " does not exist: the MIMesh has " + InputsText(K);
    }
    if (morphIndex[keys[i]] == -2)
    {
      return key + " is not one of the targets written";
    }
    if (i > 0 && keys[i] == keys[i - 1])
    {
      return key + " follows itself";
    }
  }
  if (!(std::isfinite(this->AnimationSeconds) && this->AnimationSeconds > 0))
  {
    std::ostringstream text;
    text << "the animation's length " << this->AnimationSeconds << " s is not > 0";
    return text.str();
  }
  for (size_t leg = 0; leg < this->AnimationPaths.size(); ++leg)
  {
    vtkMIMeshPathSet* paths = this->AnimationPaths[leg];
    if (!paths)
    {
      continue;
    }
    const std::string name = "the path set of animation leg " + std::to_string(leg);
    if (leg + 1 >= keys.size())
    {
      return name + " is beyond the " + std::to_string(keys.size() - 1) + " legs";
    }
    if (paths->GetFrom() != keys[leg] || paths->GetTo() != keys[leg + 1])
    {
      return name + " runs " + std::to_string(paths->GetFrom()) + " -> " +
             std::to_string(paths->GetTo()) + ", not " + std::to_string(keys[leg]) + " -> " +
             std::to_string(keys[leg + 1]);
    }
  }
  return "";
}

std::string vtkMIMeshGLTFWriter::AddNormalMap(
  vtkPolyData* level, vtkMIMeshGLTFModel::MorphMesh& mesh) const
{
  vtkPolyData* tangent = this->TangentLevel;
  if (!tangent || !tangent->GetPointData()->GetTangents() || !tangent->GetPointData()->GetTCoords())
  {
    return "the normal map has no tangent level with tangents and texture coordinates";
  }
  const std::string notThis =
    "the normal map was not baked against level " + std::to_string(this->Level) + " (";
  if (tangent->GetNumberOfPoints() != level->GetNumberOfPoints())
  {
    return notThis + std::to_string(tangent->GetNumberOfPoints()) + " vertices, not " +
           std::to_string(level->GetNumberOfPoints()) + ")";
  }
  vtkDataArray* ours = level->GetPointData()->GetTCoords();
  vtkDataArray* theirs = tangent->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < ours->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 2; ++c)
    {
      if (std::fabs(ours->GetComponent(i, c) - theirs->GetComponent(i, c)) > 1e-6)
      {
        return notThis + "vertex " + std::to_string(i) + "'s atlas coordinates differ)";
      }
    }
  }
  std::string error;
  mesh.NormalTexturePNG = EncodePNG(this->NormalMap, error);
  if (!error.empty())
  {
    return error;
  }
  mesh.TexCoords = TexCoords(tangent);
  mesh.Tangents = UnitTangents(tangent);
  return "";
}

std::string vtkMIMeshGLTFWriter::SampleAnimation(vtkMIMeshHierarchy* h, vtkPolyData* level,
  const std::vector<int>& morphIndex, int morphTargets, std::vector<Keyframe>& keyframes,
  Samples& samples) const
{
  const std::vector<int>& keys = this->AnimationKeys;
  const double legSeconds = this->AnimationSeconds / static_cast<double>(keys.size() - 1);
  vtkNew<vtkTrivialProducer> hierarchy;
  hierarchy->SetOutput(h);
  vtkNew<vtkMIMeshInterpolate> interpolate;
  Silence(interpolate);
  Silence(interpolate->GetExecutive());
  interpolate->SetInputData(level);
  interpolate->SetHierarchyConnection(hierarchy->GetOutputPort());
  for (size_t leg = 0; leg + 1 < keys.size(); ++leg)
  {
    keyframes.push_back({ leg * legSeconds, morphIndex[keys[leg]] });
    vtkMIMeshPathSet* paths =
      leg < this->AnimationPaths.size() ? this->AnimationPaths[leg] : nullptr;
    if (!paths || paths->GetEditedVertices().empty())
    {
      continue; // the straight path: linear weights between the keys
    }
    const int leg_keys[2] = { keys[leg], keys[leg + 1] };
    interpolate->SetKeys(2, leg_keys);
    interpolate->SetPaths(0, paths);
    for (int j = 1; j < this->AnimationSamples; ++j)
    {
      const double t = static_cast<double>(j) / this->AnimationSamples;
      interpolate->SetTime(t);
      interpolate->Update();
      if (!interpolate->GetLastError().empty())
      {
        return interpolate->GetLastError();
      }
      vtkSmartPointer<vtkDataArray> points =
        vtk::TakeSmartPointer(interpolate->GetOutput()->GetPoints()->GetData()->NewInstance());
      points->DeepCopy(interpolate->GetOutput()->GetPoints()->GetData());
      keyframes.push_back(
        { (leg + t) * legSeconds, morphTargets + static_cast<int>(samples.size()) });
      samples.emplace_back(
        LegName(InputName(h, keys[leg]), InputName(h, keys[leg + 1]), t), points);
    }
  }
  keyframes.push_back({ this->AnimationSeconds, morphIndex[keys.back()] });
  return "";
}

void vtkMIMeshGLTFWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Level: " << this->Level << (this->Leaves ? " (leaves)" : "") << "\n";
  os << indent << "Targets:";
  for (int k : this->Targets)
  {
    os << " " << k;
  }
  os << (this->Targets.empty() ? " (all)\n" : "\n");
  os << indent << "Alignment: " << this->Alignment << "\n";
  os << indent << "Normals: " << this->Normals << "\n";
  os << indent << "TextureCoordinates: " << this->TextureCoordinates << " (atlas "
     << this->AtlasSize << ")\n";
  os << indent << "NormalMap: " << (this->NormalMap ? "set" : "none") << "\n";
  os << indent << "SparseAccessors: " << this->SparseAccessors << "\n";
  os << indent << "AnimationKeys: " << this->AnimationKeys.size() << ", " << this->AnimationSeconds
     << " s, " << this->AnimationSamples << " samples a path\n";
}
