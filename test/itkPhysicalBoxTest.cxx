/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The box: axis-aligned and oriented along an oblique image's axes, its containment test, its voxels.
#include "itkPhysicalBox.h"

#include "itkImage.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
using ImageType = itk::Image<float, 4>;

// 40 x 30 x 10 voxels of 1.5 x 1.5 x 8 mm, rotated 30 degrees about LPS's y axis.
ImageType::Pointer
ObliqueImage()
{
  auto image = ImageType::New();
  image->SetRegions(ImageType::RegionType({ { 0, 0, 0, 0 } }, { { 40, 30, 10, 2 } }));
  ImageType::SpacingType spacing;
  spacing[0] = 1.5;
  spacing[1] = 1.5;
  spacing[2] = 8.0;
  spacing[3] = 0.05;
  image->SetSpacing(spacing);
  ImageType::DirectionType direction;
  direction.SetIdentity();
  const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
  direction[0][0] = c;
  direction[0][2] = s;
  direction[2][0] = -s;
  direction[2][2] = c;
  image->SetDirection(direction);
  ImageType::PointType origin;
  origin.Fill(0.0);
  origin[0] = 10.0;
  origin[1] = -20.0;
  origin[2] = 5.0;
  image->SetOrigin(origin);
  return image;
}
} // namespace

TEST(PhysicalBox, AxisAlignedFromCornersInAnyOrder)
{
  const auto box = itk::PhysicalBox::FromCorners(10, -5, 3, 0, 5, -3);
  EXPECT_TRUE(box.IsAxisAligned());
  EXPECT_DOUBLE_EQ(box.GetVolume(), 10.0 * 10.0 * 6.0);
  EXPECT_TRUE(box.Contains(box.GetCenter()));
  itk::PhysicalBox::PointType outside = box.GetCenter();
  outside[2] = 3.5;
  EXPECT_FALSE(box.Contains(outside));
  EXPECT_DOUBLE_EQ(box.Grown(2.0).GetVolume(), 14.0 * 14.0 * 10.0);
}

TEST(PhysicalBox, FromImageIndicesHoldsJustThoseVoxelsOfAnObliqueImage)
{
  const auto   image = ObliqueImage();
  const double lower[3] = { 5, 4, 2 }, upper[3] = { 20, 18, 6 };
  const auto   box = itk::PhysicalBox::FromImageIndices(image.GetPointer(), lower, upper);
  EXPECT_FALSE(box.IsAxisAligned());
  // The box spans the voxel centres: 15 x 14 x 4 spacings (and a millionth of a voxel beyond each).
  EXPECT_NEAR(box.GetVolume(), (15 * 1.5) * (14 * 1.5) * (4 * 8.0), 1e-5 * box.GetVolume());
  // Every voxel of the index box is inside, and its neighbours one voxel out are not.
  const auto pointOf = [&](double i, double j, double k) {
    ImageType::PointType p;
    image->TransformContinuousIndexToPhysicalPoint(
      itk::ContinuousIndex<double, 4>(std::array<double, 4>{ i, j, k, 0 }.data()), p);
    itk::PhysicalBox::PointType q;
    for (unsigned int d = 0; d < 3; ++d)
    {
      q[d] = p[d];
    }
    return q;
  };
  EXPECT_TRUE(box.Contains(pointOf(5, 4, 2)));
  EXPECT_TRUE(box.Contains(pointOf(20, 18, 6)));
  EXPECT_TRUE(box.Contains(pointOf(12, 10, 4)));
  EXPECT_FALSE(box.Contains(pointOf(4, 10, 4)));
  EXPECT_FALSE(box.Contains(pointOf(12, 19, 4)));
  EXPECT_FALSE(box.Contains(pointOf(12, 10, 7)));
  // Its voxel region is the index box (with the padding asked for), not the much larger region that an
  // axis-aligned box around it would need.
  const auto region = box.ToImageRegion(image.GetPointer(), 1);
  EXPECT_EQ(region.GetIndex(0), 4);
  EXPECT_EQ(region.GetIndex(2), 1);
  EXPECT_EQ(region.GetSize(0), 18u);
  EXPECT_EQ(region.GetSize(2), 7u);
  // The centre is the index box's centre.
  EXPECT_LT(box.GetCenter().EuclideanDistanceTo(pointOf(12.5, 11, 4)), 1e-9);
}

TEST(PhysicalBox, ABoxThatMissesTheImageIsAnError)
{
  const auto image = ObliqueImage();
  const auto box = itk::PhysicalBox::FromCorners(1000, 1000, 1000, 1010, 1010, 1010);
  EXPECT_THROW(box.ToImageRegion(image.GetPointer(), 0), itk::ExceptionObject);
}

TEST(PhysicalBox, ClippedToTheImageEndsAtItsOuterVoxelFaces)
{
  const auto   image = ObliqueImage();
  const double lower[3] = { -20, 4, 2 }, upper[3] = { 20, 18, 30 };
  const auto   box = itk::PhysicalBox::FromImageIndices(image.GetPointer(), lower, upper);
  const auto   clipped = box.ClippedTo(image.GetPointer());
  // Along the image's own axes the cut is exact: at the first voxel's outer face (index -0.5) and the last slice's
  // (9.5); the sides that lay inside are kept (a millionth of a voxel beyond the centres, as FromImageIndices makes
  // them).
  EXPECT_NEAR(clipped.GetVolume(), ((20 + 0.5) * 1.5) * (14 * 1.5) * ((9.5 - 2) * 8.0), 1e-5 * clipped.GetVolume());
  EXPECT_EQ(clipped.ToImageRegion(image.GetPointer(), 0).GetIndex(0), 0);
  // A box inside is left as it is; one that misses is empty.
  const double innerLower[3] = { 5, 4, 2 }, innerUpper[3] = { 20, 18, 6 };
  const auto   inner = itk::PhysicalBox::FromImageIndices(image.GetPointer(), innerLower, innerUpper);
  EXPECT_NEAR(inner.ClippedTo(image.GetPointer()).GetVolume(), inner.GetVolume(), 1e-9);
  EXPECT_TRUE(
    itk::PhysicalBox::FromCorners(1000, 1000, 1000, 1010, 1010, 1010).ClippedTo(image.GetPointer()).IsEmpty());
}

// A box made of voxel indices has its faces through the end voxels' centres; rounding in the change of frame must
// not put part of an end slice outside (a box ending at the base's slice lost most of it on SC-HF-I-2's oblique
// stack: the slice's pool was cut to a tenth and dropped).
TEST(PhysicalBox, FromImageIndicesHoldsEveryVoxelOfItsEndSlicesOfAnObliqueImage)
{
  auto image = ObliqueImage();
  // A rotation by 0.7 rad about a skew axis: no direction cosine is round.
  const double             axis[3] = { 0.48, -0.6, 0.64 }, angle = 0.7, c = std::cos(angle), s = std::sin(angle);
  ImageType::DirectionType direction;
  direction.SetIdentity();
  for (unsigned int r = 0; r < 3; ++r)
  {
    for (unsigned int k = 0; k < 3; ++k)
    {
      const double cross[3][3] = { { 0, -axis[2], axis[1] }, { axis[2], 0, -axis[0] }, { -axis[1], axis[0], 0 } };
      direction[r][k] = (r == k ? c : 0.0) + (1.0 - c) * axis[r] * axis[k] + s * cross[r][k];
    }
  }
  image->SetDirection(direction);
  ImageType::PointType origin = image->GetOrigin();
  origin[0] = -52.5858;
  origin[1] = -92.835;
  origin[2] = -126.825;
  image->SetOrigin(origin);
  const double lower[3] = { 3, 2, 1 }, upper[3] = { 37, 27, 8 };
  const auto   box = itk::PhysicalBox::FromImageIndices(image.GetPointer(), lower, upper);
  unsigned int wrong = 0;
  for (int k = 0; k < 10; ++k)
  {
    for (int j = 0; j < 30; ++j)
    {
      for (int i = 0; i < 40; ++i)
      {
        ImageType::PointType p;
        image->TransformIndexToPhysicalPoint(ImageType::IndexType{ { i, j, k, 0 } }, p);
        itk::PhysicalBox::PointType q;
        for (unsigned int d = 0; d < 3; ++d)
        {
          q[d] = p[d];
        }
        const bool inTheIndexBox = i >= 3 && i <= 37 && j >= 2 && j <= 27 && k >= 1 && k <= 8;
        wrong += box.Contains(q) == inTheIndexBox ? 0u : 1u;
      }
    }
  }
  EXPECT_EQ(wrong, 0u) << "voxels the box holds wrongly, or wrongly leaves out";
  // Its voxel region is the index box: the faces a millionth of a voxel beyond the centres take in no more slices.
  const auto region = box.ToImageRegion(image.GetPointer(), 0);
  for (unsigned int d = 0; d < 3; ++d)
  {
    EXPECT_EQ(region.GetIndex(d), static_cast<itk::IndexValueType>(lower[d])) << "axis " << d;
    EXPECT_EQ(region.GetUpperIndex()[d], static_cast<itk::IndexValueType>(upper[d])) << "axis " << d;
  }
}
