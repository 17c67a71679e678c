/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkLeftVentricleFinder_hxx
#define itkLeftVentricleFinder_hxx

#include "itkLeftVentricleFinder.h"

#include "itkBinaryMorphologicalOpeningImageFilter.h"
#include "itkBinaryThresholdImageFilter.h"
#include "itkBloodPoolLevels.h"
#include "itkConnectedComponentImageFilter.h"
#include "itkExtractImageFilter.h"
#include "itkFlatStructuringElement.h"
#include "itkImageRegionConstIterator.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkLabelImageToShapeLabelMapFilter.h"
#include "itkProgressReporter.h"
#include "itkSignedMaurerDistanceMapImageFilter.h"
#include "itkSliceShadingPlane.h"
#include "itkSmoothingRecursiveGaussianImageFilter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace itk {

template <typename TInputImage>
LeftVentricleFinder<TInputImage>::LeftVentricleFinder()
{
  this->SetNumberOfRequiredInputs(1);
  this->SetNumberOfRequiredOutputs(2);
  this->SetNthOutput(0, this->MakeOutput(0));
  this->SetNthOutput(1, this->MakeOutput(1));
}

template <typename TInputImage>
DataObject::Pointer
LeftVentricleFinder<TInputImage>::MakeOutput(DataObjectPointerArraySizeType index)
{
  if (index == 0)
  {
    return BoxObjectType::New().GetPointer();
  }
  return PointObjectType::New().GetPointer();
}

template <typename TInputImage>
void
LeftVentricleFinder<TInputImage>::VerifyPreconditions() ITKv5_CONST
{
  Superclass::VerifyPreconditions();
  if (!(m_MinimumDiameter < m_MaximumDiameter))
  {
    itkExceptionMacro("MinimumDiameter (" << m_MinimumDiameter << " mm) must be below MaximumDiameter ("
                                          << m_MaximumDiameter << " mm)");
  }
}

template <typename TInputImage>
void
LeftVentricleFinder<TInputImage>::GenerateInputRequestedRegion()
{
  Superclass::GenerateInputRequestedRegion();
  auto * input = const_cast<InputImageType *>(this->GetInput());
  if (input)
  {
    input->SetRequestedRegionToLargestPossibleRegion();
  }
}

template <typename TInputImage>
void
LeftVentricleFinder<TInputImage>::GenerateData()
{
  const auto &       size = this->GetInput()->GetLargestPossibleRegion().GetSize();
  const unsigned int slices = static_cast<unsigned int>(size[2]);
  ProgressReporter   progress(this, 0, slices + 3);
  auto               abortIfAsked = [this]() {
    if (this->GetAbortGenerateData())
    {
      ProcessAborted abort(__FILE__, __LINE__);
      abort.SetDescription("LeftVentricleFinder: aborted by the user");
      throw abort;
    }
  };
  if (size[3] < 2)
  {
    itkExceptionMacro("cannot find the left ventricle in a single frame: it is found by its motion over the "
                      "cycle; give a box around it");
  }

  const auto deviation = this->TemporalDeviation();
  const auto heart = this->HeartWeight(deviation);
  progress.CompletedPixel();
  const auto levels = this->LevelsPerSlice(heart);
  m_ReferenceFrame = this->FrameWithMostBrightVoxels(this->HeartVoxels(heart, levels), 0);
  progress.CompletedPixel();

  // The motion that counts as full: the 99th percentile of the deviation in the heart.
  std::vector<float> heartDeviation;
  {
    ImageRegionConstIteratorWithIndex<VolumeType> it(deviation, deviation->GetLargestPossibleRegion());
    for (; !it.IsAtEnd(); ++it)
    {
      const auto &                    index = it.GetIndex();
      const SliceImageType::IndexType inPlane{ { index[0], index[1] } };
      if (heart->GetPixel(inPlane) >= HeartRegionWeight)
      {
        heartDeviation.push_back(it.Get());
      }
    }
  }
  const auto top = heartDeviation.begin() + static_cast<std::ptrdiff_t>(0.99 * (heartDeviation.size() - 1));
  std::nth_element(heartDeviation.begin(), top, heartDeviation.end());
  const double motionScale = *top;

  m_Candidates.clear();
  for (unsigned int z = 0; z < slices; ++z)
  {
    if (levels[z].valid)
    {
      const auto found = this->CandidatesInSlice(z, levels[z].split, deviation, heart, motionScale);
      m_Candidates.insert(m_Candidates.end(), found.begin(), found.end());
    }
    progress.CompletedPixel();
    abortIfAsked();
  }
  if (m_Candidates.empty())
  {
    itkExceptionMacro("found no bright round moving blood pool ringed by dark wall in any slice of frame "
                      << m_ReferenceFrame << ": this does not look like a cine short-axis stack of the heart; give a "
                      << "box around the left ventricle");
  }
  m_Confidence = this->ChooseChain();
  if (m_Confidence < m_MinimumConfidence)
  {
    itkExceptionMacro("not sure where the left ventricle is (confidence "
                      << m_Confidence << ", below " << m_MinimumConfidence
                      << "): two structures look alike; give a box around the left ventricle");
  }

  // End-diastole is where the ventricle holds the most blood: the heart's brightest frame is only a first guess
  // (the right ventricle and the atria fill at other times).
  m_ReferenceFrame = this->FrameWithMostBrightVoxels(this->ChainDiscVoxels(levels), m_ReferenceFrame);
  for (auto & c : m_Candidates)
  {
    if (c.inVentricle && !c.extendsTheChain)
    {
      this->CavityAtReferenceFrame(c, levels[c.slice].split);
    }
  }

  // The seed: the deepest point of the chain's middle slice (its largest can be the base, where the outflow tract
  // widens the pool: SC-HF-I-1, whose pool then held that slice alone). The box: the chain's cavities grown by Margin
  // in-plane and by one slice at each end (the apex and the base, where the cavity is too small or too open to be
  // a candidate), and by one more beyond the apex (below); the slices the chain was extended through add to its
  // length only.
  std::vector<const Candidate *> chain;
  const auto *                   input = this->GetInput();
  double                         lower[3] = { std::numeric_limits<double>::max(),
                                              std::numeric_limits<double>::max(),
                                              std::numeric_limits<double>::max() };
  double                         upper[3] = { std::numeric_limits<double>::lowest(),
                                              std::numeric_limits<double>::lowest(),
                                              std::numeric_limits<double>::lowest() };
  for (const auto & c : m_Candidates)
  {
    if (!c.inVentricle)
    {
      continue;
    }
    if (!c.extendsTheChain)
    {
      chain.push_back(&c);
    }
    for (unsigned int d = 0; d < 2 && !c.extendsTheChain; ++d)
    {
      lower[d] = std::min<double>(lower[d], c.cavityLowerIndex[d]);
      upper[d] = std::max<double>(upper[d], c.cavityUpperIndex[d]);
    }
    lower[2] = std::min<double>(lower[2], c.slice);
    upper[2] = std::max<double>(upper[2], c.slice);
  }
  std::sort(chain.begin(), chain.end(), [](const Candidate * a, const Candidate * b) { return a->slice < b->slice; });
  // The apex is the chain's end whose candidate is the smaller (below on a tie). There the ventricle's last slice is
  // often no candidate (SC-HF-I-2: the experts contour a slice below the chain's apical end, as on its base), and the
  // blood pool's levels, measured on the box's voxels, need the apical cap's slice: without it the frame's split fell
  // by a tenth on SC-HF-I-2 and the pool took the apical wall in (docs/ACCURACY.md, session 34). The experts' boxes
  // reach a slice beyond their last contour; so the box reaches two beyond the chain's apical end.
  const bool apexBelow = chain.front()->diameter <= chain.back()->diameter;
  for (unsigned int d = 0; d < 3; ++d)
  {
    const double margin = d < 2 ? std::ceil(m_Margin / input->GetSpacing()[d]) : 1.0;
    lower[d] = std::max(0.0, lower[d] - margin - (d == 2 && apexBelow ? 1.0 : 0.0));
    upper[d] = std::min(static_cast<double>(size[d] - 1), upper[d] + margin + (d == 2 && !apexBelow ? 1.0 : 0.0));
  }
  const PointType seed = chain[chain.size() / 2]->deepestPoint;
  // Whole voxels: half a voxel beyond the outermost voxel centres, so that they are inside without doubt.
  const auto centres = PhysicalBox::FromImageIndices(input, lower, upper);
  PointType  boxLower = centres.GetLower(), boxUpper = centres.GetUpper();
  for (unsigned int d = 0; d < 3; ++d)
  {
    boxLower[d] -= 0.5 * input->GetSpacing()[d];
    boxUpper[d] += 0.5 * input->GetSpacing()[d];
  }
  PhysicalBox box(boxLower, boxUpper);
  box.SetDirection(centres.GetDirection());
  progress.CompletedPixel();

  static_cast<BoxObjectType *>(this->ProcessObject::GetOutput(0))->Set(box);
  static_cast<PointObjectType *>(this->ProcessObject::GetOutput(1))->Set(seed);
}

template <typename TInputImage>
auto
LeftVentricleFinder<TInputImage>::TemporalDeviation() const -> typename VolumeType::Pointer
{
  const auto *                     input = this->GetInput();
  const auto &                     size = input->GetLargestPossibleRegion().GetSize();
  auto                             deviation = VolumeType::New();
  typename VolumeType::RegionType  region;
  typename VolumeType::SpacingType spacing;
  for (unsigned int d = 0; d < 3; ++d)
  {
    region.SetSize(d, size[d]);
    spacing[d] = input->GetSpacing()[d];
  }
  deviation->SetRegions(region);
  deviation->SetSpacing(spacing);
  deviation->Allocate();
  // A plain loop over the buffer: ITK has no temporal-deviation filter, and composing one (accumulate the image
  // and its square along t, subtract, root, extract) would take five filters and three 4-D copies.
  const SizeValueType voxels = size[0] * size[1] * size[2];
  const auto *        values = input->GetBufferPointer();
  auto *              out = deviation->GetBufferPointer();
  const double        frames = static_cast<double>(size[3]);
  for (SizeValueType v = 0; v < voxels; ++v)
  {
    double sum = 0.0, sumOfSquares = 0.0;
    for (SizeValueType t = 0; t < size[3]; ++t)
    {
      const double value = values[v + t * voxels];
      sum += value;
      sumOfSquares += value * value;
    }
    const double mean = sum / frames;
    out[v] = static_cast<float>(std::sqrt(std::max(0.0, sumOfSquares / frames - mean * mean)));
  }
  return deviation;
}

template <typename TInputImage>
auto
LeftVentricleFinder<TInputImage>::HeartWeight(const VolumeType * deviation) const -> SliceImageType::Pointer
{
  const auto &                size = deviation->GetLargestPossibleRegion().GetSize();
  auto                        sum = SliceImageType::New();
  SliceImageType::RegionType  region;
  SliceImageType::SpacingType spacing;
  for (unsigned int d = 0; d < 2; ++d)
  {
    region.SetSize(d, size[d]);
    spacing[d] = deviation->GetSpacing()[d];
  }
  sum->SetRegions(region);
  sum->SetSpacing(spacing);
  sum->Allocate();
  sum->FillBuffer(0.0f);
  ImageRegionConstIteratorWithIndex<VolumeType> it(deviation, deviation->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    const SliceImageType::IndexType inPlane{ { it.GetIndex()[0], it.GetIndex()[1] } };
    sum->GetPixel(inPlane) += it.Get();
  }
  auto smooth = SmoothingRecursiveGaussianImageFilter<SliceImageType, SliceImageType>::New();
  smooth->SetInput(sum);
  smooth->SetSigma(m_HeartScale);
  smooth->Update();
  SliceImageType::Pointer heart = smooth->GetOutput();
  heart->DisconnectPipeline();
  float largest = 0.0f;
  for (ImageRegionConstIterator<SliceImageType> h(heart, region); !h.IsAtEnd(); ++h)
  {
    largest = std::max(largest, h.Get());
  }
  if (!(largest > 0.0f))
  {
    itkExceptionMacro("the frames are all the same (no voxel changes over the cycle): the left ventricle is found "
                      "by its motion; give a box around it, or check that the input is a cine stack");
  }
  for (ImageRegionIterator<SliceImageType> h(heart, region); !h.IsAtEnd(); ++h)
  {
    h.Set(std::max(0.0f, h.Get() / largest));
  }
  return heart;
}

template <typename TInputImage>
auto
LeftVentricleFinder<TInputImage>::LevelsPerSlice(const SliceImageType * heart) const -> std::vector<SliceLevels>
{
  const auto *             input = this->GetInput();
  const auto &             size = input->GetLargestPossibleRegion().GetSize();
  std::vector<SliceLevels> levels(size[2]);
  const SizeValueType      inPlane = size[0] * size[1];
  const SizeValueType      voxels = inPlane * size[2];
  const auto *             values = input->GetBufferPointer();
  const auto *             weight = heart->GetBufferPointer();
  for (SizeValueType z = 0; z < size[2]; ++z)
  {
    std::vector<float> inHeart;
    for (SizeValueType t = 0; t < size[3]; ++t)
    {
      for (SizeValueType p = 0; p < inPlane; ++p)
      {
        if (weight[p] >= HeartRegionWeight)
        {
          inHeart.push_back(values[t * voxels + z * inPlane + p]);
        }
      }
    }
    try
    {
      levels[z].split = BloodPoolLevels::FromValues(std::move(inHeart)).split;
      levels[z].valid = true;
    }
    catch (const ExceptionObject &)
    {
      // A slice without contrast in the heart (all equal) has no candidates; the others may.
    }
  }
  return levels;
}

template <typename TInputImage>
auto
LeftVentricleFinder<TInputImage>::HeartVoxels(const SliceImageType *           heart,
                                              const std::vector<SliceLevels> & levels) const -> SplitVoxels
{
  const auto &        size = this->GetInput()->GetLargestPossibleRegion().GetSize();
  const SizeValueType inPlane = size[0] * size[1];
  const auto *        weight = heart->GetBufferPointer();
  SplitVoxels         voxels;
  for (SizeValueType z = 0; z < size[2]; ++z)
  {
    for (SizeValueType p = 0; p < inPlane && levels[z].valid; ++p)
    {
      if (weight[p] >= HeartRegionWeight)
      {
        voxels.emplace_back(z * inPlane + p, levels[z].split);
      }
    }
  }
  return voxels;
}

template <typename TInputImage>
auto
LeftVentricleFinder<TInputImage>::ChainDiscVoxels(const std::vector<SliceLevels> & levels) const -> SplitVoxels
{
  const auto *        input = this->GetInput();
  const auto &        size = input->GetLargestPossibleRegion().GetSize();
  const SizeValueType inPlane = size[0] * size[1];
  SplitVoxels         voxels;
  for (const auto & c : m_Candidates)
  {
    if (!c.inVentricle)
    {
      continue;
    }
    const double radius = 0.5 * c.diameter + 5.0;
    for (SizeValueType j = 0; j < size[1]; ++j)
    {
      for (SizeValueType i = 0; i < size[0]; ++i)
      {
        if (std::hypot(i * input->GetSpacing()[0] - c.inPlane[0], j * input->GetSpacing()[1] - c.inPlane[1]) <= radius)
        {
          voxels.emplace_back(c.slice * inPlane + j * size[0] + i, levels[c.slice].split);
        }
      }
    }
  }
  return voxels;
}

template <typename TInputImage>
unsigned int
LeftVentricleFinder<TInputImage>::FrameWithMostBrightVoxels(const SplitVoxels & voxels, unsigned int fallback) const
{
  const auto &        size = this->GetInput()->GetLargestPossibleRegion().GetSize();
  const SizeValueType frameVoxels = size[0] * size[1] * size[2];
  const auto *        values = this->GetInput()->GetBufferPointer();
  unsigned int        best = fallback;
  SizeValueType       most = 0;
  for (SizeValueType t = 0; t < size[3]; ++t)
  {
    SizeValueType count = 0;
    for (const auto & [offset, split] : voxels)
    {
      count += values[t * frameVoxels + offset] > split;
    }
    if (count > most)
    {
      most = count;
      best = static_cast<unsigned int>(t);
    }
  }
  return best;
}

template <typename TInputImage>
auto
LeftVentricleFinder<TInputImage>::SliceOf(unsigned int frame, unsigned int slice) const -> SliceImageType::Pointer
{
  const auto * input = this->GetInput();
  auto         region = input->GetLargestPossibleRegion();
  region.SetIndex(2, region.GetIndex(2) + slice);
  region.SetSize(2, 0);
  region.SetIndex(3, region.GetIndex(3) + frame);
  region.SetSize(3, 0);
  auto extract = ExtractImageFilter<InputImageType, SliceImageType>::New();
  extract->SetInput(input);
  extract->SetExtractionRegion(region);
  // Index space with the pixel spacing: the morphology needs mm, the positions go back through the 4-D image.
  extract->SetDirectionCollapseToIdentity();
  extract->Update();
  SliceImageType::Pointer out = extract->GetOutput();
  out->DisconnectPipeline();
  out->SetOrigin(SliceImageType::PointType());
  auto regionAtZero = out->GetLargestPossibleRegion();
  regionAtZero.SetIndex(SliceImageType::IndexType());
  out->SetRegions(regionAtZero);
  return out;
}

template <typename TInputImage>
auto
LeftVentricleFinder<TInputImage>::CandidatesInSlice(unsigned int           slice,
                                                    double                 split,
                                                    const VolumeType *     deviation,
                                                    const SliceImageType * heart,
                                                    double                 motionScale) const -> std::vector<Candidate>
{
  const auto *        input = this->GetInput();
  const auto          image = this->SliceOf(m_ReferenceFrame, slice);
  const auto &        spacing = image->GetSpacing();
  const auto &        size = input->GetLargestPossibleRegion().GetSize();
  const SizeValueType inPlane = size[0] * size[1];
  const SizeValueType voxels = inPlane * size[2];

  auto bright = BinaryThresholdImageFilter<SliceImageType, SliceMaskType>::New();
  bright->SetInput(image);
  bright->SetLowerThreshold(static_cast<float>(split));
  bright->SetInsideValue(1);
  bright->SetOutsideValue(0);
  bright->Update();
  const auto labels = this->OpenedComponents(bright->GetOutput());
  using LabelImageType = SliceLabelImageType;
  auto shapes = LabelImageToShapeLabelMapFilter<LabelImageType>::New();
  shapes->SetInput(labels);
  shapes->SetComputePerimeter(false);
  shapes->Update();
  const auto * map = shapes->GetOutput();

  std::vector<Candidate> found;
  const auto reach = static_cast<IndexValueType>(std::ceil(m_RingWidth / std::min(spacing[0], spacing[1]))) + 2;
  for (SizeValueType n = 0; n < map->GetNumberOfLabelObjects(); ++n)
  {
    const auto * object = map->GetNthLabelObject(n);
    const double diameter = 2.0 * std::sqrt(object->GetPhysicalSize() / itk::Math::pi);
    if (diameter < m_MinimumDiameter || diameter > m_MaximumDiameter)
    {
      continue;
    }
    // The component alone, with room for its ring, and its signed distance map (negative inside, mm).
    auto region = object->GetBoundingBox();
    region.PadByRadius(reach);
    region.Crop(image->GetLargestPossibleRegion());
    auto mask = SliceMaskType::New();
    mask->SetRegions(region);
    mask->SetSpacing(spacing);
    mask->Allocate();
    ImageRegionConstIterator<LabelImageType> l(labels, region);
    for (ImageRegionIterator<SliceMaskType> m(mask, region); !m.IsAtEnd(); ++m, ++l)
    {
      m.Set(l.Get() == object->GetLabel() ? 1 : 0);
    }
    auto distance = SignedMaurerDistanceMapImageFilter<SliceMaskType, SliceImageType>::New();
    distance->SetInput(mask);
    distance->SetUseImageSpacing(true);
    distance->SetSquaredDistance(false);
    distance->SetInsideIsPositive(false);
    distance->Update();

    Candidate c;
    c.slice = slice;
    c.diameter = diameter;
    c.elongation = std::max(1.0, object->GetElongation());
    for (unsigned int d = 0; d < 2; ++d)
    {
      c.lowerIndex[d] = object->GetBoundingBox().GetIndex(d);
      c.upperIndex[d] = object->GetBoundingBox().GetUpperIndex()[d];
    }
    SizeValueType ring = 0, darkRing = 0, emptied = 0, edge = 0;
    double        edgeMotion = 0.0, deepest = 0.0;
    double        centroid[2] = { 0.0, 0.0 }, deepestIndex[2] = { 0.0, 0.0 };
    SizeValueType inside = 0;
    for (ImageRegionConstIteratorWithIndex<SliceImageType> d(distance->GetOutput(), region); !d.IsAtEnd(); ++d)
    {
      const auto & index = d.GetIndex();
      const double dist = d.Get();
      if (dist > 0.0 && dist <= m_RingWidth)
      {
        ++ring;
        darkRing += image->GetPixel(index) < split;
      }
      if (std::abs(dist) <= 2.0)
      {
        ++edge;
        edgeMotion += deviation->GetPixel({ { index[0], index[1], static_cast<IndexValueType>(slice) } });
      }
      if (dist < 0.0)
      {
        ++inside;
        // Blood that the wall displaces at some time of the cycle.
        const auto * values = input->GetBufferPointer() + slice * inPlane + index[1] * size[0] + index[0];
        for (SizeValueType t = 0; t < size[3]; ++t)
        {
          if (values[t * voxels] < split)
          {
            ++emptied;
            break;
          }
        }
        centroid[0] += index[0];
        centroid[1] += index[1];
        if (dist < deepest)
        {
          deepest = dist;
          deepestIndex[0] = index[0];
          deepestIndex[1] = index[1];
        }
      }
    }
    if (inside == 0 || ring == 0 || static_cast<double>(darkRing) < m_MinimumRingShare * static_cast<double>(ring))
    {
      continue;
    }
    auto toPhysical = [input, slice](double i, double j) {
      ContinuousIndex<double, 4> index;
      index[0] = i;
      index[1] = j;
      index[2] = slice;
      index[3] = input->GetLargestPossibleRegion().GetIndex(3);
      Point<double, 4> p;
      input->TransformContinuousIndexToPhysicalPoint(index, p);
      return PointType{ { p[0], p[1], p[2] } };
    };
    c.centroid = toPhysical(centroid[0] / inside, centroid[1] / inside);
    c.inPlane[0] = centroid[0] / inside * spacing[0];
    c.inPlane[1] = centroid[1] / inside * spacing[1];
    c.deepestPoint = toPhysical(deepestIndex[0], deepestIndex[1]);
    c.deepestIndex[0] = static_cast<IndexValueType>(deepestIndex[0]);
    c.deepestIndex[1] = static_cast<IndexValueType>(deepestIndex[1]);
    c.ringDarkShare = static_cast<double>(darkRing) / static_cast<double>(ring);
    c.motion = std::min(1.0, edgeMotion / std::max<SizeValueType>(edge, 1) / std::max(motionScale, 1e-12));
    c.emptied = static_cast<double>(emptied) / static_cast<double>(inside);
    c.heartWeight = heart->GetPixel({ { static_cast<IndexValueType>(std::lround(centroid[0] / inside)),
                                        static_cast<IndexValueType>(std::lround(centroid[1] / inside)) } });
    // Emptying is a gate, not a measure: a dilated ventricle barely empties (ACDC patient008, EF 14%), a right
    // ventricle empties more, and only still structures (fat, stomach) never do.
    c.score = c.ringDarkShare * c.motion * std::min(1.0, c.emptied / m_MinimumEmptying) * c.heartWeight /
              (c.elongation * c.elongation);
    found.push_back(c);
  }

  // The left-right order, a tie-break: the share of the other candidates' score near it (within two of its
  // diameters, the heart's size) that lies to its right; the patient's left is +x in LPS.
  for (auto & c : found)
  {
    double near = 0.0, right = 0.0;
    for (const auto & other : found)
    {
      if (&other != &c &&
          std::hypot(other.inPlane[0] - c.inPlane[0], other.inPlane[1] - c.inPlane[1]) <= 2.0 * c.diameter)
      {
        near += other.score;
        right += other.centroid[0] < c.centroid[0] ? other.score : 0.0;
      }
    }
    c.leftward = near > 0.0 ? right / near : 0.5;
  }
  for (auto & c : found)
  {
    c.score *= 1.0 + m_LeftwardBonus * c.leftward;
  }
  return found;
}

template <typename TInputImage>
auto
LeftVentricleFinder<TInputImage>::OpenedComponents(const SliceMaskType * bright) const ->
  typename SliceLabelImageType::Pointer
{
  FlatStructuringElement<2>::RadiusType radius;
  for (unsigned int d = 0; d < 2; ++d)
  {
    radius[d] = static_cast<SizeValueType>(std::lround(m_BridgeRadius / bright->GetSpacing()[d]));
  }
  auto opening = BinaryMorphologicalOpeningImageFilter<SliceMaskType, SliceMaskType, FlatStructuringElement<2>>::New();
  opening->SetInput(bright);
  opening->SetKernel(FlatStructuringElement<2>::Ball(radius));
  opening->SetForegroundValue(1);
  opening->SetBackgroundValue(0);
  auto components = ConnectedComponentImageFilter<SliceMaskType, SliceLabelImageType>::New();
  components->SetInput(opening->GetOutput());
  components->Update();
  typename SliceLabelImageType::Pointer labels = components->GetOutput();
  labels->DisconnectPipeline();
  return labels;
}

template <typename TInputImage>
void
LeftVentricleFinder<TInputImage>::CavityAtReferenceFrame(Candidate & c, double split) const
{
  for (unsigned int d = 0; d < 2; ++d)
  {
    c.cavityLowerIndex[d] = c.lowerIndex[d];
    c.cavityUpperIndex[d] = c.upperIndex[d];
  }
  const auto   image = this->SliceOf(m_ReferenceFrame, c.slice);
  const auto & spacing = image->GetSpacing();
  // The component's box grown by Margin: the blood beyond it is no longer this cavity's concern.
  SliceImageType::RegionType region;
  for (unsigned int d = 0; d < 2; ++d)
  {
    const auto margin = static_cast<IndexValueType>(std::ceil(m_Margin / spacing[d]));
    region.SetIndex(d, c.lowerIndex[d] - margin);
    region.SetSize(d, static_cast<SizeValueType>(c.upperIndex[d] - c.lowerIndex[d] + 1 + 2 * margin));
  }
  region.Crop(image->GetLargestPossibleRegion());
  const SliceMaskType::IndexType deepest{ { c.deepestIndex[0], c.deepestIndex[1] } };
  using LabelImageType = SliceLabelImageType;

  // The opened blood above split x gain connected to the deepest pixel, as a label image and its label (0: none).
  auto blood = [&](const SliceShadingPlane & shading) -> std::pair<LabelImageType::Pointer, unsigned int> {
    auto bright = SliceMaskType::New();
    bright->SetRegions(region);
    bright->SetSpacing(spacing);
    bright->Allocate();
    ImageRegionConstIteratorWithIndex<SliceImageType> v(image, region);
    for (ImageRegionIterator<SliceMaskType> m(bright, region); !m.IsAtEnd(); ++m, ++v)
    {
      const auto & index = v.GetIndex();
      m.Set(v.Get() > split * shading.Gain(static_cast<double>(index[0]), static_cast<double>(index[1])) ? 1 : 0);
    }
    const auto         labels = this->OpenedComponents(bright);
    const unsigned int label = region.IsInside(deepest) ? labels->GetPixel(deepest) : 0;
    return { labels, label };
  };

  // The union's box: the component's and the cavity's, unless the cavity reaches the window's edge: blood that
  // spreads a full Margin beyond the component is not bounded by this ventricle's wall but leaks into a neighbour
  // (SC-HF-I-1's base, where the lowered split joins the right ventricle).
  auto include = [&c, &region](const LabelImageType * labels, unsigned int label) {
    IndexValueType lower[2] = { c.cavityLowerIndex[0], c.cavityLowerIndex[1] };
    IndexValueType upper[2] = { c.cavityUpperIndex[0], c.cavityUpperIndex[1] };
    for (ImageRegionConstIteratorWithIndex<LabelImageType> it(labels, region); !it.IsAtEnd(); ++it)
    {
      for (unsigned int d = 0; d < 2 && it.Get() == label; ++d)
      {
        lower[d] = std::min(lower[d], it.GetIndex()[d]);
        upper[d] = std::max(upper[d], it.GetIndex()[d]);
      }
    }
    for (unsigned int d = 0; d < 2; ++d)
    {
      if (lower[d] <= region.GetIndex(d) || upper[d] >= region.GetUpperIndex()[d])
      {
        return;
      }
    }
    std::copy(lower, lower + 2, c.cavityLowerIndex);
    std::copy(upper, upper + 2, c.cavityUpperIndex);
  };
  const auto [unshaded, unshadedLabel] = blood(SliceShadingPlane());
  if (unshadedLabel == 0)
  {
    return;
  }
  include(unshaded, unshadedLabel);
  SliceShadingPlane                                 shading;
  ImageRegionConstIteratorWithIndex<LabelImageType> l(unshaded, region);
  for (ImageRegionConstIterator<SliceImageType> v(image, region); !v.IsAtEnd(); ++v, ++l)
  {
    if (l.Get() == unshadedLabel)
    {
      shading.Add(static_cast<double>(l.GetIndex()[0]), static_cast<double>(l.GetIndex()[1]), v.Get());
    }
  }
  shading.Solve();
  const auto [shaded, shadedLabel] = blood(shading);
  if (shadedLabel != 0)
  {
    include(shaded, shadedLabel);
  }
}

template <typename TInputImage>
double
LeftVentricleFinder<TInputImage>::ChooseChain()
{
  auto & candidates = m_Candidates;
  auto   inPlaneDistance = [](const Candidate & a, const Candidate & b) {
    return std::hypot(a.inPlane[0] - b.inPlane[0], a.inPlane[1] - b.inPlane[1]);
  };
  // Longest-path over the slices (candidates are in slice order): the best chain ending at each candidate.
  auto bestChain = [&](const std::vector<bool> & excluded, std::vector<int> & chain) {
    std::vector<double> sum(candidates.size(), 0.0);
    std::vector<int>    previous(candidates.size(), -1);
    int                 end = -1;
    for (std::size_t i = 0; i < candidates.size(); ++i)
    {
      if (excluded[i])
      {
        continue;
      }
      sum[i] = candidates[i].score;
      for (std::size_t j = 0; j < i; ++j)
      {
        if (!excluded[j] && candidates[j].slice + 1 == candidates[i].slice &&
            inPlaneDistance(candidates[i], candidates[j]) <= m_ChainDistance && sum[j] + candidates[i].score > sum[i])
        {
          sum[i] = sum[j] + candidates[i].score;
          previous[i] = static_cast<int>(j);
        }
      }
      if (end < 0 || sum[i] > sum[end])
      {
        end = static_cast<int>(i);
      }
    }
    chain.clear();
    for (int i = end; i >= 0; i = previous[i])
    {
      chain.push_back(i);
    }
    return end < 0 ? 0.0 : sum[end];
  };
  std::vector<bool> excluded(candidates.size(), false);
  std::vector<int>  chain;
  const double      best = bestChain(excluded, chain);
  for (const int i : chain)
  {
    candidates[i].inVentricle = true;
  }
  // The rival: the best chain of candidates that are not this one, nor beside it in their slice.
  for (std::size_t j = 0; j < candidates.size(); ++j)
  {
    for (const int i : chain)
    {
      if (candidates[j].slice == candidates[i].slice &&
          inPlaneDistance(candidates[j], candidates[i]) <= m_ChainDistance)
      {
        excluded[j] = true;
      }
    }
  }
  std::vector<int> rivalChain;
  const double     rival = bestChain(excluded, rivalChain);

  // Towards the apex and the base the cavity stops looking like a candidate (small, open to the atrium) while it
  // is still ventricle: the chain goes on through any component whose centroid lies within its neighbour's radius
  // and that is not much larger (not the atrium or the outflow tract it opens into).
  for (const int step : { -1, 1 })
  {
    int end = step < 0 ? chain.back() : chain.front(); // the chain is listed from its last slice back
    for (bool extended = true; extended;)
    {
      extended = false;
      for (std::size_t j = 0; j < candidates.size(); ++j)
      {
        const auto & last = candidates[end];
        if (static_cast<int>(candidates[j].slice) == static_cast<int>(last.slice) + step &&
            !candidates[j].inVentricle && inPlaneDistance(candidates[j], last) <= 0.5 * last.diameter &&
            candidates[j].diameter <= 1.25 * last.diameter)
        {
          candidates[j].inVentricle = true;
          candidates[j].extendsTheChain = true;
          end = static_cast<int>(j);
          extended = true;
          break;
        }
      }
    }
  }
  return best > 0.0 ? best / (best + rival) : 0.0;
}

template <typename TInputImage>
void
LeftVentricleFinder<TInputImage>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "HeartScale: " << m_HeartScale << std::endl;
  os << indent << "BridgeRadius: " << m_BridgeRadius << std::endl;
  os << indent << "RingWidth: " << m_RingWidth << std::endl;
  os << indent << "MinimumRingShare: " << m_MinimumRingShare << std::endl;
  os << indent << "MinimumDiameter: " << m_MinimumDiameter << std::endl;
  os << indent << "MaximumDiameter: " << m_MaximumDiameter << std::endl;
  os << indent << "ChainDistance: " << m_ChainDistance << std::endl;
  os << indent << "MinimumEmptying: " << m_MinimumEmptying << std::endl;
  os << indent << "LeftwardBonus: " << m_LeftwardBonus << std::endl;
  os << indent << "Margin: " << m_Margin << std::endl;
  os << indent << "MinimumConfidence: " << m_MinimumConfidence << std::endl;
  os << indent << "ReferenceFrame: " << m_ReferenceFrame << std::endl;
  os << indent << "Confidence: " << m_Confidence << std::endl;
  os << indent << "Candidates: " << m_Candidates.size() << std::endl;
}
} // end namespace itk

#endif
