/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkMeshPolyDataBridge_hxx
#define itkMeshPolyDataBridge_hxx

#include "itkMeshPolyDataBridge.h"
#include "itkMacro.h"
#include "itkTriangleCell.h"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <type_traits>
#include <unordered_map>
#include <utility>

namespace itk {
namespace MeshPolyDataBridgeDetail {
// A QuadEdgeMesh keeps its own half-edge structure and must be given faces through AddFaceTriangle. A point whose
// triangles already close round it takes no more: ITK asserts there in a debug build, and in a release one leaves
// the new edge out of the point's ring, so such a point (a pinch) is an error before ITK is asked.
template <typename TMesh>
auto
AddTriangle(TMesh *                         mesh,
            typename TMesh::PointIdentifier a,
            typename TMesh::PointIdentifier b,
            typename TMesh::PointIdentifier c,
            int) -> decltype(mesh->AddFaceTriangle(a, b, c), void())
{
  for (const auto p : { a, b, c })
  {
    const auto * edge = mesh->FindEdge(p);
    if (edge != nullptr && edge->IsOriginInternal())
    {
      itkGenericExceptionMacro("PolyDataToTriangleMesh: triangle (" << a << ", " << b << ", " << c << ") at point " << p
                                                                    << ", whose triangles already close round it, "
                                                                       "would make the mesh non-manifold there");
    }
  }
  if (mesh->AddFaceTriangle(a, b, c) == nullptr)
  {
    itkGenericExceptionMacro("PolyDataToTriangleMesh: triangle (" << a << ", " << b << ", " << c
                                                                  << ") would make the mesh non-manifold");
  }
}

// A plain itk::Mesh takes cells.
template <typename TMesh>
void
AddTriangle(TMesh *                         mesh,
            typename TMesh::PointIdentifier a,
            typename TMesh::PointIdentifier b,
            typename TMesh::PointIdentifier c,
            long)
{
  using CellType = typename TMesh::CellType;
  using TriangleType = TriangleCell<CellType>;
  typename CellType::CellAutoPointer cell;
  cell.TakeOwnership(new TriangleType);
  cell->SetPointId(0, a);
  cell->SetPointId(1, b);
  cell->SetPointId(2, c);
  mesh->SetCell(mesh->GetNumberOfCells(), cell);
}
} // namespace MeshPolyDataBridgeDetail

template <typename TMesh>
typename TMesh::Pointer
PolyDataToTriangleMesh(vtkPolyData * polyData)
{
  if (polyData == nullptr)
  {
    itkGenericExceptionMacro("PolyDataToTriangleMesh: the polydata is null");
  }
  auto            mesh = TMesh::New();
  const vtkIdType numberOfPoints = polyData->GetNumberOfPoints();
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double                    q[3];
    typename TMesh::PointType p;
    polyData->GetPoint(i, q);
    for (unsigned int d = 0; d < 3; ++d)
    {
      p[d] = q[d];
    }
    mesh->SetPoint(static_cast<typename TMesh::PointIdentifier>(i), p);
  }

  vtkCellArray * polys = polyData->GetPolys();
  auto           ids = vtkSmartPointer<vtkIdList>::New();
  polys->InitTraversal();
  while (polys->GetNextCell(ids))
  {
    if (ids->GetNumberOfIds() != 3)
    {
      itkGenericExceptionMacro("PolyDataToTriangleMesh: a polygon has " << ids->GetNumberOfIds()
                                                                        << " points; only triangles are allowed");
    }
    using IdType = typename TMesh::PointIdentifier;
    MeshPolyDataBridgeDetail::AddTriangle(mesh.GetPointer(),
                                          static_cast<IdType>(ids->GetId(0)),
                                          static_cast<IdType>(ids->GetId(1)),
                                          static_cast<IdType>(ids->GetId(2)),
                                          0);
  }
  return mesh;
}

template <typename TMesh>
vtkSmartPointer<vtkPolyData>
TriangleMeshToPolyData(const TMesh * mesh)
{
  if (mesh == nullptr)
  {
    itkGenericExceptionMacro("TriangleMeshToPolyData: the mesh is null");
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  // ITK point identifiers need not be contiguous (a QuadEdgeMesh reuses freed ones): renumber.
  std::unordered_map<typename TMesh::PointIdentifier, vtkIdType> index;
  index.reserve(mesh->GetNumberOfPoints());
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    const auto & p = it.Value();
    index[it.Index()] = points->InsertNextPoint(p[0], p[1], p[2]);
  }
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    const auto * cell = it.Value();
    if (cell == nullptr || cell->GetDimension() != 2)
    {
      continue; // a deleted cell, or an edge (QuadEdgeMesh stores its edges as cells)
    }
    if (cell->GetNumberOfPoints() != 3)
    {
      itkGenericExceptionMacro("TriangleMeshToPolyData: cell " << it.Index() << " has " << cell->GetNumberOfPoints()
                                                               << " points; only triangles are allowed");
    }
    vtkIdType    ids[3];
    unsigned int k = 0;
    for (auto pit = cell->PointIdsBegin(); pit != cell->PointIdsEnd(); ++pit)
    {
      ids[k++] = index.at(*pit);
    }
    triangles->InsertNextCell(3, ids);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(triangles);
  return polyData;
}

} // end namespace itk
#endif
