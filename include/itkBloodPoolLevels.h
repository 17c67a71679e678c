/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolLevels_h
#define itkBloodPoolLevels_h

#include "itkClusterBoundaryImageFilter.h"
#include "itkMacro.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace itk {
/** The grey levels of one frame around a blood pool: the two 2-means cluster means (dark wall, bright blood)
 * and the split between them. */
struct BloodPoolLevels
{
  double dark{ 0.0 };
  double split{ 0.0 };
  double bright{ 0.0 };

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
    return levels;
  }
};
} // end namespace itk

#endif
