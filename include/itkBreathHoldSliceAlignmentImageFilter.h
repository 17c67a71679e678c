/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBreathHoldSliceAlignmentImageFilter_h
#define itkBreathHoldSliceAlignmentImageFilter_h

#include "itkImageToImageFilter.h"

#include <array>
#include <vector>

namespace itk {
/** \class BreathHoldSliceAlignmentImageFilter
 * \brief A short-axis cine stack whose slices are moved in-plane, by whole pixels, so that each slice's blood pool
 * lies over its neighbour's: the heart held at one place over the breath-holds.
 *
 * Each slice of a cine stack is acquired in its own breath-hold, and a patient who does not hold the same breath
 * each time puts the heart a few millimetres elsewhere in each slice. The blood pool (SeededBloodPoolImageFilter)
 * follows the cavity from slice to slice by its overlap with the neighbouring slice's, and a small end-systolic
 * cavity shifted by more than its radius against its neighbour loses it: the five ACDC studies with their slices
 * shifted by up to 6 mm (`scripts/nifti-slice-shift.py`) lost their end-systolic pool on two of them
 * (docs/ACCURACY.md, "Slices shifted between breath-holds").
 *
 * The pool of a first pass is given (SetMaskImage, on the input's grid). At Frame (a frame whose pool reaches
 * every slice: the composite takes the one its first mesh is built at), from the middle one of the slices that
 * hold pool outwards, each slice is given the whole-pixel move, within MaximumOffset of its inner neighbour's, that
 * lays its pool most over its inner neighbour's as aligned (of equal ones the smallest). It keeps its neighbour's
 * move where that lays it over within AgreementGain of the most (a cavity's shape changes from slice to slice, and
 * a smaller gain moves the slices of an aligned stack by a pixel back and forth). Overlap, not the pools' centres:
 * a pool that takes in a neighbour has its centre there. The pool's two end slices keep their neighbour's move: an
 * end slice's pool is partial (the apex's cap; the base, open to the atrium or the outflow tract: Sunnybrook
 * SC-HF-I-1's slice 10, whose pool would be moved 10 mm). Each slice is then moved back by its offset in every
 * frame (the breath-hold is one per slice, for the whole cycle). Whole pixels, so that no grey value is
 * interpolated: the pool's levels see the voxels as acquired. Pixels the move brings in from beyond the image's
 * edge repeat its last row or column. A slice without pool, or beside one without, keeps its neighbour's offset. A
 * stack whose offsets are all 0 passes unchanged, its pixels shared.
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

  using ImageType = TImage;
  using MaskImageType = TMaskImage;
  using PointType = typename ImageType::PointType;
  /** A spatial point (x, y, z), as the meshes hold them. */
  using SpatialPointType = Point<double, 3>;
  /** A slice's in-plane move, in pixels along the image's first two axes. */
  using SliceOffset = std::array<IndexValueType, 2>;

  /** The largest move of a slice against its inner neighbour (mm), and the share of agreement a move must gain. */
  static constexpr double MaximumOffset = 12.0;
  static constexpr double AgreementGain = 0.05;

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

  /** The frame whose pool the slices are aligned by. Default 0; within the image's frames. */
  itkSetMacro(Frame, unsigned int);
  itkGetConstMacro(Frame, unsigned int);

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
  /** The offset at a continuous slice index: a slice's own near its plane, a half cosine between two slices', the
   * end slices' beyond them. */
  std::array<double, 2>
  OffsetAt(double slice) const;
  SpatialPointType
  Moved(const SpatialPointType & point, double sign) const;

  unsigned int             m_Frame{ 0 };
  std::vector<SliceOffset> m_SliceOffsets;
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkBreathHoldSliceAlignmentImageFilter.hxx"
#endif

#endif
