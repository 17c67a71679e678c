/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkDynamicSurfaceResult.h"
#include "itkTriangleMeshMeasures.h"

#include <algorithm>
#include <limits>

namespace itk {
DynamicSurfaceResult::CycleEnds
DynamicSurfaceResult::FindCycleEnds(const std::vector<double> & volumes)
{
  CycleEnds ends;
  if (volumes.empty())
  {
    return ends;
  }
  ends.endDiastolicFrame =
    static_cast<unsigned int>(std::max_element(volumes.begin(), volumes.end()) - volumes.begin());
  ends.endSystolicFrame = static_cast<unsigned int>(std::min_element(volumes.begin(), volumes.end()) - volumes.begin());
  const double largest = volumes[ends.endDiastolicFrame];
  ends.ejectionFraction = (largest - volumes[ends.endSystolicFrame]) / largest;
  return ends;
}

DynamicSurfaceResult
DynamicSurfaceResult::FromReconstruction(const DynamicSurfaceReconstructionFilter * r)
{
  if (r == nullptr || r->GetNumberOfFrames() == 0 || r->GetVolumes().size() != r->GetNumberOfFrames())
  {
    itkGenericExceptionMacro("nothing to write: the DynamicSurfaceReconstructionFilter is not set or not updated");
  }
  DynamicSurfaceResult result;
  result.image = r->GetInput();
  auto * self = const_cast<DynamicSurfaceReconstructionFilter *>(r); // GetOutput(f) is not const in ITK 5.2
  for (unsigned int f = 0; f < r->GetNumberOfFrames(); ++f)
  {
    result.meshes.push_back(self->GetOutput(f));
  }
  result.volumes = r->GetVolumes();
  result.endDiastolicFrame = r->GetEndDiastolicFrame();
  result.endSystolicFrame = r->GetEndSystolicFrame();
  result.ejectionFraction = r->GetEjectionFraction();
  result.box = r->GetBoundingBox();
  result.boxGiven = true;
  result.warnings = r->GetWarnings();
  result.reconstruction = r;
  return result;
}

DynamicSurfaceResult
DynamicSurfaceResult::FromMeshes(const ImageType * image, const std::vector<const DynamicSurfaceMesh *> & meshes)
{
  if (image == nullptr)
  {
    itkGenericExceptionMacro("no image: give the 4-D image the meshes were made from");
  }
  const auto frames = image->GetLargestPossibleRegion().GetSize(3);
  if (meshes.size() != frames)
  {
    itkGenericExceptionMacro(<< meshes.size() << " meshes for an image of " << frames
                             << " frames: give one mesh per frame");
  }
  DynamicSurfaceResult result;
  result.image = image;
  PhysicalBox::PointType lower, upper;
  lower.Fill(std::numeric_limits<double>::max());
  upper.Fill(std::numeric_limits<double>::lowest());
  for (unsigned int f = 0; f < frames; ++f)
  {
    const DynamicSurfaceMesh * mesh = meshes[f];
    if (mesh == nullptr || mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfCells() == 0)
    {
      itkGenericExceptionMacro("the mesh of frame " << f << " is missing or empty");
    }
    const double volume = TriangleMeshMeasures::Compute(mesh).signedVolume;
    if (!(volume > 0.0))
    {
      itkGenericExceptionMacro("the mesh of frame " << f << " encloses no positive volume (" << volume
                                                    << " mm^3): give closed triangle meshes oriented outward");
    }
    result.meshes.emplace_back(mesh);
    result.volumes.push_back(volume);
    for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
    {
      for (unsigned int d = 0; d < 3; ++d)
      {
        lower[d] = std::min(lower[d], it.Value()[d]);
        upper[d] = std::max(upper[d], it.Value()[d]);
      }
    }
  }
  const CycleEnds ends = FindCycleEnds(result.volumes);
  result.endDiastolicFrame = ends.endDiastolicFrame;
  result.endSystolicFrame = ends.endSystolicFrame;
  result.ejectionFraction = ends.ejectionFraction;
  result.box = PhysicalBox(lower, upper);
  return result;
}
} // end namespace itk
