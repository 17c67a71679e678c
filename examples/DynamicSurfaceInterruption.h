/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The program's answer to SIGINT, SIGTERM and SIGHUP: its unfinished output folder is removed, the user is
// told, and the process ends by the same signal (so a shell or a workflow engine sees it was interrupted).
// A signal handler may do almost nothing (no allocation, no file-system library): it writes the signal's number
// to a pipe, and a thread waiting on the pipe does the work. SIGKILL cannot be caught: the result writer removes
// what such a run left the next time (DynamicSurfaceResultWriter::GetRemovedPartialFolders).
#ifndef DynamicSurfaceInterruption_h
#define DynamicSurfaceInterruption_h

#include "itkDynamicSurfaceResultWriter.h"

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <unistd.h>

namespace dynamic_surface {
inline int interruptionPipe[2] = { -1, -1 };

extern "C" inline void
OnInterruption(int signal)
{
  const unsigned char            number = static_cast<unsigned char>(signal);
  [[maybe_unused]] const ssize_t written = write(interruptionPipe[1], &number, 1);
}

/** From here on, an interruption removes the unfinished folder this process writes for `outputDirectory`. */
inline void
CleanUpOnInterruption(const std::string & outputDirectory)
{
  namespace fs = std::filesystem;
  if (pipe(interruptionPipe) != 0)
  {
    return; // no pipe, no cleanup: the next run removes what is left
  }
  std::thread([outputDirectory]() {
    // The signal may be delivered to this very thread, interrupting its read (EINTR): read again, the handler
    // has written the number by then. Returning here instead would leave the program running on, uninterrupted.
    unsigned char number = 0;
    ssize_t       got = -1;
    do
    {
      got = read(interruptionPipe[0], &number, 1);
    } while (got < 0 && errno == EINTR);
    if (got != 1)
    {
      return;
    }
    const fs::path    target = fs::absolute(fs::path(outputDirectory)).lexically_normal();
    const std::string prefix = itk::DynamicSurfaceResultWriter::PartialFolderPrefix(outputDirectory);
    std::string       removed;
    std::error_code   error;
    for (const auto & entry : fs::directory_iterator(target.parent_path(), error))
    {
      if (entry.path().filename().string().compare(0, prefix.size(), prefix) == 0)
      {
        fs::remove_all(entry.path(), error);
        removed = entry.path().string();
      }
    }
    std::cerr << "dynamic-surface: interrupted (signal " << static_cast<int>(number) << ")"
              << (removed.empty() ? std::string() : "; removed the unfinished " + removed) << std::endl;
    std::signal(number, SIG_DFL);
    std::raise(number);
  }).detach();
  struct sigaction action = {};
  action.sa_handler = OnInterruption;
  action.sa_flags = SA_RESTART;
  sigemptyset(&action.sa_mask);
  for (const int signal : { SIGINT, SIGTERM, SIGHUP })
  {
    sigaction(signal, &action, nullptr);
  }
}
} // namespace dynamic_surface

#endif
