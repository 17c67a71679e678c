/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// BloodPoolSectorLevels: each sector's level from its own blood and wall, interpolated in angle between sectors'
// centres, the slice's level (from all its voxels) where a sector holds too few voxels.
#include "itkBloodPoolSectorLevels.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
constexpr double twoPi = 6.283185307179586;

// Points at radius r about (10, 20), at the given turn (0 along +x, a quarter along +y).
double
X(double turns, double r)
{
  return 10.0 + r * std::cos(twoPi * turns);
}
double
Y(double turns, double r)
{
  return 20.0 + r * std::sin(twoPi * turns);
}
} // namespace

TEST(BloodPoolSectorLevels, EachSectorEndsItsCavityBetweenItsOwnWallAndBlood)
{
  // Four sectors; the blood 400 in the first (turns 0-0.25) and 200 elsewhere, the wall 100 everywhere.
  itk::BloodPoolSectorLevels levels(4); // about the blood's centroid, (10, 20)
  for (int k = 0; k < 40; ++k)
  {
    const double turns = (k + 0.5) / 40.0;
    levels.AddBlood(X(turns, 5.0), Y(turns, 5.0), turns < 0.25 ? 400.0f : 200.0f);
    levels.AddWall(X(turns, 12.0), Y(turns, 12.0), 100.0f);
  }
  levels.Finish(0.2, 999.0, 10);
  EXPECT_EQ(levels.GetNumberOfSectors(), 4u);
  EXPECT_NEAR(levels.Level(X(0.125, 8.0), Y(0.125, 8.0)), 160.0, 1e-9) << "the first sector's centre";
  EXPECT_NEAR(levels.Level(X(0.625, 8.0), Y(0.625, 8.0)), 120.0, 1e-9) << "the third sector's centre";
  EXPECT_NEAR(levels.Level(X(0.25, 3.0), Y(0.25, 3.0)), 140.0, 1e-9) << "halfway between the first two centres";
  EXPECT_NEAR(levels.Level(X(0.0, 3.0), Y(0.0, 3.0)), 140.0, 1e-9) << "halfway between the last and the first";
  EXPECT_NEAR(levels.Level(X(0.1875, 3.0), Y(0.1875, 3.0)), 150.0, 1e-9) << "a quarter of the way";
}

TEST(BloodPoolSectorLevels, ASectorWithTooFewVoxelsKeepsTheSlicesLevel)
{
  itk::BloodPoolSectorLevels levels(2); // about the blood's centroid, (10, 20)
  for (int k = 0; k < 40; ++k)
  {
    const double turns = (k + 0.5) / 40.0;
    levels.AddBlood(X(turns, 5.0), Y(turns, 5.0), 300.0f);
    if (turns < 0.5) // the wall in the first half turn only
    {
      levels.AddWall(X(turns, 12.0), Y(turns, 12.0), 100.0f);
    }
  }
  levels.AddWall(X(0.75, 12.0), Y(0.75, 12.0), 900.0f); // one voxel of wall in the second sector
  levels.Finish(0.25, 77.0, 10);
  EXPECT_NEAR(levels.Level(X(0.25, 5.0), Y(0.25, 5.0)), 150.0, 1e-9);
  EXPECT_NEAR(levels.Level(X(0.75, 5.0), Y(0.75, 5.0)), 77.0, 1e-9) << "one voxel: the slice's level";
}

TEST(BloodPoolSectorLevels, OneSectorIsTheSlicesMedians)
{
  itk::BloodPoolSectorLevels levels(1);
  for (int k = 0; k < 11; ++k)
  {
    levels.AddBlood(k, 1.0, static_cast<float>(200 + 10 * k)); // median 250
    levels.AddWall(-k, -1.0, static_cast<float>(40 + 2 * k));  // median 50
  }
  levels.Finish(0.5, 0.0, 10);
  EXPECT_NEAR(levels.Level(3.0, 4.0), 150.0, 1e-9);
  EXPECT_NEAR(levels.Level(-3.0, -4.0), 150.0, 1e-9);
}

TEST(BloodPoolSectorLevels, BloodDarkerThanTheWallEndsTheCavityAtTheWall)
{
  itk::BloodPoolSectorLevels levels(1);
  for (int k = 0; k < 10; ++k)
  {
    levels.AddBlood(1.0, k, 80.0f);
    levels.AddWall(-1.0, k, 120.0f);
  }
  levels.Finish(0.2, 0.0, 10);
  EXPECT_NEAR(levels.Level(1.0, 1.0), 120.0, 1e-9);
}

TEST(BloodPoolSectorLevels, TheSlicesLevelComesFromAllItsVoxelsWhateverTheirSector)
{
  // Four sectors with different blood; the slice's level is from the medians over all of them (upper medians,
  // as the filter's others: the value at index size / 2).
  itk::BloodPoolSectorLevels levels(4);
  EXPECT_TRUE(std::isinf(levels.SliceLevel(0.2))) << "no voxel yet";
  for (int k = 0; k < 40; ++k)
  {
    const double turns = (k + 0.5) / 40.0;
    levels.AddBlood(X(turns, 5.0), Y(turns, 5.0), static_cast<float>(200 + 10 * (k / 10))); // 200, 210, 220, 230
  }
  EXPECT_TRUE(std::isinf(levels.SliceLevel(0.2))) << "blood but no wall";
  for (int k = 0; k < 6; ++k)
  {
    levels.AddWall(X(0.1, 12.0 + k), Y(0.1, 12.0 + k), static_cast<float>(50 + 10 * k)); // upper median 80
  }
  EXPECT_NEAR(levels.SliceLevel(0.5), 80.0 + 0.5 * (220.0 - 80.0), 1e-9);
  levels.Finish(0.5, levels.SliceLevel(0.5), 4);
  EXPECT_NEAR(levels.Level(X(0.125, 5.0), Y(0.125, 5.0)), 80.0 + 0.5 * (200.0 - 80.0), 1e-9)
    << "the first sector holds the wall: its own level";
  EXPECT_NEAR(levels.Level(X(0.625, 5.0), Y(0.625, 5.0)), 150.0, 1e-9) << "the third has no wall: the slice's";
}
