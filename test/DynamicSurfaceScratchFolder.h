/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceScratchFolder_h
#define DynamicSurfaceScratchFolder_h

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

/** This test process's own folder under the system's temporary directory (created on first use, named with the
 * process id, so that tests run in parallel by ctest do not meet), removed with everything in it when the process
 * ends. Tests write their files under it, so a run leaves nothing behind in /tmp. */
inline std::filesystem::path
ProcessScratchFolder()
{
  struct RemovedAtExit
  {
    std::filesystem::path path;
    ~RemovedAtExit()
    {
      std::error_code ignored; // at exit, a folder that cannot be removed is not worth a crash
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const RemovedAtExit folder{ std::filesystem::temp_directory_path() /
                                     ("dynamic-surface-test-" + std::to_string(getpid())) };
  std::filesystem::create_directories(folder.path);
  return folder.path;
}

#endif
