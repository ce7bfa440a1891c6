/**
 * @class   vtkMIMeshPipeline
 * @brief   the one wiring of the MIMesh stages, used by the command line, the tests, the
 *          benchmarks and Python alike
 *
 * The pipeline of DESIGN.md, as connections between the stages' ports, made here and nowhere
 * else:
 *
 *     vtkMIMeshBaseMeshReader (M^0) ---------------------------+----------------+
 *     vtkMIMeshReader(S^k) -> vtkMIMeshPatchPartition(k) -> vtkMIMeshParameterize(k)  (k = 0..K-1)
 *                                                                |  K connections
 *                                                                v
 *                                                          vtkMIMeshFit
 *                                                                |
 *                                          vtkMIMeshOptimizeCorrespondence (optional)
 *     vtkMIMeshHierarchyReader (.mimesh) ......................  |  (either source)
 *                                                                v
 *                                                   vtkMIMeshExtractLevel
 *                                                                |
 *                                              vtkMIMeshBlend(0) ... vtkMIMeshBlend(N-1)
 *                                                                |
 *                                   vtkMIMeshInterpolate (paths; also fed the MIMesh itself)
 *
 * The MIMesh comes from one of two sources: built from a base-mesh file (SetBaseFileName:
 * partition, parameterization and fit of every input) or read from a `.mimesh` file
 * (SetMIMeshFileName). Setting one clears the other. Each stage stays reachable
 * (GetPartition(k), GetFit(), GetExtract(), GetBlend(i), ...) for its parameters and
 * results; the pipeline is demand-driven, so that Update() and the stages' own Update() run
 * only what is out of date: changing one input's partition parameter re-executes that
 * input's partition and parameterization and what follows (fit, extract, blends), nothing
 * else; changing a blend's weights re-executes that blend only.
 *
 * Each branch reads the base mesh through a producer of its own (a shallow copy of the base
 * reader's output, renewed when that output changes), so that the K branches share no stage:
 * Update() runs them at once, one branch per vtkSMPTools task (the stages' own parallel loops
 * nest inside), unless an observer watches one of their stages (an observer's callback, a
 * Python one too, would then run on a worker thread): then they run one after the other.
 *
 * The branches are made when the base mesh is first read (Build()) and kept after that:
 * parameters set on a stage survive a change of base file. When the base file names other
 * inputs, only the readers whose file changed read again; when K changes, branches are added
 * or removed at the end.
 *
 * Normal maps (paper section 4.1): GetNormalMapBake(k) bakes input k's map
 * (vtkMIMeshNormalMapBake) from the MIMesh and branch k (its parameterized cut mesh and the
 * input mesh). For a .mimesh source, BuildInputsFromMIMesh() first makes the branches over the
 * base mesh the MIMesh carries (vtkMIMeshHierarchyBaseMesh): its partition and
 * parameterization are re-derived with the stages' parameters as set (their defaults unless
 * changed: set them as the build did), and the bake refuses a cut mesh whose corners are not
 * where the MIMesh has them.
 *
 * Errors: every Update* returns false on the first failing stage and GetLastError() is that
 * stage's message (which the stage has also raised through vtkErrorMacro).
 *
 * @sa vtkMIMeshBaseMeshReader vtkMIMeshReader vtkMIMeshPatchPartition vtkMIMeshParameterize
 * vtkMIMeshFit vtkMIMeshHierarchyReader vtkMIMeshExtractLevel vtkMIMeshBlend
 * vtkMIMeshNormalMapBake vtkMIMeshHierarchyBaseMesh
 */
#ifndef vtkMIMeshPipeline_h
#define vtkMIMeshPipeline_h

#include "MIMeshFiltersPipelineModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <initializer_list> // for std::initializer_list
#include <string>           // for std::string
#include <vector>           // for std::vector

#include "vtkMIMeshBaseMeshReader.h"         // for the stages
#include "vtkMIMeshBlend.h"                  // for the stages
#include "vtkMIMeshExtractLevel.h"           // for the stages
#include "vtkMIMeshFit.h"                    // for the stages
#include "vtkMIMeshHierarchyBaseMesh.h"      // for the stages
#include "vtkMIMeshHierarchyReader.h"        // for the stages
#include "vtkMIMeshInterpolate.h"            // for the stages
#include "vtkMIMeshNormalMapBake.h"          // for the stages
#include "vtkMIMeshOptimizeCorrespondence.h" // for the stages
#include "vtkMIMeshParameterize.h"           // for the stages
#include "vtkMIMeshPatchPartition.h"         // for the stages
#include "vtkMIMeshReader.h"                 // for the stages
#include "vtkPolyData.h"                     // for members
#include "vtkTrivialProducer.h"              // for members

#include <utility> // for std::pair

class vtkAlgorithmOutput;
class vtkStringArray;

class MIMESHFILTERSPIPELINE_EXPORT vtkMIMeshPipeline : public vtkObject
{
public:
  /// No source (set a base file or a .mimesh file), one blend.
  static vtkMIMeshPipeline* New();
  vtkTypeMacro(vtkMIMeshPipeline, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The base-mesh file (JSON, vtkMIMeshBaseMeshReader): the MIMesh is built from it by
  /// partition, parameterization and fit. Setting it clears the MIMesh file name. Default
  /// empty.
  void SetBaseFileName(const std::string& name);
  std::string GetBaseFileName() const { return this->BaseFileName; }
  ///@}

  ///@{
  /// A `.mimesh` file (vtkMIMeshHierarchyReader): the MIMesh is read from it, and extract
  /// and blends are fed by that reader instead of the fit. Setting it clears the base file
  /// name and the input branches (and the parameters set on them). Default empty.
  void SetMIMeshFileName(const std::string& name);
  std::string GetMIMeshFileName() const { return this->MIMeshFileName; }
  ///@}

  /// Reads the base mesh and wires one branch per input, without running them (nothing to
  /// do for a .mimesh source). False with GetLastError() when the base mesh is refused.
  bool Build();
  /// For a .mimesh source: reads the file and makes one branch per input over the base mesh
  /// it carries (see the class doc), without running them; Build() for a base file. False
  /// with GetLastError() on a refusal.
  bool BuildInputsFromMIMesh();
  /**
   * For a .mimesh source read (UpdateFit), whether its inputs are there and are the files it
   * was built from (vtkMIMeshHierarchyReader::CheckInputs; a .mimesh source alone is read
   * without its inputs): false with one error naming the file, the input and what changed.
   * BuildInputsFromMIMesh checks this first; a caller reading the inputs itself calls it.
   */
  bool CheckMIMeshInputs();
  /// Build(), then updates every input's branch (reader, partition, parameterization), at
  /// once unless a stage of a branch is observed (see the class doc). On a failure,
  /// GetLastError() is the first failing branch's (in input order).
  bool Update();
  /// The wall time of branch k's last execution in Update() (0 before the first; NaN for an
  /// input that does not exist).
  double GetInputUpdateTime(int k) const;
  /// The error of branch k's first failing stage in its last update, or empty (also for an
  /// input that does not exist).
  std::string GetInputError(int k) const;
  /// Whether the last Update() ran the branches at once (false when an observer made them run
  /// one after the other, or with one branch).
  bool GetBranchesRanAtOnce() const { return this->BranchesRanAtOnce; }
  /// Build(), then updates only the branch of input k.
  bool UpdateInput(int k);
  /// Update(), then the fit; for a .mimesh source, reads the file.
  bool UpdateFit();
  /// UpdateFit(), then the extract.
  bool UpdateExtract();
  /// UpdateExtract(), then blend i.
  bool UpdateBlend(int i = 0);

  /// K, once Build() has read the base mesh (0 before, and for a .mimesh source).
  int GetNumberOfInputs() const { return static_cast<int>(this->Partitions.size()); }
  vtkMIMeshBaseMeshReader* GetBaseReader() { return this->Base; }
  ///@{
  /// Branch k's stages (null, with an error, for an input that does not exist).
  vtkMIMeshReader* GetInputReader(int k);
  vtkMIMeshPatchPartition* GetPartition(int k);
  vtkMIMeshParameterize* GetParameterization(int k);
  ///@}
  /// The end of branch k: the parameterized cut mesh (null, with an error, for an input that
  /// does not exist).
  vtkAlgorithmOutput* GetOutputPort(int k);
  /// The fit over all branches (its Level is the fit's parameter).
  vtkMIMeshFit* GetFit() { return this->Fit; }
  ///@{
  /// Whether the correspondence stage (vtkMIMeshOptimizeCorrespondence, beyond the paper)
  /// runs between the fit and what follows, for a MIMesh built from a base file. Default off
  /// (the paper's method alone).
  void SetOptimizeCorrespondence(bool on);
  bool GetOptimizeCorrespondence() const { return this->OptimizeCorrespondence; }
  /// The correspondence stage (its parameters; it runs only when turned on).
  vtkMIMeshOptimizeCorrespondence* GetCorrespondence() { return this->Correspondence; }
  ///@}
  /// The reader of a .mimesh source.
  vtkMIMeshHierarchyReader* GetMIMeshReader() { return this->MIMeshReader; }
  /// The MIMesh: the fit's output port (the correspondence stage's when it is on), or the
  /// .mimesh reader's.
  vtkAlgorithmOutput* GetHierarchyPort();
  /// One level of the MIMesh (its Level, Target, Alignment are the extract's parameters).
  vtkMIMeshExtractLevel* GetExtract() { return this->Extract; }

  ///@{
  /// Blends of the one extract, each with weights of its own (several pictures of one
  /// level share the extract). Default 1; at least 1.
  void SetNumberOfBlends(int n);
  int GetNumberOfBlends() const { return static_cast<int>(this->Blends.size()); }
  vtkMIMeshBlend* GetBlend(int i = 0); // null, with an error, for a blend that does not exist
  ///@}

  /// The interpolation along paths (section 4.2) of the extract's level; it reads the MIMesh
  /// too (the fit's or the .mimesh reader's, as the source is).
  vtkMIMeshInterpolate* GetInterpolate() { return this->Interpolate; }
  /// UpdateExtract(), then the interpolation.
  bool UpdateInterpolate();

  ///@{
  /// The normal-map bake of input k (its Size and Padding are the bake's parameters), once
  /// the branches exist (Build() or BuildInputsFromMIMesh()); UpdateNormalMap(k) updates the
  /// MIMesh, branch k and the bake.
  vtkMIMeshNormalMapBake* GetNormalMapBake(int k); // null, with an error, as GetPartition
  bool UpdateNormalMap(int k);
  ///@}

  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshPipeline();
  ~vtkMIMeshPipeline() override;

  /// Feeds the extract, the interpolation and the bakes from the fit or the .mimesh reader,
  /// as the source asks.
  void ConnectHierarchy();
  /// K branches over base mesh `base` for the input files `files`, made or kept (Build()).
  void MakeBranches(vtkPolyData* base, vtkStringArray* files);
  /// Gives every branch whose copy is older than `base` a new shallow copy of it.
  void ShareBase(vtkPolyData* base);
  /// Whether an observer watches a stage of a branch (or its executive).
  bool BranchesObserved();
  /// Drops the branches and their parameters.
  void ClearBranches();
  /// False with LastError set when a stage has an error.
  bool Succeeded(std::initializer_list<std::string> errors);

  std::string BaseFileName;
  std::string MIMeshFileName;
  std::string LastError;
  vtkSmartPointer<vtkMIMeshBaseMeshReader> Base;
  std::vector<vtkSmartPointer<vtkMIMeshReader>> Readers;
  std::vector<vtkSmartPointer<vtkMIMeshPatchPartition>> Partitions;
  std::vector<vtkSmartPointer<vtkMIMeshParameterize>> Parameterizations;
  // Each branch's producer of the base mesh, and what its copy was made from (the base
  // output and its modification time).
  std::vector<vtkSmartPointer<vtkTrivialProducer>> BaseCopies;
  std::vector<std::pair<vtkPolyData*, vtkMTimeType>> CopiedFrom;
  vtkSmartPointer<vtkPolyData> SharedBase; // keeps the base output CopiedFrom names alive
  std::vector<double> InputTimes;
  bool BranchesRanAtOnce = false;
  vtkSmartPointer<vtkMIMeshFit> Fit;
  vtkSmartPointer<vtkMIMeshOptimizeCorrespondence> Correspondence;
  bool OptimizeCorrespondence = false;
  vtkSmartPointer<vtkMIMeshHierarchyReader> MIMeshReader;
  vtkSmartPointer<vtkMIMeshExtractLevel> Extract;
  std::vector<vtkSmartPointer<vtkMIMeshBlend>> Blends;
  vtkSmartPointer<vtkMIMeshInterpolate> Interpolate;
  std::vector<vtkSmartPointer<vtkMIMeshNormalMapBake>> Bakes;
  vtkSmartPointer<vtkMIMeshHierarchyBaseMesh> MIMeshBase;
  bool BranchesFromMIMesh = false;

private:
  vtkMIMeshPipeline(const vtkMIMeshPipeline&) = delete;
  void operator=(const vtkMIMeshPipeline&) = delete;
};

#endif
