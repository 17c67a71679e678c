/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The whole method on the phantom with its default noise, bias and thick slices: one mesh per frame
// against the analytic surface of that frame.
#include "DynamicSurfaceTestPhantom.h"
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkMeshPolyDataBridge.h"
#include "itkMeshSliceCut.h"
#include "itkMeshSurfaceDistance.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkImageRegionIterator.h"
#include "itkImageRegionIteratorWithIndex.h"
#include "itkTriangleMeshMeasures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <array>
#include <map>
#include <vector>

namespace {
using SourceType = itk::CardiacPhantomImageSource;
using FilterType = itk::DynamicSurfaceReconstructionFilter;

// Triangles whose normal points into the true blood pool: the implicit function's gradient, by
// central differences at the triangle's centroid, against the triangle's normal.
unsigned int
InvertedTriangles(const FilterType::MeshType * mesh, const SourceType * phantom, unsigned int frame)
{
  unsigned int inverted = 0;
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    std::array<FilterType::MeshType::PointType, 3> p;
    unsigned int                                   k = 0;
    for (auto id = it.Value()->PointIdsBegin(); id != it.Value()->PointIdsEnd(); ++id)
    {
      p[k++] = mesh->GetPoint(*id);
    }
    const auto            u = p[1] - p[0];
    const auto            v = p[2] - p[0];
    const double          n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    SourceType::PointType c;
    for (unsigned int d = 0; d < 3; ++d)
    {
      c[d] = (p[0][d] + p[1][d] + p[2][d]) / 3.0;
    }
    double along = 0.0;
    for (unsigned int d = 0; d < 3; ++d)
    {
      SourceType::PointType a = c, b = c;
      a[d] -= 0.01;
      b[d] += 0.01;
      along += n[d] * (phantom->GetEndocardialImplicitValue(b, frame) - phantom->GetEndocardialImplicitValue(a, frame));
    }
    inverted += along <= 0.0;
  }
  return inverted;
}

// A copy of the image with each voxel's grey value times gain(its index).
FilterType::ImageType::Pointer
ScaledCopy(const FilterType::ImageType *                                           image,
           const std::function<double(const FilterType::ImageType::IndexType &)> & gain)
{
  auto copy = FilterType::ImageType::New();
  copy->CopyInformation(image);
  copy->SetRegions(image->GetLargestPossibleRegion());
  copy->Allocate();
  itk::ImageRegionConstIteratorWithIndex<FilterType::ImageType> in(image, image->GetLargestPossibleRegion());
  itk::ImageRegionIterator<FilterType::ImageType>               out(copy, copy->GetLargestPossibleRegion());
  for (; !in.IsAtEnd(); ++in, ++out)
  {
    out.Set(static_cast<float>(in.Get() * gain(in.GetIndex())));
  }
  return copy;
}

// A copy of the image whose voxel at each index is the image's at source(index).
FilterType::ImageType::Pointer
RemappedCopy(const FilterType::ImageType *                                                                     image,
             const std::function<FilterType::ImageType::IndexType(const FilterType::ImageType::IndexType &)> & source)
{
  auto copy = FilterType::ImageType::New();
  copy->CopyInformation(image);
  copy->SetRegions(image->GetLargestPossibleRegion());
  copy->Allocate();
  for (itk::ImageRegionIteratorWithIndex<FilterType::ImageType> it(copy, copy->GetLargestPossibleRegion());
       !it.IsAtEnd();
       ++it)
  {
    it.Set(image->GetPixel(source(it.GetIndex())));
  }
  return copy;
}

// The composite on a small phantom's image, fast: tau 60, no slice enrichment, 3 mm edges; the box given, or
// found where `box` is null; configure, where given, sets more before the run.
FilterType::Pointer
CoarseRun(const FilterType::ImageType *             input,
          const itk::PhysicalBox *                  box,
          const std::function<void(FilterType *)> & configure = nullptr)
{
  auto filter = FilterType::New();
  filter->SetInput(input);
  filter->SetStepThreshold(60.0);
  if (box != nullptr)
  {
    filter->SetBoundingBox(*box);
  }
  filter->SetSliceEnrichment(FilterType::SliceEnrichmentEnum::Off);
  filter->SetTargetEdgeLength(3.0);
  if (configure)
  {
    configure(filter);
  }
  filter->Update();
  return filter;
}
} // namespace

// What the phantom run is held to: the paper's pipeline (every boundary in the box), and the seeded blood pool
// (the default), measured here: +0.8 to +2.2% volume in 24 frames, 5.1% in the last, where a few triangles
// turn (9) and the cycle closes to 0.51 mm. Since session 36 the cavity's edge lies 0.2 of the way from the wall to
// the blood (from 0.25), measured per sector: the experts' convention on the real studies, outside the phantom's
// 50% edge (it has no trabecular layer), and its volumes run +4.0 to +6.7% (with 0.25, +2.3 to +4.7%). Since
// session 38 (FillTransientLoss) the apical slice the pool lost at end-systole (frames 10-11: its centre 1.2 mm
// inside the analytic tip, which holds a cross-section of 5 mm radius there) is filled: those frames' volumes rise
// to +7.0%.
struct PhantomBounds
{
  bool         seededBloodPool;
  double       maximumVolumeError;
  unsigned int maximumInvertedTriangles;
  double       maximumCycleClosure;
};

class PhantomRun : public ::testing::TestWithParam<PhantomBounds>
{
};

TEST_P(PhantomRun, EveryFrameAccurateClosedAndRegular)
{
  const PhantomBounds bounds = GetParam();
  auto                phantom = SourceType::New();
  phantom->Update();
  auto filter = FilterType::New();
  filter->SetSeededBloodPool(bounds.seededBloodPool);
  filter->SetInput(phantom->GetOutput());
  filter->SetStepThreshold(60.0);
  filter->SetBoundingBox(phantom->GetBloodPoolBoundingBox(4.0));
  filter->Update();
  for (const auto & stage : filter->GetStageTimes())
  {
    std::cout << "stage " << stage.first << ": " << stage.second << " s" << std::endl;
  }

  const unsigned int frames = phantom->GetSize()[3];
  ASSERT_EQ(filter->GetNumberOfFrames(), frames);
  double worstMean = 0.0, worstHausdorff = 0.0, worstVolume = 0.0;
  for (unsigned int f = 0; f < frames; ++f)
  {
    const auto * mesh = filter->GetOutput(f);
    const auto   measures = itk::TriangleMeshMeasures::Compute(mesh);
    const auto   truth = phantom->GetEndocardialMesh(f);
    const auto   distance = itk::MeshSurfaceDistance::Compute(mesh, truth.GetPointer());
    const double analytic = phantom->GetBloodPoolVolume(f);
    const double volumeError = (measures.signedVolume - analytic) / analytic;
    std::cout << "frame " << f << ": " << distance << "; volume error " << 100.0 * volumeError << "%; "
              << measures.numberOfPoints << " vertices; repaired " << filter->GetTracker()->GetRepairedTriangles()[f]
              << std::endl;
    EXPECT_TRUE(measures.IsClosedOrientedManifold()) << "frame " << f << ": " << measures;
    EXPECT_EQ(measures.EulerCharacteristic(), 2) << "frame " << f;
    EXPECT_LE(InvertedTriangles(mesh, phantom, f), bounds.maximumInvertedTriangles) << "frame " << f;
    EXPECT_LT(distance.meanSymmetric, 0.6) << "frame " << f;
    EXPECT_LT(distance.hausdorff95, 2.0) << "frame " << f;
    EXPECT_LT(std::abs(volumeError), bounds.maximumVolumeError) << "frame " << f;
    worstMean = std::max(worstMean, distance.meanSymmetric);
    worstHausdorff = std::max(worstHausdorff, distance.hausdorff95);
    worstVolume = std::max(worstVolume, std::abs(volumeError));
  }
  const double trueEF = phantom->GetEjectionFraction();
  std::cout << "worst frame: mean " << worstMean << " mm, 95% Hausdorff " << worstHausdorff << " mm, volume "
            << 100.0 * worstVolume << "%; EF " << 100.0 * filter->GetEjectionFraction() << "% (truth " << 100.0 * trueEF
            << "%); ED frame " << filter->GetEndDiastolicFrame() << ", ES frame " << filter->GetEndSystolicFrame()
            << "; cycle closure " << filter->GetTracker()->GetCycleClosureDistance() << " mm" << std::endl;
  EXPECT_LT(std::abs(filter->GetEjectionFraction() - trueEF), 0.03);
  // The result's own checks (positive volumes; with the pool, each mesh within a quarter of its pool's volume).
  EXPECT_TRUE(filter->GetWarnings().empty()) << filter->GetWarnings().front();
  if (GetParam().seededBloodPool)
  {
    ASSERT_EQ(filter->GetPoolVolumes().size(), filter->GetVolumes().size());
    // Every frame's mesh lies on its pool: within two pixels of it everywhere.
    ASSERT_EQ(filter->GetMeshBeyondPool().size(), filter->GetVolumes().size());
    for (unsigned int f = 0; f < frames; ++f)
    {
      EXPECT_EQ(filter->GetMeshBeyondPool()[f].areaShare, 0.0) << "frame " << f;
      EXPECT_LT(filter->GetMeshBeyondPool()[f].maximum, 2.0 * phantom->GetOutput()->GetSpacing()[0]) << "frame " << f;
    }
  }
  else
  {
    EXPECT_TRUE(filter->GetMeshBeyondPool().empty());
  }
  EXPECT_EQ(filter->GetEndSystolicFrame(), phantom->GetEndSystolicFrame());

  const auto last = itk::TriangleMeshMeasures::Compute(filter->GetOutput(frames - 1));
  std::cout << "last frame: " << last << std::endl;
  EXPECT_LT(last.SmallAngleFraction(), 0.05);
  EXPECT_GE(last.ValenceSixFraction(), 0.6);
  EXPECT_GE(filter->GetTracker()->GetCycleClosureDistance(), 0.0);
  EXPECT_LT(filter->GetTracker()->GetCycleClosureDistance(), bounds.maximumCycleClosure);
}

INSTANTIATE_TEST_SUITE_P(Pipelines,
                         PhantomRun,
                         ::testing::Values(PhantomBounds{ false, 0.04, 0, 0.5 }, PhantomBounds{ true, 0.075, 10, 0.6 }),
                         [](const ::testing::TestParamInfo<PhantomBounds> & p) {
                           return p.param.seededBloodPool ? "SeededBloodPool" : "WholeBox";
                         });

TEST(DynamicSurfaceReconstructionFilter, SameMeshesForOneAndTwoThreads)
{
  // Coarser and shorter than the default, for time; ten frames keep the motion between frames small
  // against the kernel (with five, the 4-D fits straddle surfaces 3 mm apart and the first mesh fails).
  const auto phantom = RenderedPhantom(64, 64, 20, 10, 2.5, 5.0);
  const auto size = phantom->GetSize();
  auto       run = [&](unsigned int threads) {
    auto filter = FilterType::New();
    filter->SetInput(phantom->GetOutput());
    filter->SetStepThreshold(60.0);
    filter->SetBoundingBox(phantom->GetBloodPoolBoundingBox(4.0));
    filter->SetNumberOfWorkUnits(threads);
    // Enrichment on (5 mm over 2.5 mm pixels is exactly the automatic limit), optical flow: every stage
    // of the chain runs under both thread counts.
    filter->SetSliceEnrichment(FilterType::SliceEnrichmentEnum::On);
    filter->SetSliceInterpolation(FilterType::SliceInterpolationEnum::OpticalFlow);
    filter->Update();
    EXPECT_EQ(filter->GetInsertedSlices(), 1u);
    for (const auto & stage : filter->GetStageTimes())
    {
      std::cout << threads << " thread(s), " << stage.first << ": " << stage.second << " s" << std::endl;
    }
    std::cout << "simplification: " << filter->GetSimplification() << std::endl;
    return filter;
  };
  const auto one = run(1);
  const auto two = run(2);
  for (unsigned int f = 0; f < size[3]; ++f)
  {
    const auto * a = one->GetOutput(f);
    const auto * b = two->GetOutput(f);
    ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints()) << "frame " << f;
    ASSERT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells()) << "frame " << f;
    for (itk::IdentifierType i = 0; i < a->GetNumberOfPoints(); ++i)
    {
      ASSERT_EQ(a->GetPoint(i), b->GetPoint(i)) << "frame " << f << ", point " << i;
    }
  }
  EXPECT_EQ(one->GetEjectionFraction(), two->GetEjectionFraction());
}

TEST(DynamicSurfaceReconstructionFilter, WithoutABoxFindsTheVentricleAndMatchesTheRunWithTheTruthsBox)
{
  const auto phantom = RenderedPhantom(64, 64, 20, 10, 2.5, 5.0);
  const auto box = phantom->GetBloodPoolBoundingBox(4.0);
  const auto found = CoarseRun(phantom->GetOutput(), nullptr);
  const auto given = CoarseRun(phantom->GetOutput(), &box);
  EXPECT_TRUE(found->GetFindsBoundingBox());
  EXPECT_FALSE(given->GetFindsBoundingBox());
  EXPECT_GE(found->GetFinderConfidence(), 0.55);
  std::cout << "found box " << found->GetBoundingBox() << ", seed " << found->GetSeedPoint() << std::endl;
  const auto * anatomy = phantom->GetAnatomy();
  EXPECT_EQ(anatomy->TissueAt(found->GetSeedPoint(), 0.0), itk::CardiacPhantomAnatomy::Tissue::LeftVentricleBlood);
  EXPECT_TRUE(found->GetWarnings().empty()) << found->GetWarnings().front();
  for (unsigned int f = 0; f < phantom->GetSize()[3]; ++f)
  {
    EXPECT_NEAR(found->GetVolumes()[f], given->GetVolumes()[f], 0.02 * given->GetVolumes()[f]) << "frame " << f;
  }
}

TEST(DynamicSurfaceReconstructionFilter, AVentricleThatDoesNotEmptyIsFlagged)
{
  // A phantom whose ventricle neither contracts nor shortens: EF about 0, which a beating heart's left ventricle
  // never has; the result must say that its EF is not a measurement.
  auto                                     phantom = itk::CardiacPhantomImageSource::New();
  itk::CardiacPhantomImageSource::SizeType size;
  size[0] = 64;
  size[1] = 64;
  size[2] = 20;
  size[3] = 10;
  phantom->SetSize(size);
  phantom->SetPixelSpacing(2.5);
  phantom->GetAnatomy()->SetRadialContraction(0.0);
  phantom->GetAnatomy()->SetLongAxisShortening(0.0);
  phantom->Update();
  auto filter = FilterType::New();
  filter->SetInput(phantom->GetOutput());
  filter->SetStepThreshold(60.0);
  filter->SetBoundingBox(phantom->GetBloodPoolBoundingBox(4.0));
  filter->SetSliceEnrichment(FilterType::SliceEnrichmentEnum::Off);
  filter->SetTargetEdgeLength(3.0);
  filter->Update();
  std::cout << "EF " << filter->GetEjectionFraction() << std::endl;
  ASSERT_EQ(filter->GetWarnings().size(), 1u)
    << (filter->GetWarnings().empty() ? std::string("no warning") : filter->GetWarnings().front());
  EXPECT_NE(filter->GetWarnings()[0].find("outside 5-85%"), std::string::npos) << filter->GetWarnings()[0];
}

TEST(DynamicSurfaceReconstructionFilter, AnEndOfThePoolLostForTwoFramesIsFilledAndTheMeshFollowsIt)
{
  // At end-systole the base descends through the top slices, and a pool can lose them for a frame or two and take
  // them back (SC-HF-I-1 with its box moved by -j: slices 10-11 at frames 7-8; ACDC patient064's apex in frames
  // 13-15). The phantom's top six slices (30 mm) are darkened below the split in frames 4 and 5.
  const auto phantom = RenderedPhantom(64, 64, 20, 10, 2.5, 5.0);
  auto       image = FilterType::ImageType::New();
  image->Graft(phantom->GetOutput());
  FilterType::ImageType::PointType corner;
  corner.Fill(0.0);
  for (unsigned int d = 0; d < 3; ++d)
  {
    corner[d] = phantom->GetBloodPoolBoundingBox(0.0).GetUpper()[d];
  }
  itk::ContinuousIndex<double, 4> top;
  image->TransformPhysicalPointToContinuousIndex(corner, top);
  const double firstDark = std::floor(top[2]) - 5.0;
  const auto   lost = ScaledCopy(image, [firstDark](const FilterType::ImageType::IndexType & index) {
    return (index[3] == 4 || index[3] == 5) && static_cast<double>(index[2]) >= firstDark ? 0.3 : 1.0;
  });
  const auto   box = phantom->GetBloodPoolBoundingBox(4.0);
  const auto   steady = CoarseRun(image, &box);
  const auto   unfilled = CoarseRun(lost, &box, [](FilterType * f) { f->FillTransientLossOff(); });
  const auto   filled = CoarseRun(lost, &box);
  const auto   frames = steady->GetVolumes().size();
  for (std::size_t f = 0; f < frames; ++f)
  {
    std::cout << "frame " << f << ": pool " << filled->GetPoolVolumes()[f] / 1000.0 << " ml (unfilled "
              << unfilled->GetPoolVolumes()[f] / 1000.0 << ", steady " << steady->GetPoolVolumes()[f] / 1000.0
              << "), mesh " << filled->GetVolumes()[f] / 1000.0 << " ml (unfilled "
              << unfilled->GetVolumes()[f] / 1000.0 << ", steady " << steady->GetVolumes()[f] / 1000.0 << ")\n";
  }
  std::cout << "EF " << filled->GetEjectionFraction() << " (unfilled " << unfilled->GetEjectionFraction() << ", steady "
            << steady->GetEjectionFraction() << ")\n";
  EXPECT_TRUE(steady->GetWarnings().empty()) << steady->GetWarnings().front();
  EXPECT_TRUE(steady->GetTransientLoss().empty());
  // Without the fill the pool lets the slices go in frames 4-5 and takes them back from frame 6; the tracked mesh
  // follows it down and does not come all the way back (6-12% short from frame 6: the 4-D surface's projections do
  // not reach an end that moved by several slices; docs/ACCURACY.md, session 37). Its frame 4 lay over the slices
  // the pool let go before it was pulled onto the pool: flagged, and with it the volumes and the ejection fraction.
  for (const std::size_t f : { 4, 5 })
  {
    EXPECT_LT(unfilled->GetPoolVolumes()[f], 0.8 * steady->GetPoolVolumes()[f]) << "frame " << f << " lost no slice";
  }
  EXPECT_TRUE(unfilled->GetTransientLoss().empty());
  ASSERT_FALSE(unfilled->GetWarnings().empty());
  EXPECT_NE(unfilled->GetWarnings()[0].find("frame 4:"), std::string::npos) << unfilled->GetWarnings()[0];
  // Filled: the darkened slices the pools of frames 3 and 6 both hold (five of the six: the top one lies above the
  // base in one of them), in frames 4-5, with what those pools both hold there.
  for (const auto & run : filled->GetTransientLoss())
  {
    std::cout << "filled slice " << run.slice << ", frames " << run.firstFrame << "-" << run.firstFrame + run.frames - 1
              << ": " << run.filledVoxels << " voxels\n";
  }
  ASSERT_EQ(filled->GetTransientLoss().size(), 5u);
  for (const auto & run : filled->GetTransientLoss())
  {
    EXPECT_GE(static_cast<double>(run.slice), firstDark) << "a darkened slice";
    EXPECT_EQ(run.firstFrame, 4u) << "slice " << run.slice;
    EXPECT_EQ(run.frames, 2u) << "slice " << run.slice;
    EXPECT_GT(run.filledVoxels, 0u) << "slice " << run.slice;
  }
  // Around end-systole frames 3 and 6 both hold more than frames 4-5: there the filled pool lies 2.6% over the
  // steady one, the mesh 3.2% (EF 41.8% against 43.6%). Elsewhere the mesh is the steady one's within 0.6%.
  for (std::size_t f = 0; f < frames; ++f)
  {
    const bool run = f == 4 || f == 5;
    EXPECT_NEAR(
      filled->GetPoolVolumes()[f], steady->GetPoolVolumes()[f], (run ? 0.03 : 1e-9) * steady->GetPoolVolumes()[f])
      << "frame " << f;
    EXPECT_NEAR(filled->GetVolumes()[f], steady->GetVolumes()[f], (run ? 0.04 : 0.01) * steady->GetVolumes()[f])
      << "frame " << f;
  }
  EXPECT_TRUE(filled->GetWarnings().empty()) << filled->GetWarnings().front();
  EXPECT_NEAR(filled->GetEjectionFraction(), steady->GetEjectionFraction(), 0.025);
}

TEST(DynamicSurfaceReconstructionFilter, ACineThatStartsInSystoleIsMeshedFirstWhereItsPoolReachesEverySlice)
{
  // The same phantom cine started at end-systole: frame f of it is frame (f + shift) mod N of the cine as rendered
  // (which starts at end-diastole). The pool's component is chosen at frame 0 in both. The base descends through
  // the top slices in systole, so the end-systolic pool misses slices that others reach: the first mesh is built at
  // the largest pool that reaches them all, and the two runs mesh the same heart at the same moment first.
  const auto         phantom = RenderedPhantom(64, 64, 20, 10, 2.5, 5.0);
  const unsigned int shift = phantom->GetEndSystolicFrame();
  const auto         size = phantom->GetOutput()->GetLargestPossibleRegion().GetSize();
  const auto         frames = static_cast<unsigned int>(size[3]);
  auto               image = FilterType::ImageType::New();
  image->Graft(phantom->GetOutput());
  const auto started = RemappedCopy(image, [&](FilterType::ImageType::IndexType index) {
    index[3] = (index[3] + shift) % frames;
    return index;
  });
  const auto box = phantom->GetBloodPoolBoundingBox(4.0);
  const auto asRendered = CoarseRun(image, &box);
  const auto inSystole = CoarseRun(started, &box);
  EXPECT_EQ(asRendered->GetFirstMeshFrame(), 0u) << "the rendered cine starts at its largest pool";
  EXPECT_EQ(inSystole->GetFirstMeshFrame(), (frames - shift) % frames) << "the first mesh at end-diastole";
  for (unsigned int f = 0; f < frames; ++f)
  {
    const unsigned int same = (f + shift) % frames;
    EXPECT_NEAR(inSystole->GetVolumes()[f], asRendered->GetVolumes()[same], 0.005 * asRendered->GetVolumes()[same])
      << "frame " << f << " (frame " << same << " as rendered)";
  }
  EXPECT_EQ(inSystole->GetEndDiastolicFrame(), (asRendered->GetEndDiastolicFrame() + frames - shift) % frames);
  EXPECT_EQ(inSystole->GetEndSystolicFrame(), (asRendered->GetEndSystolicFrame() + frames - shift) % frames);
  EXPECT_TRUE(inSystole->GetWarnings().empty()) << inSystole->GetWarnings().front();

  // Without it the first mesh is built at frame 0, the end-systolic one.
  const auto atReference =
    CoarseRun(started, &box, [](FilterType * f) { f->FirstMeshWherePoolReachesEverySliceOff(); });
  EXPECT_EQ(atReference->GetFirstMeshFrame(), 0u);
  std::cout << "EF as rendered " << asRendered->GetEjectionFraction() << ", started in systole "
            << inSystole->GetEjectionFraction() << ", meshed first at frame 0 " << atReference->GetEjectionFraction()
            << "\n";
}

TEST(DynamicSurfaceReconstructionFilter, SlicesShiftedBetweenBreathHoldsAreAlignedAndTheMeshesCutThemAsAcquired)
{
  // Two slices of the phantom moved in-plane in every frame, as breath-holds that left the heart elsewhere: the run
  // finds their moves, meshes the aligned stack as it meshes the phantom, and moves the meshes back, so that they
  // cut those slices where their blood lies.
  const auto phantom = RenderedPhantom(64, 64, 20, 10, 2.5, 5.0);
  auto       image = FilterType::ImageType::New();
  image->Graft(phantom->GetOutput());
  const std::map<long, std::array<long, 2>> moves = { { 8, { 3, -2 } }, { 12, { -2, 2 } } };
  const auto                                lower = image->GetLargestPossibleRegion().GetIndex();
  const auto                                upper = image->GetLargestPossibleRegion().GetUpperIndex();
  const auto                                shifted = RemappedCopy(image, [&](FilterType::ImageType::IndexType from) {
    const auto move = moves.find(from[2]);
    if (move != moves.end())
    {
      for (unsigned int d = 0; d < 2; ++d)
      {
        from[d] = std::clamp(from[d] - move->second[d], lower[d], upper[d]);
      }
    }
    return from;
  });
  const auto                                box = phantom->GetBloodPoolBoundingBox(4.0);
  const auto                                steady = CoarseRun(image, &box);
  const auto                                moved = CoarseRun(shifted, &box);
  ASSERT_FALSE(steady->GetSliceOffsets().empty());
  for (std::size_t z = 0; z < moved->GetSliceOffsets().size(); ++z)
  {
    const auto move = moves.find(static_cast<long>(z));
    for (unsigned int d = 0; d < 2; ++d)
    {
      EXPECT_EQ(steady->GetSliceOffsets()[z][d], 0) << "slice " << z << ": the phantom's centres lie on a line";
      EXPECT_EQ(moved->GetSliceOffsets()[z][d], move == moves.end() ? 0 : move->second[d]) << "slice " << z;
    }
  }
  // Where the meshes cut a moved slice's plane (the mean of the cut's segment ends), against the steady run's.
  const auto cutCentre = [&](FilterType * run, unsigned int frame, long slice) {
    const auto segments =
      itk::MeshSliceCut::Compute(image.GetPointer(), slice, itk::TriangleMeshToPolyData(run->GetOutput(frame)).Get());
    std::array<double, 2> sum{ 0.0, 0.0 };
    for (const auto & segment : segments)
    {
      for (const auto & end : segment)
      {
        sum[0] += end[0];
        sum[1] += end[1];
      }
    }
    const double ends = 2.0 * static_cast<double>(segments.size());
    return std::array<double, 2>{ sum[0] / ends, sum[1] / ends }; // pixels: column, row
  };
  const auto & spacing = image->GetSpacing();
  for (unsigned int f = 0; f < steady->GetVolumes().size(); ++f)
  {
    EXPECT_NEAR(moved->GetVolumes()[f], steady->GetVolumes()[f], 0.01 * steady->GetVolumes()[f]) << "frame " << f;
    for (const auto & [slice, move] : moves)
    {
      const auto a = cutCentre(steady, f, slice);
      const auto b = cutCentre(moved, f, slice);
      // Within a tenth of the move and 0.2 mm: this run's 3 mm edges span up to 0.6 of the phantom's 5 mm slice gap,
      // so some of those through the plane end in the gap's middle, where the offset falls towards the
      // neighbour's (measured: at most 0.72 mm short of the 7.5 mm move; unmoved, 7.5 mm).
      for (unsigned int d = 0; d < 2; ++d)
      {
        const double expected = static_cast<double>(move[d]) * spacing[d];
        EXPECT_NEAR((b[d] - a[d]) * spacing[d], expected, 0.1 * std::abs(expected) + 0.2)
          << "frame " << f << ", slice " << slice;
      }
    }
  }
  EXPECT_TRUE(moved->GetWarnings().empty()) << moved->GetWarnings().front();
}

TEST(DynamicSurfaceReconstructionFilter, ASliceWhoseBloodACoilFalloffDarkensBelowTheSplitIsFlaggedAndSplitAlone)
{
  // The phantom's grey values falling away from a receive coil beside its apex, to 0.35 of them at the far side of
  // the base (Sunnybrook SC-HF-I-2): along the stack and across each slice, so that in the basal slices one split
  // for the box keeps the blood nearest the coil in the pool and leaves the rest out.
  const auto phantom = RenderedPhantom(64, 64, 20, 10, 2.5, 5.0);
  auto       image = FilterType::ImageType::New();
  image->Graft(phantom->GetOutput());
  const auto darkened = ScaledCopy(image, [](const FilterType::ImageType::IndexType & index) {
    const double across = (static_cast<double>(index[0]) - 32.0) / 12.0; // -1 to 1 across the ventricle
    const double away = std::clamp((static_cast<double>(index[2]) + 6.0 * across) / 12.0, 0.0, 1.0);
    return 1.0 - 0.65 * away;
  });
  auto       run = [&](const FilterType::ImageType * input, bool splitAlone, bool followShading = true) {
    auto filter = FilterType::New();
    filter->SetInput(input);
    filter->SetStepThreshold(40.0);
    filter->SetBoundingBox(phantom->GetBloodPoolBoundingBox(4.0));
    filter->SetSliceEnrichment(FilterType::SliceEnrichmentEnum::Off);
    filter->SetTargetEdgeLength(3.0);
    filter->SetSplitDarkenedSlicesAlone(splitAlone);
    filter->SetFollowInPlaneShading(followShading);
    filter->Update();
    return filter;
  };
  const auto steady = run(image, true);
  EXPECT_TRUE(steady->GetWarnings().empty()) << steady->GetWarnings().front();
  EXPECT_TRUE(steady->GetDarkenedSlices().empty()) << "the same phantom without the falloff";
  EXPECT_FALSE(steady->GetDarkenedSlicesSplitAlone());
  // The pool's volume against the steady phantom's, frame by frame: the largest shortfall's share.
  auto shortfall = [&](const FilterType * filter) {
    double worst = 0.0;
    for (std::size_t f = 0; f < steady->GetPoolVolumes().size(); ++f)
    {
      worst = std::max(worst, 1.0 - filter->GetPoolVolumes()[f] / steady->GetPoolVolumes()[f]);
    }
    return worst;
  };
  // With one split the flagged slice's pool misses a third of its blood (0.66 of the steady pool's voxels over the
  // cycle, the largest frame's shortfall 21%); split at its own level, with a second slice whose blood lies
  // just above the split, it holds it (1.10; 14%, the slices beyond it darker still and not judged). The falloff
  // runs across the slices too: with the levels following that shading (session 26), 1.02 and 17%; had a lowered
  // slice's edge level been lowered further on its dark side, 1.24 (the wall taken in). Since session 32 the pool
  // grows in-plane into the blood the shading darkens below the split, and holds that slice with one split too
  // (1.03; 13%): the loss is shown with the shading not followed.
  struct Variant
  {
    const char * name;
    bool         splitAlone, followShading;
  };
  const std::array<Variant, 3> variants{ { { "one split, the shading not followed", false, false },
                                           { "one split", false, true },
                                           { "darkened slices split alone", true, true } } };
  std::vector<double>          sliceHeld, worst;
  for (const auto & variant : variants)
  {
    const bool   splitAlone = variant.splitAlone;
    const auto   falling = run(darkened, splitAlone, variant.followShading);
    const auto & warnings = falling->GetWarnings();
    EXPECT_TRUE(
      std::any_of(warnings.begin(),
                  warnings.end(),
                  [](const std::string & w) { return w.find("below the grey-value split") != std::string::npos; }))
      << (warnings.empty() ? std::string("no warning") : warnings.front());
    ASSERT_FALSE(falling->GetDarkenedSlices().empty());
    EXPECT_EQ(falling->GetDarkenedSlicesSplitAlone(), splitAlone);
    const auto & darkenedSlices = falling->GetDarkenedSlices();
    const auto   flagged =
      std::find_if(darkenedSlices.begin(), darkenedSlices.end(), [](const auto & d) { return d.belowSplit; });
    ASSERT_NE(flagged, darkenedSlices.end()) << "a slice whose blood lies below the split";
    const auto slice = flagged->slice;
    double     held = 0.0, steadyHeld = 0.0;
    for (std::size_t f = 0; f < steady->GetPoolVolumes().size(); ++f)
    {
      for (const auto & level : falling->GetSliceBloodLevels()[f])
      {
        held += level.slice == slice ? static_cast<double>(level.poolVoxels) : 0.0;
      }
      for (const auto & level : steady->GetSliceBloodLevels()[f])
      {
        steadyHeld += level.slice == slice ? static_cast<double>(level.poolVoxels) : 0.0;
      }
    }
    sliceHeld.push_back(held / steadyHeld);
    worst.push_back(shortfall(falling));
    std::cout << variant.name << ": largest pool shortfall " << shortfall(falling) << ", " << darkenedSlices.size()
              << " darkened slices, split factor " << flagged->splitFactor << ", slice " << slice << " holds "
              << held / steadyHeld << " of the steady pool's voxels" << std::endl;
  }
  EXPECT_LT(sliceHeld[0], 0.8);
  EXPECT_GT(sliceHeld[1], 0.9) << "grown into the shaded blood";
  EXPECT_GT(sliceHeld[2], 0.9);
  EXPECT_LT(sliceHeld[2], 1.2) << "the lower split takes in the wall";
  EXPECT_LT(worst[2], worst[0]);
}

TEST(DynamicSurfaceReconstructionFilter, UnderAReceiveCoilsFalloffTheCavitysFarSideIsKept)
{
  // A chest coil 40 mm from the ventricle's centre, towards the right ventricle, loop radius 40 mm: the grey values
  // fall from about 2.3 to 0.4 times the centre's across the cavity, so the far side's blood lies below the split.
  auto phantom = SourceType::New();
  phantom->SetSize({ { 96, 96, 20, 25 } });
  phantom->SetReceiveCoilDistance(40.0);
  phantom->SetReceiveCoilRadius(40.0);
  phantom->Update();
  const auto box = phantom->GetBloodPoolBoundingBox(4.0);
  auto       run = [&](bool followShading) {
    auto filter = FilterType::New();
    filter->SetInput(phantom->GetOutput());
    filter->SetStepThreshold(FilterType::EstimateStepThreshold(phantom->GetOutput(), box, 0));
    filter->SetBoundingBox(box);
    filter->SetFollowInPlaneShading(followShading);
    filter->Update();
    return filter;
  };
  const unsigned int es = phantom->GetEndSystolicFrame();
  auto               report = [&](FilterType * filter, const char * name) {
    std::map<unsigned int, double> distance;
    for (const unsigned int f : { 0u, es })
    {
      distance[f] = itk::MeshSurfaceDistance::Compute(filter->GetOutput(f), phantom->GetEndocardialMesh(f).GetPointer())
                      .meanSymmetric;
    }
    std::cout << name << ": ED " << distance[0] << " mm, " << filter->GetVolumes()[0] / 1000.0 << " ml (truth "
              << phantom->GetBloodPoolVolume(0) / 1000.0 << "); ES " << distance[es] << " mm, "
              << filter->GetVolumes()[es] / 1000.0 << " ml (truth " << phantom->GetBloodPoolVolume(es) / 1000.0
              << "); EF " << 100.0 * filter->GetEjectionFraction() << "% (truth "
              << 100.0 * phantom->GetEjectionFraction() << "%); " << filter->GetShadedExtension().size()
              << " slices grown into shaded blood" << std::endl;
    return distance;
  };
  // One split for the box: the mesh ends on a straight edge across the cavity's far side, a quarter of the volume
  // short, and nothing flags it (session 32, the shading not followed: 3.24 / 2.23 mm, 63.7 against 88.0 ml; session
  // 36, the edge level per sector taking some of the grey layer back, not the blood below the split).
  const auto oneSplit = run(false);
  const auto lost = report(oneSplit, "one split");
  EXPECT_GT(lost.at(0), 2.0);
  EXPECT_LT(oneSplit->GetVolumes()[0], 0.85 * phantom->GetBloodPoolVolume(0));
  // Followed (the default), the pool grows into the shaded blood (session 32: 0.76 / 1.00 mm, 94.2 ml, EF 47.8%).
  const auto followed = run(true);
  const auto kept = report(followed, "the shading followed");
  EXPECT_LT(kept.at(0), 1.0);
  EXPECT_LT(kept.at(es), 1.2);
  EXPECT_NEAR(followed->GetVolumes()[0] / phantom->GetBloodPoolVolume(0), 1.0, 0.08);
  EXPECT_NEAR(followed->GetEjectionFraction(), phantom->GetEjectionFraction(), 0.05);
  EXPECT_FALSE(followed->GetShadedExtension().empty());
  // ES on its plateau around the truth's frame 10 (session 32: frame 11).
  EXPECT_LE(std::abs(static_cast<int>(followed->GetEndSystolicFrame()) - static_cast<int>(es)), 1);
}

TEST(DynamicSurfaceReconstructionFilter, BadSettingsRaiseClearErrors)
{
  const auto phantom = RenderedPhantom(32, 32, 6, 3, 5.0, 15.0);
  auto       expectError = [&](double tau, const itk::PhysicalBox & box, const std::string & words) {
    auto filter = FilterType::New();
    filter->SetInput(phantom->GetOutput());
    filter->SetStepThreshold(tau);
    filter->SetBoundingBox(box);
    try
    {
      filter->Update();
      ADD_FAILURE() << "no exception; expected one saying '" << words << "'";
    }
    catch (const itk::ExceptionObject & e)
    {
      EXPECT_NE(std::string(e.GetDescription()).find(words), std::string::npos) << e.GetDescription();
    }
  };
  const auto box = phantom->GetBloodPoolBoundingBox(4.0);
  expectError(0.0, box, "step threshold tau must be > 0");
  expectError(1e6, box, "is not below the image's range");
  expectError(60.0, itk::PhysicalBox::FromCorners(0, 0, 0, 0, 1, 1), "is empty");
  expectError(60.0, itk::PhysicalBox::FromCorners(900, 900, 900, 950, 950, 950), "does not overlap the image");
}

TEST(DynamicSurfaceReconstructionFilter, EnrichmentInsertsSlicesAboutAKernelRadiusApart)
{
  auto spacing = [](double pixel, double slice) {
    FilterType::ImageType::SpacingType s;
    s[0] = s[1] = pixel;
    s[2] = slice;
    s[3] = 1.0;
    return s;
  };
  // ACDC: 10 mm slices over 1.56 mm pixels, h = 2.34 mm: 3 slices per gap, 2.5 mm apart (a pixel apart: 5);
  // over 1.45 mm pixels, h = 2.17 mm: 4 (a pixel apart: 6).
  EXPECT_EQ(FilterType::InsertedSlicesFor(spacing(1.5625, 10.0), 1.5 * 1.5625), 3u);
  EXPECT_EQ(FilterType::InsertedSlicesFor(spacing(1.4453, 10.0), 1.5 * 1.4453), 4u);
  // Sunnybrook: 10 mm over 1.37 mm, h = 2.05 mm: 4 (a pixel apart: 6).
  EXPECT_EQ(FilterType::InsertedSlicesFor(spacing(1.367, 10.0), 1.5 * 1.367), 4u);
  // The phantom: 5 mm over 1.67 mm. A kernel radius apart would be 1; at least two per gap.
  EXPECT_EQ(FilterType::InsertedSlicesFor(spacing(1.67, 5.0), 1.5 * 1.67), 2u);
  // Never closer than a pixel: 5 mm over 2.5 mm pixels gives one, whatever h.
  EXPECT_EQ(FilterType::InsertedSlicesFor(spacing(2.5, 5.0), 3.75), 1u);
  // A larger kernel radius given by the user: fewer slices, still two.
  EXPECT_EQ(FilterType::InsertedSlicesFor(spacing(1.5625, 10.0), 5.0), 2u);
  // The slice axis is the largest spacing, wherever it lies.
  auto sagittal = spacing(1.5625, 1.5625);
  sagittal[0] = 10.0;
  EXPECT_EQ(FilterType::InsertedSlicesFor(sagittal, 1.5 * 1.5625), 3u);
  EXPECT_THROW(FilterType::InsertedSlicesFor(spacing(1.5625, 10.0), 0.0), itk::ExceptionObject);
}

TEST(DynamicSurfaceReconstructionFilter, AutomaticLengthsFollowThePixelDownToOneAndAThirdMillimetre)
{
  // The seven real studies' pixels (1.37-1.56 mm) and the phantom's: 1.5, 1.2 and 0.5 times the pixel, exactly.
  for (const double pixel : { std::nextafter(4.0 / 3.0, 2.0), 1.34, 1.367, 1.4453125, 1.5625, 1.67, 2.5 })
  {
    EXPECT_EQ(FilterType::AutomaticKernelRadius(pixel), 1.5 * pixel);
    EXPECT_EQ(FilterType::AutomaticEdgeLength(pixel), 1.2 * pixel);
    EXPECT_EQ(FilterType::AutomaticSamplingStep(pixel), 0.5 * pixel);
  }
  // Finer pixels get the lengths of 1.33 mm ones: h 2 mm, edge 1.6 mm, grid 0.67 mm.
  for (const double pixel : { 0.5, 0.72265625, 1.0, 1.3 })
  {
    EXPECT_DOUBLE_EQ(FilterType::AutomaticKernelRadius(pixel), FilterType::MinimumAutomaticKernelRadius);
    EXPECT_DOUBLE_EQ(FilterType::AutomaticEdgeLength(pixel), 1.6);
    EXPECT_DOUBLE_EQ(FilterType::AutomaticSamplingStep(pixel), 2.0 / 3.0);
  }
  EXPECT_THROW(FilterType::AutomaticKernelRadius(0.0), itk::ExceptionObject);
  EXPECT_THROW(FilterType::AutomaticEdgeLength(std::numeric_limits<double>::quiet_NaN()), itk::ExceptionObject);
}

TEST(DynamicSurfaceReconstructionFilter, EstimatedStepThresholdIsHalfTheBoxContrast)
{
  // Two grey values, 40 and 200, split by a plane in a 4-D image: half their difference, whatever the
  // share of each in the box; only the asked frame counts (frame 1 has the contrast doubled).
  using ImageType = FilterType::ImageType;
  auto                  image = ImageType::New();
  ImageType::RegionType region;
  region.SetSize({ { 20, 20, 10, 2 } });
  image->SetRegions(region);
  ImageType::SpacingType spacing;
  spacing.Fill(1.0);
  spacing[2] = 2.0;
  image->SetSpacing(spacing);
  image->Allocate();
  itk::ImageRegionIteratorWithIndex<ImageType> it(image, region);
  for (; !it.IsAtEnd(); ++it)
  {
    const float high = it.GetIndex()[3] == 0 ? 200.0f : 360.0f;
    it.Set(it.GetIndex()[0] < 7 ? 40.0f : high);
  }
  const auto box = itk::PhysicalBox::FromCorners(2.0, 2.0, 2.0, 17.0, 17.0, 15.0);
  EXPECT_NEAR(FilterType::EstimateStepThreshold(image, box, 0), 80.0, 1e-9);
  EXPECT_NEAR(FilterType::EstimateStepThreshold(image, box, 1), 160.0, 1e-9);

  // The phantom: blood 220, myocardium 60 (half the step: 80); partial volume of the thick slices, the
  // right ventricle and other tissue in the box pull the split down (measured: 61.9, the paper's 60).
  const auto   phantom = RenderedPhantom(96, 96, 20, 1);
  const double tau = FilterType::EstimateStepThreshold(phantom->GetOutput(), phantom->GetBloodPoolBoundingBox(4.0), 0);
  std::cout << "phantom: estimated tau " << tau << " (half the blood/wall step: 80)" << std::endl;
  EXPECT_GT(tau, 50.0);
  EXPECT_LT(tau, 90.0);

  auto expectError = [&](const itk::PhysicalBox & b, unsigned int frame, const std::string & words) {
    try
    {
      FilterType::EstimateStepThreshold(image, b, frame);
      ADD_FAILURE() << "no error; expected '" << words << "'";
    }
    catch (const itk::ExceptionObject & e)
    {
      EXPECT_NE(std::string(e.GetDescription()).find(words), std::string::npos) << e.GetDescription();
    }
  };
  expectError(itk::PhysicalBox::FromCorners(100.0, 100.0, 100.0, 120.0, 120.0, 120.0), 0, "fewer than 10 voxels");
  expectError(box, 2, "outside the image's 2 frames");
  expectError(itk::PhysicalBox::FromCorners(8.0, 2.0, 2.0, 17.0, 17.0, 15.0), 0, "all equal");
}

TEST(DynamicSurfaceReconstructionFilter, ARotatedAndShiftedCopyGivesTheSameSurfaceMovedRigidly)
{
  // The same voxels under another direction matrix and origin: every physical point moves by p -> R p + t, and
  // so must every mesh (the votes, the WLS fit, the pool and the remesher work in physical space).
  const auto phantom = RenderedPhantom(64, 64, 20, 10, 2.5, 5.0);
  using ImageType = SourceType::OutputImageType;
  const ImageType * original = phantom->GetOutput();
  auto              moved = ImageType::New();
  moved->Graft(original);
  const double             a = 0.5, b = 0.7; // radians, about z then about x
  ImageType::DirectionType rotation;
  rotation.SetIdentity();
  rotation[0][0] = std::cos(a);
  rotation[0][1] = -std::sin(a) * std::cos(b);
  rotation[0][2] = std::sin(a) * std::sin(b);
  rotation[1][0] = std::sin(a);
  rotation[1][1] = std::cos(a) * std::cos(b);
  rotation[1][2] = -std::cos(a) * std::sin(b);
  rotation[2][1] = std::sin(b);
  rotation[2][2] = std::cos(b);
  const double shift[3] = { 120.0, -45.0, 30.0 };
  const auto   place = [&](const itk::Point<double, 3> & p) {
    itk::Point<double, 3> q;
    for (unsigned int r = 0; r < 3; ++r)
    {
      q[r] = shift[r];
      for (unsigned int c = 0; c < 3; ++c)
      {
        q[r] += rotation[r][c] * p[c];
      }
    }
    return q;
  };
  moved->SetDirection(rotation * original->GetDirection());
  ImageType::PointType  origin = original->GetOrigin();
  itk::Point<double, 3> spatial;
  for (unsigned int d = 0; d < 3; ++d)
  {
    spatial[d] = origin[d];
  }
  const auto placed = place(spatial);
  for (unsigned int d = 0; d < 3; ++d)
  {
    origin[d] = placed[d];
  }
  moved->SetOrigin(origin);

  // The same voxels in both boxes: the truth's box in voxel indices, along each image's axes.
  const auto   box = phantom->GetBloodPoolBoundingBox(4.0);
  const auto   region = box.ToImageRegion(original, 0);
  const double lower[3] = { double(region.GetIndex(0)), double(region.GetIndex(1)), double(region.GetIndex(2)) };
  const double upper[3] = { double(region.GetUpperIndex()[0]),
                            double(region.GetUpperIndex()[1]),
                            double(region.GetUpperIndex()[2]) };
  const auto   run = [&](const ImageType * image) {
    auto filter = FilterType::New();
    filter->SetInput(image);
    filter->SetStepThreshold(60.0);
    filter->SetBoundingBox(itk::PhysicalBox::FromImageIndices(image, lower, upper));
    filter->Update();
    return filter;
  };
  const auto first = run(original);
  const auto second = run(moved);
  ASSERT_EQ(first->GetNumberOfFrames(), second->GetNumberOfFrames());
  double worstMean = 0.0, worstVolume = 0.0;
  for (unsigned int f = 0; f < first->GetNumberOfFrames(); ++f)
  {
    // The first run's mesh, moved as the image was.
    auto       expected = FilterType::MeshType::New();
    const auto mesh = first->GetOutput(f);
    expected->Graft(mesh);
    auto points = FilterType::MeshType::PointsContainer::New();
    for (auto p = mesh->GetPoints()->Begin(); p != mesh->GetPoints()->End(); ++p)
    {
      const auto                      q = place(p.Value());
      FilterType::MeshType::PointType r;
      for (unsigned int d = 0; d < 3; ++d)
      {
        r[d] = q[d];
      }
      points->InsertElement(p.Index(), r);
    }
    expected->SetPoints(points);
    const auto distance = itk::MeshSurfaceDistance::Compute(second->GetOutput(f), expected.GetPointer());
    worstMean = std::max(worstMean, distance.meanSymmetric);
    worstVolume =
      std::max(worstVolume, std::abs(second->GetVolumes()[f] - first->GetVolumes()[f]) / first->GetVolumes()[f]);
  }
  std::cout << "rotated copy: worst mean distance " << worstMean << " mm, worst volume difference "
            << 100.0 * worstVolume << "%" << std::endl;
  // Measured 0.10 mm and 0.61%, a twenty-fifth of the 2.5 mm pixel: not bit-identical, as rounding differs
  // under the rotation and the remesher's discrete choices (split, collapse, flip) follow it.
  EXPECT_LT(worstMean, 0.15);
  EXPECT_LT(worstVolume, 0.01);
  EXPECT_EQ(first->GetEndDiastolicFrame(), second->GetEndDiastolicFrame());
  EXPECT_EQ(first->GetEndSystolicFrame(), second->GetEndSystolicFrame());
}

namespace {
// Records every ProgressEvent's value and, once progress passes `abortAt`, asks the filter to abort.
class ProgressRecorder : public itk::Command
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(ProgressRecorder);
  using Self = ProgressRecorder;
  using Pointer = itk::SmartPointer<Self>;
  itkNewMacro(Self);

  std::vector<float> values;
  float              abortAt{ 2.0f };

  void
  Execute(itk::Object * caller, const itk::EventObject & event) override
  {
    auto * filter = dynamic_cast<itk::ProcessObject *>(caller);
    if (filter != nullptr && itk::ProgressEvent().CheckEvent(&event))
    {
      values.push_back(filter->GetProgress());
      if (values.back() > abortAt)
      {
        filter->AbortGenerateDataOn();
      }
    }
  }

  void
  Execute(const itk::Object *, const itk::EventObject &) override
  {
  }

protected:
  ProgressRecorder() = default;
};
} // namespace

TEST(DynamicSurfaceReconstructionFilter, ProgressRisesFromZeroToOneAndAnAbortStopsTheRun)
{
  const auto phantom = RenderedPhantom(64, 64, 20, 10, 2.5, 5.0);
  auto       run = [&](float abortAt, ProgressRecorder * recorder) {
    auto filter = FilterType::New();
    filter->SetInput(phantom->GetOutput());
    filter->SetStepThreshold(60.0);
    filter->SetBoundingBox(phantom->GetBloodPoolBoundingBox(4.0));
    recorder->abortAt = abortAt;
    filter->AddObserver(itk::ProgressEvent(), recorder);
    filter->Update();
    return filter;
  };
  auto       whole = ProgressRecorder::New();
  const auto done = run(2.0f, whole);
  ASSERT_GT(whole->values.size(), 20u) << "too few progress events to follow a run";
  EXPECT_LT(whole->values.front(), 0.05f);
  EXPECT_EQ(whole->values.back(), 1.0f);
  for (std::size_t i = 1; i < whole->values.size(); ++i)
  {
    ASSERT_GE(whole->values[i], whole->values[i - 1]) << "progress fell at event " << i;
  }
  // Not a jump from 0 to 1: the events pass through the middle, frame by frame during tracking.
  const auto middle =
    std::count_if(whole->values.begin(), whole->values.end(), [](float v) { return v > 0.3f && v < 0.7f; });
  EXPECT_GE(middle, 3) << "progress jumps over the middle of the run";
  std::cout << whole->values.size() << " progress events; " << middle << " between 0.3 and 0.7" << std::endl;

  // Up to date, the composite does not run again, neither for Update() nor for a filter downstream of a frame's
  // mesh (the outputs' regions are marked buffered: GraftMeshOutput).
  const auto events = whole->values.size();
  done->Update();
  done->GetOutput(3)->Update();
  EXPECT_EQ(whole->values.size(), events) << "the whole reconstruction ran again though nothing had changed";

  // An abort asked for in the middle of the run (during tracking) stops it with ProcessAborted.
  auto aborted = ProgressRecorder::New();
  EXPECT_THROW(run(0.6f, aborted), itk::ProcessAborted);
  EXPECT_LT(aborted->values.back(), 0.8f) << "the run went on after the abort";
  EXPECT_GT(done->GetNumberOfFrames(), 0u);
}
