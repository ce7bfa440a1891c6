#include "vtkMIMeshImageCompare.h"

#include "vtkImageData.h"
#include "vtkMIMeshImageFiles.h"
#include "vtkMIMeshPNGWriter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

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
  auto* pixels =
    image ? vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars()) : nullptr;
  if (!pixels || pixels->GetNumberOfComponents() < 3)
  {
    this->Message = std::string(name) + ": no 8-bit RGB image to compare";
    return 0;
  }

  const char* update = std::getenv("MIMESH_UPDATE_BASELINES");
  if (update && std::string(update) == "1")
  {
    const bool ok = WritePNG(image, baseline);
    this->Message =
      std::string(name) + (ok ? ": baseline written to " : ": cannot write baseline ") + baseline;
    this->DifferingFraction = 0.0;
    this->MaximumDifference = 0;
    return ok ? 1 : 0;
  }

  if (!std::ifstream(baseline).good())
  {
    WritePNG(image, rendered);
    this->Message = std::string(name) + ": no baseline " + baseline + "; the rendering is " +
                    rendered +
                    " (run the test with MIMESH_UPDATE_BASELINES=1 to make it the baseline)";
    return 0;
  }
  std::vector<unsigned char> basePixels;
  int dims[3], baseWidth = 0, baseHeight = 0, baseChannels = 0;
  image->GetDimensions(dims);
  std::string format, compression, why;
  if (!vtkMIMeshImageFiles::Read(
        baseline, baseWidth, baseHeight, baseChannels, basePixels, format, compression, why) ||
      baseChannels < 3 || dims[0] != baseWidth || dims[1] != baseHeight)
  {
    WritePNG(image, rendered);
    std::ostringstream s;
    s << name << ": the rendering is " << dims[0] << "x" << dims[1] << ", the baseline " << baseline
      << " is " << baseWidth << "x" << baseHeight << "; the rendering is " << rendered;
    if (!why.empty())
    {
      s << " (the baseline cannot be read: " << why << ")";
    }
    this->Message = s.str();
    return 0;
  }

  // OIIO's comparison of the R, G, B channels: a pixel fails where a channel differs by more
  // than PixelTolerance levels of 255 (the threshold half a level above it: the channels are
  // integers), and the difference image is |a - b| times 4.
  const vtkIdType n = pixels->GetNumberOfTuples();
  const float tolerance = (this->PixelTolerance + 0.5f) / 255.0f;
  vtkNew<vtkImageData> diff;
  diff->SetDimensions(dims[0], dims[1], 1);
  diff->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  long long failing = 0;
  double largest = 1.0;
  if (!vtkMIMeshImageFiles::Compare(pixels->GetPointer(0), pixels->GetNumberOfComponents(),
        basePixels.data(), dims[0], dims[1], tolerance,
        static_cast<unsigned char*>(diff->GetScalarPointer()), failing, largest, why))
  {
    this->Message = std::string(name) + ": " + why;
    return 0;
  }
  const vtkIdType differing = static_cast<vtkIdType>(failing);
  const int maximum = static_cast<int>(std::lround(255.0 * largest));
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
  this->Message =
    s.str() + ": FAIL; rendered image " + rendered + ", difference image " + difference;
  return 0;
}

void vtkMIMeshImageCompare::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PixelTolerance: " << this->PixelTolerance << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
}
