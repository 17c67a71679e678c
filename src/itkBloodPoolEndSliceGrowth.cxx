/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkBloodPoolEndSliceGrowth.h"

#include <map>

namespace itk {
std::vector<BloodPoolEndSliceGrowth>
BloodPoolEndSliceGrowth::Find(const std::vector<std::vector<BloodPoolSliceLevel>> & levels,
                              unsigned int                                          endDiastolicFrame,
                              unsigned int                                          endSystolicFrame)
{
  std::vector<BloodPoolEndSliceGrowth> found;
  if (endDiastolicFrame >= levels.size() || endSystolicFrame >= levels.size() || endDiastolicFrame == endSystolicFrame)
  {
    return found;
  }
  // Per slice: the voxels at end-diastole and at end-systole; the slices held at either, in order.
  std::map<IndexValueType, BloodPoolEndSliceGrowth> slices;
  double                                            endDiastolicPool = 0.0;
  for (const auto & level : levels[endDiastolicFrame])
  {
    slices[level.slice].slice = level.slice;
    slices[level.slice].endDiastolicVoxels = level.poolVoxels;
    endDiastolicPool += static_cast<double>(level.poolVoxels);
  }
  for (const auto & level : levels[endSystolicFrame])
  {
    slices[level.slice].slice = level.slice;
    slices[level.slice].endSystolicVoxels = level.poolVoxels;
  }
  std::vector<BloodPoolEndSliceGrowth> held;
  for (const auto & [slice, growth] : slices)
  {
    if (growth.endDiastolicVoxels > 0 || growth.endSystolicVoxels > 0)
    {
      held.push_back(growth);
    }
  }
  if (held.empty() || !(endDiastolicPool > 0.0))
  {
    return found;
  }
  std::vector<BloodPoolEndSliceGrowth> ends{ held.front() };
  if (held.size() > 1)
  {
    ends.push_back(held.back());
  }
  for (auto & end : ends)
  {
    end.poolShare = static_cast<double>(end.endSystolicVoxels) / endDiastolicPool;
    if (Grew(static_cast<double>(end.endSystolicVoxels), static_cast<double>(end.endDiastolicVoxels), endDiastolicPool))
    {
      found.push_back(end);
    }
  }
  return found;
}
} // end namespace itk
