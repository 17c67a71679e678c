/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkDynamicSurfaceReconstructionFilter.h"

#include "itkBloodPoolConditionedImageFilter.h"
#include "itkBloodPoolEndSliceGrowth.h"
#include "itkBloodPoolInsertedSliceOutlineImageFilter.h"
#include "itkBreathHoldSliceAlignmentImageFilter.h"
#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkDynamicSurfaceResult.h"
#include "itkNoiseAdaptiveSmoothingImageFilter.h"
#include "itkSeededBloodPoolImageFilter.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkLeftVentricleFinder.h"
#include "itkMeshOutputGraft.h"
#include "itkMinimumMaximumImageCalculator.h"
#include "itkPointSetToWeightedLeastSquaresSurfaceFilter.h"
#include "itkProgressAccumulator.h"
#include "itkRegionOfInterestImageFilter.h"
#include "itkTriangleMeshMeasures.h"
#include "itkWLSSurfaceMeshSource.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <vector>

namespace itk {

DynamicSurfaceReconstructionFilter::DynamicSurfaceReconstructionFilter() { this->SetNumberOfRequiredInputs(1); }

void
DynamicSurfaceReconstructionFilter::SetInput(const ImageType * image)
{
  this->ProcessObject::SetNthInput(0, const_cast<ImageType *>(image));
}

auto
DynamicSurfaceReconstructionFilter::GetInput() const -> const ImageType *
{
  return dynamic_cast<const ImageType *>(this->ProcessObject::GetInput(0));
}

namespace {
// A frame's mesh must lie on its pool: more than 1% of its area over 5 mm outside is a surface that left the pool.
// Measured (docs/ACCURACY.md, "The mesh against its pool"): on the ACDC runs whose EF is within 2 points of the
// experts' at most 0.15% lies over 5 mm out; where the meshes fold or run into the outflow tract, 1.4-11%.
constexpr double OutsidePoolTolerance = 5.0;     // mm
constexpr double MaximumOutsidePoolShare = 0.01; // of the mesh's area

// The smallest pixel spacing.
double
SmallestSpacing(const DynamicSurfaceReconstructionFilter::ImageType * image)
{
  const auto & spacing = image->GetSpacing();
  return std::min({ spacing[0], spacing[1], spacing[2] });
}
// The spacing the automatic lengths are set in: the smallest pixel spacing, but not below
// MinimumAutomaticKernelRadius / 1.5 (std::max keeps a coarser spacing bit for bit).
double
SurfaceScale(double smallest)
{
  if (!(smallest > 0.0) || !std::isfinite(smallest))
  {
    itkGenericExceptionMacro("the automatic lengths need a positive pixel spacing; got " << smallest << " mm");
  }
  return std::max(smallest,
                  DynamicSurfaceReconstructionFilter::MinimumAutomaticKernelRadius /
                    DynamicSurfaceReconstructionFilter::SurfaceType::DefaultKernelRadiusFactor);
}
// The kernel radius h: the one set, or the automatic one.
double
KernelRadiusFor(double kernelRadius, double smallest)
{
  return kernelRadius > 0.0 ? kernelRadius : DynamicSurfaceReconstructionFilter::AutomaticKernelRadius(smallest);
}
} // namespace

void
DynamicSurfaceReconstructionFilter::VerifyPreconditions() ITKv5_CONST
{
  Superclass::VerifyPreconditions();
  if (!(m_StepThreshold > 0.0))
  {
    itkExceptionMacro("the step threshold tau must be > 0 grey values; got " << m_StepThreshold);
  }
  if (!m_FindsBoundingBox && m_BoundingBox.IsEmpty())
  {
    itkExceptionMacro("the bounding box " << m_BoundingBox << " is empty: give X0 Y0 Z0 X1 Y1 Z1 with X1 > X0 etc.");
  }
  // The lengths against the image's pixels: below these the kernel holds no boundary votes or the mesh needs
  // billions of vertices (a run that never ends); above them one kernel or one triangle spans the heart.
  const double smallest = SmallestSpacing(this->GetInput());
  const double h = KernelRadiusFor(m_KernelRadius, smallest);
  auto         within = [](const char * name, double value, double low, double high, const char * automatic) {
    if (!(value == 0.0 || (value >= low && value <= high)))
    {
      itkGenericExceptionMacro(<< name << " " << value << " mm is outside the range this image allows, " << low
                               << " to " << high << " mm (0: automatic, " << automatic << ")");
    }
  };
  within("KernelRadius (--kernel-radius, kernel_radius)",
         m_KernelRadius,
         0.5 * smallest,
         100.0 * smallest,
         "1.5 times the smallest pixel spacing, at least 2 mm");
  within("TimeScale (--time-scale, time_scale)", m_TimeScale, 0.05 * h, 20.0 * h, "the kernel radius");
  within("TargetEdgeLength (--edge-length, edge_length)",
         m_TargetEdgeLength,
         0.5 * smallest,
         50.0 * smallest,
         "1.2 times the smallest pixel spacing, at least 1.6 mm");
}

void
DynamicSurfaceReconstructionFilter::GenerateOutputInformation()
{
  const ImageType * image = this->GetInput();
  const auto        size = image->GetLargestPossibleRegion().GetSize();
  if (size[3] < 2)
  {
    itkExceptionMacro("the image has " << size[3] << " frame(s); a dynamic surface needs at least 2");
  }
  if (m_ReferenceFrame >= size[3])
  {
    itkExceptionMacro("ReferenceFrame " << m_ReferenceFrame << " is outside the image's " << size[3] << " frames");
  }
  this->SetNumberOfFrameOutputs(static_cast<unsigned int>(size[3]));
}

void
DynamicSurfaceReconstructionFilter::GenerateInputRequestedRegion()
{
  // The boundary filter inside asks for what it needs; the whole image is the simple answer here.
  auto * image = const_cast<ImageType *>(this->GetInput());
  if (image != nullptr)
  {
    image->SetRequestedRegionToLargestPossibleRegion();
  }
}

// What one run carries from stage to stage: the progress and the stage clock, the image the next stage works on
// (the input, then the pool's conditioned image, then the enriched one), the pool, the scales, and the stages
// themselves, kept alive to the end of the run as the pipeline they are.
struct DynamicSurfaceReconstructionFilter::Run
{
  using Clock = std::chrono::steady_clock;
  ProgressAccumulator::Pointer                                         progress = ProgressAccumulator::New();
  double                                                               totalWeight{ 0.0 };
  Clock::time_point                                                    lap = Clock::now();
  ImageType::ConstPointer                                              image;
  SeededBloodPoolImageFilter<ImageType>::OutputImageType::ConstPointer poolMask;
  BloodPoolLevels conditionedLevels; // the levels every frame of the conditioned image is mapped onto
  // The slices moved back onto the line through their neighbours (AlignBreathHolds); null where none was moved.
  using SliceAlignmentType =
    BreathHoldSliceAlignmentImageFilter<ImageType, SeededBloodPoolImageFilter<ImageType>::OutputImageType>;
  SliceAlignmentType::Pointer alignment;
  double                      h{ 0.0 };
  double                      timeScale{ 0.0 };
  double                      firstMeshEdge{ 0.0 }; // the edge the first mesh was aimed at: the tracked meshes keep it
  unsigned int                frames{ 0 };
  PhysicalBox                 supportBox;
  std::vector<ProcessObject::Pointer> stages;
};

namespace {
// Each stage's share of the one progress from 0 to 1: its seconds in a run of the demo (`dynamic-surface --demo`,
// summary.json "stage_times_s", 2 threads; session 22, the tracked mesh at the first mesh's edge); the finder's from
// docs/ACCURACY.md (about 0.1 s on ACDC). The surface's k-d tree is built between the points and the first mesh: its
// share is the mesh's.
// The noise stage's is the demo's 0.2 s of session 43 in the pool's measure (4.2 s there, its weight 1.9).
constexpr double FinderWeight = 0.1, SmoothingWeight = 0.09, PoolWeight = 1.9, EnrichmentWeight = 0.34,
                 VotesWeight = 0.81, PointsWeight = 0.06, FirstMeshWeight = 1.95, TrackingWeight = 6.7;
// The tracker collapses edges shorter than this share of the first mesh's aimed edge (Track).
constexpr double TrackedMinimumEdgeFactor = 0.4;

// FirstMeshWherePoolReachesEverySlice: the reference frame, where its pool reaches every slice that the pool reaches
// in some frame; else, of the frames whose pool does, the one with the largest pool. Of equal ones the first from the
// reference frame on, cyclically. levels: each frame's box slices, with the pool's voxels in each.
unsigned int
FirstMeshFrameOf(const std::vector<std::vector<BloodPoolSliceLevel>> & levels,
                 const std::vector<double> &                           volumes,
                 unsigned int                                          reference)
{
  const auto frames = static_cast<unsigned int>(levels.size());
  // reached[frame][k]: the frame's pool holds a voxel of the box's k-th slice; everywhere: in some frame.
  std::vector<std::vector<bool>> reached(frames);
  std::vector<bool>              everywhere(levels[reference].size(), false);
  for (unsigned int f = 0; f < frames; ++f)
  {
    for (std::size_t k = 0; k < levels[f].size(); ++k)
    {
      reached[f].push_back(levels[f][k].poolVoxels > 0);
      everywhere[k] = everywhere[k] || reached[f][k];
    }
  }
  if (reached[reference] == everywhere)
  {
    return reference;
  }
  // Where no frame reaches every slice (its ends come and go in turn), the largest pool of all.
  const bool   someFrameDoes = std::find(reached.begin(), reached.end(), everywhere) != reached.end();
  unsigned int chosen = frames;
  for (unsigned int k = 0; k < frames; ++k)
  {
    const unsigned int frame = (reference + k) % frames;
    if ((!someFrameDoes || reached[frame] == everywhere) && (chosen == frames || volumes[frame] > volumes[chosen]))
    {
      chosen = frame;
    }
  }
  return chosen;
}
} // namespace

void
DynamicSurfaceReconstructionFilter::GenerateData()
{
  Run run;
  run.image = this->GetInput();
  const bool enrich = this->EnrichesSlices(run.image->GetSpacing());
  run.totalWeight = (m_FindsBoundingBox ? FinderWeight : 0.0) + (m_NoiseAdaptiveSmoothing ? SmoothingWeight : 0.0) +
                    (m_SeededBloodPool ? PoolWeight : 0.0) + (enrich ? EnrichmentWeight : 0.0) + VotesWeight +
                    PointsWeight + FirstMeshWeight + TrackingWeight;
  run.progress->SetMiniPipelineFilter(this);
  m_StageTimes.clear();

  if (m_FindsBoundingBox)
  {
    this->FindBoundingBox(run);
  }
  this->CheckStepThreshold(run.image);
  m_NoiseRatio = 0.0;
  m_SmoothedNoiseRatio = 0.0;
  m_NoiseSmoothingSigma = 0.0;
  if (m_NoiseAdaptiveSmoothing)
  {
    this->SmoothNoise(run);
  }
  run.h = KernelRadiusFor(m_KernelRadius, SmallestSpacing(run.image));
  run.frames = static_cast<unsigned int>(run.image->GetLargestPossibleRegion().GetSize(3));
  // The points within one kernel support of the box, and one kernel radius more, still shape the surface in it.
  run.supportBox = m_BoundingBox.Grown(SurfaceType::DefaultSupportFactor * run.h + run.h);
  // One frame is one kernel radius: the kernel then sees two frames either way, which fills the gaps
  // between thick slices. (Measured: a larger scale that leaves each frame on its own loses the first
  // mesh on the phantom; with 10 frames instead of 25 this one underestimates end-diastole by 4.6%.)
  run.timeScale = m_TimeScale > 0.0 ? m_TimeScale : run.h;

  m_PoolCentroids.clear();
  m_PoolVolumes.clear();
  m_SliceBloodLevels.clear();
  m_DarkenedSlices.clear();
  m_DarkenedSlicesSplitAlone = false;
  m_BrightenedSlices.clear();
  m_BrightenedSlicesSplitHigher = false;
  m_InPlaneShading.clear();
  m_TransientGrowth.clear();
  m_TransientLoss.clear();
  m_EndSlicesGrownInSystole.clear();
  m_ShadedExtension.clear();
  m_WideningCut.clear();
  m_FirstMeshFrame = m_ReferenceFrame;
  m_SliceOffsets.clear();
  m_LargestSliceOffset = 0.0;
  if (m_SeededBloodPool)
  {
    const ImageType::ConstPointer acquired = run.image;
    this->SegmentBloodPool(run, "blood pool"); // the component of interest, and an image whose only steps are its
                                               // boundary
    if (m_AlignBreathHolds && this->AlignSlices(run, acquired))
    {
      this->SegmentBloodPool(run, "blood pool, aligned slices");
    }
    this->ChooseFirstMeshFrame();
  }
  m_InsertedSlices = 0;
  if (enrich)
  {
    this->EnrichSlices(run);
  }
  this->FitSurface(run);
  this->Track(run, this->FirstMesh(run));
  this->MeasureVolumes(run);
  this->CheckResult(run.frames);
  this->UpdateProgress(1.0f);
}

void
DynamicSurfaceReconstructionFilter::Weigh(Run & run, ProcessObject * stage, double weight) const
{
  run.progress->RegisterInternalFilter(stage, static_cast<float>(weight / run.totalWeight));
  run.stages.emplace_back(stage);
}

void
DynamicSurfaceReconstructionFilter::Tell(const std::string & line)
{
  m_CurrentStage = line;
  this->InvokeEvent(ProgressEvent());
}

// Between stages: an abort asked for by an observer (AbortGenerateData) ends the run here; within a stage the
// progress accumulator passes it to the filter that is running.
void
DynamicSurfaceReconstructionFilter::EndStage(Run & run, const std::string & name)
{
  const auto now = Run::Clock::now();
  m_StageTimes.emplace_back(name, std::chrono::duration<double>(now - run.lap).count());
  run.lap = now;
  if (this->GetAbortGenerateData())
  {
    ProcessAborted abort(__FILE__, __LINE__);
    abort.SetDescription("the reconstruction was aborted after the stage '" + name + "'");
    throw abort;
  }
}

void
DynamicSurfaceReconstructionFilter::FindBoundingBox(Run & run)
{
  this->Tell("finding the left ventricle");
  auto finder = LeftVentricleFinder<ImageType>::New();
  this->Weigh(run, finder, FinderWeight);
  finder->SetInput(run.image);
  finder->Update();
  m_BoundingBox = finder->GetBox();
  m_FoundSeedPoint = finder->GetSeedPoint();
  m_HasFoundSeedPoint = true;
  m_FinderConfidence = finder->GetConfidence();
  this->EndStage(run, "finding the left ventricle");
}

void
DynamicSurfaceReconstructionFilter::CheckStepThreshold(const ImageType * image) const
{
  auto range = MinimumMaximumImageCalculator<ImageType>::New();
  range->SetImage(image);
  range->Compute();
  if (!(m_StepThreshold < range->GetMaximum() - range->GetMinimum()))
  {
    itkExceptionMacro("the step threshold " << m_StepThreshold << " is not below the image's range of grey values ("
                                            << range->GetMinimum() << " to " << range->GetMaximum() << ")");
  }
}

void
DynamicSurfaceReconstructionFilter::SmoothNoise(Run & run)
{
  this->Tell("noise");
  auto smoothing = NoiseAdaptiveSmoothingImageFilter<ImageType>::New();
  this->Weigh(run, smoothing, SmoothingWeight);
  smoothing->SetInput(run.image);
  smoothing->SetBoundingBox(m_BoundingBox);
  smoothing->SetReferenceFrame(m_ReferenceFrame);
  smoothing->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  smoothing->Update();
  m_NoiseRatio = smoothing->GetNoiseRatio();
  m_SmoothedNoiseRatio = smoothing->GetSmoothedNoiseRatio();
  m_NoiseSmoothingSigma = smoothing->GetSmoothingSigma() * run.image->GetSpacing()[0];
  run.image = smoothing->GetOutput(); // the input's own pixels where it was quiet enough
  this->EndStage(run, "noise");
}

void
DynamicSurfaceReconstructionFilter::ChooseFirstMeshFrame()
{
  m_FirstMeshFrame = m_FirstMeshWherePoolReachesEverySlice
                       ? FirstMeshFrameOf(m_SliceBloodLevels, m_PoolVolumes, m_ReferenceFrame)
                       : m_ReferenceFrame;
}

// The slices whose pool of the first pass lies off the line through its neighbours' moved in-plane onto it; run.image
// becomes the aligned stack where some slice moved (then true: the pool is found again on it).
bool
DynamicSurfaceReconstructionFilter::AlignSlices(Run & run, const ImageType * acquired)
{
  this->Tell("breath-hold alignment");
  auto alignment = Run::SliceAlignmentType::New();
  alignment->SetInput(acquired);
  alignment->SetMaskImage(run.poolMask);
  alignment->Update();
  m_SliceOffsets = alignment->GetSliceOffsets();
  m_LargestSliceOffset = alignment->GetLargestOffset();
  this->EndStage(run, "breath-hold alignment");
  if (!alignment->IsAligned())
  {
    return false;
  }
  run.alignment = alignment;
  run.image = alignment->GetOutput();
  return true;
}

void
DynamicSurfaceReconstructionFilter::SegmentBloodPool(Run & run, const std::string & stage)
{
  using PoolType = SeededBloodPoolImageFilter<ImageType>;
  this->Tell(stage);
  // A second pass, on the aligned slices, adds nothing to the progress the first one has counted.
  const double weight = run.alignment ? 0.0 : PoolWeight;
  auto         pool = PoolType::New();
  pool->SetInput(run.image);
  pool->SetBoundingBox(m_BoundingBox);
  if (run.alignment)
  {
    pool->SetSeedPoint(run.alignment->AlignedPoint(this->GetSeedPoint()));
  }
  else if (m_HasSeedPoint || m_HasFoundSeedPoint)
  {
    pool->SetSeedPoint(this->GetSeedPoint());
  }
  pool->SetReferenceFrame(m_ReferenceFrame);
  pool->SetSplitDarkenedSlicesAlone(m_SplitDarkenedSlicesAlone);
  pool->SetSplitBrightenedSlicesHigher(m_SplitBrightenedSlicesHigher);
  pool->SetFollowInPlaneShading(m_FollowInPlaneShading);
  pool->SetDropEndSlicesGrowingInSystole(m_DropEndSlicesGrowingInSystole);
  pool->SetFillTransientLoss(m_FillTransientLoss);
  pool->SetBoundSliceWidening(m_BoundSliceWidening);
  this->Weigh(run, pool, 0.9 * weight);
  auto condition = BloodPoolConditionedImageFilter<ImageType, PoolType::OutputImageType>::New();
  this->Weigh(run, condition, 0.1 * weight);
  condition->SetInput(run.image);
  condition->SetMaskImage(pool->GetOutput());
  pool->Update();
  condition->SetLevels(pool->GetLevels());
  condition->SetReferenceFrame(m_ReferenceFrame);
  condition->Update();
  m_PoolCentroids = pool->GetPoolCentroids();
  if (run.alignment)
  {
    for (auto & c : m_PoolCentroids)
    {
      c = run.alignment->AcquiredPoint(c);
    }
  }
  m_SliceBloodLevels = pool->GetSliceBloodLevels();
  m_DarkenedSlices = pool->GetDarkenedSlices();
  m_DarkenedSlicesSplitAlone = pool->GetDarkenedSlicesSplitAlone();
  m_BrightenedSlices = pool->GetBrightenedSlices();
  m_BrightenedSlicesSplitHigher = pool->GetBrightenedSlicesSplitHigher();
  m_InPlaneShading = pool->GetInPlaneShading();
  m_TransientGrowth = pool->GetTransientGrowth();
  m_TransientLoss = pool->GetTransientLoss();
  m_EndSlicesGrownInSystole = pool->GetEndSlicesGrownInSystole();
  m_ShadedExtension = pool->GetShadedExtension();
  m_WideningCut = pool->GetWideningCut();
  const auto & spacing = run.image->GetSpacing();
  const double voxel = spacing[0] * spacing[1] * spacing[2];
  m_PoolVolumes.clear();
  for (const auto count : pool->GetPoolVoxels())
  {
    m_PoolVolumes.push_back(static_cast<double>(count) * voxel);
  }
  run.poolMask = pool->GetOutput();
  run.conditionedLevels = pool->GetLevels()[m_ReferenceFrame];
  run.image = condition->GetOutput();
  this->EndStage(run, stage);
}

// 0. Slice enrichment of the box and its kernel support (plus a voxel for the voting windows).
void
DynamicSurfaceReconstructionFilter::EnrichSlices(Run & run)
{
  using InterpolationType = OpticalFlowSliceInterpolationImageFilter<ImageType>;
  this->Tell("slice enrichment");
  auto crop = RegionOfInterestImageFilter<ImageType, ImageType>::New();
  crop->SetInput(run.image);
  crop->SetRegionOfInterest(run.supportBox.ToImageRegion(run.image.GetPointer(), 1));
  // A linear blend of two slices loses the pool's outline between them; the flow moves the step itself.
  const bool outlined = run.poolMask && m_SliceInterpolation == SliceInterpolationEnum::Linear;
  auto       interpolation = InterpolationType::New();
  this->Weigh(run, interpolation, (outlined ? 0.5 : 1.0) * EnrichmentWeight);
  interpolation->SetInput(crop->GetOutput());
  interpolation->SetInterpolation(m_SliceInterpolation);
  interpolation->SetNumberOfInsertedSlices(static_cast<int>(InsertedSlicesFor(run.image->GetSpacing(), run.h)));
  interpolation->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  interpolation->Update();
  m_InsertedSlices = interpolation->GetResolvedNumberOfInsertedSlices();
  ImageType::ConstPointer enriched = interpolation->GetOutput();
  if (outlined)
  {
    auto outline =
      BloodPoolInsertedSliceOutlineImageFilter<ImageType,
                                               SeededBloodPoolImageFilter<ImageType>::OutputImageType>::New();
    this->Weigh(run, outline, 0.5 * EnrichmentWeight);
    outline->SetInput(enriched);
    outline->SetMaskImage(run.poolMask);
    outline->SetLevels(run.conditionedLevels);
    outline->Update();
    enriched = outline->GetOutput();
  }
  run.image = enriched;
  this->EndStage(run, "slice enrichment");
}

// 1. Boundary votes within the box and one kernel support around it; 2. the surface in space-time.
void
DynamicSurfaceReconstructionFilter::FitSurface(Run & run)
{
  this->Tell("boundary votes");
  using BoundaryType = ClusterBoundaryImageFilter<ImageType>;
  using PointsType = BoundaryVotesToPointSetFilter<BoundaryType::OutputImageType>;
  auto boundary = BoundaryType::New();
  this->Weigh(run, boundary, VotesWeight);
  boundary->SetInput(run.image);
  boundary->SetStepThreshold(m_StepThreshold);
  boundary->SetTwoMeansMethod(m_TwoMeansMethod);
  boundary->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  auto points = PointsType::New();
  this->Weigh(run, points, PointsWeight);
  points->SetInput(boundary->GetOutput());
  points->SetFaceCrossing(boundary->GetFaceCrossingOutput());
  points->SetTimeScale(run.timeScale);
  points->SetBoundingBox(run.supportBox);
  boundary->UpdateOutputInformation();
  boundary->GetOutput()->SetRequestedRegion(points->ComputeInputRegion());
  boundary->Update();
  this->EndStage(run, "boundary votes");
  points->Update();
  m_NumberOfPoints = points->GetOutput()->GetNumberOfPoints();
  this->EndStage(run, "weighted points");

  this->Tell("surface");
  auto surface = PointSetToWeightedLeastSquaresSurfaceFilter<PointsType::OutputPointSetType, SurfaceType>::New();
  run.stages.emplace_back(surface);
  surface->SetInput(points->GetOutput());
  surface->SetImage(run.image);
  surface->SetKernelRadius(run.h);
  surface->SetTimeScale(run.timeScale);
  surface->SetTemporalPeriod(m_Periodic ? run.frames * run.timeScale : 0.0);
  surface->Update();
  m_Surface = surface->GetOutput();
  this->EndStage(run, "surface");
}

// 3. The reference frame's mesh.
const DynamicSurfaceMesh *
DynamicSurfaceReconstructionFilter::FirstMesh(Run & run)
{
  this->Tell("first-frame mesh (frame " + std::to_string(m_FirstMeshFrame) + ")");
  auto first = WLSSurfaceMeshSource<SurfaceType>::New();
  this->Weigh(run, first, FirstMeshWeight);
  first->SetSurface(m_Surface);
  // The pool is closed half a slice beyond the box's last voxels: the first mesh's grid must hold that.
  const auto & spacing = this->GetInput()->GetSpacing();
  first->SetBoundingBox(m_SeededBloodPool
                          ? m_BoundingBox.Grown(0.5 * std::max({ spacing[0], spacing[1], spacing[2] }) + run.h)
                          : m_BoundingBox);
  first->SetFrame(m_FirstMeshFrame);
  // The surface's image (enriched, where it was), whose spacing the source's own defaults would take.
  const double smallest = SmallestSpacing(m_Surface->GetImage());
  first->SetSamplingStep(AutomaticSamplingStep(smallest));
  first->SetTargetEdgeLength(m_TargetEdgeLength > 0.0 ? m_TargetEdgeLength : AutomaticEdgeLength(smallest));
  first->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  first->Update();
  m_Simplification = first->GetSimplification();
  run.firstMeshEdge = first->GetAimedEdgeLength();
  this->EndStage(run, "first-frame mesh");
  return first->GetOutput();
}

// 4. Tracking through the cycle.
void
DynamicSurfaceReconstructionFilter::Track(Run & run, const DynamicSurfaceMesh * first)
{
  m_Tracker = DynamicSurfaceTrackingFilter::New();
  this->Weigh(run, m_Tracker, TrackingWeight);
  m_Tracker->SetSurface(m_Surface);
  m_Tracker->SetInitialMesh(first);
  m_Tracker->SetInitialFrame(m_FirstMeshFrame);
  // Every frame's mesh at the first mesh's density: limits around the edge it was aimed at, not around its uneven
  // mean, and edges collapsed below 0.4 of it. On SC-HF-I-1 the run takes 78 s instead of 135 s at the same
  // agreement (17,167 vertices at most instead of 36,775); a band of 0.8 to 1.33 lets the phantom's cycle drift 0.65 mm
  // (docs/ACCURACY.md, "The tracked mesh kept at the first mesh's edge").
  m_Tracker->SetEdgeLength(run.firstMeshEdge);
  m_Tracker->SetMinimumEdgeFactor(TrackedMinimumEdgeFactor);
  if (run.poolMask)
  {
    m_Tracker->SetBloodPool(run.poolMask);
    m_Tracker->SetPoolTolerance(OutsidePoolTolerance);
  }
  m_Tracker->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  // Each tracked frame a stage line of its own. The observer holds only `this` and the tracker, which this
  // filter owns, so it cannot outlive what it reads.
  m_Tracker->AddObserver(ProgressEvent(), [this, tracked = 0u, frames = run.frames](const EventObject &) mutable {
    if (m_Tracker->GetNumberOfTrackedSteps() != tracked)
    {
      tracked = m_Tracker->GetNumberOfTrackedSteps();
      m_CurrentStage = "tracking: frame " + std::to_string(tracked) + " of " +
                       std::to_string(m_Tracker->GetNumberOfSteps()) + " (" + std::to_string(frames) + " frames)";
      this->InvokeEvent(ProgressEvent());
    }
  });
  m_Tracker->Update();
  this->EndStage(run, "tracking");
}

// The meshes into this filter's outputs (moved back to the slices as acquired, where they were aligned), their
// volumes, and the end-diastolic and end-systolic frames.
void
DynamicSurfaceReconstructionFilter::MeasureVolumes(const Run & run)
{
  const unsigned int frames = run.frames;
  m_Volumes.assign(frames, 0.0);
  for (unsigned int f = 0; f < frames; ++f)
  {
    GraftMeshOutput(this->GetOutput(f), m_Tracker->GetOutput(f));
    if (run.alignment)
    {
      auto * points = this->GetOutput(f)->GetPoints();
      for (auto p = points->Begin(); p != points->End(); ++p)
      {
        p.Value() = run.alignment->AcquiredPoint(p.Value());
      }
    }
    m_Volumes[f] = TriangleMeshMeasures::Compute(this->GetOutput(f)).signedVolume;
  }
  // How far the surface had left its pool, each frame, before the tracker held the mesh to the pool.
  m_MeshBeyondPool = m_Tracker->GetSurfaceBeyondPool();
  const auto ends = DynamicSurfaceResult::FindCycleEnds(m_Volumes);
  m_EndDiastolicFrame = ends.endDiastolicFrame;
  m_EndSystolicFrame = ends.endSystolicFrame;
  m_EjectionFraction = ends.ejectionFraction;
}

// The result's own checks: a volume that looks like a measurement but is not must not pass silently.
void
DynamicSurfaceReconstructionFilter::CheckResult(unsigned int frames)
{
  m_Warnings.clear();
  for (unsigned int f = 0; f < frames; ++f)
  {
    std::ostringstream line;
    if (!(m_Volumes[f] > 0.0))
    {
      line << "frame " << f << ": the mesh encloses " << m_Volumes[f] / 1000.0
           << " ml, not a positive volume: the surface was lost";
    }
    else if (f < m_PoolVolumes.size() && std::abs(m_Volumes[f] - m_PoolVolumes[f]) > 0.25 * m_PoolVolumes[f])
    {
      line << "frame " << f << ": the mesh encloses " << m_Volumes[f] / 1000.0 << " ml, the blood pool "
           << m_PoolVolumes[f] / 1000.0 << " ml: the surface did not follow the pool";
    }
    else if (f < m_MeshBeyondPool.size() && m_MeshBeyondPool[f].areaShare > MaximumOutsidePoolShare)
    {
      const auto & beyond = m_MeshBeyondPool[f];
      const double farthest = beyond.maximum;
      line << "frame " << f << ": " << 100.0 * beyond.areaShare << "% of the mesh's area lay more than "
           << OutsidePoolTolerance << " mm outside the blood pool ("
           << (std::isfinite(farthest) ? "up to " + std::to_string(farthest) + " mm"
                                       : std::string("some of it over a slice beyond the pool's last"))
           << "), over " << beyond.Slices()
           << ", before it was pulled back: the surface left the pool (folded, took in a neighbour, or stayed where "
              "the pool had been)";
    }
    if (!line.str().empty())
    {
      m_Warnings.push_back(line.str());
    }
  }
  this->CheckSliceBloodLevels();
  this->CheckEndSlicesGrowth();
  if (m_SmoothedNoiseRatio > NoiseAdaptiveSmoothingImageFilter<ImageType>::MaximumNoiseRatio)
  {
    std::ostringstream line;
    line << "the noise in the box is " << m_NoiseRatio << " of its blood-wall contrast, and smoothed in-plane as far "
         << "as the program goes (" << NoiseAdaptiveSmoothingImageFilter<ImageType>::MaximumSmoothingSigma
         << " pixels) still " << m_SmoothedNoiseRatio << " (at most "
         << NoiseAdaptiveSmoothingImageFilter<ImageType>::MaximumNoiseRatio
         << " is followed): the pool's edge follows the noise as much as the wall";
    m_Warnings.push_back(line.str());
  }
  // A ventricle that barely empties or almost wholly does: more likely another surface than the ventricle's
  // (on Sunnybrook SC-HF-I-1 a pool run into its neighbours, about 430 ml over the whole cycle, gave 4%).
  if (m_Warnings.empty() && !(m_EjectionFraction >= 0.05 && m_EjectionFraction <= 0.85))
  {
    std::ostringstream line;
    line << "the ejection fraction " << 100.0 * m_EjectionFraction
         << "% lies outside 5-85%: the surface is likely not the ventricle's (look at the meshes over the images)";
    m_Warnings.push_back(line.str());
  }
}

// A slice whose blood lies below the one split the pool is found at (SeededBloodPoolImageFilter, step 7): the pool
// leaves its blood out, and the mesh, held to the pool, follows. A darkened slice whose blood lies just above the
// split is split alone but not a warning: one split would have held most of its blood.
void
DynamicSurfaceReconstructionFilter::CheckSliceBloodLevels()
{
  for (const auto & darkened : m_DarkenedSlices)
  {
    if (!darkened.belowSplit)
    {
      continue;
    }
    std::ostringstream line;
    line << "slice " << darkened.slice << ": in " << darkened.framesBelow << " of the " << darkened.judgedFrames
         << " frames where the blood pool fills at least " << 100.0 * darkened.judgedPoolShare
         << "% of the voxels around it in this slice, the slice's blood lies below the grey-value split the pool is "
            "found at (its "
            "bright median at "
         << darkened.medianShare
         << " of the box's blood level above the split): a receive coil's falloff or a bias field darkens it";
    if (m_DarkenedSlicesSplitAlone)
    {
      line << "; the pool was found in it at " << darkened.splitFactor
           << " times the split, and its edge there is less certain";
    }
    else
    {
      line << ", and the pool and the volumes miss its blood";
    }
    line << "; correct the bias field first (N4), or give a box that ends before this slice";
    m_Warnings.push_back(line.str());
  }
}

// An end of the pool that grows in systole is the atrium or the outflow tract beyond the valve, and the volumes count
// it (BloodPoolEndSliceGrowth): the ejection fraction is low while everything else looks right.
void
DynamicSurfaceReconstructionFilter::CheckEndSlicesGrowth()
{
  for (const auto & end : BloodPoolEndSliceGrowth::Find(m_SliceBloodLevels, m_EndDiastolicFrame, m_EndSystolicFrame))
  {
    std::ostringstream line;
    line << "slice " << end.slice << ": the blood pool there is larger at end-systole (frame " << m_EndSystolicFrame
         << ", " << end.endSystolicVoxels << " voxels) than at end-diastole (frame " << m_EndDiastolicFrame << ", "
         << end.endDiastolicVoxels << "), and holds " << 100.0 * end.poolShare
         << "% of the end-diastolic pool: a ventricle's cavity shrinks in systole, so this end of the pool lies past "
            "the valve (the atrium or the outflow tract) and the volumes count it; look at the report's slices at "
            "end-systole and give a box that ends below the valve there";
    m_Warnings.push_back(line.str());
  }
}

double
DynamicSurfaceReconstructionFilter::AutomaticKernelRadius(double smallestSpacing)
{
  return SurfaceType::DefaultKernelRadiusFactor * SurfaceScale(smallestSpacing);
}

double
DynamicSurfaceReconstructionFilter::AutomaticEdgeLength(double smallestSpacing)
{
  return WLSSurfaceMeshSource<SurfaceType>::DefaultEdgeLengthFactor * SurfaceScale(smallestSpacing);
}

double
DynamicSurfaceReconstructionFilter::AutomaticSamplingStep(double smallestSpacing)
{
  return WLSSurfaceMeshSource<SurfaceType>::DefaultSamplingStepFactor * SurfaceScale(smallestSpacing);
}

// Slices a kernel radius apart: on the five ACDC studies (10 mm slices over 1.37-1.56 mm pixels: 3 or 4 per gap
// instead of 5 or 6 a pixel apart) patient064's pipeline took half the time, with the same Dice on all five and
// distances within 0.02 mm; on the phantom (5 mm over 1.67 mm) one slice a kernel radius apart instead of two moved
// its worst surface point from 0.103 to 0.124 of the implicit function, hence the floor of two (docs/ACCURACY.md,
// "Slices a kernel radius apart"). The one-pixel rule stays the ceiling.
unsigned int
DynamicSurfaceReconstructionFilter::InsertedSlicesFor(const ImageType::SpacingType & spacing, double kernelRadius)
{
  if (!(kernelRadius > 0.0) || !std::isfinite(kernelRadius))
  {
    itkGenericExceptionMacro("InsertedSlicesFor: the kernel radius must be a positive number of mm; got "
                             << kernelRadius);
  }
  using InterpolationType = OpticalFlowSliceInterpolationImageFilter<ImageType>;
  const unsigned int sliceAxis = InterpolationType::LargestSpacingAxis(spacing);
  const unsigned int pixelApart = InterpolationType::AutomaticInsertedSlicesFor(
    spacing[sliceAxis], InterpolationType::InPlaneSpacing(spacing, sliceAxis));
  const unsigned int kernelApart = InterpolationType::AutomaticInsertedSlicesFor(spacing[sliceAxis], kernelRadius);
  return std::min(pixelApart, std::max(2u, kernelApart));
}

bool
DynamicSurfaceReconstructionFilter::EnrichesSlices(const ImageType::SpacingType & spacing) const
{
  using InterpolationType = OpticalFlowSliceInterpolationImageFilter<ImageType>;
  const unsigned int sliceAxis = InterpolationType::LargestSpacingAxis(spacing);
  return m_SliceEnrichment == SliceEnrichmentEnum::On ||
         (m_SliceEnrichment == SliceEnrichmentEnum::Automatic &&
          spacing[sliceAxis] > 2.0 * InterpolationType::InPlaneSpacing(spacing, sliceAxis));
}

double
DynamicSurfaceReconstructionFilter::EstimateStepThreshold(const ImageType *   image,
                                                          const PhysicalBox & box,
                                                          unsigned int        frame)
{
  return 0.5 * BloodPoolLevels::OfBox(image, box, frame).Contrast();
}

void
DynamicSurfaceReconstructionFilter::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "StepThreshold: " << m_StepThreshold << std::endl;
  os << indent << "BoundingBox: " << m_BoundingBox << (m_FindsBoundingBox ? " (found)" : "") << std::endl;
  os << indent << "FinderConfidence: " << m_FinderConfidence << std::endl;
  os << indent << "KernelRadius: " << m_KernelRadius << std::endl;
  os << indent << "TimeScale: " << m_TimeScale << std::endl;
  os << indent << "ReferenceFrame: " << m_ReferenceFrame << std::endl;
  os << indent << "FirstMeshWherePoolReachesEverySlice: " << m_FirstMeshWherePoolReachesEverySlice << std::endl;
  os << indent << "FirstMeshFrame: " << m_FirstMeshFrame << std::endl;
  os << indent << "AlignBreathHolds: " << m_AlignBreathHolds << std::endl;
  os << indent << "SliceOffsets:";
  for (const auto & o : m_SliceOffsets)
  {
    os << " (" << o[0] << ", " << o[1] << ")";
  }
  os << std::endl;
  os << indent << "LargestSliceOffset: " << m_LargestSliceOffset << " mm" << std::endl;
  os << indent << "TargetEdgeLength: " << m_TargetEdgeLength << std::endl;
  os << indent << "Periodic: " << m_Periodic << std::endl;
  os << indent << "TwoMeansMethod: " << m_TwoMeansMethod << std::endl;
  os << indent << "SliceEnrichment: " << m_SliceEnrichment << std::endl;
  os << indent << "SliceInterpolation: " << m_SliceInterpolation << std::endl;
  os << indent << "InsertedSlices: " << m_InsertedSlices << std::endl;
  os << indent << "CurrentStage: " << m_CurrentStage << std::endl;
  os << indent << "SeededBloodPool: " << m_SeededBloodPool << std::endl;
  os << indent << "SplitDarkenedSlicesAlone: " << m_SplitDarkenedSlicesAlone << std::endl;
  os << indent << "SplitBrightenedSlicesHigher: " << m_SplitBrightenedSlicesHigher << std::endl;
  os << indent << "FollowInPlaneShading: " << m_FollowInPlaneShading << std::endl;
  os << indent << "DropEndSlicesGrowingInSystole: " << m_DropEndSlicesGrowingInSystole << std::endl;
  os << indent << "FillTransientLoss: " << m_FillTransientLoss << std::endl;
  os << indent << "BoundSliceWidening: " << m_BoundSliceWidening << std::endl;
  os << indent << "NoiseAdaptiveSmoothing: " << m_NoiseAdaptiveSmoothing << std::endl;
  os << indent << "NoiseRatio: " << m_NoiseRatio << std::endl;
  os << indent << "SmoothedNoiseRatio: " << m_SmoothedNoiseRatio << std::endl;
  os << indent << "NoiseSmoothingSigma: " << m_NoiseSmoothingSigma << " mm" << std::endl;
  os << indent << "SeedPoint: " << this->GetSeedPoint() << std::endl;
  os << indent << "HasSeedPoint: " << m_HasSeedPoint << " (else the found seed, else the box's centre)" << std::endl;
  os << indent << "FindsBoundingBox: " << m_FindsBoundingBox << std::endl;
  os << indent << "FoundSeedPoint: " << m_FoundSeedPoint << (m_HasFoundSeedPoint ? "" : " (none)") << std::endl;
  os << indent << "HasFoundSeedPoint: " << m_HasFoundSeedPoint << std::endl;
  os << indent << "NumberOfPoints: " << m_NumberOfPoints << std::endl;
  os << indent << "Surface: " << m_Surface.GetPointer() << std::endl;
  os << indent << "Tracker: " << m_Tracker.GetPointer() << std::endl;
  os << indent << "FirstMeshSimplification: " << m_Simplification << std::endl;
  os << indent << "EndDiastolicFrame: " << m_EndDiastolicFrame << std::endl;
  os << indent << "EndSystolicFrame: " << m_EndSystolicFrame << std::endl;
  os << indent << "EjectionFraction: " << m_EjectionFraction << std::endl;
  os << indent << "Warnings: " << m_Warnings.size() << std::endl;
  os << indent << "Volumes: " << m_Volumes.size() << " frames" << std::endl;
  os << indent << "PoolVolumes: " << m_PoolVolumes.size() << " frames" << std::endl;
  os << indent << "PoolCentroids: " << m_PoolCentroids.size() << " frames" << std::endl;
  os << indent << "MeshBeyondPool: " << m_MeshBeyondPool.size() << " frames" << std::endl;
  os << indent << "SliceBloodLevels: " << m_SliceBloodLevels.size() << " frames" << std::endl;
  os << indent << "DarkenedSlices: " << m_DarkenedSlices.size() << std::endl;
  os << indent << "DarkenedSlicesSplitAlone: " << m_DarkenedSlicesSplitAlone << std::endl;
  os << indent << "BrightenedSlices: " << m_BrightenedSlices.size() << std::endl;
  os << indent << "BrightenedSlicesSplitHigher: " << m_BrightenedSlicesSplitHigher << std::endl;
  os << indent << "InPlaneShading: " << m_InPlaneShading.size() << " slices" << std::endl;
  os << indent << "TransientGrowth: " << m_TransientGrowth.size() << " runs" << std::endl;
  os << indent << "TransientLoss: " << m_TransientLoss.size() << " runs" << std::endl;
  os << indent << "EndSlicesGrownInSystole: " << m_EndSlicesGrownInSystole.size() << " dropped" << std::endl;
  os << indent << "ShadedExtension: " << m_ShadedExtension.size() << " slices" << std::endl;
  os << indent << "WideningCut: " << m_WideningCut.size() << " slices" << std::endl;
  os << indent << "StageTimes: " << m_StageTimes.size() << " stages" << std::endl;
}

} // end namespace itk
