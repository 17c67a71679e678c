/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkMeshBeyondBloodPool_hxx
#define itkMeshBeyondBloodPool_hxx

#include "itkMeshBeyondBloodPool.h"
#include "itkBloodPoolSliceDistance.h"
#include "itkMacro.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace itk {

template <typename TMesh>
MeshBeyondBloodPool
MeshBeyondBloodPool::Compute(const TMesh *                                 mesh,
                             const BloodPoolSliceDistance::PoolImageType * pool,
                             unsigned int                                  frame,
                             double                                        tolerance)
{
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
  auto poolDistance = BloodPoolSliceDistance::New();
  poolDistance->SetPool(pool);
  poolDistance->SetFrame(frame);
  poolDistance->Update();
  return Compute(mesh, poolDistance.GetPointer(), tolerance);
}

template <typename TMesh>
MeshBeyondBloodPool
MeshBeyondBloodPool::Compute(const TMesh * mesh, const BloodPoolSliceDistance * poolDistance, double tolerance)
{
  if (mesh == nullptr || poolDistance == nullptr)
  {
    itkGenericExceptionMacro("MeshBeyondBloodPool: the mesh or the pool is null");
  }
  if (!(tolerance >= 0.0))
  {
    itkGenericExceptionMacro("MeshBeyondBloodPool: the tolerance " << tolerance << " must be >= 0");
  }
  MeshBeyondBloodPool result;
  result.tolerance = tolerance;
  const auto *        points = mesh->GetPoints();
  std::vector<double> vertexDistance;
  for (auto it = points->Begin(); it != points->End(); ++it)
  {
    BloodPoolSliceDistance::PointType q;
    for (unsigned int d = 0; d < 3; ++d)
    {
      q[d] = it.Value()[d];
    }
    const double distance = poolDistance->Evaluate(q);
    const auto   id = static_cast<size_t>(it.Index());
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
    if (mean > tolerance && a > 0.0)
    {
      // Only the triangles outside are placed along the slice axis, from their centroids.
      BloodPoolSliceDistance::PointType centroid;
      for (unsigned int d = 0; d < 3; ++d)
      {
        centroid[d] = (p0[d] + p1[d] + p2[d]) / 3.0;
      }
      const long slice = std::lround(poolDistance->SliceCoordinate(centroid));
      const bool first = !(beyond > 0.0);
      result.firstSlice = first ? slice : std::min(result.firstSlice, slice);
      result.lastSlice = first ? slice : std::max(result.lastSlice, slice);
      beyond += a;
    }
  }
  result.areaShare = area > 0.0 ? beyond / area : 0.0;
  return result;
}

} // end namespace itk

#endif
