// Offscreen rendering through OSMesa with no DISPLAY (TestMain unsets it), the image
// regression helper, and the atomic PNG writer.
#include "TestSupport.h"

#include "vtkMIMeshBaseMeshReader.h"
#include "vtkMIMeshImageCompare.h"
#include "vtkMIMeshOffscreenRenderWindow.h"
#include "vtkMIMeshPNGWriter.h"
#include "vtkMIMeshParameterCheckerboard.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshRenderImage.h"

#include "vtkCellData.h"
#include "vtkExtractEdges.h"
#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <string>
#include <vector>

using namespace mimesh_test;

// A patch on the cow's visible flank in the default view (flank_right, shoulder_right, back).
#ifndef MIMESH_CHECKER_PATCH
#define MIMESH_CHECKER_PATCH 65
#endif

namespace
{
// Counts what reaches the output window: nothing should, in a successful render.
class CountingOutputWindow : public vtkOutputWindow
{
public:
  static CountingOutputWindow* New();
  vtkTypeMacro(CountingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override { this->Texts.emplace_back(text ? text : ""); }
  std::vector<std::string> Texts;
};
vtkStandardNewMacro(CountingOutputWindow);

vtkSmartPointer<vtkImageData> RenderCow(vtkMIMeshRenderImage* render, int w = 400, int h = 300)
{
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(Mesh("cow").c_str());
  render->SetInputConnection(reader->GetOutputPort());
  render->SetWidth(w);
  render->SetHeight(h);
  render->Update();
  vtkNew<vtkImageData> copy;
  copy->DeepCopy(render->GetOutput());
  return vtkSmartPointer<vtkImageData>(copy);
}

double NonBackgroundFraction(vtkImageData* image)
{
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  vtkIdType n = 0;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
  {
    n += (pixels->GetTypedComponent(i, 0) < 250 || pixels->GetTypedComponent(i, 2) < 250) ? 1 : 0;
  }
  return double(n) / double(pixels->GetNumberOfTuples());
}
} // namespace

TEST(Rendering, CowMatchesBaselineWithoutDisplay)
{
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  vtkNew<CountingOutputWindow> output;
  vtkOutputWindow::SetInstance(output);
  vtkNew<vtkMIMeshRenderImage> render;
  auto image = RenderCow(render);
  vtkOutputWindow::SetInstance(nullptr);
  EXPECT_EQ(render->GetLastError(), "");
  EXPECT_TRUE(output->Texts.empty())
    << "no GLEW/GLX message reaches the user: " << output->Texts[0];
  EXPECT_NE(render->GetRenderWindow()->GetRendererString().find("llvmpipe"), std::string::npos)
    << render->GetRenderWindow()->GetRendererString();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 400);
  EXPECT_EQ(dims[1], 300);
  // A cow, not a blank image: between 10% and 60% of the pixels are not background.
  const double covered = NonBackgroundFraction(image);
  EXPECT_GT(covered, 0.10);
  EXPECT_LT(covered, 0.60);

  vtkNew<vtkMIMeshImageCompare> compare;
  compare->SetBaselineDirectory(MIMESH_BASELINE_DIR);
  compare->SetOutputDirectory(ScratchDirectory().c_str());
  EXPECT_EQ(compare->Compare(image, "cow"), 1) << compare->GetMessage();
  std::cout << compare->GetMessage() << "\n";
}

TEST(Rendering, ReRenderingAtAnotherSize)
{
  vtkNew<vtkMIMeshRenderImage> render;
  RenderCow(render, 200, 100);
  auto image = RenderCow(render, 320, 240);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 320);
  EXPECT_EQ(dims[1], 240);
  EXPECT_GT(NonBackgroundFraction(image), 0.10);
}

TEST(Rendering, ImageCompareFindsChangesAndWritesTheDifference)
{
  vtkNew<vtkMIMeshRenderImage> render;
  auto image = RenderCow(render);
  const std::string dir = ScratchDirectory();
  vtkNew<vtkMIMeshImageCompare> compare;
  compare->SetBaselineDirectory(MIMESH_BASELINE_DIR);
  compare->SetOutputDirectory(dir.c_str());

  // One changed pixel passes (it is under the threshold) but is measured.
  vtkNew<vtkImageData> one;
  one->DeepCopy(image);
  auto* p = vtkUnsignedCharArray::SafeDownCast(one->GetPointData()->GetScalars());
  p->SetTypedComponent(1000, 0, static_cast<unsigned char>(255 - p->GetTypedComponent(1000, 0)));
  p->SetTypedComponent(1000, 1, static_cast<unsigned char>(255 - p->GetTypedComponent(1000, 1)));
  EXPECT_EQ(compare->Compare(one, "cow"), 1) << compare->GetMessage();

  // A black band over 5% of the image fails, and both images are written.
  vtkNew<vtkImageData> band;
  band->DeepCopy(image);
  auto* q = vtkUnsignedCharArray::SafeDownCast(band->GetPointData()->GetScalars());
  for (vtkIdType i = 0; i < q->GetNumberOfTuples() / 20; ++i)
  {
    const vtkIdType at = q->GetNumberOfTuples() / 2 + i;
    for (int c = 0; c < 3; ++c)
    {
      q->SetTypedComponent(at, c, 0);
    }
  }
  EXPECT_EQ(compare->Compare(band, "cow"), 0);
  EXPECT_GT(compare->GetDifferingFraction(), 0.01);
  EXPECT_EQ(compare->GetMaximumDifference(), 255);
  EXPECT_NE(compare->GetMessage().find("FAIL; rendered image " + dir +
                                       "/cow.png, difference image " + dir + "/cow.diff.png"),
    std::string::npos)
    << compare->GetMessage();
  EXPECT_TRUE(Exists(dir + "/cow.png"));
  EXPECT_TRUE(Exists(dir + "/cow.diff.png"));

  // Another size fails with both sizes named; a missing baseline says how to make one.
  auto small = RenderCow(render, 200, 150);
  EXPECT_EQ(compare->Compare(small, "cow"), 0);
  EXPECT_NE(compare->GetMessage().find("the rendering is 200x150, the baseline"), std::string::npos)
    << compare->GetMessage();
  EXPECT_EQ(compare->Compare(image, "no_such_baseline"), 0);
  EXPECT_NE(compare->GetMessage().find("MIMESH_UPDATE_BASELINES=1"), std::string::npos);
}

TEST(Rendering, PNGWriterWritesWholeFilesOrNothing)
{
  vtkNew<vtkMIMeshRenderImage> render;
  auto image = RenderCow(render, 64, 48);
  const std::string dir = ScratchDirectory();
  vtkNew<vtkMIMeshPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName((dir + "/cow.png").c_str());
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName((dir + "/cow.png").c_str());
  reader->Update();
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 64);
  EXPECT_EQ(dims[1], 48);

  // Each refusal is one error, kept for GetLastError(), and leaves no file behind.
  auto expectRefusal = [&](const std::string& expected)
  { ExpectWriteRefused(writer.Get(), expected, dir, { "cow.png" }); };
  writer->SetFileName((dir + "/no/such/dir/cow.png").c_str());
  expectRefusal(dir + "/no/such/dir/cow.png: cannot write the file (the directory " + dir +
                "/no/such/dir does not exist)");
  writer->SetFileName(nullptr);
  expectRefusal("No file name given.");
  writer->SetFileName((dir + "/empty.png").c_str());
  vtkNew<vtkImageData> empty;
  writer->SetInputData(empty);
  expectRefusal(dir + "/empty.png: no image to write (the pipeline above failed)");
  writer->RemoveAllInputConnections(0);
  expectRefusal(dir + "/empty.png: no image to write");
}

TEST(Rendering, FailsCleanlyWithoutInputMesh)
{
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName("/nonexistent/cow.off");
  vtkNew<vtkMIMeshRenderImage> render;
  render->SetInputConnection(reader->GetOutputPort());
  const std::string dir = ScratchDirectory();
  vtkNew<vtkMIMeshPNGWriter> writer;
  writer->SetInputConnection(render->GetOutputPort());
  writer->SetFileName((dir + "/cow.png").c_str());
  MessageCollector readerMessages(reader);
  MessageCollector renderMessages(render);
  MessageCollector writerMessages(writer);
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_FALSE(Exists(dir + "/cow.png"));
  ASSERT_EQ(readerMessages.Errors.size(), 1u);
  EXPECT_EQ(readerMessages.Errors[0], "/nonexistent/cow.off: cannot open the file");
  EXPECT_EQ(
    writer->GetLastError(), dir + "/cow.png: no image to write (the pipeline above failed)");
  EXPECT_EQ(writerMessages.Errors.size(), 1u);
}

namespace
{
// The pictures of the partition (issue 3), rendered from the authored quadruped base mesh.
std::string QuadrupedBaseFile()
{
  return std::string(MIMESH_MESH_DIR) + "/../quadrupeds.json";
}

void ExpectImageMatchesBaseline(vtkImageData* image, const char* name)
{
  EXPECT_GT(NonBackgroundFraction(image), 0.10) << name;
  vtkNew<vtkMIMeshImageCompare> compare;
  compare->SetBaselineDirectory(MIMESH_BASELINE_DIR);
  compare->SetOutputDirectory(ScratchDirectory().c_str());
  EXPECT_EQ(compare->Compare(image, name), 1) << compare->GetMessage();
  std::cout << compare->GetMessage() << "\n";
}

void ExpectMatchesBaseline(vtkMIMeshRenderImage* render, const char* name)
{
  render->SetWidth(480);
  render->SetHeight(360);
  render->Update();
  ASSERT_EQ(render->GetLastError(), "");
  ExpectImageMatchesBaseline(render->GetOutput(), name);
}
} // namespace

TEST(Rendering, CowColouredByPatchWithCurves)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(QuadrupedBaseFile());
  ASSERT_TRUE(pipeline->UpdateInput(0)) << pipeline->GetLastError();
  vtkNew<vtkMIMeshRenderImage> render;
  render->AddInputConnection(pipeline->GetOutputPort(0));
  render->AddInputConnection(pipeline->GetPartition(0)->GetOutputPort(1));
  ExpectMatchesBaseline(render, "cow_partition");
}

TEST(Rendering, OnePatchParameterizationThroughACheckerboard)
{
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(QuadrupedBaseFile());
  ASSERT_TRUE(pipeline->UpdateInput(0)) << pipeline->GetLastError();
  vtkNew<vtkMIMeshParameterCheckerboard> checker;
  checker->SetInputConnection(pipeline->GetOutputPort(0));
  checker->SetBaseConnection(pipeline->GetBaseReader()->GetOutputPort());
  checker->SetPatch(MIMESH_CHECKER_PATCH);
  checker->SetSquares(10);
  vtkNew<vtkMIMeshRenderImage> render;
  render->AddInputConnection(checker->GetOutputPort(0));
  render->AddInputConnection(checker->GetOutputPort(1));
  render->AddInputConnection(pipeline->GetPartition(0)->GetOutputPort(1));
  ExpectMatchesBaseline(render, "cow_checkerboard");
}

TEST(Rendering, BaseMeshOverEachInput)
{
  const char* names[] = { "cow_base", "bull_base", "triceratops_base" };
  for (int k = 0; k < 3; ++k)
  {
    vtkNew<vtkMIMeshBaseMeshReader> base;
    base->SetFileName(QuadrupedBaseFile().c_str());
    base->SetPositionInput(k); // the base vertices where they sit on input k
    vtkNew<vtkExtractEdges> edges;
    edges->SetInputConnection(base->GetOutputPort());
    vtkNew<vtkMIMeshPipeline> files; // only for the input's reader (Build() names its file)
    files->SetBaseFileName(QuadrupedBaseFile());
    ASSERT_TRUE(files->Build()) << files->GetLastError();
    vtkNew<vtkMIMeshRenderImage> render;
    render->AddInputConnection(files->GetInputReader(k)->GetOutputPort());
    render->AddInputConnection(edges->GetOutputPort());
    if (k == 1)
    {
      render->SetAzimuth(210); // the bull faces -x
    }
    ExpectMatchesBaseline(render, names[k]);
  }
}

TEST(Rendering, MorphStripAtM3)
{
  // The main job's MIMesh at M^3, blended at (1, 0, 0), (1/3, 1/3, 1/3) and (0, 0, 1) and
  // aligned onto the cow: one extract feeding three blends, one picture each, side by side.
  const std::vector<std::array<double, 3>> weights = { { 1.0, 0.0, 0.0 },
    { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 }, { 0.0, 0.0, 1.0 } };
  vtkNew<vtkMIMeshPipeline> pipeline;
  pipeline->SetBaseFileName(QuadrupedBaseFile());
  pipeline->GetFit()->SetLevel(3);
  pipeline->GetExtract()->SetLevel(3);
  pipeline->GetExtract()->SetAlignmentToSimilarity();
  pipeline->SetNumberOfBlends(static_cast<int>(weights.size()));
  vtkNew<vtkImageAppend> strip;
  strip->SetAppendAxis(0);
  std::vector<vtkSmartPointer<vtkMIMeshRenderImage>> renders;
  for (int i = 0; i < pipeline->GetNumberOfBlends(); ++i)
  {
    pipeline->GetBlend(i)->SetWeights(3, weights[i].data());
    ASSERT_TRUE(pipeline->UpdateBlend(i)) << pipeline->GetLastError();
    auto render = vtkSmartPointer<vtkMIMeshRenderImage>::New();
    render->SetInputConnection(pipeline->GetBlend(i)->GetOutputPort());
    render->SetWidth(240);
    render->SetHeight(180);
    strip->AddInputConnection(render->GetOutputPort());
    renders.push_back(render);
  }
  strip->Update();
  for (const auto& render : renders)
  {
    ASSERT_EQ(render->GetLastError(), "");
  }
  int dims[3];
  strip->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 720);
  EXPECT_EQ(dims[1], 180);
  ExpectImageMatchesBaseline(strip->GetOutput(), "morph_strip_m3");
}

// ColorByFolds: the faces that FoldedFace marks are drawn red (all marked: nearly every pixel
// of the cow is red), the others in Color; without the flag, or without the array, or with no
// face marked, no pixel is red.
TEST(Rendering, ColorByFoldsDrawsTheMarkedFacesRed)
{
  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(Mesh("cow").c_str());
  reader->Update();
  // The share of the cow's pixels (those not background) that are red.
  auto redShare = [&](bool flag, int marked)
  {
    vtkNew<vtkPolyData> cow;
    cow->ShallowCopy(reader->GetOutput());
    if (marked >= 0)
    {
      vtkNew<vtkUnsignedCharArray> folded;
      folded->SetName("FoldedFace");
      folded->SetNumberOfTuples(cow->GetNumberOfCells());
      folded->Fill(static_cast<double>(marked));
      cow->GetCellData()->AddArray(folded);
    }
    vtkNew<vtkMIMeshRenderImage> render;
    render->SetInputData(cow);
    render->SetColorByFolds(flag);
    render->SetWidth(200);
    render->SetHeight(150);
    render->Update();
    EXPECT_EQ(render->GetLastError(), "");
    vtkImageData* image = render->GetOutput();
    auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
    vtkIdType red = 0;
    for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
    {
      const int r = pixels->GetTypedComponent(i, 0), g = pixels->GetTypedComponent(i, 1),
                b = pixels->GetTypedComponent(i, 2);
      red += r > 2 * g + 20 && r > 2 * b + 20 ? 1 : 0;
    }
    return double(red) / (NonBackgroundFraction(image) * double(pixels->GetNumberOfTuples()));
  };
  EXPECT_GT(redShare(true, 1), 0.9);
  EXPECT_EQ(redShare(true, 0), 0.0);
  EXPECT_EQ(redShare(false, 1), 0.0);
  EXPECT_EQ(redShare(true, -1), 0.0);
}
