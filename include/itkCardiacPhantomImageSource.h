/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkCardiacPhantomImageSource_h
#define itkCardiacPhantomImageSource_h

#include "itkImageSource.h"
#include "itkImage.h"
#include "itkCardiacPhantomAnatomy.h"

#include <cstdint>

namespace itk {
/** \class CardiacPhantomImageSource
 * \brief A 4D (x, y, z, t) cine MR image of a beating left ventricle whose surface is known exactly.
 *
 * The anatomy and its motion are a CardiacPhantomAnatomy (closed-form endocardium in every frame).
 * The image formation imitates a short-axis SSFP cine acquisition: each voxel averages its tissues'
 * grey values over the in-plane pixel (supersampled) and over the slice profile (a box of
 * SliceThickness along z), then an in-plane Gaussian point-spread function, a smooth multiplicative
 * bias field and Rician noise (the magnitude of a complex signal with Gaussian noise on both channels,
 * drawn from a seeded generator in a fixed order, so the image does not depend on the number of
 * threads).
 *
 * The defaults are the acquisition of the paper's section 5.1: 156 x 192 pixels of 1.67 mm, 25 slices
 * of 5 mm without gaps, 25 frames over one cycle. Axis 3 is time: its spacing is the frame interval in
 * seconds, frame k is at cycle phase k / N.
 * \ingroup DynamicSurface
 */
class CardiacPhantomImageSource : public ImageSource<Image<float, 4>>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(CardiacPhantomImageSource);

  using Self = CardiacPhantomImageSource;
  using OutputImageType = Image<float, 4>;
  using Superclass = ImageSource<OutputImageType>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(CardiacPhantomImageSource, ImageSource);

  using AnatomyType = CardiacPhantomAnatomy;
  using Tissue = AnatomyType::Tissue;
  using SizeType = OutputImageType::SizeType;
  using MeshType = AnatomyType::MeshType;
  using PointType = AnatomyType::PointType;
  using VectorType = AnatomyType::VectorType;

  /** The anatomy and motion; change it through GetAnatomy() or replace it. Never null. */
  virtual void
  SetAnatomy(AnatomyType * anatomy);
  AnatomyType *
  GetAnatomy();
  const AnatomyType *
  GetAnatomy() const;

  /** Image size: columns, rows, slices, frames. Default 156 x 192 x 25 x 25; at least 2 x 2 x 1 x 1. */
  virtual void
  SetSize(const SizeType & size);
  itkGetConstReferenceMacro(Size, SizeType);

  /** In-plane pixel spacing (mm). Default 1.67, > 0. */
  itkSetClampMacro(PixelSpacing, double, 1e-3, 1e3);
  itkGetConstMacro(PixelSpacing, double);

  /** Distance between slice centres (mm). Default 5, > 0. */
  itkSetClampMacro(SliceSpacing, double, 1e-3, 1e3);
  itkGetConstMacro(SliceSpacing, double);

  /** Width of the box slice profile (mm); 0 means equal to SliceSpacing (no gap). Default 0. */
  itkSetClampMacro(SliceThickness, double, 0.0, 1e3);
  itkGetConstMacro(SliceThickness, double);

  /** Duration of one cardiac cycle (s); the frame interval is this over the number of frames.
   * Default 1.0, > 0. */
  itkSetClampMacro(CycleDuration, double, 1e-3, 100.0);
  itkGetConstMacro(CycleDuration, double);

  /** The field of view's centre relative to the anatomy's centre (mm), so that the ventricle is not
   * on the image's centre voxel. Default (4, -3, 1). */
  itkSetMacro(FieldOfViewOffset, VectorType);
  itkGetConstReferenceMacro(FieldOfViewOffset, VectorType);

  /** Standard deviation of the in-plane Gaussian point-spread function (mm); 0 turns it off.
   * Default 0.8, in [0, 20]. */
  itkSetClampMacro(InPlaneBlurSigma, double, 0.0, 20.0);
  itkGetConstMacro(InPlaneBlurSigma, double);

  /** Samples per pixel and axis in the plane for partial-volume averaging. Default 2, in [1, 8]. */
  itkSetClampMacro(InPlaneSupersampling, unsigned int, 1, 8);
  itkGetConstMacro(InPlaneSupersampling, unsigned int);

  /** Grey value of each tissue before bias and noise. Defaults: left-ventricular blood 220,
   * right-ventricular blood 200, myocardium 60, other tissue 110, air 5. */
  void
  SetTissueIntensity(Tissue tissue, double value);
  double
  GetTissueIntensity(Tissue tissue) const;

  /** Strength of the multiplicative bias field: the bias is exp(BiasAmplitude * q(x)) with q a fixed
   * smooth quadratic form in the field of view's normalised coordinates, |q| <= 1. Default 0.15; 0 turns
   * it off. In [0, 1]. */
  itkSetClampMacro(BiasAmplitude, double, 0.0, 1.0);
  itkGetConstMacro(BiasAmplitude, double);

  /** A surface receive coil: a loop of ReceiveCoilRadius whose plane lies ReceiveCoilDistance from the anatomy's
   * centre, facing it along ReceiveCoilDirection (from the centre towards the coil). Its sensitivity falls with a
   * point's depth d below the plane as the loop's on-axis field, (1 + (d / radius)^2)^(-3/2), normalised to 1 at the
   * centre; it multiplies the bias field, before the noise (a receive coil scales the signal, not the thermal
   * noise). It does not move with the heart. A near coil brightens the cavity's near side and darkens its far
   * side, which is what the shading of Sunnybrook SC-HF-I-2 does to one grey-value split (docs/ACCURACY.md,
   * "A receive coil's falloff on the phantom"). Distance (mm) 0, the default, turns it off. Radius default 60 mm,
   * in [1, 1000]. Direction default (-0.95, -0.3, 0), towards the right ventricle, where a chest coil lies; it is
   * normalised, and must not be zero. */
  itkSetClampMacro(ReceiveCoilDistance, double, 0.0, 1e4);
  itkGetConstMacro(ReceiveCoilDistance, double);
  itkSetClampMacro(ReceiveCoilRadius, double, 1.0, 1e3);
  itkGetConstMacro(ReceiveCoilRadius, double);
  itkSetMacro(ReceiveCoilDirection, VectorType);
  itkGetConstReferenceMacro(ReceiveCoilDirection, VectorType);
  /** The receive coil's sensitivity at a physical point (1 without a coil). */
  double
  GetReceiveCoilSensitivity(const PointType & point) const;

  /** Standard deviation of the Gaussian noise on each channel before the magnitude (grey values);
   * 0 turns noise off. Default 10, >= 0. */
  itkSetClampMacro(NoiseSigma, double, 0.0, 1e6);
  itkGetConstMacro(NoiseSigma, double);

  /** Seed of the noise generator. Default 0. */
  itkSetMacro(Seed, std::uint32_t);
  itkGetConstMacro(Seed, std::uint32_t);

  /** Ground truth. Frame k (0-based) is at cycle phase k / N. */
  double
  GetFramePhase(unsigned int frame) const;
  /** Exact blood-pool volume of a frame (mm^3). */
  double
  GetBloodPoolVolume(unsigned int frame) const;
  /** The exact endocardial surface of a frame as a closed triangle mesh in physical space. */
  MeshType::Pointer
  GetEndocardialMesh(unsigned int frame, unsigned int subdivisions = 5) const;
  /** The endocardial implicit function at a physical point of a frame; negative inside. */
  double
  GetEndocardialImplicitValue(const PointType & point, unsigned int frame) const;
  /** The tissue at a physical point of a frame. */
  Tissue
  GetTissueAt(const PointType & point, unsigned int frame) const;
  /** A box around the blood pool over the whole cycle (see CardiacPhantomAnatomy). */
  PhysicalBox
  GetBloodPoolBoundingBox(double margin = 4.0) const;
  /** Index of the end-systolic frame (the smallest exact volume). */
  unsigned int
  GetEndSystolicFrame() const;
  /** The exact ejection fraction, 1 - ESV / EDV (end-diastole is frame 0, phase 0). */
  double
  GetEjectionFraction() const;

  /** Includes the anatomy's modification time, so that changing the anatomy remakes the image. */
  ModifiedTimeType
  GetMTime() const override;

protected:
  CardiacPhantomImageSource();
  ~CardiacPhantomImageSource() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

  void
  GenerateOutputInformation() override;
  void
  GenerateData() override;

private:
  void
  CheckFrame(unsigned int frame) const;
  double
  EffectiveSliceThickness() const
  {
    return m_SliceThickness > 0.0 ? m_SliceThickness : m_SliceSpacing;
  }
  /** The bias field's exponent argument q in [-1, 1] at normalised coordinates in [-1, 1]^3. */
  static double
  BiasShape(double u, double v, double w);

  AnatomyType::Pointer m_Anatomy;
  SizeType             m_Size;
  double               m_PixelSpacing{ 1.67 };
  double               m_SliceSpacing{ 5.0 };
  double               m_SliceThickness{ 0.0 };
  double               m_CycleDuration{ 1.0 };
  VectorType           m_FieldOfViewOffset;
  double               m_InPlaneBlurSigma{ 0.8 };
  unsigned int         m_InPlaneSupersampling{ 2 };
  double               m_TissueIntensity[5]{ 5.0, 110.0, 60.0, 200.0, 220.0 };
  double               m_BiasAmplitude{ 0.15 };
  double               m_ReceiveCoilDistance{ 0.0 };
  double               m_ReceiveCoilRadius{ 60.0 };
  VectorType           m_ReceiveCoilDirection;
  double               m_NoiseSigma{ 10.0 };
  std::uint32_t        m_Seed{ 0 };
};
} // end namespace itk

#endif
