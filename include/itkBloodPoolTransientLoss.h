/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolTransientLoss_h
#define itkBloodPoolTransientLoss_h

#include "itkIntTypes.h"

namespace itk {
/** A few frames in which an end slice of the pool was lost and then came back: its blood fell below the levels
 * for those frames (a coil's falloff, inflow, a dim apex), since a cavity the slice holds on both sides of the
 * run does not leave it and return within a few frames (SeededBloodPoolImageFilter::GetTransientLoss). ACDC
 * patient064's apical slice 6 was lost in frames 13-15, just after end-systole, while the ventricle filled
 * again; Sunnybrook SC-HF-I-2's top slice 11 in frames 6-8 and 14. The tracked mesh does not follow an end that
 * comes back (the tracker moves vertices within the surface's own reach), so in those frames the slice is filled
 * with the voxels the pools of both frames either side hold there, where they touch the inner neighbour's pool.
 * Around end-systole both frames either side hold more than the run: on the phantom the filled pool lies 2.6%
 * over the steady one's there.
 */
struct BloodPoolTransientLoss
{
  /** The slice's index along the image's third axis. */
  IndexValueType slice{ 0 };
  /** The first frame of the run and its length (frames; cyclically, the cine is one cycle). */
  unsigned int firstFrame{ 0 };
  unsigned int frames{ 0 };
  /** The voxels filled in over the run's frames. */
  SizeValueType filledVoxels{ 0 };
};
} // end namespace itk

#endif
