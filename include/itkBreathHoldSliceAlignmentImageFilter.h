/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBreathHoldSliceAlignmentImageFilter_h
#define itkBreathHoldSliceAlignmentImageFilter_h

#include "itkBloodPoolSliceDistance.h"
#include "itkImageToImageFilter.h"

#include <array>
#include <type_traits>
#include <vector>

namespace itk {
/** \class BreathHoldSliceAlignmentImageFilter
 * \brief A short-axis cine stack whose slices are moved in-plane, by whole pixels, where a slice's blood pool lies
 * off the line through its two neighbours': the heart held at one place over the breath-holds.
 *
 * Each slice of a cine stack is acquired in its own breath-hold, and a patient who does not hold the same breath
 * each time puts the heart a few millimetres elsewhere in each slice. The blood pool (SeededBloodPoolImageFilter)
 * follows the cavity from slice to slice by its overlap with the neighbouring slice's, and a small end-systolic
 * cavity shifted by more than its radius against its neighbour loses it: the five ACDC studies with their slices
 * shifted by up to 6 mm (`scripts/nifti-slice-shift.py`) lost their end-systolic pool on three of them
 * (docs/ACCURACY.md, "Slices shifted between breath-holds").
 *
 * The pool of a first pass is given (SetMaskImage, on the input's grid). In every frame, for each two neighbouring
 * slices that hold pool, the whole-pixel step (within MaximumStep) by which the one's cavity lies off the other's
 * is the one that lays their outlines most evenly apart: the least mean absolute deviation, from its median, of
 * the difference of their signed distance maps over both outlines. A cavity that tapers towards the apex has its
 * two outlines a uniform widening apart there; an overlap would not tell a small pool's place inside a larger one.
 * Each step's median over the frames gives the cavity's path through the slices: a breath-hold puts the heart
 * elsewhere for the whole cycle, while the cavity's shape changes through it.
 *
 * The path of an aligned stack is not straight either: the ventricle's axis runs oblique to the slices and bends
 * (Sunnybrook SC-HF-I-2's cavity moves 5-6 pixels over three slices, in the experts' contours too). A shifted
 * slice lies off the line through its two neighbours' places. The slice furthest off it, where over MaximumKink,
 * is moved onto it, by whole pixels, until none is. The pool's two end slices are left as they are and do not
 * count as neighbours: their pools are partial (the apex's cap; the base, open to the atrium or the outflow tract),
 * and their places say little of where the heart lay; nor is a slice without pool. Each moved slice is moved in every
 * frame (the breath-hold is one per slice, for the whole cycle). Whole pixels, so that no grey value is interpolated:
 * the pool's levels see the voxels as acquired. Pixels the move brings in from beyond the image's edge repeat its last
 * row or column. A stack whose offsets are all 0 passes unchanged, its pixels shared.
 *
 * The meshes of the aligned stack are moved back by AcquiredPoint: each point by its slice's offset over the inner
 * 0.6 of the gaps either side of the slice's plane, along a half cosine from one slice's to the next's in between, so
 * that each mesh cuts every slice as acquired where its aligned one cut the
 * aligned slice. An in-plane move that depends only on the position along the slice axis keeps every volume (a
 * shear).
 * \ingroup DynamicSurface
 */
template <typename TImage, typename TMaskImage>
class BreathHoldSliceAlignmentImageFilter : public ImageToImageFilter<TImage, TImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(BreathHoldSliceAlignmentImageFilter);

  using Self = BreathHoldSliceAlignmentImageFilter;
  using Superclass = ImageToImageFilter<TImage, TImage>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(BreathHoldSliceAlignmentImageFilter, ImageToImageFilter);

  static_assert(TImage::ImageDimension == 4, "BreathHoldSliceAlignmentImageFilter takes x, y, z, t images");
  static_assert(std::is_same<TMaskImage, BloodPoolSliceDistance::PoolImageType>::value,
                "BreathHoldSliceAlignmentImageFilter's mask is the pool's: itk::Image<unsigned char, 4>");

  using ImageType = TImage;
  using MaskImageType = TMaskImage;
  using PointType = typename ImageType::PointType;
  /** A spatial point (x, y, z), as the meshes hold them. */
  using SpatialPointType = Point<double, 3>;
  /** A slice's in-plane move, in pixels along the image's first two axes. */
  using SliceOffset = std::array<IndexValueType, 2>;

  /** The largest step between two neighbouring slices' cavities that is looked for (mm), and how far (mm) a slice's
   * cavity may lie off the line through its two neighbours' before the slice is moved. */
  static constexpr double MaximumStep = 12.0;
  static constexpr double MaximumKink = 2.5;

  /** The blood pool of a first pass (non-zero inside), on the input's grid. Required. */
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

  /** After Update(): each slice's offset (index along the third axis from the image's first slice): the output's
   * slice z at pixel (i, j) is the input's at (i + offset[0], j + offset[1]). */
  const std::vector<SliceOffset> &
  GetSliceOffsets() const
  {
    return m_SliceOffsets;
  }
  /** After Update(): some slice was moved. */
  bool
  IsAligned() const;
  /** After Update(): the largest offset in mm. */
  double
  GetLargestOffset() const;

  /** After Update(): a point of the aligned stack where it lies in the stack as acquired, and back. */
  SpatialPointType
  AcquiredPoint(const SpatialPointType & aligned) const;
  SpatialPointType
  AlignedPoint(const SpatialPointType & acquired) const;

protected:
  BreathHoldSliceAlignmentImageFilter();
  ~BreathHoldSliceAlignmentImageFilter() override = default;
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
  /** For each slice z but the last, in every frame where z and z + 1 both hold pool, the step by which z + 1's
   * cavity lies off z's (pixels). */
  std::vector<std::vector<SliceOffset>>
  MeasuredSteps() const;
  /** The offset at a continuous slice index: a slice's own near its plane, a half cosine between two slices', the
   * end slices' beyond them. */
  std::array<double, 2>
  OffsetAt(double slice) const;
  SpatialPointType
  Moved(const SpatialPointType & point, double sign) const;

  std::vector<SliceOffset> m_SliceOffsets;
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkBreathHoldSliceAlignmentImageFilter.hxx"
#endif

#endif
