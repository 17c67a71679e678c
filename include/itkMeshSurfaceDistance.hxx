/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkMeshSurfaceDistance_hxx
#define itkMeshSurfaceDistance_hxx

#include "itkMeshSurfaceDistance.h"
#include "itkMeshPolyDataBridge.h"

#include <vtkGenericCell.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace itk {
namespace MeshSurfaceDistanceDetail {
// Distances from the vertices of `from` to the surface `to`.
inline std::vector<double>
VertexDistances(vtkPolyData * from, vtkPolyData * to)
{
  auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  locator->SetDataSet(to);
  locator->BuildLocator();
  auto                cell = vtkSmartPointer<vtkGenericCell>::New();
  std::vector<double> distances;
  distances.reserve(static_cast<std::size_t>(from->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < from->GetNumberOfPoints(); ++i)
  {
    double    p[3], closest[3], distance2 = 0.0;
    vtkIdType cellId = 0;
    int       subId = 0;
    from->GetPoint(i, p);
    locator->FindClosestPoint(p, closest, cell, cellId, subId, distance2);
    distances.push_back(std::sqrt(distance2));
  }
  return distances;
}
} // namespace MeshSurfaceDistanceDetail

template <typename TFirstMesh, typename TSecondMesh>
MeshSurfaceDistance
MeshSurfaceDistance::Compute(const TFirstMesh * first, const TSecondMesh * second)
{
  auto a = TriangleMeshToPolyData(first);
  auto b = TriangleMeshToPolyData(second);
  if (a->GetNumberOfPolys() == 0 || b->GetNumberOfPolys() == 0)
  {
    itkGenericExceptionMacro("MeshSurfaceDistance: both meshes need triangles");
  }
  const auto          ab = MeshSurfaceDistanceDetail::VertexDistances(a, b);
  const auto          ba = MeshSurfaceDistanceDetail::VertexDistances(b, a);
  MeshSurfaceDistance result;
  double              sumAB = 0.0, sumBA = 0.0;
  for (const double d : ab)
  {
    sumAB += d;
  }
  for (const double d : ba)
  {
    sumBA += d;
  }
  result.meanFirstToSecond = sumAB / static_cast<double>(ab.size());
  result.meanSecondToFirst = sumBA / static_cast<double>(ba.size());
  result.meanSymmetric = (sumAB + sumBA) / static_cast<double>(ab.size() + ba.size());
  std::vector<double> all(ab);
  all.insert(all.end(), ba.begin(), ba.end());
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(all.size()))) - 1;
  std::nth_element(all.begin(), all.begin() + rank, all.end());
  result.hausdorff95 = all[rank];
  result.hausdorff = *std::max_element(all.begin(), all.end());
  return result;
}

} // end namespace itk
#endif
