/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfacePerFramePeer_h
#define DynamicSurfacePerFramePeer_h
// The per-frame peer a user falls back on for a real cine (issue #14): each frame on its own, the box's voxels
// thresholded at their Otsu level, the connected bright component at the seed, holes filled slice by slice,
// marching cubes (flying edges) around it. No tracking, no vertex correspondence between frames. It is what this
// project is measured against on the real studies (benchmarks/RealStudyPeerComparison), and tested on the
// phantom (DynamicSurfacePerFramePeerTest).
#include "itkBinaryFillholeImageFilter.h"
#include "itkBinaryThresholdImageFilter.h"
#include "itkConnectedThresholdImageFilter.h"
#include "itkConstantPadImageFilter.h"
#include "itkExtractImageFilter.h"
#include "itkImage.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkOtsuThresholdImageFilter.h"
#include "itkSliceBySliceImageFilter.h"

#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkMassProperties.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace PerFramePeer {
using ImageType = itk::Image<float, 4>;
using FrameType = itk::Image<float, 3>;
using MaskType = itk::Image<unsigned char, 3>;

// One frame's result: the Otsu level, the seed voxel used (the box centre, or the bright voxel nearest it), the
// component's mask and its surface (physical mm; empty where no voxel of the box is above the level).
struct Frame
{
  double                       level{ 0.0 };
  MaskType::IndexType          seed{};
  MaskType::Pointer            mask;
  vtkSmartPointer<vtkPolyData> surface;
  double                       volume{ 0.0 }; // ml, enclosed by the surface
};

// Frame `frame` of the image inside the box [lower, upper] (voxel indices, corners included) as a 3-D image with the
// 4-D image's spatial geometry.
inline FrameType::Pointer
BoxOfFrame(const ImageType * image, long frame, const MaskType::IndexType & lower, const MaskType::IndexType & upper)
{
  ImageType::RegionType region;
  for (unsigned int d = 0; d < 3; ++d)
  {
    region.SetIndex(d, lower[d]);
    region.SetSize(d, static_cast<itk::SizeValueType>(upper[d] - lower[d] + 1));
  }
  region.SetIndex(3, frame);
  region.SetSize(3, 0);
  auto extract = itk::ExtractImageFilter<ImageType, FrameType>::New();
  extract->SetInput(image);
  extract->SetExtractionRegion(region);
  extract->SetDirectionCollapseToSubmatrix();
  extract->Update();
  return extract->GetOutput();
}

// The voxel of `mask` set to 1 nearest (in mm) to `centre`; `found` false where none is.
inline MaskType::IndexType
NearestSetVoxel(const MaskType * mask, const MaskType::IndexType & centre, bool & found)
{
  found = false;
  MaskType::IndexType best = centre;
  double              bestDistance = std::numeric_limits<double>::infinity();
  for (itk::ImageRegionConstIteratorWithIndex<MaskType> it(mask, mask->GetBufferedRegion()); !it.IsAtEnd(); ++it)
  {
    if (it.Get() == 0)
    {
      continue;
    }
    double distance = 0.0;
    for (unsigned int d = 0; d < 3; ++d)
    {
      const double offset = (it.GetIndex()[d] - centre[d]) * mask->GetSpacing()[d];
      distance += offset * offset;
    }
    if (distance < bestDistance)
    {
      bestDistance = distance;
      best = it.GetIndex();
      found = true;
    }
  }
  return best;
}

// The surface of a 0/1 mask at the level 1/2, closed where the mask touches its region's faces (one voxel of 0
// padded round), with points in the mask's physical space. Flying edges runs on the voxel grid (VTK's image data
// carries no direction here); the points are then mapped by the mask's own index-to-physical transform.
inline vtkSmartPointer<vtkPolyData>
MaskSurface(const MaskType * mask)
{
  auto               pad = itk::ConstantPadImageFilter<MaskType, MaskType>::New();
  MaskType::SizeType padding;
  padding.Fill(1);
  pad->SetInput(mask);
  pad->SetPadLowerBound(padding);
  pad->SetPadUpperBound(padding);
  pad->SetConstant(0);
  pad->Update();
  const MaskType * padded = pad->GetOutput();
  const auto       region = padded->GetBufferedRegion();
  auto             grid = vtkSmartPointer<vtkImageData>::New();
  grid->SetDimensions(
    static_cast<int>(region.GetSize(0)), static_cast<int>(region.GetSize(1)), static_cast<int>(region.GetSize(2)));
  grid->SetOrigin(region.GetIndex(0), region.GetIndex(1), region.GetIndex(2));
  grid->SetSpacing(1.0, 1.0, 1.0);
  auto values = vtkSmartPointer<vtkUnsignedCharArray>::New();
  values->SetNumberOfTuples(static_cast<vtkIdType>(region.GetNumberOfPixels()));
  // ITK's buffer is x fastest, then y, then z: VTK's point order.
  std::copy(padded->GetBufferPointer(), padded->GetBufferPointer() + region.GetNumberOfPixels(), values->GetPointer(0));
  grid->GetPointData()->SetScalars(values);
  auto contour = vtkSmartPointer<vtkFlyingEdges3D>::New();
  contour->SetInputData(grid);
  contour->SetValue(0, 0.5);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> surface = contour->GetOutput();
  vtkPoints *                  points = surface->GetPoints();
  for (vtkIdType p = 0; points != nullptr && p < points->GetNumberOfPoints(); ++p)
  {
    double                          x[3];
    itk::ContinuousIndex<double, 3> index;
    itk::Point<double, 3>           physical;
    points->GetPoint(p, x);
    for (unsigned int d = 0; d < 3; ++d)
    {
      index[d] = x[d];
    }
    padded->TransformContinuousIndexToPhysicalPoint(index, physical);
    points->SetPoint(p, physical[0], physical[1], physical[2]);
  }
  return surface;
}

// The peer on one frame.
inline Frame
OneFrame(const ImageType * image, long frame, const MaskType::IndexType & lower, const MaskType::IndexType & upper)
{
  Frame      result;
  const auto box = BoxOfFrame(image, frame, lower, upper);
  auto       otsu = itk::OtsuThresholdImageFilter<FrameType, MaskType>::New();
  otsu->SetInput(box);
  otsu->Update();
  result.level = otsu->GetThreshold();
  // Blood is bright: the voxels above the level.
  auto bright = itk::BinaryThresholdImageFilter<FrameType, MaskType>::New();
  bright->SetInput(box);
  bright->SetLowerThreshold(std::nextafter(static_cast<float>(result.level), std::numeric_limits<float>::max()));
  bright->SetInsideValue(1);
  bright->SetOutsideValue(0);
  bright->Update();
  MaskType::IndexType centre;
  for (unsigned int d = 0; d < 3; ++d)
  {
    centre[d] = (lower[d] + upper[d]) / 2;
  }
  bool found = false;
  result.seed = NearestSetVoxel(bright->GetOutput(), centre, found);
  if (!found)
  {
    result.mask = bright->GetOutput();
    result.surface = vtkSmartPointer<vtkPolyData>::New();
    return result;
  }
  auto component = itk::ConnectedThresholdImageFilter<MaskType, MaskType>::New();
  component->SetInput(bright->GetOutput());
  component->SetLower(1);
  component->SetUpper(1);
  component->SetReplaceValue(1);
  component->AddSeed(result.seed);
  using SliceMaskType = itk::Image<unsigned char, 2>;
  auto fill = itk::BinaryFillholeImageFilter<SliceMaskType>::New();
  fill->SetForegroundValue(1);
  auto perSlice = itk::SliceBySliceImageFilter<MaskType, MaskType>::New();
  perSlice->SetInput(component->GetOutput());
  perSlice->SetFilter(fill);
  perSlice->SetDimension(2);
  perSlice->Update();
  result.mask = perSlice->GetOutput();
  result.surface = MaskSurface(result.mask);
  if (result.surface->GetNumberOfPolys() > 0)
  {
    auto mass = vtkSmartPointer<vtkMassProperties>::New();
    mass->SetInputData(result.surface);
    mass->Update();
    result.volume = std::abs(mass->GetVolume()) / 1000.0;
  }
  return result;
}

// The peer over the whole cycle: every frame's volume (ml), and the surfaces of the frames asked for.
struct Cycle
{
  std::vector<double>                          volumes;
  std::map<long, vtkSmartPointer<vtkPolyData>> surfaces;
  long                                         endDiastole{ 0 }, endSystole{ 0 };
  double                                       ejectionFraction{ 0.0 };
};

inline Cycle
WholeCycle(const ImageType *           image,
           const MaskType::IndexType & lower,
           const MaskType::IndexType & upper,
           const std::set<long> &      keep)
{
  Cycle      cycle;
  const auto frames = static_cast<long>(image->GetLargestPossibleRegion().GetSize(3));
  for (long t = 0; t < frames; ++t)
  {
    const Frame f = OneFrame(image, t, lower, upper);
    cycle.volumes.push_back(f.volume);
    if (keep.count(t) != 0)
    {
      cycle.surfaces[t] = f.surface;
    }
  }
  for (long t = 0; t < frames; ++t)
  {
    cycle.endDiastole = cycle.volumes[t] > cycle.volumes[cycle.endDiastole] ? t : cycle.endDiastole;
    cycle.endSystole = cycle.volumes[t] < cycle.volumes[cycle.endSystole] ? t : cycle.endSystole;
  }
  const double edv = cycle.volumes[cycle.endDiastole];
  cycle.ejectionFraction = edv > 0.0 ? 1.0 - cycle.volumes[cycle.endSystole] / edv : 0.0;
  return cycle;
}
} // namespace PerFramePeer

#endif
