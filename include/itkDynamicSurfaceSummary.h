/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDynamicSurfaceSummary_h
#define itkDynamicSurfaceSummary_h

#include "itkDynamicSurfaceResult.h"

#include <nlohmann/json.hpp>
#include <string>

namespace itk {
/** What summary.json holds for a result: EDV, ESV, stroke volume, EF, the ED and ES frames, the warnings, the
 * per-frame mesh statistics, the input's geometry and, when given, the input's description (free-form JSON text,
 * under "input"); for the composite's result also the settings, the seed and pool, the stage times and the
 * tracker's per-frame counts. DynamicSurfaceResultWriter writes it and DynamicSurfaceReportWriter shows it, so the
 * two never disagree.
 * \ingroup DynamicSurface
 */
nlohmann::json
DynamicSurfaceSummary(const DynamicSurfaceResult & result, const std::string & inputDescription = "");
} // end namespace itk

#endif
