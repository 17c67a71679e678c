/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkPointSetToWeightedLeastSquaresSurfaceFilter_h
#define itkPointSetToWeightedLeastSquaresSurfaceFilter_h

#include "itkProcessObject.h"
#include "itkWeightedLeastSquaresSurface.h"

namespace itk {
/** \class PointSetToWeightedLeastSquaresSurfaceFilter
 * \brief Weighted points (BoundaryVotesToPointSetFilter's output) to the WLS surface they define: the
 * paper's sections 3.1 to 3.3, as a pipeline stage.
 *
 * The output is a WeightedLeastSquaresSurface with the input's points and point data (the weights), the
 * optional image that orients its normals (inside bright), and this filter's settings; GenerateData builds its
 * k-d tree, automatic kernel radius and periodic ghosts (WeightedLeastSquaresSurface::Build). So a pipeline
 * of votes, points, surface and WLSSurfaceMeshSource or DynamicSurfaceTrackingFilter is brought up to date by
 * Update() on its last object, and a changed threshold or kernel radius reruns only what depends on it.
 *
 * Inputs: 0 the point set (required); "Image" the image (optional; without it the normals are not oriented
 * and the automatic kernel radius comes from the points' spacing). The output's image and settings are its
 * information: they are known after UpdateOutputInformation(), before the points are fitted.
 *
 * \par Parameters
 * The surface's: KernelRadius (setting it turns AutomaticKernelRadius off), AutomaticKernelRadius,
 * KernelRadiusFactor, SupportFactor, MinimumSupportWeight, TimeScale, TemporalPeriod, Damping, Tolerance,
 * MaximumIterations; their meaning, defaults and ranges are WeightedLeastSquaresSurface's.
 *
 * \par References
 * M. Fenchel, S. Gumhold, H.-P. Seidel, "Dynamic Surface Reconstruction from 4D-MR Images", Vision, Modeling,
 * and Visualization (VMV) 2005, 249-256.
 *
 * \sa WeightedLeastSquaresSurface, BoundaryVotesToPointSetFilter, WLSSurfaceMeshSource,
 * DynamicSurfaceTrackingFilter
 * \ingroup DynamicSurface
 */
template <typename TInputPointSet,
          typename TOutputSurface = WeightedLeastSquaresSurface<double, TInputPointSet::PointDimension>>
class PointSetToWeightedLeastSquaresSurfaceFilter : public ProcessObject
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(PointSetToWeightedLeastSquaresSurfaceFilter);

  using Self = PointSetToWeightedLeastSquaresSurfaceFilter;
  using Superclass = ProcessObject;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(PointSetToWeightedLeastSquaresSurfaceFilter, ProcessObject);

  using InputPointSetType = TInputPointSet;
  using SurfaceType = TOutputSurface;
  using ImageType = typename SurfaceType::ImageType;
  static_assert(InputPointSetType::PointDimension == SurfaceType::Dimension,
                "the point set's dimension must be the surface's");

  void
  SetInput(const InputPointSetType * points);
  const InputPointSetType *
  GetInput() const;

  itkSetInputMacro(Image, ImageType);
  itkGetInputMacro(Image, ImageType);

  SurfaceType *
  GetOutput();

  /** The settings live in a surface without points, so that their defaults and ranges are written once, in
   * WeightedLeastSquaresSurface; each setter below passes one on and marks this filter modified. */
  void
  SetKernelRadius(double h)
  {
    m_Settings->SetKernelRadius(h);
    this->Modified();
  }
#define itkWLSSurfaceSettingMacro(name, type)                                                                          \
  void Set##name(type value)                                                                                           \
  {                                                                                                                    \
    if (m_Settings->Get##name() != value)                                                                              \
    {                                                                                                                  \
      m_Settings->Set##name(value);                                                                                    \
      this->Modified();                                                                                                \
    }                                                                                                                  \
  }                                                                                                                    \
  type Get##name() const { return m_Settings->Get##name(); }
  double
  GetKernelRadius() const
  {
    return m_Settings->GetKernelRadius();
  }
  itkWLSSurfaceSettingMacro(AutomaticKernelRadius, bool);
  itkBooleanMacro(AutomaticKernelRadius);
  itkWLSSurfaceSettingMacro(KernelRadiusFactor, double);
  itkWLSSurfaceSettingMacro(SupportFactor, double);
  itkWLSSurfaceSettingMacro(MinimumSupportWeight, double);
  itkWLSSurfaceSettingMacro(TimeScale, double);
  itkWLSSurfaceSettingMacro(TemporalPeriod, double);
  itkWLSSurfaceSettingMacro(Damping, double);
  itkWLSSurfaceSettingMacro(Tolerance, double);
  itkWLSSurfaceSettingMacro(MaximumIterations, unsigned int);
#undef itkWLSSurfaceSettingMacro

protected:
  PointSetToWeightedLeastSquaresSurfaceFilter();
  ~PointSetToWeightedLeastSquaresSurfaceFilter() override = default;

  using DataObjectPointerArraySizeType = ProcessObject::DataObjectPointerArraySizeType;
  using Superclass::MakeOutput;
  DataObject::Pointer
  MakeOutput(DataObjectPointerArraySizeType index) override;

  /** The output's image and settings, so that a tracker downstream knows its frames before the fit. */
  void
  GenerateOutputInformation() override;
  void
  GenerateData() override;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

private:
  typename SurfaceType::Pointer m_Settings;
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkPointSetToWeightedLeastSquaresSurfaceFilter.hxx"
#endif

#endif
