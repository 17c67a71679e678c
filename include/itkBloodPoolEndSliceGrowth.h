/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolEndSliceGrowth_h
#define itkBloodPoolEndSliceGrowth_h

#include "itkBloodPoolLevels.h"

#include <vector>

namespace itk {
/** \class BloodPoolEndSliceGrowth
 * \brief An end slice of the blood pool that is larger at end-systole than at end-diastole: not the ventricle.
 *
 * A ventricle's cavity shrinks in systole in every slice; the atrium above the valve fills while the ventricle
 * empties, and the base descends into the slices the ventricle held at end-diastole. Where the pool's first or
 * last slice grows from the end-diastolic frame to the end-systolic one, the pool has run past the valve there,
 * and the volumes count what lies beyond it: the ejection fraction comes out low while everything else looks
 * right (Sunnybrook SC-HF-I-1: its top slice, the atrium, 1.19-1.94 times larger at end-systole with the tests'
 * box, two boxes moved by 5 voxels and the finder's, 10-11% of the end-diastolic pool, EF 19-21% against the
 * experts' 26%).
 *
 * Measured on the pool's voxels per slice (BloodPoolSliceLevel::poolVoxels, after the majority over frames). The
 * bounds leave room, though not much: on the five ACDC studies, whose stacks end inside the ventricle, every slice's
 * pool at end-systole was at most 0.95 of its end-diastolic one (a dilated ventricle's apex, EF 12%), on the
 * phantoms at most 0.57, on SC-HF-I-2 at most 0.88; a slice holding under MinimumPoolShare of the end-diastolic pool
 * (an apex a few pixels across) is not judged (docs/ACCURACY.md, "An end of the pool that grows in systole").
 * SeededBloodPoolImageFilter drops such a slice itself (DropEndSlicesGrowingInSystole), judged over the halves of the
 * cycle; the check then sees the ends it kept.
 * \sa SeededBloodPoolImageFilter, DynamicSurfaceReconstructionFilter::GetWarnings
 * \ingroup DynamicSurface
 */
struct BloodPoolEndSliceGrowth
{
  /** The growth from end-diastole to end-systole that is not the ventricle's, and the share of the end-diastolic
   * pool a slice must hold at end-systole to be judged. */
  static constexpr double MinimumGrowth = 1.1;
  static constexpr double MinimumPoolShare = 0.05;

  /** The slice's index along the image's third axis. */
  IndexValueType slice{ 0 };
  /** The pool's voxels in the slice at the end-diastolic and the end-systolic frame (Find); where
   * SeededBloodPoolImageFilter drops the slice (its step 9), their medians over the diastolic and the systolic frames.
   */
  SizeValueType endDiastolicVoxels{ 0 };
  SizeValueType endSystolicVoxels{ 0 };
  /** The slice's voxels at end-systole over the whole pool's at end-diastole (step 9: the medians). */
  double poolShare{ 0.0 };

  /** Whether a slice holding systolic voxels at end-systole (or over systole) and diastolic ones at end-diastole
   * (over diastole), of a pool of diastolicPool voxels then, grew as an atrium does: by MinimumGrowth, and holding
   * MinimumPoolShare of that pool. */
  static bool
  Grew(double systolic, double diastolic, double diastolicPool)
  {
    return diastolicPool > 0.0 && systolic / diastolicPool >= MinimumPoolShare && systolic >= MinimumGrowth * diastolic;
  }

  /** Of the first and the last slice the pool holds at either frame, those that grew by at least MinimumGrowth
   * and hold at least MinimumPoolShare of the end-diastolic pool at end-systole. levels: per frame, per slice, as
   * SeededBloodPoolImageFilter::GetSliceBloodLevels gives them; frames outside it give none. */
  static std::vector<BloodPoolEndSliceGrowth>
  Find(const std::vector<std::vector<BloodPoolSliceLevel>> & levels,
       unsigned int                                          endDiastolicFrame,
       unsigned int                                          endSystolicFrame);
};
} // end namespace itk

#endif
