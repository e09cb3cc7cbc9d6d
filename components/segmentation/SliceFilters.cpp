#include "segmentation/SliceFilters.h"

#include <itkBinaryThresholdImageFilter.h>
#include <itkCannyEdgeDetectionImageFilter.h>
#include <itkCurvatureAnisotropicDiffusionImageFilter.h>
#include <itkGeodesicActiveContourLevelSetImageFilter.h>
#include <itkGradientMagnitudeRecursiveGaussianImageFilter.h>
#include <itkImage.h>
#include <itkImageRegionIterator.h>
#include <itkSigmoidImageFilter.h>

#include <algorithm>
#include <cmath>

namespace kneesim::segmentation {

namespace {

using Image2f = itk::Image<float, 2>;

Image2f::Pointer toItk(const SliceImage& s) {
  auto image = Image2f::New();
  Image2f::RegionType region;
  region.SetSize({{static_cast<itk::SizeValueType>(s.width), static_cast<itk::SizeValueType>(s.height)}});
  image->SetRegions(region);
  const double spacing[2] = {s.spacingU, s.spacingV};
  image->SetSpacing(spacing);
  image->Allocate();
  std::copy(s.pixels.begin(), s.pixels.end(), image->GetBufferPointer());
  return image;
}

// The value below which a fraction q of the values lie.
float quantile(std::vector<float> values, double q) {
  if (values.empty()) return 0;
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace

SliceImage smoothPreservingEdges(const SliceImage& s, const DiffusionParameters& prm) {
  if (prm.iterations <= 0) return s;
  auto filter = itk::CurvatureAnisotropicDiffusionImageFilter<Image2f, Image2f>::New();
  filter->SetInput(toItk(s));
  filter->SetNumberOfIterations(static_cast<unsigned>(prm.iterations));
  // ITK's time step is in physical units: the stability limit 1/2^(N+1) holds for unit spacing, so it is scaled by
  // the smallest spacing squared (ITK warns, and the scheme is unstable, above that).
  const double h = std::min(s.spacingU, s.spacingV);
  filter->SetTimeStep(prm.timeStep * h * h);
  filter->SetConductanceParameter(prm.conductance);
  filter->SetNumberOfWorkUnits(1);  // one slice per thread
  filter->Update();
  SliceImage out(s.width, s.height, s.spacingU, s.spacingV);
  std::copy(filter->GetOutput()->GetBufferPointer(), filter->GetOutput()->GetBufferPointer() + out.pixels.size(), out.pixels.begin());
  return out;
}

SliceMask boneByGeodesicActiveContour(const SliceImage& s, double qu, double qv, const GeodesicContourParameters& prm) {
  const Image2f::Pointer image = toItk(s);
  // Speed image g = sigmoid(|grad|): alpha and beta from the gradient inside the seed disc (K1, bone) and the
  // image's strong edges (K2, its 90th percentile): alpha = -(K2 - K1)/6, beta = (K1 + K2)/2 (ITK Software Guide 4.3.3).
  auto gradient = itk::GradientMagnitudeRecursiveGaussianImageFilter<Image2f, Image2f>::New();
  gradient->SetInput(image);
  gradient->SetSigma(prm.gradientSigma);
  gradient->SetNumberOfWorkUnits(1);  // one slice per thread (the pipeline runs slices in parallel)
  gradient->Update();
  const Image2f::Pointer g = gradient->GetOutput();
  std::vector<float> all(g->GetBufferPointer(), g->GetBufferPointer() + s.pixels.size()), seed;
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u)
      if (std::hypot(u * s.spacingU - qu, v * s.spacingV - qv) <= prm.initialRadius)
        seed.push_back(all[static_cast<std::size_t>(v * s.width + u)]);
  const double k1 = seed.empty() ? quantile(all, 0.2) : quantile(seed, 0.5);
  const double k2 = std::max(static_cast<double>(quantile(all, 0.9)), k1 + 1e-6);
  auto sigmoid = itk::SigmoidImageFilter<Image2f, Image2f>::New();
  sigmoid->SetInput(g);
  sigmoid->SetOutputMinimum(0.0f);
  sigmoid->SetOutputMaximum(1.0f);
  sigmoid->SetAlpha(-(k2 - k1) / 6.0);
  sigmoid->SetBeta((k1 + k2) / 2.0);
  sigmoid->SetNumberOfWorkUnits(1);
  // Initial level set: the signed distance to the seed circle (negative inside), in mm.
  auto phi0 = Image2f::New();
  phi0->CopyInformation(image);
  phi0->SetRegions(image->GetLargestPossibleRegion());
  phi0->Allocate();
  float* p = phi0->GetBufferPointer();
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u)
      p[v * s.width + u] = static_cast<float>(std::hypot(u * s.spacingU - qu, v * s.spacingV - qv) - prm.initialRadius);
  auto gac = itk::GeodesicActiveContourLevelSetImageFilter<Image2f, Image2f>::New();
  gac->SetInput(phi0);
  gac->SetFeatureImage(sigmoid->GetOutput());
  gac->SetPropagationScaling(prm.propagationScaling);
  gac->SetCurvatureScaling(prm.curvatureScaling);
  gac->SetAdvectionScaling(prm.advectionScaling);
  gac->SetMaximumRMSError(prm.maximumRmsError);
  gac->SetNumberOfIterations(static_cast<itk::IdentifierType>(prm.iterations));
  gac->SetNumberOfWorkUnits(1);  // one slice per thread (the pipeline runs slices in parallel)
  gac->Update();
  const float* phi = gac->GetOutput()->GetBufferPointer();
  SliceMask out(s.width, s.height, s.spacingU, s.spacingV);
  for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = phi[i] <= 0 ? 1 : 0;
  return out;
}

SliceMask cannyEdges(const SliceImage& s, const CannyParameters& prm) {
  const Image2f::Pointer image = toItk(s);
  double lower = prm.lowerThreshold, upper = prm.upperThreshold;
  if (upper <= 0) {
    auto gradient = itk::GradientMagnitudeRecursiveGaussianImageFilter<Image2f, Image2f>::New();
    gradient->SetInput(image);
    gradient->SetSigma(std::sqrt(prm.variance));
    gradient->SetNumberOfWorkUnits(1);
    gradient->Update();
    const float* g = gradient->GetOutput()->GetBufferPointer();
    std::vector<float> nonzero;
    for (std::size_t i = 0; i < s.pixels.size(); ++i)
      if (g[i] > 0) nonzero.push_back(g[i]);
    upper = quantile(nonzero, 0.7);
    lower = 0.5 * upper;
  }
  auto canny = itk::CannyEdgeDetectionImageFilter<Image2f, Image2f>::New();
  canny->SetInput(image);
  canny->SetVariance(prm.variance);
  canny->SetUpperThreshold(static_cast<float>(upper));
  canny->SetLowerThreshold(static_cast<float>(lower));
  canny->SetNumberOfWorkUnits(1);
  canny->Update();
  const float* e = canny->GetOutput()->GetBufferPointer();
  SliceMask out(s.width, s.height, s.spacingU, s.spacingV);
  for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = e[i] > 0 ? 1 : 0;
  return out;
}

}  // namespace kneesim::segmentation
