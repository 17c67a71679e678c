/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkDynamicSurfaceTrackingFilter.h"
#include "itkImageRegionIteratorWithIndex.h"
#include "itkMeshPolyDataBridge.h"

#include <gtest/gtest.h>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <cmath>
#include <functional>
#include <limits>

namespace {
using TrackerType = itk::DynamicSurfaceTrackingFilter;
using SurfaceType = TrackerType::SurfaceType;
using ImageType = SurfaceType::ImageType;
using MeshType = itk::DynamicSurfaceMesh;
constexpr double radius = 20.0;

// A sphere about the origin whose radius in frame f is radiusOf(f): points 1 mm apart on it in every frame (a
// Fibonacci lattice), h = 2 mm, one frame one h; the image, bright inside, orients the planes. Periodic: time
// wraps after the last frame.
SurfaceType::Pointer
SampledSphere(unsigned int frames, const std::function<double(unsigned int)> & radiusOf, bool periodic)
{
  auto                 image = ImageType::New();
  ImageType::SizeType  size{ { 56, 56, 56, frames } };
  ImageType::IndexType start{ { 0, 0, 0, 0 } };
  image->SetRegions(ImageType::RegionType(start, size));
  const double origin[4] = { -27.5, -27.5, -27.5, 0.0 };
  image->SetOrigin(origin);
  image->Allocate();
  itk::ImageRegionIteratorWithIndex<ImageType> it(image, image->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    ImageType::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const double r = radiusOf(static_cast<unsigned int>(it.GetIndex()[3]));
    it.Set(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) < r ? 200.0f : 50.0f);
  }
  const double                        h = 2.0;
  std::vector<SurfaceType::PointType> points;
  const double                        golden = M_PI * (3.0 - std::sqrt(5.0));
  for (unsigned int f = 0; f < frames; ++f)
  {
    const double       r = radiusOf(f);
    const unsigned int perFrame = static_cast<unsigned int>(4.0 * M_PI * r * r);
    for (unsigned int i = 0; i < perFrame; ++i)
    {
      const double           z = 1.0 - 2.0 * (i + 0.5) / perFrame;
      const double           ring = std::sqrt(1.0 - z * z);
      SurfaceType::PointType p;
      p[0] = r * ring * std::cos(golden * i);
      p[1] = r * ring * std::sin(golden * i);
      p[2] = r * z;
      p[3] = f * h;
      points.push_back(p);
    }
  }
  auto surface = SurfaceType::New();
  surface->SetImage(image);
  surface->SetKernelRadius(h);
  surface->SetTimeScale(h);
  surface->SetTemporalPeriod(periodic ? frames * h : 0.0);
  surface->SetPoints(points, std::vector<double>(points.size(), 1.0));
  surface->Build();
  return surface;
}

// A sphere of radius 20 mm that stays still over three frames.
SurfaceType::Pointer
StillSphere()
{
  return SampledSphere(
    3, [](unsigned int) { return radius; }, false);
}

// A sphere whose radius goes round one cycle of `frames` frames, 18 to 22 mm, periodic in time.
double
BreathingRadius(unsigned int frame, unsigned int frames)
{
  return radius + 2.0 * std::sin(2.0 * M_PI * frame / frames);
}

SurfaceType::Pointer
BreathingSphere(unsigned int frames)
{
  return SampledSphere(
    frames, [frames](unsigned int f) { return BreathingRadius(f, frames); }, true);
}

// The largest distance of a mesh's vertices from the sphere of radius r about the origin.
double
FarthestFromSphere(const MeshType * mesh, double r)
{
  double farthest = 0.0;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    const auto & p = it.Value();
    farthest = std::max(farthest, std::abs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - r));
  }
  return farthest;
}

MeshType::Pointer
SphereMesh(double sphereRadius = radius)
{
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetRadius(sphereRadius);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(32);
  sphere->Update();
  return itk::PolyDataToTriangleMesh<MeshType>(sphere->GetOutput());
}
// How far along x the mesh reaches.
double
Reach(const MeshType * mesh)
{
  double reach = -std::numeric_limits<double>::infinity();
  for (auto p = mesh->GetPoints()->Begin(); p != mesh->GetPoints()->End(); ++p)
  {
    reach = std::max(reach, p.Value()[0]);
  }
  return reach;
}
} // namespace

TEST(DynamicSurfaceTrackingFilter, AVertexLeftOffTheSurfaceIsBroughtBackToIt)
{
  // One vertex of the first mesh stands 10 mm out of the sphere, beyond the kernel's support (5 mm): its
  // projection finds no surface. Left where the step put it, it would stay a spike in every frame.
  auto                      mesh = SphereMesh();
  MeshType::PointIdentifier spike = 0;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    if (it.Value()[0] > mesh->GetPoint(spike)[0])
    {
      spike = it.Index();
    }
  }
  auto moved = mesh->GetPoint(spike);
  moved[0] += 10.0;
  mesh->SetPoint(spike, moved);

  auto tracker = TrackerType::New();
  tracker->SetSurface(StillSphere());
  tracker->SetInitialMesh(mesh);
  tracker->Update();
  for (unsigned int f = 1; f < 3; ++f)
  {
    EXPECT_LT(FarthestFromSphere(tracker->GetOutput(f), radius), 0.3) << "frame " << f;
  }
  EXPECT_GE(tracker->GetUnprojectedVertices()[1], 1u); // the spike's projection failed, and was counted
}

TEST(DynamicSurfaceTrackingFilter, AMeshIsHeldToItsBloodPoolWhereThePoolLetGo)
{
  // The surface stays a whole sphere in every frame, but from frame 1 the pool has let go of its cap x > 10 mm
  // (as the pool lets go of the outflow tract while the 4-D surface, which sees the frames before, keeps it).
  auto         surface = StillSphere();
  const auto * image = surface->GetImage();
  auto         pool = TrackerType::PoolImageType::New();
  pool->CopyInformation(image);
  pool->SetRegions(image->GetLargestPossibleRegion());
  pool->Allocate();
  itk::ImageRegionIteratorWithIndex<TrackerType::PoolImageType> it(pool, pool->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    ImageType::PointType p;
    pool->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const bool inSphere = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) < radius;
    it.Set(inSphere && (it.GetIndex()[3] == 0 || p[0] < 10.0) ? 1 : 0);
  }
  auto tracker = TrackerType::New();
  tracker->SetSurface(surface);
  tracker->SetInitialMesh(SphereMesh());
  tracker->SetBloodPool(pool);
  tracker->Update();

  EXPECT_EQ(tracker->GetPulledVertices()[0], 0u);
  EXPECT_EQ(tracker->GetSurfaceBeyondPool()[0].areaShare, 0.0);
  for (unsigned int f = 1; f < 3; ++f)
  {
    const auto after = itk::MeshBeyondBloodPool::Compute(tracker->GetOutput(f), pool.GetPointer(), f, 0.0);
    EXPECT_LE(after.maximum, tracker->GetPoolTolerance() + 0.5) << "frame " << f;
    EXPECT_LT(Reach(tracker->GetOutput(f)), 10.0 + tracker->GetPoolTolerance() + 0.5) << "frame " << f;
  }
  // Frame 1 is the first where the pool let go: there the surface lay outside it, and that is reported.
  EXPECT_GT(tracker->GetPulledVertices()[1], 0u);
  EXPECT_GT(tracker->GetSurfaceBeyondPool()[1].areaShare, 0.01);
  EXPECT_GT(tracker->GetSurfaceBeyondPool()[1].maximum, 5.0);

  // Without the pool the mesh stays on the whole sphere.
  auto free = TrackerType::New();
  free->SetSurface(surface);
  free->SetInitialMesh(SphereMesh());
  free->Update();
  EXPECT_TRUE(free->GetSurfaceBeyondPool().empty());
  EXPECT_GT(Reach(free->GetOutput(1)), radius - 0.5);
}

TEST(DynamicSurfaceTrackingFilter, PeriodicTrackingFromAnyFrameFollowsTheWholeCycle)
{
  // From frame 5 of 8 the tracking runs through the cycle's end: its steps must start within the period (the
  // surface's periodic copies reach one support past it, not a cycle), or frames 1 to 4 would find no surface
  // (measured without: up to 1.1 mm off at frame 3, 2.8 mm at frame 4).
  constexpr unsigned int frames = 8, initial = 5;
  auto                   tracker = TrackerType::New();
  tracker->SetSurface(BreathingSphere(frames));
  tracker->SetInitialMesh(SphereMesh(BreathingRadius(initial, frames)));
  tracker->SetInitialFrame(initial);
  tracker->Update();
  for (unsigned int f = 0; f < frames; ++f)
  {
    // Within 0.5 mm: the planes fitted over neighbouring frames keep the largest sphere 0.35 mm inside.
    EXPECT_LT(FarthestFromSphere(tracker->GetOutput(f), BreathingRadius(f, frames)), 0.5) << "frame " << f;
    EXPECT_EQ(tracker->GetUnprojectedVertices()[f], 0u) << "frame " << f;
  }
  // A sphere that only breathes brings its vertices back after a cycle.
  EXPECT_GE(tracker->GetCycleClosureDistance(), 0.0);
  EXPECT_LT(tracker->GetCycleClosureDistance(), 0.5);

  // Up to date, the tracker does not run again for a filter downstream of one of its frames (GraftMeshOutput).
  const auto tracked = tracker->GetOutput(2)->GetMTime();
  tracker->GetOutput(2)->Update();
  tracker->Update();
  EXPECT_EQ(tracker->GetOutput(2)->GetMTime(), tracked) << "the cycle was tracked again though nothing had changed";
}
