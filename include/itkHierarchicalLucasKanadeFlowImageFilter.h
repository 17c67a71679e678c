/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkHierarchicalLucasKanadeFlowImageFilter_h
#define itkHierarchicalLucasKanadeFlowImageFilter_h

#include "itkImageToImageFilter.h"
#include "itkVector.h"

#include <vector>

namespace itk {
/** \class HierarchicalLucasKanadeFlowImageFilter
 * \brief Dense 2-D optical flow between two images by coarse-to-fine Lucas-Kanade (Bergen et al. 1992).
 *
 * The flow u answers "where in the moving image is the content of this fixed pixel":
 * Moving(x + u(x)) = Fixed(x). Both images are reduced to a Gaussian pyramid (binomial 5-tap blur, then
 * every other pixel). At the coarsest level u starts at 0; at every level the moving image is warped by
 * the current u (bilinear), and u is refined NumberOfIterations times by the windowed least-squares
 * solve of Lucas and Kanade: with g the fixed image's gradient and e = Moving(x + u) - Fixed the residual,
 * the new flow at x is (G + lambda I)^-1 (W * (g (g . u - e)) + lambda u), G = W * (g g^T) the structure
 * tensor summed over a triangle-weighted window W. The g . u term linearises every window pixel's
 * residual to the centre's flow, so that a window's pixels share one flow as in Lucas-Kanade; without
 * it the neighbours' residuals would feed each other and the error would drift with the iterations.
 * lambda, Regularization times the image's mean tensor trace, keeps flat regions (where the flow is not
 * determined) at the coarser level's estimate. The flow is then doubled and upsampled to the next finer level. Largest
 * displacement followed: about 2^(levels - 1) times the window radius.
 *
 * The output is a displacement field in physical units (mm, the image's directions), ITK's convention,
 * so it connects to WarpImageFilter. EstimateFlow() is the same computation on row-major buffers in
 * pixel units; it is const and thread-safe, so one estimator serves many slice pairs in parallel
 * (OpticalFlowSliceInterpolationImageFilter calls it for every pair of neighbouring slices).
 *
 * Written here rather than assembled from ITK's pyramid and warp filters because the enrichment runs it
 * about a thousand times on small images inside its own parallel loop: a chain of ITK filters per pair
 * would allocate images and start work units of its own for every call.
 * \ingroup DynamicSurface
 */
template <typename TImage, typename TDisplacementField = Image<Vector<float, 2>, 2>>
class HierarchicalLucasKanadeFlowImageFilter : public ImageToImageFilter<TImage, TDisplacementField>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(HierarchicalLucasKanadeFlowImageFilter);

  using Self = HierarchicalLucasKanadeFlowImageFilter;
  using Superclass = ImageToImageFilter<TImage, TDisplacementField>;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(HierarchicalLucasKanadeFlowImageFilter, ImageToImageFilter);

  static_assert(TImage::ImageDimension == 2, "HierarchicalLucasKanadeFlowImageFilter works on 2-D images");
  using ImageType = TImage;
  using DisplacementFieldType = TDisplacementField;

  /** A row-major image of Width x Height floats: one pyramid level, one flow component. */
  struct Plane
  {
    unsigned int       Width{ 0 };
    unsigned int       Height{ 0 };
    std::vector<float> Values;
  };

  void
  SetFixedImage(const ImageType * image)
  {
    this->SetNthInput(0, const_cast<ImageType *>(image));
  }
  void
  SetMovingImage(const ImageType * image)
  {
    this->SetNthInput(1, const_cast<ImageType *>(image));
  }

  /** Pyramid levels; 0 (default): as many as keep the coarsest level at least MinimumLevelSize pixels wide
   * and high, at most 6. */
  itkSetMacro(NumberOfLevels, unsigned int);
  itkGetConstMacro(NumberOfLevels, unsigned int);

  /** Smallest width and height of the coarsest level when the number of levels is automatic. Default 12. */
  itkSetClampMacro(MinimumLevelSize, unsigned int, 4, NumericTraits<unsigned int>::max());
  itkGetConstMacro(MinimumLevelSize, unsigned int);

  /** Least-squares steps per level. Default 3; in [1, 100]. */
  itkSetClampMacro(NumberOfIterations, unsigned int, 1, 100);
  itkGetConstMacro(NumberOfIterations, unsigned int);

  /** The summation window is a box of this radius (pixels) applied twice: triangle weights of half width
   * 2 x WindowRadius. Default 2 (9 x 9 pixels); in [1, 20]. */
  itkSetClampMacro(WindowRadius, unsigned int, 1, 20);
  itkGetConstMacro(WindowRadius, unsigned int);

  /** Tikhonov weight relative to the mean structure-tensor trace. Default 0.02; >= 0. */
  itkSetClampMacro(Regularization, double, 0.0, NumericTraits<double>::max());
  itkGetConstMacro(Regularization, double);

  /** The flow (pixel units) from fixed to moving, both Width x Height row-major; u and v are resized. Throws when
   * the sizes differ or the images are smaller than 2 x 2. */
  void
  EstimateFlow(const Plane & fixed, const Plane & moving, Plane & u, Plane & v) const;

  /** Moving sampled at x + factor (u, v)(x) (pixel units) into out, clamped at the border: bilinear, or
   * Catmull-Rom cubic, which blurs less (a bilinear sample half-way between pixels is their mean). */
  static void
  WarpPlane(const Plane & moving, const Plane & u, const Plane & v, float factor, Plane & out, bool cubic = false);

protected:
  HierarchicalLucasKanadeFlowImageFilter();
  ~HierarchicalLucasKanadeFlowImageFilter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

  void
  VerifyPreconditions() ITKv5_CONST override;
  void
  GenerateInputRequestedRegion() override;
  void
  EnlargeOutputRequestedRegion(DataObject * output) override;
  void
  GenerateData() override;

private:
  static float
  SampleCubic(const Plane & plane, float x, float y);
  unsigned int
  LevelsFor(unsigned int width, unsigned int height) const;
  static void
  Reduce(const Plane & in, Plane & out);
  static void
  Expand(const Plane & coarse, unsigned int width, unsigned int height, Plane & fine);
  static void
  BoxSum(const Plane & in, unsigned int radius, Plane & out, std::vector<float> & scratch);
  void
  WindowSum(const Plane & in, Plane & out, Plane & temporary, std::vector<float> & scratch) const;
  void
  RefineLevel(const Plane & fixed, const Plane & moving, Plane & u, Plane & v) const;

  unsigned int m_NumberOfLevels{ 0 };
  unsigned int m_MinimumLevelSize{ 12 };
  unsigned int m_NumberOfIterations{ 3 };
  unsigned int m_WindowRadius{ 2 };
  double       m_Regularization{ 0.02 };
};
} // end namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkHierarchicalLucasKanadeFlowImageFilter.hxx"
#endif

#endif
