/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The flow estimator against warps known in closed form: a textured image moved by a translation and by
// a small rotation with scaling; the end-point error is measured away from the border, where content
// leaves the image.
#include "itkHierarchicalLucasKanadeFlowImageFilter.h"

#include "itkImage.h"
#include "itkImageRegionIteratorWithIndex.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <random>

namespace {
using ImageType = itk::Image<float, 2>;
using FlowFilterType = itk::HierarchicalLucasKanadeFlowImageFilter<ImageType>;
using Plane = FlowFilterType::Plane;
using Point2 = std::array<double, 2>;

// A band-limited texture in closed form: sinusoids of wavelengths 6 to 24 pixels in random directions.
class Texture
{
public:
  explicit Texture(unsigned int seed)
  {
    std::mt19937                           generator(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (auto & wave : m_Waves)
    {
      const double wavelength = 6.0 + 18.0 * unit(generator);
      const double angle = 2.0 * M_PI * unit(generator);
      wave = { 2.0 * M_PI / wavelength * std::cos(angle),
               2.0 * M_PI / wavelength * std::sin(angle),
               2.0 * M_PI * unit(generator),
               10.0 + 20.0 * unit(generator) };
    }
  }
  double
  operator()(double x, double y) const
  {
    double value = 100.0;
    for (const auto & wave : m_Waves)
    {
      value += wave[3] * std::sin(wave[0] * x + wave[1] * y + wave[2]);
    }
    return value;
  }

private:
  std::array<std::array<double, 4>, 12> m_Waves;
};

Plane
SamplePlane(unsigned int size, const std::function<double(double, double)> & f)
{
  Plane plane{ size, size, std::vector<float>(static_cast<size_t>(size) * size) };
  for (unsigned int y = 0; y < size; ++y)
  {
    for (unsigned int x = 0; x < size; ++x)
    {
      plane.Values[static_cast<size_t>(y) * size + x] = static_cast<float>(f(x, y));
    }
  }
  return plane;
}

// Mean end-point error (pixels) against the true flow, over pixels at least `margin` from the border.
double
MeanEndPointError(const Plane &                                 u,
                  const Plane &                                 v,
                  const std::function<Point2(double, double)> & truth,
                  unsigned int                                  margin)
{
  double sum = 0.0;
  size_t count = 0;
  for (unsigned int y = margin; y + margin < u.Height; ++y)
  {
    for (unsigned int x = margin; x + margin < u.Width; ++x)
    {
      const size_t i = static_cast<size_t>(y) * u.Width + x;
      const Point2 t = truth(x, y);
      sum += std::hypot(u.Values[i] - t[0], v.Values[i] - t[1]);
      ++count;
    }
  }
  return sum / static_cast<double>(count);
}

TEST(HierarchicalLucasKanadeFlow, RecoversASubPixelTranslationOfATexture)
{
  const Texture texture(7);
  const double  dx = 2.5, dy = -1.5;
  // Moving(x) = f(x - d), so Moving(x + d) = Fixed(x): the flow is d everywhere.
  const Plane fixed = SamplePlane(128, [&](double x, double y) { return texture(x, y); });
  const Plane moving = SamplePlane(128, [&](double x, double y) { return texture(x - dx, y - dy); });
  auto        estimator = FlowFilterType::New();
  Plane       u, v;
  estimator->EstimateFlow(fixed, moving, u, v);
  const double error = MeanEndPointError(
    u,
    v,
    [&](double, double) {
      return Point2{ dx, dy };
    },
    8);
  std::cout << "translation (2.5, -1.5): mean end-point error " << error << " pixel" << std::endl;
  EXPECT_LT(error, 0.1);
}

TEST(HierarchicalLucasKanadeFlow, RecoversASmallRotationAndScaling)
{
  const Texture texture(11);
  const double  angle = 4.0 * M_PI / 180.0, scale = 1.04, c = 63.5;
  const double  a = scale * std::cos(angle), b = scale * std::sin(angle);
  // Fixed content at x is found in the moving image at A (x - c) + c, A = scale * rotation(angle).
  const auto forward = [&](double x, double y) {
    return Point2{ a * (x - c) - b * (y - c) + c, b * (x - c) + a * (y - c) + c };
  };
  const auto inverse = [&](double x, double y) {
    const double s2 = a * a + b * b;
    return Point2{ (a * (x - c) + b * (y - c)) / s2 + c, (-b * (x - c) + a * (y - c)) / s2 + c };
  };
  const Plane fixed = SamplePlane(128, [&](double x, double y) { return texture(x, y); });
  const Plane moving = SamplePlane(128, [&](double x, double y) {
    const Point2 p = inverse(x, y);
    return texture(p[0], p[1]);
  });
  auto        estimator = FlowFilterType::New();
  Plane       u, v;
  estimator->EstimateFlow(fixed, moving, u, v);
  const double error = MeanEndPointError(
    u,
    v,
    [&](double x, double y) {
      const Point2 p = forward(x, y);
      return Point2{ p[0] - x, p[1] - y };
    },
    12);
  std::cout << "rotation 4 deg, scale 1.04 (up to " << 0.07 * 64 * std::sqrt(2.0)
            << " pixels at the corners): mean end-point error " << error << " pixel" << std::endl;
  EXPECT_LT(error, 0.25);
}

TEST(HierarchicalLucasKanadeFlow, FilterGivesThePhysicalDisplacementField)
{
  const Texture texture(3);
  const double  dx = 1.5, dy = 2.0; // pixels
  auto          makeImage = [&](double shiftX, double shiftY) {
    auto                  image = ImageType::New();
    ImageType::RegionType region({ { 0, 0 } }, { { 96, 80 } });
    image->SetRegions(region);
    ImageType::SpacingType spacing;
    spacing[0] = 0.5;
    spacing[1] = 2.0;
    image->SetSpacing(spacing);
    image->Allocate();
    for (itk::ImageRegionIteratorWithIndex<ImageType> it(image, region); !it.IsAtEnd(); ++it)
    {
      it.Set(static_cast<float>(texture(it.GetIndex()[0] - shiftX, it.GetIndex()[1] - shiftY)));
    }
    return image;
  };
  auto filter = FlowFilterType::New();
  filter->SetFixedImage(makeImage(0, 0));
  filter->SetMovingImage(makeImage(dx, dy));
  filter->Update();
  const auto *               field = filter->GetOutput();
  const ImageType::IndexType centre{ { 48, 40 } };
  EXPECT_NEAR(field->GetPixel(centre)[0], dx * 0.5, 0.05);
  EXPECT_NEAR(field->GetPixel(centre)[1], dy * 2.0, 0.2);
  EXPECT_EQ(field->GetLargestPossibleRegion().GetSize(), makeImage(0, 0)->GetLargestPossibleRegion().GetSize());
  EXPECT_EQ(field->GetSpacing()[1], 2.0);
}

TEST(HierarchicalLucasKanadeFlow, RejectsImagesOfDifferentSizes)
{
  auto        estimator = FlowFilterType::New();
  Plane       u, v;
  const Plane a{ 10, 10, std::vector<float>(100, 1.0f) };
  const Plane b{ 10, 9, std::vector<float>(90, 1.0f) };
  EXPECT_THROW(estimator->EstimateFlow(a, b, u, v), itk::ExceptionObject);
  const Plane tiny{ 1, 5, std::vector<float>(5, 1.0f) };
  EXPECT_THROW(estimator->EstimateFlow(tiny, tiny, u, v), itk::ExceptionObject);

  auto small = ImageType::New();
  small->SetRegions(ImageType::RegionType({ { 0, 0 } }, { { 8, 8 } }));
  small->Allocate(true);
  auto other = ImageType::New();
  other->SetRegions(ImageType::RegionType({ { 0, 0 } }, { { 8, 9 } }));
  other->Allocate(true);
  auto filter = FlowFilterType::New();
  filter->SetFixedImage(small);
  filter->SetMovingImage(other);
  try
  {
    filter->Update();
    FAIL() << "different sizes were accepted";
  }
  catch (const itk::ExceptionObject & error)
  {
    EXPECT_NE(std::string(error.GetDescription()).find("same size"), std::string::npos) << error.GetDescription();
  }
}
} // namespace
