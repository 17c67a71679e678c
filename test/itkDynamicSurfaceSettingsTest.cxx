/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The settings the program and Python share reach the composite, each to its own member, and a word that is not
// one of a setting's choices is refused with the setting's name and choices.
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkDynamicSurfaceSettings.h"

#include <gtest/gtest.h>

TEST(DynamicSurfaceSettings, EachSettingReachesTheFilter)
{
  using Filter = itk::DynamicSurfaceReconstructionFilter;
  itk::DynamicSurfaceSettings settings;
  settings.wholeBox = true;
  settings.kernelRadius = 2.5;
  settings.timeScale = 3.5;
  settings.referenceFrame = 4;
  settings.edgeLength = 1.25;
  settings.periodic = false;
  settings.lloyd = true;
  settings.oneSplit = true;
  settings.keepNoise = true;
  settings.keepSlicePositions = true;
  settings.enrichment = "off";
  settings.interpolation = "flow";
  settings.threads = 1;
  auto filter = Filter::New();
  settings.ApplyTo(filter);
  EXPECT_FALSE(filter->GetSeededBloodPool());
  EXPECT_EQ(filter->GetKernelRadius(), 2.5);
  EXPECT_EQ(filter->GetTimeScale(), 3.5);
  EXPECT_EQ(filter->GetReferenceFrame(), 4u);
  EXPECT_EQ(filter->GetTargetEdgeLength(), 1.25);
  EXPECT_FALSE(filter->GetPeriodic());
  EXPECT_EQ(filter->GetTwoMeansMethod(), Filter::TwoMeansMethodEnum::Lloyd);
  EXPECT_FALSE(filter->GetSplitDarkenedSlicesAlone());
  EXPECT_FALSE(filter->GetSplitBrightenedSlicesHigher());
  EXPECT_FALSE(filter->GetFollowInPlaneShading());
  EXPECT_FALSE(filter->GetNoiseAdaptiveSmoothing());
  EXPECT_FALSE(filter->GetAlignBreathHolds());
  EXPECT_EQ(filter->GetSliceEnrichment(), Filter::SliceEnrichmentEnum::Off);
  EXPECT_EQ(filter->GetSliceInterpolation(), Filter::SliceInterpolationEnum::OpticalFlow);
  EXPECT_EQ(filter->GetNumberOfWorkUnits(), 1u);

  // The defaults are the filter's own.
  auto defaults = Filter::New();
  itk::DynamicSurfaceSettings().ApplyTo(defaults);
  auto untouched = Filter::New();
  EXPECT_EQ(defaults->GetSeededBloodPool(), untouched->GetSeededBloodPool());
  EXPECT_EQ(defaults->GetKernelRadius(), untouched->GetKernelRadius());
  EXPECT_EQ(defaults->GetTimeScale(), untouched->GetTimeScale());
  EXPECT_EQ(defaults->GetSplitDarkenedSlicesAlone(), untouched->GetSplitDarkenedSlicesAlone());
  EXPECT_EQ(defaults->GetSplitBrightenedSlicesHigher(), untouched->GetSplitBrightenedSlicesHigher());
  EXPECT_EQ(defaults->GetFollowInPlaneShading(), untouched->GetFollowInPlaneShading());
  EXPECT_EQ(defaults->GetAlignBreathHolds(), untouched->GetAlignBreathHolds());
  EXPECT_EQ(defaults->GetReferenceFrame(), untouched->GetReferenceFrame());
  EXPECT_EQ(defaults->GetTargetEdgeLength(), untouched->GetTargetEdgeLength());
  EXPECT_EQ(defaults->GetPeriodic(), untouched->GetPeriodic());
  EXPECT_EQ(defaults->GetTwoMeansMethod(), untouched->GetTwoMeansMethod());
  EXPECT_EQ(defaults->GetSliceEnrichment(), untouched->GetSliceEnrichment());
  EXPECT_EQ(defaults->GetSliceInterpolation(), untouched->GetSliceInterpolation());
  EXPECT_EQ(defaults->GetNumberOfWorkUnits(), untouched->GetNumberOfWorkUnits());
}

TEST(DynamicSurfaceSettings, AWordOutsideTheChoicesIsRefusedByName)
{
  const std::pair<std::string, std::string> cases[] = {
    { "enrichment", "enrichment takes auto, on or off; got 'maybe'" },
    { "interpolation", "interpolation takes linear or flow; got 'cubic'" },
  };
  for (const auto & [setting, message] : cases)
  {
    itk::DynamicSurfaceSettings settings;
    (setting == "enrichment" ? settings.enrichment : settings.interpolation) =
      setting == "enrichment" ? "maybe" : "cubic";
    EXPECT_THROW(settings.Check(), std::invalid_argument) << setting << ": Check() took a word outside the choices";
    auto filter = itk::DynamicSurfaceReconstructionFilter::New();
    try
    {
      settings.ApplyTo(filter);
      ADD_FAILURE() << setting << ": a word outside the choices was taken";
    }
    catch (const std::invalid_argument & e)
    {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
  itk::DynamicSurfaceSettings negative;
  negative.threads = -1;
  EXPECT_THROW(negative.ApplyTo(itk::DynamicSurfaceReconstructionFilter::New()), std::invalid_argument);
  EXPECT_THROW(negative.Check(), std::invalid_argument);
  EXPECT_NO_THROW(itk::DynamicSurfaceSettings().Check());
}
