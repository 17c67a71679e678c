/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkVolumeCurveChart.h"
#include "itkSvgCanvas.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>

namespace itk {
namespace {
vtkSmartPointer<vtkTable>
FrameVolumeTable(const std::vector<double> & volumesMl, const std::vector<unsigned int> & frames)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  auto frame = vtkSmartPointer<vtkDoubleArray>::New();
  frame->SetName("frame");
  auto volume = vtkSmartPointer<vtkDoubleArray>::New();
  volume->SetName("volume (ml)");
  table->AddColumn(frame);
  table->AddColumn(volume);
  table->SetNumberOfRows(static_cast<vtkIdType>(frames.size()));
  for (std::size_t row = 0; row < frames.size(); ++row)
  {
    table->SetValue(static_cast<vtkIdType>(row), 0, static_cast<double>(frames[row]));
    table->SetValue(static_cast<vtkIdType>(row), 1, volumesMl[frames[row]]);
  }
  return table;
}
} // namespace

std::string
VolumeCurveChart::Draw(const std::vector<double> & volumesMl,
                       unsigned int                endDiastolicFrame,
                       unsigned int                endSystolicFrame,
                       int                         width,
                       int                         height)
{
  SvgCanvas canvas(width, height);
  auto      chart = vtkSmartPointer<vtkChartXY>::New();
  canvas.GetScene()->AddItem(chart);

  std::vector<unsigned int> all(volumesMl.size());
  for (unsigned int f = 0; f < all.size(); ++f)
  {
    all[f] = f;
  }
  auto      cycle = FrameVolumeTable(volumesMl, all);
  vtkPlot * curve = chart->AddPlot(vtkChart::LINE);
  curve->SetInputData(cycle, 0, 1);
  curve->SetColor(40, 40, 40, 255);
  curve->SetWidth(2.0f);
  curve->SetLabel("volume");
  // ED and ES as vertical lines from zero to the frame's volume: markers would be stretched by the plot's
  // uneven scaling in SVG.
  auto mark = [&](unsigned int frame, const char * label, unsigned char r, unsigned char g, unsigned char b) {
    auto line = FrameVolumeTable(volumesMl, { frame, frame });
    line->SetValue(0, 1, 0.0);
    vtkPlot * plot = chart->AddPlot(vtkChart::LINE);
    plot->SetInputData(line, 0, 1);
    plot->SetColor(r, g, b, 255);
    plot->SetLabel(label);
  };
  mark(endDiastolicFrame, "end-diastole", 200, 30, 30);
  mark(endSystolicFrame, "end-systole", 30, 80, 200);

  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("frame");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("volume (ml)");
  // The volume axis from zero: the stroke volume is then seen against the whole volume.
  const double largest = *std::max_element(volumesMl.begin(), volumesMl.end());
  chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(0.0, largest > 0.0 ? 1.1 * largest : 1.0);
  chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
  // Half a frame beyond the first and last, so that a mark on either is not hidden by the volume axis.
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(-0.5, static_cast<double>(volumesMl.size()) - 0.5);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::BOTTOM);
  return canvas.Finish();
}
} // end namespace itk
