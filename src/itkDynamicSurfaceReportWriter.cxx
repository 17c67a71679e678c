/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkDynamicSurfaceReportWriter.h"
#include "itkDynamicSurfaceSummary.h"
#include "itkMeshBeyondBloodPool.h"
#include "itkMeshPolyDataBridge.h"
#include "itkMeshSliceCut.h"
#include "itkSliceOutlines.h"
#include "itkSlicePicture.h"
#include "itkVolumeCurveChart.h"
#include "itkWallMotionView.h"

#include <vtkBase64Utilities.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <set>
#include <sstream>

namespace itk {
namespace {
using ImageType = DynamicSurfaceReconstructionFilter::ImageType;

std::string
Escaped(const std::string & text)
{
  std::string out;
  for (const char c : text)
  {
    switch (c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string
Fixed(double value, int digits)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

// The image's columns and rows the box covers (its corners' continuous indices), grown by a margin and cut to the
// image.
SlicePicture::Window
CropAroundBox(const ImageType * image, const PhysicalBox & box, double marginMm)
{
  const auto & size = image->GetLargestPossibleRegion().GetSize();
  double       lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (unsigned int corner = 0; corner < 8; ++corner)
  {
    PhysicalBox::PointType q;
    for (unsigned int d = 0; d < 3; ++d)
    {
      q[d] = (corner >> d) & 1u ? box.GetUpper()[d] : box.GetLower()[d];
    }
    const auto p = box.FromBoxFrame(q);
    for (unsigned int axis = 0; axis < 2; ++axis)
    {
      double along = 0.0;
      for (unsigned int d = 0; d < 3; ++d)
      {
        along += (p[d] - image->GetOrigin()[d]) * image->GetDirection()[d][axis];
      }
      const double index = along / image->GetSpacing()[axis];
      lo[axis] = std::min(lo[axis], index - marginMm / image->GetSpacing()[axis]);
      hi[axis] = std::max(hi[axis], index + marginMm / image->GetSpacing()[axis]);
    }
  }
  SlicePicture::Window window{};
  window.firstColumn = std::clamp(static_cast<long>(std::floor(lo[0])), 0L, static_cast<long>(size[0]) - 1);
  window.lastColumn =
    std::clamp(static_cast<long>(std::ceil(hi[0])), window.firstColumn, static_cast<long>(size[0]) - 1);
  window.firstRow = std::clamp(static_cast<long>(std::floor(lo[1])), 0L, static_cast<long>(size[1]) - 1);
  window.lastRow = std::clamp(static_cast<long>(std::ceil(hi[1])), window.firstRow, static_cast<long>(size[1]) - 1);
  // About 260 picture pixels across, whatever the image's resolution: four such pictures fit a laptop's width.
  const double columns = static_cast<double>(window.lastColumn - window.firstColumn + 1);
  window.zoom = std::clamp(260.0 / columns, 1.0, 8.0);
  return window;
}

// Grey from the 0.5th to the 99.5th percentile of the crop's voxels over the whole stack at one frame: one window for
// every slice, so that slices can be compared; the few brightest voxels (inflow, fat) do not darken the rest.
void
SetGreyRange(const ImageType * image, unsigned int frame, SlicePicture::Window & window)
{
  std::vector<float> values;
  const long         slices = static_cast<long>(image->GetLargestPossibleRegion().GetSize(2));
  for (long k = 0; k < slices; ++k)
  {
    for (long j = window.firstRow; j <= window.lastRow; ++j)
    {
      for (long i = window.firstColumn; i <= window.lastColumn; ++i)
      {
        values.push_back(image->GetPixel({ { i, j, k, static_cast<long>(frame) } }));
      }
    }
  }
  auto at = [&](double share) {
    auto nth = values.begin() + static_cast<std::ptrdiff_t>(share * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), nth, values.end());
    return static_cast<double>(*nth);
  };
  window.low = at(0.005);
  window.high = at(0.995);
}

// The share of a mesh's vertices within half a pixel of the box's sides: the two box axes most across the slice
// axis. The slice axis's faces are left out: where the box or the stack cuts the ventricle, the surface is closed
// there on purpose.
double
ShareOnBoxSides(const DynamicSurfaceMesh * mesh, const PhysicalBox & box, const ImageType * image)
{
  unsigned int along = 0;
  double       best = -1.0;
  for (unsigned int axis = 0; axis < 3; ++axis)
  {
    double dot = 0.0;
    for (unsigned int d = 0; d < 3; ++d)
    {
      dot += box.GetDirection()[d][axis] * image->GetDirection()[d][2];
    }
    if (std::abs(dot) > best)
    {
      best = std::abs(dot);
      along = axis;
    }
  }
  const double tolerance = 0.5 * std::min(image->GetSpacing()[0], image->GetSpacing()[1]);
  std::size_t  near = 0;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    PhysicalBox::PointType p;
    for (unsigned int d = 0; d < 3; ++d)
    {
      p[d] = it.Value()[d];
    }
    const auto q = box.ToBoxFrame(p);
    for (unsigned int axis = 0; axis < 3; ++axis)
    {
      if (axis != along && (q[axis] - box.GetLower()[axis] < tolerance || box.GetUpper()[axis] - q[axis] < tolerance))
      {
        ++near;
        break;
      }
    }
  }
  const auto count = mesh->GetNumberOfPoints();
  return count > 0 ? static_cast<double>(near) / static_cast<double>(count) : 0.0;
}

std::string
Row(const std::string & name, const std::string & value)
{
  return "<tr><th>" + Escaped(name) + "</th><td>" + value + "</td></tr>\n";
}

// The in-plane part of each tracked vertex's motion between two frames, for the vertices within 1 mm of slice k at
// the first: the vertex correspondence that tracking gives, drawn as segments in continuous index (as the cuts).
// destination: the second frame's points by vertex id (PointsByVertexId), made once for all slices.
std::vector<SliceOutlines::Segment>
MotionOnSlice(const ImageType *                                               image,
              long                                                            k,
              const DynamicSurfaceMesh *                                      from,
              const std::map<IdentifierType, DynamicSurfaceMesh::PointType> & destination)
{
  auto toIndex = [image](const DynamicSurfaceMesh::PointType & p) {
    ImageType::PointType x;
    for (unsigned int d = 0; d < 3; ++d)
    {
      x[d] = p[d];
    }
    x[3] = image->GetOrigin()[3];
    return image->TransformPhysicalPointToContinuousIndex<double>(x);
  };
  const double                        tolerance = 1.0 / image->GetSpacing()[2]; // 1 mm in slices
  std::vector<SliceOutlines::Segment> motion;
  for (auto it = from->GetPoints()->Begin(); it != from->GetPoints()->End(); ++it)
  {
    const auto start = toIndex(it.Value());
    const auto found = destination.find(PersistentVertexId(from, it.Index()));
    if (std::abs(start[2] - static_cast<double>(k)) > tolerance || found == destination.end())
    {
      continue;
    }
    const auto end = toIndex(found->second);
    motion.push_back({ SliceOutlines::Point2{ start[0], start[1] }, SliceOutlines::Point2{ end[0], end[1] } });
  }
  return motion;
}

// A reference's agreement with the mesh at one frame, over the slices the reference covers.
struct Agreement
{
  double       diceSum{ 0.0 }, distanceSum{ 0.0 };
  unsigned int slices{ 0 }, cutSlices{ 0 };
};

// Every slice of the stack at one frame, the mesh's cut drawn in red over each; with a second frame given, that
// frame's cut too (yellow): at end-systole the end-diastolic outline shows each slice's wall motion; with a
// reference, its outline in green and each slice's Dice and distance.
std::string
SliceGallery(const DynamicSurfaceResult &                                           result,
             unsigned int                                                           frame,
             const std::string &                                                    title,
             int                                                                    otherFrame,
             const std::string &                                                    referenceName,
             const std::function<std::vector<SliceOutlines::Segment>(long slice)> & referenceOutline,
             Agreement &                                                            agreement)
{
  const ImageType *          image = result.image;
  const DynamicSurfaceMesh * mesh = result.meshes[frame];
  const DynamicSurfaceMesh * otherMesh =
    otherFrame >= 0 ? result.meshes[static_cast<unsigned int>(otherFrame)].GetPointer() : nullptr;
  auto window = CropAroundBox(image, result.box, 10.0);
  SetGreyRange(image, frame, window);
  auto       polyData = TriangleMeshToPolyData(mesh);
  auto       other = otherMesh != nullptr ? TriangleMeshToPolyData(otherMesh) : vtkSmartPointer<vtkPolyData>();
  const auto destination =
    otherMesh != nullptr ? PointsByVertexId(mesh) : std::map<IdentifierType, DynamicSurfaceMesh::PointType>();
  const double spacing[2] = { image->GetSpacing()[0], image->GetSpacing()[1] };
  // In-plane mm (SliceOutlines) and the slice's continuous indices (MeshSliceCut, the pictures), one from the other.
  auto scaled = [](SliceOutlines::Segment s, const double by[2], bool multiply) {
    for (auto & p : s)
    {
      p = multiply ? SliceOutlines::Point2{ p[0] * by[0], p[1] * by[1] }
                   : SliceOutlines::Point2{ p[0] / by[0], p[1] / by[1] };
    }
    return s;
  };

  std::ostringstream html;
  html << "<h2>" << Escaped(title) << "</h2>\n<p class=\"note\">Every slice of the stack as stored (rows downward); "
       << "the mesh's cut in red";
  if (other != nullptr)
  {
    html << ", frame " << otherFrame << "'s in yellow, and in cyan each tracked vertex's way from there (its "
         << "in-plane part, for the vertices within 1 mm of the slice at frame " << otherFrame << ")";
  }
  if (referenceOutline)
  {
    html << ", the reference's outline (" << referenceName << ") in green, with each slice's Dice and the mean "
         << "distance of the reference's outline to the cut";
  }
  html << ". Columns " << window.firstColumn << "-" << window.lastColumn << ", rows " << window.firstRow << "-"
       << window.lastRow << " of the image (" << (result.boxGiven ? "the box" : "the meshes' bounds")
       << " and 10 mm around it); grey " << Fixed(window.low, 0) << " to " << Fixed(window.high, 0)
       << ".</p>\n<div class=\"gallery\">\n";
  const long slices = static_cast<long>(image->GetLargestPossibleRegion().GetSize(2));
  for (long k = 0; k < slices; ++k)
  {
    std::vector<SlicePicture::Curve> curves;
    if (other != nullptr)
    {
      curves.push_back({ MeshSliceCut::Compute(image, k, other), 230, 200, 40 });
      curves.push_back({ MotionOnSlice(image, k, otherMesh, destination), 40, 190, 230 });
    }
    const auto         cut = MeshSliceCut::Compute(image, k, polyData);
    std::ostringstream caption;
    caption << "slice " << k << (cut.empty() ? " (no cut)" : "");
    if (referenceOutline)
    {
      const auto outline = referenceOutline(k);
      if (!outline.empty())
      {
        std::vector<SliceOutlines::Segment> cutMm, outlineIndex;
        for (const auto & segment : cut)
        {
          cutMm.push_back(scaled(segment, spacing, true));
        }
        for (const auto & segment : outline)
        {
          outlineIndex.push_back(scaled(segment, spacing, false));
        }
        curves.push_back({ outlineIndex, 40, 200, 60 });
        const double dice = SliceOutlines::AreaOverlap(outline, cutMm).Dice();
        agreement.diceSum += dice;
        ++agreement.slices;
        caption << ": Dice " << Fixed(dice, 2);
        if (!cutMm.empty())
        {
          const double distance = SliceOutlines::MeanDistance(outline, cutMm);
          agreement.distanceSum += distance;
          ++agreement.cutSlices;
          caption << ", " << Fixed(distance, 1) << " mm";
        }
      }
    }
    curves.push_back({ cut, 240, 40, 40 });
    html << "<figure>" << SlicePicture::Draw(image, frame, k, window, curves) << "<figcaption>" << caption.str()
         << "</figcaption></figure>\n";
  }
  html << "</div>\n";
  return html.str();
}

// A contour in pixel coordinates (column, row) as a polygon in in-plane mm.
SliceOutlines::Polygon
ContourInMm(const std::vector<std::array<double, 2>> & contour, const double spacing[3])
{
  SliceOutlines::Polygon polygon;
  for (const auto & p : contour)
  {
    polygon.push_back({ p[0] * spacing[0], p[1] * spacing[1] });
  }
  return polygon;
}

// The volume of a label's pixels (ml).
double
LabelVolume(const DynamicSurfaceReportWriter::LabelImageType * labels, unsigned short label)
{
  std::size_t count = 0;
  const auto  n = labels->GetLargestPossibleRegion().GetNumberOfPixels();
  for (std::size_t i = 0; i < n; ++i)
  {
    count += labels->GetBufferPointer()[i] == label ? 1 : 0;
  }
  const auto & sp = labels->GetSpacing();
  return static_cast<double>(count) * sp[0] * sp[1] * sp[2] / 1000.0;
}

// Every frame of every slice, small, the mesh's cut in red: one strip per slice, frames left to right, so that a
// slice's whole cycle is seen in one row.
std::string
EveryFrameStrips(const DynamicSurfaceResult & result)
{
  const ImageType *  image = result.image;
  const unsigned int endDiastolicFrame = result.endDiastolicFrame;
  auto               window = CropAroundBox(image, result.box, 10.0);
  SetGreyRange(image, endDiastolicFrame, window);
  window.zoom = std::clamp(110.0 / static_cast<double>(window.lastColumn - window.firstColumn + 1), 0.5, 4.0);
  std::vector<vtkSmartPointer<vtkPolyData>> meshes;
  for (const auto & mesh : result.meshes)
  {
    meshes.push_back(TriangleMeshToPolyData(mesh.GetPointer()));
  }
  std::ostringstream html;
  html << "<h2>Every frame, slice by slice</h2>\n<p class=\"note\">Each row one slice, its frames left to right; the "
       << "mesh's cut in red; the grey range of frame " << endDiastolicFrame << ".</p>\n";
  const long slices = static_cast<long>(image->GetLargestPossibleRegion().GetSize(2));
  for (long k = 0; k < slices; ++k)
  {
    html << "<p class=\"note\">slice " << k << "</p>\n<div class=\"strip\">\n";
    for (unsigned int f = 0; f < meshes.size(); ++f)
    {
      html << "<figure>"
           << SlicePicture::Draw(image, f, k, window, { { MeshSliceCut::Compute(image, k, meshes[f]), 240, 40, 40 } })
           << "<figcaption>" << f << "</figcaption></figure>\n";
    }
    html << "</div>\n";
  }
  return html.str();
}

// The 3-D view (WallMotionView) as an embedded PNG, or why there is none.
std::string
WallMotionSection(const DynamicSurfaceResult & result)
{
  std::ostringstream html;
  html << "<h2>3-D: the meshes at end-diastole and end-systole, and the wall motion</h2>\n";
  const auto picture = WallMotionView::Render(result, 900, 420);
  if (picture.png.empty())
  {
    html << "<p class=\"note\">No 3-D view: " << Escaped(picture.problem) << ".</p>\n";
    return html.str();
  }
  std::string base64(4 * (picture.png.size() + 2) / 3 + 4, '\0');
  const auto  length = vtkBase64Utilities::Encode(reinterpret_cast<const unsigned char *>(picture.png.data()),
                                                 static_cast<vtkIdType>(picture.png.size()),
                                                 reinterpret_cast<unsigned char *>(&base64[0]));
  base64.resize(static_cast<std::size_t>(length));
  html << "<img class=\"view3d\" width=\"900\" height=\"420\" alt=\"the meshes in 3-D\" src=\"data:image/png;base64,"
       << base64 << "\">\n<p class=\"note\">Seen across the slice axis, the stack's first slice at the top. Each "
       << "end-systolic vertex is coloured by how far it moved from its own end-diastolic place (the vertices are "
       << "followed through the cycle), up to " << Fixed(picture.largestDisplacement, 1)
       << " mm (the 98th percentile). " << Fixed(100.0 * picture.unmatchedShare, 1)
       << "% of its vertices were made after end-diastole (edge splits): having no end-diastolic place, they show "
       << "the mean of their neighbours'.</p>\n";
  return html.str();
}

const char * const style = R"(body{font-family:sans-serif;max-width:1180px;margin:1em auto;padding:0 1em;color:#222}
h1{font-size:1.5em}h2{font-size:1.2em;margin-top:1.6em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:.5em 0}th,td{padding:2px 10px;text-align:left;border-bottom:1px solid #eee}
td.n{text-align:right}.headline td{font-size:1.3em;font-weight:bold}
.warnings{background:#fde8e8;border:2px solid #c33;padding:.5em 1em}.ok{background:#e8f6e8;border:1px solid #393;padding:.5em 1em}
.gallery{display:flex;flex-wrap:wrap;gap:8px}.strip{display:flex;gap:3px;overflow-x:auto}figure{margin:0}figcaption{font-size:.85em;text-align:center}
svg image{image-rendering:pixelated}g.data polyline{vector-effect:non-scaling-stroke;stroke-width:2px}.note{font-size:.9em;color:#555}
)";
// The report's top: the input, the result's own checks, and the headline numbers with the end frames.
std::string
HeadSection(const nlohmann::json & s, const std::vector<std::string> & warnings)
{
  const unsigned int ed = s["end_diastolic_frame"];
  const unsigned int es = s["end_systolic_frame"];
  const double       interval = s["image"]["frame_interval_s"];
  const auto &       frames = s["frames"];
  // A cine frame lasts 5-200 ms; an interval outside that is a file's placeholder (NIfTI's 1), not a frame time.
  const bool hasFrameTimes = interval >= 0.005 && interval <= 0.2;
  auto       frameAndTime = [&](unsigned int f) {
    return std::to_string(f) + (hasFrameTimes ? " (" + Fixed(frames[f]["time_s"], 3) + " s)" : std::string());
  };

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Dynamic surface report"
       << "</title>\n<style>" << style << "</style>\n</head>\n<body>\n<h1>Left-ventricular dynamic surface</h1>\n";
  if (s.contains("input"))
  {
    html << "<p class=\"note\">Input: <code>" << Escaped(s["input"].dump()) << "</code></p>\n";
  }
  if (warnings.empty())
  {
    html << "<div class=\"ok\">The result passed its own checks.</div>\n";
  }
  else
  {
    html << "<div class=\"warnings\"><b>Check before using these numbers:</b><ul>\n";
    for (const auto & w : warnings)
    {
      html << "<li>" << Escaped(w) << "</li>\n";
    }
    html << "</ul></div>\n";
  }

  html << "<h2>Result</h2>\n<table class=\"headline\">\n"
       << Row("EDV", Fixed(s["edv_ml"], 1) + " ml") << Row("ESV", Fixed(s["esv_ml"], 1) + " ml")
       << Row("SV", Fixed(s["stroke_volume_ml"], 1) + " ml")
       << Row("EF", Fixed(100.0 * s["ejection_fraction"].get<double>(), 1) + " %") << "</table>\n<table>\n"
       << Row("end-diastolic frame", frameAndTime(ed)) << Row("end-systolic frame", frameAndTime(es))
       << Row("frames", std::to_string(frames.size()));
  if (hasFrameTimes)
  {
    const double cycle = interval * static_cast<double>(frames.size());
    html << Row("frame interval", Fixed(1000.0 * interval, 1) + " ms")
         << Row("cycle length",
                Fixed(1000.0 * cycle, 0) + " ms (heart rate about " + Fixed(60.0 / cycle, 0) +
                  " per minute, if the frames span one whole cycle)");
  }
  else
  {
    html << Row("frame times", "not in the input (frame interval " + Fixed(interval, 3) + " s)");
  }
  html << "</table>\n";
  return html.str();
}

// The volume curve, ED and ES marked.
std::string
VolumeSection(const DynamicSurfaceResult & result, unsigned int ed, unsigned int es)
{
  std::vector<double> volumes;
  for (const double v : result.volumes)
  {
    volumes.push_back(v / 1000.0);
  }
  return "<h2>Volume over the cycle</h2>\n" + VolumeCurveChart::Draw(volumes, ed, es, 720, 300) + "\n";
}

// One row per frame: its time, volume and mesh counts (the tracker's counts are the composite's only).
std::string
FrameTableSection(const nlohmann::json & frames)
{
  std::ostringstream html;
  html << "<h2>Every frame</h2>\n<table>\n<tr><th>frame</th><th>time (s)</th><th>volume (ml)</th><th>vertices</th>"
       << "<th>unprojected vertices</th><th>unrepaired triangles</th><th>area outside the pool (slices)</th></tr>\n";
  auto countOrDash = [](const nlohmann::json & frame, const char * key) {
    return frame.contains(key) ? frame[key].dump() : std::string("-");
  };
  for (const auto & f : frames)
  {
    html << "<tr><td class=\"n\">" << f["frame"].get<unsigned int>() << "</td><td class=\"n\">" << Fixed(f["time_s"], 3)
         << "</td><td class=\"n\">" << Fixed(f["volume_ml"], 1) << "</td><td class=\"n\">"
         << f["vertices"].get<std::size_t>() << "</td><td class=\"n\">" << countOrDash(f, "unprojected_vertices")
         << "</td><td class=\"n\">" << countOrDash(f, "unrepaired_triangles") << "</td><td class=\"n\">"
         << (f.contains("area_share_outside_pool") ? Fixed(100.0 * f["area_share_outside_pool"].get<double>(), 2) + " %"
                                                   : std::string("-"));
    // Where it lay: the slices to look at.
    if (f.contains("outside_pool_slices") && f["outside_pool_slices"].is_array())
    {
      MeshBeyondBloodPool beyond;
      beyond.firstSlice = f["outside_pool_slices"][0].get<long>();
      beyond.lastSlice = f["outside_pool_slices"][1].get<long>();
      html << ", " << beyond.Slices();
    }
    html << "</td></tr>\n";
  }
  html << "</table>\n";
  return html.str();
}

// The settings, the input's geometry and the stage times, and the page's end. Meshes of another pipeline come
// without the composite's settings and stage times.
std::string
SettingsSection(const nlohmann::json & s)
{
  const nlohmann::json settings = s.value("settings", nlohmann::json::object());
  const nlohmann::json stageTimes = s.value("stage_times_s", nlohmann::json::object());
  std::ostringstream   html;
  html << "<h2>Settings</h2>\n<table>\n";
  for (const auto & item : settings.items())
  {
    html << Row(item.key(), "<code>" + Escaped(item.value().dump()) + "</code>");
  }
  html << "</table>\n<h2>Input geometry</h2>\n<table>\n";
  for (const auto & item : s["image"].items())
  {
    html << Row(item.key(), "<code>" + Escaped(item.value().dump()) + "</code>");
  }
  html << "</table>\n<h2>Stage times</h2>\n<table>\n";
  for (const auto & item : stageTimes.items())
  {
    html << Row(item.key(), Fixed(item.value(), 2) + " s");
  }
  html << "</table>\n</body>\n</html>\n";
  return html.str();
}
} // namespace

std::vector<std::string>
DynamicSurfaceReportWriter::ReportWarnings(const DynamicSurfaceResult & result)
{
  std::vector<std::string> warnings = result.warnings;
  const auto *             r = result.reconstruction.GetPointer();
  const auto               frames = static_cast<unsigned int>(result.meshes.size());
  if (r != nullptr && r->GetSimplification() != "quadric decimation")
  {
    warnings.push_back("the first mesh needed a fallback: " + r->GetSimplification() +
                       " instead of quadric decimation (its vertex count or shape may be poorer)");
  }
  unsigned int turnedFrames = 0, mostFrame = 0;
  std::size_t  most = 0;
  for (unsigned int f = 0; r != nullptr && f < frames; ++f)
  {
    const auto count = static_cast<std::size_t>(r->GetTracker()->GetUnrepairedTriangles()[f]);
    turnedFrames += count > 0 ? 1 : 0;
    if (count > most)
    {
      most = count;
      mostFrame = f;
    }
  }
  if (turnedFrames > 0)
  {
    warnings.push_back("turned triangles left unrepaired in " + std::to_string(turnedFrames) + " of " +
                       std::to_string(frames) + " frames (most: " + std::to_string(most) + " in frame " +
                       std::to_string(mostFrame) + "; each frame's count is in the table below)");
  }
  // Only a box that bounded the work can cut the chamber (meshes of another pipeline have their own bounds).
  double       worst = 0.0;
  unsigned int worstFrame = 0;
  for (unsigned int f = 0; result.boxGiven && f < frames; ++f)
  {
    const double share = ShareOnBoxSides(result.meshes[f], result.box, result.image);
    if (share > worst)
    {
      worst = share;
      worstFrame = f;
    }
  }
  // A few vertices may graze a side by chance; a thousandth of the surface on it is the box cutting the chamber.
  if (worst >= 0.001)
  {
    warnings.push_back("the surface touches the box's sides (frame " + std::to_string(worstFrame) + ": " +
                       Fixed(100.0 * worst, 1) + "% of its vertices within half a pixel): the box may be too small");
  }
  return warnings;
}

void
DynamicSurfaceReportWriter::CheckReferenceLabels(const DynamicSurfaceReconstructionFilter::ImageType * image,
                                                 unsigned int                                          frame,
                                                 const LabelImageType *                                labels,
                                                 unsigned short                                        label)
{
  if (labels == nullptr)
  {
    itkGenericExceptionMacro("no reference label image given");
  }
  const auto & imageSize = image->GetLargestPossibleRegion().GetSize();
  if (frame >= imageSize[3])
  {
    itkGenericExceptionMacro("the reference's frame " << frame << " is not one of the image's frames (0 to "
                                                      << imageSize[3] - 1 << ")");
  }
  const auto & size = labels->GetLargestPossibleRegion().GetSize();
  if (size[0] != imageSize[0] || size[1] != imageSize[1] || size[2] != imageSize[2])
  {
    itkGenericExceptionMacro("the reference's grid (" << size[0] << " x " << size[1] << " x " << size[2]
                                                      << ") is not the image's (" << imageSize[0] << " x "
                                                      << imageSize[1] << " x " << imageSize[2]
                                                      << "); give a label image of the same slices");
  }
  if (LabelVolume(labels, label) == 0.0)
  {
    itkGenericExceptionMacro("no pixel of the reference has the label " << label << "; give the cavity's label");
  }
}

void
DynamicSurfaceReportWriter::AddReferenceContour(unsigned int                               frame,
                                                unsigned int                               slice,
                                                const std::vector<std::array<double, 2>> & polygon)
{
  if (polygon.size() < 3)
  {
    itkExceptionMacro("a reference contour needs at least three points; the one of frame "
                      << frame << ", slice " << slice << " has " << polygon.size());
  }
  auto & reference = m_References[frame];
  if (reference.labels != nullptr)
  {
    itkExceptionMacro("frame " << frame << " already has a reference label image; give contours or labels per frame");
  }
  if (reference.contours.count(slice) > 0)
  {
    itkExceptionMacro("frame " << frame << ", slice " << slice << " has a reference contour already");
  }
  reference.contours[slice] = polygon;
  this->Modified();
}

unsigned short
DynamicSurfaceReportWriter::OnlyLabel(const LabelImageType * labels)
{
  std::set<unsigned short> found;
  const auto               n = labels->GetLargestPossibleRegion().GetNumberOfPixels();
  for (std::size_t i = 0; i < n; ++i)
  {
    if (labels->GetBufferPointer()[i] != 0)
    {
      found.insert(labels->GetBufferPointer()[i]);
    }
  }
  if (found.size() != 1)
  {
    std::ostringstream list;
    for (const auto l : found)
    {
      list << (list.tellp() > 0 ? ", " : "") << l;
    }
    itkGenericExceptionMacro("the reference label image has "
                             << (found.empty() ? "no label" : "the labels " + list.str())
                             << "; say which is the cavity (--reference-label N)");
  }
  return *found.begin();
}

void
DynamicSurfaceReportWriter::CheckReferences(const ImageType * image) const
{
  const auto & imageSize = image->GetLargestPossibleRegion().GetSize();
  for (const auto & [frame, reference] : m_References)
  {
    if (reference.labels != nullptr)
    {
      CheckReferenceLabels(image, frame, reference.labels, reference.label);
      continue;
    }
    if (frame >= imageSize[3])
    {
      itkExceptionMacro("a reference contour's frame " << frame << " is not one of the image's frames (0 to "
                                                       << imageSize[3] - 1 << ")");
    }
    for (const auto & [slice, contour] : reference.contours)
    {
      if (slice >= imageSize[2])
      {
        itkExceptionMacro("a reference contour's slice " << slice << " is not one of the image's slices (0 to "
                                                         << imageSize[2] - 1 << ")");
      }
    }
  }
}

std::string
DynamicSurfaceReportWriter::GalleriesAndAgreement(const DynamicSurfaceResult & result, const nlohmann::json & s)
{
  const unsigned int ed = s["end_diastolic_frame"];
  const unsigned int es = s["end_systolic_frame"];
  const auto &       frames = s["frames"];
  const ImageType *  image = result.image;
  std::ostringstream html;
  // ED, ES, then each reference's frame that is neither: every gallery with its frame's reference, if any.
  std::vector<std::pair<unsigned int, std::string>> galleries = { { ed, "End-diastole, frame " + std::to_string(ed) },
                                                                  { es, "End-systole, frame " + std::to_string(es) } };
  for (const auto & [frame, reference] : m_References)
  {
    if (frame != ed && frame != es)
    {
      galleries.emplace_back(frame, "Frame " + std::to_string(frame) + " (a reference's frame)");
    }
  }
  std::ostringstream                           referenceRows;
  std::vector<std::pair<double, unsigned int>> referenceVolumes;
  m_ReferenceAgreement.clear();
  for (const auto & [frame, title] : galleries)
  {
    const auto found = m_References.find(frame);
    Agreement  agreement;
    if (found == m_References.end())
    {
      html << SliceGallery(
        result, frame, title, frame == es && ed != es ? static_cast<int>(ed) : -1, "", {}, agreement);
      continue;
    }
    const Reference & reference = found->second;
    const double      spacing[3] = { image->GetSpacing()[0], image->GetSpacing()[1], image->GetSpacing()[2] };
    std::function<std::vector<SliceOutlines::Segment>(long)> outline;
    std::string                                              name;
    double                                                   volume = 0.0;
    if (reference.labels != nullptr)
    {
      outline = [&reference](long k) {
        return SliceOutlines::LabelBoundary(reference.labels.GetPointer(), k, reference.label);
      };
      name = "label " + std::to_string(reference.label);
      volume = LabelVolume(reference.labels, reference.label);
    }
    else
    {
      outline = [&reference, &spacing](long k) {
        const auto slice = reference.contours.find(static_cast<unsigned int>(k));
        return slice == reference.contours.end() ? std::vector<SliceOutlines::Segment>()
                                                 : SliceOutlines::PolygonSegments(ContourInMm(slice->second, spacing));
      };
      name = "contours";
      // Summation of discs: each contoured slice's area times the slice spacing, as the experts' volumes are.
      for (const auto & slice : reference.contours)
      {
        volume += SliceOutlines::PolygonArea(ContourInMm(slice.second, spacing)) * spacing[2] / 1000.0;
      }
    }
    html << SliceGallery(
      result, frame, title, frame == es && ed != es ? static_cast<int>(ed) : -1, name, outline, agreement);
    referenceVolumes.emplace_back(volume, frame);
    m_ReferenceAgreement.push_back({ frame,
                                     name,
                                     volume,
                                     frames[frame]["volume_ml"].get<double>(),
                                     agreement.slices,
                                     agreement.slices > 0 ? agreement.diceSum / agreement.slices : 0.0,
                                     agreement.cutSlices,
                                     agreement.cutSlices > 0 ? agreement.distanceSum / agreement.cutSlices : 0.0 });
    referenceRows << "<tr><td class=\"n\">" << frame << "</td><td class=\"n\">" << Fixed(volume, 1)
                  << "</td><td class=\"n\">" << Fixed(frames[frame]["volume_ml"], 1) << "</td><td class=\"n\">"
                  << agreement.slices << "</td><td class=\"n\">"
                  << (agreement.slices > 0 ? Fixed(agreement.diceSum / agreement.slices, 2) : std::string("-"))
                  << "</td><td class=\"n\">"
                  << (agreement.cutSlices > 0 ? Fixed(agreement.distanceSum / agreement.cutSlices, 2) + " mm"
                                              : std::string("-"))
                  << "</td></tr>\n";
  }
  if (!m_References.empty())
  {
    html << "<h2>Against the reference</h2>\n<table>\n<tr><th>frame</th><th>reference (ml)</th>"
         << "<th>mesh (ml)</th><th>slices</th><th>mean slice Dice</th><th>mean distance</th></tr>\n"
         << referenceRows.str() << "</table>\n";
    if (referenceVolumes.size() >= 2)
    {
      const auto largest = *std::max_element(referenceVolumes.begin(), referenceVolumes.end());
      const auto smallest = *std::min_element(referenceVolumes.begin(), referenceVolumes.end());
      html << "<p>The reference's EF, from its largest (frame " << largest.second << ") and smallest (frame "
           << smallest.second << ") volumes: " << Fixed(100.0 * (largest.first - smallest.first) / largest.first, 1)
           << " % (the mesh's: " << Fixed(100.0 * s["ejection_fraction"].get<double>(), 1)
           << " %). A label image's volume counts its pixels, contours' sum each slice's area times the slice "
           << "spacing: both count the stack's slices whole, where the mesh is closed flat at the stack's ends.</p>\n";
    }
  }

  return html.str();
}

void
DynamicSurfaceReportWriter::Write()
{
  const DynamicSurfaceResult result =
    m_Reconstruction != nullptr ? DynamicSurfaceResult::FromReconstruction(m_Reconstruction) : m_Result;
  if (result.meshes.empty())
  {
    itkExceptionMacro("nothing to report: set an updated DynamicSurfaceReconstructionFilter, or a result of meshes "
                      "(DynamicSurfaceResult::FromMeshes)");
  }
  this->Write(result, DynamicSurfaceSummary(result, m_InputDescription));
}

void
DynamicSurfaceReportWriter::Write(const DynamicSurfaceResult & result, const nlohmann::json & summary)
{
  if (result.meshes.empty() || result.image.IsNull())
  {
    itkExceptionMacro("nothing to report: the result has no meshes or no image");
  }
  if (m_FileName.empty())
  {
    itkExceptionMacro("no report file name given");
  }
  this->CheckReferences(result.image);
  const unsigned int ed = summary["end_diastolic_frame"];
  const unsigned int es = summary["end_systolic_frame"];
  std::string        html = HeadSection(summary, ReportWarnings(result)) + VolumeSection(result, ed, es) +
                     this->GalleriesAndAgreement(result, summary) + WallMotionSection(result);
  if (m_EveryFrame)
  {
    html += EveryFrameStrips(result);
  }
  html += FrameTableSection(summary["frames"]) + SettingsSection(summary);

  std::ofstream file(m_FileName);
  file << html;
  if (!file)
  {
    itkExceptionMacro("could not write the report " << m_FileName);
  }
}

void
DynamicSurfaceReportWriter::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Reconstruction: " << m_Reconstruction.GetPointer() << std::endl;
  os << indent << "Result (frames): " << m_Result.meshes.size() << std::endl;
  os << indent << "FileName: " << m_FileName << std::endl;
  os << indent << "InputDescription: " << m_InputDescription << std::endl;
  os << indent << "References (frames): " << m_References.size() << std::endl;
  os << indent << "EveryFrame: " << m_EveryFrame << std::endl;
  os << indent << "ReferenceAgreement (frames): " << m_ReferenceAgreement.size() << std::endl;
}
} // end namespace itk
