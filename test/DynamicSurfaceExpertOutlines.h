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

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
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
  SliceContours::Polygon vertices;      // Sunnybrook only
  int                    instance{ 0 }; // Sunnybrook only: the contoured image's InstanceNumber
};

struct Study
{
  std::string                   name;
  std::filesystem::path         input; // what the program reads: the NIfTI file or the DICOM folder
  itk::Image<float, 4>::Pointer image;
  std::array<long, 3>           lower{}, upper{}; // the box, voxel indices, corners included
  long                          ed{ 0 }, es{ 0 };
  // The experts' volumes at their frames (ml), by discs as each data set defines them: ACDC's cavity voxels,
  // Sunnybrook's contour areas times the slice spacing, over the slices they contoured.
  double               expertEdv{ 0.0 }, expertEsv{ 0.0 };
  std::vector<Outline> outlines;

  // The experts' ejection fraction, from their volumes.
  double
  ExpertEf() const
  {
    return 1.0 - expertEsv / expertEdv;
  }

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
  s.expertEdv = acdc.ExpertVolume(acdc.ed);
  s.expertEsv = acdc.ExpertVolume(acdc.es);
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
// contours: the study's, as SunnybrookStudy::Contours reads them (a caller that needs them too reads them once).
inline Study
Sunnybrook(const std::string & name, const std::vector<SunnybrookStudy::Contour> & contours)
{
  Study s;
  s.name = name;
  s.input = SunnybrookStudy::Folder(name) / "dicom";
  s.image = SunnybrookStudy::ReadImage(name);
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
                           c.points,
                           c.instance });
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
  s.expertEdv = larger->second * s.image->GetSpacing()[2] / 1000.0;
  s.expertEsv = smaller->second * s.image->GetSpacing()[2] / 1000.0;
  return s;
}

inline Study
Sunnybrook(const std::string & name)
{
  return Sunnybrook(name, SunnybrookStudy::Contours(name));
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

// The cyclic distance of two frames of a cine of `frames` frames: the cine covers one cycle, so the frame before 0
// is the last.
inline long
FramesApart(long a, long b, long frames)
{
  const long d = std::abs(a - b) % frames;
  return std::min(d, frames - d);
}

// One outline against a surface's cut by its plane.
struct OutlineScore
{
  const Outline *        outline{ nullptr };
  std::vector<Segment>   cut; // empty where the surface does not reach the outline's plane
  SliceContours::Overlap overlap;
  double                 distance{ std::numeric_limits<double>::quiet_NaN() }; // NaN where the cut is empty
};

struct Agreement
{
  double                 dice{ 0.0 };
  double                 distance{ 0.0 }; // over the outlines the surface reaches
  unsigned int           outlines{ 0 }, missed{ 0 };
  std::map<long, double> frameDice; // mean slice Dice per expert frame
};

// Every outline against a surface; cut(outline) gives the surface's cut by the outline's plane at its frame.
inline std::vector<OutlineScore>
ScoreEach(const Study & study, const std::function<std::vector<Segment>(const Outline &)> & cut)
{
  std::vector<OutlineScore> scores;
  for (const auto & o : study.outlines)
  {
    OutlineScore s;
    s.outline = &o;
    s.cut = cut(o);
    s.overlap = SliceContours::AreaOverlap(o.segments, s.cut);
    if (!s.cut.empty())
    {
      if (o.vertices.empty())
      {
        s.distance = SliceContours::MeanDistance(o.segments, s.cut);
      }
      else
      {
        double sum = 0.0;
        for (const auto & p : o.vertices)
        {
          sum += SliceContours::DistanceToSegments(p, s.cut);
        }
        s.distance = sum / static_cast<double>(o.vertices.size());
      }
    }
    scores.push_back(std::move(s));
  }
  return scores;
}

// The means over the outlines. An outline the surface does not reach counts as Dice 0 and is left out of the
// distance, as DynamicSurfaceAcdcTest has it (DynamicSurfaceSunnybrookContourTest asserts that none is missed).
inline Agreement
Summarize(const std::vector<OutlineScore> & scores)
{
  Agreement                    a;
  double                       diceSum = 0.0, distanceSum = 0.0;
  std::map<long, unsigned int> frameOutlines;
  for (const auto & s : scores)
  {
    const double dice = s.overlap.Dice();
    diceSum += dice;
    a.frameDice[s.outline->frame] += dice;
    ++frameOutlines[s.outline->frame];
    ++a.outlines;
    if (s.cut.empty())
    {
      ++a.missed;
      continue;
    }
    distanceSum += s.distance;
  }
  for (auto & [frame, dice] : a.frameDice)
  {
    dice /= frameOutlines[frame];
  }
  a.dice = a.outlines > 0 ? diceSum / a.outlines : 0.0;
  a.distance = a.outlines > a.missed ? distanceSum / (a.outlines - a.missed) : std::numeric_limits<double>::infinity();
  return a;
}

inline Agreement
Score(const Study & study, const std::function<std::vector<Segment>(const Outline &)> & cut)
{
  return Summarize(ScoreEach(study, cut));
}

// The cut of a program run's meshes (output/frame_NNN.vtp) by an outline's plane at its frame; each frame's mesh is
// read once, for all its outlines. The meshes are held as long as the returned function is.
inline std::function<std::vector<Segment>(const Outline &)>
CutOfRun(const std::filesystem::path & output)
{
  auto meshes = std::make_shared<std::map<long, vtkSmartPointer<vtkPolyData>>>();
  return [output, meshes](const Outline & o) {
    auto & mesh = (*meshes)[o.frame];
    if (mesh == nullptr)
    {
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%03ld.vtp", o.frame);
      auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      reader->SetFileName((output / name).string().c_str());
      reader->Update();
      mesh = reader->GetOutput();
    }
    return SliceContours::CutMesh(mesh.GetPointer(), o.plane);
  };
}
} // namespace ExpertOutlines

#endif
