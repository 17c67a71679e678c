/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkBreathHoldSliceAlignmentImageFilter.h"

#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkImageRegionIteratorWithIndex.h"
#include "itkMath.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace {
using ImageType = itk::Image<float, 4>;
using MaskType = itk::Image<unsigned char, 4>;
using FilterType = itk::BreathHoldSliceAlignmentImageFilter<ImageType, MaskType>;
using Shift = std::array<long, 2>;

constexpr long Slices = 8;

// A 64 x 64 x 8 x 2 cine of a bright disc per slice (radius 12 px, 11 in frame 1) on a dark ground, centred at
// (30, 32) moved by shifts[z] pixels; the mask is the disc of frame 0 in the first slicesWithPool slices, with a lobe
// (a disc of radius lobe px 14 px to its right) in slice 5 where lobe > 0, as a basal slice's pool that takes in the
// outflow tract. Spacing 1.5 x 1.5 x 8 mm, and an origin and direction that are not the identity's, as a
// scanner's.
struct Stack
{
  ImageType::Pointer image;
  MaskType::Pointer  mask;
};

Stack
DiscStack(const std::vector<Shift> & shifts, long slicesWithPool = Slices, double lobe = 0.0)
{
  Stack                     s{ ImageType::New(), MaskType::New() };
  const ImageType::SizeType size{ { 64, 64, static_cast<itk::SizeValueType>(Slices), 2 } };
  s.image->SetRegions(size);
  ImageType::SpacingType spacing;
  spacing.Fill(1.0);
  spacing[0] = spacing[1] = 1.5;
  spacing[2] = 8.0;
  s.image->SetSpacing(spacing);
  ImageType::PointType origin;
  origin[0] = 10.0;
  origin[1] = -20.0;
  origin[2] = 30.0;
  origin[3] = 0.0;
  s.image->SetOrigin(origin);
  ImageType::DirectionType direction;
  direction.SetIdentity();
  const double angle = 0.3;
  direction[0][0] = std::cos(angle);
  direction[0][2] = std::sin(angle);
  direction[2][0] = -std::sin(angle);
  direction[2][2] = std::cos(angle);
  s.image->SetDirection(direction);
  s.image->Allocate();
  s.mask->CopyInformation(s.image);
  s.mask->SetRegions(size);
  s.mask->Allocate();
  s.mask->FillBuffer(0);
  for (itk::ImageRegionIteratorWithIndex<ImageType> it(s.image, s.image->GetBufferedRegion()); !it.IsAtEnd(); ++it)
  {
    const auto   index = it.GetIndex();
    const double cx = 30.0 + static_cast<double>(shifts[index[2]][0]);
    const double cy = 32.0 + static_cast<double>(shifts[index[2]][1]);
    const double r = index[3] == 0 ? 12.0 : 11.0;
    const double x = static_cast<double>(index[0]), y = static_cast<double>(index[1]);
    const bool   inside =
      std::hypot(x - cx, y - cy) <= r || (lobe > 0.0 && index[2] == 5 && std::hypot(x - cx - 14.0, y - cy) <= lobe);
    it.Set(inside ? 300.0f : 100.0f);
    if (inside && index[2] < slicesWithPool)
    {
      s.mask->SetPixel(index, 1);
    }
  }
  return s;
}

FilterType::Pointer
Aligned(const Stack & s)
{
  auto filter = FilterType::New();
  filter->SetInput(s.image);
  filter->SetMaskImage(s.mask);
  filter->Update();
  return filter;
}
} // namespace

TEST(BreathHoldSliceAlignmentImageFilter, ShiftedSlicesAreLaidBackOverTheirNeighboursInEveryFrame)
{
  // Two slices of eight shifted, by up to 3 px (5.4 mm): each is laid back onto the line through its neighbours.
  const std::vector<Shift> shifts = {
    { 0, 0 }, { 0, 0 }, { 3, -2 }, { 0, 0 }, { 0, 0 }, { -2, 2 }, { 0, 0 }, { 0, 0 }
  };
  const auto shifted = DiscStack(shifts);
  const auto filter = Aligned(shifted);
  ASSERT_TRUE(filter->IsAligned());
  for (long z = 0; z < Slices; ++z)
  {
    EXPECT_EQ(filter->GetSliceOffsets()[z][0], shifts[z][0]) << "slice " << z;
    EXPECT_EQ(filter->GetSliceOffsets()[z][1], shifts[z][1]) << "slice " << z;
  }
  EXPECT_NEAR(filter->GetLargestOffset(), 1.5 * std::hypot(3.0, 2.0), 1e-9);
  // Every frame's slices as the unshifted stack holds them, but for the border the moves bring in (the ground).
  const auto straight = DiscStack(std::vector<Shift>(Slices, Shift{ 0, 0 }));
  for (itk::ImageRegionConstIteratorWithIndex<ImageType> it(filter->GetOutput(),
                                                            filter->GetOutput()->GetLargestPossibleRegion());
       !it.IsAtEnd();
       ++it)
  {
    ASSERT_EQ(it.Get(), straight.image->GetPixel(it.GetIndex())) << it.GetIndex();
  }
}

TEST(BreathHoldSliceAlignmentImageFilter, AnAlignedStackPassesUnchangedWithItsPixelsShared)
{
  const auto stack = DiscStack(std::vector<Shift>(Slices, Shift{ 0, 0 }));
  const auto filter = Aligned(stack);
  EXPECT_FALSE(filter->IsAligned());
  EXPECT_EQ(filter->GetLargestOffset(), 0.0);
  EXPECT_EQ(filter->GetOutput()->GetBufferPointer(), stack.image->GetBufferPointer());
  itk::Point<double, 3> p;
  p[0] = 40.0;
  p[1] = 7.0;
  p[2] = 51.0;
  EXPECT_EQ(filter->AcquiredPoint(p), p);
}

TEST(BreathHoldSliceAlignmentImageFilter, PointsMoveBySliceOffsetsSmoothlyBetweenPlanesAndBack)
{
  const std::vector<Shift> shifts = { { 0, 0 }, { 0, 0 }, { 4, 0 }, { 0, 0 }, { 0, 0 }, { 0, 0 }, { 0, 0 }, { 0, 0 } };
  const auto               shifted = DiscStack(shifts);
  const auto               filter = Aligned(shifted);
  ASSERT_EQ(filter->GetSliceOffsets()[2][0], 4);
  const auto * image = filter->GetOutput();
  for (const double slice : { 2.0, 1.5, 2.25, 2.4, 1.2, 0.0, 5.0, -1.0 })
  {
    itk::ContinuousIndex<double, 4> index;
    index[0] = 20.0;
    index[1] = 25.0;
    index[2] = slice;
    index[3] = 0.0;
    ImageType::PointType at;
    image->TransformContinuousIndexToPhysicalPoint(index, at);
    itk::Point<double, 3> aligned;
    for (unsigned int d = 0; d < 3; ++d)
    {
      aligned[d] = at[d];
    }
    const auto           acquired = filter->AcquiredPoint(aligned);
    ImageType::PointType moved;
    moved.Fill(0.0);
    for (unsigned int d = 0; d < 3; ++d)
    {
      moved[d] = acquired[d];
    }
    itk::ContinuousIndex<double, 4> back;
    image->TransformPhysicalPointToContinuousIndex(moved, back);
    // 4 px within 0.3 of slice 2's plane, falling along a half cosine to 0 at 0.7 from it; none beyond.
    const double ramp = std::clamp((std::abs(slice - 2.0) - 0.3) / 0.4, 0.0, 1.0);
    const double expected = 2.0 * (1.0 + std::cos(itk::Math::pi * ramp));
    EXPECT_NEAR(back[0], 20.0 + expected, 1e-9) << "slice " << slice;
    EXPECT_NEAR(back[1], 25.0, 1e-9) << "slice " << slice;
    EXPECT_NEAR(back[2], slice, 1e-9) << "slice " << slice;
    const auto returned = filter->AlignedPoint(acquired);
    EXPECT_NEAR(returned.EuclideanDistanceTo(aligned), 0.0, 1e-9) << "slice " << slice;
  }
}

TEST(BreathHoldSliceAlignmentImageFilter, APoolThatTakesInANeighbourIsNotMovedTowardsIt)
{
  // Slice 5's pool takes in a lobe to its right, which moves its centre 5 px that way; its cavity still lies over
  // its neighbours' where it is.
  const auto filter = Aligned(DiscStack(std::vector<Shift>(Slices, Shift{ 0, 0 }), Slices, 9.0));
  EXPECT_FALSE(filter->IsAligned()) << filter->GetSliceOffsets()[5][0];
}

TEST(BreathHoldSliceAlignmentImageFilter, TheEndSlicesAndSlicesWithoutPoolAreNotMoved)
{
  // Pool in slices 0-5: slice 3 is moved back onto the line through slices 2 and 4; the pool's end slice 5 and
  // slices 6-7 without pool are left where they are, shifted or not.
  const std::vector<Shift> shifts = { { 0, 0 }, { 0, 0 }, { 0, 0 }, { 3, 0 }, { 0, 0 }, { 4, 0 }, { -3, 2 }, { 3, 3 } };
  const auto               filter = Aligned(DiscStack(shifts, 6));
  for (long z = 0; z < Slices; ++z)
  {
    EXPECT_EQ(filter->GetSliceOffsets()[z][0], z == 3 ? 3 : 0) << "slice " << z;
    EXPECT_EQ(filter->GetSliceOffsets()[z][1], 0) << "slice " << z;
  }
}

TEST(BreathHoldSliceAlignmentImageFilter, AnObliqueBendingCavityIsNotMovedAndASliceShiftedOffItIs)
{
  // The cavity moves by up to (2, 1) px (3.4 mm) from slice to slice and bends back, as a ventricle's axis runs
  // oblique to the slices: each slice lies within a pixel of the line through its neighbours, and none is moved.
  std::vector<Shift> path = { { 0, 0 }, { 2, 1 }, { 4, 2 }, { 6, 3 }, { 8, 4 }, { 9, 4 }, { 9, 4 }, { 8, 3 } };
  EXPECT_FALSE(Aligned(DiscStack(path))->IsAligned());
  // Slice 3, on the line through slices 2 and 4, shifted off it by (3, -3) px: it alone is moved, by that much.
  path[3] = { 9, 0 };
  const auto filter = Aligned(DiscStack(path));
  for (long z = 0; z < Slices; ++z)
  {
    EXPECT_EQ(filter->GetSliceOffsets()[z][0], z == 3 ? 3 : 0) << "slice " << z;
    EXPECT_EQ(filter->GetSliceOffsets()[z][1], z == 3 ? -3 : 0) << "slice " << z;
  }
}

TEST(BreathHoldSliceAlignmentImageFilter, BadInputsRaiseClearErrors)
{
  const auto stack = DiscStack(std::vector<Shift>(Slices, Shift{ 0, 0 }));
  auto       filter = FilterType::New();
  filter->SetInput(stack.image);
  auto small = MaskType::New();
  small->SetRegions(MaskType::SizeType{ { 8, 8, 2, 2 } });
  small->Allocate();
  filter->SetMaskImage(small);
  try
  {
    filter->Update();
    FAIL() << "a mask on another grid";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("is not the image's"), std::string::npos) << e.GetDescription();
  }
}
