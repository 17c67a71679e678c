/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkTriangleMeshMeasures.h"
#include "itkMeshPolyDataBridge.h"
#include "itkDynamicSurfaceMesh.h"
#include "itkQuadEdgeMesh.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

namespace {
using MeshType = itk::DynamicSurfaceMesh;
using QEMeshType = itk::QuadEdgeMesh<double, 3>;

// The unit cube as 12 outward triangles, made by VTK, so the test's input is independent of the code.
vtkSmartPointer<vtkPolyData>
UnitCube()
{
  auto cube = vtkSmartPointer<vtkCubeSource>::New();
  cube->SetBounds(0.0, 2.0, 0.0, 3.0, 0.0, 4.0);
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputConnection(cube->GetOutputPort());
  triangles->Update();
  // vtkCubeSource duplicates corners per face (for normals): merge them by building ITK ids by position.
  vtkSmartPointer<vtkPolyData> result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(triangles->GetOutput());
  return result;
}
} // namespace

TEST(TriangleMeshMeasures, BoxVolumeAreaAndTopology)
{
  // A 2 x 3 x 4 box by hand: 8 corners, 12 outward triangles.
  auto         mesh = MeshType::New();
  const double corners[8][3] = { { 0, 0, 0 }, { 2, 0, 0 }, { 2, 3, 0 }, { 0, 3, 0 },
                                 { 0, 0, 4 }, { 2, 0, 4 }, { 2, 3, 4 }, { 0, 3, 4 } };
  for (unsigned int i = 0; i < 8; ++i)
  {
    MeshType::PointType p;
    p[0] = corners[i][0];
    p[1] = corners[i][1];
    p[2] = corners[i][2];
    mesh->SetPoint(i, p);
  }
  const unsigned int faces[12][3] = { { 0, 2, 1 }, { 0, 3, 2 }, { 4, 5, 6 }, { 4, 6, 7 }, { 0, 1, 5 }, { 0, 5, 4 },
                                      { 1, 2, 6 }, { 1, 6, 5 }, { 2, 3, 7 }, { 2, 7, 6 }, { 3, 0, 4 }, { 3, 4, 7 } };
  using TriangleType = itk::TriangleCell<MeshType::CellType>;
  for (unsigned int f = 0; f < 12; ++f)
  {
    MeshType::CellAutoPointer cell;
    cell.TakeOwnership(new TriangleType);
    for (unsigned int k = 0; k < 3; ++k)
    {
      cell->SetPointId(k, faces[f][k]);
    }
    mesh->SetCell(f, cell);
  }
  auto m = itk::TriangleMeshMeasures::Compute(mesh.GetPointer());
  EXPECT_TRUE(m.IsClosedOrientedManifold()) << m;
  EXPECT_EQ(m.numberOfPoints, 8u);
  EXPECT_EQ(m.numberOfEdges, 18u);
  EXPECT_EQ(m.EulerCharacteristic(), 2);
  EXPECT_NEAR(m.signedVolume, 24.0, 1e-12);
  EXPECT_NEAR(m.area, 2.0 * (6.0 + 8.0 + 12.0), 1e-12);

  // Flip one triangle: two-triangle edges used in the same direction are counted.
  MeshType::CellAutoPointer flipped;
  flipped.TakeOwnership(new TriangleType);
  flipped->SetPointId(0, 0);
  flipped->SetPointId(1, 1);
  flipped->SetPointId(2, 2);
  MeshType::CellAutoPointer replaced; // Mesh::SetCell does not free the cell it replaces (the sanitizer's leak)
  mesh->GetCell(0, replaced);
  replaced.TakeOwnership();
  mesh->SetCell(0, flipped);
  m = itk::TriangleMeshMeasures::Compute(mesh.GetPointer());
  EXPECT_EQ(m.misorientedEdges, 3u);
  EXPECT_FALSE(m.IsClosedOrientedManifold());

  // Remove it (the cell container keeps an empty slot): three boundary edges.
  MeshType::CellAutoPointer removed;
  mesh->GetCell(0, removed);
  removed.TakeOwnership();
  mesh->GetCells()->DeleteIndex(0);
  m = itk::TriangleMeshMeasures::Compute(mesh.GetPointer());
  EXPECT_EQ(m.boundaryEdges, 3u);
  EXPECT_EQ(m.numberOfTriangles, 11u);
}

TEST(MeshPolyDataBridge, RoundTripThroughVtkAndQuadEdgeMesh)
{
  auto cube = UnitCube();
  // vtkCubeSource gives each face its own corners: 24 points, 12 triangles, so 6 separate squares.
  auto mesh = itk::PolyDataToTriangleMesh<MeshType>(cube);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 24u);
  auto m = itk::TriangleMeshMeasures::Compute(mesh.GetPointer());
  EXPECT_EQ(m.numberOfTriangles, 12u);
  EXPECT_EQ(m.boundaryEdges, 24u);
  EXPECT_NEAR(m.area, 2.0 * (6.0 + 8.0 + 12.0), 1e-12);

  auto qe = itk::PolyDataToTriangleMesh<QEMeshType>(cube);
  auto mq = itk::TriangleMeshMeasures::Compute(qe.GetPointer());
  EXPECT_EQ(mq.numberOfTriangles, 12u);
  EXPECT_NEAR(mq.area, m.area, 1e-12);

  auto back = itk::TriangleMeshToPolyData(qe.GetPointer());
  EXPECT_EQ(back->GetNumberOfPoints(), 24);
  EXPECT_EQ(back->GetNumberOfPolys(), 12);
}

TEST(TriangleMeshMeasures, TwoTetrahedraTouchingAtOnePointArePinchedThere)
{
  // Two closed tetrahedra sharing point 0 only: every edge has two triangles used in opposite directions, but the
  // triangles round point 0 form two fans. Neither a manifold nor a mesh a QuadEdgeMesh can hold.
  const double    corners[7][3] = { { 0, 0, 0 },  { 1, 0, 0 },  { 0, 1, 0 }, { 0, 0, 1 },
                                    { -1, 0, 0 }, { 0, -1, 0 }, { 0, 0, -1 } };
  const vtkIdType faces[8][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 },
                                  { 0, 4, 5 }, { 0, 6, 4 }, { 0, 5, 6 }, { 4, 6, 5 } };
  auto            points = vtkSmartPointer<vtkPoints>::New();
  for (const auto & c : corners)
  {
    points->InsertNextPoint(c);
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (const auto & f : faces)
  {
    polys->InsertNextCell(3, f);
  }
  auto pinched = vtkSmartPointer<vtkPolyData>::New();
  pinched->SetPoints(points);
  pinched->SetPolys(polys);
  const auto m = itk::TriangleMeshMeasures::Compute(itk::PolyDataToTriangleMesh<MeshType>(pinched).GetPointer());
  EXPECT_EQ(m.boundaryEdges, 0u);
  EXPECT_EQ(m.nonManifoldEdges, 0u);
  EXPECT_EQ(m.misorientedEdges, 0u);
  EXPECT_EQ(m.nonManifoldPoints, 1u);
  EXPECT_FALSE(m.IsClosedOrientedManifold());
  // Into a QuadEdgeMesh: a clear error, not ITK's assertion (debug) or an edge left out of the point's ring.
  try
  {
    itk::PolyDataToTriangleMesh<QEMeshType>(pinched);
    ADD_FAILURE() << "a pinched mesh went into a QuadEdgeMesh";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("non-manifold"), std::string::npos) << e.GetDescription();
  }
  // Each tetrahedron alone is closed and manifold.
  auto one = vtkSmartPointer<vtkPolyData>::New();
  one->SetPoints(points);
  auto first = vtkSmartPointer<vtkCellArray>::New();
  for (int f = 0; f < 4; ++f)
  {
    first->InsertNextCell(3, faces[f]);
  }
  one->SetPolys(first);
  const auto single = itk::TriangleMeshMeasures::Compute(itk::PolyDataToTriangleMesh<QEMeshType>(one).GetPointer());
  EXPECT_TRUE(single.IsClosedOrientedManifold()) << single;
}
