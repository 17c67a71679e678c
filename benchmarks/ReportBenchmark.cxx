/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// What report.html adds to a run: DynamicSurfaceReportWriter on the built-in phantom's reconstruction (156 x 192 x
// 25 slices x 25 frames: 50 slice pictures, the volume curve, the tables). The reconstruction is outside the timing.
#include "itkCardiacPhantomImageSource.h"
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkDynamicSurfaceReportWriter.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {
const itk::DynamicSurfaceReconstructionFilter *
PhantomReconstruction()
{
  static const auto filter = [] {
    auto phantom = itk::CardiacPhantomImageSource::New();
    phantom->Update();
    auto reconstruction = itk::DynamicSurfaceReconstructionFilter::New();
    reconstruction->SetInput(phantom->GetOutput());
    reconstruction->SetStepThreshold(60.0);
    reconstruction->SetBoundingBox(phantom->GetBloodPoolBoundingBox(4.0));
    reconstruction->Update();
    return reconstruction;
  }();
  return filter.GetPointer();
}

void
BM_ReportOfThePhantom(benchmark::State & state)
{
  const auto * reconstruction = PhantomReconstruction();
  const auto   file = std::filesystem::temp_directory_path() / "dynamic-surface-report-benchmark.html";
  for (auto _ : state)
  {
    auto writer = itk::DynamicSurfaceReportWriter::New();
    writer->SetReconstruction(reconstruction);
    writer->SetFileName(file.string());
    writer->Write();
  }
  std::filesystem::remove(file);
}
BENCHMARK(BM_ReportOfThePhantom)->Unit(benchmark::kMillisecond)->UseRealTime();
} // namespace

BENCHMARK_MAIN();
