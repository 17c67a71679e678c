/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolSectorLevels_h
#define itkBloodPoolSectorLevels_h

#include "itkInPlaceQuantile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace itk {
/** \class BloodPoolSectorLevels
 * \brief Where one slice's cavity ends, sector by sector around its pool: WallFraction of the way from the wall's
 * grey level up to the blood's, both measured in the sector.
 *
 * A receive coil brightens the side of a slice nearer to it, and not as a plane: on Sunnybrook SC-HF-I-1's mid
 * slices the blood next to the wall lies at 350-390 on the coil's side and at 120-150 on the far side. A level
 * from the slice's medians then lies in the far side's blood, and the cavity ends short of the wall there, where
 * the experts' contour runs along the foot of the blood's descent into the compact wall. Per sector (angles about
 * the pool's centroid), the blood's level is the median of the pool's voxels in it and the wall's the median of
 * the ring's; a voxel's level is interpolated in angle between the two nearest sectors' centres. A sector with
 * fewer than minimumVoxels of either keeps the slice's level.
 *
 * Add every voxel of the pool (AddBlood) and of the ring (AddWall), then Finish; Level is valid after Finish.
 * \sa SeededBloodPoolImageFilter
 * \ingroup DynamicSurface
 */
class BloodPoolSectorLevels
{
public:
  /** sectors >= 1. */
  explicit BloodPoolSectorLevels(unsigned int sectors)
      : m_Level(std::max(1u, sectors), 0.0)
  {
  }

  /** A voxel of the pool, or of the ring, at (x, y) in index space. */
  void
  AddBlood(double x, double y, float value)
  {
    m_BloodSamples.push_back({ x, y, value });
  }
  void
  AddWall(double x, double y, float value)
  {
    m_WallSamples.push_back({ x, y, value });
  }

  /** The sectors about the pool's centroid (the blood's voxels'), and each one's level, wall + wallFraction (blood -
   * wall), or sliceLevel where the sector holds too few voxels. */
  void
  Finish(double wallFraction, double sliceLevel, std::size_t minimumVoxels)
  {
    double sumX = 0.0, sumY = 0.0;
    for (const auto & sample : m_BloodSamples)
    {
      sumX += sample.x;
      sumY += sample.y;
    }
    const double count = std::max<double>(1.0, static_cast<double>(m_BloodSamples.size()));
    m_CentreX = sumX / count;
    m_CentreY = sumY / count;
    std::vector<std::vector<float>> blood(m_Level.size()), wall(m_Level.size());
    for (const auto & sample : m_BloodSamples)
    {
      blood[this->Sector(sample.x, sample.y)].push_back(sample.value);
    }
    for (const auto & sample : m_WallSamples)
    {
      wall[this->Sector(sample.x, sample.y)].push_back(sample.value);
    }
    for (std::size_t s = 0; s < m_Level.size(); ++s)
    {
      if (blood[s].size() < std::max<std::size_t>(1, minimumVoxels) ||
          wall[s].size() < std::max<std::size_t>(1, minimumVoxels))
      {
        m_Level[s] = sliceLevel;
        continue;
      }
      const double bloodLevel = MedianInPlace(blood[s]), wallLevel = MedianInPlace(wall[s]);
      m_Level[s] = wallLevel + wallFraction * std::max(0.0, bloodLevel - wallLevel);
    }
  }

  /** The slice's own level, wall + wallFraction (blood - wall) from the medians of all its pool's and ring's
   * voxels; infinity where either holds none. Valid before Finish, which takes it for sectors with too few. */
  double
  SliceLevel(double wallFraction) const
  {
    if (m_BloodSamples.empty() || m_WallSamples.empty())
    {
      return std::numeric_limits<double>::infinity();
    }
    auto         blood = Values(m_BloodSamples), wall = Values(m_WallSamples);
    const double bloodLevel = MedianInPlace(blood), wallLevel = MedianInPlace(wall);
    return wallLevel + wallFraction * std::max(0.0, bloodLevel - wallLevel);
  }

  /** The level at (x, y), index space: linear in angle between the two nearest sectors' centres. */
  double
  Level(double x, double y) const
  {
    const auto   n = static_cast<double>(m_Level.size());
    const double position = this->Turns(x, y) * n - 0.5; // 0 at the first sector's centre
    const double below = std::floor(position);
    const double weight = position - below;
    const auto   wrap = [&](double s) { return static_cast<std::size_t>(std::fmod(s + n, n)); };
    return (1.0 - weight) * m_Level[wrap(below)] + weight * m_Level[wrap(below + 1.0)];
  }

  unsigned int
  GetNumberOfSectors() const
  {
    return static_cast<unsigned int>(m_Level.size());
  }

private:
  struct Sample
  {
    double x, y;
    float  value;
  };

  /** The angle about the centre in turns, [0, 1). */
  double
  Turns(double x, double y) const
  {
    constexpr double twoPi = 6.283185307179586;
    const double     turns = std::atan2(y - m_CentreY, x - m_CentreX) / twoPi;
    return turns < 0.0 ? turns + 1.0 : turns;
  }
  std::size_t
  Sector(double x, double y) const
  {
    return std::min(m_Level.size() - 1,
                    static_cast<std::size_t>(this->Turns(x, y) * static_cast<double>(m_Level.size())));
  }
  static std::vector<float>
  Values(const std::vector<Sample> & samples)
  {
    std::vector<float> values(samples.size());
    std::transform(samples.begin(), samples.end(), values.begin(), [](const Sample & s) { return s.value; });
    return values;
  }
  std::vector<Sample> m_BloodSamples;
  std::vector<Sample> m_WallSamples;
  double              m_CentreX{ 0.0 };
  double              m_CentreY{ 0.0 };
  std::vector<double> m_Level;
};
} // end namespace itk

#endif
