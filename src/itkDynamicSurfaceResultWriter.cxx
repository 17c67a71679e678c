/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkDynamicSurfaceResultWriter.h"
#include "itkMeshPolyDataBridge.h"
#include "itkDynamicSurfaceSummary.h"

#include <nlohmann/json.hpp>
#include <vtkDoubleArray.h>
#include <vtkOBJWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkPolyDataWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <random>
#include <regex>
#include <sstream>
#include <unistd.h>

namespace itk {
namespace fs = std::filesystem;

namespace {
// summary.json's "reference": each reference frame's agreement, and the reference's own EF where it has two
// frames or more (from its largest and smallest volumes, as the report gives it).
nlohmann::json
ReferenceSummary(const std::vector<DynamicSurfaceReportWriter::ReferenceAgreement> & agreement)
{
  nlohmann::json frames = nlohmann::json::array();
  for (const auto & a : agreement)
  {
    frames.push_back({ { "frame", a.frame },
                       { "reference", a.reference },
                       { "reference_volume_ml", a.referenceVolume },
                       { "mesh_volume_ml", a.meshVolume },
                       { "slices", a.slices },
                       { "mean_slice_dice", a.meanDice },
                       { "slices_reached", a.cutSlices },
                       { "mean_distance_mm", a.cutSlices > 0 ? nlohmann::json(a.meanDistance) : nlohmann::json() } });
  }
  nlohmann::json reference = { { "frames", frames } };
  if (agreement.size() >= 2)
  {
    const auto byVolume = [](const auto & a, const auto & b) { return a.referenceVolume < b.referenceVolume; };
    const auto largest = *std::max_element(agreement.begin(), agreement.end(), byVolume);
    const auto smallest = *std::min_element(agreement.begin(), agreement.end(), byVolume);
    reference["end_diastolic_frame"] = largest.frame;
    reference["end_systolic_frame"] = smallest.frame;
    reference["ejection_fraction"] = (largest.referenceVolume - smallest.referenceVolume) / largest.referenceVolume;
  }
  return reference;
}

std::string
HostName()
{
  char name[256] = { 0 };
  if (gethostname(name, sizeof(name) - 1) != 0)
  {
    return "host";
  }
  std::string host(name);
  std::replace(host.begin(), host.end(), '-', '_'); // the name's fields are split at '-'
  return host;
}

// `.TARGET.partial-HOST-PID-N` folders beside the target whose process, on this host, is gone: an earlier run
// killed while writing (SIGKILL, a power cut; SIGINT and SIGTERM are the program's to clean up).
std::vector<std::string>
RemoveDeadPartialFolders(const fs::path & target)
{
  std::vector<std::string> removed;
  const std::string        prefix = "." + target.filename().string() + ".partial-" + HostName() + "-";
  std::error_code          error;
  for (const auto & entry : fs::directory_iterator(target.parent_path(), error))
  {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.compare(0, prefix.size(), prefix) != 0)
    {
      continue;
    }
    const std::string rest = name.substr(prefix.size());
    const auto        dash = rest.find('-');
    if (dash == std::string::npos || dash == 0 || rest.find_first_not_of("0123456789") != dash)
    {
      continue;
    }
    const pid_t pid = static_cast<pid_t>(std::stol(rest.substr(0, dash)));
    const bool  alive = kill(pid, 0) == 0 || errno == EPERM;
    if (!alive && fs::remove_all(entry.path(), error) != static_cast<std::uintmax_t>(-1))
    {
      removed.push_back(entry.path().string());
    }
  }
  return removed;
}

std::string
FrameName(unsigned int frame, const std::string & extension)
{
  std::ostringstream name;
  name << "frame_" << std::setw(3) << std::setfill('0') << frame << "." << extension;
  return name.str();
}

// The polydata of a frame: triangles, outward point normals, VertexId.
vtkSmartPointer<vtkPolyData>
FramePolyData(const DynamicSurfaceMesh * mesh)
{
  auto polyData = TriangleMeshToPolyData(mesh);
  auto ids = vtkSmartPointer<vtkDoubleArray>::New();
  ids->SetName("VertexId");
  ids->SetNumberOfTuples(polyData->GetNumberOfPoints());
  vtkIdType i = 0;
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it, ++i)
  {
    ids->SetValue(i, static_cast<double>(PersistentVertexId(mesh, it.Index())));
  }
  polyData->GetPointData()->AddArray(ids);
  // The triangles already face outward: VTK only averages their normals at the points.
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(polyData);
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> result = normals->GetOutput();
  return result;
}

template <typename TWriter>
void
WriteWith(vtkPolyData * polyData, const fs::path & path)
{
  auto writer = vtkSmartPointer<TWriter>::New();
  writer->SetInputData(polyData);
  writer->SetFileName(path.string().c_str());
  if (writer->Write() != 1)
  {
    itkGenericExceptionMacro("could not write " << path.string());
  }
}
// Whether a folder entry is one this writer (or the program's demo, its truth/ folder) writes: --overwrite
// replaces a run's folder, never a folder that holds anything else.
bool
IsFileOfARun(const fs::path & entry)
{
  static const std::regex frame("frame_[0-9]{3,}\\.(vtp|vtk|obj)");
  const std::string       name = entry.filename().string();
  return name == "surface.pvd" || name == "volumes.csv" || name == "summary.json" || name == "report.html" ||
         (name == "truth" && fs::is_directory(entry)) || std::regex_match(name, frame);
}
} // namespace

void
DynamicSurfaceResultWriter::CheckOutputDirectory() const
{
  if (m_OutputDirectory.empty())
  {
    itkExceptionMacro("no output folder given");
  }
  const fs::path target(m_OutputDirectory);
  if (fs::exists(target) && !fs::is_directory(target))
  {
    itkExceptionMacro("the output '" << m_OutputDirectory << "' exists and is not a folder; choose a folder");
  }
  if (fs::exists(target) && !fs::is_empty(target) && !m_Overwrite)
  {
    itkExceptionMacro("the output folder '" << m_OutputDirectory
                                            << "' holds other files; choose a new folder or pass --overwrite");
  }
  if (fs::exists(target) && !fs::is_empty(target) && m_Overwrite)
  {
    if (!fs::exists(target / "summary.json"))
    {
      itkExceptionMacro("the output folder '" << m_OutputDirectory
                                              << "' is not an earlier run's (it has no summary.json); --overwrite "
                                                 "replaces only a run's folder: choose a new folder");
    }
    for (const auto & entry : fs::directory_iterator(target))
    {
      if (!IsFileOfARun(entry.path()))
      {
        itkExceptionMacro("the output folder '" << m_OutputDirectory << "' holds " << entry.path().filename()
                                                << ", which is not a run's file; --overwrite replaces only a run's "
                                                   "files: move it or choose a new folder");
      }
    }
  }
  if (m_ExtraMeshFormat != "" && m_ExtraMeshFormat != "vtk" && m_ExtraMeshFormat != "obj")
  {
    itkExceptionMacro("unknown extra mesh format '" << m_ExtraMeshFormat << "'; allowed: vtk, obj");
  }
}

std::string
DynamicSurfaceResultWriter::PartialFolderPrefix(const std::string & outputDirectory)
{
  const fs::path target = fs::absolute(fs::path(outputDirectory)).lexically_normal();
  return "." + target.filename().string() + ".partial-" + HostName() + "-" + std::to_string(getpid()) + "-";
}

DynamicSurfaceResult
DynamicSurfaceResultWriter::UpdatedResult() const
{
  if (m_Reconstruction != nullptr)
  {
    return DynamicSurfaceResult::FromReconstruction(m_Reconstruction);
  }
  if (m_Image == nullptr && m_FrameMeshes.empty())
  {
    itkExceptionMacro("nothing to write: set an updated DynamicSurfaceReconstructionFilter, or an image and its "
                      "frame meshes");
  }
  // Inputs are held const, as ITK's writers hold theirs; updating them runs the pipelines that make them.
  if (m_Image != nullptr)
  {
    const_cast<ImageType *>(m_Image.GetPointer())->Update();
  }
  std::vector<const DynamicSurfaceMesh *> meshes;
  for (const auto & mesh : m_FrameMeshes)
  {
    if (mesh != nullptr)
    {
      const_cast<DynamicSurfaceMesh *>(mesh.GetPointer())->Update();
    }
    meshes.push_back(mesh);
  }
  return DynamicSurfaceResult::FromMeshes(m_Image, meshes);
}

void
DynamicSurfaceResultWriter::Write()
{
  this->CheckOutputDirectory();
  const DynamicSurfaceResult result = this->UpdatedResult();
  const fs::path             target = fs::absolute(fs::path(m_OutputDirectory)).lexically_normal();
  fs::create_directories(target.parent_path());
  m_RemovedPartialFolders = RemoveDeadPartialFolders(target);
  std::random_device random;
  const fs::path     partial = target.parent_path() / (PartialFolderPrefix(target.string()) + std::to_string(random()));
  fs::create_directories(partial);
  try
  {
    const double frameSeconds = result.image->GetSpacing()[3];
    const double origin = result.image->GetOrigin()[3];

    std::ofstream pvd(partial / "surface.pvd");
    pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
    std::ofstream csv(partial / "volumes.csv");
    csv << "frame,time_s,volume_ml\n";
    for (unsigned int f = 0; f < result.meshes.size(); ++f)
    {
      auto polyData = FramePolyData(result.meshes[f]);
      WriteWith<vtkXMLPolyDataWriter>(polyData, partial / FrameName(f, "vtp"));
      if (m_ExtraMeshFormat == "vtk")
      {
        WriteWith<vtkPolyDataWriter>(polyData, partial / FrameName(f, "vtk"));
      }
      else if (m_ExtraMeshFormat == "obj")
      {
        WriteWith<vtkOBJWriter>(polyData, partial / FrameName(f, "obj"));
      }
      const double time = origin + f * frameSeconds;
      pvd << "    <DataSet timestep=\"" << std::setprecision(10) << time << "\" part=\"0\" file=\""
          << FrameName(f, "vtp") << "\"/>\n";
      csv << f << "," << std::setprecision(10) << time << "," << result.volumes[f] / 1000.0 << "\n";
    }
    pvd << "  </Collection>\n</VTKFile>\n";
    pvd.close();
    csv.close();

    nlohmann::json summary = DynamicSurfaceSummary(result, m_InputDescription);
    if (m_WriteReport)
    {
      m_ReportWriter->SetInputDescription(m_InputDescription);
      m_ReportWriter->SetFileName((partial / "report.html").string());
      m_ReportWriter->Write(result, summary);
      // The report measured the mesh against the references: summary.json holds the same numbers, for a
      // program (a cohort's table) to read.
      if (!m_ReportWriter->GetReferenceAgreement().empty())
      {
        summary["reference"] = ReferenceSummary(m_ReportWriter->GetReferenceAgreement());
      }
    }
    std::ofstream(partial / "summary.json") << std::setw(2) << summary << std::endl;

    if (m_ExtraFilesWriter)
    {
      m_ExtraFilesWriter(partial.string());
    }
    // All written: put the folder in place.
    if (fs::exists(target))
    {
      fs::remove_all(target);
    }
    fs::rename(partial, target);
  }
  catch (...)
  {
    std::error_code ignored;
    fs::remove_all(partial, ignored);
    throw;
  }
}

void
DynamicSurfaceResultWriter::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "OutputDirectory: " << m_OutputDirectory << std::endl;
  os << indent << "Overwrite: " << m_Overwrite << std::endl;
  os << indent << "ExtraMeshFormat: " << m_ExtraMeshFormat << std::endl;
  os << indent << "WriteReport: " << m_WriteReport << std::endl;
  os << indent << "Reconstruction: " << m_Reconstruction.GetPointer() << std::endl;
  os << indent << "Image: " << m_Image.GetPointer() << std::endl;
  os << indent << "FrameMeshes: " << m_FrameMeshes.size() << std::endl;
  itkPrintSelfObjectMacro(ReportWriter);
  os << indent << "InputDescription: " << m_InputDescription.size() << " characters" << std::endl;
  os << indent << "RemovedPartialFolders: " << m_RemovedPartialFolders.size() << std::endl;
}

} // end namespace itk
