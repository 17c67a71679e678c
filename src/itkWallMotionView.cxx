/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkWallMotionView.h"
#include "itkMeshPolyDataBridge.h"
#include "itkVirtualDisplay.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkLookupTable.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace itk {
namespace {
vtkSmartPointer<vtkActor>
MeshActor(vtkPolyData * mesh)
{
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(mesh);
  normals->SplittingOff();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(normals->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkTextActor>
Title(const std::string & text)
{
  auto title = vtkSmartPointer<vtkTextActor>::New();
  title->SetInput(text.c_str());
  title->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  title->GetTextProperty()->SetFontSize(16);
  title->SetPosition(10, 10);
  return title;
}
} // namespace

WallMotionView::Picture
WallMotionView::Render(const DynamicSurfaceResult & result, int width, int height)
{
  Picture        picture;
  VirtualDisplay display;
  if (display.GetDisplay() == nullptr)
  {
    picture.problem = display.GetProblem();
    return picture;
  }
  const auto * edMesh = result.meshes[result.endDiastolicFrame].GetPointer();
  const auto * esMesh = result.meshes[result.endSystolicFrame].GetPointer();

  // Each end-systolic vertex's way from its end-diastolic place (NaN: made after end-diastole).
  const auto start = PointsByVertexId(edMesh);
  auto       esPolyData = TriangleMeshToPolyData(esMesh);
  auto       displacement = vtkSmartPointer<vtkDoubleArray>::New();
  displacement->SetName("displacement_mm");
  std::vector<double> known;
  for (auto it = esMesh->GetPoints()->Begin(); it != esMesh->GetPoints()->End(); ++it)
  {
    const auto   found = start.find(PersistentVertexId(esMesh, it.Index()));
    const double way =
      found == start.end() ? std::numeric_limits<double>::quiet_NaN() : it.Value().EuclideanDistanceTo(found->second);
    displacement->InsertNextValue(way);
    if (std::isfinite(way))
    {
      known.push_back(way);
    }
  }
  // The vertices made after ED take the mean of their known neighbours', ring by ring inward: an estimate for a
  // few small patches, said in the caption, rather than holes in the picture.
  std::vector<std::vector<vtkIdType>> neighbours(static_cast<std::size_t>(esPolyData->GetNumberOfPoints()));
  auto                                ids = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType c = 0; c < esPolyData->GetNumberOfCells(); ++c)
  {
    esPolyData->GetCellPoints(c, ids);
    for (vtkIdType a = 0; a < ids->GetNumberOfIds(); ++a)
    {
      for (vtkIdType b = 0; b < ids->GetNumberOfIds(); ++b)
      {
        if (a != b)
        {
          neighbours[static_cast<std::size_t>(ids->GetId(a))].push_back(ids->GetId(b));
        }
      }
    }
  }
  for (bool filled = true; filled;)
  {
    filled = false;
    std::vector<std::pair<vtkIdType, double>> ring;
    for (vtkIdType v = 0; v < displacement->GetNumberOfTuples(); ++v)
    {
      if (std::isfinite(displacement->GetValue(v)))
      {
        continue;
      }
      double sum = 0.0, count = 0.0;
      for (const auto n : neighbours[static_cast<std::size_t>(v)])
      {
        if (std::isfinite(displacement->GetValue(n)))
        {
          sum += displacement->GetValue(n);
          count += 1.0;
        }
      }
      if (count > 0.0)
      {
        ring.emplace_back(v, sum / count);
      }
    }
    for (const auto & [v, value] : ring)
    {
      displacement->SetValue(v, value);
      filled = true;
    }
  }
  esPolyData->GetPointData()->SetScalars(displacement);
  picture.unmatchedShare =
    esMesh->GetNumberOfPoints() > 0 ? 1.0 - static_cast<double>(known.size()) / esMesh->GetNumberOfPoints() : 0.0;
  if (!known.empty())
  {
    auto at = known.begin() + static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(known.size() - 1));
    std::nth_element(known.begin(), at, known.end());
    picture.largestDisplacement = std::max(*at, 1.0);
  }

  auto colours = vtkSmartPointer<vtkLookupTable>::New();
  colours->SetTableRange(0.0, picture.largestDisplacement);
  colours->SetHueRange(0.667, 0.0); // blue (still) to red (moved most)
  colours->SetNanColor(0.6, 0.6, 0.6, 1.0);
  colours->Build();

  auto edActor = MeshActor(TriangleMeshToPolyData(edMesh));
  edActor->GetProperty()->SetColor(0.85, 0.75, 0.55);
  auto esActor = MeshActor(esPolyData);
  esActor->GetMapper()->SetLookupTable(colours);
  esActor->GetMapper()->SetScalarRange(0.0, picture.largestDisplacement);
  esActor->GetMapper()->ScalarVisibilityOn();

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetDisplayId(display.GetDisplay());
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  auto left = vtkSmartPointer<vtkRenderer>::New();
  auto right = vtkSmartPointer<vtkRenderer>::New();
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  for (auto * renderer : { left.GetPointer(), right.GetPointer() })
  {
    renderer->SetBackground(1.0, 1.0, 1.0);
    window->AddRenderer(renderer);
  }
  left->AddActor(edActor);
  left->AddActor2D(Title("end-diastole, frame " + std::to_string(result.endDiastolicFrame)));
  right->AddActor(esActor);
  right->AddActor2D(Title("end-systole, frame " + std::to_string(result.endSystolicFrame) + ": way from ED (mm)"));
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(colours);
  bar->SetNumberOfLabels(5);
  bar->SetWidth(0.12);
  bar->SetHeight(0.7);
  bar->SetPosition(0.86, 0.15);
  bar->UnconstrainedFontSizeOn();
  bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
  bar->GetLabelTextProperty()->SetFontSize(14);
  bar->GetLabelTextProperty()->BoldOff();
  bar->GetLabelTextProperty()->ItalicOff();
  bar->GetLabelTextProperty()->ShadowOff();
  bar->SetLabelFormat("%.0f");
  right->AddActor2D(bar);

  // Both seen from the same side, across the slice axis: the image's row axis is the viewing direction, the slice
  // axis points down (the first slice at the top).
  const auto & direction = result.image->GetDirection();
  double       bounds[6];
  edActor->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]),
                             0.5 * (bounds[2] + bounds[3]),
                             0.5 * (bounds[4] + bounds[5]) };
  auto         camera = left->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(
    centre[0] - 400.0 * direction[0][1], centre[1] - 400.0 * direction[1][1], centre[2] - 400.0 * direction[2][1]);
  camera->SetViewUp(-direction[0][2], -direction[1][2], -direction[2][2]);
  left->ResetCamera();
  right->SetActiveCamera(camera);

  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->Update();
  auto png = vtkSmartPointer<vtkPNGWriter>::New();
  png->SetInputConnection(grab->GetOutputPort());
  png->WriteToMemoryOn();
  png->Write();
  vtkUnsignedCharArray * bytes = png->GetResult();
  picture.png.assign(reinterpret_cast<const char *>(bytes->GetPointer(0)),
                     static_cast<std::size_t>(bytes->GetNumberOfTuples()));
  window->Finalize(); // before the display closes
  return picture;
}
} // end namespace itk
