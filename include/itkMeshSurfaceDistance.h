/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkMeshSurfaceDistance_h
#define itkMeshSurfaceDistance_h

#include <ostream>

namespace itk {
/** \class MeshSurfaceDistance
 * \brief Distances between two triangle surfaces (mm): from every vertex of each to the other's
 * triangles (VTK's static cell locator finds the closest point).
 *
 * meanSymmetric is the mean over the vertices of both; hausdorff95 the 95th percentile of those
 * distances, hausdorff their maximum. Vertex sampling weighs regions by vertex density; compare meshes
 * whose vertices are dense against the features that matter.
 * \ingroup DynamicSurface
 */
struct MeshSurfaceDistance
{
  double meanFirstToSecond{ 0.0 };
  double meanSecondToFirst{ 0.0 };
  double meanSymmetric{ 0.0 };
  double hausdorff95{ 0.0 };
  double hausdorff{ 0.0 };

  template <typename TFirstMesh, typename TSecondMesh>
  static MeshSurfaceDistance
  Compute(const TFirstMesh * first, const TSecondMesh * second);
};

inline std::ostream &
operator<<(std::ostream & os, const MeshSurfaceDistance & d)
{
  return os << "mean symmetric " << d.meanSymmetric << " mm (" << d.meanFirstToSecond << " / " << d.meanSecondToFirst
            << "), 95% Hausdorff " << d.hausdorff95 << " mm, Hausdorff " << d.hausdorff << " mm";
}
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkMeshSurfaceDistance.hxx"
#endif

#endif
