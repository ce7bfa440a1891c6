/**
 * @class   vtkMIMeshInterpolate
 * @brief   in-betweens along interpolation paths: base vertices on cubic Bezier curves, finer
 *          vertices following through their detail coefficients (paper section 4.2, Fig. 10)
 *
 * Input 0: a level of a MIMesh as vtkMIMeshExtractLevel writes it (the Position(k) arrays, all
 * vtkDoubleArray or all vtkFloatArray, and HierarchyVertex); the level or the leaves, and the
 * alignment, are the extract's. Input 1 (SetHierarchyConnection): the MIMesh itself
 * (vtkMIMeshHierarchy), for the two parents of each vertex. Output: the same mesh (cells and
 * every array passed, PositionInput dropped) with the in-between's points, of the positions'
 * type.
 *
 * A morph runs through a key sequence of targets (Keys, default 0 -> 1; a -> b -> c ... for
 * K > 2), one leg between each two keys, each with its path set (SetPaths; none: straight
 * paths); Time in [0, 1] runs over the whole sequence, each leg taking an equal share. On leg
 * a -> b at leg time t:
 *
 * 1. each base vertex moves along its path (vtkMIMeshPathSet): B(t) = (1 - t) a + t b + O(t),
 *    O(t) = 3 (1 - t)^2 t c1 + 3 (1 - t) t^2 c2 for its control offsets c1, c2;
 * 2. each finer vertex follows through eq. (5): its parents at time t plus its detail
 *    coefficient interpolated between the two targets,
 *        p(t) = 1/2 (p_s(t) + p_e(t)) + (1 - t) D^a + t D^b.
 *
 * In world coordinates that recursion is linear, and (1 - t) p^a + t p^b satisfies it with
 * O = 0, so it is computed as its two parts: the straight blend, the same operations as
 * vtkMIMeshBlend's eq. (6) with weights (1 - t, t) on a and b, plus the base offsets carried
 * down by eq. (5) with no details (O_v = 1/2 (O_s + O_e)). Hence an unedited path set gives
 * eq. (6) bit for bit (the offsets are not even computed), an edit of a few base vertices moves
 * only the in-betweens (O vanishes at t = 0 and 1) and only over the base faces around those
 * vertices (the offsets carried down are the base offsets' barycentric interpolation), with the
 * details carried along at every level.
 *
 * DetailsFrame LOCAL_FRAMES (beyond the paper) expresses each detail in a frame of its parent
 * edge (the edge's direction, the normal of the two faces on it, their cross product;
 * vtkMIMeshDetails::EdgeFrame) on each target, interpolates those coordinates, and turns them
 * back with the frame of the in-between's parent edge at time t, coarse to fine, so that a part
 * that rotates between the targets carries its details round instead of shrinking them; the
 * ends (t = 0, 1) are the targets to rounding, not bit for bit. Where a frame is degenerate the
 * world details are interpolated for that vertex.
 *
 * Output 1: the edited paths of the current leg (Fig. 10's black lines), one polyline of
 * PathSamples points per edited base vertex from its position on a to that on b, cell data
 * HierarchyVertex naming the vertex; empty when no path of the leg is edited.
 *
 * Refusals (one error naming the defect, also GetLastError, and an empty output): no
 * hierarchy; an input that is no extracted level; fewer than 2 keys or a key that is no input
 * of the MIMesh; a Time that is not in [0, 1]; a path set for another base mesh (its number of
 * base vertices), for other targets than its leg's, or with a control offset that is not
 * finite.
 *
 * Changing Time or a path set re-executes this filter only (nothing upstream); the parent
 * structure of the level's vertices (vtkMIMeshDetails::Refinement) is kept between executions
 * and rebuilt only when the input or the hierarchy changes.
 *
 * @sa vtkMIMeshPathSet vtkMIMeshDetails vtkMIMeshBlend (eq. (6)) vtkMIMeshExtractLevel
 * vtkMIMeshPathReader
 */
#ifndef vtkMIMeshInterpolate_h
#define vtkMIMeshInterpolate_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkMIMeshDetails.h"             // for the cached refinement
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"  // for the path sets
#include "vtkWrappingHints.h" // for VTK_SIZEHINT

#include <algorithm> // for std::max
#include <string>    // for std::string
#include <vector>    // for std::vector

class vtkMIMeshPathSet;

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshInterpolate : public vtkPolyDataAlgorithm
{
public:
  /// Keys 0 -> 1, straight paths, Time 0.
  static vtkMIMeshInterpolate* New();
  vtkTypeMacro(vtkMIMeshInterpolate, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The MIMesh (a vtkMIMeshHierarchy) on input port 1.
  void SetHierarchyConnection(vtkAlgorithmOutput* output);

  ///@{
  /// The key sequence: targets (0-based inputs of the MIMesh) the morph runs through, at least
  /// 2. Default 0, 1. Setting keys keeps the path sets of the legs that remain.
  void SetKeys(int n, const int* keys) VTK_SIZEHINT(keys, n);
  int GetNumberOfKeys() const { return static_cast<int>(this->Keys.size()); }
  int GetKey(int i) const;
  /// The number of legs, GetNumberOfKeys() - 1.
  int GetNumberOfLegs() const { return std::max(0, this->GetNumberOfKeys() - 1); }
  ///@}

  ///@{
  /// The path set of leg i (from key i to key i + 1); null: straight paths. Its From and To
  /// must be the leg's keys. Default none.
  void SetPaths(int leg, vtkMIMeshPathSet* paths);
  vtkMIMeshPathSet* GetPaths(int leg) const;
  ///@}

  ///@{
  /// The time along the whole key sequence, in [0, 1] (no unit): leg i covers
  /// [i / legs, (i + 1) / legs]. Default 0. Outside [0, 1] the execution is refused.
  vtkSetMacro(Time, double);
  vtkGetMacro(Time, double);
  ///@}

  enum DetailsFrameType
  {
    WORLD_FRAMES = 0, ///< eq. (5) as the paper has it: details in world coordinates
    LOCAL_FRAMES = 1  ///< details in the frame of their parent edge and its faces' normal
  };

  ///@{
  /// The frame the details are interpolated in (see the class doc). Default WORLD_FRAMES.
  vtkSetClampMacro(DetailsFrame, int, WORLD_FRAMES, LOCAL_FRAMES);
  vtkGetMacro(DetailsFrame, int);
  void SetDetailsFrameToWorld() { this->SetDetailsFrame(WORLD_FRAMES); }
  void SetDetailsFrameToLocal() { this->SetDetailsFrame(LOCAL_FRAMES); }
  ///@}

  ///@{
  /// Points per drawn path on output 1, clamped to [2, 1000]. Default 33.
  vtkSetClampMacro(PathSamples, int, 2, 1000);
  vtkGetMacro(PathSamples, int);
  ///@}

  /// The leg and the time within it (in [0, 1]) that Time falls on.
  void GetLegTime(int& leg, double& t) const;

  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }

  /// Includes the path sets' modification times.
  vtkMTimeType GetMTime() override;

protected:
  vtkMIMeshInterpolate();
  ~vtkMIMeshInterpolate() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// LOCAL_FRAMES: the recursion of eq. (5) with each detail turned by its parent edge's frame.
  void MoveWithLocalDetails(vtkDataArray* a, vtkDataArray* b, int from, int to, double t,
    const std::vector<double>& offsets, vtkMTimeType sources, vtkDataArray* moved);

  std::vector<int> Keys;
  std::vector<vtkSmartPointer<vtkMIMeshPathSet>> Paths; // one per leg, may be null
  double Time;
  std::string LastError;

  // The parents of the level's vertices, and the input and hierarchy they were made from.
  vtkMIMeshDetails::Refinement Refinement;
  vtkMTimeType RefinementTime = 0;
  int DetailsFrame;
  int PathSamples = 33;
  // LOCAL_FRAMES: the two targets' details (vtkMIMeshDetails::ToLocalFrames), for the leg and
  // the input they were made from.
  struct LocalDetails
  {
    std::vector<double> LocalA, WorldA, LocalB, WorldB;
    std::vector<char> ValidA, ValidB;
    vtkMTimeType Time = 0;
    int From = -1, To = -1;
  };
  LocalDetails Local;

private:
  vtkMIMeshInterpolate(const vtkMIMeshInterpolate&) = delete;
  void operator=(const vtkMIMeshInterpolate&) = delete;
};

#endif
