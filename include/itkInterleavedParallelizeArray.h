/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkInterleavedParallelizeArray_h
#define itkInterleavedParallelizeArray_h

#include "itkMultiThreaderBase.h"

#include <algorithm>

namespace itk {
/** Calls body(i) once for every i in [0, n), on the threader's work units, work unit u taking
 * u, u + units, u + 2 units, ...
 *
 * Why not MultiThreaderBase::ParallelizeArray alone: ITK's pool threader gives each work unit one
 * contiguous chunk of the range. Where the expensive items cluster (a mesh's vertices are numbered
 * along the surface, and the vertices that splits add, where the surface is hardest, come last), one
 * unit then works while the others wait: on a real study the tracking ran on one core of two. Strided
 * shares give every unit some of each neighbourhood. Each index is visited once, so per-index results
 * are those of a serial loop.
 * \ingroup DynamicSurface
 */
template <typename TBody>
void
InterleavedParallelizeArray(MultiThreaderBase * threader, SizeValueType n, const TBody & body)
{
  const SizeValueType units = std::max<SizeValueType>(1, std::min<SizeValueType>(threader->GetNumberOfWorkUnits(), n));
  threader->ParallelizeArray(
    0,
    units,
    [&](SizeValueType unit) {
      for (SizeValueType i = unit; i < n; i += units)
      {
        body(i);
      }
    },
    nullptr);
}
} // namespace itk

#endif
