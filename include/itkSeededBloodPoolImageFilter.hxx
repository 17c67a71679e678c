/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkSeededBloodPoolImageFilter_hxx
#define itkSeededBloodPoolImageFilter_hxx

#include "itkSeededBloodPoolImageFilter.h"

#include "itkBinaryDilateImageFilter.h"
#include "itkBinaryFillholeImageFilter.h"
#include "itkBinaryMorphologicalClosingImageFilter.h"
#include "itkBinaryMorphologicalOpeningImageFilter.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkConnectedComponentImageFilter.h"
#include "itkExtractImageFilter.h"
#include "itkFlatStructuringElement.h"
#include "itkImageRegionConstIterator.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkImageRegionIterator.h"
#include "itkImageRegionIteratorWithIndex.h"
#include "itkProgressReporter.h"
#include "itkSliceBySliceImageFilter.h"

#include <cmath>
#include <limits>
#include <map>

namespace itk {
namespace SeededBloodPoolDetail {
using MaskType = Image<unsigned char, 3>;
using Mask2DType = Image<unsigned char, 2>;

/** An in-plane disc (x, y; one slice thick) of the given radius in mm, at least one pixel. */
inline FlatStructuringElement<3>
InPlaneDisc(const MaskType * mask, double radius)
{
  FlatStructuringElement<3>::RadiusType r;
  r[0] = std::max<SizeValueType>(1, static_cast<SizeValueType>(std::lround(radius / mask->GetSpacing()[0])));
  r[1] = std::max<SizeValueType>(1, static_cast<SizeValueType>(std::lround(radius / mask->GetSpacing()[1])));
  r[2] = 0;
  return FlatStructuringElement<3>::Ball(r);
}

inline MaskType::Pointer
Dilate(const MaskType * mask, double radius)
{
  auto dilate = BinaryDilateImageFilter<MaskType, MaskType, FlatStructuringElement<3>>::New();
  dilate->SetInput(mask);
  dilate->SetKernel(InPlaneDisc(mask, radius));
  dilate->SetForegroundValue(1);
  dilate->SetBackgroundValue(0);
  dilate->Update();
  return dilate->GetOutput();
}

/** a AND b, voxel by voxel (the same grid). */
inline MaskType::Pointer
Intersection(const MaskType * a, const MaskType * b)
{
  auto out = MaskType::New();
  out->CopyInformation(a);
  out->SetRegions(a->GetLargestPossibleRegion());
  out->Allocate();
  ImageRegionConstIterator<MaskType> ia(a, a->GetLargestPossibleRegion());
  ImageRegionConstIterator<MaskType> ib(b, b->GetLargestPossibleRegion());
  ImageRegionIterator<MaskType>      io(out, out->GetLargestPossibleRegion());
  for (; !io.IsAtEnd(); ++ia, ++ib, ++io)
  {
    io.Set(ia.Get() && ib.Get() ? 1 : 0);
  }
  return out;
}
} // namespace SeededBloodPoolDetail

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::VerifyPreconditions() ITKv5_CONST
{
  Superclass::VerifyPreconditions();
  if (m_BoundingBox.IsEmpty())
  {
    itkExceptionMacro("the bounding box " << m_BoundingBox << " is empty: give one with X1 > X0, Y1 > Y0, Z1 > Z0");
  }
  const auto frames = this->GetInput()->GetLargestPossibleRegion().GetSize(3);
  if (m_ReferenceFrame >= frames)
  {
    itkExceptionMacro("ReferenceFrame " << m_ReferenceFrame << " is outside the image's " << frames << " frames");
  }
  if (m_HasSeedPoint && !m_BoundingBox.Contains(m_SeedPoint))
  {
    itkExceptionMacro("the seed " << m_SeedPoint << " mm is outside the bounding box " << m_BoundingBox);
  }
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::GenerateInputRequestedRegion()
{
  Superclass::GenerateInputRequestedRegion();
  if (auto * input = const_cast<InputImageType *>(this->GetInput()))
  {
    input->SetRequestedRegionToLargestPossibleRegion();
  }
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::GenerateData()
{
  const InputImageType * input = this->GetInput();
  OutputImageType *      output = this->GetOutput();
  output->SetBufferedRegion(output->GetRequestedRegion());
  output->Allocate();
  output->FillBuffer(0);

  // The box's voxels and room around them for the closing and the ring, every frame.
  const auto &         spacing = input->GetSpacing();
  const double         around = m_ClosingRadius + m_RingWidth + m_BridgeRadius;
  const IndexValueType padding = 1 + static_cast<IndexValueType>(std::ceil(around / std::min(spacing[0], spacing[1])));
  const auto           region = m_BoundingBox.ToImageRegion(input, padding);
  const unsigned int   frames = static_cast<unsigned int>(input->GetLargestPossibleRegion().GetSize(3));
  m_Levels.assign(frames, Levels{});
  m_PoolVoxels.assign(frames, 0);
  m_PoolCentroids.assign(frames, SpatialPointType{});

  ProgressReporter  progress(this, 0, frames);
  MaskType::Pointer previous;
  MaskType::Pointer inBox;
  for (unsigned int k = 0; k < frames; ++k)
  {
    const unsigned int f = (m_ReferenceFrame + k) % frames;
    const auto         frame = this->ExtractFrame(f, region);
    if (inBox.IsNull())
    {
      inBox = this->InsideBox(frame);
    }
    m_Levels[f] = this->TwoMeansLevels(frame, inBox);
    const auto bright = this->BrightVoxels(frame, inBox, m_Levels[f].split);

    auto opening = BinaryMorphologicalOpeningImageFilter<MaskType, MaskType, FlatStructuringElement<3>>::New();
    opening->SetInput(bright);
    opening->SetKernel(SeededBloodPoolDetail::InPlaneDisc(bright, m_BridgeRadius));
    opening->SetForegroundValue(1);
    opening->SetBackgroundValue(0);
    opening->Update();

    const auto     component = this->ComponentOfInterest(opening->GetOutput(), previous, f);
    const Levels & l = m_Levels[f];
    const auto     notWall = this->BrightVoxels(frame, inBox, l.dark + m_WallFraction * (l.split - l.dark));
    const auto     pool = this->TakeInWallStructures(component, bright, notWall, inBox);
    this->DropSlicesNotRingedByWall(pool, frame, m_Levels[f].split);
    this->StoreFrame(pool, f);
    previous = component;
    progress.CompletedPixel();
    if (this->GetAbortGenerateData())
    {
      ProcessAborted abort(__FILE__, __LINE__);
      abort.SetDescription("SeededBloodPoolImageFilter: aborted by the user");
      throw abort;
    }
  }
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::ExtractFrame(
  unsigned int                                frame,
  const typename InputImageType::RegionType & region) const -> typename FrameImageType::Pointer
{
  auto extraction = region;
  extraction.SetIndex(3, this->GetInput()->GetLargestPossibleRegion().GetIndex(3) + static_cast<IndexValueType>(frame));
  extraction.SetSize(3, 0);
  auto extract = ExtractImageFilter<InputImageType, FrameImageType>::New();
  extract->SetInput(this->GetInput());
  extract->SetExtractionRegion(extraction);
  extract->SetDirectionCollapseToSubmatrix();
  extract->Update();
  typename FrameImageType::Pointer out = extract->GetOutput();
  out->DisconnectPipeline();
  return out;
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::InsideBox(const FrameImageType * frame) const
  -> MaskType::Pointer
{
  auto mask = MaskType::New();
  mask->CopyInformation(frame);
  mask->SetRegions(frame->GetLargestPossibleRegion());
  mask->Allocate();
  for (ImageRegionIteratorWithIndex<MaskType> it(mask, mask->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    typename MaskType::PointType p;
    mask->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    SpatialPointType q;
    for (unsigned int d = 0; d < 3; ++d)
    {
      q[d] = p[d];
    }
    it.Set(m_BoundingBox.Contains(q) ? 1 : 0);
  }
  return mask;
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::TwoMeansLevels(const FrameImageType * frame,
                                                                      const MaskType *       inBox) const -> Levels
{
  std::vector<float>                       values;
  ImageRegionConstIterator<FrameImageType> it(frame, frame->GetLargestPossibleRegion());
  ImageRegionConstIterator<MaskType>       m(inBox, inBox->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it, ++m)
  {
    if (m.Get())
    {
      values.push_back(it.Get());
    }
  }
  std::vector<float> sorted = values;
  const float        split =
    ClusterBoundaryDetail::ExactTwoMeansThreshold(sorted.data(), static_cast<unsigned int>(sorted.size()), 1e-12, -1.0);
  if (values.size() < 10 || !std::isfinite(split))
  {
    itkExceptionMacro("the box holds " << values.size()
                                       << " voxels of one grey value or too few: no blood pool can be told from wall");
  }
  double low = 0.0, high = 0.0, lowCount = 0.0;
  for (const float v : values)
  {
    (v <= split ? low : high) += v;
    lowCount += v <= split ? 1.0 : 0.0;
  }
  Levels levels;
  levels.dark = low / lowCount;
  levels.bright = high / (static_cast<double>(values.size()) - lowCount);
  levels.split = split;
  return levels;
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::BrightVoxels(const FrameImageType * frame,
                                                                    const MaskType *       inBox,
                                                                    double split) const -> MaskType::Pointer
{
  auto bright = MaskType::New();
  bright->CopyInformation(frame);
  bright->SetRegions(frame->GetLargestPossibleRegion());
  bright->Allocate();
  ImageRegionConstIterator<FrameImageType> it(frame, frame->GetLargestPossibleRegion());
  ImageRegionConstIterator<MaskType>       m(inBox, inBox->GetLargestPossibleRegion());
  ImageRegionIterator<MaskType>            o(bright, bright->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it, ++m, ++o)
  {
    o.Set(m.Get() && it.Get() > split ? 1 : 0);
  }
  return bright;
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::ComponentOfInterest(const MaskType * opened,
                                                                           const MaskType * previous,
                                                                           unsigned int     frame) const
  -> MaskType::Pointer
{
  auto components = ConnectedComponentImageFilter<MaskType, LabelImageType, MaskType>::New();
  components->SetInput(opened);
  components->SetFullyConnected(false);
  components->SetBackgroundValue(0);
  components->Update();
  const LabelImageType * labels = components->GetOutput();

  // The reference frame: the component nearest to the seed. Later frames: the one that overlaps the
  // previous frame's component most (the pool moves; the seed may not stay inside it).
  unsigned int                                      chosen = 0;
  ImageRegionConstIteratorWithIndex<LabelImageType> it(labels, labels->GetLargestPossibleRegion());
  if (previous != nullptr)
  {
    std::map<unsigned int, SizeValueType> overlap;
    ImageRegionConstIterator<MaskType>    p(previous, previous->GetLargestPossibleRegion());
    for (; !it.IsAtEnd(); ++it, ++p)
    {
      if (it.Get() != 0 && p.Get())
      {
        ++overlap[it.Get()];
      }
    }
    SizeValueType best = 0;
    for (const auto & [label, count] : overlap)
    {
      if (count > best)
      {
        best = count;
        chosen = label;
      }
    }
    if (chosen == 0)
    {
      itkExceptionMacro("the blood pool of the previous frame has no bright voxels under it in frame "
                        << frame << ": the pool was lost (is the box around the chamber over the whole cycle?)");
    }
  }
  else
  {
    const SpatialPointType seed = this->GetSeedPoint();
    double                 nearest = std::numeric_limits<double>::infinity();
    for (; !it.IsAtEnd(); ++it)
    {
      if (it.Get() == 0)
      {
        continue;
      }
      typename LabelImageType::PointType p;
      labels->TransformIndexToPhysicalPoint(it.GetIndex(), p);
      double d2 = 0.0;
      for (unsigned int d = 0; d < 3; ++d)
      {
        d2 += (p[d] - seed[d]) * (p[d] - seed[d]);
      }
      if (d2 < nearest)
      {
        nearest = d2;
        chosen = it.Get();
      }
    }
    if (chosen == 0 || std::sqrt(nearest) > m_MaximumSeedDistance)
    {
      itkExceptionMacro("no blood pool (grey values above the split "
                        << m_Levels[frame].split << ") within " << m_MaximumSeedDistance << " mm of the seed " << seed
                        << " mm in frame " << frame << ": give a seed inside the cavity");
    }
  }
  auto component = MaskType::New();
  component->CopyInformation(labels);
  component->SetRegions(labels->GetLargestPossibleRegion());
  component->Allocate();
  ImageRegionConstIterator<LabelImageType> l(labels, labels->GetLargestPossibleRegion());
  ImageRegionIterator<MaskType>            o(component, component->GetLargestPossibleRegion());
  for (; !l.IsAtEnd(); ++l, ++o)
  {
    o.Set(l.Get() == chosen ? 1 : 0);
  }
  return component;
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::TakeInWallStructures(const MaskType * component,
                                                                            const MaskType * bright,
                                                                            const MaskType * notWall,
                                                                            const MaskType * inBox) const
  -> MaskType::Pointer
{
  namespace detail = SeededBloodPoolDetail;
  // Give back the component's own edge that the opening trimmed (the blood between trabeculae), but not
  // the bridges: only bright voxels within one opening radius of the component.
  MaskType::Pointer pool = detail::Intersection(detail::Dilate(component, m_BridgeRadius), bright);
  // The trabeculated layer between the bright blood and the compact wall is grey, not dark: the experts'
  // contour runs outside it. Grow into it, a pixel at a time (a geodesic dilation), while above the wall level.
  const auto steps = static_cast<int>(std::lround(m_TrabecularDepth / pool->GetSpacing()[0]));
  for (int s = 0; s < steps; ++s)
  {
    pool = detail::Intersection(detail::Dilate(pool, 0.0), notWall);
  }
  if (m_ClosingRadius > 0.0)
  {
    auto closing = BinaryMorphologicalClosingImageFilter<MaskType, MaskType, FlatStructuringElement<3>>::New();
    closing->SetInput(pool);
    closing->SetKernel(detail::InPlaneDisc(pool, m_ClosingRadius));
    closing->SetForegroundValue(1);
    closing->SetSafeBorder(true);
    closing->Update();
    pool = closing->GetOutput();
  }
  // Holes per slice: a papillary muscle is enclosed in its slice, not in 3-D.
  using FillType = BinaryFillholeImageFilter<detail::Mask2DType>;
  auto fill = FillType::New();
  fill->SetForegroundValue(1);
  fill->SetFullyConnected(false);
  auto bySlice = SliceBySliceImageFilter<MaskType, MaskType, FillType>::New();
  bySlice->SetFilter(fill);
  bySlice->SetDimension(2);
  bySlice->SetInput(pool);
  bySlice->Update();
  return detail::Intersection(bySlice->GetOutput(), inBox);
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::DropSlicesNotRingedByWall(MaskType *             pool,
                                                                                 const FrameImageType * frame,
                                                                                 double                 split) const
{
  const auto                                  region = pool->GetLargestPossibleRegion();
  const SizeValueType                         slices = region.GetSize(2);
  std::vector<double>                         area(slices, 0.0), ring(slices, 0.0), dark(slices, 0.0);
  const auto                                  grown = SeededBloodPoolDetail::Dilate(pool, m_RingWidth);
  ImageRegionConstIteratorWithIndex<MaskType> p(pool, region);
  ImageRegionConstIterator<MaskType>          g(grown, region);
  ImageRegionConstIterator<FrameImageType>    v(frame, region);
  for (; !p.IsAtEnd(); ++p, ++g, ++v)
  {
    const auto z = static_cast<SizeValueType>(p.GetIndex()[2] - region.GetIndex(2));
    area[z] += p.Get() ? 1.0 : 0.0;
    if (g.Get() && !p.Get())
    {
      ring[z] += 1.0;
      dark[z] += v.Get() <= split ? 1.0 : 0.0;
    }
  }
  const auto        largest = static_cast<SizeValueType>(std::max_element(area.begin(), area.end()) - area.begin());
  std::vector<bool> keep(slices, false);
  for (const int step : { -1, +1 })
  {
    for (auto z = static_cast<long>(largest); z >= 0 && z < static_cast<long>(slices); z += step)
    {
      const bool ringed = area[z] > 0.0 && ring[z] > 0.0 && dark[z] >= m_MinimumRingShare * ring[z];
      if (!ringed)
      {
        break;
      }
      keep[z] = true;
    }
  }
  if (m_MinimumRingShare == 0.0)
  {
    keep.assign(slices, true);
  }
  for (ImageRegionIteratorWithIndex<MaskType> it(pool, region); !it.IsAtEnd(); ++it)
  {
    if (!keep[it.GetIndex()[2] - region.GetIndex(2)])
    {
      it.Set(0);
    }
  }
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::StoreFrame(const MaskType * pool, unsigned int frame)
{
  OutputImageType *                           output = this->GetOutput();
  SizeValueType                               count = 0;
  SpatialPointType                            sum{};
  ImageRegionConstIteratorWithIndex<MaskType> it(pool, pool->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    if (!it.Get())
    {
      continue;
    }
    typename OutputImageType::IndexType index;
    for (unsigned int d = 0; d < 3; ++d)
    {
      index[d] = it.GetIndex()[d];
    }
    index[3] = output->GetLargestPossibleRegion().GetIndex(3) + static_cast<IndexValueType>(frame);
    output->SetPixel(index, 1);
    typename MaskType::PointType p;
    pool->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    for (unsigned int d = 0; d < 3; ++d)
    {
      sum[d] += p[d];
    }
    ++count;
  }
  m_PoolVoxels[frame] = count;
  for (unsigned int d = 0; d < 3; ++d)
  {
    m_PoolCentroids[frame][d] = count > 0 ? sum[d] / static_cast<double>(count) : 0.0;
  }
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "BoundingBox: " << m_BoundingBox << std::endl;
  os << indent << "SeedPoint: " << m_SeedPoint << std::endl;
  os << indent << "HasSeedPoint: " << m_HasSeedPoint << std::endl;
  os << indent << "ReferenceFrame: " << m_ReferenceFrame << std::endl;
  os << indent << "BridgeRadius: " << m_BridgeRadius << std::endl;
  os << indent << "ClosingRadius: " << m_ClosingRadius << std::endl;
  os << indent << "TrabecularDepth: " << m_TrabecularDepth << std::endl;
  os << indent << "WallFraction: " << m_WallFraction << std::endl;
  os << indent << "RingWidth: " << m_RingWidth << std::endl;
  os << indent << "MinimumRingShare: " << m_MinimumRingShare << std::endl;
  os << indent << "MaximumSeedDistance: " << m_MaximumSeedDistance << std::endl;
  os << indent << "Levels: " << m_Levels.size() << " frames" << std::endl;
  os << indent << "PoolVoxels: " << m_PoolVoxels.size() << " frames" << std::endl;
  os << indent << "PoolCentroids: " << m_PoolCentroids.size() << " frames" << std::endl;
}
} // end namespace itk

#endif
