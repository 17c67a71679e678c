/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// dynamic-surface: a 4-D cine MR image (a file or a DICOM folder) to one closed mesh per frame, the
// volumes and the ejection fraction. Run with --help for the flags.
#include "DynamicSurfaceInterruption.h"
#include "itkCardiacPhantomImageSource.h"
#include "itkDicomCineSeriesReader.h"
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkDynamicSurfaceResultWriter.h"
#include "itkImageFileCompleteness.h"
#include "itkImageFileReader.h"
#include "itkLeftVentricleFinder.h"
#include "itkMeshPolyDataBridge.h"
#include "itkMeshSurfaceDistance.h"

#include <nlohmann/json.hpp>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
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
const char * const usage =
  R"(usage: dynamic-surface INPUT -o OUTDIR --threshold TAU [--bbox X0 Y0 Z0 X1 Y1 Z1] [options]
       dynamic-surface --demo -o OUTDIR

Reconstructs the dynamic surface of a heart chamber from a 4-D cine MR image: one closed triangle mesh
per cardiac frame, the same vertices followed through the cycle (Fenchel, Gumhold, Seidel, VMV 2005).

INPUT                   a 4-D image file (.mha .mhd .nrrd .nii .nii.gz; axes x, y, z, t) or a folder of
                        the DICOM files of one cine short-axis stack (slices by ImagePositionPatient,
                        phases by TriggerTime)
-o, --output OUTDIR     folder to write; it must be new or empty unless --overwrite
--threshold TAU         grey-value step between blood and wall that counts as a boundary (> 0, below the
                        image's range). 'auto': half the difference of the two 2-means cluster means of
                        the box's intensities in the reference frame (capped at their 99th percentile)
--bbox X0 Y0 Z0 X1 Y1 Z1        box around the chamber in mm, in the image's physical (LPS) space, the
                        space the meshes come out in. Without a box the program finds the left ventricle
                        itself (its box and seed are said and recorded in summary.json); when it is not sure
                        it exits 2 and asks for a box. A box past the image is cut to it, with a warning
--bbox-index I0 J0 K0 I1 J1 K1  the box in voxel indices (corners included), oriented along the image's
                        axes: on an oblique study it holds just those voxels
--seed X Y Z           a point in the chamber's cavity (mm, LPS) at the reference frame; the surface is the
                        boundary of the blood pool that holds it, followed through the cycle (default: the
                        box's centre, or the found ventricle's seed)
--seed-index I J K      the seed in voxel indices (may be fractional)
--whole-box             every boundary in the box (the paper's method, its largest component) instead of the
                        seed's blood pool
--kernel-radius MM      WLS kernel radius h (default 0: 1.5 times the smallest pixel spacing)
--time-scale MM         millimetres per frame in the space-time metric (default 0: equal to h)
--reference-frame N     the frame meshed first (default 0)
--edge-length MM        target edge length of the first mesh (default 0: 1.2 times the smallest spacing)
--not-periodic          the frames do not cover one whole cycle (default: they do)
--series UID            of a DICOM folder that holds several series over the same slices, the one to read
                        (its SeriesInstanceUID; the refusal lists those in the folder)
--enrichment auto|on|off  slice enrichment before the boundary votes (default auto: on when the slices
                        are over twice as far apart as the pixels; new slices then about one pixel apart)
--interpolation linear|flow  how enrichment makes the new slices: linear (default; it gave the better
                        surfaces on the phantom) or optical flow (the paper's 5.2; sharper edges)
--lloyd                 the paper's Lloyd iteration for 2-means instead of the exact split (faster)
--threads N             worker threads (default: all cores)
--format vtk|obj        also write each frame as legacy .vtk or .obj
--overwrite             replace the files of an earlier run in OUTDIR
--quiet                 no progress lines on stderr
--demo                  run on the built-in phantom and also write its ground truth into OUTDIR/truth
-h, --help              this text

Output in OUTDIR: frame_NNN.vtp (triangles, outward normals, point data VertexId), surface.pvd (open
in ParaView), volumes.csv (frame, time_s, volume_ml), summary.json (EDV, ESV, stroke volume, EF, the
ED and ES frames, settings, stage times, mesh statistics).

Example:
  dynamic-surface study/dicom -o out --threshold 60 --bbox -40 -30 -50 40 50 40
Exit status: 0 on success, 2 on bad input (one line on stderr says what is wrong), 3 when the result
failed its own checks (a frame without a positive volume, or whose mesh's volume is over a quarter away
from its blood pool's, or more than 1% of whose mesh lies over 5 mm outside its blood pool, or an ejection
fraction outside 5-85%): the files are written for a look, but the volumes are not a measurement.
)";

struct Options
{
  std::string input;
  std::string output;
  std::string threshold;
  bool        hasBox{ false };
  bool        boxInIndices{ false };
  double      box[6]{ 0, 0, 0, 0, 0, 0 };
  bool        hasSeed{ false };
  bool        seedInIndices{ false };
  double      seed[3]{ 0, 0, 0 };
  bool        wholeBox{ false };
  double      kernelRadius{ 0.0 };
  double      timeScale{ 0.0 };
  int         referenceFrame{ 0 };
  double      edgeLength{ 0.0 };
  bool        periodic{ true };
  bool        lloyd{ false };
  std::string enrichment{ "auto" };
  std::string interpolation{ "linear" };
  int         threads{ 0 };
  std::string format;
  std::string series;
  bool        overwrite{ false };
  bool        quiet{ false };
  bool        demo{ false };
};

double
Number(const std::string & flag, const std::string & text)
{
  char *       end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
  {
    throw std::invalid_argument(flag + " takes a number; got '" + text + "'");
  }
  return value;
}

// A count or an index: a whole number >= 0 (1.5 frames is no frame).
int
WholeNumber(const std::string & flag, const std::string & text)
{
  const double value = Number(flag, text);
  if (value < 0.0 || value != std::floor(value) || value > 1e6)
  {
    throw std::invalid_argument(flag + " takes a whole number from 0 to 1000000; got '" + text + "'");
  }
  return static_cast<int>(value);
}

Options
Parse(int argc, char * argv[])
{
  Options                  o;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string & a = args[i];
    auto                value = [&]() -> std::string {
      if (i + 1 >= args.size())
      {
        throw std::invalid_argument(a + " needs a value (see --help)");
      }
      return args[++i];
    };
    if (a == "-h" || a == "--help")
    {
      std::cout << usage;
      std::exit(0);
    }
    else if (a == "-o" || a == "--output")
      o.output = value();
    else if (a == "--threshold")
      o.threshold = value();
    else if (a == "--bbox" || a == "--bbox-index")
    {
      if (o.hasBox)
      {
        throw std::invalid_argument(
          "give the box once: --bbox X0 Y0 Z0 X1 Y1 Z1 (mm) or --bbox-index I0 J0 K0 I1 J1 K1");
      }
      o.hasBox = true;
      o.boxInIndices = a == "--bbox-index";
      const std::string shape = a == "--bbox" ? "X0 Y0 Z0 X1 Y1 Z1 (mm)" : "I0 J0 K0 I1 J1 K1 (voxel indices)";
      for (int k = 0; k < 6; ++k)
      {
        if (i + 1 >= args.size() ||
            (args[i + 1].size() > 1 && args[i + 1][0] == '-' && !std::isdigit(args[i + 1][1]) && args[i + 1][1] != '.'))
        {
          throw std::invalid_argument(a + " takes 6 numbers, " + shape + "; got " + std::to_string(k));
        }
        o.box[k] = Number(a, args[++i]);
      }
      for (int d = 0; d < 3; ++d)
      {
        if (o.box[d] > o.box[d + 3])
        {
          throw std::invalid_argument(a + " takes the lower corner first: " + shape + " with " +
                                      std::string(1, "XYZ"[d]) + "0 <= " + std::string(1, "XYZ"[d]) + "1; got " +
                                      std::to_string(o.box[d]) + " and " + std::to_string(o.box[d + 3]));
        }
      }
    }
    else if (a == "--seed" || a == "--seed-index")
    {
      if (o.hasSeed)
      {
        throw std::invalid_argument("give the seed once: --seed X Y Z or --seed-index I J K");
      }
      o.hasSeed = true;
      o.seedInIndices = a == "--seed-index";
      for (double & v : o.seed)
      {
        v = Number(a, value());
      }
    }
    else if (a == "--whole-box")
      o.wholeBox = true;
    else if (a == "--kernel-radius")
      o.kernelRadius = Number(a, value());
    else if (a == "--time-scale")
      o.timeScale = Number(a, value());
    else if (a == "--reference-frame")
      o.referenceFrame = WholeNumber(a, value());
    else if (a == "--edge-length")
      o.edgeLength = Number(a, value());
    else if (a == "--not-periodic")
      o.periodic = false;
    else if (a == "--lloyd")
      o.lloyd = true;
    else if (a == "--enrichment")
      o.enrichment = value();
    else if (a == "--interpolation")
      o.interpolation = value();
    else if (a == "--threads")
      o.threads = WholeNumber(a, value());
    else if (a == "--format")
      o.format = value();
    else if (a == "--series")
      o.series = value();
    else if (a == "--overwrite")
      o.overwrite = true;
    else if (a == "--quiet")
      o.quiet = true;
    else if (a == "--demo")
      o.demo = true;
    else if (!a.empty() && a[0] == '-')
      throw std::invalid_argument("unknown flag '" + a + "' (see --help)");
    else if (o.input.empty())
      o.input = a;
    else
      throw std::invalid_argument("more than one input given ('" + o.input + "' and '" + a + "')");
  }
  if (o.output.empty())
  {
    throw std::invalid_argument("no output folder: give -o OUTDIR (see --help)");
  }
  if (!o.demo && o.input.empty())
  {
    throw std::invalid_argument("no input: give a 4-D image file or a DICOM folder, or --demo (see --help)");
  }
  if (!o.demo && o.threshold.empty())
  {
    throw std::invalid_argument("no threshold: give --threshold TAU (grey values) or --threshold auto");
  }
  if (o.hasSeed && o.wholeBox)
  {
    throw std::invalid_argument("--seed and --whole-box exclude each other: the seed chooses the blood pool");
  }
  if (o.enrichment != "auto" && o.enrichment != "on" && o.enrichment != "off")
  {
    throw std::invalid_argument("--enrichment takes auto, on or off; got '" + o.enrichment + "'");
  }
  if (o.interpolation != "flow" && o.interpolation != "linear")
  {
    throw std::invalid_argument("--interpolation takes flow or linear; got '" + o.interpolation + "'");
  }
  if (o.threads < 0 || o.referenceFrame < 0)
  {
    throw std::invalid_argument("--threads and --reference-frame take whole numbers >= 0");
  }
  return o;
}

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

ImageType::Pointer
ReadInput(const std::string & input, const std::string & series, nlohmann::json & description)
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
  auto io = itk::ImageIOFactory::CreateImageIO(input.c_str(), itk::ImageIOFactory::IOFileModeEnum::ReadMode);
  if (io == nullptr)
  {
    throw std::invalid_argument("'" + input +
                                "' is not an image ITK can read (.mha .mhd .nrrd .nii .nii.gz) nor a folder");
  }
  io->SetFileName(input);
  itk::ImageFileCompleteness::VerifyHeader(input);
  io->ReadImageInformation();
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
} // namespace

int
main(int argc, char * argv[])
{
  try
  {
    const Options o = Parse(argc, argv);
    auto          writer = itk::DynamicSurfaceResultWriter::New();
    writer->SetOutputDirectory(o.output);
    writer->SetOverwrite(o.overwrite);
    writer->SetExtraMeshFormat(o.format);
    writer->CheckOutputDirectory(); // before any work
    dynamic_surface::CleanUpOnInterruption(o.output);
    auto say = [&](const std::string & line) {
      if (!o.quiet)
      {
        std::cerr << "dynamic-surface: " << line << std::endl;
      }
    };

    ImageType::Pointer                         image;
    itk::CardiacPhantomImageSource::Pointer    phantom;
    nlohmann::json                             description;
    itk::PhysicalBox                           box;
    std::optional<itk::PhysicalBox::PointType> foundSeed;
    double                                     tau = 0.0;
    if (o.demo)
    {
      say("rendering the built-in phantom (156 x 192 x 25 slices x 25 frames)");
      phantom = itk::CardiacPhantomImageSource::New();
      phantom->Update();
      image = phantom->GetOutput();
      box = phantom->GetBloodPoolBoundingBox(4.0);
      tau = 60.0;
      description = { { "demo", "CardiacPhantomImageSource with its defaults" } };
    }
    else
    {
      say("reading " + o.input);
      image = ReadInput(o.input, o.series, description);
      if (o.hasBox)
      {
        box = o.boxInIndices
                ? itk::PhysicalBox::FromImageIndices(image.GetPointer(), o.box, o.box + 3)
                : itk::PhysicalBox::FromCorners(o.box[0], o.box[1], o.box[2], o.box[3], o.box[4], o.box[5]);
        box = ClippedToImage(box, image, description);
      }
      else
      {
        say("finding the left ventricle (no --bbox given)");
        box = FindLeftVentricle(image, o, foundSeed, description, say);
      }
      if (box.IsEmpty())
      {
        throw std::invalid_argument("the box is empty: each upper corner must exceed the lower one");
      }
      if (o.threshold == "auto")
      {
        tau = itk::DynamicSurfaceReconstructionFilter::EstimateStepThreshold(
          image, box, static_cast<unsigned int>(o.referenceFrame));
        say("automatic threshold: " + std::to_string(tau));
      }
      else
      {
        tau = Number("--threshold", o.threshold);
      }
    }

    auto filter = itk::DynamicSurfaceReconstructionFilter::New();
    filter->SetInput(image);
    filter->SetStepThreshold(tau);
    filter->SetBoundingBox(box);
    filter->SetSeededBloodPool(!o.wholeBox);
    if (o.hasSeed && !o.demo)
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
        image->TransformContinuousIndexToPhysicalPoint(index, p);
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
      if (!box.Contains(seed))
      {
        throw std::invalid_argument("the seed is outside the box: give a point inside the chamber, inside the box");
      }
      filter->SetSeedPoint(seed);
    }
    else if (foundSeed && !o.wholeBox)
    {
      filter->SetSeedPoint(*foundSeed);
    }
    filter->SetKernelRadius(o.kernelRadius);
    filter->SetTimeScale(o.timeScale);
    filter->SetReferenceFrame(static_cast<unsigned int>(o.referenceFrame));
    filter->SetTargetEdgeLength(o.edgeLength);
    filter->SetPeriodic(o.periodic);
    if (o.lloyd)
    {
      filter->SetTwoMeansMethod(itk::DynamicSurfaceReconstructionFilter::TwoMeansMethodEnum::Lloyd);
    }
    using Enrichment = itk::DynamicSurfaceReconstructionFilter::SliceEnrichmentEnum;
    filter->SetSliceEnrichment(o.enrichment == "on"    ? Enrichment::On
                               : o.enrichment == "off" ? Enrichment::Off
                                                       : Enrichment::Automatic);
    filter->SetSliceInterpolation(o.interpolation == "linear"
                                    ? itk::DynamicSurfaceReconstructionFilter::SliceInterpolationEnum::Linear
                                    : itk::DynamicSurfaceReconstructionFilter::SliceInterpolationEnum::OpticalFlow);
    if (o.threads > 0)
    {
      filter->SetNumberOfWorkUnits(static_cast<unsigned int>(o.threads));
      itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(static_cast<unsigned int>(o.threads));
    }
    filter->SetStageObserver(say);
    filter->Update();

    description["image_size"] = { image->GetLargestPossibleRegion().GetSize()[0],
                                  image->GetLargestPossibleRegion().GetSize()[1],
                                  image->GetLargestPossibleRegion().GetSize()[2],
                                  image->GetLargestPossibleRegion().GetSize()[3] };
    description["spacing"] = {
      image->GetSpacing()[0], image->GetSpacing()[1], image->GetSpacing()[2], image->GetSpacing()[3]
    };
    writer->SetReconstruction(filter);
    writer->SetInputDescription(description.dump());
    if (o.demo)
    {
      writer->SetExtraFilesWriter([&](const std::string & folder) { WriteTruth(folder, phantom, filter, o.quiet); });
    }
    say("writing " + o.output);
    writer->Write();
    for (const auto & folder : writer->GetRemovedPartialFolders())
    {
      std::cerr << "dynamic-surface: removed " << folder
                << ", the unfinished output of an earlier run of this host whose process is gone" << std::endl;
    }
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
              << " ml (frame " << filter->GetEndDiastolicFrame() << "), ESV "
              << v[filter->GetEndSystolicFrame()] / 1000.0 << " ml (frame " << filter->GetEndSystolicFrame() << "), EF "
              << 100.0 * filter->GetEjectionFraction() << "%" << std::endl;
    return 0;
  }
  catch (const itk::ExceptionObject & e)
  {
    // ITK prefixes "ITK ERROR: Class(0x...): "; a person needs only what follows.
    std::string       text = e.GetDescription();
    const std::size_t prefix = text.find("ITK ERROR: ");
    const std::size_t end = prefix == std::string::npos ? std::string::npos : text.find("): ", prefix);
    if (end != std::string::npos)
    {
      text = text.substr(end + 3);
    }
    else if (prefix != std::string::npos)
    {
      text = text.substr(prefix + 11); // a generic exception: no class before the message
    }
    std::replace(text.begin(), text.end(), '\n', ' ');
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
