// The normal maps' files through OpenImageIO (vtkMIMeshImageWriter, vtkMIMeshImageReader):
// round trips in PNG (8 and 16 bits), run-length encoded TGA and EXR, the atomic write, and
// the refusals word for word.
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshImageReader.h"
#include "vtkMIMeshImageWriter.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace mimesh_test;

namespace
{
// A w x h RGB image whose every value differs from its neighbours' (and every row from the
// others', so that a flipped read shows), with runs of equal pixels for the RLE.
vtkSmartPointer<vtkImageData> Pattern(int w, int h)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      unsigned char* q = p + 3 * (j * w + i);
      const bool run = i < w / 2;
      q[0] = static_cast<unsigned char>(run ? 128 : (7 * i + 3 * j) % 256);
      q[1] = static_cast<unsigned char>(run ? 128 : (11 * j) % 256);
      q[2] = static_cast<unsigned char>(run ? 255 : (i * j) % 256);
    }
  }
  return image;
}

vtkIdType FileSize(const std::string& path)
{
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  return f ? static_cast<vtkIdType>(f.tellg()) : -1;
}
}

TEST(ImageFiles, NormalMapsRoundTripInEveryFormatBottomRowFirst)
{
  const std::string dir = ScratchDirectory();
  auto image = Pattern(96, 64);
  struct Case
  {
    std::string Name;
    int Bits;
    std::string Format, Compression;
  };
  for (const Case& c : { Case{ "map.png", 8, "png", "" }, Case{ "map16.png", 16, "png", "" },
         Case{ "map.tga", 8, "targa", "rle" }, Case{ "map.exr", 8, "openexr", "zip" } })
  {
    SCOPED_TRACE(c.Name);
    vtkNew<vtkMIMeshImageWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName((dir + "/" + c.Name).c_str());
    writer->SetBitsPerChannel(c.Bits);
    ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
    vtkNew<vtkMIMeshImageReader> reader;
    reader->SetFileName((dir + "/" + c.Name).c_str());
    reader->Update();
    ASSERT_EQ(reader->GetLastError(), "");
    EXPECT_EQ(reader->GetFormat(), c.Format);
    if (!c.Compression.empty())
    {
      EXPECT_EQ(reader->GetCompression(), c.Compression);
    }
    vtkImageData* back = reader->GetOutput();
    ASSERT_EQ(back->GetDimensions()[0], 96);
    ASSERT_EQ(back->GetDimensions()[1], 64);
    auto* a = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
    auto* b = vtkUnsignedCharArray::SafeDownCast(back->GetPointData()->GetScalars());
    ASSERT_TRUE(b);
    EXPECT_STREQ(b->GetName(), vtkMIMeshArrayNames::NormalMap());
    vtkIdType differing = 0;
    for (vtkIdType i = 0; i < 3 * 96 * 64; ++i)
    {
      differing += a->GetValue(i) != b->GetValue(i) ? 1 : 0;
    }
    EXPECT_EQ(differing, 0);
  }
  // 16 bits take about twice the bytes of 8; the run-length encoded TGA fewer than raw.
  EXPECT_GT(FileSize(dir + "/map16.png"), FileSize(dir + "/map.png"));
  EXPECT_LT(FileSize(dir + "/map.tga"), 18 + 3 * 96 * 64);
  EXPECT_EQ(
    Listing(dir), (std::vector<std::string>{ "map.exr", "map.png", "map.tga", "map16.png" }));
}

TEST(ImageFiles, RefusalsNameTheFileAndLeaveNothing)
{
  const std::string dir = ScratchDirectory();
  vtkNew<vtkMIMeshImageWriter> writer;
  writer->SetInputData(Pattern(8, 8));
  writer->SetFileName((dir + "/map.jpg").c_str());
  ExpectWriteRefused(writer.Get(),
    dir + "/map.jpg: not an image file name this writer knows (.png, .tga or .exr)", dir, {});
  writer->SetFileName((dir + "/missing/map.png").c_str());
  MessageCollector quiet(writer);
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_EQ(writer->GetLastError().rfind(dir + "/missing/map.png: cannot write the file (", 0), 0u)
    << writer->GetLastError();
  EXPECT_EQ(Listing(dir), std::vector<std::string>{});
  vtkNew<vtkImageData> floats;
  floats->SetDimensions(4, 4, 1);
  floats->AllocateScalars(VTK_FLOAT, 3);
  writer->SetInputData(floats);
  writer->SetFileName((dir + "/map.png").c_str());
  ExpectWriteRefused(
    writer.Get(), dir + "/map.png: the image is not 8-bit RGB (3 components of float)", dir, {});

  vtkNew<vtkMIMeshImageReader> reader;
  auto expectRead = [&](const std::string& file, const std::string& expected)
  {
    reader->SetFileName(file.c_str());
    MessageCollector messages(reader);
    reader->Modified();
    reader->Update();
    EXPECT_EQ(reader->GetLastError(), expected);
    ASSERT_EQ(messages.Errors.size(), 1u) << expected;
    EXPECT_EQ(messages.Errors[0], expected);
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  };
  expectRead(dir + "/none.png", dir + "/none.png: no such file");
  WriteText(dir + "/garbage.png", "not an image\n");
  reader->SetFileName((dir + "/garbage.png").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetLastError().rfind(dir + "/garbage.png: cannot read the image (", 0), 0u)
    << reader->GetLastError();
  // An RGBA or grey image (written by VTK's own writer) is not a normal map.
  for (int channels : { 4, 1 })
  {
    vtkNew<vtkImageData> other;
    other->SetDimensions(4, 4, 1);
    other->AllocateScalars(VTK_UNSIGNED_CHAR, channels);
    vtkNew<vtkPNGWriter> png;
    png->SetInputData(other);
    const std::string file = dir + "/other" + std::to_string(channels) + ".png";
    png->SetFileName(file.c_str());
    png->Write();
    expectRead(file, file + ": the image has " + std::to_string(channels) +
                       (channels == 1 ? " channel" : " channels") + ", a normal map has 3 (RGB)");
  }
}
