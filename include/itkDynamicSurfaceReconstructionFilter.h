/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDynamicSurfaceReconstructionFilter_h
#define itkDynamicSurfaceReconstructionFilter_h

#include "itkBloodPoolLevels.h"
#include "itkBloodPoolShadedExtension.h"
#include "itkBloodPoolWideningCut.h"
#include "itkBloodPoolEndSliceGrowth.h"
#include "itkBloodPoolTransientGrowth.h"
#include "itkBloodPoolTransientLoss.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkDynamicSurfaceMesh.h"
#include "itkFrameMeshProcessObject.h"
#include "itkDynamicSurfaceTrackingFilter.h"
#include "itkImage.h"
#include "itkOpticalFlowSliceInterpolationImageFilter.h"
#include "itkMeshBeyondBloodPool.h"
#include "itkPhysicalBox.h"
#include "itkWeightedLeastSquaresSurface.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace itk {
/** \class DynamicSurfaceReconstructionFilterEnums
 * \brief Whether DynamicSurfaceReconstructionFilter enriches the slices first.
 * \ingroup DynamicSurface
 */
class DynamicSurfaceReconstructionFilterEnums
{
public:
  /** Automatic: enrich when the slice spacing is over twice the in-plane spacing. */
  enum class SliceEnrichment : uint8_t
  {
    Automatic = 0,
    On = 1,
    Off = 2
  };
};

inline std::ostream &
operator<<(std::ostream & os, const DynamicSurfaceReconstructionFilterEnums::SliceEnrichment value)
{
  using E = DynamicSurfaceReconstructionFilterEnums::SliceEnrichment;
  return os << (value == E::Automatic ? "Automatic" : value == E::On ? "On" : "Off");
}

/** \class DynamicSurfaceReconstructionFilter
 * \brief The whole method for the common case: a 4-D image, a step threshold and a bounding box in, one
 * closed triangle mesh per frame out, with the same vertices followed through the cycle.
 *
 * With SeededBloodPool (the default) it first finds the blood pool that holds the seed in every frame
 * (SeededBloodPoolImageFilter) and keeps only its boundary (BloodPoolConditionedImageFilter). It then chains
 * OpticalFlowSliceInterpolationImageFilter (on the box and a margin around it, when the slices
 * are over twice as far apart as the pixels, or as SliceEnrichment says), ClusterBoundaryImageFilter
 * (votes within the box and one kernel support around it, with
 * sub-voxel crossings), BoundaryVotesToPointSetFilter, WeightedLeastSquaresSurface (4-D, periodic in
 * time by default: a cine series covers one cycle), WLSSurfaceMeshSource at ReferenceFrame and
 * DynamicSurfaceTrackingFilter. The command-line program and the Python module call this filter.
 *
 * Output n is the mesh of frame n (point data: persistent vertex identifiers). After Update() the
 * per-frame volumes, the end-diastolic and end-systolic frames, the ejection fraction and the time
 * of each stage are available.
 * \ingroup DynamicSurface
 */
class DynamicSurfaceReconstructionFilter : public FrameMeshProcessObject
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(DynamicSurfaceReconstructionFilter);

  using Self = DynamicSurfaceReconstructionFilter;
  using Superclass = FrameMeshProcessObject;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(DynamicSurfaceReconstructionFilter, FrameMeshProcessObject);

  using ImageType = Image<float, 4>;
  using SurfaceType = WeightedLeastSquaresSurface<double, 4>;
  using TwoMeansMethodEnum = ClusterBoundaryImageFilterEnums::TwoMeansMethod;
  using SliceEnrichmentEnum = DynamicSurfaceReconstructionFilterEnums::SliceEnrichment;
  using SliceInterpolationEnum = OpticalFlowSliceInterpolationImageFilterEnums::Interpolation;

  void
  SetInput(const ImageType * image);
  const ImageType *
  GetInput() const;

  /** The user's grey-value step threshold tau, > 0 and below the image's range. Required. */
  itkSetMacro(StepThreshold, double);
  itkGetConstMacro(StepThreshold, double);

  /** A step threshold from the image alone, for users without one: half the difference of the two
   * 2-means cluster means (the boundary detector's exact split) of the box's voxels in one frame, capped at
   * their 99th percentile (BloodPoolLevels::FromValues), i.e. half the main contrast inside the box. Throws if the
   * frame is outside the image, the box holds fewer than 10 of its voxels, or they are all equal. */
  static double
  EstimateStepThreshold(const ImageType * image, const PhysicalBox & box, unsigned int frame);

  /** The automatic lengths (mm) for an image whose smallest spatial spacing is given: the kernel radius h (1.5 times
   * it), the meshes' edge (1.2 times) and the first mesh's grid step (0.5 times), each for a spacing of at least
   * MinimumAutomaticKernelRadius / 1.5. Throws unless smallestSpacing is a positive number. */
  static double
  AutomaticKernelRadius(double smallestSpacing);
  static double
  AutomaticEdgeLength(double smallestSpacing);
  static double
  AutomaticSamplingStep(double smallestSpacing);

  /** The slices enrichment inserts per gap for an image of this spacing and the kernel radius h (mm, > 0): about
   * h apart (round(slice / h) - 1), since the fit averages over h and closer slices add points, not detail; but at
   * least two, and never more than the one-pixel rule gives (round(slice / in-plane spacing) - 1, 0 below a ratio
   * of 1.5). */
  static unsigned int
  InsertedSlicesFor(const ImageType::SpacingType & spacing, double kernelRadius);

  /** The box around the chamber (mm, the image's physical space). Without one (never set), Update() finds the
   * left ventricle (LeftVentricleFinder) and takes its box and, unless a seed was given, its seed; it throws,
   * asking for a box, when the finder is not sure. GetBoundingBox() is then the box found at the last Update(). */
  void
  SetBoundingBox(const PhysicalBox & box)
  {
    m_BoundingBox = box;
    m_FindsBoundingBox = false;
    m_HasFoundSeedPoint = false;
    this->Modified();
  }
  itkGetConstReferenceMacro(BoundingBox, PhysicalBox);
  /** True until SetBoundingBox is called: the box is found at each Update(). */
  itkGetConstMacro(FindsBoundingBox, bool);
  /** How sure LeftVentricleFinder was of the box it found (0.5 to 1; 0 when the box was given). */
  itkGetConstMacro(FinderConfidence, double);

  /** Reconstruct the boundary of the blood pool that holds the seed (SeededBloodPoolImageFilter, then
   * BloodPoolConditionedImageFilter before the votes), as cardiologists draw the endocardium: papillary
   * muscles and trabeculae inside, neighbouring chambers cut off, closed flat where the stack or the box
   * ends. Default true; false: every boundary in the box, as in the paper, and its largest component. */
  itkSetMacro(SeededBloodPool, bool);
  itkGetConstMacro(SeededBloodPool, bool);
  itkBooleanMacro(SeededBloodPool);

  /** With SeededBloodPool: a slice whose blood a receive coil's falloff darkens below the box's grey-value split
   * is split at its own level (SeededBloodPoolImageFilter::SplitDarkenedSlicesAlone). Default true; false: one
   * split for the whole box. */
  itkSetMacro(SplitDarkenedSlicesAlone, bool);
  itkGetConstMacro(SplitDarkenedSlicesAlone, bool);
  itkBooleanMacro(SplitDarkenedSlicesAlone);

  /** With SeededBloodPool: a slice whose blood a receive coil brightens above its frame's, so that its wall nears
   * the split, is split higher, at its blood's level (SeededBloodPoolImageFilter::SplitBrightenedSlicesHigher).
   * Default true; false: one split for the whole box. */
  itkSetMacro(SplitBrightenedSlicesHigher, bool);
  itkGetConstMacro(SplitBrightenedSlicesHigher, bool);
  itkBooleanMacro(SplitBrightenedSlicesHigher);

  /** With SeededBloodPool: the pool's levels follow each slice's shading across its plane, a receive coil's
   * brightening of the side nearer to it (SeededBloodPoolImageFilter::FollowInPlaneShading). Default true; false:
   * one level per slice. */
  itkSetMacro(FollowInPlaneShading, bool);
  itkGetConstMacro(FollowInPlaneShading, bool);
  itkBooleanMacro(FollowInPlaneShading);

  /** With SeededBloodPool: an end slice of the pool larger over systole than over diastole, the atrium or the outflow
   * tract, is dropped (SeededBloodPoolImageFilter::DropEndSlicesGrowingInSystole). Default true. */
  itkSetMacro(DropEndSlicesGrowingInSystole, bool);
  itkGetConstMacro(DropEndSlicesGrowingInSystole, bool);
  itkBooleanMacro(DropEndSlicesGrowingInSystole);

  /** With SeededBloodPool: an end slice of the pool lost for a few frames and come back is filled there from the
   * frames either side, since the tracked mesh does not follow an end that returns
   * (SeededBloodPoolImageFilter::FillTransientLoss). Default true. */
  itkSetMacro(FillTransientLoss, bool);
  itkGetConstMacro(FillTransientLoss, bool);
  itkBooleanMacro(FillTransientLoss);

  /** With SeededBloodPool: each slice's pool is kept within MaximumSliceWidening of its inner neighbour's, from the
   * seed's slice outwards (SeededBloodPoolImageFilter::BoundSliceWidening). Default true. */
  itkSetMacro(BoundSliceWidening, bool);
  itkGetConstMacro(BoundSliceWidening, bool);
  itkBooleanMacro(BoundSliceWidening);

  /** Where the noise in the box exceeds NoiseAdaptiveSmoothingImageFilter::MaximumNoiseRatio of its blood-wall
   * contrast, every slice is first smoothed in-plane just enough to bring it there; a quieter image is taken as it
   * is (NoiseAdaptiveSmoothingImageFilter). Default true. */
  itkSetMacro(NoiseAdaptiveSmoothing, bool);
  itkGetConstMacro(NoiseAdaptiveSmoothing, bool);
  itkBooleanMacro(NoiseAdaptiveSmoothing);
  /** After Update() with NoiseAdaptiveSmoothing: the noise's standard deviation over the box's blood-wall contrast,
   * and the in-plane Gaussian's sigma in mm along the image's first axis (0: the image was not smoothed). */
  itkGetConstMacro(NoiseRatio, double);
  itkGetConstMacro(NoiseSmoothingSigma, double);
  /** After Update() with NoiseAdaptiveSmoothing: the ratio left after the smoothing (a warning where it is over
   * NoiseAdaptiveSmoothingImageFilter::MaximumNoiseRatio: the smoothing was capped). */
  itkGetConstMacro(SmoothedNoiseRatio, double);

  /** A point inside the cavity at ReferenceFrame (mm, the image's physical space); by default the box's
   * centre. Used with SeededBloodPool. */
  void
  SetSeedPoint(const PhysicalBox::PointType & seed)
  {
    m_SeedPoint = seed;
    m_HasSeedPoint = true;
    this->Modified();
  }
  itkGetConstMacro(HasSeedPoint, bool);
  /** The seed given, or the found ventricle's seed (box not given), or the box's centre. */
  PhysicalBox::PointType
  GetSeedPoint() const
  {
    return m_HasSeedPoint ? m_SeedPoint : m_HasFoundSeedPoint ? m_FoundSeedPoint : m_BoundingBox.GetCenter();
  }
  /** After Update() with SeededBloodPool: the pool's centroid per frame (mm), where the seed went. */
  const std::vector<PhysicalBox::PointType> &
  GetPoolCentroids() const
  {
    return m_PoolCentroids;
  }
  /** After Update() with SeededBloodPool: the pool's volume per frame (mm^3, its voxels counted). */
  const std::vector<double> &
  GetPoolVolumes() const
  {
    return m_PoolVolumes;
  }
  /** After Update() with SeededBloodPool: per frame, each slice of the box's blood against the split the pool
   * is found at (SeededBloodPoolImageFilter::GetSliceBloodLevels). */
  const std::vector<std::vector<BloodPoolSliceLevel>> &
  GetSliceBloodLevels() const
  {
    return m_SliceBloodLevels;
  }
  /** After Update() with SeededBloodPool: the slices the pool found darkened below its split, and whether they were
   * split at their own level (SeededBloodPoolImageFilter::GetDarkenedSlices). */
  const std::vector<BloodPoolDarkenedSlice> &
  GetDarkenedSlices() const
  {
    return m_DarkenedSlices;
  }
  itkGetConstMacro(DarkenedSlicesSplitAlone, bool);
  /** After Update() with SeededBloodPool: the slices whose blood the pool found brighter than its frame's, and
   * whether they were split higher (SeededBloodPoolImageFilter::GetBrightenedSlices). */
  const std::vector<BloodPoolBrightenedSlice> &
  GetBrightenedSlices() const
  {
    return m_BrightenedSlices;
  }
  itkGetConstMacro(BrightenedSlicesSplitHigher, bool);
  /** After Update() with SeededBloodPool: the runs of frames in which a slice's pool grew and fell back, cut as a
   * neighbour taken in (SeededBloodPoolImageFilter::GetTransientGrowth). */
  const std::vector<BloodPoolTransientGrowth> &
  GetTransientGrowth() const
  {
    return m_TransientGrowth;
  }
  /** After Update() with SeededBloodPool: the runs of frames in which an end slice's pool was lost and came back,
   * filled (SeededBloodPoolImageFilter::GetTransientLoss). */
  const std::vector<BloodPoolTransientLoss> &
  GetTransientLoss() const
  {
    return m_TransientLoss;
  }
  /** After Update() with SeededBloodPool: the end slices dropped as the chamber the ventricle opens into, larger in
   * systole than in diastole (SeededBloodPoolImageFilter::GetEndSlicesGrownInSystole). */
  const std::vector<BloodPoolEndSliceGrowth> &
  GetEndSlicesGrownInSystole() const
  {
    return m_EndSlicesGrownInSystole;
  }
  /** After Update() with SeededBloodPool and BoundSliceWidening: the slices whose pool reached beyond
   * MaximumSliceWidening of its inner neighbour's and was cut there (SeededBloodPoolImageFilter::GetWideningCut). */
  const std::vector<BloodPoolWideningCut> &
  GetWideningCut() const
  {
    return m_WideningCut;
  }
  /** After Update() with SeededBloodPool and FollowInPlaneShading: the slices whose pool grew into blood the shading
   * darkens below the split (SeededBloodPoolImageFilter::GetShadedExtension). */
  const std::vector<BloodPoolShadedExtension> &
  GetShadedExtension() const
  {
    return m_ShadedExtension;
  }
  /** After Update() with SeededBloodPool and FollowInPlaneShading: each slice's shading across its plane
   * (SeededBloodPoolImageFilter::GetInPlaneShading). */
  const std::vector<BloodPoolSliceShading> &
  GetInPlaneShading() const
  {
    return m_InPlaneShading;
  }
  /** After Update() with SeededBloodPool: per frame, how much of the surface lay outside the frame's pool
   * before the tracker pulled the mesh back onto it (DynamicSurfaceTrackingFilter::GetSurfaceBeyondPool). */
  const std::vector<MeshBeyondBloodPool> &
  GetMeshBeyondPool() const
  {
    return m_MeshBeyondPool;
  }
  /** After Update(): what the result's own checks found wrong, one line each (empty when nothing): a frame
   * whose mesh encloses no positive volume, and with SeededBloodPool a frame whose mesh's volume is more than
   * a quarter away from its pool's (the surface did not follow the pool) or more than 1% of whose area lay over
   * 5 mm outside its pool before it was pulled back (the surface folded, took in a neighbour, or stayed where the
   * pool had been); a slice whose blood lies below the pool's split in more than half of the frames where the pool
   * fills at least 15% of the box's slice, and in at least a quarter of the cycle (the pool misses its blood: a
   * receive coil's falloff; the warning stands when such slices were split at their own level,
   * SplitDarkenedSlicesAlone); a first or last slice of the pool that is at least 1.1 times larger at end-systole
   * than at end-diastole and holds at least 5% of the pool (the atrium or the outflow tract beyond the valve,
   * BloodPoolEndSliceGrowth); when all these pass, an ejection fraction outside 5-85% (likely another surface than the
   * ventricle's). Volumes and the ejection fraction are then not a measurement. */
  const std::vector<std::string> &
  GetWarnings() const
  {
    return m_Warnings;
  }

  /** The automatic kernel radius is 1.5 times the smallest spatial spacing, but at least this (mm); the automatic
   * edge length and the first mesh's grid step follow it (1.2 and 0.5 times the spacing, at least 1.6 and 0.67 mm;
   * the spacing of the image the surface is fitted to, so after slice enrichment, as before this floor).
   * Finer pixels (a scanner's interpolation of a 1.4-2 mm acquisition, or a fine one) then cost what a 1.33 mm
   * pixel costs: the endocardium the experts outline is smooth over a few mm, and the cost of a kernel, mesh and
   * grid set by the pixel grows as the pixel's inverse cube (docs/ACCURACY.md, "Fine pixels"). */
  static constexpr double MinimumAutomaticKernelRadius = 2.0;

  /** Kernel radius h (mm); 0 (default): 1.5 times the smallest spatial spacing, at least
   * MinimumAutomaticKernelRadius. */
  itkSetMacro(KernelRadius, double);
  itkGetConstMacro(KernelRadius, double);

  /** Millimetres per frame for time in the 4-D metric; 0 (default): equal to h. */
  itkSetMacro(TimeScale, double);
  itkGetConstMacro(TimeScale, double);

  /** The frame the seed lies in the cavity at, and at which the pool's component and the noise's contrast are
   * taken; without FirstMeshWherePoolReachesEverySlice also the frame meshed first. Default 0. */
  itkSetMacro(ReferenceFrame, unsigned int);
  itkGetConstMacro(ReferenceFrame, unsigned int);

  /** With SeededBloodPool: where the reference frame's pool misses a slice that the pool reaches in another frame,
   * the first mesh is built, and tracked from, at the largest pool of the frames that reach every slice. The tracked
   * mesh is held to a pool that shrinks, but does not grow into an end slice the first mesh did not reach: a cine
   * that starts in systole would otherwise lose at end-diastole the apical slice its first frame lacked
   * (docs/ACCURACY.md, "A cine that starts in systole"). Default true; false: the first mesh at ReferenceFrame. */
  itkSetMacro(FirstMeshWherePoolReachesEverySlice, bool);
  itkGetConstMacro(FirstMeshWherePoolReachesEverySlice, bool);
  itkBooleanMacro(FirstMeshWherePoolReachesEverySlice);
  /** With SeededBloodPool: a slice whose pool lies off the line through its two neighbours' (a breath-hold that
   * left the heart elsewhere) is moved onto it in-plane, by whole pixels, and the pool found again on the moved
   * slices; the meshes are moved back to the slices as acquired (BreathHoldSliceAlignmentImageFilter). Default
   * true. */
  itkSetMacro(AlignBreathHolds, bool);
  itkGetConstMacro(AlignBreathHolds, bool);
  itkBooleanMacro(AlignBreathHolds);
  /** After Update() with AlignBreathHolds: each slice's move (pixels along the first two axes; all 0 where none
   * moved), and the largest in mm. */
  const std::vector<std::array<IndexValueType, 2>> &
  GetSliceOffsets() const
  {
    return m_SliceOffsets;
  }
  itkGetConstMacro(LargestSliceOffset, double);

  /** After Update(): the frame the first mesh was built at. */
  itkGetConstMacro(FirstMeshFrame, unsigned int);

  /** Edge length of the first mesh (mm), and the edge every tracked frame's mesh is kept around (the remesher
   * splits above 1.5 times it and collapses below 0.4 times it); 0 (default): 1.2 times the smallest spatial
   * spacing, at least 0.8 MinimumAutomaticKernelRadius. */
  itkSetMacro(TargetEdgeLength, double);
  itkGetConstMacro(TargetEdgeLength, double);

  /** The frames cover one whole cycle, so time is periodic. Default true. */
  itkSetMacro(Periodic, bool);
  itkGetConstMacro(Periodic, bool);
  itkBooleanMacro(Periodic);

  /** The boundary detector's 2-means. Default Exact. */
  itkSetEnumMacro(TwoMeansMethod, TwoMeansMethodEnum);
  itkGetEnumMacro(TwoMeansMethod, TwoMeansMethodEnum);

  /** Slice enrichment before the boundary votes. Default Automatic (on when the slice spacing is over
   * twice the mean in-plane spacing). The new slices lie about a kernel radius apart (InsertedSlicesFor). */
  itkSetEnumMacro(SliceEnrichment, SliceEnrichmentEnum);
  itkGetEnumMacro(SliceEnrichment, SliceEnrichmentEnum);

  /** How enrichment makes the new slices: Linear (default) or OpticalFlow (the paper's 5.2). Linear is the
   * default because it gave the better surfaces here: on the default phantom (5 mm slices, 1.67 mm pixels)
   * the worst frame's mean distance was 0.199 mm with linear, 0.326 mm with optical flow, 0.235 mm without
   * enrichment (docs/ACCURACY.md). Optical flow keeps edges sharper between slices, but where a structure
   * ends between two slices (apex, base) the flow shrinks it instead of fading it. */
  itkSetEnumMacro(SliceInterpolation, SliceInterpolationEnum);
  itkGetEnumMacro(SliceInterpolation, SliceInterpolationEnum);

  /** After Update(): the slices inserted between neighbours (0 when enrichment did not run). */
  itkGetConstMacro(InsertedSlices, unsigned int);

  /** The stage that runs, as a line for a person ("tracking: frame 3 of 25 (25 frames)"): it changes at the
   * start of each stage and after each tracked frame, and a ProgressEvent is sent each time, so that an observer
   * of ProgressEvent reads it beside GetProgress(). Empty before the first Update(). */
  const std::string &
  GetCurrentStage() const
  {
    return m_CurrentStage;
  }

  using Superclass::GetOutput;
  unsigned int
  GetNumberOfFrames() const
  {
    return static_cast<unsigned int>(m_Volumes.size());
  }

  /** After Update(): each frame's enclosed volume (mm^3), the frames of the largest and smallest volume
   * (end-diastole and end-systole), the ejection fraction (EDV - ESV) / EDV. */
  const std::vector<double> &
  GetVolumes() const
  {
    return m_Volumes;
  }
  itkGetConstMacro(EndDiastolicFrame, unsigned int);
  itkGetConstMacro(EndSystolicFrame, unsigned int);
  itkGetConstMacro(EjectionFraction, double);

  /** After Update(): seconds per stage, in order (slice enrichment when it ran, boundary, points, surface,
   * first mesh, tracking). */
  const std::vector<std::pair<std::string, double>> &
  GetStageTimes() const
  {
    return m_StageTimes;
  }
  /** The surface and the tracker of the last Update(), for their statistics. */
  const SurfaceType *
  GetSurface() const
  {
    return m_Surface.GetPointer();
  }
  const DynamicSurfaceTrackingFilter *
  GetTracker() const
  {
    return m_Tracker.GetPointer();
  }
  itkGetConstMacro(NumberOfPoints, SizeValueType);
  /** How the first mesh was simplified (WLSSurfaceMeshSource::GetSimplification). */
  const std::string &
  GetSimplification() const
  {
    return m_Simplification;
  }

protected:
  DynamicSurfaceReconstructionFilter();
  ~DynamicSurfaceReconstructionFilter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

  void
  VerifyPreconditions() ITKv5_CONST override;
  void
  GenerateOutputInformation() override;
  void
  GenerateInputRequestedRegion() override;
  void
  GenerateData() override;

  /** Whether slice enrichment runs on an image of this spacing (SliceEnrichment, or Automatic's rule). */
  bool
  EnrichesSlices(const ImageType::SpacingType & spacing) const;

private:
  /** The paper's pipeline, one stage per function, in the order GenerateData runs them. */
  struct Run;
  void
  FindBoundingBox(Run & run);
  void
  CheckStepThreshold(const ImageType * image) const;
  void
  SmoothNoise(Run & run);
  void
  SegmentBloodPool(Run & run, const std::string & stage);
  void
  ChooseFirstMeshFrame();
  bool
  AlignSlices(Run & run, const ImageType * acquired);
  void
  EnrichSlices(Run & run);
  void
  FitSurface(Run & run);
  const DynamicSurfaceMesh *
  FirstMesh(Run & run);
  void
  Track(Run & run, const DynamicSurfaceMesh * first);
  void
  MeasureVolumes(const Run & run);
  void
  CheckResult(unsigned int frames);
  void
  CheckSliceBloodLevels();
  void
  CheckEndSlicesGrowth();
  /** The stages' progress (a share `weight` of the run's) and times, and the line an observer reads. */
  void
  Weigh(Run & run, ProcessObject * stage, double weight) const;
  void
  Tell(const std::string & line);
  void
  EndStage(Run & run, const std::string & name);

  double                                        m_StepThreshold{ 0.0 };
  PhysicalBox                                   m_BoundingBox;
  double                                        m_KernelRadius{ 0.0 };
  double                                        m_TimeScale{ 0.0 };
  unsigned int                                  m_ReferenceFrame{ 0 };
  bool                                          m_FirstMeshWherePoolReachesEverySlice{ true };
  bool                                          m_AlignBreathHolds{ true };
  std::vector<std::array<IndexValueType, 2>>    m_SliceOffsets;
  double                                        m_LargestSliceOffset{ 0.0 };
  unsigned int                                  m_FirstMeshFrame{ 0 };
  double                                        m_TargetEdgeLength{ 0.0 };
  bool                                          m_Periodic{ true };
  TwoMeansMethodEnum                            m_TwoMeansMethod{ TwoMeansMethodEnum::Exact };
  SliceEnrichmentEnum                           m_SliceEnrichment{ SliceEnrichmentEnum::Automatic };
  SliceInterpolationEnum                        m_SliceInterpolation{ SliceInterpolationEnum::Linear };
  unsigned int                                  m_InsertedSlices{ 0 };
  std::vector<double>                           m_Volumes;
  unsigned int                                  m_EndDiastolicFrame{ 0 };
  unsigned int                                  m_EndSystolicFrame{ 0 };
  double                                        m_EjectionFraction{ 0.0 };
  std::vector<std::pair<std::string, double>>   m_StageTimes;
  SurfaceType::Pointer                          m_Surface;
  DynamicSurfaceTrackingFilter::Pointer         m_Tracker;
  SizeValueType                                 m_NumberOfPoints{ 0 };
  bool                                          m_SeededBloodPool{ true };
  bool                                          m_SplitDarkenedSlicesAlone{ true };
  bool                                          m_SplitBrightenedSlicesHigher{ true };
  bool                                          m_FollowInPlaneShading{ true };
  bool                                          m_DropEndSlicesGrowingInSystole{ true };
  bool                                          m_FillTransientLoss{ true };
  bool                                          m_BoundSliceWidening{ true };
  bool                                          m_NoiseAdaptiveSmoothing{ true };
  double                                        m_NoiseRatio{ 0.0 };
  double                                        m_SmoothedNoiseRatio{ 0.0 };
  double                                        m_NoiseSmoothingSigma{ 0.0 };
  PhysicalBox::PointType                        m_SeedPoint{};
  bool                                          m_HasSeedPoint{ false };
  bool                                          m_FindsBoundingBox{ true };
  PhysicalBox::PointType                        m_FoundSeedPoint{};
  bool                                          m_HasFoundSeedPoint{ false };
  double                                        m_FinderConfidence{ 0.0 };
  std::vector<PhysicalBox::PointType>           m_PoolCentroids;
  std::vector<double>                           m_PoolVolumes;
  std::vector<MeshBeyondBloodPool>              m_MeshBeyondPool;
  std::vector<std::vector<BloodPoolSliceLevel>> m_SliceBloodLevels;
  std::vector<BloodPoolDarkenedSlice>           m_DarkenedSlices;
  bool                                          m_DarkenedSlicesSplitAlone{ false };
  std::vector<BloodPoolBrightenedSlice>         m_BrightenedSlices;
  bool                                          m_BrightenedSlicesSplitHigher{ false };
  std::vector<BloodPoolSliceShading>            m_InPlaneShading;
  std::vector<BloodPoolTransientGrowth>         m_TransientGrowth;
  std::vector<BloodPoolTransientLoss>           m_TransientLoss;
  std::vector<BloodPoolEndSliceGrowth>          m_EndSlicesGrownInSystole;
  std::vector<BloodPoolShadedExtension>         m_ShadedExtension;
  std::vector<BloodPoolWideningCut>             m_WideningCut;
  std::vector<std::string>                      m_Warnings;
  std::string                                   m_Simplification;
  std::string                                   m_CurrentStage;
};
} // end namespace itk

#endif
