/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkWeightedLeastSquaresSurface_hxx
#define itkWeightedLeastSquaresSurface_hxx

#include "itkWeightedLeastSquaresSurface.h"
#include "itkMacro.h"

#include <Eigen/Eigenvalues>
#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace itk {

template <typename TCoordinate, unsigned int VDimension>
struct WeightedLeastSquaresSurface<TCoordinate, VDimension>::Index
{
  struct Cloud
  {
    const std::vector<PointType> * points{ nullptr };
    std::size_t
    kdtree_get_point_count() const
    {
      return points->size();
    }
    double
    kdtree_get_pt(std::size_t i, std::size_t d) const
    {
      return static_cast<double>((*points)[i][d]);
    }
    template <class TBox>
    bool
    kdtree_get_bbox(TBox &) const
    {
      return false;
    }
  };
  using TreeType = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                       Cloud,
                                                       static_cast<int>(VDimension),
                                                       std::size_t>;
  Cloud                     cloud;
  std::unique_ptr<TreeType> tree;
  // The points and weights in the tree's order, so that a leaf's points lie side by side in memory: a query
  // visits a few hundred points of a cloud of several hundred thousand, which through the tree's index
  // permutation lie scattered. With leaves of 48 points instead of 16 this took patient064's whole run from
  // 84 s to 73 s (single runs; leaves of 32 or 128 were slower, and 48 without the ordering gave 84 s).
  std::vector<PointType> orderedPoints;
  std::vector<double>    orderedWeights;

  /** Builds the tree over the points, then puts them in its order, so that its index permutation is the
   * identity. The tree and the search results stay exactly what they were: only where the points lie changes. */
  void
  Build(const std::vector<PointType> & points, const std::vector<double> & weights)
  {
    cloud.points = &points;
    tree = std::make_unique<TreeType>(
      static_cast<int>(VDimension),
      cloud,
      nanoflann::KDTreeSingleIndexAdaptorParams(48, nanoflann::KDTreeSingleIndexAdaptorFlags::SkipInitialBuildIndex));
    tree->buildIndex(); // once: the constructor would build it as well, unless told to skip
    auto & order = tree->vAcc;
    orderedPoints.resize(order.size());
    orderedWeights.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
      orderedPoints[k] = points[order[k]];
      orderedWeights[k] = weights[order[k]];
      order[k] = k;
    }
    cloud.points = &orderedPoints;
  }
};

namespace WeightedLeastSquaresSurfaceDetail {
// A nanoflann result set that accumulates the weighted moments of the points within the support
// instead of storing them: sum w, sum w q, sum w q q^T with q = p - x.
template <typename TPoint, unsigned int VDimension>
struct MomentAccumulator
{
  using DistanceType = double;
  using IndexType = std::size_t;
  using VectorType = Eigen::Matrix<double, VDimension, 1>;
  using MatrixType = Eigen::Matrix<double, VDimension, VDimension>;

  const std::vector<TPoint> & points;
  const std::vector<double> & weights;
  const double *              x;
  double                      cutoff2;
  double                      inverseH2;
  double                      sum{ 0.0 };
  VectorType                  first{ VectorType::Zero() };
  MatrixType                  second{ MatrixType::Zero() };
  std::size_t                 count{ 0 };

  void
  init()
  {
  }
  void
  clear()
  {
  }
  std::size_t
  size() const
  {
    return count;
  }
  bool
  full() const
  {
    return true;
  }
  DistanceType
  worstDist() const
  {
    return cutoff2;
  }
  bool
  addPoint(DistanceType distance2, IndexType i)
  {
    if (distance2 < cutoff2)
    {
      // The kernel in single precision: its relative error (about 1e-7) is far below the weights' own. The double
      // exp took 16% of a whole run's samples (perf, SC-HF-I-1), the float one 9%.
      const double w = weights[i] * static_cast<double>(std::exp(static_cast<float>(-distance2 * inverseH2)));
      VectorType   q;
      for (unsigned int d = 0; d < VDimension; ++d)
      {
        q[d] = static_cast<double>(points[i][d]) - x[d];
      }
      sum += w;
      first += w * q;
      second.noalias() += w * q * q.transpose();
      ++count;
    }
    return true;
  }
};
} // namespace WeightedLeastSquaresSurfaceDetail

template <typename TCoordinate, unsigned int VDimension>
WeightedLeastSquaresSurface<TCoordinate, VDimension>::WeightedLeastSquaresSurface() = default;

template <typename TCoordinate, unsigned int VDimension>
WeightedLeastSquaresSurface<TCoordinate, VDimension>::~WeightedLeastSquaresSurface() = default;

template <typename TCoordinate, unsigned int VDimension>
void
WeightedLeastSquaresSurface<TCoordinate, VDimension>::SetPoints(std::vector<PointType> points,
                                                                std::vector<double>    weights)
{
  m_Points = std::move(points);
  m_Weights = std::move(weights);
  m_NumberOfOriginalPoints = 0; // no ghosts among these: Build() must not cut them to the last set's count
  m_Index.reset();
  this->Modified();
}

template <typename TCoordinate, unsigned int VDimension>
template <typename TPointSet>
void
WeightedLeastSquaresSurface<TCoordinate, VDimension>::SetPointSet(const TPointSet * pointSet)
{
  if (pointSet == nullptr)
  {
    itkExceptionMacro("SetPointSet: the point set is null");
  }
  static_assert(TPointSet::PointDimension == VDimension, "the point set's dimension must be the surface's");
  std::vector<PointType> points;
  std::vector<double>    weights;
  if (pointSet->GetPoints() == nullptr) // a new point set has no container: no points
  {
    this->SetPoints({}, {});
    return;
  }
  points.reserve(pointSet->GetNumberOfPoints());
  weights.reserve(pointSet->GetNumberOfPoints());
  const auto * data = pointSet->GetPointData();
  for (auto it = pointSet->GetPoints()->Begin(); it != pointSet->GetPoints()->End(); ++it)
  {
    PointType p;
    for (unsigned int d = 0; d < VDimension; ++d)
    {
      p[d] = static_cast<TCoordinate>(it.Value()[d]);
    }
    points.push_back(p);
    weights.push_back(
      data != nullptr && data->IndexExists(it.Index()) ? static_cast<double>(data->ElementAt(it.Index())) : 1.0);
  }
  this->SetPoints(std::move(points), std::move(weights));
}

template <typename TCoordinate, unsigned int VDimension>
void
WeightedLeastSquaresSurface<TCoordinate, VDimension>::CopySettings(const Self & other)
{
  // Modified only when a setting changes: the pipeline copies them at every UpdateOutputInformation(), and a
  // surface marked modified each time would make what follows it run again on every Update().
  const auto settings = [](const Self & s) {
    return std::make_tuple(s.m_KernelRadius,
                           s.m_AutomaticKernelRadius,
                           s.m_KernelRadiusFactor,
                           s.m_SupportFactor,
                           s.m_MinimumSupportWeight,
                           s.m_TimeScale,
                           s.m_TemporalPeriod,
                           s.m_Damping,
                           s.m_Tolerance,
                           s.m_MaximumIterations);
  };
  if (settings(*this) == settings(other))
  {
    return;
  }
  std::tie(m_KernelRadius,
           m_AutomaticKernelRadius,
           m_KernelRadiusFactor,
           m_SupportFactor,
           m_MinimumSupportWeight,
           m_TimeScale,
           m_TemporalPeriod,
           m_Damping,
           m_Tolerance,
           m_MaximumIterations) = settings(other);
  this->Modified();
}

template <typename TCoordinate, unsigned int VDimension>
void
WeightedLeastSquaresSurface<TCoordinate, VDimension>::Initialize()
{
  Superclass::Initialize();
  m_Points.clear();
  m_Weights.clear();
  m_NumberOfOriginalPoints = 0;
  m_EffectiveKernelRadius = 0.0;
  m_Index.reset();
}

template <typename TCoordinate, unsigned int VDimension>
void
WeightedLeastSquaresSurface<TCoordinate, VDimension>::Build()
{
  if (m_Points.empty())
  {
    itkExceptionMacro("the surface has no points: the boundary detector found no boundary (lower the step "
                      "threshold, or check that the bounding box holds the chamber)");
  }
  if (m_Weights.size() != m_Points.size())
  {
    itkExceptionMacro("there are " << m_Weights.size() << " weights for " << m_Points.size()
                                   << " points; give one weight per point");
  }
  for (const double w : m_Weights)
  {
    if (!(w > 0.0) || !std::isfinite(w))
    {
      itkExceptionMacro("point weights must be positive and finite; got " << w);
    }
  }
  if (!m_AutomaticKernelRadius && !(m_KernelRadius > 0.0))
  {
    itkExceptionMacro("KernelRadius h must be > 0 mm; got " << m_KernelRadius);
  }
  if (VDimension == 4 && !(m_TimeScale > 0.0))
  {
    itkExceptionMacro("TimeScale must be > 0 mm per frame; got " << m_TimeScale);
  }
  if (!(m_Tolerance > 0.0))
  {
    itkExceptionMacro("Tolerance must be > 0 mm; got " << m_Tolerance);
  }
  if (!(m_MinimumSupportWeight > 0.0))
  {
    itkExceptionMacro("MinimumSupportWeight must be > 0; got " << m_MinimumSupportWeight);
  }

  if (m_TemporalPeriod < 0.0)
  {
    itkExceptionMacro("TemporalPeriod must be >= 0 mm (0: not periodic); got " << m_TemporalPeriod);
  }
  // Drop the ghosts of an earlier Build().
  if (m_NumberOfOriginalPoints > 0)
  {
    m_Points.resize(m_NumberOfOriginalPoints);
    m_Weights.resize(m_NumberOfOriginalPoints);
  }
  m_NumberOfOriginalPoints = m_Points.size();

  auto buildIndex = [this]() {
    m_Index = std::make_unique<Index>();
    m_Index->Build(m_Points, m_Weights);
  };
  buildIndex();

  m_EffectiveKernelRadius = m_KernelRadius;
  if (m_AutomaticKernelRadius && m_Image.IsNotNull())
  {
    const auto & spacing = m_Image->GetSpacing();
    m_EffectiveKernelRadius = m_KernelRadiusFactor * std::min({ spacing[0], spacing[1], spacing[2] });
  }
  else if (m_AutomaticKernelRadius)
  {
    // Four times the median nearest-neighbour distance over an even sample of the points.
    const std::size_t   stride = std::max<std::size_t>(1, m_Points.size() / 2000);
    std::vector<double> nearest;
    for (std::size_t i = 0; i < m_Points.size(); i += stride)
    {
      double      query[VDimension];
      std::size_t found[2];
      double      distance2[2];
      for (unsigned int d = 0; d < VDimension; ++d)
      {
        query[d] = m_Points[i][d];
      }
      if (m_Index->tree->knnSearch(query, 2, found, distance2) == 2)
      {
        nearest.push_back(std::sqrt(distance2[1]));
      }
    }
    if (nearest.empty())
    {
      itkExceptionMacro("cannot choose a kernel radius from a single point; set KernelRadius");
    }
    std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
    m_EffectiveKernelRadius = 4.0 * m_KernelRadiusFactor * std::max(nearest[nearest.size() / 2], 1e-6);
  }

  // Periodic time: ghost copies, shifted by one period, of the points within one support of either end,
  // so that queries anywhere in [0, period) see both sides in time.
  if (VDimension == 4 && m_TemporalPeriod > 0.0)
  {
    const double reach = m_SupportFactor * m_EffectiveKernelRadius;
    const double period = m_TemporalPeriod;
    for (std::size_t i = 0; i < m_NumberOfOriginalPoints; ++i)
    {
      const double t = m_Points[i][VDimension - 1];
      for (const double shift : { -period, period })
      {
        const double shifted = t + shift;
        if (shifted > -reach && shifted < period + reach)
        {
          PointType ghost = m_Points[i];
          ghost[VDimension - 1] = static_cast<TCoordinate>(shifted);
          m_Points.push_back(ghost);
          m_Weights.push_back(m_Weights[i]);
        }
      }
    }
    buildIndex();
  }
}

template <typename TCoordinate, unsigned int VDimension>
auto
WeightedLeastSquaresSurface<TCoordinate, VDimension>::FitPlane(const PointType & x, bool orient) const -> Plane
{
  if (!m_Index)
  {
    itkExceptionMacro("FitPlane: call Build() after setting the points (or make the surface with "
                      "PointSetToWeightedLeastSquaresSurfaceFilter)");
  }
  const double h = m_EffectiveKernelRadius;
  double       query[VDimension];
  for (unsigned int d = 0; d < VDimension; ++d)
  {
    query[d] = x[d];
  }
  WeightedLeastSquaresSurfaceDetail::MomentAccumulator<PointType, VDimension> moments{
    m_Index->orderedPoints, m_Index->orderedWeights, query, m_SupportFactor * m_SupportFactor * h * h, 1.0 / (h * h)
  };
  m_Index->tree->findNeighbors(moments, query, nanoflann::SearchParams(32, 0.0f, false));

  Plane plane;
  plane.weight = moments.sum;
  if (!(moments.sum >= m_MinimumSupportWeight))
  {
    return plane;
  }
  const EigenVectorType                     mean = moments.first / moments.sum;
  const MatrixType                          covariance = moments.second / moments.sum - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<MatrixType> solver;
  if (VDimension == 3)
  {
    solver.computeDirect(covariance);
  }
  else
  {
    solver.compute(covariance);
  }
  if (solver.info() != Eigen::Success)
  {
    return plane;
  }
  const EigenVectorType n = solver.eigenvectors().col(0);
  double                offset = 0.0;
  for (unsigned int d = 0; d < VDimension; ++d)
  {
    plane.normal[d] = static_cast<TCoordinate>(n[d]);
    plane.centroid[d] = static_cast<TCoordinate>(query[d] + mean[d]);
    offset += n[d] * (query[d] + mean[d]);
  }
  plane.offset = offset;
  const double second = solver.eigenvalues()[1];
  plane.planarity = second > 0.0 ? std::max(0.0, solver.eigenvalues()[0]) / second : 1.0;
  plane.defined = true;
  if (orient)
  {
    plane.oriented = this->OrientByImage(x, plane);
  }
  return plane;
}

template <typename TCoordinate, unsigned int VDimension>
bool
WeightedLeastSquaresSurface<TCoordinate, VDimension>::OrientByImage(const PointType & reference, Plane & plane) const
{
  const PointType & x = plane.centroid; // on the boundary, where the intensity changes
  (void)reference;
  if (m_Image.IsNull())
  {
    return false;
  }
  const ImageType * image = m_Image.GetPointer();
  const auto        region = image->GetBufferedRegion();
  const auto &      spacing = image->GetSpacing();
  const double      h = m_EffectiveKernelRadius;
  double            spatialNormal[3];
  double            norm = 0.0;
  for (unsigned int d = 0; d < 3; ++d)
  {
    spatialNormal[d] = plane.normal[d];
    norm += spatialNormal[d] * spatialNormal[d];
  }
  if (norm < 1e-12)
  {
    return false; // the plane is a time slice: no spatial direction to orient
  }

  // The voxels of x's frame near x, regressed on their signed distance along the normal. Near is within
  // h, and at least one and a half voxels along every image axis, so that a thick slice (5 mm against
  // h = 2.5 mm) still gives the regression neighbours across a boundary parallel to the slices.
  typename ImageType::PointType physical;
  physical.Fill(0.0);
  for (unsigned int d = 0; d < 3; ++d)
  {
    physical[d] = x[d];
  }
  if (VDimension == 4)
  {
    // Periodic time: a query a period away (the tracking across the cycle's end) is oriented in its own frame.
    double time = x[3];
    if (m_TemporalPeriod > 0.0)
    {
      time -= m_TemporalPeriod * std::floor(time / m_TemporalPeriod);
    }
    physical[3] = image->GetOrigin()[3] + this->TimeToFrame(time) * spacing[3];
  }
  const auto centre = image->template TransformPhysicalPointToContinuousIndex<double>(physical);
  double     radius[3];
  for (unsigned int d = 0; d < 3; ++d)
  {
    radius[d] = std::max(h, 1.5 * spacing[d]);
  }
  typename ImageType::IndexType lo;
  typename ImageType::IndexType hi;
  for (unsigned int d = 0; d < VDimension; ++d)
  {
    if (d < 3)
    {
      const auto reach = static_cast<IndexValueType>(std::ceil(radius[d] / spacing[d]));
      lo[d] = static_cast<IndexValueType>(std::floor(centre[d])) - reach;
      hi[d] = static_cast<IndexValueType>(std::ceil(centre[d])) + reach;
    }
    else
    {
      lo[d] = hi[d] = static_cast<IndexValueType>(std::lround(centre[d]));
      if (m_TemporalPeriod > 0.0 && lo[d] > region.GetUpperIndex()[d])
      {
        lo[d] = hi[d] = region.GetIndex(d); // nearer the next cycle's first frame than the last
      }
    }
    lo[d] = std::max(lo[d], region.GetIndex(d));
    hi[d] = std::min(hi[d], region.GetUpperIndex()[d]);
    if (hi[d] < lo[d])
    {
      return false;
    }
  }
  double                        n = 0.0, ss = 0.0, s2 = 0.0, si = 0.0, sii = 0.0;
  typename ImageType::IndexType at = lo;
  while (true)
  {
    typename ImageType::PointType q;
    image->TransformIndexToPhysicalPoint(at, q);
    double distance2 = 0.0; // in units of the per-axis radius, along the image's axes
    double along = 0.0;
    for (unsigned int d = 0; d < 3; ++d)
    {
      const double steps = (static_cast<double>(at[d]) - centre[d]) * spacing[d] / radius[d];
      distance2 += steps * steps;
      along += spatialNormal[d] * (q[d] - x[d]);
    }
    if (distance2 <= 1.0)
    {
      const double value = image->GetPixel(at);
      n += 1.0;
      ss += along;
      s2 += along * along;
      si += value;
      sii += along * value;
    }
    unsigned int d = 0;
    for (; d < VDimension; ++d)
    {
      if (++at[d] <= hi[d])
      {
        break;
      }
      at[d] = lo[d];
    }
    if (d == VDimension)
    {
      break;
    }
  }
  const double denominator = n * s2 - ss * ss;
  if (n < 4.0 || !(denominator > 0.0))
  {
    return false;
  }
  const double slope = (n * sii - ss * si) / denominator;
  if (slope > 0.0)
  {
    // Intensity rises along n: n points into the bright inside. Outward is the other way.
    plane.normal = -plane.normal;
    plane.offset = -plane.offset;
  }
  return slope != 0.0;
}

template <typename TCoordinate, unsigned int VDimension>
bool
WeightedLeastSquaresSurface<TCoordinate, VDimension>::EvaluateSignedDistance(const PointType & x, double & value) const
{
  const Plane plane = this->FitPlane(x, true);
  if (!plane.defined || !plane.oriented)
  {
    return false;
  }
  double dot = 0.0;
  for (unsigned int d = 0; d < VDimension; ++d)
  {
    dot += plane.normal[d] * x[d];
  }
  value = dot - plane.offset;
  return true;
}

template <typename TCoordinate, unsigned int VDimension>
auto
WeightedLeastSquaresSurface<TCoordinate, VDimension>::ProjectRestricted(
  const PointType &                                         p,
  const Eigen::Matrix<double, Eigen::Dynamic, VDimension> & constraints) const -> Projection
{
  if (constraints.rows() >= static_cast<Eigen::Index>(VDimension))
  {
    itkExceptionMacro("ProjectRestricted: " << constraints.rows() << " constraints leave no room in " << VDimension
                                            << " dimensions; give at most " << VDimension - 1);
  }
  MatrixType tangent = MatrixType::Identity();
  if (constraints.rows() > 0)
  {
    // The orthogonal projector onto the null space of A: I - A^T (A A^T)^-1 A.
    const Eigen::MatrixXd gram = constraints * constraints.transpose();
    tangent -= constraints.transpose() * gram.ldlt().solve(Eigen::MatrixXd(constraints));
  }
  return this->ProjectWithTangentProjector(p, tangent);
}

template <typename TCoordinate, unsigned int VDimension>
auto
WeightedLeastSquaresSurface<TCoordinate, VDimension>::ProjectInTimeSlice(const PointType & p) const -> Projection
{
  MatrixType tangent = MatrixType::Identity();
  if (VDimension == 4)
  {
    tangent(3, 3) = 0.0; // t stays: the time slice t = t_i
  }
  return this->ProjectWithTangentProjector(p, tangent);
}

template <typename TCoordinate, unsigned int VDimension>
auto
WeightedLeastSquaresSurface<TCoordinate, VDimension>::ProjectWithTangentProjector(const PointType &  p,
                                                                                  const MatrixType & tangent) const
  -> Projection
{
  Projection      result;
  EigenVectorType start;
  for (unsigned int d = 0; d < VDimension; ++d)
  {
    start[d] = p[d];
  }
  EigenVectorType x = start;
  double          beta = 1.0;
  double          lastStep = std::numeric_limits<double>::infinity();
  for (unsigned int k = 1; k <= m_MaximumIterations; ++k)
  {
    result.iterations = k;
    PointType reference;
    for (unsigned int d = 0; d < VDimension; ++d)
    {
      reference[d] = static_cast<TCoordinate>(x[d]);
    }
    const Plane plane = this->FitPlane(reference);
    result.lastPlane = plane;
    if (!plane.defined)
    {
      break;
    }
    EigenVectorType n;
    for (unsigned int d = 0; d < VDimension; ++d)
    {
      n[d] = plane.normal[d];
    }
    const EigenVectorType restricted = tangent * n;
    const double          alignment = n.dot(restricted);
    if (alignment < 1e-12)
    {
      break; // H(x) is parallel to the subspace: no point of it in R near p
    }
    // P(p): the closest point to p on H(x) within R.
    const EigenVectorType target = start + restricted * ((plane.offset - n.dot(start)) / alignment);
    // x + beta (target - x): constrained coordinates of target equal x's, so they stay bit for bit.
    const EigenVectorType next = x + beta * (target - x);
    const double          step = (next - x).norm();
    x = next;
    // Full steps while each is at most half the one before (H(x) barely turns: the iteration contracts).
    // The first step that is not is still taken in full; the steps after it are damped.
    if (beta != m_Damping && !(step <= 0.5 * lastStep))
    {
      beta = m_Damping;
    }
    lastStep = step;
    if (step < m_Tolerance)
    {
      result.converged = true;
      break;
    }
  }
  for (unsigned int d = 0; d < VDimension; ++d)
  {
    result.point[d] = static_cast<TCoordinate>(x[d]);
  }
  return result;
}

template <typename TCoordinate, unsigned int VDimension>
void
WeightedLeastSquaresSurface<TCoordinate, VDimension>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPoints: " << m_Points.size() << std::endl;
  os << indent << "NumberOfOriginalPoints: " << m_NumberOfOriginalPoints << " (the rest periodic copies)" << std::endl;
  os << indent << "Weights: " << m_Weights.size() << std::endl;
  os << indent << "Index: " << (m_Index ? "built" : "none") << std::endl;
  os << indent << "Image: " << m_Image.GetPointer() << std::endl;
  os << indent << "AutomaticKernelRadius: " << m_AutomaticKernelRadius << std::endl;
  os << indent << "KernelRadiusFactor: " << m_KernelRadiusFactor << std::endl;
  os << indent << "KernelRadius: " << m_KernelRadius << std::endl;
  os << indent << "EffectiveKernelRadius: " << m_EffectiveKernelRadius << std::endl;
  os << indent << "SupportFactor: " << m_SupportFactor << std::endl;
  os << indent << "MinimumSupportWeight: " << m_MinimumSupportWeight << std::endl;
  os << indent << "TimeScale: " << m_TimeScale << std::endl;
  os << indent << "TemporalPeriod: " << m_TemporalPeriod << std::endl;
  os << indent << "Damping: " << m_Damping << std::endl;
  os << indent << "Tolerance: " << m_Tolerance << std::endl;
  os << indent << "MaximumIterations: " << m_MaximumIterations << std::endl;
}

} // end namespace itk
#endif
