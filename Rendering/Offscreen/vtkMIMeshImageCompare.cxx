#include "vtkMIMeshImageCompare.h"

#include "vtkImageData.h"
#include "vtkMIMeshPNGWriter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkMIMeshImageCompare);

namespace
{
bool WritePNG(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkMIMeshPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  return writer->Write() == 1;
}
} // namespace

vtkMIMeshImageCompare::vtkMIMeshImageCompare()
  : BaselineDirectory(nullptr)
  , OutputDirectory(nullptr)
  , PixelTolerance(32)
  , Threshold(0.01)
  , DifferingFraction(0.0)
  , MaximumDifference(0)
{
}

vtkMIMeshImageCompare::~vtkMIMeshImageCompare()
{
  this->SetBaselineDirectory(nullptr);
  this->SetOutputDirectory(nullptr);
}

int vtkMIMeshImageCompare::Compare(vtkImageData* image, const char* name)
{
  this->DifferingFraction = 1.0;
  this->MaximumDifference = 255;
  const std::string baseDir = this->BaselineDirectory ? this->BaselineDirectory : ".";
  const std::string outDir = this->OutputDirectory ? this->OutputDirectory : ".";
  const std::string baseline = baseDir + "/" + name + ".png";
  const std::string rendered = outDir + "/" + name + ".png";
  const std::string difference = outDir + "/" + name + ".diff.png";
  auto* pixels = image ? vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars()) : nullptr;
  if (!pixels || pixels->GetNumberOfComponents() < 3)
  {
    this->Message = std::string(name) + ": no 8-bit RGB image to compare";
    return 0;
  }

  const char* update = std::getenv("MIMESH_UPDATE_BASELINES");
  if (update && std::string(update) == "1")
  {
    const bool ok = WritePNG(image, baseline);
    this->Message = std::string(name) + (ok ? ": baseline written to " : ": cannot write baseline ") + baseline;
    this->DifferingFraction = 0.0;
    this->MaximumDifference = 0;
    return ok ? 1 : 0;
  }

  if (!std::ifstream(baseline).good())
  {
    WritePNG(image, rendered);
    this->Message = std::string(name) + ": no baseline " + baseline + "; the rendering is " + rendered +
      " (run the test with MIMESH_UPDATE_BASELINES=1 to make it the baseline)";
    return 0;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  vtkImageData* base = reader->GetOutput();
  auto* basePixels = vtkUnsignedCharArray::SafeDownCast(base->GetPointData()->GetScalars());
  int dims[3], baseDims[3];
  image->GetDimensions(dims);
  base->GetDimensions(baseDims);
  if (!basePixels || basePixels->GetNumberOfComponents() < 3 || dims[0] != baseDims[0] ||
    dims[1] != baseDims[1])
  {
    WritePNG(image, rendered);
    std::ostringstream s;
    s << name << ": the rendering is " << dims[0] << "x" << dims[1] << ", the baseline " << baseline
      << " is " << baseDims[0] << "x" << baseDims[1] << "; the rendering is " << rendered;
    this->Message = s.str();
    return 0;
  }

  const vtkIdType n = pixels->GetNumberOfTuples();
  const int c = pixels->GetNumberOfComponents(), bc = basePixels->GetNumberOfComponents();
  const unsigned char* a = pixels->GetPointer(0);
  const unsigned char* b = basePixels->GetPointer(0);
  vtkNew<vtkImageData> diff;
  diff->SetDimensions(dims[0], dims[1], 1);
  diff->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  unsigned char* d = static_cast<unsigned char*>(diff->GetScalarPointer());
  vtkIdType differing = 0;
  int maximum = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    int worst = 0;
    for (int ch = 0; ch < 3; ++ch)
    {
      const int delta = std::abs(int(a[i * c + ch]) - int(b[i * bc + ch]));
      worst = std::max(worst, delta);
      d[i * 3 + ch] = static_cast<unsigned char>(std::min(255, 4 * delta));
    }
    maximum = std::max(maximum, worst);
    differing += worst > this->PixelTolerance ? 1 : 0;
  }
  this->DifferingFraction = n ? double(differing) / double(n) : 0.0;
  this->MaximumDifference = maximum;
  std::ostringstream s;
  s << name << ": " << differing << " of " << n << " pixels (" << 100.0 * this->DifferingFraction
    << "%) differ by more than " << this->PixelTolerance << " from " << baseline << "; threshold "
    << 100.0 * this->Threshold << "%";
  if (this->DifferingFraction <= this->Threshold)
  {
    this->Message = s.str() + ": pass";
    return 1;
  }
  WritePNG(image, rendered);
  WritePNG(diff, difference);
  this->Message = s.str() + ": FAIL; rendered image " + rendered + ", difference image " + difference;
  return 0;
}

void vtkMIMeshImageCompare::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PixelTolerance: " << this->PixelTolerance << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
}
