/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// dynamic-surface: a 4-D cine MR image (a file or a DICOM folder) to one closed mesh per frame, the
// volumes and the ejection fraction. Run with --help for the flags.
#include "DynamicSurfaceCommandLine.h"
#include "DynamicSurfaceInterruption.h"
#include "itkCardiacPhantomImageSource.h"
#include "itkDicomCineSeriesReader.h"
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkDynamicSurfaceResultWriter.h"
#include "itkExceptionDescription.h"
#include "itkImageFileCompleteness.h"
#include "itkImageFileReader.h"
#include "itkLeftVentricleFinder.h"
#include "itkMeshPolyDataBridge.h"
#include "itkMeshSurfaceDistance.h"

#include <nlohmann/json.hpp>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <new>
#include <optional>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using ImageType = itk::DynamicSurfaceReconstructionFilter::ImageType;

namespace {
using Options = dynamic_surface::CommandLineOptions;

// No box given: LeftVentricleFinder's box and seed, said and recorded (summary.json "input"); it throws, and the
// program exits 2 asking for a box, when it is not sure.
// A box that runs past the image is cut to it, and the user is told (always, --quiet or not) and summary.json
// records the box given: its centre, the default seed, would otherwise lie off the chamber.
itk::PhysicalBox
ClippedToImage(const itk::PhysicalBox & given, const ImageType * image, nlohmann::json & description)
{
  if (given.IsEmpty())
  {
    return given; // refused below, with the message for an empty box
  }
  const itk::PhysicalBox clipped = given.ClippedTo(image);
  if (clipped.IsEmpty())
  {
    std::ostringstream message;
    message << "the box " << given << " (mm) does not overlap the image, which covers "
            << given.Grown(1e30).ClippedTo(image) << " along the box's axes";
    throw std::invalid_argument(message.str());
  }
  bool cut = false;
  for (unsigned int d = 0; d < 3; ++d)
  {
    cut =
      cut || clipped.GetLower()[d] > given.GetLower()[d] + 1e-3 || clipped.GetUpper()[d] < given.GetUpper()[d] - 1e-3;
  }
  if (!cut)
  {
    return given;
  }
  std::cerr << "dynamic-surface: warning: the box " << given << " runs past the image; cut to " << clipped
            << " (the image's extent along the box's axes)" << std::endl;
  description["bbox_given_mm"] = { given.GetLower()[0], given.GetLower()[1], given.GetLower()[2],
                                   given.GetUpper()[0], given.GetUpper()[1], given.GetUpper()[2] };
  return clipped;
}

itk::PhysicalBox
FindLeftVentricle(const ImageType *                                image,
                  const Options &                                  o,
                  std::optional<itk::PhysicalBox::PointType> &     seed,
                  nlohmann::json &                                 description,
                  const std::function<void(const std::string &)> & say)
{
  auto finder = itk::LeftVentricleFinder<ImageType>::New();
  finder->SetInput(image);
  finder->Update();
  const auto & box = finder->GetBox();
  const auto & point = finder->GetSeedPoint();
  if (!o.hasSeed)
  {
    seed = point;
  }
  std::ostringstream text;
  text << "found the left ventricle: box " << box << ", seed " << point << " mm, frame " << finder->GetReferenceFrame()
       << ", confidence " << std::setprecision(2) << finder->GetConfidence();
  say(text.str());
  nlohmann::json direction = nlohmann::json::array();
  for (unsigned int r = 0; r < 3; ++r)
  {
    for (unsigned int c = 0; c < 3; ++c)
    {
      direction.push_back(box.GetDirection()[r][c]);
    }
  }
  description["left_ventricle_finder"] = {
    { "box_lower_mm", { box.GetLower()[0], box.GetLower()[1], box.GetLower()[2] } },
    { "box_upper_mm", { box.GetUpper()[0], box.GetUpper()[1], box.GetUpper()[2] } },
    { "box_direction", direction },
    { "seed_mm", { point[0], point[1], point[2] } },
    { "frame", finder->GetReferenceFrame() },
    { "confidence", finder->GetConfidence() },
    { "seed_used", !o.hasSeed }
  };
  return box;
}

// An image file's header, checked before ITK parses it (ImageFileCompleteness); `unreadable` is the refusal when no
// ITK reader takes the file.
itk::ImageIOBase::Pointer
ReadImageHeader(const std::string & path, const std::string & unreadable)
{
  auto io = itk::ImageIOFactory::CreateImageIO(path.c_str(), itk::ImageIOFactory::IOFileModeEnum::ReadMode);
  if (io == nullptr)
  {
    throw std::invalid_argument(unreadable);
  }
  io->SetFileName(path);
  itk::ImageFileCompleteness::VerifyHeader(path);
  io->ReadImageInformation();
  return io;
}

// The input image; from a DICOM folder also each file's InstanceNumber, as [slice][phase] (for contour files).
ImageType::Pointer
ReadInput(const std::string &              input,
          const std::string &              series,
          nlohmann::json &                 description,
          std::vector<std::vector<long>> & instanceNumbers)
{
  if (!fs::exists(input))
  {
    throw std::invalid_argument("the input '" + input + "' does not exist");
  }
  if (fs::is_directory(input))
  {
    auto reader = itk::DicomCineSeriesReader::New();
    reader->SetDirectory(input);
    reader->SetSeriesInstanceUID(series);
    reader->Update();
    instanceNumbers = reader->GetInstanceNumbers();
    description = { { "dicom_folder", fs::absolute(input).string() },
                    { "series", series },
                    { "slices", reader->GetFileNames().size() },
                    { "phases", reader->GetFileNames().front().size() } };
    ImageType::Pointer image = reader->GetOutput();
    image->DisconnectPipeline();
    return image;
  }
  if (!series.empty())
  {
    throw std::invalid_argument("--series chooses among the series of a DICOM folder; '" + input + "' is a file");
  }
  // Read the file's own dimension first: a 3-D image is a clear error, not a silent misread.
  const auto io =
    ReadImageHeader(input, "'" + input + "' is not an image ITK can read (.mha .mhd .nrrd .nii .nii.gz) nor a folder");
  if (io->GetNumberOfDimensions() != 4)
  {
    throw std::invalid_argument("'" + input + "' is a " + std::to_string(io->GetNumberOfDimensions()) +
                                "-D image; give a 4-D image (x, y, z, t) or a DICOM cine folder");
  }
  // ITK's readers fill a short file's missing voxels with zeros: a truncated file is an error, before the work.
  const auto completeness = itk::ImageFileCompleteness::Verify(input, io);
  auto       reader = itk::ImageFileReader<ImageType>::New();
  reader->SetFileName(input);
  reader->Update();
  description = { { "file", fs::absolute(input).string() }, { "file_length_checked", completeness.checked } };
  ImageType::Pointer image = reader->GetOutput();
  image->DisconnectPipeline();
  return image;
}

// An expert's label image (3-D), checked to the end of its pixel data as the input is.
itk::DynamicSurfaceReportWriter::LabelImageType::Pointer
ReadReferenceLabels(const std::string & path)
{
  using LabelImageType = itk::DynamicSurfaceReportWriter::LabelImageType;
  if (!fs::is_regular_file(path))
  {
    throw std::invalid_argument("--reference-labels: no file '" + path + "'");
  }
  const auto io = ReadImageHeader(path, "--reference-labels: '" + path + "' is not an image file ITK can read");
  if (io->GetNumberOfDimensions() != 3)
  {
    throw std::invalid_argument("--reference-labels: '" + path + "' is a " +
                                std::to_string(io->GetNumberOfDimensions()) +
                                "-D image; give a 3-D label image of one frame");
  }
  itk::ImageFileCompleteness::Verify(path, io);
  auto reader = itk::ImageFileReader<LabelImageType>::New();
  reader->SetFileName(path);
  reader->Update();
  LabelImageType::Pointer labels = reader->GetOutput();
  labels->DisconnectPipeline();
  return labels;
}

// The endocardial contours of a Sunnybrook-style folder (IM-0001-NNNN-icontour-manual.txt: "x y" per line, pixel
// coordinates of the image whose InstanceNumber is NNNN) as the report's references, each on its slice and frame.
void
AddReferenceContours(const std::string &                    folder,
                     const std::vector<std::vector<long>> & instanceNumbers,
                     itk::DynamicSurfaceReportWriter *      report)
{
  if (!fs::is_directory(folder))
  {
    throw std::invalid_argument("--reference: '" + folder + "' is not a folder");
  }
  if (instanceNumbers.empty())
  {
    throw std::invalid_argument(
      "--reference: contour files name their images by DICOM InstanceNumber: the input must be a "
      "DICOM folder");
  }
  std::map<long, std::pair<unsigned int, unsigned int>> where; // instance -> slice, phase
  for (unsigned int slice = 0; slice < instanceNumbers.size(); ++slice)
  {
    for (unsigned int phase = 0; phase < instanceNumbers[slice].size(); ++phase)
    {
      where[instanceNumbers[slice][phase]] = { slice, phase };
    }
  }
  const std::regex      name("IM-[0-9]+-([0-9]+)-icontour-manual\\.txt");
  std::vector<fs::path> files;
  for (const auto & entry : fs::directory_iterator(folder))
  {
    if (std::regex_match(entry.path().filename().string(), name))
    {
      files.push_back(entry.path());
    }
  }
  if (files.empty())
  {
    throw std::invalid_argument("--reference: '" + folder +
                                "' holds no endocardial contour file (IM-0001-NNNN-icontour-manual.txt)");
  }
  std::sort(files.begin(), files.end());
  for (const auto & file : files)
  {
    std::smatch       match;
    const std::string filename = file.filename().string();
    std::regex_match(filename, match, name);
    const long instance = std::stol(match[1]);
    const auto found = where.find(instance);
    if (found == where.end())
    {
      throw std::invalid_argument("--reference: " + filename + " was drawn on image " + std::to_string(instance) +
                                  ", which is not in the input's series");
    }
    std::vector<std::array<double, 2>> polygon;
    std::ifstream                      in(file);
    std::string                        line;
    while (std::getline(in, line))
    {
      std::istringstream words(line);
      double             x = 0.0, y = 0.0;
      if (!(words >> x >> y) || !std::isfinite(x) || !std::isfinite(y))
      {
        if (line.find_first_not_of(" \t\r") == std::string::npos)
        {
          continue;
        }
        throw std::invalid_argument("--reference: " + filename + " has a line that is not \"x y\": " + line);
      }
      polygon.push_back({ x, y });
    }
    report->AddReferenceContour(found->second.second, found->second.first, polygon);
  }
}

// A 4-D label image in the input's grid: each frame that has the cavity's label is a reference.
void
AddReferenceLabelFrames(const std::string &               path,
                        int                               givenLabel,
                        const ImageType *                 image,
                        itk::DynamicSurfaceReportWriter * report)
{
  using LabelImageType = itk::DynamicSurfaceReportWriter::LabelImageType;
  using LabelsOverTimeType = itk::Image<LabelImageType::PixelType, 4>;
  if (!fs::is_regular_file(path))
  {
    throw std::invalid_argument("--reference: no file or folder '" + path + "'");
  }
  const auto io =
    ReadImageHeader(path, "--reference: '" + path + "' is neither a contour folder nor an image ITK can read");
  if (io->GetNumberOfDimensions() == 3)
  {
    throw std::invalid_argument("--reference: '" + path +
                                "' is a 3-D label image, one frame's: give --reference-labels FRAME PATH");
  }
  if (io->GetNumberOfDimensions() != 4)
  {
    throw std::invalid_argument("--reference: '" + path + "' is a " + std::to_string(io->GetNumberOfDimensions()) +
                                "-D image; give a 4-D label image in the input's grid, or a contour folder");
  }
  itk::ImageFileCompleteness::Verify(path, io);
  auto reader = itk::ImageFileReader<LabelsOverTimeType>::New();
  reader->SetFileName(path);
  reader->Update();
  const LabelsOverTimeType * labels = reader->GetOutput();
  const auto &               size = labels->GetLargestPossibleRegion().GetSize();
  if (size != image->GetLargestPossibleRegion().GetSize())
  {
    throw std::invalid_argument("--reference: '" + path + "' is not in the input's grid (x, y, z, t sizes differ)");
  }
  const std::size_t                   frameVoxels = size[0] * size[1] * size[2];
  std::set<LabelImageType::PixelType> present;
  for (std::size_t i = 0; i < frameVoxels * size[3]; ++i)
  {
    if (labels->GetBufferPointer()[i] != 0)
    {
      present.insert(labels->GetBufferPointer()[i]);
    }
  }
  if (givenLabel <= 0 && present.size() != 1)
  {
    throw std::invalid_argument("--reference: '" + path + "' has " + std::to_string(present.size()) +
                                " labels; say which is the cavity (--reference-label N)");
  }
  const auto   label = givenLabel > 0 ? static_cast<LabelImageType::PixelType>(givenLabel) : *present.begin();
  unsigned int frames = 0;
  for (unsigned int t = 0; t < size[3]; ++t)
  {
    const auto * first = labels->GetBufferPointer() + t * frameVoxels;
    if (std::find(first, first + frameVoxels, label) == first + frameVoxels)
    {
      continue;
    }
    auto frame = LabelImageType::New();
    frame->SetRegions(LabelImageType::SizeType{ { size[0], size[1], size[2] } });
    LabelImageType::SpacingType spacing;
    for (unsigned int d = 0; d < 3; ++d)
    {
      spacing[d] = image->GetSpacing()[d];
    }
    frame->SetSpacing(spacing);
    frame->Allocate();
    std::copy(first, first + frameVoxels, frame->GetBufferPointer());
    report->AddReferenceLabels(t, frame, label);
    ++frames;
  }
  if (frames == 0)
  {
    throw std::invalid_argument("--reference: no frame of '" + path + "' has the label " + std::to_string(label));
  }
}

// tau from the box: half the distance between the 2-means cluster means of its intensities.
// The demo's truth: the phantom's exact surfaces and a comparison with the result.
void
WriteTruth(const std::string &                       folder,
           const itk::CardiacPhantomImageSource *    phantom,
           itk::DynamicSurfaceReconstructionFilter * filter,
           bool                                      quiet)
{
  const fs::path truth = fs::path(folder) / "truth";
  fs::create_directories(truth);
  std::ofstream csv(truth / "comparison.csv");
  csv << "frame,true_volume_ml,volume_ml,volume_error_percent,mean_distance_mm,hausdorff95_mm\n";
  double worst = 0.0;
  for (unsigned int f = 0; f < filter->GetNumberOfFrames(); ++f)
  {
    const auto         mesh = phantom->GetEndocardialMesh(f);
    std::ostringstream name;
    name << "frame_" << std::setw(3) << std::setfill('0') << f << ".vtp";
    auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    writer->SetInputData(itk::TriangleMeshToPolyData(mesh.GetPointer()));
    writer->SetFileName((truth / name.str()).string().c_str());
    writer->Write();
    const auto   distance = itk::MeshSurfaceDistance::Compute(filter->GetOutput(f), mesh.GetPointer());
    const double trueVolume = phantom->GetBloodPoolVolume(f);
    const double volume = filter->GetVolumes()[f];
    csv << f << "," << trueVolume / 1000.0 << "," << volume / 1000.0 << ","
        << 100.0 * (volume - trueVolume) / trueVolume << "," << distance.meanSymmetric << "," << distance.hausdorff95
        << "\n";
    worst = std::max(worst, distance.meanSymmetric);
  }
  const double   trueEF = phantom->GetEjectionFraction();
  nlohmann::json j = { { "true_ejection_fraction", trueEF },
                       { "ejection_fraction", filter->GetEjectionFraction() },
                       { "true_end_systolic_frame", phantom->GetEndSystolicFrame() },
                       { "worst_mean_distance_mm", worst } };
  std::ofstream(truth / "phantom.json") << std::setw(2) << j << std::endl;
  if (!quiet)
  {
    std::cerr << "demo: EF " << 100.0 * filter->GetEjectionFraction() << "% against the phantom's " << 100.0 * trueEF
              << "%; worst frame's mean surface distance " << worst << " mm (truth/comparison.csv)" << std::endl;
  }
}
// What the program works on: the image (read, or the demo's phantom), its description for summary.json, the box,
// the seed the finder found, the step threshold, and a DICOM input's instance numbers ([slice][phase]).
struct Study
{
  ImageType::Pointer                         image;
  itk::CardiacPhantomImageSource::Pointer    phantom;
  nlohmann::json                             description;
  itk::PhysicalBox                           box;
  std::optional<itk::PhysicalBox::PointType> foundSeed;
  double                                     tau = 0.0;
  std::vector<std::vector<long>>             instanceNumbers;
};

using Say = std::function<void(const std::string &)>;

Study
LoadStudy(const Options & o, const Say & say)
{
  Study study;
  if (o.demo)
  {
    say("rendering the built-in phantom (156 x 192 x 25 slices x 25 frames)");
    study.phantom = itk::CardiacPhantomImageSource::New();
    study.phantom->Update();
    study.image = study.phantom->GetOutput();
    study.box = study.phantom->GetBloodPoolBoundingBox(4.0);
    study.tau = 60.0;
    study.description = { { "demo", "CardiacPhantomImageSource with its defaults" } };
    return study;
  }
  say("reading " + o.input);
  study.image = ReadInput(o.input, o.series, study.description, study.instanceNumbers);
  if (o.hasBox)
  {
    study.box = o.boxInIndices
                  ? itk::PhysicalBox::FromImageIndices(study.image.GetPointer(), o.box, o.box + 3)
                  : itk::PhysicalBox::FromCorners(o.box[0], o.box[1], o.box[2], o.box[3], o.box[4], o.box[5]);
    study.box = ClippedToImage(study.box, study.image, study.description);
  }
  else
  {
    say("finding the left ventricle (no --bbox given)");
    study.box = FindLeftVentricle(study.image, o, study.foundSeed, study.description, say);
  }
  if (study.box.IsEmpty())
  {
    throw std::invalid_argument("the box is empty: each upper corner must exceed the lower one");
  }
  study.tau = o.threshold;
  if (o.autoThreshold)
  {
    study.tau = itk::DynamicSurfaceReconstructionFilter::EstimateStepThreshold(
      study.image, study.box, static_cast<unsigned int>(o.referenceFrame));
    say("automatic threshold: " + std::to_string(study.tau));
  }
  return study;
}

// The references, read and checked against the image before the work starts.
void
AddReferences(const Options & o, const Study & study, itk::DynamicSurfaceReportWriter * report)
{
  if (!o.reference.empty() && fs::is_directory(o.reference))
  {
    AddReferenceContours(o.reference, study.instanceNumbers, report);
  }
  else if (!o.reference.empty())
  {
    AddReferenceLabelFrames(o.reference, o.referenceLabel, study.image, report);
  }
  for (const auto & [frame, path] : o.referenceLabels)
  {
    const auto           labels = ReadReferenceLabels(path);
    const unsigned short label = o.referenceLabel > 0 ? static_cast<unsigned short>(o.referenceLabel)
                                                      : itk::DynamicSurfaceReportWriter::OnlyLabel(labels);
    itk::DynamicSurfaceReportWriter::CheckReferenceLabels(study.image, static_cast<unsigned int>(frame), labels, label);
    report->AddReferenceLabels(static_cast<unsigned int>(frame), labels, label);
  }
}

// --seed (mm) or --seed-index (voxels), in mm; it must lie in the box.
itk::PhysicalBox::PointType
SeedOf(const Options & o, const Study & study)
{
  itk::PhysicalBox::PointType seed;
  if (o.seedInIndices)
  {
    itk::ContinuousIndex<double, 4> index;
    index.Fill(0.0);
    for (unsigned int d = 0; d < 3; ++d)
    {
      index[d] = o.seed[d];
    }
    ImageType::PointType p;
    study.image->TransformContinuousIndexToPhysicalPoint(index, p);
    for (unsigned int d = 0; d < 3; ++d)
    {
      seed[d] = p[d];
    }
  }
  else
  {
    for (unsigned int d = 0; d < 3; ++d)
    {
      seed[d] = o.seed[d];
    }
  }
  if (!study.box.Contains(seed))
  {
    throw std::invalid_argument("the seed is outside the box: give a point inside the chamber, inside the box");
  }
  return seed;
}

itk::DynamicSurfaceReconstructionFilter::Pointer
ConfiguredReconstruction(const Options & o, const Study & study)
{
  using Filter = itk::DynamicSurfaceReconstructionFilter;
  auto filter = Filter::New();
  filter->SetInput(study.image);
  filter->SetStepThreshold(study.tau);
  filter->SetBoundingBox(study.box);
  o.ApplyTo(filter);
  if (o.hasSeed && !o.demo)
  {
    filter->SetSeedPoint(SeedOf(o, study));
  }
  else if (study.foundSeed && !o.wholeBox)
  {
    filter->SetSeedPoint(*study.foundSeed);
  }
  if (o.threads > 0)
  {
    // Also the pieces that make their own threaders (ITK's filters inside the stages).
    itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(static_cast<unsigned int>(o.threads));
  }
  return filter;
}

// The result's line, or, where it failed its own checks, why: exit status 0 or 3.
int
ReportResult(const itk::DynamicSurfaceReconstructionFilter * filter)
{
  const auto & warnings = filter->GetWarnings();
  if (!warnings.empty())
  {
    // No EDV / EF line: a volume that is not one must not be read as a result.
    std::cerr
      << "dynamic-surface: the result failed " << warnings.size()
      << " of its own checks: its volumes and ejection fraction are not a measurement (summary.json \"warnings\"):\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(3, warnings.size()); ++i)
    {
      std::cerr << "  " << warnings[i] << "\n";
    }
    std::cerr << (warnings.size() > 3 ? "  ...\n" : "") << std::flush;
    return 3;
  }
  const auto & v = filter->GetVolumes();
  std::cout << std::fixed << std::setprecision(2) << "EDV " << v[filter->GetEndDiastolicFrame()] / 1000.0
            << " ml (frame " << filter->GetEndDiastolicFrame() << "), ESV " << v[filter->GetEndSystolicFrame()] / 1000.0
            << " ml (frame " << filter->GetEndSystolicFrame() << "), EF " << 100.0 * filter->GetEjectionFraction()
            << "%" << std::endl;
  return 0;
}

} // namespace

int
main(int argc, char * argv[])
{
  try
  {
    const Options o = dynamic_surface::ParseCommandLine(std::vector<std::string>(argv + 1, argv + argc));
    if (o.help)
    {
      std::cout << dynamic_surface::CommandLineUsage();
      return 0;
    }
    auto writer = itk::DynamicSurfaceResultWriter::New();
    writer->SetOutputDirectory(o.output);
    writer->SetOverwrite(o.overwrite);
    writer->SetExtraMeshFormat(o.format);
    writer->SetWriteReport(!o.noReport);
    writer->GetReportWriter()->SetEveryFrame(o.reportEveryFrame);
    writer->CheckOutputDirectory(); // before any work
    dynamic_surface::CleanUpOnInterruption(o.output);
    const Say say = [&](const std::string & line) {
      if (!o.quiet)
      {
        std::cerr << "dynamic-surface: " << line << std::endl;
      }
    };

    Study study = LoadStudy(o, say);
    AddReferences(o, study, writer->GetReportWriter());
    auto filter = ConfiguredReconstruction(o, study);
    // One line per stage (and per tracked frame), with the run's progress so far.
    filter->AddObserver(itk::ProgressEvent(), [&, shown = std::string()](const itk::EventObject &) mutable {
      if (filter->GetCurrentStage() != shown)
      {
        shown = filter->GetCurrentStage();
        say(shown + " [" + std::to_string(static_cast<int>(100.0F * filter->GetProgress())) + "%]");
      }
    });
    filter->Update();

    const auto & image = study.image;
    study.description["image_size"] = { image->GetLargestPossibleRegion().GetSize()[0],
                                        image->GetLargestPossibleRegion().GetSize()[1],
                                        image->GetLargestPossibleRegion().GetSize()[2],
                                        image->GetLargestPossibleRegion().GetSize()[3] };
    study.description["spacing"] = {
      image->GetSpacing()[0], image->GetSpacing()[1], image->GetSpacing()[2], image->GetSpacing()[3]
    };
    writer->SetReconstruction(filter);
    writer->SetInputDescription(study.description.dump());
    if (o.demo)
    {
      writer->SetExtraFilesWriter(
        [&](const std::string & folder) { WriteTruth(folder, study.phantom, filter, o.quiet); });
    }
    say("writing " + o.output);
    writer->Write();
    for (const auto & folder : writer->GetRemovedPartialFolders())
    {
      std::cerr << "dynamic-surface: removed " << folder
                << ", the unfinished output of an earlier run of this host whose process is gone" << std::endl;
    }
    return ReportResult(filter);
  }
  catch (const itk::ExceptionObject & e)
  {
    std::string text = itk::DescriptionWithoutPrefix(e);
    std::replace(text.begin(), text.end(), '\n', ' '); // one line on the terminal
    std::cerr << "dynamic-surface: " << text << std::endl;
  }
  catch (const std::bad_alloc &)
  {
    std::cerr << "dynamic-surface: out of memory: the image, the box or the settings (--edge-length, "
                 "--enrichment) need more memory than this machine gives the program"
              << std::endl;
  }
  catch (const std::length_error &)
  {
    std::cerr << "dynamic-surface: out of memory: the image, the box or the settings ask for more elements than "
                 "one array can hold"
              << std::endl;
  }
  catch (const std::exception & e)
  {
    std::cerr << "dynamic-surface: " << e.what() << std::endl;
  }
  return 2;
}
