/**
 * @class   vtkMIMeshErrorTable
 * @brief   the error of a MIMesh's levels against its inputs (the paper's Table 1), next to a
 *          quadric decimation with as many faces, as a vtkTable
 *
 * Input port 0: a MIMesh (vtkMIMeshHierarchy: vtkMIMeshFit's output, or
 * vtkMIMeshHierarchyReader's; vtkMIMeshPipeline::GetHierarchyPort()). Input port 1
 * (repeatable): the K input meshes S^0..S^{K-1} it was fitted to, in order (for a pipeline
 * built from a base file, its input readers; for a .mimesh file, readers of the files its
 * field data InputFiles names).
 *
 * For every input k and every level L asked for (Level; default every level 0..the deepest
 * level, each a conforming cut for an adaptive MIMesh; or the leaves, with Leaves), the filter:
 *
 * 1. extracts M^L on input k (vtkMIMeshExtractLevel, Target k, no alignment, Leaves as set);
 * 2. measures it against S^k with vtkMIMeshSurfaceDistance (Metro-style: vertices, edges and
 *    faces of both surfaces sampled, exact closest points, both directions; SamplesFactor is
 *    passed on): the symmetric RMS and max (Hausdorff) distance in % of the diagonal of S^k's
 *    bounding box, and the number of folded faces. One distance filter per input, so S^k's
 *    search tree is built once for all its levels;
 * 3. unless CompareWithDecimation is off, and only where M^L has fewer faces than S^k,
 *    decimates S^k to M^L's face count (vtkQuadricDecimation, TargetReduction
 *    1 - faces(M^L) / faces(S^k)) and measures that decimation against S^k the same way:
 *    the reference a MIMesh level is judged by.
 *
 * Output: a vtkTable with one row per input and level, input-major (the rows of input 0 for
 * each level ascending, then input 1, ...), and the columns (names from the static methods
 * below):
 *
 * | column              | type              | meaning                                            |
 * |---------------------|-------------------|----------------------------------------------------|
 * | Input               | vtkIntArray       | k                                                  |
 * | Level               | vtkIntArray       | L                                                  |
 * | InputFaces          | vtkIdTypeArray    | triangles of S^k                                   |
 * | Faces               | vtkIdTypeArray    | triangles of M^L                                   |
 * | RMSPercent          | vtkDoubleArray    | RMS distance M^L <-> S^k, % of S^k's diagonal      |
 * | MaxPercent          | vtkDoubleArray    | max (Hausdorff) distance, % of S^k's diagonal      |
 * | FoldedFaces         | vtkIdTypeArray    | faces of M^L folded over S^k                       |
 * | DecimatedFaces      | vtkIdTypeArray    | triangles of the decimation; 0 where there is none |
 * | DecimatedRMSPercent | vtkDoubleArray    | its RMS distance to S^k; NaN where there is none   |
 * | DecimatedMaxPercent | vtkDoubleArray    | its max distance to S^k; NaN where there is none   |
 *
 * Every value is a plain number (a JSON report is one field per column). GetConvention()
 * says in one sentence how they were measured.
 *
 * A refusal (no MIMesh, a number of meshes that is not the MIMesh's K, a level that was not
 * built, a mesh the distance filter refuses) is one error, the failing stage's own message
 * (also GetLastError()), and an empty table. An aborted execution empties the table without
 * an error.
 *
 * @sa vtkMIMeshSurfaceDistance vtkMIMeshExtractLevel vtkMIMeshPipeline vtkQuadricDecimation
 */
#ifndef vtkMIMeshErrorTable_h
#define vtkMIMeshErrorTable_h

#include "MIMeshFiltersPipelineModule.h" // for export macro
#include "vtkTableAlgorithm.h"

#include <string> // for std::string

class MIMESHFILTERSPIPELINE_EXPORT vtkMIMeshErrorTable : public vtkTableAlgorithm
{
public:
  /// Level -1 (every level), CompareWithDecimation on, SamplesFactor 10.
  static vtkMIMeshErrorTable* New();
  vtkTypeMacro(vtkMIMeshErrorTable, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The MIMesh (a vtkMIMeshHierarchy) on port 0.
  void SetMIMeshConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  /// One input mesh S^k on port 1, in order k = 0, 1, ...
  void AddMeshConnection(vtkAlgorithmOutput* output) { this->AddInputConnection(1, output); }
  ///@}

  ///@{
  /// The level measured, or -1 for every level 0..the MIMesh's deepest level. Default -1;
  /// clamped to [-1, VTK_INT_MAX] (a level beyond the deepest one is refused).
  vtkSetClampMacro(Level, int, -1, VTK_INT_MAX);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /// Measure the leaves (the adaptive mesh of a local fit, vtkMIMeshExtractLevel's Leaves: the
  /// deepest cut, one row per input) instead of Level. Default off.
  vtkSetMacro(Leaves, vtkTypeBool);
  vtkGetMacro(Leaves, vtkTypeBool);
  vtkBooleanMacro(Leaves, vtkTypeBool);
  ///@}

  ///@{
  /// Measure a quadric decimation of each input with as many faces as each level, where the
  /// level has fewer faces than the input. Default on.
  vtkSetMacro(CompareWithDecimation, vtkTypeBool);
  vtkGetMacro(CompareWithDecimation, vtkTypeBool);
  vtkBooleanMacro(CompareWithDecimation, vtkTypeBool);
  ///@}

  ///@{
  /// vtkMIMeshSurfaceDistance's SamplesFactor: area samples per direction =
  /// ceil(SamplesFactor * max(face counts)). Default 10 (Metro's); clamped to [0.01, 10000].
  vtkSetClampMacro(SamplesFactor, double, 0.01, 10000.0);
  vtkGetMacro(SamplesFactor, double);
  ///@}

  /// How the values were measured, in one sentence (with the SamplesFactor).
  std::string GetConvention() const;

  ///@{
  /// The names of the output's columns (see the table above).
  static const char* InputColumnName() { return "Input"; }
  static const char* LevelColumnName() { return "Level"; }
  static const char* InputFacesColumnName() { return "InputFaces"; }
  static const char* FacesColumnName() { return "Faces"; }
  static const char* RMSPercentColumnName() { return "RMSPercent"; }
  static const char* MaxPercentColumnName() { return "MaxPercent"; }
  static const char* FoldedFacesColumnName() { return "FoldedFaces"; }
  static const char* DecimatedFacesColumnName() { return "DecimatedFaces"; }
  static const char* DecimatedRMSPercentColumnName() { return "DecimatedRMSPercent"; }
  static const char* DecimatedMaxPercentColumnName() { return "DecimatedMaxPercent"; }
  ///@}

  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshErrorTable();
  ~vtkMIMeshErrorTable() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Level;
  vtkTypeBool Leaves;
  vtkTypeBool CompareWithDecimation;
  double SamplesFactor;
  std::string LastError;

private:
  vtkMIMeshErrorTable(const vtkMIMeshErrorTable&) = delete;
  void operator=(const vtkMIMeshErrorTable&) = delete;
};

#endif
