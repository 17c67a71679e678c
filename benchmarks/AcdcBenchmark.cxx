/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The whole pipeline with the program's defaults on the real ACDC cine studies (../shared/data/acdc, skipped
// where absent), on 2 threads: the seeded blood pool, tau from the box's 2-means, slice enrichment (10 mm slices
// over 1.37-1.56 mm pixels: linear, 3 or 4 per gap, about a kernel radius apart), the automatic edge length.
// Issue #14 asks for one real study of 20-35 frames end to end in at most 60 s this way. Each stage's seconds
// are counters. Run with --benchmark_repetitions=N for medians; one run takes 30-45 s.
#include "DynamicSurfaceRealDataFolder.h"
#include "DynamicSurfaceWholeCycleRun.h"
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkImageFileReader.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <iostream>
#include <string>

namespace {
using ImageType = itk::DynamicSurfaceReconstructionFilter::ImageType;

// A study and the box around its left ventricle in voxel indices (lower and upper corner, x y z): the expert
// labels' extent + 10 mm in-plane and one slice, as DynamicSurfaceAcdcTest derives and prints it.
struct Study
{
  std::string name;
  double      lower[3];
  double      upper[3];
};
const Study studies[] = { { "patient008", { 18, 9, 0 }, { 77, 71, 6 } },
                          { "patient016", { 10, 6, 0 }, { 81, 79, 6 } },
                          { "patient044", { 29, 28, 0 }, { 79, 84, 6 } },
                          { "patient064", { 28, 39, 0 }, { 74, 92, 6 } } };

std::filesystem::path
StudyFile(const Study & study)
{
  return RealDataFolder() / "acdc" / study.name / "image.nii.gz";
}

void
BM_AcdcWholeCycle(benchmark::State & state, const Study * study)
{
  auto reader = itk::ImageFileReader<ImageType>::New();
  reader->SetFileName(StudyFile(*study).string());
  reader->Update();
  const ImageType * image = reader->GetOutput();
  const auto        threads = static_cast<unsigned int>(state.range(0));
  itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(threads);
  const auto   box = itk::PhysicalBox::FromImageIndices(image, study->lower, study->upper);
  const double tau = itk::DynamicSurfaceReconstructionFilter::EstimateStepThreshold(image, box, 0);
  RunWholeCycle(state, [&](itk::DynamicSurfaceReconstructionFilter * filter) {
    filter->SetInput(image);
    filter->SetStepThreshold(tau);
    filter->SetBoundingBox(box);
    filter->SetSeededBloodPool(true);
    filter->SetSliceInterpolation(itk::DynamicSurfaceReconstructionFilter::SliceInterpolationEnum::Linear);
    filter->SetNumberOfWorkUnits(threads);
  });
}
} // namespace

int
main(int argc, char ** argv)
{
  benchmark::Initialize(&argc, argv);
  unsigned int present = 0;
  for (const auto & study : studies)
  {
    if (!std::filesystem::exists(StudyFile(study)))
    {
      std::cout << study.name << ": not at " << StudyFile(study) << ", skipped" << std::endl;
      continue;
    }
    ++present;
    benchmark::RegisterBenchmark(("BM_WholeCycle/" + study.name).c_str(),
                                 [&study](benchmark::State & state) { BM_AcdcWholeCycle(state, &study); })
      ->Arg(2)
      ->ArgName("threads")
      ->Unit(benchmark::kSecond)
      ->UseRealTime()
      ->Iterations(1);
  }
  if (present == 0)
  {
    std::cout << "no ACDC study found: nothing to run" << std::endl;
    return 0;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
