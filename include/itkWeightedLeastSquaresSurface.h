/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkWeightedLeastSquaresSurface_h
#define itkWeightedLeastSquaresSurface_h

#include "itkImage.h"
#include "itkDataObject.h"
#include "itkObjectFactory.h"
#include "itkPoint.h"
#include "itkVector.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace itk {
/** \class WeightedLeastSquaresSurface
 * \brief The surface of boundary-probability maxima defined by weighted points, in space (3-D) or
 * space-time (4-D): the paper's sections 3.1 to 3.3 and 4.1.
 *
 * For a reference point x, each point p_i weighs omega_i theta(|p_i - x|), theta(r) = exp(-r^2 / h^2)
 * cut at SupportFactor h. The WLS (hyper)plane H(x) = (n, d) minimises the weighted squared distances:
 * n is the eigenvector of the smallest eigenvalue of the weighted covariance (Eigen), d = n . a(x) with
 * a(x) the weighted mean. S = {x : n(x) . x - d(x) = 0}. Where the total weight within the support is
 * below MinimumSupportWeight, H(x) is undefined and every query says so.
 *
 * The orientation of n (4.1): the voxels of the image within h of x (in x's frame for 4-D) are
 * regressed on their signed distance along n; inside is bright, so a positive slope means n points
 * inward and it is flipped. The voxels are taken around a(x), which lies on the boundary, rather than
 * around x: a reference point in the middle of a homogeneous region would see no slope. The oriented signed
 * distance g(x) = n . x - d is then negative inside.
 *
 * The restricted projection (3.3) moves a point onto S within a linear subspace R = {y : A y = b} that
 * contains it: x_0 = p, x_{k+1} = beta P(p) + (1 - beta) x_k, P(p) the orthogonal projection of p onto
 * H(x_k) intersected with R, until a step is below Tolerance. The time slice t = t_i is the case used.
 * The first steps are full (beta = 1) as long as each is at most half the one before: where H(x) barely
 * turns the iteration then converges in two or three fits instead of about ten. The first step that does not
 * halve is still full; from the next one on the damping takes over, as the paper's robust version has it (the
 * tracking's time is almost all in these fits; docs/ACCURACY.md, "Faster fits").
 *
 * Points lie in a k-d tree (nanoflann, header-only: a radius query visits a few hundred points with no
 * allocation, where ITK's Statistics::KdTree needs a ListSample and a result vector per query). After
 * Build() every query is const and safe to call from many threads at once.
 * The surface is a DataObject: PointSetToWeightedLeastSquaresSurfaceFilter makes it from a point set in a
 * pipeline, so that Update() on what uses it (WLSSurfaceMeshSource, DynamicSurfaceTrackingFilter) brings it up to
 * date. Made by hand, it needs SetPoints or SetPointSet, the setters, and Build(). Initialize() (the pipeline's
 * "before new data") drops the points and the tree and keeps the image and the settings.
 *
 * For 4-D the last coordinate is time as a length: frame f of the image lies at f * TimeScale (mm).
 * \ingroup DynamicSurface
 */
template <typename TCoordinate = double, unsigned int VDimension = 4>
class WeightedLeastSquaresSurface : public DataObject
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(WeightedLeastSquaresSurface);

  using Self = WeightedLeastSquaresSurface;
  using Superclass = DataObject;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(WeightedLeastSquaresSurface, DataObject);

  static constexpr unsigned int Dimension = VDimension;
  static constexpr unsigned int SpatialDimension = 3;
  static_assert(VDimension == 3 || VDimension == 4, "WeightedLeastSquaresSurface is 3-D (space) or 4-D (space-time)");

  /** The defaults of KernelRadiusFactor and SupportFactor, for those that need h or the support before a surface
   * exists (the composite's time scale and the box of the points it keeps). */
  static constexpr double DefaultKernelRadiusFactor = 1.5;
  static constexpr double DefaultSupportFactor = 2.5;

  using PointType = Point<TCoordinate, VDimension>;
  using VectorType = Vector<TCoordinate, VDimension>;
  using ImageType = Image<float, VDimension>;
  using MatrixType = Eigen::Matrix<double, VDimension, VDimension>;
  using EigenVectorType = Eigen::Matrix<double, VDimension, 1>;

  /** The WLS plane at a reference point. */
  struct Plane
  {
    VectorType normal;            // unit; oriented outward where Orient was asked and possible
    PointType  centroid;          // a(x), the weighted mean of the points near the reference point
    double     offset{ 0.0 };     // d: the plane is {y : normal . y = offset}
    bool       defined{ false };  // enough weight near the reference point
    bool       oriented{ false }; // the normal's sign was decided by the image
    double     weight{ 0.0 };     // sum of omega_i theta_i
    double     planarity{ 0.0 };  // smallest / second smallest eigenvalue: near 0 for a clean plane
  };

  /** A result of the restricted projection. */
  struct Projection
  {
    PointType    point;
    bool         converged{ false };
    unsigned int iterations{ 0 };
    /** The plane of the last iteration: H at a point within Tolerance of the result when it converged. */
    Plane lastPlane;
  };

  /** Sets the weighted points (positions in mm, time as a length for 4-D) and their weights (> 0). */
  void
  SetPoints(std::vector<PointType> points, std::vector<double> weights);
  /** Takes the points and point data (the weights) of a point set, e.g. BoundaryVotesToPointSetFilter's. */
  template <typename TPointSet>
  void
  SetPointSet(const TPointSet * pointSet);
  SizeValueType
  GetNumberOfPoints() const
  {
    return static_cast<SizeValueType>(m_NumberOfOriginalPoints > 0 ? m_NumberOfOriginalPoints : m_Points.size());
  }
  /** The points, after Build() followed by their periodic ghosts. */
  const std::vector<PointType> &
  GetPoints() const
  {
    return m_Points;
  }
  const std::vector<double> &
  GetWeights() const
  {
    return m_Weights;
  }

  /** The image that decides the normal's orientation (inside bright). Optional for plane fits and
   * projections; required for the oriented signed distance. */
  itkSetConstObjectMacro(Image, ImageType);
  itkGetConstObjectMacro(Image, ImageType);

  /** Kernel radius h (mm), > 0. Setting it turns the automatic radius off. */
  void
  SetKernelRadius(double h)
  {
    m_KernelRadius = h;
    m_AutomaticKernelRadius = false;
    this->Modified();
  }
  itkGetConstMacro(KernelRadius, double);
  /** By default h is automatic, computed in Build(): KernelRadiusFactor times the smallest
   * spatial voxel spacing of the image (a kernel support of 2.5 h then stays within a myocardial wall
   * of 9 mm at 1.67 mm pixels), or, without an image, times four times the median distance from a point
   * to its nearest neighbour. */
  itkSetMacro(AutomaticKernelRadius, bool);
  itkGetConstMacro(AutomaticKernelRadius, bool);
  itkBooleanMacro(AutomaticKernelRadius);
  /** Factor of the automatic kernel radius. Default 1.5, in [0.5, 20]. */
  itkSetClampMacro(KernelRadiusFactor, double, 0.5, 20.0);
  itkGetConstMacro(KernelRadiusFactor, double);

  /** The kernel is cut at SupportFactor h. Default 2.5, in [1, 5]. */
  itkSetClampMacro(SupportFactor, double, 1.0, 5.0);
  itkGetConstMacro(SupportFactor, double);

  /** Minimum sum of omega_i theta_i for a defined plane. Default 1 (about one full-weight point at the
   * reference point); > 0. */
  itkSetMacro(MinimumSupportWeight, double);
  itkGetConstMacro(MinimumSupportWeight, double);

  /** Millimetres per frame for 4-D: the time coordinate of frame f is f * TimeScale. Default 1. */
  itkSetMacro(TimeScale, double);
  itkGetConstMacro(TimeScale, double);

  /** For a cine image of one whole cycle, time is periodic: the frame after the last is the first. A
   * period P (the number of frames times TimeScale, mm) makes Build() add copies of the points near
   * either end shifted by -P and +P, so that the first and last frames are fitted from both sides in
   * time as every other frame is. 0 (default): not periodic. 4-D only. */
  itkSetMacro(TemporalPeriod, double);
  itkGetConstMacro(TemporalPeriod, double);

  /** The restricted projection's damping beta in (0, 1], tolerance (mm) and iteration limit.
   * Defaults 0.5, 1e-2 mm, 50. (0.7 and more can cycle between two points 1e-4 mm apart.) The steps are
   * full until one is not at most half the one before; the damping applies to the steps after that one.
   * A hundredth of a millimetre is a hundredth of a fine MR pixel; 1e-3 mm (the default until session 27) gave
   * the phantom's meshes within a few thousandths of a millimetre at a sixth more CPU time for an SC-HF-I-1 run
   * (docs/ACCURACY.md, "Faster fits again"). */
  itkSetClampMacro(Damping, double, 1e-3, 1.0);
  itkGetConstMacro(Damping, double);
  itkSetMacro(Tolerance, double);
  itkGetConstMacro(Tolerance, double);
  itkSetClampMacro(MaximumIterations, unsigned int, 1, 100000);
  itkGetConstMacro(MaximumIterations, unsigned int);

  /** Checks the settings, builds the k-d tree and the automatic kernel radius. Call after the setters
   * and before the queries; raises an itk::ExceptionObject that says what is wrong. */
  void
  Build();

  /** Takes every setting of another surface (kernel, support, time, projection), not its points or image. */
  void
  CopySettings(const Self & other);

  /** Drops the points and the tree (the pipeline calls it before new data); the image and the settings stay. */
  void
  Initialize() override;

  /** The WLS plane at x; Orient asks for the image-based orientation. */
  Plane
  FitPlane(const PointType & x, bool orient = false) const;

  /** n(x) . x - d(x) with n oriented outward: negative inside (bright), positive outside. Returns false
   * where the plane is undefined or cannot be oriented (no image voxels near x). */
  bool
  EvaluateSignedDistance(const PointType & x, double & value) const;

  /** Projects p onto S within {y : A y = A p}: `constraints` has one row per linear constraint (up to
   * VDimension - 1 rows; none gives the unrestricted, almost orthogonal projection). */
  Projection
  ProjectRestricted(const PointType & p, const Eigen::Matrix<double, Eigen::Dynamic, VDimension> & constraints) const;

  /** The time-slice case: projects p within t = p's time coordinate (4-D), or unrestricted (3-D). */
  Projection
  ProjectInTimeSlice(const PointType & p) const;

  /** The time coordinate of an image frame (4-D), and the (continuous) frame of a time coordinate: the one place
   * where time as a length and the image's frames meet. */
  double
  FrameToTime(double frame) const
  {
    return frame * m_TimeScale;
  }
  double
  TimeToFrame(double time) const
  {
    return time / m_TimeScale;
  }

protected:
  WeightedLeastSquaresSurface();
  ~WeightedLeastSquaresSurface() override;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

private:
  /** Flips plane.normal to point from bright to dark; false where the image cannot tell. */
  bool
  OrientByImage(const PointType & x, Plane & plane) const;

  Projection
  ProjectWithTangentProjector(const PointType & p, const MatrixType & tangent) const;

  struct Index; // the k-d tree, kept out of this header
  std::unique_ptr<Index>           m_Index;
  std::vector<PointType>           m_Points;
  std::vector<double>              m_Weights;
  typename ImageType::ConstPointer m_Image;
  double                           m_KernelRadius{ 0.0 };
  bool                             m_AutomaticKernelRadius{ true };
  double                           m_KernelRadiusFactor{ DefaultKernelRadiusFactor };
  double                           m_EffectiveKernelRadius{ 0.0 };
  double                           m_SupportFactor{ DefaultSupportFactor };
  double                           m_MinimumSupportWeight{ 1.0 };
  double                           m_TimeScale{ 1.0 };
  double                           m_TemporalPeriod{ 0.0 };
  std::size_t                      m_NumberOfOriginalPoints{ 0 };
  double                           m_Damping{ 0.5 };
  double                           m_Tolerance{ 1e-2 };
  unsigned int                     m_MaximumIterations{ 50 };

public:
  /** The kernel radius in use (h after Build()). */
  double
  GetEffectiveKernelRadius() const
  {
    return m_EffectiveKernelRadius;
  }
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkWeightedLeastSquaresSurface.hxx"
#endif

#endif
