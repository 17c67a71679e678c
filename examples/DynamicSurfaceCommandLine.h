/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The dynamic-surface program's command line: its flags, their help text, and the checks that need no image
// (a number where one is due, whole numbers for counts, one box, the lower corner first, known choices). What
// needs the image (a box inside it, a threshold below its range) is checked by the program and the filter.
// Free of ITK (itkDynamicSurfaceSettings.h includes none of it), so that the argument fuzzer
// (fuzz/CommandLineFuzzer.cxx) builds it alone.
#ifndef DynamicSurfaceCommandLine_h
#define DynamicSurfaceCommandLine_h

#include "itkDynamicSurfaceSettings.h"

#include <string>
#include <vector>

namespace dynamic_surface {

// The reconstruction's settings (the flags --whole-box to --threads) are itk::DynamicSurfaceSettings', which Python
// fills from its keywords: one place sets them on the filter.
struct CommandLineOptions : itk::DynamicSurfaceSettings
{
  bool        help{ false }; // -h or --help anywhere: print CommandLineUsage(), do nothing else
  std::string input;
  std::string output;
  bool        autoThreshold{ false };
  bool        hasThreshold{ false };
  double      threshold{ 0.0 };
  bool        hasBox{ false };
  bool        boxInIndices{ false };
  double      box[6]{ 0, 0, 0, 0, 0, 0 };
  bool        hasSeed{ false };
  bool        seedInIndices{ false };
  double      seed[3]{ 0, 0, 0 };
  std::string format; // empty, vtk or obj
  std::string series;
  bool        overwrite{ false };
  bool        quiet{ false };
  bool        noReport{ false };
  bool        reportEveryFrame{ false };
  // --reference-labels FRAME PATH (repeatable): an expert's label image of a frame, drawn in the report.
  std::vector<std::pair<int, std::string>> referenceLabels;
  int                                      referenceLabel{ -1 }; // --reference-label N; -1: the image's only label
  std::string reference; // --reference PATH: a contour folder (Sunnybrook's way) or a 4-D label image
  bool        demo{ false };
};

/** The text of --help. */
const char *
CommandLineUsage();

/** The options of the words after the program's name. Throws std::invalid_argument, its message one line that
 * names the flag, what it takes and what it got. */
CommandLineOptions
ParseCommandLine(const std::vector<std::string> & words);

} // namespace dynamic_surface

#endif
