/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkSurfaceRemesher_h
#define itkSurfaceRemesher_h

#include "itkObject.h"
#include "itkObjectFactory.h"
#include "itkQuadEdgeMesh.h"

#include <functional>

namespace itk {
/** \class SurfaceRemesher
 * \brief Keeps a closed triangle mesh on a surface and its triangles regular (the paper's 4.3).
 *
 * One round: split every edge longer than MaximumEdgeLength at its midpoint, collapse every edge shorter
 * than MinimumEdgeLength where the connectivity allows (ITK's JoinVertex Euler operator refuses what
 * would make the mesh non-manifold; a collapse that would turn a triangle over, or make an edge longer than
 * MaximumEdgeLength, is skipped); flip every edge whose flip
 * lowers the sum of (valence - 6)^2 over its four vertices, or keeps it and raises the smallest angle of the two
 * triangles (ITK's QuadEdgeMesh Euler flip; a flip that would fold the two triangles, or create an edge that exists, is
 * skipped); then tangential relaxation: each vertex moves towards the centroid of its neighbours within its tangent
 * plane (area-weighted vertex normal) and is projected back onto the surface by the Projector; where the projection
 * fails (the surface is undefined there) it takes the whole step to the centroid instead, so that the mesh spans the
 * gap as a smooth membrane rather than keeping the folds of its first shape. Relaxation is computed
 * for all vertices from the old positions at once, in parallel, so the result does not depend on the number of threads.
 * \ingroup DynamicSurface
 */
template <typename TMesh>
class SurfaceRemesher : public Object
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(SurfaceRemesher);

  using Self = SurfaceRemesher;
  using Superclass = Object;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(SurfaceRemesher, Object);

  using MeshType = TMesh;
  using PointType = typename MeshType::PointType;
  using PointIdentifier = typename MeshType::PointIdentifier;
  using QEType = typename MeshType::QEType;

  /** Moves a point onto the surface in place; returns false where it cannot (the point then stays where
   * relaxation put it). */
  using ProjectorType = std::function<bool(PointType &)>;
  void
  SetProjector(ProjectorType projector)
  {
    m_Projector = std::move(projector);
  }

  /** Rounds of flips and relaxation. Default 5. */
  itkSetMacro(NumberOfIterations, unsigned int);
  itkGetConstMacro(NumberOfIterations, unsigned int);

  /** Fraction of the way to the tangential centroid a vertex moves per round. Default 0.8, in (0, 1]. */
  itkSetClampMacro(RelaxationFactor, double, 1e-3, 1.0);
  itkGetConstMacro(RelaxationFactor, double);

  /** Edges longer than this are split at the midpoint, shorter than the minimum collapsed (mm). 0, the
   * default for both, turns the operation off. The paper takes 1.5 and 0.25 times the first mesh's mean
   * edge length. */
  itkSetMacro(MinimumEdgeLength, double);
  itkGetConstMacro(MinimumEdgeLength, double);
  itkSetMacro(MaximumEdgeLength, double);
  itkGetConstMacro(MaximumEdgeLength, double);

  /** Vertices made by splits get the point data NextVertexIdentifier, NextVertexIdentifier + 1, ...: the
   * persistent identifiers of a tracked mesh. */
  itkSetMacro(NextVertexIdentifier, SizeValueType);
  itkGetConstMacro(NextVertexIdentifier, SizeValueType);

  /** Work units of the parallel relaxation; 0 (the default) takes ITK's global default. The pipeline objects
   * that use a remesher pass theirs, so a caller's thread count reaches it. */
  itkSetMacro(NumberOfWorkUnits, unsigned int);
  itkGetConstMacro(NumberOfWorkUnits, unsigned int);

  /** Improves the mesh in place. */
  void
  Remesh(MeshType * mesh);

  /** After Remesh(): splits, collapses and flips done, and vertices whose last projection failed. */
  itkGetConstMacro(NumberOfSplits, SizeValueType);
  itkGetConstMacro(NumberOfCollapses, SizeValueType);
  itkGetConstMacro(NumberOfFlips, SizeValueType);
  itkGetConstMacro(NumberOfUnprojectedVertices, SizeValueType);

  /** One pass of midpoint splits of the edges longer than MaximumEdgeLength; returns how many. */
  SizeValueType
  SplitLongEdges(MeshType * mesh);
  /** One pass of collapses of the edges shorter than MinimumEdgeLength; returns how many. */
  SizeValueType
  CollapseShortEdges(MeshType * mesh) const;
  /** One pass of valence-improving flips; returns how many. */
  SizeValueType
  FlipEdges(MeshType * mesh) const;
  /** One pass of tangential relaxation and projection; returns the vertices that failed to project. */
  SizeValueType
  RelaxAndProject(MeshType * mesh) const;

protected:
  SurfaceRemesher() = default;
  ~SurfaceRemesher() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

private:
  ProjectorType m_Projector;
  unsigned int  m_NumberOfIterations{ 5 };
  double        m_RelaxationFactor{ 0.8 };
  double        m_MinimumEdgeLength{ 0.0 };
  double        m_MaximumEdgeLength{ 0.0 };
  SizeValueType m_NextVertexIdentifier{ 0 };
  unsigned int  m_NumberOfWorkUnits{ 0 };
  SizeValueType m_NumberOfSplits{ 0 };
  SizeValueType m_NumberOfCollapses{ 0 };
  SizeValueType m_NumberOfFlips{ 0 };
  SizeValueType m_NumberOfUnprojectedVertices{ 0 };
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkSurfaceRemesher.hxx"
#endif

#endif
