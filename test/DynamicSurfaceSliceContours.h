/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceSliceContours_h
#define DynamicSurfaceSliceContours_h
// Comparing a mesh with an expert's drawing in one image plane: the mesh's cut by the plane, and a PNG of the image
// with both drawn over it; the distances and Dice are itk::SliceOutlines' (the report's too). Shared by the
// real-data accuracy tests (Sunnybrook, ACDC).
#include "itkExtractImageFilter.h"
#include "itkImage.h"
#include "itkImageFileWriter.h"
#include "itkMeshSliceCut.h"
#include "itkSliceOutlines.h"
#include "itkMinimumMaximumImageCalculator.h"
#include "itkRGBPixel.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace SliceContours {
using itk::SliceOutlines::AreaOverlap;
using itk::SliceOutlines::DistanceToSegments;
using itk::SliceOutlines::InsideSegments;
using itk::SliceOutlines::LabelBoundary;
using itk::SliceOutlines::MeanDistance;
using itk::SliceOutlines::Overlap;
using itk::SliceOutlines::Point2;
using itk::SliceOutlines::Polygon;
using itk::SliceOutlines::PolygonArea;
using itk::SliceOutlines::PolygonSegments;
using itk::SliceOutlines::Segment;

// An image plane: physical origin (pixel 0, 0), in-plane axes u (columns) and v (rows), normal, pixel size.
// In-plane coordinates are mm along u and v from the origin.
struct SlicePlane
{
  std::array<double, 3> origin, u, v, normal;
  double                spacing[2];

  // The plane of slice k of an image whose first three axes are space.
  template <typename TImage>
  static SlicePlane
  OfImageSlice(const TImage * image, long k)
  {
    typename TImage::IndexType index;
    index.Fill(0);
    index[2] = k;
    typename TImage::PointType p;
    image->TransformIndexToPhysicalPoint(index, p);
    SlicePlane plane;
    for (unsigned int d = 0; d < 3; ++d)
    {
      plane.origin[d] = p[d];
      plane.u[d] = image->GetDirection()[d][0];
      plane.v[d] = image->GetDirection()[d][1];
      plane.normal[d] = image->GetDirection()[d][2];
    }
    plane.spacing[0] = image->GetSpacing()[0];
    plane.spacing[1] = image->GetSpacing()[1];
    return plane;
  }
  Point2
  ToPlane(const double p[3]) const
  {
    double a = 0.0, b = 0.0;
    for (unsigned int d = 0; d < 3; ++d)
    {
      a += (p[d] - origin[d]) * u[d];
      b += (p[d] - origin[d]) * v[d];
    }
    return { a, b };
  }
};

// The mesh's cut by the plane, as in-plane segments (closed loops; itk::MeshSliceCut, from pixel indices to mm).
inline std::vector<Segment>
CutMesh(vtkPolyData * mesh, const SlicePlane & plane)
{
  std::array<double, 9> direction;
  for (unsigned int d = 0; d < 3; ++d)
  {
    direction[3 * d + 0] = plane.u[d];
    direction[3 * d + 1] = plane.v[d];
    direction[3 * d + 2] = plane.normal[d];
  }
  auto segments =
    itk::MeshSliceCut::Compute(plane.origin, { plane.spacing[0], plane.spacing[1], 1.0 }, direction, 0, mesh);
  for (auto & segment : segments)
  {
    for (auto & p : segment)
    {
      p = { p[0] * plane.spacing[0], p[1] * plane.spacing[1] };
    }
  }
  return segments;
}

// The same, for a mesh file (VTK XML polydata, as the program writes its frames).
inline std::vector<Segment>
CutMesh(const std::filesystem::path & meshFile, const SlicePlane & plane)
{
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(meshFile.string().c_str());
  reader->Update();
  return CutMesh(reader->GetOutput(), plane);
}

// A picture of one slice: the image's grey values (its own pixel grid, scaled up by `zoom`, window of the given
// grey range), the expert's segments in green and the mesh's cut in red, over the region of `around` grown by
// 15 mm. Written as PNG.
template <typename TSliceImage>
void
WriteOverlay(const std::filesystem::path & file,
             const TSliceImage *           slice,
             double                        low,
             double                        high,
             const std::vector<Segment> &  expert,
             const std::vector<Segment> &  cut,
             unsigned int                  zoom = 4)
{
  using RGB = itk::RGBPixel<unsigned char>;
  using PictureType = itk::Image<RGB, 2>;
  const double sx = slice->GetSpacing()[0], sy = slice->GetSpacing()[1];
  double       lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (const auto * set : { &expert, &cut })
  {
    for (const auto & s : *set)
    {
      for (const auto & p : s)
      {
        lo[0] = std::min(lo[0], p[0]), hi[0] = std::max(hi[0], p[0]);
        lo[1] = std::min(lo[1], p[1]), hi[1] = std::max(hi[1], p[1]);
      }
    }
  }
  const auto size = slice->GetLargestPossibleRegion().GetSize();
  const long i0 = std::max(0L, static_cast<long>(std::floor((lo[0] - 15.0) / sx)));
  const long j0 = std::max(0L, static_cast<long>(std::floor((lo[1] - 15.0) / sy)));
  const long i1 = std::min(static_cast<long>(size[0]) - 1, static_cast<long>(std::ceil((hi[0] + 15.0) / sx)));
  const long j1 = std::min(static_cast<long>(size[1]) - 1, static_cast<long>(std::ceil((hi[1] + 15.0) / sy)));
  auto       picture = PictureType::New();
  picture->SetRegions(PictureType::SizeType{
    { static_cast<itk::SizeValueType>((i1 - i0 + 1) * zoom), static_cast<itk::SizeValueType>((j1 - j0 + 1) * zoom) } });
  picture->Allocate();
  for (long j = j0; j <= j1; ++j)
  {
    for (long i = i0; i <= i1; ++i)
    {
      typename TSliceImage::IndexType index;
      index.Fill(0);
      index[0] = i;
      index[1] = j;
      const double g = std::clamp((slice->GetPixel(index) - low) / (high - low), 0.0, 1.0);
      const auto   grey = static_cast<unsigned char>(255.0 * g);
      RGB          c;
      c.Fill(grey);
      for (unsigned int b = 0; b < zoom; ++b)
      {
        for (unsigned int a = 0; a < zoom; ++a)
        {
          picture->SetPixel({ { static_cast<long>((i - i0) * zoom + a), static_cast<long>((j - j0) * zoom + b) } }, c);
        }
      }
    }
  }
  // Pixel centre (i, j) is at in-plane mm (i * sx, j * sy); picture pixel (x, y) covers image pixel x / zoom.
  auto draw = [&](const std::vector<Segment> & segments, unsigned char r, unsigned char g, unsigned char b) {
    RGB colour;
    colour[0] = r, colour[1] = g, colour[2] = b;
    for (const auto & s : segments)
    {
      const double length = std::hypot(s[1][0] - s[0][0], s[1][1] - s[0][1]);
      const int    samples = 1 + static_cast<int>(length / (0.25 * std::min(sx, sy) / zoom * 4.0) * zoom);
      for (int k = 0; k <= samples; ++k)
      {
        const double t = static_cast<double>(k) / samples;
        const double x = ((s[0][0] + t * (s[1][0] - s[0][0])) / sx - i0 + 0.5) * zoom;
        const double y = ((s[0][1] + t * (s[1][1] - s[0][1])) / sy - j0 + 0.5) * zoom;
        const long   px = static_cast<long>(std::floor(x)), py = static_cast<long>(std::floor(y));
        if (px >= 0 && py >= 0 && px < static_cast<long>(picture->GetLargestPossibleRegion().GetSize(0)) &&
            py < static_cast<long>(picture->GetLargestPossibleRegion().GetSize(1)))
        {
          picture->SetPixel({ { px, py } }, colour);
        }
      }
    }
  };
  draw(expert, 40, 220, 40);
  draw(cut, 240, 40, 40);
  auto writer = itk::ImageFileWriter<PictureType>::New();
  writer->SetFileName(file.string());
  writer->SetInput(picture);
  writer->Update();
}
// Slice k of frame `frame` as a 2-D image.
inline itk::Image<float, 2>::Pointer
Slice(const itk::Image<float, 4> * image, long k, long frame)
{
  auto region = image->GetLargestPossibleRegion();
  region.SetIndex(2, k);
  region.SetSize(2, 0);
  region.SetIndex(3, frame);
  region.SetSize(3, 0);
  auto extract = itk::ExtractImageFilter<itk::Image<float, 4>, itk::Image<float, 2>>::New();
  extract->SetInput(image);
  extract->SetExtractionRegion(region);
  extract->SetDirectionCollapseToSubmatrix();
  extract->Update();
  return extract->GetOutput();
}

// DIR/<study>/<name>: slice k of `frame`, windowed from 0 to 80% of its brightest pixel, the experts' outline in
// green and the other in red (SliceContours::WriteOverlay).
inline void
WriteSlicePicture(const std::filesystem::path &               file,
                  const itk::Image<float, 4> *                image,
                  long                                        k,
                  long                                        frame,
                  const std::vector<SliceContours::Segment> & expert,
                  const std::vector<SliceContours::Segment> & other)
{
  const auto slice = Slice(image, k, frame);
  auto       range = itk::MinimumMaximumImageCalculator<itk::Image<float, 2>>::New();
  range->SetImage(slice);
  range->ComputeMaximum();
  std::filesystem::create_directories(file.parent_path());
  SliceContours::WriteOverlay(file, slice.GetPointer(), 0.0, 0.8 * range->GetMaximum(), expert, other);
}

} // namespace SliceContours

#endif
