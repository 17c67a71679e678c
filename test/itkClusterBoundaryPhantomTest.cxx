/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The boundary detector on the 4-D cardiac phantom, and against Canny on one of its slices.
#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkCardiacPhantomImageSource.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkImageRegionConstIteratorWithIndex.h"

#include "DynamicSurfaceEdgeDetectorComparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {
using SourceType = itk::CardiacPhantomImageSource;
using ImageType = SourceType::OutputImageType;
using Tissue = SourceType::Tissue;
using BoundaryType = itk::ClusterBoundaryImageFilter<ImageType>;
using VotesType = BoundaryType::OutputImageType;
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
  ImageType::IndexType centreIndex;
  ImageType::PointType centre;
  centre.Fill(0.0);
  for (unsigned int d = 0; d < 3; ++d)
  {
    centre[d] = source->GetAnatomy()->GetCenter()[d];
  }
  source->GetOutput()->TransformPhysicalPointToIndex(centre, centreIndex);
  const auto   c = DynamicSurfaceEdgeComparison::CompareOnSlice(source, centreIndex[2], 60.0);
  const double pixel = source->GetPixelSpacing();
  std::cout << "slice z = " << c.z << " mm: voting (tau 60, radius 2): mean distance " << c.voting.meanDistance
            << " mm, contour coverage " << 100.0 * c.voting.coverage << "%; at the face crossings "
            << c.votingCrossings.meanDistance << " mm, " << 100.0 * c.votingCrossings.coverage << "%" << std::endl;
  ASSERT_FALSE(c.coveringCannyDistances.empty()) << "no Canny setting covered 90% of the contour";
  std::cout << "best Canny (variance " << c.cannyVariance << ", thresholds " << c.cannyLower << " / " << c.cannyUpper
            << "): mean distance " << c.bestCanny.meanDistance << " mm, coverage " << 100.0 * c.bestCanny.coverage
            << "%" << std::endl;
  std::cout << "Canny, median of the " << c.coveringCannyDistances.size() << " of " << c.cannySettings
            << " settings that cover 90%: " << c.MedianCanny() << " mm" << std::endl;
  // The paper's claim, measured: at the face centres, one threshold comes within a tenth of a pixel of
  // Canny's best of 18 settings tuned against the truth; Canny is slightly closer there
  // (docs/BoundaryDetection.md): its non-maximum suppression thins to the ridge, while voted faces form
  // a staircase along a curve. At the sub-voxel face crossings (the pipeline's points) the staircase is
  // gone and the votes are closer than Canny's best (measured 0.255 against 0.367 mm).
  EXPECT_GE(c.voting.coverage, 0.9);
  EXPECT_LE(c.voting.meanDistance, c.bestCanny.meanDistance + 0.1 * pixel);
  EXPECT_GE(c.votingCrossings.coverage, 0.9);
  EXPECT_LT(c.votingCrossings.meanDistance, c.bestCanny.meanDistance);
}
