/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDynamicSurfaceMesh_h
#define itkDynamicSurfaceMesh_h

#include "itkDefaultStaticMeshTraits.h"
#include "itkMesh.h"
#include "itkQuadEdgeMesh.h"
#include "itkQuadEdgeMeshTraits.h"

#include <map>

namespace itk {
/** The triangle mesh type of the module's outputs and ground truth: 3-D points with double coordinates
 * (ITK's default mesh traits store float coordinates, too coarse for sub-0.05 mm comparisons far from
 * the origin). The point data is the persistent vertex identifier where a filter assigns one. */
using DynamicSurfaceMeshTraits = DefaultStaticMeshTraits<double, 3, 3, double, double, double>;
using DynamicSurfaceMesh = Mesh<double, 3, DynamicSurfaceMeshTraits>;

/** A point's persistent vertex identifier: its point data where a filter assigned one, else its index. */
inline IdentifierType
PersistentVertexId(const DynamicSurfaceMesh * mesh, IdentifierType index)
{
  return mesh->GetPointData() != nullptr && mesh->GetPointData()->IndexExists(index)
           ? static_cast<IdentifierType>(mesh->GetPointData()->ElementAt(index))
           : index;
}

/** A mesh's points by their persistent vertex identifiers: where each followed vertex is in this frame. */
inline std::map<IdentifierType, DynamicSurfaceMesh::PointType>
PointsByVertexId(const DynamicSurfaceMesh * mesh)
{
  std::map<IdentifierType, DynamicSurfaceMesh::PointType> points;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    points[PersistentVertexId(mesh, it.Index())] = it.Value();
  }
  return points;
}

/** The half-edge form of the same mesh, for the Euler operators of remeshing (double coordinates). */
using DynamicSurfaceQuadEdgeMeshTraits = QuadEdgeMeshTraits<double, 3, bool, bool, double, double>;
using DynamicSurfaceQuadEdgeMesh = QuadEdgeMesh<double, 3, DynamicSurfaceQuadEdgeMeshTraits>;
} // end namespace itk

#endif
