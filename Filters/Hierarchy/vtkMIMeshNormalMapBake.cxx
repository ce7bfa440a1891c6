// Over 800 lines for one reason: the five steps share one rasterizer (AtlasTriangle, Texels,
// RasterizeRows, BucketRows), which step 5 (the tangent-space frames) runs over the level too.
#include "vtkMIMeshNormalMapBake.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshBlend.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshPatchLayout.h"
#include "vtkMIMeshPatchTriangles.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMIMeshSurfaceWalk.h"
#include "vtkMIMeshTextureAtlas.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataTangents.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMIMeshNormalMapBake);

namespace
{
using Vec3 = std::array<double, 3>;

// Rows handled between two progress reports.
constexpr int RowsPerReport = 64;

Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

double Norm(const Vec3& a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// The angle between a and b, in radians (0 for a null vector).
double Angle(const Vec3& a, const Vec3& b)
{
  return std::atan2(Norm(Cross(a, b)), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

// Unit vertex normals of `points`' `triangles`, each face's unit normal weighted by its
// corner angle at the vertex (step 2 of the class doc). Flat faces add nothing.
std::vector<Vec3> AngleWeightedNormals(
  const std::vector<Vec3>& points, const std::vector<std::array<vtkIdType, 3>>& triangles)
{
  std::vector<Vec3> normals(points.size(), Vec3{ 0.0, 0.0, 0.0 });
  for (const auto& t : triangles)
  {
    Vec3 normal = Cross(Sub(points[t[1]], points[t[0]]), Sub(points[t[2]], points[t[0]]));
    const double length = Norm(normal);
    if (!(length > 0.0))
    {
      continue;
    }
    for (int j = 0; j < 3; ++j)
    {
      const Vec3& p = points[t[j]];
      const double angle =
        Angle(Sub(points[t[(j + 1) % 3]], p), Sub(points[t[(j + 2) % 3]], p)) / length;
      for (int c = 0; c < 3; ++c)
      {
        normals[t[j]][c] += angle * normal[c];
      }
    }
  }
  for (Vec3& v : normals)
  {
    const double length = Norm(v);
    for (double& c : v)
    {
      c = length > 0.0 ? c / length : 0.0;
    }
  }
  return normals;
}

std::vector<Vec3> Points(vtkPolyData* mesh)
{
  std::vector<Vec3> points(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, points[i].data());
  }
  return points;
}

// The triangles of `mesh`'s polys (its other cells are not faces of a surface).
std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* mesh)
{
  std::vector<std::array<vtkIdType, 3>> triangles;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n == 3)
    {
      triangles.push_back({ ids[0], ids[1], ids[2] });
    }
  }
  return triangles;
}

// Step 2 with the input mesh S^k (`input`): its own angle-weighted vertex normals at its
// vertices (the cut mesh's first points), and at every point the cut made, on an edge or in
// a face of S^k, those normals interpolated over the closest triangle of S^k: the locator's
// closest cell by its id (the locator leaves in its scratch cell the last cell it looked at,
// not always that one), or the first of the triangles as close around it
// (vtkMIMeshSurfaceWalk::FirstOfTheClosest: the map is the same on any number of threads).
std::vector<Vec3> InputNormals(vtkPolyData* input, const std::vector<Vec3>& cutPoints)
{
  const std::vector<Vec3> points = Points(input);
  const std::vector<std::array<vtkIdType, 3>> triangles = Triangles(input);
  const std::vector<Vec3> own = AngleWeightedNormals(points, triangles);
  std::vector<Vec3> normals(cutPoints.size());
  std::copy(own.begin(), own.end(), normals.begin());
  if (cutPoints.size() == own.size())
  {
    return normals;
  }
  std::vector<vtkIdType> start, around;
  vtkMIMeshSurfaceWalk::PointTriangles(
    triangles, static_cast<vtkIdType>(points.size()), start, around);
  // The locator over the triangles alone, so that its cell ids index `triangles`.
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(input->GetPoints());
  vtkNew<vtkCellArray> polys;
  for (const auto& t : triangles)
  {
    polys->InsertNextCell({ t[0], t[1], t[2] });
  }
  surface->SetPolys(polys);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> scratch;
  const double tolerance = 1e-12 * input->GetLength();
  for (size_t i = own.size(); i < cutPoints.size(); ++i)
  {
    const Vec3& p = cutPoints[i];
    double closest[3], d2;
    vtkIdType id;
    int sub;
    locator->FindClosestPoint(p.data(), closest, scratch, id, sub, d2);
    if (id < 0)
    {
      continue;
    }
    double d2best;
    const vtkIdType best = vtkMIMeshSurfaceWalk::FirstOfTheClosest(
      points.data()->data(), triangles, start, around, id, p, tolerance, d2best);
    if (best < 0)
    {
      continue;
    }
    const auto& c = triangles[best];
    double w[3];
    vtkMIMeshSurfaceWalk::ClosestWeights(points[c[0]], points[c[1]], points[c[2]], p, w);
    Vec3 normal{ 0.0, 0.0, 0.0 };
    for (int j = 0; j < 3; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        normal[k] += w[j] * own[c[j]][k];
      }
    }
    const double length = Norm(normal);
    for (int k = 0; k < 3; ++k)
    {
      normals[i][k] = length > 0.0 ? normal[k] / length : 0.0;
    }
  }
  return normals;
}

// Step 1 with the input mesh: S^k's points are the cut mesh's first ones (the partition
// keeps them, with their ids). Empty, or the refusal.
std::string CheckInputMesh(vtkPolyData* input, vtkPolyData* cut)
{
  const vtkIdType n = input->GetNumberOfPoints();
  if (input->GetNumberOfPolys() == 0 || n > cut->GetNumberOfPoints())
  {
    return "the mesh on port 2 is not the input the cut mesh on port 1 was cut from (" +
           std::to_string(n) + " points, the cut mesh " + std::to_string(cut->GetNumberOfPoints()) +
           ")";
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3], q[3];
    input->GetPoint(i, p);
    cut->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      return "the mesh on port 2 is not the input the cut mesh on port 1 was cut from (point " +
             std::to_string(i) + " differs)";
    }
  }
  return {};
}

// A patch triangle in the atlas: its corners in texel units, their normals, its base face,
// and what turns a texel centre into barycentric coordinates.
struct AtlasTriangle
{
  double X[6];
  std::array<Vec3, 3> Normals;
  int Face;
  double InverseArea2; // 1 / twice the signed area

  // Sets InverseArea2 from the corners; false for a triangle without area (left out).
  bool SetArea()
  {
    const double* x = this->X;
    const double area2 = (x[2] - x[0]) * (x[5] - x[1]) - (x[4] - x[0]) * (x[3] - x[1]);
    this->InverseArea2 = area2 != 0.0 ? 1.0 / area2 : 0.0;
    return area2 != 0.0;
  }

  double YMin() const { return std::min({ this->X[1], this->X[3], this->X[5] }); }
  double YMax() const { return std::max({ this->X[1], this->X[3], this->X[5] }); }

  // The x-range where the line y crosses the triangle; false when it does not.
  bool Span(double y, double& x0, double& x1) const
  {
    x0 = VTK_DOUBLE_MAX;
    x1 = -VTK_DOUBLE_MAX;
    for (int i = 0; i < 3; ++i)
    {
      const double* a = this->X + 2 * i;
      const double* b = this->X + 2 * ((i + 1) % 3);
      if ((a[1] <= y && y <= b[1]) || (b[1] <= y && y <= a[1]))
      {
        const double dy = b[1] - a[1];
        const double s = dy != 0.0 ? (y - a[1]) / dy : 0.0;
        const double xa = a[0] + s * (b[0] - a[0]);
        const double xb = dy != 0.0 ? xa : b[0];
        x0 = std::min({ x0, xa, xb });
        x1 = std::max({ x1, xa, xb });
      }
    }
    return x0 <= x1;
  }

  // The interpolated unit normal at (x, y); false where it vanishes.
  bool NormalAt(double x, double y, float out[3]) const
  {
    const double* p = this->X;
    double b1 = ((x - p[0]) * (p[5] - p[1]) - (p[4] - p[0]) * (y - p[1])) * this->InverseArea2;
    double b2 = ((p[2] - p[0]) * (y - p[1]) - (x - p[0]) * (p[3] - p[1])) * this->InverseArea2;
    b1 = std::min(1.0, std::max(0.0, b1));
    b2 = std::min(1.0 - b1, std::max(0.0, b2));
    const double b[3] = { 1.0 - b1 - b2, b1, b2 };
    Vec3 n{ 0.0, 0.0, 0.0 };
    for (int i = 0; i < 3; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        n[c] += b[i] * this->Normals[i][c];
      }
    }
    const double length = Norm(n);
    if (!(length > 0.0))
    {
      return false;
    }
    for (int c = 0; c < 3; ++c)
    {
      out[c] = static_cast<float>(n[c] / length);
    }
    return true;
  }
};

// The texels being baked: a float normal and the base face (or -1) of each, row by row.
struct Texels
{
  int Size;
  std::vector<float> Normal;
  std::vector<int> Face;
  std::vector<unsigned char> Filled; // 0 empty, 1 interpolated, 1 + p filled by dilation pass p

  explicit Texels(int size)
    : Size(size)
    , Normal(3 * size_t(size) * size, 0.0f)
    , Face(size_t(size) * size, -1)
    , Filled(size_t(size) * size, 0)
  {
  }
};

// Step 3 for rows [first, last): the texels whose centres lie in the triangles crossing each
// row (rows[start[j]..start[j + 1]) for row j).
void RasterizeRows(const std::vector<AtlasTriangle>& triangles, const std::vector<vtkIdType>& start,
  const std::vector<vtkIdType>& rows, int first, int last, Texels& texels)
{
  vtkSMPTools::For(first, last,
    [&](int begin, int end)
    {
      for (int j = begin; j < end; ++j)
      {
        const double y = j + 0.5;
        for (vtkIdType r = start[j]; r < start[j + 1]; ++r)
        {
          const AtlasTriangle& t = triangles[rows[r]];
          double x0, x1;
          if (!t.Span(y, x0, x1))
          {
            continue;
          }
          const int i0 = std::max(0, static_cast<int>(std::ceil(x0 - 0.5)));
          const int i1 = std::min(texels.Size - 1, static_cast<int>(std::floor(x1 - 0.5)));
          for (int i = i0; i <= i1; ++i)
          {
            const size_t texel = size_t(j) * texels.Size + i;
            if (t.NormalAt(i + 0.5, y, &texels.Normal[3 * texel]))
            {
              texels.Face[texel] = t.Face;
              texels.Filled[texel] = 1;
            }
          }
        }
      }
    });
}

// One dilation pass (step 4): every empty texel next to a texel filled before this pass
// takes their mean normal. Returns the texels filled.
vtkIdType Dilate(Texels& texels, unsigned char pass)
{
  const int size = texels.Size;
  std::vector<unsigned char> filled = texels.Filled;
  std::vector<vtkIdType> count(size, 0);
  vtkSMPTools::For(0, size,
    [&](int begin, int end)
    {
      for (int j = begin; j < end; ++j)
      {
        for (int i = 0; i < size; ++i)
        {
          const size_t texel = size_t(j) * size + i;
          if (texels.Filled[texel])
          {
            continue;
          }
          double sum[3] = { 0.0, 0.0, 0.0 };
          for (int dj = -1; dj <= 1; ++dj)
          {
            for (int di = -1; di <= 1; ++di)
            {
              const int ni = i + di, nj = j + dj;
              if (ni < 0 || nj < 0 || ni >= size || nj >= size)
              {
                continue;
              }
              const size_t neighbour = size_t(nj) * size + ni;
              if (texels.Filled[neighbour])
              {
                for (int c = 0; c < 3; ++c)
                {
                  sum[c] += texels.Normal[3 * neighbour + c];
                }
              }
            }
          }
          const double length = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
          if (length > 0.0)
          {
            for (int c = 0; c < 3; ++c)
            {
              texels.Normal[3 * texel + c] = static_cast<float>(sum[c] / length);
            }
            filled[texel] = static_cast<unsigned char>(1 + pass);
            ++count[j];
          }
        }
      }
    });
  texels.Filled.swap(filled);
  vtkIdType total = 0;
  for (vtkIdType c : count)
  {
    total += c;
  }
  return total;
}

// The quantized normals (round(255 (n + 1) / 2)) and the faces, as the image's arrays.
void StoreTexels(const Texels& texels, vtkImageData* output)
{
  const vtkIdType n = static_cast<vtkIdType>(texels.Face.size());
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName(vtkMIMeshArrayNames::NormalMap());
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(n);
  unsigned char* out = rgb->GetPointer(0);
  vtkSMPTools::For(0, 3 * n,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = first; i < last; ++i)
      {
        const double q = texels.Filled[i / 3] ? std::round(127.5 * (texels.Normal[i] + 1.0)) : 0.0;
        out[i] = static_cast<unsigned char>(std::min(255.0, std::max(0.0, q)));
      }
    });
  vtkNew<vtkIntArray> faces;
  faces->SetName(vtkMIMeshArrayNames::AtlasFace());
  faces->SetNumberOfValues(n);
  std::copy(texels.Face.begin(), texels.Face.end(), faces->GetPointer(0));
  output->SetDimensions(texels.Size, texels.Size, 1);
  output->GetPointData()->SetScalars(rgb);
  output->GetPointData()->AddArray(faces);
}

vtkIdTypeArray* IdArray(vtkDataSetAttributes* data, const char* name)
{
  auto* a = vtkIdTypeArray::SafeDownCast(data->GetAbstractArray(name));
  return a && a->GetNumberOfComponents() == 1 ? a : nullptr;
}

// Step 1's last check: each base vertex's corner point on `mesh` is where `hierarchy` has
// that vertex on input k. Empty, or the refusal.
std::string CheckCorners(
  vtkMIMeshHierarchy* hierarchy, int k, vtkPolyData* mesh, const vtkMIMeshPatchLayout* layout)
{
  const double tolerance = 1e-6 * mesh->GetLength();
  for (vtkIdType v = 0; v < hierarchy->GetNumberOfBaseVertices(); ++v)
  {
    double p[3], q[3];
    mesh->GetPoint(layout->GetCornerPoint(v), p);
    hierarchy->GetPosition(k, v, q);
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
    if (!(d <= tolerance))
    {
      return "the parameterized mesh is not input " + std::to_string(k) +
             " of the MIMesh: base vertex " + std::to_string(v) + " is " + std::to_string(d) +
             " away from the MIMesh's vertex (bake each input with its own Input index)";
    }
  }
  return {};
}

// The patch triangles of `mesh` in the atlas, with the vertex normals of step 2 (from the
// input mesh when there is one).
std::vector<AtlasTriangle> AtlasTriangles(vtkPolyData* mesh, vtkPolyData* input,
  const vtkMIMeshPatchLayout* layout, const std::vector<mimesh::hierarchy::PatchTriangles>& patches,
  vtkMIMeshTextureAtlas* atlas)
{
  const std::vector<Vec3> points = Points(mesh);
  const std::vector<Vec3> normals =
    input ? InputNormals(input, points) : AngleWeightedNormals(points, layout->GetTriangles());
  std::vector<AtlasTriangle> triangles;
  for (vtkIdType f = 0; f < static_cast<vtkIdType>(patches.size()); ++f)
  {
    const auto& patch = patches[f];
    for (size_t t = 0; t < patch.Triangles.size(); ++t)
    {
      AtlasTriangle a;
      a.Face = static_cast<int>(f);
      for (int j = 0; j < 3; ++j)
      {
        atlas->MapToTexel(f, &patch.Uv[t][2 * j], a.X + 2 * j);
        a.Normals[j] = normals[patch.Triangles[t][j]];
      }
      if (a.SetArea())
      {
        triangles.push_back(a);
      }
    }
  }
  return triangles;
}

// The triangles crossing each row's centre line, as CSR (start, rows).
void BucketRows(const std::vector<AtlasTriangle>& triangles, int size,
  std::vector<vtkIdType>& start, std::vector<vtkIdType>& rows)
{
  auto range = [size](const AtlasTriangle& t, int& j0, int& j1)
  {
    j0 = std::max(0, static_cast<int>(std::ceil(t.YMin() - 0.5)));
    j1 = std::min(size - 1, static_cast<int>(std::floor(t.YMax() - 0.5)));
  };
  start.assign(size + 1, 0);
  for (const AtlasTriangle& t : triangles)
  {
    int j0, j1;
    range(t, j0, j1);
    for (int j = j0; j <= j1; ++j)
    {
      ++start[j + 1];
    }
  }
  for (int j = 0; j < size; ++j)
  {
    start[j + 1] += start[j];
  }
  rows.resize(start[size]);
  std::vector<vtkIdType> fill(start.begin(), start.end() - 1);
  for (vtkIdType t = 0; t < static_cast<vtkIdType>(triangles.size()); ++t)
  {
    int j0, j1;
    range(triangles[t], j0, j1);
    for (int j = j0; j <= j1; ++j)
    {
      rows[fill[j]++] = t;
    }
  }
}

// Level L of `hierarchy` on input k with what a tangent-space map is relative to (step 5):
// atlas coordinates for `atlas`, the normals of vtkMIMeshBlend at e_k (welded across the
// seams) and vtkPolyDataTangents' tangents. Null with `error` set on a refusal (the inner
// filters' own messages, not raised twice).
vtkSmartPointer<vtkPolyData> MakeTangentLevel(
  vtkMIMeshHierarchy* hierarchy, int k, int level, vtkMIMeshTextureAtlas* atlas, std::string& error)
{
  vtkNew<vtkCallbackCommand> quiet;
  vtkNew<vtkMIMeshExtractLevel> extract;
  extract->SetInputData(hierarchy);
  extract->SetLevel(level);
  extract->SetTarget(k);
  extract->AtlasCoordinatesOn();
  extract->SetAtlasSize(atlas->GetSize());
  extract->SetAtlasPadding(atlas->GetPadding());
  vtkNew<vtkMIMeshBlend> own;
  own->SetInputConnection(extract->GetOutputPort());
  std::vector<double> e(hierarchy->GetNumberOfInputs(), 0.0);
  e[k] = 1.0;
  own->SetWeights(static_cast<int>(e.size()), e.data());
  vtkNew<vtkPolyDataTangents> tangents;
  tangents->SetInputConnection(own->GetOutputPort());
  for (vtkAlgorithm* a : std::initializer_list<vtkAlgorithm*>{ extract, own, tangents })
  {
    a->AddObserver(vtkCommand::ErrorEvent, quiet);
    a->AddObserver(vtkCommand::WarningEvent, quiet);
  }
  tangents->Update();
  error = !extract->GetLastError().empty() ? extract->GetLastError() : own->GetLastError();
  vtkPolyData* out = tangents->GetOutput();
  if (error.empty() && (!out->GetPointData()->GetTangents() || !out->GetPointData()->GetNormals()))
  {
    error = "level " + std::to_string(level) + " has no tangents for a tangent-space map";
  }
  if (!error.empty())
  {
    return nullptr;
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(out);
  return mesh;
}

// The level's triangles in the atlas, carrying per corner the point array `vectors` (its
// normals or its tangents), for RasterizeRows.
std::vector<AtlasTriangle> LevelTriangles(vtkPolyData* level, vtkDataArray* vectors, int size)
{
  vtkDataArray* st = level->GetPointData()->GetTCoords();
  std::vector<AtlasTriangle> triangles;
  for (const auto& t : Triangles(level))
  {
    AtlasTriangle a;
    a.Face = 0;
    for (int j = 0; j < 3; ++j)
    {
      a.X[2 * j] = size * st->GetComponent(t[j], 0);
      a.X[2 * j + 1] = size * st->GetComponent(t[j], 1);
      vectors->GetTuple(t[j], a.Normals[j].data());
    }
    if (a.SetArea())
    {
      triangles.push_back(a);
    }
  }
  return triangles;
}

// Step 5: every interpolated texel's object-space normal n into the frame of the level at
// that texel, N (its interpolated normal), T (its tangent, made perpendicular to N) and
// B = N x T: (n . T, n . B, n . N). A texel that no triangle of the level covers (a sliver
// at an edge) gets (0, 0, 1), the level's own normal. Returns the texels so filled.
vtkIdType ToTangentSpace(vtkPolyData* level, Texels& texels)
{
  Texels normals(texels.Size), tangents(texels.Size);
  for (auto* frame : { &normals, &tangents })
  {
    vtkDataArray* vectors = frame == &normals ? level->GetPointData()->GetNormals()
                                              : level->GetPointData()->GetTangents();
    const std::vector<AtlasTriangle> triangles = LevelTriangles(level, vectors, texels.Size);
    std::vector<vtkIdType> start, rows;
    BucketRows(triangles, texels.Size, start, rows);
    RasterizeRows(triangles, start, rows, 0, texels.Size, *frame);
  }
  std::vector<vtkIdType> uncovered(texels.Size, 0);
  vtkSMPTools::For(0, texels.Size,
    [&](int begin, int end)
    {
      for (size_t t = size_t(begin) * texels.Size; t < size_t(end) * texels.Size; ++t)
      {
        float* n = &texels.Normal[3 * t];
        if (texels.Filled[t] != 1)
        {
          continue;
        }
        if (!normals.Filled[t] || !tangents.Filled[t])
        {
          n[0] = n[1] = 0.0f;
          n[2] = 1.0f;
          ++uncovered[t / texels.Size];
          continue;
        }
        const Vec3 N{ normals.Normal[3 * t], normals.Normal[3 * t + 1], normals.Normal[3 * t + 2] };
        Vec3 T{ tangents.Normal[3 * t], tangents.Normal[3 * t + 1], tangents.Normal[3 * t + 2] };
        const double d = T[0] * N[0] + T[1] * N[1] + T[2] * N[2];
        for (int c = 0; c < 3; ++c)
        {
          T[c] -= d * N[c];
        }
        const double length = Norm(T);
        for (double& c : T)
        {
          c = length > 0.0 ? c / length : 0.0;
        }
        const Vec3 B = Cross(N, T);
        const Vec3 object{ n[0], n[1], n[2] };
        auto dot = [&object](const Vec3& a)
        { return static_cast<float>(a[0] * object[0] + a[1] * object[1] + a[2] * object[2]); };
        const float x = dot(T), y = dot(B), z = dot(N);
        const float scale = 1.0f / std::sqrt(std::max(1e-30f, x * x + y * y + z * z));
        n[0] = x * scale;
        n[1] = y * scale;
        n[2] = z * scale;
      }
    });
  vtkIdType total = 0;
  for (vtkIdType c : uncovered)
  {
    total += c;
  }
  return total;
}

vtkSmartPointer<vtkIntArray> IntValues(const char* name, std::initializer_list<int> values)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  for (int v : values)
  {
    a->InsertNextValue(v);
  }
  return a;
}
}

vtkMIMeshNormalMapBake::vtkMIMeshNormalMapBake()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(1);
}

int vtkMIMeshNormalMapBake::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(
    vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkMIMeshHierarchy" : "vtkPolyData");
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkMIMeshNormalMapBake::RequestInformation(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  const int size = std::max(1, this->Size);
  const int extent[6] = { 0, size - 1, 0, size - 1, 0, 0 };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

int vtkMIMeshNormalMapBake::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMIMeshHierarchy* hierarchy = vtkMIMeshHierarchy::GetData(inputVector[0], 0);
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* input = vtkPolyData::GetData(inputVector[2], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->LastError.clear();
  this->InterpolatedFraction = this->GutterFraction = 0.0;
  auto refuse = [this, output](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return refuse(badIds);
  }

  // Step 1: the inputs.
  if (!hierarchy || hierarchy->GetNumberOfFaces() == 0)
  {
    return refuse("the input has no MIMesh (an empty hierarchy: did the fit fail?)");
  }
  const int K = hierarchy->GetNumberOfInputs();
  if (this->Input >= K)
  {
    return refuse("input " + std::to_string(this->Input) + " does not exist: the MIMesh has " +
                  std::to_string(K) + (K == 1 ? " input" : " inputs"));
  }
  if (this->Space == TANGENT && this->Level > hierarchy->GetMaxLevel())
  {
    return refuse("level " + std::to_string(this->Level) +
                  " was not built: the MIMesh has levels 0.." +
                  std::to_string(hierarchy->GetMaxLevel()) + " (for a tangent-space map)");
  }
  vtkNew<vtkMIMeshTextureAtlas> atlas;
  atlas->SetNumberOfFaces(hierarchy->GetNumberOfBaseFaces());
  atlas->SetSize(this->Size);
  atlas->SetPadding(this->Padding);
  const std::string badSize = atlas->Check();
  if (!badSize.empty())
  {
    return refuse(badSize);
  }
  auto* faceIds = mesh ? IdArray(mesh->GetPointData(), vtkMIMeshArrayNames::BaseFace()) : nullptr;
  auto* coordinates = mesh ? vtkDoubleArray::SafeDownCast(mesh->GetPointData()->GetAbstractArray(
                               vtkMIMeshArrayNames::BaseCoordinates()))
                           : nullptr;
  if (!faceIds || !coordinates || coordinates->GetNumberOfComponents() != 2)
  {
    return refuse(std::string("the mesh on port 1 is not parameterized: it needs the point "
                              "arrays ") +
                  vtkMIMeshArrayNames::BaseFace() + " and " +
                  vtkMIMeshArrayNames::BaseCoordinates() +
                  " (as vtkMIMeshParameterize writes them)");
  }
  std::string error;
  vtkMIMeshBaseTopology* base = hierarchy->GetBaseTopology();
  const vtkMIMeshPatchLayout* layout = vtkMIMeshPatchLayout::Get(mesh, base, error);
  if (!layout)
  {
    return refuse("the mesh on port 1: " + error);
  }
  error = CheckCorners(hierarchy, this->Input, mesh, layout);
  if (error.empty() && input)
  {
    error = CheckInputMesh(input, mesh);
  }
  std::vector<mimesh::hierarchy::PatchTriangles> patches;
  if (error.empty())
  {
    error = mimesh::hierarchy::GatherPatchTriangles(
      layout, base, faceIds, coordinates, "the mesh on port 1", patches);
  }
  if (!error.empty())
  {
    return refuse(error);
  }

  // Steps 2 and 3: the normals, interpolated over the patch triangles in the atlas.
  const std::vector<AtlasTriangle> triangles = AtlasTriangles(mesh, input, layout, patches, atlas);
  std::vector<vtkIdType> start, rows;
  BucketRows(triangles, this->Size, start, rows);
  Texels texels(this->Size);
  const int passes = atlas->GetPaddingTexels() + 1;
  const double work = this->Size + passes;
  for (int first = 0; first < this->Size; first += RowsPerReport)
  {
    RasterizeRows(
      triangles, start, rows, first, std::min(this->Size, first + RowsPerReport), texels);
    this->UpdateProgress(first / work);
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
  }
  const double total = double(this->Size) * this->Size;
  this->InterpolatedFraction = std::count(texels.Filled.begin(), texels.Filled.end(), 1) / total;

  // Step 5: relative to the level's frames.
  this->TangentLevel = nullptr;
  this->UncoveredFraction = 0.0;
  if (this->Space == TANGENT)
  {
    this->TangentLevel = MakeTangentLevel(hierarchy, this->Input, this->Level, atlas, error);
    if (!this->TangentLevel)
    {
      return refuse(error);
    }
    this->UncoveredFraction = ToTangentSpace(this->TangentLevel, texels) / total;
  }

  // Step 4: the gutters.
  vtkIdType gutter = 0;
  for (int pass = 1; pass <= passes; ++pass)
  {
    gutter += Dilate(texels, static_cast<unsigned char>(pass));
    this->UpdateProgress((this->Size + pass) / work);
  }
  this->GutterFraction = gutter / total;

  StoreTexels(texels, output);
  output->GetFieldData()->AddArray(IntValues(vtkMIMeshArrayNames::InputIndex(), { this->Input }));
  output->GetFieldData()->AddArray(IntValues(
    vtkMIMeshArrayNames::AtlasLayout(), { static_cast<int>(hierarchy->GetNumberOfBaseFaces()),
                                          this->Size, atlas->GetPaddingTexels() }));
  if (this->Space == TANGENT)
  {
    output->GetFieldData()->AddArray(
      IntValues(vtkMIMeshArrayNames::TangentSpaceLevel(), { this->Level }));
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMIMeshNormalMapBake::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "Input: " << this->Input << "\n";
  os << indent << "Space: " << (this->Space == TANGENT ? "tangent" : "object") << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
