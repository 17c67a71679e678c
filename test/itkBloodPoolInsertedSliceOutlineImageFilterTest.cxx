/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The pool's outline in the inserted slices: a disc that grows between two acquired slices follows the
// shape-interpolated outline in every inserted slice (the linear blend alone jumps at mid-gap); a
// pool that stops ends half-way; acquired slices and right-side voxels are untouched; a grid that differs from
// the mask's in-plane is refused.
#include "itkBloodPoolInsertedSliceOutlineImageFilter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
using ImageType = itk::Image<float, 4>;
using MaskType = itk::Image<unsigned char, 4>;
using FilterType = itk::BloodPoolInsertedSliceOutlineImageFilter<ImageType, MaskType>;
constexpr double       pi = 3.14159265358979323846;
constexpr double       dark = 100.0, bright = 300.0, split = 200.0;
constexpr unsigned int inserted = 4; // slices per gap: fractions 0.2, 0.4, 0.6, 0.8
constexpr double       pixel = 1.25, sliceSpacing = 10.0;

// Two acquired slices, one frame: a disc of radius radii[z] (mm; 0 = no pool) about the grid's centre.
MaskType::Pointer
Mask(const std::array<double, 2> & radii)
{
  auto mask = MaskType::New();
  mask->SetRegions(itk::Size<4>{ { 64, 64, 2, 1 } });
  mask->SetSpacing(itk::Vector<double, 4>(std::array<double, 4>{ pixel, pixel, sliceSpacing, 1.0 }.data()));
  mask->Allocate();
  for (itk::ImageRegionIteratorWithIndex<MaskType> it(mask, mask->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    const auto   i = it.GetIndex();
    const double r = std::hypot((i[0] - 31.5) * pixel, (i[1] - 31.5) * pixel);
    it.Set(r < radii[static_cast<std::size_t>(i[2])] ? 1 : 0);
  }
  return mask;
}

// The enriched image of the mask's conditioned slices (bright inside, dark outside), blended linearly.
ImageType::Pointer
LinearlyEnriched(const MaskType * mask)
{
  auto image = ImageType::New();
  image->SetRegions(itk::Size<4>{ { 64, 64, inserted + 2, 1 } });
  image->SetSpacing(
    itk::Vector<double, 4>(std::array<double, 4>{ pixel, pixel, sliceSpacing / (inserted + 1), 1.0 }.data()));
  image->Allocate();
  for (itk::ImageRegionIteratorWithIndex<ImageType> it(image, image->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    auto         i = it.GetIndex();
    const double w = static_cast<double>(i[2]) / (inserted + 1);
    auto         below = i, above = i;
    below[2] = 0;
    above[2] = 1;
    const double a = mask->GetPixel(below) ? bright : dark, b = mask->GetPixel(above) ? bright : dark;
    it.Set(static_cast<float>((1.0 - w) * a + w * b));
  }
  return image;
}

// The radius (mm) of the area above the split in slice z.
double
RadiusAboveSplit(const ImageType * image, itk::IndexValueType z)
{
  double area = 0.0;
  for (itk::IndexValueType y = 0; y < 64; ++y)
  {
    for (itk::IndexValueType x = 0; x < 64; ++x)
    {
      area += image->GetPixel({ { x, y, z, 0 } }) > split ? pixel * pixel : 0.0;
    }
  }
  return std::sqrt(area / pi);
}

FilterType::Pointer
Outline(const ImageType * image, const MaskType * mask)
{
  auto filter = FilterType::New();
  filter->SetInput(image);
  filter->SetMaskImage(mask);
  filter->SetLevels({ dark, split, bright });
  return filter;
}
} // namespace

TEST(BloodPoolInsertedSliceOutline, AGrowingDiscHasTheShapeInterpolatedRadiusInEveryInsertedSlice)
{
  const auto mask = Mask({ 10.0, 20.0 });
  const auto image = LinearlyEnriched(mask);
  // Without the outline, the blend puts the ring between the two discs at (1 - w) dark + w bright: below the
  // split up to w = 0.5, above it after, so the area above the split jumps from the small disc to the large one.
  EXPECT_NEAR(RadiusAboveSplit(image, 2), 10.0, 1.0);
  EXPECT_NEAR(RadiusAboveSplit(image, 3), 20.0, 1.0);
  auto filter = Outline(image, mask);
  filter->Update();
  const ImageType * out = filter->GetOutput();
  for (itk::IndexValueType z = 1; z <= static_cast<itk::IndexValueType>(inserted); ++z)
  {
    // The pixel next to the outline keeps the blend's value, so the outline is met within a pixel and a half,
    // and always closer than the blend alone.
    const double w = static_cast<double>(z) / (inserted + 1);
    const double shape = (1.0 - w) * 10.0 + w * 20.0;
    EXPECT_NEAR(RadiusAboveSplit(out, z), shape, 1.5 * pixel) << "inserted slice " << z;
    EXPECT_LT(std::abs(RadiusAboveSplit(out, z) - shape), std::abs(RadiusAboveSplit(image, z) - shape))
      << "inserted slice " << z;
  }
  EXPECT_GT(filter->GetNumberOfMovedVoxels(), 0u);
}

TEST(BloodPoolInsertedSliceOutline, APoolThatStopsEndsHalfWay)
{
  const auto mask = Mask({ 15.0, 0.0 });
  auto       filter = Outline(LinearlyEnriched(mask), mask);
  filter->Update();
  EXPECT_NEAR(RadiusAboveSplit(filter->GetOutput(), 1), 15.0, pixel); // w = 0.2
  EXPECT_NEAR(RadiusAboveSplit(filter->GetOutput(), 2), 15.0, pixel); // w = 0.4
  EXPECT_EQ(RadiusAboveSplit(filter->GetOutput(), 3), 0.0);           // w = 0.6
  EXPECT_EQ(RadiusAboveSplit(filter->GetOutput(), 4), 0.0);
}

TEST(BloodPoolInsertedSliceOutline, AcquiredSlicesAndRightSideVoxelsAreUntouched)
{
  const auto mask = Mask({ 10.0, 20.0 });
  const auto image = LinearlyEnriched(mask);
  auto       filter = Outline(image, mask);
  filter->Update();
  for (const itk::IndexValueType z : { itk::IndexValueType{ 0 }, static_cast<itk::IndexValueType>(inserted + 1) })
  {
    for (itk::IndexValueType x = 0; x < 64; ++x)
    {
      const ImageType::IndexType i{ { x, 31, z, 0 } };
      ASSERT_EQ(filter->GetOutput()->GetPixel(i), image->GetPixel(i)) << "acquired slice " << z;
    }
  }
  // The centre is inside both discs and bright already; a corner is outside both and dark already.
  for (const ImageType::IndexType i :
       { ImageType::IndexType{ { 31, 31, 2, 0 } }, ImageType::IndexType{ { 0, 0, 2, 0 } } })
  {
    EXPECT_EQ(filter->GetOutput()->GetPixel(i), image->GetPixel(i));
  }
}

TEST(BloodPoolInsertedSliceOutline, RefusesAnotherInPlaneGridAndMissingLevels)
{
  const auto mask = Mask({ 10.0, 20.0 });
  const auto image = LinearlyEnriched(mask);
  image->SetOrigin(itk::Point<double, 4>(std::array<double, 4>{ 0.3 * pixel, 0.0, 0.0, 0.0 }.data()));
  EXPECT_THROW(Outline(image, mask)->Update(), itk::ExceptionObject);
  auto noLevels = FilterType::New();
  noLevels->SetInput(LinearlyEnriched(mask));
  noLevels->SetMaskImage(mask);
  EXPECT_THROW(noLevels->Update(), itk::ExceptionObject);
}
