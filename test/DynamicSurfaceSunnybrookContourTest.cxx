/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The command-line program on each real cine study (../shared/data/sunnybrook/SC-HF-I-1 and -2, skipped
// where absent) against the expert endocardial contours: the end-diastolic and end-systolic meshes are cut by
// each contoured slice's plane, and the cut is compared with the contour in that plane: the mean
// distance of the contour's points to the cut (mm) and the Dice of the enclosed areas.
#include "itkDicomCineSeriesReader.h"
#include "itkImage.h"
#include "itkImageFileReader.h"

#include "DynamicSurfaceProgramRun.h"
#include "DynamicSurfaceSliceContours.h"
#include "DynamicSurfaceSunnybrookStudy.h"

#include <gtest/gtest.h>
#include <vtkIdList.h>
#include <vtkCutter.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <regex>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace {
using SliceContours::CutMesh;
using SliceContours::DistanceToSegments;
using SliceContours::Point2;
using SliceContours::Polygon;
using SliceContours::PolygonSegments;
using SliceContours::Segment;

// The run: tau from the box's 2-means and the settings below (the reasons are in docs/ACCURACY.md). The
// box stands in for the one a user draws around the left ventricle on the images: the expert contours'
// extent in voxels, 10 mm more on each side, given as --bbox-index (a box along the image's axes).
// --whole-box: these bounds were measured with the paper's pipeline; the seeded blood pool (the default) is
// not yet measured on these studies (docs/ACCURACY.md).
const std::string settings = "--threshold auto --enrichment off --edge-length 3 --whole-box";
constexpr double  boxMargin = 10.0;
// A study and the bounds its test asserts: what was measured, with room to spare, so that a change that
// moves the surface away from the experts fails. The ambition is 2.5 mm and 0.85 (docs/ACCURACY.md);
// SC-HF-I-2 is far from it (13.70 mm, 0.40: the surface leaves the ventricle at the four basal slices).
struct Study
{
  std::string name;
  double      maximumMeanDistance;
  double      minimumMeanDice;
};
std::ostream &
operator<<(std::ostream & os, const Study & study)
{
  return os << study.name;
}

} // namespace

class SunnybrookContours : public ::testing::TestWithParam<Study>
{
};

TEST_P(SunnybrookContours, EndDiastolicAndEndSystolicMeshesAgreeWithTheExpertContours)
{
  const fs::path study = fs::path(DYNAMIC_SURFACE_DATA_DIR) / "sunnybrook" / GetParam().name;
  if (!fs::is_directory(study / "dicom"))
  {
    GTEST_SKIP() << "the Sunnybrook data is not at " << study << "; skipped";
  }
  const auto contours = SunnybrookStudy::Contours(GetParam().name);
  ASSERT_FALSE(contours.empty());
  auto geometry = itk::DicomCineSeriesReader::New();
  geometry->SetDirectory((study / "dicom").string());
  geometry->UpdateOutputInformation();
  const std::string box = SunnybrookStudy::BoxArgument(geometry->GetOutput(), contours, boxMargin);
  std::cout << "box: " << box << std::endl;

  // DYNAMIC_SURFACE_SUNNYBROOK_RUN=DIR compares runs made by hand (DIR/<study>) instead of running the program.
  const char *   given = std::getenv("DYNAMIC_SURFACE_SUNNYBROOK_RUN");
  const fs::path output = given ? fs::path(given) / GetParam().name
                                : fs::temp_directory_path() /
                                    ("dynamic-surface-sunnybrook-" + GetParam().name + "-" + std::to_string(getpid()));
  if (!given)
  {
    fs::remove_all(output);
    const std::string arguments =
      (study / "dicom").string() + " -o " + output.string() + " " + box + " " + settings + " --quiet";
    const ProgramRun run = ExecuteProgram(arguments);
    ASSERT_EQ(run.status, 0) << run.output;
    std::cout << run.output;
  }
  unsigned int frames = 0;
  while (fs::exists(output / ("frame_" + std::string(frames < 10 ? "00" : "0") + std::to_string(frames) + ".vtp")))
  {
    ++frames;
  }
  EXPECT_EQ(frames, 20u);

  double       distanceSum = 0.0, diceSum = 0.0;
  unsigned int compared = 0, missed = 0;
  std::cout << "instance  phase  contour points  mean distance (mm)  Dice\n";
  for (const auto & c : contours)
  {
    const int          instance = c.instance, phase = c.phase;
    const auto &       plane = c.plane;
    const Polygon &    contour = c.points;
    std::ostringstream meshName;
    meshName << "frame_" << std::setw(3) << std::setfill('0') << phase << ".vtp";
    const auto cut = CutMesh(output / meshName.str(), plane);
    if (cut.empty())
    {
      std::cout << std::setw(8) << instance << std::setw(7) << phase << "  the mesh does not reach this slice\n";
      ++missed;
      continue;
    }
    double sum = 0.0;
    for (const auto & p : contour)
    {
      sum += DistanceToSegments(p, cut);
    }
    const double distance = sum / static_cast<double>(contour.size());
    const double dice = SliceContours::AreaOverlap(PolygonSegments(contour), cut).Dice();
    std::cout << std::fixed << std::setprecision(2) << std::setw(8) << instance << std::setw(7) << phase
              << std::setw(16) << contour.size() << std::setw(20) << distance << std::setw(7) << dice << "\n";
    distanceSum += distance;
    diceSum += dice;
    ++compared;
  }
  ASSERT_GT(compared, 0u);
  std::cout << "mean over " << compared << " contoured slices (" << missed << " not reached): distance "
            << distanceSum / compared << " mm, Dice " << diceSum / compared << std::endl;
  EXPECT_EQ(missed, 0u);
  EXPECT_LT(distanceSum / compared, GetParam().maximumMeanDistance);
  EXPECT_GT(diceSum / compared, GetParam().minimumMeanDice);
  if (!given)
  {
    fs::remove_all(output);
  }
}

INSTANTIATE_TEST_SUITE_P(Studies,
                         SunnybrookContours,
                         ::testing::Values(Study{ "SC-HF-I-1", 3.9, 0.55 }, Study{ "SC-HF-I-2", 15.0, 0.35 }));
