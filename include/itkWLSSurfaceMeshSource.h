/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkWLSSurfaceMeshSource_h
#define itkWLSSurfaceMeshSource_h

#include "itkMeshSource.h"
#include "itkDynamicSurfaceMesh.h"
#include "itkPhysicalBox.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace itk {
/** \class WLSSurfaceMeshSource
 * \brief The first frame's mesh of a WLS surface (the paper's 4.1): implicit meshing in a box.
 *
 * The oriented signed distance g of the surface is sampled on a grid over the bounding box in the time
 * slice of Frame (4-D) or in space (3-D), SamplingStep apart. Where g is undefined (too far from any
 * boundary point for a plane) the sign comes from the image: inside where the intensity is above the
 * mean intensity at the boundary points, so that the middle of a large chamber is not taken for outside.
 * A layer of outside values around the grid closes a surface cut by the box along the box.
 *
 * VTK then does the meshing: flying edges at g = 0, the largest connected component, Garland-Heckbert
 * quadric decimation to about TargetEdgeLength (with two fallbacks, GetSimplification()). Every vertex is projected
 * onto S restricted to the frame's time slice, then SmoothingIterations rounds of SurfaceRemesher (valence-improving
 * edge flips, tangential relaxation, projection again) make the triangles regular. The output's triangles face outward.
 * \ingroup DynamicSurface
 */
template <typename TSurface, typename TOutputMesh = DynamicSurfaceMesh>
class WLSSurfaceMeshSource : public MeshSource<TOutputMesh>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(WLSSurfaceMeshSource);

  using Self = WLSSurfaceMeshSource;
  using Superclass = MeshSource<TOutputMesh>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(WLSSurfaceMeshSource, MeshSource);

  using SurfaceType = TSurface;
  using OutputMeshType = TOutputMesh;
  static constexpr unsigned int SurfaceDimension = SurfaceType::Dimension;

  /** The surface, with its image: PointSetToWeightedLeastSquaresSurfaceFilter's output (Update() on this source
   * then brings it up to date), or one built by hand. Required. */
  itkSetInputMacro(Surface, SurfaceType);
  itkGetInputMacro(Surface, SurfaceType);

  /** The box to mesh in (mm). Required. */
  void
  SetBoundingBox(const PhysicalBox & box)
  {
    m_BoundingBox = box;
    this->Modified();
  }
  itkGetConstReferenceMacro(BoundingBox, PhysicalBox);

  /** The frame of a 4-D surface to mesh. Default 0; must lie in the surface's image. */
  itkSetMacro(Frame, unsigned int);
  itkGetConstMacro(Frame, unsigned int);

  /** The automatic grid step and edge length, in the image's smallest spatial spacing. */
  static constexpr double DefaultSamplingStepFactor = 0.5;
  static constexpr double DefaultEdgeLengthFactor = 1.2;

  /** Grid step of the implicit function (mm). 0 (default): half the image's smallest spatial spacing. */
  itkSetMacro(SamplingStep, double);
  itkGetConstMacro(SamplingStep, double);

  /** Edge length the decimation aims at (mm). 0 (default): 1.2 times the image's smallest spatial
   * spacing. */
  itkSetMacro(TargetEdgeLength, double);
  itkGetConstMacro(TargetEdgeLength, double);
  /** After Update(): the edge length the decimation aimed at (mm), TargetEdgeLength or its automatic value. */
  itkGetConstMacro(AimedEdgeLength, double);

  /** Rounds of flips, tangential relaxation and projection. Default 5. */
  itkSetMacro(SmoothingIterations, unsigned int);
  itkGetConstMacro(SmoothingIterations, unsigned int);

  /** After Update(): how the marching-cubes mesh was simplified: "quadric decimation" (Garland-Heckbert,
   * VTK), or where that left a non-manifold edge, "topology-preserving decimation" (VTK's DecimatePro), or
   * where that did too, "coarse marching cubes" (flying edges on every n-th grid sample, n the target edge
   * over the sampling step, not simplified). Where even that is not a closed manifold, Update() raises an
   * exception that says so. */
  const std::string &
  GetSimplification() const
  {
    return m_Simplification;
  }

  /** After Update(): vertices whose final projection did not converge (they keep their last place). */
  itkGetConstMacro(NumberOfUnconvergedVertices, SizeValueType);

protected:
  WLSSurfaceMeshSource() { this->AddRequiredInputName("Surface"); }
  ~WLSSurfaceMeshSource() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;
  /** The paper's 4.1, one step per function: CheckInputs, BoundaryLevel, SampleSignedDistance,
   * ContourLargestComponent, Simplify, ProjectAndRegularise, GraftOutward. */
  void
  GenerateData() override;

private:
  using SurfacePointType = typename SurfaceType::PointType;
  using ImageType = typename SurfaceType::ImageType;
  using QEMeshType = DynamicSurfaceQuadEdgeMesh;

  /** g on a grid along the box's axes, step apart, with one layer of outside (far) all around. */
  struct SignedDistanceGrid
  {
    std::vector<float> values; // x fastest
    unsigned int       size[3]{ 0, 0, 0 };
    double             step{ 0.0 };
    float              far{ 0.0f }; // the value of "outside, beyond the support"
    std::size_t
    Offset(unsigned int i, unsigned int j, unsigned int k) const
    {
      return (static_cast<std::size_t>(k) * size[1] + j) * size[0] + i;
    }
  };

  /** Throws, saying what is wrong, unless the surface has its image, the box is not empty and Frame is a frame. */
  void
  CheckInputs() const;
  /** The frame's time coordinate (0 for 3-D). */
  double
  FrameTime() const;
  /** A surface point (time as a length) as a point of the image (time as the image's time axis). */
  typename ImageType::PointType
  ImagePointOf(const SurfacePointType & p) const;
  /** The weighted mean intensity at the boundary points of this frame in the box: what tells inside from outside
   * where the plane is undefined. */
  double
  BoundaryLevel() const;
  SignedDistanceGrid
  SampleSignedDistance(double level, double step) const;
  /** Flying edges at g = 0 on every stride-th sample (beyond the grid: outside), the largest component, in LPS. */
  vtkSmartPointer<vtkPolyData>
  ContourLargestComponent(const SignedDistanceGrid & grid, unsigned int stride) const;
  /** Down to about the target edge length; sets m_Simplification to the way that gave a closed manifold. */
  vtkSmartPointer<vtkPolyData>
  Simplify(const SignedDistanceGrid & grid, vtkPolyData * extracted, double edge);
  /** Every vertex onto S in the frame's time slice, then the remesher's rounds (flips, relaxation, projection). */
  vtkSmartPointer<vtkPolyData>
  ProjectAndRegularise(vtkPolyData * mesh);
  /** The mesh, its triangles turned outward, as this source's output. */
  void
  GraftOutward(vtkPolyData * mesh);

  PhysicalBox   m_BoundingBox;
  unsigned int  m_Frame{ 0 };
  double        m_SamplingStep{ 0.0 };
  double        m_TargetEdgeLength{ 0.0 };
  double        m_AimedEdgeLength{ 0.0 };
  unsigned int  m_SmoothingIterations{ 5 };
  SizeValueType m_NumberOfUnconvergedVertices{ 0 };
  std::string   m_Simplification;
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkWLSSurfaceMeshSource.hxx"
#endif

#endif
