/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkCardiacPhantomImageSource.h"
#include "itkConnectedThresholdImageFilter.h"
#include "itkExtractImageFilter.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkTriangleMeshMeasures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {
using SourceType = itk::CardiacPhantomImageSource;
using ImageType = SourceType::OutputImageType;
using FrameType = itk::Image<float, 3>;

FrameType::Pointer
ExtractFrame(ImageType * image, unsigned int frame)
{
  using ExtractType = itk::ExtractImageFilter<ImageType, FrameType>;
  auto                  extract = ExtractType::New();
  ImageType::RegionType region = image->GetLargestPossibleRegion();
  region.SetIndex(3, frame);
  region.SetSize(3, 0);
  extract->SetExtractionRegion(region);
  extract->SetInput(image);
  extract->SetDirectionCollapseToSubmatrix();
  extract->Update();
  return extract->GetOutput();
}
} // namespace

TEST(CardiacPhantomAnatomy, MotionIsPeriodicAndInvertible)
{
  auto anatomy = itk::CardiacPhantomAnatomy::New();
  EXPECT_DOUBLE_EQ(anatomy->Contraction(0.0), 0.0);
  EXPECT_NEAR(anatomy->Contraction(1.0), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(anatomy->Contraction(anatomy->GetEndSystolicPhase()), 1.0);
  EXPECT_NEAR(anatomy->Contraction(0.25), anatomy->Contraction(1.25), 1e-12);

  itk::CardiacPhantomAnatomy::PointType reference;
  reference[0] = 13.0;
  reference[1] = -7.0;
  reference[2] = 22.0;
  for (double phase : { 0.0, 0.13, 0.4, 0.77 })
  {
    const auto moved = anatomy->ReferenceToPhase(reference, phase);
    const auto back = anatomy->PhaseToReference(moved, phase);
    EXPECT_LT(back.EuclideanDistanceTo(reference), 1e-9) << "phase " << phase;
  }
  // At end-systole the plane Z = c has turned by the twist angle and shrunk radially.
  const double c = anatomy->GetEndocardialSemiAxes()[2];
  reference[0] = 10.0;
  reference[1] = 0.0;
  reference[2] = c;
  const auto   es = anatomy->ReferenceToPhase(reference, anatomy->GetEndSystolicPhase());
  const double angle = std::atan2(es[1], es[0]) * 180.0 / itk::Math::pi;
  EXPECT_NEAR(angle, anatomy->GetTwistAngle(), 1e-9);
  EXPECT_NEAR(std::hypot(es[0], es[1]), 10.0 * (1.0 - anatomy->GetRadialContraction()), 1e-9);
  EXPECT_NEAR(es[2], c * (1.0 - anatomy->GetLongAxisShortening()), 1e-9);
}

TEST(CardiacPhantomAnatomy, TissueClassesFromInsideOut)
{
  auto anatomy = itk::CardiacPhantomAnatomy::New();
  using Tissue = itk::CardiacPhantomAnatomy::Tissue;
  itk::CardiacPhantomAnatomy::PointType p;
  p.Fill(0.0);
  EXPECT_EQ(anatomy->TissueAt(p, 0.0), Tissue::LeftVentricleBlood);
  p[0] = 25.0 + 4.5; // inside the wall along +x (a = 25, wall 9)
  EXPECT_EQ(anatomy->TissueAt(p, 0.0), Tissue::Myocardium);
  p[0] = -40.0; // beyond the septum, in the right ventricle
  p[1] = -10.0;
  EXPECT_EQ(anatomy->TissueAt(p, 0.0), Tissue::RightVentricleBlood);
  p[0] = 60.0;
  p[1] = 0.0;
  EXPECT_EQ(anatomy->TissueAt(p, 0.0), Tissue::Tissue);
  p[0] = 200.0;
  EXPECT_EQ(anatomy->TissueAt(p, 0.0), Tissue::Air);
  // At end-systole x = 22 mm is past the contracted endocardium (25 * 0.75 = 18.75 mm).
  p[0] = 22.0;
  EXPECT_EQ(anatomy->TissueAt(p, 0.0), Tissue::LeftVentricleBlood);
  EXPECT_EQ(anatomy->TissueAt(p, anatomy->GetEndSystolicPhase()), Tissue::Myocardium);
}

TEST(CardiacPhantomImageSource, AnalyticVolumesMatchTruthMeshesInEveryFrame)
{
  auto source = SourceType::New();
  ASSERT_EQ(source->GetSize()[3], 25u);
  double minVolume = 1e300;
  double maxVolume = 0.0;
  for (unsigned int k = 0; k < source->GetSize()[3]; ++k)
  {
    const auto   mesh = source->GetEndocardialMesh(k);
    const auto   measures = itk::TriangleMeshMeasures::Compute(mesh.GetPointer());
    const double analytic = source->GetBloodPoolVolume(k);
    EXPECT_TRUE(measures.IsClosedOrientedManifold()) << measures;
    EXPECT_EQ(measures.EulerCharacteristic(), 2);
    EXPECT_LT(std::abs(measures.signedVolume - analytic) / analytic, 0.005)
      << "frame " << k << ": mesh " << measures.signedVolume << " analytic " << analytic;
    minVolume = std::min(minVolume, analytic);
    maxVolume = std::max(maxVolume, analytic);
  }
  // The default motion: 25% radial contraction and 12% shortening, EF = 1 - 0.75^2 * 0.88.
  EXPECT_NEAR(1.0 - minVolume / maxVolume, 1.0 - 0.75 * 0.75 * 0.88, 0.02);
  EXPECT_NEAR(maxVolume, 4.0 / 3.0 * itk::Math::pi * 25.0 * 21.0 * 40.0, 1e-6);
}

TEST(CardiacPhantomImageSource, TruthMeshVerticesLieOnTheSurfaceAndInTheBox)
{
  auto         source = SourceType::New();
  const double margin = 4.0;
  const auto   box = source->GetBloodPoolBoundingBox(margin);
  for (unsigned int k : { 0u, 5u, 10u, 17u })
  {
    const auto mesh = source->GetEndocardialMesh(k, 3);
    for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
    {
      ASSERT_LT(std::abs(source->GetEndocardialImplicitValue(it.Value(), k)), 1e-9);
      ASSERT_TRUE(box.Contains(it.Value()));
    }
  }
  // The box is tight: at end-diastole the pool reaches within the margin of its x and z faces.
  const auto mesh = source->GetEndocardialMesh(0, 5);
  double     maxX = -1e300;
  double     maxZ = -1e300;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    maxX = std::max(maxX, it.Value()[0]);
    maxZ = std::max(maxZ, it.Value()[2]);
  }
  EXPECT_NEAR(box.GetUpper()[0] - maxX, margin, 0.05);
  EXPECT_NEAR(box.GetUpper()[2] - maxZ, margin, 0.05);
}

TEST(CardiacPhantomImageSource, OutputInformationIsThePapersAcquisition)
{
  auto source = SourceType::New();
  source->UpdateOutputInformation();
  const auto * image = source->GetOutput();
  const auto   size = image->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[0], 156u);
  EXPECT_EQ(size[1], 192u);
  EXPECT_EQ(size[2], 25u);
  EXPECT_EQ(size[3], 25u);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[0], 1.67);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[1], 1.67);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[2], 5.0);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[3], 0.04);
  // The field of view is centred on the anatomy's centre plus the offset.
  ImageType::IndexType last;
  for (unsigned int d = 0; d < 4; ++d)
  {
    last[d] = static_cast<ImageType::IndexValueType>(size[d] - 1);
  }
  ImageType::PointType end;
  image->TransformIndexToPhysicalPoint(last, end);
  for (unsigned int d = 0; d < 3; ++d)
  {
    EXPECT_NEAR(0.5 * (image->GetOrigin()[d] + end[d]), source->GetFieldOfViewOffset()[d], 1e-9);
  }
}

TEST(CardiacPhantomImageSource, VoxelisedBloodPoolMatchesAnalyticVolumeAtEndDiastoleAndEndSystole)
{
  auto source = SourceType::New();
  auto size = source->GetSize();
  size[3] = 5; // frames at phases 0, 0.2, 0.4 (end-systole), ...: the same anatomy, less work
  source->SetSize(size);
  source->SetNoiseSigma(0.0);
  source->SetBiasAmplitude(0.0);
  source->Update();
  ASSERT_EQ(source->GetEndSystolicFrame(), 2u);

  using Tissue = SourceType::Tissue;
  const double mid =
    0.5 * (source->GetTissueIntensity(Tissue::LeftVentricleBlood) + source->GetTissueIntensity(Tissue::Myocardium));
  for (unsigned int k : { 0u, 2u })
  {
    auto frame = ExtractFrame(source->GetOutput(), k);
    // The blood pool is the bright component at the centre; the right ventricle is bright too but lies
    // beyond the septum.
    using ConnectedType = itk::ConnectedThresholdImageFilter<FrameType, FrameType>;
    auto                 connected = ConnectedType::New();
    FrameType::IndexType seed;
    FrameType::PointType centre;
    for (unsigned int d = 0; d < 3; ++d)
    {
      centre[d] = source->GetAnatomy()->GetCenter()[d];
    }
    ASSERT_TRUE(frame->TransformPhysicalPointToIndex(centre, seed));
    connected->SetInput(frame);
    connected->SetSeed(seed);
    connected->SetLower(static_cast<float>(mid));
    connected->SetUpper(1e9f);
    connected->SetReplaceValue(1.0f);
    connected->Update();
    double                                   count = 0.0;
    itk::ImageRegionConstIterator<FrameType> it(connected->GetOutput(),
                                                connected->GetOutput()->GetLargestPossibleRegion());
    for (; !it.IsAtEnd(); ++it)
    {
      count += it.Get() > 0.5f ? 1.0 : 0.0;
    }
    const auto & s = frame->GetSpacing();
    const double voxelised = count * s[0] * s[1] * s[2];
    const double analytic = source->GetBloodPoolVolume(k);
    EXPECT_LT(std::abs(voxelised - analytic) / analytic, 0.03)
      << "frame " << k << ": voxelised " << voxelised << " analytic " << analytic;
  }
}

TEST(CardiacPhantomImageSource, SameSeedSameImageOtherSeedOtherNoise)
{
  auto make = [](std::uint32_t seed) {
    auto                 source = SourceType::New();
    SourceType::SizeType size;
    size[0] = 48;
    size[1] = 48;
    size[2] = 6;
    size[3] = 3;
    source->SetSize(size);
    source->SetPixelSpacing(3.0);
    source->SetSeed(seed);
    source->Update();
    ImageType::Pointer image = source->GetOutput();
    image->DisconnectPipeline();
    return image;
  };
  const auto        a = make(7);
  const auto        b = make(7);
  const auto        c = make(8);
  const std::size_t n = a->GetPixelContainer()->Size();
  std::size_t       equalAB = 0;
  std::size_t       equalAC = 0;
  double            meanAbsDifference = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    equalAB += a->GetBufferPointer()[i] == b->GetBufferPointer()[i];
    equalAC += a->GetBufferPointer()[i] == c->GetBufferPointer()[i];
    meanAbsDifference += std::abs(a->GetBufferPointer()[i] - c->GetBufferPointer()[i]);
  }
  meanAbsDifference /= n;
  EXPECT_EQ(equalAB, n);
  EXPECT_LT(equalAC, n / 100);
  // Two independent Rician draws differ by about sigma * 2 / sqrt(pi) ~ 11 grey values at sigma 10.
  EXPECT_GT(meanAbsDifference, 5.0);
  EXPECT_LT(meanAbsDifference, 20.0);
}

TEST(CardiacPhantomImageSource, ResultDoesNotDependOnTheNumberOfThreads)
{
  auto make = [](unsigned int workUnits) {
    auto                 source = SourceType::New();
    SourceType::SizeType size;
    size[0] = 40;
    size[1] = 40;
    size[2] = 8;
    size[3] = 4;
    source->SetSize(size);
    source->SetPixelSpacing(3.0);
    source->SetNumberOfWorkUnits(workUnits);
    source->Update();
    ImageType::Pointer image = source->GetOutput();
    image->DisconnectPipeline();
    return image;
  };
  const auto        one = make(1);
  const auto        two = make(2);
  const std::size_t n = one->GetPixelContainer()->Size();
  for (std::size_t i = 0; i < n; ++i)
  {
    ASSERT_EQ(one->GetBufferPointer()[i], two->GetBufferPointer()[i]) << "voxel " << i;
  }
}

TEST(CardiacPhantomImageSource, BadParametersRaiseClearErrors)
{
  auto                 source = SourceType::New();
  SourceType::SizeType size = source->GetSize();
  size[3] = 0;
  try
  {
    source->SetSize(size);
    FAIL() << "a size with no frames was accepted";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("at least 2 x 2 x 1 x 1"), std::string::npos) << e.GetDescription();
  }
  EXPECT_THROW(source->GetBloodPoolVolume(25), itk::ExceptionObject);
  EXPECT_THROW(source->SetAnatomy(nullptr), itk::ExceptionObject);
  auto                                   anatomy = itk::CardiacPhantomAnatomy::New();
  itk::CardiacPhantomAnatomy::VectorType axes;
  axes.Fill(10.0);
  axes[1] = 0.0;
  EXPECT_THROW(anatomy->SetEndocardialSemiAxes(axes), itk::ExceptionObject);
}

TEST(CardiacPhantomImageSource, AReceiveCoilScalesEachVoxelByTheLoopsOnAxisFieldAtItsDepth)
{
  auto plain = SourceType::New();
  auto size = plain->GetSize();
  size[0] = 64;
  size[1] = 64;
  size[2] = 6;
  size[3] = 2;
  auto configure = [&](SourceType * source) {
    source->SetSize(size);
    source->SetNoiseSigma(0.0);
    source->SetBiasAmplitude(0.0);
  };
  configure(plain);
  plain->Update();
  auto coil = SourceType::New();
  configure(coil);
  SourceType::VectorType direction;
  direction[0] = 0.0;
  direction[1] = -2.0; // normalised by the source
  direction[2] = 0.0;
  coil->SetReceiveCoilDirection(direction);
  coil->SetReceiveCoilDistance(50.0);
  coil->SetReceiveCoilRadius(40.0);
  coil->Update();

  const auto & center = coil->GetAnatomy()->GetCenter();
  auto         at = [&](double dy) {
    SourceType::PointType p = center;
    p[1] += dy;
    p[0] += 7.0; // along the coil's plane: the same depth
    return coil->GetReceiveCoilSensitivity(p);
  };
  auto field = [](double depth) { return std::pow(1.0 + (depth / 40.0) * (depth / 40.0), -1.5); };
  EXPECT_NEAR(at(0.0), 1.0, 1e-12);
  EXPECT_NEAR(at(-30.0), field(20.0) / field(50.0), 1e-12) << "30 mm nearer the coil";
  EXPECT_NEAR(at(30.0), field(80.0) / field(50.0), 1e-12) << "30 mm farther";
  EXPECT_NEAR(at(-70.0), field(0.0) / field(50.0), 1e-12) << "beyond the coil's plane: counted at the plane";
  EXPECT_GT(at(-30.0), 2.0);
  EXPECT_LT(at(30.0), 0.6);
  EXPECT_DOUBLE_EQ(plain->GetReceiveCoilSensitivity(center), 1.0) << "no coil by default";

  // The rendered image is the coil-free one times the sensitivity at each voxel's centre.
  const ImageType * withCoil = coil->GetOutput();
  const ImageType * without = plain->GetOutput();
  double            worst = 0.0;
  for (itk::ImageRegionConstIteratorWithIndex<ImageType> it(withCoil, withCoil->GetLargestPossibleRegion());
       !it.IsAtEnd();
       ++it)
  {
    ImageType::PointType p4;
    withCoil->TransformIndexToPhysicalPoint(it.GetIndex(), p4);
    SourceType::PointType p;
    for (unsigned int d = 0; d < 3; ++d)
    {
      p[d] = p4[d];
    }
    const double expected = without->GetPixel(it.GetIndex()) * coil->GetReceiveCoilSensitivity(p);
    worst = std::max(worst, std::abs(it.Get() - expected) / std::max(1.0, expected));
  }
  EXPECT_LT(worst, 1e-5);

  direction.Fill(0.0);
  coil->SetReceiveCoilDirection(direction);
  try
  {
    coil->Update();
    FAIL() << "a zero coil direction was accepted";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("nonzero vector"), std::string::npos) << e.GetDescription();
  }
}
