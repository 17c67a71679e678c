/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDicomCineSeriesReader_h
#define itkDicomCineSeriesReader_h

#include "itkImageSource.h"
#include "itkImage.h"

#include <string>
#include <vector>

namespace itk {
/** \class DicomCineSeriesReader
 * \brief Assembles a folder of 2-D DICOM images of a cine short-axis acquisition into one 4-D image.
 *
 * Slices are grouped by ImagePositionPatient and ordered along the slice normal (the cross product of
 * ImageOrientationPatient's row and column directions); within a slice, phases are ordered by
 * TriggerTime (then InstanceNumber). Trigger times differ between slices (each slice has its own breath
 * hold), so the phase index, not the trigger time, makes the time axis; its spacing is the mean trigger
 * interval in seconds. Direction cosines, pixel spacing and slice spacing come from the headers, so the
 * image lies in the patient's physical space (ITK's LPS).
 *
 * A folder that is not one cine stack gets an exception that says why: no DICOM files, images of
 * different sizes or orientations, slices with different numbers of phases (a missing phase), slice
 * positions that are not evenly spaced (a gap), a single slice or a single phase, a file without PixelSpacing or
 * with another pixel size, several series over the same slices (choose one with SetSeriesInstanceUID), and a
 * file cut short (DicomFileCompleteness, run before GDCM reads a file).
 * \ingroup DynamicSurface
 */
class DicomCineSeriesReader : public ImageSource<Image<float, 4>>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(DicomCineSeriesReader);

  using Self = DicomCineSeriesReader;
  using OutputImageType = Image<float, 4>;
  using Superclass = ImageSource<OutputImageType>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(DicomCineSeriesReader, ImageSource);

  /** The folder of DICOM files (every regular file in it is tried; non-DICOM files are skipped). */
  itkSetStringMacro(Directory);
  itkGetStringMacro(Directory);

  /** The SeriesInstanceUID (0020,000E) of the stack to read when the folder holds several series over the same
   * slices; empty (the default) reads every series, which must then hold different slices. */
  itkSetStringMacro(SeriesInstanceUID);
  itkGetStringMacro(SeriesInstanceUID);

  /** After Update(): the files of slice s (along the normal), phase p, as [s][p]. */
  const std::vector<std::vector<std::string>> &
  GetFileNames() const
  {
    return m_FileNames;
  }
  /** After Update(): the InstanceNumber (0020,0013) of each file, as [s][p]: what contour files (Sunnybrook's
   * IM-0001-NNNN-icontour-manual.txt) name their image by. */
  const std::vector<std::vector<long>> &
  GetInstanceNumbers() const
  {
    return m_InstanceNumbers;
  }

protected:
  DicomCineSeriesReader() = default;
  ~DicomCineSeriesReader() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;
  void
  GenerateOutputInformation() override;
  void
  GenerateData() override;
  void
  EnlargeOutputRequestedRegion(DataObject * output) override;

private:
  std::string                           m_Directory;
  std::string                           m_SeriesInstanceUID;
  std::vector<std::vector<std::string>> m_FileNames;
  std::vector<std::vector<long>>        m_InstanceNumbers;
};
} // end namespace itk

#endif
