/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkMeshSliceCut_h
#define itkMeshSliceCut_h

#include "itkImage.h"

#include <vtkPolyData.h>

#include <array>
#include <vector>

namespace itk {
/** \class MeshSliceCut
 * \brief A surface mesh cut by the plane of one image slice, in that slice's pixel grid.
 *
 * The plane goes through the centres of slice k's pixels (the image's third axis); vtkCutter cuts the mesh, and
 * each segment's ends are given as continuous indices (column, row) of the image, so the cut can be drawn over the
 * slice's pixels as they are stored. The image's first three axes must be space; a fourth (time) is ignored.
 * \ingroup DynamicSurface
 */
class MeshSliceCut
{
public:
  using Point2 = std::array<double, 2>;
  using Segment = std::array<Point2, 2>;

  template <typename TImage>
  static std::vector<Segment>
  Compute(const TImage * image, long slice, vtkPolyData * mesh)
  {
    std::array<double, 9> direction;
    std::array<double, 3> origin, spacing;
    for (unsigned int row = 0; row < 3; ++row)
    {
      origin[row] = image->GetOrigin()[row];
      spacing[row] = image->GetSpacing()[row];
      for (unsigned int column = 0; column < 3; ++column)
      {
        direction[3 * row + column] = image->GetDirection()[row][column];
      }
    }
    return Compute(origin, spacing, direction, slice, mesh);
  }

  /** The same from the image's geometry: origin and spacing of the three space axes, the direction matrix row by
   * row (its columns are the axes). */
  static std::vector<Segment>
  Compute(const std::array<double, 3> & origin,
          const std::array<double, 3> & spacing,
          const std::array<double, 9> & direction,
          long                          slice,
          vtkPolyData *                 mesh);
};
} // end namespace itk

#endif
