/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkWallMotionView_h
#define itkWallMotionView_h

#include "itkDynamicSurfaceResult.h"

#include <string>

namespace itk {
/** \class WallMotionView
 * \brief The end-diastolic and end-systolic meshes in 3-D, the latter coloured by each vertex's displacement from
 * end-diastole (mm, with a colour bar), as a PNG rendered off screen by VTK.
 *
 * The displacement follows each vertex by its persistent identifier: the correspondence tracking gives. Vertices
 * made after end-diastole (edge splits) have no end-diastolic place: they take the mean of their neighbours'
 * (Picture::unmatchedShare says how many). Both meshes are seen from the
 * same side, across the slice axis, the stack's first slice at the top. Rendering needs an X display
 * (VirtualDisplay); without one Render() returns no picture and says why.
 * \ingroup DynamicSurface
 */
class WallMotionView
{
public:
  struct Picture
  {
    std::string png;                        // the PNG file's bytes; empty when it could not be rendered
    std::string problem;                    // why not
    double      largestDisplacement{ 0.0 }; // mm, the colour bar's top (the 98th percentile)
    double      unmatchedShare{ 0.0 };      // of the end-systolic vertices, those without an end-diastolic place
  };

  static Picture
  Render(const DynamicSurfaceResult & result, int width, int height);
};
} // end namespace itk

#endif
