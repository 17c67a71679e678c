/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// LeftVentricleFinder on every shared real study (five ACDC, two Sunnybrook; skipped where absent) and on three
// phantoms: the box it finds holds every expert-labelled cavity voxel (or contour point) at end-diastole and
// end-systole and is at most three times their extent; the seed lies in the experts' cavity at end-diastole.
// And the refusals: a stack whose frames are all the same, a stack without a heart.
#include "itkCardiacPhantomImageSource.h"
#include "itkDicomCineSeriesReader.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkImageRegionIterator.h"
#include "itkLeftVentricleFinder.h"

#include "DynamicSurfaceAcdcStudy.h"
#include "DynamicSurfaceSunnybrookStudy.h"

#include <gtest/gtest.h>

#include <chrono>
#include <iomanip>
#include <iostream>

namespace {
using ImageType = itk::Image<float, 4>;
using FinderType = itk::LeftVentricleFinder<ImageType>;

FinderType::Pointer
Find(const ImageType * image)
{
  auto       finder = FinderType::New();
  const auto start = std::chrono::steady_clock::now();
  finder->SetInput(image);
  finder->Update();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "frame " << finder->GetReferenceFrame() << ", confidence " << finder->GetConfidence() << ", box "
            << finder->GetBox() << ", seed " << finder->GetSeedPoint() << ", " << seconds << " s\n";
  std::cout << "slice  centroid (mm)              pixel         diameter  elongation  dark ring  motion  empty  heart  "
               "left  score  in-plane box (pixels)\n";
  for (const auto & c : finder->GetCandidates())
  {
    if (c.score > 0.02 || c.inVentricle)
    {
      std::cout << std::fixed << std::setprecision(2) << std::setw(5) << c.slice << "  " << std::setw(8)
                << c.centroid[0] << std::setw(8) << c.centroid[1] << std::setw(8) << c.centroid[2] << std::setw(7)
                << c.inPlane[0] / image->GetSpacing()[0] << std::setw(7) << c.inPlane[1] / image->GetSpacing()[1]
                << std::setw(10) << c.diameter << std::setw(12) << c.elongation << std::setw(11) << c.ringDarkShare
                << std::setw(8) << c.motion << std::setw(7) << c.emptied << std::setw(7) << c.heartWeight
                << std::setw(6) << c.leftward << std::setw(7) << c.score << "  [" << c.lowerIndex[0] << ", "
                << c.lowerIndex[1] << "]-[" << c.upperIndex[0] << ", " << c.upperIndex[1] << "]";
      if (c.inVentricle && !c.extendsTheChain)
      {
        std::cout << ", cavity [" << c.cavityLowerIndex[0] << ", " << c.cavityLowerIndex[1] << "]-["
                  << c.cavityUpperIndex[0] << ", " << c.cavityUpperIndex[1] << "]";
      }
      std::cout << (c.inVentricle ? (c.extendsTheChain ? "  LV (extension)" : "  LV") : "") << "\n";
    }
  }
  return finder;
}

// The finder's frame is where the ventricle holds the most bright blood, within a tenth of the cycle (at least two
// frames) of the experts' ED
// (cyclically: at the end of diastole the volume barely changes; ACDC's ED is the first frame after the R wave).
void
ExpectNearTheExpertsFrame(unsigned int frame, long ed, const ImageType * image)
{
  const long frames = static_cast<long>(image->GetLargestPossibleRegion().GetSize(3));
  const long apart = std::abs(static_cast<long>(frame) - ed) % frames;
  EXPECT_LE(std::min(apart, frames - apart), std::max(2L, frames / 10)) << "frame " << frame << ", experts' ED " << ed;
}

// DYNAMIC_SURFACE_PICTURES=DIR: DIR/finder_<name>.png, the slice through the seed at the reference frame with the
// found box and the seed in red, the experts' outline in that slice (given in its in-plane mm) in green.
void
WritePicture(const std::string &                 name,
             const ImageType *                   image,
             const FinderType *                  finder,
             std::vector<SliceContours::Segment> expert)
{
  const char * folder = std::getenv("DYNAMIC_SURFACE_PICTURES");
  if (!folder)
  {
    return;
  }
  ImageType::PointType seed;
  seed.Fill(image->GetOrigin()[3]);
  for (unsigned int d = 0; d < 3; ++d)
  {
    seed[d] = finder->GetSeedPoint()[d];
  }
  const auto index = image->TransformPhysicalPointToContinuousIndex<double>(seed);
  const auto slice = AcdcStudy::Slice(image, std::lround(index[2]), finder->GetReferenceFrame());
  // The box along the image's axes: its corners less the image origin's coordinates along those axes.
  const auto &                        box = finder->GetBox();
  itk::PhysicalBox::PointType         origin{ { image->GetOrigin()[0], image->GetOrigin()[1], image->GetOrigin()[2] } };
  const auto                          o = box.ToBoxFrame(origin);
  const double                        a0 = box.GetLower()[0] - o[0], a1 = box.GetUpper()[0] - o[0];
  const double                        b0 = box.GetLower()[1] - o[1], b1 = box.GetUpper()[1] - o[1];
  const double                        sa = index[0] * image->GetSpacing()[0], sb = index[1] * image->GetSpacing()[1];
  std::vector<SliceContours::Segment> found{
    { { { a0, b0 }, { a1, b0 } } }, { { { a1, b0 }, { a1, b1 } } },         { { { a1, b1 }, { a0, b1 } } },
    { { { a0, b1 }, { a0, b0 } } }, { { { sa - 3, sb }, { sa + 3, sb } } }, { { { sa, sb - 3 }, { sa, sb + 3 } } }
  };
  const auto   size = image->GetLargestPossibleRegion().GetSize();
  const double w = (size[0] - 1) * image->GetSpacing()[0], h = (size[1] - 1) * image->GetSpacing()[1];
  for (const SliceContours::Segment & edge :
       { SliceContours::Segment{ { { 0, 0 }, { w, 0 } } }, SliceContours::Segment{ { { 0, h }, { w, h } } } })
  {
    expert.push_back(edge);
  }
  auto range = itk::MinimumMaximumImageCalculator<AcdcStudy::SliceType>::New();
  range->SetImage(slice);
  range->ComputeMaximum();
  std::filesystem::create_directories(folder);
  SliceContours::WriteOverlay(std::filesystem::path(folder) / ("finder_" + name + ".png"),
                              slice.GetPointer(),
                              0.0,
                              0.8 * range->GetMaximum(),
                              expert,
                              found,
                              2);
}

// How many of the image's voxel centres lie in the box (its size in voxels).
double
VoxelsInBox(const ImageType * image, const itk::PhysicalBox & box)
{
  auto region = image->GetLargestPossibleRegion();
  region.SetSize(3, 1);
  double inside = 0.0;
  for (itk::ImageRegionConstIteratorWithIndex<ImageType> it(image, region); !it.IsAtEnd(); ++it)
  {
    ImageType::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    inside += box.Contains(itk::PhysicalBox::PointType{ { p[0], p[1], p[2] } }) ? 1.0 : 0.0;
  }
  return inside;
}

// The cavity as voxel indices per frame (ED, ES), against which the box and seed are checked.
struct Truth
{
  std::vector<ImageType::IndexType>                        voxels; // every cavity voxel at ED and ES (index 3 unused)
  std::function<bool(const itk::PhysicalBox::PointType &)> insideAtEndDiastole;
};

void
ExpectBoxAndSeedAgree(const ImageType * image, const FinderType * finder, const Truth & truth)
{
  const auto & box = finder->GetBox();
  long         lower[3] = { 1L << 30, 1L << 30, 1L << 30 }, upper[3] = { -1, -1, -1 };
  unsigned int outside = 0;
  for (const auto & index : truth.voxels)
  {
    ImageType::PointType p;
    image->TransformIndexToPhysicalPoint(index, p);
    if (!box.Contains(itk::PhysicalBox::PointType{ { p[0], p[1], p[2] } }))
    {
      if (outside++ < 5)
      {
        std::cout << "outside the box: voxel " << index << std::endl;
      }
    }
    for (unsigned int d = 0; d < 3; ++d)
    {
      lower[d] = std::min<long>(lower[d], index[d]);
      upper[d] = std::max<long>(upper[d], index[d]);
    }
  }
  const double extent =
    static_cast<double>(upper[0] - lower[0] + 1) * (upper[1] - lower[1] + 1) * (upper[2] - lower[2] + 1);
  const double boxVoxels = VoxelsInBox(image, box);
  std::cout << "cavity voxels outside the box: " << outside << " of " << truth.voxels.size()
            << "; box / cavity extent: " << boxVoxels / extent << std::endl;
  EXPECT_EQ(outside, 0u) << "of " << truth.voxels.size() << " cavity voxels";
  EXPECT_LE(boxVoxels, 3.0 * extent);
  EXPECT_TRUE(truth.insideAtEndDiastole(finder->GetSeedPoint())) << "the seed is not in the cavity at ED";
}
} // namespace

class AcdcFinder : public ::testing::TestWithParam<std::string>
{
};

TEST_P(AcdcFinder, FindsTheBoxAndSeedOfTheExpertsCavity)
{
  if (GetParam() == "absent")
  {
    GTEST_SKIP() << "the ACDC data is not at " << AcdcStudy::Folder() << "; skipped";
  }
  const auto study = AcdcStudy::Study::Load(GetParam());
  const auto finder = Find(study.image);
  ExpectNearTheExpertsFrame(finder->GetReferenceFrame(), study.ed, study.image);
  Truth truth;
  for (const auto & [frame, label] : study.labels)
  {
    for (itk::ImageRegionConstIteratorWithIndex<AcdcStudy::LabelType> it(label, label->GetLargestPossibleRegion());
         !it.IsAtEnd();
         ++it)
    {
      if (it.Get() == AcdcStudy::cavity)
      {
        truth.voxels.push_back({ { it.GetIndex()[0], it.GetIndex()[1], it.GetIndex()[2], 0 } });
      }
    }
  }
  const auto * ed = study.labels.at(study.ed).GetPointer();
  truth.insideAtEndDiastole = [ed](const itk::PhysicalBox::PointType & seed) {
    AcdcStudy::LabelType::IndexType index;
    return ed->TransformPhysicalPointToIndex(seed, index) && ed->GetPixel(index) == AcdcStudy::cavity;
  };
  ExpectBoxAndSeedAgree(study.image, finder, truth);
  ImageType::PointType seed;
  seed.Fill(0.0);
  for (unsigned int d = 0; d < 3; ++d)
  {
    seed[d] = finder->GetSeedPoint()[d];
  }
  const long k = std::lround(study.image->TransformPhysicalPointToContinuousIndex<double>(seed)[2]);
  WritePicture(GetParam(), study.image, finder, SliceContours::LabelBoundary(ed, k, AcdcStudy::cavity));
}

INSTANTIATE_TEST_SUITE_P(Studies, AcdcFinder, ::testing::ValuesIn(AcdcStudy::Studies()));

class SunnybrookFinder : public ::testing::TestWithParam<std::string>
{
};

TEST_P(SunnybrookFinder, FindsTheBoxAndSeedOfTheExpertContours)
{
  const std::string name = GetParam();
  const auto        contours = SunnybrookStudy::Contours(name);
  if (contours.empty())
  {
    GTEST_SKIP() << "the Sunnybrook data is not at " << SunnybrookStudy::Folder(name) << "; skipped";
  }
  const auto        study = SunnybrookStudy::ReadImage(name);
  const ImageType * image = study.GetPointer();
  const auto        finder = Find(image);

  // ED is the phase of the largest contoured area summed over the slices.
  std::map<int, double> area;
  Truth                 truth;
  for (const auto & c : contours)
  {
    double twice = 0.0;
    for (std::size_t i = 0; i < c.points.size(); ++i)
    {
      const auto & a = c.points[i];
      const auto & b = c.points[(i + 1) % c.points.size()];
      twice += a[0] * b[1] - a[1] * b[0];
    }
    area[c.phase] += std::abs(0.5 * twice);
    for (const auto & p : c.points)
    {
      const auto           q = c.Physical(p);
      ImageType::PointType x;
      x.Fill(image->GetOrigin()[3]);
      for (unsigned int d = 0; d < 3; ++d)
      {
        x[d] = q[d];
      }
      const auto           continuous = image->TransformPhysicalPointToContinuousIndex<double>(x);
      ImageType::IndexType index;
      for (unsigned int d = 0; d < 4; ++d)
      {
        index[d] = std::lround(continuous[d]);
      }
      index[3] = 0;
      truth.voxels.push_back(index);
    }
  }
  const int ed = std::max_element(area.begin(), area.end(), [](const auto & a, const auto & b) {
                   return a.second < b.second;
                 })->first;
  ExpectNearTheExpertsFrame(finder->GetReferenceFrame(), ed, image);
  truth.insideAtEndDiastole = [&contours, ed](const itk::PhysicalBox::PointType & seed) {
    // The ED contour whose plane is nearest to the seed, and the seed inside it.
    const SunnybrookStudy::Contour * nearest = nullptr;
    double                           nearestDistance = 1e300;
    for (const auto & c : contours)
    {
      if (c.phase != ed)
      {
        continue;
      }
      double distance = 0.0;
      for (unsigned int d = 0; d < 3; ++d)
      {
        distance += (seed[d] - c.plane.origin[d]) * c.plane.normal[d];
      }
      if (std::abs(distance) < nearestDistance)
      {
        nearestDistance = std::abs(distance);
        nearest = &c;
      }
    }
    const double p[3] = { seed[0], seed[1], seed[2] };
    return nearest &&
           SliceContours::InsideSegments(nearest->plane.ToPlane(p), SliceContours::PolygonSegments(nearest->points));
  };
  ExpectBoxAndSeedAgree(image, finder, truth);
  std::vector<SliceContours::Segment> expert;
  for (const auto & c : contours)
  {
    double distance = 0.0;
    for (unsigned int d = 0; d < 3; ++d)
    {
      distance += (finder->GetSeedPoint()[d] - c.plane.origin[d]) * c.plane.normal[d];
    }
    if (c.phase == ed && std::abs(distance) < 5.0)
    {
      expert = SliceContours::PolygonSegments(c.points);
    }
  }
  WritePicture(name, image, finder, expert);
}

INSTANTIATE_TEST_SUITE_P(Studies, SunnybrookFinder, ::testing::Values("SC-HF-I-1", "SC-HF-I-2"));

namespace {
// A phantom and its truth: the left-ventricular blood at ED (frame 0) and at ES.
struct PhantomCase
{
  std::string name;
  double      noise, bias, blur;
  double      semiAxes[3];
  double      offset[2]; // of the field of view (mm)
};
std::ostream &
operator<<(std::ostream & os, const PhantomCase & c)
{
  return os << c.name;
}

itk::Vector<double, 3>
Vector3(double x, double y, double z)
{
  itk::Vector<double, 3> v;
  v[0] = x;
  v[1] = y;
  v[2] = z;
  return v;
}

itk::CardiacPhantomImageSource::Pointer
Render(const PhantomCase & c)
{
  auto                                     phantom = itk::CardiacPhantomImageSource::New();
  itk::CardiacPhantomImageSource::SizeType size;
  size[0] = 96;
  size[1] = 96;
  size[2] = 14;
  size[3] = 12;
  phantom->SetSize(size);
  phantom->SetPixelSpacing(2.0);
  phantom->SetSliceSpacing(7.0);
  phantom->SetNoiseSigma(c.noise);
  phantom->SetBiasAmplitude(c.bias);
  phantom->SetInPlaneBlurSigma(c.blur);
  phantom->SetFieldOfViewOffset(Vector3(c.offset[0], c.offset[1], 0.0));
  phantom->GetAnatomy()->SetEndocardialSemiAxes(Vector3(c.semiAxes[0], c.semiAxes[1], c.semiAxes[2]));
  return phantom;
}
} // namespace

class PhantomFinder : public ::testing::TestWithParam<PhantomCase>
{
};

TEST_P(PhantomFinder, FindsTheBoxAndSeedOfTheVentricle)
{
  auto phantom = Render(GetParam());
  phantom->Update();
  const ImageType * image = phantom->GetOutput();
  const auto        finder = Find(image);
  EXPECT_EQ(finder->GetReferenceFrame(), 0u);
  const auto * anatomy = phantom->GetAnatomy();
  unsigned int es = 0;
  for (unsigned int f = 0; f < image->GetLargestPossibleRegion().GetSize(3); ++f)
  {
    es = phantom->GetBloodPoolVolume(f) < phantom->GetBloodPoolVolume(es) ? f : es;
  }
  Truth truth;
  auto  region = image->GetLargestPossibleRegion();
  region.SetSize(3, 1);
  for (const unsigned int frame : { 0u, es })
  {
    for (itk::ImageRegionConstIteratorWithIndex<ImageType> it(image, region); !it.IsAtEnd(); ++it)
    {
      ImageType::PointType p;
      image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
      if (anatomy->TissueAt(itk::PhysicalBox::PointType{ { p[0], p[1], p[2] } }, phantom->GetFramePhase(frame)) ==
          itk::CardiacPhantomAnatomy::Tissue::LeftVentricleBlood)
      {
        truth.voxels.push_back(it.GetIndex());
      }
    }
  }
  truth.insideAtEndDiastole = [anatomy](const itk::PhysicalBox::PointType & seed) {
    return anatomy->TissueAt(seed, 0.0) == itk::CardiacPhantomAnatomy::Tissue::LeftVentricleBlood;
  };
  ExpectBoxAndSeedAgree(image, finder, truth);
}

INSTANTIATE_TEST_SUITE_P(
  Phantoms,
  PhantomFinder,
  ::testing::Values(PhantomCase{ "Default", 10.0, 0.15, 0.0, { 25, 21, 40 }, { 0, 0 } },
                    PhantomCase{ "Hard", 22.0, 0.35, 1.2, { 25, 21, 40 }, { 8, -6 } },
                    PhantomCase{ "SmallVentricle", 10.0, 0.15, 0.0, { 20, 18, 34 }, { -10, 12 } }),
  [](const auto & info) { return info.param.name; });

TEST(LeftVentricleFinder, RefusesAStackWhoseFramesAreAllTheSame)
{
  auto phantom = Render(PhantomCase{ "Still", 10.0, 0.15, 0.0, { 25, 21, 40 }, { 0, 0 } });
  phantom->Update();
  ImageType::Pointer still = phantom->GetOutput();
  // Every frame a copy of frame 0.
  const auto size = still->GetLargestPossibleRegion().GetSize();
  const auto voxels = size[0] * size[1] * size[2];
  float *    buffer = still->GetBufferPointer();
  for (itk::SizeValueType t = 1; t < size[3]; ++t)
  {
    std::copy(buffer, buffer + voxels, buffer + t * voxels);
  }
  auto finder = FinderType::New();
  finder->SetInput(still);
  try
  {
    finder->Update();
    FAIL() << "a stack without motion was not refused";
  }
  catch (const itk::ExceptionObject & e)
  {
    std::cout << e.GetDescription() << std::endl;
    EXPECT_NE(std::string(e.GetDescription()).find("frames are all the same"), std::string::npos);
  }
}

TEST(LeftVentricleFinder, RefusesAStackWithoutAHeart)
{
  auto phantom = Render(PhantomCase{ "NoHeart", 10.0, 0.15, 0.0, { 25, 21, 40 }, { 0, 0 } });
  using Tissue = itk::CardiacPhantomImageSource::Tissue;
  const double tissue = phantom->GetTissueIntensity(Tissue::Tissue);
  for (const auto t : { Tissue::Myocardium, Tissue::RightVentricleBlood, Tissue::LeftVentricleBlood })
  {
    phantom->SetTissueIntensity(t, tissue);
  }
  phantom->Update();
  auto finder = FinderType::New();
  finder->SetInput(phantom->GetOutput());
  try
  {
    finder->Update();
    Find(phantom->GetOutput());
    FAIL() << "a stack without a heart was not refused: " << finder->GetBox();
  }
  catch (const itk::ExceptionObject & e)
  {
    std::cout << e.GetDescription() << std::endl;
    EXPECT_NE(std::string(e.GetDescription()).find("give a box"), std::string::npos);
  }
}

TEST(LeftVentricleFinder, PrintSelfNamesItsParameters)
{
  auto               finder = FinderType::New();
  std::ostringstream printed;
  finder->Print(printed);
  for (const char * name : { "HeartScale",
                             "BridgeRadius",
                             "RingWidth",
                             "MinimumRingShare",
                             "MinimumDiameter",
                             "MaximumDiameter",
                             "ChainDistance",
                             "MinimumEmptying",
                             "LeftwardBonus",
                             "Margin",
                             "MinimumConfidence" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }
}
