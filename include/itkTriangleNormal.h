/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkTriangleNormal_h
#define itkTriangleNormal_h

#include "itkVector.h"

namespace itk {
/** The normal of the triangle (a, b, c) by the right-hand rule, not normalised: its length is twice the
 * triangle's area, so that a sum over a vertex's triangles weighs each by its area. The remesher (flips, collapses,
 * relaxation) and the tracker's repair of turned triangles share it.
 * \ingroup DynamicSurface
 */
template <typename TPoint>
Vector<double, 3>
TriangleNormal(const TPoint & a, const TPoint & b, const TPoint & c)
{
  Vector<double, 3> u, v;
  for (unsigned int d = 0; d < 3; ++d)
  {
    u[d] = b[d] - a[d];
    v[d] = c[d] - a[d];
  }
  return CrossProduct(u, v);
}
} // end namespace itk

#endif
