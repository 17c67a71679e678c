/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// Speed of slice enrichment on the paper's acquisition (the default phantom, 156 x 192 x 25 slices of
// 5 mm x 25 frames, enriched to 73 slices of 1.67 mm), optical flow and linear, 1 and 2 threads. Run
// with --benchmark_repetitions=N for the median of N runs.
#include "itkCardiacPhantomImageSource.h"
#include "itkOpticalFlowSliceInterpolationImageFilter.h"

#include <benchmark/benchmark.h>

namespace {
using ImageType = itk::CardiacPhantomImageSource::OutputImageType;
using FilterType = itk::OpticalFlowSliceInterpolationImageFilter<ImageType>;
using Interpolation = itk::OpticalFlowSliceInterpolationImageFilterEnums::Interpolation;

const ImageType *
PaperAcquisition()
{
  static ImageType::Pointer image = [] {
    auto source = itk::CardiacPhantomImageSource::New();
    source->Update();
    ImageType::Pointer result = source->GetOutput();
    result->DisconnectPipeline();
    return result;
  }();
  return image;
}

void
BM_SliceEnrichment(benchmark::State & state)
{
  const auto          threads = static_cast<unsigned int>(state.range(0));
  const Interpolation interpolation = state.range(1) == 0 ? Interpolation::OpticalFlow : Interpolation::Linear;
  itk::SizeValueType  outputSlices = 0;
  const ImageType *   image = PaperAcquisition(); // rendered once, outside the timing
  for (auto _ : state)
  {
    auto filter = FilterType::New();
    filter->SetInput(image);
    filter->SetInterpolation(interpolation);
    filter->SetNumberOfWorkUnits(threads);
    filter->GetMultiThreader()->SetMaximumNumberOfThreads(threads);
    filter->Update();
    outputSlices = filter->GetOutput()->GetLargestPossibleRegion().GetSize(2);
    benchmark::DoNotOptimize(filter->GetOutput()->GetBufferPointer());
  }
  state.counters["slices_out"] = static_cast<double>(outputSlices);
}
} // namespace

// Arguments: threads, then the interpolation (0 optical flow, 1 linear).
BENCHMARK(BM_SliceEnrichment)
  ->ArgNames({ "threads", "linear" })
  ->Args({ 1, 0 })
  ->Args({ 2, 0 })
  ->Args({ 1, 1 })
  ->Args({ 2, 1 })
  ->Unit(benchmark::kSecond)
  ->UseRealTime()
  ->Iterations(1);

BENCHMARK_MAIN();
