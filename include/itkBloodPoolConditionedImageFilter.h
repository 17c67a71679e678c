/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolConditionedImageFilter_h
#define itkBloodPoolConditionedImageFilter_h

#include "itkBloodPoolLevels.h"
#include "itkImageToImageFilter.h"

#include <vector>

namespace itk {
/** \class BloodPoolConditionedImageFilter
 * \brief The image the boundary votes run on when only one blood pool is of interest: every step edge but the
 * pool's boundary taken out, the grey values across that boundary kept.
 *
 * Input 0 is the 4-D image (x, y, z, t), input 1 the pool's mask on the same grid
 * (SeededBloodPoolImageFilter's output). With, per frame, the dark and bright levels and the split between
 * them (SetLevels), and q a quarter of their difference, a voxel becomes
 * - the bright level inside the pool, the dark level outside it, more than one pixel in-plane from its
 *   boundary: papillary muscles and trabeculae taken in, neighbouring chambers and fat gone;
 * - within one pixel in-plane of the boundary, its own grey value clamped to [split + q, bright] inside and to
 *   [dark, split - q] outside, so that the step stays where the image puts it, to sub-voxel precision,
 *   wherever the image agrees with the pool, and where it does not (a papillary muscle against the wall,
 *   the cut through a bridge) the step is the pool's.
 * The output has one slice of the dark level more at each end of the slice axis (z), so that the pool is
 * closed where the stack ends, half a slice beyond the last slice, as the summation of discs counts it.
 * Each frame is then mapped linearly onto ReferenceFrame's levels (its dark level to that frame's dark, its
 * bright to its bright), so that one step threshold, chosen in that frame, means the same step in every frame.
 * The blood-wall contrast changes over the cycle (inflow, and at end-systole a box of mostly wall): ACDC
 * patient024's gap between the levels is 349 at end-diastole and 264 in another frame, and against the
 * threshold 175 (half the first) the clamped voxels beside the boundary there, a quarter of 264 either side of
 * the split, did not vote; the surface had holes and the tracked mesh lost 11 ml to its pool
 * (docs/ACCURACY.md, "One contrast for every frame").
 *
 * \par Parameters
 * Levels: one (dark, split, bright) per frame, dark < split < bright. ReferenceFrame: the frame whose levels
 * every frame is mapped onto (default 0).
 *
 * \sa SeededBloodPoolImageFilter, ClusterBoundaryImageFilter
 * \ingroup DynamicSurface
 */
template <typename TInputImage, typename TMaskImage>
class BloodPoolConditionedImageFilter : public ImageToImageFilter<TInputImage, TInputImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(BloodPoolConditionedImageFilter);

  using Self = BloodPoolConditionedImageFilter;
  using Superclass = ImageToImageFilter<TInputImage, TInputImage>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(BloodPoolConditionedImageFilter, ImageToImageFilter);

  static_assert(TInputImage::ImageDimension == 4, "BloodPoolConditionedImageFilter takes x, y, z, t images");

  using ImageType = TInputImage;
  using MaskImageType = TMaskImage;

  /** The pool's mask (non-zero inside), on the image's grid. Required. */
  void
  SetMaskImage(const MaskImageType * mask)
  {
    this->SetNthInput(1, const_cast<MaskImageType *>(mask));
  }
  const MaskImageType *
  GetMaskImage() const
  {
    return dynamic_cast<const MaskImageType *>(this->ProcessObject::GetInput(1));
  }

  /** One (dark, split, bright) per frame. Required. */
  void
  SetLevels(const std::vector<BloodPoolLevels> & levels)
  {
    m_Levels = levels;
    this->Modified();
  }
  const std::vector<BloodPoolLevels> &
  GetLevels() const
  {
    return m_Levels;
  }

  /** The frame whose levels every frame's output is mapped onto. Default 0; within the image's frames. */
  itkSetMacro(ReferenceFrame, unsigned int);
  itkGetConstMacro(ReferenceFrame, unsigned int);

protected:
  BloodPoolConditionedImageFilter() { this->SetNumberOfRequiredInputs(2); }
  ~BloodPoolConditionedImageFilter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

  void
  VerifyPreconditions() ITKv5_CONST override;
  void
  GenerateOutputInformation() override;
  void
  GenerateInputRequestedRegion() override;
  void
  EnlargeOutputRequestedRegion(DataObject * output) override;
  void
  GenerateData() override;

private:
  std::vector<BloodPoolLevels> m_Levels;
  unsigned int                 m_ReferenceFrame{ 0 };
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkBloodPoolConditionedImageFilter.hxx"
#endif

#endif
