/**
 * @class   vtkMIMeshNormalMapBake
 * @brief   bakes one input's object-space normal map over the MIMesh's atlas (paper §4.1)
 *
 * Input port 0: the MIMesh (vtkMIMeshHierarchy: vtkMIMeshFit's or vtkMIMeshHierarchyReader's
 * output). Input port 1: input S^k parameterized, as vtkMIMeshParameterize writes it (point
 * data BaseFace, BaseCoordinates, CornerId, CurveId; cell data PatchId), k being Input.
 * Input port 2 (optional, and recommended): S^k itself, the mesh the cut mesh was cut from.
 * Output: a Size x Size vtkImageData whose scalars (NormalMap, 3 unsigned chars) are S^k's
 * normals over the MIMesh's parameter domain, laid out by vtkMIMeshTextureAtlas.
 *
 * The filter, after Fig. 8:
 *
 * 1. checks the inputs: a MIMesh, Input one of its inputs, the mesh parameterized over the
 *    MIMesh's base mesh (its patch layout, vtkMIMeshPatchLayout), and each base vertex's
 *    corner point on the mesh where the MIMesh has that vertex on input k (within 1e-6 of the
 *    mesh's bounding-box diagonal): the mesh the MIMesh was fitted to, in the right place;
 * 2. computes a per-vertex normal n for each vertex of the cut mesh: S^k's own vertex normal,
 *    the faces' unit normals weighted by their corner angles (Thürmer and Wüthrich 1998), at
 *    S^k's vertices (the cut mesh's first points, with S^k's ids), and at a point the cut made
 *    on an edge or in a face of S^k, those vertex normals interpolated over the closest
 *    triangle of S^k: the texels then hold S^k's smooth (Phong) normal field exactly where the
 *    parameterization puts it. Without port 2 the angle-weighted normals of the cut mesh
 *    itself: the same at S^k's vertices (a cut splits a corner's angle, not its plane), but
 *    the mean of the two faces' normals at a point on an edge, which shades the patch
 *    boundaries as creases (up to 20-30 degrees off on the quadrupeds);
 * 3. maps every patch triangle, its corners at their (u, v) in the patch's base face, into
 *    that face's atlas triangle, and for every texel whose centre lies in it stores the
 *    barycentric interpolation of its corners' normals, normalized, quantized to
 *    round(255 (n + 1) / 2) per component (AtlasFace records the face). The texel rows are
 *    shared among threads (vtkSMPTools), each row scanning the triangles that cross it;
 * 4. fills the gutters: P + 1 passes of dilation (P the padding used), each giving every empty
 * texel next to a filled one (8-neighbourhood) the normalized mean of those neighbours' normals, so
 *    that the 2 P texels between neighbouring triangles are filled from both sides and
 *    bilinear lookups near a seam read their own face's normals.
 *
 * 5. (Space TANGENT only, before step 4) turns every interpolated texel's normal n into the
 *    frame of level Level of the MIMesh on input k at that texel: the level as
 *    vtkMIMeshExtractLevel extracts it (Level, Target k, AtlasCoordinates for this Size and
 *    Padding), its normals those of vtkMIMeshBlend at the weights e_k (welded across the
 *    seams, as vtkMIMeshRenderImage draws it), its tangents vtkPolyDataTangents' (dP/ds
 *    averaged at each point); both are interpolated over the level's triangles in the atlas
 *    and normalized, T made perpendicular to N, and the bitangent B = N x T (the atlas keeps
 *    the faces' orientation, so glTF's tangent w is +1). The texel stores (n . T, n . B,
 *    n . N), encoded as in step 3: glTF's normalTexture convention (MikkTSpace-like: +X along
 *    increasing s, +Y along increasing t, up in the image as VTK stores it with row 0 at the
 *    bottom, RGB = (n + 1) / 2; a viewer decodes n = x T + y B + z N). A texel that no
 *    triangle of the level covers gets (0, 0, 1) (GetUncoveredFraction). GetTangentLevel()
 *    is that level with its Normals, Tangents and TCoords: the mesh to export with the map.
 *    Field data TangentSpaceLevel holds Level.
 *
 * Unused texels (empty cells, beyond the gutters) stay (0, 0, 0). Field data: InputIndex (k)
 * and AtlasLayout. Progress is reported every 64 rows and GetAbortExecute honoured (an
 * aborted bake has an empty output and no error).
 *
 * Object space (the default): one map serves every level of the MIMesh (vtkMIMeshExtractLevel's
 * atlas coordinates), and the maps of the K inputs blend linearly (normalize after
 * blending).
 *
 * Refusals (one error, also GetLastError(), and an empty output): no MIMesh; Input not one
 * of its inputs; no mesh on port 1 or one that is not parameterized over the MIMesh's base
 * mesh; a corner elsewhere than the MIMesh's; a mesh on port 2 whose points are not the cut
 * mesh's first points; a Size the atlas refuses
 * (vtkMIMeshTextureAtlas::Check: under 64, or too small for the base faces); for a
 * tangent-space map, a Level the MIMesh does not have.
 *
 * @sa vtkMIMeshTextureAtlas vtkMIMeshParameterize vtkMIMeshFit vtkMIMeshExtractLevel
 * vtkMIMeshArrayNames
 */
#ifndef vtkMIMeshNormalMapBake_h
#define vtkMIMeshNormalMapBake_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkImageAlgorithm.h"
#include "vtkPolyData.h"     // for the tangent-space level
#include "vtkSmartPointer.h" // for the tangent-space level

#include <string> // for std::string

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshNormalMapBake : public vtkImageAlgorithm
{
public:
  /// Size 512, Padding 0 (automatic), Input 0, Space OBJECT, Level 0.
  static vtkMIMeshNormalMapBake* New();
  vtkTypeMacro(vtkMIMeshNormalMapBake, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The MIMesh on port 0, the parameterized input S^k (its cut mesh) on port 1.
  void SetMIMeshConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetParameterizationConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }
  /// The input mesh S^k on port 2 (optional: see step 2 of the class doc).
  void SetInputMeshConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  ///@}

  ///@{
  /// The map's width and height in texels (at least 64; a smaller one is refused at
  /// execution). Default 512.
  vtkSetMacro(Size, int);
  vtkGetMacro(Size, int);
  ///@}

  ///@{
  /// The atlas padding in texels (vtkMIMeshTextureAtlas), clamped to [0, 16]; 0 is the
  /// atlas's automatic padding (2 texels from a Size of 128, else 1). Default 0.
  vtkSetClampMacro(Padding, int, 0, 16);
  vtkGetMacro(Padding, int);
  ///@}

  ///@{
  /// Which input k of the MIMesh the mesh on port 1 is (0-based). Default 0.
  vtkSetClampMacro(Input, int, 0, VTK_INT_MAX);
  vtkGetMacro(Input, int);
  ///@}

  /// What the map's normals are relative to: object space (one map serves every level and the
  /// maps blend) or the tangent space of one level (step 5; what glTF's normalTexture and
  /// VTK's PBR normal texture expect).
  enum Spaces
  {
    OBJECT = 0,
    TANGENT = 1
  };

  ///@{
  /// OBJECT or TANGENT. Default OBJECT.
  vtkSetClampMacro(Space, int, OBJECT, TANGENT);
  vtkGetMacro(Space, int);
  void SetSpaceToObject() { this->SetSpace(OBJECT); }
  void SetSpaceToTangent() { this->SetSpace(TANGENT); }
  ///@}

  ///@{
  /// For Space TANGENT: the level L whose frames the normals are relative to (a level the
  /// MIMesh has; else refused at execution). Default 0.
  vtkSetClampMacro(Level, int, 0, VTK_INT_MAX);
  vtkGetMacro(Level, int);
  ///@}

  /// Of the last tangent-space bake: level Level on input k with its Normals, Tangents and
  /// atlas TCoords (step 5); null after an object-space bake.
  vtkPolyData* GetTangentLevel() { return this->TangentLevel; }

  ///@{
  /// Of the last bake: the fraction of the texels interpolated from a triangle, and of those
  /// the gutters filled; of a tangent-space bake, the fraction of the texels interpolated that
  /// no triangle of the level covers (step 5).
  double GetInterpolatedFraction() const { return this->InterpolatedFraction; }
  double GetGutterFraction() const { return this->GutterFraction; }
  double GetUncoveredFraction() const { return this->UncoveredFraction; }
  ///@}

  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshNormalMapBake();
  ~vtkMIMeshNormalMapBake() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Size = 512;
  int Padding = 0;
  int Input = 0;
  int Space = OBJECT;
  int Level = 0;
  double InterpolatedFraction = 0.0;
  double GutterFraction = 0.0;
  double UncoveredFraction = 0.0;
  vtkSmartPointer<vtkPolyData> TangentLevel;
  std::string LastError;

private:
  vtkMIMeshNormalMapBake(const vtkMIMeshNormalMapBake&) = delete;
  void operator=(const vtkMIMeshNormalMapBake&) = delete;
};

#endif
