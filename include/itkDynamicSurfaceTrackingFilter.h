/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDynamicSurfaceTrackingFilter_h
#define itkDynamicSurfaceTrackingFilter_h

#include "itkBloodPoolSliceDistance.h"
#include "itkDynamicSurfaceMesh.h"
#include "itkMeshBeyondBloodPool.h"
#include "itkFrameMeshProcessObject.h"
#include "itkWeightedLeastSquaresSurface.h"

#include <vector>

namespace itk {
/** \class DynamicSurfaceTrackingFilter
 * \brief Follows a mesh through the cardiac cycle on a 4-D WLS surface: one mesh per frame (the paper's
 * 4.2 and 4.3, and what it left for future work).
 *
 * From frame t_i to t_{i+1}, in NumberOfSubSteps steps of time: at each vertex (p, t) the hyperplane
 * H is fitted, the unit time vector projected onto it gives the direction d the surface moves in, the
 * vertex follows d to the next time, and is projected onto S restricted to that time slice. Then:
 * - a vertex whose projection found no surface (too little weight near it, where the surface moved far in one
 *   frame) is moved to the centroid of its neighbours and projected again, for a few rounds: left where the
 *   step put it, it would stand out of the surface as a spike;
 * - with a blood pool given (SetBloodPool), a vertex that lies more than PoolTolerance outside the frame's pool
 *   is pulled in-plane onto the pool's outline and projected again, and no projection is taken that would put a
 *   vertex back out there. The 4-D surface sees neighbouring frames: where the pool lets go of a region from one
 *   frame to the next (the outflow tract at the base), the surface there has no support of its own frame, its
 *   projections fail or find the neighbours' sheet, and without the pool the mesh stays where the pool had been;
 * - triangles that turned over during the step (normal against the previous frame's) are repaired by
 *   relaxing their vertices towards their neighbours and projecting again; the count is reported;
 * - SurfaceRemesher keeps the mesh regular: splits above MaximumEdgeFactor times EdgeLength (default the first
 *   mesh's mean edge), collapses below MinimumEdgeFactor (the paper's 1.5 and 0.25), valence flips, tangential
 *   relaxation, projection.
 * Every vertex carries a persistent identifier in the point data (a new vertex a new one), so a point
 * can be followed through the cycle. Output n is the mesh of frame n (an itk::Mesh, triangles facing
 * outward, point data the identifiers).
 *
 * With a periodic surface (WeightedLeastSquaresSurface::SetTemporalPeriod) the tracking goes on from
 * the last frame to the first again, and GetCycleClosureDistance() says how far, on average, each
 * original vertex ends from where it started: the drift of the tracking over one cycle. Without a periodic
 * surface the frames after the initial one are reached forward, those before it backward.
 * \ingroup DynamicSurface
 */
class DynamicSurfaceTrackingFilter : public FrameMeshProcessObject
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(DynamicSurfaceTrackingFilter);

  using Self = DynamicSurfaceTrackingFilter;
  using Superclass = FrameMeshProcessObject;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(DynamicSurfaceTrackingFilter, FrameMeshProcessObject);

  using SurfaceType = WeightedLeastSquaresSurface<double, 4>;
  using QEMeshType = DynamicSurfaceQuadEdgeMesh;

  /** The 4-D surface with its image (the number of frames comes from it): PointSetToWeightedLeastSquaresSurfaceFilter's
   * output (Update() on the tracker then brings it up to date), or one built by hand. Required. */
  itkSetInputMacro(Surface, SurfaceType);
  itkGetInputMacro(Surface, SurfaceType);

  /** The mesh of InitialFrame, e.g. WLSSurfaceMeshSource's output. Required. */
  void
  SetInitialMesh(const MeshType * mesh);
  const MeshType *
  GetInitialMesh() const;

  /** The frame of the initial mesh. Default 0. */
  itkSetMacro(InitialFrame, unsigned int);
  itkGetConstMacro(InitialFrame, unsigned int);

  /** Steps of time between two frames. Default 4, at least 1. (With 2, ACDC patient044's basal wall, which
   * moves about 3 mm in its last frame, left the surface's support: 8% of that mesh lay over 5 mm outside its
   * pool; with 4 none. On the phantom 2 and 4 give the same meshes within 0.001 mm.) */
  itkSetClampMacro(NumberOfSubSteps, unsigned int, 1, 100);
  itkGetConstMacro(NumberOfSubSteps, unsigned int);

  using PoolImageType = BloodPoolSliceDistance::PoolImageType;
  /** The blood pool the surface bounds, per frame (SeededBloodPoolImageFilter's output). Optional: without it
   * the mesh follows the surface alone. */
  itkSetConstObjectMacro(BloodPool, PoolImageType);
  itkGetConstObjectMacro(BloodPool, PoolImageType);
  /** How far (mm, in-plane) a vertex may lie outside its frame's pool before it is pulled back. Default 5: the
   * meshes that follow their pools lie within 2.7 mm of them (ACDC); where the surface stayed in the outflow
   * tract, up to 35 mm (docs/ACCURACY.md, "The mesh against its pool"). > 0. */
  itkSetClampMacro(PoolTolerance, double, 1e-3, 1e6);
  itkGetConstMacro(PoolTolerance, double);
  /** Rounds of remeshing after each frame. Default 1. */
  itkSetMacro(RemeshIterations, unsigned int);
  itkGetConstMacro(RemeshIterations, unsigned int);

  /** How far each relaxation round moves a vertex towards its tangential centroid (SurfaceRemesher).
   * Small values keep vertices closer to the material points they follow: on the phantom, 3 rounds at
   * 0.3 drift 0.76 mm over a cycle, 1 round at 0.1 drifts 0.31 mm with the same triangle quality.
   * Default 0.1, in (0, 1]. */
  itkSetClampMacro(RelaxationFactor, double, 1e-3, 1.0);
  itkGetConstMacro(RelaxationFactor, double);

  /** The edge length the remesher's limits are relative to (mm). 0 (default): the first mesh's mean edge, as the
   * paper does. A decimated first mesh is uneven (Sunnybrook SC-HF-I-1: 0.38 mm at its 10th percentile, 2.64 mm
   * at its 90th, mean 1.28 mm, aimed at 1.64 mm), and limits around its mean let every frame's mesh grow denser
   * than the first (docs/ACCURACY.md, "The tracked mesh kept at the first mesh's edge"); the edge the first mesh
   * was aimed at holds the density. */
  itkSetClampMacro(EdgeLength, double, 0.0, NumericTraits<double>::max());
  itkGetConstMacro(EdgeLength, double);

  /** Edge limits relative to EdgeLength. Defaults 0.25 and 1.5 (the paper's). */
  itkSetMacro(MinimumEdgeFactor, double);
  itkGetConstMacro(MinimumEdgeFactor, double);
  itkSetMacro(MaximumEdgeFactor, double);
  itkGetConstMacro(MaximumEdgeFactor, double);

  /** While Update() runs (read them in a ProgressEvent observer) and after it: the steps from frame to frame done
   * so far, and how many there are in all. */
  itkGetConstMacro(NumberOfTrackedSteps, unsigned int);
  itkGetConstMacro(NumberOfSteps, unsigned int);

  using Superclass::GetOutput;

  /** Per frame, after Update(): triangles that turned over in the step into it and were repaired, those
   * left turned over, and vertices whose projection failed (they keep their predicted place). */
  const std::vector<SizeValueType> &
  GetRepairedTriangles() const
  {
    return m_RepairedTriangles;
  }
  const std::vector<SizeValueType> &
  GetUnrepairedTriangles() const
  {
    return m_UnrepairedTriangles;
  }
  const std::vector<SizeValueType> &
  GetUnprojectedVertices() const
  {
    return m_UnprojectedVertices;
  }
  /** Per frame, after Update(): vertices pulled back onto the blood pool (none without a pool). */
  const std::vector<SizeValueType> &
  GetPulledVertices() const
  {
    return m_PulledVertices;
  }
  /** Per frame, after Update() with a pool: how far the surface had left the pool before it was pulled back
   * (tolerance PoolTolerance): where it had, the surface and the pool disagree, and the mesh's volume is
   * the pool's more than the surface's. Empty without a pool. */
  const std::vector<MeshBeyondBloodPool> &
  GetSurfaceBeyondPool() const
  {
    return m_SurfaceBeyondPool;
  }
  /** Mean distance (mm) between an original vertex's place after one whole cycle and its start; -1
   * where the surface is not periodic. */
  itkGetConstMacro(CycleClosureDistance, double);

protected:
  DynamicSurfaceTrackingFilter();
  ~DynamicSurfaceTrackingFilter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

  void
  GenerateOutputInformation() override;
  void
  GenerateData() override;

private:
  /** One run's state from step to step (the surface, frames, edge limits, next vertex id, the current pool). */
  struct Run;
  /** The pool's distance of `frame` (null without a pool), made when that frame is reached. */
  const BloodPoolSliceDistance *
  PoolAt(Run & run, unsigned int frame) const;
  /** One frame's step from time `from` to `to`: Advance, RelaxUnprojectedVertices, RepairTurnedTriangles, Remesh,
   * KeepOnBloodPool; records the frame's counts. */
  void
  Step(Run & run, QEMeshType * mesh, double from, double to, unsigned int frame);
  /** SurfaceRemesher's splits, collapses, flips and relaxation, each vertex projected at `to`. */
  void
  Remesh(Run & run, QEMeshType * mesh, double to, const BloodPoolSliceDistance * pool) const;
  /** Progress after `done` steps; throws ProcessAborted where an observer asked for an abort. */
  void
  FrameDone(unsigned int done);
  /** Moves every vertex from time `from` to time `to` (mm) along the surface; returns the vertices whose
   * projection failed in any sub-step (their number is the failures) and, in `unprojected`, those whose last
   * projection failed, which stay off the surface. */
  SizeValueType
  Advance(QEMeshType * mesh, double from, double to, std::vector<QEMeshType::PointIdentifier> & unprojected) const;
  /** Moves each unprojected vertex to its neighbours' centroid and projects it at `time`, for a few rounds
   * (all at once, from the places of the round before); returns how many still did not project. */
  SizeValueType
  RelaxUnprojectedVertices(QEMeshType *                             mesh,
                           std::vector<QEMeshType::PointIdentifier> unprojected,
                           double                                   time,
                           const BloodPoolSliceDistance *           pool) const;
  /** Projects `point` onto the surface at `time`; false (the point unchanged) where the projection fails or,
   * with a pool, lands more than PoolTolerance outside it. */
  bool
  Project(QEMeshType::PointType & point, double time, const BloodPoolSliceDistance * pool) const;
  /** Pulls the vertices lying more than PoolTolerance outside the pool onto it and projects them; returns how
   * many were pulled and, in `beyond`, how far the mesh lay outside before. */
  SizeValueType
  KeepOnBloodPool(QEMeshType *                   mesh,
                  const BloodPoolSliceDistance * pool,
                  double                         time,
                  MeshBeyondBloodPool &          beyond) const;
  /** Repairs triangles whose normals turned against `previous`; returns (repaired, left). */
  std::pair<SizeValueType, SizeValueType>
  RepairTurnedTriangles(QEMeshType *                           mesh,
                        const std::vector<Vector<double, 3>> & previous,
                        double                                 time,
                        const BloodPoolSliceDistance *         pool) const;

  PoolImageType::ConstPointer      m_BloodPool;
  double                           m_PoolTolerance{ 5.0 };
  std::vector<SizeValueType>       m_PulledVertices;
  std::vector<MeshBeyondBloodPool> m_SurfaceBeyondPool;
  unsigned int                     m_InitialFrame{ 0 };
  unsigned int                     m_NumberOfSubSteps{ 4 };
  unsigned int                     m_RemeshIterations{ 1 };
  double                           m_RelaxationFactor{ 0.1 };
  double                           m_EdgeLength{ 0.0 };
  double                           m_MinimumEdgeFactor{ 0.25 };
  double                           m_MaximumEdgeFactor{ 1.5 };
  std::vector<SizeValueType>       m_RepairedTriangles;
  std::vector<SizeValueType>       m_UnrepairedTriangles;
  std::vector<SizeValueType>       m_UnprojectedVertices;
  double                           m_CycleClosureDistance{ -1.0 };
  unsigned int                     m_NumberOfTrackedSteps{ 0 };
  unsigned int                     m_NumberOfSteps{ 0 };
};
} // end namespace itk

#endif
