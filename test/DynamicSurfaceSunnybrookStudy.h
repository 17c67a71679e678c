/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceSunnybrookStudy_h
#define DynamicSurfaceSunnybrookStudy_h
// One Sunnybrook study of ../shared/data/sunnybrook as the real-data tests use it: its DICOM folder, the experts'
// endocardial contours (each with its image plane and the program's frame), and the box a user would draw.
#include "itkDicomCineSeriesReader.h"
#include "itkImage.h"
#include "itkImageFileReader.h"

#include "DynamicSurfaceSliceContours.h"
#include "DynamicSurfaceRealDataFolder.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace SunnybrookStudy {
inline std::filesystem::path
Folder(const std::string & name)
{
  return RealDataFolder() / "sunnybrook" / name;
}

// The study's 4-D cine image (x, y, z, t), read from its DICOM folder.
inline itk::Image<float, 4>::Pointer
ReadImage(const std::string & name)
{
  auto reader = itk::DicomCineSeriesReader::New();
  reader->SetDirectory((Folder(name) / "dicom").string());
  reader->Update();
  return reader->GetOutput();
}

// A contoured image's plane, read from its DICOM file.
inline SliceContours::SlicePlane
ReadPlane(const std::filesystem::path & file)
{
  using ImageType = itk::Image<float, 3>;
  auto reader = itk::ImageFileReader<ImageType>::New();
  reader->SetFileName(file.string());
  reader->UpdateOutputInformation();
  return SliceContours::SlicePlane::OfImageSlice(reader->GetOutput(), 0);
}

// The expert contour: "x y" per line, pixel coordinates (column, row), to in-plane mm.
inline SliceContours::Polygon
ReadContour(const std::filesystem::path & file, const SliceContours::SlicePlane & plane)
{
  SliceContours::Polygon contour;
  std::ifstream          in(file);
  double                 x, y;
  while (in >> x >> y)
  {
    contour.push_back({ x * plane.spacing[0], y * plane.spacing[1] });
  }
  return contour;
}

// One expert endocardial contour: contour NNNN was drawn on instance NNNN, slice (NNNN - 1) / 20 in acquisition
// order, phase (NNNN - 1) % 20; the program's frames are the phases.
struct Contour
{
  int                       instance{ 0 };
  int                       phase{ 0 };
  SliceContours::SlicePlane plane;
  SliceContours::Polygon    points; // in-plane mm

  // A point of the contour in physical space (mm).
  itk::Point<double, 3>
  Physical(const SliceContours::Point2 & p) const
  {
    itk::Point<double, 3> x;
    for (unsigned int d = 0; d < 3; ++d)
    {
      x[d] = plane.origin[d] + p[0] * plane.u[d] + p[1] * plane.v[d];
    }
    return x;
  }
};

// Every inner (endocardial) contour of the study, in instance order; empty when the data is absent.
inline std::vector<Contour>
Contours(const std::string & name)
{
  std::vector<Contour> contours;
  const auto           folder = Folder(name) / "contours" / "i-contours";
  if (!std::filesystem::is_directory(folder))
  {
    return contours;
  }
  for (const auto & entry : std::filesystem::directory_iterator(folder))
  {
    std::smatch match;
    const auto  file = entry.path().filename().string();
    if (std::regex_match(file, match, std::regex("IM-0001-(\\d{4})-icontour-manual\\.txt")))
    {
      Contour c;
      c.instance = std::stoi(match[1]);
      c.phase = (c.instance - 1) % 20;
      c.plane = ReadPlane(Folder(name) / "dicom" / (std::to_string(c.instance) + ".dcm"));
      c.points = ReadContour(entry.path(), c.plane);
      contours.push_back(std::move(c));
    }
  }
  std::sort(
    contours.begin(), contours.end(), [](const Contour & a, const Contour & b) { return a.instance < b.instance; });
  return contours;
}

// The box a user would draw: the contours' extent in the image's voxels and `margin` mm more on each side
// (along z as well), lower and upper voxel indices.
template <typename TImage>
void
BoxIndices(const TImage * image, const std::vector<Contour> & contours, double margin, double lower[3], double upper[3])
{
  for (unsigned int d = 0; d < 3; ++d)
  {
    lower[d] = 1e300;
    upper[d] = -1e300;
  }
  for (const auto & c : contours)
  {
    for (const auto & p : c.points)
    {
      typename TImage::PointType x;
      x.Fill(image->GetOrigin()[TImage::ImageDimension - 1]);
      const auto q = c.Physical(p);
      for (unsigned int d = 0; d < 3; ++d)
      {
        x[d] = q[d];
      }
      const auto index = image->template TransformPhysicalPointToContinuousIndex<double>(x);
      for (unsigned int d = 0; d < 3; ++d)
      {
        const double m = margin / image->GetSpacing()[d];
        lower[d] = std::min(lower[d], std::floor(index[d] - m));
        upper[d] = std::max(upper[d], std::ceil(index[d] + m));
      }
    }
  }
}

// The image's slice (z index) that holds a contour.
template <typename TImage>
long
SliceIndex(const TImage * image, const Contour & c)
{
  typename TImage::PointType origin;
  origin.Fill(image->GetOrigin()[TImage::ImageDimension - 1]);
  for (unsigned int d = 0; d < 3; ++d)
  {
    origin[d] = c.plane.origin[d];
  }
  return std::lround(image->template TransformPhysicalPointToContinuousIndex<double>(origin)[2]);
}

// A picture to look at: the contour's slice of the 4-D image at its phase, the expert's contour (green) and
// `outline` (red: the pool's outline, or the mesh's cut) over it, written to `file`.
inline void
WritePicture(const std::filesystem::path &               file,
             const itk::Image<float, 4> *                image,
             const Contour &                             c,
             const std::vector<SliceContours::Segment> & outline)
{
  SliceContours::WriteSlicePicture(
    file, image, SliceIndex(image, c), c.phase, SliceContours::PolygonSegments(c.points), outline);
}

// The same box as --bbox-index takes it, moved by moveI voxels along i.
template <typename TImage>
std::string
BoxArgument(const TImage * image, const std::vector<Contour> & contours, double margin, double moveI = 0.0)
{
  double lower[3], upper[3];
  BoxIndices(image, contours, margin, lower, upper);
  std::ostringstream box;
  box << "--bbox-index " << lower[0] + moveI << " " << lower[1] << " " << lower[2] << " " << upper[0] + moveI << " "
      << upper[1] << " " << upper[2];
  return box.str();
}
} // namespace SunnybrookStudy

#endif
