/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// Regression against committed baseline meshes: the whole pipeline on a reduced phantom (64 x 64 x 20
// slices x 10 frames, 2 mm pixels, 5 mm slices, so slice enrichment runs) must reproduce
// test/baseline/regression_frame_NNN.vtk: vertex count within 2%, mean symmetric distance below
// 0.05 mm, volume within 0.5%. The baselines change only on purpose:
//   DYNAMIC_SURFACE_REGENERATE_BASELINES=1 build/bin/DynamicSurfaceRegressionTest
// rewrites them from the current pipeline (then review and commit them).
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkMeshFileReader.h"
#include "itkMeshFileWriter.h"
#include "itkMeshSurfaceDistance.h"
#include "itkTriangleMeshMeasures.h"

#include "DynamicSurfaceTestPhantom.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace fs = std::filesystem;

namespace {
using FilterType = itk::DynamicSurfaceReconstructionFilter;
using MeshType = FilterType::MeshType;

const unsigned int baselineFrames[] = { 0, 3, 6 };

fs::path
BaselinePath(unsigned int frame)
{
  std::ostringstream name;
  name << "regression_frame_" << std::setw(3) << std::setfill('0') << frame << ".vtk";
  return fs::path(DYNAMIC_SURFACE_SOURCE_DIR) / "test" / "baseline" / name.str();
}
} // namespace

TEST(DynamicSurfaceRegression, PipelineReproducesTheBaselineMeshes)
{
  const auto phantom = RenderedPhantom(64, 64, 20, 10, 2.0, 5.0);
  auto       filter = FilterType::New();
  // The baselines are the paper's pipeline (every boundary in the box); the seeded blood pool is held to the
  // phantom's truth in itkDynamicSurfaceReconstructionFilterTest and to the experts on the real studies.
  filter->SetSeededBloodPool(false);
  filter->SetInput(phantom->GetOutput());
  filter->SetStepThreshold(60.0);
  filter->SetBoundingBox(phantom->GetBloodPoolBoundingBox(4.0));
  filter->Update();
  ASSERT_GT(filter->GetInsertedSlices(), 0u) << "the case is meant to run slice enrichment";

  const bool regenerate = std::getenv("DYNAMIC_SURFACE_REGENERATE_BASELINES") != nullptr;
  for (const unsigned int frame : baselineFrames)
  {
    const MeshType * mesh = filter->GetOutput(frame);
    if (regenerate)
    {
      auto writer = itk::MeshFileWriter<MeshType>::New();
      writer->SetInput(mesh);
      writer->SetFileName(BaselinePath(frame).string());
      writer->SetFileTypeAsBINARY();
      writer->Update();
      std::cout << "wrote " << BaselinePath(frame) << std::endl;
      continue;
    }
    ASSERT_TRUE(fs::exists(BaselinePath(frame))) << BaselinePath(frame) << " is missing; see this file's header";
    auto reader = itk::MeshFileReader<MeshType>::New();
    reader->SetFileName(BaselinePath(frame).string());
    reader->Update();
    const MeshType * baseline = reader->GetOutput();

    const auto   distance = itk::MeshSurfaceDistance::Compute(mesh, baseline);
    const double volume = itk::TriangleMeshMeasures::Compute(mesh).signedVolume;
    const double baselineVolume = itk::TriangleMeshMeasures::Compute(baseline).signedVolume;
    const double vertexChange =
      std::abs(static_cast<double>(mesh->GetNumberOfPoints()) - static_cast<double>(baseline->GetNumberOfPoints())) /
      static_cast<double>(baseline->GetNumberOfPoints());
    std::cout << "frame " << frame << ": " << mesh->GetNumberOfPoints() << " vertices (baseline "
              << baseline->GetNumberOfPoints() << "), " << distance << ", volume " << volume << " mm^3 (baseline "
              << baselineVolume << ")" << std::endl;
    EXPECT_LT(vertexChange, 0.02) << "frame " << frame;
    EXPECT_LT(distance.meanSymmetric, 0.05) << "frame " << frame;
    EXPECT_LT(std::abs(volume - baselineVolume) / baselineVolume, 0.005) << "frame " << frame;
  }
}
