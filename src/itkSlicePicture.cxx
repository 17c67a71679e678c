/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkSlicePicture.h"
#include "itkSvgCanvas.h"

#include <vtkImageData.h>
#include <vtkPen.h>

#include <algorithm>
#include <cmath>

namespace itk {
std::string
SlicePicture::Draw(const ImageType *          image,
                   unsigned int               frame,
                   long                       slice,
                   const Window &             window,
                   const std::vector<Curve> & curves)
{
  const long columns = window.lastColumn - window.firstColumn + 1;
  const long rows = window.lastRow - window.firstRow + 1;
  const int  width = static_cast<int>(std::lround(columns * window.zoom));
  const int  height = static_cast<int>(std::lround(rows * window.zoom));

  // vtkImageData's first row is drawn at the bottom: the slice's last row goes first, so the picture shows the
  // rows downward as they are stored.
  auto pixels = vtkSmartPointer<vtkImageData>::New();
  pixels->SetDimensions(static_cast<int>(columns), static_cast<int>(rows), 1);
  pixels->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  const double range = window.high > window.low ? window.high - window.low : 1.0;
  for (long r = 0; r < rows; ++r)
  {
    for (long c = 0; c < columns; ++c)
    {
      const ImageType::IndexType index{ { window.firstColumn + c, window.lastRow - r, slice, frame } };
      const double               grey = std::clamp((image->GetPixel(index) - window.low) / range, 0.0, 1.0);
      auto * rgb = static_cast<unsigned char *>(pixels->GetScalarPointer(static_cast<int>(c), static_cast<int>(r), 0));
      rgb[0] = rgb[1] = rgb[2] = static_cast<unsigned char>(std::lround(255.0 * grey));
    }
  }
  SvgCanvas      canvas(width, height);
  vtkContext2D * context = canvas.GetContext();
  context->DrawImage(0.0f, 0.0f, static_cast<float>(window.zoom), pixels);

  // Pixel (firstColumn, firstRow)'s centre is half a zoomed pixel from the picture's top-left corner.
  for (const auto & curve : curves)
  {
    std::vector<float> ends;
    ends.reserve(4 * curve.segments.size());
    for (const auto & segment : curve.segments)
    {
      for (const auto & p : segment)
      {
        ends.push_back(static_cast<float>((p[0] - window.firstColumn + 0.5) * window.zoom));
        ends.push_back(canvas.ToDeviceY((p[1] - window.firstRow + 0.5) * window.zoom));
      }
    }
    context->GetPen()->SetColor(curve.red, curve.green, curve.blue);
    context->GetPen()->SetWidth(1.5f);
    if (!ends.empty())
    {
      context->DrawLines(ends.data(), static_cast<int>(ends.size() / 2));
    }
  }
  return canvas.Finish();
}
} // end namespace itk
