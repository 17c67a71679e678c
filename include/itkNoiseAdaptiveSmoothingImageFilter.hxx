/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkNoiseAdaptiveSmoothingImageFilter_hxx
#define itkNoiseAdaptiveSmoothingImageFilter_hxx

#include "itkNoiseAdaptiveSmoothingImageFilter.h"

#include "itkBloodPoolLevels.h"
#include "itkDiscreteGaussianImageFilter.h"
#include "itkGaussianOperator.h"
#include "itkInPlaceQuantile.h"

#include <cmath>
#include <vector>

namespace itk {
namespace NoiseAdaptiveSmoothingDetail {
// The Gaussian's truncation, the same for the kernel applied and the gain computed from it (ITK's defaults).
constexpr double       MaximumError = 0.01;
constexpr unsigned int MaximumKernelWidth = 32;
} // namespace NoiseAdaptiveSmoothingDetail

template <typename TImage>
double
NoiseAdaptiveSmoothingImageFilter<TImage>::NoiseOf(const ImageType * image, const RegionType & region)
{
  const auto          index = region.GetIndex();
  const auto          size = region.GetSize();
  std::vector<double> details;
  details.reserve(size[0] / 2 * (size[1] / 2) * size[2] * size[3]);
  typename ImageType::IndexType at = index;
  for (SizeValueType t = 0; t < size[3]; ++t)
  {
    at[3] = index[3] + static_cast<IndexValueType>(t);
    for (SizeValueType z = 0; z < size[2]; ++z)
    {
      at[2] = index[2] + static_cast<IndexValueType>(z);
      for (SizeValueType y = 0; y + 1 < size[1]; y += 2)
      {
        for (SizeValueType x = 0; x + 1 < size[0]; x += 2)
        {
          at[0] = index[0] + static_cast<IndexValueType>(x);
          at[1] = index[1] + static_cast<IndexValueType>(y);
          const double a = image->GetPixel(at);
          ++at[0];
          const double b = image->GetPixel(at);
          ++at[1];
          const double d = image->GetPixel(at);
          --at[0];
          const double c = image->GetPixel(at);
          // The diagonal detail of the block: an independent noise of sigma s gives a value of sigma s.
          details.push_back(std::abs(a - b - c + d) / 2.0);
        }
      }
    }
  }
  if (details.empty())
  {
    return 0.0;
  }
  constexpr double gaussianMedianAbsoluteDeviation = 0.6744897501960817; // of a unit Gaussian
  return MedianInPlace(details) / gaussianMedianAbsoluteDeviation;
}

template <typename TImage>
double
NoiseAdaptiveSmoothingImageFilter<TImage>::NoiseGain(double sigma)
{
  if (!(sigma > 0.0))
  {
    return 1.0;
  }
  GaussianOperator<double, 1> kernel;
  kernel.SetVariance(sigma * sigma);
  kernel.SetMaximumError(NoiseAdaptiveSmoothingDetail::MaximumError);
  kernel.SetMaximumKernelWidth(NoiseAdaptiveSmoothingDetail::MaximumKernelWidth);
  kernel.CreateDirectional();
  double squares = 0.0;
  for (unsigned int i = 0; i < kernel.Size(); ++i)
  {
    squares += kernel[i] * kernel[i];
  }
  return squares; // over two axes: (the root of the sum of squares) squared
}

template <typename TImage>
double
NoiseAdaptiveSmoothingImageFilter<TImage>::SigmaForGain(double gain)
{
  if (!(gain < 1.0))
  {
    return 0.0;
  }
  if (NoiseGain(MaximumSmoothingSigma) >= gain)
  {
    return MaximumSmoothingSigma;
  }
  // The gain falls as sigma grows: bisection to a thousandth of a pixel.
  double low = 0.0, high = MaximumSmoothingSigma;
  while (high - low > 1e-3)
  {
    const double middle = 0.5 * (low + high);
    (NoiseGain(middle) > gain ? low : high) = middle;
  }
  return high;
}

template <typename TImage>
void
NoiseAdaptiveSmoothingImageFilter<TImage>::VerifyPreconditions() ITKv5_CONST
{
  Superclass::VerifyPreconditions();
  if (!m_HasBoundingBox || m_BoundingBox.IsEmpty())
  {
    itkExceptionMacro("the bounding box " << m_BoundingBox
                                          << " is not set or empty: give one with X1 > X0, Y1 > Y0, Z1 > Z0");
  }
  const auto frames = this->GetInput()->GetLargestPossibleRegion().GetSize(3);
  if (m_ReferenceFrame >= frames)
  {
    itkExceptionMacro("ReferenceFrame " << m_ReferenceFrame << " is outside the image's " << frames << " frames");
  }
}

template <typename TImage>
void
NoiseAdaptiveSmoothingImageFilter<TImage>::GenerateInputRequestedRegion()
{
  Superclass::GenerateInputRequestedRegion();
  auto * input = const_cast<ImageType *>(this->GetInput());
  input->SetRequestedRegionToLargestPossibleRegion(); // the box's voxels and every frame
}

template <typename TImage>
void
NoiseAdaptiveSmoothingImageFilter<TImage>::EnlargeOutputRequestedRegion(DataObject * output)
{
  Superclass::EnlargeOutputRequestedRegion(output);
  output->SetRequestedRegionToLargestPossibleRegion();
}

template <typename TImage>
void
NoiseAdaptiveSmoothingImageFilter<TImage>::GenerateData()
{
  const ImageType * input = this->GetInput();
  m_NoiseSigma = NoiseOf(input, m_BoundingBox.ToImageRegion(input, 0));

  m_Contrast = BloodPoolLevels::OfBox(input, m_BoundingBox, m_ReferenceFrame).Contrast();
  m_NoiseRatio = m_NoiseSigma / m_Contrast;
  m_SmoothingSigma = m_NoiseRatio > MaximumNoiseRatio ? SigmaForGain(MaximumNoiseRatio / m_NoiseRatio) : 0.0;
  m_SmoothedNoiseRatio = m_NoiseRatio * NoiseGain(m_SmoothingSigma);

  ImageType * output = this->GetOutput();
  if (m_SmoothingSigma == 0.0)
  {
    // The input's pixels as they are, shared rather than copied (as ChangeInformationImageFilter shares them): the
    // output is only read downstream.
    output->SetBufferedRegion(input->GetBufferedRegion());
    output->SetPixelContainer(const_cast<ImageType *>(input)->GetPixelContainer());
    return;
  }
  auto smoothing = DiscreteGaussianImageFilter<ImageType, ImageType>::New();
  smoothing->SetInput(input);
  smoothing->SetFilterDimensionality(2); // in-plane: the slices and the frames stay apart
  smoothing->SetUseImageSpacing(false);  // sigma in pixels, as the noise is measured per pixel
  smoothing->SetVariance(m_SmoothingSigma * m_SmoothingSigma);
  smoothing->SetMaximumError(NoiseAdaptiveSmoothingDetail::MaximumError);
  smoothing->SetMaximumKernelWidth(NoiseAdaptiveSmoothingDetail::MaximumKernelWidth);
  smoothing->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  smoothing->GraftOutput(output);
  smoothing->Update();
  this->GraftOutput(smoothing->GetOutput());
}

template <typename TImage>
void
NoiseAdaptiveSmoothingImageFilter<TImage>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "BoundingBox: " << m_BoundingBox << '\n';
  os << indent << "HasBoundingBox: " << m_HasBoundingBox << '\n';
  os << indent << "ReferenceFrame: " << m_ReferenceFrame << '\n';
  os << indent << "NoiseSigma: " << m_NoiseSigma << '\n';
  os << indent << "Contrast: " << m_Contrast << '\n';
  os << indent << "NoiseRatio: " << m_NoiseRatio << '\n';
  os << indent << "SmoothingSigma: " << m_SmoothingSigma << '\n';
  os << indent << "SmoothedNoiseRatio: " << m_SmoothedNoiseRatio << '\n';
}
} // end namespace itk

#endif
