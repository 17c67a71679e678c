/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceEdgeDetectorComparison_h
#define DynamicSurfaceEdgeDetectorComparison_h

// The boundary detector against itk::CannyEdgeDetectionImageFilter on one slice of the phantom's first
// frame (at rest), scored against the true endocardial contour in that plane. Shared by the detector's
// test (which asserts) and PeerComparison (which tabulates several slices and noise levels).
#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkCannyEdgeDetectionImageFilter.h"
#include "itkCardiacPhantomImageSource.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkExtractImageFilter.h"
#include "itkImageRegionConstIteratorWithIndex.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <vector>

namespace DynamicSurfaceEdgeComparison {
using SourceType = itk::CardiacPhantomImageSource;
using SliceType = itk::Image<float, 2>;
using Contour = std::vector<std::array<double, 2>>;
// Detected edge points: x, y (mm) and a weight.
using EdgePoints = std::vector<std::array<double, 3>>;

// One detector on one slice: mean distance (mm, weighted) of its detections near the blood pool to the
// true contour, the share of the contour with a detection within one pixel (so that a detector finding
// little cannot win), and its run time.
struct Score
{
  double meanDistance{ 1e300 };
  double coverage{ 0.0 };
  double seconds{ 0.0 };
};

struct SliceComparison
{
  double              z{ 0.0 };        // the slice's plane (mm)
  Score               voting;          // tau and radius 2: the paper's points, at the voted faces' centres
  Score               votingCrossings; // the same votes at their sub-voxel face crossings, as the pipeline
  Score               bestCanny;
  double              cannyVariance{ 0.0 }, cannyLower{ 0.0 }, cannyUpper{ 0.0 }; // of the best
  std::vector<double> coveringCannyDistances; // of the settings that cover 90% of the contour, sorted
  unsigned int        cannySettings{ 0 };

  double
  MedianCanny() const
  {
    return coveringCannyDistances.empty() ? 1e300 : coveringCannyDistances[coveringCannyDistances.size() / 2];
  }
};

// The endocardial contour of frame 0 in the plane z (phase 0: no motion), as a dense polygon.
inline Contour
EndocardialContour(const SourceType * source, double z)
{
  const auto * anatomy = source->GetAnatomy();
  const auto & a = anatomy->GetEndocardialSemiAxes();
  const auto & c = anatomy->GetCenter();
  const double h = (z - c[2]) / a[2];
  const double s = std::sqrt(std::max(0.0, 1.0 - h * h));
  Contour      contour;
  for (unsigned int i = 0; i < 7200; ++i)
  {
    const double t = 2.0 * itk::Math::pi * i / 7200.0;
    contour.push_back({ c[0] + a[0] * s * std::cos(t), c[1] + a[1] * s * std::sin(t) });
  }
  return contour;
}

inline double
DistanceToContour(const Contour & contour, double x, double y)
{
  double best = 1e300;
  for (const auto & p : contour)
  {
    best = std::min(best, (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y));
  }
  return std::sqrt(best);
}

inline Score
ScoreEdges(const Contour & contour, const EdgePoints & edges, double pixel)
{
  double sum = 0.0, weight = 0.0;
  for (const auto & e : edges)
  {
    sum += e[2] * DistanceToContour(contour, e[0], e[1]);
    weight += e[2];
  }
  unsigned int covered = 0;
  for (std::size_t i = 0; i < contour.size(); i += 20)
  {
    bool hit = false;
    for (const auto & e : edges)
    {
      hit = hit || std::hypot(e[0] - contour[i][0], e[1] - contour[i][1]) <= pixel;
    }
    covered += hit;
  }
  Score score;
  score.meanDistance = weight > 0.0 ? sum / weight : 1e300;
  score.coverage = covered / (contour.size() / 20.0);
  return score;
}

// Slice `sliceIndex` of the source's frame 0 as a 2-D image.
inline SliceType::Pointer
ExtractSlice(const SourceType * source, unsigned int sliceIndex)
{
  using ImageType = SourceType::OutputImageType;
  ImageType::RegionType region = source->GetOutput()->GetLargestPossibleRegion();
  region.SetIndex(2, sliceIndex);
  region.SetSize(2, 0);
  region.SetIndex(3, 0);
  region.SetSize(3, 0);
  auto extract = itk::ExtractImageFilter<ImageType, SliceType>::New();
  extract->SetInput(source->GetOutput());
  extract->SetExtractionRegion(region);
  extract->SetDirectionCollapseToSubmatrix();
  extract->Update();
  SliceType::Pointer slice = extract->GetOutput();
  slice->DisconnectPipeline();
  return slice;
}

// Both detectors on one slice of an updated source. Canny gets a grid of 18 settings (variance and two
// hysteresis thresholds) and is scored by the best against the truth: a tuning no user can do, so that
// the comparison favours it. Only detections closer to the contour than half the wall count, so that
// the epicardium and the right ventricle, true edges too, are not errors.
inline SliceComparison
CompareOnSlice(const SourceType * source, unsigned int sliceIndex, double stepThreshold)
{
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const auto                             slice = ExtractSlice(source, sliceIndex);
  SourceType::OutputImageType::IndexType index;
  index.Fill(0);
  index[2] = sliceIndex;
  SourceType::OutputImageType::PointType point;
  source->GetOutput()->TransformIndexToPhysicalPoint(index, point);

  SliceComparison result;
  result.z = point[2];
  const auto   contour = EndocardialContour(source, result.z);
  const auto   box = source->GetBloodPoolBoundingBox(4.0);
  const double pixel = slice->GetSpacing()[0];
  const double band = 0.5 * source->GetAnatomy()->GetWallThickness();
  auto         nearPool = [&](double x, double y) {
    return x >= box.GetLower()[0] && x <= box.GetUpper()[0] && y >= box.GetLower()[1] && y <= box.GetUpper()[1] &&
           DistanceToContour(contour, x, y) < band;
  };

  // The voting detector: one parameter, tau; its points are the voted faces, weighted, at the faces'
  // centres (the paper) or where the boundary crosses them (the pipeline).
  for (const bool crossings : { false, true })
  {
    const auto start = Clock::now();
    auto       votingFilter = itk::ClusterBoundaryImageFilter<SliceType>::New();
    votingFilter->SetInput(slice);
    votingFilter->SetStepThreshold(stepThreshold);
    votingFilter->SetRadius(2);
    using SliceVotes = itk::ClusterBoundaryImageFilter<SliceType>::OutputImageType;
    auto points = itk::BoundaryVotesToPointSetFilter<SliceVotes>::New();
    points->SetInput(votingFilter->GetOutput());
    if (crossings)
    {
      points->SetFaceCrossing(votingFilter->GetFaceCrossingOutput());
    }
    points->Update();
    const double votingSeconds = seconds(start);
    EdgePoints   voted;
    const auto * ps = points->GetOutput();
    for (itk::SizeValueType i = 0; i < ps->GetNumberOfPoints(); ++i)
    {
      const auto p = ps->GetPoint(i);
      float      w = 0.0f;
      ps->GetPointData(i, &w);
      if (nearPool(p[0], p[1]))
      {
        voted.push_back({ p[0], p[1], w });
      }
    }
    Score & score = crossings ? result.votingCrossings : result.voting;
    score = ScoreEdges(contour, voted, pixel);
    score.seconds = votingSeconds;
  }

  for (double variance : { 1.0, 2.0, 4.0 })
  {
    for (double upper : { 10.0, 20.0, 40.0 })
    {
      for (double lowerFraction : { 0.25, 0.5 })
      {
        const auto start = Clock::now();
        auto       canny = itk::CannyEdgeDetectionImageFilter<SliceType, SliceType>::New();
        canny->SetInput(slice);
        canny->SetVariance(variance);
        canny->SetUpperThreshold(upper);
        canny->SetLowerThreshold(upper * lowerFraction);
        canny->Update();
        const double cannySeconds = seconds(start);
        ++result.cannySettings;
        EdgePoints                                        edges;
        itk::ImageRegionConstIteratorWithIndex<SliceType> it(canny->GetOutput(),
                                                             canny->GetOutput()->GetLargestPossibleRegion());
        for (; !it.IsAtEnd(); ++it)
        {
          if (it.Get() > 0.0f)
          {
            SliceType::PointType p;
            canny->GetOutput()->TransformIndexToPhysicalPoint(it.GetIndex(), p);
            if (nearPool(p[0], p[1]))
            {
              edges.push_back({ p[0], p[1], 1.0 });
            }
          }
        }
        Score s = ScoreEdges(contour, edges, pixel);
        s.seconds = cannySeconds;
        if (s.coverage >= 0.9)
        {
          result.coveringCannyDistances.push_back(s.meanDistance);
          if (s.meanDistance < result.bestCanny.meanDistance)
          {
            result.bestCanny = s;
            result.cannyVariance = variance;
            result.cannyUpper = upper;
            result.cannyLower = upper * lowerFraction;
          }
        }
      }
    }
  }
  std::sort(result.coveringCannyDistances.begin(), result.coveringCannyDistances.end());
  return result;
}
} // namespace DynamicSurfaceEdgeComparison

#endif
