/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkCardiacPhantomAnatomy_h
#define itkCardiacPhantomAnatomy_h

#include "itkObject.h"
#include "itkObjectFactory.h"
#include "itkDynamicSurfaceMesh.h"
#include "itkPoint.h"
#include "itkVector.h"
#include "itkPhysicalBox.h"

namespace itk {
/** \class CardiacPhantomAnatomy
 * \brief The closed-form anatomy and motion of a beating left ventricle, in physical space.
 *
 * The left-ventricular blood pool is an ellipsoid (semi-axes a, b, c, the long axis along z) inside a
 * myocardial wall, the ellipsoid with semi-axes a + w, b + w, c + w, in the reference (end-diastolic)
 * configuration. A bright
 * right-ventricular cavity lies beside it and ordinary tissue around, inside an elliptic torso in air.
 *
 * The motion maps a reference point X to x(X, u) at cycle phase u in [0, 1):
 *   z = s_z(u) Z,   (x, y) = s_r(u) R(phi(u) Z / c) (X, Y)
 * relative to the ventricle's centre: radial contraction s_r, long-axis shortening s_z and a twist
 * that turns each short-axis plane by an angle proportional to its height. The map is smooth,
 * periodic and invertible in closed form, so the endocardial surface of every phase is known
 * exactly and its volume is (4/3) pi a b c s_r^2 s_z (the twist turns planes and keeps volume).
 *
 * s_r = 1 - RadialContraction e(u), s_z = 1 - LongAxisShortening e(u), phi = TwistAngle e(u), where the
 * contraction e rises from 0 at end-diastole (u = 0) to 1 at end-systole (u = EndSystolicPhase) and
 * falls back to 0 at u = 1 along half cosines (C1, flat at both ends).
 *
 * All lengths in mm, angles in degrees.
 * \ingroup DynamicSurface
 */
class CardiacPhantomAnatomy : public Object
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(CardiacPhantomAnatomy);

  using Self = CardiacPhantomAnatomy;
  using Superclass = Object;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(CardiacPhantomAnatomy, Object);

  using PointType = Point<double, 3>;
  using VectorType = Vector<double, 3>;
  using MeshType = DynamicSurfaceMesh;

  /** The tissue classes of the phantom, from outside in. */
  enum class Tissue : unsigned char
  {
    Air = 0,
    Tissue = 1,
    Myocardium = 2,
    RightVentricleBlood = 3,
    LeftVentricleBlood = 4
  };

  /** Centre of the left-ventricular ellipsoid (mm). Default (0, 0, 0). */
  itkSetMacro(Center, PointType);
  itkGetConstReferenceMacro(Center, PointType);

  /** Semi-axes a, b, c of the endocardial ellipsoid at end-diastole (mm). Default (25, 21, 40). Each > 0. */
  virtual void
  SetEndocardialSemiAxes(const VectorType & axes);
  itkGetConstReferenceMacro(EndocardialSemiAxes, VectorType);

  /** Myocardial wall thickness at end-diastole (mm). Default 9, at least 0.5. */
  itkSetClampMacro(WallThickness, double, 0.5, 50.0);
  itkGetConstMacro(WallThickness, double);

  /** Centre of the right-ventricular ellipsoid relative to Center (mm). Default (-32, -10, 4). */
  itkSetMacro(RightVentricleOffset, VectorType);
  itkGetConstReferenceMacro(RightVentricleOffset, VectorType);

  /** Semi-axes of the right-ventricular ellipsoid (mm). Default (24, 32, 36); zero removes the cavity. */
  itkSetMacro(RightVentricleSemiAxes, VectorType);
  itkGetConstReferenceMacro(RightVentricleSemiAxes, VectorType);

  /** Semi-axes (x, y) of the elliptic torso cylinder around Center (mm). Default (120, 150). */
  itkSetMacro(TorsoSemiAxes, VectorType);
  itkGetConstReferenceMacro(TorsoSemiAxes, VectorType);

  /** Fractional shrink of the short-axis radii at end-systole. Default 0.25, in [0, 0.6]. */
  itkSetClampMacro(RadialContraction, double, 0.0, 0.6);
  itkGetConstMacro(RadialContraction, double);

  /** Fractional shortening of the long axis at end-systole. Default 0.12, in [0, 0.5]. */
  itkSetClampMacro(LongAxisShortening, double, 0.0, 0.5);
  itkGetConstMacro(LongAxisShortening, double);

  /** Twist at end-systole (degrees): the plane Z = c turns by this angle, Z = -c by its opposite.
   * Default 12, in [-45, 45]. */
  itkSetClampMacro(TwistAngle, double, -45.0, 45.0);
  itkGetConstMacro(TwistAngle, double);

  /** Cycle phase of end-systole, as a fraction of the cycle. Default 0.4, in [0.1, 0.9]. */
  itkSetClampMacro(EndSystolicPhase, double, 0.1, 0.9);
  itkGetConstMacro(EndSystolicPhase, double);

  /** Contraction e(u) in [0, 1] at cycle phase u (taken modulo 1). */
  double
  Contraction(double phase) const;

  /** The motion: a reference (end-diastolic) point to its place at cycle phase u, and back. */
  PointType
  ReferenceToPhase(const PointType & reference, double phase) const;
  PointType
  PhaseToReference(const PointType & point, double phase) const;

  /** The tissue at a physical point and cycle phase. */
  Tissue
  TissueAt(const PointType & point, double phase) const;

  /** The motion restricted to one image plane z = const at one phase: the twist angle depends only
   * on the height, so its sine and cosine are computed once per plane, which makes rendering an image
   * several times faster than calling TissueAt per sample. */
  class PlaneSampler
  {
  public:
    PlaneSampler(const CardiacPhantomAnatomy & anatomy, double z, double phase);
    Tissue
    TissueAt(double x, double y) const;

  private:
    const CardiacPhantomAnatomy & m_Anatomy;
    double                        m_InverseRadialScale;
    double                        m_Cos;
    double                        m_Sin;
    double                        m_Z; // reference height relative to the centre
  };

  /** The endocardial implicit function in reference coordinates: (X/a)^2 + (Y/b)^2 + (Z/c)^2 - 1 at the
   * reference point of (point, phase); negative inside the blood pool. */
  double
  EndocardialImplicitValue(const PointType & point, double phase) const;

  /** Exact blood-pool (endocardial) volume at cycle phase u (mm^3). */
  double
  BloodPoolVolume(double phase) const;

  /** The endocardial surface at phase u as a closed triangle mesh with outward-facing triangles: a
   * subdivided icosahedron mapped onto the ellipsoid and moved to phase u. Its vertices lie on the
   * exact surface; `subdivisions` = 5 gives 10242 vertices. */
  MeshType::Pointer
  EndocardialMesh(double phase, unsigned int subdivisions = 5) const;

  /** An axis-aligned box that encloses the blood pool over the whole cycle with `margin` mm to spare on
   * each side of its largest extent. Keep the margin below the wall thickness so that the box holds
   * the endocardium but not the epicardium's faces. */
  PhysicalBox
  BloodPoolBoundingBox(double margin = 4.0) const;

protected:
  CardiacPhantomAnatomy() = default;
  ~CardiacPhantomAnatomy() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

private:
  /** Radial scale, axial scale and twist (radians per mm of reference height) at phase u. */
  void
  MotionAt(double phase, double & radialScale, double & axialScale, double & twistPerLength) const;

  PointType  m_Center{ 0.0 };
  VectorType m_EndocardialSemiAxes{ MakeVector(25.0, 21.0, 40.0) };
  double     m_WallThickness{ 9.0 };
  VectorType m_RightVentricleOffset{ MakeVector(-32.0, -10.0, 4.0) };
  VectorType m_RightVentricleSemiAxes{ MakeVector(24.0, 32.0, 36.0) };
  VectorType m_TorsoSemiAxes{ MakeVector(120.0, 150.0, 0.0) };
  double     m_RadialContraction{ 0.25 };
  double     m_LongAxisShortening{ 0.12 };
  double     m_TwistAngle{ 12.0 };
  double     m_EndSystolicPhase{ 0.4 };

  static VectorType
  MakeVector(double x, double y, double z)
  {
    VectorType v;
    v[0] = x;
    v[1] = y;
    v[2] = z;
    return v;
  }
};
} // end namespace itk

#endif
