/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkPhysicalBox_h
#define itkPhysicalBox_h

#include "itkMacro.h"
#include "itkContinuousIndex.h"
#include "itkIndex.h"
#include "itkMatrix.h"
#include "itkNumericTraits.h"
#include "itkPoint.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

namespace itk {
/** \class PhysicalBox
 * \brief A box in physical space (mm, ITK's LPS): its lower and upper corners along its own axes.
 *
 * This is the user's bounding box around the chamber (the paper's only input besides the step
 * threshold), and the box the phantom gives as ground truth. By default its axes are LPS's; a box may
 * also be oriented (SetDirection: the columns are its axes in LPS), so that a box drawn in the voxels of
 * an oblique study (FromImageIndices) holds just those voxels. Lower and upper are then coordinates
 * along the box's axes: q = Direction^T p.
 * \ingroup DynamicSurface
 */
class PhysicalBox;
inline std::ostream &
operator<<(std::ostream & os, const PhysicalBox & box);

class PhysicalBox
{
public:
  using PointType = Point<double, 3>;
  using DirectionType = Matrix<double, 3, 3>;

  PhysicalBox() { m_Direction.SetIdentity(); }
  PhysicalBox(const PointType & lower, const PointType & upper)
      : m_Lower(lower)
      , m_Upper(upper)
  {
    m_Direction.SetIdentity();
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

  /** The box of the voxels I0..I1 (corners included) of an image's first three axes, oriented along the
   * image's axes: its faces through the end voxels' centres (a millionth of a voxel beyond). */
  template <typename TImage>
  static PhysicalBox
  FromImageIndices(const TImage * image, const double lowerIndex[3], const double upperIndex[3])
  {
    PhysicalBox box;
    for (unsigned int r = 0; r < 3; ++r)
    {
      for (unsigned int c = 0; c < 3; ++c)
      {
        box.m_Direction[r][c] = image->GetDirection()[r][c];
      }
    }
    PointType lower, upper;
    lower.Fill(NumericTraits<double>::max());
    upper.Fill(NumericTraits<double>::NonpositiveMin());
    for (unsigned int corner = 0; corner < 8; ++corner)
    {
      typename TImage::IndexType index;
      index.Fill(0);
      for (unsigned int d = 0; d < 3; ++d)
      {
        index[d] = static_cast<IndexValueType>(std::lround((corner >> d) & 1u ? upperIndex[d] : lowerIndex[d]));
      }
      typename TImage::PointType p;
      image->TransformIndexToPhysicalPoint(index, p);
      PointType spatial;
      for (unsigned int d = 0; d < 3; ++d)
      {
        spatial[d] = p[d];
      }
      const PointType q = box.ToBoxFrame(spatial);
      for (unsigned int d = 0; d < 3; ++d)
      {
        lower[d] = std::min(lower[d], q[d]);
        upper[d] = std::max(upper[d], q[d]);
      }
    }
    // The end voxels' centres lie on the faces: rounding in the change of frame would leave part of each end slice
    // of an oblique image outside (Contains), so the faces are moved out by a millionth of a voxel.
    for (unsigned int d = 0; d < 3; ++d)
    {
      const double tolerance = 1e-6 * image->GetSpacing()[d];
      lower[d] -= tolerance;
      upper[d] += tolerance;
    }
    box.m_Lower = lower;
    box.m_Upper = upper;
    return box;
  }

  /** The box's axes in LPS (columns), orthonormal. Default the identity (an axis-aligned box). */
  void
  SetDirection(const DirectionType & direction)
  {
    m_Direction = direction;
  }
  const DirectionType &
  GetDirection() const
  {
    return m_Direction;
  }
  bool
  IsAxisAligned() const
  {
    DirectionType identity;
    identity.SetIdentity();
    return m_Direction == identity;
  }

  /** A point's coordinates along the box's axes, and back. */
  PointType
  ToBoxFrame(const PointType & p) const
  {
    PointType q;
    for (unsigned int c = 0; c < 3; ++c)
    {
      q[c] = m_Direction[0][c] * p[0] + m_Direction[1][c] * p[1] + m_Direction[2][c] * p[2];
    }
    return q;
  }
  PointType
  FromBoxFrame(const PointType & q) const
  {
    PointType p;
    for (unsigned int r = 0; r < 3; ++r)
    {
      p[r] = m_Direction[r][0] * q[0] + m_Direction[r][1] * q[1] + m_Direction[r][2] * q[2];
    }
    return p;
  }

  /** The box cut to the image: along the box's axes, to the range the image's voxels cover (out to their outer
   * faces, half a voxel beyond the first and last centres). Exact when the box runs along the image's axes
   * (an axis-aligned box on an axis-aligned image, or one made by FromImageIndices); for a box oblique to the
   * image it is cut to the range of the image's corners, which may still hold some space outside the image.
   * Empty where the box misses the image. */
  template <typename TImage>
  PhysicalBox
  ClippedTo(const TImage * image) const
  {
    const auto region = image->GetLargestPossibleRegion();
    PointType  lower, upper;
    lower.Fill(NumericTraits<double>::max());
    upper.Fill(NumericTraits<double>::NonpositiveMin());
    for (unsigned int corner = 0; corner < 8; ++corner)
    {
      ContinuousIndex<double, TImage::ImageDimension> index;
      index.Fill(0.0);
      for (unsigned int d = 0; d < 3; ++d)
      {
        const double first = static_cast<double>(region.GetIndex(d)) - 0.5;
        index[d] = (corner >> d) & 1u ? first + static_cast<double>(region.GetSize(d)) : first;
      }
      typename TImage::PointType p;
      image->TransformContinuousIndexToPhysicalPoint(index, p);
      PointType spatial;
      for (unsigned int d = 0; d < 3; ++d)
      {
        spatial[d] = p[d];
      }
      const PointType q = this->ToBoxFrame(spatial);
      for (unsigned int d = 0; d < 3; ++d)
      {
        lower[d] = std::min(lower[d], q[d]);
        upper[d] = std::max(upper[d], q[d]);
      }
    }
    PhysicalBox clipped = *this;
    for (unsigned int d = 0; d < 3; ++d)
    {
      clipped.m_Lower[d] = std::max(m_Lower[d], lower[d]);
      clipped.m_Upper[d] = std::min(m_Upper[d], upper[d]);
    }
    return clipped;
  }

  /** The same box with `margin` mm more on every side. */
  PhysicalBox
  Grown(double margin) const
  {
    PhysicalBox grown = *this;
    for (unsigned int d = 0; d < 3; ++d)
    {
      grown.m_Lower[d] -= margin;
      grown.m_Upper[d] += margin;
    }
    return grown;
  }

  /** Along the box's axes (LPS's for an axis-aligned box). */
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

  /** The same corners and axes (SimpleDataObjectDecorator compares what it is given with what it holds). */
  bool
  operator==(const PhysicalBox & other) const
  {
    return m_Lower == other.m_Lower && m_Upper == other.m_Upper && m_Direction == other.m_Direction;
  }
  bool
  operator!=(const PhysicalBox & other) const
  {
    return !(*this == other);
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
    const PointType q = this->ToBoxFrame(p);
    for (unsigned int d = 0; d < 3; ++d)
    {
      if (q[d] < m_Lower[d] || q[d] > m_Upper[d])
      {
        return false;
      }
    }
    return true;
  }

  /** Whether the centre of an image's voxel (a 3-D image, or a 4-D cine: its first three axes) lies in the box. */
  template <typename TImage>
  bool
  ContainsVoxel(const TImage * image, const typename TImage::IndexType & index) const
  {
    static_assert(TImage::ImageDimension >= 3, "PhysicalBox::ContainsVoxel takes images of 3 or more axes");
    typename TImage::PointType p;
    image->TransformIndexToPhysicalPoint(index, p);
    PointType spatial;
    for (unsigned int d = 0; d < 3; ++d)
    {
      spatial[d] = p[d];
    }
    return this->Contains(spatial);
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

  /** The centre in LPS. */
  PointType
  GetCenter() const
  {
    PointType c;
    for (unsigned int d = 0; d < 3; ++d)
    {
      c[d] = 0.5 * (m_Lower[d] + m_Upper[d]);
    }
    return this->FromBoxFrame(c);
  }

  /** The voxels of an image (3-D or N-D whose first three axes are space) that the box covers, with
   * `padding` voxels more on each side, clipped to the image; the other axes whole. The box's corners in
   * continuous index space bound it (a corner within a ten-thousandth of a voxel of a voxel centre taken as on it),
   * so an oblique image gets the region that holds the whole box. Throws when the box misses the image. */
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
      PointType q;
      for (unsigned int d = 0; d < 3; ++d)
      {
        q[d] = (corner >> d) & 1u ? m_Upper[d] : m_Lower[d];
      }
      const PointType            spatial = this->FromBoxFrame(q);
      typename TImage::PointType p = image->GetOrigin();
      for (unsigned int d = 0; d < Spatial; ++d)
      {
        p[d] = spatial[d];
      }
      const auto c = image->template TransformPhysicalPointToContinuousIndex<double>(p);
      // A corner within a ten-thousandth of a voxel of a voxel centre is on it (FromImageIndices' faces lie a
      // millionth beyond): the region does not take in the next slice for it.
      constexpr double onTheCentre = 1e-4;
      for (unsigned int d = 0; d < Spatial; ++d)
      {
        lower[d] = std::min(lower[d], static_cast<IndexValueType>(std::floor(c[d] + onTheCentre)) - padding);
        upper[d] = std::max(upper[d], static_cast<IndexValueType>(std::ceil(c[d] - onTheCentre)) + padding);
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
  PointType     m_Lower{ 0.0 };
  PointType     m_Upper{ 0.0 };
  DirectionType m_Direction;
};

inline std::ostream &
operator<<(std::ostream & os, const PhysicalBox & box)
{
  os << "[" << box.GetLower() << " - " << box.GetUpper() << "]";
  if (!box.IsAxisAligned())
  {
    const auto & d = box.GetDirection();
    os << " along axes (" << d[0][0] << ", " << d[1][0] << ", " << d[2][0] << "), (" << d[0][1] << ", " << d[1][1]
       << ", " << d[2][1] << "), (" << d[0][2] << ", " << d[1][2] << ", " << d[2][2] << ")";
  }
  return os;
}

} // end namespace itk

#endif
