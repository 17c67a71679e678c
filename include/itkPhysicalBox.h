/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkPhysicalBox_h
#define itkPhysicalBox_h

#include "itkMacro.h"
#include "itkIndex.h"
#include "itkNumericTraits.h"
#include "itkPoint.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

namespace itk {
/** \class PhysicalBox
 * \brief An axis-aligned box in physical space (mm, ITK's LPS), given by its lower and upper corners.
 *
 * This is the user's bounding box around the chamber (the paper's only input besides the step
 * threshold), and the box the phantom gives as ground truth.
 * \ingroup DynamicSurface
 */
class PhysicalBox;
inline std::ostream &
operator<<(std::ostream & os, const PhysicalBox & box);

class PhysicalBox
{
public:
  using PointType = Point<double, 3>;

  PhysicalBox() = default;
  PhysicalBox(const PointType & lower, const PointType & upper)
      : m_Lower(lower)
      , m_Upper(upper)
  {
  }

  /** From the six numbers X0 Y0 Z0 X1 Y1 Z1; the corners may come in any order. */
  static PhysicalBox
  FromCorners(const double x0, const double y0, const double z0, const double x1, const double y1, const double z1)
  {
    PointType    lower;
    PointType    upper;
    const double a[3] = { x0, y0, z0 };
    const double b[3] = { x1, y1, z1 };
    for (unsigned int d = 0; d < 3; ++d)
    {
      lower[d] = std::min(a[d], b[d]);
      upper[d] = std::max(a[d], b[d]);
    }
    return PhysicalBox(lower, upper);
  }

  const PointType &
  GetLower() const
  {
    return m_Lower;
  }
  const PointType &
  GetUpper() const
  {
    return m_Upper;
  }

  /** True when the box has no volume (an upper corner not above the lower one on some axis). */
  bool
  IsEmpty() const
  {
    for (unsigned int d = 0; d < 3; ++d)
    {
      if (!(m_Upper[d] > m_Lower[d]))
      {
        return true;
      }
    }
    return false;
  }

  bool
  Contains(const PointType & p) const
  {
    for (unsigned int d = 0; d < 3; ++d)
    {
      if (p[d] < m_Lower[d] || p[d] > m_Upper[d])
      {
        return false;
      }
    }
    return true;
  }

  double
  GetVolume() const
  {
    if (this->IsEmpty())
    {
      return 0.0;
    }
    return (m_Upper[0] - m_Lower[0]) * (m_Upper[1] - m_Lower[1]) * (m_Upper[2] - m_Lower[2]);
  }

  PointType
  GetCenter() const
  {
    PointType c;
    for (unsigned int d = 0; d < 3; ++d)
    {
      c[d] = 0.5 * (m_Lower[d] + m_Upper[d]);
    }
    return c;
  }

  /** The voxels of an image (3-D or N-D whose first three axes are space) that the box covers, with
   * `padding` voxels more on each side, clipped to the image; the other axes whole. The box's corners in
   * continuous index space bound it, so an oblique image gets the region that holds the whole box.
   * Throws when the box misses the image. */
  template <typename TImage>
  typename TImage::RegionType
  ToImageRegion(const TImage * image, IndexValueType padding) const
  {
    constexpr unsigned int Dimension = TImage::ImageDimension;
    constexpr unsigned int Spatial = Dimension < 3 ? Dimension : 3;
    Index<Dimension>       lower;
    Index<Dimension>       upper;
    lower.Fill(NumericTraits<IndexValueType>::max());
    upper.Fill(NumericTraits<IndexValueType>::NonpositiveMin());
    for (unsigned int corner = 0; corner < (1u << Spatial); ++corner)
    {
      typename TImage::PointType p = image->GetOrigin();
      for (unsigned int d = 0; d < Spatial; ++d)
      {
        p[d] = (corner >> d) & 1u ? m_Upper[d] : m_Lower[d];
      }
      const auto c = image->template TransformPhysicalPointToContinuousIndex<double>(p);
      for (unsigned int d = 0; d < Spatial; ++d)
      {
        lower[d] = std::min(lower[d], static_cast<IndexValueType>(std::floor(c[d])) - padding);
        upper[d] = std::max(upper[d], static_cast<IndexValueType>(std::ceil(c[d])) + padding);
      }
    }
    const auto largest = image->GetLargestPossibleRegion();
    auto       region = largest;
    const auto first = largest.GetIndex();
    const auto last = largest.GetUpperIndex();
    for (unsigned int d = 0; d < Spatial; ++d)
    {
      const IndexValueType lo = std::max(lower[d], first[d]);
      const IndexValueType hi = std::min(upper[d], last[d]);
      if (hi < lo)
      {
        std::ostringstream message;
        message << "the bounding box " << *this << " does not overlap the image";
        throw ExceptionObject(__FILE__, __LINE__, message.str(), ITK_LOCATION);
      }
      region.SetIndex(d, lo);
      region.SetSize(d, static_cast<SizeValueType>(hi - lo + 1));
    }
    return region;
  }

private:
  PointType m_Lower{ 0.0 };
  PointType m_Upper{ 0.0 };
};

inline std::ostream &
operator<<(std::ostream & os, const PhysicalBox & box)
{
  os << "[" << box.GetLower() << " - " << box.GetUpper() << "]";
  return os;
}

} // end namespace itk

#endif
