/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// What report.html adds to a run: DynamicSurfaceReportWriter on the built-in phantom's reconstruction (156 x 192 x
// 25 slices x 25 frames: 50 slice pictures, the volume curve, the 3-D view, the tables). The reconstruction is
// outside the timing; it is timed once, and the counter report_share_of_run is the report's time over it (issue
// #16: at most 10%).
#include "itkCardiacPhantomImageSource.h"
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkDynamicSurfaceReportWriter.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

namespace {
double reconstructionSeconds = 0.0;

const itk::DynamicSurfaceReconstructionFilter *
PhantomReconstruction()
{
  static const auto filter = [] {
    const auto start = std::chrono::steady_clock::now();
    auto       phantom = itk::CardiacPhantomImageSource::New();
    phantom->Update();
    auto reconstruction = itk::DynamicSurfaceReconstructionFilter::New();
    reconstruction->SetInput(phantom->GetOutput());
    reconstruction->SetStepThreshold(60.0);
    reconstruction->SetBoundingBox(phantom->GetBloodPoolBoundingBox(4.0));
    reconstruction->Update();
    reconstructionSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return reconstruction;
  }();
  return filter.GetPointer();
}

void
BM_ReportOfThePhantom(benchmark::State & state)
{
  const auto * reconstruction = PhantomReconstruction();
  const auto   file = std::filesystem::temp_directory_path() / "dynamic-surface-report-benchmark.html";
  double       seconds = 0.0;
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    auto       writer = itk::DynamicSurfaceReportWriter::New();
    writer->SetReconstruction(reconstruction);
    writer->SetFileName(file.string());
    writer->Write();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["reconstruction_s"] = reconstructionSeconds;
  state.counters["report_share_of_run"] = seconds / static_cast<double>(state.iterations()) / reconstructionSeconds;
  std::filesystem::remove(file);
}
BENCHMARK(BM_ReportOfThePhantom)->Unit(benchmark::kMillisecond)->UseRealTime();
} // namespace

BENCHMARK_MAIN();
