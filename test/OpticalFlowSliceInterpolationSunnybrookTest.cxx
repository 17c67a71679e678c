/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// Slice enrichment on real cine MRI (../shared/data/sunnybrook, skipped where absent): every inner slice
// is rebuilt from its two neighbours, 20 mm apart, by optical flow and by linear interpolation, and
// compared with the real slice in the central half of the field of view (where the heart is): RMSE, and
// sharpness, the mean gradient magnitude of the rebuilt slice on the real slice's edge pixels (its top
// tenth of gradient magnitude).
#include "itkDicomCineSeriesReader.h"
#include "itkOpticalFlowSliceInterpolationImageFilter.h"

#include "DynamicSurfaceSliceTestHelpers.h"
#include "DynamicSurfaceRealDataFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <vector>

namespace fs = std::filesystem;

namespace {
using ImageType = itk::Image<float, 4>;
using FilterType = itk::OpticalFlowSliceInterpolationImageFilter<ImageType>;
using Interpolation = itk::OpticalFlowSliceInterpolationImageFilterEnums::Interpolation;

struct SliceScores
{
  double rmse{ 0.0 };
  double sharpness{ 0.0 };
};

// Scores of `rebuilt` (an image of the same grid as `real`) on slice z of `real`, all frames.
SliceScores
Score(const ImageType *                                           real,
      const std::vector<ImageType::IndexType> &                   region,
      const std::vector<bool> &                                   edge,
      const std::function<double(const ImageType::IndexType &)> & rebuiltValue,
      const std::function<double(const ImageType::IndexType &)> & rebuiltGradient)
{
  double squares = 0.0, sharpness = 0.0;
  size_t edges = 0;
  for (size_t i = 0; i < region.size(); ++i)
  {
    const double difference = rebuiltValue(region[i]) - real->GetPixel(region[i]);
    squares += difference * difference;
    if (edge[i])
    {
      sharpness += rebuiltGradient(region[i]);
      ++edges;
    }
  }
  return { std::sqrt(squares / static_cast<double>(region.size())), sharpness / static_cast<double>(edges) };
}

class SliceEnrichmentOnSunnybrook : public ::testing::TestWithParam<std::string>
{
};

TEST_P(SliceEnrichmentOnSunnybrook, RebuildsInnerSlicesFromNeighboursTwentyMillimetresApart)
{
  const fs::path folder = RealDataFolder() / "sunnybrook" / GetParam() / "dicom";
  if (!fs::is_directory(folder))
  {
    GTEST_SKIP() << "the Sunnybrook data is not at " << folder << "; skipped";
  }
  auto reader = itk::DicomCineSeriesReader::New();
  reader->SetDirectory(folder.string());
  reader->Update();
  const ImageType * real = reader->GetOutput();
  const auto        size = real->GetLargestPossibleRegion().GetSize();

  // Rebuilt slices: from the even slices (odd ones rebuilt) and from the odd slices (even ones rebuilt).
  std::map<Interpolation, std::vector<ImageType::Pointer>> rebuilt;
  for (const Interpolation interpolation : { Interpolation::OpticalFlow, Interpolation::Linear })
  {
    for (unsigned int first = 0; first < 2; ++first)
    {
      auto filter = FilterType::New();
      filter->SetInput(EverySecondSlice(real, first));
      filter->SetInterpolation(interpolation);
      filter->SetNumberOfInsertedSlices(1);
      filter->Update();
      rebuilt[interpolation].push_back(filter->GetOutput());
    }
  }

  double       sums[3][2] = {};
  unsigned int slices = 0;
  std::cout << GetParam() << ": inner slice rebuilt from its neighbours 20 mm apart (all " << size[3]
            << " phases)\n  slice  RMSE flow  RMSE linear  RMSE nearest  sharpness flow  linear  real\n";
  for (unsigned int z = 1; z + 1 < size[2]; ++z)
  {
    // The central half of the field of view, and its edge pixels on the real slice.
    std::vector<ImageType::IndexType> region;
    std::vector<double>               realGradients;
    for (unsigned int t = 0; t < size[3]; ++t)
    {
      for (unsigned int y = size[1] / 4; y < 3 * size[1] / 4; ++y)
      {
        for (unsigned int x = size[0] / 4; x < 3 * size[0] / 4; ++x)
        {
          region.push_back({ { x, y, z, t } });
          realGradients.push_back(InPlaneGradient(real, region.back()));
        }
      }
    }
    std::vector<double> sorted = realGradients;
    std::nth_element(sorted.begin(), sorted.begin() + 9 * sorted.size() / 10, sorted.end());
    const double      edgeLevel = sorted[9 * sorted.size() / 10];
    std::vector<bool> edge(region.size());
    std::transform(realGradients.begin(), realGradients.end(), edge.begin(), [&](double g) { return g >= edgeLevel; });

    // Real slice z is output slice z - first (even z: from the odd stack, first = 1).
    const unsigned int first = (z % 2 == 0) ? 1 : 0;
    const auto         outputIndex = [&](ImageType::IndexType index) {
      index[2] -= first;
      return index;
    };
    SliceScores scores[3];
    for (int m = 0; m < 2; ++m)
    {
      const ImageType * image =
        rebuilt[m == 0 ? Interpolation::OpticalFlow : Interpolation::Linear][first].GetPointer();
      ImageType::PointType p, q;
      real->TransformIndexToPhysicalPoint(region.front(), p);
      image->TransformIndexToPhysicalPoint(outputIndex(region.front()), q);
      ASSERT_LT(p.EuclideanDistanceTo(q), 1e-3) << "the rebuilt slice lies where the real one was";
      scores[m] = Score(
        real,
        region,
        edge,
        [&](const ImageType::IndexType & i) { return image->GetPixel(outputIndex(i)); },
        [&](const ImageType::IndexType & i) { return InPlaneGradient(image, outputIndex(i)); });
    }
    // The baseline without interpolation: the real neighbour slice 10 mm away.
    scores[2] = Score(
      real,
      region,
      edge,
      [&](ImageType::IndexType i) {
        --i[2];
        return real->GetPixel(i);
      },
      [&](ImageType::IndexType i) {
        --i[2];
        return InPlaneGradient(real, i);
      });
    double realSharpness = 0.0;
    size_t edges = 0;
    for (size_t i = 0; i < region.size(); ++i)
    {
      realSharpness += edge[i] ? realGradients[i] : 0.0;
      edges += edge[i];
    }
    realSharpness /= static_cast<double>(edges);
    std::cout << std::fixed << std::setprecision(1) << "  " << std::setw(5) << z << std::setw(11) << scores[0].rmse
              << std::setw(13) << scores[1].rmse << std::setw(14) << scores[2].rmse << std::setw(16)
              << scores[0].sharpness << std::setw(8) << scores[1].sharpness << std::setw(6) << realSharpness << "\n";
    for (int m = 0; m < 3; ++m)
    {
      sums[m][0] += scores[m].rmse;
      sums[m][1] += scores[m].sharpness;
    }
    ++slices;
  }
  std::cout << "  mean   " << std::setw(9) << sums[0][0] / slices << std::setw(13) << sums[1][0] / slices
            << std::setw(14) << sums[2][0] / slices << std::setw(16) << sums[0][1] / slices << std::setw(8)
            << sums[1][1] / slices << std::endl;
  // Both interpolations must beat copying the nearest real slice; which of them is better is reported.
  EXPECT_LT(sums[0][0], sums[2][0]);
  EXPECT_LT(sums[1][0], sums[2][0]);
}

INSTANTIATE_TEST_SUITE_P(Studies, SliceEnrichmentOnSunnybrook, ::testing::Values("SC-HF-I-1", "SC-HF-I-2"));
} // namespace
