/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBoundaryVotesToPointSetFilter_h
#define itkBoundaryVotesToPointSetFilter_h

#include "itkProcessObject.h"
#include "itkPointSet.h"
#include "itkDefaultStaticMeshTraits.h"
#include "itkPhysicalBox.h"

namespace itk {
/** \class BoundaryVotesToPointSetFilter
 * \brief Face probabilities (ClusterBoundaryImageFilter's output) to weighted points in space or
 * space-time (the paper's 2.1 and 3.2).
 *
 * Every face with a probability above MinimumWeight becomes a point at the face's centre (or, given the
 * face crossings, where the boundary crosses the face's segment), in physical
 * coordinates (mm, the image's direction and origin applied), weighted by its probability (the point
 * data). For a 4-D image the fourth coordinate is time as a length, so that space and time share one
 * metric: frame index (continuous: a face between frames t and t + 1 is at t + 0.5) times TimeScale
 * (mm per frame). Frame i therefore lies at the time coordinate i * TimeScale.
 *
 * Optionally only faces whose spatial centre lies in a physical bounding box are kept; the filter then
 * asks its input only for the voxels around the box, so an upstream boundary filter runs there alone.
 * \ingroup DynamicSurface
 */
template <typename TInputImage,
          typename TOutputPointSet =
            PointSet<float,
                     TInputImage::ImageDimension,
                     DefaultStaticMeshTraits<float, TInputImage::ImageDimension, TInputImage::ImageDimension, double>>>
class BoundaryVotesToPointSetFilter : public ProcessObject
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(BoundaryVotesToPointSetFilter);

  using Self = BoundaryVotesToPointSetFilter;
  using Superclass = ProcessObject;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(BoundaryVotesToPointSetFilter, ProcessObject);

  static constexpr unsigned int ImageDimension = TInputImage::ImageDimension;
  static constexpr unsigned int SpatialDimension = ImageDimension < 3 ? ImageDimension : 3;

  using InputImageType = TInputImage;
  using OutputPointSetType = TOutputPointSet;
  using PointType = typename OutputPointSetType::PointType;
  using RegionType = typename InputImageType::RegionType;

  void
  SetInput(const InputImageType * image);
  const InputImageType *
  GetInput() const;

  /** Optional: ClusterBoundaryImageFilter's face-crossing output. With it, a point sits where the
   * boundary crosses its face's segment (sub-voxel) instead of at the face's centre. */
  void
  SetFaceCrossing(const InputImageType * crossing);
  const InputImageType *
  GetFaceCrossing() const;
  OutputPointSetType *
  GetOutput();

  /** Millimetres per frame for the time coordinate of 4-D input. Default 1; > 0. Unused for 2-D and
   * 3-D input. */
  itkSetMacro(TimeScale, double);
  itkGetConstMacro(TimeScale, double);

  /** Faces with a probability at or below this are dropped. Default 0 (keep every voted face);
   * in [0, 1). */
  itkSetMacro(MinimumWeight, double);
  itkGetConstMacro(MinimumWeight, double);

  /** Keep only faces whose spatial centre lies in this box (mm). Off by default. */
  void
  SetBoundingBox(const PhysicalBox & box);
  itkGetConstReferenceMacro(BoundingBox, PhysicalBox);
  itkSetMacro(UseBoundingBox, bool);
  itkGetConstMacro(UseBoundingBox, bool);
  itkBooleanMacro(UseBoundingBox);

  /** The index region of the input that holds the faces of the bounding box (the whole image without
   * one). */
  RegionType
  ComputeInputRegion() const;

protected:
  BoundaryVotesToPointSetFilter();
  ~BoundaryVotesToPointSetFilter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

  using DataObjectPointer = DataObject::Pointer;
  using Superclass::MakeOutput;
  DataObjectPointer MakeOutput(DataObjectPointerArraySizeType) override;
  void
  VerifyPreconditions() ITKv5_CONST override;
  /** A point set carries no image information: nothing to copy from the input. */
  void
  GenerateOutputInformation() override
  {
  }
  void
  GenerateInputRequestedRegion() override;
  void
  GenerateData() override;

private:
  double      m_TimeScale{ 1.0 };
  double      m_MinimumWeight{ 0.0 };
  PhysicalBox m_BoundingBox;
  bool        m_UseBoundingBox{ false };
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkBoundaryVotesToPointSetFilter.hxx"
#endif

#endif
