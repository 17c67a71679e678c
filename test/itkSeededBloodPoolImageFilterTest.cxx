/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// SeededBloodPoolImageFilter and BloodPoolConditionedImageFilter on a drawn stack: a round cavity (200) that
// moves 1 px a frame, a dark papillary muscle inside it, a grey trabecular layer (100) inside the dark wall (40),
// and a second bright chamber joined to the cavity by a one-pixel bridge. The pool must be the cavity with the
// muscle and the layer, without the bridge and the other chamber, in every frame.
#include "itkBloodPoolConditionedImageFilter.h"
#include "itkSeededBloodPoolImageFilter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
using ImageType = itk::Image<float, 4>;
using PoolFilterType = itk::SeededBloodPoolImageFilter<ImageType>;
using MaskType = PoolFilterType::OutputImageType;
constexpr double pixel = 1.5, slice = 8.0;
constexpr long   nx = 64, ny = 48, nz = 5, nt = 4;

// Cavity centre (x, y) in pixels at frame t.
double
CentreX(long t)
{
  return 20.0 + static_cast<double>(t);
}

ImageType::Pointer
DrawnStack()
{
  auto image = ImageType::New();
  image->SetRegions(ImageType::SizeType{ { nx, ny, nz, nt } });
  ImageType::SpacingType spacing;
  spacing[0] = spacing[1] = pixel;
  spacing[2] = slice;
  spacing[3] = 1.0;
  image->SetSpacing(spacing);
  image->Allocate();
  for (long t = 0; t < nt; ++t)
    for (long z = 0; z < nz; ++z)
      for (long y = 0; y < ny; ++y)
        for (long x = 0; x < nx; ++x)
        {
          const double r = std::hypot(x - CentreX(t), y - 24.0);
          const double rv = std::hypot(x - (CentreX(t) + 26.0), y - 24.0);
          const double muscle = std::hypot(x - (CentreX(t) + 3.0), y - 24.0);
          float        v = 40.0f; // wall and surroundings
          if (r <= 11.0)
            v = 100.0f; // trabecular layer
          if (r <= 9.0)
            v = 200.0f; // blood
          if (muscle <= 2.0)
            v = 40.0f; // papillary muscle
          if (rv <= 8.0 || (y == 24 && x > CentreX(t) && x < CentreX(t) + 26.0))
            v = 200.0f; // the other chamber and a one-pixel bridge to it
          image->SetPixel({ { x, y, z, t } }, v);
        }
  return image;
}

itk::PhysicalBox
WholeStack()
{
  return itk::PhysicalBox::FromCorners(0, 0, 0, (nx - 1) * pixel, (ny - 1) * pixel, (nz - 1) * slice);
}
} // namespace

TEST(SeededBloodPoolImageFilter, CavityWithMuscleAndTrabeculaeWithoutBridgeOrNeighbourInEveryFrame)
{
  const auto image = DrawnStack();
  auto       pool = PoolFilterType::New();
  pool->SetInput(image);
  pool->SetBoundingBox(WholeStack());
  PoolFilterType::SpatialPointType seed;
  seed[0] = CentreX(0) * pixel;
  seed[1] = 24.0 * pixel;
  seed[2] = 2.0 * slice;
  pool->SetSeedPoint(seed);
  pool->SetMinimumRingShare(0.0); // every slice is ventricle here
  pool->Update();
  const MaskType * mask = pool->GetOutput();
  for (long t = 0; t < nt; ++t)
  {
    const auto c = static_cast<long>(CentreX(t));
    for (long z = 0; z < nz; ++z)
    {
      EXPECT_EQ(mask->GetPixel({ { c, 24, z, t } }), 1) << "cavity centre, frame " << t;
      EXPECT_EQ(mask->GetPixel({ { c + 3, 24, z, t } }), 1) << "papillary muscle, frame " << t;
      EXPECT_EQ(mask->GetPixel({ { c - 10, 24, z, t } }), 1) << "trabecular layer, frame " << t;
      EXPECT_EQ(mask->GetPixel({ { c - 13, 24, z, t } }), 0) << "wall, frame " << t;
      EXPECT_EQ(mask->GetPixel({ { c + 17, 24, z, t } }), 0) << "bridge, frame " << t;
      EXPECT_EQ(mask->GetPixel({ { c + 26, 24, z, t } }), 0) << "other chamber, frame " << t;
    }
    // The pool is the disc of radius 11 px (the layer's outer edge) on each slice, within the closing's
    // rounding and the bridge's stub.
    const double expected = nz * M_PI * 11.0 * 11.0;
    EXPECT_NEAR(static_cast<double>(pool->GetPoolVoxels()[t]), expected, 0.06 * expected) << "frame " << t;
    EXPECT_NEAR(pool->GetPoolCentroids()[t][0], CentreX(t) * pixel, 0.6 * pixel) << "the pool followed, frame " << t;
  }
  EXPECT_NEAR(pool->GetLevels()[0].bright, 200.0, 1e-3);

  // The conditioned image keeps one step, at the pool's boundary, and closes the stack's ends.
  auto condition = itk::BloodPoolConditionedImageFilter<ImageType, MaskType>::New();
  condition->SetInput(image);
  condition->SetMaskImage(mask);
  condition->SetLevels(pool->GetLevels());
  condition->Update();
  const ImageType * out = condition->GetOutput();
  const auto &      l = pool->GetLevels()[1];
  const long        c = static_cast<long>(CentreX(1));
  EXPECT_EQ(out->GetLargestPossibleRegion().GetIndex(2), -1);
  EXPECT_EQ(out->GetLargestPossibleRegion().GetSize(2), static_cast<itk::SizeValueType>(nz + 2));
  EXPECT_FLOAT_EQ(out->GetPixel({ { c + 3, 24, 2, 1 } }), l.bright); // the muscle is blood now
  EXPECT_FLOAT_EQ(out->GetPixel({ { c + 26, 24, 2, 1 } }), l.dark);  // the other chamber is wall
  EXPECT_FLOAT_EQ(out->GetPixel({ { c, 24, -1, 1 } }), l.dark);      // the stack's end is closed
  EXPECT_GE(out->GetPixel({ { c - 11, 24, 2, 1 } }), l.split);       // inside at the boundary: above the split
  EXPECT_LE(out->GetPixel({ { c - 12, 24, 2, 1 } }), l.split);       // outside: below it
}

TEST(SeededBloodPoolImageFilter, SeedFarFromAnyPoolIsAClearError)
{
  auto pool = PoolFilterType::New();
  pool->SetInput(DrawnStack());
  pool->SetBoundingBox(WholeStack());
  PoolFilterType::SpatialPointType seed;
  seed[0] = 2.0 * pixel;
  seed[1] = 2.0 * pixel;
  seed[2] = 2.0 * slice;
  pool->SetSeedPoint(seed);
  pool->SetMaximumSeedDistance(5.0);
  try
  {
    pool->Update();
    FAIL() << "no error";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("within 5 mm of the seed"), std::string::npos) << e.GetDescription();
  }
}
