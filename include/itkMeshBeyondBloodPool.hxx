/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkMeshBeyondBloodPool_hxx
#define itkMeshBeyondBloodPool_hxx

#include "itkMeshBeyondBloodPool.h"
#include "itkImage.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkMacro.h"
#include "itkVector.h"
#include "itkSignedMaurerDistanceMapImageFilter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace itk {

template <typename TMesh, typename TMaskImage>
MeshBeyondBloodPool
MeshBeyondBloodPool::Compute(const TMesh * mesh, const TMaskImage * pool, unsigned int frame, double tolerance)
{
  static_assert(TMaskImage::ImageDimension == 4, "MeshBeyondBloodPool takes an x, y, z, t pool");
  if (mesh == nullptr || pool == nullptr)
  {
    itkGenericExceptionMacro("MeshBeyondBloodPool: the mesh or the pool is null");
  }
  const auto region = pool->GetLargestPossibleRegion();
  if (frame >= region.GetSize(3))
  {
    itkGenericExceptionMacro("MeshBeyondBloodPool: frame " << frame << " is outside the pool's " << region.GetSize(3)
                                                           << " frames");
  }
  if (!(tolerance >= 0.0))
  {
    itkGenericExceptionMacro("MeshBeyondBloodPool: the tolerance " << tolerance << " must be >= 0");
  }

  // The in-plane distance (mm) to the slice's pool, per pixel of each slice of the frame.
  using SliceType = Image<unsigned char, 2>;
  using DistanceType = Image<float, 2>;
  const auto                         nx = static_cast<long>(region.GetSize(0));
  const auto                         ny = static_cast<long>(region.GetSize(1));
  const auto                         nz = static_cast<long>(region.GetSize(2));
  const auto &                       spacing = pool->GetSpacing();
  std::vector<DistanceType::Pointer> distances(static_cast<size_t>(nz));
  for (long k = 0; k < nz; ++k)
  {
    auto slice = SliceType::New();
    slice->SetRegions(SliceType::SizeType{ { region.GetSize(0), region.GetSize(1) } });
    const double sliceSpacing[2] = { spacing[0], spacing[1] };
    slice->SetSpacing(sliceSpacing);
    slice->Allocate();
    bool any = false;
    for (long j = 0; j < ny; ++j)
    {
      for (long i = 0; i < nx; ++i)
      {
        auto index = region.GetIndex();
        index[0] += i, index[1] += j, index[2] += k, index[3] += frame;
        const bool inside = pool->GetPixel(index) != 0;
        any = any || inside;
        slice->SetPixel({ { i, j } }, inside ? 1 : 0);
      }
    }
    if (!any)
    {
      continue; // no pool in this slice: infinitely far
    }
    auto map = SignedMaurerDistanceMapImageFilter<SliceType, DistanceType>::New();
    map->SetInput(slice);
    map->SetUseImageSpacing(true);
    map->SetSquaredDistance(false);
    map->SetInsideIsPositive(false);
    map->Update();
    distances[k] = map->GetOutput();
  }
  // Bilinear in the slice; a point past the slice's edge adds its distance to the edge.
  auto inSlice = [&](long k, double ci, double cj) {
    if (distances[k].IsNull())
    {
      return std::numeric_limits<double>::infinity();
    }
    const double ui = std::clamp(ci, 0.0, static_cast<double>(nx - 1));
    const double uj = std::clamp(cj, 0.0, static_cast<double>(ny - 1));
    const double past = std::hypot((ci - ui) * spacing[0], (cj - uj) * spacing[1]);
    const long   i0 = std::min(static_cast<long>(ui), nx - 2 < 0 ? 0 : nx - 2);
    const long   j0 = std::min(static_cast<long>(uj), ny - 2 < 0 ? 0 : ny - 2);
    const long   i1 = std::min(i0 + 1, nx - 1), j1 = std::min(j0 + 1, ny - 1);
    const double a = ui - i0, b = uj - j0;
    const auto & d = *distances[k];
    const double value = (1 - a) * (1 - b) * d.GetPixel({ { i0, j0 } }) + a * (1 - b) * d.GetPixel({ { i1, j0 } }) +
                         (1 - a) * b * d.GetPixel({ { i0, j1 } }) + a * b * d.GetPixel({ { i1, j1 } });
    return std::max(0.0, value) + past;
  };

  // The frame's time coordinate, so that a vertex maps into the frame's grid.
  auto frameIndex = region.GetIndex();
  frameIndex[3] += frame;
  typename TMaskImage::PointType framePoint;
  pool->TransformIndexToPhysicalPoint(frameIndex, framePoint);

  MeshBeyondBloodPool result;
  result.tolerance = tolerance;
  const auto *        points = mesh->GetPoints();
  std::vector<double> vertexDistance;
  for (auto it = points->Begin(); it != points->End(); ++it)
  {
    auto q = framePoint;
    for (unsigned int d = 0; d < 3; ++d)
    {
      q[d] = it.Value()[d];
    }
    ContinuousIndex<double, 4> c;
    pool->TransformPhysicalPointToContinuousIndex(q, c);
    const double ci = c[0] - region.GetIndex(0), cj = c[1] - region.GetIndex(1), ck = c[2] - region.GetIndex(2);
    const long   k = std::clamp(static_cast<long>(std::lround(ck)), 0L, nz - 1);
    const long   towards = ck > k ? k + 1 : k - 1;
    double       distance = inSlice(k, ci, cj);
    if (towards >= 0 && towards < nz)
    {
      distance = std::min(distance, inSlice(towards, ci, cj));
    }
    const auto id = static_cast<size_t>(it.Index());
    if (vertexDistance.size() <= id)
    {
      vertexDistance.resize(id + 1, 0.0);
    }
    vertexDistance[id] = distance;
    result.maximum = std::max(result.maximum, distance);
  }

  double area = 0.0, beyond = 0.0;
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    const auto * cell = it.Value();
    if (cell == nullptr || cell->GetDimension() != 2 || cell->GetNumberOfPoints() != 3)
    {
      continue;
    }
    const auto * v = cell->GetPointIds();
    const auto   p0 = mesh->GetPoint(v[0]), p1 = mesh->GetPoint(v[1]), p2 = mesh->GetPoint(v[2]);
    const double a = 0.5 * CrossProduct(p1 - p0, p2 - p0).GetNorm();
    area += a;
    const double mean = (vertexDistance[v[0]] + vertexDistance[v[1]] + vertexDistance[v[2]]) / 3.0;
    if (mean > tolerance)
    {
      beyond += a;
    }
  }
  result.areaShare = area > 0.0 ? beyond / area : 0.0;
  return result;
}

} // end namespace itk

#endif
