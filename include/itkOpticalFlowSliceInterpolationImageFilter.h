/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkOpticalFlowSliceInterpolationImageFilter_h
#define itkOpticalFlowSliceInterpolationImageFilter_h

#include "itkHierarchicalLucasKanadeFlowImageFilter.h"
#include "itkImageToImageFilter.h"

#include <algorithm>

namespace itk {
/** \class OpticalFlowSliceInterpolationImageFilterEnums
 * \brief How OpticalFlowSliceInterpolationImageFilter makes the new slices.
 * \ingroup DynamicSurface
 */
class OpticalFlowSliceInterpolationImageFilterEnums
{
public:
  /** OpticalFlow: both neighbours warped toward the new slice's position along their flow, then blended by
   * distance (the paper's 5.2). Linear: the neighbours blended by distance, pixel by pixel. */
  enum class Interpolation : uint8_t
  {
    OpticalFlow = 0,
    Linear = 1
  };
};

inline std::ostream &
operator<<(std::ostream & os, const OpticalFlowSliceInterpolationImageFilterEnums::Interpolation value)
{
  return os << (value == OpticalFlowSliceInterpolationImageFilterEnums::Interpolation::OpticalFlow ? "OpticalFlow"
                                                                                                   : "Linear");
}

/** \class OpticalFlowSliceInterpolationImageFilter
 * \brief Slice enrichment: K new slices between every pair of neighbouring slices, made by optical flow
 * so that edges stay sharp (the paper's 5.2).
 *
 * Cine short-axis stacks have slices 5 to 10 mm apart and pixels of 1.3 to 1.7 mm. Along SliceAxis
 * (default: the spatial axis of the largest spacing) this filter inserts NumberOfInsertedSlices slices
 * between neighbours (default: the K that brings the new spacing closest to the mean in-plane spacing,
 * round(s / p) - 1). For each pair A, B the dense flows A -> B and B -> A are estimated by
 * HierarchicalLucasKanadeFlowImageFilter; the slice at fraction a of the way from A to B is
 * (1 - a) A(y - a u_AB(y)) + a B(y - (1 - a) u_BA(y)): each neighbour is moved the part of the way
 * that separates it from the new slice, and the nearer one weighs more. Interpolation Linear gives
 * (1 - a) A + a B instead, for comparison.
 *
 * Input slice j becomes output slice j (K + 1), unchanged; the spacing along the axis is divided by
 * K + 1 and origin and direction are kept, so the output overlays the input in physical space. A 4-D
 * image (axis 3 is time) is enriched frame by frame; all pairs of all frames run in parallel, and the
 * result does not depend on the number of threads.
 * \ingroup DynamicSurface
 */
template <typename TImage>
class OpticalFlowSliceInterpolationImageFilter : public ImageToImageFilter<TImage, TImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(OpticalFlowSliceInterpolationImageFilter);

  using Self = OpticalFlowSliceInterpolationImageFilter;
  using Superclass = ImageToImageFilter<TImage, TImage>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(OpticalFlowSliceInterpolationImageFilter, ImageToImageFilter);

  static constexpr unsigned int ImageDimension = TImage::ImageDimension;
  static_assert(ImageDimension == 3 || ImageDimension == 4,
                "OpticalFlowSliceInterpolationImageFilter takes 3-D images or 4-D images whose axis 3 is time");
  using ImageType = TImage;
  using PixelType = typename TImage::PixelType;
  using InterpolationEnum = OpticalFlowSliceInterpolationImageFilterEnums::Interpolation;
  using FlowEstimatorType = HierarchicalLucasKanadeFlowImageFilter<Image<float, 2>>;

  /** The spatial axis (0, 1 or 2) along which slices are inserted; setting it turns the automatic choice
   * (the axis of the largest spacing) off. */
  void
  SetSliceAxis(unsigned int axis);
  itkGetConstMacro(SliceAxis, unsigned int);
  itkSetMacro(AutomaticSliceAxis, bool);
  itkGetConstMacro(AutomaticSliceAxis, bool);
  itkBooleanMacro(AutomaticSliceAxis);

  /** K, the slices inserted between neighbours, >= 0 (0 copies the image); setting it turns the automatic
   * choice (new spacing closest to the in-plane spacing) off. */
  void
  SetNumberOfInsertedSlices(int count);
  itkGetConstMacro(NumberOfInsertedSlices, unsigned int);
  itkSetMacro(AutomaticNumberOfInsertedSlices, bool);
  itkGetConstMacro(AutomaticNumberOfInsertedSlices, bool);
  itkBooleanMacro(AutomaticNumberOfInsertedSlices);

  /** OpticalFlow (default) or Linear. */
  itkSetEnumMacro(Interpolation, InterpolationEnum);
  itkGetEnumMacro(Interpolation, InterpolationEnum);

  /** The flow estimator whose settings (levels, iterations, window) the OpticalFlow mode uses; changing
   * them modifies this filter. */
  FlowEstimatorType *
  GetFlowEstimator()
  {
    return m_FlowEstimator.GetPointer();
  }
  const FlowEstimatorType *
  GetFlowEstimator() const
  {
    return m_FlowEstimator.GetPointer();
  }

  /** After UpdateOutputInformation(): the axis and K this run uses (the automatic choices resolved). */
  itkGetConstMacro(ResolvedSliceAxis, unsigned int);
  itkGetConstMacro(ResolvedNumberOfInsertedSlices, unsigned int);

  /** The spatial axis (0 to 2) of the largest spacing, the last of equal ones: the automatic slice axis. */
  static unsigned int
  LargestSpacingAxis(const typename ImageType::SpacingType & spacing);
  /** The mean spacing of the two spatial axes other than sliceAxis. */
  static double
  InPlaneSpacing(const typename ImageType::SpacingType & spacing, unsigned int sliceAxis);

  /** The automatic K for a slice spacing and an in-plane spacing: round(slice / inPlane) - 1, at least 0. */
  static unsigned int
  AutomaticInsertedSlicesFor(double sliceSpacing, double inPlaneSpacing);

  ModifiedTimeType
  GetMTime() const override
  {
    return std::max(Superclass::GetMTime(), m_FlowEstimator->GetMTime());
  }

protected:
  OpticalFlowSliceInterpolationImageFilter();
  ~OpticalFlowSliceInterpolationImageFilter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

  void
  GenerateOutputInformation() override;
  void
  GenerateInputRequestedRegion() override;
  void
  EnlargeOutputRequestedRegion(DataObject * output) override;
  void
  GenerateData() override;

private:
  unsigned int                        m_SliceAxis{ 2 };
  bool                                m_AutomaticSliceAxis{ true };
  unsigned int                        m_NumberOfInsertedSlices{ 0 };
  bool                                m_AutomaticNumberOfInsertedSlices{ true };
  InterpolationEnum                   m_Interpolation{ InterpolationEnum::OpticalFlow };
  typename FlowEstimatorType::Pointer m_FlowEstimator;
  unsigned int                        m_ResolvedSliceAxis{ 2 };
  unsigned int                        m_ResolvedNumberOfInsertedSlices{ 0 };
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkOpticalFlowSliceInterpolationImageFilter.hxx"
#endif

#endif
