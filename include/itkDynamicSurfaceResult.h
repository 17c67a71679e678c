/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDynamicSurfaceResult_h
#define itkDynamicSurfaceResult_h

#include "itkDynamicSurfaceReconstructionFilter.h"

#include <string>
#include <vector>

namespace itk {
/** \class DynamicSurfaceResult
 * \brief What DynamicSurfaceResultWriter and DynamicSurfaceReportWriter write: a 4-D image's frame meshes, their
 * volumes, the end-diastolic and end-systolic frames and the ejection fraction.
 *
 * From the composite (FromReconstruction), with its box, its warnings and, through `reconstruction`, its settings
 * and per-stage statistics; or from meshes made by any pipeline (FromMeshes), one closed outward-oriented triangle
 * mesh per frame of the image: then the volumes are the meshes' own, end-diastole the largest, end-systole the
 * smallest (as the composite takes them), the region of interest the meshes' bounds, and there are no settings.
 * \sa DynamicSurfaceSummary
 * \ingroup DynamicSurface
 */
struct DynamicSurfaceResult
{
  using ImageType = DynamicSurfaceReconstructionFilter::ImageType;

  ImageType::ConstPointer                          image;
  std::vector<DynamicSurfaceMesh::ConstPointer>    meshes;  // one per frame of image
  std::vector<double>                              volumes; // mm^3, per frame
  unsigned int                                     endDiastolicFrame{ 0 };
  unsigned int                                     endSystolicFrame{ 0 };
  double                                           ejectionFraction{ 0.0 };
  PhysicalBox                                      box;               // the composite's box, or the meshes' bounds
  bool                                             boxGiven{ false }; // the box bounded the work (the composite's)
  std::vector<std::string>                         warnings;          // the composite's own checks
  DynamicSurfaceReconstructionFilter::ConstPointer reconstruction;    // null for meshes of another pipeline

  /** The end frames of a cycle of volumes (one per frame, mm^3): end-diastole holds the most blood, end-systole the
   * least; and the ejection fraction between them. The composite and FromMeshes both take them so. */
  struct CycleEnds
  {
    unsigned int endDiastolicFrame{ 0 };
    unsigned int endSystolicFrame{ 0 };
    double       ejectionFraction{ 0.0 };
  };
  static CycleEnds
  FindCycleEnds(const std::vector<double> & volumes);

  /** An updated composite's result; raises when it has no frames. */
  static DynamicSurfaceResult
  FromReconstruction(const DynamicSurfaceReconstructionFilter * reconstruction);

  /** Updated meshes of another pipeline, one per frame of the image; raises, saying which, when the counts differ
   * or a mesh is empty or does not enclose a positive volume (open, or facing inward). */
  static DynamicSurfaceResult
  FromMeshes(const ImageType * image, const std::vector<const DynamicSurfaceMesh *> & meshes);
};
} // end namespace itk

#endif
