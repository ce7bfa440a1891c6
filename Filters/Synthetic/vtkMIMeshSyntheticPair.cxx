#include "vtkMIMeshSyntheticPair.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshCheck.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/version.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMIMeshSyntheticPair);

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

const char* const DeformationNames[] = { "bend", "twist", "scale" };

// The file name the reader recorded (its last component), for messages.
std::string MeshName(vtkPolyData* input)
{
  auto* source = vtkStringArray::SafeDownCast(
    input->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::SourceFile()));
  if (!source || source->GetNumberOfValues() == 0)
  {
    return "mesh";
  }
  const std::string path = source->GetValue(0);
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The right-handed rotation by theta about the line through c parallel to axis k.
void Rotate(int k, double theta, const double c[3], const double in[3], double out[3])
{
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const double cs = std::cos(theta), sn = std::sin(theta);
  const double xi = in[i] - c[i], xj = in[j] - c[j];
  out[i] = c[i] + cs * xi - sn * xj;
  out[j] = c[j] + sn * xi + cs * xj;
  out[k] = in[k];
}

// S^1 as a Surface_mesh over the points its triangles use (in id order), and their box.
// The input has passed vtkMIMeshCheck::Analyze, so every add_face succeeds.
bool ToSurfaceMesh(vtkPolyData* input, Mesh& mesh, double bounds[6])
{
  std::vector<Mesh::Vertex_index> vertexOf(input->GetNumberOfPoints());
  std::vector<char> used(input->GetNumberOfPoints(), 0);
  auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  vtkIdType npts;
  const vtkIdType* pts;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, pts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      used[pts[i]] = 1;
    }
  }
  vtkMath::UninitializeBounds(bounds);
  bool first = true;
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    if (!used[v])
    {
      continue;
    }
    double x[3];
    input->GetPoint(v, x);
    vertexOf[v] = mesh.add_vertex(Point(x[0], x[1], x[2]));
    for (int c = 0; c < 3; ++c)
    {
      bounds[2 * c] = first ? x[c] : std::min(bounds[2 * c], x[c]);
      bounds[2 * c + 1] = first ? x[c] : std::max(bounds[2 * c + 1], x[c]);
    }
    first = false;
  }
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, pts);
    if (mesh.add_face(vertexOf[pts[0]], vertexOf[pts[1]], vertexOf[pts[2]]) == Mesh::null_face())
    {
      return false;
    }
  }
  return true;
}

double MeanEdgeLength(const Mesh& mesh)
{
  double sum = 0.0;
  for (Mesh::Edge_index e : mesh.edges())
  {
    const Mesh::Halfedge_index h = mesh.halfedge(e);
    sum +=
      std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h))));
  }
  return mesh.number_of_edges() > 0 ? sum / mesh.number_of_edges() : 0.0;
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshSyntheticPair::vtkMIMeshSyntheticPair()
  : Deformation(BEND)
  , Amount(40.0)
  , EdgeLengthFactor(1.3)
  , NumberOfIterations(3)
{
}

vtkMIMeshSyntheticPair::~vtkMIMeshSyntheticPair() = default;

//------------------------------------------------------------------------------
const char* vtkMIMeshSyntheticPair::GetDeformationName(int deformation)
{
  return deformation >= BEND && deformation <= SCALE ? DeformationNames[deformation] : nullptr;
}

int vtkMIMeshSyntheticPair::GetDeformationFromName(const char* name)
{
  for (int d = BEND; name && d <= SCALE; ++d)
  {
    if (std::strcmp(name, DeformationNames[d]) == 0)
    {
      return d;
    }
  }
  return -1;
}

std::string vtkMIMeshSyntheticPair::ValidateParameters(int deformation, double amount)
{
  const char* name = GetDeformationName(deformation);
  if (!name)
  {
    return "unknown deformation " + std::to_string(deformation);
  }
  const char* range = nullptr;
  switch (deformation)
  {
    case BEND:
      range = std::abs(amount) <= 90.0 ? nullptr : "|Amount| <= 90 (degrees)";
      break;
    case TWIST:
      range = std::abs(amount) <= 360.0 ? nullptr : "|Amount| <= 360 (degrees)";
      break;
    default:
      range = amount > -100.0 && amount < 200.0 ? nullptr : "-100 < Amount < 200 (percent)";
  }
  if (!std::isfinite(amount))
  {
    range = "a finite Amount";
  }
  if (!range)
  {
    return {};
  }
  std::ostringstream s;
  s << "Amount " << amount << " is out of range for " << name << ": it needs " << range;
  return s.str();
}

void vtkMIMeshSyntheticPair::SortAxesByExtent(const double bounds[6], int axes[3])
{
  for (int k = 0; k < 3; ++k)
  {
    axes[k] = k;
  }
  std::stable_sort(axes, axes + 3,
    [bounds](int p, int q)
    { return bounds[2 * p + 1] - bounds[2 * p] > bounds[2 * q + 1] - bounds[2 * q]; });
}

bool vtkMIMeshSyntheticPair::ApplyDeformation(
  int deformation, double amount, const double bounds[6], const double in[3], double out[3])
{
  std::copy(in, in + 3, out);
  int axes[3];
  SortAxesByExtent(bounds, axes);
  const int a = axes[0], s = axes[2];
  const double length = bounds[2 * a + 1] - bounds[2 * a];
  if (!ValidateParameters(deformation, amount).empty() || !(bounds[2 * s + 1] > bounds[2 * s]))
  {
    return false;
  }
  const double c[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double t = (in[a] - c[a]) / length;
  const double theta = vtkMath::RadiansFromDegrees(amount) * t;
  switch (deformation)
  {
    case BEND:
      Rotate(s, theta, c, in, out);
      break;
    case TWIST:
      Rotate(a, theta, c, in, out);
      break;
    default:
      for (int k = 0; k < 3; ++k)
      {
        const double f = k == a ? 1.0 + amount / 100.0 : 1.0 - amount / 200.0;
        out[k] = c[k] + f * (in[k] - c[k]);
      }
  }
  return true;
}

void vtkMIMeshSyntheticPair::SetKeptVertices(const std::vector<vtkIdType>& ids)
{
  if (ids != this->KeptVertices)
  {
    this->KeptVertices = ids;
    this->Modified();
  }
}

bool vtkMIMeshSyntheticPair::Deform(const double in[3], double out[3]) const
{
  if (!this->Frame.Valid)
  {
    std::copy(in, in + 3, out);
    return false;
  }
  return ApplyDeformation(this->Frame.Deformation, this->Frame.Amount, this->Frame.Bounds, in, out);
}

const char* vtkMIMeshSyntheticPair::GetCGALVersion()
{
  return CGAL_VERSION_STR;
}

void vtkMIMeshSyntheticPair::GetReferenceBounds(double bounds[6]) const
{
  std::copy(this->Frame.Bounds, this->Frame.Bounds + 6, bounds);
}

//------------------------------------------------------------------------------
int vtkMIMeshSyntheticPair::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Frame = ExecutedFrame();
  if (!input)
  {
    vtkErrorMacro("No input mesh.");
    return 0;
  }
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    vtkErrorMacro(<< badIds);
    return 0;
  }
  const std::string name = MeshName(input);

  // Validate: parameters, triangles only, a closed genus-0 surface.
  const std::string invalid = ValidateParameters(this->Deformation, this->Amount);
  if (!invalid.empty())
  {
    vtkErrorMacro(<< invalid);
    return 0;
  }
  const vtkMIMeshCheck::Result check = vtkMIMeshCheck::Analyze(input);
  const vtkIdType nonTriangles = check.NonTriangles + input->GetNumberOfStrips();
  if (nonTriangles > 0)
  {
    vtkErrorMacro(<< name << ": " << nonTriangles
                  << " faces are not triangles, triangulate first (vtkMIMeshCheck does)");
    return 0;
  }
  if (!check.IsMorphable())
  {
    vtkErrorMacro(<< name << ": " << check.Defects());
    return 0;
  }

  // 1. Isotropic remeshing; then every vertex onto S^1 (an untouched copy).
  Mesh mesh;
  double bounds[6];
  if (!ToSurfaceMesh(input, mesh, bounds))
  {
    vtkErrorMacro(<< name << ": CGAL's Surface_mesh refused a face");
    return 0;
  }
  const Mesh reference = mesh;
  const double meanEdge = MeanEdgeLength(reference);
  const double target = this->EdgeLengthFactor * meanEdge;
  // Kept vertices: Surface_mesh's vertex i is the input's point i (ToSurfaceMesh). The
  // remeshing never collapses them, but CGAL 5.5's tangential relaxation ignores the vertex
  // constraints and moves them a little; their positions are put back afterwards.
  auto kept = mesh.add_property_map<Mesh::Vertex_index, bool>("v:mimesh_kept", false).first;
  auto keptAt = mesh.add_property_map<Mesh::Vertex_index, Point>("v:mimesh_kept_at").first;
  for (vtkIdType id : this->KeptVertices)
  {
    if (id < 0 || id >= static_cast<vtkIdType>(mesh.number_of_vertices()))
    {
      vtkErrorMacro(<< name << ": kept vertex " << id << " is out of range ("
                    << mesh.number_of_vertices() << " vertices)");
      return 0;
    }
    const Mesh::Vertex_index v(static_cast<Mesh::size_type>(id));
    kept[v] = true;
    keptAt[v] = mesh.point(v);
  }
  this->UpdateProgress(0.1);
  try
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    PMP::isotropic_remeshing(faces(mesh), target, mesh,
      CGAL::parameters::number_of_iterations(static_cast<unsigned int>(this->NumberOfIterations))
        .protect_constraints(false)
        .vertex_is_constrained_map(kept));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< name << ": isotropic remeshing failed: " << e.what());
    return 0;
  }
  mesh.collect_garbage();
  for (Mesh::Vertex_index v : mesh.vertices())
  {
    if (kept[v])
    {
      mesh.point(v) = keptAt[v];
    }
  }
  this->UpdateProgress(0.8);
  if (this->GetAbortExecute())
  {
    output->Initialize();
    return 1;
  }
  Tree tree(faces(reference).first, faces(reference).second, reference);
  tree.accelerate_distance_queries();

  // 2. The deformation; the positions before it are the true preimages.
  ExecutedFrame frame;
  frame.Valid = true;
  frame.Deformation = this->Deformation;
  frame.Amount = this->Amount;
  std::copy(bounds, bounds + 6, frame.Bounds);
  frame.InputMeanEdgeLength = meanEdge;
  frame.TargetEdgeLength = target;

  const vtkIdType nv = static_cast<vtkIdType>(mesh.number_of_vertices());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  vtkNew<vtkDoubleArray> preimage;
  preimage->SetName(vtkMIMeshArrayNames::TruePreimage());
  preimage->SetNumberOfComponents(3);
  preimage->SetNumberOfTuples(nv);
  for (Mesh::Vertex_index v : mesh.vertices())
  {
    const Point p = tree.closest_point(mesh.point(v));
    const double x[3] = { p.x(), p.y(), p.z() };
    double y[3];
    ApplyDeformation(frame.Deformation, frame.Amount, frame.Bounds, x, y);
    preimage->SetTypedTuple(static_cast<vtkIdType>(v), x);
    points->SetPoint(static_cast<vtkIdType>(v), y);
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(mesh.number_of_faces()),
    3 * static_cast<vtkIdType>(mesh.number_of_faces()));
  for (Mesh::Face_index f : mesh.faces())
  {
    vtkIdType ids[3], n = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      ids[n++] = static_cast<vtkIdType>(v);
    }
    polys->InsertNextCell(3, ids);
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->AddArray(preimage);

  // The promise of the class: S^2 is closed, manifold, genus 0 (remeshing keeps topology;
  // this catches a CGAL surprise, such as a face degenerated by the projection).
  const vtkMIMeshCheck::Result made = vtkMIMeshCheck::Analyze(output);
  if (!made.IsMorphable())
  {
    vtkErrorMacro(<< name << ": the remeshed copy is not a valid mesh: " << made.Defects());
    output->Initialize();
    return 0;
  }
  this->Frame = frame;
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMIMeshSyntheticPair::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Deformation: " << GetDeformationName(this->Deformation) << "\n";
  os << indent << "Amount: " << this->Amount << "\n";
  os << indent << "EdgeLengthFactor: " << this->EdgeLengthFactor << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "HasReferenceFrame: " << (this->Frame.Valid ? "yes" : "no") << "\n";
}
