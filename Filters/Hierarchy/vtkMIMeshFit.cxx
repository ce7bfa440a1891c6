#include "vtkMIMeshFit.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshInputLocator.h"
#include "vtkMIMeshLocalFit.h"
#include "vtkMIMeshPatchLayout.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

vtkStandardNewMacro(vtkMIMeshFit);

namespace
{
using vtkMIMeshInputLocator::CornerWeight;
using vtkMIMeshInputLocator::InputLocator;
using Vec3 = vtkMIMeshInputLocator::Vec3;

// Step 3: places vertices [first, last) of the hierarchy on every input.
struct PlaceVertices
{
  vtkMIMeshHierarchy* Hierarchy;
  const std::vector<InputLocator>& Inputs;
  std::vector<double*> Positions;
  std::atomic<vtkIdType>& Fallbacks;
  std::atomic<vtkIdType>& Locates;
  std::atomic<vtkIdType>& Tested;
  int Only = -1; // >= 0: that input alone

  void operator()(vtkIdType first, vtkIdType last) const
  {
    const vtkMIMeshBaseTopology& base = *this->Hierarchy->GetBaseTopology();
    vtkIdType fallbacks = 0, locates = 0, tested = 0;
    for (vtkIdType v = first; v < last; ++v)
    {
      const int kind = this->Hierarchy->GetVertexBaseKind(v);
      const vtkIdType element = this->Hierarchy->GetVertexBaseElement(v);
      double uv[2];
      this->Hierarchy->GetVertexParameter(v, uv);
      const double t =
        kind == vtkMIMeshHierarchy::ON_BASE_EDGE
          ? CornerWeight(base, this->Hierarchy->GetVertexBaseFace(v), uv, base.Edge(element).second)
          : 0.0;
      const size_t from = this->Only >= 0 ? static_cast<size_t>(this->Only) : 0;
      const size_t to = this->Only >= 0 ? from + 1 : this->Inputs.size();
      for (size_t k = from; k < to; ++k)
      {
        const InputLocator& in = this->Inputs[k];
        double* p = this->Positions[k] + 3 * v;
        if (kind == vtkMIMeshHierarchy::ON_BASE_VERTEX)
        {
          std::copy_n(in.Points[in.Corner[element]].begin(), 3, p);
        }
        else if (kind == vtkMIMeshHierarchy::ON_BASE_EDGE)
        {
          in.PlaceOnCurve(element, t, p);
        }
        else
        {
          fallbacks += in.PlaceInPatch(element, uv, p, tested) ? 1 : 0;
          ++locates;
        }
      }
    }
    this->Fallbacks += fallbacks;
    this->Locates += locates;
    this->Tested += tested;
  }
};
// Step 1: the K parameterized inputs, in order, and the output's base (with what the base mesh
// knows of the inputs). Returns the refusal, or empty.
std::string ConnectInputs(vtkInformationVector* port1, vtkPolyData* baseMesh,
  vtkMIMeshHierarchy* output, std::vector<vtkPolyData*>& meshes)
{
  const int K = port1->GetNumberOfInformationObjects();
  if (auto* corresponding = vtkIdTypeArray::SafeDownCast(
        baseMesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::CorrespondingVertex())))
  {
    if (corresponding->GetNumberOfComponents() != K)
    {
      return "the base mesh has correspondences for " +
             std::to_string(corresponding->GetNumberOfComponents()) + " inputs, " +
             std::to_string(K) + " parameterized inputs are connected";
    }
  }
  meshes.assign(K, nullptr);
  for (int k = 0; k < K; ++k)
  {
    meshes[k] = vtkPolyData::GetData(port1, k);
    auto* index = meshes[k] ? vtkIntArray::SafeDownCast(meshes[k]->GetFieldData()->GetAbstractArray(
                                vtkMIMeshArrayNames::InputIndex()))
                            : nullptr;
    if (index && index->GetNumberOfValues() == 1 && index->GetValue(0) != k)
    {
      return "connection " + std::to_string(k) + " on port 1 is input " +
             std::to_string(index->GetValue(0)) + " (its " + vtkMIMeshArrayNames::InputIndex() +
             "): connect the inputs in order";
    }
  }
  if (!output->InitializeBase(baseMesh, K))
  {
    return output->GetLastError();
  }
  // What the base mesh knows of the inputs goes with the MIMesh (and into its file): the
  // input file names, the mid-points, each base vertex's vertex on every input, and the base
  // vertices' names (which a path file's names are checked against).
  for (const char* name :
    { vtkMIMeshArrayNames::InputFiles(), vtkMIMeshArrayNames::EdgeMidPoints() })
  {
    if (vtkAbstractArray* array = baseMesh->GetFieldData()->GetAbstractArray(name))
    {
      output->GetFieldData()->AddArray(array);
    }
  }
  for (const char* name :
    { vtkMIMeshArrayNames::CorrespondingVertex(), vtkMIMeshArrayNames::VertexName() })
  {
    if (vtkAbstractArray* array = baseMesh->GetPointData()->GetAbstractArray(name))
    {
      output->GetFieldData()->AddArray(array);
    }
  }
  return {};
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshFit::vtkMIMeshFit()
  : Level(3)
  , LocalFitting(0)
  , Epsilon(0.01)
  , MaximumLevel(8)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

vtkMIMeshFit::~vtkMIMeshFit() = default;

vtkMIMeshHierarchy* vtkMIMeshFit::GetOutput()
{
  return vtkMIMeshHierarchy::SafeDownCast(this->GetOutputDataObject(0));
}

double vtkMIMeshFit::GetLevelTime(int level) const
{
  return level >= 0 && level < static_cast<int>(this->LevelTimes.size()) ? this->LevelTimes[level]
                                                                         : 0.0;
}

int vtkMIMeshFit::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
    // Optional for the executive, so that no input is refused here, with this filter's words.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkMIMeshFit::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkMIMeshHierarchy");
  return 1;
}

int vtkMIMeshFit::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMIMeshHierarchy::MakeOutput(outputVector);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMIMeshFit::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* baseMesh = vtkPolyData::GetData(inputVector[0], 0);
  vtkMIMeshHierarchy* output = vtkMIMeshHierarchy::GetData(outputVector, 0);
  this->LastError.clear();
  this->LocateFallbacks = 0;
  this->Locates = 0;
  this->TrianglesTested = 0;
  this->LocatorTime = 0.0;
  this->LevelTimes.assign(this->Level + 1, 0.0);
  this->ErrorSplits = this->ClosureSplits = this->AngleSplits = 0;
  this->LocalTime = 0.0;
  this->FaceErrors.clear();
  this->FaceInputErrors.clear();
  this->SoleAskers.clear();
  this->LeafInputErrors.clear();
  auto refuse = [this, output](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return refuse(badIds);
  }
  auto abort = [this, output]()
  {
    output->Initialize();
    return 1;
  };
  if (!baseMesh)
  {
    return refuse("no base mesh on input port 0");
  }
  if (inputVector[1]->GetNumberOfInformationObjects() < 1)
  {
    return refuse("no parameterized input on port 1");
  }
  if (this->LocalFitting && !(this->Epsilon > 0.0 && std::isfinite(this->Epsilon)))
  {
    return refuse(
      "the local fitting's epsilon is " + std::to_string(this->Epsilon) +
      ": it must be a number greater than 0 (a fraction of each input's bounding-box diagonal)");
  }
  if (this->LocalFitting && this->MaximumNumberOfFaces > 0 &&
      this->MaximumNumberOfFaces < baseMesh->GetNumberOfPolys())
  {
    return refuse("the local fitting's face budget " + std::to_string(this->MaximumNumberOfFaces) +
                  " is under the base mesh's " + std::to_string(baseMesh->GetNumberOfPolys()) +
                  " faces");
  }
  if (this->LocalFitting && this->MaximumLevel < this->Level)
  {
    return refuse("the local fitting's maximum level " + std::to_string(this->MaximumLevel) +
                  " is under the uniform level " + std::to_string(this->Level) + " it starts from");
  }

  // 1. Inputs.
  std::vector<vtkPolyData*> meshes;
  std::string error = ConnectInputs(inputVector[1], baseMesh, output, meshes);
  if (!error.empty())
  {
    return refuse(error);
  }
  const int K = static_cast<int>(meshes.size());
  vtkMIMeshBaseTopology* topology = output->GetBaseTopology();
  const vtkMIMeshBaseTopology& base = *topology;
  {
    // V = V0 + E0 (2^n - 1) + F0 (2^n - 1)(2^n - 2) / 2 at level n; F0 (4^(n+1) - 1) / 3 faces.
    const vtkIdType s = vtkIdType(1) << this->Level;
    output->Reserve(base.GetNumberOfVertices() + base.GetNumberOfEdges() * (s - 1) +
                      base.GetNumberOfFaces() * (s - 1) * (s - 2) / 2,
      base.GetNumberOfFaces() * (4 * s * s - 1) / 3);
  }

  // 2. Every uniform level split (the hierarchy's topology; where a vertex sits does not
  // depend on the others' positions).
  std::vector<vtkIdType> levelVertices{ output->GetNumberOfVertices() }; // end of each level
  vtkIdType levelFirst = 0, levelLast = output->GetNumberOfFaces();
  for (int l = 1; l <= this->Level; ++l)
  {
    const auto levelStart = std::chrono::steady_clock::now();
    for (vtkIdType f = levelFirst; f < levelLast; ++f)
    {
      output->Subdivide(f);
    }
    levelFirst = levelLast;
    levelLast = output->GetNumberOfFaces();
    levelVertices.push_back(output->GetNumberOfVertices());
    this->LevelTimes[l] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - levelStart).count();
  }

  // 3. The location structures of the inputs `first` on, as many as `locators` holds, and
  // every level's vertices placed on them (each level's time added to LevelTimes).
  std::atomic<vtkIdType> fallbacks(0), locates(0), tested(0);
  std::vector<InputLocator> inputs;
  auto locateAndPlace = [&](int first, int count)
  {
    const auto start = std::chrono::steady_clock::now();
    inputs.clear();
    error = vtkMIMeshInputLocator::Build(
      std::vector<vtkPolyData*>(meshes.begin() + first, meshes.begin() + first + count), topology,
      inputs, first);
    this->LocatorTime +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!error.empty())
    {
      return false;
    }
    std::vector<double*> positions(count);
    for (int k = 0; k < count; ++k)
    {
      positions[k] = output->GetPositions(first + k)->GetPointer(0);
    }
    for (int l = 0; l <= this->Level; ++l)
    {
      const auto levelStart = std::chrono::steady_clock::now();
      vtkSMPTools::For(l == 0 ? 0 : levelVertices[l - 1], levelVertices[l],
        PlaceVertices{ output, inputs, positions, fallbacks, locates, tested });
      this->LevelTimes[l] +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - levelStart).count();
    }
    return true;
  };
  // The uniform fit takes one input at a time, so that only one input's structures (the fit's
  // largest memory) are held at once; the local fit, which splits by the errors on all inputs,
  // keeps every input's.
  const int batch = this->LocalFitting ? K : 1;
  for (int first = 0; first < K; first += batch)
  {
    if (!locateAndPlace(first, batch))
    {
      return refuse(error);
    }
    // With local fitting to come, the uniform levels take the progress to one half.
    this->UpdateProgress(0.1 + (this->LocalFitting ? 0.4 : 0.9) * (first + batch) / K);
    if (this->GetAbortExecute())
    {
      return abort();
    }
  }
  if (!this->LocalFitting)
  {
    inputs.clear();
  }
  auto place = [&](vtkIdType first, vtkIdType last)
  {
    std::vector<double*> positions(K);
    for (int k = 0; k < K; ++k)
    {
      positions[k] = output->GetPositions(k)->GetPointer(0);
    }
    // One input after another: each input's location structures stay in the caches.
    for (int k = 0; k < K; ++k)
    {
      vtkSMPTools::For(
        first, last, PlaceVertices{ output, inputs, positions, fallbacks, locates, tested, k });
    }
  };
  // 4. Local fitting from there (section 3.3, steps 1-5).
  if (this->LocalFitting && !this->FitLocally(output, meshes, place))
  {
    return abort();
  }
  this->LocateFallbacks = fallbacks;
  this->Locates = locates;
  this->TrianglesTested = tested;
  if (this->LocalFitting)
  {
    this->UpdateProgress(1.0);
  }
  return 1;
}

// Step 4 (section 3.3, steps 1-5) on `output`, fitted uniformly to Level and placed; false when
// aborted.
bool vtkMIMeshFit::FitLocally(vtkMIMeshHierarchy* output, const std::vector<vtkPolyData*>& meshes,
  const std::function<void(vtkIdType, vtkIdType)>& place)
{
  const auto localStart = std::chrono::steady_clock::now();
  std::vector<vtkMIMeshLocalFit::Samples> samples;
  for (vtkPolyData* mesh : meshes)
  {
    samples.push_back(vtkMIMeshLocalFit::Gather(mesh, this->TwoSidedError != 0));
  }
  const auto progress = [this](int round)
  {
    this->UpdateProgress(std::min(0.99, 0.5 + 0.05 * round));
    return !this->GetAbortExecute();
  };
  vtkMIMeshLocalFit::Settings settings;
  settings.Epsilon = this->Epsilon;
  settings.MaximumLevel = this->MaximumLevel;
  settings.MaximumNumberOfFaces = this->MaximumNumberOfFaces;
  settings.MinimumClosureAngle = this->MinimumClosureAngle;
  settings.TwoSided = this->TwoSidedError != 0;
  const auto result = this->MaximumNumberOfFaces > 0
                        ? vtkMIMeshLocalFit::RefineToBudget(output, samples, settings, place,
                            progress, this->FaceErrors, this->FaceInputErrors)
                        : vtkMIMeshLocalFit::Refine(output, samples, settings, place, progress,
                            this->FaceErrors, this->FaceInputErrors);
  if (result.Aborted)
  {
    return false;
  }
  this->ErrorSplits = result.Splits;
  this->ClosureSplits = result.ClosureSplits;
  this->AngleSplits = result.AngleSplits;
  this->SoleAskers = result.SoleAsker;
  this->SoleAskers.resize(meshes.size(), 0);
  // The per-input report: the leaves' E^k, in face order (the quantiles select from them).
  const size_t K = meshes.size();
  this->LeafInputErrors.assign(K, {});
  for (vtkIdType f = 0; f < output->GetNumberOfFaces(); ++f)
  {
    if (output->GetFaceNumberOfChildren(f) == 0)
    {
      for (size_t k = 0; k < K; ++k)
      {
        this->LeafInputErrors[k].push_back(this->FaceInputErrors[f * K + k]);
      }
    }
  }
  vtkNew<vtkDoubleArray> record;
  record->SetName(vtkMIMeshArrayNames::LocalFit());
  record->SetNumberOfComponents(5);
  const double values[5] = { this->Epsilon, static_cast<double>(this->MaximumLevel),
    static_cast<double>(this->MaximumNumberOfFaces), this->MinimumClosureAngle,
    this->TwoSidedError ? 1.0 : 0.0 };
  record->InsertNextTuple(values);
  output->GetFieldData()->AddArray(record);
  this->LocalTime =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - localStart).count();
  return true;
}

double vtkMIMeshFit::GetFaceError(vtkIdType face) const
{
  return face >= 0 && face < static_cast<vtkIdType>(this->FaceErrors.size())
           ? this->FaceErrors[face]
           : std::numeric_limits<double>::quiet_NaN();
}

vtkIdType vtkMIMeshFit::GetNumberOfSplitsAskedByInputAlone(int k) const
{
  return k >= 0 && k < static_cast<int>(this->SoleAskers.size()) ? this->SoleAskers[k] : 0;
}

double vtkMIMeshFit::GetLeafInputErrorQuantile(int k, double q) const
{
  if (k < 0 || k >= static_cast<int>(this->LeafInputErrors.size()) ||
      this->LeafInputErrors[k].empty() || !(q >= 0.0 && q <= 1.0))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  // The element a sort would put there, by selection (linear time; the fit keeps them unsorted
  // so that it does not sort what nobody asks for).
  std::vector<double> e = this->LeafInputErrors[k];
  const auto at = e.begin() + std::lround(q * static_cast<double>(e.size() - 1));
  std::nth_element(e.begin(), at, e.end());
  return *at;
}

double vtkMIMeshFit::GetFaceInputError(vtkIdType face, int k) const
{
  const size_t K =
    this->FaceErrors.empty() ? 0 : this->FaceInputErrors.size() / this->FaceErrors.size();
  return face >= 0 && k >= 0 && static_cast<size_t>(k) < K &&
             face < static_cast<vtkIdType>(this->FaceErrors.size())
           ? this->FaceInputErrors[face * K + k]
           : std::numeric_limits<double>::quiet_NaN();
}

//------------------------------------------------------------------------------
void vtkMIMeshFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "LocalFitting: " << this->LocalFitting << "\n";
  os << indent << "Epsilon: " << this->Epsilon << "\n";
  os << indent << "MaximumLevel: " << this->MaximumLevel << "\n";
  os << indent << "MaximumNumberOfFaces: " << this->MaximumNumberOfFaces << "\n";
  os << indent << "MinimumClosureAngle: " << this->MinimumClosureAngle << "\n";
  os << indent << "TwoSidedError: " << this->TwoSidedError << "\n";
  os << indent << "LocateFallbacks: " << this->LocateFallbacks << "\n";
  os << indent << "MeanTrianglesTested: " << this->GetMeanTrianglesTested() << "\n";
  os << indent << "LocatorTime: " << this->LocatorTime << " s\n";
  for (size_t l = 1; l < this->LevelTimes.size(); ++l)
  {
    os << indent << "LevelTime(" << l << "): " << this->LevelTimes[l] << " s\n";
  }
  os << indent << "LastError: " << this->LastError << "\n";
}
