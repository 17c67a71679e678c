/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkDynamicSurfaceResultWriter_h
#define itkDynamicSurfaceResultWriter_h

#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkDynamicSurfaceReportWriter.h"

#include <functional>
#include <vector>
#include <string>

namespace itk {
/** \class DynamicSurfaceResultWriter
 * \brief Writes a dynamic surface's results into a folder, all or nothing: the composite's
 * (SetReconstruction), or frame meshes of any pipeline (SetImage, SetFrameMeshes).
 *
 * frame_NNN.vtp (VTK XML PolyData per frame: triangles, outward point normals, the persistent vertex
 * identifiers as point data "VertexId"), surface.pvd (a ParaView time series, times in seconds),
 * volumes.csv (frame, time_s, volume_ml), summary.json (EDV, ESV, stroke volume, EF, the ED and ES
 * frames, the settings, per-stage times, mesh statistics; DynamicSurfaceSummary), report.html (the visual report,
 * DynamicSurfaceReportWriter; unless WriteReport is off) and, on request, frame_NNN.vtk (legacy) or
 * frame_NNN.obj. Everything is written into a temporary folder beside the target and renamed into place
 * at the end, so an interrupted run leaves no folder that looks complete. The temporary folder is named
 * `.TARGET.partial-HOST-PID-N`: one left by a process of this host that is gone (killed while writing) is
 * removed by the next Write() to the same target (GetRemovedPartialFolders()); a live process's, or another
 * host's on a shared file system, is left alone. A target folder that holds files is refused unless
 * Overwrite is on.
 * \ingroup DynamicSurface
 */
class DynamicSurfaceResultWriter : public Object
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(DynamicSurfaceResultWriter);

  using Self = DynamicSurfaceResultWriter;
  using Superclass = Object;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;

  itkNewMacro(Self);
  itkTypeMacro(DynamicSurfaceResultWriter, Object);

  using ImageType = DynamicSurfaceResult::ImageType;

  /** The updated reconstruction to write; it wins over SetImage and SetFrameMeshes. */
  itkSetConstObjectMacro(Reconstruction, DynamicSurfaceReconstructionFilter);
  itkGetConstObjectMacro(Reconstruction, DynamicSurfaceReconstructionFilter);

  /** Or meshes from any pipeline: the 4-D image they were made from, and one closed, outward-oriented triangle mesh
   * per frame of it. Write() brings the image and each mesh up to date first (Update()), as ITK's writers do; the
   * volumes, end-diastole (the largest), end-systole (the smallest) and EF are the meshes' own
   * (DynamicSurfaceResult::FromMeshes), and summary.json and the report have no settings or stage times. */
  itkSetConstObjectMacro(Image, ImageType);
  itkGetConstObjectMacro(Image, ImageType);
  void
  SetFrameMeshes(const std::vector<DynamicSurfaceMesh::ConstPointer> & meshes)
  {
    m_FrameMeshes = meshes;
    this->Modified();
  }
  const std::vector<DynamicSurfaceMesh::ConstPointer> &
  GetFrameMeshes() const
  {
    return m_FrameMeshes;
  }

  /** The folder to write. */
  itkSetStringMacro(OutputDirectory);
  itkGetStringMacro(OutputDirectory);

  /** Replace a folder that holds files. Default off. */
  itkSetMacro(Overwrite, bool);
  itkGetConstMacro(Overwrite, bool);
  itkBooleanMacro(Overwrite);

  /** Write report.html beside the meshes (DynamicSurfaceReportWriter). Default on. */
  itkSetMacro(WriteReport, bool);
  itkGetConstMacro(WriteReport, bool);
  itkBooleanMacro(WriteReport);
  /** The report's writer, to give it references (AddReferenceLabels); Write() sets its result, input description
   * and file. */
  DynamicSurfaceReportWriter *
  GetReportWriter()
  {
    return m_ReportWriter;
  }

  /** Extra mesh format per frame: "" (none, default), "vtk" (legacy) or "obj". */
  itkSetStringMacro(ExtraMeshFormat);
  itkGetStringMacro(ExtraMeshFormat);

  /** Free-form JSON text merged into summary.json under "input" (what was read, and from where). */
  itkSetStringMacro(InputDescription);
  itkGetStringMacro(InputDescription);

  /** Called with the temporary folder before it is renamed into place, to add files of the caller's
   * (the demo's ground truth) under the same all-or-nothing rule. */
  void
  SetExtraFilesWriter(std::function<void(const std::string & folder)> writer)
  {
    m_ExtraFilesWriter = std::move(writer);
  }

  /** Checks that the folder may be written (raises otherwise), before any work is done. */
  void
  CheckOutputDirectory() const;

  void
  Write();

  /** The temporary folder name's start for a target: `.TARGET.partial-HOST-PID-` of this process, so that a
   * signal handler can find and remove it. */
  static std::string
  PartialFolderPrefix(const std::string & outputDirectory);

  /** After Write(): the temporary folders of dead processes of this host that it removed. */
  const std::vector<std::string> &
  GetRemovedPartialFolders() const
  {
    return m_RemovedPartialFolders;
  }

protected:
  DynamicSurfaceResultWriter()
      : m_ReportWriter(DynamicSurfaceReportWriter::New())
  {
  }
  ~DynamicSurfaceResultWriter() override = default;
  void
  PrintSelf(std::ostream & os, Indent indent) const override;

private:
  /** The result to write, its inputs brought up to date; raises when there is none. */
  DynamicSurfaceResult
  UpdatedResult() const;

  DynamicSurfaceReconstructionFilter::ConstPointer m_Reconstruction;
  ImageType::ConstPointer                          m_Image;
  std::vector<DynamicSurfaceMesh::ConstPointer>    m_FrameMeshes;
  std::string                                      m_OutputDirectory;
  bool                                             m_Overwrite{ false };
  bool                                             m_WriteReport{ true };
  DynamicSurfaceReportWriter::Pointer              m_ReportWriter;
  std::string                                      m_ExtraMeshFormat;
  std::string                                      m_InputDescription;
  std::function<void(const std::string &)>         m_ExtraFilesWriter;
  std::vector<std::string>                         m_RemovedPartialFolders;
};
} // end namespace itk

#endif
