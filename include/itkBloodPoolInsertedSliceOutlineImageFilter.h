/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBloodPoolInsertedSliceOutlineImageFilter_h
#define itkBloodPoolInsertedSliceOutlineImageFilter_h

#include "itkBloodPoolLevels.h"
#include "itkBloodPoolSliceDistance.h"
#include "itkImageToImageFilter.h"

#include <type_traits>

namespace itk {
/** \class BloodPoolInsertedSliceOutlineImageFilter
 * \brief Puts the blood pool's outline into the slices that slice enrichment inserted, where a linear blend of
 * the two acquired slices loses it.
 *
 * Input 0 is the enriched, conditioned 4-D image (x, y, z, t: BloodPoolConditionedImageFilter's output after
 * OpticalFlowSliceInterpolationImageFilter), input 1 the pool's mask on the acquired grid
 * (SeededBloodPoolImageFilter's output). The slices of input 0 that lie on an acquired slice are passed through.
 * In each inserted slice, the pool's outline is interpolated from its two acquired neighbours' by shape-based
 * interpolation: their in-plane signed distances to the pool, blended by the slice's position between them. A
 * pool that is absent from one neighbour (past the stack's ends, or beyond the last slice it reaches) ends
 * half-way, as the summation of discs counts it. Then only the voxels more than a pixel on the wrong side of that
 * outline move: one inside it but below the split is raised to split + q, one outside it but above the split
 * lowered to split - q, q a quarter of the gap between the levels. The rest, and every voxel within a pixel of
 * the outline, keep the blend's sub-voxel step.
 *
 * Why: midway between two slices 10 mm apart the linear blend's step across a moving pool's boundary is about
 * half the blood-wall gap, the automatic threshold itself; the windows there vote only now and then, the 4-D
 * surface is thinly supported, and the tracked vertices lose it (SC-HF-I-1: 132,557 steps without a
 * projection over the cycle, the mesh growing from 14 k to 56 k vertices; docs/ACCURACY.md). Moving every
 * voxel of the inserted slices to its side's level (the full clamp), or every wrong-side voxel, makes the
 * tracking faster still, but shifts the phantom's surface outwards by about 0.1 mm; sparing the pixel next to
 * the outline keeps the phantom's numbers.
 *
 * \par Parameters
 * Levels: the dark, split and bright levels every frame of input 0 is mapped onto (the conditioned image's
 * reference frame's), dark < split < bright. Required.
 *
 * \par References
 * S. P. Raya, J. K. Udupa, "Shape-based interpolation of multidimensional objects", IEEE TMI 9(1), 1990,
 * doi:10.1109/42.52980.
 *
 * \sa BloodPoolConditionedImageFilter, OpticalFlowSliceInterpolationImageFilter, SeededBloodPoolImageFilter,
 *     BloodPoolSliceDistance (the slices' distance maps)
 * \ingroup DynamicSurface
 */
template <typename TImage, typename TMaskImage>
class BloodPoolInsertedSliceOutlineImageFilter : public ImageToImageFilter<TImage, TImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(BloodPoolInsertedSliceOutlineImageFilter);

  using Self = BloodPoolInsertedSliceOutlineImageFilter;
  using Superclass = ImageToImageFilter<TImage, TImage>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(BloodPoolInsertedSliceOutlineImageFilter, ImageToImageFilter);

  static_assert(TImage::ImageDimension == 4, "BloodPoolInsertedSliceOutlineImageFilter takes x, y, z, t images");
  static_assert(std::is_same<TMaskImage, BloodPoolSliceDistance::PoolImageType>::value,
                "the mask is the pool's, as BloodPoolSliceDistance measures it");
  using ImageType = TImage;
  using MaskImageType = TMaskImage;

  /** The pool's mask (non-zero inside) on the acquired grid, with the image's frames. Required. */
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

  /** The levels input 0's frames are mapped onto. Required (dark < split < bright). */
  void
  SetLevels(const BloodPoolLevels & levels)
  {
    m_Levels = levels;
    m_HasLevels = true;
    this->Modified();
  }
  const BloodPoolLevels &
  GetLevels() const
  {
    return m_Levels;
  }

  /** After Update(): the voxels of the inserted slices moved to the outline's side. */
  itkGetConstMacro(NumberOfMovedVoxels, SizeValueType);

protected:
  BloodPoolInsertedSliceOutlineImageFilter() { this->SetNumberOfRequiredInputs(2); }
  ~BloodPoolInsertedSliceOutlineImageFilter() override = default;

  void
  PrintSelf(std::ostream & os, Indent indent) const override;

  void
  VerifyPreconditions() ITKv5_CONST override;

  /** The mask lies on the acquired grid, input 0 on the enriched one: GenerateData checks that they differ
   * only in their slices. */
  void
  VerifyInputInformation() ITKv5_CONST override
  {
  }

  void
  GenerateInputRequestedRegion() override;

  void
  EnlargeOutputRequestedRegion(DataObject * output) override;

  void
  GenerateData() override;

private:
  BloodPoolLevels m_Levels;
  bool            m_HasLevels{ false };
  SizeValueType   m_NumberOfMovedVoxels{ 0 };
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkBloodPoolInsertedSliceOutlineImageFilter.hxx"
#endif

#endif
