/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDicomFileCompleteness_h
#define itkDicomFileCompleteness_h

#include <string>

namespace itk {
/** \class DicomFileCompleteness
 * \brief Whether a DICOM file holds every data element it announces, its pixel data to the last byte.
 *
 * Debian's GDCM 3.0 aborts the process (a failed assertion) on some files cut short inside their header, and
 * reads a file cut inside its pixel data with a warning, the missing pixels zero. So the cine reader walks each
 * file's elements itself first, before GDCM sees it: the file meta group, then the data set in its transfer
 * syntax (explicit or implicit VR, little endian), into sequences and encapsulated pixel data, checking that
 * each element's value fits in the bytes left.
 *
 * Verify() returns false for a file that is not a DICOM Part 10 file ("DICM" after the 128-byte preamble) or
 * whose transfer syntax it cannot walk (big endian, deflated), leaving those to GDCM; true for a whole file;
 * and throws ExceptionObject naming the file, the element and the bytes missing for a file cut short or
 * without pixel data.
 *
 * \sa DicomCineSeriesReader, ImageFileCompleteness
 */
struct DicomFileCompleteness
{
  static bool
  Verify(const std::string & fileName);
};
} // namespace itk

#endif
