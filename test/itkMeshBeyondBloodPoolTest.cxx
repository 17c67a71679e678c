/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkMeshBeyondBloodPool.h"
#include "itkDynamicSurfaceMesh.h"
#include "itkImage.h"
#include "itkImageRegionIteratorWithIndex.h"
#include "itkMeshPolyDataBridge.h"

#include <gtest/gtest.h>

#include <vtkCylinderSource.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

#include <cmath>

namespace {
using MaskType = itk::Image<unsigned char, 4>;
using MeshType = itk::DynamicSurfaceMesh;

// Five slices 8 mm apart, 1.5 mm pixels, two frames; the pool a disc of radius 12 mm about (30, 30) in every
// slice, 9 mm in frame 1. The origin and the slice index range are not zero, so that the geometry is used.
MaskType::Pointer
DiscPool()
{
  auto                 pool = MaskType::New();
  MaskType::RegionType region;
  MaskType::IndexType  start{ { 2, 3, 1, 0 } };
  MaskType::SizeType   size{ { 40, 40, 5, 2 } };
  region.SetIndex(start);
  region.SetSize(size);
  pool->SetRegions(region);
  const double spacing[4] = { 1.5, 1.5, 8.0, 30.0 };
  const double origin[4] = { -3.0, -4.5, -8.0, 0.0 };
  pool->SetSpacing(spacing);
  pool->SetOrigin(origin);
  pool->Allocate();
  itk::ImageRegionIteratorWithIndex<MaskType> it(pool, region);
  for (; !it.IsAtEnd(); ++it)
  {
    MaskType::PointType p;
    pool->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const double radius = it.GetIndex()[3] == 0 ? 12.0 : 9.0;
    it.Set(std::hypot(p[0] - 30.0, p[1] - 30.0) <= radius ? 1 : 0);
  }
  return pool;
}

// A closed cylinder about (30, 30) along z, from the first slice's far face to the last slice's (-4 to 36 mm).
MeshType::Pointer
Cylinder(double radius)
{
  auto cylinder = vtkSmartPointer<vtkCylinderSource>::New();
  cylinder->SetRadius(radius);
  cylinder->SetHeight(40.0);
  cylinder->SetResolution(96);
  cylinder->CappingOn();
  auto transform = vtkSmartPointer<vtkTransform>::New();
  transform->Translate(30.0, 30.0, 16.0);
  transform->RotateX(90.0); // VTK's cylinder runs along y
  auto moved = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  moved->SetInputConnection(cylinder->GetOutputPort());
  moved->SetTransform(transform);
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputConnection(moved->GetOutputPort());
  triangles->Update();
  return itk::PolyDataToTriangleMesh<MeshType>(triangles->GetOutput());
}
} // namespace

TEST(MeshBeyondBloodPool, AMeshOnThePoolsBoundaryLiesWithinAPixelOfIt)
{
  const auto pool = DiscPool();
  const auto onPool = itk::MeshBeyondBloodPool::Compute(Cylinder(12.0).GetPointer(), pool.GetPointer(), 0, 3.0);
  EXPECT_LT(onPool.maximum, 1.5);
  EXPECT_EQ(onPool.areaShare, 0.0);
  // The same mesh against frame 1's smaller pool: 3 mm outside all round, the caps' rims too.
  const auto larger = itk::MeshBeyondBloodPool::Compute(Cylinder(12.0).GetPointer(), pool.GetPointer(), 1, 2.0);
  // Measured to the nearest pool pixel's centre: 3 mm, and up to half a pixel's diagonal more between them.
  EXPECT_GT(larger.maximum, 2.9);
  EXPECT_LT(larger.maximum, 3.0 + 0.5 * std::sqrt(2.0) * 1.5);
  EXPECT_GT(larger.areaShare, 0.5);
}

TEST(MeshBeyondBloodPool, AFoldOutsideThePoolIsMeasured)
{
  const auto pool = DiscPool();
  auto       mesh = Cylinder(12.0);
  // Pull the vertices of one side 10 mm out, as a fold into the wall would lie.
  unsigned int moved = 0;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    auto & p = it.Value();
    if (p[0] > 41.0)
    {
      p[0] += 10.0;
      ++moved;
    }
  }
  ASSERT_GT(moved, 0u);
  const auto folded = itk::MeshBeyondBloodPool::Compute(mesh.GetPointer(), pool.GetPointer(), 0, 3.0);
  EXPECT_NEAR(folded.maximum, 10.0, 1.0);
  EXPECT_GT(folded.areaShare, 0.02);
  EXPECT_LT(folded.areaShare, 0.5);
}

TEST(MeshBeyondBloodPool, BetweenTwoSlicesTheNearerOutlineCounts)
{
  // The fourth slice's pool (z = 24 mm) grows to 18 mm: the surface between it and slice 2 passes from one
  // outline to the other, half-way at the slices' boundary, and must not count as outside.
  auto                                        pool = DiscPool();
  itk::ImageRegionIteratorWithIndex<MaskType> it(pool, pool->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    MaskType::PointType p;
    pool->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    if (it.GetIndex()[2] == 4 && it.GetIndex()[3] == 0)
    {
      it.Set(std::hypot(p[0] - 30.0, p[1] - 30.0) <= 18.0 ? 1 : 0);
    }
  }
  auto                mesh = MeshType::New();
  MeshType::PointType halfWay;
  halfWay[0] = 30.0 + 15.0;
  halfWay[1] = 30.0;
  halfWay[2] = 16.0 + 3.5; // the third slice is at z = 16 mm: 3.5 mm towards the fourth
  mesh->SetPoint(0, halfWay);
  EXPECT_LT(itk::MeshBeyondBloodPool::Compute(mesh.GetPointer(), pool.GetPointer(), 0, 3.0).maximum, 0.75);
  // The same point towards the second slice is 3 mm outside both slices' pools.
  halfWay[2] = 16.0 - 3.5;
  mesh->SetPoint(0, halfWay);
  EXPECT_NEAR(itk::MeshBeyondBloodPool::Compute(mesh.GetPointer(), pool.GetPointer(), 0, 3.0).maximum, 3.0, 0.75);
}

TEST(MeshBeyondBloodPool, ASliceWithoutPoolIsFarAndBadArgumentsAreRefused)
{
  auto                                        pool = DiscPool();
  itk::ImageRegionIteratorWithIndex<MaskType> it(pool, pool->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    if (it.GetIndex()[2] == 1)
    {
      it.Set(0); // the first slice has no pool
    }
  }
  auto                mesh = MeshType::New();
  MeshType::PointType p;
  p[0] = 30.0, p[1] = 30.0, p[2] = -2.0; // in the first slice, towards no other
  mesh->SetPoint(0, p);
  EXPECT_TRUE(std::isinf(itk::MeshBeyondBloodPool::Compute(mesh.GetPointer(), pool.GetPointer(), 0, 3.0).maximum));
  EXPECT_THROW(itk::MeshBeyondBloodPool::Compute(mesh.GetPointer(), pool.GetPointer(), 2, 3.0), itk::ExceptionObject);
  EXPECT_THROW(itk::MeshBeyondBloodPool::Compute(mesh.GetPointer(), pool.GetPointer(), 0, -1.0), itk::ExceptionObject);
  EXPECT_THROW(itk::MeshBeyondBloodPool::Compute<MeshType>(nullptr, pool.GetPointer(), 0, 3.0), itk::ExceptionObject);
}
