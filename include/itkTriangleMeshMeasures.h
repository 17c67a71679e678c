/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkTriangleMeshMeasures_h
#define itkTriangleMeshMeasures_h

#include "itkIntTypes.h"

#include <ostream>

namespace itk {
/** \class TriangleMeshMeasures
 * \brief Volume, area and topology of a triangle mesh (itk::Mesh or itk::QuadEdgeMesh, 3-D points).
 *
 * The topology counts what makes a mesh a closed, consistently oriented 2-manifold: an undirected
 * edge must have exactly two triangles, which use it in opposite directions, and a point's triangles must form
 * one fan. Volume is signed
 * (divergence theorem), positive for outward-facing triangles.
 * \ingroup DynamicSurface
 */
struct TriangleMeshMeasures
{
  SizeValueType numberOfPoints{ 0 }; // points referenced by at least one triangle
  SizeValueType numberOfTriangles{ 0 };
  SizeValueType numberOfEdges{ 0 };
  SizeValueType boundaryEdges{ 0 };       // edges with one triangle
  SizeValueType nonManifoldEdges{ 0 };    // edges with three or more triangles
  SizeValueType misorientedEdges{ 0 };    // two-triangle edges used twice in the same direction
  SizeValueType nonManifoldPoints{ 0 };   // points whose triangles form more than one fan (a pinch)
  SizeValueType degenerateTriangles{ 0 }; // a repeated vertex or zero area
  SizeValueType smallAngleTriangles{ 0 }; // smallest angle below 20 degrees
  SizeValueType valenceSixPoints{ 0 };    // points with six edges
  double        signedVolume{ 0.0 };      // mm^3
  double        area{ 0.0 };              // mm^2
  double        meanEdgeLength{ 0.0 };    // mm

  /** V - E + F over the referenced points; 2 for a closed surface of genus 0. */
  long long
  EulerCharacteristic() const
  {
    return static_cast<long long>(numberOfPoints) - static_cast<long long>(numberOfEdges) +
           static_cast<long long>(numberOfTriangles);
  }

  /** Share of triangles whose smallest angle is below 20 degrees. */
  double
  SmallAngleFraction() const
  {
    return numberOfTriangles > 0 ? static_cast<double>(smallAngleTriangles) / numberOfTriangles : 0.0;
  }
  /** Share of points of valence 6. */
  double
  ValenceSixFraction() const
  {
    return numberOfPoints > 0 ? static_cast<double>(valenceSixPoints) / numberOfPoints : 0.0;
  }

  /** Closed, 2-manifold at every edge and every point, consistently oriented, with no degenerate triangle. A point
   * where two fans of triangles touch (edges all shared by two) is no manifold: ITK's QuadEdgeMesh cannot hold it
   * (AddFace asserts in a debug build, and leaves an edge out of the point's ring in a release one). */
  bool
  IsClosedOrientedManifold() const
  {
    return numberOfTriangles > 0 && boundaryEdges == 0 && nonManifoldEdges == 0 && misorientedEdges == 0 &&
           nonManifoldPoints == 0 && degenerateTriangles == 0;
  }

  template <typename TMesh>
  static TriangleMeshMeasures
  Compute(const TMesh * mesh);
};

} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkTriangleMeshMeasures.hxx"
#endif

#endif
