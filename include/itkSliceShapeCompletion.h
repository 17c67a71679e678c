/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkSliceShapeCompletion_h
#define itkSliceShapeCompletion_h

#include "itkImage.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkImageRegionIteratorWithIndex.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

namespace itk {
/** The shapes a blood pool's short-axis slice is completed to, as the experts' contour of the left-ventricular
 * cavity runs: along the compact wall, around the papillary muscles and trabeculae that bulge into the blood.
 * Each works on a 3-D mask (x, y in-plane, z the slice axis), slice by slice, in index space (an ellipse in
 * index space is one in physical space: the in-plane grid is an affine map).
 *
 * Written here: ITK has no convex hull of a binary image and no conic fit; Andrew's monotone chain and the
 * direct least-squares ellipse fit are a few lines each (Eigen solves the fit's 3 x 3 eigenproblem).
 *
 * \par References
 * A. Fitzgibbon, M. Pilu, R. Fisher, "Direct least square fitting of ellipses", IEEE PAMI 21(5), 1999;
 * R. Halir, J. Flusser, "Numerically stable direct least squares fitting of ellipses", WSCG 1998.
 * \ingroup DynamicSurface
 */
namespace SliceShapeCompletion {
using MaskType = Image<unsigned char, 3>;
using Point = std::array<double, 2>;

inline double
Cross(const Point & o, const Point & a, const Point & b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/** The convex hull of the points, counter-clockwise, no point repeated; fewer than 3 where they lie on a line. */
inline std::vector<Point>
ConvexHull(std::vector<Point> points)
{
  if (points.size() < 3)
  {
    return points;
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  std::vector<Point> hull(2 * points.size());
  std::size_t        k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) // lower chain
  {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
    {
      --k;
    }
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i > 0; --i) // upper chain
  {
    while (k >= t && Cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0.0)
    {
      --k;
    }
    hull[k++] = points[i - 1];
  }
  hull.resize(k > 0 ? k - 1 : 0);
  return hull;
}

/** An ellipse as a conic: inside where a x^2 + b xy + c y^2 + d x + e y + f < 0, x and y relative to `origin`. */
struct Ellipse
{
  Point                 origin;
  std::array<double, 6> coefficients;

  bool
  Contains(const Point & p) const
  {
    const double x = p[0] - origin[0], y = p[1] - origin[1];
    const auto & k = coefficients;
    return k[0] * x * x + k[1] * x * y + k[2] * y * y + k[3] * x + k[4] * y + k[5] < 0.0;
  }

  /** The area (in the points' units), from the conic's invariants. */
  double
  Area() const
  {
    const auto & k = coefficients;
    const double det = 4.0 * k[0] * k[2] - k[1] * k[1];
    // The conic's value at its centre, which is negative inside.
    const double cx = (k[1] * k[4] - 2.0 * k[2] * k[3]) / det, cy = (k[1] * k[3] - 2.0 * k[0] * k[4]) / det;
    const double centre = k[0] * cx * cx + k[1] * cx * cy + k[2] * cy * cy + k[3] * cx + k[4] * cy + k[5];
    return 2.0 * 3.14159265358979323846 * -centre / std::sqrt(det);
  }
};

/** The ellipse nearest the points in the algebraic least-squares sense, constrained to be an ellipse
 * (4ac - b^2 = 1); none where the points do not determine one (fewer than 6, or on a line). */
inline std::optional<Ellipse>
FitEllipse(const std::vector<Point> & points)
{
  if (points.size() < 6)
  {
    return std::nullopt;
  }
  Ellipse fit;
  fit.origin = { 0.0, 0.0 };
  for (const auto & p : points)
  {
    fit.origin[0] += p[0] / static_cast<double>(points.size());
    fit.origin[1] += p[1] / static_cast<double>(points.size());
  }
  // Halir and Flusser's split of the design matrix into its quadratic and linear parts.
  Eigen::MatrixXd quadratic(points.size(), 3), linear(points.size(), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const double x = points[i][0] - fit.origin[0], y = points[i][1] - fit.origin[1];
    quadratic.row(static_cast<Eigen::Index>(i)) << x * x, x * y, y * y;
    linear.row(static_cast<Eigen::Index>(i)) << x, y, 1.0;
  }
  const Eigen::Matrix3d                   s1 = quadratic.transpose() * quadratic;
  const Eigen::Matrix3d                   s2 = quadratic.transpose() * linear;
  const Eigen::Matrix3d                   s3 = linear.transpose() * linear;
  const Eigen::FullPivLU<Eigen::Matrix3d> s3Solver(s3);
  if (!s3Solver.isInvertible())
  {
    return std::nullopt;
  }
  const Eigen::Matrix3d t = -s3Solver.solve(s2.transpose());
  Eigen::Matrix3d       m = s1 + s2 * t;
  // Multiplied by the inverse of the constraint's matrix [[0 0 2] [0 -1 0] [2 0 0]].
  m = (Eigen::Matrix3d() << m.row(2) / 2.0, -m.row(1), m.row(0) / 2.0).finished();
  const Eigen::EigenSolver<Eigen::Matrix3d> solver(m);
  if (solver.info() != Eigen::Success)
  {
    return std::nullopt;
  }
  for (int i = 0; i < 3; ++i)
  {
    const Eigen::Vector3d a = solver.eigenvectors().col(i).real();
    if (std::abs(solver.eigenvalues()[i].imag()) > 1e-12 || 4.0 * a[0] * a[2] - a[1] * a[1] <= 0.0)
    {
      continue;
    }
    const Eigen::Vector3d b = t * a;
    fit.coefficients = { a[0], a[1], a[2], b[0], b[1], b[2] };
    // Far from an ellipse the conic has the sign of a: with a > 0 the inside is negative, and the area positive
    // where the ellipse is real (its value at the centre below 0).
    if (a[0] < 0.0)
    {
      for (double & k : fit.coefficients)
      {
        k = -k;
      }
    }
    if (fit.Area() > 0.0)
    {
      return fit;
    }
  }
  return std::nullopt;
}

/** The pixel centres set in one slice of the mask. */
inline std::vector<Point>
SlicePixels(const MaskType * mask, const ImageRegion<3> & slice)
{
  std::vector<Point> points;
  for (ImageRegionConstIteratorWithIndex<MaskType> it(mask, slice); !it.IsAtEnd(); ++it)
  {
    if (it.Get())
    {
      points.push_back({ static_cast<double>(it.GetIndex()[0]), static_cast<double>(it.GetIndex()[1]) });
    }
  }
  return points;
}

/** Calls visit(slice region) for each slice of the mask's largest region. */
template <typename TVisit>
void
ForEachSlice(const MaskType * mask, TVisit visit)
{
  const auto region = mask->GetLargestPossibleRegion();
  for (IndexValueType z = region.GetIndex(2); z < region.GetIndex(2) + static_cast<IndexValueType>(region.GetSize(2));
       ++z)
  {
    auto slice = region;
    slice.SetIndex(2, z);
    slice.SetSize(2, 1);
    visit(slice);
  }
}

/** Each slice's mask replaced by its convex hull (pixel centres on or inside the hull of the slice's pixel
 * centres): papillary muscles and trabeculae that touch the wall lie in the concavities. */
inline void
FillConvexHullPerSlice(MaskType * mask)
{
  ForEachSlice(mask, [mask](const ImageRegion<3> & slice) {
    const auto hull = ConvexHull(SlicePixels(mask, slice));
    if (hull.size() < 3)
    {
      return; // the pixels lie on one line: already their own hull
    }
    for (ImageRegionIteratorWithIndex<MaskType> it(mask, slice); !it.IsAtEnd(); ++it)
    {
      const Point p{ static_cast<double>(it.GetIndex()[0]), static_cast<double>(it.GetIndex()[1]) };
      bool        inside = true;
      for (std::size_t e = 0; e < hull.size() && inside; ++e)
      {
        inside = Cross(hull[e], hull[(e + 1) % hull.size()], p) >= -1e-9;
      }
      if (inside)
      {
        it.Set(1);
      }
    }
  });
}

/** Each slice's (convex) mask joined with the ellipse fitted to the corners of its outline's convex hull, where
 * the mask is flattened: it holds less than `flattenedShare` of the pixel centres inside that ellipse. Never where
 * `barrier` is set. Where papillary muscles and trabeculae flatten the blood between the places it touches the
 * compact wall (at end-systole a round cavity's blood can be a triangle), the hull's corners are those places,
 * and the ellipse through them is the compact wall's curve, which the experts draw. Where the blood is rounded,
 * its hull has corners all around, the ellipse is its own outline and the slice is left as it is (it holds 0.9
 * and more of it: a disc, or a flatter septum). The outline is the pixels' edges (their edge midpoints). A slice
 * that holds less than half of its fit is no ellipse either, and is left too. */
inline void
JoinHullEllipsePerSlice(MaskType * mask, const MaskType * barrier, double flattenedShare)
{
  ForEachSlice(mask, [mask, barrier, flattenedShare](const ImageRegion<3> & slice) {
    const auto pixels = SlicePixels(mask, slice);
    if (pixels.size() < 6)
    {
      return;
    }
    std::vector<Point> edges;
    edges.reserve(4 * pixels.size());
    for (const auto & p : pixels)
    {
      edges.push_back({ p[0] - 0.5, p[1] });
      edges.push_back({ p[0] + 0.5, p[1] });
      edges.push_back({ p[0], p[1] - 0.5 });
      edges.push_back({ p[0], p[1] + 0.5 });
    }
    const auto ellipse = FitEllipse(ConvexHull(std::move(edges)));
    if (!ellipse)
    {
      return;
    }
    // The share counts pixel centres on both sides: the fit runs along the pixels' outer edges, so against its
    // area a small disc (a few pixels across, the apex) would look flattened by its own pixelation.
    double inside = 0.0;
    for (ImageRegionConstIteratorWithIndex<MaskType> it(mask, slice); !it.IsAtEnd(); ++it)
    {
      inside +=
        ellipse->Contains({ static_cast<double>(it.GetIndex()[0]), static_cast<double>(it.GetIndex()[1]) }) ? 1.0 : 0.0;
    }
    const double share = inside > 0.0 ? static_cast<double>(pixels.size()) / inside : 1.0;
    if (share >= flattenedShare || share < 0.5)
    {
      return;
    }
    ImageRegionConstIteratorWithIndex<MaskType> b(barrier, slice);
    for (ImageRegionIteratorWithIndex<MaskType> it(mask, slice); !it.IsAtEnd(); ++it, ++b)
    {
      if (!it.Get() && !b.Get() &&
          ellipse->Contains({ static_cast<double>(it.GetIndex()[0]), static_cast<double>(it.GetIndex()[1]) }))
      {
        it.Set(1);
      }
    }
  });
}
} // namespace SliceShapeCompletion
} // end namespace itk

#endif
