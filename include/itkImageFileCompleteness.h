/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkImageFileCompleteness_h
#define itkImageFileCompleteness_h

#include "itkImageIOBase.h"

#include <cstdint>
#include <string>

namespace itk {
/** \class ImageFileCompleteness
 * \brief Whether an image file holds all the pixel data its header promises.
 *
 * ITK 5.2's MetaImage, NIfTI and NRRD readers read a file cut short (an interrupted copy or download) as an
 * image whose missing voxels are zero, with at most a line on stderr: its last slices or frames are black and
 * the program would measure them. Verify() reads the header itself (the readers keep the data offset private)
 * and compares the bytes after it, or the bytes a compressed stream inflates to, with the image's size.
 *
 * Checked: MetaImage (.mha, and .mhd with one data file; raw or zlib), NIfTI-1 and -2 (.nii, .nii.gz) and NRRD
 * (.nrrd, .nhdr with one data file; raw or gzip). Pixels kept in a list of files are refused (MetaIO divides by
 * a pattern's step unchecked). Other files and encodings (ASCII, bzip2) are not checked and Verify() says so in
 * its result. A compressed stream is inflated once more, about a second per
 * 300 MB of pixels.
 *
 * \sa DicomCineSeriesReader, which checks its files itself.
 */
struct ImageFileCompleteness
{
  struct Result
  {
    /** Whether this format and encoding could be checked; if not, the other fields are zero. */
    bool          checked{ false };
    std::uint64_t expectedBytes{ 0 };
    std::uint64_t foundBytes{ 0 };
  };

  /** Before ITK reads the header: throws ExceptionObject where a NIfTI header's spacing or orientation is not
   * finite (ITK 5.2's NIfTI reader aborts the process on it, in vnl's SVD), or a MetaImage header's NDims,
   * DimSize, spacing or origin is out of range (its reader loops for ever on a negative NDims); both found by
   * ./run fuzz. */
  static void
  VerifyHeader(const std::string & fileName);

  /** Throws ExceptionObject naming the file, the bytes its header promises and the bytes found when the file
   * is short (or its compressed stream ends early). `io` has read the file's information. */
  static Result
  Verify(const std::string & fileName, const ImageIOBase * io);

  /** The same for an image of `expectedBytes` bytes of pixel data. */
  static Result
  VerifyLength(const std::string & fileName, std::uint64_t expectedBytes);
};
} // namespace itk

#endif
