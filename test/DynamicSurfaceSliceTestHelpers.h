/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceSliceTestHelpers_h
#define DynamicSurfaceSliceTestHelpers_h

#include "itkImage.h"
#include "itkImageRegionIteratorWithIndex.h"

#include <cmath>

/** Slices first, first + 2, first + 4, ... of a 4-D image (axis 2), placed where they were: the stack
 * that leave-one-slice-out rebuilds the skipped slices from. */
inline itk::Image<float, 4>::Pointer
EverySecondSlice(const itk::Image<float, 4> * image, unsigned int first)
{
  using ImageType = itk::Image<float, 4>;
  auto       kept = ImageType::New();
  auto       region = image->GetLargestPossibleRegion();
  const auto slices = region.GetSize(2);
  region.SetSize(2, (slices - first + 1) / 2);
  kept->SetRegions(region);
  auto spacing = image->GetSpacing();
  spacing[2] *= 2.0;
  kept->SetSpacing(spacing);
  ImageType::IndexType firstIndex = image->GetLargestPossibleRegion().GetIndex();
  firstIndex[2] += first;
  ImageType::PointType origin;
  image->TransformIndexToPhysicalPoint(firstIndex, origin);
  kept->SetOrigin(origin);
  kept->SetDirection(image->GetDirection());
  kept->Allocate();
  for (itk::ImageRegionIteratorWithIndex<ImageType> it(kept, region); !it.IsAtEnd(); ++it)
  {
    auto index = it.GetIndex();
    index[2] = 2 * index[2] + first;
    it.Set(image->GetPixel(index));
  }
  return kept;
}

/** In-plane gradient magnitude (grey values per mm) at an interior voxel, by central differences. */
inline double
InPlaneGradient(const itk::Image<float, 4> * image, const itk::Image<float, 4>::IndexType & index)
{
  const auto at = [&](int dx, int dy) {
    auto neighbour = index;
    neighbour[0] += dx;
    neighbour[1] += dy;
    return static_cast<double>(image->GetPixel(neighbour));
  };
  const auto spacing = image->GetSpacing();
  return std::hypot((at(1, 0) - at(-1, 0)) / (2.0 * spacing[0]), (at(0, 1) - at(0, -1)) / (2.0 * spacing[1]));
}

#endif
