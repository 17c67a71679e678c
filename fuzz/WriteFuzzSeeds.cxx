/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// WriteFuzzSeeds IMAGE_CORPUS DICOM_CORPUS: small valid inputs for the fuzzers to start from. An image seed's
// first byte is the format ImageFileFuzzer writes it as.
#include "itkGDCMImageIO.h"
#include "itkImage.h"
#include "itkImageFileWriter.h"
#include "itkMetaDataObject.h"

#include <filesystem>
#include <fstream>
#include <iterator>

namespace fs = std::filesystem;

int
main(int argc, char * argv[])
{
  if (argc != 3)
  {
    return 2;
  }
  const fs::path images(argv[1]), dicom(argv[2]);
  fs::create_directories(images);
  fs::create_directories(dicom);
  using ImageType = itk::Image<float, 4>;
  auto image = ImageType::New();
  image->SetRegions(ImageType::SizeType{ { 4, 3, 2, 2 } });
  image->Allocate();
  image->FillBuffer(7.0f);
  const char * extensions[] = { ".mha", ".nii", ".nii.gz", ".nrrd" };
  for (unsigned int format = 0; format < 4; ++format)
  {
    for (const bool compress : { false, true })
    {
      const fs::path file = images / ("seed" + std::to_string(compress) + extensions[format]);
      auto           writer = itk::ImageFileWriter<ImageType>::New();
      writer->SetInput(image);
      writer->SetFileName(file.string());
      writer->SetUseCompression(compress);
      writer->Update();
      std::ifstream     in(file, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::ofstream(images / ("seed-" + std::to_string(format) + "-" + std::to_string(compress)), std::ios::binary)
        << static_cast<char>(format) << bytes;
      fs::remove(file);
    }
  }
  using SliceType = itk::Image<signed short, 3>;
  auto slice = SliceType::New();
  slice->SetRegions(SliceType::SizeType{ { 8, 6, 1 } });
  slice->Allocate();
  slice->FillBuffer(100);
  auto & dictionary = slice->GetMetaDataDictionary();
  itk::EncapsulateMetaData<std::string>(dictionary, "0008|0016", "1.2.840.10008.5.1.4.1.1.4");
  itk::EncapsulateMetaData<std::string>(dictionary, "0008|0060", "MR");
  itk::EncapsulateMetaData<std::string>(dictionary, "0018|1060", "40");
  auto writer = itk::ImageFileWriter<SliceType>::New();
  writer->SetInput(slice);
  writer->SetImageIO(itk::GDCMImageIO::New());
  writer->SetFileName((dicom / "seed.dcm").string());
  writer->Update();
  return 0;
}
