/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// Peers side by side on the same data in one run, printed as Markdown for docs/BENCHMARKS.md:
//  1. the default phantom (156 x 192 x 25 x 25, noise, bias): this project with each enrichment mode,
//     and the per-frame iso-surface (threshold at the mid intensity between blood and wall, the
//     connected component at the box centre, VTK flying edges), against the analytic surfaces;
//  2. the boundary detector against itk::CannyEdgeDetectionImageFilter on phantom slices with bias and
//     noise (default and doubled noise), edge distance to the true contour;
//  3. how the whole pipeline's time grows with the number of frames and with the box, with the fitted
//     exponent of time ~ size^k.
// Usage: PeerComparison [--quick] (quick: one run per row instead of the median of three).
#include "itkCardiacPhantomImageSource.h"
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkExtractImageFilter.h"
#include "itkMeshPolyDataBridge.h"
#include "itkMeshSurfaceDistance.h"
#include "itkTriangleMeshMeasures.h"

#include "DynamicSurfaceEdgeDetectorComparison.h"

#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkSmartPointer.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>

namespace {
using PhantomType = itk::CardiacPhantomImageSource;
using ImageType = PhantomType::OutputImageType;
using MeshType = itk::DynamicSurfaceMesh;
using Clock = std::chrono::steady_clock;

struct Accuracy
{
  double worstMean{ 0.0 }, worstHausdorff95{ 0.0 }, worstVolume{ 0.0 }, ef{ 0.0 }, smallAngles{ 0.0 };
  bool   allClosed{ true };
};

// One method's meshes, one per frame, and the seconds it took (median over runs).
struct Result
{
  std::vector<MeshType::Pointer> meshes;
  double                         seconds{ 0.0 };
};

double
Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

Result
Timed(unsigned int runs, const std::function<std::vector<MeshType::Pointer>()> & method)
{
  Result              result;
  std::vector<double> seconds;
  for (unsigned int r = 0; r < runs; ++r)
  {
    const auto start = Clock::now();
    result.meshes = method();
    seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  result.seconds = Median(seconds);
  return result;
}

Accuracy
Compare(const PhantomType * phantom, const std::vector<MeshType::Pointer> & meshes)
{
  Accuracy            a;
  std::vector<double> volumes;
  for (unsigned int f = 0; f < meshes.size(); ++f)
  {
    const auto   truth = phantom->GetEndocardialMesh(f);
    const auto   d = itk::MeshSurfaceDistance::Compute(meshes[f].GetPointer(), truth.GetPointer());
    const auto   m = itk::TriangleMeshMeasures::Compute(meshes[f].GetPointer());
    const double error = (m.signedVolume - phantom->GetBloodPoolVolume(f)) / phantom->GetBloodPoolVolume(f);
    a.worstMean = std::max(a.worstMean, d.meanSymmetric);
    a.worstHausdorff95 = std::max(a.worstHausdorff95, d.hausdorff95);
    a.worstVolume = std::abs(error) > std::abs(a.worstVolume) ? error : a.worstVolume;
    a.smallAngles = std::max(a.smallAngles, m.SmallAngleFraction());
    a.allClosed = a.allClosed && m.IsClosedOrientedManifold();
    volumes.push_back(m.signedVolume);
  }
  const double ed = *std::max_element(volumes.begin(), volumes.end());
  const double es = *std::min_element(volumes.begin(), volumes.end());
  a.ef = (ed - es) / ed;
  return a;
}

std::vector<MeshType::Pointer>
DynamicSurface(const PhantomType *                                             phantom,
               const itk::PhysicalBox &                                        box,
               itk::DynamicSurfaceReconstructionFilter::SliceEnrichmentEnum    enrichment,
               itk::DynamicSurfaceReconstructionFilter::SliceInterpolationEnum interpolation)
{
  auto filter = itk::DynamicSurfaceReconstructionFilter::New();
  filter->SetInput(phantom->GetOutput());
  filter->SetStepThreshold(60.0);
  filter->SetBoundingBox(box);
  filter->SetSliceEnrichment(enrichment);
  filter->SetSliceInterpolation(interpolation);
  filter->Update();
  std::vector<MeshType::Pointer> meshes;
  for (unsigned int f = 0; f < filter->GetNumberOfFrames(); ++f)
  {
    meshes.push_back(filter->GetOutput(f));
  }
  return meshes;
}

// The peer: each frame on its own, flying edges at the mid intensity between blood and myocardium on
// the box's voxels (padded by one voxel of background so that the surface closes), the component
// nearest the box centre. The phantom's direction is the identity, so index space maps to VTK's grid.
std::vector<MeshType::Pointer>
PerFrameIsoSurface(const PhantomType * phantom, const itk::PhysicalBox & box)
{
  using Tissue = itk::CardiacPhantomAnatomy::Tissue;
  const double level =
    0.5 * (phantom->GetTissueIntensity(Tissue::LeftVentricleBlood) + phantom->GetTissueIntensity(Tissue::Myocardium));
  const ImageType *              image = phantom->GetOutput();
  const auto                     region = box.ToImageRegion(image, 1);
  const auto                     size = region.GetSize();
  std::vector<MeshType::Pointer> meshes;
  for (unsigned int f = 0; f < image->GetLargestPossibleRegion().GetSize(3); ++f)
  {
    auto grid = vtkSmartPointer<vtkImageData>::New();
    grid->SetDimensions(static_cast<int>(size[0] + 2), static_cast<int>(size[1] + 2), static_cast<int>(size[2] + 2));
    grid->SetSpacing(image->GetSpacing()[0], image->GetSpacing()[1], image->GetSpacing()[2]);
    ImageType::IndexType first = region.GetIndex();
    first[3] = f;
    ImageType::PointType origin;
    image->TransformIndexToPhysicalPoint(first, origin);
    grid->SetOrigin(
      origin[0] - image->GetSpacing()[0], origin[1] - image->GetSpacing()[1], origin[2] - image->GetSpacing()[2]);
    auto values = vtkSmartPointer<vtkFloatArray>::New();
    values->SetNumberOfTuples(static_cast<vtkIdType>((size[0] + 2) * (size[1] + 2) * (size[2] + 2)));
    float * out = values->GetPointer(0);
    for (unsigned int k = 0; k < size[2] + 2; ++k)
    {
      for (unsigned int j = 0; j < size[1] + 2; ++j)
      {
        for (unsigned int i = 0; i < size[0] + 2; ++i)
        {
          const bool           inside = i > 0 && j > 0 && k > 0 && i <= size[0] && j <= size[1] && k <= size[2];
          ImageType::IndexType index = first;
          index[0] += i - 1;
          index[1] += j - 1;
          index[2] += k - 1;
          *out++ = inside ? image->GetPixel(index) : 0.0f;
        }
      }
    }
    grid->GetPointData()->SetScalars(values);
    auto contour = vtkSmartPointer<vtkFlyingEdges3D>::New();
    contour->SetInputData(grid);
    contour->SetValue(0, level);
    contour->ComputeNormalsOff();
    auto component = vtkSmartPointer<vtkPolyDataConnectivityFilter>::New();
    component->SetInputConnection(contour->GetOutputPort());
    component->SetExtractionModeToClosestPointRegion();
    const auto centre = box.GetCenter();
    component->SetClosestPoint(centre[0], centre[1], centre[2]);
    component->Update();
    auto mesh = itk::PolyDataToTriangleMesh<MeshType>(component->GetOutput());
    // Blood is bright, so flying edges' triangles face the dark side: make them face outward.
    if (itk::TriangleMeshMeasures::Compute(mesh.GetPointer()).signedVolume < 0.0)
    {
      for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
      {
        auto * ids = it.Value()->PointIdsBegin();
        std::swap(ids[1], ids[2]);
      }
    }
    meshes.push_back(mesh);
  }
  return meshes;
}

// Least-squares slope of log(time) over log(size).
double
Exponent(const std::vector<double> & sizes, const std::vector<double> & times)
{
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < sizes.size(); ++i)
  {
    mx += std::log(sizes[i]) / sizes.size();
    my += std::log(times[i]) / sizes.size();
  }
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < sizes.size(); ++i)
  {
    sxy += (std::log(sizes[i]) - mx) * (std::log(times[i]) - my);
    sxx += (std::log(sizes[i]) - mx) * (std::log(sizes[i]) - mx);
  }
  return sxy / sxx;
}
} // namespace

int
main(int argc, char * argv[])
{
  const bool         quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const unsigned int runs = quick ? 1 : 3;
  using Filter = itk::DynamicSurfaceReconstructionFilter;
  std::cout << std::fixed;

  auto phantom = PhantomType::New();
  phantom->Update();
  const auto box = phantom->GetBloodPoolBoundingBox(4.0);
  std::cout << "## Peers on the default phantom (156 x 192 x 25 slices x 25 frames, 1.67 mm pixels, 5 mm slices)\n\n"
            << "Worst frame against the analytic surface; EF truth " << std::setprecision(2)
            << 100.0 * phantom->GetEjectionFraction() << "%. Time: the whole cycle, median of " << runs
            << " run(s), all cores.\n\n"
            << "| method | mean distance (mm) | 95% Hausdorff (mm) | worst volume error | EF | triangles < 20 deg "
               "(worst frame) | closed manifolds | time (s) |\n"
            << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  struct Row
  {
    std::string name;
    Accuracy    accuracy;
    double      seconds;
  };
  std::vector<Row> rows;
  const auto       row = [&](const std::string & name, const Result & result) {
    const Accuracy a = Compare(phantom, result.meshes);
    rows.push_back({ name, a, result.seconds });
    std::cout << "| " << name << " | " << std::setprecision(3) << a.worstMean << " | " << a.worstHausdorff95 << " | "
              << std::setprecision(2) << 100.0 * a.worstVolume << "% | " << 100.0 * a.ef << "% | "
              << 100.0 * a.smallAngles << "% | " << (a.allClosed ? "all" : "not all") << " | " << std::setprecision(1)
              << result.seconds << " |" << std::endl;
  };

  row("dynamic surface, linear enrichment (default)", Timed(runs, [&] {
        return DynamicSurface(
          phantom, box, Filter::SliceEnrichmentEnum::Automatic, Filter::SliceInterpolationEnum::Linear);
      }));
  row("dynamic surface, optical-flow enrichment", Timed(runs, [&] {
        return DynamicSurface(
          phantom, box, Filter::SliceEnrichmentEnum::On, Filter::SliceInterpolationEnum::OpticalFlow);
      }));
  row("dynamic surface, no enrichment", Timed(runs, [&] {
        return DynamicSurface(phantom, box, Filter::SliceEnrichmentEnum::Off, Filter::SliceInterpolationEnum::Linear);
      }));
  row("per-frame iso-surface (flying edges at the blood/wall mid level)",
      Timed(runs, [&] { return PerFrameIsoSurface(phantom, box); }));

  // Where the default is better than the peer and where it is not, from the rows above.
  {
    const Accuracy &                                           ours = rows.front().accuracy;
    const Accuracy &                                           peer = rows.back().accuracy;
    const double                                               trueEF = phantom->GetEjectionFraction();
    const std::vector<std::tuple<std::string, double, double>> measures = {
      { "mean distance", ours.worstMean, peer.worstMean },
      { "95% Hausdorff", ours.worstHausdorff95, peer.worstHausdorff95 },
      { "worst volume error", std::abs(ours.worstVolume), std::abs(peer.worstVolume) },
      { "EF error", std::abs(ours.ef - trueEF), std::abs(peer.ef - trueEF) },
      { "small-angle triangles", ours.smallAngles, peer.smallAngles },
      { "time", rows.front().seconds, rows.back().seconds }
    };
    std::string better, worse;
    for (const auto & [name, a, b] : measures)
    {
      (a < b ? better : worse) += (a < b ? better : worse).empty() ? name : ", " + name;
    }
    std::cout << "\nThe default against the per-frame iso-surface: better in " << (better.empty() ? "nothing" : better)
              << "; not better in " << (worse.empty() ? "nothing" : worse)
              << ". Only the dynamic surface follows its vertices through the cycle (persistent vertex ids); the "
                 "iso-surface's meshes are unrelated from frame to frame."
              << std::endl;
  }

  std::cout
    << "\n## Boundary detector against Canny (phantom slices at rest, bias amplitude " << std::setprecision(2)
    << phantom->GetBiasAmplitude() << ")\n\n"
    << "Mean distance (mm) of the detections within half a wall of the true endocardial contour to it, and the\n"
    << "share of the contour with a detection within a pixel. The voting detector has one setting (tau 60, as\n"
    << "in the pipeline); Canny is the best of 18 settings (variance 1/2/4, upper threshold 10/20/40, lower\n"
    << "a quarter or half of it) chosen against the truth, which no user can do. Time: one slice.\n\n"
    << "| slice z (mm) | noise sigma | voting, face centres (paper): distance | coverage | voting, face "
       "crossings (pipeline): distance | coverage | time (ms) | best Canny: distance | coverage | its setting "
       "(variance, lower/upper) | median Canny of those covering 90% | time (ms) |\n"
    << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  unsigned int votingCloser = 0, votingCloserThanMedian = 0, crossingsCloser = 0, crossingsCloserThanMedian = 0;
  unsigned int comparisons = 0;
  for (const double noiseFactor : { 1.0, 2.0 })
  {
    auto p = PhantomType::New();
    auto size = p->GetSize();
    size[3] = 1;
    p->SetSize(size);
    p->SetNoiseSigma(noiseFactor * p->GetNoiseSigma());
    p->Update();
    const auto & centre = p->GetAnatomy()->GetCenter();
    const double halfLength = p->GetAnatomy()->GetEndocardialSemiAxes()[2];
    for (const double f : { -0.5, 0.0, 0.5 })
    {
      PhantomType::OutputImageType::PointType q;
      q.Fill(0.0);
      for (unsigned int d = 0; d < 3; ++d)
      {
        q[d] = centre[d];
      }
      q[2] += f * halfLength;
      PhantomType::OutputImageType::IndexType index;
      p->GetOutput()->TransformPhysicalPointToIndex(q, index);
      const auto c = DynamicSurfaceEdgeComparison::CompareOnSlice(p, static_cast<unsigned int>(index[2]), 60.0);
      votingCloser += c.voting.meanDistance < c.bestCanny.meanDistance;
      votingCloserThanMedian += c.voting.meanDistance < c.MedianCanny();
      crossingsCloser += c.votingCrossings.meanDistance < c.bestCanny.meanDistance;
      crossingsCloserThanMedian += c.votingCrossings.meanDistance < c.MedianCanny();
      ++comparisons;
      std::cout << "| " << std::setprecision(1) << c.z << " | " << p->GetNoiseSigma() << " | " << std::setprecision(3)
                << c.voting.meanDistance << " | " << std::setprecision(0) << 100.0 * c.voting.coverage << "% | "
                << std::setprecision(3) << c.votingCrossings.meanDistance << " | " << std::setprecision(0)
                << 100.0 * c.votingCrossings.coverage << "% | " << std::setprecision(1)
                << 1000.0 * c.votingCrossings.seconds << " | " << std::setprecision(3) << c.bestCanny.meanDistance
                << " | " << std::setprecision(0) << 100.0 * c.bestCanny.coverage << "% | " << c.cannyVariance << ", "
                << std::setprecision(1) << c.cannyLower << "/" << c.cannyUpper << " | " << std::setprecision(3)
                << c.MedianCanny() << " (" << c.coveringCannyDistances.size() << " of " << c.cannySettings << ") | "
                << std::setprecision(1) << 1000.0 * c.bestCanny.seconds << " |" << std::endl;
    }
  }
  std::cout << "\nOf " << comparisons << " slices, the voting detector is closer to the true contour than Canny's best "
            << "setting in " << votingCloser << " at the face centres and " << crossingsCloser
            << " at the face crossings; closer than Canny's median setting in " << votingCloserThanMedian << " and "
            << crossingsCloserThanMedian << "." << std::endl;

  std::cout << "\n## Scaling of the whole pipeline (default settings, all cores, one run each)\n\n"
            << "| frames | seconds |\n| --- | --- |\n";
  std::vector<double> sizes, times;
  for (const unsigned int frames : { 10u, 15u, 25u })
  {
    auto p = PhantomType::New();
    auto size = p->GetSize();
    size[3] = frames;
    p->SetSize(size);
    p->Update();
    const double seconds = Timed(1, [&] {
                             return DynamicSurface(p,
                                                   p->GetBloodPoolBoundingBox(4.0),
                                                   Filter::SliceEnrichmentEnum::Automatic,
                                                   Filter::SliceInterpolationEnum::Linear);
                           }).seconds;
    std::cout << "| " << frames << " | " << std::setprecision(1) << seconds << " |" << std::endl;
    sizes.push_back(frames);
    times.push_back(seconds);
  }
  std::cout << "\nFitted exponent (time ~ frames^k): k = " << std::setprecision(2) << Exponent(sizes, times) << "\n\n"
            << "| box margin (mm) | box volume (ml) | seconds |\n| --- | --- | --- |\n";
  sizes.clear();
  times.clear();
  for (const double margin : { 4.0, 10.0, 16.0 })
  {
    const auto   b = phantom->GetBloodPoolBoundingBox(margin);
    const double seconds =
      Timed(1, [&] {
        return DynamicSurface(
          phantom, b, Filter::SliceEnrichmentEnum::Automatic, Filter::SliceInterpolationEnum::Linear);
      }).seconds;
    std::cout << "| " << std::setprecision(0) << margin << " | " << std::setprecision(0) << b.GetVolume() / 1000.0
              << " | " << std::setprecision(1) << seconds << " |" << std::endl;
    sizes.push_back(b.GetVolume());
    times.push_back(seconds);
  }
  std::cout << "\nFitted exponent (time ~ box volume^k): k = " << std::setprecision(2) << Exponent(sizes, times)
            << std::endl;
  return 0;
}
