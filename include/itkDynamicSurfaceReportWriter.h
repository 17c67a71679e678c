/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDynamicSurfaceReportWriter_h
#define itkDynamicSurfaceReportWriter_h

#include "itkDynamicSurfaceResult.h"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <map>
#include <vector>
#include <string>

namespace itk {
/** \class DynamicSurfaceReportWriter
 * \brief Writes a reconstruction's visual report: one self-contained HTML file a person checks in one look.
 *
 * It holds the summary (EDV, ESV, SV, EF, the ED and ES frames with their times, the cycle length and heart rate
 * where the input gives frame times), the warnings a person must see, the volume-time curve, every slice of the
 * stack at end-diastole and end-systole with the mesh's cut drawn over the image in its own pixel grid, the
 * per-frame table, the settings, the input's geometry and the stage times. The numbers are summary.json's
 * (DynamicSurfaceSummary). Pictures are SVG painted by VTK (vtkChartXY, vtkContext2D) with the image slices as
 * embedded PNG: no display, no network, no script.
 *
 * A reference (an expert's label image of a frame, AddReferenceLabels, or contours, AddReferenceContour) is drawn in
 * green over that frame's slices, each slice with its Dice and the mean distance of the reference's outline to the
 * mesh's cut (SliceOutlines), the frame's volumes side by side, and the reference's EF where two or more frames have
 * one.
 *
 * Warnings beyond the reconstruction's own (GetWarnings()): a first mesh that needed a fallback, frames with
 * unrepaired turned triangles, and a surface that touches the box's sides (the box may be too small).
 * \ingroup DynamicSurface
 */
class DynamicSurfaceReportWriter : public Object
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(DynamicSurfaceReportWriter);

  using Self = DynamicSurfaceReportWriter;
  using Superclass = Object;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(DynamicSurfaceReportWriter, Object);

  /** The updated reconstruction to report; it wins over SetResult. */
  itkSetConstObjectMacro(Reconstruction, DynamicSurfaceReconstructionFilter);
  itkGetConstObjectMacro(Reconstruction, DynamicSurfaceReconstructionFilter);

  /** Or meshes of any pipeline (DynamicSurfaceResult::FromMeshes): the report then has no settings, stage times
   * or tracker counts, and its pictures show the meshes' bounds and 10 mm around them. */
  void
  SetResult(const DynamicSurfaceResult & result)
  {
    m_Result = result;
    this->Modified();
  }

  /** The HTML file to write. */
  itkSetStringMacro(FileName);
  itkGetStringMacro(FileName);

  /** Free-form JSON text describing the input (as DynamicSurfaceResultWriter takes it). */
  itkSetStringMacro(InputDescription);
  itkGetStringMacro(InputDescription);

  /** Also every frame of every slice, small, one strip per slice (a larger file: a picture per slice and frame).
   * Default off. */
  itkSetMacro(EveryFrame, bool);
  itkGetConstMacro(EveryFrame, bool);
  itkBooleanMacro(EveryFrame);

  using LabelImageType = Image<unsigned short, 3>;

  /** An expert's label image of one frame, in the input's grid (x, y, z): its pixels of value Label are the cavity.
   * Write() raises when it does not fit the reconstruction (CheckReferenceLabels). */
  void
  AddReferenceLabels(unsigned int frame, const LabelImageType * labels, unsigned short label)
  {
    if (m_References.count(frame) > 0 && !m_References[frame].contours.empty())
    {
      itkExceptionMacro("frame " << frame << " already has reference contours; give contours or labels per frame");
    }
    m_References[frame] = { labels, label, {} };
    this->Modified();
  }

  /** An expert's contour on one slice of one frame: a closed polygon in that slice's pixel coordinates (column,
   * row), as Sunnybrook's contour files give it. A frame's reference is contours or a label image, not both; Write()
   * raises when a slice or frame is not the image's. */
  void
  AddReferenceContour(unsigned int frame, unsigned int slice, const std::vector<std::array<double, 2>> & polygon);

  void
  ClearReferences()
  {
    m_References.clear();
    this->Modified();
  }

  /** Raises, saying what is wrong, unless the frame is one of the image's, the label image has the image's slices
   * (x, y, z sizes) and some pixel has the label: a check to make before the work starts. */
  static void
  CheckReferenceLabels(const DynamicSurfaceReconstructionFilter::ImageType * image,
                       unsigned int                                          frame,
                       const LabelImageType *                                labels,
                       unsigned short                                        label);

  /** The label image's one label other than 0; raises when it has none or several (then the label must be given). */
  static unsigned short
  OnlyLabel(const LabelImageType * labels);

  /** Writes the report of the reconstruction or the result that was set. */
  void
  Write();

  /** Writes the report of a result whose summary (DynamicSurfaceSummary) the caller has already made: the result
   * writer writes both, and the summary is made once. */
  void
  Write(const DynamicSurfaceResult & result, const nlohmann::json & summary);

  /** One reference frame's agreement with the mesh, as the report's table "Against the reference" gives it. */
  struct ReferenceAgreement
  {
    unsigned int frame{ 0 };
    std::string  reference;              // "label N" or "contours"
    double       referenceVolume{ 0.0 }; // ml: a label image's voxels, or contours' areas times the slice spacing
    double       meshVolume{ 0.0 };      // ml
    unsigned int slices{ 0 };            // the reference's slices at this frame
    double       meanDice{ 0.0 };        // over those slices (0 where the mesh does not reach one)
    unsigned int cutSlices{ 0 };         // the slices the mesh reaches
    double       meanDistance{ 0.0 };    // mm, the reference's outline to the mesh's cut, over cutSlices
  };
  /** After Write(): each reference frame's agreement, in the report's order (ED, ES, then the others). */
  const std::vector<ReferenceAgreement> &
  GetReferenceAgreement() const
  {
    return m_ReferenceAgreement;
  }

  /** The report-level warnings (see the class's description) for a result, one line each. */
  static std::vector<std::string>
  ReportWarnings(const DynamicSurfaceResult & result);

protected:
  DynamicSurfaceReportWriter() = default;
  ~DynamicSurfaceReportWriter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

private:
  // Raises unless every reference's frame and slices are the image's.
  void
  CheckReferences(const DynamicSurfaceReconstructionFilter::ImageType * image) const;
  // The slice galleries of ED, ES and each reference's frame, and the table of the agreement with the references
  // (which it keeps in m_ReferenceAgreement).
  std::string
  GalleriesAndAgreement(const DynamicSurfaceResult & result, const nlohmann::json & summary);

  DynamicSurfaceReconstructionFilter::ConstPointer m_Reconstruction;
  DynamicSurfaceResult                             m_Result;
  std::string                                      m_FileName;
  std::string                                      m_InputDescription;
  bool                                             m_EveryFrame{ false };
  struct Reference
  {
    LabelImageType::ConstPointer                               labels; // a label image, or
    unsigned short                                             label{ 0 };
    std::map<unsigned int, std::vector<std::array<double, 2>>> contours; // per slice, in pixel coordinates
  };
  std::map<unsigned int, Reference> m_References;
  std::vector<ReferenceAgreement>   m_ReferenceAgreement;
};
} // end namespace itk

#endif
