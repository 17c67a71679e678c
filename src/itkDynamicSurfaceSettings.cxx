/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkDynamicSurfaceSettings.h"
#include "itkDynamicSurfaceReconstructionFilter.h"

#include <algorithm>
#include <stdexcept>

namespace itk {
namespace {
// "NAME takes a, b or c; got 'x'" unless the word is one of the choices.
void
CheckChoice(const char * name, const std::string & word, const std::vector<std::string> & choices)
{
  if (std::find(choices.begin(), choices.end(), word) != choices.end())
  {
    return;
  }
  std::string list;
  for (std::size_t i = 0; i < choices.size(); ++i)
  {
    list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  }
  throw std::invalid_argument(std::string(name) + " takes " + list + "; got '" + word + "'");
}
} // namespace

void
DynamicSurfaceSettings::Check() const
{
  CheckChoice("enrichment", enrichment, EnrichmentChoices());
  CheckChoice("interpolation", interpolation, InterpolationChoices());
  if (referenceFrame < 0 || threads < 0)
  {
    throw std::invalid_argument("the reference frame and the thread count are whole numbers >= 0; got " +
                                std::to_string(referenceFrame) + " and " + std::to_string(threads));
  }
}

void
DynamicSurfaceSettings::ApplyTo(DynamicSurfaceReconstructionFilter * filter) const
{
  using Filter = DynamicSurfaceReconstructionFilter;
  this->Check();
  filter->SetSeededBloodPool(!wholeBox);
  filter->SetKernelRadius(kernelRadius);
  filter->SetTimeScale(timeScale);
  filter->SetReferenceFrame(static_cast<unsigned int>(referenceFrame));
  filter->SetTargetEdgeLength(edgeLength);
  filter->SetPeriodic(periodic);
  filter->SetSplitDarkenedSlicesAlone(!oneSplit);
  filter->SetSplitBrightenedSlicesHigher(!oneSplit);
  filter->SetFollowInPlaneShading(!oneSplit);
  filter->SetNoiseAdaptiveSmoothing(!keepNoise);
  filter->SetAlignBreathHolds(!keepSlicePositions);
  filter->SetTwoMeansMethod(lloyd ? Filter::TwoMeansMethodEnum::Lloyd : Filter::TwoMeansMethodEnum::Exact);
  filter->SetSliceEnrichment(enrichment == "on"    ? Filter::SliceEnrichmentEnum::On
                             : enrichment == "off" ? Filter::SliceEnrichmentEnum::Off
                                                   : Filter::SliceEnrichmentEnum::Automatic);
  filter->SetSliceInterpolation(interpolation == "flow" ? Filter::SliceInterpolationEnum::OpticalFlow
                                                        : Filter::SliceInterpolationEnum::Linear);
  if (threads > 0)
  {
    filter->SetNumberOfWorkUnits(static_cast<unsigned int>(threads));
  }
}
} // end namespace itk
