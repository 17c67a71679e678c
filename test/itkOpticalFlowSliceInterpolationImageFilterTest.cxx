/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// Slice enrichment: the output's geometry, the linear mode against its formula, bad settings, thread
// independence, and leave-one-slice-out on the phantom with thin slices against linear interpolation.
#include "itkOpticalFlowSliceInterpolationImageFilter.h"

#include "DynamicSurfaceSliceTestHelpers.h"
#include "DynamicSurfaceTestPhantom.h"
#include "itkImageRegionIteratorWithIndex.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {
using Image3 = itk::Image<float, 3>;
using Image4 = itk::Image<float, 4>;
using Filter3 = itk::OpticalFlowSliceInterpolationImageFilter<Image3>;
using Filter4 = itk::OpticalFlowSliceInterpolationImageFilter<Image4>;
using Interpolation = itk::OpticalFlowSliceInterpolationImageFilterEnums::Interpolation;

// A 3-D image with a rotated direction, an origin and a value that identifies every voxel.
Image3::Pointer
IdentifiedImage(const Image3::SizeType & size, double spacingX, double spacingY, double spacingZ)
{
  auto image = Image3::New();
  image->SetRegions(Image3::RegionType({ { 0, 0, 0 } }, size));
  Image3::SpacingType spacing;
  spacing[0] = spacingX;
  spacing[1] = spacingY;
  spacing[2] = spacingZ;
  image->SetSpacing(spacing);
  Image3::PointType origin;
  origin[0] = -12.5;
  origin[1] = 30.0;
  origin[2] = 7.25;
  image->SetOrigin(origin);
  Image3::DirectionType direction;
  const double          c = std::cos(0.3), s = std::sin(0.3);
  direction.SetIdentity();
  direction[0][0] = c;
  direction[0][2] = -s;
  direction[2][0] = s;
  direction[2][2] = c;
  image->SetDirection(direction);
  image->Allocate();
  for (itk::ImageRegionIteratorWithIndex<Image3> it(image, image->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    const auto & i = it.GetIndex();
    it.Set(static_cast<float>(i[0] + 100 * i[1] + 10000 * i[2]));
  }
  return image;
}

TEST(OpticalFlowSliceInterpolation, OutputOverlaysTheInputInPhysicalSpace)
{
  const auto input = IdentifiedImage({ { 20, 16, 5 } }, 1.25, 1.25, 5.0);
  auto       filter = Filter3::New();
  filter->SetInput(input);
  filter->Update();
  const auto * output = filter->GetOutput();
  // Automatic: the axis of the largest spacing, K = round(5 / 1.25) - 1 = 3.
  EXPECT_EQ(filter->GetResolvedSliceAxis(), 2u);
  EXPECT_EQ(filter->GetResolvedNumberOfInsertedSlices(), 3u);
  EXPECT_EQ(output->GetLargestPossibleRegion().GetSize(2), 17u);
  EXPECT_DOUBLE_EQ(output->GetSpacing()[2], 1.25);
  EXPECT_EQ(output->GetDirection(), input->GetDirection());
  for (unsigned int k = 0; k < 5; ++k)
  {
    const Image3::IndexType inputIndex{ { 7, 9, k } };
    const Image3::IndexType outputIndex{ { 7, 9, 4 * k } };
    Image3::PointType       p, q;
    input->TransformIndexToPhysicalPoint(inputIndex, p);
    output->TransformIndexToPhysicalPoint(outputIndex, q);
    EXPECT_LT(p.EuclideanDistanceTo(q), 1e-9) << "slice " << k;
    EXPECT_EQ(output->GetPixel(outputIndex), input->GetPixel(inputIndex)) << "input slices are copied unchanged";
  }
  // A new slice lies between its neighbours, at its fraction of the way.
  Image3::PointType a, b, m;
  input->TransformIndexToPhysicalPoint(Image3::IndexType{ { 3, 4, 1 } }, a);
  input->TransformIndexToPhysicalPoint(Image3::IndexType{ { 3, 4, 2 } }, b);
  output->TransformIndexToPhysicalPoint(Image3::IndexType{ { 3, 4, 5 } }, m);
  for (unsigned int d = 0; d < 3; ++d)
  {
    EXPECT_NEAR(m[d], 0.75 * a[d] + 0.25 * b[d], 1e-9);
  }
}

TEST(OpticalFlowSliceInterpolation, LinearModeBlendsByDistanceAlongAnyAxis)
{
  const auto input = IdentifiedImage({ { 4, 10, 12 } }, 6.0, 2.0, 2.0);
  auto       filter = Filter3::New();
  filter->SetInput(input);
  filter->SetInterpolation(Interpolation::Linear);
  filter->SetNumberOfInsertedSlices(2);
  filter->Update();
  EXPECT_EQ(filter->GetResolvedSliceAxis(), 0u);
  const auto * output = filter->GetOutput();
  EXPECT_EQ(output->GetLargestPossibleRegion().GetSize(0), 10u);
  EXPECT_DOUBLE_EQ(output->GetSpacing()[0], 2.0);
  // Between columns 1 and 2 (values i + ...): one third and two thirds of the way.
  const float left = input->GetPixel({ { 1, 5, 6 } });
  const float right = input->GetPixel({ { 2, 5, 6 } });
  EXPECT_FLOAT_EQ(output->GetPixel({ { 4, 5, 6 } }), (2.0f * left + right) / 3.0f);
  EXPECT_FLOAT_EQ(output->GetPixel({ { 5, 5, 6 } }), (left + 2.0f * right) / 3.0f);
}

TEST(OpticalFlowSliceInterpolation, RejectsBadSettingsWithAClearMessage)
{
  auto filter = Filter3::New();
  try
  {
    filter->SetNumberOfInsertedSlices(-1);
    FAIL() << "K = -1 was accepted";
  }
  catch (const itk::ExceptionObject & error)
  {
    EXPECT_NE(std::string(error.GetDescription()).find("0 or more"), std::string::npos) << error.GetDescription();
  }
  EXPECT_THROW(filter->SetSliceAxis(3), itk::ExceptionObject);

  filter->SetInput(IdentifiedImage({ { 8, 8, 1 } }, 1.0, 1.0, 8.0));
  try
  {
    filter->Update();
    FAIL() << "a single slice was accepted";
  }
  catch (const itk::ExceptionObject & error)
  {
    EXPECT_NE(std::string(error.GetDescription()).find("at least two slices"), std::string::npos)
      << error.GetDescription();
  }
}

// The phantom with 2.5 mm slices; every other slice dropped and rebuilt from its neighbours.
struct LeaveOneOut
{
  double rmseNearBoundary{ 0.0 };
  double edgeGradient{ 0.0 }; // mean in-plane gradient magnitude over the boundary band (grey values per mm)
};

class PhantomLeaveOneSliceOut : public ::testing::Test
{
protected:
  static void
  SetUpTestSuite()
  {
    s_Phantom = RenderedPhantom(156, 192, 49, 2, 1.67, 2.5);
    s_Even = EverySecondSlice(s_Phantom->GetOutput(), 0); // 5 mm apart, 2.5 mm thick
  }
  static void
  TearDownTestSuite()
  {
    s_Phantom = nullptr;
    s_Even = nullptr;
  }

  static Image4::Pointer
  Rebuild(Interpolation interpolation, unsigned int threads = 0)
  {
    auto filter = Filter4::New();
    filter->SetInput(s_Even);
    filter->SetInterpolation(interpolation);
    filter->SetNumberOfInsertedSlices(1); // the automatic K would be 2 (5 mm over 1.67 mm pixels)
    if (threads > 0)
    {
      filter->SetNumberOfWorkUnits(threads);
    }
    filter->Update();
    return filter->GetOutput();
  }

  // Over the rebuilt (odd) slices, in the band of the endocardium (|implicit value| < 0.25, about 3 to 5
  // mm): the RMSE against the true slices, and the sharpness, the mean gradient magnitude of the rebuilt
  // slices on the band's edge pixels (where the true slice's gradient is in its top fifth of the band).
  static LeaveOneOut
  Compare(const Image4 * rebuilt)
  {
    const Image4 *                 truth = s_Phantom->GetOutput();
    const auto                     size = truth->GetLargestPossibleRegion().GetSize();
    std::vector<Image4::IndexType> band;
    std::vector<double>            truthGradients;
    double                         squares = 0.0;
    for (unsigned int t = 0; t < size[3]; ++t)
    {
      for (unsigned int z = 1; z + 1 < size[2]; z += 2)
      {
        for (unsigned int y = 1; y + 1 < size[1]; ++y)
        {
          for (unsigned int x = 1; x + 1 < size[0]; ++x)
          {
            const Image4::IndexType index{ { x, y, z, t } };
            Image4::PointType       p;
            truth->TransformIndexToPhysicalPoint(index, p);
            itk::CardiacPhantomImageSource::PointType p3;
            for (unsigned int d = 0; d < 3; ++d)
            {
              p3[d] = p[d];
            }
            if (std::abs(s_Phantom->GetEndocardialImplicitValue(p3, t)) >= 0.25)
            {
              continue;
            }
            const double difference = rebuilt->GetPixel(index) - truth->GetPixel(index);
            squares += difference * difference;
            band.push_back(index);
            truthGradients.push_back(InPlaneGradient(truth, index));
          }
        }
      }
    }
    std::vector<double> sorted = truthGradients;
    std::nth_element(sorted.begin(), sorted.begin() + 4 * sorted.size() / 5, sorted.end());
    const double edgeLevel = sorted[4 * sorted.size() / 5];
    double       sharpness = 0.0;
    size_t       edges = 0;
    for (size_t i = 0; i < band.size(); ++i)
    {
      if (truthGradients[i] >= edgeLevel)
      {
        sharpness += InPlaneGradient(rebuilt, band[i]);
        ++edges;
      }
    }
    return { std::sqrt(squares / static_cast<double>(band.size())), sharpness / static_cast<double>(edges) };
  }

  static itk::CardiacPhantomImageSource::Pointer s_Phantom;
  static Image4::Pointer                         s_Even;
};
itk::CardiacPhantomImageSource::Pointer PhantomLeaveOneSliceOut::s_Phantom;
Image4::Pointer                         PhantomLeaveOneSliceOut::s_Even;

TEST_F(PhantomLeaveOneSliceOut, OpticalFlowIsCloserAndSharperThanLinearNearTheBoundary)
{
  const LeaveOneOut flow = Compare(Rebuild(Interpolation::OpticalFlow));
  const LeaveOneOut linear = Compare(Rebuild(Interpolation::Linear));
  const LeaveOneOut truth = Compare(s_Phantom->GetOutput());
  std::cout << "leave-one-slice-out (phantom, 2.5 mm slices rebuilt from 5 mm): near the endocardium\n"
            << "  optical flow: RMSE " << flow.rmseNearBoundary << ", edge gradient " << flow.edgeGradient << "\n"
            << "  linear:       RMSE " << linear.rmseNearBoundary << ", edge gradient " << linear.edgeGradient << "\n"
            << "  true slices:  edge gradient " << truth.edgeGradient << " (grey values per mm)" << std::endl;
  EXPECT_LT(flow.rmseNearBoundary, linear.rmseNearBoundary);
  EXPECT_GT(flow.edgeGradient, linear.edgeGradient);
}

TEST_F(PhantomLeaveOneSliceOut, ResultDoesNotDependOnTheNumberOfThreads)
{
  const auto                            one = Rebuild(Interpolation::OpticalFlow, 1);
  const auto                            two = Rebuild(Interpolation::OpticalFlow, 2);
  itk::ImageRegionConstIterator<Image4> a(one, one->GetLargestPossibleRegion());
  itk::ImageRegionConstIterator<Image4> b(two, two->GetLargestPossibleRegion());
  size_t                                differences = 0;
  for (; !a.IsAtEnd(); ++a, ++b)
  {
    differences += a.Get() != b.Get();
  }
  EXPECT_EQ(differences, 0u);
}
} // namespace
