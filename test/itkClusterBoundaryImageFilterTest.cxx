/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkCardiacPhantomImageSource.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkFaceProbabilityCombinationImageFilter.h"
#include "itkImageRegionIteratorWithIndex.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace {
template <unsigned int N>
using ImageType = itk::Image<float, N>;

// An image whose voxel at index x has the value f(x) plus Gaussian noise.
template <unsigned int N>
typename ImageType<N>::Pointer
MakeImage(const itk::Size<N> &                                 size,
          const std::function<double(const itk::Index<N> &)> & f,
          double                                               sigma,
          unsigned int                                         seed)
{
  auto image = ImageType<N>::New();
  image->SetRegions(size);
  image->Allocate();
  std::mt19937                                    generator(seed);
  std::normal_distribution<double>                noise(0.0, sigma > 0.0 ? sigma : 1.0);
  itk::ImageRegionIteratorWithIndex<ImageType<N>> it(image, image->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    it.Set(static_cast<float>(f(it.GetIndex()) + (sigma > 0.0 ? noise(generator) : 0.0)));
  }
  return image;
}

template <unsigned int N>
auto
Votes(typename ImageType<N>::Pointer image, double tau, unsigned int radius = 1, unsigned int threads = 0)
{
  using FilterType = itk::ClusterBoundaryImageFilter<ImageType<N>>;
  auto filter = FilterType::New();
  filter->SetInput(image);
  filter->SetStepThreshold(tau);
  filter->SetRadius(radius);
  if (threads > 0)
  {
    filter->SetNumberOfWorkUnits(threads);
  }
  filter->Update();
  typename FilterType::OutputImageType::Pointer out = filter->GetOutput();
  out->DisconnectPipeline();
  return out;
}

// The vote mass whose face centres (continuous index) satisfy `near`, and the whole mass.
template <typename TVotes>
std::pair<double, double>
VoteMass(const TVotes *                                                                            votes,
         const std::function<bool(const itk::ContinuousIndex<double, TVotes::ImageDimension> &)> & near)
{
  constexpr unsigned int                         N = TVotes::ImageDimension;
  double                                         nearMass = 0.0;
  double                                         total = 0.0;
  itk::ImageRegionConstIteratorWithIndex<TVotes> it(votes, votes->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    for (unsigned int d = 0; d < N; ++d)
    {
      const double w = it.Get()[d];
      if (w <= 0.0)
      {
        continue;
      }
      itk::ContinuousIndex<double, N> c;
      for (unsigned int j = 0; j < N; ++j)
      {
        c[j] = it.GetIndex()[j] + (j == d ? 0.5 : 0.0);
      }
      total += w;
      nearMass += near(c) ? w : 0.0;
    }
  }
  return { nearMass, total };
}
} // namespace

TEST(ClusterBoundaryImageFilter, ExactTwoMeansIsTheGlobalOptimum)
{
  // Against all 2^n - 2 two-cluster partitions of random windows: no partition has a smaller
  // within-cluster sum of squares than the contiguous split the filter chooses.
  std::mt19937                          generator(3);
  std::uniform_real_distribution<float> uniform(0.0f, 100.0f);
  for (unsigned int trial = 0; trial < 200; ++trial)
  {
    const unsigned int n = 9;
    std::vector<float> v(n);
    for (auto & x : v)
    {
      x = trial % 2 ? uniform(generator) : std::round(uniform(generator) / 20.0f) * 20.0f; // with ties
    }
    std::vector<float> w = v;
    const float        threshold = itk::ClusterBoundaryDetail::ExactTwoMeansThreshold(w.data(), n, 1e-9, -1.0);
    auto               sse = [&](const std::function<bool(unsigned int)> & low) {
      double s[2] = { 0, 0 }, q[2] = { 0, 0 }, c[2] = { 0, 0 };
      for (unsigned int i = 0; i < n; ++i)
      {
        const int k = low(i) ? 0 : 1;
        s[k] += v[i];
        q[k] += v[i] * double(v[i]);
        c[k] += 1;
      }
      double e = 0;
      for (int k = 0; k < 2; ++k)
      {
        e += c[k] > 0 ? q[k] - s[k] * s[k] / c[k] : 0.0;
      }
      return e;
    };
    if (*std::min_element(v.begin(), v.end()) == *std::max_element(v.begin(), v.end()))
    {
      EXPECT_TRUE(std::isinf(threshold));
      continue;
    }
    ASSERT_FALSE(std::isinf(threshold)) << "trial " << trial;
    const double chosen = sse([&](unsigned int i) { return v[i] <= threshold; });
    double       best = 1e300;
    for (unsigned int mask = 1; mask + 1 < (1u << n); ++mask)
    {
      best = std::min(best, sse([&](unsigned int i) { return ((mask >> i) & 1u) != 0; }));
    }
    EXPECT_LE(chosen, best + 1e-6 * (1.0 + best)) << "trial " << trial;
  }
}

TEST(ClusterBoundaryImageFilter, StepEdge2DVotesLieOnTheEdge)
{
  // Step 100, noise sigma 10, tau 30. In 2-D the window must be larger than 3 x 3: there the 10%
  // significance test admits a one-pixel cluster, so single noisy pixels vote. The fractions for radius
  // 1, 2 and 3 are printed (docs/BoundaryDetection.md); radius 3 (7 x 7, clusters of 5 or more) meets 99%.
  itk::Size<2> size = { { 64, 64 } };
  auto         image = MakeImage<2>(
    size, [](const itk::Index<2> & x) { return x[0] < 32 ? 0.0 : 100.0; }, 10.0, 1);
  double fraction[4] = { 0, 0, 0, 0 };
  for (unsigned int radius = 1; radius <= 3; ++radius)
  {
    auto       votes = Votes<2>(image, 30.0, radius);
    const auto mass = VoteMass(votes.GetPointer(),
                               [](const itk::ContinuousIndex<double, 2> & c) { return std::abs(c[0] - 31.5) <= 1.0; });
    ASSERT_GT(mass.second, 0.0);
    fraction[radius] = mass.first / mass.second;
    std::cout << "step edge, radius " << radius << ": " << 100.0 * fraction[radius]
              << "% of the vote mass within one pixel of the edge" << std::endl;
    // The edge faces themselves are found: their mean probability is high.
    double edge = 0.0;
    for (itk::IndexValueType y = 0; y < 64; ++y)
    {
      edge += votes->GetPixel({ { 31, y } })[0];
    }
    EXPECT_GT(edge / 64.0, 0.8) << "radius " << radius;
  }
  EXPECT_GE(fraction[3], 0.99);
  EXPECT_LT(fraction[1], fraction[3]);
}

TEST(ClusterBoundaryImageFilter, FlatNoiseAboveFourSigmaGetsNoVotes)
{
  itk::Size<2> size = { { 96, 96 } };
  auto         image = MakeImage<2>(
    size, [](const itk::Index<2> &) { return 100.0; }, 10.0, 2);
  auto       votes = Votes<2>(image, 41.0, 3);
  const auto mass = VoteMass(votes.GetPointer(), [](const itk::ContinuousIndex<double, 2> &) { return true; });
  EXPECT_EQ(mass.second, 0.0);
  // And the same noise with a low threshold does vote: the test above can fail.
  auto noisy = Votes<2>(image, 5.0, 3);
  EXPECT_GT(VoteMass(noisy.GetPointer(), [](const itk::ContinuousIndex<double, 2> &) { return true; }).second, 0.0);
}

TEST(ClusterBoundaryImageFilter, BinarySphere3DVotesExactlyOnCrossedFaces)
{
  const double radius = 9.3;
  const double c0 = 15.6;
  auto         inside = [&](const itk::Index<3> & x) {
    const double dx = x[0] - c0, dy = x[1] - c0, dz = x[2] - c0;
    return dx * dx + dy * dy + dz * dz <= radius * radius;
  };
  itk::Size<3> size = { { 32, 32, 32 } };
  auto         image = MakeImage<3>(
    size, [&](const itk::Index<3> & x) { return inside(x) ? 120.0 : 20.0; }, 0.0, 0);
  auto                                                                votes = Votes<3>(image, 30.0);
  itk::ImageRegionConstIteratorWithIndex<decltype(votes)::ObjectType> it(votes, votes->GetLargestPossibleRegion());
  unsigned int                                                        crossed = 0;
  for (; !it.IsAtEnd(); ++it)
  {
    for (unsigned int d = 0; d < 3; ++d)
    {
      itk::Index<3> next = it.GetIndex();
      ++next[d];
      const bool isCrossed = next[d] < 32 && inside(it.GetIndex()) != inside(next);
      crossed += isCrossed;
      if (isCrossed)
      {
        EXPECT_GT(it.Get()[d], 0.0f) << it.GetIndex() << " axis " << d;
      }
      else
      {
        EXPECT_EQ(it.Get()[d], 0.0f) << it.GetIndex() << " axis " << d;
      }
    }
  }
  EXPECT_GT(crossed, 1000u);
}

TEST(ClusterBoundaryImageFilter, NoisySphereAndCube3DVoteMassWithinOneVoxel)
{
  itk::Size<3> size = { { 40, 40, 40 } };
  const double radius = 12.4;
  const double c0 = 19.7;
  auto         sphere = MakeImage<3>(
    size,
    [&](const itk::Index<3> & x) {
      const double dx = x[0] - c0, dy = x[1] - c0, dz = x[2] - c0;
      return dx * dx + dy * dy + dz * dz <= radius * radius ? 120.0 : 20.0;
    },
    10.0,
    5);
  auto sphereVotes = Votes<3>(sphere, 30.0);
  auto sphereMass = VoteMass(sphereVotes.GetPointer(), [&](const itk::ContinuousIndex<double, 3> & c) {
    const double r = std::sqrt((c[0] - c0) * (c[0] - c0) + (c[1] - c0) * (c[1] - c0) + (c[2] - c0) * (c[2] - c0));
    return std::abs(r - radius) <= 1.0;
  });
  EXPECT_GE(sphereMass.first / sphereMass.second, 0.95) << sphereMass.first << " of " << sphereMass.second;

  // A cube of voxel centres in [8, 30]: its surface sits half a voxel outside them.
  const double lo = 7.5, hi = 30.5;
  auto         cube = MakeImage<3>(
    size,
    [&](const itk::Index<3> & x) {
      bool in = true;
      for (unsigned int d = 0; d < 3; ++d)
      {
        in = in && x[d] > lo && x[d] < hi;
      }
      return in ? 120.0 : 20.0;
    },
    10.0,
    6);
  auto cubeVotes = Votes<3>(cube, 30.0);
  auto cubeMass = VoteMass(cubeVotes.GetPointer(), [&](const itk::ContinuousIndex<double, 3> & c) {
    double outside = 0.0, inside = 1e300;
    for (unsigned int d = 0; d < 3; ++d)
    {
      const double below = lo - c[d], above = c[d] - hi;
      const double out = std::max({ below, above, 0.0 });
      outside += out * out;
      inside = std::min(inside, std::min(c[d] - lo, hi - c[d]));
    }
    const double distance = outside > 0.0 ? std::sqrt(outside) : inside;
    return distance <= 1.0;
  });
  EXPECT_GE(cubeMass.first / cubeMass.second, 0.95) << cubeMass.first << " of " << cubeMass.second;
}

TEST(ClusterBoundaryImageFilter, SameResultForOneAndTwoThreadsAndForASubRegion)
{
  auto                                     source = itk::CardiacPhantomImageSource::New();
  itk::CardiacPhantomImageSource::SizeType size;
  size[0] = 48;
  size[1] = 52;
  size[2] = 12;
  size[3] = 6;
  source->SetSize(size);
  source->SetPixelSpacing(2.5);
  source->SetSliceSpacing(8.0);
  source->Update();
  using FilterType = itk::ClusterBoundaryImageFilter<itk::Image<float, 4>>;
  auto run = [&](unsigned int threads, const itk::ImageRegion<4> * region) {
    auto filter = FilterType::New();
    filter->SetInput(source->GetOutput());
    filter->SetStepThreshold(60.0);
    filter->SetNumberOfWorkUnits(threads);
    if (region)
    {
      filter->GetOutput()->SetRequestedRegion(*region);
    }
    filter->Update();
    FilterType::OutputImageType::Pointer out = filter->GetOutput();
    out->DisconnectPipeline();
    return out;
  };
  const auto                                                          one = run(1, nullptr);
  const auto                                                          two = run(2, nullptr);
  itk::ImageRegionConstIteratorWithIndex<FilterType::OutputImageType> it(one, one->GetLargestPossibleRegion());
  double                                                              mass = 0.0;
  for (; !it.IsAtEnd(); ++it)
  {
    ASSERT_EQ(it.Get(), two->GetPixel(it.GetIndex())) << it.GetIndex();
    for (unsigned int d = 0; d < 4; ++d)
    {
      mass += it.Get()[d];
    }
  }
  EXPECT_GT(mass, 100.0);

  itk::ImageRegion<4> sub;
  sub.SetIndex({ { 10, 12, 3, 1 } });
  sub.SetSize({ { 20, 17, 5, 4 } });
  const auto                                                          part = run(2, &sub);
  itk::ImageRegionConstIteratorWithIndex<FilterType::OutputImageType> pit(part, sub);
  for (; !pit.IsAtEnd(); ++pit)
  {
    ASSERT_EQ(pit.Get(), one->GetPixel(pit.GetIndex())) << pit.GetIndex();
  }
}

TEST(ClusterBoundaryImageFilter, BadParametersRaiseClearErrors)
{
  itk::Size<2> size = { { 8, 8 } };
  auto         image = MakeImage<2>(
    size, [](const itk::Index<2> & x) { return x[0]; }, 0.0, 0);
  using FilterType = itk::ClusterBoundaryImageFilter<ImageType<2>>;
  auto expectError = [&](const std::function<void(FilterType *)> & set, const std::string & words) {
    auto filter = FilterType::New();
    filter->SetInput(image);
    set(filter);
    try
    {
      filter->Update();
      ADD_FAILURE() << "no exception; expected one saying '" << words << "'";
    }
    catch (const itk::ExceptionObject & e)
    {
      EXPECT_NE(std::string(e.GetDescription()).find(words), std::string::npos) << e.GetDescription();
    }
  };
  expectError([](FilterType * f) { f->SetStepThreshold(-1.0); }, "StepThreshold (tau) must be >= 0");
  expectError([](FilterType * f) { f->SetRadius(0); }, "Radius must be at least 1");
  expectError([](FilterType * f) { f->SetMinimumClusterFraction(0.0); }, "MinimumClusterFraction must lie in (0, 0.5)");
  expectError([](FilterType * f) { f->SetMinimumClusterFraction(0.5); }, "MinimumClusterFraction must lie in (0, 0.5)");
}

TEST(FaceProbabilityCombinationImageFilter, SumsSquareRootsOfTheFaceProbabilities)
{
  using VotesType = itk::Image<itk::Vector<float, 3>, 3>;
  auto votes = VotesType::New();
  votes->SetRegions(itk::Size<3>{ { 2, 1, 1 } });
  votes->Allocate();
  itk::Vector<float, 3> v;
  v[0] = 0.25f;
  v[1] = 0.64f;
  v[2] = 0.09f;
  votes->FillBuffer(v);
  auto combine = itk::FaceProbabilityCombinationImageFilter<VotesType>::New();
  combine->SetInput(votes);
  combine->Update();
  EXPECT_NEAR(combine->GetOutput()->GetPixel({ { 0, 0, 0 } }), 0.5 + 0.8 + 0.3, 1e-6);
  combine->SetNumberOfCombinedAxes(2);
  combine->Update();
  EXPECT_NEAR(combine->GetOutput()->GetPixel({ { 1, 0, 0 } }), 0.5 + 0.8, 1e-6);
  EXPECT_THROW(combine->SetNumberOfCombinedAxes(4), itk::ExceptionObject);
}

TEST(ClusterBoundaryImageFilter, LloydMatchesTheExactTwoMeansOnTwoModeWindows)
{
  // Lloyd's fixed point is a local optimum. On windows of two tissues with noise it is the global one.
  std::mt19937                    generator(1);
  std::normal_distribution<float> noise(0.0f, 10.0f);
  unsigned int                    differing = 0;
  for (unsigned int trial = 0; trial < 5000; ++trial)
  {
    std::vector<float> v(81);
    const unsigned int bright = 10 + trial % 60;
    for (unsigned int i = 0; i < 81; ++i)
    {
      v[i] = (i < bright ? 220.0f : 60.0f) + noise(generator);
    }
    std::vector<float> a = v, b = v;
    const float        exact = itk::ClusterBoundaryDetail::ExactTwoMeansThreshold(a.data(), 81, 0.1, 60.0);
    const float        lloyd = itk::ClusterBoundaryDetail::LloydTwoMeansThreshold(b.data(), 81, 0.1, 60.0);
    unsigned int       lowExact = 0, lowLloyd = 0;
    for (const float x : v)
    {
      lowExact += x <= exact;
      lowLloyd += x <= lloyd;
    }
    differing += lowExact != lowLloyd;
  }
  EXPECT_EQ(differing, 0u);
}

TEST(ClusterBoundaryImageFilter, LloydAndExactOnThePhantom)
{
  // Where three tissues and partial volume share a window (myocardium, other tissue, blood), 2-means has
  // several local optima and Lloyd from the mid-range may stop at another one. The share of faces whose
  // probability differs and the vote masses are printed (docs/BoundaryDetection.md); the masses agree.
  auto                                     source = itk::CardiacPhantomImageSource::New();
  itk::CardiacPhantomImageSource::SizeType size = source->GetSize();
  size[3] = 4;
  source->SetSize(size);
  source->Update();
  using FilterType = itk::ClusterBoundaryImageFilter<itk::Image<float, 4>>;
  auto run = [&](FilterType::TwoMeansMethodEnum method) {
    auto filter = FilterType::New();
    filter->SetInput(source->GetOutput());
    filter->SetStepThreshold(60.0);
    filter->SetTwoMeansMethod(method);
    filter->Update();
    FilterType::OutputImageType::Pointer out = filter->GetOutput();
    out->DisconnectPipeline();
    return out;
  };
  const auto  exact = run(FilterType::TwoMeansMethodEnum::Exact);
  const auto  lloyd = run(FilterType::TwoMeansMethodEnum::Lloyd);
  std::size_t voted = 0, differing = 0;
  double      exactMass = 0.0, lloydMass = 0.0;
  itk::ImageRegionConstIteratorWithIndex<FilterType::OutputImageType> it(exact, exact->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    const auto & e = it.Get();
    const auto & l = lloyd->GetPixel(it.GetIndex());
    for (unsigned int d = 0; d < 4; ++d)
    {
      voted += e[d] > 0.0f || l[d] > 0.0f;
      differing += e[d] != l[d];
      exactMass += e[d];
      lloydMass += l[d];
    }
  }
  ASSERT_GT(voted, 10000u);
  std::cout << "Lloyd vs exact on the phantom: " << 100.0 * differing / voted
            << "% of voted faces differ in probability; vote mass " << lloydMass << " vs " << exactMass << std::endl;
  EXPECT_NEAR(lloydMass / exactMass, 1.0, 0.01);
}
