/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkPhysicalBox_h
#define itkPhysicalBox_h

#include "itkPoint.h"
#include "itkMacro.h"

#include <algorithm>
#include <ostream>

namespace itk {
/** \class PhysicalBox
 * \brief An axis-aligned box in physical space (mm, ITK's LPS), given by its lower and upper corners.
 *
 * This is the user's bounding box around the chamber (the paper's only input besides the step
 * threshold), and the box the phantom gives as ground truth.
 * \ingroup DynamicSurface
 */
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
