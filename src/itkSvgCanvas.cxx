/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkSvgCanvas.h"

#include <atomic>
#include <regex>
#include <sstream>

namespace itk {
namespace {
// VTK 9.1's SVG device puts a clip path and a transform on the same group, so the clip rectangle (meant in the
// picture's pixels) is read in the transformed coordinates, and a chart's plots are clipped away. The clip goes
// to an outer group, the transform to an inner one.
void
SeparateClipFromTransform(vtkXMLDataElement * element)
{
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
  {
    SeparateClipFromTransform(element->GetNestedElement(i));
  }
  const char * transform = element->GetAttribute("transform");
  if (transform == nullptr || element->GetAttribute("clip-path") == nullptr)
  {
    return;
  }
  auto inner = vtkSmartPointer<vtkXMLDataElement>::New();
  inner->SetName("g");
  inner->SetAttribute("transform", transform);
  // Its lines' widths are in the transformed units, uneven along the two axes: the page draws them even
  // (class "data": vector-effect non-scaling-stroke).
  inner->SetAttribute("class", "data");
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
  {
    inner->AddNestedElement(element->GetNestedElement(i));
  }
  element->RemoveAllNestedElements();
  element->RemoveAttribute("transform");
  element->AddNestedElement(inner);
}
} // namespace

SvgCanvas::SvgCanvas(int width, int height)
    : m_Width(width)
    , m_Height(height)
{
  m_Svg = vtkSmartPointer<vtkXMLDataElement>::New();
  m_Svg->SetName("svg");
  m_Svg->SetAttribute("xmlns", "http://www.w3.org/2000/svg");
  m_Svg->SetAttribute("xmlns:xlink", "http://www.w3.org/1999/xlink");
  m_Svg->SetIntAttribute("width", width);
  m_Svg->SetIntAttribute("height", height);
  m_Svg->SetAttribute("viewBox", ("0 0 " + std::to_string(width) + " " + std::to_string(height)).c_str());
  m_Definitions = vtkSmartPointer<vtkXMLDataElement>::New();
  m_Definitions->SetName("defs");
  m_Svg->AddNestedElement(m_Definitions);
  auto drawing = vtkSmartPointer<vtkXMLDataElement>::New();
  drawing->SetName("g");
  // The device gives fills where it means them; SVG's default would fill every polyline black.
  drawing->SetAttribute("fill", "none");
  m_Svg->AddNestedElement(drawing);

  // The device takes its size from a viewport. The base classes are enough: nothing here is rendered.
  m_Window = vtkSmartPointer<vtkRenderWindow>::New();
  m_Window->SetSize(width, height);
  m_Renderer = vtkSmartPointer<vtkRenderer>::New();
  m_Window->AddRenderer(m_Renderer);
  m_Device = vtkSmartPointer<vtkSVGContextDevice2D>::New();
  m_Device->SetSVGContext(drawing, m_Definitions);
  m_Device->SetTextAsPath(true); // the same glyphs in every browser, no font needed
  m_Device->Begin(m_Renderer);
  m_Context = vtkSmartPointer<vtkContext2D>::New();
  m_Context->Begin(m_Device);
}

vtkContextScene *
SvgCanvas::GetScene()
{
  if (m_Scene == nullptr)
  {
    m_Scene = vtkSmartPointer<vtkContextScene>::New();
    m_Scene->SetRenderer(m_Renderer);
    // The scene's geometry is otherwise set by a context actor while it renders; nothing renders here.
    m_Scene->SetGeometry(m_Width, m_Height);
  }
  return m_Scene;
}

std::string
SvgCanvas::Finish()
{
  if (m_Scene != nullptr)
  {
    m_Scene->Paint(m_Context);
  }
  m_Context->End();
  m_Device->End();
  m_Device->GenerateDefinitions();
  SeparateClipFromTransform(m_Svg);
  std::ostringstream text;
  m_Svg->PrintXML(text, vtkIndent());
  // The device numbers its images and clip paths from 1 in every document; pictures inlined in one HTML page share
  // one id space, so each canvas's ids get a prefix of their own.
  static std::atomic<unsigned long> canvases{ 0 };
  const std::string                 prefix = "c" + std::to_string(++canvases);
  return std::regex_replace(text.str(), std::regex("(id=\"|#)vtk"), "$1" + prefix + "vtk");
}
} // end namespace itk
