/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkSliceShadingPlane_h
#define itkSliceShadingPlane_h

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>

namespace itk {
/** \class SliceShadingPlane
 * \brief A receive coil's shading across one slice: a plane fitted by least squares to the blood's grey values,
 * v = a + b x + c y (x, y the pixel index), and the gain it implies.
 *
 * A coil scales blood and wall alike, so a level that separates them scales with the plane. But the blood's grey
 * values vary for other reasons too (inflow, slow flow by the wall, trabeculae), which the wall does not share:
 * Gain() follows the plane only as far as it explains the blood's variance, 1 + R^2 (plane / mean - 1). Where the
 * coil dominates (SC-HF-I-2: R^2 0.4-0.55 in its mid slices), the level follows it; where it is a small part of
 * the variance, the level stays near the slice's. 1 everywhere until Solve() has at least MinimumVoxels whose
 * positions span a plane; clamped to [MinimumGain, MaximumGain].
 *
 * \ingroup DynamicSurface
 */
class SliceShadingPlane
{
public:
  static constexpr double MinimumVoxels = 30.0;
  static constexpr double MinimumGain = 0.5;
  static constexpr double MaximumGain = 2.0;

  void
  Add(double x, double y, double value)
  {
    const std::array<double, 10> terms{ 1.0, x, y, x * x, x * y, y * y, value, x * value, y * value, value * value };
    for (std::size_t k = 0; k < terms.size(); ++k)
    {
      m_Sums[k] += terms[k];
    }
    m_Lower = { std::min(m_Lower[0], x), std::min(m_Lower[1], y) };
    m_Upper = { std::max(m_Upper[0], x), std::max(m_Upper[1], y) };
  }

  void
  Solve()
  {
    m_Solved = false;
    const double n = m_Sums[0];
    if (n < MinimumVoxels)
    {
      return;
    }
    // Moments about the mean keep the 2 x 2 system well conditioned.
    const double mx = m_Sums[1] / n, my = m_Sums[2] / n, mv = m_Sums[6] / n;
    const double sxx = m_Sums[3] / n - mx * mx, sxy = m_Sums[4] / n - mx * my, syy = m_Sums[5] / n - my * my;
    const double sxv = m_Sums[7] / n - mx * mv, syv = m_Sums[8] / n - my * mv, svv = m_Sums[9] / n - mv * mv;
    const double det = sxx * syy - sxy * sxy;
    // Uniform blood (a drawn image) leaves svv at rounding's size: no shading to follow.
    if (!(det > 1e-9) || !(mv > 0.0) || !(svv > 1e-9 * mv * mv))
    {
      return;
    }
    m_SlopeX = (syy * sxv - sxy * syv) / det;
    m_SlopeY = (sxx * syv - sxy * sxv) / det;
    m_Offset = mv - m_SlopeX * mx - m_SlopeY * my;
    m_Mean = mv;
    m_ExplainedShare = std::clamp((m_SlopeX * sxv + m_SlopeY * syv) / svv, 0.0, 1.0);
    m_Solved = true;
  }

  bool
  IsSolved() const
  {
    return m_Solved;
  }

  /** R^2: the share of the blood's grey-value variance the plane explains. */
  double
  GetExplainedShare() const
  {
    return m_ExplainedShare;
  }

  double
  Gain(double x, double y) const
  {
    if (!m_Solved)
    {
      return 1.0;
    }
    const double plane = (m_Offset + m_SlopeX * x + m_SlopeY * y) / m_Mean;
    return std::clamp(1.0 + m_ExplainedShare * (plane - 1.0), MinimumGain, MaximumGain);
  }

  /** The lowest and highest gain over the fitted voxels' extent (a plane's extremes lie at its corners). */
  std::array<double, 2>
  GainRange() const
  {
    if (!m_Solved)
    {
      return { 1.0, 1.0 };
    }
    const std::array<double, 4> corners{ Gain(m_Lower[0], m_Lower[1]),
                                         Gain(m_Lower[0], m_Upper[1]),
                                         Gain(m_Upper[0], m_Lower[1]),
                                         Gain(m_Upper[0], m_Upper[1]) };
    return { *std::min_element(corners.begin(), corners.end()), *std::max_element(corners.begin(), corners.end()) };
  }

private:
  std::array<double, 10> m_Sums{}; // n, x, y, xx, xy, yy, v, xv, yv, vv
  std::array<double, 2>  m_Lower{ std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
  std::array<double, 2>  m_Upper{ std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest() };
  double                 m_Offset{ 0.0 };
  double                 m_SlopeX{ 0.0 };
  double                 m_SlopeY{ 0.0 };
  double                 m_Mean{ 1.0 };
  double                 m_ExplainedShare{ 0.0 };
  bool                   m_Solved{ false };
};
} // namespace itk

#endif
