/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkClusterBoundaryImageFilter_hxx
#define itkClusterBoundaryImageFilter_hxx

#include "itkClusterBoundaryImageFilter.h"
#include "itkImageRegionIterator.h"
#include "itkImageRegionIteratorWithIndex.h"
#include "itkMultiThreaderBase.h"
#include "itkProgressTransformer.h"
#include "itkIndexRange.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace itk {
namespace ClusterBoundaryDetail {
// Linear strides of a region's buffer: stride[0] = 1, stride[d] = stride[d - 1] * size[d - 1].
template <unsigned int VDimension>
Offset<VDimension>
Strides(const ImageRegion<VDimension> & region)
{
  Offset<VDimension> stride;
  stride[0] = 1;
  for (unsigned int d = 1; d < VDimension; ++d)
  {
    stride[d] = stride[d - 1] * static_cast<OffsetValueType>(region.GetSize(d - 1));
  }
  return stride;
}

template <unsigned int VDimension>
OffsetValueType
LinearOffset(const Index<VDimension> & index, const ImageRegion<VDimension> & region, const Offset<VDimension> & stride)
{
  OffsetValueType offset = 0;
  for (unsigned int d = 0; d < VDimension; ++d)
  {
    offset += (index[d] - region.GetIndex(d)) * stride[d];
  }
  return offset;
}

// Steps `at` to the next index of the box [lo, hi] along the axes from `firstAxis` on (the first fastest);
// false once every index has been visited.
template <unsigned int VDimension>
bool
NextIndexInBox(Index<VDimension> &       at,
               const Index<VDimension> & lo,
               const Index<VDimension> & hi,
               unsigned int              firstAxis)
{
  for (unsigned int d = firstAxis; d < VDimension; ++d)
  {
    if (++at[d] <= hi[d])
    {
      return true;
    }
    at[d] = lo[d];
  }
  return false;
}

// Both 2-means methods return the threshold of a window that passes the significance and step tests
// (its low cluster is the values <= the threshold), or -infinity; and, for a passing window, the
// mid-level between the two cluster means in *level, where a boundary between them lies.
inline float
PassingThreshold(float * level,
                 float   threshold,
                 double  lowCount,
                 double  lowMean,
                 double  highMean,
                 double  n,
                 double  minimumFraction,
                 double  stepThreshold)
{
  const double minimumCount = minimumFraction * n;
  if (lowCount > minimumCount && n - lowCount > minimumCount && highMean - lowMean > stepThreshold)
  {
    if (level != nullptr)
    {
      *level = static_cast<float>(0.5 * (lowMean + highMean));
    }
    return threshold;
  }
  return -std::numeric_limits<float>::infinity();
}

// A window whose range is at most tau cannot pass the step test (two cluster means differ by less
// than the range), so neither method needs to cluster it: most windows in a homogeneous region.
inline bool
RangeCannotPass(const float * v, unsigned int n, double stepThreshold, float & low, float & high)
{
  low = v[0];
  high = v[0];
  for (unsigned int i = 1; i < n; ++i)
  {
    low = std::min(low, v[i]);
    high = std::max(high, v[i]);
  }
  return !(static_cast<double>(high) - static_cast<double>(low) > stepThreshold);
}

// The exact 1-D 2-means: the optimal clusters are contiguous in sorted order, so sort and scan every
// split k, maximising the between-cluster sum of squares (S_k n - k S_n)^2 / (n k (n - k)), which is
// minimising the within-cluster one. Ties go to the lowest split. Sorts `v` in place.
inline float
ExactTwoMeansThreshold(float *            v,
                       const unsigned int n,
                       const double       minimumFraction,
                       const double       stepThreshold,
                       float *            level = nullptr)
{
  float low, high;
  if (n < 2 || RangeCannotPass(v, n, stepThreshold, low, high))
  {
    return -std::numeric_limits<float>::infinity();
  }
  std::sort(v, v + n);
  double total = 0.0;
  for (unsigned int i = 0; i < n; ++i)
  {
    total += v[i];
  }
  const double dn = static_cast<double>(n);
  double       prefix = 0.0;
  // Compare num^2 / den without dividing: num^2 * bestDen > bestNum^2 * den.
  double       bestNumerator2 = -1.0;
  double       bestDenominator = 1.0;
  double       bestPrefix = 0.0;
  unsigned int bestK = 0;
  for (unsigned int k = 1; k < n; ++k)
  {
    prefix += v[k - 1];
    if (v[k - 1] == v[k])
    {
      continue; // equal values stay in one cluster
    }
    const double dk = static_cast<double>(k);
    const double numerator = prefix * dn - dk * total;
    const double numerator2 = numerator * numerator;
    const double denominator = dk * (dn - dk);
    if (numerator2 * bestDenominator > bestNumerator2 * denominator)
    {
      bestNumerator2 = numerator2;
      bestDenominator = denominator;
      bestK = k;
      bestPrefix = prefix;
    }
  }
  if (bestK == 0)
  {
    return -std::numeric_limits<float>::infinity(); // all values equal
  }
  const double dk = static_cast<double>(bestK);
  return PassingThreshold(
    level, v[bestK - 1], dk, bestPrefix / dk, (total - bestPrefix) / (dn - dk), dn, minimumFraction, stepThreshold);
}

// Lloyd's iteration, the paper's method: start from the mid-range threshold, alternate assignment and
// means until the assignment no longer changes. Each step lowers the within-cluster sum of squares,
// so it converges in finitely many steps, to a local optimum (a fixed point), which is the global one
// for the usual two-mode windows. Branch-free passes over the window; `v` is left as it was.
inline float
LloydTwoMeansThreshold(float *            v,
                       const unsigned int n,
                       const double       minimumFraction,
                       const double       stepThreshold,
                       float *            level = nullptr)
{
  float low, high;
  if (n < 2 || RangeCannotPass(v, n, stepThreshold, low, high))
  {
    return -std::numeric_limits<float>::infinity();
  }
  float        threshold = 0.5f * (low + high);
  unsigned int count = n + 1; // no assignment yet
  double       lowSum = 0.0;
  double       total = 0.0;
  for (unsigned int i = 0; i < n; ++i)
  {
    total += v[i];
  }
  for (unsigned int iteration = 0; iteration < 1000; ++iteration)
  {
    unsigned int newCount = 0;
    float        newLowSum = 0.0f;
    for (unsigned int i = 0; i < n; ++i)
    {
      const bool isLow = v[i] <= threshold;
      newCount += isLow;
      newLowSum += isLow ? v[i] : 0.0f;
    }
    if (newCount == count)
    {
      break; // the assignment is stable: a fixed point
    }
    count = newCount;
    lowSum = newLowSum;
    // Both clusters are non-empty: the threshold lies strictly inside the range.
    const double lowMean = lowSum / count;
    const double highMean = (total - lowSum) / (n - count);
    threshold = static_cast<float>(0.5 * (lowMean + highMean));
  }
  const double dc = static_cast<double>(count);
  return PassingThreshold(
    level, threshold, dc, lowSum / dc, (total - lowSum) / (n - dc), n, minimumFraction, stepThreshold);
}
// Replaces every value of a buffer laid out as `region` by the reduction (op: min, max, or) of the
// values within Radius of it along each axis, clipped at the region's border. A box is a product of
// intervals, so one axis after another gives the box reduction; each line is copied first, so the
// pass works in place.
template <unsigned int VDimension, typename T, typename TOp>
void
SeparableBoxReduce(const ImageRegion<VDimension> & region,
                   T *                             values,
                   const Size<VDimension> &        radius,
                   TOp                             op,
                   MultiThreaderBase *             threader)
{
  const auto stride = Strides(region);
  for (unsigned int d = 0; d < VDimension; ++d)
  {
    const auto              r = static_cast<IndexValueType>(radius[d]);
    const IndexValueType    length = static_cast<IndexValueType>(region.GetSize(d));
    ImageRegion<VDimension> lines = region;
    lines.SetSize(d, 1);
    threader->template ParallelizeImageRegion<VDimension>(
      lines,
      [&](const ImageRegion<VDimension> & chunk) {
        std::vector<T> line(length);
        for (const auto & index : ImageRegionIndexRange<VDimension>(chunk))
        {
          T * base = values + LinearOffset(index, region, stride);
          for (IndexValueType i = 0; i < length; ++i)
          {
            line[i] = base[i * stride[d]];
          }
          for (IndexValueType i = 0; i < length; ++i)
          {
            T reduced = line[std::max<IndexValueType>(0, i - r)];
            for (IndexValueType j = std::max<IndexValueType>(0, i - r) + 1; j <= std::min(length - 1, i + r); ++j)
            {
              reduced = op(reduced, line[j]);
            }
            base[i * stride[d]] = reduced;
          }
        }
      },
      nullptr);
  }
}
} // namespace ClusterBoundaryDetail

template <typename TInputImage, typename TOutputImage>
ClusterBoundaryImageFilter<TInputImage, TOutputImage>::ClusterBoundaryImageFilter()
{
  m_Radius.Fill(1);
  this->DynamicMultiThreadingOff(); // GenerateData runs its own two parallel passes
  this->SetNumberOfRequiredOutputs(2);
  this->SetNthOutput(1, this->MakeOutput(1));
}

template <typename TInputImage, typename TOutputImage>
void
ClusterBoundaryImageFilter<TInputImage, TOutputImage>::VerifyPreconditions() ITKv5_CONST
{
  Superclass::VerifyPreconditions();
  for (unsigned int d = 0; d < ImageDimension; ++d)
  {
    if (m_Radius[d] < 1)
    {
      itkExceptionMacro("Radius must be at least 1 on every axis; got " << m_Radius);
    }
  }
  if (!(m_StepThreshold >= 0.0))
  {
    itkExceptionMacro("StepThreshold (tau) must be >= 0 grey values; got " << m_StepThreshold);
  }
  if (!(m_MinimumClusterFraction > 0.0 && m_MinimumClusterFraction < 0.5))
  {
    itkExceptionMacro("MinimumClusterFraction must lie in (0, 0.5); got " << m_MinimumClusterFraction);
  }
}

template <typename TInputImage, typename TOutputImage>
void
ClusterBoundaryImageFilter<TInputImage, TOutputImage>::GenerateInputRequestedRegion()
{
  Superclass::GenerateInputRequestedRegion();
  auto * input = const_cast<InputImageType *>(this->GetInput());
  if (input == nullptr)
  {
    return;
  }
  // A face's votes come from windows centred up to Radius away, whose voxels reach 2 Radius (+1 for
  // the face's second voxel).
  RegionType region = this->GetOutput()->GetRequestedRegion();
  SizeType   pad;
  for (unsigned int d = 0; d < ImageDimension; ++d)
  {
    pad[d] = 2 * m_Radius[d] + 1;
  }
  region.PadByRadius(pad);
  region.Crop(input->GetLargestPossibleRegion());
  input->SetRequestedRegion(region);
}

template <typename TInputImage, typename TOutputImage>
void
ClusterBoundaryImageFilter<TInputImage, TOutputImage>::GenerateData()
{
  this->AllocateOutputs();
  const InputImageType * input = this->GetInput();
  const RegionType       outputRegion = this->GetOutput()->GetRequestedRegion();

  // Window centres whose windows hold a face of the output region.
  RegionType centres = outputRegion;
  centres.PadByRadius(m_Radius);
  centres.Crop(input->GetLargestPossibleRegion());

  std::vector<float> thresholds(centres.GetNumberOfPixels());
  std::vector<float> levels(centres.GetNumberOfPixels());
  // One progress from 0 to 1 over the passes (weights measured on the phantom), each parallel pass reporting
  // into its share through a ProgressTransformer.
  this->UpdateProgress(0.0f);
  {
    ProgressTransformer share(0.0f, 0.6f, this);
    this->ComputeWindowThresholds(centres, thresholds.data(), levels.data(), share.GetProcessObject());
  }
  const std::vector<unsigned char> nearVote = this->DilateVotingWindows(centres, thresholds.data());
  this->UpdateProgress(0.7f);
  {
    ProgressTransformer share(0.7f, 1.0f, this);
    this->GatherFaceVotes(
      outputRegion, centres, thresholds.data(), levels.data(), nearVote.data(), share.GetProcessObject());
  }
  this->UpdateProgress(1.0f);
}

template <typename TInputImage, typename TOutputImage>
void
ClusterBoundaryImageFilter<TInputImage, TOutputImage>::ComputeWindowThresholds(const RegionType & centres,
                                                                               float *            thresholds,
                                                                               float *            levels,
                                                                               ProcessObject *    progress) const
{
  using namespace ClusterBoundaryDetail;
  const InputImageType * input = this->GetInput();
  const RegionType       largest = input->GetLargestPossibleRegion();
  const RegionType       buffered = input->GetBufferedRegion();
  const InputPixelType * buffer = input->GetBufferPointer();
  const auto             inStride = Strides(buffered);
  const auto             tStride = Strides(centres);
  const RadiusType       r = m_Radius;
  const double           fraction = m_MinimumClusterFraction;
  const double           tau = m_StepThreshold;
  const bool             exact = m_TwoMeansMethod == TwoMeansMethodEnum::Exact;
  const IndexType        lower = largest.GetIndex();
  const IndexType        upper = largest.GetUpperIndex();

  // Offsets of a whole window from its centre, for the windows that the border does not clip.
  std::vector<OffsetValueType> windowOffsets;
  {
    IndexType start;
    IndexType end;
    for (unsigned int d = 0; d < ImageDimension; ++d)
    {
      start[d] = -static_cast<IndexValueType>(r[d]);
      end[d] = static_cast<IndexValueType>(r[d]);
    }
    IndexType at = start;
    while (true)
    {
      OffsetValueType offset = 0;
      for (unsigned int d = 0; d < ImageDimension; ++d)
      {
        offset += at[d] * inStride[d];
      }
      windowOffsets.push_back(offset);

      if (!NextIndexInBox(at, start, end, 0))
      {
        break;
      }
    }
  }

  // The window range at every centre, by separable running minimum and maximum: a window whose range
  // is at most tau cannot vote, so most windows are settled without gathering their voxels.
  RegionType reach = centres;
  reach.PadByRadius(r);
  reach.Crop(largest);
  const auto          reachStride = Strides(reach);
  std::vector<float>  windowMin(reach.GetNumberOfPixels());
  std::vector<float>  windowMax(reach.GetNumberOfPixels());
  MultiThreaderBase * threader = this->GetMultiThreader();
  threader->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  threader->template ParallelizeImageRegion<ImageDimension>(
    reach,
    [&](const RegionType & chunk) {
      for (const auto & index : ImageRegionIndexRange<ImageDimension>(chunk))
      {
        const OffsetValueType i = LinearOffset(index, reach, reachStride);
        windowMin[i] = windowMax[i] = static_cast<float>(buffer[LinearOffset(index, buffered, inStride)]);
      }
    },
    nullptr);
  SeparableBoxReduce(
    reach, windowMin.data(), r, [](float a, float b) { return std::min(a, b); }, threader);
  SeparableBoxReduce(
    reach, windowMax.data(), r, [](float a, float b) { return std::max(a, b); }, threader);

  threader->template ParallelizeImageRegion<ImageDimension>(
    centres,
    [&](const RegionType & chunk) {
      std::vector<float> values(windowOffsets.size());
      for (const IndexType & c : ImageRegionIndexRange<ImageDimension>(chunk))
      {
        const OffsetValueType at = LinearOffset(c, reach, reachStride);
        if (!(static_cast<double>(windowMax[at]) - static_cast<double>(windowMin[at]) > tau))
        {
          thresholds[LinearOffset(c, centres, tStride)] = -std::numeric_limits<float>::infinity();
          continue;
        }
        bool interior = true;
        for (unsigned int d = 0; d < ImageDimension; ++d)
        {
          interior = interior && c[d] - static_cast<IndexValueType>(r[d]) >= lower[d] &&
                     c[d] + static_cast<IndexValueType>(r[d]) <= upper[d];
        }
        unsigned int n = 0;
        if (interior)
        {
          const InputPixelType * centre = buffer + LinearOffset(c, buffered, inStride);
          for (const OffsetValueType o : windowOffsets)
          {
            values[n++] = static_cast<float>(centre[o]);
          }
        }
        else
        {
          // The border clips the window: gather what is inside the image.
          IndexType lo;
          IndexType hi;
          for (unsigned int d = 0; d < ImageDimension; ++d)
          {
            lo[d] = std::max(c[d] - static_cast<IndexValueType>(r[d]), lower[d]);
            hi[d] = std::min(c[d] + static_cast<IndexValueType>(r[d]), upper[d]);
          }
          IndexType at = lo;
          while (true)
          {
            values[n++] = static_cast<float>(buffer[LinearOffset(at, buffered, inStride)]);

            if (!NextIndexInBox(at, lo, hi, 0))
            {
              break;
            }
          }
        }
        const OffsetValueType t = LinearOffset(c, centres, tStride);
        thresholds[t] = exact ? ExactTwoMeansThreshold(values.data(), n, fraction, tau, levels + t)
                              : LloydTwoMeansThreshold(values.data(), n, fraction, tau, levels + t);
      }
    },
    progress);
}

template <typename TInputImage, typename TOutputImage>
std::vector<unsigned char>
ClusterBoundaryImageFilter<TInputImage, TOutputImage>::DilateVotingWindows(const RegionType & centres,
                                                                           const float *      thresholds) const
{
  const std::size_t          count = centres.GetNumberOfPixels();
  std::vector<unsigned char> mask(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    mask[i] = thresholds[i] > -std::numeric_limits<float>::infinity();
  }
  ClusterBoundaryDetail::SeparableBoxReduce(
    centres, mask.data(), m_Radius, [](unsigned char a, unsigned char b) { return a | b; }, this->GetMultiThreader());
  return mask;
}

template <typename TInputImage, typename TOutputImage>
void
ClusterBoundaryImageFilter<TInputImage, TOutputImage>::GatherFaceVotes(const RegionType &    region,
                                                                       const RegionType &    centres,
                                                                       const float *         thresholds,
                                                                       const float *         levels,
                                                                       const unsigned char * nearVote,
                                                                       ProcessObject *       progress)
{
  OutputImageType * crossingOutput = this->GetFaceCrossingOutput();
  using namespace ClusterBoundaryDetail;
  const InputImageType * input = this->GetInput();
  OutputImageType *      output = this->GetOutput();
  const RegionType       largest = input->GetLargestPossibleRegion();
  const RegionType       buffered = input->GetBufferedRegion();
  const InputPixelType * buffer = input->GetBufferPointer();
  const auto             inStride = Strides(buffered);
  const auto             tStride = Strides(centres);
  const RadiusType       r = m_Radius;
  const IndexType        lower = largest.GetIndex();
  const IndexType        upper = largest.GetUpperIndex();

  MultiThreaderBase * threader = this->GetMultiThreader();
  threader->template ParallelizeImageRegion<ImageDimension>(
    region,
    [&](const RegionType & chunk) {
      ImageRegionIteratorWithIndex<OutputImageType> it(output, chunk);
      ImageRegionIterator<OutputImageType>          crossingIt(crossingOutput, chunk);
      for (; !it.IsAtEnd(); ++it, ++crossingIt)
      {
        const IndexType x = it.GetIndex();
        OutputPixelType probability;
        OutputPixelType crossing;
        probability.Fill(0.0f);
        crossing.Fill(0.5f);
        if (!nearVote[LinearOffset(x, centres, tStride)])
        {
          it.Set(probability); // no window within Radius voted: every face of x is 0
          crossingIt.Set(crossing);
          continue;
        }
        const OffsetValueType xOffset = LinearOffset(x, buffered, inStride);
        for (unsigned int d = 0; d < ImageDimension; ++d)
        {
          if (x[d] >= upper[d])
          {
            continue; // no face beyond the last voxel
          }
          const float a = static_cast<float>(buffer[xOffset]);
          const float b = static_cast<float>(buffer[xOffset + inStride[d]]);
          if (a == b)
          {
            continue; // no split separates equal values
          }
          const float low = std::min(a, b);
          const float high = std::max(a, b);
          // Windows that hold both voxels: centres within Radius of x and of x + e_d.
          IndexType lo;
          IndexType hi;
          double    covering = 1.0;
          for (unsigned int j = 0; j < ImageDimension; ++j)
          {
            const IndexValueType rj = static_cast<IndexValueType>(r[j]);
            lo[j] = std::max((j == d ? x[j] + 1 : x[j]) - rj, lower[j]);
            hi[j] = std::min(x[j] + rj, upper[j]);
            covering *= static_cast<double>(hi[j] - lo[j] + 1);
          }
          unsigned int votes = 0;
          double       levelSum = 0.0;
          IndexType    at = lo;
          while (true)
          {
            const OffsetValueType rowStart = LinearOffset(at, centres, tStride);
            const float *         row = thresholds + rowStart;
            for (IndexValueType k = 0; k <= hi[0] - lo[0]; ++k)
            {
              const bool voted = (low <= row[k]) & (row[k] < high);
              votes += voted;
              levelSum += voted ? levels[rowStart + k] : 0.0f;
            }

            if (!NextIndexInBox(at, lo, hi, 1))
            {
              break;
            }
          }
          probability[d] = static_cast<float>(votes / covering);
          if (votes > 0)
          {
            // Where the voting windows' mid-level crosses the segment from x to x + e_d, linearly.
            const double level = levelSum / votes;
            crossing[d] = static_cast<float>(std::min(1.0, std::max(0.0, (level - a) / (static_cast<double>(b) - a))));
          }
        }
        it.Set(probability);
        crossingIt.Set(crossing);
      }
    },
    progress);
}

template <typename TInputImage, typename TOutputImage>
void
ClusterBoundaryImageFilter<TInputImage, TOutputImage>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << m_Radius << std::endl;
  os << indent << "StepThreshold: " << m_StepThreshold << std::endl;
  os << indent << "MinimumClusterFraction: " << m_MinimumClusterFraction << std::endl;
  os << indent << "TwoMeansMethod: " << m_TwoMeansMethod << std::endl;
}

} // end namespace itk

#endif
