/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkHierarchicalLucasKanadeFlowImageFilter_hxx
#define itkHierarchicalLucasKanadeFlowImageFilter_hxx

#include "itkHierarchicalLucasKanadeFlowImageFilter.h"
#include "itkImageRegionConstIterator.h"
#include "itkImageRegionIterator.h"

#include <algorithm>
#include <cmath>

namespace itk {
template <typename TImage, typename TDisplacementField>
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::HierarchicalLucasKanadeFlowImageFilter()
{
  this->SetNumberOfRequiredInputs(2);
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::VerifyPreconditions() ITKv5_CONST
{
  Superclass::VerifyPreconditions();
  const auto * fixed = dynamic_cast<const ImageType *>(this->GetInput(0));
  const auto * moving = dynamic_cast<const ImageType *>(this->GetInput(1));
  if (fixed->GetLargestPossibleRegion().GetSize() != moving->GetLargestPossibleRegion().GetSize())
  {
    itkExceptionMacro("the fixed image (" << fixed->GetLargestPossibleRegion().GetSize() << ") and the moving image ("
                                          << moving->GetLargestPossibleRegion().GetSize()
                                          << ") must have the same size");
  }
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::GenerateInputRequestedRegion()
{
  Superclass::GenerateInputRequestedRegion();
  for (unsigned int i = 0; i < 2; ++i)
  {
    auto * input = const_cast<ImageType *>(dynamic_cast<const ImageType *>(this->GetInput(i)));
    if (input)
    {
      input->SetRequestedRegionToLargestPossibleRegion();
    }
  }
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::EnlargeOutputRequestedRegion(DataObject * output)
{
  Superclass::EnlargeOutputRequestedRegion(output);
  output->SetRequestedRegionToLargestPossibleRegion();
}

template <typename TImage, typename TDisplacementField>
unsigned int
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::LevelsFor(unsigned int width,
                                                                              unsigned int height) const
{
  if (m_NumberOfLevels > 0)
  {
    return m_NumberOfLevels;
  }
  unsigned int levels = 1;
  unsigned int w = width;
  unsigned int h = height;
  while (levels < 6 && (w + 1) / 2 >= m_MinimumLevelSize && (h + 1) / 2 >= m_MinimumLevelSize)
  {
    w = (w + 1) / 2;
    h = (h + 1) / 2;
    ++levels;
  }
  return levels;
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::Reduce(const Plane & in, Plane & out)
{
  // Binomial [1 4 6 4 1] / 16 along x at the kept columns, then along y at the kept rows; clamped border.
  const int          w = static_cast<int>(in.Width);
  const int          h = static_cast<int>(in.Height);
  const int          wo = (w + 1) / 2;
  const int          ho = (h + 1) / 2;
  std::vector<float> rows(static_cast<size_t>(wo) * h);
  for (int y = 0; y < h; ++y)
  {
    const float * r = in.Values.data() + static_cast<size_t>(y) * w;
    for (int xo = 0; xo < wo; ++xo)
    {
      const int  x = 2 * xo;
      const auto at = [&](int k) { return r[std::min(std::max(k, 0), w - 1)]; };
      rows[static_cast<size_t>(y) * wo + xo] =
        (at(x - 2) + at(x + 2) + 4.0f * (at(x - 1) + at(x + 1)) + 6.0f * at(x)) * (1.0f / 16.0f);
    }
  }
  out.Width = static_cast<unsigned int>(wo);
  out.Height = static_cast<unsigned int>(ho);
  out.Values.assign(static_cast<size_t>(wo) * ho, 0.0f);
  for (int yo = 0; yo < ho; ++yo)
  {
    const int    y = 2 * yo;
    const auto   row = [&](int k) { return rows.data() + static_cast<size_t>(std::min(std::max(k, 0), h - 1)) * wo; };
    const float *r0 = row(y - 2), *r1 = row(y - 1), *r2 = row(y), *r3 = row(y + 1), *r4 = row(y + 2);
    float *      o = out.Values.data() + static_cast<size_t>(yo) * wo;
    for (int xo = 0; xo < wo; ++xo)
    {
      o[xo] = (r0[xo] + r4[xo] + 4.0f * (r1[xo] + r3[xo]) + 6.0f * r2[xo]) * (1.0f / 16.0f);
    }
  }
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::Expand(const Plane & coarse,
                                                                           unsigned int  width,
                                                                           unsigned int  height,
                                                                           Plane &       fine)
{
  // Coarse pixel i sits on fine pixel 2i: bilinear at (x / 2, y / 2), clamped.
  fine.Width = width;
  fine.Height = height;
  fine.Values.resize(static_cast<size_t>(width) * height);
  const int cw = static_cast<int>(coarse.Width);
  const int ch = static_cast<int>(coarse.Height);
  for (unsigned int y = 0; y < height; ++y)
  {
    const float cy = std::min(0.5f * static_cast<float>(y), static_cast<float>(ch - 1));
    const int   y0 = std::min(static_cast<int>(cy), ch - 1);
    const int   y1 = std::min(y0 + 1, ch - 1);
    const float fy = cy - static_cast<float>(y0);
    for (unsigned int x = 0; x < width; ++x)
    {
      const float cx = std::min(0.5f * static_cast<float>(x), static_cast<float>(cw - 1));
      const int   x0 = std::min(static_cast<int>(cx), cw - 1);
      const int   x1 = std::min(x0 + 1, cw - 1);
      const float fx = cx - static_cast<float>(x0);
      const float a = coarse.Values[static_cast<size_t>(y0) * cw + x0];
      const float b = coarse.Values[static_cast<size_t>(y0) * cw + x1];
      const float c = coarse.Values[static_cast<size_t>(y1) * cw + x0];
      const float d = coarse.Values[static_cast<size_t>(y1) * cw + x1];
      fine.Values[static_cast<size_t>(y) * width + x] =
        (1.0f - fy) * ((1.0f - fx) * a + fx * b) + fy * ((1.0f - fx) * c + fx * d);
    }
  }
}

template <typename TImage, typename TDisplacementField>
float
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::SampleCubic(const Plane & plane, float x, float y)
{
  // Catmull-Rom (Keys, a = -0.5) weights on the 4 x 4 neighbourhood, indices clamped at the border.
  const auto weights = [](float t, float * weight) {
    const float t2 = t * t, t3 = t2 * t;
    weight[0] = -0.5f * t3 + t2 - 0.5f * t;
    weight[1] = 1.5f * t3 - 2.5f * t2 + 1.0f;
    weight[2] = -1.5f * t3 + 2.0f * t2 + 0.5f * t;
    weight[3] = 0.5f * t3 - 0.5f * t2;
  };
  const int w = static_cast<int>(plane.Width);
  const int h = static_cast<int>(plane.Height);
  const int x0 = static_cast<int>(std::floor(x));
  const int y0 = static_cast<int>(std::floor(y));
  float     wx[4], wy[4];
  weights(x - static_cast<float>(x0), wx);
  weights(y - static_cast<float>(y0), wy);
  float value = 0.0f;
  for (int j = 0; j < 4; ++j)
  {
    const int     row = std::min(std::max(y0 - 1 + j, 0), h - 1);
    const float * r = plane.Values.data() + static_cast<size_t>(row) * w;
    float         sum = 0.0f;
    for (int i = 0; i < 4; ++i)
    {
      sum += wx[i] * r[std::min(std::max(x0 - 1 + i, 0), w - 1)];
    }
    value += wy[j] * sum;
  }
  return value;
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::WarpPlane(const Plane & moving,
                                                                              const Plane & u,
                                                                              const Plane & v,
                                                                              float         factor,
                                                                              Plane &       out,
                                                                              bool          cubic)
{
  const int   w = static_cast<int>(moving.Width);
  const int   h = static_cast<int>(moving.Height);
  const float maxX = static_cast<float>(w - 1);
  const float maxY = static_cast<float>(h - 1);
  out.Width = moving.Width;
  out.Height = moving.Height;
  out.Values.resize(moving.Values.size());
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const size_t i = static_cast<size_t>(y) * w + x;
      const float  sx = std::min(std::max(static_cast<float>(x) + factor * u.Values[i], 0.0f), maxX);
      const float  sy = std::min(std::max(static_cast<float>(y) + factor * v.Values[i], 0.0f), maxY);
      if (cubic)
      {
        out.Values[i] = SampleCubic(moving, sx, sy);
        continue;
      }
      const int     x0 = std::min(static_cast<int>(sx), w - 2 >= 0 ? w - 2 : 0);
      const int     y0 = std::min(static_cast<int>(sy), h - 2 >= 0 ? h - 2 : 0);
      const int     x1 = std::min(x0 + 1, w - 1);
      const int     y1 = std::min(y0 + 1, h - 1);
      const float   fx = sx - static_cast<float>(x0);
      const float   fy = sy - static_cast<float>(y0);
      const float * m = moving.Values.data();
      const float   a = m[static_cast<size_t>(y0) * w + x0];
      const float   b = m[static_cast<size_t>(y0) * w + x1];
      const float   c = m[static_cast<size_t>(y1) * w + x0];
      const float   d = m[static_cast<size_t>(y1) * w + x1];
      out.Values[i] = (1.0f - fy) * ((1.0f - fx) * a + fx * b) + fy * ((1.0f - fx) * c + fx * d);
    }
  }
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::BoxSum(const Plane &        in,
                                                                           unsigned int         radius,
                                                                           Plane &              out,
                                                                           std::vector<float> & scratch)
{
  // Separable running sums over the window clipped at the border: O(1) per pixel whatever the radius.
  const int w = static_cast<int>(in.Width);
  const int h = static_cast<int>(in.Height);
  const int r = static_cast<int>(radius);
  scratch.resize(in.Values.size());
  for (int y = 0; y < h; ++y)
  {
    const float * src = in.Values.data() + static_cast<size_t>(y) * w;
    float *       dst = scratch.data() + static_cast<size_t>(y) * w;
    float         sum = 0.0f;
    for (int x = 0; x <= std::min(r, w - 1); ++x)
    {
      sum += src[x];
    }
    for (int x = 0; x < w; ++x)
    {
      dst[x] = sum;
      if (x + r + 1 < w)
      {
        sum += src[x + r + 1];
      }
      if (x - r >= 0)
      {
        sum -= src[x - r];
      }
    }
  }
  out.Width = in.Width;
  out.Height = in.Height;
  out.Values.assign(in.Values.size(), 0.0f);
  for (int y = 0; y <= std::min(r, h - 1); ++y)
  {
    const float * src = scratch.data() + static_cast<size_t>(y) * w;
    for (int x = 0; x < w; ++x)
    {
      out.Values[x] += src[x];
    }
  }
  for (int y = 1; y < h; ++y)
  {
    const float * previous = out.Values.data() + static_cast<size_t>(y - 1) * w;
    float *       dst = out.Values.data() + static_cast<size_t>(y) * w;
    const float * add = y + r < h ? scratch.data() + static_cast<size_t>(y + r) * w : nullptr;
    const float * remove = y - r - 1 >= 0 ? scratch.data() + static_cast<size_t>(y - r - 1) * w : nullptr;
    for (int x = 0; x < w; ++x)
    {
      dst[x] = previous[x] + (add ? add[x] : 0.0f) - (remove ? remove[x] : 0.0f);
    }
  }
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::WindowSum(const Plane &        in,
                                                                              Plane &              out,
                                                                              Plane &              temporary,
                                                                              std::vector<float> & scratch) const
{
  // Two box passes: triangle weights, whose spectrum is never negative. With one box the iteration below,
  // in which each pixel's residual enters its neighbours' windows, amplifies flow errors at the box's
  // negative side-lobe frequencies and diverges.
  BoxSum(in, m_WindowRadius, temporary, scratch);
  BoxSum(temporary, m_WindowRadius, out, scratch);
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::RefineLevel(const Plane & fixed,
                                                                                const Plane & moving,
                                                                                Plane &       u,
                                                                                Plane &       v) const
{
  const int     w = static_cast<int>(fixed.Width);
  const int     h = static_cast<int>(fixed.Height);
  const size_t  n = fixed.Values.size();
  Plane         ix{ fixed.Width, fixed.Height, std::vector<float>(n) };
  Plane         iy{ fixed.Width, fixed.Height, std::vector<float>(n) };
  const float * f = fixed.Values.data();
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const size_t i = static_cast<size_t>(y) * w + x;
      const int    xm = std::max(x - 1, 0), xp = std::min(x + 1, w - 1);
      const int    ym = std::max(y - 1, 0), yp = std::min(y + 1, h - 1);
      ix.Values[i] = (f[static_cast<size_t>(y) * w + xp] - f[static_cast<size_t>(y) * w + xm]) / (xp - xm);
      iy.Values[i] = (f[static_cast<size_t>(yp) * w + x] - f[static_cast<size_t>(ym) * w + x]) / (yp - ym);
    }
  }
  std::vector<float> scratch;
  Plane              temporary;
  Plane              product{ fixed.Width, fixed.Height, std::vector<float>(n) };
  // The window sum of the pixelwise product of two planes.
  const auto windowedProduct = [&](const Plane & a, const Plane & b, Plane & out) {
    for (size_t i = 0; i < n; ++i)
    {
      product.Values[i] = a.Values[i] * b.Values[i];
    }
    WindowSum(product, out, temporary, scratch);
  };
  Plane gxx, gxy, gyy;
  windowedProduct(ix, ix, gxx);
  windowedProduct(ix, iy, gxy);
  windowedProduct(iy, iy, gyy);

  // Tikhonov term relative to the image's own gradient energy, so that it is independent of the grey scale.
  double traceSum = 0.0;
  for (size_t i = 0; i < n; ++i)
  {
    traceSum += gxx.Values[i] + gyy.Values[i];
  }
  const float lambda = static_cast<float>(m_Regularization * traceSum / static_cast<double>(n)) + 1e-12f;
  // The inverse of the regularised tensor, once per level: the fixed image's gradients do not change.
  for (size_t i = 0; i < n; ++i)
  {
    const float a = gxx.Values[i] + lambda;
    const float b = gxy.Values[i];
    const float c = gyy.Values[i] + lambda;
    const float inverseDeterminant = 1.0f / (a * c - b * b);
    gxx.Values[i] = c * inverseDeterminant;
    gxy.Values[i] = -b * inverseDeterminant;
    gyy.Values[i] = a * inverseDeterminant;
  }

  Plane warped, bx, by;
  Plane residual{ fixed.Width, fixed.Height, std::vector<float>(n) };
  for (unsigned int iteration = 0; iteration < m_NumberOfIterations; ++iteration)
  {
    WarpPlane(moving, u, v, 1.0f, warped);
    // A pixel whose match lies outside the moving image has no residual: the clamped sample would pull
    // the flow at the border the wrong way, and the windows would carry that inwards, iteration by iteration.
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const size_t i = static_cast<size_t>(y) * w + x;
        const float  sx = static_cast<float>(x) + u.Values[i];
        const float  sy = static_cast<float>(y) + v.Values[i];
        const bool   inside =
          sx >= 0.0f && sy >= 0.0f && sx <= static_cast<float>(w - 1) && sy <= static_cast<float>(h - 1);
        const float error = inside ? warped.Values[i] - f[i] : 0.0f;
        residual.Values[i] = ix.Values[i] * u.Values[i] + iy.Values[i] * v.Values[i] - error;
      }
    }
    windowedProduct(ix, residual, bx);
    windowedProduct(iy, residual, by);
    for (size_t i = 0; i < n; ++i)
    {
      const float bxi = bx.Values[i] + lambda * u.Values[i];
      const float byi = by.Values[i] + lambda * v.Values[i];
      float       du = gxx.Values[i] * bxi + gxy.Values[i] * byi - u.Values[i];
      float       dv = gxy.Values[i] * bxi + gyy.Values[i] * byi - v.Values[i];
      // The linearisation holds within about a pixel: a longer step is cut to one pixel.
      const float length = std::sqrt(du * du + dv * dv);
      if (length > 1.0f)
      {
        du /= length;
        dv /= length;
      }
      u.Values[i] += du;
      v.Values[i] += dv;
    }
  }
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::EstimateFlow(const Plane & fixed,
                                                                                 const Plane & moving,
                                                                                 Plane &       u,
                                                                                 Plane &       v) const
{
  if (fixed.Width != moving.Width || fixed.Height != moving.Height ||
      fixed.Values.size() != static_cast<size_t>(fixed.Width) * fixed.Height ||
      moving.Values.size() != fixed.Values.size())
  {
    itkExceptionMacro("EstimateFlow needs two planes of the same size; got "
                      << fixed.Width << " x " << fixed.Height << " and " << moving.Width << " x " << moving.Height);
  }
  if (fixed.Width < 2 || fixed.Height < 2)
  {
    itkExceptionMacro("EstimateFlow needs planes of at least 2 x 2 pixels; got " << fixed.Width << " x "
                                                                                 << fixed.Height);
  }
  const unsigned int levels = this->LevelsFor(fixed.Width, fixed.Height);
  std::vector<Plane> fixedPyramid(levels);
  std::vector<Plane> movingPyramid(levels);
  fixedPyramid[0] = fixed;
  movingPyramid[0] = moving;
  for (unsigned int l = 1; l < levels; ++l)
  {
    Reduce(fixedPyramid[l - 1], fixedPyramid[l]);
    Reduce(movingPyramid[l - 1], movingPyramid[l]);
  }
  const Plane & coarsest = fixedPyramid[levels - 1];
  u = Plane{ coarsest.Width, coarsest.Height, std::vector<float>(coarsest.Values.size(), 0.0f) };
  v = u;
  for (unsigned int level = levels; level-- > 0;)
  {
    const Plane & f = fixedPyramid[level];
    if (level + 1 < levels)
    {
      Plane coarseU = std::move(u);
      Plane coarseV = std::move(v);
      Expand(coarseU, f.Width, f.Height, u);
      Expand(coarseV, f.Width, f.Height, v);
      for (size_t i = 0; i < u.Values.size(); ++i)
      {
        u.Values[i] *= 2.0f;
        v.Values[i] *= 2.0f;
      }
    }
    this->RefineLevel(f, movingPyramid[level], u, v);
  }
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::GenerateData()
{
  const auto * fixedImage = dynamic_cast<const ImageType *>(this->GetInput(0));
  const auto * movingImage = dynamic_cast<const ImageType *>(this->GetInput(1));
  const auto   region = fixedImage->GetLargestPossibleRegion();
  const auto   toPlane = [&region](const ImageType * image) {
    Plane plane{ static_cast<unsigned int>(region.GetSize(0)), static_cast<unsigned int>(region.GetSize(1)), {} };
    plane.Values.reserve(region.GetNumberOfPixels());
    for (ImageRegionConstIterator<ImageType> it(image, image->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
    {
      plane.Values.push_back(static_cast<float>(it.Get()));
    }
    return plane;
  };
  Plane u, v;
  this->EstimateFlow(toPlane(fixedImage), toPlane(movingImage), u, v);

  auto * output = this->GetOutput();
  output->SetBufferedRegion(output->GetRequestedRegion());
  output->Allocate();
  const auto spacing = fixedImage->GetSpacing();
  const auto direction = fixedImage->GetDirection();
  size_t     i = 0;
  for (ImageRegionIterator<DisplacementFieldType> it(output, output->GetLargestPossibleRegion()); !it.IsAtEnd();
       ++it, ++i)
  {
    typename DisplacementFieldType::PixelType displacement;
    for (unsigned int r = 0; r < 2; ++r)
    {
      displacement[r] = static_cast<typename DisplacementFieldType::PixelType::ValueType>(
        direction[r][0] * spacing[0] * u.Values[i] + direction[r][1] * spacing[1] * v.Values[i]);
    }
    it.Set(displacement);
  }
}

template <typename TImage, typename TDisplacementField>
void
HierarchicalLucasKanadeFlowImageFilter<TImage, TDisplacementField>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLevels: " << m_NumberOfLevels << " (0: automatic)" << std::endl;
  os << indent << "MinimumLevelSize: " << m_MinimumLevelSize << std::endl;
  os << indent << "NumberOfIterations: " << m_NumberOfIterations << std::endl;
  os << indent << "WindowRadius: " << m_WindowRadius << std::endl;
  os << indent << "Regularization: " << m_Regularization << std::endl;
}
} // end namespace itk

#endif
