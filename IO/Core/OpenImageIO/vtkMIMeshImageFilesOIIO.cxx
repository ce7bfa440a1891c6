// libMIMeshOpenImageIO: the project's calls to OpenImageIO, in a library of their own that
// vtkMIMeshImageFiles loads on first use (see vtkMIMeshImageFiles.h for why). Its one exported
// symbol returns the table of the functions below.
#include "vtkMIMeshImageFilesTable.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

namespace
{
// Writes the rows last to first (VTK's row 0 is the bottom one, a file's the top one) through
// `out`, opened on `file` with `spec`.
bool WriteRows(OIIO::ImageOutput& out, const std::string& file, const OIIO::ImageSpec& spec,
  const unsigned char* pixels, int width, int height, int channels)
{
  const OIIO::stride_t row = channels * static_cast<OIIO::stride_t>(width);
  const unsigned char* last = pixels + row * (height - 1);
  return out.open(file, spec) &&
         out.write_image(OIIO::TypeDesc::UINT8, last, OIIO::AutoStride, -row) && out.close();
}

bool Write(const std::string& format, const std::string& file, const unsigned char* pixels,
  int width, int height, int channels, int bitsPerChannel, std::string& error)
{
  auto out = OIIO::ImageOutput::create(format);
  if (!out)
  {
    error = "OpenImageIO cannot write it (" + OIIO::geterror() + ")";
    return false;
  }
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  if (format == "png" && bitsPerChannel == 16)
  {
    spec.set_format(OIIO::TypeDesc::UINT16);
  }
  else if (format == "tga")
  {
    spec.attribute("compression", "rle");
  }
  else if (format == "exr")
  {
    spec.set_format(OIIO::TypeDesc::HALF);
    spec.attribute("compression", "zip");
  }
  if (!WriteRows(*out, file, spec, pixels, width, height, channels))
  {
    error = "cannot write the file (" + out->geterror() + ")";
    return false;
  }
  return true;
}

bool EncodePNG(
  const unsigned char* rgb, int width, int height, std::string& bytes, std::string& error)
{
  std::vector<unsigned char> memory;
  OIIO::Filesystem::IOVecOutput proxy(memory);
  auto out = OIIO::ImageOutput::create("png");
  if (!out)
  {
    error = "OpenImageIO has no PNG writer: " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  void* pointer = &proxy;
  spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &pointer);
  if (!WriteRows(*out, "image.png", spec, rgb, width, height, 3))
  {
    error = out->geterror();
    return false;
  }
  bytes.assign(memory.begin(), memory.end());
  return true;
}

bool Inspect(const std::string& file, int& width, int& height, int& channels, std::string& error)
{
  auto in = OIIO::ImageInput::open(file);
  if (!in)
  {
    error = OIIO::geterror();
    return false;
  }
  width = in->spec().width;
  height = in->spec().height;
  channels = in->spec().nchannels;
  return true;
}

bool Read(const std::string& file, int& width, int& height, int& channels,
  std::vector<unsigned char>& rgb, std::string& format, std::string& compression,
  std::string& error)
{
  auto in = OIIO::ImageInput::open(file);
  if (!in)
  {
    error = OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  channels = spec.nchannels;
  if (channels < 3)
  {
    return true; // nothing read
  }
  rgb.resize(3 * size_t(width) * size_t(height));
  // The file's top row is VTK's last: read into the rows last to first.
  const OIIO::stride_t row = 3 * static_cast<OIIO::stride_t>(width);
  unsigned char* last = rgb.data() + row * (height - 1);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, last, OIIO::AutoStride, -row))
  {
    error = in->geterror();
    return false;
  }
  format = in->format_name();
  compression = spec.get_string_attribute("compression");
  in->close();
  return true;
}

// `pixels` (`channels` a pixel, width x height) as an OIIO image, without a copy.
OIIO::ImageBuf Wrap(const unsigned char* pixels, int width, int height, int channels)
{
  return OIIO::ImageBuf(OIIO::ImageSpec(width, height, channels, OIIO::TypeDesc::UINT8),
    const_cast<unsigned char*>(pixels));
}

bool Compare(const unsigned char* a, int channelsOfA, const unsigned char* b, int width, int height,
  float tolerance, unsigned char* difference, long long& failing, double& largest,
  std::string& /*error: OpenImageIO reports none here*/)
{
  const OIIO::ImageBuf A = Wrap(a, width, height, channelsOfA);
  const OIIO::ImageBuf B = Wrap(b, width, height, 3);
  const OIIO::ROI rgb(0, width, 0, height, 0, 1, 0, 3);
  const auto result = OIIO::ImageBufAlgo::compare(A, B, tolerance, tolerance, rgb);
  failing = static_cast<long long>(result.nfail);
  largest = result.maxerror;
  if (difference)
  {
    OIIO::ImageBuf d = Wrap(difference, width, height, 3);
    OIIO::ImageBufAlgo::absdiff(d, A, B, rgb);
    OIIO::ImageBufAlgo::mul(d, d, 4.0f);
  }
  return true;
}

const vtkMIMeshImageFilesTable Table = { vtkMIMeshImageFilesTable::CurrentVersion, Write, EncodePNG,
  Inspect, Read, Compare };
} // namespace

extern "C" __attribute__((visibility("default"))) const vtkMIMeshImageFilesTable*
vtkMIMeshImageFilesGetTable()
{
  return &Table;
}
