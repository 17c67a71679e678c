/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// Any bytes as an image file, the way the program reads one: the first byte picks the format (.mha, .nii,
// .nii.gz, .nrrd), then ITK reads the header, ImageFileCompleteness checks the length and ITK reads the pixels.
// Every failure must be an exception; a crash, a hang or an allocation past the fuzzer's limit is a finding.
#include "itkImage.h"
#include "itkImageFileCompleteness.h"
#include "itkImageFileReader.h"
#include "itkImageIOFactory.h"

#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  if (size < 1)
  {
    return 0;
  }
  static const char * extensions[] = { ".mha", ".nii", ".nii.gz", ".nrrd" };
  const std::string   file = "/tmp/dynamic-surface-fuzz-image-" + std::to_string(getpid()) + extensions[data[0] % 4];
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char *>(data + 1), size - 1);
  try
  {
    itk::ImageFileCompleteness::VerifyHeader(file);
    auto io = itk::ImageIOFactory::CreateImageIO(file.c_str(), itk::ImageIOFactory::IOFileModeEnum::ReadMode);
    if (io == nullptr)
    {
      return 0;
    }
    io->SetFileName(file);
    io->ReadImageInformation();
    if (io->GetNumberOfDimensions() != 4)
    {
      return 0;
    }
    itk::ImageFileCompleteness::Verify(file, io);
    // The program's own limit comes later (the box); here, keep within the fuzzer's memory.
    if (io->GetImageSizeInBytes() > (std::size_t{ 64 } << 20))
    {
      return 0;
    }
    auto reader = itk::ImageFileReader<itk::Image<float, 4>>::New();
    reader->SetFileName(file);
    reader->Update();
  }
  catch (const std::exception &)
  {
  }
  return 0;
}
