/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolTransientGrowth_h
#define itkBloodPoolTransientGrowth_h

#include "itkIntTypes.h"

namespace itk {
/** A few frames in which one slice's pool grew and then fell back: a neighbour taken in, since the wall moves
 * smoothly over the cycle (SeededBloodPoolImageFilter::GetTransientGrowth). Sunnybrook SC-HF-I-2's slice 5 took
 * in the right ventricle across the septum in frames 15-17 (28% more than the frames either side), SC-HF-I-1's
 * basal slice 9 a chamber beside the ventricle in frames 3-5 (26%). In those frames the slice's pool is cut to
 * the pools of the frames either side, grown by TransientMargin. */
struct BloodPoolTransientGrowth
{
  /** The slice's index along the image's third axis. */
  IndexValueType slice{ 0 };
  /** The first frame of the run and its length (frames; cyclically, the cine is one cycle). */
  unsigned int firstFrame{ 0 };
  unsigned int frames{ 0 };
  /** The run's smallest pool in that slice over the larger of the two frames either side (voxels over voxels). */
  double growth{ 1.0 };
  /** The voxels the cut took out of the run's frames. */
  SizeValueType droppedVoxels{ 0 };
};
} // end namespace itk

#endif
