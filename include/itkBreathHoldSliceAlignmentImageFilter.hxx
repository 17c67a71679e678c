/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBreathHoldSliceAlignmentImageFilter_hxx
#define itkBreathHoldSliceAlignmentImageFilter_hxx

#include "itkBreathHoldSliceAlignmentImageFilter.h"

#include "itkImageRegionIteratorWithIndex.h"
#include "itkMath.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace itk {

template <typename TImage, typename TMaskImage>
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::BreathHoldSliceAlignmentImageFilter()
{
  this->SetNumberOfRequiredInputs(2);
}

template <typename TImage, typename TMaskImage>
void
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::VerifyPreconditions() ITKv5_CONST
{
  Superclass::VerifyPreconditions();
  const auto & region = this->GetInput()->GetLargestPossibleRegion();
  if (this->GetMaskImage()->GetLargestPossibleRegion() != region)
  {
    itkExceptionMacro("the mask's region " << this->GetMaskImage()->GetLargestPossibleRegion() << " is not the image's "
                                           << region);
  }
}

template <typename TImage, typename TMaskImage>
void
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::GenerateInputRequestedRegion()
{
  Superclass::GenerateInputRequestedRegion();
  const_cast<ImageType *>(this->GetInput())->SetRequestedRegionToLargestPossibleRegion();
  const_cast<MaskImageType *>(this->GetMaskImage())->SetRequestedRegionToLargestPossibleRegion();
}

template <typename TImage, typename TMaskImage>
void
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::EnlargeOutputRequestedRegion(DataObject * output)
{
  Superclass::EnlargeOutputRequestedRegion(output);
  output->SetRequestedRegionToLargestPossibleRegion();
}

template <typename TImage, typename TMaskImage>
auto
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::MeasuredSteps() const -> std::vector<std::vector<SliceOffset>>
{
  const auto   region = this->GetInput()->GetLargestPossibleRegion();
  const auto   columns = static_cast<IndexValueType>(region.GetSize(0));
  const auto   rows = static_cast<IndexValueType>(region.GetSize(1));
  const auto   slices = region.GetSize(2);
  const auto   spacing = this->GetInput()->GetSpacing();
  const double edge = std::max(spacing[0], spacing[1]);
  // The steps to try, nearest first, so that of equal spreads the smallest wins.
  const auto               reachX = static_cast<IndexValueType>(std::floor(MaximumStep / spacing[0]));
  const auto               reachY = static_cast<IndexValueType>(std::floor(MaximumStep / spacing[1]));
  std::vector<SliceOffset> tried;
  for (IndexValueType dy = -reachY; dy <= reachY; ++dy)
  {
    for (IndexValueType dx = -reachX; dx <= reachX; ++dx)
    {
      if (std::hypot(static_cast<double>(dx) * spacing[0], static_cast<double>(dy) * spacing[1]) <= MaximumStep)
      {
        tried.push_back({ dx, dy });
      }
    }
  }
  std::stable_sort(tried.begin(), tried.end(), [](const SliceOffset & a, const SliceOffset & b) {
    return a[0] * a[0] + a[1] * a[1] < b[0] * b[0] + b[1] * b[1];
  });

  auto                                  distance = BloodPoolSliceDistance::New();
  std::vector<std::vector<SliceOffset>> outline(slices); // the pixels within a pixel of the pool's edge
  std::vector<double>                   differences;
  const auto                            at = [&](std::size_t z, IndexValueType x, IndexValueType y) {
    return distance->SignedDistanceAt(
      static_cast<long>(z), std::clamp<IndexValueType>(x, 0, columns - 1), std::clamp<IndexValueType>(y, 0, rows - 1));
  };
  // The spread of slice z + 1's outline, its cavity taken to lie `step` from z's, against z's: over both outlines,
  // the mean absolute deviation, from its median, of z + 1's signed distance less z's. A cavity that tapers from
  // one slice to the next has its two outlines a uniform widening apart where they lie concentric, which the
  // median takes out; an overlap of the two would not tell a small pool's place inside a larger one. The median,
  // not the mean: a lobe one slice's pool has and the other's has not (an outflow tract, a papillary muscle) moves
  // it less.
  const auto spread = [&](std::size_t z, const SliceOffset & step) {
    differences.clear();
    for (const auto & p : outline[z])
    {
      differences.push_back(at(z + 1, p[0] + step[0], p[1] + step[1]) - at(z, p[0], p[1]));
    }
    for (const auto & p : outline[z + 1])
    {
      differences.push_back(at(z + 1, p[0], p[1]) - at(z, p[0] - step[0], p[1] - step[1]));
    }
    auto middle = differences.begin() + static_cast<std::ptrdiff_t>(differences.size() / 2);
    std::nth_element(differences.begin(), middle, differences.end());
    const double median = *middle;
    double       sum = 0.0;
    for (const double d : differences)
    {
      sum += std::abs(d - median);
    }
    return sum / static_cast<double>(differences.size());
  };

  std::vector<std::vector<SliceOffset>> steps(slices > 0 ? slices - 1 : 0);
  distance->SetPool(this->GetMaskImage());
  for (unsigned int f = 0; f < region.GetSize(3); ++f)
  {
    distance->SetFrame(f);
    distance->Update();
    for (std::size_t z = 0; z < slices; ++z)
    {
      outline[z].clear();
      for (IndexValueType y = 0; distance->HoldsPool(static_cast<long>(z)) && y < rows; ++y)
      {
        for (IndexValueType x = 0; x < columns; ++x)
        {
          if (std::abs(distance->SignedDistanceAt(static_cast<long>(z), x, y)) <= edge)
          {
            outline[z].push_back({ x, y });
          }
        }
      }
    }
    for (std::size_t z = 0; z + 1 < slices; ++z)
    {
      if (outline[z].empty() || outline[z + 1].empty())
      {
        continue;
      }
      double      least = std::numeric_limits<double>::infinity();
      SliceOffset found{ 0, 0 };
      for (const auto & step : tried)
      {
        const double a = spread(z, step);
        if (a < least)
        {
          least = a;
          found = step;
        }
      }
      steps[z].push_back(found);
    }
  }
  return steps;
}

template <typename TImage, typename TMaskImage>
void
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::GenerateData()
{
  const ImageType * input = this->GetInput();
  const auto        region = input->GetLargestPossibleRegion();
  const auto        slices = region.GetSize(2);
  const auto        spacing = input->GetSpacing();
  const auto        steps = this->MeasuredSteps();

  // The longest run of slices whose steps were measured, less its two end slices: the pool's ends are partial (the
  // apex's cap; the base, open to the atrium or the outflow tract), and their places say little of where the heart
  // lay.
  std::size_t first = 0, count = 0;
  for (std::size_t z = 0, start = 0; z < slices; ++z)
  {
    if (z > 0 && steps[z - 1].empty())
    {
      start = z;
    }
    if (z + 1 - start > count)
    {
      first = start;
      count = z + 1 - start;
    }
  }
  if (count >= 2)
  {
    first += 1;
    count -= 2;
  }
  // The cavity's path through the run, each step the median over the frames: a breath-hold puts the heart
  // elsewhere for the whole cycle, while the cavity's shape changes through it.
  std::vector<std::array<double, 2>> path(slices, { 0.0, 0.0 });
  for (std::size_t z = first + 1; z < first + count; ++z)
  {
    for (unsigned int d = 0; d < 2; ++d)
    {
      std::vector<IndexValueType> along;
      for (const auto & step : steps[z - 1])
      {
        along.push_back(step[d]);
      }
      std::nth_element(along.begin(), along.begin() + static_cast<std::ptrdiff_t>(along.size() / 2), along.end());
      path[z][d] = path[z - 1][d] + static_cast<double>(along[along.size() / 2]);
    }
  }
  // A cavity's axis runs oblique to the slices and bends, so that neighbouring slices' cavities lie a few pixels
  // off each other in a stack without any breath-hold shift too; a slice shifted in its breath-hold lies off the
  // line through both its neighbours' places. The slice furthest off that line, where over MaximumKink, is moved
  // onto it by whole pixels, until none is.
  m_SliceOffsets.assign(slices, { 0, 0 });
  for (std::size_t iteration = 0; iteration < 4 * slices; ++iteration)
  {
    double      furthest = MaximumKink;
    std::size_t worst = slices;
    SliceOffset move{ 0, 0 };
    for (std::size_t z = first + 1; z + 1 < first + count; ++z)
    {
      const double x = path[z][0] - 0.5 * (path[z - 1][0] + path[z + 1][0]);
      const double y = path[z][1] - 0.5 * (path[z - 1][1] + path[z + 1][1]);
      const double off = std::hypot(x * spacing[0], y * spacing[1]);
      if (off > furthest && (std::lround(x) != 0 || std::lround(y) != 0))
      {
        furthest = off;
        worst = z;
        move = { std::lround(x), std::lround(y) };
      }
    }
    if (worst == slices)
    {
      break;
    }
    for (unsigned int d = 0; d < 2; ++d)
    {
      m_SliceOffsets[worst][d] += move[d];
      path[worst][d] -= static_cast<double>(move[d]);
    }
  }

  ImageType * output = this->GetOutput();
  if (!this->IsAligned())
  {
    // The input's pixels as they are, shared rather than copied: the output is only read downstream.
    output->SetBufferedRegion(input->GetBufferedRegion());
    output->SetPixelContainer(const_cast<ImageType *>(input)->GetPixelContainer());
    return;
  }
  output->SetBufferedRegion(output->GetRequestedRegion());
  output->Allocate();
  const auto lower = region.GetIndex();
  const auto upper = region.GetUpperIndex();
  for (ImageRegionIteratorWithIndex<ImageType> it(output, region); !it.IsAtEnd(); ++it)
  {
    auto         from = it.GetIndex();
    const auto & offset = m_SliceOffsets[static_cast<std::size_t>(from[2] - lower[2])];
    for (unsigned int d = 0; d < 2; ++d)
    {
      from[d] = std::clamp(from[d] + offset[d], lower[d], upper[d]);
    }
    it.Set(input->GetPixel(from));
  }
}

template <typename TImage, typename TMaskImage>
bool
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::IsAligned() const
{
  return std::any_of(
    m_SliceOffsets.begin(), m_SliceOffsets.end(), [](const SliceOffset & o) { return o[0] != 0 || o[1] != 0; });
}

template <typename TImage, typename TMaskImage>
double
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::GetLargestOffset() const
{
  const auto & spacing = this->GetOutput()->GetSpacing();
  double       largest = 0.0;
  for (const auto & o : m_SliceOffsets)
  {
    largest =
      std::max(largest, std::hypot(static_cast<double>(o[0]) * spacing[0], static_cast<double>(o[1]) * spacing[1]));
  }
  return largest;
}

template <typename TImage, typename TMaskImage>
std::array<double, 2>
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::OffsetAt(double slice) const
{
  const double last = static_cast<double>(m_SliceOffsets.size() - 1);
  const double at = std::clamp(slice, 0.0, last);
  const auto   below = static_cast<std::size_t>(std::floor(at));
  const auto   above = std::min(below + 1, m_SliceOffsets.size() - 1);
  // Each slice's offset held over the inner 0.6 of the gaps either side of its plane, and a half cosine from one to
  // the next over the gaps' middle 0.4: a mesh edge through a plane, whose ends lie a little either side of it,
  // moves by that slice's offset, not less, so that the mesh cuts the slice where its aligned one cut it.
  const double          t = std::clamp((at - static_cast<double>(below) - 0.3) / 0.4, 0.0, 1.0);
  const double          w = 0.5 * (1.0 - std::cos(itk::Math::pi * t));
  std::array<double, 2> offset;
  for (unsigned int d = 0; d < 2; ++d)
  {
    offset[d] =
      (1.0 - w) * static_cast<double>(m_SliceOffsets[below][d]) + w * static_cast<double>(m_SliceOffsets[above][d]);
  }
  return offset;
}

template <typename TImage, typename TMaskImage>
auto
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::Moved(const SpatialPointType & point, double sign) const
  -> SpatialPointType
{
  if (m_SliceOffsets.empty())
  {
    return point;
  }
  const ImageType * image = this->GetOutput();
  PointType         p;
  p.Fill(0.0);
  for (unsigned int d = 0; d < 3; ++d)
  {
    p[d] = point[d];
  }
  ContinuousIndex<double, 4> index;
  image->TransformPhysicalPointToContinuousIndex(p, index);
  const auto offset = this->OffsetAt(index[2] - static_cast<double>(image->GetLargestPossibleRegion().GetIndex(2)));
  index[0] += sign * offset[0];
  index[1] += sign * offset[1];
  image->TransformContinuousIndexToPhysicalPoint(index, p);
  SpatialPointType moved;
  for (unsigned int d = 0; d < 3; ++d)
  {
    moved[d] = p[d];
  }
  return moved;
}

template <typename TImage, typename TMaskImage>
auto
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::AcquiredPoint(const SpatialPointType & aligned) const
  -> SpatialPointType
{
  return this->Moved(aligned, +1.0);
}

template <typename TImage, typename TMaskImage>
auto
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::AlignedPoint(const SpatialPointType & acquired) const
  -> SpatialPointType
{
  return this->Moved(acquired, -1.0);
}

template <typename TImage, typename TMaskImage>
void
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "SliceOffsets:";
  for (const auto & o : m_SliceOffsets)
  {
    os << " (" << o[0] << ", " << o[1] << ")";
  }
  os << '\n';
}
} // end namespace itk

#endif
