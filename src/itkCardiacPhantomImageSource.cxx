/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkCardiacPhantomImageSource.h"
#include "itkImageRegionIterator.h"
#include "itkMultiThreaderBase.h"
#include "itkRecursiveGaussianImageFilter.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace itk {

CardiacPhantomImageSource::CardiacPhantomImageSource()
    : m_Anatomy(AnatomyType::New())
{
  m_Size[0] = 156;
  m_Size[1] = 192;
  m_Size[2] = 25;
  m_Size[3] = 25;
  m_FieldOfViewOffset[0] = 4.0;
  m_FieldOfViewOffset[1] = -3.0;
  m_FieldOfViewOffset[2] = 1.0;
  m_ReceiveCoilDirection[0] = -0.95;
  m_ReceiveCoilDirection[1] = -0.3;
  m_ReceiveCoilDirection[2] = 0.0;
}

void
CardiacPhantomImageSource::SetAnatomy(AnatomyType * anatomy)
{
  if (anatomy == nullptr)
  {
    itkExceptionMacro("SetAnatomy: the anatomy must not be null");
  }
  if (anatomy != m_Anatomy.GetPointer())
  {
    m_Anatomy = anatomy;
    this->Modified();
  }
}

CardiacPhantomImageSource::AnatomyType *
CardiacPhantomImageSource::GetAnatomy()
{
  return m_Anatomy.GetPointer();
}

ModifiedTimeType
CardiacPhantomImageSource::GetMTime() const
{
  return std::max(Superclass::GetMTime(), m_Anatomy->GetMTime());
}

const CardiacPhantomImageSource::AnatomyType *
CardiacPhantomImageSource::GetAnatomy() const
{
  return m_Anatomy.GetPointer();
}

void
CardiacPhantomImageSource::SetSize(const SizeType & size)
{
  if (size[0] < 2 || size[1] < 2 || size[2] < 1 || size[3] < 1)
  {
    itkExceptionMacro("Size must be at least 2 x 2 x 1 x 1 (columns, rows, slices, frames); got " << size);
  }
  if (size != m_Size)
  {
    m_Size = size;
    this->Modified();
  }
}

void
CardiacPhantomImageSource::SetTissueIntensity(Tissue tissue, double value)
{
  const auto i = static_cast<unsigned int>(tissue);
  if (i > 4)
  {
    itkExceptionMacro("SetTissueIntensity: unknown tissue class " << i << "; allowed 0 to 4");
  }
  if (m_TissueIntensity[i] != value)
  {
    m_TissueIntensity[i] = value;
    this->Modified();
  }
}

double
CardiacPhantomImageSource::GetTissueIntensity(Tissue tissue) const
{
  const auto i = static_cast<unsigned int>(tissue);
  if (i > 4)
  {
    itkExceptionMacro("GetTissueIntensity: unknown tissue class " << i << "; allowed 0 to 4");
  }
  return m_TissueIntensity[i];
}

void
CardiacPhantomImageSource::CheckFrame(unsigned int frame) const
{
  if (frame >= m_Size[3])
  {
    itkExceptionMacro("frame " << frame << " is outside the phantom's " << m_Size[3] << " frames (0 to "
                               << m_Size[3] - 1 << ")");
  }
}

double
CardiacPhantomImageSource::GetReceiveCoilSensitivity(const PointType & point) const
{
  if (m_ReceiveCoilDistance <= 0.0)
  {
    return 1.0;
  }
  const double length = m_ReceiveCoilDirection.GetNorm();
  if (!(length > 0.0) || !std::isfinite(length))
  {
    itkExceptionMacro("ReceiveCoilDirection " << m_ReceiveCoilDirection
                                              << " is no direction; give a nonzero vector from the ventricle's centre "
                                                 "towards the coil");
  }
  // Depth below the coil's plane; a point beyond the plane (outside the body) is counted at the plane.
  const double depth =
    std::max(0.0, m_ReceiveCoilDistance - (point - m_Anatomy->GetCenter()) * m_ReceiveCoilDirection / length);
  const auto field = [this](double d) {
    return std::pow(1.0 + (d / m_ReceiveCoilRadius) * (d / m_ReceiveCoilRadius), -1.5);
  };
  return field(depth) / field(m_ReceiveCoilDistance);
}

double
CardiacPhantomImageSource::GetFramePhase(unsigned int frame) const
{
  this->CheckFrame(frame);
  return static_cast<double>(frame) / static_cast<double>(m_Size[3]);
}

double
CardiacPhantomImageSource::GetBloodPoolVolume(unsigned int frame) const
{
  return m_Anatomy->BloodPoolVolume(this->GetFramePhase(frame));
}

CardiacPhantomImageSource::MeshType::Pointer
CardiacPhantomImageSource::GetEndocardialMesh(unsigned int frame, unsigned int subdivisions) const
{
  return m_Anatomy->EndocardialMesh(this->GetFramePhase(frame), subdivisions);
}

double
CardiacPhantomImageSource::GetEndocardialImplicitValue(const PointType & point, unsigned int frame) const
{
  return m_Anatomy->EndocardialImplicitValue(point, this->GetFramePhase(frame));
}

CardiacPhantomImageSource::Tissue
CardiacPhantomImageSource::GetTissueAt(const PointType & point, unsigned int frame) const
{
  return m_Anatomy->TissueAt(point, this->GetFramePhase(frame));
}

PhysicalBox
CardiacPhantomImageSource::GetBloodPoolBoundingBox(double margin) const
{
  return m_Anatomy->BloodPoolBoundingBox(margin);
}

unsigned int
CardiacPhantomImageSource::GetEndSystolicFrame() const
{
  unsigned int best = 0;
  for (unsigned int k = 1; k < m_Size[3]; ++k)
  {
    if (this->GetBloodPoolVolume(k) < this->GetBloodPoolVolume(best))
    {
      best = k;
    }
  }
  return best;
}

double
CardiacPhantomImageSource::GetEjectionFraction() const
{
  return 1.0 - this->GetBloodPoolVolume(this->GetEndSystolicFrame()) / this->GetBloodPoolVolume(0);
}

void
CardiacPhantomImageSource::GenerateOutputInformation()
{
  OutputImageType *           output = this->GetOutput();
  OutputImageType::RegionType region;
  region.SetSize(m_Size);
  output->SetLargestPossibleRegion(region);

  OutputImageType::SpacingType spacing;
  spacing[0] = m_PixelSpacing;
  spacing[1] = m_PixelSpacing;
  spacing[2] = m_SliceSpacing;
  spacing[3] = m_CycleDuration / static_cast<double>(m_Size[3]);
  output->SetSpacing(spacing);

  // Centre the field of view on the anatomy, shifted by FieldOfViewOffset.
  OutputImageType::PointType origin;
  const PointType &          center = m_Anatomy->GetCenter();
  for (unsigned int d = 0; d < 3; ++d)
  {
    origin[d] = center[d] + m_FieldOfViewOffset[d] - 0.5 * static_cast<double>(m_Size[d] - 1) * spacing[d];
  }
  origin[3] = 0.0;
  output->SetOrigin(origin);

  OutputImageType::DirectionType direction;
  direction.SetIdentity();
  output->SetDirection(direction);
}

double
CardiacPhantomImageSource::BiasShape(double u, double v, double w)
{
  // Coefficients sum to 1 in absolute value, so |q| <= 1 on [-1, 1]^3.
  return 0.45 * u + 0.3 * v - 0.1 * w + 0.15 * u * v;
}

void
CardiacPhantomImageSource::GenerateData()
{
  OutputImageType * output = this->GetOutput();
  this->AllocateOutputs();

  const OutputImageType::SpacingType spacing = output->GetSpacing();
  const OutputImageType::PointType   origin = output->GetOrigin();
  const SizeType                     size = m_Size;
  const std::size_t                  nx = size[0];
  const std::size_t                  ny = size[1];
  const std::size_t                  nz = size[2];
  const std::size_t                  nt = size[3];
  const std::size_t                  sliceLength = nx * ny;

  // 1. Partial-volume rendering: average the tissues' grey values over the supersampled pixel and the
  // box slice profile. Each (frame, slice) is independent; results do not depend on the threads.
  auto clean = OutputImageType::New();
  clean->CopyInformation(output);
  clean->SetRegions(output->GetLargestPossibleRegion());
  clean->Allocate();
  float * const cleanBuffer = clean->GetBufferPointer();

  const unsigned int ss = m_InPlaneSupersampling;
  const double       thickness = this->EffectiveSliceThickness();
  const auto         profileSamples =
    static_cast<unsigned int>(std::max(1.0, std::round(thickness / (m_PixelSpacing / static_cast<double>(ss)))));
  const double samplesPerVoxel = static_cast<double>(ss * ss * profileSamples);

  MultiThreaderBase::Pointer threader = MultiThreaderBase::New();
  threader->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
  threader->ParallelizeArray(
    0,
    static_cast<SizeValueType>(nt * nz),
    [&](SizeValueType frameSlice) {
      const std::size_t   t = frameSlice / nz;
      const std::size_t   k = frameSlice % nz;
      const double        phase = static_cast<double>(t) / static_cast<double>(nt);
      std::vector<double> sum(sliceLength, 0.0);
      const double        zCenter = origin[2] + static_cast<double>(k) * spacing[2];
      for (unsigned int m = 0; m < profileSamples; ++m)
      {
        const double                    z = zCenter + thickness * ((m + 0.5) / profileSamples - 0.5);
        const AnatomyType::PlaneSampler plane(*m_Anatomy, z, phase);
        for (std::size_t j = 0; j < ny; ++j)
        {
          for (unsigned int q = 0; q < ss; ++q)
          {
            const double y = origin[1] + (static_cast<double>(j) + (q + 0.5) / ss - 0.5) * spacing[1];
            double *     row = &sum[j * nx];
            for (std::size_t i = 0; i < nx; ++i)
            {
              for (unsigned int p = 0; p < ss; ++p)
              {
                const double x = origin[0] + (static_cast<double>(i) + (p + 0.5) / ss - 0.5) * spacing[0];
                row[i] += m_TissueIntensity[static_cast<unsigned int>(plane.TissueAt(x, y))];
              }
            }
          }
        }
      }
      float * out = cleanBuffer + frameSlice * sliceLength;
      for (std::size_t n = 0; n < sliceLength; ++n)
      {
        out[n] = static_cast<float>(sum[n] / samplesPerVoxel);
      }
    },
    this);

  // 2. In-plane point-spread function, by ITK's recursive Gaussian along x, then y (sigma in mm).
  OutputImageType::Pointer blurred = clean;
  if (m_InPlaneBlurSigma > 0.0)
  {
    using GaussianType = RecursiveGaussianImageFilter<OutputImageType, OutputImageType>;
    for (unsigned int d = 0; d < 2; ++d)
    {
      auto gaussian = GaussianType::New();
      gaussian->SetInput(blurred);
      gaussian->SetDirection(d);
      gaussian->SetSigma(m_InPlaneBlurSigma);
      gaussian->SetOrder(GaussianType::OrderEnumType::ZeroOrder);
      gaussian->SetNumberOfWorkUnits(this->GetNumberOfWorkUnits());
      gaussian->Update();
      blurred = gaussian->GetOutput();
      blurred->DisconnectPipeline();
    }
  }

  // 3. Bias field and Rician noise, in one pass in buffer order so that a seed gives one image.
  const float * const              source = blurred->GetBufferPointer();
  float * const                    target = output->GetBufferPointer();
  std::mt19937                     generator(m_Seed);
  std::normal_distribution<double> gauss(0.0, m_NoiseSigma > 0.0 ? m_NoiseSigma : 1.0);
  std::vector<double>              biasOfSlice(sliceLength * nz, 1.0);
  if (m_BiasAmplitude > 0.0 || m_ReceiveCoilDistance > 0.0)
  {
    for (std::size_t k = 0; k < nz; ++k)
    {
      const double w = nz > 1 ? 2.0 * k / (nz - 1.0) - 1.0 : 0.0;
      for (std::size_t j = 0; j < ny; ++j)
      {
        const double v = 2.0 * j / (ny - 1.0) - 1.0;
        for (std::size_t i = 0; i < nx; ++i)
        {
          const double u = 2.0 * i / (nx - 1.0) - 1.0;
          PointType    p;
          p[0] = origin[0] + static_cast<double>(i) * spacing[0];
          p[1] = origin[1] + static_cast<double>(j) * spacing[1];
          p[2] = origin[2] + static_cast<double>(k) * spacing[2];
          biasOfSlice[(k * ny + j) * nx + i] =
            std::exp(m_BiasAmplitude * BiasShape(u, v, w)) * this->GetReceiveCoilSensitivity(p);
        }
      }
    }
  }
  const std::size_t frameLength = sliceLength * nz;
  for (std::size_t n = 0; n < frameLength * nt; ++n)
  {
    double value = source[n] * biasOfSlice[n % frameLength];
    if (m_NoiseSigma > 0.0)
    {
      const double real = value + gauss(generator);
      const double imaginary = gauss(generator);
      value = std::sqrt(real * real + imaginary * imaginary);
    }
    target[n] = static_cast<float>(value);
  }
}

void
CardiacPhantomImageSource::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << m_Size << std::endl;
  os << indent << "PixelSpacing: " << m_PixelSpacing << std::endl;
  os << indent << "SliceSpacing: " << m_SliceSpacing << std::endl;
  os << indent << "SliceThickness: " << m_SliceThickness << std::endl;
  os << indent << "CycleDuration: " << m_CycleDuration << std::endl;
  os << indent << "FieldOfViewOffset: " << m_FieldOfViewOffset << std::endl;
  os << indent << "InPlaneBlurSigma: " << m_InPlaneBlurSigma << std::endl;
  os << indent << "InPlaneSupersampling: " << m_InPlaneSupersampling << std::endl;
  os << indent << "TissueIntensity (air, tissue, myocardium, RV blood, LV blood): " << m_TissueIntensity[0] << ", "
     << m_TissueIntensity[1] << ", " << m_TissueIntensity[2] << ", " << m_TissueIntensity[3] << ", "
     << m_TissueIntensity[4] << std::endl;
  os << indent << "BiasAmplitude: " << m_BiasAmplitude << std::endl;
  os << indent << "ReceiveCoilDistance: " << m_ReceiveCoilDistance << std::endl;
  os << indent << "ReceiveCoilRadius: " << m_ReceiveCoilRadius << std::endl;
  os << indent << "ReceiveCoilDirection: " << m_ReceiveCoilDirection << std::endl;
  os << indent << "NoiseSigma: " << m_NoiseSigma << std::endl;
  os << indent << "Seed: " << m_Seed << std::endl;
  os << indent << "Anatomy: " << std::endl;
  m_Anatomy->Print(os, indent.GetNextIndent());
}

} // end namespace itk
