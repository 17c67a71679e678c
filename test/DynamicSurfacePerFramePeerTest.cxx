/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The per-frame peer that the program is measured against on the real studies (DynamicSurfacePerFramePeer.h):
// its surface lies where its mask says, in the image's physical space whatever the direction; its seed follows the
// bright voxels; on the phantom it finds the left ventricle's blood in every frame.
#include "DynamicSurfacePerFramePeer.h"
#include "DynamicSurfaceTestPhantom.h"

#include "itkImageRegionIteratorWithIndex.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {
using PerFramePeer::MaskType;

// A mask of 12 x 10 x 6 voxels whose region starts at index (3, -2, 5), as a box cut from a larger image does, with
// the block [first, last] set, on an oblique grid with anisotropic voxels.
MaskType::Pointer
ObliqueMaskWithBlock(const MaskType::IndexType & first, const MaskType::IndexType & last)
{
  auto               mask = MaskType::New();
  MaskType::SizeType size;
  size[0] = 12;
  size[1] = 10;
  size[2] = 6;
  const MaskType::IndexType start = { { 3, -2, 5 } };
  mask->SetRegions(MaskType::RegionType(start, size));
  mask->Allocate(true);
  const double spacing[3] = { 1.5, 1.25, 8.0 };
  mask->SetSpacing(spacing);
  MaskType::PointType origin;
  origin[0] = -20.0;
  origin[1] = 7.0;
  origin[2] = 3.0;
  mask->SetOrigin(origin);
  // A rotation by 30 degrees about z, then the slice axis flipped: a left-handed frame, as some scanners give.
  MaskType::DirectionType direction;
  direction.SetIdentity();
  const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
  direction[0][0] = c;
  direction[0][1] = -s;
  direction[1][0] = s;
  direction[1][1] = c;
  direction[2][2] = -1.0;
  mask->SetDirection(direction);
  for (itk::ImageRegionIteratorWithIndex<MaskType> it(mask, mask->GetBufferedRegion()); !it.IsAtEnd(); ++it)
  {
    bool inside = true;
    for (unsigned int d = 0; d < 3; ++d)
    {
      inside = inside && it.GetIndex()[d] >= first[d] && it.GetIndex()[d] <= last[d];
    }
    it.Set(inside ? 1 : 0);
  }
  return mask;
}
} // namespace

TEST(PerFramePeer, TheSurfaceOfAMaskLiesHalfAVoxelOutsideItsVoxelsInPhysicalSpace)
{
  // The block touches the region's last slice: the padding closes the surface there too.
  const MaskType::IndexType first = { { 5, 1, 6 } }, last = { { 11, 4, 10 } };
  const auto                mask = ObliqueMaskWithBlock(first, last);
  const auto                surface = PerFramePeer::MaskSurface(mask);
  ASSERT_GT(surface->GetNumberOfPolys(), 0);
  double lo[3] = { 1e9, 1e9, 1e9 }, hi[3] = { -1e9, -1e9, -1e9 };
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    double x[3];
    surface->GetPoint(p, x);
    MaskType::PointType physical;
    physical[0] = x[0];
    physical[1] = x[1];
    physical[2] = x[2];
    const auto index = mask->TransformPhysicalPointToContinuousIndex<double>(physical);
    for (unsigned int d = 0; d < 3; ++d)
    {
      lo[d] = std::min(lo[d], index[d]);
      hi[d] = std::max(hi[d], index[d]);
    }
  }
  // VTK keeps the points in single precision.
  for (unsigned int d = 0; d < 3; ++d)
  {
    EXPECT_NEAR(lo[d], first[d] - 0.5, 1e-4) << "axis " << d;
    EXPECT_NEAR(hi[d], last[d] + 0.5, 1e-4) << "axis " << d;
  }
  // Marching cubes cuts the block's edges and corners: its volume lies between the block's without its edge
  // prisms and the block's own.
  auto mass = vtkSmartPointer<vtkMassProperties>::New();
  mass->SetInputData(surface);
  mass->Update();
  const double voxel = 1.5 * 1.25 * 8.0;
  const double a = last[0] - first[0] + 1, b = last[1] - first[1] + 1, h = last[2] - first[2] + 1;
  EXPECT_LT(mass->GetVolume(), a * b * h * voxel);
  EXPECT_GT(mass->GetVolume(), (a - 1) * (b - 1) * (h - 1) * voxel);
}

TEST(PerFramePeer, TheSeedIsTheSetVoxelNearestTheCentreInMillimetres)
{
  // Two set voxels, 3 voxels from the centre along x (4.5 mm) and one slice from it along z (8 mm).
  const MaskType::IndexType none = { { 40, 40, 40 } };
  auto                      mask = ObliqueMaskWithBlock(none, none);
  const MaskType::IndexType centre = { { 8, 3, 7 } }, alongX = { { 11, 3, 7 } }, alongZ = { { 8, 3, 8 } };
  bool                      found = true;
  PerFramePeer::NearestSetVoxel(mask, centre, found);
  EXPECT_FALSE(found);
  mask->SetPixel(alongX, 1);
  mask->SetPixel(alongZ, 1);
  EXPECT_EQ(PerFramePeer::NearestSetVoxel(mask, centre, found), alongX);
  EXPECT_TRUE(found);
}

TEST(PerFramePeer, OnThePhantomItFollowsTheLeftVentricleThroughTheCycle)
{
  const auto          phantom = RenderedPhantom(96, 96, 16, 6, 2.0, 6.0);
  const auto          image = phantom->GetOutput();
  const auto          box = phantom->GetBloodPoolBoundingBox(4.0);
  const auto          region = box.ToImageRegion(image, 1);
  MaskType::IndexType lower, upper;
  for (unsigned int d = 0; d < 3; ++d)
  {
    lower[d] = region.GetIndex(d);
    upper[d] = region.GetIndex(d) + static_cast<long>(region.GetSize(d)) - 1;
  }
  const unsigned int es = phantom->GetEndSystolicFrame();
  const auto         cycle = PerFramePeer::WholeCycle(image, lower, upper, { 0, es });
  ASSERT_EQ(cycle.volumes.size(), 6u);
  for (unsigned int t = 0; t < 6; ++t)
  {
    const double truth = phantom->GetBloodPoolVolume(t) / 1000.0;
    std::cout << "frame " << t << ": peer " << cycle.volumes[t] << " ml, truth " << truth << " ml" << std::endl;
    // The phantom's blood is clean and its wall dark: the per-frame threshold takes the blood. Measured 3.5-5.3%
    // low (partial-volume voxels at the wall fall under the Otsu level, and marching cubes cuts the corners).
    EXPECT_NEAR(cycle.volumes[t], 0.955 * truth, 0.025 * truth) << "frame " << t;
  }
  // Where the surface lies: its extent in-plane is the true surface's, within a pixel, at ED and ES.
  for (const unsigned int t : { 0u, es })
  {
    const auto truth = phantom->GetEndocardialMesh(t);
    double     lo[2] = { 1e9, 1e9 }, hi[2] = { -1e9, -1e9 };
    for (auto p = truth->GetPoints()->Begin(); p != truth->GetPoints()->End(); ++p)
    {
      for (unsigned int d = 0; d < 2; ++d)
      {
        lo[d] = std::min(lo[d], p.Value()[d]);
        hi[d] = std::max(hi[d], p.Value()[d]);
      }
    }
    double bounds[6];
    cycle.surfaces.at(t)->GetBounds(bounds);
    for (unsigned int d = 0; d < 2; ++d)
    {
      EXPECT_NEAR(bounds[2 * d], lo[d], 2.0) << "frame " << t << ", axis " << d;
      EXPECT_NEAR(bounds[2 * d + 1], hi[d], 2.0) << "frame " << t << ", axis " << d;
    }
  }
  const double trueEf = 1.0 - phantom->GetBloodPoolVolume(es) / phantom->GetBloodPoolVolume(0);
  // Frames 2 and 3 hold the same true volume (the phantom's ES plateau): the peer's ES must be one of them.
  EXPECT_NEAR(phantom->GetBloodPoolVolume(static_cast<unsigned int>(cycle.endSystole)),
              phantom->GetBloodPoolVolume(es),
              1e-6 * phantom->GetBloodPoolVolume(es));
  EXPECT_NEAR(cycle.ejectionFraction, trueEf, 0.02);
}
