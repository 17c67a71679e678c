/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The command-line program on each real cine study (../shared/data/sunnybrook/SC-HF-I-1 and -2, skipped
// where absent) against the expert endocardial contours: the end-diastolic and end-systolic meshes are cut by
// each contoured slice's plane, and the cut is compared with the contour in that plane: the mean
// distance of the contour's points to the cut (mm) and the Dice of the enclosed areas. The ejection fraction is
// compared with the experts' (their contours' areas summed over the slices at ED and ES, as the discs method
// does), and the end-diastolic and end-systolic frames with theirs (cyclically: the frame before 0 is the last).
// DYNAMIC_SURFACE_PICTURES=DIR writes DIR/<study>/mesh_instance_NNNN.png: the contour (green), the cut (red).
#include "itkImage.h"
#include "itkImageFileReader.h"

#include "DynamicSurfaceExpertOutlines.h"
#include "DynamicSurfaceReportCheck.h"
#include "DynamicSurfaceProgramRun.h"
#include "DynamicSurfaceScratchFolder.h"
#include "DynamicSurfaceSliceContours.h"
#include "DynamicSurfaceSunnybrookStudy.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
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
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace {

// The run: the program's defaults, as for every study (since session 22; before, `--enrichment off --edge-length 3`,
// because the defaults took minutes): the seeded blood pool of the left ventricle, tau from the box's 2-means, no
// seed (the box's centre). The box
// stands in for the one a user draws around the left ventricle on the images: the expert contours' extent in
// voxels, 10 mm more on each side, given as --bbox-index (a box along the image's axes).
const std::string settings = "--threshold auto";
constexpr double  boxMargin = 10.0;
// A study and the bounds its test asserts: the aim (2.0 mm, Dice 0.90, 5 points of EF, the experts'
// frames) where it is reached, else what was measured (2026-12-16) with a little room, so that a change that
// moves the surface away from the experts fails:
//   SC-HF-I-1 2.44 mm, Dice 0.87, EF 17.6% against 26.2%, ED 0 (experts 18), ES 7 (7)
//   SC-HF-I-2 5.78 mm, Dice 0.71, EF 36.8% against 25.5%, ED 0 (experts 19), ES 6 (6)
// Without a box (found): SC-HF-I-1 2.34 mm, 0.87; SC-HF-I-2 4.94 mm, 0.73. Why they fall short (the base's outflow
// tract, the coil's falling signal) is in docs/ACCURACY.md.
// Session 9 (four sub-steps per frame, unprojected spikes relaxed; docs/ACCURACY.md, "The mesh against its pool"):
//   SC-HF-I-1 2.50 mm, 0.87, EF 20.0%, ED 0, ES 7; found 2.46 mm, 0.88, 18.4%
//   SC-HF-I-2 6.23 mm, 0.72, EF 39.6%, ED 18, ES 6; found 5.74 mm, 0.74, 29.2%
// and the program now says that neither is a measurement: in some frames over 1% of the mesh lies more than 5 mm
// outside the blood pool, at the base (the outflow tract and atrium), exit status 3. The test asserts that too.
// Session 11 (the mesh held to its pool; the check measured before the pull): SC-HF-I-1 2.50 mm, 0.88, EF 20.7%;
// found 2.46 mm, 0.88, 18.6%; SC-HF-I-2 6.35 mm, 0.72, 40.2%; found 5.73 mm, 0.74, 29.0%; both still exit 3.
// Session 13 (the ellipse in flattened slices; the remesher's collapse moves the vertex it keeps): SC-HF-I-1
// 2.51 mm, 0.88, EF 22.5%, ED 0, ES 7; found 2.46 mm, 0.88, 20.0%; SC-HF-I-2 6.39 mm, 0.72, 38.4%, ED 18, ES 5 (one
// before the experts' 6); found 5.92 mm, 0.74, 30.3%; both still exit 3.
// Session 22 (all the defaults; the tracked mesh kept at the first mesh's edge; a slice whose blood lies below the
// pool's split is flagged): SC-HF-I-1 2.45 mm, 0.88, EF 24.7%, ED 0, ES 7, exit 3 (the mesh outside its pool);
// found 2.41 mm, 0.89, 21.7%; SC-HF-I-2 6.56 mm, 0.72, EF 41.4%, ED 18, ES 5, exit 3 (its basal slices' blood below
// the split); found 5.50 mm, 0.73, 30.0%.
// Session 24 (a slice whose blood lies below the split, or less than a fifth of the way above it, is split at its
// own level): SC-HF-I-1 unchanged (no slice darkened); SC-HF-I-2 4.04 mm, 0.80, EF 34.9%, ED 18, ES 6, exit 3
// (slices 8-10 split alone, 9 and 10 flagged); found 4.13 mm, 0.78, 25.9%, ED 14, ES 6 (docs/ACCURACY.md, "Darkened
// slices split at their own level").
// Session 25 (a slice whose pool's blood is brighter than its frame's is split higher, at its blood's level; a slice
// split lower takes its majority over five frames): SC-HF-I-1 2.18 mm, 0.90, EF 21.9%, ED 0, ES 7, exit 3; found
// 2.18 mm, 0.90; SC-HF-I-2 3.32 mm, 0.83, EF 25.2%, ED 17, ES 6, exit 3; found 3.59 mm, 0.82, 22.8%, ED 15
// (docs/ACCURACY.md, "Brightened slices split higher"). Without a box SC-HF-I-2's distance is 0.27 mm behind the
// box's: the found box's levels leave its slice 8 at the frame's split (issue #15's aim is 0.2 mm).
// Session 26 (the levels follow each slice's shading across its plane, FollowInPlaneShading): SC-HF-I-2 3.06 mm,
// 0.84, EF 26.2%, ED 17, ES 6, exit 3; found 3.31 mm, 0.83, 22.5%, ED 17 (0.25 mm behind); SC-HF-I-1 2.24 mm, 0.89,
// EF 20.8% (5.3 points low: its ESV 1.3 ml up, its EDV 0.5 ml down), ED 1 (three after the experts' 18, on a plateau:
// frames 0-3 hold 208.9, 209.0, 206.9, 206.6 ml, frame 18 200.9), ES 7; found 2.23 mm, 0.89 (docs/ACCURACY.md,
// "Levels that follow the shading across a slice").
// Session 31 (a slice's pool that grows for two or three frames and falls back is cut: SC-HF-I-2's slice 5 had taken
// in the right ventricle in frames 15-17): SC-HF-I-2 EF 24.7%, ED 18 (from 26.1%, 17), distance and Dice unchanged;
// found 21.1%, ED 18; SC-HF-I-1 EF 21.2% (docs/ACCURACY.md, "A slice's pool that grows for a few frames").
// Session 32 (each slice's pool grows in-plane into the blood its shading darkens below the split, at most 10 mm
// beyond its inner neighbour's): SC-HF-I-2 2.98 mm, 0.84, EF 28.5% (3.0 points high), ED 18, ES 6; found 2.96 mm,
// 0.84: issue #15's 0.2 mm reached; SC-HF-I-1 2.20 mm, 0.90, EF 24.0%, ED 0, ES 7; found 2.24 mm (docs/ACCURACY.md,
// "A receive coil's falloff on the phantom").
// Session 33 (a slice's blood judged from its voxels within 10 mm of the pool, not from the box's slice; a darkened end
// slice that widens by half dropped): SC-HF-I-2 2.86 mm, 0.85, EF 28.3%, ED 18, ES 6; found 2.88 mm, 0.85; with the
// box moved 5 voxels along -i 2.90 mm, 0.85 (before 4.76 mm, 0.78, exit 0); SC-HF-I-1 unchanged (docs/ACCURACY.md,
// "A slice's blood judged from the voxels around the pool").
// Session 34 (a box given in voxel indices holds its end voxels whole, no longer about half of them by rounding; an
// end slice larger in systole than in diastole dropped; the finder's box grown to the cavity at its reference frame,
// and a slice more beyond the apex): SC-HF-I-1 2.26 mm, 0.89, EF 25.8% (0.4 points low), ED 0, ES 7, exit 3 (the
// mesh over the dropped slice in three frames); found 2.23 mm, 0.89, 25.2%; SC-HF-I-2 2.91 mm, 0.84, EF 30.1% (4.6
// points high), ED 18, ES 6; found 2.83 mm, 0.85, 27.7% (its box holds every contour point now); box moved 2.89 mm,
// 0.85 (docs/ACCURACY.md, "Whole end voxels in a box of indices").
// Session 35 (each slice's pool kept within 10 mm of its inner neighbour's: the outflow tract joined to SC-HF-I-1's
// slice 9 in systole cut back): SC-HF-I-1 2.30 mm (0.04 more: the cut leaves the part of the tract next to slice 8),
// 0.89, EF 26.4% (0.2 points high; its bound from 0.02 to 0.01, its distance bound from 2.3 to 2.35), ED 0, ES 7;
// found 2.21 mm, 26.5%; SC-HF-I-2 2.91 mm, 0.85 (from 0.84), EF 30.1%, ED 18, ES 6; found 2.84 mm, 0.85
// (docs/ACCURACY.md, "A slice's pool kept within 10 mm of its inner neighbour's").
// Session 36 (the cavity's edge level per sector of angle around each slice's pool, WallFraction 0.2): SC-HF-I-1
// 2.02 mm, 0.90, EF 25.4%, ED 19, ES 7; found 1.97 mm, 0.91, 28.5%; SC-HF-I-2 2.51 mm, 0.86, EF 28.3%, ED 18, ES 6;
// found 2.53 mm, 0.87 (docs/ACCURACY.md, "The cavity's edge level per sector"). Their distance and Dice bounds from
// 2.35 mm and 0.88 to 2.1 and 0.89, and from 3.0 mm and 0.83 to 2.7 and 0.84.
// Session 38 (an end slice lost for up to three frames filled from the frames either side): SC-HF-I-2's top slice 11,
// lost in frames 6-8 and 14, is filled; 2.56 mm (from 2.51: its mesh at ES holds slice 11, above the experts' base),
// 0.86, EF 28.4%, ED 18, ES 6, three warnings from six (frames 9, 14, 15 no longer flagged); found 2.53 mm, 0.86,
// 28.5%; moved box 2.49 mm, 0.87, 26.3%. SC-HF-I-1 loses no slice so, and is unchanged (docs/ACCURACY.md, "An end
// slice lost for a few frames").
// Session 40: SC-HF-I-1's ED frame tolerance from 3 to 1, what is measured since session 36 (19; the per-frame
// peer's is 19 too). The growth cut's runs up to a quarter of the cycle (TransientGrowthCycleShare): SC-HF-I-2's slice
// 5, which took in the right ventricle in frames 14-18, five frames, is cut there; 2.52 mm (from 2.56), 0.865, EF 24.8%
// (0.6 points low, from 3.0 high), ED 18 (frame 19 now 3.9 ml below it, from 13.3), ES 6, two warnings (frame 19's
// surface no longer leaves its pool); found 2.53 mm, 0.86, 25.8%; moved box 2.49 mm, 0.87, 26.3%. Its distance and
// Dice bounds from 2.7 mm and 0.84 to 2.6 and 0.85. SC-HF-I-1 and the ACDC studies unchanged to the digit.
// Session 44 (slices shifted between breath-holds moved back over their neighbours): SC-HF-I-1's slice 6 lay 3-4 px
// off slices 5 and 7 (the experts' contours too, at ED and ES); moved back, 2.00 mm (from 2.03), 0.90, EF 26.1%
// (0.0 points low), ED 19, ES 7, exit 3; its distance bound from 2.1 to 2.0, issue #14's aim. SC-HF-I-2 and the ACDC
// studies have no slice moved: unchanged to the digit.
// Session 45 (a slice moved only where its pool lies off the line through its two neighbours', which an oblique,
// bending ventricle does not): SC-HF-I-1's slice 6 alone is moved, by (-3, -2) px; 2.01 mm, 0.90, EF 25.3% (0.8
// points low), ED 19, ES 7, exit 3. Its distance bound back to 2.1: the moves tried gave 2.00-2.03 mm. SC-HF-I-2 and
// the ACDC studies have no slice moved: unchanged to the digit.
struct Study
{
  std::string name;
  int         edPhase, esPhase; // the experts'
  double      maximumMeanDistance;
  double      minimumMeanDice;
  double      maximumEfError;
  long        edFrameTolerance, esFrameTolerance;
  // How far the run without a box may fall behind the run with it (mm): issue #15's aim, 0.2 mm, where reached.
  double foundDistanceTolerance;
  // What the program's own checks must say (one warning holding these words, exit 3): the result is not a
  // measurement. Empty: no warning, exit 0.
  std::string warning;
  // Whether the run without a box may be flagged by another of the checks instead.
  bool foundRunOtherWarning{ false };
  // Where set: the run with the box moved 5 voxels along -i (a user's box, as near the ventricle as the experts')
  // may fall this far behind (mm), and 0.02 Dice.
  double movedBoxDistanceTolerance{ 0.0 };
  // Where set: the basal slice that the outflow tract joins in systole, through a neck wider than the opening cuts;
  // the pool must list it as cut back to within MaximumSliceWidening of its inner neighbour's (summary.json
  // pool_widening_cut) in at least a third of the frames.
  long tractSlice{ -1 };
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
  const fs::path study = SunnybrookStudy::Folder(GetParam().name);
  if (!fs::is_directory(study / "dicom"))
  {
    GTEST_SKIP() << "the Sunnybrook data is not at " << study << "; skipped";
  }
  // The study's image and the experts' outlines, scored as the peer benchmark scores them; the contours themselves
  // for the box a user draws from them (and the moved box below).
  const auto                  contours = SunnybrookStudy::Contours(GetParam().name);
  const ExpertOutlines::Study outlines = ExpertOutlines::Sunnybrook(GetParam().name, contours);
  const std::string           box = SunnybrookStudy::BoxArgument(outlines.image.GetPointer(), contours, boxMargin);
  std::cout << "box: " << box << std::endl;

  // DYNAMIC_SURFACE_SUNNYBROOK_RUN=DIR compares runs made by hand (DIR/<study> with the box, DIR/<study>-found-box
  // without one) instead of running the program.
  const char *  given = std::getenv("DYNAMIC_SURFACE_SUNNYBROOK_RUN");
  const char *  pictures = std::getenv("DYNAMIC_SURFACE_PICTURES");
  const Study & bounds = GetParam();
  // The data's README: ED the contoured phase with the larger areas.
  EXPECT_EQ(outlines.ed, bounds.edPhase);
  EXPECT_EQ(outlines.es, bounds.esPhase);
  struct Agreement
  {
    double distance{ 0.0 }, dice{ 0.0 }, ef{ 0.0 }, expertEf{ 0.0 };
    long   edFrame{ 0 }, esFrame{ 0 };
    // Per slice, the frames in which the pool was cut at the widening (summary.json pool_widening_cut).
    std::map<long, unsigned int> widened;
  };
  auto measure = [&](const std::string & boxArgument, const std::string & run) {
    Agreement      a;
    const fs::path output =
      given ? fs::path(given) / (bounds.name + run) : ProcessScratchFolder() / ("sunnybrook-" + bounds.name + run);
    if (!given)
    {
      fs::remove_all(output);
      const std::string arguments = (study / "dicom").string() + " -o " + output.string() + " " + boxArgument + " " +
                                    settings + " --reference " + (study / "contours" / "i-contours").string() +
                                    " --quiet";
      const ProgramRun program = ExecuteProgram(arguments);
      EXPECT_EQ(program.status, bounds.warning.empty() ? 0 : 3) << program.output;
      std::cout << program.output;
    }
    unsigned int frames = 0;
    while (fs::exists(output / ("frame_" + std::string(frames < 10 ? "00" : "0") + std::to_string(frames) + ".vtp")))
    {
      ++frames;
    }
    EXPECT_EQ(frames, 20u);
    if (!given || fs::exists(output / "report.html"))
    {
      ReportCheck::ExpectReportOfRun(output, outlines.image->GetLargestPossibleRegion().GetSize(2));
    }
    const auto scores = ExpertOutlines::ScoreEach(outlines, ExpertOutlines::CutOfRun(output));
    const auto agreement = ExpertOutlines::Summarize(scores);
    std::cout << "instance  phase  contour points  mean distance (mm)  Dice\n";
    std::map<long, ReportCheck::ReferenceRow> perPhase; // as the report's reference table has it
    for (const auto & score : scores)
    {
      const auto & o = *score.outline;
      if (pictures)
      {
        SliceContours::WriteSlicePicture(fs::path(pictures) / (bounds.name + run) /
                                           ("mesh_instance_" + std::to_string(o.instance) + ".png"),
                                         outlines.image.GetPointer(),
                                         o.slice,
                                         o.frame,
                                         o.segments,
                                         score.cut);
      }
      if (score.cut.empty())
      {
        std::cout << std::setw(8) << o.instance << std::setw(7) << o.frame << "  the mesh does not reach this slice\n";
        continue;
      }
      auto & row = perPhase[o.frame];
      row.dice = (row.dice * row.slices + score.overlap.Dice()) / (row.slices + 1);
      // The report's distance is the outline's mean distance, not its vertices' (the score's).
      row.distance =
        (row.distance * row.cutSlices + SliceContours::MeanDistance(o.segments, score.cut)) / (row.cutSlices + 1);
      ++row.slices;
      ++row.cutSlices;
      std::cout << std::fixed << std::setprecision(2) << std::setw(8) << o.instance << std::setw(7) << o.frame
                << std::setw(16) << o.vertices.size() << std::setw(20) << score.distance << std::setw(7)
                << score.overlap.Dice() << "\n";
    }
    const unsigned int compared = agreement.outlines, missed = agreement.missed;
    EXPECT_GT(compared, 0u);
    EXPECT_EQ(missed, 0u);
    if (!given || fs::exists(output / "report.html"))
    {
      // The report cuts the mesh by the 4-D image's slice planes, this test by each contour's own DICOM plane:
      // within a few hundredths.
      ReportCheck::ExpectReferenceRows(output, perPhase, 0.02, 0.05);
    }
    a.distance = agreement.distance;
    a.dice = agreement.dice;
    nlohmann::json summary;
    std::ifstream(output / "summary.json") >> summary;
    if (!bounds.warning.empty())
    {
      const auto & warnings = summary["warnings"];
      EXPECT_FALSE(warnings.empty());
      EXPECT_TRUE((!run.empty() && bounds.foundRunOtherWarning) ||
                  std::any_of(warnings.begin(),
                              warnings.end(),
                              [&](const nlohmann::json & w) {
                                return w.get<std::string>().find(bounds.warning) != std::string::npos;
                              }))
        << "no warning says '" << bounds.warning << "': " << warnings;
      // A frame whose surface left the pool says the slices it left it over, in the warning and in its frame's row.
      const std::regex leftThePool(
        "^frame ([0-9]+): .*, over (slice -?[0-9]+|slices -?[0-9]+ to -?[0-9]+), .*the surface left the pool");
      for (const auto & w : warnings)
      {
        const std::string text = w.get<std::string>();
        std::smatch       frame;
        if (text.find("the surface left the pool") == std::string::npos)
        {
          continue;
        }
        EXPECT_TRUE(std::regex_search(text, frame, leftThePool)) << text;
        if (!frame.empty())
        {
          const auto & slices = summary["frames"].at(std::stoul(frame[1].str())).at("outside_pool_slices");
          EXPECT_TRUE(slices.is_array() && slices.size() == 2 && slices[0] <= slices[1]) << text << ": " << slices;
        }
      }
      // The pool's check for a coil's falloff speaks on the study whose blood the coil darkens, not on the others.
      const std::string falloff = "below the grey-value split";
      if (bounds.warning != falloff)
      {
        EXPECT_TRUE(std::none_of(
          warnings.begin(),
          warnings.end(),
          [&](const nlohmann::json & w) { return w.get<std::string>().find(falloff) != std::string::npos; }))
          << warnings;
      }
    }
    else
    {
      EXPECT_TRUE(summary["warnings"].empty()) << summary["warnings"];
    }
    a.expertEf = outlines.ExpertEf();
    a.ef = summary["ejection_fraction"];
    for (const auto & cut : summary["pool_widening_cut"])
    {
      a.widened[cut["slice"].get<long>()] = cut["frames"].get<unsigned int>();
    }
    a.edFrame = ExpertOutlines::FramesApart(summary["end_diastolic_frame"], bounds.edPhase, static_cast<long>(frames));
    a.esFrame = ExpertOutlines::FramesApart(summary["end_systolic_frame"], bounds.esPhase, static_cast<long>(frames));
    std::cout << bounds.name << run << ": over " << compared << " contoured slices (" << missed
              << " not reached): distance " << a.distance << " mm, Dice " << a.dice << "; EF " << 100.0 * a.ef
              << "% against the experts' " << 100.0 * a.expertEf << "% (their contours' areas, ED phase "
              << bounds.edPhase << ", ES " << bounds.esPhase << "); ED frame " << summary["end_diastolic_frame"]
              << ", ES frame " << summary["end_systolic_frame"] << "; EDV " << summary["edv_ml"] << " ml, ESV "
              << summary["esv_ml"] << " ml" << std::endl;
    if (!given)
    {
      fs::remove_all(output);
    }
    return a;
  };
  const Agreement withBox = measure(box, "");
  EXPECT_LT(withBox.distance, bounds.maximumMeanDistance);
  EXPECT_GT(withBox.dice, bounds.minimumMeanDice);
  EXPECT_LE(std::abs(withBox.ef - withBox.expertEf), bounds.maximumEfError);
  EXPECT_LE(withBox.edFrame, bounds.edFrameTolerance);
  EXPECT_LE(withBox.esFrame, bounds.esFrameTolerance);
  if (bounds.tractSlice >= 0)
  {
    const auto cut = withBox.widened.find(bounds.tractSlice);
    EXPECT_TRUE(cut != withBox.widened.end()) << "slice " << bounds.tractSlice << " not cut at the widening";
    if (cut != withBox.widened.end())
    {
      EXPECT_GE(3 * cut->second, 20u) << "slice " << bounds.tractSlice << " cut in " << cut->second << " frames";
    }
  }
  // Without a box the program finds the ventricle itself (LeftVentricleFinder): it must do as well as with the box
  // a user draws from the experts' contours.
  const Agreement found = measure("", "-found-box");
  EXPECT_GE(found.dice, withBox.dice - 0.02);
  EXPECT_LE(found.distance, withBox.distance + bounds.foundDistanceTolerance);
  if (bounds.movedBoxDistanceTolerance > 0.0)
  {
    const Agreement other =
      measure(SunnybrookStudy::BoxArgument(outlines.image.GetPointer(), contours, boxMargin, -5.0), "-moved-box");
    EXPECT_GE(other.dice, withBox.dice - 0.02);
    EXPECT_LE(other.distance, withBox.distance + bounds.movedBoxDistanceTolerance);
  }
}

INSTANTIATE_TEST_SUITE_P(
  Studies,
  SunnybrookContours,
  // SC-HF-I-1's pool holds the atrium in its top slice at end-systole (docs/ACCURACY.md, session 28): the check
  // that says so speaks on every box tried (session 30), where the tracked mesh's leaving the pool did not; the
  // warning is asserted on the run with the box. Without a box its top slice grows into its shaded blood at ED too
  // (session 32: 1.08 times larger at ES, from 1.22): that run is flagged by its mesh leaving the pool instead.
  // SC-HF-I-2 is run a third time with its box moved along -i, the box with which session 29 found it 1.8 mm worse
  // and unflagged.
  // SC-HF-I-1's basal slice 9 holds the outflow tract in systole (session 35).
  ::testing::Values(Study{ "SC-HF-I-1", 18, 7, 2.1, 0.89, 0.01, 1, 0, 0.2, "the surface left the pool", false, 0.0, 9 },
                    Study{ "SC-HF-I-2", 19, 6, 2.6, 0.85, 0.05, 1, 0, 0.2, "below the grey-value split", false, 0.2 }));
