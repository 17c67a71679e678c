/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkCardiacPhantomAnatomy.h"
#include "itkMeshPolyDataBridge.h"
#include "itkTriangleMeshMeasures.h"
#include "itkMath.h"

#include <vtkLinearSubdivisionFilter.h>
#include <vtkPlatonicSolidSource.h>
#include <vtkPoints.h>
#include <vtkReverseSense.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <cmath>

namespace itk {

void
CardiacPhantomAnatomy::SetEndocardialSemiAxes(const VectorType & axes)
{
  for (unsigned int d = 0; d < 3; ++d)
  {
    if (!(axes[d] > 0.0))
    {
      itkExceptionMacro("EndocardialSemiAxes must be positive on every axis; got " << axes);
    }
  }
  if (axes != m_EndocardialSemiAxes)
  {
    m_EndocardialSemiAxes = axes;
    this->Modified();
  }
}

double
CardiacPhantomAnatomy::Contraction(double phase) const
{
  double       u = phase - std::floor(phase);
  const double es = m_EndSystolicPhase;
  if (u <= es)
  {
    return 0.5 * (1.0 - std::cos(Math::pi * u / es));
  }
  return 0.5 * (1.0 + std::cos(Math::pi * (u - es) / (1.0 - es)));
}

void
CardiacPhantomAnatomy::MotionAt(double phase, double & radialScale, double & axialScale, double & twistPerLength) const
{
  const double e = this->Contraction(phase);
  radialScale = 1.0 - m_RadialContraction * e;
  axialScale = 1.0 - m_LongAxisShortening * e;
  twistPerLength = m_TwistAngle * e * Math::pi / 180.0 / m_EndocardialSemiAxes[2];
}

CardiacPhantomAnatomy::PointType
CardiacPhantomAnatomy::ReferenceToPhase(const PointType & reference, double phase) const
{
  double sr, sz, twist;
  this->MotionAt(phase, sr, sz, twist);
  const double X = reference[0] - m_Center[0];
  const double Y = reference[1] - m_Center[1];
  const double Z = reference[2] - m_Center[2];
  const double angle = twist * Z;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  PointType    p;
  p[0] = m_Center[0] + sr * (c * X - s * Y);
  p[1] = m_Center[1] + sr * (s * X + c * Y);
  p[2] = m_Center[2] + sz * Z;
  return p;
}

CardiacPhantomAnatomy::PointType
CardiacPhantomAnatomy::PhaseToReference(const PointType & point, double phase) const
{
  double sr, sz, twist;
  this->MotionAt(phase, sr, sz, twist);
  const double x = (point[0] - m_Center[0]) / sr;
  const double y = (point[1] - m_Center[1]) / sr;
  const double Z = (point[2] - m_Center[2]) / sz;
  const double angle = -twist * Z;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  PointType    X;
  X[0] = m_Center[0] + c * x - s * y;
  X[1] = m_Center[1] + s * x + c * y;
  X[2] = m_Center[2] + Z;
  return X;
}

namespace {
// (X/a)^2 + (Y/b)^2 + (Z/c)^2 for X relative to the ellipsoid's centre.
inline double
EllipsoidForm(double X, double Y, double Z, double a, double b, double c)
{
  return (X * X) / (a * a) + (Y * Y) / (b * b) + (Z * Z) / (c * c);
}
} // namespace

double
CardiacPhantomAnatomy::EndocardialImplicitValue(const PointType & point, double phase) const
{
  const PointType    X = this->PhaseToReference(point, phase);
  const VectorType & ax = m_EndocardialSemiAxes;
  return EllipsoidForm(X[0] - m_Center[0], X[1] - m_Center[1], X[2] - m_Center[2], ax[0], ax[1], ax[2]) - 1.0;
}

CardiacPhantomAnatomy::PlaneSampler::PlaneSampler(const CardiacPhantomAnatomy & anatomy, double z, double phase)
    : m_Anatomy(anatomy)
{
  double sr, sz, twist;
  anatomy.MotionAt(phase, sr, sz, twist);
  m_InverseRadialScale = 1.0 / sr;
  m_Z = (z - anatomy.m_Center[2]) / sz;
  m_Cos = std::cos(-twist * m_Z);
  m_Sin = std::sin(-twist * m_Z);
}

CardiacPhantomAnatomy::Tissue
CardiacPhantomAnatomy::PlaneSampler::TissueAt(double x, double y) const
{
  const CardiacPhantomAnatomy & A = m_Anatomy;
  const double                  tx = x - A.m_Center[0];
  const double                  ty = y - A.m_Center[1];
  const VectorType &            t = A.m_TorsoSemiAxes;
  if ((tx * tx) / (t[0] * t[0]) + (ty * ty) / (t[1] * t[1]) > 1.0)
  {
    return Tissue::Air;
  }
  const double       u = tx * m_InverseRadialScale;
  const double       v = ty * m_InverseRadialScale;
  const double       X = m_Cos * u - m_Sin * v;
  const double       Y = m_Sin * u + m_Cos * v;
  const double       Z = m_Z;
  const VectorType & a = A.m_EndocardialSemiAxes;
  if (EllipsoidForm(X, Y, Z, a[0], a[1], a[2]) <= 1.0)
  {
    return Tissue::LeftVentricleBlood;
  }
  const double w = A.m_WallThickness;
  if (EllipsoidForm(X, Y, Z, a[0] + w, a[1] + w, a[2] + w) <= 1.0)
  {
    return Tissue::Myocardium;
  }
  const VectorType & r = A.m_RightVentricleSemiAxes;
  if (r[0] > 0.0 && r[1] > 0.0 && r[2] > 0.0)
  {
    const VectorType & o = A.m_RightVentricleOffset;
    if (EllipsoidForm(X - o[0], Y - o[1], Z - o[2], r[0], r[1], r[2]) <= 1.0)
    {
      return Tissue::RightVentricleBlood;
    }
  }
  return Tissue::Tissue;
}

CardiacPhantomAnatomy::Tissue
CardiacPhantomAnatomy::TissueAt(const PointType & point, double phase) const
{
  return PlaneSampler(*this, point[2], phase).TissueAt(point[0], point[1]);
}

double
CardiacPhantomAnatomy::BloodPoolVolume(double phase) const
{
  double sr, sz, twist;
  this->MotionAt(phase, sr, sz, twist);
  const VectorType & a = m_EndocardialSemiAxes;
  return 4.0 / 3.0 * Math::pi * a[0] * a[1] * a[2] * sr * sr * sz;
}

CardiacPhantomAnatomy::MeshType::Pointer
CardiacPhantomAnatomy::EndocardialMesh(double phase, unsigned int subdivisions) const
{
  // VTK builds the icosphere: an icosahedron, linear subdivision, then every point pushed onto the
  // unit sphere, so that the triangles are nearly equilateral everywhere (no poles as in a UV sphere).
  auto icosahedron = vtkSmartPointer<vtkPlatonicSolidSource>::New();
  icosahedron->SetSolidTypeToIcosahedron();
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputConnection(icosahedron->GetOutputPort());
  auto subdivide = vtkSmartPointer<vtkLinearSubdivisionFilter>::New();
  subdivide->SetInputConnection(triangles->GetOutputPort());
  subdivide->SetNumberOfSubdivisions(static_cast<int>(subdivisions));
  subdivide->Update();

  vtkPolyData * sphere = subdivide->GetOutput();
  // VTK's sources make float points; the truth needs double precision.
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(sphere->GetNumberOfPoints());
  const VectorType & a = m_EndocardialSemiAxes;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double q[3];
    sphere->GetPoint(i, q);
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    PointType    reference;
    for (unsigned int d = 0; d < 3; ++d)
    {
      reference[d] = m_Center[d] + a[d] * q[d] / norm;
    }
    const PointType p = this->ReferenceToPhase(reference, phase);
    points->SetPoint(i, p[0], p[1], p[2]);
  }
  sphere->SetPoints(points);
  // The truth must face outward; VTK's icosahedron is wound consistently, in whichever sense.
  MeshType::Pointer mesh = PolyDataToTriangleMesh<MeshType>(sphere);
  if (TriangleMeshMeasures::Compute(mesh.GetPointer()).signedVolume < 0.0)
  {
    auto reverse = vtkSmartPointer<vtkReverseSense>::New();
    reverse->SetInputData(sphere);
    reverse->ReverseCellsOn();
    reverse->ReverseNormalsOff();
    reverse->Update();
    mesh = PolyDataToTriangleMesh<MeshType>(reverse->GetOutput());
  }
  return mesh;
}

PhysicalBox
CardiacPhantomAnatomy::BloodPoolBoundingBox(double margin) const
{
  // Contraction only shrinks the pool, and the twist turns the short-axis ellipse, so the largest
  // semi-axis bounds both in-plane extents at every phase.
  const VectorType & a = m_EndocardialSemiAxes;
  const double       inPlane = std::max(a[0], a[1]) + margin;
  PointType          lower;
  PointType          upper;
  lower[0] = m_Center[0] - inPlane;
  upper[0] = m_Center[0] + inPlane;
  lower[1] = m_Center[1] - inPlane;
  upper[1] = m_Center[1] + inPlane;
  lower[2] = m_Center[2] - a[2] - margin;
  upper[2] = m_Center[2] + a[2] + margin;
  return PhysicalBox(lower, upper);
}

void
CardiacPhantomAnatomy::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Center: " << m_Center << std::endl;
  os << indent << "EndocardialSemiAxes: " << m_EndocardialSemiAxes << std::endl;
  os << indent << "WallThickness: " << m_WallThickness << std::endl;
  os << indent << "RightVentricleOffset: " << m_RightVentricleOffset << std::endl;
  os << indent << "RightVentricleSemiAxes: " << m_RightVentricleSemiAxes << std::endl;
  os << indent << "TorsoSemiAxes: " << m_TorsoSemiAxes << std::endl;
  os << indent << "RadialContraction: " << m_RadialContraction << std::endl;
  os << indent << "LongAxisShortening: " << m_LongAxisShortening << std::endl;
  os << indent << "TwistAngle: " << m_TwistAngle << std::endl;
  os << indent << "EndSystolicPhase: " << m_EndSystolicPhase << std::endl;
}

} // end namespace itk
