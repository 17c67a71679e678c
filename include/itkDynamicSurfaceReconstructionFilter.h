/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDynamicSurfaceReconstructionFilter_h
#define itkDynamicSurfaceReconstructionFilter_h

#include "itkClusterBoundaryImageFilter.h"
#include "itkDynamicSurfaceMesh.h"
#include "itkFrameMeshProcessObject.h"
#include "itkDynamicSurfaceTrackingFilter.h"
#include "itkImage.h"
#include "itkPhysicalBox.h"
#include "itkWeightedLeastSquaresSurface.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace itk {
/** \class DynamicSurfaceReconstructionFilter
 * \brief The whole method for the common case: a 4-D image, a step threshold and a bounding box in, one
 * closed triangle mesh per frame out, with the same vertices followed through the cycle.
 *
 * It chains ClusterBoundaryImageFilter (votes within the box and one kernel support around it, with
 * sub-voxel crossings), BoundaryVotesToPointSetFilter, WeightedLeastSquaresSurface (4-D, periodic in
 * time by default: a cine series covers one cycle), WLSSurfaceMeshSource at ReferenceFrame and
 * DynamicSurfaceTrackingFilter. The command-line program and the Python module call this filter.
 *
 * Slice enrichment (the paper's 5.2) is not part of it yet: the image is used at its own spacing.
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

  void
  SetInput(const ImageType * image);
  const ImageType *
  GetInput() const;

  /** The user's grey-value step threshold tau, > 0 and below the image's range. Required. */
  itkSetMacro(StepThreshold, double);
  itkGetConstMacro(StepThreshold, double);

  /** The box around the chamber (mm, the image's physical space). Required. */
  void
  SetBoundingBox(const PhysicalBox & box)
  {
    m_BoundingBox = box;
    this->Modified();
  }
  itkGetConstReferenceMacro(BoundingBox, PhysicalBox);

  /** Kernel radius h (mm); 0 (default): 1.5 times the smallest spatial spacing. */
  itkSetMacro(KernelRadius, double);
  itkGetConstMacro(KernelRadius, double);

  /** Millimetres per frame for time in the 4-D metric; 0 (default): equal to h. */
  itkSetMacro(TimeScale, double);
  itkGetConstMacro(TimeScale, double);

  /** The frame meshed first. Default 0. */
  itkSetMacro(ReferenceFrame, unsigned int);
  itkGetConstMacro(ReferenceFrame, unsigned int);

  /** Edge length of the first mesh (mm); 0 (default): 1.2 times the smallest spatial spacing. */
  itkSetMacro(TargetEdgeLength, double);
  itkGetConstMacro(TargetEdgeLength, double);

  /** The frames cover one whole cycle, so time is periodic. Default true. */
  itkSetMacro(Periodic, bool);
  itkGetConstMacro(Periodic, bool);
  itkBooleanMacro(Periodic);

  /** The boundary detector's 2-means. Default Exact. */
  itkSetEnumMacro(TwoMeansMethod, TwoMeansMethodEnum);
  itkGetEnumMacro(TwoMeansMethod, TwoMeansMethodEnum);

  /** Called at the start of each stage, and per frame while tracking, with a line for a person
   * ("tracking: frame 3 of 25"). */
  void
  SetStageObserver(std::function<void(const std::string &)> observer)
  {
    m_StageObserver = std::move(observer);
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

  /** After Update(): seconds per stage, in order (boundary, points, surface, first mesh, tracking). */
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

private:
  double                                      m_StepThreshold{ 0.0 };
  PhysicalBox                                 m_BoundingBox;
  double                                      m_KernelRadius{ 0.0 };
  double                                      m_TimeScale{ 0.0 };
  unsigned int                                m_ReferenceFrame{ 0 };
  double                                      m_TargetEdgeLength{ 0.0 };
  bool                                        m_Periodic{ true };
  TwoMeansMethodEnum                          m_TwoMeansMethod{ TwoMeansMethodEnum::Exact };
  std::vector<double>                         m_Volumes;
  unsigned int                                m_EndDiastolicFrame{ 0 };
  unsigned int                                m_EndSystolicFrame{ 0 };
  double                                      m_EjectionFraction{ 0.0 };
  std::vector<std::pair<std::string, double>> m_StageTimes;
  SurfaceType::Pointer                        m_Surface;
  DynamicSurfaceTrackingFilter::Pointer       m_Tracker;
  SizeValueType                               m_NumberOfPoints{ 0 };
  std::string                                 m_Simplification;
  std::function<void(const std::string &)>    m_StageObserver;
};
} // end namespace itk

#endif
