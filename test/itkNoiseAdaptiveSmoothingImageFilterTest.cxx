/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkNoiseAdaptiveSmoothingImageFilter.h"

#include "itkCardiacPhantomImageSource.h"
#include "itkDiscreteGaussianImageFilter.h"
#include "itkImageRegionConstIterator.h"
#include "itkImageRegionIteratorWithIndex.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {
using ImageType = itk::Image<float, 4>;
using FilterType = itk::NoiseAdaptiveSmoothingImageFilter<ImageType>;

// A 128 x 128 x 3 x 2 cine of Gaussian noise of sigma around 500, frame 0's slices raised by slicePitch times
// their index plus one (frame 1 the pure noise the filter's contrast is measured on, as its reference frame).
ImageType::Pointer
NoiseImage(double sigma, double slicePitch = 0.0, unsigned int seed = 7)
{
  auto                image = ImageType::New();
  ImageType::SizeType size{ { 128, 128, 3, 2 } };
  image->SetRegions(size);
  ImageType::SpacingType spacing;
  spacing.Fill(1.5);
  spacing[2] = 8.0;
  image->SetSpacing(spacing);
  image->Allocate();
  std::mt19937                     random(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (itk::ImageRegionIteratorWithIndex<ImageType> it(image, image->GetBufferedRegion()); !it.IsAtEnd(); ++it)
  {
    const auto   index = it.GetIndex();
    const double raised = index[3] == 0 ? slicePitch * static_cast<double>(index[2] + 1) : 0.0;
    it.Set(static_cast<float>(500.0 + raised + noise(random)));
  }
  return image;
}

itk::PhysicalBox
WholeBox(const ImageType * image)
{
  const double lower[3] = { 0.0, 0.0, 0.0 };
  const double upper[3] = { 127.0, 127.0, 2.0 };
  return itk::PhysicalBox::FromImageIndices(image, lower, upper);
}

double
StandardDeviation(const ImageType * image, const ImageType::RegionType & region)
{
  double sum = 0.0, squares = 0.0, n = 0.0;
  for (itk::ImageRegionConstIterator<ImageType> it(image, region); !it.IsAtEnd(); ++it)
  {
    sum += it.Get();
    squares += static_cast<double>(it.Get()) * it.Get();
    n += 1.0;
  }
  return std::sqrt(squares / n - (sum / n) * (sum / n));
}

// One slice of one frame, all but its border (where the kernel is cut).
ImageType::RegionType
InnerSlice(unsigned int slice, unsigned int frame)
{
  return ImageType::RegionType({ { 16, 16, slice, frame } }, { { 96, 96, 1, 1 } });
}
} // namespace

TEST(NoiseAdaptiveSmoothing, NoiseOfGaussianNoiseIsItsSigma)
{
  const auto image = NoiseImage(5.0);
  EXPECT_NEAR(FilterType::NoiseOf(image, image->GetLargestPossibleRegion()), 5.0, 0.25);
}

TEST(NoiseAdaptiveSmoothing, NoiseOfACavitysRoundEdgeAndARampIsTheNoiseAlone)
{
  // A disc of 300 (radius 30 pixels: an edge at every angle, as a cavity's) on a ramp, and noise of sigma 5.
  auto image = NoiseImage(5.0);
  for (itk::ImageRegionIteratorWithIndex<ImageType> it(image, image->GetBufferedRegion()); !it.IsAtEnd(); ++it)
  {
    const auto   index = it.GetIndex();
    const double dx = static_cast<double>(index[0]) - 63.3, dy = static_cast<double>(index[1]) - 64.6;
    it.Set(it.Get() + static_cast<float>((dx * dx + dy * dy < 900.0 ? 300.0 : 0.0) + 2.0 * index[1]));
  }
  EXPECT_NEAR(FilterType::NoiseOf(image, image->GetLargestPossibleRegion()), 5.0, 0.5);
}

TEST(NoiseAdaptiveSmoothing, NoiseOfARegionAwayFromTheOriginWithOddSizes)
{
  const auto                  image = NoiseImage(5.0);
  const ImageType::RegionType region({ { 3, 5, 1, 1 } }, { { 41, 37, 2, 1 } });
  EXPECT_NEAR(FilterType::NoiseOf(image, region), 5.0, 0.5);
  // Under one 2 x 2 block: nothing to measure.
  EXPECT_EQ(FilterType::NoiseOf(image, ImageType::RegionType({ { 3, 5, 1, 1 } }, { { 1, 37, 2, 1 } })), 0.0);
}

TEST(NoiseAdaptiveSmoothing, SigmaForGainInvertsNoiseGain)
{
  EXPECT_EQ(FilterType::NoiseGain(0.0), 1.0);
  EXPECT_EQ(FilterType::SigmaForGain(1.0), 0.0);
  for (const double gain : { 0.9, 0.6, 0.35, 0.2 })
  {
    const double sigma = FilterType::SigmaForGain(gain);
    EXPECT_GT(sigma, 0.0);
    EXPECT_NEAR(FilterType::NoiseGain(sigma), gain, 0.01) << "sigma " << sigma;
  }
  // A continuous 2-D Gaussian of one pixel keeps 1 / (4 pi) of the noise's variance, a gain of 0.28; ITK's
  // discrete kernel of that variance is a little narrower.
  EXPECT_GT(FilterType::NoiseGain(1.0), 1.0 / (2.0 * std::sqrt(itk::Math::pi)));
  EXPECT_LT(FilterType::NoiseGain(1.0), 0.33);
  EXPECT_EQ(FilterType::SigmaForGain(1e-6), FilterType::MaximumSmoothingSigma);
}

TEST(NoiseAdaptiveSmoothing, TheDefaultPhantomPassesUnchanged)
{
  auto phantom = itk::CardiacPhantomImageSource::New();
  phantom->SetSize({ { 64, 64, 10, 4 } });
  phantom->Update();
  auto filter = FilterType::New();
  filter->SetInput(phantom->GetOutput());
  filter->SetBoundingBox(phantom->GetBloodPoolBoundingBox(4.0));
  filter->Update();
  EXPECT_GT(filter->GetNoiseRatio(), 0.05);
  EXPECT_LT(filter->GetNoiseRatio(), FilterType::MaximumNoiseRatio);
  EXPECT_EQ(filter->GetSmoothingSigma(), 0.0);
  itk::ImageRegionConstIterator<ImageType> in(phantom->GetOutput(), phantom->GetOutput()->GetBufferedRegion());
  itk::ImageRegionConstIterator<ImageType> out(filter->GetOutput(), filter->GetOutput()->GetBufferedRegion());
  std::size_t                              differing = 0;
  for (; !in.IsAtEnd(); ++in, ++out)
  {
    differing += in.Get() != out.Get() ? 1 : 0;
  }
  EXPECT_EQ(differing, 0u);
}

TEST(NoiseAdaptiveSmoothing, ANoisyPhantomIsSmoothedInPlaneToTheMaximumRatio)
{
  // The same phantom with noise 40 and without: their difference after the filter is the noise it left, which
  // must be the maximum ratio of the contrast (measured on the noisy image, as the filter does).
  const auto make = [](double noise) {
    auto phantom = itk::CardiacPhantomImageSource::New();
    phantom->SetSize({ { 64, 64, 10, 4 } });
    phantom->SetNoiseSigma(noise);
    phantom->Update();
    return phantom;
  };
  const auto noisy = make(40.0);
  const auto clean = make(0.0);
  auto       filter = FilterType::New();
  filter->SetInput(noisy->GetOutput());
  filter->SetBoundingBox(noisy->GetBloodPoolBoundingBox(4.0));
  filter->Update();
  EXPECT_GT(filter->GetNoiseRatio(), 2.0 * FilterType::MaximumNoiseRatio);
  ASSERT_GT(filter->GetSmoothingSigma(), 0.5);
  EXPECT_NEAR(filter->GetSmoothedNoiseRatio(), FilterType::MaximumNoiseRatio, 1e-3); // the bisection's step
  auto cleanSmoothed = itk::DiscreteGaussianImageFilter<ImageType, ImageType>::New();
  cleanSmoothed->SetInput(clean->GetOutput());
  cleanSmoothed->SetFilterDimensionality(2);
  cleanSmoothed->SetUseImageSpacing(false);
  cleanSmoothed->SetVariance(filter->GetSmoothingSigma() * filter->GetSmoothingSigma());
  cleanSmoothed->Update();
  // In the box, in the blood and the wall, where the noise is near Gaussian (Rician far from zero).
  const auto box = noisy->GetBloodPoolBoundingBox(4.0).ToImageRegion(noisy->GetOutput(), 0);
  double     squares = 0.0, n = 0.0;
  itk::ImageRegionConstIterator<ImageType> left(filter->GetOutput(), box), right(cleanSmoothed->GetOutput(), box);
  for (; !left.IsAtEnd(); ++left, ++right)
  {
    const double d = static_cast<double>(left.Get()) - right.Get();
    squares += d * d;
    n += 1.0;
  }
  EXPECT_NEAR(std::sqrt(squares / n) / filter->GetContrast(), FilterType::MaximumNoiseRatio, 0.02);
}

TEST(NoiseAdaptiveSmoothing, ACineNoisierThanItsContrastIsSmoothedAtMostSoFarAndSaysWhatIsLeft)
{
  // A checkerboard of +-20 pixel to pixel: all diagonal detail, contrast 40, noise read as 59 (a ratio of 1.5).
  auto image = NoiseImage(0.0);
  for (itk::ImageRegionIteratorWithIndex<ImageType> it(image, image->GetBufferedRegion()); !it.IsAtEnd(); ++it)
  {
    it.Set(it.Get() + ((it.GetIndex()[0] + it.GetIndex()[1]) % 2 == 0 ? 20.0f : -20.0f));
  }
  auto filter = FilterType::New();
  filter->SetInput(image);
  filter->SetBoundingBox(WholeBox(image));
  filter->Update();
  EXPECT_GT(filter->GetNoiseRatio(), 1.4);
  EXPECT_EQ(filter->GetSmoothingSigma(), FilterType::MaximumSmoothingSigma);
  EXPECT_GT(filter->GetSmoothedNoiseRatio(), FilterType::MaximumNoiseRatio);
}

TEST(NoiseAdaptiveSmoothing, TheNoiseFallsByTheKernelsGainAndSlicesAndFramesStayApart)
{
  // The reference frame pure noise (its two clusters' means 1.6 sigma apart: a ratio near 0.6); frame 0's slices
  // 1000 apart: a kernel across slices or frames would move their means by hundreds.
  const auto image = NoiseImage(10.0, 1000.0);
  auto       filter = FilterType::New();
  filter->SetInput(image);
  filter->SetBoundingBox(WholeBox(image));
  filter->SetReferenceFrame(1);
  filter->Update();
  ASSERT_GT(filter->GetSmoothingSigma(), 0.0);
  const double gain = FilterType::NoiseGain(filter->GetSmoothingSigma());
  for (unsigned int frame = 0; frame < 2; ++frame)
  {
    for (unsigned int slice = 0; slice < 3; ++slice)
    {
      const auto region = InnerSlice(slice, frame);
      EXPECT_NEAR(StandardDeviation(filter->GetOutput(), region) / StandardDeviation(image, region), gain, 0.1 * gain);
      double mean = 0.0;
      for (itk::ImageRegionConstIterator<ImageType> it(filter->GetOutput(), region); !it.IsAtEnd(); ++it)
      {
        mean += it.Get() / static_cast<double>(region.GetNumberOfPixels());
      }
      EXPECT_NEAR(mean, 500.0 + (frame == 0 ? 1000.0 * (slice + 1) : 0.0), 2.0);
    }
  }
}

TEST(NoiseAdaptiveSmoothing, RefusesAMissingBoxAndAFrameOutsideTheCine)
{
  const auto image = NoiseImage(5.0);
  auto       filter = FilterType::New();
  filter->SetInput(image);
  EXPECT_THROW(filter->Update(), itk::ExceptionObject);
  filter->SetBoundingBox(WholeBox(image));
  filter->SetReferenceFrame(2);
  try
  {
    filter->Update();
    FAIL() << "a reference frame outside the cine was taken";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("outside the image's 2 frames"), std::string::npos)
      << e.GetDescription();
  }
}
