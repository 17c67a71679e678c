/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The seeded blood pool alone (no surface yet) on each Sunnybrook study against the experts' endocardial
// contours: per contoured slice, the Dice of the pool's pixels in that slice and phase against the contour's area,
// and the pool's volume per phase. It runs in seconds, so a leak into the atrium, the right ventricle or the aorta
// shows here before the whole pipeline is run (which takes minutes on these studies).
// DYNAMIC_SURFACE_PICTURES=DIR writes DIR/<study>/pool_instance_NNNN.png: the expert contour (green), the
// pool's outline (red).
#include "itkDicomCineSeriesReader.h"
#include "itkExtractImageFilter.h"
#include "itkSeededBloodPoolImageFilter.h"

#include "DynamicSurfaceSliceContours.h"
#include "DynamicSurfaceSunnybrookStudy.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iomanip>
#include <iostream>

namespace {
using ImageType = itk::Image<float, 4>;
using MaskType = itk::Image<unsigned char, 4>;

// Frame `frame` of a 4-D image as a 3-D image.
template <typename TImage>
auto
Frame(const TImage * image, long frame)
{
  using FrameType = itk::Image<typename TImage::PixelType, 3>;
  auto region = image->GetLargestPossibleRegion();
  region.SetIndex(3, frame);
  region.SetSize(3, 0);
  auto extract = itk::ExtractImageFilter<TImage, FrameType>::New();
  extract->SetInput(image);
  extract->SetExtractionRegion(region);
  extract->SetDirectionCollapseToSubmatrix();
  extract->Update();
  typename FrameType::Pointer out = extract->GetOutput();
  return out;
}

// A study and the mean per-slice Dice its pool must reach: what it reaches (measured 2026-12-16 with one piece
// per slice: SC-HF-I-1 0.88, SC-HF-I-2 0.72; before it, when the 3-D component ran from the left ventricle into
// the liver, the right ventricle and the chest wall, 0.57 and 0.53), less a little. SC-HF-I-2 is below the ACDC
// studies' 0.85-0.97: the coil's sensitivity falls from apex to base, so one split for the box takes the apex's
// bright wall in and leaves the base's darker blood out (docs/ACCURACY.md has the pictures). Session 24: the three
// darkened basal slices split at their own level, SC-HF-I-2 0.79 (SC-HF-I-1 0.88, no slice darkened). Session 25:
// brightened slices split higher, 0.83 and 0.89. Session 26: the levels follow each slice's shading, SC-HF-I-2 0.84
// (its mid slices 0.87-0.91 to 0.90-0.93), SC-HF-I-1 0.89. Session 36: the cavity's edge level per sector of angle
// around each slice's pool (LocalEdgeLevels, WallFraction 0.2), SC-HF-I-1 0.898 (from 0.887), SC-HF-I-2 0.859
// (from 0.844).
struct PoolCase
{
  std::string name;
  double      minimumMeanDice;
};
std::ostream &
operator<<(std::ostream & os, const PoolCase & c)
{
  return os << c.name;
}
} // namespace

class SunnybrookPool : public ::testing::TestWithParam<PoolCase>
{
};

TEST_P(SunnybrookPool, PoolAgreesWithTheExpertContours)
{
  const std::string name = GetParam().name;
  const auto        contours = SunnybrookStudy::Contours(name);
  if (contours.empty())
  {
    GTEST_SKIP() << "the Sunnybrook data is not at " << SunnybrookStudy::Folder(name) << "; skipped";
  }
  const auto        study = SunnybrookStudy::ReadImage(name);
  const ImageType * image = study.GetPointer();
  double            lower[3], upper[3];
  SunnybrookStudy::BoxIndices(image, contours, 10.0, lower, upper);
  auto pool = itk::SeededBloodPoolImageFilter<ImageType, MaskType>::New();
  pool->SetInput(image);
  pool->SetBoundingBox(itk::PhysicalBox::FromImageIndices(image, lower, upper));
  pool->Update();

  const char * pictures = std::getenv("DYNAMIC_SURFACE_PICTURES");
  double       diceSum = 0.0;
  std::cout << "instance  phase  slice  contour area (mm^2)  pool area  Dice\n";
  for (const auto & c : contours)
  {
    const long k = SunnybrookStudy::SliceIndex(image, c);
    const auto mask = Frame(pool->GetOutput(), c.phase);
    const auto outline = SliceContours::LabelBoundary(mask.GetPointer(), k, static_cast<unsigned char>(1));
    const auto overlap = SliceContours::AreaOverlap(SliceContours::PolygonSegments(c.points), outline);
    std::cout << std::fixed << std::setprecision(2) << std::setw(8) << c.instance << std::setw(7) << c.phase
              << std::setw(7) << k << std::setw(21) << overlap.expertArea << std::setw(11) << overlap.meshArea
              << std::setw(6) << overlap.Dice() << "\n";
    diceSum += overlap.Dice();
    if (pictures)
    {
      SunnybrookStudy::WritePicture(std::filesystem::path(pictures) / name /
                                      ("pool_instance_" + std::to_string(c.instance) + ".png"),
                                    image,
                                    c,
                                    outline);
    }
  }
  const double meanDice = diceSum / static_cast<double>(contours.size());
  std::cout << name << ": mean Dice " << meanDice << " over " << contours.size()
            << " contoured slices; pool ml per phase:";
  for (const auto voxels : pool->GetPoolVoxels())
  {
    const auto & s = image->GetSpacing();
    std::cout << " " << std::setprecision(0) << voxels * s[0] * s[1] * s[2] / 1000.0;
  }
  std::cout << std::endl;
  EXPECT_GE(meanDice, GetParam().minimumMeanDice);
}

INSTANTIATE_TEST_SUITE_P(Studies,
                         SunnybrookPool,
                         ::testing::Values(PoolCase{ "SC-HF-I-1", 0.88 }, PoolCase{ "SC-HF-I-2", 0.84 }),
                         [](const auto & info) { return std::string(info.param.name == "SC-HF-I-1" ? "I1" : "I2"); });
