/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolSliceDistance_h
#define itkBloodPoolSliceDistance_h

#include "itkContinuousIndex.h"
#include "itkImage.h"
#include "itkObject.h"
#include "itkObjectFactory.h"
#include "itkPoint.h"

#include <vector>

namespace itk {
/** \class BloodPoolSliceDistance
 * \brief How far a point lies outside one frame's blood pool, in-plane (mm), and the way back to it.
 *
 * A short-axis stack is a pile of thick slices: between two slices the surface passes from one slice's pool
 * outline to the next's, so the distance that says whether a point lies on the pool is the in-plane one, to
 * the nearest pool pixel's centre in the slice that holds the point, or in the next slice towards it when that
 * is nearer; 0 inside the pool. Beyond the stack's first and last slices the nearest slice is taken (the
 * surface closes there over the pool); a slice without pool is infinitely far. The slices' distances come
 * from ITK's signed Maurer distance map of each slice's pool (image spacing), bilinear between pixel centres;
 * a point past the slice's edge adds its distance to the edge.
 *
 * PullTowardsPool moves a point in-plane, down that distance, to the pool's outline: what the tracking uses
 * to bring a surface that stayed where the pool had been back onto the pool.
 *
 * The pool is a 4-D mask (x, y, z, t; non-zero inside), z the slice axis, as SeededBloodPoolImageFilter
 * writes it. SetPool and SetFrame, then Update(); Evaluate and PullTowardsPool are const and may be called
 * from several threads at once.
 * \sa MeshBeyondBloodPool, DynamicSurfaceTrackingFilter
 * \ingroup DynamicSurface
 */
class BloodPoolSliceDistance : public Object
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(BloodPoolSliceDistance);
  using Self = BloodPoolSliceDistance;
  using Superclass = Object;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;
  itkNewMacro(Self);
  itkTypeMacro(BloodPoolSliceDistance, Object);

  using PoolImageType = Image<unsigned char, 4>;
  using PointType = Point<double, 3>;

  /** The pool's mask. Required. */
  itkSetConstObjectMacro(Pool, PoolImageType);
  itkGetConstObjectMacro(Pool, PoolImageType);
  /** The frame whose pool is measured against. Default 0. */
  itkSetMacro(Frame, unsigned int);
  itkGetConstMacro(Frame, unsigned int);

  /** Computes the frame's slice distance maps; throws where the pool is missing or the frame outside it. */
  void
  Update();

  /** The in-plane distance (mm) from the point to the frame's pool; 0 inside, infinite beyond a slice
   * without pool. */
  double
  Evaluate(const PointType & point) const;

  /** The point moved in-plane, in the slice that is nearest in Evaluate's sense, until it lies on the pool's
   * outline (within a tenth of a pixel); a point over a slice beyond the pool's last is first moved along the
   * slice axis to the pool's end face (just inside half a slice past its last slice), then in-plane. A point on
   * or inside the pool, or a frame without pool, gives the point as it is. */
  PointType
  PullTowardsPool(const PointType & point) const;

  /** The point's place along the pool's slice axis: its continuous index on the image's third axis (slice k's
   * centre at k; past the stack's ends beyond them). The image's index, not counted from the pool region's first
   * slice as HoldsPool and SignedDistanceAt count: the two agree where the pool covers the whole image, as the
   * tracking's does. */
  double
  SliceCoordinate(const PointType & point) const;

  /** Whether slice k (counted from the pool's first) holds pool in the frame; false outside the stack. */
  bool
  HoldsPool(long slice) const;

  /** The signed in-plane distance (mm; negative inside, zero on the pool's boundary pixels' centres) at pixel
   * (i, j) of slice k, all counted from the pool region's index; infinite in a slice without pool. */
  double
  SignedDistanceAt(long slice, long i, long j) const;

protected:
  BloodPoolSliceDistance() = default;
  ~BloodPoolSliceDistance() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

private:
  using DistanceImageType = Image<float, 2>;
  struct Location
  {
    double ci{ 0.0 }; // continuous pixel coordinates, relative to the region's index
    double cj{ 0.0 };
    double ck{ 0.0 };
    long   slice{ 0 }; // the slice whose distance is the point's (the nearer of two)
    double distance{ 0.0 };
  };
  ContinuousIndex<double, 4>
  ContinuousIndexOf(const PointType & point) const;
  Location
  Locate(const PointType & point) const;
  // The signed distance in one slice (negative inside) and its gradient per pixel step, bilinear.
  double
  InSlice(long slice, double ci, double cj, double * gradientI = nullptr, double * gradientJ = nullptr) const;

  PoolImageType::ConstPointer             m_Pool;
  unsigned int                            m_Frame{ 0 };
  std::vector<DistanceImageType::Pointer> m_Slices;
  long                                    m_SizeI{ 0 };
  long                                    m_SizeJ{ 0 };
  double                                  m_SpacingI{ 1.0 };
  double                                  m_SpacingJ{ 1.0 };
  PoolImageType::PointType                m_FramePoint;
};
} // end namespace itk

#endif
