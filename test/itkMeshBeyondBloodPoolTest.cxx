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

#include <vtkAppendPolyData.h>
#include <vtkCylinderSource.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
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

// A closed cylinder about (30, 30) along z, from z = bottom to top (mm), triangles.
vtkSmartPointer<vtkPolyData>
CylinderSurface(double radius, double bottom, double top)
{
  auto cylinder = vtkSmartPointer<vtkCylinderSource>::New();
  cylinder->SetRadius(radius);
  cylinder->SetHeight(top - bottom);
  cylinder->SetResolution(96);
  cylinder->CappingOn();
  auto transform = vtkSmartPointer<vtkTransform>::New();
  transform->Translate(30.0, 30.0, 0.5 * (bottom + top));
  transform->RotateX(90.0); // VTK's cylinder runs along y
  auto moved = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  moved->SetInputConnection(cylinder->GetOutputPort());
  moved->SetTransform(transform);
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputConnection(moved->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}

// The cylinder from the first slice's far face to the last slice's (-4 to 36 mm), as a mesh.
MeshType::Pointer
Cylinder(double radius)
{
  return itk::PolyDataToTriangleMesh<MeshType>(CylinderSurface(radius, -4.0, 36.0));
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

TEST(MeshBeyondBloodPool, TheSlicesTheAreaOutsideLiesOverAreSaid)
{
  // Slices 1-5 of the image's third axis, at z = 0, 8, ..., 32 mm; the last without pool, so that the pool ends at
  // slice 4 and a point over slice 5 or past the stack is infinitely far from it.
  const auto                                  pool = DiscPool();
  itk::ImageRegionIteratorWithIndex<MaskType> it(pool, pool->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    if (it.GetIndex()[2] == 5)
    {
      it.Set(0);
    }
  }
  // The pool's surface in frame 0: a closed cylinder from the first slice's far face to the last's (-4 to 28 mm).
  auto pieces = vtkSmartPointer<vtkAppendPolyData>::New();
  pieces->AddInputData(CylinderSurface(12.0, -4.0, 28.0));
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputConnection(pieces->GetOutputPort());
  const auto measure = [&]() {
    triangles->Update();
    return itk::MeshBeyondBloodPool::Compute(
      itk::PolyDataToTriangleMesh<MeshType>(triangles->GetOutput()).GetPointer(), pool.GetPointer(), 0, 3.0);
  };
  const auto onPool = measure();
  EXPECT_EQ(onPool.areaShare, 0.0);
  EXPECT_LT(onPool.lastSlice, onPool.firstSlice);

  // Beside the pool over slice 2 (z = 8 mm, 20 mm beyond the disc's edge), then also over its disc past the stack's
  // last slice (z = 48 mm, slice 7): separate spheres, as pieces the tracking left behind would lie.
  const auto sphere = [](double x, double z) {
    auto source = vtkSmartPointer<vtkSphereSource>::New();
    source->SetCenter(x, 30.0, z);
    source->SetRadius(2.0);
    return source;
  };
  const auto besideSphere = sphere(64.0, 8.0), aboveSphere = sphere(30.0, 48.0), belowSphere = sphere(64.0, -24.0);
  pieces->AddInputConnection(besideSphere->GetOutputPort());
  const auto beside = measure();
  EXPECT_GT(beside.areaShare, 0.0);
  EXPECT_GT(beside.maximum, 15.0);
  EXPECT_EQ(beside.firstSlice, 2);
  EXPECT_EQ(beside.lastSlice, 2);
  EXPECT_EQ(beside.Slices(), "slice 2");

  pieces->AddInputConnection(aboveSphere->GetOutputPort());
  const auto both = measure();
  EXPECT_FALSE(std::isfinite(both.maximum));
  EXPECT_EQ(both.firstSlice, 2);
  EXPECT_EQ(both.lastSlice, 7);
  EXPECT_EQ(both.Slices(), "slices 2 to 7");

  // Alone, beside the pool two slices below the stack's first (z = -24 mm, slice -2): the slices are said there too.
  pieces->RemoveAllInputs();
  pieces->AddInputData(CylinderSurface(12.0, -4.0, 28.0));
  pieces->AddInputConnection(belowSphere->GetOutputPort());
  const auto below = measure();
  EXPECT_GT(below.areaShare, 0.0);
  EXPECT_EQ(below.firstSlice, -2);
  EXPECT_EQ(below.lastSlice, -2);
  EXPECT_EQ(below.Slices(), "slice -2");
  // A range from below the stack reads without a dash between its ends.
  itk::MeshBeyondBloodPool across = below;
  across.lastSlice = 14;
  EXPECT_EQ(across.Slices(), "slices -2 to 14");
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
