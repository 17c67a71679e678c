/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkWLSSurfaceMeshSource_hxx
#define itkWLSSurfaceMeshSource_hxx

#include "itkWLSSurfaceMeshSource.h"
#include "itkLinearInterpolateImageFunction.h"
#include "itkMeshOutputGraft.h"
#include "itkMeshPolyDataBridge.h"
#include "itkInterleavedParallelizeArray.h"
#include "itkMultiThreaderBase.h"
#include "itkSurfaceRemesher.h"
#include "itkTriangleMeshMeasures.h"

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkDecimatePro.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPoints.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkQuadricDecimation.h>
#include <vtkReverseSense.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <vector>

namespace itk {

template <typename TSurface, typename TOutputMesh>
void
WLSSurfaceMeshSource<TSurface, TOutputMesh>::GenerateData()
{
  this->CheckInputs();
  const auto & spacing = this->GetSurface()->GetImage()->GetSpacing();
  const double smallest = std::min({ spacing[0], spacing[1], spacing[2] });
  const double step = m_SamplingStep > 0.0 ? m_SamplingStep : DefaultSamplingStepFactor * smallest;
  const double edge = m_TargetEdgeLength > 0.0 ? m_TargetEdgeLength : DefaultEdgeLengthFactor * smallest;
  m_AimedEdgeLength = edge;

  // 1. The signed distance on a grid over the box, 2. meshed by VTK and simplified, 3. projected onto S and
  // made regular, 4. facing outward.
  const SignedDistanceGrid     grid = this->SampleSignedDistance(this->BoundaryLevel(), step);
  vtkSmartPointer<vtkPolyData> extracted = this->ContourLargestComponent(grid, 1);
  if (extracted->GetNumberOfPolys() == 0)
  {
    itkExceptionMacro("no surface in the bounding box " << m_BoundingBox
                                                        << ": the signed distance does not change sign there");
  }
  vtkSmartPointer<vtkPolyData> simplified = this->Simplify(grid, extracted, edge);
  this->GraftOutward(this->ProjectAndRegularise(simplified));
}

template <typename TSurface, typename TOutputMesh>
void
WLSSurfaceMeshSource<TSurface, TOutputMesh>::CheckInputs() const
{
  const ImageType * image = this->GetSurface()->GetImage();
  if (image == nullptr)
  {
    itkExceptionMacro("the surface has no image: it is needed to orient the normals (inside is bright)");
  }
  if (m_BoundingBox.IsEmpty())
  {
    itkExceptionMacro("the bounding box " << m_BoundingBox << " is empty: each upper corner must exceed the lower");
  }
  const auto region = image->GetLargestPossibleRegion();
  if (SurfaceDimension == 4 && m_Frame >= region.GetSize(SurfaceDimension - 1))
  {
    itkExceptionMacro("frame " << m_Frame << " is outside the image's " << region.GetSize(SurfaceDimension - 1)
                               << " frames (0 to " << region.GetSize(SurfaceDimension - 1) - 1 << ")");
  }
}

template <typename TSurface, typename TOutputMesh>
double
WLSSurfaceMeshSource<TSurface, TOutputMesh>::FrameTime() const
{
  return SurfaceDimension == 4 ? this->GetSurface()->FrameToTime(m_Frame) : 0.0;
}

template <typename TSurface, typename TOutputMesh>
auto
WLSSurfaceMeshSource<TSurface, TOutputMesh>::ImagePointOf(const SurfacePointType & p) const ->
  typename ImageType::PointType
{
  const SurfaceType *           surface = this->GetSurface();
  const ImageType *             image = surface->GetImage();
  typename ImageType::PointType q;
  for (unsigned int d = 0; d < 3; ++d)
  {
    q[d] = p[d];
  }
  if (SurfaceDimension == 4)
  {
    q[SurfaceDimension - 1] = image->GetOrigin()[SurfaceDimension - 1] +
                              surface->TimeToFrame(p[SurfaceDimension - 1]) * image->GetSpacing()[SurfaceDimension - 1];
  }
  return q;
}

template <typename TSurface, typename TOutputMesh>
double
WLSSurfaceMeshSource<TSurface, TOutputMesh>::BoundaryLevel() const
{
  const SurfaceType * surface = this->GetSurface();
  auto                interpolator = LinearInterpolateImageFunction<ImageType, double>::New();
  interpolator->SetInputImage(surface->GetImage());
  const double time = this->FrameTime();
  double       levelSum = 0.0;
  double       levelWeight = 0.0;
  for (std::size_t i = 0; i < surface->GetPoints().size(); ++i)
  {
    const SurfacePointType & p = surface->GetPoints()[i];
    PhysicalBox::PointType   spatial;
    for (unsigned int d = 0; d < 3; ++d)
    {
      spatial[d] = p[d];
    }
    if (!m_BoundingBox.Contains(spatial) ||
        (SurfaceDimension == 4 && std::abs(p[SurfaceDimension - 1] - time) > 0.5 * surface->GetTimeScale()))
    {
      continue;
    }
    const auto q = this->ImagePointOf(p);
    if (interpolator->IsInsideBuffer(q))
    {
      levelSum += surface->GetWeights()[i] * interpolator->Evaluate(q);
      levelWeight += surface->GetWeights()[i];
    }
  }
  if (!(levelWeight > 0.0))
  {
    itkExceptionMacro("no boundary point lies in the bounding box "
                      << m_BoundingBox << (SurfaceDimension == 4 ? " at frame " : "")
                      << (SurfaceDimension == 4 ? std::to_string(m_Frame) : "")
                      << ": the box misses the data or the step threshold is too high");
  }
  return levelSum / levelWeight;
}

template <typename TSurface, typename TOutputMesh>
auto
WLSSurfaceMeshSource<TSurface, TOutputMesh>::SampleSignedDistance(double level, double step) const -> SignedDistanceGrid
{
  const SurfaceType * surface = this->GetSurface();
  auto                interpolator = LinearInterpolateImageFunction<ImageType, double>::New();
  interpolator->SetInputImage(surface->GetImage());
  const double       time = this->FrameTime();
  SignedDistanceGrid grid;
  grid.step = step;
  for (unsigned int d = 0; d < 3; ++d)
  {
    grid.size[d] =
      static_cast<unsigned int>(std::ceil((m_BoundingBox.GetUpper()[d] - m_BoundingBox.GetLower()[d]) / step)) + 1 + 2;
  }
  const double far = surface->GetSupportFactor() * surface->GetEffectiveKernelRadius();
  grid.far = static_cast<float>(far);
  grid.values.assign(static_cast<std::size_t>(grid.size[0]) * grid.size[1] * grid.size[2], grid.far);
  const unsigned int *       n = grid.size;
  MultiThreaderBase::Pointer threader = MultiThreaderBase::New();
  threader->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  InterleavedParallelizeArray(threader, n[2] - 2, [&](SizeValueType slab) {
    const SizeValueType k = slab + 1; // the outside layer at 0 and n[2] - 1 stays as it is
    for (unsigned int j = 1; j + 1 < n[1]; ++j)
    {
      for (unsigned int i = 1; i + 1 < n[0]; ++i)
      {
        // The grid runs along the box's axes (an oriented box's too).
        PhysicalBox::PointType along;
        along[0] = m_BoundingBox.GetLower()[0] + (i - 1.0) * step;
        along[1] = m_BoundingBox.GetLower()[1] + (j - 1.0) * step;
        along[2] = m_BoundingBox.GetLower()[2] + (k - 1.0) * step;
        const auto       spatial = m_BoundingBox.FromBoxFrame(along);
        SurfacePointType p;
        for (unsigned int d = 0; d < 3; ++d)
        {
          p[d] = spatial[d];
        }
        if (SurfaceDimension == 4)
        {
          p[SurfaceDimension - 1] = time;
        }
        double g = 0.0;
        if (!surface->EvaluateSignedDistance(p, g))
        {
          const auto q = this->ImagePointOf(p);
          const bool inside = interpolator->IsInsideBuffer(q) && interpolator->Evaluate(q) > level;
          g = inside ? -far : far;
        }
        grid.values[grid.Offset(i, j, static_cast<unsigned int>(k))] = static_cast<float>(g);
      }
    }
  });
  return grid;
}

template <typename TSurface, typename TOutputMesh>
vtkSmartPointer<vtkPolyData>
WLSSurfaceMeshSource<TSurface, TOutputMesh>::ContourLargestComponent(const SignedDistanceGrid & grid,
                                                                     unsigned int               stride) const
{
  const unsigned int * n = grid.size;
  const double         step = grid.step;
  unsigned int         m[3];
  for (unsigned int d = 0; d < 3; ++d)
  {
    m[d] = (n[d] - 1 + stride - 1) / stride + 2;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(m[0]), static_cast<int>(m[1]), static_cast<int>(m[2]));
  image->SetSpacing(stride * step, stride * step, stride * step);
  image->SetOrigin(
    m_BoundingBox.GetLower()[0] - step, m_BoundingBox.GetLower()[1] - step, m_BoundingBox.GetLower()[2] - step);
  auto scalars = vtkSmartPointer<vtkFloatArray>::New();
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(m[0]) * m[1] * m[2]);
  float * out = scalars->GetPointer(0);
  for (unsigned int k = 0; k < m[2]; ++k)
  {
    for (unsigned int j = 0; j < m[1]; ++j)
    {
      for (unsigned int i = 0; i < m[0]; ++i)
      {
        const unsigned int fi = i * stride, fj = j * stride, fk = k * stride;
        *out++ = fi < n[0] && fj < n[1] && fk < n[2] ? grid.values[grid.Offset(fi, fj, fk)] : grid.far;
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  auto contour = vtkSmartPointer<vtkFlyingEdges3D>::New();
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  auto largest = vtkSmartPointer<vtkPolyDataConnectivityFilter>::New();
  largest->SetInputConnection(contour->GetOutputPort());
  largest->SetExtractionModeToLargestRegion();
  auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
  clean->SetInputConnection(largest->GetOutputPort());
  clean->Update();
  vtkSmartPointer<vtkPolyData> result = clean->GetOutput();
  // The grid's coordinates are along the box's axes: into LPS.
  if (!m_BoundingBox.IsAxisAligned())
  {
    vtkPoints * points = result->GetPoints();
    for (vtkIdType v = 0; points != nullptr && v < points->GetNumberOfPoints(); ++v)
    {
      double                 x[3];
      PhysicalBox::PointType along;
      points->GetPoint(v, x);
      for (unsigned int d = 0; d < 3; ++d)
      {
        along[d] = x[d];
      }
      const auto p = m_BoundingBox.FromBoxFrame(along);
      points->SetPoint(v, p[0], p[1], p[2]);
    }
  }
  return result;
}

template <typename TSurface, typename TOutputMesh>
vtkSmartPointer<vtkPolyData>
WLSSurfaceMeshSource<TSurface, TOutputMesh>::Simplify(const SignedDistanceGrid & grid,
                                                      vtkPolyData *              extracted,
                                                      double                     edge)
{
  const auto rawMeasures =
    TriangleMeshMeasures::Compute(PolyDataToTriangleMesh<OutputMeshType>(extracted).GetPointer());
  const double wantedTriangles = rawMeasures.area / (std::sqrt(3.0) / 4.0 * edge * edge);
  auto         decimate = vtkSmartPointer<vtkQuadricDecimation>::New();
  decimate->SetInputData(extracted);
  decimate->SetTargetReduction(
    std::max(0.0, 1.0 - wantedTriangles / static_cast<double>(extracted->GetNumberOfPolys())));
  decimate->VolumePreservationOn();
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputConnection(decimate->GetOutputPort());
  auto cleanAgain = vtkSmartPointer<vtkCleanPolyData>::New();
  cleanAgain->SetInputConnection(triangles->GetOutputPort());
  cleanAgain->Update();
  vtkSmartPointer<vtkPolyData> mesh = cleanAgain->GetOutput();

  // Quadric decimation can join sheets into a non-manifold edge, which a QuadEdgeMesh cannot hold.
  auto isManifold = [](vtkPolyData * polyData) {
    return TriangleMeshMeasures::Compute(PolyDataToTriangleMesh<OutputMeshType>(polyData).GetPointer())
      .IsClosedOrientedManifold();
  };
  m_Simplification = "quadric decimation";
  if (isManifold(mesh))
  {
    return mesh;
  }
  m_Simplification = "topology-preserving decimation";
  // VTK's topology-preserving decimation to the same target.
  auto preserving = vtkSmartPointer<vtkDecimatePro>::New();
  preserving->SetInputData(extracted);
  preserving->SetTargetReduction(decimate->GetTargetReduction());
  preserving->PreserveTopologyOn();
  preserving->SplittingOff();
  preserving->BoundaryVertexDeletionOff();
  auto cleanPreserved = vtkSmartPointer<vtkCleanPolyData>::New();
  cleanPreserved->SetInputConnection(preserving->GetOutputPort());
  cleanPreserved->Update();
  mesh = cleanPreserved->GetOutput();
  if (isManifold(mesh))
  {
    return mesh;
  }
  // No decimation: flying edges on a coarser grid, every stride-th sample, gives edges near the target
  // length directly, and its triangles are manifold; the remesher then regularises them. (Coarsening
  // the fine marching-cubes mesh by collapses instead was measured to be slow, over a minute, and to
  // hang inside ITK's face insertion on real data.)
  const auto stride = static_cast<unsigned int>(std::max(1.0, std::round(edge / grid.step)));
  m_Simplification = "coarse marching cubes";
  mesh = this->ContourLargestComponent(grid, stride);
  if (!isManifold(mesh))
  {
    const auto m = TriangleMeshMeasures::Compute(PolyDataToTriangleMesh<OutputMeshType>(mesh).GetPointer());
    itkExceptionMacro("the surface in the box is not one closed 2-manifold, even unsimplified ("
                      << m.nonManifoldEdges << " non-manifold and " << m.boundaryEdges
                      << " open edges): the box probably cuts through other structures or the threshold finds "
                         "noise; try a box that holds the chamber with a few mm to spare, or another threshold");
  }
  return mesh;
}

template <typename TSurface, typename TOutputMesh>
vtkSmartPointer<vtkPolyData>
WLSSurfaceMeshSource<TSurface, TOutputMesh>::ProjectAndRegularise(vtkPolyData * mesh)
{
  typename QEMeshType::Pointer qe = PolyDataToTriangleMesh<QEMeshType>(mesh);
  const SurfaceType *          surface = this->GetSurface();
  const double                 time = this->FrameTime();
  auto                         projector = [surface, time](typename QEMeshType::PointType & point) {
    SurfacePointType p;
    for (unsigned int d = 0; d < 3; ++d)
    {
      p[d] = point[d];
    }
    if (SurfaceDimension == 4)
    {
      p[SurfaceDimension - 1] = time;
    }
    const auto projection = surface->ProjectInTimeSlice(p);
    if (!projection.converged)
    {
      return false;
    }
    for (unsigned int d = 0; d < 3; ++d)
    {
      point[d] = projection.point[d];
    }
    return true;
  };
  std::vector<typename QEMeshType::PointIdentifier> ids;
  for (auto it = qe->GetPoints()->Begin(); it != qe->GetPoints()->End(); ++it)
  {
    ids.push_back(it.Index());
  }
  std::vector<typename QEMeshType::PointType> projected(ids.size());
  MultiThreaderBase::Pointer                  threader = MultiThreaderBase::New();
  threader->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  InterleavedParallelizeArray(threader, ids.size(), [&](SizeValueType i) {
    projected[i] = qe->GetPoint(ids[i]);
    projector(projected[i]);
  });
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    qe->SetPoint(ids[i], projected[i]);
  }
  auto remesher = SurfaceRemesher<QEMeshType>::New();
  remesher->SetProjector(projector);
  remesher->SetNumberOfIterations(m_SmoothingIterations);
  remesher->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  remesher->Remesh(qe);
  m_NumberOfUnconvergedVertices = remesher->GetNumberOfUnprojectedVertices();
  return TriangleMeshToPolyData(qe.GetPointer());
}

template <typename TSurface, typename TOutputMesh>
void
WLSSurfaceMeshSource<TSurface, TOutputMesh>::GraftOutward(vtkPolyData * mesh)
{
  typename OutputMeshType::Pointer result = PolyDataToTriangleMesh<OutputMeshType>(mesh);
  if (TriangleMeshMeasures::Compute(result.GetPointer()).signedVolume < 0.0)
  {
    auto reverse = vtkSmartPointer<vtkReverseSense>::New();
    reverse->SetInputData(mesh);
    reverse->ReverseCellsOn();
    reverse->ReverseNormalsOff();
    reverse->Update();
    result = PolyDataToTriangleMesh<OutputMeshType>(reverse->GetOutput());
  }
  GraftMeshOutput(this->GetOutput(), result.GetPointer());
}

template <typename TSurface, typename TOutputMesh>
void
WLSSurfaceMeshSource<TSurface, TOutputMesh>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Surface: " << this->GetSurface() << std::endl;
  os << indent << "BoundingBox: " << m_BoundingBox << std::endl;
  os << indent << "Frame: " << m_Frame << std::endl;
  os << indent << "SamplingStep: " << m_SamplingStep << std::endl;
  os << indent << "TargetEdgeLength: " << m_TargetEdgeLength << std::endl;
  os << indent << "AimedEdgeLength: " << m_AimedEdgeLength << std::endl;
  os << indent << "SmoothingIterations: " << m_SmoothingIterations << std::endl;
  os << indent << "NumberOfUnconvergedVertices: " << m_NumberOfUnconvergedVertices << std::endl;
  os << indent << "Simplification: " << m_Simplification << std::endl;
}

} // end namespace itk
#endif
