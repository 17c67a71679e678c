/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The command-line program end to end: a phantom written to .mha and .nii.gz, its outputs against the
// phantom's truth, the real DICOM data where present, and every kind of bad input.
#include "DynamicSurfaceReportCheck.h"
#include "DynamicSurfaceTestPhantom.h"
#include "itkImageFileWriter.h"

#include "DynamicSurfaceProgramRun.h"
#include "DynamicSurfaceScratchFolder.h"
#include "itkDynamicSurfaceResultWriter.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <memory>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {
fs::path
Scratch(const std::string & name)
{
  const fs::path path = ProcessScratchFolder() / name;
  fs::remove_all(path);
  fs::create_directories(path.parent_path());
  return path;
}

// The default acquisition (1.67 mm pixels, 5 mm slices, 25 frames, noise, bias) over a smaller field of
// view. (With 10 frames the motion between frames is 2.5 times larger and the 4-D fit underestimates
// end-diastole by 4.6%: docs/ACCURACY.md.)
itk::CardiacPhantomImageSource::Pointer
SmallPhantom()
{
  return RenderedPhantom(96, 96, 20, 25);
}

// The same over 6 frames, for the tests of what the program does with its files, not of what it measures: a
// quarter of the tracking's time.
itk::CardiacPhantomImageSource::Pointer
FewFramesPhantom()
{
  return RenderedPhantom(96, 96, 20, 6);
}

// The phantom's image written to a scratch file of the given name.
fs::path
WrittenImage(const itk::CardiacPhantomImageSource * phantom, const std::string & name)
{
  const auto file = Scratch(name);
  auto       writer = itk::ImageFileWriter<itk::CardiacPhantomImageSource::OutputImageType>::New();
  writer->SetInput(phantom->GetOutput());
  writer->SetFileName(file.string());
  writer->Update();
  return file;
}

std::string
BoxArguments(const itk::PhysicalBox & box)
{
  std::ostringstream s;
  s << "--bbox " << box.GetLower()[0] << " " << box.GetLower()[1] << " " << box.GetLower()[2] << " "
    << box.GetUpper()[0] << " " << box.GetUpper()[1] << " " << box.GetUpper()[2];
  return s.str();
}

// What summary.json says of the seeded blood pool, on a phantom with a clean step and no coil: the per-slice voxel
// counts add up to the pool's volumes, the pool stays in the box, the mesh follows it, and none of the pool's rules
// for real images (a darkened slice, a transient neighbour, an end that fills in systole,
// the shaded extension, the widening cut) has fired: the brightened slices' and shading planes' scalings, which are
// continuous, stay near 1 (its bias field is gentle).
void
ExpectPoolRecordOfCleanPhantom(const nlohmann::json & summary, const itk::CardiacPhantomImageSource & phantom)
{
  const auto   size = phantom.GetSize();
  const double voxel = phantom.GetPixelSpacing() * phantom.GetPixelSpacing() * phantom.GetSliceSpacing();
  const auto & volumes = summary["pool_volumes_ml"];
  const auto & voxels = summary["pool_slice_voxels"];
  const auto & shares = summary["pool_slice_blood_shares"];
  const auto & slices = summary["pool_slices"];
  ASSERT_EQ(volumes.size(), size[3]);
  ASSERT_EQ(voxels.size(), size[3]);
  ASSERT_EQ(shares.size(), size[3]);
  ASSERT_EQ(summary["pool_centroids_mm"].size(), size[3]);
  ASSERT_FALSE(slices.empty());
  for (std::size_t k = 0; k < slices.size(); ++k)
  {
    EXPECT_LT(slices[k].get<long>(), static_cast<long>(size[2])) << slices;
    if (k > 0)
    {
      EXPECT_EQ(slices[k].get<long>(), slices[k - 1].get<long>() + 1) << slices;
    }
  }
  // The phantom starts at end-diastole, where its pool reaches every slice: meshed first there.
  EXPECT_EQ(summary["settings"]["first_mesh_frame"].get<unsigned int>(), 0u);
  const auto & box = summary["settings"]["bbox_mm"];
  for (unsigned int f = 0; f < size[3]; ++f)
  {
    ASSERT_EQ(voxels[f].size(), slices.size()) << "frame " << f;
    ASSERT_EQ(shares[f].size(), slices.size()) << "frame " << f;
    double counted = 0.0;
    for (const auto & slice : voxels[f])
    {
      const double pool = slice[0].get<double>(), judged = slice[1].get<double>();
      EXPECT_LE(pool, judged) << "frame " << f << ": the pool's voxels are among those its slice is judged on";
      counted += pool;
    }
    const double ml = volumes[f].get<double>();
    EXPECT_NEAR(counted * voxel / 1000.0, ml, 1e-6 * ml) << "frame " << f;
    EXPECT_NEAR(summary["frames"][f]["volume_ml"].get<double>(), ml, 0.05 * ml) << "frame " << f;
    const auto & centroid = summary["pool_centroids_mm"][f];
    for (unsigned int d = 0; d < 3; ++d)
    {
      EXPECT_GT(centroid[d].get<double>(), box[d].get<double>()) << "frame " << f;
      EXPECT_LT(centroid[d].get<double>(), box[d + 3].get<double>()) << "frame " << f;
    }
  }
  for (const char * rule : { "pool_darkened_slices",
                             "pool_transient_growth",
                             "pool_transient_loss",
                             "pool_end_slices_grown_in_systole",
                             "pool_shaded_extension",
                             "pool_widening_cut" })
  {
    EXPECT_TRUE(summary[rule].empty()) << rule << ": " << summary[rule];
  }
  std::cout << "pool record: " << slices.size() << " slices, " << summary["pool_brightened_slices"].size()
            << " brightened, " << summary["pool_in_plane_shading"].size() << " shading planes\n";
  // Every slice whose blood is brighter than its frame's pool's has its split raised by that ratio.
  for (const auto & slice : summary["pool_brightened_slices"])
  {
    EXPECT_LT(slice["split_factor"].get<double>(), 1.05) << slice;
  }
  for (const auto & plane : summary["pool_in_plane_shading"])
  {
    EXPECT_GT(plane["minimum_gain"].get<double>(), 0.9) << plane;
    EXPECT_LT(plane["maximum_gain"].get<double>(), 1.1) << plane;
  }
}
} // namespace

class CommandLineEndToEnd : public ::testing::TestWithParam<std::string>
{
};

TEST_P(CommandLineEndToEnd, PhantomFileGivesTheTruthsVolumesAndEjectionFraction)
{
  const auto phantom = SmallPhantom();
  const auto input = Scratch("phantom" + GetParam());
  auto       writer = itk::ImageFileWriter<itk::CardiacPhantomImageSource::OutputImageType>::New();
  writer->SetInput(phantom->GetOutput());
  writer->SetFileName(input.string());
  writer->Update();
  const auto       out = Scratch("out" + GetParam());
  const auto       box = phantom->GetBloodPoolBoundingBox(4.0);
  const ProgramRun run =
    ExecuteProgram(input.string() + " -o " + out.string() + " --threshold 60 " + BoxArguments(box) + " --quiet");
  ASSERT_EQ(run.status, 0) << run.output;

  // Every file is there.
  const unsigned int frames = phantom->GetSize()[3];
  for (unsigned int f = 0; f < frames; ++f)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%03u.vtp", f);
    ASSERT_TRUE(fs::exists(out / name)) << name;
  }
  ASSERT_TRUE(fs::exists(out / "surface.pvd"));
  std::ifstream csv(out / "volumes.csv");
  std::string   line;
  std::getline(csv, line);
  EXPECT_EQ(line, "frame,time_s,volume_ml");
  for (unsigned int f = 0; f < frames; ++f)
  {
    ASSERT_TRUE(std::getline(csv, line));
    unsigned int frame = 0;
    double       time = 0.0, volume = 0.0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%u,%lf,%lf", &frame, &time, &volume), 3) << line;
    EXPECT_EQ(frame, f);
    EXPECT_NEAR(time, f * 0.04, 1e-6); // NIfTI keeps the spacing in single precision
    const double truth = phantom->GetBloodPoolVolume(f) / 1000.0;
    // The seeded pool's edge lies where the grey values are a fifth of the way from wall to blood, measured per
    // sector around the pool (the experts' convention on the real studies, docs/ACCURACY.md), outside the phantom's
    // 50% edge: measured +1.5% at end-diastole to +5.9% at end-systole, the smallest volume, with a quarter and one
    // level per slice; up to 6.7% since session 36.
    EXPECT_LT(std::abs(volume - truth) / truth, 0.075) << "frame " << f << ": " << volume << " ml, truth " << truth;
  }
  // The report, by default, with the summary's numbers and a picture of every slice at ED and ES.
  ReportCheck::ExpectReportOfRun(out, phantom->GetSize()[2]);
  const auto   summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  const double trueEF = phantom->GetEjectionFraction();
  EXPECT_NEAR(summary["ejection_fraction"].get<double>(), trueEF, 0.03);
  EXPECT_EQ(summary["end_systolic_frame"].get<unsigned int>(), phantom->GetEndSystolicFrame());
  EXPECT_EQ(summary["frames"].size(), frames);
  for (const auto & frame : summary["frames"])
  {
    EXPECT_EQ(frame["area_share_outside_pool"].get<double>(), 0.0) << frame;
    EXPECT_EQ(frame["outside_pool_tolerance_mm"].get<double>(), 5.0) << frame;
    EXPECT_LT(frame["max_outside_pool_mm"].get<double>(), 3.0) << frame;
    ASSERT_TRUE(frame.contains("outside_pool_slices")) << frame;
    EXPECT_TRUE(frame.at("outside_pool_slices").is_null()) << frame;
    EXPECT_TRUE(frame.contains("unprojected_vertices")) << frame;
  }
  ExpectPoolRecordOfCleanPhantom(summary, *phantom);

  // The meshes lie in the image's physical space: frame 0's points sit on the true endocardium.
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName((out / "frame_000.vtp").string().c_str());
  reader->Update();
  vtkPolyData * mesh = reader->GetOutput();
  ASSERT_GT(mesh->GetNumberOfPoints(), 100);
  ASSERT_NE(mesh->GetPointData()->GetArray("VertexId"), nullptr);
  ASSERT_NE(mesh->GetPointData()->GetNormals(), nullptr);
  double worst = 0.0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double q[3];
    mesh->GetPoint(i, q);
    itk::CardiacPhantomImageSource::PointType p;
    p[0] = q[0];
    p[1] = q[1];
    p[2] = q[2];
    // The implicit value is about 2 d / a near the surface: below 0.12 means within ~1.5 mm (the pool's edge
    // half a pixel outside the 50% edge, above; 0.103 measured).
    worst = std::max(worst, std::abs(phantom->GetEndocardialImplicitValue(p, 0)));
  }
  EXPECT_LT(worst, 0.12);
}

INSTANTIATE_TEST_SUITE_P(Formats, CommandLineEndToEnd, ::testing::Values(".mha", ".nii.gz"));

TEST(CommandLine, BadInputGetsOneLineAndExitStatusTwo)
{
  const auto phantom = SmallPhantom();
  const auto image = WrittenImage(phantom, "good.mha");
  // A 3-D image.
  using VolumeType = itk::Image<float, 3>;
  auto volume = VolumeType::New();
  volume->SetRegions(itk::Size<3>{ { 8, 8, 8 } });
  volume->Allocate();
  volume->FillBuffer(1.0f);
  const auto flat = Scratch("volume.mha");
  auto       volumeWriter = itk::ImageFileWriter<VolumeType>::New();
  volumeWriter->SetInput(volume);
  volumeWriter->SetFileName(flat.string());
  volumeWriter->Update();
  // A cine stack without motion: every frame a copy of the first. Without a box the program cannot find the
  // ventricle in it and must say so.
  itk::CardiacPhantomImageSource::OutputImageType::Pointer still = phantom->GetOutput();
  {
    const auto size = still->GetLargestPossibleRegion().GetSize();
    const auto voxels = size[0] * size[1] * size[2];
    auto       copy = itk::CardiacPhantomImageSource::OutputImageType::New();
    copy->SetRegions(still->GetLargestPossibleRegion());
    copy->CopyInformation(still);
    copy->Allocate();
    for (itk::SizeValueType t = 0; t < size[3]; ++t)
    {
      std::copy(still->GetBufferPointer(), still->GetBufferPointer() + voxels, copy->GetBufferPointer() + t * voxels);
    }
    still = copy;
  }
  const auto stillFile = Scratch("still.mha");
  auto       writer = itk::ImageFileWriter<itk::CardiacPhantomImageSource::OutputImageType>::New();
  writer->SetInput(still);
  writer->SetFileName(stillFile.string());
  writer->Update();
  // The same image cut short, as an interrupted copy leaves it, as .mha and as .nii.gz.
  const auto cutShort = [&](const fs::path & whole, const std::string & name) {
    std::ifstream     in(whole, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto        cut = Scratch(name);
    std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * 2 / 3));
    return cut;
  };
  const auto shortMha = cutShort(image, "short.mha");
  const auto shortNifti = cutShort(WrittenImage(phantom, "good.nii.gz"), "short.nii.gz");
  const auto text = Scratch("notes.txt");
  std::ofstream(text) << "not an image\n";
  const auto notCine = Scratch("not-cine");
  fs::create_directories(notCine);
  std::ofstream(notCine / "a.txt") << "no DICOM here\n";
  const auto busy = Scratch("busy");
  fs::create_directories(busy);
  std::ofstream(busy / "keep.txt") << "someone's file\n";

  const std::string box = BoxArguments(phantom->GetBloodPoolBoundingBox(4.0));
  const std::string out = Scratch("never").string();
  struct Case
  {
    std::string arguments;
    std::string words;
  };
  const std::vector<Case> cases = {
    { "/no/such/file.mha -o " + out + " --threshold 60 " + box, "does not exist" },
    { text.string() + " -o " + out + " --threshold 60 " + box, "is not an image" },
    { shortMha.string() + " -o " + out + " --threshold 60 " + box, "is cut short" },
    { shortNifti.string() + " -o " + out + " --threshold 60 " + box, "is cut short" },
    { image.string() + " -o " + out + " --threshold 60 --series 1.2.3 " + box, "--series chooses among the series" },
    { flat.string() + " -o " + out + " --threshold 60 " + box, "is a 3-D image" },
    { image.string() + " -o " + out + " --threshold 60 --bbox 500 500 500 600 600 600", "does not overlap the image" },
    { image.string() + " -o " + out + " --threshold 60 --bbox 0 0 0 0 10 10", "the box is empty" },
    { image.string() + " -o " + out + " --threshold 0 " + box, "step threshold tau must be > 0" },
    { image.string() + " -o " + out + " --threshold 100000 " + box, "is not below the image's range" },
    { image.string() + " -o " + out + " --threshold abc " + box, "--threshold takes a number" },
    { notCine.string() + " -o " + out + " --threshold 60 " + box, "no DICOM image" },
    { image.string() + " -o " + busy.string() + " --threshold 60 " + box, "holds other files" },
    { image.string() + " -o " + out + " " + box, "no threshold" },
    { stillFile.string() + " -o " + out + " --threshold 60", "frames are all the same" },
    { image.string() + " -o " + out + " --threshold 60 --frobnicate " + box, "unknown flag" },
    { image.string() + " --threshold 60 --bbox 1 2 3 4 5 -o " + out, "--bbox takes 6 numbers" },
    { image.string() + " -o " + out + " --threshold 60 --bbox 10 0 0 0 10 10", "lower corner first" },
    { image.string() + " -o " + out + " --threshold 60 " + box + " " + box, "give the box once" },
    { image.string() + " -o " + out + " --threshold 60 --reference-frame 1.5 " + box, "takes a whole number" },
    { image.string() + " -o " + out + " --threshold 60 --edge-length 1e-6 " + box, "--edge-length" },
    { image.string() + " -o " + out + " --threshold 60 --edge-length 1e300 " + box, "outside the range" },
    { image.string() + " -o " + out + " --threshold 60 --kernel-radius 1e-9 " + box, "--kernel-radius" },
    { image.string() + " -o " + out + " --threshold 60 --time-scale 1e300 " + box, "--time-scale" },
    { image.string() + " -o " + out + " --threshold 60 " + box + " --reference-labels 0", "got no PATH" },
    { image.string() + " -o " + out + " --threshold 60 " + box + " --reference-labels 0 /no/labels.mha",
      "no file '/no/labels.mha'" },
    { image.string() + " -o " + out + " --threshold 60 " + box + " --reference-labels 0 " + image.string(),
      "give a 3-D label image of one frame" },
    { image.string() + " -o " + out + " --threshold 60 " + box + " --reference-labels 0 " + flat.string(),
      "is not the image's" },
    { image.string() + " -o " + out + " --threshold 60 " + box + " --reference-labels 0 " + flat.string() +
        " --no-report",
      "drop --no-report" },
    { image.string() + " -o " + out + " --threshold 60 " + box + " --reference-label 3", "give one" },
    { image.string() + " -o " + out + " --threshold 60 " + box + " --reference " + notCine.string(),
      "the input must be a DICOM folder" },
    { image.string() + " -o " + out + " --threshold 60 " + box + " --reference " + text.string(),
      "neither a contour folder nor an image" },
    { image.string() + " -o " + out + " --threshold 60 " + box + " --reference " + flat.string(),
      "a 3-D label image, one frame's" },
  };
  for (const auto & c : cases)
  {
    const ProgramRun run = ExecuteProgram(c.arguments + " --quiet");
    EXPECT_EQ(run.status, 2) << c.arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(c.words), std::string::npos) << c.arguments << "\n" << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
    EXPECT_FALSE(fs::exists(out)) << "a failed run left " << out;
  }
  EXPECT_TRUE(fs::exists(busy / "keep.txt")) << "the busy folder lost its file";
  // No temporary folder is left behind either.
  for (const auto & entry : fs::directory_iterator(fs::path(out).parent_path()))
  {
    EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos) << entry.path();
  }
}

TEST(CommandLine, ABoxPastTheImageIsCutToItWithAWarning)
{
  const auto phantom = SmallPhantom();
  const auto image = WrittenImage(phantom, "past.mha");
  const auto out = Scratch("past");
  // The box runs 300 mm past both ends of the stack: it is cut to the image, the user is told, and the run
  // measures what the box around the pool measures.
  const auto         pool = phantom->GetBloodPoolBoundingBox(4.0);
  std::ostringstream past;
  past << "--bbox " << pool.GetLower()[0] << " " << pool.GetLower()[1] << " " << pool.GetLower()[2] - 300.0 << " "
       << pool.GetUpper()[0] << " " << pool.GetUpper()[1] << " " << pool.GetUpper()[2] + 300.0;
  const ProgramRun run =
    ExecuteProgram(image.string() + " -o " + out.string() + " --threshold 60 " + past.str() + " --quiet");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("runs past the image; cut to"), std::string::npos) << run.output;
  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  ASSERT_TRUE(summary["input"].contains("bbox_given_mm")) << summary["input"];
  EXPECT_NEAR(summary["input"]["bbox_given_mm"][2].get<double>(), pool.GetLower()[2] - 300.0, 1e-3);
  // The box used ends at the stack's outer slice faces.
  const auto & used = summary["settings"]["bbox_mm"];
  const auto   origin = phantom->GetOutput()->GetOrigin();
  const auto   spacing = phantom->GetOutput()->GetSpacing();
  const auto   slices = phantom->GetOutput()->GetLargestPossibleRegion().GetSize()[2];
  EXPECT_NEAR(used[2].get<double>(), origin[2] - 0.5 * spacing[2], 1e-3) << used;
  EXPECT_NEAR(used[5].get<double>(), origin[2] + (slices - 0.5) * spacing[2], 1e-3) << used;
  EXPECT_NEAR(summary["ejection_fraction"].get<double>(), phantom->GetEjectionFraction(), 0.03);
}

TEST(CommandLine, AnInterruptedRunLeavesNothingAndTheNextRemovesWhatAKilledOneLeft)
{
  const auto        phantom = SmallPhantom();
  const auto        image = WrittenImage(phantom, "interrupted.mha");
  const auto        out = Scratch("interrupted");
  const std::string run = image.string() + " -o " + out.string() + " --threshold 60 " +
                          BoxArguments(phantom->GetBloodPoolBoundingBox(4.0)) + " --quiet";
  // SIGINT two seconds in, as a person at the terminal gives it: the process ends by the signal (a shell's 130).
  const std::string command = "sh -c '" + std::string(DYNAMIC_SURFACE_BINARY_DIR) + "/bin/dynamic-surface " + run +
                              " & p=$!; sleep 2; kill -INT $p; wait $p; echo status=$?' 2>&1";
  const std::string text = ExecuteShell(command).output;
  EXPECT_NE(text.find("interrupted (signal 2)"), std::string::npos) << text;
  EXPECT_NE(text.find("status=130"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out));

  // What a SIGKILL while writing leaves: the folder of a process of this host that is gone. The next run to the
  // same folder removes it and says so; a live process's (pid 1) stays.
  const pid_t dead = fork();
  if (dead == 0)
  {
    _exit(0);
  }
  waitpid(dead, nullptr, 0);
  const std::string prefix = itk::DynamicSurfaceResultWriter::PartialFolderPrefix(out.string());
  const std::string host = prefix.substr(0, prefix.rfind('-', prefix.size() - 2) + 1); // without this pid
  const fs::path    left = out.parent_path() / (host + std::to_string(dead) + "-7");
  const fs::path    live = out.parent_path() / (host + "1-7");
  fs::create_directories(left);
  fs::create_directories(live);
  std::ofstream(left / "volumes.csv") << "frame,time_s,volume_ml\n";
  // The next run needs to finish, not to be interrupted: the same stack over fewer frames.
  const auto       quick = WrittenImage(FewFramesPhantom(), "interrupted-few-frames.mha");
  const ProgramRun next = ExecuteProgram(quick.string() + " -o " + out.string() + " --threshold 60 " +
                                         BoxArguments(phantom->GetBloodPoolBoundingBox(4.0)) + " --quiet");
  EXPECT_EQ(next.status, 0) << next.output;
  EXPECT_NE(next.output.find("removed " + left.string()), std::string::npos) << next.output;
  EXPECT_FALSE(fs::exists(left));
  EXPECT_TRUE(fs::exists(live));
  fs::remove_all(live);
}

TEST(CommandLine, OverwriteReplacesAnEarlierRunButNeverTheUsersFiles)
{
  const auto        phantom = FewFramesPhantom();
  const auto        image = WrittenImage(phantom, "overwrite.mha");
  const auto        out = Scratch("overwritten");
  const std::string run = image.string() + " -o " + out.string() + " --threshold 60 " +
                          BoxArguments(phantom->GetBloodPoolBoundingBox(4.0)) + " --quiet";
  ASSERT_EQ(ExecuteProgram(run).status, 0);
  const ProgramRun again = ExecuteProgram(run + " --overwrite");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_TRUE(fs::exists(out / "summary.json"));

  // A file of the user's in the run's folder: --overwrite must not delete it.
  std::ofstream(out / "notes.txt") << "my notes\n";
  const ProgramRun refused = ExecuteProgram(run + " --overwrite");
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("\"notes.txt\", which is not a run's file"), std::string::npos) << refused.output;
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
  EXPECT_TRUE(fs::exists(out / "summary.json")) << "the earlier run was removed";

  // A folder that is no run's at all.
  const auto mine = Scratch("mine");
  fs::create_directories(mine);
  std::ofstream(mine / "thesis.tex") << "chapter 1\n";
  const ProgramRun notARun =
    ExecuteProgram(image.string() + " -o " + mine.string() + " --threshold 60 " +
                   BoxArguments(phantom->GetBloodPoolBoundingBox(4.0)) + " --quiet --overwrite");
  EXPECT_EQ(notARun.status, 2) << notARun.output;
  EXPECT_NE(notARun.output.find("is not an earlier run's"), std::string::npos) << notARun.output;
  EXPECT_TRUE(fs::exists(mine / "thesis.tex"));
}

TEST(CommandLine, HelpExplainsEveryFlagWithAnExample)
{
  const ProgramRun run = ExecuteProgram("--help");
  EXPECT_EQ(run.status, 0);
  for (const char * flag : { "--threshold",
                             "--bbox",
                             "--bbox-index",
                             "--kernel-radius",
                             "--time-scale",
                             "--reference-frame",
                             "--keep-slice-positions",
                             "--edge-length",
                             "--threads",
                             "--format",
                             "--overwrite",
                             "--quiet",
                             "--no-report",
                             "--report-every-frame",
                             "--reference-labels",
                             "--reference-label",
                             "--reference",
                             "--demo",
                             "Example" })
  {
    EXPECT_NE(run.output.find(flag), std::string::npos) << flag;
  }
}

TEST(CommandLine, TheDemoWritesItsReport)
{
  const auto       out = Scratch("demo-report");
  const ProgramRun run = ExecuteProgram("--demo -o " + out.string() + " --quiet");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_TRUE(fs::exists(out / "truth" / "phantom.json"));
  ReportCheck::ExpectReportOfRun(out, 25); // the built-in phantom's 25 slices
}

TEST(CommandLine, AFourDLabelImageIsAReferenceForEveryFrameItLabels)
{
  const auto phantom = FewFramesPhantom();
  const auto image = WrittenImage(phantom, "labelled.mha");
  // The phantom's exact blood pool as label 2, in frames 0 and 3 only.
  using LabelsType = itk::Image<unsigned short, 4>;
  auto labels = LabelsType::New();
  labels->SetRegions(phantom->GetOutput()->GetLargestPossibleRegion());
  labels->CopyInformation(phantom->GetOutput());
  labels->Allocate();
  labels->FillBuffer(0);
  const auto size = labels->GetLargestPossibleRegion().GetSize();
  for (const itk::IndexValueType t : { 0, 3 })
  {
    for (itk::IndexValueType k = 0; k < static_cast<itk::IndexValueType>(size[2]); ++k)
    {
      for (itk::IndexValueType j = 0; j < static_cast<itk::IndexValueType>(size[1]); ++j)
      {
        for (itk::IndexValueType i = 0; i < static_cast<itk::IndexValueType>(size[0]); ++i)
        {
          LabelsType::PointType p;
          labels->TransformIndexToPhysicalPoint({ { i, j, k, t } }, p);
          itk::CardiacPhantomImageSource::PointType x;
          for (unsigned int d = 0; d < 3; ++d)
          {
            x[d] = p[d];
          }
          if (phantom->GetEndocardialImplicitValue(x, static_cast<unsigned int>(t)) < 0.0)
          {
            labels->SetPixel({ { i, j, k, t } }, 2);
          }
        }
      }
    }
  }
  const auto file = Scratch("labels.mha");
  auto       writer = itk::ImageFileWriter<LabelsType>::New();
  writer->SetInput(labels);
  writer->SetFileName(file.string());
  writer->Update();
  const auto       out = Scratch("labelled-out");
  const ProgramRun run =
    ExecuteProgram(image.string() + " -o " + out.string() + " --threshold 60 " +
                   BoxArguments(phantom->GetBloodPoolBoundingBox(4.0)) + " --reference " + file.string() + " --quiet");
  ASSERT_EQ(run.status, 0) << run.output;
  const std::string html = ReportCheck::ReadText(out / "report.html");
  ASSERT_NE(html.find("<h2>Against the reference</h2>"), std::string::npos);
  // One row per labelled frame, and only those; the mesh is the phantom's surface within a few tenths of a mm.
  const std::regex row("<tr><td class=\"n\">([0-9]+)</td><td class=\"n\">[0-9.]+</td><td class=\"n\">[0-9.]+</td>"
                       "<td class=\"n\">[0-9]+</td><td class=\"n\">([0-9.]+)</td><td class=\"n\">[0-9.]+ mm</td>");
  std::vector<std::string> frames;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), row); it != std::sregex_iterator(); ++it)
  {
    frames.push_back((*it)[1]);
    EXPECT_GT(std::stod((*it)[2]), 0.85) << (*it)[0];
  }
  EXPECT_EQ(frames, (std::vector<std::string>{ "0", "3" }));
  ReportCheck::ExpectReportOfRun(out, size[2]);
}
