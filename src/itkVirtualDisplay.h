/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkVirtualDisplay_h
#define itkVirtualDisplay_h

#include <string>
#include <sys/types.h>

namespace itk {
/** \class VirtualDisplay
 * \brief An X display for VTK's off-screen OpenGL rendering: a private Xvfb, else $DISPLAY's.
 *
 * Debian's VTK 9.1 renders 3-D only through X (vtkXOpenGLRenderWindow; no EGL, no OSMesa). An Xvfb server is
 * started for the object's lifetime (`Xvfb -displayfd`, so it chooses a free display number itself) and stopped by
 * the destructor: the same software renderer on a laptop, a server or a batch job, and nothing sent over a remote
 * user's X connection. Without Xvfb, $DISPLAY is used if it opens. GetDisplay() is null when neither works;
 * GetProblem() then says why.
 * \ingroup DynamicSurface
 */
class VirtualDisplay
{
public:
  VirtualDisplay();
  ~VirtualDisplay();
  VirtualDisplay(const VirtualDisplay &) = delete;
  VirtualDisplay &
  operator=(const VirtualDisplay &) = delete;

  /** The X Display (as VTK's SetDisplayId takes it), or null. */
  void *
  GetDisplay() const
  {
    return m_Display;
  }
  const std::string &
  GetProblem() const
  {
    return m_Problem;
  }

private:
  void
  StartServer();

  void *      m_Display{ nullptr };
  pid_t       m_Server{ -1 };
  std::string m_Problem;
};
} // end namespace itk

#endif
