// Fig. 9 of the paper as a test: from one camera, the input, M3 and M4 geometry alone and with
// the normal map (vtkMIMeshNormalMapBake, vtkMIMeshExtractLevel's atlas coordinates,
// vtkMIMeshRenderImage's normal-mapped shading); over the input's silhouette, each level with
// its map is closer to the input than without, and M3 with its map closer than M4 alone (the
// paper's claim), on each quadruped; close-ups across the atlas seams show no dark line (the
// gutters); and the blend of the maps (vtkMIMeshNormalMapBlend).
#include "TestFitSupport.h"
#include "TestSupport.h"

#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshImageWriter.h"
#include "vtkMIMeshNormalMapBlend.h"
#include "vtkMIMeshRenderImage.h"

#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMIMeshBlend.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include <cmath>

using namespace mimesh_test;

namespace
{
// The picture of `render`, also written to MIMESH_TEST_OUTPUT/`name`.png to be looked at.
vtkSmartPointer<vtkImageData> Rendered(vtkMIMeshRenderImage* render, const std::string& name)
{
  render->Update();
  EXPECT_EQ(render->GetLastError(), "");
  vtkNew<vtkMIMeshImageWriter> writer;
  writer->SetInputConnection(render->GetOutputPort());
  writer->SetFileName((std::string(MIMESH_TEST_OUTPUT) + "/" + name + ".png").c_str());
  writer->Write();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(render->GetOutput());
  return image;
}

// Renders `mesh` (with `map` if not null) plainly, the camera framing `bounds`.
vtkSmartPointer<vtkImageData> Render(vtkAlgorithmOutput* mesh, vtkAlgorithmOutput* map,
  const double bounds[6], const std::string& name)
{
  vtkNew<vtkMIMeshRenderImage> render;
  render->SetInputConnection(0, mesh);
  if (map)
  {
    render->SetInputConnection(1, map);
  }
  render->SetWidth(400);
  render->SetHeight(300);
  render->ColorByPatchOff();
  render->SetFrameBounds(bounds);
  return Rendered(render, "fig9_" + name);
}

bool Background(vtkUnsignedCharArray* rgb, vtkIdType i)
{
  return rgb->GetValue(3 * i) == 255 && rgb->GetValue(3 * i + 1) == 255 &&
         rgb->GetValue(3 * i + 2) == 255;
}

// The RMS difference (0..255) of `a` from `reference` over the input's silhouette (the pixels
// where `reference` is not the white background) where `a` covers it too: the shading's error,
// apart from the outline's (`missed` gets the fraction of the silhouette `a` leaves white).
double SilhouetteRMSE(vtkImageData* a, vtkImageData* reference, double& missed)
{
  auto* p = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* q = vtkUnsignedCharArray::SafeDownCast(reference->GetPointData()->GetScalars());
  double sum = 0.0;
  vtkIdType n = 0, silhouette = 0, outside = 0;
  for (vtkIdType i = 0; i < q->GetNumberOfTuples(); ++i)
  {
    if (Background(q, i))
    {
      continue;
    }
    ++silhouette;
    if (Background(p, i))
    {
      ++outside;
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      const double d = double(p->GetValue(3 * i + c)) - q->GetValue(3 * i + c);
      sum += d * d;
    }
    n += 3;
  }
  missed = silhouette ? double(outside) / silhouette : 0.0;
  return n ? std::sqrt(sum / n) : 0.0;
}

// The mean SSIM (Wang et al. 2004: luminance, the mean of R, G, B; a Gaussian window of sigma
// 1.5 pixels cut at 5; C1 = (0.01 * 255)^2, C2 = (0.03 * 255)^2) of `a` against `reference`
// over the reference's silhouette (its pixels that are not the white background). 1 is equal.
double SilhouetteSSIM(vtkImageData* a, vtkImageData* reference)
{
  const int w = reference->GetDimensions()[0], h = reference->GetDimensions()[1];
  auto luminance = [w, h](vtkImageData* image)
  {
    auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
    std::vector<double> l(size_t(w) * h);
    for (size_t t = 0; t < l.size(); ++t)
    {
      l[t] = (rgb->GetValue(3 * t) + rgb->GetValue(3 * t + 1) + rgb->GetValue(3 * t + 2)) / 3.0;
    }
    return l;
  };
  double g[11], total = 0.0;
  for (int i = -5; i <= 5; ++i)
  {
    total += g[i + 5] = std::exp(-i * i / (2.0 * 1.5 * 1.5));
  }
  auto blur = [&](std::vector<double> v)
  {
    for (int axis = 0; axis < 2; ++axis)
    {
      std::vector<double> out(v.size(), 0.0);
      for (int j = 0; j < h; ++j)
      {
        for (int i = 0; i < w; ++i)
        {
          for (int d = -5; d <= 5; ++d)
          {
            const int x = axis == 0 ? i + d : i, y = axis == 0 ? j : j + d;
            if (x >= 0 && y >= 0 && x < w && y < h) // zero outside, as numpy's 'same'
            {
              out[size_t(j) * w + i] += g[d + 5] / total * v[size_t(y) * w + x];
            }
          }
        }
      }
      v.swap(out);
    }
    return v;
  };
  const std::vector<double> x = luminance(a), y = luminance(reference);
  std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
  for (size_t t = 0; t < x.size(); ++t)
  {
    xx[t] = x[t] * x[t];
    yy[t] = y[t] * y[t];
    xy[t] = x[t] * y[t];
  }
  const auto mx = blur(x), my = blur(y), sxx = blur(xx), syy = blur(yy), sxy = blur(xy);
  const double C1 = std::pow(0.01 * 255, 2), C2 = std::pow(0.03 * 255, 2);
  auto* q = vtkUnsignedCharArray::SafeDownCast(reference->GetPointData()->GetScalars());
  double sum = 0.0;
  vtkIdType n = 0;
  for (size_t t = 0; t < x.size(); ++t)
  {
    if (Background(q, static_cast<vtkIdType>(t)))
    {
      continue;
    }
    const double vx = sxx[t] - mx[t] * mx[t], vy = syy[t] - my[t] * my[t];
    const double cov = sxy[t] - mx[t] * my[t];
    sum += (2 * mx[t] * my[t] + C1) * (2 * cov + C2) /
           ((mx[t] * mx[t] + my[t] * my[t] + C1) * (vx + vy + C2));
    ++n;
  }
  return n ? sum / n : 0.0;
}

// The image errors of Fig. 9 for input k (SilhouetteRMSE against the input, one camera):
// level L's geometry alone and with input k's map, for L = 3 and 4; and their SSIM.
struct Figure9Errors
{
  double Geometry[5] = {}, Mapped[5] = {};
  double GeometrySSIM[5] = {}, MappedSSIM[5] = {};
};

Figure9Errors Figure9(Fitted& f, int k)
{
  vtkMIMeshPipeline* p = f.Pipeline;
  const std::string name = Inputs[k];
  double bounds[6];
  p->GetInputReader(k)->GetOutput()->GetBounds(bounds);
  const auto input =
    Render(p->GetInputReader(k)->GetOutputPort(), nullptr, bounds, name + "_input");
  p->GetNormalMapBake(k)->SetSize(512);
  EXPECT_TRUE(p->UpdateNormalMap(k)) << p->GetLastError();
  Figure9Errors errors;
  for (int level : { 3, 4 })
  {
    const std::string M = "_M" + std::to_string(level);
    vtkNew<vtkMIMeshExtractLevel> plain, atlas;
    for (vtkMIMeshExtractLevel* e : { plain.Get(), atlas.Get() })
    {
      e->SetInputConnection(p->GetHierarchyPort());
      e->SetLevel(level);
      e->SetTarget(k);
    }
    atlas->AtlasCoordinatesOn();
    vtkNew<vtkMIMeshBlend> own; // e_k: input k's shape, with normals welded across the seams
    own->SetInputConnection(atlas->GetOutputPort());
    std::vector<double> e(3, 0.0);
    e[k] = 1.0;
    own->SetWeights(3, e.data());
    double missed;
    const auto geometry = Render(plain->GetOutputPort(), nullptr, bounds, name + M);
    errors.Geometry[level] = SilhouetteRMSE(geometry, input, missed);
    ::testing::Test::RecordProperty(name + M + "_missed_percent", std::to_string(100.0 * missed));
    const auto mapped = Render(
      own->GetOutputPort(), p->GetNormalMapBake(k)->GetOutputPort(), bounds, name + M + "_map");
    errors.Mapped[level] = SilhouetteRMSE(mapped, input, missed);
    errors.GeometrySSIM[level] = SilhouetteSSIM(geometry, input);
    errors.MappedSSIM[level] = SilhouetteSSIM(mapped, input);
    std::printf("%s M%d over the input's silhouette: RMSE %.2f alone, %.2f with the map; SSIM "
                "%.4f alone, %.4f with the map\n",
      name.c_str(), level, errors.Geometry[level], errors.Mapped[level], errors.GeometrySSIM[level],
      errors.MappedSSIM[level]);
    ::testing::Test::RecordProperty(name + M + "_rmse", std::to_string(errors.Geometry[level]));
    ::testing::Test::RecordProperty(name + M + "_map_rmse", std::to_string(errors.Mapped[level]));
  }
  return errors;
}

// The quadrupeds fitted to M4, once for the suite.
Fitted& Quadrupeds()
{
  static Fitted f = Fit(MainQuadrupedBaseFile(), 4);
  return f;
}
}

TEST(NormalMapRendering, EachLevelWithItsMapIsCloserToTheInputThanWithout)
{
  for (int k = 0; k < 3; ++k)
  {
    SCOPED_TRACE(Inputs[k]);
    const Figure9Errors e = Figure9(Quadrupeds(), k);
    EXPECT_LT(e.Mapped[3], e.Geometry[3]);
    EXPECT_LT(e.Mapped[4], e.Geometry[4]);
    EXPECT_GT(e.MappedSSIM[3], e.GeometrySSIM[3]);
    EXPECT_GT(e.MappedSSIM[4], e.GeometrySSIM[4]);
  }
}

// The paper's Fig. 9: M3 with its map looks more like the input than M4 alone, measured by
// SSIM over the input's silhouette (SilhouetteSSIM). The map cannot move M3's outline, which
// lies a few pixels off the input's (the legs, the horns, the frill), so by RMSE, which weighs
// those pixels most, it need not hold. On the triceratops it needs the lookups kept in their
// own charts (vtkMIMeshRenderImage): where a patch is squeezed on its input, its M3 faces are
// thin on the screen, and their interpolated atlas coordinates land in other faces' charts
// (a dotted dark line along the shoulder).
TEST(NormalMapRendering, Figure9M3WithItsMapIsCloserToTheInputThanM4Alone)
{
  for (int k = 0; k < 3; ++k)
  {
    SCOPED_TRACE(Inputs[k]);
    const Figure9Errors e = Figure9(Quadrupeds(), k);
    EXPECT_GT(e.MappedSSIM[3], e.GeometrySSIM[4]);
  }
}

namespace
{
// A close-up (300 x 300) of `mesh` with `map` (if not null), coloured by patch or plainly, looking
// down `normal` at the box of half-size `h` around `centre`: azimuth and elevation from VTK's
// default view (down -z, y up).
vtkSmartPointer<vtkImageData> CloseUp(vtkAlgorithmOutput* mesh, vtkImageData* map, bool patches,
  const double centre[3], const double normal[3], double h, const std::string& name)
{
  vtkNew<vtkMIMeshRenderImage> render;
  render->SetInputConnection(0, mesh);
  if (map)
  {
    render->SetInputData(1, map);
  }
  render->SetWidth(300);
  render->SetHeight(300);
  render->SetColorByPatch(patches);
  const double box[6] = { centre[0] - h, centre[0] + h, centre[1] - h, centre[1] + h, centre[2] - h,
    centre[2] + h };
  render->SetFrameBounds(box);
  render->SetAzimuth(vtkMath::DegreesFromRadians(std::atan2(normal[0], normal[2])));
  render->SetElevation(
    vtkMath::DegreesFromRadians(std::asin(std::max(-1.0, std::min(1.0, normal[1])))));
  return Rendered(render, "seam_" + name);
}

// The seam in a close-up coloured by patch: the pixels within 2 of one whose neighbour on the
// right or above has another patch's colour (chromaticity R / sum or G / sum 0.03 apart, the
// shading changes the brightness, not the hue), both on the surface, within 80 pixels of the
// picture's centre: the base edge the close-up is centred on, seen face-on, and not the
// patches' outlines where one part of the surface passes behind another.
std::vector<bool> SeamPixels(vtkImageData* patches)
{
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(patches->GetPointData()->GetScalars());
  const int w = patches->GetDimensions()[0], hgt = patches->GetDimensions()[1];
  auto chroma = [&](vtkIdType t, int c)
  {
    const double sum =
      1.0 + rgb->GetValue(3 * t) + rgb->GetValue(3 * t + 1) + rgb->GetValue(3 * t + 2);
    return rgb->GetValue(3 * t + c) / sum;
  };
  std::vector<bool> seam(size_t(w) * hgt, false);
  for (int j = 0; j + 1 < hgt; ++j)
  {
    for (int i = 0; i + 1 < w; ++i)
    {
      const vtkIdType t = vtkIdType(j) * w + i;
      if (std::hypot(i - 0.5 * w, j - 0.5 * hgt) > 80.0)
      {
        continue;
      }
      for (vtkIdType u : { t + 1, t + w })
      {
        if (Background(rgb, t) || Background(rgb, u) ||
            (std::abs(chroma(t, 0) - chroma(u, 0)) < 0.03 &&
              std::abs(chroma(t, 1) - chroma(u, 1)) < 0.03))
        {
          continue;
        }
        for (int dj = -2; dj <= 2; ++dj)
        {
          for (int di = -2; di <= 2; ++di)
          {
            const int x = i + di, y = j + dj;
            if (x >= 0 && y >= 0 && x < w && y < hgt)
            {
              seam[size_t(y) * w + x] = true;
            }
          }
        }
      }
    }
  }
  return seam;
}

// The pixels of the surface (their 15 x 15 neighbourhood free of background) darker (mean of
// R, G, B) than `factor` times both pixels D = 2 to 6 away on one axis, and by `levels` (of
// 255) at least: narrow valleys, those of the dark, grazing parts too (where a few levels are
// a large fraction).
std::vector<bool> Valleys(vtkImageData* image, double factor, double levels)
{
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int w = image->GetDimensions()[0], hgt = image->GetDimensions()[1];
  auto L = [&](int i, int j)
  {
    const vtkIdType t = vtkIdType(j) * w + i;
    return (rgb->GetValue(3 * t) + rgb->GetValue(3 * t + 1) + rgb->GetValue(3 * t + 2)) / 3.0;
  };
  std::vector<bool> valleys(size_t(w) * hgt, false);
  for (int j = 7; j < hgt - 7; ++j)
  {
    for (int i = 7; i < w - 7; ++i)
    {
      bool surface = true;
      for (int dj = -7; dj <= 7 && surface; ++dj)
      {
        for (int di = -7; di <= 7 && surface; ++di)
        {
          surface = !Background(rgb, vtkIdType(j + dj) * w + i + di);
        }
      }
      bool valley = false;
      for (int d = 2; d <= 6 && surface && !valley; ++d)
      {
        const double l = L(i, j);
        for (const double side :
          { std::min(L(i - d, j), L(i + d, j)), std::min(L(i, j - d), L(i, j + d)) })
        {
          valley = valley || (l < factor * side && l < side - levels);
        }
      }
      valleys[size_t(j) * w + i] = valley;
    }
  }
  return valleys;
}

// The seam's pixels (SeamPixels) that are valleys (Valleys) of `image`.
vtkIdType SeamValleys(
  vtkImageData* image, const std::vector<bool>& seam, double factor, double levels)
{
  const std::vector<bool> valleys = Valleys(image, factor, levels);
  vtkIdType count = 0;
  for (size_t t = 0; t < seam.size(); ++t)
  {
    count += seam[t] && valleys[t] ? 1 : 0;
  }
  return count;
}
}

// Gutters (issue 14, item 1): close-ups across base edges of the cow's M3 with its map, drawn
// with bilinear lookups (the renderer's; no mipmaps), show no dark line along the seam. The
// measure: no pixel of the seam (SeamPixels) is 15% and 10 levels darker than both pixels 2
// to 6 away on one axis (Valleys). The close-ups are those where the geometry's own shading
// (the same close-up without a map) has no valley of 5% and 3 levels on the seam, so that
// what the measure finds is the map's; the same map with its gutters emptied ((0, 0, 0), as
// before the dilation) shows a line on each: the measure sees what it is meant to find.
TEST(NormalMapRendering, SeamsAcrossBaseEdgesShowNoDarkLine)
{
  Fitted& f = Quadrupeds();
  vtkMIMeshPipeline* p = f.Pipeline;
  const int k = 0;
  p->GetNormalMapBake(k)->SetSize(512);
  ASSERT_TRUE(p->UpdateNormalMap(k)) << p->GetLastError();
  vtkImageData* map = p->GetNormalMapBake(k)->GetOutput();
  vtkNew<vtkImageData> empty; // the gutters emptied
  empty->DeepCopy(map);
  auto* face = vtkIntArray::SafeDownCast(
    empty->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::AtlasFace()));
  auto* texels = vtkUnsignedCharArray::SafeDownCast(empty->GetPointData()->GetScalars());
  ASSERT_TRUE(face && texels);
  for (vtkIdType t = 0; t < face->GetNumberOfValues(); ++t)
  {
    if (face->GetValue(t) < 0)
    {
      texels->SetTypedTuple(t, std::array<unsigned char, 3>{ 0, 0, 0 }.data());
    }
  }
  vtkNew<vtkMIMeshExtractLevel> atlas;
  atlas->SetInputConnection(p->GetHierarchyPort());
  atlas->SetLevel(3);
  atlas->SetTarget(k);
  atlas->AtlasCoordinatesOn();
  vtkNew<vtkMIMeshBlend> own;
  own->SetInputConnection(atlas->GetOutputPort());
  const double e[3] = { 1.0, 0.0, 0.0 };
  own->SetWeights(3, e);
  own->Update();
  vtkPolyData* mesh = own->GetOutput();
  auto* vertex = vtkIdTypeArray::SafeDownCast(
    mesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::HierarchyVertex()));
  auto* hierarchy = vtkMIMeshHierarchy::SafeDownCast(f.Fit->GetOutputDataObject(0));
  ASSERT_TRUE(vertex && hierarchy);
  const double h = 0.03 * mesh->GetLength();
  int closeUps = 0, skipped = 0;
  std::set<vtkIdType> seen; // a vertex on a base edge has a copy for each face
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints() && closeUps < 6; ++i)
  {
    // The mid-points of base edges (level 1), every 10th vertex: spread over the cow.
    const vtkIdType v = vertex->GetValue(i);
    if (hierarchy->GetVertexLevel(v) != 1 ||
        hierarchy->GetVertexBaseKind(v) != vtkMIMeshHierarchy::ON_BASE_EDGE || v % 10 != 0 ||
        !seen.insert(v).second)
    {
      continue;
    }
    double x[3], n[3];
    mesh->GetPoint(i, x);
    mesh->GetPointData()->GetNormals()->GetTuple(i, n);
    const std::string name = "v" + std::to_string(v);
    SCOPED_TRACE(name);
    auto closeUp = [&](vtkImageData* m, bool patches, const std::string& suffix)
    { return CloseUp(own->GetOutputPort(), m, patches, x, n, h, name + suffix); };
    const auto seam = SeamPixels(closeUp(nullptr, true, "_patches"));
    const vtkIdType seamPixels = std::count(seam.begin(), seam.end(), true);
    EXPECT_GT(seamPixels, 200); // the close-up is across a seam
    if (SeamValleys(closeUp(nullptr, false, "_plain"), seam, 0.95, 3.0) > 0)
    {
      ++skipped; // the geometry's own shading has a feature on the seam
      continue;
    }
    const vtkIdType withGutters = SeamValleys(closeUp(map, false, ""), seam, 0.85, 10.0);
    const vtkIdType without = SeamValleys(closeUp(empty, false, "_no_gutters"), seam, 0.85, 10.0);
    RecordProperty(name + "_dark_pixels", std::to_string(withGutters) + " of " +
                                            std::to_string(seamPixels) +
                                            " (no gutters: " + std::to_string(without) + ")");
    std::printf("%s: %lld seam pixels, %lld dark-line pixels, %lld without gutters\n", name.c_str(),
      (long long)seamPixels, (long long)withGutters, (long long)without);
    EXPECT_EQ(withGutters, 0);
    EXPECT_GT(without, 20);
    ++closeUps;
  }
  EXPECT_EQ(closeUps, 6);
  RecordProperty("skipped_close_ups", skipped);
  std::printf("%d close-ups skipped\n", skipped);
}

TEST(NormalMapRendering, MapsBlendByTheGeometrysWeightsAndRefuseMismatches)
{
  Fitted& f = Quadrupeds();
  vtkNew<vtkMIMeshNormalMapBlend> blend;
  for (int k = 0; k < 3; ++k)
  {
    f.Pipeline->GetNormalMapBake(k)->SetSize(256);
    ASSERT_TRUE(f.Pipeline->UpdateNormalMap(k));
    blend->AddInputConnection(f.Pipeline->GetNormalMapBake(k)->GetOutputPort());
  }
  // t = e_1: the bull's map itself, texel for texel (within the re-quantization).
  const double e1[3] = { 0.0, 1.0, 0.0 };
  blend->SetWeights(3, e1);
  blend->Update();
  ASSERT_EQ(blend->GetLastError(), "");
  auto* out = vtkUnsignedCharArray::SafeDownCast(blend->GetOutput()->GetPointData()->GetScalars());
  auto* bull = vtkUnsignedCharArray::SafeDownCast(
    f.Pipeline->GetNormalMapBake(1)->GetOutput()->GetPointData()->GetScalars());
  ASSERT_EQ(out->GetNumberOfValues(), bull->GetNumberOfValues());
  int worst = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfValues(); ++i)
  {
    worst = std::max(worst, std::abs(int(out->GetValue(i)) - int(bull->GetValue(i))));
  }
  EXPECT_LE(worst, 2);
  // A blend: every used texel a unit normal.
  const double w[3] = { 0.2, 0.3, 0.5 };
  blend->SetWeights(3, w);
  blend->Update();
  out = vtkUnsignedCharArray::SafeDownCast(blend->GetOutput()->GetPointData()->GetScalars());
  vtkIdType bad = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfTuples(); ++i)
  {
    double n[3];
    for (int c = 0; c < 3; ++c)
    {
      n[c] = out->GetValue(3 * i + c) / 127.5 - 1.0;
    }
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    bad += (out->GetValue(3 * i) | out->GetValue(3 * i + 1) | out->GetValue(3 * i + 2)) != 0 &&
               std::abs(length - 1.0) > 0.01
             ? 1
             : 0;
  }
  EXPECT_EQ(bad, 0);
  // Refusals: the weights' (vtkMIMeshBlend's rule), maps of two sizes.
  MessageCollector messages(blend);
  blend->SetWeights(2, w);
  blend->Update();
  EXPECT_EQ(blend->GetLastError(), "3 weights are needed (one per input), 2 were given");
  f.Pipeline->GetNormalMapBake(2)->SetSize(128);
  blend->SetWeights(3, w);
  f.Pipeline->UpdateNormalMap(2);
  blend->Update();
  EXPECT_EQ(blend->GetLastError(),
    "the normal maps are not of one size: map 0 is 256 x 256, map 2 128 x 128 texels");
  EXPECT_EQ(messages.Errors.size(), 2u);
  f.Pipeline->GetNormalMapBake(2)->SetSize(512);
}
