/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The whole method on the paper-sized phantom (156 x 192 x 25 slices x 25 frames, box about 58 x 58 x
// 88 mm around the ventricle), with the time of each stage as counters. Run with
// --benchmark_repetitions=N for medians.
#include "itkCardiacPhantomImageSource.h"
#include "itkDynamicSurfaceReconstructionFilter.h"

#include <benchmark/benchmark.h>

namespace {
itk::CardiacPhantomImageSource *
Phantom()
{
  static itk::CardiacPhantomImageSource::Pointer phantom = [] {
    auto p = itk::CardiacPhantomImageSource::New();
    p->Update();
    return p;
  }();
  return phantom.GetPointer();
}

void
BM_WholeCycle(benchmark::State & state)
{
  auto *                        phantom = Phantom();
  const auto                    threads = static_cast<unsigned int>(state.range(0));
  std::map<std::string, double> stages;
  for (auto _ : state)
  {
    auto filter = itk::DynamicSurfaceReconstructionFilter::New();
    filter->SetInput(phantom->GetOutput());
    filter->SetStepThreshold(60.0);
    filter->SetBoundingBox(phantom->GetBloodPoolBoundingBox(4.0));
    filter->SetNumberOfWorkUnits(threads);
    itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(threads);
    filter->Update();
    for (const auto & s : filter->GetStageTimes())
    {
      stages[s.first] = s.second;
    }
  }
  for (const auto & s : stages)
  {
    state.counters[s.first + " s"] = s.second;
  }
}
} // namespace

BENCHMARK(BM_WholeCycle)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

BENCHMARK_MAIN();
