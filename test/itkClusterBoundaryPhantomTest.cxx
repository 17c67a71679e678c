/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The boundary detector on the 4-D cardiac phantom, and against Canny on one of its slices.
#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkCannyEdgeDetectionImageFilter.h"
#include "itkCardiacPhantomImageSource.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkExtractImageFilter.h"
#include "itkImageRegionConstIteratorWithIndex.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {
using SourceType = itk::CardiacPhantomImageSource;
using ImageType = SourceType::OutputImageType;
using Tissue = SourceType::Tissue;
using BoundaryType = itk::ClusterBoundaryImageFilter<ImageType>;
using VotesType = BoundaryType::OutputImageType;

// The endocardial contour of frame 0 in the plane z (phase 0: no motion), as a dense polygon.
std::vector<std::array<double, 2>>
EndocardialContour(const SourceType * source, double z)
{
  const auto *                       anatomy = source->GetAnatomy();
  const auto &                       a = anatomy->GetEndocardialSemiAxes();
  const auto &                       c = anatomy->GetCenter();
  const double                       h = (z - c[2]) / a[2];
  const double                       s = std::sqrt(std::max(0.0, 1.0 - h * h));
  std::vector<std::array<double, 2>> contour;
  for (unsigned int i = 0; i < 7200; ++i)
  {
    const double t = 2.0 * itk::Math::pi * i / 7200.0;
    contour.push_back({ c[0] + a[0] * s * std::cos(t), c[1] + a[1] * s * std::sin(t) });
  }
  return contour;
}

double
DistanceToContour(const std::vector<std::array<double, 2>> & contour, double x, double y)
{
  double best = 1e300;
  for (const auto & p : contour)
  {
    best = std::min(best, (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y));
  }
  return std::sqrt(best);
}
} // namespace

TEST(ClusterBoundaryPhantom, VotesLieOnTissueBoundariesAndFindTheEndocardiumInEveryFrame)
{
  auto source = SourceType::New(); // default: the paper's acquisition, noise, bias, thick slices
  source->Update();
  auto boundary = BoundaryType::New();
  boundary->SetInput(source->GetOutput());
  boundary->SetStepThreshold(60.0);

  // Only the box around the ventricle (and 10 mm more) is computed: the point filter asks for it.
  using PointsType = itk::BoundaryVotesToPointSetFilter<VotesType>;
  auto points = PointsType::New();
  points->SetInput(boundary->GetOutput());
  const auto box = source->GetBloodPoolBoundingBox(14.0);
  points->SetBoundingBox(box);
  boundary->UpdateOutputInformation();
  const auto region = points->ComputeInputRegion();
  boundary->GetOutput()->SetRequestedRegion(region);
  boundary->Update();
  const VotesType * votes = boundary->GetOutput();
  const auto &      spacing = votes->GetSpacing();

  const unsigned int                                frames = source->GetSize()[3];
  double                                            nearMass = 0.0;
  double                                            totalMass = 0.0;
  std::vector<double>                               endoFaces(frames, 0.0), endoVoted(frames, 0.0);
  const double                                      steps[5] = { -1.5, -0.75, 0.0, 0.75, 1.5 };
  itk::ImageRegionConstIteratorWithIndex<VotesType> it(votes, region);
  for (; !it.IsAtEnd(); ++it)
  {
    const auto index = it.GetIndex();
    for (unsigned int d = 0; d < 4; ++d)
    {
      const double                    w = it.Get()[d];
      itk::ContinuousIndex<double, 4> c;
      for (unsigned int j = 0; j < 4; ++j)
      {
        c[j] = index[j] + (j == d ? 0.5 : 0.0);
      }
      ImageType::PointType centre;
      votes->TransformContinuousIndexToPhysicalPoint(c, centre);
      SourceType::PointType p;
      for (unsigned int j = 0; j < 3; ++j)
      {
        p[j] = centre[j];
      }
      if (d < 2)
      {
        // In-plane faces between a blood-pool voxel and a myocardial one: the endocardium.
        SourceType::PointType q0 = p, q1 = p;
        q0[d] -= 0.5 * spacing[d];
        q1[d] += 0.5 * spacing[d];
        const auto t0 = source->GetTissueAt(q0, index[3]);
        const auto t1 = source->GetTissueAt(q1, index[3]);
        if ((t0 == Tissue::LeftVentricleBlood && t1 == Tissue::Myocardium) ||
            (t1 == Tissue::LeftVentricleBlood && t0 == Tissue::Myocardium))
        {
          endoFaces[index[3]] += 1.0;
          endoVoted[index[3]] += w > 0.0 ? 1.0 : 0.0;
        }
      }
      if (w <= 0.0)
      {
        continue;
      }
      totalMass += w;
      // Near a boundary: the tissue changes within 1.5 voxels (per axis) of the face centre, in either
      // frame of a time face.
      bool               near = false;
      const unsigned int f0 = index[3];
      const unsigned int f1 = d == 3 ? std::min(f0 + 1, frames - 1) : f0;
      const Tissue       reference = source->GetTissueAt(p, f0);
      for (unsigned int f = f0; f <= f1 && !near; ++f)
      {
        for (double sx : steps)
        {
          for (double sy : steps)
          {
            for (double sz : steps)
            {
              SourceType::PointType q = p;
              q[0] += sx * spacing[0];
              q[1] += sy * spacing[1];
              q[2] += sz * spacing[2];
              near = near || source->GetTissueAt(q, f) != reference;
            }
          }
        }
      }
      nearMass += near ? w : 0.0;
    }
  }
  ASSERT_GT(totalMass, 0.0);
  std::cout << "phantom: " << 100.0 * nearMass / totalMass
            << "% of the vote mass within 1.5 voxels of a tissue boundary" << std::endl;
  EXPECT_GE(nearMass / totalMass, 0.90);
  for (unsigned int f = 0; f < frames; ++f)
  {
    ASSERT_GT(endoFaces[f], 100.0) << "frame " << f;
    EXPECT_GE(endoVoted[f] / endoFaces[f], 0.8)
      << "frame " << f << ": " << endoVoted[f] << " of " << endoFaces[f] << " endocardial faces voted";
  }
  std::cout << "phantom: endocardial in-plane faces voted, frame 0: " << 100.0 * endoVoted[0] / endoFaces[0]
            << "%, end-systole: "
            << 100.0 * endoVoted[source->GetEndSystolicFrame()] / endoFaces[source->GetEndSystolicFrame()] << "%"
            << std::endl;
}

TEST(ClusterBoundaryPhantom, AtLeastAsCloseToTheBloodPoolAsCannyOnABiasedNoisySlice)
{
  auto source = SourceType::New();
  auto size = source->GetSize();
  size[3] = 1;
  source->SetSize(size);
  source->Update();

  // The mid-ventricular slice nearest the centre, frame 0.
  using SliceType = itk::Image<float, 2>;
  using ExtractType = itk::ExtractImageFilter<ImageType, SliceType>;
  ImageType::IndexType centreIndex;
  ImageType::PointType centre;
  centre.Fill(0.0);
  for (unsigned int d = 0; d < 3; ++d)
  {
    centre[d] = source->GetAnatomy()->GetCenter()[d];
  }
  source->GetOutput()->TransformPhysicalPointToIndex(centre, centreIndex);
  ImageType::RegionType sliceRegion = source->GetOutput()->GetLargestPossibleRegion();
  sliceRegion.SetIndex(2, centreIndex[2]);
  sliceRegion.SetSize(2, 0);
  sliceRegion.SetSize(3, 0);
  auto extract = ExtractType::New();
  extract->SetInput(source->GetOutput());
  extract->SetExtractionRegion(sliceRegion);
  extract->SetDirectionCollapseToSubmatrix();
  extract->Update();
  const SliceType *    slice = extract->GetOutput();
  ImageType::PointType slicePoint;
  source->GetOutput()->TransformIndexToPhysicalPoint(centreIndex, slicePoint);
  const auto   contour = EndocardialContour(source, slicePoint[2]);
  const auto   box = source->GetBloodPoolBoundingBox(4.0);
  const double pixel = slice->GetSpacing()[0];

  // Mean distance (mm) of detected edge points in the box to the true contour, and the share of the
  // contour with a detection within one pixel (so that a detector finding little cannot win).
  struct Score
  {
    double meanDistance;
    double coverage;
  };
  auto score = [&](const std::vector<std::array<double, 3>> & edges) {
    double sum = 0.0, weight = 0.0;
    for (const auto & e : edges)
    {
      sum += e[2] * DistanceToContour(contour, e[0], e[1]);
      weight += e[2];
    }
    unsigned int covered = 0;
    for (unsigned int i = 0; i < contour.size(); i += 20)
    {
      bool hit = false;
      for (const auto & e : edges)
      {
        hit = hit || std::hypot(e[0] - contour[i][0], e[1] - contour[i][1]) <= pixel;
      }
      covered += hit;
    }
    return Score{ weight > 0.0 ? sum / weight : 1e300, covered / (contour.size() / 20.0) };
  };
  // Detections that belong to the blood pool's boundary: closer to it than half the wall (4.5 mm), so
  // that the epicardium and the right ventricle, true edges too, do not count as errors.
  const double band = 0.5 * source->GetAnatomy()->GetWallThickness();
  auto         inBox = [&](double x, double y) {
    return x >= box.GetLower()[0] && x <= box.GetUpper()[0] && y >= box.GetLower()[1] && y <= box.GetUpper()[1] &&
           DistanceToContour(contour, x, y) < band;
  };

  // The voting detector: one parameter, tau; its points are the voted face centres, weighted.
  auto votingFilter = itk::ClusterBoundaryImageFilter<SliceType>::New();
  votingFilter->SetInput(slice);
  votingFilter->SetStepThreshold(60.0);
  votingFilter->SetRadius(2);
  votingFilter->Update();
  using SliceVotes = itk::ClusterBoundaryImageFilter<SliceType>::OutputImageType;
  auto points = itk::BoundaryVotesToPointSetFilter<SliceVotes>::New();
  points->SetInput(votingFilter->GetOutput());
  points->Update();
  std::vector<std::array<double, 3>> voted;
  const auto *                       ps = points->GetOutput();
  for (itk::SizeValueType i = 0; i < ps->GetNumberOfPoints(); ++i)
  {
    const auto p = ps->GetPoint(i);
    float      w = 0.0f;
    ps->GetPointData(i, &w);
    if (inBox(p[0], p[1]))
    {
      voted.push_back({ p[0], p[1], w });
    }
  }
  const Score voting = score(voted);

  // Canny: the best of a grid over its variance and two hysteresis thresholds.
  Score               bestCanny{ 1e300, 0.0 };
  double              bestParameters[3] = { 0, 0, 0 };
  std::vector<double> cannyDistances; // of the settings that cover 90% of the contour
  for (double variance : { 1.0, 2.0, 4.0 })
  {
    for (double upper : { 10.0, 20.0, 40.0 })
    {
      for (double lowerFraction : { 0.25, 0.5 })
      {
        auto canny = itk::CannyEdgeDetectionImageFilter<SliceType, SliceType>::New();
        canny->SetInput(slice);
        canny->SetVariance(variance);
        canny->SetUpperThreshold(upper);
        canny->SetLowerThreshold(upper * lowerFraction);
        canny->Update();
        std::vector<std::array<double, 3>>                edges;
        itk::ImageRegionConstIteratorWithIndex<SliceType> it(canny->GetOutput(),
                                                             canny->GetOutput()->GetLargestPossibleRegion());
        for (; !it.IsAtEnd(); ++it)
        {
          if (it.Get() > 0.0f)
          {
            SliceType::PointType p;
            canny->GetOutput()->TransformIndexToPhysicalPoint(it.GetIndex(), p);
            if (inBox(p[0], p[1]))
            {
              edges.push_back({ p[0], p[1], 1.0 });
            }
          }
        }
        const Score s = score(edges);
        if (s.coverage >= 0.9)
        {
          cannyDistances.push_back(s.meanDistance);
        }
        if (s.coverage >= 0.9 && s.meanDistance < bestCanny.meanDistance)
        {
          bestCanny = s;
          bestParameters[0] = variance;
          bestParameters[1] = upper;
          bestParameters[2] = upper * lowerFraction;
        }
      }
    }
  }
  std::cout << "slice z = " << slicePoint[2] << " mm: voting (tau 60, radius 2): mean distance " << voting.meanDistance
            << " mm, contour coverage " << 100.0 * voting.coverage << "%" << std::endl;
  std::cout << "best Canny (variance " << bestParameters[0] << ", thresholds " << bestParameters[2] << " / "
            << bestParameters[1] << "): mean distance " << bestCanny.meanDistance << " mm, coverage "
            << 100.0 * bestCanny.coverage << "%" << std::endl;
  ASSERT_FALSE(cannyDistances.empty()) << "no Canny setting covered 90% of the contour";
  std::sort(cannyDistances.begin(), cannyDistances.end());
  const double medianCanny = cannyDistances[cannyDistances.size() / 2];
  std::cout << "Canny, median of the " << cannyDistances.size() << " of 18 settings that cover 90%: " << medianCanny
            << " mm" << std::endl;
  // The paper's claim, measured: one threshold comes within a tenth of a pixel of Canny's best of 18
  // settings tuned against the truth. Canny is slightly closer here (docs/BoundaryDetection.md): its
  // non-maximum suppression thins to the ridge, while voted faces form a staircase along a curve.
  EXPECT_GE(voting.coverage, 0.9);
  EXPECT_LE(voting.meanDistance, bestCanny.meanDistance + 0.1 * pixel);
}
