/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkVirtualDisplay.h"

#include <X11/Xlib.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char ** environ;

namespace itk {
namespace {
// The display number Xvfb writes to the pipe once it listens ("99\n"); empty after 10 s or at the pipe's end.
std::string
ReadDisplayNumber(int fd)
{
  std::string number;
  pollfd      wait{ fd, POLLIN, 0 };
  while (poll(&wait, 1, 10000) > 0)
  {
    char      c = 0;
    const int got = static_cast<int>(read(fd, &c, 1));
    if (got <= 0 || c == '\n')
    {
      break;
    }
    number += c;
  }
  return number;
}
} // namespace

VirtualDisplay::VirtualDisplay()
{
  this->StartServer();
  if (m_Display != nullptr)
  {
    return;
  }
  // No Xvfb: the user's display, if there is one (rendering through it is slower, and needs its GLX).
  const char * name = std::getenv("DISPLAY");
  if (name != nullptr && *name != '\0')
  {
    m_Display = XOpenDisplay(name);
    if (m_Display != nullptr)
    {
      m_Problem.clear();
    }
  }
}

void
VirtualDisplay::StartServer()
{
  int ends[2];
  if (pipe(ends) != 0)
  {
    m_Problem = "no X display, and no pipe to start Xvfb";
    return;
  }
  fcntl(ends[0], F_SETFD, FD_CLOEXEC);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const std::string fd = std::to_string(ends[1]);
  // -terminate: the server ends when its one client, this process, disconnects, even when the process is killed;
  // -nolisten unix: only the abstract socket, so nothing is left in /tmp/.X11-unix either.
  const char * arguments[] = { "Xvfb",      "-displayfd", fd.c_str(),  "-screen", "0",          "1280x1024x24",
                               "-nolisten", "tcp",        "-nolisten", "unix",    "-terminate", nullptr };
  pid_t        server = -1;
  const int spawned = posix_spawnp(&server, "Xvfb", &actions, nullptr, const_cast<char * const *>(arguments), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(ends[1]);
  const std::string number = spawned == 0 ? ReadDisplayNumber(ends[0]) : "";
  close(ends[0]);
  if (!number.empty())
  {
    m_Server = server;
    m_Display = XOpenDisplay((":" + number).c_str());
  }
  if (m_Display == nullptr)
  {
    m_Problem =
      spawned != 0 ? "no X display, and Xvfb is not installed (Debian's xvfb)" : "no X display, and Xvfb did not start";
    if (spawned == 0)
    {
      kill(server, SIGTERM);
      waitpid(server, nullptr, 0);
      m_Server = -1;
    }
  }
}

VirtualDisplay::~VirtualDisplay()
{
  if (m_Display != nullptr)
  {
    XCloseDisplay(static_cast<Display *>(m_Display));
  }
  if (m_Server > 0)
  {
    kill(m_Server, SIGTERM);
    waitpid(m_Server, nullptr, 0);
  }
}
} // end namespace itk
