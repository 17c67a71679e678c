/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBreathHoldSliceAlignmentImageFilter_hxx
#define itkBreathHoldSliceAlignmentImageFilter_hxx

#include "itkBreathHoldSliceAlignmentImageFilter.h"

#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkImageRegionIteratorWithIndex.h"
#include "itkMath.h"

#include <algorithm>
#include <cmath>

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
  if (m_Frame >= region.GetSize(3))
  {
    itkExceptionMacro("Frame " << m_Frame << " is outside the image's " << region.GetSize(3) << " frames");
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
void
BreathHoldSliceAlignmentImageFilter<TImage, TMaskImage>::GenerateData()
{
  const ImageType *     input = this->GetInput();
  const MaskImageType * mask = this->GetMaskImage();
  const auto            region = input->GetLargestPossibleRegion();
  const auto            columns = static_cast<IndexValueType>(region.GetSize(0));
  const auto            rows = static_cast<IndexValueType>(region.GetSize(1));
  const auto            slices = region.GetSize(2);

  // Each slice's pool at Frame: a mask of the slice, and its pixels (column, row).
  std::vector<std::vector<unsigned char>> pool(slices, std::vector<unsigned char>(columns * rows, 0));
  std::vector<std::vector<SliceOffset>>   pixels(slices);
  auto                                    frame = region;
  frame.SetIndex(3, region.GetIndex(3) + static_cast<IndexValueType>(m_Frame));
  frame.SetSize(3, 1);
  for (ImageRegionConstIteratorWithIndex<MaskImageType> it(mask, frame); !it.IsAtEnd(); ++it)
  {
    if (it.Get() != 0)
    {
      const auto &         index = it.GetIndex();
      const auto           z = static_cast<std::size_t>(index[2] - region.GetIndex(2));
      const IndexValueType x = index[0] - region.GetIndex(0), y = index[1] - region.GetIndex(1);
      pool[z][y * columns + x] = 1;
      pixels[z].push_back({ x, y });
    }
  }
  // The pixels of slice z's pool that, with z moved by `move` (aligned pixel i is acquired pixel i + move), lie over
  // slice `inner`'s pool as aligned.
  const auto overlap = [&](std::size_t z, const SliceOffset & move, std::size_t inner) {
    SizeValueType n = 0;
    for (const auto & p : pixels[z])
    {
      const IndexValueType x = p[0] - move[0] + m_SliceOffsets[inner][0];
      const IndexValueType y = p[1] - move[1] + m_SliceOffsets[inner][1];
      n += x >= 0 && x < columns && y >= 0 && y < rows && pool[inner][y * columns + x];
    }
    return n;
  };
  // The relative moves to try, nearest first, so that of equal agreements the smallest move wins.
  const auto               spacing = input->GetSpacing();
  const auto               reachX = static_cast<IndexValueType>(std::floor(MaximumOffset / spacing[0]));
  const auto               reachY = static_cast<IndexValueType>(std::floor(MaximumOffset / spacing[1]));
  std::vector<SliceOffset> moves;
  for (IndexValueType dy = -reachY; dy <= reachY; ++dy)
  {
    for (IndexValueType dx = -reachX; dx <= reachX; ++dx)
    {
      if (std::hypot(static_cast<double>(dx) * spacing[0], static_cast<double>(dy) * spacing[1]) <= MaximumOffset)
      {
        moves.push_back({ dx, dy });
      }
    }
  }
  std::stable_sort(moves.begin(), moves.end(), [](const SliceOffset & a, const SliceOffset & b) {
    return a[0] * a[0] + a[1] * a[1] < b[0] * b[0] + b[1] * b[1];
  });
  // From the middle one of the slices that hold pool (the ventricle's middle) outwards, each slice's offset: the
  // move, within MaximumOffset of its inner neighbour's, that lays its pool most over its inner neighbour's as
  // aligned (of equal ones the smallest: a small pool lies wholly inside a larger one in many places); the
  // neighbour's own where that lays it over within AgreementGain of the most (a cavity's shape changes from slice
  // to slice: a smaller gain moves the slices of an aligned stack by a pixel back and forth). A slice without pool,
  // or beside one without, and the pool's two end slices keep their neighbour's.
  std::vector<std::size_t> held;
  for (std::size_t z = 0; z < slices; ++z)
  {
    if (!pixels[z].empty())
    {
      held.push_back(z);
    }
  }
  m_SliceOffsets.assign(slices, { 0, 0 });
  const std::size_t middle = held.empty() ? 0 : held[held.size() / 2];
  for (const long step : { -1L, +1L })
  {
    for (long z = static_cast<long>(middle) + step; z >= 0 && z < static_cast<long>(slices); z += step)
    {
      const auto here = static_cast<std::size_t>(z);
      const auto inner = static_cast<std::size_t>(z - step);
      m_SliceOffsets[here] = m_SliceOffsets[inner];
      // An end slice's pool is partial (the apex's cap; the base, open to the atrium or the outflow tract), and its
      // shape says little of where the heart lay in its breath-hold.
      if (pixels[here].empty() || pixels[inner].empty() || here == held.front() || here == held.back())
      {
        continue;
      }
      const auto  kept = overlap(here, m_SliceOffsets[inner], inner);
      auto        best = kept;
      SliceOffset chosen = m_SliceOffsets[inner];
      for (const auto & relative : moves)
      {
        const SliceOffset move{ m_SliceOffsets[inner][0] + relative[0], m_SliceOffsets[inner][1] + relative[1] };
        const auto        a = overlap(here, move, inner);
        if (a > best)
        {
          best = a;
          chosen = move;
        }
      }
      if (static_cast<double>(kept) < (1.0 - AgreementGain) * static_cast<double>(best))
      {
        m_SliceOffsets[here] = chosen;
      }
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
  os << indent << "Frame: " << m_Frame << '\n';
  os << indent << "SliceOffsets:";
  for (const auto & o : m_SliceOffsets)
  {
    os << " (" << o[0] << ", " << o[1] << ")";
  }
  os << '\n';
}
} // end namespace itk

#endif
