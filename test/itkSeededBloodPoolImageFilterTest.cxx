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

#include <algorithm>
#include <cmath>
#include <functional>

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

// An empty stack of the given frames (and slices) on the drawings' grid.
ImageType::Pointer
EmptyStack(long frames, long slices = nz)
{
  auto image = ImageType::New();
  image->SetRegions(ImageType::SizeType{
    { nx, ny, static_cast<itk::SizeValueType>(slices), static_cast<itk::SizeValueType>(frames) } });
  ImageType::SpacingType spacing;
  spacing[0] = spacing[1] = pixel;
  spacing[2] = slice;
  spacing[3] = 1.0;
  image->SetSpacing(spacing);
  image->Allocate();
  return image;
}

// Every voxel of an image set to value(x, y, z, t).
template <typename TValue>
void
Paint(ImageType * image, TValue value)
{
  const auto size = image->GetLargestPossibleRegion().GetSize();
  for (long t = 0; t < static_cast<long>(size[3]); ++t)
    for (long z = 0; z < static_cast<long>(size[2]); ++z)
      for (long y = 0; y < static_cast<long>(size[1]); ++y)
        for (long x = 0; x < static_cast<long>(size[0]); ++x)
        {
          image->SetPixel({ { x, y, z, t } }, value(x, y, z, t));
        }
}

ImageType::Pointer
DrawnStack()
{
  auto image = EmptyStack(nt);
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

// Slice z of every frame at factor times its grey values, as a receive coil's falloff leaves a slice far from it.
void
ScaleSlice(ImageType * image, long z, float factor)
{
  const auto size = image->GetLargestPossibleRegion().GetSize();
  for (long t = 0; t < static_cast<long>(size[3]); ++t)
    for (long y = 0; y < static_cast<long>(size[1]); ++y)
      for (long x = 0; x < static_cast<long>(size[0]); ++x)
      {
        image->SetPixel({ { x, y, z, t } }, factor * image->GetPixel({ { x, y, z, t } }));
      }
}

itk::PhysicalBox
WholeStack()
{
  return itk::PhysicalBox::FromCorners(0, 0, 0, (nx - 1) * pixel, (ny - 1) * pixel, (nz - 1) * slice);
}

// A seed at pixel (x, y) of the middle slice.
PoolFilterType::SpatialPointType
SeedAt(double x, double y)
{
  PoolFilterType::SpatialPointType seed;
  seed[0] = x * pixel;
  seed[1] = y * pixel;
  seed[2] = 2.0 * slice;
  return seed;
}

// The pool of a drawn stack, its seed in the cavity at frame 0, every slice ventricle, no majority over frames
// (the drawing moves one way over its four frames: not a cycle).
PoolFilterType::Pointer
PoolOfDrawnStack(const ImageType * image)
{
  auto pool = PoolFilterType::New();
  pool->SetInput(image);
  pool->SetBoundingBox(WholeStack());
  pool->SetSeedPoint(SeedAt(CentreX(0), 24.0));
  pool->SetMinimumRingShare(0.0);
  pool->SetTemporalMedianRadius(0);
  pool->Update();
  return pool;
}
} // namespace

TEST(SeededBloodPoolImageFilter, CavityWithMuscleAndTrabeculaeWithoutBridgeOrNeighbourInEveryFrame)
{
  const auto       image = DrawnStack();
  const auto       pool = PoolOfDrawnStack(image);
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

TEST(BloodPoolConditionedImageFilter, EveryFrameTakesTheReferenceFramesContrast)
{
  // Frame 2 drawn at 0.6 of the contrast (inflow, a box of more wall at end-systole): conditioned, it has frame
  // 0's levels, so that one threshold chosen in frame 0 sees its boundary as it sees frame 0's.
  auto image = DrawnStack();
  for (long z = 0; z < nz; ++z)
    for (long y = 0; y < ny; ++y)
      for (long x = 0; x < nx; ++x)
      {
        const ImageType::IndexType at{ { x, y, z, 2 } };
        image->SetPixel(at, 40.0f + 0.6f * (image->GetPixel(at) - 40.0f));
      }
  const auto   pool = PoolOfDrawnStack(image);
  const auto & levels = pool->GetLevels();
  ASSERT_NEAR(levels[2].bright - levels[2].dark, 0.6 * (levels[0].bright - levels[0].dark), 1.0);

  auto condition = itk::BloodPoolConditionedImageFilter<ImageType, MaskType>::New();
  condition->SetInput(image);
  condition->SetMaskImage(pool->GetOutput());
  condition->SetLevels(levels);
  condition->SetReferenceFrame(0);
  condition->Update();
  const ImageType * out = condition->GetOutput();
  const long        c = static_cast<long>(CentreX(2));
  EXPECT_NEAR(out->GetPixel({ { c, 24, 2, 2 } }), levels[0].bright, 1e-3);    // blood
  EXPECT_NEAR(out->GetPixel({ { c + 26, 24, 2, 2 } }), levels[0].dark, 1e-3); // the other chamber, wall
  EXPECT_NEAR(out->GetPixel({ { c, 24, -1, 2 } }), levels[0].dark, 1e-3);     // the closed end
  // Across the boundary the step is at least half the reference frame's gap, as in frame 0.
  const double step = out->GetPixel({ { c - 11, 24, 2, 2 } }) - out->GetPixel({ { c - 12, 24, 2, 2 } });
  EXPECT_GE(step, 0.5 * (levels[0].bright - levels[0].dark) - 1e-3);

  condition->SetReferenceFrame(nt);
  EXPECT_THROW(condition->Update(), itk::ExceptionObject);
}

TEST(SeededBloodPoolImageFilter, SeedFarFromAnyPoolIsAClearError)
{
  auto pool = PoolFilterType::New();
  pool->SetInput(DrawnStack());
  pool->SetBoundingBox(WholeStack());
  pool->SetSeedPoint(SeedAt(2.0, 2.0));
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

namespace {
// One frame of a drawn left ventricle, the same in every slice unless `apex` draws the last slice apart:
// blood (200) of radius 9 px, a papillary muscle (wall grey) of radius 5 px sitting on its edge, a grey wall
// (80) out to 15 px, dark lung (10) beyond it, as in cine SSFP. With `apex`, the last slice has no cavity but a bright
// blob (200) of radius 6 px beside where the cavity was, touching its neighbour slice's cavity only at a corner.
ImageType::Pointer
DrawnVentricle(bool apex)
{
  auto image = EmptyStack(1);
  for (long z = 0; z < nz; ++z)
    for (long y = 0; y < ny; ++y)
      for (long x = 0; x < nx; ++x)
      {
        const double r = std::hypot(x - 30.0, y - 24.0);
        float        v = 10.0f; // lung
        if (r <= 15.0)
          v = 80.0f; // grey compact wall
        if (r <= 9.0 && std::hypot(x - 39.0, y - 24.0) > 5.0)
          v = 200.0f; // blood, the muscle cut out of it
        if (apex && z == nz - 1)
        {
          v = r <= 15.0 ? 80.0f : 10.0f;
          if (std::hypot(x - 30.0, y - 37.0) <= 6.0)
            v = 200.0f;
        }
        image->SetPixel({ { x, y, z, 0 } }, v);
      }
  return image;
}

// A bright neighbour chamber (radius 7 px) beside the drawn ventricle, behind its wall, and a broad band (9 px,
// wider than any opening) that joins the two.
bool
InNeighbourChamber(long x, long y)
{
  return std::hypot(x - 54.0, y - 24.0) <= 7.0;
}
bool
InBandToTheNeighbour(long x, long y)
{
  return x >= 30 && x <= 54 && std::abs(y - 24) <= 4;
}
} // namespace

TEST(SeededBloodPoolImageFilter, GreyWallStaysOutsideMuscleOnTheEdgeComesInNeighbourBesideTheApexIsDropped)
{
  auto pool = PoolFilterType::New();
  pool->SetInput(DrawnVentricle(true));
  // The box a user draws: the ventricle and 7 px (10 mm) around it.
  pool->SetBoundingBox(
    itk::PhysicalBox::FromCorners(8 * pixel, 2 * pixel, 0, 52 * pixel, 46 * pixel, (nz - 1) * slice));
  pool->SetMinimumRingShare(0.01); // the blob is ringed by wall: only its overlap may drop it
  pool->Update();
  const MaskType * mask = pool->GetOutput();
  for (long z = 0; z < nz - 1; ++z)
  {
    EXPECT_EQ(mask->GetPixel({ { 30, 24, z, 0 } }), 1) << "cavity centre, slice " << z;
    // The wall is grey, well above the lung: a level from the box's dark cluster (lung and wall) would let
    // the pool grow into it.
    EXPECT_EQ(mask->GetPixel({ { 30, 24 + 11, z, 0 } }), 0) << "grey wall, slice " << z;
    EXPECT_EQ(mask->GetPixel({ { 30 - 11, 24, z, 0 } }), 0) << "grey wall, slice " << z;
    // The muscle fills a notch wider than the closing's disc: the slice's convex hull takes it in.
    EXPECT_EQ(mask->GetPixel({ { 37, 24, z, 0 } }), 1) << "papillary muscle on the edge, slice " << z;
  }
  for (long y = 0; y < ny; ++y)
    for (long x = 0; x < nx; ++x)
    {
      ASSERT_EQ(mask->GetPixel({ { x, y, nz - 1, 0 } }), 0) << "the blob beside the apex is not ventricle";
    }

  // The notch flattens the slice's pool: without the hull, the ellipse through its corners fills it too.
  pool->SetConvexSlices(false);
  pool->Update();
  EXPECT_EQ(pool->GetOutput()->GetPixel({ { 37, 24, 1, 0 } }), 1) << "the ellipse alone fills the notch";
  pool->SetEllipticSlices(false);
  pool->Update();
  EXPECT_EQ(pool->GetOutput()->GetPixel({ { 37, 24, 1, 0 } }), 0) << "without hull and ellipse the notch stays open";
}

TEST(SeededBloodPoolImageFilter, NeighbourJoinedInAnotherSliceStaysOutOfEverySliceWhereItIsApart)
{
  // The drawn ventricle and a bright neighbour chamber (radius 7 px) beside it, apart from it behind the wall in
  // every slice but the first, where a broad band (9 px, wider than any opening) joins the two: one 3-D component,
  // as the liver and the right ventricle join the left ventricle in Sunnybrook SC-HF-I-1. In the slices where
  // they are apart the pool must hold the ventricle alone.
  auto image = DrawnVentricle(false);
  for (long z = 0; z < nz; ++z)
    for (long y = 0; y < ny; ++y)
      for (long x = 0; x < nx; ++x)
      {
        if (InNeighbourChamber(x, y) || (z == 0 && InBandToTheNeighbour(x, y)))
        {
          image->SetPixel({ { x, y, z, 0 } }, 200.0f);
        }
      }
  auto pool = PoolFilterType::New();
  pool->SetInput(image);
  pool->SetBoundingBox(itk::PhysicalBox::FromCorners(0, 0, 0, (nx - 1) * pixel, (ny - 1) * pixel, (nz - 1) * slice));
  pool->SetSeedPoint(SeedAt(30.0, 24.0));
  pool->SetMinimumRingShare(0.0); // keep every slice: the test is about the pieces in them
  pool->Update();
  const MaskType * mask = pool->GetOutput();
  for (long z = 1; z < nz; ++z)
  {
    EXPECT_EQ(mask->GetPixel({ { 30, 24, z, 0 } }), 1) << "cavity centre, slice " << z;
    EXPECT_EQ(mask->GetPixel({ { 54, 24, z, 0 } }), 0) << "the neighbour's centre, slice " << z;
    EXPECT_EQ(mask->GetPixel({ { 47, 24, z, 0 } }), 0) << "the wall between them, slice " << z;
  }
}

TEST(SeededBloodPoolImageFilter, AnAtriumWiderThanTheVentricleDoesNotTakeTheSeedsChamberAway)
{
  // The drawn ventricle in slices 0-3; in the last slice an atrium wider than it (blood of radius 14 px over the
  // cavity) with a thin wall (1 px, dark) and bright structures all round it beyond (150: fat, the aorta, the other
  // atrium, above the split but darker than blood). The atrium's slice holds the largest pool, and its ring is mostly
  // bright: not ventricle. A walk from the largest slice would stop there at once and drop every slice, the ventricle
  // that holds the seed too.
  auto image = DrawnVentricle(false);
  for (long y = 0; y < ny; ++y)
    for (long x = 0; x < nx; ++x)
    {
      const double r = std::hypot(x - 30.0, y - 24.0);
      image->SetPixel({ { x, y, nz - 1, 0 } }, r <= 14.0 ? 200.0f : (r <= 15.0 ? 10.0f : 150.0f));
    }
  auto pool = PoolFilterType::New();
  pool->SetInput(image);
  pool->SetBoundingBox(WholeStack());
  pool->SetSeedPoint(SeedAt(30.0, 24.0));
  pool->SetRingWidth(6.0); // 4 px: the atrium's wall is a quarter of its ring, the ventricle's all of it
  pool->Update();
  const MaskType * mask = pool->GetOutput();
  for (long z = 0; z < nz - 1; ++z)
  {
    EXPECT_EQ(mask->GetPixel({ { 30, 24, z, 0 } }), 1) << "cavity centre, slice " << z;
  }
  EXPECT_EQ(mask->GetPixel({ { 30, 24, nz - 1, 0 } }), 0) << "the atrium's slice is not ventricle";
  EXPECT_EQ(mask->GetPixel({ { 30 + 12, 24, nz - 1, 0 } }), 0) << "the atrium's slice is not ventricle";
}

namespace {
// The drawn ventricle, still, over `frames` frames; in frames first to last the broad band joins the first slice's
// cavity to the neighbour chamber.
ImageType::Pointer
VentricleJoinedToItsNeighbour(long frames, long first, long last)
{
  auto       image = EmptyStack(frames);
  const auto one = DrawnVentricle(false);
  for (long t = 0; t < frames; ++t)
    for (long z = 0; z < nz; ++z)
      for (long y = 0; y < ny; ++y)
        for (long x = 0; x < nx; ++x)
        {
          const bool joined =
            t >= first && t <= last && z == 0 && (InNeighbourChamber(x, y) || InBandToTheNeighbour(x, y));
          image->SetPixel({ { x, y, z, t } }, joined ? 200.0f : one->GetPixel({ { x, y, z, 0 } }));
        }
  return image;
}

// The pool of such a stack, every slice kept and no slice's pool bounded by its neighbour's (these tests are about
// the frames), with the majority over 2 radius + 1 frames, the cut of runs of up to transientFrames (or
// cycleShare of the frames, where longer) and, with fillTransientLoss, an end slice lost for as many filled.
PoolFilterType::Pointer
PoolOverTheFrames(const ImageType * image,
                  unsigned int      radius,
                  unsigned int      transientFrames,
                  bool              fillTransientLoss = true,
                  double            cycleShare = 0.25)
{
  auto filter = PoolFilterType::New();
  filter->SetInput(image);
  filter->SetBoundingBox(WholeStack());
  filter->SetSeedPoint(SeedAt(30.0, 24.0));
  filter->SetMinimumRingShare(0.0);
  filter->SetBoundSliceWidening(false);
  filter->SetTemporalMedianRadius(radius);
  filter->SetMaximumTransientFrames(transientFrames);
  filter->SetTransientGrowthCycleShare(cycleShare);
  filter->SetFillTransientLoss(fillTransientLoss);
  filter->Update();
  return filter;
}
} // namespace

TEST(SeededBloodPoolImageFilter, NeighbourTakenInForOneFrameStaysOutOfThatFrame)
{
  // The drawn ventricle, still, over six frames. In frame 3 a broad band (9 px) joins the first slice's cavity to a
  // bright neighbour chamber beside it, as the atrium or the outflow tract joins a basal slice's pool for a frame.
  // Each frame alone keeps the neighbour in frame 3; the majority over three frames does not.
  constexpr long frames = 6;
  const auto     image = VentricleJoinedToItsNeighbour(frames, 3, 3);
  // The majority alone: no cut of a pool that grows for a few frames.
  const auto pool = [&](unsigned int radius) { return PoolOverTheFrames(image, radius, 0); };
  const auto alone = pool(0);
  EXPECT_EQ(alone->GetOutput()->GetPixel({ { 54, 24, 0, 3 } }), 1) << "each frame alone: the neighbour is in frame 3";
  EXPECT_GT(alone->GetPoolVoxels()[3], alone->GetPoolVoxels()[0]);
  const auto   over = pool(1);
  const auto * mask = over->GetOutput();
  for (long t = 0; t < frames; ++t)
  {
    EXPECT_EQ(mask->GetPixel({ { 54, 24, 0, t } }), 0) << "the neighbour's centre, frame " << t;
    EXPECT_EQ(mask->GetPixel({ { 30, 24, 0, t } }), 1) << "the cavity's centre in slice 0, frame " << t;
    // The counts follow the mask: every frame holds the ventricle alone, as frame 0 does.
    EXPECT_EQ(over->GetPoolVoxels()[t], alone->GetPoolVoxels()[0]) << "frame " << t;
  }
}

TEST(SeededBloodPoolImageFilter, NeighbourTakenInForTwoFramesIsCutToTheFramesEitherSide)
{
  // The drawn ventricle, still, over eight frames. In frames 3 and 4 the broad band joins the first slice's cavity
  // to the neighbour chamber, as the right ventricle joined SC-HF-I-2's slice 5 across the septum for three
  // frames. The majority over three frames keeps a two-frame event; the slice's pool grows by more than a half
  // there and falls back, and is cut to the pools of frames 2 and 5.
  constexpr long frames = 8;
  const auto     image = VentricleJoinedToItsNeighbour(frames, 3, 4);
  const auto     pool = [&](unsigned int transientFrames) { return PoolOverTheFrames(image, 1, transientFrames); };
  const auto     majority = pool(0);
  EXPECT_EQ(majority->GetOutput()->GetPixel({ { 54, 24, 0, 3 } }), 1) << "the majority alone keeps frame 3's neighbour";
  EXPECT_EQ(majority->GetOutput()->GetPixel({ { 54, 24, 0, 4 } }), 1) << "the majority alone keeps frame 4's neighbour";
  EXPECT_TRUE(majority->GetTransientGrowth().empty());
  EXPECT_GT(static_cast<double>(majority->GetPoolVoxels()[3]), 1.15 * static_cast<double>(majority->GetPoolVoxels()[0]))
    << "the neighbour and the band in the pool: " << majority->GetPoolVoxels()[3] << " voxels against "
    << majority->GetPoolVoxels()[0];

  const auto   cut = pool(3);
  const auto * mask = cut->GetOutput();
  for (long t = 0; t < frames; ++t)
  {
    EXPECT_EQ(mask->GetPixel({ { 54, 24, 0, t } }), 0) << "the neighbour's centre, frame " << t;
    EXPECT_EQ(mask->GetPixel({ { 30, 24, 0, t } }), 1) << "the cavity's centre in slice 0, frame " << t;
    EXPECT_EQ(mask->GetPixel({ { 46, 24, 0, t } }), 0) << "the band's middle, frame " << t;
    // What the cut leaves of the band and of the slice's hull round it lies within TransientMargin (a pixel) of the
    // cavity's pools either side: 44 voxels, under 4% of the pool (the neighbour and band added over 15%).
    EXPECT_LT(static_cast<double>(cut->GetPoolVoxels()[t]), 1.05 * static_cast<double>(majority->GetPoolVoxels()[0]))
      << "frame " << t;
  }
  ASSERT_EQ(cut->GetTransientGrowth().size(), 1u);
  const auto & run = cut->GetTransientGrowth().front();
  EXPECT_EQ(run.slice, 0);
  EXPECT_EQ(run.firstFrame, 3u);
  EXPECT_EQ(run.frames, 2u);
  EXPECT_GT(run.growth, 1.5);
  EXPECT_GT(run.droppedVoxels, 0u);
}

TEST(SeededBloodPoolImageFilter, NeighbourTakenInForAQuarterOfTheCycleIsCutAndForLongerIsKept)
{
  // Twenty frames, as a Sunnybrook cine; the band joins the neighbour chamber for five of them (8-12), as the right
  // ventricle joined SC-HF-I-2's slice 5 across the septum in its frames 14-18. Five frames are a quarter of the
  // cycle: cut, though longer than MaximumTransientFrames (3). Six frames are more: kept, and kept too where the
  // share is 0.
  constexpr long frames = 20;
  const auto     five = VentricleJoinedToItsNeighbour(frames, 8, 12);
  const auto     cut = PoolOverTheFrames(five, 1, 3);
  ASSERT_EQ(cut->GetTransientGrowth().size(), 1u);
  EXPECT_EQ(cut->GetTransientGrowth().front().firstFrame, 8u);
  EXPECT_EQ(cut->GetTransientGrowth().front().frames, 5u);
  for (long t = 8; t <= 12; ++t)
  {
    EXPECT_EQ(cut->GetOutput()->GetPixel({ { 54, 24, 0, t } }), 0) << "the neighbour's centre, frame " << t;
    EXPECT_EQ(cut->GetOutput()->GetPixel({ { 30, 24, 0, t } }), 1) << "the cavity's centre, frame " << t;
  }
  const auto threeOnly = PoolOverTheFrames(five, 1, 3, true, 0.0);
  EXPECT_TRUE(threeOnly->GetTransientGrowth().empty());
  EXPECT_EQ(threeOnly->GetOutput()->GetPixel({ { 54, 24, 0, 10 } }), 1) << "runs of at most 3 frames: kept";

  const auto six = PoolOverTheFrames(VentricleJoinedToItsNeighbour(frames, 8, 13), 1, 3);
  EXPECT_TRUE(six->GetTransientGrowth().empty());
  EXPECT_EQ(six->GetOutput()->GetPixel({ { 54, 24, 0, 10 } }), 1) << "six frames, over a quarter of the cycle: kept";
}

TEST(SeededBloodPoolImageFilter, AChamberJoinedToAnEndSliceThroughAWideNeckIsCutAtTheWideningFromTheSliceBelow)
{
  // The drawn ventricle, still, over four frames, its first slice joined in every frame to the neighbour chamber by
  // the broad band (9 px, wider than the opening cuts), as the outflow tract joins SC-HF-I-1's basal slice in
  // systole. No rule over the frames sees it. Kept within MaximumSliceWidening (10 mm: a disc of 7 px) of slice 1's
  // pool, the first slice keeps the band's root by the cavity and loses its far end and the chamber.
  constexpr long frames = 4;
  const auto     image = VentricleJoinedToItsNeighbour(frames, 0, frames - 1);
  const auto     pool = [&](bool bound, double widening) {
    auto filter = PoolFilterType::New();
    filter->SetInput(image);
    filter->SetBoundingBox(WholeStack());
    filter->SetSeedPoint(SeedAt(30.0, 24.0));
    filter->SetMinimumRingShare(0.0); // every slice kept: only the widening may cut
    filter->SetBoundSliceWidening(bound);
    filter->SetMaximumSliceWidening(widening);
    filter->Update();
    return filter;
  };
  const auto unbounded = pool(false, 10.0);
  const auto lifted = pool(true, 1000.0); // a widening past the slices' extent: nothing cut
  const auto bounded = pool(true, 10.0);
  for (long t = 0; t < frames; ++t)
  {
    EXPECT_EQ(unbounded->GetOutput()->GetPixel({ { 54, 24, 0, t } }), 1) << "unbounded: the chamber, frame " << t;
    EXPECT_EQ(lifted->GetOutput()->GetPixel({ { 54, 24, 0, t } }), 1) << "bound lifted: the chamber, frame " << t;
    const auto * mask = bounded->GetOutput();
    EXPECT_EQ(mask->GetPixel({ { 54, 24, 0, t } }), 0) << "the chamber's centre, frame " << t;
    EXPECT_EQ(mask->GetPixel({ { 48, 24, 0, t } }), 0) << "the band 9 px beyond the cavity, frame " << t;
    EXPECT_EQ(mask->GetPixel({ { 43, 24, 0, t } }), 1) << "the band's root, 4 px beyond the cavity, frame " << t;
    EXPECT_EQ(mask->GetPixel({ { 30, 24, 0, t } }), 1) << "the cavity's centre in the first slice, frame " << t;
    for (long z = 1; z < nz; ++z)
    {
      EXPECT_EQ(mask->GetPixel({ { 30, 24, z, t } }), 1) << "the cavity's centre, slice " << z << ", frame " << t;
    }
  }
  EXPECT_TRUE(unbounded->GetWideningCut().empty());
  EXPECT_TRUE(lifted->GetWideningCut().empty());
  ASSERT_EQ(bounded->GetWideningCut().size(), 1u) << "only the first slice is cut";
  const auto & cut = bounded->GetWideningCut().front();
  EXPECT_EQ(cut.slice, 0);
  EXPECT_EQ(cut.frames, static_cast<unsigned int>(frames));
  // The frames are the same, so the rules over the frames change nothing: what is listed is what the pool lost.
  EXPECT_GT(cut.cutVoxels, 0u);
  EXPECT_EQ(cut.cutVoxels, frames * (unbounded->GetPoolVoxels()[0] - bounded->GetPoolVoxels()[0]));
}

TEST(BloodPoolLevels, AFewHotSpotsDoNotBecomeTheBrightCluster)
{
  // 60% wall at 40, 39% blood at 200 and 1% inflow at 3000: uncapped, 2-means splits the inflow from the rest.
  std::vector<float> values(6000, 40.0f);
  values.insert(values.end(), 3900, 200.0f);
  values.insert(values.end(), 100, 3000.0f);
  const auto levels = itk::BloodPoolLevels::FromValues(values);
  EXPECT_NEAR(levels.dark, 40.0, 1e-6);
  EXPECT_NEAR(levels.bright, 200.0, 1e-6);
  EXPECT_NEAR(levels.brightMedian, 200.0, 1e-6);
  EXPECT_GE(levels.split, 40.0);
  EXPECT_LT(levels.split, 200.0);
  // The bright cluster's median is where most of the blood is, not pulled up by a brighter tail as the mean is.
  std::vector<float> skewed(6000, 40.0f);
  skewed.insert(skewed.end(), 3000, 200.0f);
  skewed.insert(skewed.end(), 900, 260.0f);
  const auto tail = itk::BloodPoolLevels::FromValues(skewed);
  EXPECT_NEAR(tail.brightMedian, 200.0, 1e-6);
  EXPECT_GT(tail.bright, 210.0);
  EXPECT_THROW(itk::BloodPoolLevels::FromValues(std::vector<float>(5, 1.0f)), itk::ExceptionObject);
  EXPECT_THROW(itk::BloodPoolLevels::FromValues(std::vector<float>(100, 1.0f)), itk::ExceptionObject);
}

TEST(SeededBloodPoolImageFilter, ASliceWhoseBloodTheCoilDarkensBelowTheSplitIsMeasuredSo)
{
  // The last slice at 0.4 of its grey values, as a receive coil's falloff leaves the slices far from it: its blood
  // (80) lies below the split of the whole box, the other slices' (200) above it.
  const auto image = DrawnStack();
  ScaleSlice(image, nz - 1, 0.4f);
  const auto pool = PoolOfDrawnStack(image);
  ASSERT_EQ(pool->GetSliceBloodLevels().size(), static_cast<std::size_t>(nt));
  for (long t = 0; t < nt; ++t)
  {
    const auto & slices = pool->GetSliceBloodLevels()[t];
    ASSERT_EQ(slices.size(), static_cast<std::size_t>(nz)) << "frame " << t;
    itk::SizeValueType inPool = 0;
    for (long z = 0; z < nz; ++z)
    {
      EXPECT_EQ(slices[z].slice, z);
      EXPECT_LT(slices[z].judgedVoxels, static_cast<itk::SizeValueType>(nx * ny)) << "the voxels near the pool only";
      inPool += slices[z].poolVoxels;
      if (z == nz - 1)
      {
        EXPECT_LT(slices[z].share, 0.0) << "the darkened slice, frame " << t;
      }
      else
      {
        EXPECT_NEAR(slices[z].share, 1.0, 1e-6) << "slice " << z << ", frame " << t;
        EXPECT_GT(slices[z].poolVoxels, 200u) << "slice " << z << ", frame " << t;
      }
    }
    EXPECT_EQ(inPool, pool->GetPoolVoxels()[t]) << "the slices' pool voxels are the frame's, frame " << t;
  }
}

namespace {
// Twelve slices of a left ventricle (blood 220 inside 8 px, wall 90 to 11 px) with a right ventricle (200) against
// its wall, in dark surroundings (20); the slice `brightened` at `gain` times its grey values, as a receive coil
// beside the apex brightens the apical slices.
ImageType::Pointer
VentricleBesideANeighbour(long brightened, float gain)
{
  constexpr long slices = 12;
  auto           image = EmptyStack(nt, slices);
  for (long t = 0; t < nt; ++t)
    for (long z = 0; z < slices; ++z)
      for (long y = 0; y < ny; ++y)
        for (long x = 0; x < nx; ++x)
        {
          const double r = std::hypot(x - 20.0, y - 24.0);
          float        v = 20.0f;
          if (std::hypot(x - 40.0, y - 24.0) <= 8.0)
            v = 200.0f;
          if (r <= 11.0)
            v = 90.0f;
          if (r <= 8.0)
            v = 220.0f;
          image->SetPixel({ { x, y, z, t } }, z == brightened ? gain * v : v);
        }
  return image;
}
} // namespace

TEST(SeededBloodPoolImageFilter, ASliceACoilBrightensSoThatItsWallRisesAboveTheSplitIsSplitHigher)
{
  // At 1.8 times its grey values the third slice's wall (162) lies above the box's split (about 120), and the pool
  // takes in the wall and, across it, the right ventricle; split at its blood's level it is the cavity again.
  constexpr long brightened = 2;
  auto           run = [](const ImageType * image, bool splitHigher) {
    auto pool = PoolFilterType::New();
    pool->SetInput(image);
    // Around both ventricles: the cavity fills 18% of each slice of it, enough for its blood to be judged.
    pool->SetBoundingBox(itk::PhysicalBox::FromCorners(8 * pixel, 12 * pixel, 0, 50 * pixel, 36 * pixel, 11 * slice));
    PoolFilterType::SpatialPointType seed;
    seed[0] = 20.0 * pixel;
    seed[1] = 24.0 * pixel;
    seed[2] = 6.0 * slice;
    pool->SetSeedPoint(seed);
    pool->SetSplitBrightenedSlicesHigher(splitHigher);
    pool->Update();
    return pool;
  };
  auto voxelsIn = [](const PoolFilterType * pool, long z) {
    itk::SizeValueType voxels = 0;
    for (const auto & frame : pool->GetSliceBloodLevels())
    {
      for (const auto & level : frame)
      {
        voxels += level.slice == z ? level.poolVoxels : 0;
      }
    }
    return static_cast<double>(voxels);
  };
  const auto steady = run(VentricleBesideANeighbour(-1, 1.0f), true);
  EXPECT_TRUE(steady->GetBrightenedSlices().empty()) << "every slice's blood is the frame's";
  EXPECT_FALSE(steady->GetBrightenedSlicesSplitHigher());
  const double cavity = voxelsIn(steady, brightened);
  EXPECT_NEAR(voxelsIn(steady, 6), cavity, 1.0) << "one cavity through the stack";

  const auto image = VentricleBesideANeighbour(brightened, 1.8f);
  const auto oneSplit = run(image, false);
  EXPECT_GT(voxelsIn(oneSplit, brightened), 1.5 * cavity) << "the wall and the neighbour taken in";
  const auto splitHigher = run(image, true);
  ASSERT_EQ(splitHigher->GetBrightenedSlices().size(), 1u);
  const auto & found = splitHigher->GetBrightenedSlices().front();
  EXPECT_EQ(found.slice, brightened);
  EXPECT_EQ(found.judgedFrames, static_cast<unsigned int>(nt));
  EXPECT_NEAR(found.splitFactor, 1.8, 0.05) << "the blood's gain";
  EXPECT_TRUE(splitHigher->GetBrightenedSlicesSplitHigher());
  EXPECT_EQ(oneSplit->GetBrightenedSlices().size(), 1u) << "found, not acted on";
  EXPECT_FALSE(oneSplit->GetBrightenedSlicesSplitHigher());
  EXPECT_NEAR(voxelsIn(splitHigher, brightened), cavity, 0.05 * cavity);
  for (long z = 0; z < 12; ++z)
  {
    EXPECT_NEAR(voxelsIn(splitHigher, z), voxelsIn(steady, z), 0.05 * cavity) << "slice " << z;
  }
}

TEST(SeededBloodPoolImageFilter, ASliceSplitLowerTakesItsMajorityOverFiveFrames)
{
  // Twelve frames of a still cavity (blood 200, the grey layer 100 to 11 px, wall 40); the last slice at 0.55 of its
  // grey values (its blood 110, barely above the box's split of 100: a darkened slice, split lower), and in frames 3
  // and 4 a bright neighbour against its cavity. Split lower, that slice lies nearer its wall's grey values and its
  // pool flickers more: its majority over five frames leaves the neighbour out of both frames, where three would keep
  // it.
  constexpr long frames = 12;
  auto           image = EmptyStack(frames);
  Paint(image, [](long x, long y, long z, long t) {
    const double r = std::hypot(x - 20.0, y - 24.0);
    float        v = r <= 9.0 ? 200.0f : r <= 11.0 ? 100.0f : 40.0f;
    if (z == nz - 1 && (t == 3 || t == 4) && std::hypot(x - 31.0, y - 24.0) <= 5.0)
    {
      v = 200.0f;
    }
    return z == nz - 1 ? 0.7f * v : v;
  });
  auto pool = PoolFilterType::New();
  pool->SetInput(image);
  // Around the cavity and the neighbour: the cavity fills over 15% of each slice of the box, enough to be judged.
  pool->SetBoundingBox(
    itk::PhysicalBox::FromCorners(6 * pixel, 10 * pixel, 0, 40 * pixel, 38 * pixel, (nz - 1) * slice));
  PoolFilterType::SpatialPointType seed;
  seed[0] = 20.0 * pixel;
  seed[1] = 24.0 * pixel;
  seed[2] = 2.0 * slice;
  pool->SetSeedPoint(seed);
  pool->SetSplitAloneBloodShare(0.5);
  pool->Update();
  ASSERT_EQ(pool->GetDarkenedSlices().size(), 1u);
  EXPECT_EQ(pool->GetDarkenedSlices().front().slice, nz - 1);
  EXPECT_LT(pool->GetDarkenedSlices().front().splitFactor, 1.0);
  EXPECT_TRUE(pool->GetDarkenedSlicesSplitAlone());
  auto voxelsOfTheLastSlice = [&](long t) {
    for (const auto & level : pool->GetSliceBloodLevels()[t])
    {
      if (level.slice == nz - 1)
      {
        return static_cast<double>(level.poolVoxels);
      }
    }
    return 0.0;
  };
  const double still = voxelsOfTheLastSlice(8);
  EXPECT_GT(still, 200.0) << "the darkened slice holds its cavity";
  for (long t = 0; t < frames; ++t)
  {
    EXPECT_NEAR(voxelsOfTheLastSlice(t), still, 0.02 * still) << "frame " << t;
  }
}

namespace {
// The pool filter on a still cavity at (30, 24): every slice ventricle, no majority over frames; not yet updated.
PoolFilterType::Pointer
StillCavityPool(const ImageType * image)
{
  auto pool = PoolFilterType::New();
  pool->SetInput(image);
  pool->SetBoundingBox(WholeStack());
  pool->SetSeedPoint(SeedAt(30.0, 24.0));
  pool->SetMinimumRingShare(0.0);
  pool->SetTemporalMedianRadius(0);
  return pool;
}

// A still cavity (blood 220 inside 10 px, a grey trabecular layer 110 to 12 px, wall 40 to 15 px, 20 beyond), every
// grey value times 1 + slope (x - 30): a receive coil on the right brightens that side of every slice.
ImageType::Pointer
ShadedVentricle(double slope)
{
  auto image = EmptyStack(nt);
  Paint(image, [slope](long x, long y, long, long) {
    const double r = std::hypot(x - 30.0, y - 24.0);
    const float  v = r <= 10.0 ? 220.0f : r <= 12.0 ? 110.0f : r <= 15.0 ? 40.0f : 20.0f;
    return static_cast<float>(1.0 + slope * (x - 30.0)) * v;
  });
  return image;
}
} // namespace

TEST(SeededBloodPoolImageFilter, TheCavitysEdgeFollowsTheShadingACoilCastsAcrossTheSlice)
{
  // Shaded from 0.64 to 1.36 across the cavity, the grey layer on the dark side falls below the slice's edge level
  // and the pool loses it there: its centre moves towards the coil. Followed, the pool is the unshaded one. The
  // layer lies 0.39 of the way from the wall to the blood: a quarter is the edge here, so that the shading takes it
  // below the level where it is darkest.
  // local: the edge level per sector (LocalEdgeLevels), which would follow the shading too (the next test).
  auto run = [](const ImageType * image, bool follow, bool local) {
    auto pool = StillCavityPool(image);
    pool->SetWallFraction(0.25);
    pool->SetFollowInPlaneShading(follow);
    pool->SetLocalEdgeLevels(local);
    pool->Update();
    return pool;
  };
  auto       centreX = [](const PoolFilterType * pool) { return pool->GetPoolCentroids()[0][0] / pixel; };
  const auto flat = run(ShadedVentricle(0.0), true, true);
  EXPECT_TRUE(flat->GetInPlaneShading().empty()) << "uniform blood: no plane to fit";
  const double voxels = static_cast<double>(flat->GetPoolVoxels()[0]);
  EXPECT_NEAR(voxels, nz * 3.14159 * 12.0 * 12.0, 0.06 * voxels) << "the cavity with its grey layer";
  EXPECT_NEAR(centreX(flat), 30.0, 0.05);

  const auto image = ShadedVentricle(0.03);
  const auto oneLevel = run(image, false, false);
  EXPECT_TRUE(oneLevel->GetInPlaneShading().empty());
  EXPECT_GT(centreX(oneLevel), 30.5) << "the grey layer lost on the dark side";
  EXPECT_LT(static_cast<double>(oneLevel->GetPoolVoxels()[0]), 0.97 * voxels);

  const auto followed = run(image, true, true);
  ASSERT_EQ(followed->GetInPlaneShading().size(), static_cast<std::size_t>(nz)) << "a plane in every slice";
  for (const auto & shading : followed->GetInPlaneShading())
  {
    EXPECT_GT(shading.explainedShare, 0.95) << "slice " << shading.slice << ": the blood varies by the coil alone";
    // Over the blood deeper than TrabecularDepth: about 1 -/+ 0.03 x 8 px.
    EXPECT_LT(shading.minimumGain, 0.85) << "slice " << shading.slice;
    EXPECT_GT(shading.maximumGain, 1.15) << "slice " << shading.slice;
  }
  EXPECT_NEAR(centreX(followed), 30.0, 0.2);
  for (long t = 0; t < nt; ++t)
  {
    EXPECT_NEAR(static_cast<double>(followed->GetPoolVoxels()[t]), voxels, 0.03 * voxels) << "frame " << t;
  }
}

TEST(SeededBloodPoolImageFilter, TheCavitysEdgeFollowsAShadingNoPlaneFitsSectorBySector)
{
  // Two coils, left and right: every grey value times 1 + 0.45 cos(2 theta) about the cavity's centre, bright at
  // either side, 0.55 above and below. No plane fits that, and one level per slice loses the grey layer above and
  // below the cavity; a level per sector keeps it. (The shading plane is off: the test is about the edge level.)
  auto image = EmptyStack(nt);
  Paint(image.GetPointer(), [](long x, long y, long, long) {
    const double r = std::hypot(x - 30.0, y - 24.0);
    const float  v = r <= 10.0 ? 220.0f : r <= 12.0 ? 110.0f : r <= 15.0 ? 40.0f : 20.0f;
    const double theta = std::atan2(y - 24.0, x - 30.0);
    return static_cast<float>(1.0 + 0.45 * std::cos(2.0 * theta)) * v;
  });
  auto run = [&image](bool local) {
    auto pool = StillCavityPool(image);
    pool->SetWallFraction(0.25);    // the layer 0.39 of the way from the wall to the blood, 0.55 of it above and below
    pool->SetEllipticSlices(false); // the ellipse through the hull's corners would give back what one level loses
    pool->SetFollowInPlaneShading(false);
    pool->SetLocalEdgeLevels(local);
    pool->Update();
    return pool;
  };
  const auto   flat = run(true);
  const auto   oneLevel = run(false);
  const double voxels = nz * 3.14159 * 12.0 * 12.0;
  EXPECT_NEAR(static_cast<double>(flat->GetPoolVoxels()[0]), voxels, 0.06 * voxels) << "the cavity with its grey layer";
  EXPECT_LT(static_cast<double>(oneLevel->GetPoolVoxels()[0]), 0.97 * static_cast<double>(flat->GetPoolVoxels()[0]))
    << "one level per slice: the grey layer lost above and below";
  const auto reach = [](const PoolFilterType * pool, long step) {
    long y = 24;
    while (y + step >= 0 && y + step < ny && pool->GetOutput()->GetPixel({ { 30, y + step, 2, 0 } }))
    {
      y += step;
    }
    return std::abs(y - 24);
  };
  for (const long step : { -1L, 1L })
  {
    EXPECT_GE(reach(flat, step), 11) << "sectors: the grey layer in, direction " << step;
    EXPECT_LE(reach(oneLevel, step), 10) << "one level: the blood alone, direction " << step;
  }
}

namespace {
// The still cavity of ShadedVentricle under a steeper coil: every grey value times max(floor, 1 + slope (x - 30)).
// Slope 0.08, floor 0.3: on the far side (x <= 25) the blood lies below the box's split (138). With a lobe, the
// basal slice (4) holds a chamber beside the cavity on that side, joined to it across x 1-24, y 19-29.
ImageType::Pointer
DeeplyShadedVentricle(double slope, double floor, bool lobe)
{
  auto image = EmptyStack(nt);
  Paint(image, [slope, floor, lobe](long x, long y, long z, long) {
    const double r = std::hypot(x - 30.0, y - 24.0);
    float        v = r <= 10.0 ? 220.0f : r <= 12.0 ? 110.0f : r <= 15.0 ? 40.0f : 20.0f;
    if (lobe && z == nz - 1 && x >= 1 && x <= 24 && y >= 19 && y <= 29)
    {
      v = 220.0f;
    }
    return static_cast<float>(std::max(floor, 1.0 + slope * (x - 30.0))) * v;
  });
  return image;
}

// The pool's voxels over (x, y) in a slice of frame 0 where inside(x, y) holds.
unsigned int
PoolVoxelsWhere(const MaskType * mask, long z, const std::function<bool(long, long)> & inside)
{
  unsigned int count = 0;
  for (long y = 0; y < ny; ++y)
    for (long x = 0; x < nx; ++x)
    {
      count += inside(x, y) && mask->GetPixel({ { x, y, z, 0 } }) ? 1 : 0;
    }
  return count;
}
} // namespace

TEST(SeededBloodPoolImageFilter, BloodTheShadingDarkensBelowTheSplitIsTakenInButNotAChamberBesideTheBase)
{
  auto run = [](const ImageType * image, bool extend, double widening) {
    auto pool = StillCavityPool(image);
    pool->SetExtendIntoShadedBlood(extend);
    pool->SetMaximumSliceWidening(widening);
    pool->SetMaximumSliceGrowth(0.0); // the widening alone keeps the chamber beside the base out
    pool->Update();
    return pool;
  };
  const auto   inCavity = [](long x, long y) { return std::hypot(x - 30.0, y - 24.0) <= 10.0; };
  const auto   farSide = [&](long x, long y) { return inCavity(x, y) && x <= 23; };
  const auto   inLobe = [&](long x, long y) { return x >= 1 && x <= 24 && y >= 19 && y <= 29 && !inCavity(x, y); };
  unsigned int farVoxels = 0, lobeVoxels = 0;
  for (long y = 0; y < ny; ++y)
    for (long x = 0; x < nx; ++x)
    {
      farVoxels += farSide(x, y);
      lobeVoxels += inLobe(x, y);
    }

  // One split for the slice (the extension off) loses the cavity's far side in every slice.
  const auto shaded = DeeplyShadedVentricle(0.08, 0.3, false);
  const auto without = run(shaded, false, 10.0);
  EXPECT_TRUE(without->GetShadedExtension().empty());
  const auto with = run(shaded, true, 10.0);
  ASSERT_EQ(with->GetInPlaneShading().size(), static_cast<std::size_t>(nz));
  EXPECT_EQ(with->GetShadedExtension().size(), static_cast<std::size_t>(nz)) << "every slice grew";
  for (long z = 0; z < nz; ++z)
  {
    const auto lost = PoolVoxelsWhere(without->GetOutput(), z, farSide);
    const auto held = PoolVoxelsWhere(with->GetOutput(), z, farSide);
    std::cout << "slice " << z << ": far side " << lost << " of " << farVoxels << " voxels with one split, " << held
              << " grown into the shaded blood" << std::endl;
    EXPECT_LT(lost, farVoxels / 2) << "slice " << z;
    EXPECT_GE(held, farVoxels * 95 / 100) << "slice " << z;
  }
  // The far side's grey layer (33) stays out, below the lowest edge level the shading's gain gives (half the
  // slice's): the centre lies a little towards the coil, much less than with one split.
  const double centreWith = with->GetPoolCentroids()[0][0] / pixel,
               centreWithout = without->GetPoolCentroids()[0][0] / pixel;
  std::cout << "the pool's centre: x " << centreWithout << " px with one split, " << centreWith << " grown"
            << std::endl;
  EXPECT_LT(centreWith, 31.0);
  EXPECT_LT(centreWith, centreWithout - 0.5);

  // A chamber beside the basal slice on the shaded side (the shading's floor 0.4, its blood 88: above half the split,
  // the lowest the gain lowers it): the growth reaches it through the lowered split, and stops
  // MaximumSliceWidening beyond the inner neighbour's piece (slice 3's blood, 10 px, and 10 mm: x >= 14; the pool
  // then takes its edge in, TrabecularDepth more). Unbounded, it takes the whole chamber in.
  const auto withLobe = DeeplyShadedVentricle(0.06, 0.4, true);
  const auto clipped = run(withLobe, true, 10.0);
  const auto unclipped = run(withLobe, true, 1000.0);
  const auto keptClipped = PoolVoxelsWhere(clipped->GetOutput(), nz - 1, inLobe);
  const auto keptUnclipped = PoolVoxelsWhere(unclipped->GetOutput(), nz - 1, inLobe);
  const auto beyond =
    PoolVoxelsWhere(clipped->GetOutput(), nz - 1, [&](long x, long y) { return inLobe(x, y) && x < 9; });
  std::cout << "the chamber beside the base: " << keptUnclipped << " of its " << lobeVoxels
            << " voxels in the pool unclipped, " << keptClipped << " clipped (" << beyond << " at x < 9)" << std::endl;
  EXPECT_GT(keptUnclipped, lobeVoxels * 9 / 10);
  EXPECT_EQ(beyond, 0u);
  EXPECT_LT(keptClipped, lobeVoxels * 6 / 10);
  const auto & extension = clipped->GetShadedExtension();
  const auto basal = std::find_if(extension.begin(), extension.end(), [](const auto & e) { return e.slice == nz - 1; });
  ASSERT_NE(basal, extension.end());
  EXPECT_GT(basal->clippedVoxels, 0u);
  EXPECT_EQ(basal->frames, static_cast<unsigned int>(nt));
}

TEST(SeededBloodPoolImageFilter, AnEndSliceSplitLowerWhosePoolWidensByHalfIsTheChamberTheBaseOpensInto)
{
  // The drawn stack, its last slice's cavity wider (blood out to 12 px, the grey layer to 14: about 1.7 times its
  // neighbour's pool, mostly over it) and at 0.59 of the grey values, as a coil's falloff darkens the base: the
  // slice is split lower, and the ring and overlap rules keep it; its widening marks the atrium above the base.
  const auto image = DrawnStack();
  for (long t = 0; t < nt; ++t)
    for (long y = 0; y < ny; ++y)
      for (long x = 0; x < nx; ++x)
      {
        const double r = std::hypot(x - CentreX(t), y - 24.0);
        if (r <= 14.0)
          image->SetPixel({ { x, y, nz - 1, t } }, r <= 12.0 ? 200.0f : 100.0f);
      }
  ScaleSlice(image, nz - 1, 0.59f);
  auto run = [&image](double growth) {
    auto pool = PoolFilterType::New();
    pool->SetInput(image);
    pool->SetBoundingBox(WholeStack());
    pool->SetSeedPoint(SeedAt(CentreX(0), 24.0));
    pool->SetTemporalMedianRadius(0);
    pool->SetMaximumSliceGrowth(growth);
    pool->Update();
    return pool;
  };
  const auto unlimited = run(0.0);
  const auto limited = run(1.5);
  ASSERT_EQ(limited->GetDarkenedSlices().size(), 1u);
  EXPECT_EQ(limited->GetDarkenedSlices().front().slice, nz - 1);
  for (long t = 0; t < nt; ++t)
  {
    const long cx = std::lround(CentreX(t));
    EXPECT_EQ(unlimited->GetOutput()->GetPixel({ { cx + 11, 24, nz - 1, t } }), 1) << "kept by the ring and overlap";
    EXPECT_EQ(limited->GetOutput()->GetPixel({ { cx, 24, nz - 1, t } }), 0) << "the widened end slice is dropped";
    for (long z = 0; z < nz - 1; ++z)
    {
      EXPECT_EQ(limited->GetOutput()->GetPixel({ { cx, 24, z, t } }), 1) << "the ventricle, slice " << z;
    }
  }
}

TEST(SeededBloodPoolImageFilter, ADarkenedSliceIsJudgedSoWhateverElseTheBoxHolds)
{
  // The drawn stack's last slice at 0.59 of its grey values: its blood (118) just above the split (116 in the tight
  // box, 100 in the whole stack), less than a fifth of the way to the box's blood (200). Judged from the box's slice,
  // the pool fills under 15% of the whole stack's slice and the slice is not judged at all; judged from its voxels near
  // the pool, the same in a tight box and the whole stack.
  const auto image = DrawnStack();
  ScaleSlice(image, nz - 1, 0.59f);
  auto darkened = [&image](const itk::PhysicalBox & box, double neighbourhood) {
    auto pool = PoolFilterType::New();
    pool->SetInput(image);
    pool->SetBoundingBox(box);
    pool->SetSeedPoint(SeedAt(CentreX(0), 24.0));
    pool->SetMinimumRingShare(0.0);
    pool->SetTemporalMedianRadius(0);
    pool->SetSliceLevelNeighbourhood(neighbourhood);
    pool->Update();
    std::vector<long> slices;
    for (const auto & d : pool->GetDarkenedSlices())
    {
      slices.push_back(d.slice);
    }
    return slices;
  };
  // The cavity (x 9-34 over the frames, y 13-35) and 10 mm more.
  const auto tight = itk::PhysicalBox::FromCorners(2 * pixel, 6 * pixel, 0, 41 * pixel, 42 * pixel, (nz - 1) * slice);
  const std::vector<long> last{ nz - 1 };
  EXPECT_EQ(darkened(tight, 10.0), last);
  EXPECT_EQ(darkened(WholeStack(), 10.0), last);
  EXPECT_EQ(darkened(tight, 0.0), last) << "judged from the tight box's slice";
  EXPECT_TRUE(darkened(WholeStack(), 0.0).empty()) << "the whole stack's slice: not judged";
}

namespace {
// Discs of 200 on 40 about (20, 24) in every slice: the ventricle's 9 px in diastole and 7.5 px in systole, the top
// slice's (the atrium above the valve) atriumRadius(t).
ImageType::Pointer
VentricleUnderAnAtrium(long                                frames,
                       const std::function<bool(long)> &   systole,
                       const std::function<double(long)> & atriumRadius)
{
  auto image = EmptyStack(frames);
  Paint(image.GetPointer(), [&](long x, long y, long z, long t) {
    const double r = std::hypot(x - 20.0, y - 24.0);
    const double radius = z < nz - 1 ? (systole(t) ? 7.5 : 9.0) : atriumRadius(t);
    return r <= radius ? 200.0f : 40.0f;
  });
  return image;
}
} // namespace

TEST(SeededBloodPoolImageFilter, AnEndSliceThatFillsWhileTheVentricleEmptiesIsTheAtriumAndIsDropped)
{
  // Eight frames of a cycle: the ventricle's discs (slices 0-3) 9 px in diastole (frames 0, 1, 6, 7), 7.5 in systole;
  // the top slice's disc, the atrium above the valve, 7 px in diastole and 8 in systole, mostly over the ventricle's
  // top slice, so that the ring and overlap rules of step 5 keep it.
  constexpr long frames = 8;
  const auto     systole = [](long t) { return t >= 2 && t <= 5; };
  const auto     image = VentricleUnderAnAtrium(frames, systole, [&](long t) { return systole(t) ? 8.0 : 7.0; });
  auto           run = [&image](bool drop, long seedSlice) {
    auto pool = PoolFilterType::New();
    pool->SetInput(image);
    pool->SetBoundingBox(WholeStack());
    auto seed = SeedAt(20.0, 24.0);
    seed[2] = static_cast<double>(seedSlice) * slice;
    pool->SetSeedPoint(seed);
    pool->SetTemporalMedianRadius(0);
    pool->SetDropEndSlicesGrowingInSystole(drop);
    pool->Update();
    return pool;
  };
  const auto kept = run(false, 2);
  const auto dropped = run(true, 2);
  EXPECT_TRUE(run(true, nz - 1)->GetEndSlicesGrownInSystole().empty()) << "the seed's slice is the pool's";
  EXPECT_TRUE(kept->GetEndSlicesGrownInSystole().empty());
  ASSERT_EQ(dropped->GetEndSlicesGrownInSystole().size(), 1u);
  const auto & end = dropped->GetEndSlicesGrownInSystole().front();
  EXPECT_EQ(end.slice, nz - 1);
  EXPECT_GT(end.endSystolicVoxels, end.endDiastolicVoxels);
  for (long t = 0; t < frames; ++t)
  {
    EXPECT_EQ(kept->GetOutput()->GetPixel({ { 20, 24, nz - 1, t } }), 1) << "kept by steps 1-8, frame " << t;
    EXPECT_EQ(dropped->GetOutput()->GetPixel({ { 20, 24, nz - 1, t } }), 0) << "the atrium, frame " << t;
    for (long z = 0; z < nz - 1; ++z)
    {
      EXPECT_EQ(dropped->GetOutput()->GetPixel({ { 20, 24, z, t } }), 1) << "the ventricle, slice " << z;
    }
  }
  // The counts are the output's: the top slice's voxels gone from the pool's and its slice's.
  for (std::size_t t = 0; t < frames; ++t)
  {
    const auto & top = kept->GetSliceBloodLevels()[t].back();
    ASSERT_EQ(top.slice, nz - 1);
    EXPECT_GT(top.poolVoxels, 0u);
    EXPECT_EQ(dropped->GetSliceBloodLevels()[t].back().poolVoxels, 0u);
    EXPECT_EQ(dropped->GetPoolVoxels()[t], kept->GetPoolVoxels()[t] - top.poolVoxels) << "frame " << t;
  }
}

TEST(SeededBloodPoolImageFilter, AnAtriumCutForAFrameAroundEndSystoleIsStillJudgedByItsHalvesOfTheCycle)
{
  // Ten frames: the ventricle's discs (slices 0-3) 9 px in diastole, 7.5 px over systole (frames 2-6); the atrium in
  // the top slice 7 px in diastole and 8 over systole, but a 2.5 px disc at end-systole (frame 4), as a rule of
  // steps 5-8 can leave it in a frame or two. Over systole its mean, (4 x 197 + 21) / 5 voxels, is under 1.1 times its
  // 149 in diastole; its median, 197, is 1.3 times.
  constexpr long frames = 10;
  const auto     systole = [](long t) { return t >= 2 && t <= 6; };
  const auto     image =
    VentricleUnderAnAtrium(frames, systole, [&](long t) { return t == 4 ? 2.5 : (systole(t) ? 8.0 : 7.0); });
  auto pool = PoolFilterType::New();
  pool->SetInput(image);
  pool->SetBoundingBox(WholeStack());
  pool->SetSeedPoint(SeedAt(20.0, 24.0));
  pool->SetTemporalMedianRadius(0);
  pool->Update();
  ASSERT_EQ(pool->GetEndSlicesGrownInSystole().size(), 1u);
  const auto & end = pool->GetEndSlicesGrownInSystole().front();
  EXPECT_EQ(end.slice, nz - 1);
  EXPECT_GE(static_cast<double>(end.endSystolicVoxels), 1.25 * static_cast<double>(end.endDiastolicVoxels))
    << "the halves' medians: " << end.endSystolicVoxels << " and " << end.endDiastolicVoxels;
  for (long t = 0; t < frames; ++t)
  {
    EXPECT_EQ(pool->GetOutput()->GetPixel({ { 20, 24, nz - 1, t } }), 0) << "the atrium, frame " << t;
    EXPECT_EQ(pool->GetOutput()->GetPixel({ { 20, 24, nz - 2, t } }), 1) << "the ventricle's top slice, frame " << t;
  }
}

TEST(SeededBloodPoolImageFilter, AnEndSliceLostForAFewFramesIsFilledFromTheFramesEitherSide)
{
  // The drawn ventricle, still, over ten frames; its first slice (an end of the stack, away from the seed's middle
  // slice) all wall grey (40) in some frames, as a dim apex or a coil's falloff leaves an end slice below the
  // levels for a few frames (ACDC patient064's apex in frames 13-15).
  constexpr long frames = 10;
  const auto     lostIn = [&](long first, long last) {
    auto       image = EmptyStack(frames);
    const auto one = DrawnVentricle(false);
    Paint(image.GetPointer(), [&](long x, long y, long z, long t) {
      return z == 0 && t >= first && t <= last ? 40.0f : one->GetPixel({ { x, y, z, 0 } });
    });
    return image;
  };
  // The defaults: the majority over three frames, runs of up to three frames.
  const auto pool = [](const ImageType * image, bool fill) { return PoolOverTheFrames(image, 1, 3, fill); };
  const auto twoFrames = lostIn(3, 4);
  const auto unfilled = pool(twoFrames, false);
  EXPECT_EQ(unfilled->GetOutput()->GetPixel({ { 30, 24, 0, 3 } }), 0) << "the slice lost in frame 3";
  EXPECT_EQ(unfilled->GetOutput()->GetPixel({ { 30, 24, 0, 4 } }), 0) << "the slice lost in frame 4";
  EXPECT_TRUE(unfilled->GetTransientLoss().empty());
  EXPECT_LT(unfilled->GetPoolVoxels()[3], unfilled->GetPoolVoxels()[0]);

  // Filled: frames 3 and 4 hold what frames 2 and 5 both hold in the slice, the still ventricle's pool.
  const auto filled = pool(twoFrames, true);
  for (long t = 0; t < frames; ++t)
  {
    EXPECT_EQ(filled->GetPoolVoxels()[t], filled->GetPoolVoxels()[0]) << "frame " << t;
    EXPECT_EQ(filled->GetOutput()->GetPixel({ { 30, 24, 0, t } }), 1) << "the cavity's centre in slice 0, frame " << t;
  }
  ASSERT_EQ(filled->GetTransientLoss().size(), 1u);
  const auto & run = filled->GetTransientLoss().front();
  EXPECT_EQ(run.slice, 0);
  EXPECT_EQ(run.firstFrame, 3u);
  EXPECT_EQ(run.frames, 2u);
  EXPECT_EQ(run.filledVoxels, 2 * (filled->GetPoolVoxels()[0] - unfilled->GetPoolVoxels()[3])) << "over both frames";

  // Lost for longer than MaximumTransientFrames (3): the slice is not the ventricle's over those frames, as the base
  // leaves its top slices over systole.
  const auto longer = pool(lostIn(2, 5), true);
  EXPECT_TRUE(longer->GetTransientLoss().empty());
  for (long t = 2; t <= 5; ++t)
  {
    EXPECT_EQ(longer->GetOutput()->GetPixel({ { 30, 24, 0, t } }), 0) << "frame " << t;
  }
}
