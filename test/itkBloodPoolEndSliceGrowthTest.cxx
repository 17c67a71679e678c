/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkBloodPoolEndSliceGrowth.h"

#include <gtest/gtest.h>

namespace {
using Levels = std::vector<std::vector<itk::BloodPoolSliceLevel>>;

// Two frames (0 end-diastole, 1 end-systole) of slices 3, 4, ...: the pool's voxels in each.
Levels
TwoFrames(const std::vector<itk::SizeValueType> & diastole, const std::vector<itk::SizeValueType> & systole)
{
  Levels levels(2);
  for (std::size_t z = 0; z < diastole.size(); ++z)
  {
    itk::BloodPoolSliceLevel ed, es;
    ed.slice = es.slice = static_cast<itk::IndexValueType>(3 + z);
    ed.poolVoxels = diastole[z];
    es.poolVoxels = systole[z];
    levels[0].push_back(ed);
    levels[1].push_back(es);
  }
  return levels;
}
} // namespace

TEST(BloodPoolEndSliceGrowth, AVentricleThatShrinksInEverySliceHasNone)
{
  // A dilated ventricle barely empties (ACDC patient016: its apex 0.95 of its end-diastolic pool).
  const auto levels = TwoFrames({ 0, 500, 900, 1000, 900, 0 }, { 0, 475, 800, 850, 800, 0 });
  EXPECT_TRUE(itk::BloodPoolEndSliceGrowth::Find(levels, 0, 1).empty());
}

TEST(BloodPoolEndSliceGrowth, TheTopSliceGrowingInSystoleIsFound)
{
  // The atrium above the valve fills while the ventricle empties (SC-HF-I-1's top slice: 1.19 times, 10% of the
  // pool); the apical slice grows too but holds too little of the pool to be judged.
  const auto found =
    itk::BloodPoolEndSliceGrowth::Find(TwoFrames({ 40, 1000, 1000, 800 }, { 60, 700, 600, 960 }), 0, 1);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].slice, 6);
  EXPECT_EQ(found[0].endDiastolicVoxels, 800u);
  EXPECT_EQ(found[0].endSystolicVoxels, 960u);
  EXPECT_NEAR(found[0].poolShare, 960.0 / 2840.0, 1e-12);
}

TEST(BloodPoolEndSliceGrowth, TheBoundsAreWhereTheyAreSaid)
{
  using Growth = itk::BloodPoolEndSliceGrowth;
  // Grown by just under and just at the bound.
  EXPECT_TRUE(Growth::Find(TwoFrames({ 1000, 1000 }, { 700, 1099 }), 0, 1).empty());
  EXPECT_EQ(Growth::Find(TwoFrames({ 1000, 1000 }, { 700, 1100 }), 0, 1).size(), 1u);
  // A slice the pool holds only at end-systole is an end too: it grew from nothing.
  const auto fromNothing = Growth::Find(TwoFrames({ 1000, 1000, 0 }, { 700, 700, 200 }), 0, 1);
  ASSERT_EQ(fromNothing.size(), 1u);
  EXPECT_EQ(fromNothing[0].slice, 5);
  // Under 5% of the pool is not judged (an apex a few pixels across).
  EXPECT_TRUE(Growth::Find(TwoFrames({ 10, 1000, 1000 }, { 90, 700, 700 }), 0, 1).empty());
}

TEST(BloodPoolEndSliceGrowth, NoFramesOrOneFrameGiveNone)
{
  const auto levels = TwoFrames({ 1000, 100 }, { 500, 900 });
  EXPECT_TRUE(itk::BloodPoolEndSliceGrowth::Find({}, 0, 1).empty());
  EXPECT_TRUE(itk::BloodPoolEndSliceGrowth::Find(levels, 0, 0).empty());
  EXPECT_TRUE(itk::BloodPoolEndSliceGrowth::Find(levels, 0, 2).empty());
  EXPECT_TRUE(itk::BloodPoolEndSliceGrowth::Find(TwoFrames({ 0, 0 }, { 0, 0 }), 0, 1).empty());
}
