/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkLeftVentricleFinder_h
#define itkLeftVentricleFinder_h

#include "itkImage.h"
#include "itkPhysicalBox.h"
#include "itkProcessObject.h"
#include "itkSimpleDataObjectDecorator.h"

#include <string>
#include <vector>

namespace itk {
/** \class LeftVentricleFinder
 * \brief Finds the left ventricle in a 4-D cine short-axis stack: a box around it and a seed in its cavity,
 * so that no one has to draw them.
 *
 * A cine short-axis stack shows the left ventricle (LV) without training: its cavity is the bright blood that
 * moves most over the cycle, round in every slice, ringed by the thick dark myocardium, and it lies to the
 * patient's left of the right ventricle (RV). The finder (x, y the slice plane, z the slice axis, t the frames):
 * 1. Motion: the temporal standard deviation of every voxel over the frames; the heart is where it is large
 *    (its in-plane sum over the slices, smoothed by a Gaussian of HeartScale mm, against its maximum). A stack
 *    whose frames do not change is refused.
 * 2. Levels per slice: the 2-means levels (BloodPoolLevels) of the heart's voxels over all frames; the
 *    working frame is first the one with most bright voxels in the heart.
 * 3. Candidates: in each slice of that frame, the bright pixels opened by a disc of BridgeRadius and split into
 *    2-D components. A component whose area-equivalent diameter lies in [MinimumDiameter, MaximumDiameter] and
 *    whose ring (RingWidth wide around it) is at least MinimumRingShare below the split (the LV's myocardium is
 *    thick and dark) is a candidate; its score is the product of
 *    - the ring's dark share,
 *    - its motion: the mean temporal deviation on its edge against the heart's 99th percentile,
 *    - its emptying, as a gate: the share of its pixels that wall displaces at some time of the cycle, against
 *      MinimumEmptying (at most 1: a dilated LV barely empties, still structures such as the stomach never do),
 *    - the heart's weight at its centroid,
 *    - 1 / elongation^2 of its equivalent ellipse (ITK's shape label map; the RV is a crescent),
 *    - 1 + LeftwardBonus times the share of the other candidates' score within two diameters that lies to its
 *      right (the patient's left is +x in LPS; the LV lies left of the RV).
 * 4. The ventricle: the chain of candidates in neighbouring slices, each within ChainDistance (mm, in-plane) of
 *    the next, with the largest sum of scores; then extended towards the apex and the base through components
 *    whose centroid lies within the neighbour's radius and that are at most 1.25 times its diameter. The
 *    confidence is the chain's sum against the sum of the best rival chain (one of candidates not beside the
 *    chain's) plus the chain's. The reference frame is then the one in which the chain's discs hold most bright
 *    voxels (end-diastole, give or take the flat end of diastole).
 * 5. The cavity at the reference frame: a component is the blood of the working frame above the slice's split,
 *    and a receive coil's shading can leave the far side of the cavity below it (SC-HF-I-2: 15 mm of its lateral
 *    blood). In each of the chain's slices, the blood at the reference frame connected to the component's deepest
 *    pixel, above the split times the shading's gain (SliceShadingPlane, fitted to that blood above the split),
 *    opened by BridgeRadius and within Margin of the component's box; its box and the component's together.
 *    A cavity that reaches that window's edge (or the image's, where the window is cropped) is ignored: blood that
 *    spreads a whole Margin beyond the component is not bounded by this ventricle's wall.
 * 6. The seed: the deepest point (farthest from the edge) of the chain's middle candidate. The box: along the
 *    image's axes, the chain's cavities (not the extension's) grown by Margin in-plane, and the chain's slices
 *    (the extension's too) and one more at each end, two at the apex (the end of the chain, not its
 *    extension, whose candidate has the smaller diameter in the working frame; below on a tie: the ventricle's apical
 *    cap is often too small to be a candidate, and the pool's levels need it); half a voxel beyond the outermost
 *    voxel centres.
 *
 * Update() throws, with a message that asks for a box, when the frames do not change, when no candidate is
 * found, or when the confidence is below MinimumConfidence: never a silent guess.
 *
 * Outputs: 0 the box (SimpleDataObjectDecorator<PhysicalBox>), 1 the seed (mm, the image's physical space);
 * GetReferenceFrame(), GetConfidence() and GetCandidates() after Update().
 *
 * \par Parameters
 * HeartScale, BridgeRadius, RingWidth, MinimumRingShare, MinimumDiameter, MaximumDiameter, ChainDistance,
 * MinimumEmptying, LeftwardBonus, Margin, MinimumConfidence.
 * \sa SeededBloodPoolImageFilter, DynamicSurfaceReconstructionFilter
 * \ingroup DynamicSurface
 */
template <typename TInputImage>
class LeftVentricleFinder : public ProcessObject
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(LeftVentricleFinder);

  using Self = LeftVentricleFinder;
  using Superclass = ProcessObject;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(LeftVentricleFinder, ProcessObject);

  static_assert(TInputImage::ImageDimension == 4, "LeftVentricleFinder takes x, y, z, t images");

  using InputImageType = TInputImage;
  using PointType = PhysicalBox::PointType;
  using BoxObjectType = SimpleDataObjectDecorator<PhysicalBox>;
  using PointObjectType = SimpleDataObjectDecorator<PointType>;

  /** One bright round component of one slice at the reference frame, and why it scored what it scored. */
  struct Candidate
  {
    unsigned int   slice{ 0 };
    PointType      centroid;     // mm
    double         inPlane[2]{}; // the centroid along the slice's axes (mm from the slice's first pixel)
    IndexValueType lowerIndex[2]{}, upperIndex[2]{}; // the component's in-plane bounding box (pixels)
    PointType      deepestPoint;                     // mm: the pixel farthest from the component's edge
    IndexValueType deepestIndex[2]{};                // that pixel
    // The chain's components only: the in-plane bounding box (pixels) of its cavity at the reference frame, which
    // holds the component's own (CavityAtReferenceFrame).
    IndexValueType cavityLowerIndex[2]{}, cavityUpperIndex[2]{};
    double         diameter{ 0.0 };
    double         elongation{ 1.0 };
    double         ringDarkShare{ 0.0 };
    double         motion{ 0.0 };
    double         emptied{ 0.0 };
    double         heartWeight{ 0.0 };
    double         leftward{ 0.0 };
    double         score{ 0.0 };
    bool           inVentricle{ false };     // in the chosen chain
    bool           extendsTheChain{ false }; // added beyond the chain's ends towards the apex or the base
  };

  void
  SetInput(const InputImageType * image)
  {
    this->SetNthInput(0, const_cast<InputImageType *>(image));
  }
  const InputImageType *
  GetInput() const
  {
    return itkDynamicCastInDebugMode<const InputImageType *>(this->GetPrimaryInput());
  }

  /** Smoothing of the motion map that says where the heart is (mm). Default 15, in [1, 200]. */
  itkSetClampMacro(HeartScale, double, 1.0, 200.0);
  itkGetConstMacro(HeartScale, double);

  /** Radius of the in-plane opening that cuts thin bridges between pools (mm). Default 2, in [0, 20]. */
  itkSetClampMacro(BridgeRadius, double, 0.0, 20.0);
  itkGetConstMacro(BridgeRadius, double);

  /** Width of the ring around a candidate that should be dark wall (mm). Default 6, in [1, 50]. */
  itkSetClampMacro(RingWidth, double, 1.0, 50.0);
  itkGetConstMacro(RingWidth, double);

  /** The share of the ring that must be below the split for a component to be a candidate at all. Default 0.6,
   * in [0, 1]. */
  itkSetClampMacro(MinimumRingShare, double, 0.0, 1.0);
  itkGetConstMacro(MinimumRingShare, double);

  /** Area-equivalent diameters a left-ventricular cavity slice may have at end-diastole (mm). Defaults 18 and
   * 110. */
  itkSetClampMacro(MinimumDiameter, double, 1.0, 500.0);
  itkGetConstMacro(MinimumDiameter, double);
  itkSetClampMacro(MaximumDiameter, double, 1.0, 500.0);
  itkGetConstMacro(MaximumDiameter, double);

  /** How far apart in-plane two candidates in neighbouring slices may be and still be one ventricle (mm).
   * Default 15, in [0, 200]. */
  itkSetClampMacro(ChainDistance, double, 0.0, 200.0);
  itkGetConstMacro(ChainDistance, double);

  /** The share of a candidate's blood that must be displaced by wall at some time of the cycle for it to count
   * fully as moving (less counts in proportion). Default 0.15, in [0.01, 1]. */
  itkSetClampMacro(MinimumEmptying, double, 0.01, 1.0);
  itkGetConstMacro(MinimumEmptying, double);

  /** The weight of the left-right order (the LV lies to the patient's left of the RV). Default 0.5, in
   * [0, 1]. */
  itkSetClampMacro(LeftwardBonus, double, 0.0, 1.0);
  itkGetConstMacro(LeftwardBonus, double);

  /** The room around the ventricle's components in-plane in the box returned (mm), as a user draws it. Default 10,
   * in [0, 100]. */
  itkSetClampMacro(Margin, double, 0.0, 100.0);
  itkGetConstMacro(Margin, double);

  /** Below this confidence Update() refuses. Default 0.55, in [0, 1]. */
  itkSetClampMacro(MinimumConfidence, double, 0.0, 1.0);
  itkGetConstMacro(MinimumConfidence, double);

  /** The results, after Update(). */
  const PhysicalBox &
  GetBox() const
  {
    return this->GetBoxOutput()->Get();
  }
  const PointType &
  GetSeedPoint() const
  {
    return this->GetSeedPointOutput()->Get();
  }
  const BoxObjectType *
  GetBoxOutput() const
  {
    return static_cast<const BoxObjectType *>(this->ProcessObject::GetOutput(0));
  }
  const PointObjectType *
  GetSeedPointOutput() const
  {
    return static_cast<const PointObjectType *>(this->ProcessObject::GetOutput(1));
  }
  itkGetConstMacro(ReferenceFrame, unsigned int);
  itkGetConstMacro(Confidence, double);
  const std::vector<Candidate> &
  GetCandidates() const
  {
    return m_Candidates;
  }

  using DataObjectPointerArraySizeType = ProcessObject::DataObjectPointerArraySizeType;
  using Superclass::MakeOutput;
  DataObject::Pointer
  MakeOutput(DataObjectPointerArraySizeType index) override;

protected:
  LeftVentricleFinder();
  ~LeftVentricleFinder() override = default;

  void
  VerifyPreconditions() ITKv5_CONST override;
  void
  GenerateInputRequestedRegion() override;
  void
  GenerateData() override;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

private:
  using SliceImageType = Image<float, 2>;
  using SliceMaskType = Image<unsigned char, 2>;
  using SliceLabelImageType = Image<unsigned int, 2>;
  using VolumeType = Image<float, 3>;

  /** Where the heart is: the in-plane weight (HeartWeight) from which a pixel counts as heart. */
  static constexpr float HeartRegionWeight = 0.5f;

  struct SliceLevels
  {
    bool   valid{ false };
    double split{ 0.0 };
  };

  /** The temporal standard deviation of every voxel (x, y, z). */
  typename VolumeType::Pointer
  TemporalDeviation() const;
  /** The heart's weight in-plane, in [0, 1]: the smoothed sum over slices of the deviation, against its maximum. */
  SliceImageType::Pointer
  HeartWeight(const VolumeType * deviation) const;
  std::vector<SliceLevels>
  LevelsPerSlice(const SliceImageType * heart) const;
  /** Voxels of one frame (buffer offsets within a frame) with the split of their slice. */
  using SplitVoxels = std::vector<std::pair<SizeValueType, double>>;
  /** The heart's voxels (weight at least HeartRegionWeight) in the slices that have levels. */
  SplitVoxels
  HeartVoxels(const SliceImageType * heart, const std::vector<SliceLevels> & levels) const;
  /** The discs of the chain's candidates, 5 mm wider than each. */
  SplitVoxels
  ChainDiscVoxels(const std::vector<SliceLevels> & levels) const;
  /** The frame in which the most of `voxels` lie above their split (`fallback` when none does). */
  unsigned int
  FrameWithMostBrightVoxels(const SplitVoxels & voxels, unsigned int fallback) const;
  SliceImageType::Pointer
  SliceOf(unsigned int frame, unsigned int slice) const;
  std::vector<Candidate>
  CandidatesInSlice(unsigned int           slice,
                    double                 split,
                    const VolumeType *     deviation,
                    const SliceImageType * heart,
                    double                 motionScale) const;
  /** The bright pixels opened by a disc of BridgeRadius (bridges cut), labelled as 2-D components. */
  typename SliceLabelImageType::Pointer
  OpenedComponents(const SliceMaskType * bright) const;
  /** Sets c's cavity indices: its cavity at the reference frame (step 5 above) and its own box together. */
  void
  CavityAtReferenceFrame(Candidate & c, double split) const;
  /** Marks the best chain in m_Candidates and returns its confidence. */
  double
  ChooseChain();

  double m_HeartScale{ 15.0 };
  double m_BridgeRadius{ 2.0 };
  double m_RingWidth{ 6.0 };
  double m_MinimumRingShare{ 0.6 };
  double m_MinimumDiameter{ 18.0 };
  double m_MaximumDiameter{ 110.0 };
  double m_ChainDistance{ 15.0 };
  double m_LeftwardBonus{ 0.5 };
  double m_MinimumEmptying{ 0.15 };
  double m_Margin{ 10.0 };
  double m_MinimumConfidence{ 0.55 };

  unsigned int           m_ReferenceFrame{ 0 };
  double                 m_Confidence{ 0.0 };
  std::vector<Candidate> m_Candidates;
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkLeftVentricleFinder.hxx"
#endif

#endif
