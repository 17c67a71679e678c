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
#include "itkMeshPolyDataBridge.h"
#include "itkMeshSliceCut.h"
#include "itkTransformMeshFilter.h"
#include "itkTranslationTransform.h"

#include <gtest/gtest.h>
#include <vtkSphereSource.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <regex>

namespace {
using FilterType = itk::DynamicSurfaceReconstructionFilter;

// The small phantom of the composite's thread test (64 x 64 x 20 slices x 10 frames).
const itk::CardiacPhantomImageSource *
SmallPhantom()
{
  static const auto phantom = RenderedPhantom(64, 64, 20, 10, 2.5, 5.0);
  return phantom.GetPointer();
}

// Reconstructed once per box, shared.
FilterType::Pointer
Reconstruction(double boxMargin)
{
  const auto * phantom = SmallPhantom();
  auto         filter = FilterType::New();
  filter->SetInput(const_cast<itk::CardiacPhantomImageSource *>(phantom)->GetOutput());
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
  ReportCheck::ExpectSummarysNumbers(
    html, itk::DynamicSurfaceSummary(itk::DynamicSurfaceResult::FromReconstruction(PhantomReconstruction())));
  EXPECT_NE(html.find("The result passed its own checks."), std::string::npos);
  const auto slices = PhantomReconstruction()->GetInput()->GetLargestPossibleRegion().GetSize(2);
  ReportCheck::ExpectEveryPictureDecodes(html, 2 * slices);
  ReportCheck::ExpectView3D(html);
}

TEST(DynamicSurfaceReportWriter, EveryFrameOnRequestAStripPerSlice)
{
  const auto * r = PhantomReconstruction();
  auto         writer = itk::DynamicSurfaceReportWriter::New();
  writer->SetReconstruction(r);
  writer->EveryFrameOn();
  const auto file = ProcessScratchFolder() / "every-frame.html";
  writer->SetFileName(file.string());
  writer->Write();
  const std::string html = ReportCheck::ReadText(file);
  const auto        slices = r->GetInput()->GetLargestPossibleRegion().GetSize(2);
  EXPECT_NE(html.find("<h2>Every frame, slice by slice</h2>"), std::string::npos);
  ReportCheck::ExpectEveryPictureDecodes(html, 2 * slices, slices * r->GetNumberOfFrames());
  // Off by default.
  EXPECT_EQ(WrittenReport().find("Every frame, slice by slice"), std::string::npos);
}

TEST(DynamicSurfaceReportWriter, EndSystoleShowsTheEndDiastolicCutAndEachVertexsWay)
{
  const std::string html = WrittenReport();
  const auto        es = html.find("<h2>End-systole");
  const auto        table = html.find("<h2>Every frame");
  ASSERT_NE(es, std::string::npos);
  const std::string edPart = html.substr(0, es), esPart = html.substr(es, table - es);
  // Yellow: the ED cut; cyan: the tracked vertices' ways from ED. Only at ES.
  for (const char * colour : { "stroke=\"#e6c828\"", "stroke=\"#28bee6\"" })
  {
    EXPECT_EQ(edPart.find(colour), std::string::npos) << colour;
    EXPECT_NE(esPart.find(colour), std::string::npos) << colour;
  }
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
  const auto warnings = itk::DynamicSurfaceReportWriter::ReportWarnings(
    itk::DynamicSurfaceResult::FromReconstruction(PhantomReconstruction()));
  for (const auto & w : warnings)
  {
    EXPECT_EQ(w.find("touches the box"), std::string::npos) << w;
  }
  // A box 3 mm inside the blood pool's: the surface is cut flat at its sides.
  const auto tight = Reconstruction(-3.0);
  bool       touches = false;
  for (const auto & w :
       itk::DynamicSurfaceReportWriter::ReportWarnings(itk::DynamicSurfaceResult::FromReconstruction(tight)))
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

TEST(DynamicSurfaceResult, TheCycleEndsAreTheLargestAndSmallestVolumes)
{
  const auto ends = itk::DynamicSurfaceResult::FindCycleEnds({ 50.0, 80.0, 120.0, 90.0, 40.0, 60.0 });
  EXPECT_EQ(ends.endDiastolicFrame, 2u);
  EXPECT_EQ(ends.endSystolicFrame, 4u);
  EXPECT_DOUBLE_EQ(ends.ejectionFraction, 80.0 / 120.0);
  const auto none = itk::DynamicSurfaceResult::FindCycleEnds({});
  EXPECT_EQ(none.endDiastolicFrame, 0u);
  EXPECT_EQ(none.ejectionFraction, 0.0);
}

// Meshes of another pipeline: the composite's, moved 5 mm by a filter that has not run yet. Write() runs it, and
// writes the moved meshes with their own volumes and end frames, without the composite's settings.
TEST(DynamicSurfaceReportWriter, TheResultWriterTakesMeshesFromAnyPipeline)
{
  using TransformType = itk::TranslationTransform<double, 3>;
  using MoveType = itk::TransformMeshFilter<itk::DynamicSurfaceMesh, itk::DynamicSurfaceMesh, TransformType>;
  const auto *                    r = PhantomReconstruction();
  auto *                          self = const_cast<FilterType *>(r);
  auto                            shift = TransformType::New();
  TransformType::OutputVectorType by;
  by[0] = 5.0;
  by[1] = 0.0;
  by[2] = 0.0;
  shift->Translate(by);
  std::vector<MoveType::Pointer>                     moves;
  std::vector<itk::DynamicSurfaceMesh::ConstPointer> meshes;
  for (unsigned int f = 0; f < r->GetNumberOfFrames(); ++f)
  {
    auto move = MoveType::New();
    move->SetInput(self->GetOutput(f));
    move->SetTransform(shift);
    moves.push_back(move);
    meshes.emplace_back(move->GetOutput());
  }
  const auto folder = ProcessScratchFolder() / "other-pipeline";
  auto       writer = itk::DynamicSurfaceResultWriter::New();
  writer->SetImage(r->GetInput());
  writer->SetFrameMeshes(meshes);
  writer->SetOutputDirectory(folder.string());
  ASSERT_NO_THROW(writer->Write());
  EXPECT_EQ(moves[0]->GetOutput()->GetNumberOfPoints(), self->GetOutput(0)->GetNumberOfPoints());

  const auto summary = nlohmann::json::parse(ReportCheck::ReadText(folder / "summary.json"));
  EXPECT_EQ(summary["end_diastolic_frame"].get<unsigned int>(), r->GetEndDiastolicFrame());
  EXPECT_EQ(summary["end_systolic_frame"].get<unsigned int>(), r->GetEndSystolicFrame());
  EXPECT_NEAR(summary["ejection_fraction"].get<double>(), r->GetEjectionFraction(), 1e-9);
  EXPECT_FALSE(summary.contains("settings"));
  for (unsigned int f = 0; f < r->GetNumberOfFrames(); ++f)
  {
    EXPECT_NEAR(summary["frames"][f]["volume_ml"].get<double>(), r->GetVolumes()[f] / 1000.0, 1e-6);
    EXPECT_FALSE(summary["frames"][f].contains("unprojected_vertices"));
  }
  // The moved meshes were written, not the composite's.
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName((folder / "frame_000.vtp").string().c_str());
  reader->Update();
  double written[6], original[6];
  reader->GetOutput()->GetBounds(written);
  itk::TriangleMeshToPolyData(self->GetOutput(0))->GetBounds(original);
  EXPECT_NEAR(written[0] - original[0], 5.0, 1e-6);
  EXPECT_NEAR(written[1] - original[1], 5.0, 1e-6);
  EXPECT_NEAR(written[2], original[2], 1e-6);
  const auto html = ReportCheck::ReadText(folder / "report.html");
  EXPECT_NE(html.find("the meshes' bounds and 10 mm around it"), std::string::npos);

  // One mesh too few: refused, saying what is wrong, and nothing written.
  auto fewer = meshes;
  fewer.pop_back();
  writer->SetFrameMeshes(fewer);
  writer->SetOutputDirectory((ProcessScratchFolder() / "fewer").string());
  try
  {
    writer->Write();
    ADD_FAILURE() << "a mesh too few was written";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("meshes for an image of"), std::string::npos) << e.GetDescription();
  }
  EXPECT_FALSE(std::filesystem::exists(ProcessScratchFolder() / "fewer"));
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

namespace {
// The phantom's exact blood pool at a frame as a label image (label 5 where the endocardial implicit function is
// negative at the pixel's centre), in the image's grid.
itk::DynamicSurfaceReportWriter::LabelImageType::Pointer
TruthLabels(unsigned int frame)
{
  using LabelImageType = itk::DynamicSurfaceReportWriter::LabelImageType;
  const auto * image = PhantomReconstruction()->GetInput();
  auto         labels = LabelImageType::New();
  const auto & size = image->GetLargestPossibleRegion().GetSize();
  labels->SetRegions(LabelImageType::SizeType{ { size[0], size[1], size[2] } });
  labels->Allocate();
  labels->FillBuffer(0);
  LabelImageType::SpacingType spacing;
  for (unsigned int d = 0; d < 3; ++d)
  {
    spacing[d] = image->GetSpacing()[d];
  }
  labels->SetSpacing(spacing);
  for (itk::IndexValueType k = 0; k < static_cast<itk::IndexValueType>(size[2]); ++k)
  {
    for (itk::IndexValueType j = 0; j < static_cast<itk::IndexValueType>(size[1]); ++j)
    {
      for (itk::IndexValueType i = 0; i < static_cast<itk::IndexValueType>(size[0]); ++i)
      {
        FilterType::ImageType::PointType p;
        image->TransformIndexToPhysicalPoint({ { i, j, k, static_cast<itk::IndexValueType>(frame) } }, p);
        itk::CardiacPhantomImageSource::PointType x;
        for (unsigned int d = 0; d < 3; ++d)
        {
          x[d] = p[d];
        }
        if (SmallPhantom()->GetEndocardialImplicitValue(x, frame) < 0.0)
        {
          labels->SetPixel({ { i, j, k } }, 5);
        }
      }
    }
  }
  return labels;
}
} // namespace

TEST(DynamicSurfaceReportWriter, DrawsAReferenceWithEachSlicesAgreement)
{
  const auto *       r = PhantomReconstruction();
  const unsigned int ed = r->GetEndDiastolicFrame(), es = r->GetEndSystolicFrame();
  auto               writer = itk::DynamicSurfaceReportWriter::New();
  writer->SetReconstruction(r);
  const auto edLabels = TruthLabels(ed), esLabels = TruthLabels(es);
  writer->AddReferenceLabels(ed, edLabels, itk::DynamicSurfaceReportWriter::OnlyLabel(edLabels));
  writer->AddReferenceLabels(es, esLabels, 5);
  const auto file = ProcessScratchFolder() / "reference.html";
  writer->SetFileName(file.string());
  writer->Write();
  const std::string html = ReportCheck::ReadText(file);
  ASSERT_NE(html.find("<h2>Against the reference</h2>"), std::string::npos);
  // The truth's outline in green on the slices it covers, each with its Dice; the mesh is the phantom's surface
  // within a few tenths of a mm, so every slice that is not a cap agrees closely (within 1.1 mm: since session 36 the
  // pool's edge lies a fifth of the way from wall to blood, outside the phantom's 50% edge; 1.02 mm measured).
  EXPECT_NE(html.find("stroke=\"#28c83c\""), std::string::npos);
  const std::regex row("<tr><td class=\"n\">([0-9]+)</td><td class=\"n\">([0-9.]+)</td><td class=\"n\">([0-9.]+)</td>"
                       "<td class=\"n\">([0-9]+)</td><td class=\"n\">([0-9.]+)</td><td class=\"n\">([0-9.]+) mm</td>");
  unsigned int     rows = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), row); it != std::sregex_iterator(); ++it, ++rows)
  {
    std::cout << (*it)[0] << std::endl;
    EXPECT_GT(std::stod((*it)[5]), 0.85) << (*it)[0];
    EXPECT_LT(std::stod((*it)[6]), 1.1) << (*it)[0];
    EXPECT_NEAR(std::stod((*it)[2]), std::stod((*it)[3]), 0.15 * std::stod((*it)[2])) << (*it)[0];
  }
  EXPECT_EQ(rows, 2u);
  EXPECT_NE(html.find("The reference's EF"), std::string::npos);
}

TEST(DynamicSurfaceReportWriter, RefusesAReferenceThatDoesNotFit)
{
  using Writer = itk::DynamicSurfaceReportWriter;
  const auto * image = PhantomReconstruction()->GetInput();
  const auto   labels = TruthLabels(0);
  auto         expectMessage = [](auto && call, const std::string & words) {
    try
    {
      call();
      ADD_FAILURE() << "no exception; expected one saying " << words;
    }
    catch (const itk::ExceptionObject & e)
    {
      EXPECT_NE(std::string(e.GetDescription()).find(words), std::string::npos) << e.GetDescription();
    }
  };
  expectMessage([&] { Writer::CheckReferenceLabels(image, 10, labels, 5); },
                "frame 10 is not one of the image's frames (0 to 9)");
  expectMessage([&] { Writer::CheckReferenceLabels(image, 0, labels, 3); },
                "no pixel of the reference has the label 3");
  auto small = Writer::LabelImageType::New();
  small->SetRegions(Writer::LabelImageType::SizeType{ { 64, 64, 19 } });
  small->Allocate();
  small->FillBuffer(1);
  expectMessage([&] { Writer::CheckReferenceLabels(image, 0, small, 1); },
                "grid (64 x 64 x 19) is not the image's (64 x 64 x 20)");
  // Two labels: the cavity's must be named.
  labels->SetPixel({ { 0, 0, 0 } }, 7);
  expectMessage([&] { Writer::OnlyLabel(labels); }, "the labels 5, 7; say which is the cavity");
  // Write() checks them too.
  auto writer = Writer::New();
  writer->SetReconstruction(PhantomReconstruction());
  writer->SetFileName((ProcessScratchFolder() / "refused.html").string());
  writer->AddReferenceLabels(0, small, 1);
  EXPECT_THROW(writer->Write(), itk::ExceptionObject);
  EXPECT_FALSE(std::filesystem::exists(ProcessScratchFolder() / "refused.html"));
}

TEST(DynamicSurfaceReportWriter, WithoutADisplayOrXvfbTheReportSaysWhyThereIsNo3DView)
{
  // No display, and no Xvfb on the PATH: the report is still written, saying why it lacks the 3-D view.
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  const char *      display = std::getenv("DISPLAY");
  const std::string displayName = display ? display : "";
  setenv("PATH", "/nonexistent", 1);
  unsetenv("DISPLAY");
  auto writer = itk::DynamicSurfaceReportWriter::New();
  writer->SetReconstruction(PhantomReconstruction());
  const auto file = ProcessScratchFolder() / "no-display.html";
  writer->SetFileName(file.string());
  writer->Write();
  setenv("PATH", path.c_str(), 1);
  if (display)
  {
    setenv("DISPLAY", displayName.c_str(), 1);
  }
  const std::string html = ReportCheck::ReadText(file);
  EXPECT_NE(html.find("No 3-D view: no X display, and Xvfb is not installed (Debian's xvfb)"), std::string::npos)
    << html.substr(html.find("<h2>3-D"), 300);
  EXPECT_EQ(html.find("<img class=\"view3d\""), std::string::npos);
}
