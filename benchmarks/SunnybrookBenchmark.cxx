/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The pipeline on the real Sunnybrook cine studies (../shared/data/sunnybrook, skipped where absent),
// per stage, for 1 and 2 threads:
//  - slice enrichment of the whole 4-D study (10 mm slices, 1.37 mm pixels: the filter's own rule, 6 new slices
//    per gap; the pipeline's default inserts 4, a kernel radius apart),
//    optical flow and linear;
//  - the whole pipeline with the settings of the contour comparison: all the defaults since session 22 (tau from
//    the box's 2-means, slice enrichment, 1.64 mm edges; before, no enrichment and 3 mm edges), the box being the
//    expert contours' extent + 10 mm in voxels, with each stage's time as a counter.
// Run with --benchmark_repetitions=N for medians; one whole-pipeline run takes minutes.
#include "DynamicSurfaceRealDataFolder.h"
#include "DynamicSurfaceWholeCycleRun.h"
#include "itkDicomCineSeriesReader.h"
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkOpticalFlowSliceInterpolationImageFilter.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <string>

namespace {
using ImageType = itk::DynamicSurfaceReconstructionFilter::ImageType;

// A study and the box around its left ventricle in voxel indices (lower and upper corner, x y z): the
// expert contours' extent + 10 mm, as DynamicSurfaceSunnybrookContourTest derives and prints it (for
// SC-HF-I-1, the study it runs; SC-HF-I-2's box came from the same code pointed at that study).
struct Study
{
  std::string name;
  double      lower[3];
  double      upper[3];
};
const Study studies[] = { { "SC-HF-I-1", { 98, 106, 0 }, { 160, 166, 11 } },
                          { "SC-HF-I-2", { 95, 78, 0 }, { 161, 156, 11 } } };

std::filesystem::path
StudyFolder(const Study & study)
{
  return RealDataFolder() / "sunnybrook" / study.name / "dicom";
}

// Each study is read once for all benchmarks.
const ImageType *
Read(const Study & study)
{
  static std::map<std::string, ImageType::Pointer> images;
  auto &                                           image = images[study.name];
  if (image.IsNull())
  {
    auto reader = itk::DicomCineSeriesReader::New();
    reader->SetDirectory(StudyFolder(study).string());
    reader->Update();
    image = reader->GetOutput();
  }
  return image.GetPointer();
}

void
SetThreads(benchmark::State & state, unsigned int threads)
{
  itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(threads);
  state.counters["threads"] = threads;
}

void
BM_SunnybrookSliceEnrichment(benchmark::State & state, const Study * study, bool linear)
{
  const auto * image = Read(*study);
  const auto   threads = static_cast<unsigned int>(state.range(0));
  SetThreads(state, threads);
  using EnrichmentType = itk::OpticalFlowSliceInterpolationImageFilter<ImageType>;
  unsigned int slices = 0;
  for (auto _ : state)
  {
    auto filter = EnrichmentType::New();
    filter->SetInput(image);
    filter->SetInterpolation(linear ? EnrichmentType::InterpolationEnum::Linear
                                    : EnrichmentType::InterpolationEnum::OpticalFlow);
    filter->SetNumberOfWorkUnits(threads);
    filter->Update();
    slices = static_cast<unsigned int>(filter->GetOutput()->GetLargestPossibleRegion().GetSize(2));
  }
  state.counters["slices_out"] = slices;
}

void
BM_SunnybrookWholeCycle(benchmark::State & state, const Study * study)
{
  const auto * image = Read(*study);
  const auto   threads = static_cast<unsigned int>(state.range(0));
  SetThreads(state, threads);
  const auto   box = itk::PhysicalBox::FromImageIndices(image, study->lower, study->upper);
  const double tau = itk::DynamicSurfaceReconstructionFilter::EstimateStepThreshold(image, box, 0);
  RunWholeCycle(state, [&](itk::DynamicSurfaceReconstructionFilter * filter) {
    filter->SetInput(image);
    filter->SetStepThreshold(tau);
    filter->SetBoundingBox(box);
    filter->SetNumberOfWorkUnits(threads);
  });
  state.counters["tau"] = tau;
}
// One run per repetition, wall-clock seconds, for 1 and 2 threads.
void
OnOneAndTwoThreads(benchmark::internal::Benchmark * b)
{
  b->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
}
} // namespace

int
main(int argc, char ** argv)
{
  benchmark::Initialize(&argc, argv);
  unsigned int present = 0;
  for (const auto & study : studies)
  {
    if (!std::filesystem::is_directory(StudyFolder(study)))
    {
      std::cout << study.name << ": not at " << StudyFolder(study) << ", skipped" << std::endl;
      continue;
    }
    ++present;
    for (const bool linear : { false, true })
    {
      OnOneAndTwoThreads(benchmark::RegisterBenchmark(
        ("BM_SliceEnrichment/" + study.name + (linear ? "/linear" : "/flow")).c_str(),
        [&study, linear](benchmark::State & state) { BM_SunnybrookSliceEnrichment(state, &study, linear); }));
    }
    OnOneAndTwoThreads(
      benchmark::RegisterBenchmark(("BM_WholeCycle/" + study.name).c_str(),
                                   [&study](benchmark::State & state) { BM_SunnybrookWholeCycle(state, &study); }));
  }
  if (present == 0)
  {
    std::cout << "no Sunnybrook study found: nothing to run" << std::endl;
    return 0;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
