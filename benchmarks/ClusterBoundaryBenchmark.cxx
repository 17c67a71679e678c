/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// Speed of the 4-D boundary voting (radius 1, 81-voxel windows) on the phantom at the paper's size
// after slice enrichment (156 x 192 x 60 x 25) and within a typical box (64 x 64 x 60 x 25), for 1 and 2
// threads. Run with --benchmark_repetitions=N for the median of N runs.
#include "itkCardiacPhantomImageSource.h"
#include "itkClusterBoundaryImageFilter.h"

#include <benchmark/benchmark.h>

namespace {
using ImageType = itk::CardiacPhantomImageSource::OutputImageType;

const ImageType *
EnrichedPhantom()
{
  static ImageType::Pointer image = [] {
    auto source = itk::CardiacPhantomImageSource::New();
    auto size = source->GetSize();
    size[2] = 60; // 25 slices of 5 mm enriched to about 2.1 mm
    source->SetSize(size);
    source->SetSliceSpacing(125.0 / 60.0);
    source->Update();
    ImageType::Pointer result = source->GetOutput();
    result->DisconnectPipeline();
    return result;
  }();
  return image;
}

void
RunVoting(benchmark::State & state, bool box)
{
  const ImageType *     image = EnrichedPhantom();
  ImageType::RegionType region = image->GetLargestPossibleRegion();
  if (box)
  {
    // 64 voxels per spatial axis, or all of an axis that has fewer (60 slices here).
    for (unsigned int d = 0; d < 3; ++d)
    {
      const itk::SizeValueType n = std::min<itk::SizeValueType>(64, region.GetSize(d));
      region.SetIndex(d, static_cast<itk::IndexValueType>((region.GetSize(d) - n) / 2));
      region.SetSize(d, n);
    }
  }
  const auto threads = static_cast<unsigned int>(state.range(0));
  using Method = itk::ClusterBoundaryImageFilterEnums::TwoMeansMethod;
  const Method method = state.range(1) == 0 ? Method::Exact : Method::Lloyd;
  for (auto _ : state)
  {
    auto filter = itk::ClusterBoundaryImageFilter<ImageType>::New();
    filter->SetInput(image);
    filter->SetStepThreshold(60.0);
    filter->SetTwoMeansMethod(method);
    filter->SetNumberOfWorkUnits(threads);
    filter->GetMultiThreader()->SetMaximumNumberOfThreads(threads);
    filter->UpdateOutputInformation();
    filter->GetOutput()->SetRequestedRegion(region);
    filter->Update();
    benchmark::DoNotOptimize(filter->GetOutput()->GetBufferPointer());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(region.GetNumberOfPixels()));
  state.counters["voxels"] = static_cast<double>(region.GetNumberOfPixels());
}

void
BM_VotingBox64(benchmark::State & state)
{
  RunVoting(state, true);
}
void
BM_VotingFullImage(benchmark::State & state)
{
  RunVoting(state, false);
}
} // namespace

// Arguments: threads, then the 2-means method (0 exact, 1 Lloyd).
BENCHMARK(BM_VotingBox64)
  ->ArgsProduct({ { 1, 2 }, { 0, 1 } })
  ->ArgNames({ "threads", "lloyd" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);
BENCHMARK(BM_VotingFullImage)
  ->ArgsProduct({ { 1, 2 }, { 0, 1 } })
  ->ArgNames({ "threads", "lloyd" })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);

BENCHMARK_MAIN();
