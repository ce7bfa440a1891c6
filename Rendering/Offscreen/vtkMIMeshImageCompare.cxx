#include "vtkMIMeshImageCompare.h"

#include "vtkImageData.h"
#include "vtkMIMeshPNGWriter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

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
// The first three channels of the image file `path` in VTK's row order (the file's top row
// last), with its size; false if it cannot be read or has fewer than 3 channels.
bool ReadRGB(const std::string& path, std::vector<unsigned char>& rgb, int& width, int& height)
{
  auto in = OIIO::ImageInput::open(path);
  if (!in || in->spec().nchannels < 3)
  {
    return false;
  }
  width = in->spec().width;
  height = in->spec().height;
  rgb.resize(3 * size_t(width) * height);
  const OIIO::stride_t row = 3 * static_cast<OIIO::stride_t>(width);
  return in->read_image(
    0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data() + row * (height - 1), OIIO::AutoStride, -row);
}

// `pixels` (`channels` a pixel, width x height) as an OIIO image, without a copy.
OIIO::ImageBuf Wrap(unsigned char* pixels, int width, int height, int channels)
{
  return OIIO::ImageBuf(OIIO::ImageSpec(width, height, channels, OIIO::TypeDesc::UINT8), pixels);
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
  int dims[3], baseWidth = 0, baseHeight = 0;
  image->GetDimensions(dims);
  if (!ReadRGB(baseline, basePixels, baseWidth, baseHeight) || dims[0] != baseWidth ||
      dims[1] != baseHeight)
  {
    WritePNG(image, rendered);
    std::ostringstream s;
    s << name << ": the rendering is " << dims[0] << "x" << dims[1] << ", the baseline " << baseline
      << " is " << baseWidth << "x" << baseHeight << "; the rendering is " << rendered;
    this->Message = s.str();
    return 0;
  }

  // OIIO's comparison of the R, G, B channels: a pixel fails where a channel differs by more
  // than PixelTolerance levels of 255 (the threshold half a level above it: the channels are
  // integers), and the difference image is |a - b| times 4.
  const vtkIdType n = pixels->GetNumberOfTuples();
  const OIIO::ImageBuf a =
    Wrap(pixels->GetPointer(0), dims[0], dims[1], pixels->GetNumberOfComponents());
  const OIIO::ImageBuf b = Wrap(basePixels.data(), dims[0], dims[1], 3);
  const OIIO::ROI rgb(0, dims[0], 0, dims[1], 0, 1, 0, 3);
  const float tolerance = (this->PixelTolerance + 0.5f) / 255.0f;
  const auto result = OIIO::ImageBufAlgo::compare(a, b, tolerance, tolerance, rgb);
  vtkNew<vtkImageData> diff;
  diff->SetDimensions(dims[0], dims[1], 1);
  diff->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  OIIO::ImageBuf d =
    Wrap(static_cast<unsigned char*>(diff->GetScalarPointer()), dims[0], dims[1], 3);
  OIIO::ImageBufAlgo::absdiff(d, a, b, rgb);
  OIIO::ImageBufAlgo::mul(d, d, 4.0f);
  const vtkIdType differing = static_cast<vtkIdType>(result.nfail);
  const int maximum = static_cast<int>(std::lround(255.0 * result.maxerror));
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
