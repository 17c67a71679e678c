/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkCardiacPhantomAnatomy.h"
#include "itkMeshPolyDataBridge.h"
#include "itkSurfaceRemesher.h"
#include "itkTriangleMeshMeasures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

namespace {
using QEMeshType = itk::DynamicSurfaceQuadEdgeMesh;

// A sphere of radius 20 mm as a subdivided icosahedron (the phantom anatomy with equal semi-axes).
QEMeshType::Pointer
Sphere(unsigned int subdivisions)
{
  auto                                   anatomy = itk::CardiacPhantomAnatomy::New();
  itk::CardiacPhantomAnatomy::VectorType axes;
  axes.Fill(20.0);
  anatomy->SetEndocardialSemiAxes(axes);
  auto mesh = anatomy->EndocardialMesh(0.0, subdivisions);
  auto qe = itk::PolyDataToTriangleMesh<QEMeshType>(itk::TriangleMeshToPolyData(mesh.GetPointer()));
  for (auto it = qe->GetPoints()->Begin(); it != qe->GetPoints()->End(); ++it)
  {
    qe->SetPointData(it.Index(), static_cast<double>(it.Index()));
  }
  return qe;
}

bool
OntoSphere(QEMeshType::PointType & p)
{
  double r = 0.0;
  for (unsigned int d = 0; d < 3; ++d)
  {
    r += p[d] * p[d];
  }
  r = std::sqrt(r);
  for (unsigned int d = 0; d < 3; ++d)
  {
    p[d] *= 20.0 / r;
  }
  return true;
}

double
WorstRadiusError(const QEMeshType * mesh)
{
  double worst = 0.0;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    if (mesh->FindEdge(it.Index()) == nullptr)
    {
      continue;
    }
    const auto & p = it.Value();
    worst = std::max(worst, std::abs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 20.0));
  }
  return worst;
}
} // namespace

TEST(SurfaceRemesher, SplitsLongEdgesAndKeepsAClosedSphere)
{
  auto       mesh = Sphere(3);
  const auto before = itk::TriangleMeshMeasures::Compute(mesh.GetPointer());
  auto       remesher = itk::SurfaceRemesher<QEMeshType>::New();
  remesher->SetProjector(&OntoSphere);
  remesher->SetMaximumEdgeLength(0.75 * before.meanEdgeLength);
  remesher->SetNextVertexIdentifier(100000);
  remesher->SetNumberOfIterations(3);
  remesher->Remesh(mesh);
  const auto after = itk::TriangleMeshMeasures::Compute(mesh.GetPointer());
  std::cout << "before: " << before << "\nafter splits: " << after << std::endl;
  EXPECT_GT(remesher->GetNumberOfSplits(), before.numberOfEdges / 2);
  EXPECT_TRUE(after.IsClosedOrientedManifold()) << after;
  EXPECT_EQ(after.EulerCharacteristic(), 2);
  EXPECT_LT(after.meanEdgeLength, before.meanEdgeLength);
  EXPECT_LT(WorstRadiusError(mesh), 1e-9);
  // New vertices carry new identifiers; old ones keep theirs.
  double largest = 0.0;
  for (auto it = mesh->GetPointData()->Begin(); it != mesh->GetPointData()->End(); ++it)
  {
    largest = std::max(largest, it.Value());
  }
  EXPECT_EQ(largest, 100000.0 + remesher->GetNumberOfSplits() - 1);
}

TEST(SurfaceRemesher, CollapsesShortEdgesAndKeepsAClosedSphere)
{
  auto       mesh = Sphere(4);
  const auto before = itk::TriangleMeshMeasures::Compute(mesh.GetPointer());
  auto       remesher = itk::SurfaceRemesher<QEMeshType>::New();
  remesher->SetProjector(&OntoSphere);
  remesher->SetMinimumEdgeLength(1.5 * before.meanEdgeLength);
  remesher->SetNumberOfIterations(3);
  remesher->Remesh(mesh);
  const auto after = itk::TriangleMeshMeasures::Compute(mesh.GetPointer());
  std::cout << "before: " << before << "\nafter collapses: " << after << std::endl;
  EXPECT_GT(remesher->GetNumberOfCollapses(), before.numberOfPoints / 4);
  EXPECT_TRUE(after.IsClosedOrientedManifold()) << after;
  EXPECT_EQ(after.EulerCharacteristic(), 2);
  EXPECT_GT(after.meanEdgeLength, before.meanEdgeLength);
  EXPECT_LT(WorstRadiusError(mesh), 1e-9);
  EXPECT_LT(after.SmallAngleFraction(), 0.05);
}

// The longest edge of a mesh (mm).
double
LongestEdge(QEMeshType * mesh)
{
  double longest = 0.0;
  for (auto it = mesh->GetEdgeCells()->Begin(); it != mesh->GetEdgeCells()->End(); ++it)
  {
    const auto * edge = dynamic_cast<QEMeshType::EdgeCellType *>(it.Value());
    if (edge != nullptr)
    {
      const auto * qe = edge->GetQEGeom();
      longest =
        std::max(longest, mesh->GetPoint(qe->GetOrigin()).EuclideanDistanceTo(mesh->GetPoint(qe->GetDestination())));
    }
  }
  return longest;
}

TEST(SurfaceRemesher, RefusesACollapseThatWouldMakeAnEdgeOverTheMaximum)
{
  // Collapsing every edge under 1.5 mean edges makes edges over 1.6 of them, unless the maximum refuses those
  // collapses: then no edge comes out over it (within the projection back onto the sphere).
  auto collapseAll = [](double maximumFactor) {
    auto       mesh = Sphere(4);
    const auto mean = itk::TriangleMeshMeasures::Compute(mesh.GetPointer()).meanEdgeLength;
    auto       remesher = itk::SurfaceRemesher<QEMeshType>::New();
    remesher->SetProjector(&OntoSphere);
    remesher->SetMinimumEdgeLength(1.5 * mean);
    remesher->SetMaximumEdgeLength(maximumFactor * mean);
    const auto collapses = remesher->CollapseShortEdges(mesh);
    return std::make_tuple(LongestEdge(mesh) / mean, collapses, mesh);
  };
  const auto [unlimited, collapsesUnlimited, free] = collapseAll(0.0);
  const auto [limited, collapsesLimited, held] = collapseAll(1.6);
  std::cout << "longest edge, in mean edges: " << unlimited << " (" << collapsesUnlimited << " collapses) without a "
            << "maximum, " << limited << " (" << collapsesLimited << ") with 1.6" << std::endl;
  EXPECT_GT(unlimited, 1.7);
  EXPECT_LT(limited, 1.6 * 1.01);
  EXPECT_GT(collapsesLimited, 0u);
  EXPECT_LT(collapsesLimited, collapsesUnlimited);
  const auto after = itk::TriangleMeshMeasures::Compute(held.GetPointer());
  EXPECT_TRUE(after.IsClosedOrientedManifold()) << after;
}

TEST(SurfaceRemesher, FlipsTowardsValenceSix)
{
  // Irregular connectivity first: collapses leave many vertices of valence 5 and 7.
  auto mesh = Sphere(4);
  {
    auto collapse = itk::SurfaceRemesher<QEMeshType>::New();
    collapse->SetProjector(&OntoSphere);
    collapse->SetMinimumEdgeLength(1.2 * itk::TriangleMeshMeasures::Compute(mesh.GetPointer()).meanEdgeLength);
    collapse->SetNumberOfIterations(1);
    collapse->CollapseShortEdges(mesh);
  }
  // Then shake the vertices along the sphere, and let flips and relaxation restore regularity.
  unsigned int k = 0;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it, ++k)
  {
    auto p = it.Value();
    p[0] += 0.8 * std::sin(1.7 * k);
    p[1] += 0.8 * std::cos(2.3 * k);
    OntoSphere(p);
    mesh->SetPoint(it.Index(), p);
  }
  const auto shaken = itk::TriangleMeshMeasures::Compute(mesh.GetPointer());
  auto       remesher = itk::SurfaceRemesher<QEMeshType>::New();
  remesher->SetProjector(&OntoSphere);
  remesher->Remesh(mesh);
  const auto after = itk::TriangleMeshMeasures::Compute(mesh.GetPointer());
  std::cout << "shaken: " << shaken << "\nremeshed: " << after << std::endl;
  EXPECT_TRUE(after.IsClosedOrientedManifold());
  EXPECT_GT(remesher->GetNumberOfFlips(), 0u);
  EXPECT_GT(after.ValenceSixFraction(), shaken.ValenceSixFraction() + 0.1);
  EXPECT_LT(after.SmallAngleFraction(), shaken.SmallAngleFraction());
  EXPECT_LT(after.SmallAngleFraction(), 0.05);
  EXPECT_THROW(itk::SurfaceRemesher<QEMeshType>::New()->Remesh(mesh), itk::ExceptionObject); // no projector
}
