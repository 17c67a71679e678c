/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The DICOM cine assembly on the real Sunnybrook studies in ../shared/data (skipped where absent).
#include "itkDicomCineSeriesReader.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace {
fs::path
Study(const std::string & name)
{
  return fs::path(DYNAMIC_SURFACE_DATA_DIR) / "sunnybrook" / name / "dicom";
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
}

INSTANTIATE_TEST_SUITE_P(Studies,
                         DicomCineSeriesReaderOnSunnybrook,
                         ::testing::Values(std::make_pair(std::string("SC-HF-I-1"), 12u),
                                           std::make_pair(std::string("SC-HF-I-2"), 13u)));

TEST(DicomCineSeriesReader, AFolderWithoutDicomIsRefused)
{
  const fs::path folder = fs::temp_directory_path() / ("dicom-reader-test-" + std::to_string(getpid()));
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
