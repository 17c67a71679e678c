/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// Restricted projections per second on the 4-D WLS surface of the default phantom (its point density),
// and the first-frame mesh, for 1 and 2 threads. Run with --benchmark_repetitions=N for medians.
#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkCardiacPhantomImageSource.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkMultiThreaderBase.h"
#include "itkWLSSurfaceMeshSource.h"
#include "itkWeightedLeastSquaresSurface.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

namespace {
using SourceType = itk::CardiacPhantomImageSource;
using ImageType = SourceType::OutputImageType;
using SurfaceType = itk::WeightedLeastSquaresSurface<double, 4>;

struct Fixture
{
  SourceType::Pointer  phantom;
  SurfaceType::Pointer surface;
};

const Fixture &
Surface()
{
  static Fixture fixture = [] {
    Fixture f;
    f.phantom = SourceType::New();
    f.phantom->Update();
    using BoundaryType = itk::ClusterBoundaryImageFilter<ImageType>;
    auto boundary = BoundaryType::New();
    boundary->SetInput(f.phantom->GetOutput());
    boundary->SetStepThreshold(60.0);
    auto points = itk::BoundaryVotesToPointSetFilter<BoundaryType::OutputImageType>::New();
    points->SetInput(boundary->GetOutput());
    points->SetFaceCrossing(boundary->GetFaceCrossingOutput());
    points->SetBoundingBox(f.phantom->GetBloodPoolBoundingBox(14.0));
    const double h = 1.5 * f.phantom->GetOutput()->GetSpacing()[0];
    points->SetTimeScale(h);
    points->Update();
    f.surface = SurfaceType::New();
    f.surface->SetImage(f.phantom->GetOutput());
    f.surface->SetKernelRadius(h);
    f.surface->SetTimeScale(h);
    f.surface->SetTemporalPeriod(h * f.phantom->GetSize()[3]);
    f.surface->SetPointSet(points->GetOutput());
    f.surface->Build();
    return f;
  }();
  return fixture;
}

void
BM_RestrictedProjections(benchmark::State & state)
{
  const Fixture & f = Surface();
  // Start points on the truth of random frames, pushed up to 1 mm off along random directions.
  std::mt19937                           generator(1);
  std::uniform_int_distribution<int>     frame(0, 24);
  std::uniform_real_distribution<double> offset(-1.0, 1.0);
  std::vector<SurfaceType::PointType>    starts;
  for (unsigned int k = 0; k < 8; ++k)
  {
    const int  t = frame(generator);
    const auto mesh = f.phantom->GetEndocardialMesh(t, 4);
    for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
    {
      SurfaceType::PointType p;
      for (unsigned int d = 0; d < 3; ++d)
      {
        p[d] = it.Value()[d] + offset(generator);
      }
      p[3] = f.surface->FrameToTime(t);
      starts.push_back(p);
    }
  }
  auto threader = itk::MultiThreaderBase::New();
  threader->SetNumberOfWorkUnits(static_cast<unsigned int>(state.range(0)));
  threader->SetMaximumNumberOfThreads(static_cast<unsigned int>(state.range(0)));
  std::vector<unsigned char> converged(starts.size());
  for (auto _ : state)
  {
    threader->ParallelizeArray(
      0,
      starts.size(),
      [&](itk::SizeValueType i) { converged[i] = f.surface->ProjectInTimeSlice(starts[i]).converged; },
      nullptr);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(starts.size()));
  state.counters["converged share"] =
    static_cast<double>(std::count(converged.begin(), converged.end(), 1)) / static_cast<double>(starts.size());
}

void
BM_FirstFrameMesh(benchmark::State & state)
{
  const Fixture & f = Surface();
  for (auto _ : state)
  {
    auto source = itk::WLSSurfaceMeshSource<SurfaceType>::New();
    source->SetSurface(f.surface);
    source->SetBoundingBox(f.phantom->GetBloodPoolBoundingBox(4.0));
    source->SetNumberOfWorkUnits(static_cast<unsigned int>(state.range(0)));
    itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(static_cast<unsigned int>(state.range(0)));
    source->Update();
    benchmark::DoNotOptimize(source->GetOutput()->GetNumberOfPoints());
  }
}
} // namespace

BENCHMARK(BM_RestrictedProjections)
  ->Arg(1)
  ->Arg(2)
  ->ArgName("threads")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);
BENCHMARK(BM_FirstFrameMesh)
  ->Arg(1)
  ->Arg(2)
  ->ArgName("threads")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);

BENCHMARK_MAIN();
