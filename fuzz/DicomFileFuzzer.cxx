/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// Any bytes as a DICOM file: DicomFileCompleteness either accepts them, declines them (not Part 10) or throws
// ExceptionObject; it never reads out of bounds, loops or crashes. (Walked bytes that it accepts are then
// GDCM's; GDCM itself is not fuzzed here.)
#include "itkDicomFileCompleteness.h"
#include "itkMacro.h"

#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  static const std::string file = "/tmp/dynamic-surface-fuzz-dicom-" + std::to_string(getpid()) + ".dcm";
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char *>(data), size);
  try
  {
    itk::DicomFileCompleteness::Verify(file);
  }
  catch (const itk::ExceptionObject &)
  {
  }
  return 0;
}
