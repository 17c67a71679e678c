/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkMeshBeyondBloodPool_h
#define itkMeshBeyondBloodPool_h

#include "itkBloodPoolSliceDistance.h"
#include <ostream>
#include <string>

namespace itk {
/** \class MeshBeyondBloodPool
 * \brief How far a frame's mesh lies outside the blood pool it was reconstructed from (mm, in-plane).
 *
 * The mesh of a frame should lie on its pool's boundary. A mesh that folded or took another surface puts
 * pieces of itself outside the pool, in the wall or a neighbour, while its volume may still look right
 * (SC-HF-I-1 with slice enrichment: a tangle in the septum, the volume within 25% of the pool's). This
 * measures that, per vertex: its in-plane distance to the pool (BloodPoolSliceDistance: in the slice that holds
 * it, or the next one towards it when that is nearer; 0 inside the pool, infinite over a slice beyond it).
 * The pool is a 4-D mask (x, y, z, t; non-zero inside), z the slice axis, as SeededBloodPoolImageFilter
 * writes it. areaShare is the share of the mesh's area whose triangles lie, on the mean of their three
 * vertices, more than the tolerance outside the pool; maximum the largest vertex distance; firstSlice and
 * lastSlice the slices that area lies over (the nearest to each such triangle's centroid, the image's index on the
 * pool's third axis; past the stack's ends where it lies beyond them), so that a look can go to where the surface
 * left the pool.
 * \ingroup DynamicSurface
 */
struct MeshBeyondBloodPool
{
  double tolerance{ 0.0 }; // mm
  double maximum{ 0.0 };   // mm
  double areaShare{ 0.0 }; // of the mesh's area, beyond the tolerance
  long   firstSlice{ 0 };  // lastSlice < firstSlice: no area beyond the tolerance
  long   lastSlice{ -1 };

  /** Whether any area lies beyond the tolerance, and so firstSlice and lastSlice say where. */
  bool
  LiesOverSlices() const
  {
    return lastSlice >= firstSlice;
  }

  /** "slice k" or "slices a to b" (not "a-b": a range below the stack reads "-1 to 14"), as the warnings and the
   * report say them; empty where no area lies beyond. */
  std::string
  Slices() const
  {
    if (!LiesOverSlices())
    {
      return {};
    }
    return firstSlice == lastSlice ? "slice " + std::to_string(firstSlice)
                                   : "slices " + std::to_string(firstSlice) + " to " + std::to_string(lastSlice);
  }

  /** Against a frame's pool distance already made (Update() called). */
  template <typename TMesh>
  static MeshBeyondBloodPool
  Compute(const TMesh * mesh, const BloodPoolSliceDistance * pool, double tolerance);

  template <typename TMesh>
  static MeshBeyondBloodPool
  Compute(const TMesh * mesh, const BloodPoolSliceDistance::PoolImageType * pool, unsigned int frame, double tolerance);
};

inline std::ostream &
operator<<(std::ostream & os, const MeshBeyondBloodPool & m)
{
  os << 100.0 * m.areaShare << "% of the area more than " << m.tolerance << " mm outside the pool, at most "
     << m.maximum << " mm";
  if (m.LiesOverSlices())
  {
    os << ", over " << m.Slices();
  }
  return os;
}
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkMeshBeyondBloodPool.hxx"
#endif

#endif
