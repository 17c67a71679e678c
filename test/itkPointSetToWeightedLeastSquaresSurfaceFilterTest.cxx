/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The surface as a pipeline stage: votes -> points -> surface -> first mesh -> tracking, brought up to date by
// Update() on the last object, with only what a change touches run again.
#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkCommand.h"
#include "itkDynamicSurfaceTrackingFilter.h"
#include "itkImageRegionIteratorWithIndex.h"
#include "itkPointSetToWeightedLeastSquaresSurfaceFilter.h"
#include "itkTriangleMeshMeasures.h"
#include "itkWLSSurfaceMeshSource.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

namespace {
using SurfaceType = itk::DynamicSurfaceTrackingFilter::SurfaceType;
using ImageType = SurfaceType::ImageType;
using BoundaryType = itk::ClusterBoundaryImageFilter<ImageType>;
using PointsType = itk::BoundaryVotesToPointSetFilter<BoundaryType::OutputImageType>;
using SurfaceFilterType = itk::PointSetToWeightedLeastSquaresSurfaceFilter<PointsType::OutputPointSetType>;
using MeshSourceType = itk::WLSSurfaceMeshSource<SurfaceType>;
constexpr unsigned int frames = 4;
constexpr double       timeScale = 1.5; // one frame one automatic kernel radius (1.5 x 1 mm pixels)

double
RadiusOf(unsigned int frame)
{
  return 9.0 + frame;
}

// A bright ball (200) in dark tissue (50) whose radius grows by 1 mm a frame; 1 mm voxels.
ImageType::Pointer
GrowingBall()
{
  auto                 image = ImageType::New();
  ImageType::SizeType  size{ { 32, 32, 32, frames } };
  ImageType::IndexType start{ { 0, 0, 0, 0 } };
  image->SetRegions(ImageType::RegionType(start, size));
  const double origin[4] = { -15.5, -15.5, -15.5, 0.0 };
  image->SetOrigin(origin);
  image->Allocate();
  for (itk::ImageRegionIteratorWithIndex<ImageType> it(image, image->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    ImageType::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    it.Set(r < RadiusOf(static_cast<unsigned int>(it.GetIndex()[3])) ? 200.0f : 50.0f);
  }
  return image;
}

// Counts the runs (StartEvent) of each stage it watches.
struct RunCounter
{
  std::map<std::string, int> runs;
  void
  Watch(itk::ProcessObject * stage, const std::string & name)
  {
    runs[name] = 0;
    auto observer = itk::CStyleCommand::New();
    observer->SetClientData(&runs[name]);
    observer->SetCallback([](itk::Object *, const itk::EventObject &, void * count) { ++*static_cast<int *>(count); });
    stage->AddObserver(itk::StartEvent(), observer);
  }
};

struct Pipeline
{
  ImageType::Pointer         image = GrowingBall();
  BoundaryType::Pointer      boundary = BoundaryType::New();
  PointsType::Pointer        points = PointsType::New();
  SurfaceFilterType::Pointer surface = SurfaceFilterType::New();
  MeshSourceType::Pointer    mesh = MeshSourceType::New();

  Pipeline()
  {
    boundary->SetInput(image);
    boundary->SetStepThreshold(75.0);
    points->SetInput(boundary->GetOutput());
    points->SetFaceCrossing(boundary->GetFaceCrossingOutput());
    points->SetTimeScale(timeScale);
    surface->SetInput(points->GetOutput());
    surface->SetImage(image);
    surface->SetTimeScale(timeScale);
    surface->SetTemporalPeriod(frames * timeScale);
    mesh->SetSurface(surface->GetOutput());
    mesh->SetBoundingBox(itk::PhysicalBox::FromCorners(-14, -14, -14, 14, 14, 14));
    mesh->SetFrame(0);
  }
};

double
MeanRadius(const itk::DynamicSurfaceMesh * mesh)
{
  double sum = 0.0;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    const auto & p = it.Value();
    sum += std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  }
  return sum / mesh->GetNumberOfPoints();
}
} // namespace

TEST(PointSetToWeightedLeastSquaresSurfaceFilter, UpdateOnTheMeshSourceRunsTheWholePipeline)
{
  Pipeline pipeline;
  pipeline.mesh->Update(); // nothing before it was updated by hand

  const SurfaceType * surface = pipeline.surface->GetOutput();
  EXPECT_GT(surface->GetNumberOfPoints(), 1000u);
  EXPECT_EQ(surface->GetNumberOfPoints(), pipeline.points->GetOutput()->GetNumberOfPoints());
  EXPECT_DOUBLE_EQ(surface->GetEffectiveKernelRadius(), 1.5) << "the automatic radius from the image's spacing";
  EXPECT_EQ(surface->GetImage(), pipeline.image.GetPointer());
  const auto measures = itk::TriangleMeshMeasures::Compute(pipeline.mesh->GetOutput());
  EXPECT_TRUE(measures.IsClosedOrientedManifold()) << measures;
  EXPECT_NEAR(MeanRadius(pipeline.mesh->GetOutput()), RadiusOf(0), 0.3);
}

TEST(PointSetToWeightedLeastSquaresSurfaceFilter, AChangedSettingRerunsTheSurfaceAndWhatFollowsOnly)
{
  Pipeline   pipeline;
  RunCounter counter;
  counter.Watch(pipeline.boundary, "votes");
  counter.Watch(pipeline.surface, "surface");
  counter.Watch(pipeline.mesh, "mesh");
  pipeline.mesh->Update();
  pipeline.mesh->Update();
  EXPECT_EQ(counter.runs, (std::map<std::string, int>{ { "votes", 1 }, { "surface", 1 }, { "mesh", 1 } }))
    << "an Update() with nothing changed runs nothing again";

  pipeline.surface->SetKernelRadius(2.0);
  pipeline.surface->SetDamping(0.4);
  pipeline.mesh->Update();
  EXPECT_EQ(counter.runs, (std::map<std::string, int>{ { "votes", 1 }, { "surface", 2 }, { "mesh", 2 } }));
  EXPECT_DOUBLE_EQ(pipeline.surface->GetOutput()->GetEffectiveKernelRadius(), 2.0);
  EXPECT_FALSE(pipeline.surface->GetOutput()->GetAutomaticKernelRadius());
  EXPECT_DOUBLE_EQ(pipeline.surface->GetOutput()->GetDamping(), 0.4);

  pipeline.boundary->SetStepThreshold(80.0);
  pipeline.mesh->Update();
  EXPECT_EQ(counter.runs, (std::map<std::string, int>{ { "votes", 2 }, { "surface", 3 }, { "mesh", 3 } }));
}

TEST(PointSetToWeightedLeastSquaresSurfaceFilter, UpdateOnTheTrackerFollowsTheBallThroughTheCycle)
{
  Pipeline   pipeline;
  RunCounter counter;
  counter.Watch(pipeline.surface, "surface");
  auto tracker = itk::DynamicSurfaceTrackingFilter::New();
  tracker->SetSurface(pipeline.surface->GetOutput());
  tracker->SetInitialMesh(pipeline.mesh->GetOutput());

  // The frames are the surface's information: known before any point is fitted.
  tracker->UpdateOutputInformation();
  EXPECT_EQ(tracker->GetNumberOfIndexedOutputs(), frames);
  EXPECT_EQ(counter.runs["surface"], 0);

  tracker->Update();
  EXPECT_EQ(counter.runs["surface"], 1);
  for (unsigned int f = 0; f < frames; ++f)
  {
    EXPECT_NEAR(MeanRadius(tracker->GetOutput(f)), RadiusOf(f), 0.4) << "frame " << f;
  }
}

TEST(PointSetToWeightedLeastSquaresSurfaceFilter, MissingInputsAndEmptyPointsAreRefusedClearly)
{
  auto filter = SurfaceFilterType::New();
  EXPECT_THROW(filter->Update(), itk::ExceptionObject) << "no point set";

  filter->SetInput(PointsType::OutputPointSetType::New());
  try
  {
    filter->Update();
    ADD_FAILURE() << "an empty point set was accepted";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("the surface has no points"), std::string::npos)
      << e.GetDescription();
  }

  auto mesh = MeshSourceType::New();
  mesh->SetBoundingBox(itk::PhysicalBox::FromCorners(-1, -1, -1, 1, 1, 1));
  EXPECT_THROW(mesh->Update(), itk::ExceptionObject) << "no surface";
}
