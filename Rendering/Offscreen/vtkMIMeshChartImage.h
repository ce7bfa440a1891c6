/**
 * @class   vtkMIMeshChartImage
 * @brief   plots the columns of a table against one of them, offscreen, into an image
 *
 * Input port 0: one or more vtkTable (repeatable). In each, column XColumn gives the x
 * values; every other numeric column becomes one line with markers, named by its column in
 * the legend. Axes can be
 * logarithmic (LogX, LogY), which suits error against face count. Rendered with VTK's
 * charts (vtkChartXY in a vtkContextActor) through vtkMIMeshOffscreenRenderWindow, so no
 * display is needed; the output is a Width x Height RGB vtkImageData (write it with
 * vtkMIMeshPNGWriter). A missing input, a missing x column or a table with fewer than
 * one other numeric column fails the execution with one error.
 *
 * @sa vtkMIMeshPNGWriter vtkMIMeshOffscreenRenderWindow vtkMIMeshSurfaceDistance
 */
#ifndef vtkMIMeshChartImage_h
#define vtkMIMeshChartImage_h

#include "MIMeshRenderingOffscreenModule.h" // for export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // for the cached window

#include <string> // for std::string

class vtkMIMeshOffscreenRenderWindow;

class MIMESHRENDERINGOFFSCREEN_EXPORT vtkMIMeshChartImage : public vtkImageAlgorithm
{
public:
  /// 800 x 600, no XColumn (set one: an execution needs it), no titles, linear axes.
  static vtkMIMeshChartImage* New();
  vtkTypeMacro(vtkMIMeshChartImage, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Image size in pixels, each clamped to [16, 8192]. Default 800 x 600.
  vtkSetClampMacro(Width, int, 16, 8192);
  vtkGetMacro(Width, int);
  vtkSetClampMacro(Height, int, 16, 8192);
  vtkGetMacro(Height, int);
  ///@}

  ///@{
  /// The name of the column that holds the x values, in every table. Default empty.
  vtkSetStdStringFromCharMacro(XColumn);
  vtkGetCharFromStdStringMacro(XColumn);
  ///@}

  ///@{
  /// The chart's title. Default empty.
  vtkSetStdStringFromCharMacro(Title);
  vtkGetCharFromStdStringMacro(Title);
  ///@}

  ///@{
  /// The x axis's title. Default empty.
  vtkSetStdStringFromCharMacro(XTitle);
  vtkGetCharFromStdStringMacro(XTitle);
  ///@}

  ///@{
  /// The y axis's title. Default empty.
  vtkSetStdStringFromCharMacro(YTitle);
  vtkGetCharFromStdStringMacro(YTitle);
  ///@}

  ///@{
  /// Logarithmic x axis. Default off.
  vtkSetMacro(LogX, vtkTypeBool);
  vtkGetMacro(LogX, vtkTypeBool);
  vtkBooleanMacro(LogX, vtkTypeBool);
  ///@}

  ///@{
  /// Logarithmic y axis. Default off.
  vtkSetMacro(LogY, vtkTypeBool);
  vtkGetMacro(LogY, vtkTypeBool);
  vtkBooleanMacro(LogY, vtkTypeBool);
  ///@}

  /// The message of the last failed execution, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshChartImage();
  ~vtkMIMeshChartImage() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Width = 800;
  int Height = 600;
  std::string XColumn;
  std::string Title;
  std::string XTitle;
  std::string YTitle;
  vtkTypeBool LogX = 0;
  vtkTypeBool LogY = 0;
  std::string LastError;
  vtkSmartPointer<vtkMIMeshOffscreenRenderWindow> Window;

private:
  vtkMIMeshChartImage(const vtkMIMeshChartImage&) = delete;
  void operator=(const vtkMIMeshChartImage&) = delete;
};

#endif
