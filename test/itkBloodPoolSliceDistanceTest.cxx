/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkBloodPoolSliceDistance.h"
#include "itkImageRegionIteratorWithIndex.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
using PoolType = itk::BloodPoolSliceDistance::PoolImageType;
using PointType = itk::BloodPoolSliceDistance::PointType;

// Five slices of 1.5 mm pixels, 8 mm apart, two frames: a disc of radius 15 mm about the z axis in frame 0,
// in frame 1 only its half x < 0.
PoolType::Pointer
DiscPool()
{
  auto pool = PoolType::New();
  pool->SetRegions(PoolType::SizeType{ { 40, 40, 5, 2 } });
  const double spacing[4] = { 1.5, 1.5, 8.0, 30.0 };
  const double origin[4] = { -29.25, -29.25, -16.0, 0.0 };
  pool->SetSpacing(spacing);
  pool->SetOrigin(origin);
  pool->Allocate();
  itk::ImageRegionIteratorWithIndex<PoolType> it(pool, pool->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    PoolType::PointType p;
    pool->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const bool inDisc = std::hypot(p[0], p[1]) < 15.0;
    it.Set(inDisc && (it.GetIndex()[3] == 0 || p[0] < 0.0) ? 1 : 0);
  }
  return pool;
}

itk::BloodPoolSliceDistance::Pointer
DistanceOf(const PoolType * pool, unsigned int frame)
{
  auto distance = itk::BloodPoolSliceDistance::New();
  distance->SetPool(pool);
  distance->SetFrame(frame);
  distance->Update();
  return distance;
}
} // namespace

TEST(BloodPoolSliceDistance, MeasuresInPlaneAndPullsAPointOntoThePoolsOutline)
{
  const auto pool = DiscPool();
  const auto distance = DistanceOf(pool, 0);
  PointType  inside, outside;
  inside[0] = 3.0, inside[1] = -2.0, inside[2] = 3.0;
  outside[0] = 0.0, outside[1] = 27.0, outside[2] = 3.0; // 12 mm beyond the disc, between two slices
  EXPECT_EQ(distance->Evaluate(inside), 0.0);
  EXPECT_NEAR(distance->Evaluate(outside), 12.0, 1.0);
  EXPECT_EQ(distance->PullTowardsPool(inside), inside);

  const PointType pulled = distance->PullTowardsPool(outside);
  EXPECT_LT(distance->Evaluate(pulled), 0.2);
  EXPECT_NEAR(std::hypot(pulled[0], pulled[1]), 15.0, 1.0); // on the outline, not deep inside
  EXPECT_NEAR(pulled[0], 0.0, 0.5);                         // straight in, in the slice's plane
  EXPECT_DOUBLE_EQ(pulled[2], outside[2]);
}

TEST(BloodPoolSliceDistance, FollowsTheFrameAndRefusesWhatItCannotMeasure)
{
  const auto pool = DiscPool();
  PointType  right;
  right[0] = 10.0, right[1] = 0.0, right[2] = 0.0;
  EXPECT_EQ(DistanceOf(pool, 0)->Evaluate(right), 0.0);
  EXPECT_NEAR(DistanceOf(pool, 1)->Evaluate(right), 10.0, 1.0); // the half left in frame 1
  PointType beyond = right;
  beyond[2] = 40.0; // three slices past the last: measured in the last slice, as the surface closes there
  EXPECT_NEAR(DistanceOf(pool, 1)->Evaluate(beyond), 10.0, 1.0);

  auto distance = itk::BloodPoolSliceDistance::New();
  EXPECT_THROW(distance->Update(), itk::ExceptionObject); // no pool
  distance->SetPool(pool);
  EXPECT_THROW(distance->Evaluate(right), itk::ExceptionObject); // not updated
  distance->SetFrame(2);
  EXPECT_THROW(distance->Update(), itk::ExceptionObject); // frame outside
}

TEST(BloodPoolSliceDistance, PullsAPointBeyondThePoolsLastSliceBackToItsEndFace)
{
  // The pool ends at slice 2 (z = 0 mm; slices 8 mm apart): its end face is half a slice further, z = 4 mm.
  auto pool = DiscPool();
  for (long k = 3; k < 5; ++k)
  {
    for (long j = 0; j < 40; ++j)
    {
      for (long i = 0; i < 40; ++i)
      {
        pool->SetPixel({ { i, j, k, 0 } }, 0);
      }
    }
  }
  const auto distance = DistanceOf(pool, 0);
  PointType  beyond;
  beyond[0] = 25.0, beyond[1] = 0.0, beyond[2] = 16.0; // over slice 4, and 10 mm outside the disc in-plane
  EXPECT_TRUE(std::isinf(distance->Evaluate(beyond)));
  const PointType pulled = distance->PullTowardsPool(beyond);
  EXPECT_NEAR(pulled[2], 3.6, 1e-9); // 0.45 of a slice past slice 2
  EXPECT_LT(distance->Evaluate(pulled), 0.2);
  EXPECT_NEAR(pulled[0], 15.0, 1.0);
}
