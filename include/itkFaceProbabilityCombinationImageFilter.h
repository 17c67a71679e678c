/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkFaceProbabilityCombinationImageFilter_h
#define itkFaceProbabilityCombinationImageFilter_h

#include "itkUnaryFunctorImageFilter.h"

#include <cmath>

namespace itk {
namespace Functor {
/** Sum of the square roots of a voxel's face probabilities on its first NumberOfAxes axes. */
template <typename TInput, typename TOutput>
class FaceProbabilityCombination
{
public:
  bool
  operator==(const FaceProbabilityCombination & other) const
  {
    return m_NumberOfAxes == other.m_NumberOfAxes;
  }
  bool
  operator!=(const FaceProbabilityCombination & other) const
  {
    return !(*this == other);
  }
  TOutput
  operator()(const TInput & faces) const
  {
    double sum = 0.0;
    for (unsigned int d = 0; d < m_NumberOfAxes; ++d)
    {
      sum += std::sqrt(static_cast<double>(faces[d]));
    }
    return static_cast<TOutput>(sum);
  }
  unsigned int m_NumberOfAxes{ TInput::Dimension };
};
} // namespace Functor

/** \class FaceProbabilityCombinationImageFilter
 * \brief A scalar boundary-strength image for people from ClusterBoundaryImageFilter's face probabilities.
 *
 * The paper (2.1) merges the staggered grid for display by adding, per pixel, the square roots of the
 * weights of its faces towards +x and +y: the square root keeps diagonal boundaries, which rasterise
 * into more faces, from looking stronger than straight ones. The same sum over the first
 * NumberOfCombinedAxes axes in N-D (default: all; 3 for the spatial view of a 4-D image). The result is
 * shifted by half a voxel towards +x, +y, as the paper notes.
 * \ingroup DynamicSurface
 */
template <typename TInputImage, typename TOutputImage = Image<float, TInputImage::ImageDimension>>
class FaceProbabilityCombinationImageFilter
    : public UnaryFunctorImageFilter<
        TInputImage,
        TOutputImage,
        Functor::FaceProbabilityCombination<typename TInputImage::PixelType, typename TOutputImage::PixelType>>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(FaceProbabilityCombinationImageFilter);

  using Self = FaceProbabilityCombinationImageFilter;
  using FunctorType =
    Functor::FaceProbabilityCombination<typename TInputImage::PixelType, typename TOutputImage::PixelType>;
  using Superclass = UnaryFunctorImageFilter<TInputImage, TOutputImage, FunctorType>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(FaceProbabilityCombinationImageFilter, UnaryFunctorImageFilter);

  /** How many leading axes to combine. Default all; in [1, ImageDimension]. */
  void
  SetNumberOfCombinedAxes(unsigned int n)
  {
    if (n < 1 || n > TInputImage::ImageDimension)
    {
      itkExceptionMacro("NumberOfCombinedAxes must lie in [1, " << TInputImage::ImageDimension << "]; got " << n);
    }
    if (this->GetFunctor().m_NumberOfAxes != n)
    {
      this->GetFunctor().m_NumberOfAxes = n;
      this->Modified();
    }
  }
  unsigned int
  GetNumberOfCombinedAxes() const
  {
    return this->GetFunctor().m_NumberOfAxes;
  }

protected:
  FaceProbabilityCombinationImageFilter() = default;
  ~FaceProbabilityCombinationImageFilter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override
  {
    Superclass::PrintSelf(os, indent);
    os << indent << "NumberOfCombinedAxes: " << this->GetNumberOfCombinedAxes() << std::endl;
  }
};
} // end namespace itk

#endif
