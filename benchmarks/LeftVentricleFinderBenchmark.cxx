/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// LeftVentricleFinder's time per study, on 1 and 2 threads: the built-in phantom (156 x 192 x 25 x 25), and the
// real studies where they are (../shared/data/acdc: five 4-D NIfTI; ../shared/data/sunnybrook: two DICOM folders).
// The reading is outside the timing. Target (issue #15): under 1 s per study on 2 threads.
#include "itkCardiacPhantomImageSource.h"
#include "DynamicSurfaceRealDataFolder.h"
#include "itkDicomCineSeriesReader.h"
#include "itkImageFileReader.h"
#include "itkLeftVentricleFinder.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>

namespace {
using ImageType = itk::Image<float, 4>;
namespace fs = std::filesystem;

// Every study of the shared data that is present, read once: name and image.
const std::map<std::string, ImageType::Pointer> &
Studies()
{
  static std::map<std::string, ImageType::Pointer> images;
  if (!images.empty())
  {
    return images;
  }
  auto phantom = itk::CardiacPhantomImageSource::New();
  phantom->Update();
  images["phantom"] = phantom->GetOutput();
  const fs::path data = RealDataFolder();
  if (fs::is_directory(data / "acdc"))
  {
    for (const auto & entry : fs::directory_iterator(data / "acdc"))
    {
      if (fs::exists(entry.path() / "image.nii.gz"))
      {
        auto reader = itk::ImageFileReader<ImageType>::New();
        reader->SetFileName((entry.path() / "image.nii.gz").string());
        reader->Update();
        images["acdc/" + entry.path().filename().string()] = reader->GetOutput();
      }
    }
  }
  if (fs::is_directory(data / "sunnybrook"))
  {
    for (const auto & entry : fs::directory_iterator(data / "sunnybrook"))
    {
      if (fs::is_directory(entry.path() / "dicom"))
      {
        auto reader = itk::DicomCineSeriesReader::New();
        reader->SetDirectory((entry.path() / "dicom").string());
        reader->Update();
        images["sunnybrook/" + entry.path().filename().string()] = reader->GetOutput();
      }
    }
  }
  return images;
}

void
BM_LeftVentricleFinder(benchmark::State & state, const ImageType * image)
{
  const auto threads = static_cast<unsigned int>(state.range(0));
  itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(threads);
  double confidence = 0.0, frame = 0.0;
  for (auto _ : state)
  {
    auto finder = itk::LeftVentricleFinder<ImageType>::New();
    finder->SetInput(image);
    finder->Update();
    confidence = finder->GetConfidence();
    frame = finder->GetReferenceFrame();
  }
  state.counters["threads"] = threads;
  state.counters["confidence"] = confidence;
  state.counters["frame"] = frame;
}
} // namespace

int
main(int argc, char ** argv)
{
  benchmark::Initialize(&argc, argv);
  for (const auto & [name, image] : Studies())
  {
    benchmark::RegisterBenchmark(("LeftVentricleFinder/" + name).c_str(), BM_LeftVentricleFinder, image.GetPointer())
      ->Arg(1)
      ->Arg(2)
      ->ArgName("threads")
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
