/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The seeded blood pool alone (no surface yet) on each ACDC study against the experts' left-ventricular cavity
// (label 3) at end-diastole and end-systole: the voxels' Dice and the volume ratio. It runs in seconds, so a
// leak into the atrium, the right ventricle or the aorta shows here before the whole pipeline is run.
// DYNAMIC_SURFACE_PICTURES=DIR writes DIR/<study>/pool_{ed,es}_slice_K.png: the expert outline (green), the
// pool's (red).
#include "itkMultiplyImageFilter.h"
#include "itkSeededBloodPoolImageFilter.h"

#include "DynamicSurfaceAcdcStudy.h"
#include "DynamicSurfaceSliceContours.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iomanip>
#include <iostream>

namespace {
using namespace AcdcStudy;
using MaskType = itk::Image<unsigned char, 4>;

// The pool's voxels of one frame as a 3-D label image on the label maps' grid (value 1).
LabelType::Pointer
PoolFrame(const MaskType * pool, const LabelType * like, long frame)
{
  auto out = LabelType::New();
  out->CopyInformation(like);
  out->SetRegions(like->GetLargestPossibleRegion());
  out->Allocate();
  for (itk::ImageRegionIteratorWithIndex<LabelType> it(out, out->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    MaskType::IndexType index;
    for (unsigned int d = 0; d < 3; ++d)
    {
      index[d] = it.GetIndex()[d];
    }
    index[3] = frame;
    it.Set(pool->GetPixel(index));
  }
  return out;
}

struct PoolBounds
{
  double minimumDice;
  double volumeRatioLow, volumeRatioHigh;
};
// Measured 2026-12-17 with the defaults (docs/ACCURACY.md), a little room left. Worst Dice of ED and ES; pool
// volume over the experts' at ED, ES. The ellipse through a flattened slice's hull corners (EllipticSlices)
// took the end-systolic pools of patient024, 044 and 064 from 0.815, 0.927, 0.854 to the Dice below.
//   patient008 0.950 (0.969, 0.950); 0.970, 0.959   patient016 0.953; 0.911, 0.911
//   patient024 0.859 (0.953, 0.859); 0.976, 0.856   patient044 0.910 (0.910, 0.942); 1.146, 1.024
//   patient064 0.908 (0.950, 0.908); 0.920, 0.903
// Since session 26's levels that follow a slice's shading (FollowInPlaneShading): patient024's ES pool 16.1 ml
// against 20.0 (0.803; 16.4 before), its ES Dice 0.859; the others within 0.005 of Dice and 1% of volume.
// Since session 36's edge level per sector (LocalEdgeLevels, WallFraction 0.2): Dice 008 0.966, 0.949; 016 0.952,
// 0.947; 024 0.948, 0.864; 044 0.956, 0.934; 064 0.948, 0.911.
const std::map<std::string, PoolBounds> measured = { { "patient008", { 0.93, 0.92, 1.02 } },
                                                     { "patient016", { 0.93, 0.87, 0.96 } },
                                                     { "patient024", { 0.84, 0.79, 1.02 } },
                                                     { "patient044", { 0.89, 0.87, 1.20 } },
                                                     { "patient064", { 0.89, 0.86, 0.97 } } };

// The pool of `image` (the study's, or one made from it) with the defaults and the study's box.
itk::SeededBloodPoolImageFilter<ImageType>::Pointer
PoolWithTheStudysBox(const Study & study, const ImageType * image)
{
  double lower[3], upper[3];
  for (unsigned int d = 0; d < 3; ++d)
  {
    lower[d] = static_cast<double>(study.lower[d]);
    upper[d] = static_cast<double>(study.upper[d]);
  }
  auto pool = itk::SeededBloodPoolImageFilter<ImageType>::New();
  pool->SetInput(image);
  pool->SetBoundingBox(itk::PhysicalBox::FromImageIndices(image, lower, upper));
  pool->Update();
  return pool;
}
} // namespace

class AcdcPool : public ::testing::TestWithParam<std::string>
{
};

TEST_P(AcdcPool, PoolAgreesWithTheExpertCavityAtEndDiastoleAndEndSystole)
{
  if (!std::filesystem::exists(Folder() / GetParam() / "image.nii.gz"))
  {
    GTEST_SKIP() << "the ACDC data is not at " << Folder() << "; skipped";
  }
  const Study study = Study::Load(GetParam());
  const auto  pool = PoolWithTheStudysBox(study, study.image);

  const char * pictures = std::getenv("DYNAMIC_SURFACE_PICTURES");
  const double voxel = study.image->GetSpacing()[0] * study.image->GetSpacing()[1] * study.image->GetSpacing()[2];
  double       worstDice = 1.0, ratio[2] = { 0.0, 0.0 };
  std::cout << GetParam() << ": pool ml per frame:";
  for (const auto voxels : pool->GetPoolVoxels())
  {
    std::cout << " " << std::lround(static_cast<double>(voxels) * voxel / 1000.0);
  }
  std::cout << std::endl;
  for (const auto & [frame, label] : study.labels)
  {
    const auto                               mask = PoolFrame(pool->GetOutput(), label.GetPointer(), frame);
    double                                   expert = 0.0, found = 0.0, both = 0.0;
    itk::ImageRegionConstIterator<LabelType> a(label, label->GetLargestPossibleRegion());
    itk::ImageRegionConstIterator<LabelType> b(mask, mask->GetLargestPossibleRegion());
    for (; !a.IsAtEnd(); ++a, ++b)
    {
      expert += a.Get() == cavity ? 1.0 : 0.0;
      found += b.Get() ? 1.0 : 0.0;
      both += a.Get() == cavity && b.Get() ? 1.0 : 0.0;
    }
    const double dice = 2.0 * both / (expert + found);
    worstDice = std::min(worstDice, dice);
    ratio[frame == study.ed ? 0 : 1] = found / expert;
    std::cout << GetParam() << (frame == study.ed ? " ED" : " ES") << " frame " << frame << ": pool "
              << std::setprecision(4) << found * voxel / 1000.0 << " ml, experts " << expert * voxel / 1000.0
              << " ml, Dice " << dice << std::endl;
    if (pictures == nullptr)
    {
      continue;
    }
    for (long k = study.lower[2]; k <= study.upper[2]; ++k)
    {
      WriteSlicePicture(
        std::filesystem::path(pictures) / GetParam() /
          ((frame == study.ed ? "pool_ed" : "pool_es") + std::string("_slice_") + std::to_string(k) + ".png"),
        study.image.GetPointer(),
        k,
        frame,
        SliceContours::LabelBoundary(label.GetPointer(), k, cavity),
        SliceContours::LabelBoundary(mask.GetPointer(), k, 1));
    }
  }
  const auto known = measured.find(GetParam());
  if (known == measured.end())
  {
    GTEST_SKIP() << GetParam() << ": measured above, no bounds set for this study yet";
  }
  EXPECT_GE(worstDice, known->second.minimumDice);
  for (const double r : ratio)
  {
    EXPECT_GE(r, known->second.volumeRatioLow);
    EXPECT_LE(r, known->second.volumeRatioHigh);
  }
}

// The pool's levels and rules are ratios and ranks of the grey values, so a scanner's gain leaves the pool as it is:
// scaled by 8 (exactly, in floating point) the image gives the same pool voxel for voxel; scaled by 0.037 (rounded),
// a few voxels fall the other way of a level (0-8 over a study's cycle). An offset does not leave
// it: the brightened and darkened slices' ratios take 0 as no signal, as an MR magnitude image has it; +16 on
// patient064 moved up to 12 voxels of a slice in 12 of its 35 frames (docs/ACCURACY.md, "The grey values' scale").
TEST_P(AcdcPool, ScalingTheGreyValuesLeavesThePoolVoxelForVoxel)
{
  if (!std::filesystem::exists(Folder() / GetParam() / "image.nii.gz"))
  {
    GTEST_SKIP() << "the ACDC data is not at " << Folder() << "; skipped";
  }
  const Study study = Study::Load(GetParam());
  const auto  asRead = PoolWithTheStudysBox(study, study.image);
  for (const float factor : { 8.0f, 0.037f })
  {
    auto scale = itk::MultiplyImageFilter<ImageType, ImageType, ImageType>::New();
    scale->SetInput(study.image);
    scale->SetConstant(factor);
    scale->Update();
    const auto                              scaled = PoolWithTheStudysBox(study, scale->GetOutput());
    itk::ImageRegionConstIterator<MaskType> a(asRead->GetOutput(), asRead->GetOutput()->GetBufferedRegion());
    itk::ImageRegionConstIterator<MaskType> b(scaled->GetOutput(), scaled->GetOutput()->GetBufferedRegion());
    std::size_t                             differing = 0, pool = 0;
    for (; !a.IsAtEnd(); ++a, ++b)
    {
      differing += a.Get() != b.Get();
      pool += a.Get() != 0;
    }
    std::cout << GetParam() << " x " << factor << ": " << differing << " of " << pool
              << " pool voxels over the cycle differ" << std::endl;
    if (factor == 8.0f)
    {
      EXPECT_EQ(differing, 0u);
      EXPECT_EQ(asRead->GetPoolVoxels(), scaled->GetPoolVoxels());
    }
    else
    {
      // Rounding only: measured 0, 1, 8, 0 and 2 voxels (008, 016, 024, 044, 064); at most one in two thousand.
      EXPECT_LE(differing, pool / 2000) << "x " << factor;
    }
    EXPECT_NEAR(scaled->GetLevels()[0].split,
                factor * asRead->GetLevels()[0].split,
                1e-4 * factor * asRead->GetLevels()[0].split);
  }
}

INSTANTIATE_TEST_SUITE_P(Studies,
                         AcdcPool,
                         ::testing::ValuesIn(Studies()),
                         [](const ::testing::TestParamInfo<std::string> & p) { return p.param; });
