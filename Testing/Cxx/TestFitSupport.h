// Shared helpers of the C++ suites that fit a MIMesh (TestHierarchy, TestFit, TestExtractLevel,
// TestBlend, TestPipeline): the base files, the one pipeline fitted to a level, mesh checks
// (distances, triangles, signed volume, edge counts) and an execution counter.
#ifndef TestFitSupport_h
#define TestFitSupport_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkMIMeshPipeline.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;
class vtkStaticCellLocator;

namespace mimesh_test
{
/// The quadrupeds' names, in the order of their base files' inputs.
extern const char* const Inputs[3];

/// The proposed quadruped base mesh (76 faces) in the build's Data directory.
std::string QuadrupedBaseFile();
/// The main job's quadruped base mesh (Data/quadrupeds.json, 100 faces).
std::string MainQuadrupedBaseFile();
/// A tetrahedron over the hand, its synthetic bent copy and the hand again (K = 3, 4
/// patches), written to the running test's scratch directory: for the tests about the
/// pipeline rather than shapes, at a tenth of the quadrupeds' cost.
std::string HandTripleBaseFile();

/// The one pipeline (vtkMIMeshPipeline) over a base file, fitted to a level.
struct Fitted
{
  vtkSmartPointer<vtkMIMeshPipeline> Pipeline;
  vtkMIMeshFit* Fit = nullptr; ///< Pipeline->GetFit()
};

/// Partition, parameterize and fit every input of `baseFile` to `level` (UpdateFit).
Fitted Fit(const std::string& baseFile, int level);

/// The pipeline's fit -> extract (at the fit's level) -> blend 0, not executed beyond the fit.
struct Morph
{
  Fitted Fit;
  vtkMIMeshExtractLevel* Extract = nullptr; ///< Fit.Pipeline->GetExtract()
  vtkMIMeshBlend* Blend = nullptr;          ///< Fit.Pipeline->GetBlend(0)
};
Morph MorphChain(const std::string& baseFile, int level);

/// The length of a mesh's bounding-box diagonal.
double Diagonal(vtkPolyData* mesh);
/// The largest distance between point v of `a` and point v of `b`, over a's points (b has at
/// least as many).
double MaxPointDistance(vtkPolyData* a, vtkPolyData* b);
/// The squared distance from p to the cells of `locator`'s data set (and the closest cell).
double Distance2(vtkStaticCellLocator* locator, const double p[3], vtkIdType* cellId = nullptr);
/// A triangle mesh's faces (a test failure for any other cell).
std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* mesh);
/// Six times the signed volume enclosed: > 0 for outward-oriented closed meshes.
double SignedVolume(vtkPolyData* mesh);

struct Topology
{
  vtkIdType Edges = 0;
  vtkIdType EdgesNotInTwoFaces = 0;
  vtkIdType DirectedEdgesTwice = 0; ///< a directed edge run by two faces: orientation flips there
};
Topology EdgeCheck(vtkPolyData* mesh);

/// Counts the executions of an algorithm: its RequestData (the executive fires StartEvent
/// there) by default, or another event such as EndEvent.
struct ExecutionCounter
{
  int Count = 0;
  vtkNew<vtkCallbackCommand> Command;
  explicit ExecutionCounter(vtkAlgorithm* algorithm, unsigned long event = vtkCommand::StartEvent);
};
}

#endif
