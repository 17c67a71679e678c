/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkMeshPolyDataBridge_h
#define itkMeshPolyDataBridge_h

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace itk {
/** Copy the triangles of a VTK polydata into a new ITK triangle mesh (any itk::Mesh or QuadEdgeMesh
 * with 3-D points). Polygons that are not triangles raise an exception. Debian's ITK has no VtkGlue,
 * so the project bridges the two itself: points and triangles, nothing more. */
template <typename TMesh>
typename TMesh::Pointer
PolyDataToTriangleMesh(vtkPolyData * polyData);

/** Copy the points and triangle cells of an ITK mesh into a new VTK polydata. Cells that are not
 * triangles raise an exception. */
template <typename TMesh>
vtkSmartPointer<vtkPolyData>
TriangleMeshToPolyData(const TMesh * mesh);
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkMeshPolyDataBridge.hxx"
#endif

#endif
