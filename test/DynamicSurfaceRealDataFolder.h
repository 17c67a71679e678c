/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceRealDataFolder_h
#define DynamicSurfaceRealDataFolder_h

#include <cstdlib>
#include <filesystem>

/** The folder that holds the real studies (acdc/, sunnybrook/, in ../shared/data's layout): the environment's
 * DYNAMIC_SURFACE_DATA_DIR where it is set and not empty, else the one CMake's DYNAMIC_SURFACE_DATA_DIR gave at
 * build time. The override lets one build score other studies laid out the same way (another cohort, or a study
 * made from one of these with other noise or pixels) with the same tests and benchmarks. */
inline std::filesystem::path
RealDataFolder()
{
  const char * given = std::getenv("DYNAMIC_SURFACE_DATA_DIR");
  return (given != nullptr && *given != '\0') ? std::filesystem::path(given)
                                              : std::filesystem::path(DYNAMIC_SURFACE_DATA_DIR);
}

#endif
