/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolInsertedSliceOutlineImageFilter_hxx
#define itkBloodPoolInsertedSliceOutlineImageFilter_hxx

#include "itkBloodPoolInsertedSliceOutlineImageFilter.h"
#include "itkBloodPoolSliceDistance.h"
#include "itkImageAlgorithm.h"
#include "itkProgressReporter.h"

#include <cmath>
#include <limits>
#include <vector>

namespace itk {

template <typename TImage, typename TMaskImage>
void
BloodPoolInsertedSliceOutlineImageFilter<TImage, TMaskImage>::VerifyPreconditions() ITKv5_CONST
{
  Superclass::VerifyPreconditions();
  if (!m_HasLevels)
  {
    itkExceptionMacro("Levels are required (SetLevels)");
  }
  if (!(m_Levels.dark < m_Levels.split && m_Levels.split < m_Levels.bright))
  {
    itkExceptionMacro("the levels need dark < split < bright; got " << m_Levels.dark << ", " << m_Levels.split << ", "
                                                                    << m_Levels.bright);
  }
}

template <typename TImage, typename TMaskImage>
void
BloodPoolInsertedSliceOutlineImageFilter<TImage, TMaskImage>::GenerateInputRequestedRegion()
{
  for (unsigned int i = 0; i < 2; ++i)
  {
    if (auto * input = this->ProcessObject::GetInput(i))
    {
      input->SetRequestedRegionToLargestPossibleRegion();
    }
  }
}

template <typename TImage, typename TMaskImage>
void
BloodPoolInsertedSliceOutlineImageFilter<TImage, TMaskImage>::EnlargeOutputRequestedRegion(DataObject * output)
{
  output->SetRequestedRegionToLargestPossibleRegion();
}

template <typename TImage, typename TMaskImage>
void
BloodPoolInsertedSliceOutlineImageFilter<TImage, TMaskImage>::GenerateData()
{
  const ImageType *     image = this->GetInput();
  const MaskImageType * mask = this->GetMaskImage();
  ImageType *           output = this->GetOutput();
  const auto            region = image->GetLargestPossibleRegion();
  output->SetBufferedRegion(region);
  output->Allocate();
  ImageAlgorithm::Copy(image, output, region, region);
  m_NumberOfMovedVoxels = 0;

  // Input 0's grid against the mask's: the same pixels in-plane and the same frames, other slices.
  const auto mapped = [&](const typename ImageType::IndexType & index) {
    typename ImageType::PointType point;
    image->TransformIndexToPhysicalPoint(index, point);
    return mask->template TransformPhysicalPointToContinuousIndex<double>(point);
  };
  const auto                    first = mapped(region.GetIndex());
  std::array<IndexValueType, 4> offset{};
  for (unsigned int axis : { 0u, 1u, 3u })
  {
    const double nearest = std::round(first[axis]);
    if (std::abs(first[axis] - nearest) > 1e-3 ||
        std::abs(image->GetSpacing()[axis] - mask->GetSpacing()[axis]) > 1e-6 * mask->GetSpacing()[axis])
    {
      itkExceptionMacro("the image's grid along axis " << axis << " is not the mask's (only the slices may differ)");
    }
    offset[axis] = static_cast<IndexValueType>(nearest) - region.GetIndex(axis);
  }
  const auto &         maskRegion = mask->GetLargestPossibleRegion();
  ImageRegion<2>       inPlane({ { region.GetIndex(0) + offset[0], region.GetIndex(1) + offset[1] } },
                         { { region.GetSize(0), region.GetSize(1) } });
  const ImageRegion<2> maskInPlane({ { maskRegion.GetIndex(0), maskRegion.GetIndex(1) } },
                                   { { maskRegion.GetSize(0), maskRegion.GetSize(1) } });
  if (!inPlane.Crop(maskInPlane))
  {
    return; // no pool can reach the image
  }

  // Where each slice of input 0 lies among the mask's: on an acquired one (left as it is), or a fraction of the
  // way from slice `below` to the next.
  struct Inserted
  {
    IndexValueType slice, below;
    double         fraction;
  };
  std::vector<Inserted> inserted;
  for (IndexValueType z = region.GetIndex(2); z <= region.GetUpperIndex()[2]; ++z)
  {
    auto index = region.GetIndex();
    index[2] = z;
    const double position = mapped(index)[2];
    const double below = std::floor(position + 1e-6);
    if (position - below > 1e-3)
    {
      inserted.push_back({ z, static_cast<IndexValueType>(below), position - below });
    }
  }

  const double infinity = std::numeric_limits<double>::infinity();
  // Maurer's zero is on the boundary pixels' centres: the pool's edge lies half a pixel beyond.
  const double edge = 0.25 * (mask->GetSpacing()[0] + mask->GetSpacing()[1]);
  const double q = 0.25 * (m_Levels.bright - m_Levels.dark);
  // Within a pixel of the outline the blend's sub-voxel step is kept: moving those voxels too pushed the phantom's
  // surface outwards (the command-line test's volume error from 5.9% to 7.3%), the outline being only as exact as
  // the pixel grid its distances are measured on.
  const double     band = 2.0 * edge;
  ProgressReporter progress(this, 0, region.GetSize(3));
  for (IndexValueType t = region.GetIndex(3); t <= region.GetUpperIndex()[3]; ++t, progress.CompletedPixel())
  {
    const IndexValueType frame = t + offset[3];
    if (!maskRegion.IsInside(typename MaskImageType::IndexType{
          { inPlane.GetIndex(0), inPlane.GetIndex(1), maskRegion.GetIndex(2), frame } }))
    {
      itkExceptionMacro("frame " << t << " of the image has no frame in the mask");
    }
    // The in-plane distance maps of this frame's acquired slices.
    auto distance = BloodPoolSliceDistance::New();
    distance->SetPool(mask);
    distance->SetFrame(static_cast<unsigned int>(frame - maskRegion.GetIndex(3)));
    distance->Update();
    for (const Inserted & s : inserted)
    {
      const IndexValueType below = s.below - maskRegion.GetIndex(2), above = below + 1;
      if (!distance->HoldsPool(below) && !distance->HoldsPool(above))
      {
        continue; // the blend of two poolless slices has no wrong side
      }
      const double w = s.fraction;
      for (IndexValueType y = inPlane.GetIndex(1); y <= inPlane.GetUpperIndex()[1]; ++y)
      {
        for (IndexValueType x = inPlane.GetIndex(0); x <= inPlane.GetUpperIndex()[0]; ++x)
        {
          // Shape-based interpolation; a pool missing on one side ends half-way.
          const IndexValueType i = x - maskRegion.GetIndex(0), j = y - maskRegion.GetIndex(1);
          const double         dBelow = distance->SignedDistanceAt(below, i, j);
          const double         dAbove = distance->SignedDistanceAt(above, i, j);
          double               d = infinity;
          if (std::isfinite(dBelow) && std::isfinite(dAbove))
          {
            d = (1.0 - w) * dBelow + w * dAbove;
          }
          else if (std::isfinite(dBelow) && w <= 0.5)
          {
            d = dBelow;
          }
          else if (std::isfinite(dAbove) && w >= 0.5)
          {
            d = dAbove;
          }
          const bool                          inside = d < edge - band;
          const bool                          outside = d > edge + band;
          const typename ImageType::IndexType index{ { x - offset[0], y - offset[1], s.slice, t } };
          const double                        value = output->GetPixel(index);
          if (inside && value < m_Levels.split)
          {
            output->SetPixel(index, static_cast<typename ImageType::PixelType>(m_Levels.split + q));
            ++m_NumberOfMovedVoxels;
          }
          else if (outside && value > m_Levels.split)
          {
            output->SetPixel(index, static_cast<typename ImageType::PixelType>(m_Levels.split - q));
            ++m_NumberOfMovedVoxels;
          }
        }
      }
    }
  }
}

template <typename TImage, typename TMaskImage>
void
BloodPoolInsertedSliceOutlineImageFilter<TImage, TMaskImage>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Levels: dark " << m_Levels.dark << ", split " << m_Levels.split << ", bright " << m_Levels.bright
     << std::endl;
  os << indent << "HasLevels: " << m_HasLevels << std::endl;
  os << indent << "NumberOfMovedVoxels: " << m_NumberOfMovedVoxels << std::endl;
}
} // end namespace itk

#endif
