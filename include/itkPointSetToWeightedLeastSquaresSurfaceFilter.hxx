/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkPointSetToWeightedLeastSquaresSurfaceFilter_hxx
#define itkPointSetToWeightedLeastSquaresSurfaceFilter_hxx

#include "itkPointSetToWeightedLeastSquaresSurfaceFilter.h"

namespace itk {
template <typename TInputPointSet, typename TOutputSurface>
PointSetToWeightedLeastSquaresSurfaceFilter<TInputPointSet,
                                            TOutputSurface>::PointSetToWeightedLeastSquaresSurfaceFilter()
    : m_Settings(SurfaceType::New())
{
  this->SetNumberOfRequiredInputs(1);
  this->AddOptionalInputName("Image");
  this->SetNumberOfRequiredOutputs(1);
  this->SetNthOutput(0, this->MakeOutput(0));
}

template <typename TInputPointSet, typename TOutputSurface>
void
PointSetToWeightedLeastSquaresSurfaceFilter<TInputPointSet, TOutputSurface>::SetInput(const InputPointSetType * points)
{
  this->ProcessObject::SetNthInput(0, const_cast<InputPointSetType *>(points));
}

template <typename TInputPointSet, typename TOutputSurface>
auto
PointSetToWeightedLeastSquaresSurfaceFilter<TInputPointSet, TOutputSurface>::GetInput() const
  -> const InputPointSetType *
{
  return itkDynamicCastInDebugMode<const InputPointSetType *>(this->ProcessObject::GetInput(0));
}

template <typename TInputPointSet, typename TOutputSurface>
auto
PointSetToWeightedLeastSquaresSurfaceFilter<TInputPointSet, TOutputSurface>::GetOutput() -> SurfaceType *
{
  return itkDynamicCastInDebugMode<SurfaceType *>(this->ProcessObject::GetOutput(0));
}

template <typename TInputPointSet, typename TOutputSurface>
DataObject::Pointer
PointSetToWeightedLeastSquaresSurfaceFilter<TInputPointSet, TOutputSurface>::MakeOutput(DataObjectPointerArraySizeType)
{
  return SurfaceType::New().GetPointer();
}

template <typename TInputPointSet, typename TOutputSurface>
void
PointSetToWeightedLeastSquaresSurfaceFilter<TInputPointSet, TOutputSurface>::GenerateOutputInformation()
{
  Superclass::GenerateOutputInformation();
  SurfaceType * output = this->GetOutput();
  output->CopySettings(*m_Settings);
  output->SetImage(this->GetImage());
}

template <typename TInputPointSet, typename TOutputSurface>
void
PointSetToWeightedLeastSquaresSurfaceFilter<TInputPointSet, TOutputSurface>::GenerateData()
{
  // The image and the settings are on the output already (GenerateOutputInformation; Initialize() keeps them).
  SurfaceType * output = this->GetOutput();
  output->SetPointSet(this->GetInput());
  output->Build();
}

template <typename TInputPointSet, typename TOutputSurface>
void
PointSetToWeightedLeastSquaresSurfaceFilter<TInputPointSet, TOutputSurface>::PrintSelf(std::ostream & os,
                                                                                       Indent         indent) const
{
  Superclass::PrintSelf(os, indent);
  itkPrintSelfObjectMacro(Settings);
}
} // end namespace itk

#endif
