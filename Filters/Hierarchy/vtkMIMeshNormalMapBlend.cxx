#include "vtkMIMeshNormalMapBlend.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBlend.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>

vtkStandardNewMacro(vtkMIMeshNormalMapBlend);

namespace
{
std::string Size(const int dims[3])
{
  return std::to_string(dims[0]) + " x " + std::to_string(dims[1]);
}

// Texels a block: the sums of a block stay in the cache between the passes.
constexpr int BlockSize = 256;

// out = the normalized, weighted sum of the decoded maps, texel by texel, a block of texels at
// a time in three passes, so that the middle one (the normalization) runs on SIMD lanes:
// 1. the weighted sums, per component in its own row: Weighted[k][c] is map k's decoded
//    component c (c / 127.5 - 1) times its weight, looked up (the same float product as
//    computing it); with `rotation` (9 a map, each scaled by its weight) each map's decoded
//    normal is turned first;
// 2. the scale 127.5 / |s| (0 where s vanishes) and round(127.5 + scale s) per component,
//    the rounding as std::lround's (halves up; every value is >= 0) without its call. The
//    scale is written without a branch, and the file is compiled with -fno-math-errno (see
//    CMakeLists.txt), so that the compiler vectorizes the loop;
// 3. the bytes interleaved again; a texel that no map uses stays (0, 0, 0).
// No allocation: the block's rows live on the stack.
struct BlendTexels
{
  const std::vector<const unsigned char*>& Maps;
  std::vector<std::array<float, 256>> Weighted;
  std::array<float, 256> Decode;
  const std::vector<float>& Rotation;
  unsigned char* Out;

  BlendTexels(const std::vector<const unsigned char*>& maps, const std::vector<float>& w,
    const std::vector<float>& rotation, unsigned char* out)
    : Maps(maps)
    , Weighted(maps.size())
    , Rotation(rotation)
    , Out(out)
  {
    for (int c = 0; c < 256; ++c)
    {
      this->Decode[c] = c / 127.5f - 1.0f;
      for (size_t k = 0; k < maps.size(); ++k)
      {
        this->Weighted[k][c] = w[k] * this->Decode[c];
      }
    }
  }

  // Pass 1 for the n texels from `first`.
  void Sum(vtkIdType first, int n, float s[3][BlockSize], unsigned char used[BlockSize]) const
  {
    std::fill_n(&s[0][0], 3 * BlockSize, 0.0f);
    std::fill_n(used, BlockSize, 0);
    for (size_t k = 0; k < this->Maps.size(); ++k)
    {
      const unsigned char* c = this->Maps[k] + 3 * first;
      if (this->Rotation.empty())
      {
        const float* t = this->Weighted[k].data();
        for (int i = 0; i < n; ++i, c += 3)
        {
          s[0][i] += t[c[0]];
          s[1][i] += t[c[1]];
          s[2][i] += t[c[2]];
          used[i] |= c[0] | c[1] | c[2];
        }
        continue;
      }
      const float* r = this->Rotation.data() + 9 * k;
      for (int i = 0; i < n; ++i, c += 3)
      {
        const float d[3] = { this->Decode[c[0]], this->Decode[c[1]], this->Decode[c[2]] };
        for (int j = 0; j < 3; ++j)
        {
          s[j][i] += r[3 * j] * d[0] + r[3 * j + 1] * d[1] + r[3 * j + 2] * d[2];
        }
        used[i] |= c[0] | c[1] | c[2];
      }
    }
  }

  // Pass 2, over the whole block (a fixed trip count).
  static void Quantize(float s[3][BlockSize], int q[3][BlockSize])
  {
    for (int i = 0; i < BlockSize; ++i)
    {
      const float l2 = s[0][i] * s[0][i] + s[1][i] * s[1][i] + s[2][i] * s[2][i];
      const float some = static_cast<float>(l2 > 0.0f);
      const float scale = some * (127.5f / std::sqrt(l2 + (1.0f - some)));
      const float x = s[0][i] * scale + 127.5f;
      const float y = s[1][i] * scale + 127.5f;
      const float z = s[2][i] * scale + 127.5f;
      const int rx = static_cast<int>(x), ry = static_cast<int>(y), rz = static_cast<int>(z);
      q[0][i] = rx + static_cast<int>(x - static_cast<float>(rx) >= 0.5f);
      q[1][i] = ry + static_cast<int>(y - static_cast<float>(ry) >= 0.5f);
      q[2][i] = rz + static_cast<int>(z - static_cast<float>(rz) >= 0.5f);
    }
  }

  void operator()(vtkIdType first, vtkIdType last) const
  {
    alignas(16) float s[3][BlockSize];
    alignas(16) int q[3][BlockSize];
    unsigned char used[BlockSize];
    for (vtkIdType b = first; b < last; b += BlockSize)
    {
      const int n = static_cast<int>(std::min<vtkIdType>(BlockSize, last - b));
      this->Sum(b, n, s, used);
      Quantize(s, q);
      unsigned char* out = this->Out + 3 * b;
      for (int i = 0; i < n; ++i, out += 3)
      {
        const bool u = used[i] != 0;
        out[0] = static_cast<unsigned char>(u ? q[0][i] : 0);
        out[1] = static_cast<unsigned char>(u ? q[1][i] : 0);
        out[2] = static_cast<unsigned char>(u ? q[2][i] : 0);
      }
    }
  }
};
}

vtkMIMeshNormalMapBlend::vtkMIMeshNormalMapBlend() = default;

void vtkMIMeshNormalMapBlend::SetWeights(int n, const double* weights)
{
  std::vector<double> w(weights, weights + std::max(0, n));
  if (w != this->Weights)
  {
    this->Weights = std::move(w);
    this->Modified();
  }
}

void vtkMIMeshNormalMapBlend::SetAlignment(vtkDataArray* alignment)
{
  std::vector<double> rotations;
  for (vtkIdType k = 0;
       alignment && alignment->GetNumberOfComponents() == 16 && k < alignment->GetNumberOfTuples();
       ++k)
  {
    double m[16], r[3][3];
    alignment->GetTuple(k, m);
    for (int i = 0; i < 9; ++i)
    {
      r[i / 3][i % 3] = m[4 * (i / 3) + i % 3];
    }
    const double scale = std::cbrt(vtkMath::Determinant3x3(r));
    for (int i = 0; i < 9; ++i)
    {
      rotations.push_back(scale > 0.0 ? r[i / 3][i % 3] / scale : (i % 4 == 0 ? 1.0 : 0.0));
    }
  }
  if (rotations != this->Rotations)
  {
    this->Rotations = std::move(rotations);
    this->Modified();
  }
}

int vtkMIMeshNormalMapBlend::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

int vtkMIMeshNormalMapBlend::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->LastError.clear();
  auto refuse = [this, output](const std::string& message)
  { return vtkMIMeshRefusal::Refuse(this, this->LastError, output, message); };
  const int K = inputVector[0]->GetNumberOfInformationObjects();
  if (K == 0)
  {
    return refuse("no normal map to blend");
  }
  const std::string bad = vtkMIMeshBlend::CheckWeights(this->Weights, K, false);
  if (!bad.empty())
  {
    return refuse(bad);
  }
  std::vector<const unsigned char*> maps(K);
  int dims[3] = { 0, 0, 0 };
  for (int k = 0; k < K; ++k)
  {
    vtkImageData* map = vtkImageData::GetData(inputVector[0], k);
    auto* rgb =
      map ? vtkUnsignedCharArray::SafeDownCast(map->GetPointData()->GetScalars()) : nullptr;
    if (!rgb || rgb->GetNumberOfComponents() != 3)
    {
      return refuse("normal map " + std::to_string(k) + " is not an 8-bit RGB image");
    }
    int d[3];
    map->GetDimensions(d);
    if (k > 0 && (d[0] != dims[0] || d[1] != dims[1] || d[2] != dims[2]))
    {
      return refuse("the normal maps are not of one size: map 0 is " + Size(dims) + ", map " +
                    std::to_string(k) + " " + Size(d) + " texels");
    }
    std::copy_n(d, 3, dims);
    maps[k] = rgb->GetPointer(0);
  }
  const std::vector<float> w(this->Weights.begin(), this->Weights.end());
  if (!this->Rotations.empty() && this->Rotations.size() != 9 * static_cast<size_t>(K))
  {
    return refuse("the alignment has " + std::to_string(this->Rotations.size() / 9) +
                  " transforms for " + std::to_string(K) + " maps");
  }
  std::vector<float> rotation(this->Rotations.size());
  for (size_t i = 0; i < rotation.size(); ++i)
  {
    rotation[i] = static_cast<float>(w[i / 9] * this->Rotations[i]);
  }
  const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName(vtkMIMeshArrayNames::NormalMap());
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(n);
  BlendTexels texels(maps, w, rotation, rgb->GetPointer(0));
  vtkSMPTools::For(0, n, texels);
  output->SetExtent(vtkImageData::GetData(inputVector[0], 0)->GetExtent());
  output->GetPointData()->SetScalars(rgb);
  return 1;
}

void vtkMIMeshNormalMapBlend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Weights:";
  for (double t : this->Weights)
  {
    os << " " << t;
  }
  os << "\n";
}
