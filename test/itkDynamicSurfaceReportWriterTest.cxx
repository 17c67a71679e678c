/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The visual report: its numbers are summary.json's, every picture decodes at the size its SVG says, the volume
// curve's plot survives (VTK's SVG clip), the slices' cuts lie where the mesh cuts the slice planes, and the
// report's own warnings fire when the box cuts the chamber.
#include "DynamicSurfaceReportCheck.h"
#include "DynamicSurfaceScratchFolder.h"
#include "DynamicSurfaceTestPhantom.h"
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkDynamicSurfaceReportWriter.h"
#include "itkDynamicSurfaceResultWriter.h"
#include "itkDynamicSurfaceSummary.h"
#include "itkMeshSliceCut.h"

#include <gtest/gtest.h>
#include <vtkSphereSource.h>

#include <cmath>

namespace {
using FilterType = itk::DynamicSurfaceReconstructionFilter;

// The small phantom of the composite's thread test (64 x 64 x 20 slices x 10 frames): reconstructed once, shared.
FilterType::Pointer
Reconstruction(double boxMargin)
{
  const auto phantom = RenderedPhantom(64, 64, 20, 10, 2.5, 5.0);
  auto       filter = FilterType::New();
  filter->SetInput(phantom->GetOutput());
  filter->SetStepThreshold(60.0);
  filter->SetBoundingBox(phantom->GetBloodPoolBoundingBox(boxMargin));
  filter->Update();
  return filter;
}
const FilterType *
PhantomReconstruction()
{
  static const auto filter = Reconstruction(4.0);
  return filter.GetPointer();
}

std::string
WrittenReport()
{
  static const std::string html = [] {
    const auto file = ProcessScratchFolder() / "report.html";
    auto       writer = itk::DynamicSurfaceReportWriter::New();
    writer->SetReconstruction(PhantomReconstruction());
    writer->SetFileName(file.string());
    writer->Write();
    return ReportCheck::ReadText(file);
  }();
  return html;
}
} // namespace

TEST(DynamicSurfaceReportWriter, ShowsTheSummarysNumbersAndEveryPictureDecodes)
{
  const std::string html = WrittenReport();
  ReportCheck::ExpectSummarysNumbers(html, itk::DynamicSurfaceSummary(PhantomReconstruction()));
  EXPECT_NE(html.find("The result passed its own checks."), std::string::npos);
  const auto slices = PhantomReconstruction()->GetInput()->GetLargestPossibleRegion().GetSize(2);
  ReportCheck::ExpectEveryPictureDecodes(html, 2 * slices);
}

TEST(DynamicSurfaceReportWriter, TheVolumeCurveIsPlottedWithEveryFrame)
{
  const std::string html = WrittenReport();
  // The curve's polyline lies in the chart's data group; VTK's SVG device clipped it away before the fix.
  const auto data = html.find("class=\"data\"");
  ASSERT_NE(data, std::string::npos);
  const auto         start = html.find("points=\"", data);
  const auto         end = html.find('"', start + 8);
  std::istringstream points(html.substr(start + 8, end - start - 8));
  std::string        point;
  unsigned int       count = 0;
  while (points >> point)
  {
    ++count;
  }
  EXPECT_EQ(count, PhantomReconstruction()->GetNumberOfFrames());
}

TEST(DynamicSurfaceReportWriter, ASlicesCutLiesOnTheSurface)
{
  // A sphere of radius 20 mm cut by the slices of an oblique image: each cut point, back in mm, lies on the
  // sphere, in the slice's plane.
  using ImageType = itk::Image<float, 4>;
  auto image = ImageType::New();
  image->SetRegions(ImageType::SizeType{ { 40, 40, 12, 1 } });
  const double             spacing[4] = { 1.5, 1.5, 6.0, 1.0 };
  const double             origin[4] = { -30.0, -25.0, -35.0, 0.0 };
  ImageType::DirectionType direction;
  direction.SetIdentity();
  const double a = 0.5; // a rotation about the first axis: the slices are oblique
  direction[1][1] = std::cos(a), direction[1][2] = -std::sin(a);
  direction[2][1] = std::sin(a), direction[2][2] = std::cos(a);
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->SetDirection(direction);
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetCenter(0.0, 5.0, 0.0);
  sphere->SetRadius(20.0);
  sphere->SetThetaResolution(120);
  sphere->SetPhiResolution(120);
  sphere->Update();
  unsigned int cutSlices = 0;
  for (long k = 0; k < 12; ++k)
  {
    const auto segments = itk::MeshSliceCut::Compute(image.GetPointer(), k, sphere->GetOutput());
    cutSlices += segments.empty() ? 0 : 1;
    for (const auto & segment : segments)
    {
      for (const auto & p : segment)
      {
        ImageType::PointType            x;
        itk::ContinuousIndex<double, 4> index;
        index[0] = p[0], index[1] = p[1], index[2] = static_cast<double>(k), index[3] = 0.0;
        image->TransformContinuousIndexToPhysicalPoint(index, x);
        EXPECT_NEAR(std::hypot(x[0], x[1] - 5.0, x[2]), 20.0, 0.05) << "slice " << k;
      }
    }
  }
  EXPECT_GE(cutSlices, 5u);
}

TEST(DynamicSurfaceReportWriter, WarnsWhenTheSurfaceTouchesTheBoxsSides)
{
  const auto warnings = itk::DynamicSurfaceReportWriter::ReportWarnings(PhantomReconstruction());
  for (const auto & w : warnings)
  {
    EXPECT_EQ(w.find("touches the box"), std::string::npos) << w;
  }
  // A box 3 mm inside the blood pool's: the surface is cut flat at its sides.
  const auto tight = Reconstruction(-3.0);
  bool       touches = false;
  for (const auto & w : itk::DynamicSurfaceReportWriter::ReportWarnings(tight))
  {
    std::cout << w << std::endl;
    touches = touches || w.find("touches the box's sides") != std::string::npos;
  }
  EXPECT_TRUE(touches);
}

TEST(DynamicSurfaceReportWriter, TheResultWriterWritesItUnlessTurnedOff)
{
  for (const bool report : { true, false })
  {
    const auto folder = ProcessScratchFolder() / (report ? "with" : "without");
    auto       writer = itk::DynamicSurfaceResultWriter::New();
    writer->SetReconstruction(PhantomReconstruction());
    writer->SetOutputDirectory(folder.string());
    writer->SetWriteReport(report);
    writer->Write();
    EXPECT_EQ(std::filesystem::exists(folder / "report.html"), report);
    EXPECT_TRUE(std::filesystem::exists(folder / "summary.json"));
  }
  // --overwrite counts report.html as a run's file.
  auto again = itk::DynamicSurfaceResultWriter::New();
  again->SetReconstruction(PhantomReconstruction());
  again->SetOutputDirectory((ProcessScratchFolder() / "with").string());
  again->SetOverwrite(true);
  EXPECT_NO_THROW(again->Write());
}

TEST(DynamicSurfaceReportWriter, RefusesWithoutAReconstructionOrAFile)
{
  auto writer = itk::DynamicSurfaceReportWriter::New();
  writer->SetFileName((ProcessScratchFolder() / "none.html").string());
  EXPECT_THROW(writer->Write(), itk::ExceptionObject);
  writer->SetReconstruction(PhantomReconstruction());
  writer->SetFileName("");
  EXPECT_THROW(writer->Write(), itk::ExceptionObject);
  writer->SetFileName("/proc/no-such-folder/report.html");
  EXPECT_THROW(writer->Write(), itk::ExceptionObject);
}
