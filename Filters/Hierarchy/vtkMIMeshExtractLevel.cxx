#include "vtkMIMeshExtractLevel.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMIMeshTextureAtlas.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <Eigen/Geometry>

#include <array>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkMIMeshExtractLevel);

namespace
{
vtkSmartPointer<vtkIntArray> OneValue(const char* name, int value)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->InsertNextValue(value);
  return a;
}

// to[i] = the position of hierarchy vertex oldId[i] in `from`, mapped by the 3 x 4 row-major
// `affine` unless it is null, then rounded to T.
template <typename T>
void MapPositions(
  const double* from, const std::vector<vtkIdType>& oldId, const double* affine, T* to)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(oldId.size()),
    [from, &oldId, affine, to](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = first; i < last; ++i)
      {
        const double* p = from + 3 * oldId[i];
        T* q = to + 3 * i;
        for (int j = 0; j < 3; ++j)
        {
          q[j] = static_cast<T>(affine ? affine[4 * j] * p[0] + affine[4 * j + 1] * p[1] +
                                           affine[4 * j + 2] * p[2] + affine[4 * j + 3]
                                       : p[j]);
        }
      }
    });
}

// The hierarchy vertices that `triangles` use, in hierarchy order (oldId), and each
// hierarchy vertex's index among them (newId, -1 for none).
std::vector<vtkIdType> LevelVertices(vtkMIMeshHierarchy* input,
  const std::vector<std::array<vtkIdType, 3>>& triangles, std::vector<vtkIdType>& newId)
{
  newId.assign(input->GetNumberOfVertices(), -1);
  for (const auto& v : triangles)
  {
    for (vtkIdType id : v)
    {
      newId[id] = 0;
    }
  }
  std::vector<vtkIdType> oldId;
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(newId.size()); ++v)
  {
    if (newId[v] == 0)
    {
      newId[v] = static_cast<vtkIdType>(oldId.size());
      oldId.push_back(v);
    }
  }
  return oldId;
}

// The level's triangles on its own vertices (`local`), and the base faces of their hierarchy
// faces (`faces`) into `patch`.
vtkSmartPointer<vtkCellArray> LevelTriangles(vtkMIMeshHierarchy* input,
  const std::vector<std::array<vtkIdType, 3>>& local, const std::vector<vtkIdType>& faces,
  vtkIdTypeArray* patch)
{
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(3 * static_cast<vtkIdType>(faces.size()));
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(faces.size()) + 1);
  patch->SetNumberOfValues(static_cast<vtkIdType>(faces.size()));
  for (size_t i = 0; i < faces.size(); ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      connectivity->SetValue(3 * i + j, local[i][j]);
    }
    offsets->SetValue(i, 3 * i);
    patch->SetValue(i, input->GetFaceBaseFace(faces[i]));
  }
  offsets->SetValue(faces.size(), 3 * faces.size());
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  return polys;
}

// The atlas coordinates' seams: each corner whose vertex keeps its parameter in another base
// face than the corner's triangle lies in (a vertex on a base edge or vertex) gets that
// vertex's copy for the triangle's face, made once per vertex and face and appended to
// `oldId`; copyFace[i] is the face copy i is for (-1 for the level's own vertices, whose
// parameter is in their own face). `local` are the triangles on the output's point ids.
void DuplicateSeamVertices(vtkMIMeshHierarchy* input, const std::vector<vtkIdType>& faces,
  std::vector<std::array<vtkIdType, 3>>& local, std::vector<vtkIdType>& oldId,
  std::vector<vtkIdType>& copyFace)
{
  copyFace.assign(oldId.size(), -1);
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> copies; // (vertex, face) -> copy
  for (size_t i = 0; i < faces.size(); ++i)
  {
    const vtkIdType f = input->GetFaceBaseFace(faces[i]);
    for (vtkIdType& corner : local[i])
    {
      const vtkIdType v = oldId[corner];
      if (input->GetVertexBaseFace(v) == f)
      {
        continue;
      }
      const auto inserted = copies.emplace(std::make_pair(v, f), oldId.size());
      if (inserted.second)
      {
        oldId.push_back(v);
        copyFace.push_back(f);
      }
      corner = inserted.first->second;
    }
  }
}

// The atlas coordinates (vtkMIMeshTextureAtlas) of the output's points from their base face
// and coordinates.
vtkSmartPointer<vtkFloatArray> AtlasCoordinateArray(
  vtkMIMeshTextureAtlas* atlas, vtkIdTypeArray* baseFace, vtkDoubleArray* coordinates)
{
  auto st = vtkSmartPointer<vtkFloatArray>::New();
  st->SetName(vtkMIMeshArrayNames::AtlasCoordinates());
  st->SetNumberOfComponents(2);
  st->SetNumberOfTuples(baseFace->GetNumberOfValues());
  vtkSMPTools::For(0, baseFace->GetNumberOfValues(),
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = first; i < last; ++i)
      {
        double uv[2], xy[2];
        coordinates->GetTypedTuple(i, uv);
        atlas->MapToTextureCoordinate(baseFace->GetValue(i), uv, xy);
        st->SetTypedComponent(i, 0, static_cast<float>(xy[0]));
        st->SetTypedComponent(i, 1, static_cast<float>(xy[1]));
      }
    });
  return st;
}

// The maps of every input into the target's frame (Umeyama's least squares, rigid or with a
// scale), from all the hierarchy's vertices; identities without alignment.
std::vector<Eigen::Matrix4d> Alignments(
  const std::vector<const double*>& from, vtkIdType numVertices, int target, int alignment)
{
  const int K = static_cast<int>(from.size());
  std::vector<Eigen::Matrix4d> transform(K, Eigen::Matrix4d::Identity());
  if (alignment != vtkMIMeshExtractLevel::ALIGN_NONE)
  {
    using Points = Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic>>;
    const Points to(from[target], 3, numVertices);
    for (int k = 0; k < K; ++k)
    {
      if (k != target)
      {
        transform[k] = Eigen::umeyama(Points(from[k], 3, numVertices), to,
          alignment == vtkMIMeshExtractLevel::ALIGN_SIMILARITY);
      }
    }
  }
  return transform;
}

// Position(k): the positions of input k (`from`) at the level's vertices, mapped by
// `transform` unless it is null, in float or double.
vtkSmartPointer<vtkDataArray> LevelPositions(const double* from,
  const std::vector<vtkIdType>& oldId, const Eigen::Matrix4d* transform, bool single, int k)
{
  std::array<double, 12> affine;
  for (int r = 0; r < 3 && transform; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      affine[4 * r + c] = (*transform)(r, c);
    }
  }
  const double* map = transform ? affine.data() : nullptr;
  auto positions =
    vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(single ? VTK_FLOAT : VTK_DOUBLE));
  positions->SetName(vtkMIMeshArrayNames::Position(k).c_str());
  positions->SetNumberOfComponents(3);
  positions->SetNumberOfTuples(static_cast<vtkIdType>(oldId.size()));
  if (single)
  {
    MapPositions(from, oldId, map, vtkFloatArray::FastDownCast(positions)->GetPointer(0));
  }
  else
  {
    MapPositions(from, oldId, map, vtkDoubleArray::FastDownCast(positions)->GetPointer(0));
  }
  return positions;
}

// The level's vertices in the hierarchy: their ids, base faces and base coordinates, as point
// data of `output`; a seam copy's (copyFace[i] >= 0, DuplicateSeamVertices) in its own face.
void AddHierarchyArrays(vtkMIMeshHierarchy* input, const std::vector<vtkIdType>& oldId,
  const std::vector<vtkIdType>& copyFace, vtkPolyData* output)
{
  const vtkIdType n = static_cast<vtkIdType>(oldId.size());
  vtkNew<vtkIdTypeArray> hierarchyVertex;
  hierarchyVertex->SetName(vtkMIMeshArrayNames::HierarchyVertex());
  hierarchyVertex->SetNumberOfValues(n);
  vtkNew<vtkIdTypeArray> baseFace;
  baseFace->SetName(vtkMIMeshArrayNames::BaseFace());
  baseFace->SetNumberOfValues(n);
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetName(vtkMIMeshArrayNames::BaseCoordinates());
  coordinates->SetNumberOfComponents(2);
  coordinates->SetNumberOfTuples(n);
  vtkSMPTools::For(0, n,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = first; i < last; ++i)
      {
        const vtkIdType v = oldId[i];
        hierarchyVertex->SetValue(i, v);
        double uv[2];
        if (copyFace.empty() || copyFace[i] < 0)
        {
          baseFace->SetValue(i, input->GetVertexBaseFace(v));
          input->GetVertexParameter(v, uv);
        }
        else
        {
          baseFace->SetValue(i, copyFace[i]);
          input->GetVertexParameterInFace(v, copyFace[i], uv);
        }
        coordinates->SetTypedTuple(i, uv);
      }
    });
  output->GetPointData()->AddArray(hierarchyVertex);
  output->GetPointData()->AddArray(baseFace);
  output->GetPointData()->AddArray(coordinates);
}

// The alignment maps as one 4 x 4 row-major matrix a tuple, one tuple per input.
vtkSmartPointer<vtkDoubleArray> AlignmentArray(const std::vector<Eigen::Matrix4d>& transform)
{
  auto alignment = vtkSmartPointer<vtkDoubleArray>::New();
  alignment->SetName(vtkMIMeshArrayNames::Alignment());
  alignment->SetNumberOfComponents(16);
  for (const Eigen::Matrix4d& t : transform)
  {
    double m[16];
    for (int j = 0; j < 16; ++j)
    {
      m[j] = t(j / 4, j % 4);
    }
    alignment->InsertNextTypedTuple(m);
  }
  return alignment;
}
}

vtkMIMeshExtractLevel::vtkMIMeshExtractLevel()
  : Level(0)
  , Target(0)
  , Alignment(ALIGN_NONE)
  , OutputPointsPrecision(DEFAULT_PRECISION)
  , Leaves(0)
{
}

int vtkMIMeshExtractLevel::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMIMeshHierarchy");
  return 1;
}

int vtkMIMeshExtractLevel::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMIMeshHierarchy* input = vtkMIMeshHierarchy::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  auto refuse = [this, output](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  if (!input || input->GetNumberOfFaces() == 0)
  {
    return refuse("the input has no MIMesh (an empty hierarchy: did the fit fail?)");
  }
  // A uniform hierarchy has levels 0..n; an adaptive one (local fitting) every level to its
  // deepest leaf, each cut conforming through the red-green closure.
  const int built = input->GetMaxLevel();
  const int level = this->Leaves ? built : this->Level;
  if (level > built)
  {
    return refuse("level " + std::to_string(level) + " was not built: the MIMesh has levels 0.." +
                  std::to_string(built));
  }
  const int K = input->GetNumberOfInputs();
  if (this->Target >= K)
  {
    return refuse("target " + std::to_string(this->Target) + " does not exist: the MIMesh has " +
                  std::to_string(K) + (K == 1 ? " input" : " inputs"));
  }

  // The level's faces (with the closure's bisections: vtkMIMeshHierarchy::GetConformingFaces)
  // and the vertices they use, in hierarchy order.
  std::vector<std::array<vtkIdType, 3>> triangles;
  std::vector<vtkIdType> faces; // the hierarchy face of each triangle
  const vtkIdType closure = input->GetConformingFaces(level, triangles, faces);
  std::vector<vtkIdType> newId;
  std::vector<vtkIdType> oldId = LevelVertices(input, triangles, newId);
  std::vector<std::array<vtkIdType, 3>> local(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      local[i][j] = newId[triangles[i][j]];
    }
  }
  // With atlas coordinates, the vertices on base edges and vertices are copied per face.
  vtkNew<vtkMIMeshTextureAtlas> atlas;
  std::vector<vtkIdType> copyFace;
  if (this->AtlasCoordinates)
  {
    atlas->SetNumberOfFaces(input->GetNumberOfBaseFaces());
    atlas->SetSize(this->AtlasSize);
    atlas->SetPadding(this->AtlasPadding);
    const std::string bad = atlas->Check();
    if (!bad.empty())
    {
      return refuse(bad);
    }
    DuplicateSeamVertices(input, faces, local, oldId, copyFace);
  }
  vtkNew<vtkIdTypeArray> patch;
  patch->SetName(vtkMIMeshArrayNames::PatchId());
  vtkSmartPointer<vtkCellArray> polys = LevelTriangles(input, local, faces, patch);

  // Every input's positions, in the target's frame when aligned.
  std::vector<const double*> from(K);
  for (int k = 0; k < K; ++k)
  {
    from[k] = input->GetPositions(k)->GetPointer(0);
  }
  const std::vector<Eigen::Matrix4d> transform =
    Alignments(from, input->GetNumberOfVertices(), this->Target, this->Alignment);
  const bool single = this->OutputPointsPrecision == SINGLE_PRECISION;
  std::vector<vtkSmartPointer<vtkDataArray>> positions(K);
  for (int k = 0; k < K; ++k)
  {
    const bool mapped = k != this->Target && this->Alignment != ALIGN_NONE;
    positions[k] = LevelPositions(from[k], oldId, mapped ? &transform[k] : nullptr, single, k);
  }

  vtkNew<vtkPoints> points;
  points->SetData(positions[this->Target]);
  output->SetPoints(points);
  output->SetPolys(polys);
  for (int k = 0; k < K; ++k)
  {
    output->GetPointData()->AddArray(positions[k]);
  }
  AddHierarchyArrays(input, oldId, copyFace, output);
  if (this->AtlasCoordinates)
  {
    vtkPointData* pd = output->GetPointData();
    pd->SetTCoords(AtlasCoordinateArray(atlas,
      vtkIdTypeArray::SafeDownCast(pd->GetAbstractArray(vtkMIMeshArrayNames::BaseFace())),
      vtkDoubleArray::SafeDownCast(pd->GetAbstractArray(vtkMIMeshArrayNames::BaseCoordinates()))));
    vtkNew<vtkIntArray> layout;
    layout->SetName(vtkMIMeshArrayNames::AtlasLayout());
    for (int v : { static_cast<int>(input->GetNumberOfBaseFaces()), this->AtlasSize,
           atlas->GetPaddingTexels() })
    {
      layout->InsertNextValue(v);
    }
    output->GetFieldData()->AddArray(layout);
  }
  output->GetCellData()->AddArray(patch);
  output->GetFieldData()->AddArray(AlignmentArray(transform));
  output->GetFieldData()->AddArray(OneValue(vtkMIMeshArrayNames::Level(), level));
  this->NumberOfClosureFaces = closure;
  output->GetFieldData()->AddArray(OneValue(vtkMIMeshArrayNames::PositionInput(), this->Target));
  return 1;
}

void vtkMIMeshExtractLevel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "Leaves: " << this->Leaves << "\n";
  os << indent << "Target: " << this->Target << "\n";
  const char* alignments[] = { "None", "Rigid", "Similarity" };
  os << indent << "Alignment: " << alignments[this->Alignment] << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "AtlasCoordinates: " << this->AtlasCoordinates << " (size " << this->AtlasSize
     << ", padding " << this->AtlasPadding << ")\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
