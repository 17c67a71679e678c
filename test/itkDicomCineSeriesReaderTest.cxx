/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The DICOM cine assembly on the real Sunnybrook studies in ../shared/data (skipped where absent).
#include "itkDicomCineSeriesReader.h"

#include "DynamicSurfaceScratchFolder.h"
#include "DynamicSurfaceRealDataFolder.h"

#include "itkGDCMImageIO.h"
#include "itkImageFileWriter.h"
#include "itkMetaDataObject.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

namespace fs = std::filesystem;

namespace {
fs::path
Study(const std::string & name)
{
  return RealDataFolder() / "sunnybrook" / name / "dicom";
}
} // namespace

class DicomCineSeriesReaderOnSunnybrook : public ::testing::TestWithParam<std::pair<std::string, unsigned int>>
{
};

TEST_P(DicomCineSeriesReaderOnSunnybrook, AssemblesSlicesAndPhasesWithTheirGeometry)
{
  const auto folder = Study(GetParam().first);
  if (!fs::is_directory(folder))
  {
    GTEST_SKIP() << "the Sunnybrook data is not at " << folder << "; skipped";
  }
  auto reader = itk::DicomCineSeriesReader::New();
  reader->SetDirectory(folder.string());
  reader->Update();
  const auto * image = reader->GetOutput();
  const auto   size = image->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[0], 256u);
  EXPECT_EQ(size[1], 256u);
  EXPECT_EQ(size[2], GetParam().second);
  EXPECT_EQ(size[3], 20u);
  EXPECT_NEAR(image->GetSpacing()[0], 1.37, 0.1);
  EXPECT_NEAR(image->GetSpacing()[2], 10.0, 0.5);
  EXPECT_GT(image->GetSpacing()[3], 0.01); // the mean trigger interval, in seconds
  EXPECT_LT(image->GetSpacing()[3], 0.1);
  // An orthonormal, right-handed direction: the slice normal is the cross product of row and column.
  const auto & direction = image->GetDirection();
  EXPECT_NEAR(vnl_determinant(direction.GetVnlMatrix()), 1.0, 1e-6);
  // Phases within a slice are ordered by trigger time; slices hold one file per phase.
  for (const auto & slice : reader->GetFileNames())
  {
    EXPECT_EQ(slice.size(), 20u);
  }
  EXPECT_EQ(reader->GetFileNames().size(), GetParam().second);
  // Each file's InstanceNumber beside its name (what contour files name their image by): Sunnybrook numbers the
  // files slice by slice, 20 phases each, from 1, so a slice's phases are 20 consecutive numbers.
  const auto & instances = reader->GetInstanceNumbers();
  ASSERT_EQ(instances.size(), reader->GetFileNames().size());
  std::set<long> all;
  for (const auto & slice : instances)
  {
    ASSERT_EQ(slice.size(), 20u);
    EXPECT_EQ((slice.front() - 1) % 20, 0) << slice.front();
    for (std::size_t p = 0; p < slice.size(); ++p)
    {
      EXPECT_EQ(slice[p], slice.front() + static_cast<long>(p));
      all.insert(slice[p]);
    }
  }
  EXPECT_EQ(all.size(), 20u * GetParam().second);
  EXPECT_EQ(*all.begin(), 1);
}

INSTANTIATE_TEST_SUITE_P(Studies,
                         DicomCineSeriesReaderOnSunnybrook,
                         ::testing::Values(std::make_pair(std::string("SC-HF-I-1"), 12u),
                                           std::make_pair(std::string("SC-HF-I-2"), 13u)));

TEST(DicomCineSeriesReader, AFolderWithoutDicomIsRefused)
{
  const fs::path folder = ProcessScratchFolder() / "empty";
  fs::create_directories(folder);
  auto reader = itk::DicomCineSeriesReader::New();
  reader->SetDirectory(folder.string());
  try
  {
    reader->Update();
    FAIL() << "an empty folder was accepted";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("no DICOM image"), std::string::npos) << e.GetDescription();
  }
  reader->SetDirectory((folder / "missing").string());
  EXPECT_THROW(reader->Update(), itk::ExceptionObject);
  fs::remove_all(folder);
}

namespace {
using SliceType = itk::Image<signed short, 3>;

struct CineStack
{
  std::string  series = "1.2.826.0.1.3680043.2.1125.1";
  unsigned int slices = 3;
  unsigned int phases = 4;
  double       pixel = 1.5;
  double       sliceSpacing = 8.0;
  // Each slice a series of its own (series + ".<slice>"), as some scanners write a cine stack.
  bool seriesPerSlice = false;
};

// A small cine stack written by ITK's GDCM writer: 16 x 12 pixels, slice s phase p filled with 100 s + p.
void
WriteCineStack(const fs::path & folder, const CineStack & stack, const std::string & prefix = "im")
{
  fs::create_directories(folder);
  for (unsigned int s = 0; s < stack.slices; ++s)
  {
    for (unsigned int p = 0; p < stack.phases; ++p)
    {
      auto slice = SliceType::New();
      slice->SetRegions(SliceType::SizeType{ { 16, 12, 1 } });
      slice->Allocate();
      slice->FillBuffer(static_cast<signed short>(100 * s + p));
      SliceType::SpacingType spacing;
      spacing[0] = spacing[1] = stack.pixel;
      spacing[2] = stack.sliceSpacing;
      slice->SetSpacing(spacing);
      SliceType::PointType origin;
      origin[0] = -10.0;
      origin[1] = 5.0;
      origin[2] = s * stack.sliceSpacing;
      slice->SetOrigin(origin);
      auto io = itk::GDCMImageIO::New();
      io->KeepOriginalUIDOn();
      auto &            dictionary = slice->GetMetaDataDictionary(); // the writer gives GDCM the image's dictionary
      const std::string series = stack.seriesPerSlice ? stack.series + "." + std::to_string(s + 1) : stack.series;
      // An MR image (GDCM writes no patient geometry into its default, a secondary capture).
      itk::EncapsulateMetaData<std::string>(dictionary, "0008|0016", "1.2.840.10008.5.1.4.1.1.4");
      itk::EncapsulateMetaData<std::string>(dictionary, "0008|0060", "MR");
      itk::EncapsulateMetaData<std::string>(dictionary, "0020|000e", series);
      itk::EncapsulateMetaData<std::string>(
        dictionary, "0008|0018", series + "." + std::to_string(prefix.size()) + std::to_string(s * 100 + p + 1));
      itk::EncapsulateMetaData<std::string>(dictionary, "0008|103e", "cine " + prefix);
      itk::EncapsulateMetaData<std::string>(dictionary, "0018|1060", std::to_string(40.0 * p));
      itk::EncapsulateMetaData<std::string>(dictionary, "0020|0013", std::to_string(p + 1));
      auto writer = itk::ImageFileWriter<SliceType>::New();
      writer->SetInput(slice);
      writer->SetImageIO(io);
      writer->SetFileName((folder / (prefix + "_" + std::to_string(s) + "_" + std::to_string(p) + ".dcm")).string());
      writer->Update();
    }
  }
}

fs::path
ScratchFolder(const std::string & name)
{
  const fs::path folder = ProcessScratchFolder() / name;
  fs::remove_all(folder);
  return folder;
}

// The reader's exception text for a folder, or "" when it read it.
std::string
Refusal(const fs::path & folder, const std::string & series = "")
{
  auto reader = itk::DicomCineSeriesReader::New();
  reader->SetDirectory(folder.string());
  reader->SetSeriesInstanceUID(series);
  try
  {
    reader->Update();
  }
  catch (const itk::ExceptionObject & e)
  {
    return e.GetDescription();
  }
  return "";
}

void
CutTo(const fs::path & file, std::uintmax_t bytes)
{
  fs::resize_file(file, bytes);
}
} // namespace

TEST(DicomCineSeriesReader, ASyntheticStackIsReadWithItsGeometry)
{
  const auto folder = ScratchFolder("stack");
  WriteCineStack(folder, CineStack{});
  auto reader = itk::DicomCineSeriesReader::New();
  reader->SetDirectory(folder.string());
  reader->Update();
  const auto image = reader->GetOutput();
  const auto size = image->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[0], 16u);
  EXPECT_EQ(size[1], 12u);
  EXPECT_EQ(size[2], 3u);
  EXPECT_EQ(size[3], 4u);
  EXPECT_NEAR(image->GetSpacing()[0], 1.5, 1e-6);
  EXPECT_NEAR(image->GetSpacing()[2], 8.0, 1e-6);
  EXPECT_NEAR(image->GetSpacing()[3], 0.04, 1e-6);
  EXPECT_EQ(image->GetPixel({ { 3, 3, 2, 1 } }), 201.0f);
}

TEST(DicomCineSeriesReader, TwoSeriesOverTheSameSlicesAreRefusedUnlessOneIsChosen)
{
  const auto folder = ScratchFolder("two-series");
  CineStack  first, second;
  second.series = "1.2.826.0.1.3680043.2.1125.2";
  WriteCineStack(folder, first, "a");
  WriteCineStack(folder, second, "b");
  const std::string refusal = Refusal(folder);
  EXPECT_NE(refusal.find("several series over the same slices"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find(second.series), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("--series"), std::string::npos) << refusal;
  EXPECT_EQ(Refusal(folder, second.series), "");
  EXPECT_NE(Refusal(folder, "9.9.9").find("belongs to the series '9.9.9'"), std::string::npos);
  // One series per slice is one stack.
  const auto perSlice = ScratchFolder("series-per-slice");
  CineStack  split;
  split.seriesPerSlice = true;
  WriteCineStack(perSlice, split);
  EXPECT_EQ(Refusal(perSlice), "");
}

TEST(DicomCineSeriesReader, AFileCutShortIsRefusedBeforeGdcmReadsIt)
{
  for (const std::uintmax_t bytes : { std::uintmax_t{ 100 }, std::uintmax_t{ 400 }, std::uintmax_t{ 0 } })
  {
    const auto folder = ScratchFolder("cut-" + std::to_string(bytes));
    WriteCineStack(folder, CineStack{});
    const fs::path file = folder / "im_1_2.dcm";
    // 0: half the pixel data gone.
    CutTo(file, bytes == 0 ? fs::file_size(file) - 16 * 12 : bytes);
    const std::string refusal = Refusal(folder);
    if (bytes == 100)
    {
      // No "DICM" left: not a DICOM file, skipped, and the stack misses a phase.
      EXPECT_NE(refusal.find("phases"), std::string::npos) << refusal;
    }
    else
    {
      EXPECT_NE(refusal.find("im_1_2.dcm' is cut short"), std::string::npos) << refusal;
    }
  }
}

TEST(DicomCineSeriesReader, PixelsOfAnotherSizeAreRefused)
{
  const auto folder = ScratchFolder("pixel-size");
  WriteCineStack(folder, CineStack{});
  CineStack other;
  other.pixel = 1.25;
  other.slices = 1;
  WriteCineStack(folder / "x", other, "z");
  for (const auto & entry : fs::directory_iterator(folder / "x"))
  {
    fs::rename(entry.path(), folder / entry.path().filename());
  }
  fs::remove(folder / "x");
  const std::string refusal = Refusal(folder);
  EXPECT_NE(refusal.find("one stack has one pixel size"), std::string::npos) << refusal;
}

TEST(DicomCineSeriesReader, AFileWithoutPixelSpacingIsRefusedNotReadAsOneMillimetre)
{
  const auto folder = ScratchFolder("no-pixel-spacing");
  WriteCineStack(folder, CineStack{});
  // Retag PixelSpacing (0028,0030) as (0028,0031), an element no reader knows: the file stays well formed.
  const fs::path    file = folder / "im_2_3.dcm";
  std::ifstream     in(file, std::ios::binary);
  std::string       bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string tag("\x28\x00\x30\x00", 4); // group, element (little endian; ITK writes implicit VR)
  const auto        at = bytes.find(tag);
  ASSERT_NE(at, std::string::npos);
  bytes[at + 2] = '\x31';
  in.close();
  std::ofstream(file, std::ios::binary) << bytes;
  const std::string refusal = Refusal(folder);
  EXPECT_NE(refusal.find("im_2_3.dcm' has no valid PixelSpacing (0028,0030)"), std::string::npos) << refusal;
}
