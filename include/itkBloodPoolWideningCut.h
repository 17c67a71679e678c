/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolWideningCut_h
#define itkBloodPoolWideningCut_h

#include "itkIntTypes.h"

namespace itk {
/** What one slice's pool lost, over the cycle, where it reached beyond MaximumSliceWidening of its inner neighbour's
 * (SeededBloodPoolImageFilter::GetWideningCut, step 5): the outflow tract or a chamber beside the base, joined to the
 * ventricle's blood through a neck wider than the opening cuts. */
struct BloodPoolWideningCut
{
  /** The slice's index along the image's third axis. */
  IndexValueType slice{ 0 };
  /** The frames in which the slice's pool was cut. */
  unsigned int frames{ 0 };
  /** The voxels cut off, summed over those frames. */
  SizeValueType cutVoxels{ 0 };
};
} // end namespace itk

#endif
