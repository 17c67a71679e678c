/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The first-frame mesh from the real pipeline: phantom -> boundary votes -> points -> WLS surface -> mesh.
#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkCardiacPhantomImageSource.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkMeshSurfaceDistance.h"
#include "itkTriangleMeshMeasures.h"
#include "itkWLSSurfaceMeshSource.h"
#include "itkWeightedLeastSquaresSurface.h"

#include <gtest/gtest.h>

#include <chrono>

namespace {
using SourceType = itk::CardiacPhantomImageSource;
using ImageType = SourceType::OutputImageType;
using SurfaceType = itk::WeightedLeastSquaresSurface<double, 4>;
using MeshSourceType = itk::WLSSurfaceMeshSource<SurfaceType>;

struct Pipeline
{
  SourceType::Pointer  phantom;
  SurfaceType::Pointer surface;
  itk::PhysicalBox     box;
};

Pipeline
BuildSurface()
{
  Pipeline pipeline;
  pipeline.phantom = SourceType::New(); // defaults: noise, bias, thick slices, 25 frames
  pipeline.phantom->Update();
  pipeline.box = pipeline.phantom->GetBloodPoolBoundingBox(4.0);

  using BoundaryType = itk::ClusterBoundaryImageFilter<ImageType>;
  auto boundary = BoundaryType::New();
  boundary->SetInput(pipeline.phantom->GetOutput());
  boundary->SetStepThreshold(60.0);
  auto points = itk::BoundaryVotesToPointSetFilter<BoundaryType::OutputImageType>::New();
  points->SetInput(boundary->GetOutput());
  points->SetFaceCrossing(boundary->GetFaceCrossingOutput());
  // Points up to one kernel support beyond the box still shape the surface inside it.
  const auto & lower = pipeline.box.GetLower();
  const auto & upper = pipeline.box.GetUpper();
  points->SetBoundingBox(itk::PhysicalBox::FromCorners(
    lower[0] - 12, lower[1] - 12, lower[2] - 12, upper[0] + 12, upper[1] + 12, upper[2] + 12));

  pipeline.surface = SurfaceType::New();
  pipeline.surface->SetImage(pipeline.phantom->GetOutput());
  // Time as a length: one frame is one kernel radius (h = 1.5 in-plane pixels, the automatic radius),
  // and the cycle is periodic.
  const double h = 1.5 * pipeline.phantom->GetOutput()->GetSpacing()[0];
  points->SetTimeScale(h);
  points->Update();
  pipeline.surface->SetTimeScale(h);
  pipeline.surface->SetTemporalPeriod(h * pipeline.phantom->GetSize()[3]);
  pipeline.surface->SetPointSet(points->GetOutput());
  pipeline.surface->Build();
  return pipeline;
}
} // namespace

TEST(WLSSurfaceMeshSource, PhantomFirstFrameIsAnAccurateClosedGenusZeroMesh)
{
  const Pipeline pipeline = BuildSurface();
  auto           source = MeshSourceType::New();
  source->SetSurface(pipeline.surface);
  source->SetBoundingBox(pipeline.box);
  source->SetFrame(0);
  const auto start = std::chrono::steady_clock::now();
  source->Update();
  std::cout << "first-frame mesh in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s (h = " << pipeline.surface->GetEffectiveKernelRadius() << " mm, "
            << pipeline.surface->GetNumberOfPoints() << " points)" << std::endl;
  const auto * mesh = source->GetOutput();
  const auto   measures = itk::TriangleMeshMeasures::Compute(mesh);
  std::cout << "mesh: " << measures << std::endl;
  EXPECT_TRUE(measures.IsClosedOrientedManifold()) << measures;
  EXPECT_EQ(measures.EulerCharacteristic(), 2);
  EXPECT_GT(measures.signedVolume, 0.0) << "triangles face inward";
  EXPECT_LT(measures.SmallAngleFraction(), 0.05);

  const auto   truth = pipeline.phantom->GetEndocardialMesh(0);
  const auto   distance = itk::MeshSurfaceDistance::Compute(mesh, truth.GetPointer());
  const double analytic = pipeline.phantom->GetBloodPoolVolume(0);
  std::cout << "frame 0 against the truth: " << distance << "; volume " << measures.signedVolume << " vs " << analytic
            << " mm^3 (" << 100.0 * (measures.signedVolume - analytic) / analytic << "%); "
            << source->GetNumberOfUnconvergedVertices() << " unconverged vertices" << std::endl;
  EXPECT_LT(distance.meanSymmetric, 0.5);
  EXPECT_LT(distance.hausdorff95, 1.5);
  EXPECT_LT(std::abs(measures.signedVolume - analytic) / analytic, 0.03);
}

TEST(WLSSurfaceMeshSource, BadInputRaisesClearErrors)
{
  const Pipeline pipeline = BuildSurface();
  auto           expectError = [&](const std::function<void(MeshSourceType *)> & set, const std::string & words) {
    auto source = MeshSourceType::New();
    source->SetSurface(pipeline.surface);
    source->SetBoundingBox(pipeline.box);
    set(source);
    try
    {
      source->Update();
      ADD_FAILURE() << "no exception; expected one saying '" << words << "'";
    }
    catch (const itk::ExceptionObject & e)
    {
      EXPECT_NE(std::string(e.GetDescription()).find(words), std::string::npos) << e.GetDescription();
    }
  };
  expectError([](MeshSourceType * s) { s->SetFrame(25); }, "frame 25 is outside the image's 25 frames");
  expectError(
    [](MeshSourceType * s) { s->SetBoundingBox(itk::PhysicalBox::FromCorners(500, 500, 500, 560, 560, 560)); },
    "no boundary point lies in the bounding box");
  expectError([](MeshSourceType * s) { s->SetBoundingBox(itk::PhysicalBox::FromCorners(0, 0, 0, 0, 10, 10)); },
              "is empty");
}

TEST(WLSSurfaceMeshSource, AnUpToDateMeshIsNotBuiltAgain)
{
  // Once Update() has run, neither a second Update() nor a downstream request re-runs GenerateData: the output's
  // region is marked buffered (GraftMeshOutput). Before, every program run built its first mesh twice.
  const Pipeline pipeline = BuildSurface();
  auto           source = MeshSourceType::New();
  source->SetSurface(pipeline.surface);
  source->SetBoundingBox(pipeline.box);
  unsigned int runs = 0;
  source->AddObserver(itk::StartEvent(), [&runs](const itk::EventObject &) { ++runs; });
  source->Update();
  EXPECT_EQ(runs, 1u);
  source->Update();
  source->GetOutput()->Update();
  EXPECT_EQ(runs, 1u) << "the mesh was built again though nothing had changed";
  source->SetFrame(1);
  source->Update();
  EXPECT_EQ(runs, 2u) << "a changed frame must rebuild the mesh";
}
