/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkSeededBloodPoolImageFilter_h
#define itkSeededBloodPoolImageFilter_h

#include "itkBloodPoolConditionedImageFilter.h"
#include "itkBloodPoolEndSliceGrowth.h"
#include "itkBloodPoolSectorLevels.h"
#include "itkBloodPoolShadedExtension.h"
#include "itkBloodPoolTransientGrowth.h"
#include "itkBloodPoolTransientLoss.h"
#include "itkBloodPoolWideningCut.h"
#include "itkImage.h"
#include "itkImageToImageFilter.h"
#include "itkPhysicalBox.h"
#include "itkSliceShadingPlane.h"

#include <map>
#include <set>
#include <vector>

namespace itk {
/** \class SeededBloodPoolImageFilter
 * \brief The cavity of the chamber that holds a seed, in every frame of a 4-D cine stack, drawn as the
 * experts draw it: papillary muscles and trabeculations inside, bright neighbours cut off.
 *
 * The paper reduces the user's input to "one intuitive intensity threshold and the surface component of
 * interest" and takes the largest component. On real cine MRI there is no single clean component: the right
 * ventricle, the atria, the outflow tract and epicardial fat touch the left-ventricular blood pool through
 * thin bridges or partial volume, and the bright blood between trabeculae and papillary muscles is not the
 * smooth endocardium that cardiologists contour. This filter makes the component of interest a part of the
 * method. Per frame (x, y, z the space, axis 3 the frames; z the slice axis of a short-axis stack):
 *
 * 1. Levels: the exact 2-means split of the box's voxels capped at their 99th percentile, and the two cluster
 *    means (dark wall, bright blood): BloodPoolLevels.
 * 2. Bright voxels inside the box, opened in-plane by a disc of BridgeRadius: bridges narrower than
 *    twice the radius are cut.
 * 3. The 3-D face-connected component of interest: at ReferenceFrame the one nearest to the seed (the
 *    box's centre unless SetSeedPoint was called; at most MaximumSeedDistance away), in each following
 *    frame (cyclically) the one that overlaps the previous frame's most, so the pool is followed as it moves.
 *    A neighbour joined to the chamber in one slice is in that component in every slice, so each slice keeps
 *    one in-plane piece of it: from the seed's slice (the piece nearest the seed; in later frames the piece
 *    most over the previous frame's pool) towards both ends, the piece most over its inner neighbour's, as
 *    long as at least MinimumSliceOverlap of the smaller of the two lies over the other.
 * 4. What the opening trimmed off the component's own edge is given back (a conditional dilation by the
 *    same radius within the bright voxels), the pool grows by at most TrabecularDepth into the grey
 *    trabeculated layer (voxels above wall + WallFraction (blood - wall), the two levels the medians inside the
 *    pool and in a ring outside it, per sector of angle about each slice's pool with LocalEdgeLevels, since a
 *    coil's shading is not uniform across a slice, else per slice), the slices are closed in-plane by a disc of
 *    ClosingRadius, their holes filled, (ConvexSlices) each made its convex hull and (EllipticSlices), where
 *    it is flattened, joined with the ellipse through its hull's corners: papillary muscles and trabeculae
 *    near the wall fall inside, as the experts draw.
 * 5. Slices at the ends of the stack whose pool is not ringed by dark wall (at least MinimumRingShare of
 *    a ring of RingWidth around it below the split) are atrium or outflow tract, not ventricle; a slice
 *    whose pool lies mostly (more than 1 - MinimumSliceOverlap) outside its inner neighbour's is a
 *    neighbour chamber reached through the gap between slices. From the slice of the largest pool
 *    outwards, the first such slice and all beyond it are dropped; where that would drop the slice step 3
 *    started from (the seed's), the walk starts from that slice instead: the pool is the one that holds the seed.
 *    Then an end slice split lower (step 7's darkened slices) whose pool is over MaximumSliceGrowth times its inner
 *    neighbour's is dropped, and the new end judged again: walked from their largest slice, the experts' slices
 *    reach at most 1.05 times their inner neighbour's area, and an end that widens by half is the atrium or the
 *    outflow tract the base opens into, joined through the lowered split. Last (BoundSliceWidening), from the
 *    seed's slice outwards, each slice keeps only what lies within MaximumSliceWidening of its inner neighbour's
 *    pool as kept (from the largest slice where the seed's is empty): walked from their largest slice, the
 *    experts' cavity reaches at most 9.2 mm beyond its inner neighbour's on the shared studies, while the outflow
 *    tract joined to a basal slice through a neck wider than the opening cuts reaches 16-25 mm beyond it
 *    (SC-HF-I-1's slice 9 in systole, measured on the meshes' cuts; GetWideningCut). A seed in the apex's last two
 *    slices would cut the cavity there: towards the base the experts' cavity widens by up to 15 mm a slice.
 * 6. Over the frames, each voxel is inside where it is inside in most of the 2 TemporalMedianRadius + 1
 *    frames around (cyclically: the cine is one cycle). The steps above decide each frame alone, and at the
 *    base a slice's pool can take in a neighbour, or lose the ventricle, for one or two frames; the wall
 *    moves little from one frame to the next. Such a jump is a step in time that no smooth surface in
 *    space-time spans (docs/ACCURACY.md, "Why the defaults are slow on the Sunnybrook studies"). A slice split
 *    lower than its frame (step 7's darkened slices) lies nearer its wall's grey values and flickers more: its
 *    majority is taken over two frames more (one each side), where the cycle has them. Where a slice's pool
 *    grows by at least MinimumTransientGrowth over both frames either side for at most MaximumTransientFrames
 *    frames (or TransientGrowthCycleShare of the cycle, where longer) and then falls back, it took in a
 *    neighbour for those frames (the right ventricle across the septum, a chamber beside the base): there it is
 *    cut to the union of the two frames' pools, grown by TransientMargin (GetTransientGrowth). Where an end
 *    slice's pool is lost for at most MaximumTransientFrames frames and comes back (FillTransientLoss), its blood
 *    fell below the levels for those frames (a coil's falloff, a dim apex): there it is filled with the voxels
 *    both frames' pools hold in it, where they touch the inner neighbour's pool (from the seed's slice outwards,
 *    so that an end lost by several slices is filled slice by slice; GetTransientLoss). The tracked mesh does not
 *    follow an end that comes back.
 * 7. Slices a receive coil darkens or brightens, judged from each slice's voxels within SliceLevelNeighbourhood of
 *    the first pass's pool in it or either neighbouring slice (the blood and the wall around it, whatever else the
 *    box holds: judged from the box's slice, the judgement flipped with the box's size), in the frames where the
 *    pool fills at least MinimumJudgedPoolShare of those voxels: a slice whose blood lies below its frame's split,
 *    or less than SplitAloneBloodShare of the way above it, over much of the cycle (a coil's falloff,
 *    GetDarkenedSlices) loses its blood from the pool; a slice whose pool's blood is brighter than its frame's (a
 *    coil near the apex, GetBrightenedSlices) has its wall nearer the split, and where the wall rises above it the
 *    pool takes the wall in. With SplitDarkenedSlicesAlone and SplitBrightenedSlicesHigher, steps 2-6 run again
 *    with such slices' splits scaled to their own levels (BloodPoolDarkenedSlice::splitFactor,
 *    BloodPoolBrightenedSlice::splitFactor) in every frame.
 * 8. Shading across a slice: a coil brightens the side of a slice nearer to it, so a level that is right on one
 *    side of the cavity lies in the wall on the other (SC-HF-I-2: the pool 2-3 px past the experts' contour by
 *    the anterior wall, as far short of it by the inferolateral one). With FollowInPlaneShading, a plane is fitted
 *    per slice to the first pass's blood (the pool deeper than TrabecularDepth inside its edge and above the split,
 *    over the whole cycle: a coil does not move with the heart), and steps 2-6 run again with the cavity's edge
 *    level (step 4, where LocalEdgeLevels is off: its sectors measure the shading themselves) times the plane's
 *    gain at each voxel, followed as far as the plane explains the blood's variance
 *    (SliceShadingPlane, GetInPlaneShading), and the split (step 2) times the gain where the gain is above 1: only
 *    raised, since a lower split opens the bridges to the neighbours. In a slice split lower (a darkened one) the
 *    edge level too is only raised: such a slice lies near its wall's grey values already. Where the gain is below
 *    1, the far side of the cavity from the coil, its blood can lie below the split, and the pool then ends on a
 *    straight edge across the cavity with no wall there. With ExtendIntoShadedBlood, each slice's piece (but a
 *    brightened slice's, whose first pass took its wall in and so fitted no coil's plane) grows
 *    in-plane through the voxels above the split times the gain (opened as in step 2), so the lower split opens no
 *    path to another slice or piece; from the seed's slice outwards, a slice grows no further than
 *    MaximumSliceWidening beyond its inner neighbour's piece: the cavity's wall runs smoothly along its axis, and
 *    a chamber beside the base reached through a thinned wall does not (GetShadedExtension).
 *
 * 9. An end of the pool that fills in systole: a ventricle's cavity shrinks from end-diastole to end-systole in every
 *    slice, and the base descends, so an end slice whose pool is larger over systole than over diastole (the medians
 *    over the half of the frames where the rest of the pool holds least, and over the other half, so that a frame or
 *    two a rule cuts does not decide; BloodPoolEndSliceGrowth's bounds) holds
 *    the atrium or the outflow tract the ventricle opens into, at every frame (SC-HF-I-1's top slice, a round chamber
 *    with a thin wall at end-diastole too). With DropEndSlicesGrowingInSystole it is dropped in every frame and the
 *    new end judged again (GetEndSlicesGrownInSystole); the seed's slice and two slices at least are kept, and a
 *    cycle of fewer than four frames is not judged.
 *
 * The output is a mask (1 inside the pool) on the input's grid; it is 0 outside the box. The levels, the
 * pool's centroid per frame and each slice's blood level (GetSliceBloodLevels) are available after Update().
 * BloodPoolConditionedImageFilter turns the mask into the image the boundary votes run on.
 *
 * \par Parameters
 * BoundingBox (required), SeedPoint (mm; default the box's centre), ReferenceFrame, BridgeRadius,
 * ClosingRadius, TrabecularDepth, WallFraction, LocalEdgeLevels, EdgeLevelSectors, ConvexSlices, EllipticSlices,
 * FlattenedShare, RingWidth, MinimumRingShare, MinimumSliceOverlap, MaximumSeedDistance, TemporalMedianRadius,
 * MaximumTransientFrames, FillTransientLoss, MinimumTransientGrowth, TransientMargin, MinimumJudgedPoolShare,
 * SplitAloneBloodShare, SplitDarkenedSlicesAlone, SplitBrightenedSlicesHigher, FollowInPlaneShading,
 * ExtendIntoShadedBlood, MaximumSliceWidening, BoundSliceWidening, SliceLevelNeighbourhood, MaximumSliceGrowth,
 * DropEndSlicesGrowingInSystole.
 *
 * \par References
 * M. Fenchel, S. Gumhold, H.-P. Seidel, "Dynamic Surface Reconstruction from 4D-MR Images", VMV 2005
 * (section 1: the surface component of interest). The convention for the cavity: J. Schulz-Menger et al.,
 * "Standardized image interpretation and post-processing in cardiovascular magnetic resonance", J Cardiovasc
 * Magn Reson 22:19 (2020), doi:10.1186/s12968-020-00610-6.
 *
 * \sa BloodPoolConditionedImageFilter, DynamicSurfaceReconstructionFilter
 * \ingroup DynamicSurface
 */
template <typename TInputImage, typename TOutputImage = Image<unsigned char, TInputImage::ImageDimension>>
class SeededBloodPoolImageFilter : public ImageToImageFilter<TInputImage, TOutputImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(SeededBloodPoolImageFilter);

  using Self = SeededBloodPoolImageFilter;
  using Superclass = ImageToImageFilter<TInputImage, TOutputImage>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(SeededBloodPoolImageFilter, ImageToImageFilter);

  static_assert(TInputImage::ImageDimension == 4, "SeededBloodPoolImageFilter takes x, y, z, t images");

  using InputImageType = TInputImage;
  using OutputImageType = TOutputImage;
  using SpatialPointType = PhysicalBox::PointType;

  /** The grey levels of one frame in the box: the two 2-means cluster means and the split between them. */
  using Levels = BloodPoolLevels;

  /** The box around the chamber (mm). Required. The pool never leaves it. */
  void
  SetBoundingBox(const PhysicalBox & box)
  {
    m_BoundingBox = box;
    this->Modified();
  }
  itkGetConstReferenceMacro(BoundingBox, PhysicalBox);

  /** A point in the cavity at ReferenceFrame (mm, the image's physical space). Default: the box's centre. */
  void
  SetSeedPoint(const SpatialPointType & seed)
  {
    m_SeedPoint = seed;
    m_HasSeedPoint = true;
    this->Modified();
  }
  /** Back to the default seed, the box's centre. */
  void
  UnsetSeedPoint()
  {
    m_HasSeedPoint = false;
    this->Modified();
  }
  itkGetConstMacro(HasSeedPoint, bool);
  /** The seed given, or the box's centre. */
  SpatialPointType
  GetSeedPoint() const
  {
    return m_HasSeedPoint ? m_SeedPoint : m_BoundingBox.GetCenter();
  }

  /** The frame the seed is in. Default 0. */
  itkSetMacro(ReferenceFrame, unsigned int);
  itkGetConstMacro(ReferenceFrame, unsigned int);

  /** Radius of the in-plane opening that cuts bridges (mm; at least one pixel). Default 2 mm, in [0, 50]. */
  itkSetClampMacro(BridgeRadius, double, 0.0, 50.0);
  itkGetConstMacro(BridgeRadius, double);

  /** Radius of the in-plane closing that takes papillary muscles and trabeculae in (mm). Default 6 mm, in
   * [0, 50]; 0: holes are filled but nothing is closed. */
  itkSetClampMacro(ClosingRadius, double, 0.0, 50.0);
  itkGetConstMacro(ClosingRadius, double);

  /** How far the pool grows from the bright blood into grey trabeculae (mm). Default 4 mm, in [0, 20]. */
  itkSetClampMacro(TrabecularDepth, double, 0.0, 20.0);
  itkGetConstMacro(TrabecularDepth, double);

  /** Where the cavity ends: WallFraction of the way from the wall's grey level up to the blood's (both
   * measured around the pool, per sector with LocalEdgeLevels, else per slice). Default 0.2, in [0, 1]. On the
   * voxels either side of the experts' contour, the level that best tells the two sides apart (the middle of the
   * levels that do equally well) lies at a median 0.19 per sector (quartiles 0.09 and 0.34) and 0.23 per slice on
   * the seven shared studies, from 0.10 (ACDC patient016) to 0.38 (SC-HF-I-2) per sector by study
   * (scripts/edge-level-calibration.py). The phantom's surface is the 50% edge of a blurred step with no trabecular
   * layer: the lower the level, the higher its volumes (4.0-6.7% at 0.2, about 8% at 0.17, 2.3-4.7% at 0.25;
   * docs/ACCURACY.md, "The cavity's edge level per sector"). */
  itkSetClampMacro(WallFraction, double, 0.0, 1.0);
  itkGetConstMacro(WallFraction, double);

  /** Whether the cavity's edge level (step 4) is measured sector by sector around each slice's pool
   * (BloodPoolSectorLevels) rather than once per slice. Default on. */
  itkSetMacro(LocalEdgeLevels, bool);
  itkGetConstMacro(LocalEdgeLevels, bool);
  itkBooleanMacro(LocalEdgeLevels);

  /** How many sectors of angle around the pool's centroid LocalEdgeLevels measures. Default 12, in [1, 64]. */
  itkSetClampMacro(EdgeLevelSectors, unsigned int, 1, 64);
  itkGetConstMacro(EdgeLevelSectors, unsigned int);

  /** Whether each slice's pool is made convex (its convex hull): papillary muscles and trabeculae that touch the
   * wall lie in the concavities the closing cannot reach, and the experts' short-axis contour of the left
   * ventricle runs along the compact wall around them. Default on; off for a chamber that is not convex in its
   * slices (the right ventricle). */
  itkSetMacro(ConvexSlices, bool);
  itkGetConstMacro(ConvexSlices, bool);
  itkBooleanMacro(ConvexSlices);

  /** Whether a flattened slice's pool is joined with the ellipse fitted to the corners of its convex hull
   * (SliceShapeCompletion::JoinHullEllipsePerSlice), bright voxels outside the pool excepted. At end-systole
   * papillary muscles and compacted trabeculae flatten the blood between the places it touches the compact wall,
   * and the hull's straight sides cut through the cavity the experts draw; the ellipse through those places runs
   * along the wall. Default on; off for a chamber that is not round in its slices (the right ventricle). */
  itkSetMacro(EllipticSlices, bool);
  itkGetConstMacro(EllipticSlices, bool);
  itkBooleanMacro(EllipticSlices);

  /** A slice's pool is flattened when it holds less than this share of the pixel centres inside the ellipse
   * through its hull's corners. Default 0.85, in [0.5, 1]. On the five ACDC studies the slices where the experts'
   * cavity is over 1.2 times the pool hold 0.72 to 0.84; those whose pool is the cavity 0.84 to 0.97, most of
   * them over 0.89 (docs/ACCURACY.md). */
  itkSetClampMacro(FlattenedShare, double, 0.5, 1.0);
  itkGetConstMacro(FlattenedShare, double);

  /** Width of the ring around a slice's pool that must be mostly wall (mm). Default 4 mm, in [0.5, 50]. */
  itkSetClampMacro(RingWidth, double, 0.5, 50.0);
  itkGetConstMacro(RingWidth, double);

  /** The share of the ring below the split that makes a slice ventricle. Default 0.5, in [0, 1]; 0 keeps
   * every slice. */
  itkSetClampMacro(MinimumRingShare, double, 0.0, 1.0);
  itkGetConstMacro(MinimumRingShare, double);

  /** The share of a slice's pool that must lie over its inner neighbour's (the next slice towards the
   * largest pool) for the slice to stay. Default 0.5, in [0, 1]; 0 keeps every slice that is ringed by wall. */
  itkSetClampMacro(MinimumSliceOverlap, double, 0.0, 1.0);
  itkGetConstMacro(MinimumSliceOverlap, double);

  /** Half the width of the window of frames each voxel's majority is taken over (frames). Default 1 (three
   * frames), in [0, 10]; 0 keeps each frame's pool as found. Not applied to stacks of fewer than
   * 2 TemporalMedianRadius + 1 frames. */
  itkSetClampMacro(TemporalMedianRadius, unsigned int, 0, 10);
  itkGetConstMacro(TemporalMedianRadius, unsigned int);

  /** The longest run of frames in which a slice's pool may grow and fall back and be taken as a neighbour taken
   * in, or an end slice be lost and come back and be filled (step 6). Default 3, in [0, 10]; 0 keeps every run
   * (TransientGrowthCycleShare then applies to none). A run must leave two frames of the cycle outside it. */
  itkSetClampMacro(MaximumTransientFrames, unsigned int, 0, 10);
  itkGetConstMacro(MaximumTransientFrames, unsigned int);

  /** The longest run of the growth cut as a share of the cycle's frames (rounded down), where that is longer than
   * MaximumTransientFrames: a neighbour can stay for more frames of a finer cine. Default 0.25, in [0, 0.5]; 0: the
   * growth cut's runs too are at most MaximumTransientFrames. A cavity's slice area has one peak over the cycle, at
   * end-diastole, and over a quarter of the cycle before it (diastasis, the atrial kick) it stays within a few
   * percent of it. On the seven shared studies no slice between the ends grows by more than 1.16 over both frames
   * either side in any run of up to seven frames, but SC-HF-I-2's slice 5 with the right ventricle taken in for
   * five (1.22; docs/ACCURACY.md, "A neighbour taken in for a quarter of the cycle"). Not applied to the loss
   * filling: the base leaves an end slice for longer in systole. */
  itkSetClampMacro(TransientGrowthCycleShare, double, 0.0, 0.5);
  itkGetConstMacro(TransientGrowthCycleShare, double);

  /** Whether an end slice's pool lost for at most MaximumTransientFrames frames, and held in the frames either side,
   * is filled there (step 6; GetTransientLoss). Default on. */
  itkSetMacro(FillTransientLoss, bool);
  itkGetConstMacro(FillTransientLoss, bool);
  itkBooleanMacro(FillTransientLoss);

  /** How much larger than both frames either side a slice's pool must be in every frame of such a run. Default 1.2
   * (ACDC's five studies: at most 1.13 over runs of up to four frames; the Sunnybrook studies' neighbours taken in
   * 1.24-1.28, one of 1.17 left), in [1, 10]. */
  itkSetClampMacro(MinimumTransientGrowth, double, 1.0, 10.0);
  itkGetConstMacro(MinimumTransientGrowth, double);

  /** How far the cut pool may reach past the two frames' pools (mm): the wall's motion over the run. Default
   * 2 mm, in [0, 50]. */
  itkSetClampMacro(TransientMargin, double, 0.0, 50.0);
  itkGetConstMacro(TransientMargin, double);

  /** How far from the seed the nearest bright component may lie (mm). Default 15 mm, > 0. */
  itkSetClampMacro(MaximumSeedDistance, double, 1e-3, 1e3);
  itkGetConstMacro(MaximumSeedDistance, double);

  /** The share of the slice's judged voxels (step 7) the pool must fill for the slice's blood to be judged: below it
   * the slice's 2-means splits wall from background, not blood from wall (the phantom's end slices flip below 8%;
   * Sunnybrook SC-HF-I-2's darkened basal slices are judged at 15-60%). Default 0.15, in [0.01, 1]. */
  itkSetClampMacro(MinimumJudgedPoolShare, double, 0.01, 1.0);
  itkGetConstMacro(MinimumJudgedPoolShare, double);

  /** A slice is darkened where its blood's share (BloodPoolSliceLevel::share) lies below this in more than half of
   * its judged frames and in at least a quarter of the cycle (step 7). Default 0.2: on the shared studies' judged
   * slices the median share is +0.31 or more, but on Sunnybrook SC-HF-I-2 +0.11, -0.01 and -0.12 on the three basal
   * slices (docs/ACCURACY.md, "Darkened slices split at their own level"); 0: only slices whose blood lies below the
   * split. In [0, 1]. */
  itkSetClampMacro(SplitAloneBloodShare, double, 0.0, 1.0);
  itkGetConstMacro(SplitAloneBloodShare, double);

  /** Whether darkened slices are split at their own level (step 7). Default on. */
  itkSetMacro(SplitDarkenedSlicesAlone, bool);
  itkGetConstMacro(SplitDarkenedSlicesAlone, bool);
  itkBooleanMacro(SplitDarkenedSlicesAlone);

  /** Whether brightened slices are split higher, at their own level (step 7). Default on. */
  itkSetMacro(SplitBrightenedSlicesHigher, bool);
  itkGetConstMacro(SplitBrightenedSlicesHigher, bool);
  itkBooleanMacro(SplitBrightenedSlicesHigher);

  /** Whether the levels follow each slice's shading across its plane (step 8). Default on. */
  itkSetMacro(FollowInPlaneShading, bool);
  itkGetConstMacro(FollowInPlaneShading, bool);
  itkBooleanMacro(FollowInPlaneShading);

  /** Whether, with FollowInPlaneShading, a slice's piece grows into its blood that the shading darkens below the
   * split (step 8). Default on. */
  itkSetMacro(ExtendIntoShadedBlood, bool);
  itkGetConstMacro(ExtendIntoShadedBlood, bool);
  itkBooleanMacro(ExtendIntoShadedBlood);

  /** How far a slice's pool may reach beyond its inner neighbour's (BoundSliceWidening, step 5) and its piece grow
   * into shaded blood beyond its inner neighbour's piece (mm, step 8), as an in-plane disc of whole pixels. Default
   * 10 mm: walked from their largest slice, the experts' cavities reach at most 6.4 mm beyond their inner
   * neighbour's on the shared ACDC studies (10 mm slices) and 9.2 mm on Sunnybrook's
   * (scripts/expert-slice-widening.py). In [0, 1000]. */
  itkSetClampMacro(MaximumSliceWidening, double, 0.0, 1e3);
  itkGetConstMacro(MaximumSliceWidening, double);

  /** Whether each slice's pool is kept within MaximumSliceWidening of its inner neighbour's, from the seed's slice
   * outwards (step 5): the cavity's wall runs smoothly along its axis, and the outflow tract or a chamber the base
   * opens into, reached through a wide neck in one slice, reaches far beyond its inner neighbour's. Default on. */
  itkSetMacro(BoundSliceWidening, bool);
  itkGetConstMacro(BoundSliceWidening, bool);
  itkBooleanMacro(BoundSliceWidening);

  /** How far around the first pass's pool (in its slice or either neighbour, in-plane, mm) a slice's voxels count
   * for its blood level (step 7). Default 10 mm, about the wall's thickness; 0: the slice's voxels in the box. */
  itkSetClampMacro(SliceLevelNeighbourhood, double, 0.0, 1e3);
  itkGetConstMacro(SliceLevelNeighbourhood, double);

  /** The most the pool of an end slice split lower may exceed its inner neighbour's area (step 5). Default 1.5; 0: no
   * limit. */
  itkSetMacro(MaximumSliceGrowth, double);
  itkGetConstMacro(MaximumSliceGrowth, double);

  /** Whether an end slice whose pool is larger over systole than over diastole is dropped (step 9). Default on. */
  itkSetMacro(DropEndSlicesGrowingInSystole, bool);
  itkGetConstMacro(DropEndSlicesGrowingInSystole, bool);
  itkBooleanMacro(DropEndSlicesGrowingInSystole);

  /** One slice's blood against the frame's split (BloodPoolSliceLevel). */
  using SliceBloodLevel = BloodPoolSliceLevel;
  using DarkenedSlice = BloodPoolDarkenedSlice;
  using BrightenedSlice = BloodPoolBrightenedSlice;

  /** After Update(): the darkened slices the first pass found (step 7), and whether they were split alone. */
  const std::vector<DarkenedSlice> &
  GetDarkenedSlices() const
  {
    return m_DarkenedSlices;
  }
  itkGetConstMacro(DarkenedSlicesSplitAlone, bool);

  /** After Update(): the brightened slices the first pass found (step 7), and whether they were split higher. */
  const std::vector<BrightenedSlice> &
  GetBrightenedSlices() const
  {
    return m_BrightenedSlices;
  }
  itkGetConstMacro(BrightenedSlicesSplitHigher, bool);

  /** After Update(), with FollowInPlaneShading: each slice's shading across its plane (step 8), the slices whose
   * first-pass pool held enough voxels to fit it. Empty with FollowInPlaneShading off. */
  const std::vector<BloodPoolSliceShading> &
  GetInPlaneShading() const
  {
    return m_InPlaneShading;
  }

  /** After Update(), with ExtendIntoShadedBlood: the slices whose pool grew into shaded blood (step 8). */
  const std::vector<BloodPoolShadedExtension> &
  GetShadedExtension() const
  {
    return m_ShadedExtension;
  }

  /** After Update(): per frame, every slice of the box, apex or base alike, in the order of the image's slices. */
  const std::vector<std::vector<SliceBloodLevel>> &
  GetSliceBloodLevels() const
  {
    return m_SliceBloodLevels;
  }

  /** After Update(), with BoundSliceWidening: the slices whose pool reached beyond MaximumSliceWidening of its inner
   * neighbour's and was cut there (step 5), over the last pass. */
  const std::vector<BloodPoolWideningCut> &
  GetWideningCut() const
  {
    return m_WideningCut;
  }

  /** After Update(): the runs of frames in which a slice's pool grew and fell back, and was cut (step 6). */
  const std::vector<BloodPoolTransientGrowth> &
  GetTransientGrowth() const
  {
    return m_TransientGrowth;
  }

  /** After Update(), with FillTransientLoss: the runs of frames in which an end slice's pool was lost and came back,
   * and was filled (step 6), over the last pass. */
  const std::vector<BloodPoolTransientLoss> &
  GetTransientLoss() const
  {
    return m_TransientLoss;
  }

  /** After Update(), with DropEndSlicesGrowingInSystole: the end slices dropped because their pool was larger over
   * systole than over diastole (step 9; BloodPoolEndSliceGrowth's voxel counts the medians over each half), in the
   * order dropped. */
  const std::vector<BloodPoolEndSliceGrowth> &
  GetEndSlicesGrownInSystole() const
  {
    return m_EndSlicesGrownInSystole;
  }

  /** After Update(): per frame, the levels, the pool's voxel count and its centroid (mm). */
  const std::vector<Levels> &
  GetLevels() const
  {
    return m_Levels;
  }
  const std::vector<SizeValueType> &
  GetPoolVoxels() const
  {
    return m_PoolVoxels;
  }
  const std::vector<SpatialPointType> &
  GetPoolCentroids() const
  {
    return m_PoolCentroids;
  }

protected:
  SeededBloodPoolImageFilter() = default;
  ~SeededBloodPoolImageFilter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

  void
  VerifyPreconditions() ITKv5_CONST override;
  void
  GenerateInputRequestedRegion() override;
  /** Every frame, always: each frame's pool starts from the previous one's, and step 6 reads the frames around it. */
  void
  EnlargeOutputRequestedRegion(DataObject * output) override;
  void
  GenerateData() override;

private:
  using FrameImageType = Image<float, 3>;
  using MaskType = Image<unsigned char, 3>;
  using LabelImageType = Image<unsigned int, 3>;

  typename FrameImageType::Pointer
  ExtractFrame(unsigned int frame, const typename InputImageType::RegionType & region) const;
  MaskType::Pointer
  InsideBox(const FrameImageType * frame) const;
  Levels
  TwoMeansLevels(const FrameImageType * frame, const MaskType * inBox, unsigned int frameNumber) const;
  /** Each box slice's blood level against the frame's levels, of its voxels in the box (or in `near` too). */
  std::vector<SliceBloodLevel>
  MeasureSliceBloodLevels(const FrameImageType * frame,
                          const MaskType *       inBox,
                          const Levels &         box,
                          const MaskType *       near = nullptr) const;
  /** The slices' blood levels again, of their voxels near the first pass's pool (SliceLevelNeighbourhood). */
  void
  MeasureSliceBloodLevelsNearThePool(const typename InputImageType::RegionType & region);
  /** Steps 1-6 over every frame, each slice at its frame's split times its factor (1 where none is given). The
   * first pass (no factors) measures the levels and adds to the shading planes; the second takes the levels from
   * it and scales them by the planes' gains. */
  void
  SegmentFrames(const typename InputImageType::RegionType & region,
                const std::map<IndexValueType, double> &    splitFactors,
                bool                                        firstPass,
                double                                      progressStart,
                double                                      progressShare);
  /** Step 7's judgements, on the slice levels and the pool's voxels; the brightened after the darkened (a slice is
   * one or the other). */
  void
  FindDarkenedSlices();
  /** Whether the pool fills at least MinimumJudgedPoolShare of the slice's judged voxels: its blood can be judged. */
  bool
  IsJudged(const SliceBloodLevel & level) const;
  void
  FindBrightenedSlices();
  void
  AddToInPlaneShading(const MaskType * pool, const FrameImageType * frame, const std::vector<double> & splits);
  void
  FindInPlaneShading();
  double
  ShadingGain(const MaskType::IndexType & index) const;
  /** splits: one per slice of the frame's region; shadedBelow: the split times the shading's gain below 1 too. */
  MaskType::Pointer
  BrightVoxels(const FrameImageType *      frame,
               const MaskType *            inBox,
               const std::vector<double> & splits,
               bool                        shadedBelow = false) const;
  MaskType::Pointer
  OpenedInPlane(const MaskType * mask) const;
  MaskType::Pointer
  GrowIntoShadedBlood(const MaskType * component, const MaskType * shadedBright, SizeValueType seedSlice);
  MaskType::Pointer
  ComponentOfInterest(const MaskType * opened, const MaskType * previous, unsigned int frame) const;
  MaskType::Pointer
  OnePiecePerSlice(const MaskType * component, const MaskType * previous, SizeValueType & seedSlice) const;
  MaskType::Pointer
  CavityEdgeVoxels(const FrameImageType * frame, const MaskType * pool, const MaskType * inBox) const;
  MaskType::Pointer
  TakeInWallStructures(const MaskType *       component,
                       const MaskType *       bright,
                       const FrameImageType * frame,
                       const MaskType *       inBox) const;
  void
  DropSlicesBeyondTheVentricle(MaskType *                  pool,
                               const FrameImageType *      frame,
                               const std::vector<double> & splits,
                               SizeValueType               seedSlice) const;
  /** Step 5's last rule, on one frame's pool: each slice within MaximumSliceWidening of its inner neighbour's. */
  void
  KeepSlicesNearTheirInnerNeighbour(MaskType * pool, SizeValueType seedSlice);
  void
  StoreFrame(const MaskType * pool, unsigned int frame);
  /** Step 6, on the output; the slices split lower than their frame (lowered) over one frame more each side. */
  void
  TakeTemporalMajority(const std::set<IndexValueType> & lowered);
  /** The first voxel of slice z (counted from the output's buffered region) in frame t of the output: step 6's
   * passes over the frames read and write a slice of the 4-D output at a time. */
  typename OutputImageType::PixelType *
  OutputSlice(SizeValueType t, SizeValueType z);
  /** Step 6's second part, on the output: a slice's pool that grows for a few frames and falls back. */
  void
  CutTransientGrowth();
  /** Step 6's third part, on the output: an end slice lost for a few frames and come back; seedSlice along the
   * image's third axis. */
  void
  FillTransientLoss(IndexValueType seedSlice);
  /** Step 9, on the output. */
  void
  DropEndSlicesGrowingInSystole();
  /** Each frame's voxel count and centroid, and each slice's pool voxels (counted afresh), from the output. */
  void
  MeasureFrames();

  PhysicalBox                                 m_BoundingBox;
  SpatialPointType                            m_SeedPoint{};
  bool                                        m_HasSeedPoint{ false };
  unsigned int                                m_ReferenceFrame{ 0 };
  double                                      m_BridgeRadius{ 2.0 };
  double                                      m_ClosingRadius{ 6.0 };
  double                                      m_RingWidth{ 4.0 };
  double                                      m_SliceLevelNeighbourhood{ 10.0 };
  double                                      m_MaximumSliceGrowth{ 1.5 };
  double                                      m_TrabecularDepth{ 4.0 };
  double                                      m_WallFraction{ 0.2 };
  bool                                        m_LocalEdgeLevels{ true };
  unsigned int                                m_EdgeLevelSectors{ 12 };
  bool                                        m_ConvexSlices{ true };
  bool                                        m_EllipticSlices{ true };
  double                                      m_FlattenedShare{ 0.85 };
  double                                      m_MinimumRingShare{ 0.5 };
  double                                      m_MinimumSliceOverlap{ 0.5 };
  double                                      m_MaximumSeedDistance{ 15.0 };
  unsigned int                                m_TemporalMedianRadius{ 1 };
  unsigned int                                m_MaximumTransientFrames{ 3 };
  double                                      m_TransientGrowthCycleShare{ 0.25 };
  double                                      m_MinimumTransientGrowth{ 1.2 };
  double                                      m_TransientMargin{ 2.0 };
  std::vector<BloodPoolTransientGrowth>       m_TransientGrowth;
  bool                                        m_FillTransientLoss{ true };
  std::vector<BloodPoolTransientLoss>         m_TransientLoss;
  bool                                        m_DropEndSlicesGrowingInSystole{ true };
  IndexValueType                              m_SeedSlice{ 0 }; // the slice step 3 started from, last pass
  std::vector<BloodPoolEndSliceGrowth>        m_EndSlicesGrownInSystole;
  double                                      m_MinimumJudgedPoolShare{ 0.15 };
  double                                      m_SplitAloneBloodShare{ 0.2 };
  bool                                        m_SplitDarkenedSlicesAlone{ true };
  std::vector<DarkenedSlice>                  m_DarkenedSlices;
  bool                                        m_DarkenedSlicesSplitAlone{ false };
  bool                                        m_SplitBrightenedSlicesHigher{ true };
  std::vector<BrightenedSlice>                m_BrightenedSlices;
  bool                                        m_FollowInPlaneShading{ true };
  bool                                        m_ExtendIntoShadedBlood{ true };
  double                                      m_MaximumSliceWidening{ 10.0 };
  bool                                        m_BoundSliceWidening{ true };
  std::vector<BloodPoolWideningCut>           m_WideningCut;
  std::vector<BloodPoolShadedExtension>       m_ShadedExtension;
  std::map<IndexValueType, SliceShadingPlane> m_SliceShading;
  std::vector<BloodPoolSliceShading>          m_InPlaneShading;
  std::set<IndexValueType>                    m_LoweredSlices;
  std::set<IndexValueType>                    m_RaisedSlices;
  bool                                        m_BrightenedSlicesSplitHigher{ false };
  std::vector<Levels>                         m_Levels;
  std::vector<SizeValueType>                  m_PoolVoxels;
  std::vector<SpatialPointType>               m_PoolCentroids;
  std::vector<std::vector<SliceBloodLevel>>   m_SliceBloodLevels;
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkSeededBloodPoolImageFilter.hxx"
#endif

#endif
