/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// WriteFuzzSeeds IMAGE_CORPUS DICOM_CORPUS ARGUMENT_CORPUS: small valid inputs for the fuzzers to start from. An
// image seed's first byte is the format ImageFileFuzzer writes it as; an argument seed is a command line's words,
// each ended by a zero byte (CommandLineFuzzer).
#include "itkGDCMImageIO.h"
#include "itkImage.h"
#include "itkImageFileWriter.h"
#include "itkMetaDataObject.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace fs = std::filesystem;

int
main(int argc, char * argv[])
{
  if (argc != 4)
  {
    return 2;
  }
  const fs::path images(argv[1]), dicom(argv[2]), arguments(argv[3]);
  fs::create_directories(images);
  fs::create_directories(dicom);
  fs::create_directories(arguments);
  const char * const lines[] = {
    "study/dicom -o out --threshold 60 --bbox -40 -30 -50 40 50 40",
    "image.nii.gz -o out --threshold auto --bbox-index 28 39 0 74 92 6 --seed-index 50 60 3.5",
    "image.mha -o out --threshold 12.5 --seed 1 -2 3 --kernel-radius 2 --time-scale 3 --reference-frame 4",
    "image.mha -o out --threshold auto --edge-length 3 --enrichment off --interpolation flow --lloyd --threads 2",
    "dicom -o out --threshold auto --series 1.2.3 --format obj --overwrite --quiet --not-periodic --whole-box",
    "--demo -o out",
    "--help",
  };
  int count = 0;
  for (const char * line : lines)
  {
    std::string words(line);
    std::replace(words.begin(), words.end(), ' ', '\0');
    std::ofstream(arguments / ("seed-" + std::to_string(count++)), std::ios::binary) << words << '\0';
  }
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
