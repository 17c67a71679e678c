/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The program against the per-frame peer (issue #14) on every real study in ../shared/data, in the same run, each
// scored against the experts the same way: the program with its defaults as the real-data tests run it
// (`--threshold auto`, the box from the experts' outlines + 10 mm in-plane and one slice, no seed), the peer
// (test/DynamicSurfacePerFramePeer.h) in the same box, seeded at its centre. Both surfaces are cut by the experts'
// slice planes at ED and ES: mean slice Dice, mean distance of the experts' outline to the cut, EF against the
// experts', ED and ES frames (each method's own largest and smallest volume). Prints Markdown.
// Usage: RealStudyPeerComparison [STUDY...] (default: every study present). DYNAMIC_SURFACE_PICTURES=DIR writes
// DIR/<study>/<method>_<ed|es>_slice_K.png: the image, the experts' outline (green) and the method's cut (red).
// DYNAMIC_SURFACE_PROGRAM_OPTIONS="..." adds options to the program's command line (a setting measured on every
// study, e.g. "--time-scale 4"); the table's header then says them.
#include "DynamicSurfaceExpertOutlines.h"
#include "DynamicSurfacePerFramePeer.h"
#include "DynamicSurfaceProgramRun.h"
#include "DynamicSurfaceScratchFolder.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace {
namespace fs = std::filesystem;

// One method's result on one study.
struct MethodResult
{
  bool                      failed{ false };
  ExpertOutlines::Agreement agreement;
  double                    ef{ 0.0 }, edv{ 0.0 }, esv{ 0.0 }; // ml
  long                      edFrame{ 0 }, esFrame{ 0 };
  std::vector<double>       volumes; // ml, per frame
  double                    seconds{ 0.0 };
  std::string               remark;
};

// Where DYNAMIC_SURFACE_PICTURES is set, the outline and a method's cut over the image, as a picture.
void
WritePicture(const ExpertOutlines::Study &               study,
             const std::string &                         method,
             const ExpertOutlines::Outline &             outline,
             const std::vector<SliceContours::Segment> & cut)
{
  const char * pictures = std::getenv("DYNAMIC_SURFACE_PICTURES");
  if (pictures != nullptr)
  {
    SliceContours::WriteSlicePicture(
      fs::path(pictures) / study.name /
        (method + (outline.frame == study.ed ? "_ed" : "_es") + "_slice_" + std::to_string(outline.slice) + ".png"),
      study.image.GetPointer(),
      outline.slice,
      outline.frame,
      outline.segments,
      cut);
  }
}

double
SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

MethodResult
RunPeer(const ExpertOutlines::Study & study)
{
  MethodResult                      row;
  PerFramePeer::MaskType::IndexType lower, upper;
  for (unsigned int d = 0; d < 3; ++d)
  {
    lower[d] = study.lower[d];
    upper[d] = study.upper[d];
  }
  const auto start = std::chrono::steady_clock::now();
  const auto cycle = PerFramePeer::WholeCycle(study.image.GetPointer(), lower, upper, { study.ed, study.es });
  row.seconds = SecondsSince(start);
  row.agreement = ExpertOutlines::Score(study, [&](const ExpertOutlines::Outline & o) {
    auto cut = SliceContours::CutMesh(cycle.surfaces.at(o.frame).GetPointer(), o.plane);
    WritePicture(study, "peer", o, cut);
    return cut;
  });
  row.ef = cycle.ejectionFraction;
  row.edFrame = cycle.endDiastole;
  row.esFrame = cycle.endSystole;
  row.edv = cycle.volumes[cycle.endDiastole];
  row.esv = cycle.volumes[cycle.endSystole];
  row.volumes = cycle.volumes;
  return row;
}

// The options DYNAMIC_SURFACE_PROGRAM_OPTIONS adds to the program's defaults (empty where it is not set).
std::string
ExtraProgramOptions()
{
  const char * options = std::getenv("DYNAMIC_SURFACE_PROGRAM_OPTIONS");
  return options != nullptr ? options : "";
}

std::string
Fixed(double value, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << value;
  return s.str();
}

MethodResult
RunProgram(const ExpertOutlines::Study & study)
{
  MethodResult   row;
  const fs::path output = ProcessScratchFolder() / study.name;
  fs::remove_all(output);
  const auto       start = std::chrono::steady_clock::now();
  const ProgramRun run = ExecuteProgram(study.input.string() + " -o " + output.string() + " --threshold auto " +
                                        study.BoxArgument() + " --quiet " + ExtraProgramOptions());
  row.seconds = SecondsSince(start);
  if (run.status != 0 && run.status != 3)
  {
    row.failed = true;
    row.remark = "failed (exit " + std::to_string(run.status) + "): " + run.output;
    return row;
  }
  nlohmann::json summary;
  std::ifstream(output / "summary.json") >> summary;
  row.ef = summary["ejection_fraction"];
  row.edFrame = summary["end_diastolic_frame"];
  row.esFrame = summary["end_systolic_frame"];
  row.edv = summary["edv_ml"];
  row.esv = summary["esv_ml"];
  for (const auto & frame : summary["frames"])
  {
    row.volumes.push_back(frame["volume_ml"].get<double>());
  }
  // Exit 3: the program's own checks say the result is not a measurement (its warnings).
  if (run.status == 3)
  {
    row.remark = "exit 3, " + std::to_string(summary["warnings"].size()) + " warning(s)";
  }
  // A noisy study's in-plane smoothing (NoiseAdaptiveSmoothingImageFilter), said beside the result it gave.
  const double smoothing = summary["settings"].value("noise_smoothing_sigma_mm", 0.0);
  if (smoothing > 0.0)
  {
    row.remark += (row.remark.empty() ? "" : "; ") + std::string("noise ") +
                  Fixed(summary["settings"]["noise_ratio"].get<double>(), 3) +
                  " of the contrast, smoothed in-plane by " + Fixed(smoothing, 2) + " mm";
  }
  const auto cutOfRun = ExpertOutlines::CutOfRun(output);
  row.agreement = ExpertOutlines::Score(study, [&](const ExpertOutlines::Outline & o) {
    auto cut = cutOfRun(o);
    WritePicture(study, "program", o, cut);
    return cut;
  });
  fs::remove_all(output);
  return row;
}

} // namespace

int
main(int argc, char * argv[])
{
  std::vector<std::string> names(argv + 1, argv + argc);
  if (names.empty())
  {
    names = ExpertOutlines::PresentStudies();
  }
  std::cout << "## Real data: the program against the per-frame peer\n\n";
  if (names.empty())
  {
    std::cout << "No real study at " << RealDataFolder() << " (acdc/, sunnybrook/): no rows.\n";
    return 0;
  }
  std::cout
    << "Each study in the same run: the program with its defaults (`--threshold auto`, the box from the "
       "experts' outlines + 10 mm, no seed) and the per-frame peer (the box's Otsu level, the bright "
       "component at the box centre, holes filled per slice, marching cubes; test/DynamicSurfacePerFramePeer.h), "
       "both cut by the experts' slice planes at ED and ES. Distance: the experts' outline to the cut, over "
       "the slices the surface reaches. ED and ES: each method's largest and smallest volume (experts' in "
       "brackets). EDV and ESV: each method's, the experts' in brackets, by discs as each data set defines them (ACDC: "
       "their cavity's voxels; Sunnybrook: their contours' areas times the slice spacing, over the slices they "
       "contoured), and the difference in percent of the experts'. Margin: how far each method's own volume at the "
       "experts' frames lies below its EDV and above its ESV (0 / 0 where its frames are theirs). Seconds: this one "
       "run (the program's includes writing its meshes and "
       "report).";
  if (!ExtraProgramOptions().empty())
  {
    std::cout << " The program's options this run: `" << ExtraProgramOptions() << "` beside the defaults.";
  }
  std::cout << "\n\n";
  std::cout
    << "| study | method | Dice ED / ES | mean Dice | distance (mm) | slices not reached | EF (experts) | EF "
       "error (points) | ED (experts) | ES (experts) | EDV / ESV in ml (experts) | EDV / ESV error (%) | margin at the "
       "experts' frames (ml) | seconds | remark |\n";
  std::cout << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  struct Total
  {
    double       dice{ 0.0 }, distance{ 0.0 }, efError{ 0.0 }, volumeError{ 0.0 }; // volume: percent, ED and ES
    unsigned int studies{ 0 }, failed{ 0 }, framesRight{ 0 }, framesWithinOne{ 0 };
  };
  const std::string            methods[2] = { "DynamicSurface", "per-frame peer" };
  std::map<std::string, Total> totals;
  for (const auto & name : names)
  {
    const ExpertOutlines::Study study = ExpertOutlines::Load(name);
    const long                  frames = static_cast<long>(study.image->GetLargestPossibleRegion().GetSize(3));
    const MethodResult          results[2] = { RunProgram(study), RunPeer(study) };
    for (unsigned int m = 0; m < 2; ++m)
    {
      const MethodResult & row = results[m];
      Total &              t = totals[methods[m]];
      if (row.failed)
      {
        std::cout << "| " << name << " | " << methods[m] << " | " << row.remark << " |" << std::endl;
        ++t.failed;
        continue;
      }
      const auto & a = row.agreement;
      const double efError = 100.0 * (row.ef - study.ExpertEf());
      const double edvError = 100.0 * (row.edv / study.expertEdv - 1.0),
                   esvError = 100.0 * (row.esv / study.expertEsv - 1.0);
      const auto signedFixed = [](double v, int digits) { return (v >= 0.0 ? "+" : "") + Fixed(v, digits); };
      const auto volumeAt = [&](long frame) {
        return frame < static_cast<long>(row.volumes.size()) ? row.volumes[frame]
                                                             : std::numeric_limits<double>::quiet_NaN();
      };
      const auto frameDice = [&](long frame) {
        const auto it = a.frameDice.find(frame);
        return it == a.frameDice.end() ? std::string("-") : Fixed(it->second, 3);
      };
      std::cout << "| " << name << " | " << methods[m] << " | " << frameDice(study.ed) << " / " << frameDice(study.es)
                << " | " << Fixed(a.dice, 3) << " | " << Fixed(a.distance, 2) << " | " << a.missed << " of "
                << a.outlines << " | " << Fixed(100.0 * row.ef, 1) << "% (" << Fixed(100.0 * study.ExpertEf(), 1)
                << "%) | " << signedFixed(efError, 1) << " | " << row.edFrame << " (" << study.ed << ") | "
                << row.esFrame << " (" << study.es << ") | " << Fixed(row.edv, 1) << " / " << Fixed(row.esv, 1) << " ("
                << Fixed(study.expertEdv, 1) << " / " << Fixed(study.expertEsv, 1) << ") | " << signedFixed(edvError, 1)
                << " / " << signedFixed(esvError, 1) << " | " << Fixed(row.edv - volumeAt(study.ed), 2) << " / "
                << Fixed(volumeAt(study.es) - row.esv, 2) << " | " << Fixed(row.seconds, 1) << " | " << row.remark
                << " |" << std::endl;
      t.dice += a.dice;
      t.distance += a.distance;
      t.efError += std::abs(efError);
      t.volumeError += 0.5 * (std::abs(edvError) + std::abs(esvError));
      ++t.studies;
      const long edApart = ExpertOutlines::FramesApart(row.edFrame, study.ed, frames),
                 esApart = ExpertOutlines::FramesApart(row.esFrame, study.es, frames);
      t.framesRight += edApart == 0 && esApart == 0;
      t.framesWithinOne += edApart <= 1 && esApart <= 1;
    }
  }
  std::cout << "\nOver the " << names.size() << " studies (a failed run left out of its method's means):\n\n";
  std::cout << "| method | mean Dice | mean distance (mm) | mean abs EF error (points) | mean abs EDV and ESV error "
               "(%) | studies with both frames the experts' | within one frame | failed runs |\n| --- | --- | --- | "
               "--- | --- | --- | --- | --- |\n";
  for (const auto & method : methods)
  {
    const Total & t = totals[method];
    const double  n = std::max(1u, t.studies);
    std::cout << "| " << method << " | " << Fixed(t.dice / n, 3) << " | " << Fixed(t.distance / n, 2) << " | "
              << Fixed(t.efError / n, 1) << " | " << Fixed(t.volumeError / n, 1) << " | " << t.framesRight << " of "
              << t.studies << " | " << t.framesWithinOne << " of " << t.studies << " | " << t.failed << " |\n";
  }
  // A failed run is a failure of the comparison, not a row to pass over.
  return totals[methods[0]].failed + totals[methods[1]].failed > 0 ? 1 : 0;
}
