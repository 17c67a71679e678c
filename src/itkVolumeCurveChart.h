/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkVolumeCurveChart_h
#define itkVolumeCurveChart_h

#include <string>
#include <vector>

namespace itk {
/** \class VolumeCurveChart
 * \brief The volume-time curve as an SVG chart (vtkChartXY): volume (ml) against frame, ED and ES marked.
 * \ingroup DynamicSurface
 */
class VolumeCurveChart
{
public:
  static std::string
  Draw(const std::vector<double> & volumesMl,
       unsigned int                endDiastolicFrame,
       unsigned int                endSystolicFrame,
       int                         width,
       int                         height);
};
} // end namespace itk

#endif
