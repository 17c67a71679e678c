/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDynamicSurfaceSettings_h
#define itkDynamicSurfaceSettings_h

#include <string>
#include <vector>

namespace itk {
class DynamicSurfaceReconstructionFilter;

/** \class DynamicSurfaceSettings
 * \brief The composite's settings as its front ends take them (the program's flags, Python's keywords), in plain
 * numbers and words, set on a DynamicSurfaceReconstructionFilter in one place (ApplyTo), so that the program and
 * Python cannot drift apart.
 *
 * Free of ITK's headers, so that the program's command-line parser, and its fuzzer, can hold it. A kernel radius,
 * time scale or edge length of 0 is the filter's automatic value; 0 threads is ITK's default. The input, the box, the
 * seed and the step threshold are not settings: each front end has its own ways to give them.
 * \ingroup DynamicSurface
 */
struct DynamicSurfaceSettings
{
  bool        wholeBox{ false }; // the whole box's votes instead of the seeded blood pool's
  double      kernelRadius{ 0.0 };
  double      timeScale{ 0.0 };
  int         referenceFrame{ 0 };
  double      edgeLength{ 0.0 };
  bool        periodic{ true };
  bool        lloyd{ false };     // Lloyd's 2-means instead of the exact one
  bool        oneSplit{ false };  // one grey-value split for the whole box, darkened, brightened and shaded slices too
  bool        keepNoise{ false }; // the image as given, however noisy (no NoiseAdaptiveSmoothing)
  bool        keepSlicePositions{ false }; // the slices where they were acquired (no AlignBreathHolds)
  std::string enrichment{ "auto" };        // one of EnrichmentChoices()
  std::string interpolation{ "linear" };   // one of InterpolationChoices()
  int         threads{ 0 };

  /** auto, on, off (inline: the command-line parser uses them without the library). */
  static const std::vector<std::string> &
  EnrichmentChoices()
  {
    static const std::vector<std::string> choices = { "auto", "on", "off" };
    return choices;
  }
  /** linear, flow. */
  static const std::vector<std::string> &
  InterpolationChoices()
  {
    static const std::vector<std::string> choices = { "linear", "flow" };
    return choices;
  }

  /** Raises std::invalid_argument, naming the setting and its choices, for a word that is not one of them or a
   * negative frame or thread count: a check a front end makes before it reads the image. The numbers' ranges are
   * the filter's to check. */
  void
  Check() const;

  /** Check(), then sets these on the filter. */
  void
  ApplyTo(DynamicSurfaceReconstructionFilter * filter) const;
};
} // end namespace itk

#endif
