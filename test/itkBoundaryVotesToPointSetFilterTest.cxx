/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkImage.h"
#include "itkVector.h"

#include <gtest/gtest.h>

namespace {
template <unsigned int N>
using VotesType = itk::Image<itk::Vector<float, N>, N>;
}

TEST(BoundaryVotesToPointSetFilter, FaceCentresInPhysicalSpaceWithTheirWeights)
{
  // A 3-D votes image with spacing, origin and a rotation: two faces with votes.
  auto votes = VotesType<3>::New();
  votes->SetRegions(itk::Size<3>{ { 4, 5, 6 } });
  votes->Allocate();
  votes->FillBuffer(itk::Vector<float, 3>(0.0f));
  VotesType<3>::SpacingType spacing;
  spacing[0] = 1.5;
  spacing[1] = 2.0;
  spacing[2] = 4.0;
  votes->SetSpacing(spacing);
  VotesType<3>::PointType origin;
  origin[0] = -10.0;
  origin[1] = 5.0;
  origin[2] = 100.0;
  votes->SetOrigin(origin);
  VotesType<3>::DirectionType direction;
  direction.Fill(0.0);
  direction[0][1] = 1.0; // index axis 1 runs along physical x
  direction[1][0] = -1.0;
  direction[2][2] = 1.0;
  votes->SetDirection(direction);
  itk::Vector<float, 3> v(0.0f);
  v[0] = 0.75f;
  votes->SetPixel({ { 1, 2, 3 } }, v);
  v[0] = 0.0f;
  v[2] = 0.25f;
  votes->SetPixel({ { 3, 4, 1 } }, v);

  auto filter = itk::BoundaryVotesToPointSetFilter<VotesType<3>>::New();
  filter->SetInput(votes);
  filter->Update();
  const auto * points = filter->GetOutput();
  ASSERT_EQ(points->GetNumberOfPoints(), 2u);
  // Face (1, 2, 3) along axis 0: continuous index (1.5, 2, 3).
  itk::ContinuousIndex<double, 3> c;
  c[0] = 1.5;
  c[1] = 2.0;
  c[2] = 3.0;
  VotesType<3>::PointType expected;
  votes->TransformContinuousIndexToPhysicalPoint(c, expected);
  // By hand: x = origin_x + 1 * (2 * 2.0), y = origin_y - 1 * (1.5 * 1.5), z = 100 + 3 * 4.
  EXPECT_NEAR(expected[0], -10.0 + 4.0, 1e-12);
  EXPECT_NEAR(expected[1], 5.0 - 2.25, 1e-12);
  EXPECT_NEAR(expected[2], 112.0, 1e-12);
  // Points come in the image's buffer order: (3, 4, 1) before (1, 2, 3).
  float w = 0.0f;
  EXPECT_LT(points->GetPoint(1).EuclideanDistanceTo(expected), 1e-9);
  points->GetPointData(1, &w);
  EXPECT_FLOAT_EQ(w, 0.75f);
  points->GetPointData(0, &w);
  EXPECT_FLOAT_EQ(w, 0.25f);
  EXPECT_NEAR(points->GetPoint(0)[2], 100.0 + 1.5 * 4.0, 1e-12);

  // A minimum weight drops the weaker point; a box around the first keeps only it.
  filter->SetMinimumWeight(0.5);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 1u);
  filter->SetMinimumWeight(0.0);
  filter->SetBoundingBox(itk::PhysicalBox::FromCorners(-7, 2, 110, -5, 4, 114));
  filter->Update();
  ASSERT_EQ(filter->GetOutput()->GetNumberOfPoints(), 1u);
  EXPECT_LT(filter->GetOutput()->GetPoint(0).EuclideanDistanceTo(expected), 1e-9);
}

TEST(BoundaryVotesToPointSetFilter, TimeIsALengthInFourD)
{
  auto votes = VotesType<4>::New();
  votes->SetRegions(itk::Size<4>{ { 3, 3, 3, 5 } });
  votes->Allocate();
  votes->FillBuffer(itk::Vector<float, 4>(0.0f));
  VotesType<4>::SpacingType spacing;
  spacing.Fill(2.0);
  spacing[3] = 0.04; // seconds per frame
  votes->SetSpacing(spacing);
  itk::Vector<float, 4> v(0.0f);
  v[3] = 1.0f; // the face between frames 2 and 3
  votes->SetPixel({ { 1, 1, 1, 2 } }, v);
  auto filter = itk::BoundaryVotesToPointSetFilter<VotesType<4>>::New();
  filter->SetInput(votes);
  filter->SetTimeScale(3.0);
  filter->Update();
  ASSERT_EQ(filter->GetOutput()->GetNumberOfPoints(), 1u);
  const auto p = filter->GetOutput()->GetPoint(0);
  EXPECT_NEAR(p[0], 2.0, 1e-12);
  EXPECT_NEAR(p[3], 2.5 * 3.0, 1e-12);

  filter->SetTimeScale(0.0);
  EXPECT_THROW(filter->Update(), itk::ExceptionObject);
  filter->SetTimeScale(1.0);
  filter->SetBoundingBox(itk::PhysicalBox::FromCorners(100, 100, 100, 120, 120, 120));
  try
  {
    filter->Update();
    FAIL() << "a box outside the image was accepted";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("does not overlap the image"), std::string::npos);
  }
}
