/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDynamicSurfaceSummary_h
#define itkDynamicSurfaceSummary_h

#include "itkDynamicSurfaceReconstructionFilter.h"

#include <nlohmann/json.hpp>
#include <string>

namespace itk {
/** What summary.json holds for an updated reconstruction: EDV, ESV, stroke volume, EF, the ED and ES frames, the
 * warnings, the settings, the stage times, the per-frame mesh statistics and, when given, the input's description
 * (free-form JSON text, under "input"). DynamicSurfaceResultWriter writes it and DynamicSurfaceReportWriter shows
 * it, so the two never disagree.
 * \ingroup DynamicSurface
 */
nlohmann::json
DynamicSurfaceSummary(const DynamicSurfaceReconstructionFilter * reconstruction,
                      const std::string &                        inputDescription = "");
} // end namespace itk

#endif
