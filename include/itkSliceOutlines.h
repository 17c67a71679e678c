/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkSliceOutlines_h
#define itkSliceOutlines_h

#include "itkMeshSliceCut.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace itk {
/** Outlines in one image plane, in-plane mm from pixel (0, 0) along the slice's columns and rows, and how two of
 * them agree: a reference (an expert's contour, a label's boundary) against a mesh's cut (MeshSliceCut, its
 * indices times the pixel spacing). The real-data tests and the report measure with these.
 * \ingroup DynamicSurface
 */
namespace SliceOutlines {
using Point2 = MeshSliceCut::Point2;
using Segment = MeshSliceCut::Segment;
using Polygon = std::vector<Point2>;

inline double
DistanceToSegments(const Point2 & p, const std::vector<Segment> & segments)
{
  double best = std::numeric_limits<double>::infinity();
  for (const auto & s : segments)
  {
    const double dx = s[1][0] - s[0][0], dy = s[1][1] - s[0][1];
    const double length2 = dx * dx + dy * dy;
    double       t = length2 > 0.0 ? ((p[0] - s[0][0]) * dx + (p[1] - s[0][1]) * dy) / length2 : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    best = std::min(best, std::hypot(p[0] - s[0][0] - t * dx, p[1] - s[0][1] - t * dy));
  }
  return best;
}

// Inside closed loops by the even-odd rule.
inline bool
InsideSegments(const Point2 & p, const std::vector<Segment> & segments)
{
  bool inside = false;
  for (const auto & s : segments)
  {
    if ((s[0][1] > p[1]) != (s[1][1] > p[1]))
    {
      const double x = s[0][0] + (p[1] - s[0][1]) / (s[1][1] - s[0][1]) * (s[1][0] - s[0][0]);
      inside ^= p[0] < x;
    }
  }
  return inside;
}

// The area a closed polygon encloses (mm^2; the shoelace formula).
inline double
PolygonArea(const Polygon & polygon)
{
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
  {
    const auto & a = polygon[i];
    const auto & b = polygon[(i + 1) % polygon.size()];
    twice += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5 * std::abs(twice);
}

inline std::vector<Segment>
PolygonSegments(const Polygon & polygon)
{
  std::vector<Segment> segments;
  for (std::size_t k = 0; k < polygon.size(); ++k)
  {
    segments.push_back({ polygon[k], polygon[(k + 1) % polygon.size()] });
  }
  return segments;
}

// Mean distance of the expert's segments' midpoints (sampled every 0.5 mm) to the mesh's cut.
inline double
MeanDistance(const std::vector<Segment> & expert, const std::vector<Segment> & cut)
{
  double sum = 0.0, count = 0.0;
  for (const auto & s : expert)
  {
    const double length = std::hypot(s[1][0] - s[0][0], s[1][1] - s[0][1]);
    const int    samples = std::max(1, static_cast<int>(std::ceil(length / 0.5)));
    for (int k = 0; k < samples; ++k)
    {
      const double t = (k + 0.5) / samples;
      sum += DistanceToSegments({ s[0][0] + t * (s[1][0] - s[0][0]), s[0][1] + t * (s[1][1] - s[0][1]) }, cut);
      count += 1.0;
    }
  }
  return count > 0.0 ? sum / count : 0.0;
}

// The two enclosed areas (mm^2) and their overlap, on a 0.2 mm grid over the reference's box grown by 20 mm.
struct Overlap
{
  double expertArea{ 0.0 }, meshArea{ 0.0 }, both{ 0.0 };
  double
  Dice() const
  {
    return expertArea + meshArea > 0.0 ? 2.0 * both / (expertArea + meshArea) : 1.0;
  }
};
inline Overlap
AreaOverlap(const std::vector<Segment> & expert, const std::vector<Segment> & cut)
{
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (const auto & s : expert)
  {
    for (const auto & p : s)
    {
      for (int d = 0; d < 2; ++d)
      {
        lo[d] = std::min(lo[d], p[d] - 20.0);
        hi[d] = std::max(hi[d], p[d] + 20.0);
      }
    }
  }
  constexpr double step = 0.2;
  Overlap          o;
  for (double y = lo[1]; y <= hi[1]; y += step)
  {
    for (double x = lo[0]; x <= hi[0]; x += step)
    {
      const bool a = InsideSegments({ x, y }, expert);
      const bool b = InsideSegments({ x, y }, cut);
      o.expertArea += a ? step * step : 0.0;
      o.meshArea += b ? step * step : 0.0;
      o.both += a && b ? step * step : 0.0;
    }
  }
  return o;
}

// The boundary of a label's pixels in one slice as segments along the pixel edges (in-plane mm).
template <typename TLabelImage>
std::vector<Segment>
LabelBoundary(const TLabelImage * labels, long k, typename TLabelImage::PixelType label)
{
  const auto           size = labels->GetLargestPossibleRegion().GetSize();
  const double         sx = labels->GetSpacing()[0], sy = labels->GetSpacing()[1];
  std::vector<Segment> segments;
  auto                 at = [&](long i, long j) {
    if (i < 0 || j < 0 || i >= static_cast<long>(size[0]) || j >= static_cast<long>(size[1]))
    {
      return false;
    }
    typename TLabelImage::IndexType index{ { i, j, k } };
    return labels->GetPixel(index) == label;
  };
  for (long j = -1; j < static_cast<long>(size[1]); ++j)
  {
    for (long i = -1; i < static_cast<long>(size[0]); ++i)
    {
      // The edge between (i, j) and (i + 1, j), and the one between (i, j) and (i, j + 1).
      if (j >= 0 && at(i, j) != at(i + 1, j))
      {
        segments.push_back({ Point2{ (i + 0.5) * sx, (j - 0.5) * sy }, Point2{ (i + 0.5) * sx, (j + 0.5) * sy } });
      }
      if (i >= 0 && at(i, j) != at(i, j + 1))
      {
        segments.push_back({ Point2{ (i - 0.5) * sx, (j + 0.5) * sy }, Point2{ (i + 0.5) * sx, (j + 0.5) * sy } });
      }
    }
  }
  return segments;
}

} // namespace SliceOutlines
} // end namespace itk

#endif
