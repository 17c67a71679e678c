/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// Any bytes as the program's command line: the words are the pieces between zero bytes. ParseCommandLine must
// either refuse them (std::invalid_argument, one line) or give options that keep its promises: finite numbers,
// whole counts, the box's lower corner first, known choices, an output folder and an input or --demo. Any other
// exception, a crash or a broken promise is a finding.
#include "DynamicSurfaceCommandLine.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace {
void
Promise(bool kept)
{
  if (!kept)
  {
    std::abort();
  }
}
} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  std::vector<std::string> words(1);
  for (std::size_t i = 0; i < size; ++i)
  {
    if (data[i] == 0)
    {
      words.emplace_back();
    }
    else
    {
      words.back().push_back(static_cast<char>(data[i]));
    }
  }
  if (words.back().empty())
  {
    words.pop_back();
  }
  try
  {
    const auto o = dynamic_surface::ParseCommandLine(words);
    if (o.help)
    {
      return 0;
    }
    Promise(!o.output.empty() && (o.demo || (!o.input.empty() && o.hasThreshold)));
    Promise(std::isfinite(o.threshold) && std::isfinite(o.kernelRadius) && std::isfinite(o.timeScale) &&
            std::isfinite(o.edgeLength));
    for (int d = 0; d < 3; ++d)
    {
      Promise(std::isfinite(o.box[d]) && std::isfinite(o.box[d + 3]) && o.box[d] <= o.box[d + 3]);
      Promise(std::isfinite(o.seed[d]));
    }
    Promise(o.referenceFrame >= 0 && o.threads >= 0);
    Promise(o.enrichment == "auto" || o.enrichment == "on" || o.enrichment == "off");
    Promise(o.interpolation == "linear" || o.interpolation == "flow");
    Promise(o.format.empty() || o.format == "vtk" || o.format == "obj");
    Promise(!(o.hasSeed && o.wholeBox));
  }
  catch (const std::invalid_argument & e)
  {
    Promise(std::string(e.what()).find('\n') == std::string::npos);
  }
  return 0;
}
