/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolLevels_h
#define itkBloodPoolLevels_h

#include "itkClusterBoundaryImageFilter.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkIntTypes.h"
#include "itkMacro.h"
#include "itkPhysicalBox.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace itk {
/** The grey levels of one frame around a blood pool: the two 2-means cluster means (dark wall, bright blood),
 * the split between them, and the bright cluster's median. */
struct BloodPoolLevels
{
  double dark{ 0.0 };
  double split{ 0.0 };
  double bright{ 0.0 };
  /** The median of the bright cluster: where most of the blood lies, less pulled than the mean by the partial
   * volume at its edge. */
  double brightMedian{ 0.0 };

  /** The step from wall to blood: the two clusters' means apart. */
  double
  Contrast() const
  {
    return bright - dark;
  }

  /** The levels of a box's grey values: the boundary detector's exact 2-means (its acceptance tests off), on
   * the values capped at their 99th percentile. Why the cap: inflow, fat and coil hot spots, well under 1% of
   * a box around a ventricle, can be several times brighter than blood, and then 2-means splits them from the
   * rest instead of blood from wall (ACDC patient044, frame 7: split 731, blood near 200). Capping keeps them
   * in the bright cluster, as bright blood. Takes the values by copy (it sorts them). Throws if there are fewer
   * than 10 or they are all equal. */
  static BloodPoolLevels
  FromValues(std::vector<float> values)
  {
    if (values.size() < 10)
    {
      itkGenericExceptionMacro(<< "the box holds " << values.size()
                               << " voxels: too few to tell blood from wall (at least 10)");
    }
    const auto top = values.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), top, values.end());
    const float cap = *top;
    for (float & v : values)
    {
      v = std::min(v, cap);
    }
    std::vector<float> sorted = values;
    const float        split = ClusterBoundaryDetail::ExactTwoMeansThreshold(
      sorted.data(), static_cast<unsigned int>(sorted.size()), 1e-12, -1.0);
    if (!std::isfinite(split))
    {
      itkGenericExceptionMacro(<< "the box's " << values.size()
                               << " voxels are all equal (below their 99th percentile): no blood can be told from "
                                  "wall");
    }
    double low = 0.0, high = 0.0, lowCount = 0.0;
    for (const float v : values)
    {
      (v <= split ? low : high) += v;
      lowCount += v <= split ? 1.0 : 0.0;
    }
    BloodPoolLevels levels;
    levels.dark = low / lowCount;
    levels.bright = high / (static_cast<double>(values.size()) - lowCount);
    levels.split = split;
    // The 2-means sorted its copy, and a finite split lies below at least one value: the bright cluster is the
    // sorted copy's tail from lowCount on.
    const auto firstBright = static_cast<std::size_t>(lowCount);
    levels.brightMedian = sorted[firstBright + (sorted.size() - firstBright) / 2];
    return levels;
  }

  /** The levels (FromValues) of one frame's voxels of a 4-D cine whose centres lie in the box: those
   * `--threshold auto` (DynamicSurfaceReconstructionFilter::EstimateStepThreshold) and the noise's contrast
   * (NoiseAdaptiveSmoothingImageFilter) are measured on. Throws if the frame is outside the cine, the box holds
   * fewer than 10 of its voxels, or they are all equal. */
  template <typename TImage>
  static BloodPoolLevels
  OfBox(const TImage * image, const PhysicalBox & box, unsigned int frame)
  {
    static_assert(TImage::ImageDimension == 4, "BloodPoolLevels::OfBox takes x, y, z, t images");
    if (image == nullptr)
    {
      itkGenericExceptionMacro(<< "no image to measure the levels of");
    }
    auto region = image->GetLargestPossibleRegion();
    if (frame >= region.GetSize(3))
    {
      itkGenericExceptionMacro(<< "frame " << frame << " is outside the image's " << region.GetSize(3) << " frames");
    }
    region.SetIndex(3, region.GetIndex(3) + static_cast<IndexValueType>(frame));
    region.SetSize(3, 1);
    std::vector<float> values;
    for (ImageRegionConstIteratorWithIndex<TImage> it(image, region); !it.IsAtEnd(); ++it)
    {
      if (box.ContainsVoxel(image, it.GetIndex()))
      {
        values.push_back(static_cast<float>(it.Get()));
      }
    }
    if (values.size() < 10)
    {
      itkGenericExceptionMacro(<< "the box holds fewer than 10 voxels: it is outside the image or too small");
    }
    return FromValues(std::move(values));
  }
};

/** One slice's blood against its frame's split: where the brightest part of the slice lies, the measure
 * SeededBloodPoolImageFilter takes of every slice of its box. */
struct BloodPoolSliceLevel
{
  /** The slice's index along the image's third axis. */
  IndexValueType slice{ 0 };
  /** The median of the bright cluster of the slice's own 2-means (its judged voxels), above the box's
   * split, as a share of the box's bright median above it: 1 where the slice's blood is as bright as the box's,
   * below 0 where it lies below the split the pool is found at. A receive coil's falloff darkens the slices far
   * from it (Sunnybrook SC-HF-I-2's two basal slices: median -0.01 and -0.12 over the frames where the pool fills
   * at least 15% of the slice; every such slice of the six other shared studies +0.31 or more); one split for the
   * whole box then leaves their blood out of the pool, and the volumes miss it. NaN where the
   * slice's voxels cannot be split (fewer than 10, or all equal). */
  double share{ 0.0 };
  /** The slice's voxels its level is measured on (in the box, and within SliceLevelNeighbourhood of the first
   * pass's pool), and the pool's (the filter's output: after the majority over frames). Where the pool fills little
   * of them, their 2-means splits wall from background, not blood from wall, and the share says nothing of the
   * blood (the phantom's apical and basal slices: below 0 wherever the pool fills under 8% of the box's slice). */
  SizeValueType judgedVoxels{ 0 };
  SizeValueType poolVoxels{ 0 };
  /** The split of the slice's own 2-means (its judged voxels); NaN where share is. */
  double split{ 0.0 };
};

/** A slice whose blood lies below, or barely above, the split its frame's pool is found at, over much of the cycle:
 * a receive coil's falloff or a bias field darkens it (SeededBloodPoolImageFilter::GetDarkenedSlices). */
struct BloodPoolDarkenedSlice
{
  /** The slice's index along the image's third axis. */
  IndexValueType slice{ 0 };
  /** The frames where the pool fills enough of the slice's judged voxels for its blood to be judged, and those of them
   * where the slice's blood lies below the split (BloodPoolSliceLevel::share below 0). */
  unsigned int judgedFrames{ 0 };
  /** The share of the slice's judged voxels the pool fills, at least, in a judged frame. */
  double       judgedPoolShare{ 0.0 };
  unsigned int framesBelow{ 0 };
  /** The judged frames where the share lies below SeededBloodPoolImageFilter::SplitAloneBloodShare: the slice is
   * darkened where they are more than half of the judged frames and at least a quarter of the cycle. */
  unsigned int framesDim{ 0 };
  /** Whether framesBelow meets the same rule: the blood itself lies below the split (a warning). */
  bool belowSplit{ false };
  /** The median share over the judged frames. */
  double medianShare{ 0.0 };
  /** The median, over the judged frames, of the slice's own split over its frame's: a coil's falloff scales the
   * slice's grey values alike in every frame, so the slice's split in any frame is this factor times its frame's.
   * At most 1. */
  double splitFactor{ 1.0 };
};
/** A slice whose pool's blood is brighter than its frame's, so that the frame's split lies low against its wall: a
 * receive coil near the apex brightens the apical slices' blood and wall alike, and where the wall rises above the
 * split the pool takes it in (Sunnybrook SC-HF-I-2's apical slices at ED: blood 1.3-1.6 times the frame's, the thin
 * wall between the pool and the right ventricle above the split, the pool 1.5-3 times the experts' cavity). Such a
 * slice is split at its frame's split times splitFactor (SeededBloodPoolImageFilter::GetBrightenedSlices). */
struct BloodPoolBrightenedSlice
{
  /** The slice's index along the image's third axis. */
  IndexValueType slice{ 0 };
  /** The frames where the pool fills enough of the slice's judged voxels for its blood to be judged (as for the
   * darkened slices); at least a quarter of the cycle. */
  unsigned int judgedFrames{ 0 };
  /** The median, over the judged frames, of the upper quartile of the slice's pool's grey values over that of the
   * whole pool's in its frame: a coil scales a slice's blood and wall alike, so its split scales with its blood.
   * Above 1. */
  double splitFactor{ 1.0 };
};
/** One slice's shading across its plane (SeededBloodPoolImageFilter::GetInPlaneShading): a receive coil brightens
 * the side of a slice nearer to it, blood and wall alike (SC-HF-I-2's mid slices: the blood 1.4 times brighter by the
 * anterior wall than by the inferolateral one). With FollowInPlaneShading, the slice's levels are scaled by the
 * gain at each voxel (SliceShadingPlane::Gain). */
struct BloodPoolSliceShading
{
  /** The slice's index along the image's third axis. */
  IndexValueType slice{ 0 };
  /** R^2 of the plane fitted to the first pass's blood over the whole cycle. */
  double explainedShare{ 0.0 };
  /** The gain's range over the fitted voxels' extent. */
  double minimumGain{ 1.0 };
  double maximumGain{ 1.0 };
};
} // end namespace itk

#endif
