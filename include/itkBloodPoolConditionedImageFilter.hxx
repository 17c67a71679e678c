/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolConditionedImageFilter_hxx
#define itkBloodPoolConditionedImageFilter_hxx

#include "itkBloodPoolConditionedImageFilter.h"
#include "itkImageRegionIteratorWithIndex.h"
#include "itkProgressReporter.h"

#include <algorithm>

namespace itk {

template <typename TInputImage, typename TMaskImage>
void
BloodPoolConditionedImageFilter<TInputImage, TMaskImage>::VerifyPreconditions() ITKv5_CONST
{
  Superclass::VerifyPreconditions();
  const auto & region = this->GetInput()->GetLargestPossibleRegion();
  if (this->GetMaskImage()->GetLargestPossibleRegion() != region)
  {
    itkExceptionMacro("the mask's region " << this->GetMaskImage()->GetLargestPossibleRegion() << " is not the image's "
                                           << region);
  }
  if (m_Levels.size() != region.GetSize(3))
  {
    itkExceptionMacro("Levels holds " << m_Levels.size() << " frames; the image has " << region.GetSize(3));
  }
  if (m_ReferenceFrame >= m_Levels.size())
  {
    itkExceptionMacro("ReferenceFrame " << m_ReferenceFrame << " is outside the image's " << m_Levels.size()
                                        << " frames");
  }
  for (const auto & l : m_Levels)
  {
    if (!(l.dark < l.split && l.split < l.bright))
    {
      itkExceptionMacro("each frame's levels need dark < split < bright; got " << l.dark << ", " << l.split << ", "
                                                                               << l.bright);
    }
  }
}

template <typename TInputImage, typename TMaskImage>
void
BloodPoolConditionedImageFilter<TInputImage, TMaskImage>::GenerateOutputInformation()
{
  Superclass::GenerateOutputInformation();
  auto region = this->GetInput()->GetLargestPossibleRegion();
  region.SetIndex(2, region.GetIndex(2) - 1);
  region.SetSize(2, region.GetSize(2) + 2);
  this->GetOutput()->SetLargestPossibleRegion(region);
}

template <typename TInputImage, typename TMaskImage>
void
BloodPoolConditionedImageFilter<TInputImage, TMaskImage>::GenerateInputRequestedRegion()
{
  for (unsigned int i = 0; i < 2; ++i)
  {
    if (auto * input = this->ProcessObject::GetInput(i))
    {
      input->SetRequestedRegionToLargestPossibleRegion();
    }
  }
}

template <typename TInputImage, typename TMaskImage>
void
BloodPoolConditionedImageFilter<TInputImage, TMaskImage>::EnlargeOutputRequestedRegion(DataObject * output)
{
  output->SetRequestedRegionToLargestPossibleRegion();
}

template <typename TInputImage, typename TMaskImage>
void
BloodPoolConditionedImageFilter<TInputImage, TMaskImage>::GenerateData()
{
  const ImageType *     image = this->GetInput();
  const MaskImageType * mask = this->GetMaskImage();
  ImageType *           output = this->GetOutput();
  output->SetBufferedRegion(output->GetLargestPossibleRegion());
  output->Allocate();

  const auto inside = image->GetLargestPossibleRegion();
  // Inside or outside the pool at an index; the padded slices and anything off the grid are outside.
  auto inPool = [&](typename ImageType::IndexType index) { return inside.IsInside(index) && mask->GetPixel(index); };

  // Each frame's levels onto the reference frame's: one scale per frame.
  const BloodPoolLevels & reference = m_Levels[m_ReferenceFrame];
  std::vector<double>     scales;
  for (const auto & l : m_Levels)
  {
    scales.push_back((reference.bright - reference.dark) / (l.bright - l.dark));
  }
  ProgressReporter progress(this, 0, output->GetLargestPossibleRegion().GetNumberOfPixels(), 100);
  ImageRegionIteratorWithIndex<ImageType> it(output, output->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it, progress.CompletedPixel())
  {
    const auto   index = it.GetIndex();
    const auto   frame = static_cast<std::size_t>(index[3] - inside.GetIndex(3));
    const auto & l = m_Levels[frame];
    const double scale = scales[frame];
    const auto   mapped = [&](double value) {
      return static_cast<typename ImageType::PixelType>(reference.dark + (value - l.dark) * scale);
    };
    if (!inside.IsInside(index))
    {
      it.Set(mapped(l.dark));
      continue;
    }
    const bool pool = mask->GetPixel(index) != 0;
    bool       band = false;
    for (int dy = -1; dy <= 1 && !band; ++dy)
    {
      for (int dx = -1; dx <= 1 && !band; ++dx)
      {
        auto n = index;
        n[0] += dx;
        n[1] += dy;
        band = inside.IsInside(n) && inPool(n) != pool;
      }
    }
    const double q = 0.25 * (l.bright - l.dark);
    double       value = pool ? l.bright : l.dark;
    if (band)
    {
      const double v = image->GetPixel(index);
      value = pool ? std::clamp(v, l.split + q, l.bright) : std::clamp(v, l.dark, l.split - q);
    }
    it.Set(mapped(value));
  }
}

template <typename TInputImage, typename TMaskImage>
void
BloodPoolConditionedImageFilter<TInputImage, TMaskImage>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Levels: " << m_Levels.size() << " frames" << std::endl;
  os << indent << "ReferenceFrame: " << m_ReferenceFrame << std::endl;
}
} // end namespace itk

#endif
