/**
 * @class   vtkMIMeshPartitionPipeline
 * @brief   the one wiring of the partition stages, used by the command line, tests and Python
 *
 * From a base-mesh file it builds, for each input k:
 * vtkMIMeshReader(S^k) -> vtkMIMeshPatchPartition(k) -> vtkMIMeshParameterize, both also fed
 * by vtkMIMeshBaseMeshReader, as a demand-driven pipeline: Update() runs what is out of date,
 * and each stage stays reachable (GetPartition(k), GetParameterization(k)) for its parameters
 * and results. Then one vtkMIMeshFit (GetFit(); its Level is the fit's parameter) takes the
 * base mesh and every branch and makes the MIMesh: UpdateFit() runs the whole chain.
 */
#ifndef vtkMIMeshPartitionPipeline_h
#define vtkMIMeshPartitionPipeline_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <string> // for std::string
#include <vector> // for std::vector

#include "vtkMIMeshBaseMeshReader.h" // for the stages
#include "vtkMIMeshFit.h"            // for the stages
#include "vtkMIMeshParameterize.h"   // for the stages
#include "vtkMIMeshPatchPartition.h" // for the stages
#include "vtkMIMeshReader.h"         // for the stages

class vtkAlgorithmOutput;

class MIMESHIOCORE_EXPORT vtkMIMeshPartitionPipeline : public vtkObject
{
public:
  static vtkMIMeshPartitionPipeline* New();
  vtkTypeMacro(vtkMIMeshPartitionPipeline, vtkObject);

  ///@{
  /// The base-mesh file; setting it rebuilds the branches on the next Update().
  void SetBaseFileName(const std::string& name);
  std::string GetBaseFileName() const { return this->BaseFileName; }
  ///@}

  /// Reads the base mesh and wires one branch per input, without running them.
  bool Build();
  /// Build(), then updates every branch; false with GetLastError() on the first failure.
  bool Update();
  /// Updates only the branch of input k.
  bool UpdateInput(int k);
  /// Update(), then the fit: false with GetLastError() on the first failure.
  bool UpdateFit();

  int GetNumberOfInputs() const { return static_cast<int>(this->Partitions.size()); }
  vtkMIMeshBaseMeshReader* GetBaseReader() { return this->Base; }
  vtkMIMeshReader* GetInputReader(int k) { return this->Readers[k]; }
  vtkMIMeshPatchPartition* GetPartition(int k) { return this->Partitions[k]; }
  vtkMIMeshParameterize* GetParameterization(int k) { return this->Parameterizations[k]; }
  /// The fit over all branches (wired by Update() or UpdateFit()).
  vtkMIMeshFit* GetFit() { return this->Fit; }
  /// The end of branch k: the parameterized cut mesh.
  vtkAlgorithmOutput* GetOutputPort(int k);
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshPartitionPipeline();
  ~vtkMIMeshPartitionPipeline() override;

  std::string BaseFileName;
  std::string LastError;
  vtkSmartPointer<vtkMIMeshBaseMeshReader> Base;
  std::vector<vtkSmartPointer<vtkMIMeshReader>> Readers;
  std::vector<vtkSmartPointer<vtkMIMeshPatchPartition>> Partitions;
  std::vector<vtkSmartPointer<vtkMIMeshParameterize>> Parameterizations;
  vtkSmartPointer<vtkMIMeshFit> Fit;

private:
  vtkMIMeshPartitionPipeline(const vtkMIMeshPartitionPipeline&) = delete;
  void operator=(const vtkMIMeshPartitionPipeline&) = delete;
};

#endif
