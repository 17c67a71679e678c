/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolShadedExtension_h
#define itkBloodPoolShadedExtension_h

#include "itkIntTypes.h"

namespace itk {
/** What one slice's pool took in, over the cycle, below the split where a receive coil's shading darkens the blood
 * (SeededBloodPoolImageFilter::GetShadedExtension, step 8): the cavity's side away from the coil, which one split
 * leaves out with a straight edge across the cavity. */
struct BloodPoolShadedExtension
{
  /** The slice's index along the image's third axis. */
  IndexValueType slice{ 0 };
  /** The frames in which the slice's pool grew. */
  unsigned int frames{ 0 };
  /** The voxels it grew by, summed over those frames. */
  SizeValueType addedVoxels{ 0 };
  /** The voxels it would have grown by further, beyond MaximumSliceWidening of its inner neighbour's pool, that were
   * left out (summed over the frames). */
  SizeValueType clippedVoxels{ 0 };
};
} // end namespace itk

#endif
