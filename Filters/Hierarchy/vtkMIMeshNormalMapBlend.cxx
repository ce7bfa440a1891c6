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

#include <array>
#include <cmath>

vtkStandardNewMacro(vtkMIMeshNormalMapBlend);

namespace
{
std::string Size(const int dims[3])
{
  return std::to_string(dims[0]) + " x " + std::to_string(dims[1]);
}

// texels [first, last): out = the normalized, weighted sum of the decoded maps.
// With `rotation` (9 a map, each scaled by its weight), each map's normal is turned first.
void BlendTexels(const std::vector<const unsigned char*>& maps, const std::vector<float>& w,
  const std::vector<float>& rotation, vtkIdType n, unsigned char* out)
{
  std::array<float, 256> decode;
  for (int c = 0; c < 256; ++c)
  {
    decode[c] = c / 127.5f - 1.0f;
  }
  const size_t K = maps.size();
  vtkSMPTools::For(0, n,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = 3 * first; i < 3 * last; i += 3)
      {
        float s[3] = { 0.0f, 0.0f, 0.0f };
        bool used = false;
        for (size_t k = 0; k < K; ++k)
        {
          const unsigned char* c = maps[k] + i;
          used = used || (c[0] | c[1] | c[2]) != 0;
          const float d[3] = { decode[c[0]], decode[c[1]], decode[c[2]] };
          if (rotation.empty())
          {
            s[0] += w[k] * d[0];
            s[1] += w[k] * d[1];
            s[2] += w[k] * d[2];
            continue;
          }
          const float* r = rotation.data() + 9 * k;
          for (int j = 0; j < 3; ++j)
          {
            s[j] += r[3 * j] * d[0] + r[3 * j + 1] * d[1] + r[3 * j + 2] * d[2];
          }
        }
        const float length2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
        const float scale = used && length2 > 0.0f ? 127.5f / std::sqrt(length2) : 0.0f;
        for (int j = 0; j < 3; ++j)
        {
          out[i + j] = static_cast<unsigned char>(used ? std::lround(s[j] * scale + 127.5f) : 0);
        }
      }
    });
}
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
  BlendTexels(maps, w, rotation, n, rgb->GetPointer(0));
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
