/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkBoundaryVotesToPointSetFilter_hxx
#define itkBoundaryVotesToPointSetFilter_hxx

#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkImageRegionConstIteratorWithIndex.h"

#include <cmath>

namespace itk {

template <typename TInputImage, typename TOutputPointSet>
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::BoundaryVotesToPointSetFilter()
{
  this->SetNumberOfRequiredInputs(1);
  this->SetNumberOfRequiredOutputs(1);
  this->SetNthOutput(0, this->MakeOutput(0));
}

template <typename TInputImage, typename TOutputPointSet>
DataObject::Pointer
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::MakeOutput(DataObjectPointerArraySizeType)
{
  return OutputPointSetType::New().GetPointer();
}

template <typename TInputImage, typename TOutputPointSet>
void
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::SetInput(const InputImageType * image)
{
  this->ProcessObject::SetNthInput(0, const_cast<InputImageType *>(image));
}

template <typename TInputImage, typename TOutputPointSet>
auto
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::GetInput() const -> const InputImageType *
{
  return itkDynamicCastInDebugMode<const InputImageType *>(this->ProcessObject::GetInput(0));
}

template <typename TInputImage, typename TOutputPointSet>
void
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::SetFaceCrossing(const InputImageType * crossing)
{
  this->ProcessObject::SetNthInput(1, const_cast<InputImageType *>(crossing));
}

template <typename TInputImage, typename TOutputPointSet>
auto
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::GetFaceCrossing() const -> const InputImageType *
{
  return itkDynamicCastInDebugMode<const InputImageType *>(this->ProcessObject::GetInput(1));
}

template <typename TInputImage, typename TOutputPointSet>
auto
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::GetOutput() -> OutputPointSetType *
{
  return itkDynamicCastInDebugMode<OutputPointSetType *>(this->ProcessObject::GetOutput(0));
}

template <typename TInputImage, typename TOutputPointSet>
void
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::SetBoundingBox(const PhysicalBox & box)
{
  m_BoundingBox = box;
  m_UseBoundingBox = true;
  this->Modified();
}

template <typename TInputImage, typename TOutputPointSet>
void
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::VerifyPreconditions() ITKv5_CONST
{
  Superclass::VerifyPreconditions();
  if (ImageDimension == 4 && !(m_TimeScale > 0.0))
  {
    itkExceptionMacro("TimeScale must be > 0 mm per frame; got " << m_TimeScale);
  }
  if (!(m_MinimumWeight >= 0.0 && m_MinimumWeight < 1.0))
  {
    itkExceptionMacro("MinimumWeight must lie in [0, 1); got " << m_MinimumWeight);
  }
  if (m_UseBoundingBox && m_BoundingBox.IsEmpty())
  {
    itkExceptionMacro("the bounding box " << m_BoundingBox << " is empty: each upper corner must exceed the lower");
  }
  const auto & direction = this->GetInput()->GetDirection();
  for (unsigned int i = SpatialDimension; i < ImageDimension; ++i)
  {
    for (unsigned int j = 0; j < SpatialDimension; ++j)
    {
      if (direction[i][j] != 0.0 || direction[j][i] != 0.0)
      {
        itkExceptionMacro("the image's direction mixes time with space (row/column "
                          << i << "); the time axis must be separate from the spatial axes");
      }
    }
  }
}

template <typename TInputImage, typename TOutputPointSet>
auto
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::ComputeInputRegion() const -> RegionType
{
  const InputImageType * input = this->GetInput();
  RegionType             largest = input->GetLargestPossibleRegion();
  if (!m_UseBoundingBox)
  {
    return largest;
  }
  return m_BoundingBox.ToImageRegion(input, 1);
}

template <typename TInputImage, typename TOutputPointSet>
void
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::GenerateInputRequestedRegion()
{
  Superclass::GenerateInputRequestedRegion();
  auto * input = const_cast<InputImageType *>(this->GetInput());
  if (input != nullptr)
  {
    input->SetRequestedRegion(this->ComputeInputRegion());
  }
  auto * crossing = const_cast<InputImageType *>(this->GetFaceCrossing());
  if (crossing != nullptr && input != nullptr)
  {
    crossing->SetRequestedRegion(input->GetRequestedRegion());
  }
}

template <typename TInputImage, typename TOutputPointSet>
void
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::GenerateData()
{
  const InputImageType * input = this->GetInput();
  const InputImageType * crossing = this->GetFaceCrossing();
  OutputPointSetType *   output = this->GetOutput();
  const RegionType       region = this->ComputeInputRegion();

  auto         points = OutputPointSetType::PointsContainer::New();
  auto         weights = OutputPointSetType::PointDataContainer::New();
  const double threshold = m_MinimumWeight;
  const auto   upper = input->GetLargestPossibleRegion().GetUpperIndex();

  ImageRegionConstIteratorWithIndex<InputImageType> it(input, region);
  for (; !it.IsAtEnd(); ++it)
  {
    const auto & faces = it.Get();
    const auto   index = it.GetIndex();
    for (unsigned int d = 0; d < ImageDimension; ++d)
    {
      const double w = static_cast<double>(faces[d]);
      if (!(w > threshold) || index[d] >= upper[d])
      {
        continue;
      }
      ContinuousIndex<double, ImageDimension> centre;
      for (unsigned int j = 0; j < ImageDimension; ++j)
      {
        centre[j] = static_cast<double>(index[j]);
      }
      centre[d] += crossing != nullptr ? static_cast<double>(crossing->GetPixel(index)[d]) : 0.5;
      typename InputImageType::PointType physical;
      input->TransformContinuousIndexToPhysicalPoint(centre, physical);
      PointType p;
      for (unsigned int j = 0; j < SpatialDimension; ++j)
      {
        p[j] = physical[j];
      }
      for (unsigned int j = SpatialDimension; j < ImageDimension; ++j)
      {
        p[j] = centre[j] * m_TimeScale;
      }
      if (m_UseBoundingBox)
      {
        PhysicalBox::PointType spatial;
        spatial.Fill(0.0);
        for (unsigned int j = 0; j < SpatialDimension; ++j)
        {
          spatial[j] = p[j];
        }
        if (!m_BoundingBox.Contains(spatial))
        {
          continue;
        }
      }
      const auto id = points->Size();
      points->InsertElement(id, p);
      weights->InsertElement(id, static_cast<typename OutputPointSetType::PixelType>(w));
    }
  }
  output->SetPoints(points);
  output->SetPointData(weights);
}

template <typename TInputImage, typename TOutputPointSet>
void
BoundaryVotesToPointSetFilter<TInputImage, TOutputPointSet>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "TimeScale: " << m_TimeScale << std::endl;
  os << indent << "MinimumWeight: " << m_MinimumWeight << std::endl;
  os << indent << "UseBoundingBox: " << m_UseBoundingBox << std::endl;
  os << indent << "BoundingBox: " << m_BoundingBox << std::endl;
}

} // end namespace itk
#endif
