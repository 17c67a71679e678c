/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The per-slice shapes a blood pool is completed to: the convex hull, the direct ellipse fit, and the ellipse
// joined to a flattened slice (a triangle of blood inside a round cavity) but not to a round one.
#include "itkSliceShapeCompletion.h"

#include "itkImageRegionConstIterator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace {
using namespace itk::SliceShapeCompletion;
constexpr double pi = 3.14159265358979323846;

// A 100 x 100 x 2 mask; slice z set where inside(x, y).
MaskType::Pointer
Mask(const std::function<bool(double, double)> & inside)
{
  auto mask = MaskType::New();
  mask->SetRegions(itk::Size<3>{ { 100, 100, 2 } });
  mask->Allocate();
  for (itk::ImageRegionIteratorWithIndex<MaskType> it(mask, mask->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    it.Set(inside(static_cast<double>(it.GetIndex()[0]), static_cast<double>(it.GetIndex()[1])) ? 1 : 0);
  }
  return mask;
}

double
Count(const MaskType * mask)
{
  double n = 0.0;
  for (itk::ImageRegionConstIterator<MaskType> it(mask, mask->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    n += it.Get() ? 1.0 : 0.0;
  }
  return n / 2.0; // per slice: both slices hold the same shape
}

// Blood flattened by three papillary muscles: a triangle with rounded corners (a triangle of circumradius
// 0.6 r grown by 0.4 r) whose corners touch the circle of radius r about (50, 50), the wall.
bool
InTriangle(double x, double y, double r)
{
  Point corner[3];
  for (int k = 0; k < 3; ++k)
  {
    corner[k] = { 50.0 + 0.6 * r * std::cos(2.0 * pi * k / 3.0 + 0.3),
                  50.0 + 0.6 * r * std::sin(2.0 * pi * k / 3.0 + 0.3) };
  }
  const Point p{ x, y };
  if (Cross(corner[0], corner[1], p) >= 0 && Cross(corner[1], corner[2], p) >= 0 && Cross(corner[2], corner[0], p) >= 0)
  {
    return true;
  }
  for (int k = 0; k < 3; ++k) // within 0.4 r of a side
  {
    const Point & a = corner[k];
    const Point & b = corner[(k + 1) % 3];
    const double  t = std::clamp(((x - a[0]) * (b[0] - a[0]) + (y - a[1]) * (b[1] - a[1])) /
                                  ((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1])),
                                0.0,
                                1.0);
    if (std::hypot(x - a[0] - t * (b[0] - a[0]), y - a[1] - t * (b[1] - a[1])) <= 0.4 * r)
    {
      return true;
    }
  }
  return false;
}
} // namespace

TEST(SliceShapeCompletion, TheFitGivesBackAnEllipseFromPointsOnIt)
{
  std::vector<Point> points;
  for (int k = 0; k < 40; ++k)
  {
    const double t = 2.0 * pi * k / 40.0, x = 20.0 * std::cos(t), y = 8.0 * std::sin(t);
    points.push_back({ 30.0 + x * std::cos(0.5) - y * std::sin(0.5), -12.0 + x * std::sin(0.5) + y * std::cos(0.5) });
  }
  const auto fit = FitEllipse(points);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->Area(), pi * 20.0 * 8.0, 1e-6 * pi * 160.0);
  EXPECT_TRUE(fit->Contains({ 30.0, -12.0 }));
  EXPECT_TRUE(fit->Contains({ 30.0 + 19.0 * std::cos(0.5), -12.0 + 19.0 * std::sin(0.5) }));
  EXPECT_FALSE(fit->Contains({ 30.0 - 9.0 * std::sin(0.5), -12.0 + 9.0 * std::cos(0.5) })); // past the minor axis
  // Points on a line determine no ellipse.
  EXPECT_FALSE(FitEllipse({ { 0, 0 }, { 1, 1 }, { 2, 2 }, { 3, 3 }, { 4, 4 }, { 5, 5 }, { 6, 6 } }));
}

TEST(SliceShapeCompletion, TheConvexHullFillsTheNotchOfAnL)
{
  auto mask = Mask([](double x, double y) { return x >= 20 && x < 60 && y >= 20 && y < 60 && (x < 30 || y < 30); });
  FillConvexHullPerSlice(mask);
  // The L's hull: the 40 x 40 square less the triangle beyond the diagonal from (29, 59) to (59, 29).
  EXPECT_NEAR(Count(mask), 40.0 * 40.0 - 0.5 * 30.0 * 30.0, 40.0);
}

TEST(SliceShapeCompletion, AFlattenedSliceIsJoinedWithTheEllipseThroughItsCornersARoundOneIsKept)
{
  const double r = 30.0;
  const auto   none = Mask([](double, double) { return false; });

  // Blood as a triangle between three contacts with a round wall: filled out towards the wall's circle.
  auto triangle = Mask([r](double x, double y) { return InTriangle(x, y, r); });
  JoinHullEllipsePerSlice(triangle, none, 0.85);
  // The hull's corners are the rounded tips (0.87 r to r from the centre): the fit runs through them.
  EXPECT_GT(Count(triangle), 0.85 * pi * r * r);
  EXPECT_LT(Count(triangle), 1.02 * pi * r * r);

  // A disc fills over 0.9 of its own fit: it stays as it is.
  auto       disc = Mask([r](double x, double y) { return std::hypot(x - 50.0, y - 50.0) <= r; });
  const auto before = Count(disc);
  JoinHullEllipsePerSlice(disc, none, 0.85);
  EXPECT_EQ(Count(disc), before);

  // Where the barrier is set (bright blood of a neighbour), the ellipse does not go.
  auto       blocked = Mask([r](double x, double y) { return InTriangle(x, y, r); });
  const auto barrier = Mask([](double x, double) { return x < 50.0; });
  const auto triangleArea = Count(blocked);
  JoinHullEllipsePerSlice(blocked, barrier, 0.85);
  EXPECT_GT(Count(blocked), triangleArea + 100.0);
  EXPECT_LT(Count(blocked), triangleArea + 0.6 * (pi * r * r - triangleArea));
  for (itk::ImageRegionConstIteratorWithIndex<MaskType> it(blocked, blocked->GetLargestPossibleRegion()); !it.IsAtEnd();
       ++it)
  {
    if (it.Get() && it.GetIndex()[0] < 50)
    {
      ASSERT_TRUE(InTriangle(static_cast<double>(it.GetIndex()[0]), static_cast<double>(it.GetIndex()[1]), r))
        << it.GetIndex();
    }
  }
}
