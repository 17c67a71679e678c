/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// A file cut short is found in every format and encoding the program reads; a whole file passes.
#include "itkImageFileCompleteness.h"

#include "DynamicSurfaceScratchFolder.h"

#include "itkImage.h"
#include "itkImageFileWriter.h"
#include "itkImageIOFactory.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

namespace fs = std::filesystem;

namespace {
using ImageType = itk::Image<float, 4>;

fs::path
Scratch()
{
  return ProcessScratchFolder();
}

// Noise, so that compression cannot shrink the pixels to a few bytes.
ImageType::Pointer
NoisyImage()
{
  auto image = ImageType::New();
  image->SetRegions(ImageType::SizeType{ { 24, 20, 6, 5 } });
  image->Allocate();
  unsigned int state = 12345u;
  for (float * p = image->GetBufferPointer(); p != image->GetBufferPointer() + image->GetPixelContainer()->Size(); ++p)
  {
    state = state * 1664525u + 1013904223u;
    *p = static_cast<float>(state >> 16);
  }
  return image;
}

void
Write(const ImageType * image, const fs::path & file, bool compress)
{
  auto writer = itk::ImageFileWriter<ImageType>::New();
  writer->SetInput(image);
  writer->SetFileName(file.string());
  writer->SetUseCompression(compress);
  writer->Update();
}

itk::ImageFileCompleteness::Result
Verify(const fs::path & file)
{
  auto io = itk::ImageIOFactory::CreateImageIO(file.string().c_str(), itk::ImageIOFactory::IOFileModeEnum::ReadMode);
  EXPECT_NE(io, nullptr) << file;
  io->SetFileName(file.string());
  io->ReadImageInformation();
  return itk::ImageFileCompleteness::Verify(file.string(), io);
}

// The first `share` of a file's bytes, written beside it.
fs::path
CutShort(const fs::path & file, double share, const std::string & name)
{
  std::ifstream     in(file, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path    cut = file.parent_path() / name;
  std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * share));
  return cut;
}

struct Format
{
  std::string extension;
  bool        compress;
};
} // namespace

class ImageFileCompletenessFormats : public ::testing::TestWithParam<Format>
{
};

TEST_P(ImageFileCompletenessFormats, AWholeFilePassesAndOneCutShortIsAnError)
{
  const Format   format = GetParam();
  const auto     image = NoisyImage();
  const fs::path folder = Scratch();
  const fs::path whole = folder / ("whole" + std::string(format.compress ? "-z" : "") + format.extension);
  Write(image, whole, format.compress);
  const auto result = Verify(whole);
  EXPECT_TRUE(result.checked) << whole;
  EXPECT_EQ(result.expectedBytes, image->GetPixelContainer()->Size() * sizeof(float));
  EXPECT_GE(result.foundBytes, result.expectedBytes);

  for (const double share : { 0.9, 0.5 })
  {
    const auto cut = CutShort(whole, share, "cut" + std::string(format.compress ? "-z" : "") + format.extension);
    try
    {
      Verify(cut);
      ADD_FAILURE() << cut << " cut to " << share << " of its bytes passed";
    }
    catch (const itk::ExceptionObject & e)
    {
      EXPECT_NE(std::string(e.GetDescription()).find("is cut short"), std::string::npos) << e.GetDescription();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryFormatTheProgramReads,
                         ImageFileCompletenessFormats,
                         ::testing::Values(Format{ ".mha", false },
                                           Format{ ".mha", true },
                                           Format{ ".nii", false },
                                           Format{ ".nii.gz", true },
                                           Format{ ".nrrd", false },
                                           Format{ ".nrrd", true }),
                         [](const ::testing::TestParamInfo<Format> & info) {
                           std::string name = info.param.extension.substr(1) + (info.param.compress ? "_z" : "");
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

TEST(ImageFileCompleteness, AMetaImageHeaderWhoseDataFileIsShortOrMissing)
{
  const auto     image = NoisyImage();
  const fs::path folder = Scratch() / "mhd";
  fs::create_directories(folder);
  const fs::path header = folder / "split.mhd";
  Write(image, header, false);
  EXPECT_TRUE(Verify(header).checked);
  const fs::path raw = folder / "split.raw";
  ASSERT_TRUE(fs::exists(raw));
  fs::resize_file(raw, fs::file_size(raw) / 2);
  EXPECT_THROW(Verify(header), itk::ExceptionObject);
  fs::remove(raw);
  EXPECT_THROW(
    {
      auto io =
        itk::ImageIOFactory::CreateImageIO(header.string().c_str(), itk::ImageIOFactory::IOFileModeEnum::ReadMode);
      io->SetFileName(header.string());
      io->ReadImageInformation();
      itk::ImageFileCompleteness::Verify(header.string(), io);
    },
    itk::ExceptionObject);
}

TEST(ImageFileCompleteness, ANiftiHeaderWhosePixelOffsetIsNoByteOffsetIsAnError)
{
  // Found by ./run fuzz: vox_offset 7e31 (a float) was cast to a byte count, undefined behaviour.
  const auto     image = NoisyImage();
  const fs::path file = Scratch() / "offset.nii";
  Write(image, file, false);
  for (const float offset : { 7e31f, -5.0f, std::numeric_limits<float>::quiet_NaN() })
  {
    std::fstream bytes(file, std::ios::binary | std::ios::in | std::ios::out);
    bytes.seekp(108);
    bytes.write(reinterpret_cast<const char *>(&offset), sizeof(offset));
    bytes.close();
    try
    {
      itk::ImageFileCompleteness::VerifyLength(file.string(), 1000);
      ADD_FAILURE() << "vox_offset " << offset << " passed";
    }
    catch (const itk::ExceptionObject & e)
    {
      EXPECT_NE(std::string(e.GetDescription()).find("is no NIfTI image"), std::string::npos) << e.GetDescription();
    }
  }
}

TEST(ImageFileCompleteness, ANiftiHeaderWithANonFiniteOrientationIsRefusedBeforeItkReadsIt)
{
  // Found by ./run fuzz: ITK's NIfTI reader aborts the process (vnl's SVD asserts finite numbers) on such a file.
  const auto image = NoisyImage();
  for (const std::size_t at : { std::size_t{ 80 }, std::size_t{ 256 }, std::size_t{ 312 } }) // pixdim, quatern, srow
  {
    const fs::path file = Scratch() / ("orientation-" + std::to_string(at) + ".nii");
    Write(image, file, false);
    EXPECT_NO_THROW(itk::ImageFileCompleteness::VerifyHeader(file.string()));
    const float  nan = std::numeric_limits<float>::quiet_NaN();
    std::fstream bytes(file, std::ios::binary | std::ios::in | std::ios::out);
    bytes.seekp(static_cast<std::streamoff>(at));
    bytes.write(reinterpret_cast<const char *>(&nan), sizeof(nan));
    bytes.close();
    try
    {
      itk::ImageFileCompleteness::VerifyHeader(file.string());
      ADD_FAILURE() << "NaN at byte " << at << " passed";
    }
    catch (const itk::ExceptionObject & e)
    {
      EXPECT_NE(std::string(e.GetDescription()).find("orientation is not finite"), std::string::npos)
        << e.GetDescription();
    }
  }
}

TEST(ImageFileCompleteness, AMetaImageHeaderOutOfRangeIsRefusedBeforeItkReadsIt)
{
  // NDims = -4 made ITK's MetaIO loop for ever (found by ./run fuzz); a NaN or zero spacing was taken as it came.
  const auto     image = NoisyImage();
  const fs::path whole = Scratch() / "header.mha";
  Write(image, whole, false);
  EXPECT_NO_THROW(itk::ImageFileCompleteness::VerifyHeader(whole.string()));
  std::ifstream     in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const struct
  {
    std::string line, replacement, words;
  } cases[] = {
    { "NDims = 4", "NDims = -4", "NDims = -4; a MetaImage has 1 to 10 dimensions" },
    { "DimSize = 24 20 6 5", "DimSize = 24 20 6", "it takes NDims whole numbers" },
    { "DimSize = 24 20 6 5", "DimSize = 24 20 0 5", "it takes NDims whole numbers" },
    { "ElementSpacing = 1 1 1 1", "ElementSpacing = 1 nan 1 1", "finite spacings above 0" },
    { "ElementSpacing = 1 1 1 1", "ElementSpacing = 1 0 1 1", "finite spacings above 0" },
    { "Offset = 0 0 0 0", "Offset = 0 inf 0 0", "it takes NDims finite numbers" },
    // A key longer than MetaIO's buffers overflowed them (./run fuzz); a line without '=' is no header line.
    { "NDims = 4", "NDims = 4\n" + std::string(300, 'M') + " = 1", "not of the form 'Key = Value'" },
    { "NDims = 4", "NDims = 4\nBinaryDatElementByteOrderMS", "not of the form 'Key = Value'" },
    // The same without a readable NDims line (./run fuzz): MetaIO still read the long key.
    { "NDims = 4",
      "Objec=lementspacingNDims = 4\n" + std::string(300, 'X') + " = MET_FLOAT",
      "not of the form 'Key = Value'" },
    // A NUL byte in the header: MetaIO's parse looped for ever on one such (./run fuzz).
    { "NDims = 4", std::string("NDims = 4\n7\0x = 1", 17), "no text header ending in a readable" },
  };
  for (const auto & c : cases)
  {
    const auto at = bytes.find(c.line);
    ASSERT_NE(at, std::string::npos) << c.line;
    const fs::path file = Scratch() / "bad-header.mha";
    std::ofstream(file, std::ios::binary) << bytes.substr(0, at) << c.replacement << bytes.substr(at + c.line.size());
    try
    {
      itk::ImageFileCompleteness::VerifyHeader(file.string());
      ADD_FAILURE() << c.replacement << " passed";
    }
    catch (const itk::ExceptionObject & e)
    {
      EXPECT_NE(std::string(e.GetDescription()).find(c.words), std::string::npos) << e.GetDescription();
    }
  }
}

TEST(ImageFileCompleteness, ANiftiHeaderWithAWrongSizeFieldAndANaNMatrixIsRefused)
{
  // Found by ./run fuzz: sizeof_hdr 7516 (NIfTI's library reads the header anyway, by its magic) and a NaN in the
  // sform's second row; ITK's reader aborted on it.
  const auto     image = NoisyImage();
  const fs::path file = Scratch() / "sform.nii";
  Write(image, file, false);
  const std::int32_t size = 7516;
  const float        nan = std::numeric_limits<float>::quiet_NaN();
  std::fstream       bytes(file, std::ios::binary | std::ios::in | std::ios::out);
  bytes.seekp(0);
  bytes.write(reinterpret_cast<const char *>(&size), sizeof(size));
  bytes.seekp(296);
  bytes.write(reinterpret_cast<const char *>(&nan), sizeof(nan));
  bytes.close();
  EXPECT_THROW(itk::ImageFileCompleteness::VerifyHeader(file.string()), itk::ExceptionObject);
}

TEST(ImageFileCompleteness, AMetaImageWhosePixelsAreAListOfFilesIsRefused)
{
  // A pattern with a zero step ended the process with SIGFPE inside MetaIO (found by ./run fuzz).
  const auto     image = NoisyImage();
  const fs::path whole = Scratch() / "pattern.mha";
  Write(image, whole, false);
  std::ifstream     in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto        at = bytes.find("ElementDataFile = LOCAL");
  ASSERT_NE(at, std::string::npos);
  const fs::path file = Scratch() / "pattern.mhd";
  std::ofstream(file, std::ios::binary) << bytes.substr(0, at) << "ElementDataFile = slice%d.raw 1 0 0\n";
  try
  {
    itk::ImageFileCompleteness::VerifyLength(file.string(), 1000);
    ADD_FAILURE() << "a file pattern passed";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("keeps its pixels in a list of files"), std::string::npos)
      << e.GetDescription();
  }
}
