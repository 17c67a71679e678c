/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkNoiseAdaptiveSmoothingImageFilter_h
#define itkNoiseAdaptiveSmoothingImageFilter_h

#include "itkImageToImageFilter.h"
#include "itkPhysicalBox.h"

namespace itk {
/** \class NoiseAdaptiveSmoothingImageFilter
 * \brief A cine smoothed in-plane just enough that its noise in the box lies at most MaximumNoiseRatio of the
 * blood-wall contrast there; a cine already that quiet passes unchanged.
 *
 * The blood pool is found at a grey-value split (SeededBloodPoolImageFilter): where the noise is a large share of
 * the contrast between blood and wall, blood voxels fall below the split and wall voxels above it, the opening cuts
 * the cavity into pieces, and a slice keeps one of them. The five ACDC studies with Rician noise of a tenth of
 * their bright level added (noise 0.19-0.25 of the contrast, against 0.03-0.06 as acquired) lost an apical slice,
 * cut slices across and went 4.3 mm from the experts' outline (docs/ACCURACY.md, "Noisier scans").
 *
 * Measured in the box (SetBoundingBox, the region the pool is looked for in), over every frame and slice:
 * - the noise: the median absolute finest-level diagonal Haar detail of 2 x 2 pixel blocks, over 0.6745 (a
 *   Gaussian's median absolute deviation); the diagonal detail of a smooth image or of a straight edge is near
 *   zero, and an oblique or curved edge (a cavity's) crosses few blocks, so the median sees the noise, not the
 *   anatomy. Noise correlated between neighbouring pixels (a zero-filled or interpolated reconstruction) reads
 *   lower than it is;
 * - the contrast: the blood and wall levels of the reference frame's voxels in the box (BloodPoolLevels::OfBox,
 *   the levels `--threshold auto` is half of).
 *
 * Where their ratio exceeds MaximumNoiseRatio, every slice of every frame is smoothed in-plane by the discrete
 * Gaussian (DiscreteGaussianImageFilter over the first two axes, in pixels) whose noise gain (the root of its
 * kernel's sum of squares) is MaximumNoiseRatio over the ratio, at most MaximumSmoothingSigma pixels (wider, it
 * would blur the wall itself, 6-12 mm thick, into the cavity; the noise then stays above the ratio:
 * GetSmoothedNoiseRatio, which the composite warns of). Neither the
 * slices nor the frames are mixed: slices lie 5-10 mm apart, and a frame's neighbours hold the wall elsewhere.
 * MaximumNoiseRatio lies above the default phantom's ratio (0.087) and the seven real studies' (0.030-0.058),
 * whose results the method was measured on: they pass unchanged, bit for bit.
 * \ingroup DynamicSurface
 */
template <typename TImage>
class NoiseAdaptiveSmoothingImageFilter : public ImageToImageFilter<TImage, TImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(NoiseAdaptiveSmoothingImageFilter);

  using Self = NoiseAdaptiveSmoothingImageFilter;
  using Superclass = ImageToImageFilter<TImage, TImage>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(NoiseAdaptiveSmoothingImageFilter, ImageToImageFilter);

  static_assert(TImage::ImageDimension == 4, "NoiseAdaptiveSmoothingImageFilter takes x, y, z, t images");

  using ImageType = TImage;
  using RegionType = typename ImageType::RegionType;

  /** The noise the method keeps, as a share of the blood-wall contrast, and the widest smoothing it applies. */
  static constexpr double MaximumNoiseRatio = 0.12;
  static constexpr double MaximumSmoothingSigma = 3.0; // pixels

  /** The box the noise and the contrast are measured in (the chamber's). Required. */
  void
  SetBoundingBox(const PhysicalBox & box)
  {
    m_BoundingBox = box;
    m_HasBoundingBox = true;
    this->Modified();
  }
  const PhysicalBox &
  GetBoundingBox() const
  {
    return m_BoundingBox;
  }

  /** The frame whose box voxels give the contrast. Default 0; within the image's frames. */
  itkSetMacro(ReferenceFrame, unsigned int);
  itkGetConstMacro(ReferenceFrame, unsigned int);

  /** After Update(): the noise's standard deviation and the blood-wall contrast in the box (grey values), their
   * ratio, and the Gaussian's sigma in pixels (0: the input passed unchanged). */
  itkGetConstMacro(NoiseSigma, double);
  itkGetConstMacro(Contrast, double);
  itkGetConstMacro(NoiseRatio, double);
  itkGetConstMacro(SmoothingSigma, double);
  /** After Update(): the ratio left after the smoothing (MaximumNoiseRatio unless the smoothing was capped at
   * MaximumSmoothingSigma; the ratio itself where there was none). */
  itkGetConstMacro(SmoothedNoiseRatio, double);

  /** The noise's standard deviation in a region of a cine, from its 2 x 2 blocks' diagonal detail (see above);
   * 0 where the region has no 2 x 2 block. */
  static double
  NoiseOf(const ImageType * image, const RegionType & region);

  /** The noise gain of the 2-D discrete Gaussian of sigma pixels this filter applies (1 at sigma 0). */
  static double
  NoiseGain(double sigma);

  /** The sigma in pixels whose NoiseGain is gain (0 for a gain of at least 1; at most MaximumSmoothingSigma). */
  static double
  SigmaForGain(double gain);

protected:
  NoiseAdaptiveSmoothingImageFilter() = default;
  ~NoiseAdaptiveSmoothingImageFilter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

  void
  VerifyPreconditions() ITKv5_CONST override;
  void
  GenerateInputRequestedRegion() override;
  void
  EnlargeOutputRequestedRegion(DataObject * output) override;
  void
  GenerateData() override;

private:
  PhysicalBox  m_BoundingBox;
  bool         m_HasBoundingBox{ false };
  unsigned int m_ReferenceFrame{ 0 };
  double       m_NoiseSigma{ 0.0 };
  double       m_Contrast{ 0.0 };
  double       m_NoiseRatio{ 0.0 };
  double       m_SmoothingSigma{ 0.0 };
  double       m_SmoothedNoiseRatio{ 0.0 };
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkNoiseAdaptiveSmoothingImageFilter.hxx"
#endif

#endif
