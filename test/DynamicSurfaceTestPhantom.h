/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceTestPhantom_h
#define DynamicSurfaceTestPhantom_h

#include "itkCardiacPhantomImageSource.h"

/** A rendered phantom of the given size (columns, rows, slices, frames) and spacings (mm), with the
 * default noise, bias and anatomy: the tests' smaller or coarser variants of the default acquisition. */
inline itk::CardiacPhantomImageSource::Pointer
RenderedPhantom(unsigned int columns,
                unsigned int rows,
                unsigned int slices,
                unsigned int frames,
                double       pixelSpacing = 1.67,
                double       sliceSpacing = 5.0)
{
  auto                                     phantom = itk::CardiacPhantomImageSource::New();
  itk::CardiacPhantomImageSource::SizeType size;
  size[0] = columns;
  size[1] = rows;
  size[2] = slices;
  size[3] = frames;
  phantom->SetSize(size);
  phantom->SetPixelSpacing(pixelSpacing);
  phantom->SetSliceSpacing(sliceSpacing);
  phantom->Update();
  return phantom;
}

#endif
