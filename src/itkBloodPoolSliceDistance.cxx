/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkBloodPoolSliceDistance.h"
#include "itkSignedMaurerDistanceMapImageFilter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace itk {

void
BloodPoolSliceDistance::Update()
{
  if (m_Pool.IsNull())
  {
    itkExceptionMacro("no pool: SetPool with the 4-D pool mask");
  }
  const auto region = m_Pool->GetLargestPossibleRegion();
  if (m_Frame >= region.GetSize(3))
  {
    itkExceptionMacro("frame " << m_Frame << " is outside the pool's " << region.GetSize(3) << " frames");
  }
  using SliceType = Image<unsigned char, 2>;
  m_SizeI = static_cast<long>(region.GetSize(0));
  m_SizeJ = static_cast<long>(region.GetSize(1));
  const auto slices = static_cast<long>(region.GetSize(2));
  m_SpacingI = m_Pool->GetSpacing()[0];
  m_SpacingJ = m_Pool->GetSpacing()[1];
  m_Slices.assign(static_cast<size_t>(slices), nullptr);
  for (long k = 0; k < slices; ++k)
  {
    auto slice = SliceType::New();
    slice->SetRegions(SliceType::SizeType{ { region.GetSize(0), region.GetSize(1) } });
    const double sliceSpacing[2] = { m_SpacingI, m_SpacingJ };
    slice->SetSpacing(sliceSpacing);
    slice->Allocate();
    bool any = false;
    for (long j = 0; j < m_SizeJ; ++j)
    {
      for (long i = 0; i < m_SizeI; ++i)
      {
        auto index = region.GetIndex();
        index[0] += i, index[1] += j, index[2] += k, index[3] += m_Frame;
        const bool inside = m_Pool->GetPixel(index) != 0;
        any = any || inside;
        slice->SetPixel({ { i, j } }, inside ? 1 : 0);
      }
    }
    if (!any)
    {
      continue; // no pool in this slice: infinitely far
    }
    auto map = SignedMaurerDistanceMapImageFilter<SliceType, DistanceImageType>::New();
    map->SetInput(slice);
    map->SetUseImageSpacing(true);
    map->SetSquaredDistance(false);
    map->SetInsideIsPositive(false);
    map->Update();
    m_Slices[k] = map->GetOutput();
  }
  auto frameIndex = region.GetIndex();
  frameIndex[3] += m_Frame;
  m_Pool->TransformIndexToPhysicalPoint(frameIndex, m_FramePoint);
}

bool
BloodPoolSliceDistance::HoldsPool(long slice) const
{
  return slice >= 0 && slice < static_cast<long>(m_Slices.size()) && m_Slices[slice].IsNotNull();
}

double
BloodPoolSliceDistance::SignedDistanceAt(long slice, long i, long j) const
{
  return HoldsPool(slice) ? static_cast<double>(m_Slices[slice]->GetPixel({ { i, j } }))
                          : std::numeric_limits<double>::infinity();
}

double
BloodPoolSliceDistance::InSlice(long slice, double ci, double cj, double * gradientI, double * gradientJ) const
{
  if (m_Slices[slice].IsNull())
  {
    return std::numeric_limits<double>::infinity();
  }
  const long   i0 = std::clamp(static_cast<long>(std::floor(ci)), 0L, std::max(0L, m_SizeI - 2));
  const long   j0 = std::clamp(static_cast<long>(std::floor(cj)), 0L, std::max(0L, m_SizeJ - 2));
  const long   i1 = std::min(i0 + 1, m_SizeI - 1), j1 = std::min(j0 + 1, m_SizeJ - 1);
  const double a = ci - i0, b = cj - j0;
  const auto & d = *m_Slices[slice];
  const double d00 = d.GetPixel({ { i0, j0 } }), d10 = d.GetPixel({ { i1, j0 } });
  const double d01 = d.GetPixel({ { i0, j1 } }), d11 = d.GetPixel({ { i1, j1 } });
  if (gradientI != nullptr && gradientJ != nullptr)
  {
    *gradientI = (1 - b) * (d10 - d00) + b * (d11 - d01);
    *gradientJ = (1 - a) * (d01 - d00) + a * (d11 - d10);
  }
  return (1 - a) * (1 - b) * d00 + a * (1 - b) * d10 + (1 - a) * b * d01 + a * b * d11;
}

// The point in the frame's 4-D continuous index (the image's, not the region's).
ContinuousIndex<double, 4>
BloodPoolSliceDistance::ContinuousIndexOf(const PointType & point) const
{
  if (m_Slices.empty())
  {
    itkExceptionMacro("Update() was not called");
  }
  auto q = m_FramePoint;
  for (unsigned int d = 0; d < 3; ++d)
  {
    q[d] = point[d];
  }
  ContinuousIndex<double, 4> c;
  m_Pool->TransformPhysicalPointToContinuousIndex(q, c);
  return c;
}

auto
BloodPoolSliceDistance::Locate(const PointType & point) const -> Location
{
  const auto   c = this->ContinuousIndexOf(point);
  const auto & start = m_Pool->GetLargestPossibleRegion().GetIndex();
  Location     at;
  at.ci = c[0] - start[0];
  at.cj = c[1] - start[1];
  at.ck = c[2] - start[2];
  const auto slices = static_cast<long>(m_Slices.size());
  // A point past the slice's edge: its distance to the edge, added.
  const double ui = std::clamp(at.ci, 0.0, static_cast<double>(m_SizeI - 1));
  const double uj = std::clamp(at.cj, 0.0, static_cast<double>(m_SizeJ - 1));
  const double past = std::hypot((at.ci - ui) * m_SpacingI, (at.cj - uj) * m_SpacingJ);
  const long   k = std::clamp(static_cast<long>(std::lround(at.ck)), 0L, slices - 1);
  const long   towards = at.ck > k ? k + 1 : k - 1;
  at.slice = k;
  at.distance = std::max(0.0, InSlice(k, ui, uj)) + past;
  if (towards >= 0 && towards < slices)
  {
    const double other = std::max(0.0, InSlice(towards, ui, uj)) + past;
    if (other < at.distance)
    {
      at.slice = towards;
      at.distance = other;
    }
  }
  return at;
}

double
BloodPoolSliceDistance::SliceCoordinate(const PointType & point) const
{
  return this->ContinuousIndexOf(point)[2];
}

double
BloodPoolSliceDistance::Evaluate(const PointType & point) const
{
  return Locate(point).distance;
}

auto
BloodPoolSliceDistance::PullTowardsPool(const PointType & point) const -> PointType
{
  Location at = Locate(point);
  if (!(at.distance > 0.0))
  {
    return point;
  }
  if (!std::isfinite(at.distance))
  {
    // Over a slice beyond the pool's last: back to the pool's end face, half a slice past its last slice, where
    // the pool is closed (as the summation of discs counts it), a little inside so that it measures there.
    long nearest = -1;
    for (long k = 0; k < static_cast<long>(m_Slices.size()); ++k)
    {
      if (m_Slices[k].IsNotNull() && (nearest < 0 || std::abs(k - at.ck) < std::abs(nearest - at.ck)))
      {
        nearest = k;
      }
    }
    if (nearest < 0)
    {
      return point; // no pool in this frame
    }
    at.slice = nearest;
    at.ck = nearest + (at.ck > nearest ? 0.45 : -0.45);
  }
  // Down the distance map in the slice's plane: a Euclidean distance has a unit gradient, so a Newton step
  // of the distance along it lands on the outline; a few steps settle where the nearest pool pixel changes.
  double       ci = std::clamp(at.ci, 0.0, static_cast<double>(m_SizeI - 1));
  double       cj = std::clamp(at.cj, 0.0, static_cast<double>(m_SizeJ - 1));
  const double close = 0.1 * std::min(m_SpacingI, m_SpacingJ);
  for (unsigned int step = 0; step < 20; ++step)
  {
    double       gi = 0.0, gj = 0.0;
    const double distance = InSlice(at.slice, ci, cj, &gi, &gj);
    if (distance <= close)
    {
      break;
    }
    // The gradient in mm per mm, from the change per pixel.
    const double xi = gi / m_SpacingI, xj = gj / m_SpacingJ;
    const double norm2 = xi * xi + xj * xj;
    if (!(norm2 > 1e-12))
    {
      break;
    }
    ci = std::clamp(ci - distance * xi / norm2 / m_SpacingI, 0.0, static_cast<double>(m_SizeI - 1));
    cj = std::clamp(cj - distance * xj / norm2 / m_SpacingJ, 0.0, static_cast<double>(m_SizeJ - 1));
  }
  const auto &               start = m_Pool->GetLargestPossibleRegion().GetIndex();
  ContinuousIndex<double, 4> c;
  c[0] = start[0] + ci;
  c[1] = start[1] + cj;
  c[2] = start[2] + at.ck;
  c[3] = start[3] + m_Frame;
  PoolImageType::PointType q;
  m_Pool->TransformContinuousIndexToPhysicalPoint(c, q);
  PointType pulled;
  for (unsigned int d = 0; d < 3; ++d)
  {
    pulled[d] = q[d];
  }
  return pulled;
}

void
BloodPoolSliceDistance::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Pool: " << m_Pool.GetPointer() << std::endl;
  os << indent << "Frame: " << m_Frame << std::endl;
  os << indent << "Slices with a distance map: "
     << std::count_if(m_Slices.begin(), m_Slices.end(), [](const auto & s) { return s.IsNotNull(); }) << " of "
     << m_Slices.size() << std::endl;
  os << indent << "SizeI, SizeJ: " << m_SizeI << ", " << m_SizeJ << std::endl;
  os << indent << "SpacingI, SpacingJ: " << m_SpacingI << ", " << m_SpacingJ << std::endl;
  os << indent << "FramePoint: " << m_FramePoint << std::endl;
}

} // end namespace itk
