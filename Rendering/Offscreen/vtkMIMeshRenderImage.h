/**
 * @class   vtkMIMeshRenderImage
 * @brief   renders surfaces offscreen into an image, as a pipeline stage
 *
 * Input port 0 takes one or more vtkPolyData (repeatable). Each becomes an actor: faces
 * are shaded (with the RGB(A) point or cell scalars "Colors" when present, else one colour
 * per patch when the cells carry vtkMIMeshArrayNames::PatchId() and ColorByPatch is on, else
 * Color; with a checkerboard texture, one square per unit, when the points carry texture
 * coordinates other than vtkMIMeshExtractLevel's atlas coordinates);
 * input port 1 (optional, repeatable) takes object-space normal maps (vtkMIMeshNormalMapBake,
 * or a blend of them, vtkMIMeshNormalMapBlend): map i shades surface i where that surface has
 * texture coordinates (its atlas coordinates): a shader replacement on VTK's OpenGL mapper
 * takes each fragment's normal from the map (bilinear lookup, into view coordinates by the
 * mapper's normal matrix) instead of the interpolated vertex normal (paper section 4.1,
 * Fig. 9). Where the surface carries its points' base faces and the atlas layout (as
 * vtkMIMeshExtractLevel's atlas output does), each lookup is kept in its own face's atlas
 * triangle (its negative barycentric coordinates there clamped to 0): a face much thinner on the
 * screen than in the atlas would otherwise sample other faces' texels at some pixels;
 * an input of lines only is drawn as dark lines LineWidth pixels wide; an input of vertices
 * only (markers, such as vtkMIMeshSuggestLandmarks' landmarks) as spheres of MarkerRadius
 * times the framed box's diagonal, coloured by its RGB point array "Colors" (else red),
 * each with the text of its string point array "Labels" (if it has one) beside it where
 * the sphere is seen (not behind a surface). The camera looks at
 * the bounds of all inputs from the direction given by Azimuth and Elevation (degrees, from
 * VTK's default view down -z with y up). The output is a Width x Height RGB vtkImageData,
 * rendered through vtkMIMeshOffscreenRenderWindow (OSMesa, no X display needed); the window
 * is kept between executions, so re-rendering with a new camera is cheap.
 *
 * If rendering is impossible (see vtkMIMeshOffscreenRenderWindow) the execution fails
 * with that window's one error.
 *
 * @sa vtkMIMeshBlend vtkMIMeshExtractLevel vtkMIMeshParameterCheckerboard (stages before)
 * vtkMIMeshNormalMapBake vtkMIMeshNormalMapBlend
 * vtkMIMeshPNGWriter (the stage after) vtkMIMeshOffscreenRenderWindow vtkMIMeshImageCompare
 */
#ifndef vtkMIMeshRenderImage_h
#define vtkMIMeshRenderImage_h

#include "MIMeshRenderingOffscreenModule.h" // for export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // for the cached window

#include <string> // for std::string

class vtkMIMeshOffscreenRenderWindow;

class MIMESHRENDERINGOFFSCREEN_EXPORT vtkMIMeshRenderImage : public vtkImageAlgorithm
{
public:
  /// 800 x 600, azimuth 30, elevation 15, colour (0.82, 0.72, 0.58), white background,
  /// line width 3.
  static vtkMIMeshRenderImage* New();
  vtkTypeMacro(vtkMIMeshRenderImage, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Image size in pixels, each clamped to [1, 8192]. Default 800 x 600.
  vtkSetClampMacro(Width, int, 1, 8192);
  vtkGetMacro(Width, int);
  vtkSetClampMacro(Height, int, 1, 8192);
  vtkGetMacro(Height, int);
  ///@}

  ///@{
  /// View direction: the rotation about the view-up axis, in degrees, applied to VTK's
  /// default camera (see the class doc). Default 30.
  vtkSetMacro(Azimuth, double);
  vtkGetMacro(Azimuth, double);
  ///@}

  ///@{
  /// View direction: the rotation up from the horizontal, in degrees, clamped to [-89, 89],
  /// applied after Azimuth. Default 15.
  vtkSetClampMacro(Elevation, double, -89.0, 89.0);
  vtkGetMacro(Elevation, double);
  ///@}

  ///@{
  /// Surface colour where an input has neither "Colors" nor PatchId: RGB, each in [0, 1].
  /// Default (0.82, 0.72, 0.58).
  vtkSetVector3Macro(Color, double);
  vtkGetVector3Macro(Color, double);
  ///@}

  ///@{
  /// Background colour: RGB, each in [0, 1]. Default white (1, 1, 1).
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  ///@{
  /// Width of lines (curves) in pixels, clamped to [0.5, 20]. Default 3.
  vtkSetClampMacro(LineWidth, double, 0.5, 20.0);
  vtkGetMacro(LineWidth, double);
  ///@}

  ///@{
  /// Radius of the markers (inputs of vertices only), as a fraction of the framed box's
  /// diagonal, clamped to [0.001, 0.2]. Default 0.012.
  vtkSetClampMacro(MarkerRadius, double, 0.001, 0.2);
  vtkGetMacro(MarkerRadius, double);
  ///@}

  ///@{
  /// Draw the surfaces' edges (dark, one pixel): the faces of a MIMesh level, where the local
  /// fitting refined. Default off.
  vtkSetMacro(EdgeVisibility, vtkTypeBool);
  vtkGetMacro(EdgeVisibility, vtkTypeBool);
  vtkBooleanMacro(EdgeVisibility, vtkTypeBool);
  ///@}

  ///@{
  /// Colour the faces by their PatchId (when they have one). Off: Color, plain shading for
  /// judging a shape. Default on.
  vtkSetMacro(ColorByPatch, vtkTypeBool);
  vtkGetMacro(ColorByPatch, vtkTypeBool);
  vtkBooleanMacro(ColorByPatch, vtkTypeBool);
  ///@}

  ///@{
  /// Colour the faces marked in the cell array vtkMIMeshSurfaceDistance::FoldedArrayName()
  /// ("FoldedFace", 1 on a face folded over on its input) red, the others Color; takes
  /// precedence over ColorByPatch for an input with that array. Default off.
  vtkSetMacro(ColorByFolds, vtkTypeBool);
  vtkGetMacro(ColorByFolds, vtkTypeBool);
  vtkBooleanMacro(ColorByFolds, vtkTypeBool);
  ///@}

  ///@{
  /// The direction that is up in the picture (any non-zero vector, in the data's frame), about
  /// which Azimuth turns; the camera starts looking at the data from the axis most nearly
  /// perpendicular to it (+z for the default). A z-up mesh stands with (0, 0, 1). Default
  /// (0, 1, 0), VTK's.
  vtkSetVector3Macro(ViewUp, double);
  vtkGetVector3Macro(ViewUp, double);
  ///@}

  ///@{
  /// The bounds the camera frames (xmin, xmax, ymin, ymax, zmin, zmax, in the data's units),
  /// so that renderings of different meshes share one camera; an empty box (xmin > xmax)
  /// frames the inputs' own bounds. Default empty.
  vtkSetVector6Macro(FrameBounds, double);
  vtkGetVector6Macro(FrameBounds, double);
  ///@}

  /// The message of the last failed execution, or empty.
  std::string GetLastError() const { return this->LastError; }

  /// The window used (created on first execution), for its renderer string.
  vtkMIMeshOffscreenRenderWindow* GetRenderWindow();

protected:
  vtkMIMeshRenderImage();
  ~vtkMIMeshRenderImage() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Each map on port 1 is a texture, needed whole whatever the picture's size.
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Width;
  int Height;
  double Azimuth;
  double Elevation;
  vtkTypeBool EdgeVisibility = 0;
  vtkTypeBool ColorByPatch = 1;
  vtkTypeBool ColorByFolds = 0;
  double Color[3];
  double Background[3];
  double LineWidth;
  double MarkerRadius = 0.012;
  double FrameBounds[6];
  double ViewUp[3] = { 0.0, 1.0, 0.0 };
  std::string LastError;
  vtkSmartPointer<vtkMIMeshOffscreenRenderWindow> Window;

private:
  vtkMIMeshRenderImage(const vtkMIMeshRenderImage&) = delete;
  void operator=(const vtkMIMeshRenderImage&) = delete;
};

#endif
