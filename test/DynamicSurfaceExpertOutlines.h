/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceExpertOutlines_h
#define DynamicSurfaceExpertOutlines_h
// Every real study in ../shared/data (ACDC and Sunnybrook, where present) as one list of the experts' outlines of
// the left-ventricular cavity (frame, slice plane, outline), with the box a user draws from them (their extent
// + 10 mm) and the experts' EF, scored the way the real-data tests score the program: mean slice Dice, and mean
// distance of the experts' outline to a surface's cut. For comparing surfaces from different methods on the
// same footing (benchmarks/RealStudyPeerComparison).
#include "DynamicSurfaceAcdcStudy.h"
#include "DynamicSurfaceSliceContours.h"
#include "DynamicSurfaceSunnybrookStudy.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <functional>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <map>
#include <string>
#include <vector>

namespace ExpertOutlines {
using SliceContours::Segment;
using SliceContours::SlicePlane;

// One expert outline: ACDC's label boundary (distance: MeanDistance of the outline to the cut) or a Sunnybrook
// contour (distance: the mean over its vertices, as DynamicSurfaceSunnybrookContourTest has it).
struct Outline
{
  long                   frame{ 0 };
  long                   slice{ 0 }; // of the 4-D image
  SlicePlane             plane;
  std::vector<Segment>   segments;
  SliceContours::Polygon vertices; // Sunnybrook only
};

struct Study
{
  std::string                   name;
  std::filesystem::path         input; // what the program reads: the NIfTI file or the DICOM folder
  itk::Image<float, 4>::Pointer image;
  std::array<long, 3>           lower{}, upper{}; // the box, voxel indices, corners included
  long                          ed{ 0 }, es{ 0 };
  double                        expertEf{ 0.0 };
  std::vector<Outline>          outlines;

  std::string
  BoxArgument() const
  {
    return "--bbox-index " + std::to_string(lower[0]) + " " + std::to_string(lower[1]) + " " +
           std::to_string(lower[2]) + " " + std::to_string(upper[0]) + " " + std::to_string(upper[1]) + " " +
           std::to_string(upper[2]);
  }
};

inline Study
Acdc(const std::string & name)
{
  const AcdcStudy::Study acdc = AcdcStudy::Study::Load(name);
  Study                  s;
  s.name = name;
  s.input = AcdcStudy::Folder() / name / "image.nii.gz";
  s.image = acdc.image;
  s.lower = acdc.lower;
  s.upper = acdc.upper;
  s.ed = acdc.ed;
  s.es = acdc.es;
  s.expertEf = acdc.ExpertEjectionFraction();
  const auto slices = static_cast<long>(acdc.image->GetLargestPossibleRegion().GetSize(2));
  for (const auto & [frame, label] : acdc.labels)
  {
    for (long k = 0; k < slices; ++k)
    {
      auto segments = SliceContours::LabelBoundary(label.GetPointer(), k, AcdcStudy::cavity);
      if (!segments.empty())
      {
        s.outlines.push_back(
          { frame, k, SlicePlane::OfImageSlice(acdc.image.GetPointer(), k), std::move(segments), {} });
      }
    }
  }
  return s;
}

// The box as DynamicSurfaceSunnybrookContourTest draws it (10 mm round the contours), kept within the image.
inline Study
Sunnybrook(const std::string & name)
{
  Study s;
  s.name = name;
  s.input = SunnybrookStudy::Folder(name) / "dicom";
  s.image = SunnybrookStudy::ReadImage(name);
  const auto contours = SunnybrookStudy::Contours(name);
  if (contours.empty())
  {
    throw std::runtime_error(name + ": no expert contours at " +
                             (SunnybrookStudy::Folder(name) / "contours" / "i-contours").string());
  }
  double lower[3], upper[3];
  SunnybrookStudy::BoxIndices(s.image.GetPointer(), contours, 10.0, lower, upper);
  const auto size = s.image->GetLargestPossibleRegion().GetSize();
  for (unsigned int d = 0; d < 3; ++d)
  {
    s.lower[d] = std::max(0L, static_cast<long>(lower[d]));
    s.upper[d] = std::min(static_cast<long>(size[d]) - 1, static_cast<long>(upper[d]));
  }
  std::map<long, double> area; // per phase, over the contoured slices
  for (const auto & c : contours)
  {
    s.outlines.push_back({ c.phase,
                           SunnybrookStudy::SliceIndex(s.image.GetPointer(), c),
                           c.plane,
                           SliceContours::PolygonSegments(c.points),
                           c.points });
    area[c.phase] += SliceContours::PolygonArea(c.points);
  }
  // The data's README: two phases are contoured, ED the one with the larger areas, ES the smaller.
  if (area.size() != 2)
  {
    throw std::runtime_error(name + ": the experts' contours cover " + std::to_string(area.size()) +
                             " phases; ED and ES, two, are needed");
  }
  const auto larger = area.begin()->second >= area.rbegin()->second ? area.begin() : std::prev(area.end());
  const auto smaller = larger == area.begin() ? std::prev(area.end()) : area.begin();
  s.ed = larger->first;
  s.es = smaller->first;
  s.expertEf = 1.0 - smaller->second / larger->second;
  return s;
}

// The names of the real studies present: ACDC's, then Sunnybrook's.
inline std::vector<std::string>
PresentStudies()
{
  // AcdcStudy::Studies() names one "absent" study where there is none, for a test suite to skip.
  std::vector<std::string> names;
  for (const auto & name : AcdcStudy::Studies())
  {
    if (std::filesystem::exists(AcdcStudy::Folder() / name / "image.nii.gz"))
    {
      names.push_back(name);
    }
  }
  for (const std::string name : { "SC-HF-I-1", "SC-HF-I-2" })
  {
    if (std::filesystem::is_directory(SunnybrookStudy::Folder(name) / "dicom"))
    {
      names.push_back(name);
    }
  }
  return names;
}

inline Study
Load(const std::string & name)
{
  return name.rfind("patient", 0) == 0 ? Acdc(name) : Sunnybrook(name);
}

struct Agreement
{
  double                 dice{ 0.0 };
  double                 distance{ 0.0 }; // over the outlines the surface reaches
  unsigned int           outlines{ 0 }, missed{ 0 };
  std::map<long, double> frameDice; // mean slice Dice per expert frame
};

// The agreement of a surface with every outline; cut(outline) gives the surface's cut by the outline's plane at its
// frame. An outline the surface does not reach counts as Dice 0 and is left out of the distance, as
// DynamicSurfaceAcdcTest has it (DynamicSurfaceSunnybrookContourTest asserts that none is missed).
inline Agreement
Score(const Study & study, const std::function<std::vector<Segment>(const Outline &)> & cut)
{
  Agreement                    a;
  double                       diceSum = 0.0, distanceSum = 0.0;
  std::map<long, unsigned int> frameOutlines;
  for (const auto & o : study.outlines)
  {
    const auto   segments = cut(o);
    const double dice = SliceContours::AreaOverlap(o.segments, segments).Dice();
    diceSum += dice;
    a.frameDice[o.frame] += dice;
    ++frameOutlines[o.frame];
    ++a.outlines;
    if (segments.empty())
    {
      ++a.missed;
      continue;
    }
    double distance = 0.0;
    if (o.vertices.empty())
    {
      distance = SliceContours::MeanDistance(o.segments, segments);
    }
    else
    {
      for (const auto & p : o.vertices)
      {
        distance += SliceContours::DistanceToSegments(p, segments);
      }
      distance /= static_cast<double>(o.vertices.size());
    }
    distanceSum += distance;
  }
  for (auto & [frame, dice] : a.frameDice)
  {
    dice /= frameOutlines[frame];
  }
  a.dice = a.outlines > 0 ? diceSum / a.outlines : 0.0;
  a.distance = a.outlines > a.missed ? distanceSum / (a.outlines - a.missed) : std::numeric_limits<double>::infinity();
  return a;
}
} // namespace ExpertOutlines

#endif
