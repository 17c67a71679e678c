/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceProgramRun_h
#define DynamicSurfaceProgramRun_h

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

/** The exit status and the output (stdout and stderr) of one run of the command-line program. */
struct ProgramRun
{
  int         status;
  std::string output;
};

/** Runs build/bin/dynamic-surface with the arguments (a shell command line) and waits for it. */
// A shell command's exit status and its standard output (add 2>&1 for its errors too).
inline ProgramRun
ExecuteShell(const std::string & command)
{
  std::unique_ptr<FILE, int (*)(FILE *)> pipe(popen(command.c_str(), "r"), pclose);
  std::string                            text;
  std::array<char, 4096>                 buffer;
  while (fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr)
  {
    text += buffer.data();
  }
  const int status = pclose(pipe.release());
  return { WIFEXITED(status) ? WEXITSTATUS(status) : -1, text };
}

inline ProgramRun
ExecuteProgram(const std::string & arguments)
{
  return ExecuteShell(std::string(DYNAMIC_SURFACE_BINARY_DIR) + "/bin/dynamic-surface " + arguments + " 2>&1");
}

#endif
