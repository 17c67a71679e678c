/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkInPlaceQuantile_h
#define itkInPlaceQuantile_h

#include <algorithm>
#include <cstddef>
#include <vector>

namespace itk {
/** The value at quantile q in [0, 1] of values, the one at index floor(q size), the last for q = 1, by
 * std::nth_element (values are reordered in place); values must not be empty. SeededBloodPoolImageFilter's slice
 * levels and BloodPoolSectorLevels read their samples so. */
template <typename T>
double
QuantileInPlace(std::vector<T> & values, double q)
{
  const auto index = std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size())));
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(index);
  std::nth_element(values.begin(), at, values.end());
  return static_cast<double>(*at);
}

/** The upper median of values (the one at index size / 2; reordered in place); values must not be empty. */
template <typename T>
double
MedianInPlace(std::vector<T> & values)
{
  return QuantileInPlace(values, 0.5);
}
} // end namespace itk

#endif
