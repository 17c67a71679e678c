/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkSvgCanvas_h
#define itkSvgCanvas_h

#include <vtkContext2D.h>
#include <vtkContextScene.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSVGContextDevice2D.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>

#include <string>

namespace itk {
/** \class SvgCanvas
 * \brief A vtkContext2D that paints into an SVG document, with no display and no OpenGL.
 *
 * VTK's charts, lines, text (as paths) and images are painted through vtkSVGContextDevice2D; Debian's VTK 9.1
 * renders through X only, and vtkSVGExporter needs a rendered OpenGL context, so the device is driven directly
 * here. Embedded images become base64 PNG inside the SVG. Coordinates are the device's: pixels, y upward from
 * the bottom (ToDeviceY turns a picture's downward row into it).
 * \ingroup DynamicSurface
 */
class SvgCanvas
{
public:
  SvgCanvas(int width, int height);

  vtkContext2D *
  GetContext()
  {
    return m_Context;
  }
  /** A scene of the canvas's size, for VTK's charts; it is painted by Finish(). */
  vtkContextScene *
  GetScene();

  float
  ToDeviceY(double pictureRow) const
  {
    return static_cast<float>(m_Height - pictureRow);
  }

  /** Ends the painting; the <svg> element as text. Call once. */
  std::string
  Finish();

private:
  int                                    m_Width;
  int                                    m_Height;
  vtkSmartPointer<vtkXMLDataElement>     m_Svg;
  vtkSmartPointer<vtkXMLDataElement>     m_Definitions;
  vtkSmartPointer<vtkRenderWindow>       m_Window;
  vtkSmartPointer<vtkRenderer>           m_Renderer;
  vtkSmartPointer<vtkSVGContextDevice2D> m_Device;
  vtkSmartPointer<vtkContext2D>          m_Context;
  vtkSmartPointer<vtkContextScene>       m_Scene;
};
} // end namespace itk

#endif
