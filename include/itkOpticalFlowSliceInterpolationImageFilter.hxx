/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkOpticalFlowSliceInterpolationImageFilter_hxx
#define itkOpticalFlowSliceInterpolationImageFilter_hxx

#include "itkOpticalFlowSliceInterpolationImageFilter.h"
#include "itkMultiThreaderBase.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace itk {
template <typename TImage>
OpticalFlowSliceInterpolationImageFilter<TImage>::OpticalFlowSliceInterpolationImageFilter()
    : m_FlowEstimator(FlowEstimatorType::New())
{
}

template <typename TImage>
void
OpticalFlowSliceInterpolationImageFilter<TImage>::SetSliceAxis(unsigned int axis)
{
  if (axis > 2)
  {
    itkExceptionMacro("SliceAxis must be a spatial axis, 0, 1 or 2; got " << axis);
  }
  m_SliceAxis = axis;
  m_AutomaticSliceAxis = false;
  this->Modified();
}

template <typename TImage>
void
OpticalFlowSliceInterpolationImageFilter<TImage>::SetNumberOfInsertedSlices(int count)
{
  if (count < 0)
  {
    itkExceptionMacro("NumberOfInsertedSlices must be 0 or more (0 copies the image); got " << count);
  }
  m_NumberOfInsertedSlices = static_cast<unsigned int>(count);
  m_AutomaticNumberOfInsertedSlices = false;
  this->Modified();
}

template <typename TImage>
unsigned int
OpticalFlowSliceInterpolationImageFilter<TImage>::AutomaticInsertedSlicesFor(double sliceSpacing, double inPlaneSpacing)
{
  const double ratio = sliceSpacing / inPlaneSpacing;
  return ratio < 1.5 ? 0u : static_cast<unsigned int>(std::lround(ratio)) - 1u;
}

template <typename TImage>
unsigned int
OpticalFlowSliceInterpolationImageFilter<TImage>::LargestSpacingAxis(const typename ImageType::SpacingType & spacing)
{
  unsigned int axis = 0;
  for (unsigned int d = 1; d < 3; ++d)
  {
    if (spacing[d] >= spacing[axis])
    {
      axis = d;
    }
  }
  return axis;
}

template <typename TImage>
double
OpticalFlowSliceInterpolationImageFilter<TImage>::InPlaneSpacing(const typename ImageType::SpacingType & spacing,
                                                                 unsigned int                            sliceAxis)
{
  double inPlane = 0.0;
  for (unsigned int d = 0; d < 3; ++d)
  {
    inPlane += d == sliceAxis ? 0.0 : 0.5 * spacing[d];
  }
  return inPlane;
}

template <typename TImage>
void
OpticalFlowSliceInterpolationImageFilter<TImage>::GenerateOutputInformation()
{
  Superclass::GenerateOutputInformation();
  const ImageType * input = this->GetInput();
  ImageType *       output = this->GetOutput();
  const auto        inputRegion = input->GetLargestPossibleRegion();
  const auto        spacing = input->GetSpacing();

  const unsigned int axis = m_AutomaticSliceAxis ? LargestSpacingAxis(spacing) : m_SliceAxis;
  if (inputRegion.GetSize(axis) < 2)
  {
    itkExceptionMacro("slice interpolation needs at least two slices along axis " << axis << "; the image has "
                                                                                  << inputRegion.GetSize(axis));
  }
  const double       inPlane = InPlaneSpacing(spacing, axis);
  const unsigned int inserted =
    m_AutomaticNumberOfInsertedSlices ? AutomaticInsertedSlicesFor(spacing[axis], inPlane) : m_NumberOfInsertedSlices;
  m_ResolvedSliceAxis = axis;
  m_ResolvedNumberOfInsertedSlices = inserted;

  // Input slice j lands on output slice j (K + 1): same origin and direction, spacing / (K + 1).
  auto outputRegion = inputRegion;
  outputRegion.SetIndex(axis, inputRegion.GetIndex(axis) * static_cast<IndexValueType>(inserted + 1));
  outputRegion.SetSize(axis, (inputRegion.GetSize(axis) - 1) * (inserted + 1) + 1);
  auto outputSpacing = spacing;
  outputSpacing[axis] = spacing[axis] / static_cast<double>(inserted + 1);
  output->SetLargestPossibleRegion(outputRegion);
  output->SetSpacing(outputSpacing);
}

template <typename TImage>
void
OpticalFlowSliceInterpolationImageFilter<TImage>::GenerateInputRequestedRegion()
{
  Superclass::GenerateInputRequestedRegion();
  if (auto * input = const_cast<ImageType *>(this->GetInput()))
  {
    input->SetRequestedRegionToLargestPossibleRegion();
  }
}

template <typename TImage>
void
OpticalFlowSliceInterpolationImageFilter<TImage>::EnlargeOutputRequestedRegion(DataObject * output)
{
  Superclass::EnlargeOutputRequestedRegion(output);
  output->SetRequestedRegionToLargestPossibleRegion();
}

template <typename TImage>
void
OpticalFlowSliceInterpolationImageFilter<TImage>::GenerateData()
{
  using Plane = typename FlowEstimatorType::Plane;
  const ImageType * input = this->GetInput();
  ImageType *       output = this->GetOutput();
  output->SetBufferedRegion(output->GetRequestedRegion());
  output->Allocate();

  const unsigned int axis = m_ResolvedSliceAxis;
  const unsigned int inserted = m_ResolvedNumberOfInsertedSlices;
  const unsigned int planeAxisU = axis == 0 ? 1 : 0;
  const unsigned int planeAxisV = axis == 2 ? 1 : 2;
  const auto         inputSize = input->GetBufferedRegion().GetSize();
  const unsigned int width = static_cast<unsigned int>(inputSize[planeAxisU]);
  const unsigned int height = static_cast<unsigned int>(inputSize[planeAxisV]);
  const unsigned int slices = static_cast<unsigned int>(inputSize[axis]);
  const unsigned int frames = ImageDimension == 4 ? static_cast<unsigned int>(inputSize[ImageDimension - 1]) : 1u;
  const auto         inputStrides = input->GetOffsetTable();
  const auto         outputStrides = output->GetOffsetTable();
  const PixelType *  inputBuffer = input->GetBufferPointer();
  PixelType *        outputBuffer = output->GetBufferPointer();

  const auto read = [&](unsigned int slice, unsigned int frame, Plane & plane) {
    plane.Width = width;
    plane.Height = height;
    plane.Values.resize(static_cast<size_t>(width) * height);
    const PixelType * base =
      inputBuffer + slice * inputStrides[axis] + (ImageDimension == 4 ? frame * inputStrides[ImageDimension - 1] : 0);
    for (unsigned int v = 0; v < height; ++v)
    {
      for (unsigned int u = 0; u < width; ++u)
      {
        plane.Values[static_cast<size_t>(v) * width + u] =
          static_cast<float>(base[u * inputStrides[planeAxisU] + v * inputStrides[planeAxisV]]);
      }
    }
  };
  const auto write = [&](const Plane & plane, unsigned int slice, unsigned int frame) {
    PixelType * base = outputBuffer + slice * outputStrides[axis] +
                       (ImageDimension == 4 ? frame * outputStrides[ImageDimension - 1] : 0);
    for (unsigned int v = 0; v < height; ++v)
    {
      for (unsigned int u = 0; u < width; ++u)
      {
        const float value = plane.Values[static_cast<size_t>(v) * width + u];
        PixelType   pixel;
        if constexpr (std::is_integral<PixelType>::value)
        {
          const double rounded = std::round(static_cast<double>(value));
          pixel =
            static_cast<PixelType>(std::min<double>(std::max<double>(rounded, std::numeric_limits<PixelType>::lowest()),
                                                    std::numeric_limits<PixelType>::max()));
        }
        else
        {
          pixel = static_cast<PixelType>(value);
        }
        base[u * outputStrides[planeAxisU] + v * outputStrides[planeAxisV]] = pixel;
      }
    }
  };

  // One job per pair of neighbouring slices of one frame; every job writes its own output slices.
  const FlowEstimatorType * estimator = m_FlowEstimator.GetPointer();
  const bool                opticalFlow = m_Interpolation == InterpolationEnum::OpticalFlow;
  const auto                pairs = static_cast<SizeValueType>(slices - 1);
  MultiThreaderBase *       threader = this->GetMultiThreader();
  threader->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  threader->ParallelizeArray(
    0,
    pairs * frames,
    [&](SizeValueType job) {
      const auto frame = static_cast<unsigned int>(job / pairs);
      const auto pair = static_cast<unsigned int>(job % pairs);
      Plane      a, b;
      read(pair, frame, a);
      read(pair + 1, frame, b);
      write(a, pair * (inserted + 1), frame);
      if (pair + 1 == slices - 1)
      {
        write(b, (pair + 1) * (inserted + 1), frame);
      }
      if (inserted == 0)
      {
        return;
      }
      Plane uAB, vAB, uBA, vBA, fromA, fromB, blended{ width, height, std::vector<float>(a.Values.size()) };
      if (opticalFlow)
      {
        estimator->EstimateFlow(a, b, uAB, vAB);
        estimator->EstimateFlow(b, a, uBA, vBA);
      }
      for (unsigned int k = 1; k <= inserted; ++k)
      {
        const float fraction = static_cast<float>(k) / static_cast<float>(inserted + 1);
        if (opticalFlow)
        {
          // A's content at x reaches x + u_AB(x) in B, so the new slice at y samples A at y - a u_AB(y).
          FlowEstimatorType::WarpPlane(a, uAB, vAB, -fraction, fromA, true);
          FlowEstimatorType::WarpPlane(b, uBA, vBA, -(1.0f - fraction), fromB, true);
        }
        const Plane & nearA = opticalFlow ? fromA : a;
        const Plane & nearB = opticalFlow ? fromB : b;
        for (size_t i = 0; i < blended.Values.size(); ++i)
        {
          blended.Values[i] = (1.0f - fraction) * nearA.Values[i] + fraction * nearB.Values[i];
        }
        write(blended, pair * (inserted + 1) + k, frame);
      }
    },
    this);
}

template <typename TImage>
void
OpticalFlowSliceInterpolationImageFilter<TImage>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "SliceAxis: " << m_SliceAxis << std::endl;
  os << indent << "AutomaticSliceAxis: " << m_AutomaticSliceAxis << std::endl;
  os << indent << "AutomaticNumberOfInsertedSlices: " << m_AutomaticNumberOfInsertedSlices << std::endl;
  os << indent << "NumberOfInsertedSlices: " << m_NumberOfInsertedSlices
     << (m_AutomaticNumberOfInsertedSlices ? " (automatic)" : "") << std::endl;
  os << indent << "Interpolation: " << m_Interpolation << std::endl;
  os << indent << "ResolvedSliceAxis: " << m_ResolvedSliceAxis << std::endl;
  os << indent << "ResolvedNumberOfInsertedSlices: " << m_ResolvedNumberOfInsertedSlices << std::endl;
  os << indent << "FlowEstimator:" << std::endl;
  m_FlowEstimator->Print(os, indent.GetNextIndent());
}
} // end namespace itk

#endif
