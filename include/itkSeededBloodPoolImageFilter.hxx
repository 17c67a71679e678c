/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkSeededBloodPoolImageFilter_hxx
#define itkSeededBloodPoolImageFilter_hxx

#include "itkSeededBloodPoolImageFilter.h"

#include "itkBinaryDilateImageFilter.h"
#include "itkBinaryErodeImageFilter.h"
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
#include "itkInPlaceQuantile.h"
#include "itkSliceBySliceImageFilter.h"
#include "itkSliceShapeCompletion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>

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

/** The mask dilated or eroded (TMorphology: BinaryDilateImageFilter, BinaryErodeImageFilter) by an in-plane disc. */
template <template <typename, typename, typename> class TMorphology>
inline MaskType::Pointer
InPlaneMorphology(const MaskType * mask, double radius)
{
  auto morphology = TMorphology<MaskType, MaskType, FlatStructuringElement<3>>::New();
  morphology->SetInput(mask);
  morphology->SetKernel(InPlaneDisc(mask, radius));
  morphology->SetForegroundValue(1);
  morphology->SetBackgroundValue(0);
  morphology->Update();
  return morphology->GetOutput();
}

inline MaskType::Pointer
Dilate(const MaskType * mask, double radius)
{
  return InPlaneMorphology<BinaryDilateImageFilter>(mask, radius);
}

inline MaskType::Pointer
Erode(const MaskType * mask, double radius)
{
  return InPlaneMorphology<BinaryErodeImageFilter>(mask, radius);
}

/** A copy of the mask, on the same grid. */
inline MaskType::Pointer
Copy(const MaskType * mask)
{
  auto out = MaskType::New();
  out->CopyInformation(mask);
  out->SetRegions(mask->GetLargestPossibleRegion());
  out->Allocate();
  std::copy(mask->GetBufferPointer(),
            mask->GetBufferPointer() + mask->GetLargestPossibleRegion().GetNumberOfPixels(),
            out->GetBufferPointer());
  return out;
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

/** The marker within the mask, grown in-plane a pixel at a time through the mask (a geodesic dilation) for at most
 * maximumSteps, or until it stops growing (maximumSteps < 0: only then). In-plane: ITK's
 * BinaryReconstructionByDilationImageFilter connects across slices too. */
inline MaskType::Pointer
GeodesicDilationInPlane(const MaskType * marker, const MaskType * mask, int maximumSteps)
{
  const auto count = [](const MaskType * m) {
    return std::count(m->GetBufferPointer(),
                      m->GetBufferPointer() + m->GetBufferedRegion().GetNumberOfPixels(),
                      static_cast<unsigned char>(1));
  };
  MaskType::Pointer grown = Intersection(marker, mask);
  auto              before = count(grown);
  for (int step = 0; maximumSteps < 0 || step < maximumSteps; ++step)
  {
    grown = Intersection(Dilate(grown, 0.0), mask);
    const auto after = count(grown);
    if (after == before)
    {
      break;
    }
    before = after;
  }
  return grown;
}

/** From slice start outwards, each slice of mask (in place) keeps only what lies within widening (mm, in-plane) of its
 * inner neighbour's slice as kept, and, where always is given, its voxels too: the cavity's wall runs smoothly along
 * its axis. A widening past the slices' extent keeps everything (and a disc that large would take long to apply). */
inline void
KeepWithinWidenedInnerNeighbours(MaskType * mask, const MaskType * always, SizeValueType start, double widening)
{
  const auto          size = mask->GetLargestPossibleRegion().GetSize();
  const SizeValueType plane = size[0] * size[1];
  const auto          slices = static_cast<long>(size[2]);
  const auto &        spacing = mask->GetSpacing();
  if (widening >= std::hypot(static_cast<double>(size[0]) * spacing[0], static_cast<double>(size[1]) * spacing[1]))
  {
    return;
  }
  unsigned char *       out = mask->GetBufferPointer();
  const unsigned char * kept = always != nullptr ? always->GetBufferPointer() : nullptr;
  // One slice's grid: the disc is in-plane, so the inner neighbour's slice is grown on it alone.
  auto region = mask->GetLargestPossibleRegion();
  region.SetSize(2, 1);
  auto inner = MaskType::New();
  inner->CopyInformation(mask);
  inner->SetRegions(region);
  inner->Allocate();
  for (const long step : { -1L, +1L })
  {
    for (long z = static_cast<long>(start) + step; z >= 0 && z < slices; z += step)
    {
      std::copy(out + (z - step) * plane, out + (z - step + 1) * plane, inner->GetBufferPointer());
      inner->Modified();
      const auto            widened = Dilate(inner, widening);
      const unsigned char * near = widened->GetBufferPointer();
      for (SizeValueType i = 0; i < plane; ++i)
      {
        const SizeValueType q = static_cast<SizeValueType>(z) * plane + i;
        out[q] = (kept != nullptr && kept[q]) || (out[q] && near[i]) ? 1 : 0;
      }
    }
  }
}

/** The entry of entries (each with a `slice`) for the slice, appended with zero counts where there is none yet: the
 * per-slice tallies the pool's steps keep over the frames. */
template <typename TEntry>
TEntry &
EntryOfSlice(std::vector<TEntry> & entries, IndexValueType slice)
{
  const auto found =
    std::find_if(entries.begin(), entries.end(), [slice](const TEntry & e) { return e.slice == slice; });
  if (found != entries.end())
  {
    return *found;
  }
  TEntry entry{};
  entry.slice = slice;
  entries.push_back(entry);
  return entries.back();
}

/** The median of values, the mean of the two middle ones where their count is even (values must not be empty):
 * the upper median alone tips a comparison of two halves of a short cycle by a whole frame's value. */
inline double
Median(std::vector<double> values)
{
  const auto   half = values.size() / 2;
  const double upper = MedianInPlace(values);
  if (values.size() % 2 == 1)
  {
    return upper;
  }
  // After nth_element the values below the upper median's place are all at most it: the lower one is their largest.
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(half)));
}

/** Where a slice's blood lies, read off its pool: the upper quartile of the pool's grey values lies above the
 * partial volume at the pool's edge and the wall a pool takes in where the wall rises above the split, and below
 * the few hot spots of inflow. */
constexpr double poolBloodQuantile = 0.75;

/** The fewest voxels of the pool and of its ring a sector must hold for its own edge level (LocalEdgeLevels). */
constexpr std::size_t minimumSectorVoxels = 10;

/** A brightened slice's split factor from which its first pass's pool is taken to hold its wall (step 8). */
constexpr double wallTakenInSplitFactor = 1.1;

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
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::EnlargeOutputRequestedRegion(DataObject * output)
{
  Superclass::EnlargeOutputRequestedRegion(output);
  output->SetRequestedRegionToLargestPossibleRegion();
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
  m_SliceBloodLevels.assign(frames, {});

  m_DarkenedSlices.clear();
  m_DarkenedSlicesSplitAlone = false;
  m_BrightenedSlices.clear();
  m_BrightenedSlicesSplitHigher = false;
  m_SliceShading.clear();
  m_LoweredSlices.clear();
  m_RaisedSlices.clear();
  m_InPlaneShading.clear();
  m_ShadedExtension.clear();
  m_EndSlicesGrownInSystole.clear();
  // The first pass splits every slice at its frame's split; a second, where slices are darkened or brightened or
  // shaded across their plane, splits those at their own levels (SplitDarkenedSlicesAlone,
  // SplitBrightenedSlicesHigher, FollowInPlaneShading).
  this->SegmentFrames(region, {}, true, 0.0, 0.5);
  if (m_SliceLevelNeighbourhood > 0.0)
  {
    this->MeasureSliceBloodLevelsNearThePool(region);
  }
  this->FindDarkenedSlices();
  this->FindBrightenedSlices();
  if (m_FollowInPlaneShading)
  {
    this->FindInPlaneShading();
  }
  std::map<IndexValueType, double> factors;
  if (m_SplitDarkenedSlicesAlone)
  {
    for (const auto & darkened : m_DarkenedSlices)
    {
      factors[darkened.slice] = darkened.splitFactor;
      if (darkened.splitFactor < 1.0)
      {
        m_LoweredSlices.insert(darkened.slice);
      }
    }
  }
  if (m_SplitBrightenedSlicesHigher)
  {
    for (const auto & brightened : m_BrightenedSlices)
    {
      factors[brightened.slice] = brightened.splitFactor;
      // Brightened by a tenth or more (a coil beside the apex: SC-HF-I-2's apical slices up to 1.45), the first
      // pass's pool took the wall in and its plane is not the coil's; a coil beside the ventricle brightens the pools
      // of the slices it shades across by a few percent only (the phantom under a chest coil: 1.01-1.05).
      if (brightened.splitFactor >= SeededBloodPoolDetail::wallTakenInSplitFactor)
      {
        m_RaisedSlices.insert(brightened.slice);
      }
    }
  }
  if (!factors.empty() || !m_InPlaneShading.empty())
  {
    // The levels do not depend on the pool: the first pass's stand, their pool voxels counted again (MeasureFrames).
    output->FillBuffer(0);
    this->SegmentFrames(region, factors, false, 0.5, 0.5);
    m_DarkenedSlicesSplitAlone = m_SplitDarkenedSlicesAlone && !m_DarkenedSlices.empty();
    m_BrightenedSlicesSplitHigher = m_SplitBrightenedSlicesHigher && !m_BrightenedSlices.empty();
  }
  if (m_DropEndSlicesGrowingInSystole)
  {
    this->DropEndSlicesGrowingInSystole();
  }
}

// Step 9. Systole and diastole are the pool's: the half of the frames where the rest of the pool (without the end
// slice judged) holds least, and the others. Two frames alone (the pool's smallest and largest) were not enough: a
// pool that takes a neighbour in for a few frames moves its extremes away from the cycle's (SC-HF-I-2 with the box
// from slice 1: the atrium in its top slice at frames 3-10, the pool's smallest frame 2).
template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::DropEndSlicesGrowingInSystole()
{
  OutputImageType * output = this->GetOutput();
  const auto        frames = m_SliceBloodLevels.size();
  if (frames < 4)
  {
    return; // two frames in each half at least
  }
  for (;;)
  {
    // The slices the pool holds in any frame, and their voxels per frame.
    std::map<IndexValueType, std::vector<double>> area;
    for (std::size_t f = 0; f < frames; ++f)
    {
      for (const auto & level : m_SliceBloodLevels[f])
      {
        auto & perFrame = area[level.slice];
        perFrame.resize(frames, 0.0);
        perFrame[f] = static_cast<double>(level.poolVoxels);
      }
    }
    std::vector<IndexValueType> held;
    for (const auto & [slice, perFrame] : area)
    {
      if (std::any_of(perFrame.begin(), perFrame.end(), [](double a) { return a > 0.0; }))
      {
        held.push_back(slice);
      }
    }
    if (held.size() < 3)
    {
      return; // two slices kept at least
    }
    std::vector<BloodPoolEndSliceGrowth> grown;
    for (const auto end : { held.front(), held.back() })
    {
      // The ends only, never the seed's slice (the pool is the chamber that holds the seed), and two slices kept.
      if (held.size() < 3 + grown.size() || end == m_SeedSlice)
      {
        continue;
      }
      const auto &             here = area[end];
      std::vector<std::size_t> byRest(frames);
      std::iota(byRest.begin(), byRest.end(), std::size_t{ 0 });
      const auto rest = [&](std::size_t f) { return static_cast<double>(m_PoolVoxels[f]) - here[f]; };
      std::stable_sort(byRest.begin(), byRest.end(), [&](std::size_t a, std::size_t b) { return rest(a) < rest(b); });
      // Each half's median, not its mean: a rule can cut most of an end slice for a frame or two around
      // end-systole (SC-HF-I-1's atrium with the box grown by 5 voxels: 142 and 294 voxels at frames 7-8 against
      // 1,000-1,800 around them), and the mean then hides the growth over the rest of systole.
      const std::size_t   systolic = frames / 2;
      std::vector<double> systolicAreas, diastolicAreas;
      double              diastolicPool = 0.0;
      for (std::size_t k = 0; k < frames; ++k)
      {
        const auto f = byRest[k];
        if (k < systolic)
        {
          systolicAreas.push_back(here[f]);
        }
        else
        {
          diastolicAreas.push_back(here[f]);
          diastolicPool += static_cast<double>(m_PoolVoxels[f]);
        }
      }
      const double systole = SeededBloodPoolDetail::Median(systolicAreas);
      const double diastole = SeededBloodPoolDetail::Median(diastolicAreas);
      diastolicPool /= static_cast<double>(diastolicAreas.size());
      if (BloodPoolEndSliceGrowth::Grew(systole, diastole, diastolicPool))
      {
        BloodPoolEndSliceGrowth growth;
        growth.slice = end;
        growth.endSystolicVoxels = static_cast<SizeValueType>(std::lround(systole));
        growth.endDiastolicVoxels = static_cast<SizeValueType>(std::lround(diastole));
        growth.poolShare = systole / diastolicPool;
        grown.push_back(growth);
      }
    }
    if (grown.empty())
    {
      return;
    }
    std::set<IndexValueType> dropped;
    for (const auto & end : grown)
    {
      dropped.insert(end.slice);
      m_EndSlicesGrownInSystole.push_back(end);
    }
    for (ImageRegionIteratorWithIndex<OutputImageType> it(output, output->GetBufferedRegion()); !it.IsAtEnd(); ++it)
    {
      if (it.Get() && dropped.count(it.GetIndex()[2]) > 0)
      {
        it.Set(0);
      }
    }
    this->MeasureFrames();
  }
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::SegmentFrames(
  const typename InputImageType::RegionType & region,
  const std::map<IndexValueType, double> &    splitFactors,
  bool                                        firstPass,
  double                                      progressStart,
  double                                      progressShare)
{
  const unsigned int frames = static_cast<unsigned int>(this->GetInput()->GetLargestPossibleRegion().GetSize(3));
  MaskType::Pointer  previous;
  MaskType::Pointer  inBox;
  SizeValueType      seedSlice = 0;
  m_WideningCut.clear();
  for (unsigned int k = 0; k < frames; ++k)
  {
    const unsigned int f = (m_ReferenceFrame + k) % frames;
    const auto         frame = this->ExtractFrame(f, region);
    if (inBox.IsNull())
    {
      inBox = this->InsideBox(frame);
    }
    if (firstPass)
    {
      m_Levels[f] = this->TwoMeansLevels(frame, inBox, f);
      m_SliceBloodLevels[f] = this->MeasureSliceBloodLevels(frame, inBox, m_Levels[f]);
    }
    // The split per slice of the frame's region: the frame's, scaled where a slice is split alone.
    const auto          z0 = frame->GetLargestPossibleRegion().GetIndex(2);
    std::vector<double> splits(frame->GetLargestPossibleRegion().GetSize(2), m_Levels[f].split);
    for (const auto & [slice, factor] : splitFactors)
    {
      if (slice >= z0 && slice - z0 < static_cast<IndexValueType>(splits.size()))
      {
        splits[static_cast<std::size_t>(slice - z0)] *= factor;
      }
    }
    auto bright = this->BrightVoxels(frame, inBox, splits);
    auto component =
      this->OnePiecePerSlice(this->ComponentOfInterest(this->OpenedInPlane(bright), previous, f), previous, seedSlice);
    // The shading's planes are solved after the first pass, with FollowInPlaneShading only.
    if (m_ExtendIntoShadedBlood && !m_InPlaneShading.empty())
    {
      bright = this->BrightVoxels(frame, inBox, splits, true);
      component = this->GrowIntoShadedBlood(component, bright, seedSlice);
    }
    const auto pool = this->TakeInWallStructures(component, bright, frame, inBox);
    this->DropSlicesBeyondTheVentricle(pool, frame, splits, seedSlice);
    if (m_BoundSliceWidening)
    {
      this->KeepSlicesNearTheirInnerNeighbour(pool, seedSlice);
    }
    if (firstPass && m_FollowInPlaneShading)
    {
      this->AddToInPlaneShading(pool, frame, splits);
    }
    this->StoreFrame(pool, f);
    previous = component;
    this->UpdateProgress(static_cast<float>(progressStart + progressShare * (k + 1) / frames));
    if (this->GetAbortGenerateData())
    {
      ProcessAborted abort(__FILE__, __LINE__);
      abort.SetDescription("SeededBloodPoolImageFilter: aborted by the user");
      throw abort;
    }
  }
  if (m_TemporalMedianRadius > 0 && frames >= 2 * m_TemporalMedianRadius + 1)
  {
    // Empty in the first pass: the lowered slices are found after it.
    this->TakeTemporalMajority(m_LoweredSlices);
  }
  this->CutTransientGrowth();
  m_SeedSlice = region.GetIndex(2) + static_cast<IndexValueType>(seedSlice);
  this->FillTransientLoss(m_SeedSlice);
  this->MeasureFrames();
}

// Judged, per slice, in the frames where the pool fills at least MinimumJudgedPoolShare of its judged voxels (there
// blood is one of the slice's two classes); darkened where its blood's share lies below SplitAloneBloodShare in more
// than half of those frames and in at least a quarter of the cycle (one frame's slice can fall below where inflow or
// the valve plane passes through it; a coil's falloff darkens the slice in every frame); below the split itself by the
// same rule, it is flagged too.
template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::FindDarkenedSlices()
{
  struct Judged
  {
    std::vector<double> shares, factors;
  };
  std::map<IndexValueType, Judged> judged;
  for (std::size_t f = 0; f < m_SliceBloodLevels.size(); ++f)
  {
    for (const auto & level : m_SliceBloodLevels[f])
    {
      if (std::isfinite(level.share) && this->IsJudged(level))
      {
        judged[level.slice].shares.push_back(level.share);
        if (m_Levels[f].split > 0.0)
        {
          judged[level.slice].factors.push_back(level.split / m_Levels[f].split);
        }
      }
    }
  }
  const auto frames = static_cast<unsigned int>(m_SliceBloodLevels.size());
  for (auto & [slice, values] : judged)
  {
    const auto count = static_cast<unsigned int>(values.shares.size());
    auto       framesUnder = [&](double share) {
      return static_cast<unsigned int>(
        std::count_if(values.shares.begin(), values.shares.end(), [share](double v) { return v < share; }));
    };
    auto       mostOfTheCycle = [&](unsigned int n) { return 2 * n > count && 4 * n >= frames; };
    const auto dim = framesUnder(m_SplitAloneBloodShare), below = framesUnder(0.0);
    if (!mostOfTheCycle(dim))
    {
      continue;
    }
    BloodPoolDarkenedSlice darkened;
    darkened.slice = slice;
    darkened.judgedFrames = count;
    darkened.judgedPoolShare = m_MinimumJudgedPoolShare;
    darkened.framesBelow = below;
    darkened.framesDim = dim;
    darkened.belowSplit = mostOfTheCycle(below);
    darkened.medianShare = MedianInPlace(values.shares);
    darkened.splitFactor = values.factors.empty() ? 1.0 : std::min(1.0, MedianInPlace(values.factors));
    m_DarkenedSlices.push_back(darkened);
  }
}

template <typename TInputImage, typename TOutputImage>
bool
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::IsJudged(const SliceBloodLevel & level) const
{
  return static_cast<double>(level.poolVoxels) >= m_MinimumJudgedPoolShare * static_cast<double>(level.judgedVoxels);
}

// Judged in the same frames as the darkened slices. The ratio is taken of the first pass's pool: where the wall rises
// above the split, the pool holds it and the slice's upper quartile lies below its blood's, so the ratio errs low,
// towards the frame's split. Only raised: a lower split opens the bridges to the neighbours that the frame's split
// keeps shut (a darkened slice is lowered on the stronger evidence of its blood below or barely above the split).
template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::FindBrightenedSlices()
{
  const InputImageType *  input = this->GetInput();
  const OutputImageType * output = this->GetOutput();
  const auto              frames = m_SliceBloodLevels.size();
  // The first pass's pool's grey values, per frame: all of them and per slice.
  std::vector<std::vector<float>>                           whole(frames);
  std::vector<std::map<IndexValueType, std::vector<float>>> perSlice(frames);
  const auto                                                firstFrame = output->GetBufferedRegion().GetIndex(3);
  for (ImageRegionConstIteratorWithIndex<OutputImageType> it(output, output->GetBufferedRegion()); !it.IsAtEnd(); ++it)
  {
    if (it.Get())
    {
      const auto  index = it.GetIndex();
      const auto  f = static_cast<std::size_t>(index[3] - firstFrame);
      const float value = input->GetPixel(index);
      whole[f].push_back(value);
      perSlice[f][index[2]].push_back(value);
    }
  }
  std::map<IndexValueType, std::vector<double>> ratios;
  for (std::size_t f = 0; f < frames; ++f)
  {
    if (whole[f].empty())
    {
      continue;
    }
    const double frameBlood = QuantileInPlace(whole[f], SeededBloodPoolDetail::poolBloodQuantile);
    for (const auto & level : m_SliceBloodLevels[f])
    {
      const auto found = perSlice[f].find(level.slice);
      if (found != perSlice[f].end() && frameBlood > 0.0 && this->IsJudged(level))
      {
        ratios[level.slice].push_back(QuantileInPlace(found->second, SeededBloodPoolDetail::poolBloodQuantile) /
                                      frameBlood);
      }
    }
  }
  for (auto & [slice, values] : ratios)
  {
    const bool darkened = std::any_of(
      m_DarkenedSlices.begin(), m_DarkenedSlices.end(), [s = slice](const DarkenedSlice & d) { return d.slice == s; });
    if (darkened || 4 * values.size() < frames)
    {
      continue;
    }
    BloodPoolBrightenedSlice brightened;
    brightened.slice = slice;
    brightened.judgedFrames = static_cast<unsigned int>(values.size());
    brightened.splitFactor = MedianInPlace(values);
    if (brightened.splitFactor > 1.0)
    {
      m_BrightenedSlices.push_back(brightened);
    }
  }
}

// The blood only: the pool deeper than TrabecularDepth inside its edge, not the grey layer, the partial volume at
// the edge or the wall it took in; a coil does not move with the heart, so every frame's adds to one plane per slice.
template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::AddToInPlaneShading(const MaskType *            pool,
                                                                           const FrameImageType *      frame,
                                                                           const std::vector<double> & splits)
{
  // The blood only: the pool holds the papillary muscles its hull took in, and a dark muscle on one side tilts the
  // plane as a coil would, so that the growth into shaded blood (step 8) would follow it into the wall.
  const auto                                  core = SeededBloodPoolDetail::Erode(pool, m_TrabecularDepth);
  const auto                                  z0 = frame->GetLargestPossibleRegion().GetIndex(2);
  ImageRegionConstIteratorWithIndex<MaskType> it(core, core->GetLargestPossibleRegion());
  ImageRegionConstIterator<FrameImageType>    v(frame, frame->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it, ++v)
  {
    if (it.Get() && v.Get() > splits[static_cast<std::size_t>(it.GetIndex()[2] - z0)])
    {
      const auto index = it.GetIndex();
      m_SliceShading[index[2]].Add(static_cast<double>(index[0]), static_cast<double>(index[1]), v.Get());
    }
  }
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::FindInPlaneShading()
{
  for (auto & [slice, fit] : m_SliceShading)
  {
    fit.Solve();
    if (fit.IsSolved())
    {
      const auto range = fit.GainRange();
      m_InPlaneShading.push_back({ slice, fit.GetExplainedShare(), range[0], range[1] });
    }
  }
}

template <typename TInputImage, typename TOutputImage>
double
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::ShadingGain(const MaskType::IndexType & index) const
{
  const auto found = m_SliceShading.find(index[2]);
  if (found == m_SliceShading.end())
  {
    return 1.0;
  }
  const double gain = found->second.Gain(static_cast<double>(index[0]), static_cast<double>(index[1]));
  // A slice split lower (darkened) already lies near its wall's grey values: its levels are only raised.
  return m_LoweredSlices.count(index[2]) ? std::max(1.0, gain) : gain;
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
    it.Set(m_BoundingBox.ContainsVoxel(mask.GetPointer(), it.GetIndex()) ? 1 : 0);
  }
  return mask;
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::TwoMeansLevels(const FrameImageType * frame,
                                                                      const MaskType *       inBox,
                                                                      unsigned int frameNumber) const -> Levels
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
  try
  {
    return Levels::FromValues(std::move(values));
  }
  catch (const ExceptionObject & e)
  {
    itkExceptionMacro("frame " << frameNumber << ": " << e.GetDescription());
  }
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::MeasureSliceBloodLevelsNearThePool(
  const typename InputImageType::RegionType & region)
{
  const OutputImageType * output = this->GetOutput();
  MaskType::Pointer       inBox;
  for (std::size_t f = 0; f < m_SliceBloodLevels.size(); ++f)
  {
    const auto frame = this->ExtractFrame(static_cast<unsigned int>(f), region);
    if (inBox.IsNull())
    {
      inBox = this->InsideBox(frame);
    }
    // The first pass's pool in this slice or either neighbour (a darkened slice's own can be all but empty), widened
    // in-plane: the blood and the wall around it, whatever else the box holds.
    auto footprint = MaskType::New();
    footprint->CopyInformation(frame);
    footprint->SetRegions(frame->GetLargestPossibleRegion());
    footprint->Allocate();
    footprint->FillBuffer(0);
    const auto fr = frame->GetLargestPossibleRegion();
    for (ImageRegionConstIteratorWithIndex<MaskType> it(inBox, fr); !it.IsAtEnd(); ++it)
    {
      typename OutputImageType::IndexType index;
      for (unsigned int d = 0; d < 3; ++d)
      {
        index[d] = it.GetIndex()[d];
      }
      index[3] = output->GetLargestPossibleRegion().GetIndex(3) + static_cast<IndexValueType>(f);
      if (!output->GetBufferedRegion().IsInside(index) || output->GetPixel(index) == 0)
      {
        continue;
      }
      for (IndexValueType dz = -1; dz <= 1; ++dz)
      {
        auto at = it.GetIndex();
        at[2] += dz;
        if (fr.IsInside(at))
        {
          footprint->SetPixel(at, 1);
        }
      }
    }
    const auto near =
      SeededBloodPoolDetail::Intersection(SeededBloodPoolDetail::Dilate(footprint, m_SliceLevelNeighbourhood), inBox);
    // The same box slices in the same order, and the same pool: its counts carry over.
    auto levels = this->MeasureSliceBloodLevels(frame, inBox, m_Levels[f], near);
    for (std::size_t z = 0; z < levels.size(); ++z)
    {
      levels[z].poolVoxels = m_SliceBloodLevels[f][z].poolVoxels;
    }
    m_SliceBloodLevels[f] = std::move(levels);
  }
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::MeasureSliceBloodLevels(const FrameImageType * frame,
                                                                               const MaskType *       inBox,
                                                                               const Levels &         box,
                                                                               const MaskType *       near) const
  -> std::vector<SliceBloodLevel>
{
  const auto                                  region = frame->GetLargestPossibleRegion();
  std::vector<std::vector<float>>             values(region.GetSize(2));
  std::vector<bool>                           inTheBox(region.GetSize(2), false);
  ImageRegionConstIteratorWithIndex<MaskType> m(inBox, region);
  ImageRegionConstIterator<FrameImageType>    v(frame, region);
  for (; !m.IsAtEnd(); ++m, ++v)
  {
    if (m.Get())
    {
      const auto z = static_cast<SizeValueType>(m.GetIndex()[2] - region.GetIndex(2));
      inTheBox[z] = true;
      if (!near || near->GetPixel(m.GetIndex()))
      {
        values[z].push_back(v.Get());
      }
    }
  }
  std::vector<SliceBloodLevel> levels;
  for (SizeValueType z = 0; z < values.size(); ++z)
  {
    if (!inTheBox[z])
    {
      continue; // a padding slice outside the box
    }
    SliceBloodLevel level;
    level.slice = region.GetIndex(2) + static_cast<IndexValueType>(z);
    level.judgedVoxels = values[z].size();
    level.share = std::numeric_limits<double>::quiet_NaN();
    level.split = level.share;
    try
    {
      const auto own = Levels::FromValues(std::move(values[z]));
      level.share = (own.brightMedian - box.split) / (box.brightMedian - box.split);
      level.split = own.split;
    }
    catch (const ExceptionObject &)
    {
      // too few voxels or all equal: nothing to say about this slice
    }
    levels.push_back(level);
  }
  return levels;
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::BrightVoxels(const FrameImageType *      frame,
                                                                    const MaskType *            inBox,
                                                                    const std::vector<double> & splits,
                                                                    bool shadedBelow) const -> MaskType::Pointer
{
  auto bright = MaskType::New();
  bright->CopyInformation(frame);
  bright->SetRegions(frame->GetLargestPossibleRegion());
  bright->Allocate();
  const auto                               z0 = frame->GetLargestPossibleRegion().GetIndex(2);
  ImageRegionConstIterator<FrameImageType> it(frame, frame->GetLargestPossibleRegion());
  ImageRegionConstIterator<MaskType>       m(inBox, inBox->GetLargestPossibleRegion());
  ImageRegionIteratorWithIndex<MaskType>   o(bright, bright->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it, ++m, ++o)
  {
    // A slice split higher (a brightened one) took its wall in in the first pass: its plane is not the coil's alone.
    const double gain = this->ShadingGain(o.GetIndex());
    const bool   below = shadedBelow && m_RaisedSlices.count(o.GetIndex()[2]) == 0;
    o.Set(m.Get() &&
              it.Get() > (below ? gain : std::max(1.0, gain)) * splits[static_cast<std::size_t>(o.GetIndex()[2] - z0)]
            ? 1
            : 0);
  }
  return bright;
}

// Step 2's opening: bridges narrower than twice BridgeRadius are cut.
template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::OpenedInPlane(const MaskType * mask) const -> MaskType::Pointer
{
  auto opening = BinaryMorphologicalOpeningImageFilter<MaskType, MaskType, FlatStructuringElement<3>>::New();
  opening->SetInput(mask);
  opening->SetKernel(SeededBloodPoolDetail::InPlaneDisc(mask, m_BridgeRadius));
  opening->SetForegroundValue(1);
  opening->SetBackgroundValue(0);
  opening->Update();
  return opening->GetOutput();
}

// Step 8 below the split. The growth stays within each slice: the lowered split must not open a path to another
// slice (the atrium above the base). The component lies within the opened shaded voxels (they hold every voxel above
// the unlowered split), so it only grows.
template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::GrowIntoShadedBlood(const MaskType * component,
                                                                           const MaskType * shadedBright,
                                                                           SizeValueType seedSlice) -> MaskType::Pointer
{
  namespace detail = SeededBloodPoolDetail;
  const auto grown = detail::GeodesicDilationInPlane(component, this->OpenedInPlane(shadedBright), -1);

  // From the seed's slice outwards, each slice keeps of its growth what lies within MaximumSliceWidening of its inner
  // neighbour's piece (as grown and kept); the component's own voxels always.
  const auto          size = grown->GetLargestPossibleRegion().GetSize();
  const SizeValueType plane = size[0] * size[1];
  const auto          slices = static_cast<long>(size[2]);
  const auto          kept = detail::Copy(grown);
  detail::KeepWithinWidenedInnerNeighbours(kept, component, seedSlice, m_MaximumSliceWidening);
  const unsigned char * original = component->GetBufferPointer();
  const unsigned char * reached = grown->GetBufferPointer();
  const unsigned char * out = kept->GetBufferPointer();

  const auto z0 = component->GetLargestPossibleRegion().GetIndex(2);
  for (long z = 0; z < slices; ++z)
  {
    SizeValueType added = 0, clipped = 0;
    for (SizeValueType q = static_cast<SizeValueType>(z) * plane; q < static_cast<SizeValueType>(z + 1) * plane; ++q)
    {
      added += out[q] && !original[q];
      clipped += reached[q] && !out[q];
    }
    if (added == 0 && clipped == 0)
    {
      continue;
    }
    auto & extension = detail::EntryOfSlice(m_ShadedExtension, z0 + z);
    extension.frames += added > 0 ? 1 : 0;
    extension.addedVoxels += added;
    extension.clippedVoxels += clipped;
  }
  return kept;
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
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::OnePiecePerSlice(const MaskType * component,
                                                                        const MaskType * previous,
                                                                        SizeValueType &  seedSlice) const
  -> MaskType::Pointer
{
  // The 3-D component joins the ventricle to its bright neighbours through other slices (Sunnybrook: the liver
  // below it, the right ventricle, the chest wall), so a slice of it holds several in-plane pieces. The chamber
  // is one piece per slice, and each overlaps its neighbour slice's: start at the piece nearest the seed (the
  // reference frame) or the one over the previous frame's pool, and go slice by slice towards both ends.
  using Label2DType = Image<unsigned int, 2>;
  using Components2DType = ConnectedComponentImageFilter<SeededBloodPoolDetail::Mask2DType, Label2DType>;
  auto components = Components2DType::New();
  components->SetFullyConnected(false);
  components->SetBackgroundValue(0);
  auto bySlice = SliceBySliceImageFilter<MaskType, LabelImageType, Components2DType>::New();
  bySlice->SetFilter(components);
  bySlice->SetDimension(2);
  bySlice->SetInput(component);
  bySlice->Update();
  const LabelImageType * labels = bySlice->GetOutput();

  const auto                 region = component->GetLargestPossibleRegion();
  const SizeValueType        plane = region.GetSize(0) * region.GetSize(1);
  const SizeValueType        slices = region.GetSize(2);
  std::vector<unsigned int>  label(plane * slices);
  std::vector<unsigned char> before(plane * slices, 0);
  {
    ImageRegionConstIterator<LabelImageType> l(labels, region);
    for (SizeValueType i = 0; !l.IsAtEnd(); ++l, ++i)
    {
      label[i] = l.Get();
    }
    if (previous != nullptr)
    {
      ImageRegionConstIterator<MaskType> p(previous, region);
      for (SizeValueType i = 0; !p.IsAtEnd(); ++p, ++i)
      {
        before[i] = p.Get();
      }
    }
  }
  // The start: the seed's nearest voxel, or the piece most over the previous frame's pool.
  SizeValueType startSlice = 0;
  unsigned int  startLabel = 0;
  if (previous == nullptr)
  {
    const SpatialPointType                            seed = this->GetSeedPoint();
    double                                            nearest = std::numeric_limits<double>::infinity();
    ImageRegionConstIteratorWithIndex<LabelImageType> it(labels, region);
    for (; !it.IsAtEnd(); ++it)
    {
      if (it.Get() == 0)
      {
        continue;
      }
      typename LabelImageType::PointType p;
      labels->TransformIndexToPhysicalPoint(it.GetIndex(), p);
      const double d2 = p.SquaredEuclideanDistanceTo(seed);
      if (d2 < nearest)
      {
        nearest = d2;
        startSlice = static_cast<SizeValueType>(it.GetIndex()[2] - region.GetIndex(2));
        startLabel = it.Get();
      }
    }
  }
  else
  {
    // The seed's slice first (the middle of the ventricle, in it all cycle); any slice if the pool left it.
    SizeValueType best = 0;
    for (const bool anySlice : { false, true })
    {
      for (SizeValueType z = anySlice ? 0 : seedSlice; z < (anySlice ? slices : seedSlice + 1) && best == 0; ++z)
      {
        std::map<unsigned int, SizeValueType> overlap;
        for (SizeValueType i = z * plane; i < (z + 1) * plane; ++i)
        {
          if (label[i] != 0 && before[i] && ++overlap[label[i]] > best)
          {
            best = overlap[label[i]];
            startSlice = z;
            startLabel = label[i];
          }
        }
      }
    }
  }
  seedSlice = startSlice;
  // Kept: the start piece, then per slice the piece most over the inner slice's kept one. (Also keeping the other
  // pieces that lie mostly over it, where papillary muscles part a slice's cavity, kept ACDC patient016's frames
  // 13-16 whole but let the atrium into SC-HF-I-1's basal slices: docs/ACCURACY.md.)
  std::vector<unsigned char> kept(plane * slices, 0);
  for (SizeValueType i = startSlice * plane; i < (startSlice + 1) * plane; ++i)
  {
    kept[i] = label[i] == startLabel ? 1 : 0;
  }
  for (const long step : { -1L, +1L })
  {
    for (long z = static_cast<long>(startSlice) + step; z >= 0 && z < static_cast<long>(slices); z += step)
    {
      const SizeValueType                   here = static_cast<SizeValueType>(z) * plane;
      const SizeValueType                   there = static_cast<SizeValueType>(z - step) * plane;
      std::map<unsigned int, SizeValueType> overlap, area;
      SizeValueType                         innerArea = 0;
      for (SizeValueType i = 0; i < plane; ++i)
      {
        innerArea += kept[there + i];
        if (label[here + i] != 0)
        {
          ++area[label[here + i]];
          overlap[label[here + i]] += kept[there + i];
        }
      }
      const auto best = std::max_element(
        overlap.begin(), overlap.end(), [](const auto & a, const auto & b) { return a.second < b.second; });
      // The smaller of the best piece and the inner pool must lie mostly over the other: a neighbour chamber
      // reached through the gap between the slices lies beside the ventricle. (The smaller: from the seed's
      // slice the ventricle may widen as well as narrow; DropSlicesBeyondTheVentricle then applies the stricter
      // rule from the widest slice.)
      if (best == overlap.end() || best->second == 0 ||
          static_cast<double>(best->second) <
            m_MinimumSliceOverlap * static_cast<double>(std::min(area[best->first], innerArea)))
      {
        break;
      }
      for (SizeValueType i = 0; i < plane; ++i)
      {
        kept[here + i] = label[here + i] == best->first ? 1 : 0;
      }
    }
  }
  auto out = MaskType::New();
  out->CopyInformation(component);
  out->SetRegions(region);
  out->Allocate();
  ImageRegionIterator<MaskType> o(out, region);
  for (SizeValueType i = 0; !o.IsAtEnd(); ++o, ++i)
  {
    o.Set(kept[i]);
  }
  return out;
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::CavityEdgeVoxels(const FrameImageType * frame,
                                                                        const MaskType *       pool,
                                                                        const MaskType *       inBox) const
  -> MaskType::Pointer
{
  namespace detail = SeededBloodPoolDetail;
  // Per slice, the blood's level (median inside the pool) and the wall's (median of a ring from BridgeRadius to
  // BridgeRadius + RingWidth outside it: mostly myocardium, whatever lies beyond it). The box's dark cluster is
  // no wall level: it holds lung and air, far darker than myocardium, and a threshold from it runs into the
  // wall where the wall is grey (ACDC patient024, patient044). Coil sensitivity falls from base to apex, so
  // the levels are taken slice by slice.
  const auto          inner = detail::Dilate(pool, m_BridgeRadius);
  const auto          outer = detail::Dilate(pool, m_BridgeRadius + m_RingWidth);
  const auto          region = pool->GetLargestPossibleRegion();
  const SizeValueType slices = region.GetSize(2);
  // Each slice's voxels are gathered once, with their place: the slice's level comes from all of them, and with
  // LocalEdgeLevels each sector's from those in it too (BloodPoolSectorLevels). The sectors measure the shading
  // across the slice themselves, so the shading plane's gain is applied to the slice's level only.
  std::vector<BloodPoolSectorLevels>          levels(slices, BloodPoolSectorLevels(m_EdgeLevelSectors));
  ImageRegionConstIteratorWithIndex<MaskType> p(pool, region);
  ImageRegionConstIterator<MaskType>          i(inner, region), o(outer, region);
  ImageRegionConstIterator<FrameImageType>    v(frame, region);
  for (; !p.IsAtEnd(); ++p, ++i, ++o, ++v)
  {
    const auto   z = static_cast<SizeValueType>(p.GetIndex()[2] - region.GetIndex(2));
    const double x = static_cast<double>(p.GetIndex()[0]), y = static_cast<double>(p.GetIndex()[1]);
    if (p.Get())
    {
      levels[z].AddBlood(x, y, v.Get());
    }
    else if (o.Get() && !i.Get())
    {
      levels[z].AddWall(x, y, v.Get());
    }
  }
  std::vector<double> threshold(slices);
  for (SizeValueType z = 0; z < slices; ++z)
  {
    threshold[z] = levels[z].SliceLevel(m_WallFraction);
    if (m_LocalEdgeLevels)
    {
      levels[z].Finish(m_WallFraction, threshold[z], SeededBloodPoolDetail::minimumSectorVoxels);
    }
  }
  auto edge = MaskType::New();
  edge->CopyInformation(frame);
  edge->SetRegions(region);
  edge->Allocate();
  ImageRegionIteratorWithIndex<MaskType> e(edge, region);
  ImageRegionConstIterator<MaskType>     m(inBox, region);
  for (v.GoToBegin(); !e.IsAtEnd(); ++e, ++m, ++v)
  {
    const auto   index = e.GetIndex();
    const auto   z = static_cast<SizeValueType>(index[2] - region.GetIndex(2));
    const double level = !m_LocalEdgeLevels || !std::isfinite(threshold[z])
                           ? this->ShadingGain(index) * threshold[z]
                           : levels[z].Level(static_cast<double>(index[0]), static_cast<double>(index[1]));
    e.Set(m.Get() && v.Get() > level ? 1 : 0);
  }
  return edge;
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::TakeInWallStructures(const MaskType *       component,
                                                                            const MaskType *       bright,
                                                                            const FrameImageType * frame,
                                                                            const MaskType *       inBox) const
  -> MaskType::Pointer
{
  namespace detail = SeededBloodPoolDetail;
  // Give back the component's own edge that the opening trimmed (the blood between trabeculae), but not
  // the bridges: only bright voxels within one opening radius of the component.
  MaskType::Pointer pool = detail::Intersection(detail::Dilate(component, m_BridgeRadius), bright);
  // The experts' contour runs where the grey values fall to the wall's, a quarter of the way up to blood's,
  // outside the grey trabeculated layer: grow into it, a pixel at a time (a geodesic dilation) for at most
  // TrabecularDepth, through voxels above that level.
  const auto cavity = this->CavityEdgeVoxels(frame, pool, inBox);
  pool = detail::GeodesicDilationInPlane(
    pool, cavity, static_cast<int>(std::lround(m_TrabecularDepth / pool->GetSpacing()[0])));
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
  MaskType::Pointer filled = bySlice->GetOutput();
  if (m_ConvexSlices)
  {
    SliceShapeCompletion::FillConvexHullPerSlice(filled);
  }
  if (m_EllipticSlices)
  {
    // Never into bright voxels the pool does not hold: those are a neighbour's blood, or what the opening cut.
    SliceShapeCompletion::JoinHullEllipsePerSlice(filled, bright, m_FlattenedShare);
  }
  return detail::Intersection(filled, inBox);
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::DropSlicesBeyondTheVentricle(MaskType *                  pool,
                                                                                    const FrameImageType *      frame,
                                                                                    const std::vector<double> & splits,
                                                                                    SizeValueType seedSlice) const
{
  const auto                                  region = pool->GetLargestPossibleRegion();
  const SizeValueType                         slices = region.GetSize(2);
  std::vector<double>                         area(slices, 0.0), ring(slices, 0.0), dark(slices, 0.0);
  const auto                                  grown = SeededBloodPoolDetail::Dilate(pool, m_RingWidth);
  std::vector<std::vector<unsigned char>>     inPlane(slices);
  ImageRegionConstIteratorWithIndex<MaskType> p(pool, region);
  ImageRegionConstIterator<MaskType>          g(grown, region);
  ImageRegionConstIterator<FrameImageType>    v(frame, region);
  for (; !p.IsAtEnd(); ++p, ++g, ++v)
  {
    const auto z = static_cast<SizeValueType>(p.GetIndex()[2] - region.GetIndex(2));
    area[z] += p.Get() ? 1.0 : 0.0;
    inPlane[z].push_back(p.Get());
    if (g.Get() && !p.Get())
    {
      ring[z] += 1.0;
      dark[z] += v.Get() <= splits[z] ? 1.0 : 0.0;
    }
  }
  // The slices kept by a walk from start towards both ends.
  const auto walkFrom = [&](SizeValueType start) {
    std::vector<bool> kept(slices, false);
    for (const int step : { -1, +1 })
    {
      for (auto z = static_cast<long>(start); z >= 0 && z < static_cast<long>(slices); z += step)
      {
        const bool ringed = area[z] > 0.0 && ring[z] > 0.0 && dark[z] >= m_MinimumRingShare * ring[z];
        // A slice's pool must lie mostly over its inner neighbour's: the ventricle narrows towards the apex,
        // a neighbour reached through the gap between slices lies beside it (ACDC patient024's apical slice).
        double over = 0.0;
        if (ringed && z != static_cast<long>(start))
        {
          const auto & before = inPlane[static_cast<SizeValueType>(z - step)];
          const auto & here = inPlane[static_cast<SizeValueType>(z)];
          for (std::size_t i = 0; i < here.size(); ++i)
          {
            over += here[i] && before[i] ? 1.0 : 0.0;
          }
        }
        if (!ringed || (z != static_cast<long>(start) && over < m_MinimumSliceOverlap * area[z]))
        {
          break;
        }
        kept[z] = true;
      }
    }
    return kept;
  };
  const auto        largest = static_cast<SizeValueType>(std::max_element(area.begin(), area.end()) - area.begin());
  std::vector<bool> keep = walkFrom(largest);
  // The largest slice can be a neighbour's (an atrium wider than the ventricle's base, its thin wall not ringed):
  // a walk from it would drop the chamber that holds the seed. Then the walk starts from the seed's slice.
  if (seedSlice < slices && !keep[seedSlice])
  {
    const std::vector<bool> fromSeed = walkFrom(seedSlice);
    if (std::find(fromSeed.begin(), fromSeed.end(), true) != fromSeed.end())
    {
      keep = fromSeed;
    }
  }
  if (m_MinimumRingShare == 0.0)
  {
    keep.assign(slices, true);
  }
  // An end slice split lower (a darkened one) whose pool is over MaximumSliceGrowth times its inner neighbour's is
  // the chamber the base opens into, joined through the lowered split (SC-HF-I-2's slice above its base in systole,
  // with a box 5 voxels wider); dropped, and the new end judged again. Only the ends: from the apex towards the base
  // the cavity widens (the experts' ACDC patient024 at ES: 1.8 times from one slice to the next), so a walk from the
  // seed's slice would cut the ventricle. Only lowered slices: at the frame's split the ring and overlap rules above
  // decide (SC-HF-I-1's basal slices in systole, 1.4-1.5 times their neighbour's, flip between frames with a limit).
  for (bool trimmed = m_MaximumSliceGrowth > 0.0 && m_MinimumRingShare > 0.0; trimmed;)
  {
    trimmed = false;
    const auto first = std::find(keep.begin(), keep.end(), true) - keep.begin();
    const auto last = static_cast<long>(slices) - 1 - (std::find(keep.rbegin(), keep.rend(), true) - keep.rbegin());
    for (const auto & [end, inner] :
         { std::pair<long, long>{ first, first + 1 }, std::pair<long, long>{ last, last - 1 } })
    {
      if (!trimmed && first < last && keep[inner] && m_LoweredSlices.count(region.GetIndex(2) + end) > 0 &&
          area[end] > m_MaximumSliceGrowth * area[inner])
      {
        keep[end] = false;
        trimmed = true;
      }
    }
  }
  for (ImageRegionIteratorWithIndex<MaskType> it(pool, region); !it.IsAtEnd(); ++it)
  {
    if (!keep[it.GetIndex()[2] - region.GetIndex(2)])
    {
      it.Set(0);
    }
  }
}

// Step 5's last rule. From the seed's slice (the largest where the seed's is empty) outwards.
template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::KeepSlicesNearTheirInnerNeighbour(MaskType *    pool,
                                                                                         SizeValueType seedSlice)
{
  const auto                 region = pool->GetLargestPossibleRegion();
  const SizeValueType        plane = region.GetSize(0) * region.GetSize(1);
  const SizeValueType        slices = region.GetSize(2);
  std::vector<SizeValueType> before(slices, 0);
  const unsigned char *      voxels = pool->GetBufferPointer();
  for (SizeValueType q = 0; q < plane * slices; ++q)
  {
    before[q / plane] += voxels[q];
  }
  if (std::all_of(before.begin(), before.end(), [](SizeValueType n) { return n == 0; }))
  {
    return;
  }
  SizeValueType start = seedSlice;
  if (start >= slices || before[start] == 0)
  {
    start = static_cast<SizeValueType>(std::max_element(before.begin(), before.end()) - before.begin());
  }
  SeededBloodPoolDetail::KeepWithinWidenedInnerNeighbours(pool, nullptr, start, m_MaximumSliceWidening);
  for (SizeValueType z = 0; z < slices; ++z)
  {
    const auto after = static_cast<SizeValueType>(
      std::count(voxels + z * plane, voxels + (z + 1) * plane, static_cast<unsigned char>(1)));
    if (after == before[z])
    {
      continue;
    }
    auto & cut =
      SeededBloodPoolDetail::EntryOfSlice(m_WideningCut, region.GetIndex(2) + static_cast<IndexValueType>(z));
    cut.frames += 1;
    cut.cutVoxels += before[z] - after;
  }
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::StoreFrame(const MaskType * pool, unsigned int frame)
{
  OutputImageType *                           output = this->GetOutput();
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
  }
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::TakeTemporalMajority(const std::set<IndexValueType> & lowered)
{
  OutputImageType * output = this->GetOutput();
  const auto        region = output->GetBufferedRegion();
  const auto        frames = static_cast<unsigned int>(region.GetSize(3));
  const auto        frameStride = static_cast<SizeValueType>(output->GetOffsetTable()[3]);
  const auto        sliceStride = static_cast<SizeValueType>(output->GetOffsetTable()[2]);
  const int         frameRadius = static_cast<int>(m_TemporalMedianRadius);
  // A slice split lower than its frame (a darkened one) lies nearer its wall's grey values, and its pool flickers
  // more between frames (SC-HF-I-2's basal slice 8 took in the septum for two frames): one frame more each side,
  // where the cycle has them.
  const int         loweredRadius = frames >= 2 * m_TemporalMedianRadius + 3 ? frameRadius + 1 : frameRadius;
  auto *            buffer = output->GetBufferPointer();
  std::vector<bool> inside(frames);
  for (SizeValueType voxel = 0; voxel < frameStride; ++voxel)
  {
    const auto   slice = region.GetIndex(2) + static_cast<IndexValueType>((voxel / sliceStride) % region.GetSize(2));
    const int    radius = lowered.count(slice) > 0 ? loweredRadius : frameRadius;
    unsigned int count = 0;
    for (unsigned int t = 0; t < frames; ++t)
    {
      inside[t] = buffer[voxel + t * frameStride] != 0;
      count += inside[t] ? 1 : 0;
    }
    if (count == 0 || count == frames)
    {
      continue;
    }
    for (unsigned int t = 0; t < frames; ++t)
    {
      int votes = 0;
      for (int k = -radius; k <= radius; ++k)
      {
        votes += inside[(t + frames + k) % frames] ? 1 : 0;
      }
      buffer[voxel + t * frameStride] = votes > radius ? 1 : 0;
    }
  }
}

template <typename TInputImage, typename TOutputImage>
auto
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::OutputSlice(SizeValueType t, SizeValueType z) ->
  typename OutputImageType::PixelType *
{
  OutputImageType * output = this->GetOutput();
  const auto &      offsets = output->GetOffsetTable();
  return output->GetBufferPointer() + t * static_cast<SizeValueType>(offsets[3]) +
         z * static_cast<SizeValueType>(offsets[2]);
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::CutTransientGrowth()
{
  m_TransientGrowth.clear();
  OutputImageType *   output = this->GetOutput();
  const auto          region = output->GetBufferedRegion();
  const auto          frames = static_cast<unsigned int>(region.GetSize(3));
  const SizeValueType slices = region.GetSize(2);
  const SizeValueType plane = region.GetSize(0) * region.GetSize(1);
  if (m_MaximumTransientFrames == 0 || frames < 3)
  {
    return;
  }
  std::vector<std::vector<double>> area(slices, std::vector<double>(frames, 0.0));
  for (unsigned int t = 0; t < frames; ++t)
  {
    for (SizeValueType z = 0; z < slices; ++z)
    {
      const auto * slice = this->OutputSlice(t, z);
      area[z][t] = static_cast<double>(std::count_if(slice, slice + plane, [](auto v) { return v != 0; }));
    }
  }
  // The union of the two frames either side, grown in-plane, on a 2-D grid of the slice.
  auto bracket = SeededBloodPoolDetail::Mask2DType::New();
  {
    SeededBloodPoolDetail::Mask2DType::SizeType    size{ { region.GetSize(0), region.GetSize(1) } };
    SeededBloodPoolDetail::Mask2DType::SpacingType spacing;
    spacing[0] = output->GetSpacing()[0];
    spacing[1] = output->GetSpacing()[1];
    bracket->SetRegions(size);
    bracket->SetSpacing(spacing);
    bracket->Allocate();
  }
  FlatStructuringElement<2>::RadiusType radius;
  for (unsigned int d = 0; d < 2; ++d)
  {
    radius[d] = static_cast<SizeValueType>(std::lround(m_TransientMargin / output->GetSpacing()[d]));
  }
  const auto         shareOfCycle = static_cast<unsigned int>(m_TransientGrowthCycleShare * frames);
  const unsigned int longest = std::min(std::max(m_MaximumTransientFrames, shareOfCycle), frames - 2);
  for (SizeValueType z = 0; z < slices; ++z)
  {
    for (unsigned int length = 1; length <= longest; ++length)
    {
      for (unsigned int first = 0; first < frames; ++first)
      {
        const unsigned int before = (first + frames - 1) % frames;
        const unsigned int after = (first + length) % frames;
        const double       sides = std::max(area[z][before], area[z][after]);
        double             smallest = std::numeric_limits<double>::infinity();
        for (unsigned int k = 0; k < length; ++k)
        {
          smallest = std::min(smallest, area[z][(first + k) % frames]);
        }
        if (sides <= 0.0 || smallest < m_MinimumTransientGrowth * sides)
        {
          continue;
        }
        const auto * a = this->OutputSlice(before, z);
        std::transform(a, a + plane, this->OutputSlice(after, z), bracket->GetBufferPointer(), [](auto x, auto y) {
          return static_cast<unsigned char>(x != 0 || y != 0);
        });
        auto grow = BinaryDilateImageFilter<SeededBloodPoolDetail::Mask2DType,
                                            SeededBloodPoolDetail::Mask2DType,
                                            FlatStructuringElement<2>>::New();
        grow->SetInput(bracket);
        grow->SetKernel(FlatStructuringElement<2>::Ball(radius));
        grow->SetForegroundValue(1);
        grow->SetBackgroundValue(0);
        grow->Update();
        const unsigned char *    allowed = grow->GetOutput()->GetBufferPointer();
        BloodPoolTransientGrowth run;
        run.slice = region.GetIndex(2) + static_cast<IndexValueType>(z);
        run.firstFrame = first;
        run.frames = length;
        run.growth = smallest / sides;
        for (unsigned int k = 0; k < length; ++k)
        {
          auto * voxels = this->OutputSlice((first + k) % frames, z);
          for (SizeValueType i = 0; i < plane; ++i)
          {
            if (voxels[i] && !allowed[i])
            {
              voxels[i] = 0;
              ++run.droppedVoxels;
            }
          }
        }
        m_TransientGrowth.push_back(run);
      }
    }
  }
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::FillTransientLoss(IndexValueType seedSlice)
{
  m_TransientLoss.clear();
  OutputImageType *   output = this->GetOutput();
  const auto          region = output->GetBufferedRegion();
  const auto          frames = static_cast<unsigned int>(region.GetSize(3));
  const auto          slices = static_cast<IndexValueType>(region.GetSize(2));
  const SizeValueType plane = region.GetSize(0) * region.GetSize(1);
  const auto          seed = seedSlice - region.GetIndex(2);
  if (!m_FillTransientLoss || m_MaximumTransientFrames == 0 || frames < 3 || seed < 0 || seed >= slices)
  {
    return;
  }
  const unsigned int longest = std::min(m_MaximumTransientFrames, frames - 2);
  // From the seed's slice outwards: an end lost by several slices is filled from its inner slice on.
  std::vector<IndexValueType> order;
  for (IndexValueType step = 1; step < slices; ++step)
  {
    for (const IndexValueType z : { seed + step, seed - step })
    {
      if (z >= 0 && z < slices)
      {
        order.push_back(z);
      }
    }
  }
  for (const IndexValueType z : order)
  {
    const IndexValueType inner = z > seed ? z - 1 : z + 1;
    std::vector<bool>    held(frames);
    for (unsigned int t = 0; t < frames; ++t)
    {
      const auto * slice = this->OutputSlice(t, static_cast<SizeValueType>(z));
      held[t] = std::any_of(slice, slice + plane, [](auto v) { return v != 0; });
    }
    for (unsigned int first = 0; first < frames; ++first)
    {
      const unsigned int before = (first + frames - 1) % frames;
      if (held[first] || !held[before])
      {
        continue;
      }
      unsigned int length = 0;
      while (length < frames && !held[(first + length) % frames])
      {
        ++length;
      }
      if (length > longest)
      {
        continue;
      }
      const unsigned int     after = (first + length) % frames;
      const auto *           a = this->OutputSlice(before, static_cast<SizeValueType>(z));
      const auto *           b = this->OutputSlice(after, static_cast<SizeValueType>(z));
      BloodPoolTransientLoss run;
      run.slice = region.GetIndex(2) + z;
      run.firstFrame = first;
      run.frames = length;
      for (unsigned int k = 0; k < length; ++k)
      {
        const unsigned int t = (first + k) % frames;
        const auto *       neighbour = this->OutputSlice(t, static_cast<SizeValueType>(inner));
        bool               touches = false;
        for (SizeValueType i = 0; i < plane && !touches; ++i)
        {
          touches = a[i] && b[i] && neighbour[i];
        }
        if (!touches)
        {
          continue;
        }
        auto * voxels = this->OutputSlice(t, static_cast<SizeValueType>(z));
        for (SizeValueType i = 0; i < plane; ++i)
        {
          if (a[i] && b[i])
          {
            voxels[i] = 1;
            ++run.filledVoxels;
          }
        }
      }
      if (run.filledVoxels > 0)
      {
        m_TransientLoss.push_back(run);
      }
    }
  }
}

template <typename TInputImage, typename TOutputImage>
void
SeededBloodPoolImageFilter<TInputImage, TOutputImage>::MeasureFrames()
{
  const OutputImageType * output = this->GetOutput();
  const auto              region = output->GetBufferedRegion();
  const auto              frames = static_cast<unsigned int>(region.GetSize(3));
  const auto              frameStride = static_cast<SizeValueType>(output->GetOffsetTable()[3]);
  const auto *            buffer = output->GetBufferPointer();
  for (auto & frame : m_SliceBloodLevels)
  {
    for (auto & level : frame)
    {
      level.poolVoxels = 0; // counted afresh from the output
    }
  }
  for (unsigned int t = 0; t < frames; ++t)
  {
    SizeValueType    count = 0;
    SpatialPointType sum{};
    for (SizeValueType voxel = 0; voxel < frameStride; ++voxel)
    {
      if (buffer[voxel + t * frameStride] == 0)
      {
        continue;
      }
      const auto                          index = output->ComputeIndex(voxel + t * frameStride);
      typename OutputImageType::PointType p;
      output->TransformIndexToPhysicalPoint(index, p);
      for (unsigned int d = 0; d < 3; ++d)
      {
        sum[d] += p[d];
      }
      ++count;
      // The box's slices are consecutive: the pool's voxel belongs to the one at its offset from the first.
      auto &     slices = m_SliceBloodLevels[t];
      const auto offset = slices.empty() ? -1 : index[2] - slices.front().slice;
      if (offset >= 0 && offset < static_cast<IndexValueType>(slices.size()))
      {
        ++slices[static_cast<std::size_t>(offset)].poolVoxels;
      }
    }
    m_PoolVoxels[t] = count;
    for (unsigned int d = 0; d < 3; ++d)
    {
      m_PoolCentroids[t][d] = count > 0 ? sum[d] / static_cast<double>(count) : 0.0;
    }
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
  os << indent << "LocalEdgeLevels: " << m_LocalEdgeLevels << std::endl;
  os << indent << "EdgeLevelSectors: " << m_EdgeLevelSectors << std::endl;
  os << indent << "ConvexSlices: " << m_ConvexSlices << std::endl;
  os << indent << "EllipticSlices: " << m_EllipticSlices << std::endl;
  os << indent << "FlattenedShare: " << m_FlattenedShare << std::endl;
  os << indent << "RingWidth: " << m_RingWidth << std::endl;
  os << indent << "MinimumRingShare: " << m_MinimumRingShare << std::endl;
  os << indent << "MinimumSliceOverlap: " << m_MinimumSliceOverlap << std::endl;
  os << indent << "MaximumSeedDistance: " << m_MaximumSeedDistance << std::endl;
  os << indent << "TemporalMedianRadius: " << m_TemporalMedianRadius << std::endl;
  os << indent << "MaximumTransientFrames: " << m_MaximumTransientFrames << std::endl;
  os << indent << "TransientGrowthCycleShare: " << m_TransientGrowthCycleShare << std::endl;
  os << indent << "MinimumTransientGrowth: " << m_MinimumTransientGrowth << std::endl;
  os << indent << "TransientMargin: " << m_TransientMargin << std::endl;
  os << indent << "MinimumJudgedPoolShare: " << m_MinimumJudgedPoolShare << std::endl;
  os << indent << "DropEndSlicesGrowingInSystole: " << m_DropEndSlicesGrowingInSystole << std::endl;
  os << indent << "EndSlicesGrownInSystole: " << m_EndSlicesGrownInSystole.size() << " dropped" << std::endl;
  os << indent << "SeedSlice: " << m_SeedSlice << std::endl;
  os << indent << "SplitAloneBloodShare: " << m_SplitAloneBloodShare << std::endl;
  os << indent << "SplitDarkenedSlicesAlone: " << m_SplitDarkenedSlicesAlone << std::endl;
  os << indent << "DarkenedSlices: " << m_DarkenedSlices.size() << std::endl;
  os << indent << "DarkenedSlicesSplitAlone: " << m_DarkenedSlicesSplitAlone << std::endl;
  os << indent << "SplitBrightenedSlicesHigher: " << m_SplitBrightenedSlicesHigher << std::endl;
  os << indent << "BrightenedSlices: " << m_BrightenedSlices.size() << std::endl;
  os << indent << "BrightenedSlicesSplitHigher: " << m_BrightenedSlicesSplitHigher << std::endl;
  os << indent << "FollowInPlaneShading: " << m_FollowInPlaneShading << std::endl;
  os << indent << "ExtendIntoShadedBlood: " << m_ExtendIntoShadedBlood << std::endl;
  os << indent << "MaximumSliceWidening: " << m_MaximumSliceWidening << std::endl;
  os << indent << "BoundSliceWidening: " << m_BoundSliceWidening << std::endl;
  os << indent << "WideningCut: " << m_WideningCut.size() << " slices" << std::endl;
  os << indent << "SliceLevelNeighbourhood: " << m_SliceLevelNeighbourhood << std::endl;
  os << indent << "MaximumSliceGrowth: " << m_MaximumSliceGrowth << std::endl;
  os << indent << "ShadedExtension: " << m_ShadedExtension.size() << " slices" << std::endl;
  os << indent << "SliceShading: " << m_SliceShading.size() << " slices" << std::endl;
  os << indent << "InPlaneShading: " << m_InPlaneShading.size() << " slices" << std::endl;
  os << indent << "LoweredSlices: " << m_LoweredSlices.size() << std::endl;
  os << indent << "RaisedSlices: " << m_RaisedSlices.size() << std::endl;
  os << indent << "TransientGrowth: " << m_TransientGrowth.size() << " runs" << std::endl;
  os << indent << "FillTransientLoss: " << m_FillTransientLoss << std::endl;
  os << indent << "TransientLoss: " << m_TransientLoss.size() << " runs" << std::endl;
  os << indent << "Levels: " << m_Levels.size() << " frames" << std::endl;
  os << indent << "PoolVoxels: " << m_PoolVoxels.size() << " frames" << std::endl;
  os << indent << "PoolCentroids: " << m_PoolCentroids.size() << " frames" << std::endl;
  os << indent << "SliceBloodLevels: " << m_SliceBloodLevels.size() << " frames" << std::endl;
}
} // end namespace itk

#endif
