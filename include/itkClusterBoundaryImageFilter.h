/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkClusterBoundaryImageFilter_h
#define itkClusterBoundaryImageFilter_h

#include "itkImageToImageFilter.h"
#include "itkVector.h"

#include <vector>

namespace itk {
/** \class ClusterBoundaryImageFilterEnums
 * \brief The 2-means methods of ClusterBoundaryImageFilter.
 * \ingroup DynamicSurface
 */
class ClusterBoundaryImageFilterEnums
{
public:
  /** Exact: sort the window and scan every split, the global optimum. Lloyd: the paper's iteration
   * from the mid-range threshold to its fixed point, a local optimum, faster. */
  enum class TwoMeansMethod : uint8_t
  {
    Exact = 0,
    Lloyd = 1
  };
};

inline std::ostream &
operator<<(std::ostream & os, const ClusterBoundaryImageFilterEnums::TwoMeansMethod value)
{
  return os << (value == ClusterBoundaryImageFilterEnums::TwoMeansMethod::Exact ? "Exact" : "Lloyd");
}

/** \class ClusterBoundaryImageFilter
 * \brief Boundary probability on the faces between voxels by local 2-means voting (the paper's 2.1).
 *
 * For every voxel's window (a box of Radius voxels per axis, time included for 4-D images, clipped at
 * the image's border) the window's intensities are split into two clusters by 2-means. A window votes
 * only if each cluster holds more than MinimumClusterFraction of the window's voxels and the cluster
 * means differ by more than StepThreshold (the user's tau, in grey values). A voting window adds one
 * vote to every face between two face-adjacent voxels of the window that fall in different clusters.
 * Each face's votes are divided by the number of windows that cover both of its voxels, so the output
 * is a boundary probability in [0, 1].
 *
 * The 2-means is exact by default: in 1-D the optimal two clusters are contiguous in sorted order, so
 * sorting the window and scanning all split points with prefix sums finds the global minimum of the
 * within-cluster sum of squares, the optimum that the paper's Lloyd iteration approaches (and may
 * miss). Ties in the objective go to the lowest split. TwoMeansMethod Lloyd runs the paper's iteration
 * to its fixed point instead (provably finite; faster, a local optimum). Either way a window whose
 * intensity range is at most tau is rejected before clustering: its cluster means cannot differ by
 * more than tau.
 *
 * Output pixel d of voxel x is the probability of the face between x and x + e_d; it is 0 for the last
 * voxel along d. The second output, GetFaceCrossingOutput(), goes beyond the paper's face centres: its
 * component d is where along the segment from x to x + e_d (0 to 1) the voting windows' mid-level between
 * their cluster means is crossed, by linear interpolation, averaged over the voting windows (0.5 where
 * no window voted). It puts the weighted points at sub-voxel positions, which removes most of the
 * staircase of the voxel faces (BoundaryVotesToPointSetFilter::SetFaceCrossing). Two passes, each multithreaded without
 * shared writes: every window's split threshold, then every face's votes gathered from the windows that cover it. The
 * result does not depend on the number of threads, and a requested sub-region (a bounding box) gives the same values as
 * the whole.
 *
 * \ingroup DynamicSurface
 */
template <typename TInputImage,
          typename TOutputImage = Image<Vector<float, TInputImage::ImageDimension>, TInputImage::ImageDimension>>
class ClusterBoundaryImageFilter : public ImageToImageFilter<TInputImage, TOutputImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(ClusterBoundaryImageFilter);

  using Self = ClusterBoundaryImageFilter;
  using Superclass = ImageToImageFilter<TInputImage, TOutputImage>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(ClusterBoundaryImageFilter, ImageToImageFilter);

  static constexpr unsigned int ImageDimension = TInputImage::ImageDimension;

  using InputImageType = TInputImage;
  using OutputImageType = TOutputImage;
  using InputPixelType = typename InputImageType::PixelType;
  using OutputPixelType = typename OutputImageType::PixelType;
  using RegionType = typename InputImageType::RegionType;
  using IndexType = typename InputImageType::IndexType;
  using SizeType = typename InputImageType::SizeType;
  using RadiusType = SizeType;

  /** Window radius per axis (voxels; time is the last axis of a 4-D image). Default 1 on every axis,
   * giving 3^N voxels; each component at least 1. */
  itkSetMacro(Radius, RadiusType);
  itkGetConstReferenceMacro(Radius, RadiusType);
  void
  SetRadius(SizeValueType r)
  {
    RadiusType radius;
    radius.Fill(r);
    this->SetRadius(radius);
  }

  /** The step test, tau: the two cluster means must differ by more than this (grey values).
   * Default 50; at least 0. */
  itkSetMacro(StepThreshold, double);
  itkGetConstMacro(StepThreshold, double);

  /** The significance test: each cluster must hold more than this fraction of the window's voxels.
   * Default 0.1; in (0, 0.5). */
  itkSetMacro(MinimumClusterFraction, double);
  itkGetConstMacro(MinimumClusterFraction, double);

  using TwoMeansMethodEnum = ClusterBoundaryImageFilterEnums::TwoMeansMethod;
  /** How each window is split into two clusters. Default Exact. */
  itkSetEnumMacro(TwoMeansMethod, TwoMeansMethodEnum);
  itkGetEnumMacro(TwoMeansMethod, TwoMeansMethodEnum);

  /** The sub-voxel crossing position of each face (see the class comment). */
  OutputImageType *
  GetFaceCrossingOutput()
  {
    return this->GetOutput(1);
  }

protected:
  ClusterBoundaryImageFilter();
  ~ClusterBoundaryImageFilter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

  void
  VerifyPreconditions() ITKv5_CONST override;
  void
  GenerateInputRequestedRegion() override;
  void
  GenerateData() override;

private:
  /** Split thresholds of all windows centred in `centres`: a window's low cluster is the values <= its
   * threshold; -infinity for a window that does not vote. `levels` gets the voting windows' mid-levels.
   * `progress` receives the pass's progress (a ProgressTransformer's object). */
  void
  ComputeWindowThresholds(const RegionType & centres,
                          float *            thresholds,
                          float *            levels,
                          ProcessObject *    progress) const;

  /** For each centre, whether a voting window lies within Radius of it: the faces of a voxel without
   * one are all 0, so the gather skips them (most voxels, away from boundaries). */
  std::vector<unsigned char>
  DilateVotingWindows(const RegionType & centres, const float * thresholds) const;

  /** Gathers each face's votes in `region` of the output from the window thresholds. */
  void
  GatherFaceVotes(const RegionType &    region,
                  const RegionType &    centres,
                  const float *         thresholds,
                  const float *         levels,
                  const unsigned char * nearVote,
                  ProcessObject *       progress);

  RadiusType         m_Radius;
  double             m_StepThreshold{ 50.0 };
  double             m_MinimumClusterFraction{ 0.1 };
  TwoMeansMethodEnum m_TwoMeansMethod{ TwoMeansMethodEnum::Exact };
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkClusterBoundaryImageFilter.hxx"
#endif

#endif
