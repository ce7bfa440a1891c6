#include "vtkMIMeshChartImage.h"

#include "vtkAutoInit.h"
#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshOffscreenRenderWindow.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"

// The OpenGL implementation of the 2D context and the text renderer, registered here so that
// any program or Python session that uses this class gets them (VTK's autoinit otherwise
// only reaches the executables that ask for it).
VTK_MODULE_INIT(vtkRenderingContextOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);

vtkStandardNewMacro(vtkMIMeshChartImage);

vtkMIMeshChartImage::vtkMIMeshChartImage()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

vtkMIMeshChartImage::~vtkMIMeshChartImage() = default;

int vtkMIMeshChartImage::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

int vtkMIMeshChartImage::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Width - 1, 0, this->Height - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

int vtkMIMeshChartImage::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->LastError.clear();
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  auto fail = [&](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  const int tables = inputVector[0]->GetNumberOfInformationObjects();
  if (tables == 0)
  {
    return fail("no table to plot");
  }
  for (int i = 0; i < tables; ++i)
  {
    vtkTable* table = vtkTable::GetData(inputVector[0], i);
    if (!table || !vtkDataArray::SafeDownCast(table->GetColumnByName(this->XColumn.c_str())))
    {
      return fail(
        "table " + std::to_string(i) + " has no numeric column '" + this->XColumn + "' for x");
    }
  }
  // A few distinct colours (Okabe-Ito), cycled.
  static const unsigned char colors[][3] = { { 0, 114, 178 }, { 213, 94, 0 }, { 0, 158, 115 },
    { 204, 121, 167 }, { 230, 159, 0 }, { 86, 180, 233 }, { 0, 0, 0 } };
  vtkNew<vtkChartXY> chart;
  chart->SetTitle(this->Title);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(this->XTitle);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(this->YTitle);
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(this->LogX != 0);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(this->LogY != 0);
  int lines = 0;
  for (int i = 0; i < tables; ++i)
  {
    vtkTable* table = vtkTable::GetData(inputVector[0], i);
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      vtkAbstractArray* column = table->GetColumn(c);
      if (!vtkDataArray::SafeDownCast(column) || !column->GetName() ||
          this->XColumn == column->GetName())
      {
        continue;
      }
      vtkPlot* line = chart->AddPlot(vtkChart::LINE);
      line->SetInputData(table, this->XColumn, column->GetName());
      const unsigned char* rgb = colors[lines % 7];
      line->SetColor(rgb[0], rgb[1], rgb[2], 255);
      line->SetWidth(2.0);
      if (auto* points = vtkPlotPoints::SafeDownCast(line))
      {
        points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      }
      ++lines;
    }
  }
  if (lines == 0)
  {
    return fail("the table has no numeric column to plot against '" + this->XColumn + "'");
  }
  vtkNew<vtkContextActor> actor;
  actor->GetScene()->AddItem(chart);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  if (!this->Window)
  {
    this->Window = vtkSmartPointer<vtkMIMeshOffscreenRenderWindow>::New();
  }
  if (!this->Window->RenderImage(renderer, this->Width, this->Height, output))
  {
    return fail(this->Window->GetLastError());
  }
  return 1;
}

void vtkMIMeshChartImage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Width << " x " << this->Height << "\n";
  os << indent << "XColumn: " << this->XColumn << "\n";
  os << indent << "LogX, LogY: " << this->LogX << ", " << this->LogY << "\n";
}
