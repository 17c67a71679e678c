/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkMeshSliceCut.h"

#include <vtkCutter.h>
#include <vtkIdList.h>
#include <vtkPlane.h>
#include <vtkSmartPointer.h>

namespace itk {
std::vector<MeshSliceCut::Segment>
MeshSliceCut::Compute(const std::array<double, 3> & origin,
                      const std::array<double, 3> & spacing,
                      const std::array<double, 9> & direction,
                      long                          slice,
                      vtkPolyData *                 mesh)
{
  // Physical point of index (0, 0, slice), and the slice axis as the plane's normal.
  double planeOrigin[3], normal[3];
  for (unsigned int d = 0; d < 3; ++d)
  {
    planeOrigin[d] = origin[d] + direction[3 * d + 2] * spacing[2] * static_cast<double>(slice);
    normal[d] = direction[3 * d + 2];
  }
  auto plane = vtkSmartPointer<vtkPlane>::New();
  plane->SetOrigin(planeOrigin);
  plane->SetNormal(normal);
  auto cutter = vtkSmartPointer<vtkCutter>::New();
  cutter->SetInputData(mesh);
  cutter->SetCutFunction(plane);
  cutter->Update();
  vtkPolyData * cut = cutter->GetOutput();

  // The direction's columns are orthonormal: a point's index along an axis is its offset projected on that axis.
  auto toIndex = [&](const double p[3]) {
    Point2 index{ 0.0, 0.0 };
    for (unsigned int axis = 0; axis < 2; ++axis)
    {
      double along = 0.0;
      for (unsigned int d = 0; d < 3; ++d)
      {
        along += (p[d] - origin[d]) * direction[3 * d + axis];
      }
      index[axis] = along / spacing[axis];
    }
    return index;
  };
  std::vector<Segment> segments;
  auto                 ids = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType c = 0; c < cut->GetNumberOfCells(); ++c)
  {
    cut->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k)
    {
      double a[3], b[3];
      cut->GetPoint(ids->GetId(k), a);
      cut->GetPoint(ids->GetId(k + 1), b);
      segments.push_back({ toIndex(a), toIndex(b) });
    }
  }
  return segments;
}
} // end namespace itk
