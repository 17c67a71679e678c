/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkSlicePicture_h
#define itkSlicePicture_h

#include "itkImage.h"
#include "itkMeshSliceCut.h"

#include <string>
#include <vector>

namespace itk {
/** \class SlicePicture
 * \brief One slice of one frame as an SVG picture, in the image's own pixel grid, with curves drawn over it.
 *
 * The slice's pixels (columns to the right, rows downward, as stored) within a crop window are embedded as a PNG,
 * grey from Low to High and scaled by Zoom without smoothing; each curve (segments in continuous index, as
 * MeshSliceCut gives them) is drawn over it in its colour.
 * \ingroup DynamicSurface
 */
class SlicePicture
{
public:
  using ImageType = Image<float, 4>;
  using Segments = std::vector<MeshSliceCut::Segment>;

  struct Window
  {
    long   firstColumn, firstRow, lastColumn, lastRow;
    double low, high; // the grey range shown from black to white
    double zoom;      // picture pixels per image pixel
  };
  struct Curve
  {
    Segments      segments;
    unsigned char red, green, blue;
  };

  static std::string
  Draw(const ImageType *          image,
       unsigned int               frame,
       long                       slice,
       const Window &             window,
       const std::vector<Curve> & curves);
};
} // end namespace itk

#endif
