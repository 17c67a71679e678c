/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolSectorLevels_h
#define itkBloodPoolSectorLevels_h

#include <algorithm>
#include <cmath>
#include <cstddef>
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
  /** sectors >= 1; (centreX, centreY) the pool's centroid in index space. */
  BloodPoolSectorLevels(unsigned int sectors, double centreX, double centreY)
      : m_CentreX(centreX)
      , m_CentreY(centreY)
      , m_Blood(std::max(1u, sectors))
      , m_Wall(std::max(1u, sectors))
      , m_Level(std::max(1u, sectors), 0.0)
  {
  }

  void
  AddBlood(double x, double y, float value)
  {
    m_Blood[this->Sector(x, y)].push_back(value);
  }
  void
  AddWall(double x, double y, float value)
  {
    m_Wall[this->Sector(x, y)].push_back(value);
  }

  /** Each sector's level, wall + wallFraction (blood - wall), or sliceLevel where the sector holds too few voxels. */
  void
  Finish(double wallFraction, double sliceLevel, std::size_t minimumVoxels)
  {
    for (std::size_t s = 0; s < m_Level.size(); ++s)
    {
      if (m_Blood[s].size() < std::max<std::size_t>(1, minimumVoxels) ||
          m_Wall[s].size() < std::max<std::size_t>(1, minimumVoxels))
      {
        m_Level[s] = sliceLevel;
        continue;
      }
      const double blood = Median(m_Blood[s]), wall = Median(m_Wall[s]);
      m_Level[s] = wall + wallFraction * std::max(0.0, blood - wall);
    }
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
  static double
  Median(std::vector<float> & values)
  {
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return static_cast<double>(*middle);
  }

  double                          m_CentreX;
  double                          m_CentreY;
  std::vector<std::vector<float>> m_Blood;
  std::vector<std::vector<float>> m_Wall;
  std::vector<double>             m_Level;
};
} // end namespace itk

#endif
