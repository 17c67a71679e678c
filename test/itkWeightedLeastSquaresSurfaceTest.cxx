/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkImageRegionIteratorWithIndex.h"
#include "itkWeightedLeastSquaresSurface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {
// A sphere (or, per frame, a growing one) voxelised with partial volume: 20 outside, 120 inside,
// the inside fraction of each 1 mm voxel from 4^3 samples.
template <unsigned int N>
typename itk::Image<float, N>::Pointer
VoxelisedSpheres(const itk::Size<N> & size, const double centre[3], const std::function<double(unsigned int)> & radius)
{
  using ImageType = itk::Image<float, N>;
  auto image = ImageType::New();
  image->SetRegions(size);
  image->Allocate();
  itk::ImageRegionIteratorWithIndex<ImageType> it(image, image->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    const auto   index = it.GetIndex();
    const double r = radius(N == 4 ? static_cast<unsigned int>(index[N - 1]) : 0u);
    unsigned int inside = 0;
    for (unsigned int s = 0; s < 64; ++s)
    {
      const double x = index[0] + ((s & 3) + 0.5) / 4.0 - 0.5 - centre[0];
      const double y = index[1] + (((s >> 2) & 3) + 0.5) / 4.0 - 0.5 - centre[1];
      const double z = index[2] + (((s >> 4) & 3) + 0.5) / 4.0 - 0.5 - centre[2];
      inside += x * x + y * y + z * z <= r * r;
    }
    it.Set(static_cast<float>(20.0 + 100.0 * inside / 64.0));
  }
  return image;
}

template <unsigned int N>
typename itk::WeightedLeastSquaresSurface<double, N>::Pointer
SurfaceOf(typename itk::Image<float, N>::Pointer image, double timeScale = 1.0)
{
  using ImageType = itk::Image<float, N>;
  auto boundary = itk::ClusterBoundaryImageFilter<ImageType>::New();
  boundary->SetInput(image);
  boundary->SetStepThreshold(30.0);
  using VotesType = typename itk::ClusterBoundaryImageFilter<ImageType>::OutputImageType;
  auto points = itk::BoundaryVotesToPointSetFilter<VotesType>::New();
  points->SetInput(boundary->GetOutput());
  points->SetFaceCrossing(boundary->GetFaceCrossingOutput());
  points->SetTimeScale(timeScale);
  points->Update();
  auto surface = itk::WeightedLeastSquaresSurface<double, N>::New();
  surface->SetPointSet(points->GetOutput());
  surface->SetImage(image);
  surface->SetTimeScale(timeScale);
  surface->Build();
  return surface;
}
} // namespace

TEST(WeightedLeastSquaresSurface, SphereFromBoundaryVotesProjectsWithinTwoTenthsOfAMillimetre)
{
  const double centre[3] = { 31.7, 32.2, 31.9 };
  const double radius = 20.0;
  auto image = VoxelisedSpheres<3>(itk::Size<3>{ { 64, 64, 64 } }, centre, [&](unsigned int) { return radius; });
  auto surface = SurfaceOf<3>(image);
  const double h = surface->GetEffectiveKernelRadius();
  std::cout << "sphere: " << surface->GetNumberOfPoints() << " points, h = " << h << " mm" << std::endl;

  std::mt19937                           generator(4);
  std::normal_distribution<double>       gauss;
  std::uniform_real_distribution<double> offset(-h, h);
  double                                 worst = 0.0;
  double                                 meanError = 0.0;
  unsigned int                           misoriented = 0;
  unsigned int                           fits = 0;
  for (unsigned int i = 0; i < 500; ++i)
  {
    double                u[3] = { gauss(generator), gauss(generator), gauss(generator) };
    const double          norm = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    const double          start = radius + offset(generator);
    itk::Point<double, 3> p;
    for (unsigned int d = 0; d < 3; ++d)
    {
      u[d] /= norm;
      p[d] = centre[d] + start * u[d];
    }
    const auto projection = surface->ProjectInTimeSlice(p);
    ASSERT_TRUE(projection.converged) << "started " << start - radius << " mm off the sphere; " << projection.iterations
                                      << " iterations";
    fits += projection.iterations;
    double r = 0.0;
    for (unsigned int d = 0; d < 3; ++d)
    {
      r += (projection.point[d] - centre[d]) * (projection.point[d] - centre[d]);
    }
    worst = std::max(worst, std::abs(std::sqrt(r) - radius));
    meanError += (std::sqrt(r) - radius) / 500.0;
    const auto plane = surface->FitPlane(projection.point, true);
    ASSERT_TRUE(plane.defined && plane.oriented);
    double alignment = 0.0;
    for (unsigned int d = 0; d < 3; ++d)
    {
      alignment += plane.normal[d] * u[d];
    }
    misoriented += alignment < 0.9;
  }
  std::cout << "sphere: worst distance of a projection to the sphere " << worst << " mm, mean signed " << meanError
            << " mm" << std::endl;
  EXPECT_LT(worst, 0.2);
  EXPECT_EQ(misoriented, 0u);
  // Full steps while they contract: a few fits per projection, where damped steps from the start need about ten.
  std::cout << "sphere: " << fits / 500.0 << " plane fits per projection" << std::endl;
  EXPECT_LT(fits / 500.0, 4.0);

  // The signed distance is negative inside, positive outside.
  itk::Point<double, 3> inside, outside;
  for (unsigned int d = 0; d < 3; ++d)
  {
    inside[d] = centre[d] + (d == 0 ? radius - 1.0 : 0.0);
    outside[d] = centre[d] + (d == 0 ? radius + 1.0 : 0.0);
  }
  double g = 0.0;
  // (|g| is the distance to the plane fitted around the query, a little more than 1 mm on a sphere.)
  ASSERT_TRUE(surface->EvaluateSignedDistance(inside, g));
  EXPECT_NEAR(g, -1.0, 0.3);
  ASSERT_TRUE(surface->EvaluateSignedDistance(outside, g));
  EXPECT_NEAR(g, 1.0, 0.3);
  // Far from every point the plane is undefined, and the query says so.
  itk::Point<double, 3> far;
  far.Fill(31.7);
  EXPECT_FALSE(surface->FitPlane(far).defined);
  EXPECT_FALSE(surface->EvaluateSignedDistance(far, g));
}

TEST(WeightedLeastSquaresSurface, MovingSphereRestrictedProjectionLandsOnItsFrame)
{
  const double centre[3] = { 23.6, 24.3, 23.8 };
  auto         radius = [](unsigned int frame) { return 14.0 + 0.5 * frame; };
  auto         image = VoxelisedSpheres<4>(itk::Size<4>{ { 48, 48, 48, 10 } }, centre, radius);
  const double timeScale = 2.0;
  auto         surface = SurfaceOf<4>(image, timeScale);
  std::cout << "moving sphere: " << surface->GetNumberOfPoints()
            << " points, h = " << surface->GetEffectiveKernelRadius() << " mm" << std::endl;

  std::mt19937                     generator(5);
  std::normal_distribution<double> gauss;
  double                           worst = 0.0;
  // Inner frames: at the first and last frame the kernel sees one side of time only.
  for (unsigned int frame = 1; frame + 1 < 10; ++frame)
  {
    for (unsigned int i = 0; i < 60; ++i)
    {
      double                u[3] = { gauss(generator), gauss(generator), gauss(generator) };
      const double          norm = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      itk::Point<double, 4> p;
      for (unsigned int d = 0; d < 3; ++d)
      {
        p[d] = centre[d] + (radius(frame) + 1.0) * u[d] / norm;
      }
      p[3] = surface->FrameToTime(frame);
      const auto projection = surface->ProjectInTimeSlice(p);
      ASSERT_TRUE(projection.converged);
      ASSERT_EQ(projection.point[3], p[3]) << "left its time slice";
      double r = 0.0;
      for (unsigned int d = 0; d < 3; ++d)
      {
        r += (projection.point[d] - centre[d]) * (projection.point[d] - centre[d]);
      }
      worst = std::max(worst, std::abs(std::sqrt(r) - radius(frame)));
    }
  }
  std::cout << "moving sphere: worst distance to the frame's sphere " << worst << " mm" << std::endl;
  EXPECT_LT(worst, 0.3);
}

TEST(WeightedLeastSquaresSurface, BadInputRaisesClearErrors)
{
  auto surface = itk::WeightedLeastSquaresSurface<double, 4>::New();
  try
  {
    surface->Build();
    FAIL() << "an empty point set was accepted";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("no points"), std::string::npos) << e.GetDescription();
  }
  std::vector<itk::Point<double, 4>> points(3);
  points[1][0] = 1.0;
  points[2][1] = 1.0;
  surface->SetPoints(points, { 1.0, 1.0, 1.0 });
  surface->SetKernelRadius(0.0);
  try
  {
    surface->Build();
    FAIL() << "h = 0 was accepted";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("KernelRadius h must be > 0"), std::string::npos);
  }
  surface->SetKernelRadius(-2.0);
  EXPECT_THROW(surface->Build(), itk::ExceptionObject);
  surface->SetKernelRadius(2.0);
  surface->SetPoints(points, { 1.0, 1.0 });
  EXPECT_THROW(surface->Build(), itk::ExceptionObject);
  EXPECT_THROW(surface->FitPlane(points[0]), itk::ExceptionObject); // not initialised
}

TEST(WeightedLeastSquaresSurface, ASecondSetOfPointsReplacesTheFirstWhole)
{
  // Points on the plane z = 0 on a 1 mm grid: n x n of them.
  auto grid = [](unsigned int n) {
    std::vector<itk::Point<double, 3>> points;
    for (unsigned int i = 0; i < n * n; ++i)
    {
      itk::Point<double, 3> p;
      p[0] = i % n;
      p[1] = i / n;
      p[2] = 0.0;
      points.push_back(p);
    }
    return points;
  };
  auto surface = itk::WeightedLeastSquaresSurface<double, 3>::New();
  surface->SetKernelRadius(2.0);
  surface->SetPoints(grid(5), std::vector<double>(25, 1.0));
  surface->Build();
  EXPECT_EQ(surface->GetNumberOfPoints(), 25u);
  // A larger set after the first was initialised: all of it is used, not the first set's count of it.
  surface->SetPoints(grid(20), std::vector<double>(400, 1.0));
  surface->Build();
  EXPECT_EQ(surface->GetNumberOfPoints(), 400u);
  EXPECT_EQ(surface->GetPoints().size(), 400u);
  itk::Point<double, 3> far;
  far[0] = 15.0;
  far[1] = 15.0;
  far[2] = 0.5;
  EXPECT_TRUE(surface->FitPlane(far).defined) << "the points beyond the first set's 25 are in the tree";
}
