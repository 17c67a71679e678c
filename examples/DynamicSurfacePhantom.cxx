/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// dynamic-surface-phantom: writes the 4D cardiac phantom and its ground truth.
//
//   dynamic-surface-phantom -o OUTDIR [--frames N] [--slices N] [--slice-spacing MM]
//                           [--noise SIGMA] [--bias A] [--seed S] [--coil MM] [--coil-radius MM]
//                           [--coil-direction X Y Z] [--overwrite]
//
// OUTDIR/phantom.mha            the 4D image (x, y, z, t), physical coordinates in mm, t in s
// OUTDIR/truth/frame_NNN.vtp    the exact endocardial surface of each frame
// OUTDIR/phantom.json           volumes per frame, EF, spacing, origin, the bounding box
#include "itkCardiacPhantomImageSource.h"
#include "itkImageFileWriter.h"
#include "itkMeshPolyDataBridge.h"

#include <nlohmann/json.hpp>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {
void
PrintUsage(std::ostream & os)
{
  os << "usage: dynamic-surface-phantom -o OUTDIR [options]\n"
        "Writes a 4D cine MR phantom of a beating left ventricle and its exact endocardial surfaces.\n"
        "  -o, --output DIR     folder to write (created; must be empty unless --overwrite)\n"
        "  --frames N           cardiac frames over one cycle (default 25)\n"
        "  --slices N           short-axis slices (default 25)\n"
        "  --slice-spacing MM   distance between slices, no gap (default 5)\n"
        "  --noise SIGMA        Rician noise sigma in grey values, 0 = none (default 10)\n"
        "  --bias A             bias field strength, 0 = none (default 0.15)\n"
        "  --seed S             noise seed (default 0)\n"
        "  --coil MM            a surface receive coil this far from the ventricle's centre (0 = none, the default):\n"
        "                       its sensitivity falls with depth as a loop's on-axis field, 1 at the centre\n"
        "  --coil-radius MM     the coil loop's radius, 1 to 1000 (default 60)\n"
        "  --coil-direction X Y Z  from the ventricle's centre towards the coil (default -0.95 -0.3 0: the right\n"
        "                       ventricle's side)\n"
        "  --overwrite          replace the files of an earlier run in OUTDIR\n"
        "example: dynamic-surface-phantom -o /tmp/phantom --frames 20\n";
}

double
ParseNumber(const std::string & flag, const char * text)
{
  char *       end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0')
  {
    throw std::invalid_argument(flag + " takes a number; got '" + text + "'");
  }
  return value;
}
} // namespace

int
main(int argc, char * argv[])
{
  try
  {
    fs::path outdir;
    bool     overwrite = false;
    auto     source = itk::CardiacPhantomImageSource::New();
    auto     size = source->GetSize();
    for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      auto              next = [&]() -> const char * {
        if (i + 1 >= argc)
        {
          throw std::invalid_argument(arg + " needs a value");
        }
        return argv[++i];
      };
      if (arg == "-h" || arg == "--help")
      {
        PrintUsage(std::cout);
        return 0;
      }
      else if (arg == "-o" || arg == "--output")
      {
        outdir = next();
      }
      else if (arg == "--frames")
      {
        size[3] = static_cast<unsigned int>(ParseNumber(arg, next()));
      }
      else if (arg == "--slices")
      {
        size[2] = static_cast<unsigned int>(ParseNumber(arg, next()));
      }
      else if (arg == "--slice-spacing")
      {
        source->SetSliceSpacing(ParseNumber(arg, next()));
      }
      else if (arg == "--noise")
      {
        source->SetNoiseSigma(ParseNumber(arg, next()));
      }
      else if (arg == "--bias")
      {
        source->SetBiasAmplitude(ParseNumber(arg, next()));
      }
      else if (arg == "--seed")
      {
        source->SetSeed(static_cast<std::uint32_t>(ParseNumber(arg, next())));
      }
      else if (arg == "--coil")
      {
        const double distance = ParseNumber(arg, next());
        if (!(distance >= 0.0 && distance <= 1e4))
        {
          throw std::invalid_argument("--coil takes a distance from 0 (no coil) to 10000 mm; got " +
                                      std::string(argv[i]));
        }
        source->SetReceiveCoilDistance(distance);
      }
      else if (arg == "--coil-radius")
      {
        const double radius = ParseNumber(arg, next());
        if (!(radius >= 1.0 && radius <= 1e3))
        {
          throw std::invalid_argument("--coil-radius takes a radius from 1 to 1000 mm; got " + std::string(argv[i]));
        }
        source->SetReceiveCoilRadius(radius);
      }
      else if (arg == "--coil-direction")
      {
        itk::CardiacPhantomImageSource::VectorType direction;
        for (unsigned int d = 0; d < 3; ++d)
        {
          direction[d] = ParseNumber(arg, next());
        }
        if (!(direction.GetNorm() > 0.0) || !std::isfinite(direction.GetNorm()))
        {
          throw std::invalid_argument("--coil-direction takes 3 finite numbers, not all 0 (the direction from the "
                                      "ventricle's centre towards the coil)");
        }
        source->SetReceiveCoilDirection(direction);
      }
      else if (arg == "--overwrite")
      {
        overwrite = true;
      }
      else
      {
        throw std::invalid_argument("unknown argument '" + arg + "' (see --help)");
      }
    }
    if (outdir.empty())
    {
      throw std::invalid_argument("no output folder: give -o OUTDIR (see --help)");
    }
    if (fs::exists(outdir) && !fs::is_empty(outdir) && !overwrite)
    {
      throw std::invalid_argument("output folder '" + outdir.string() +
                                  "' is not empty; choose another or pass --overwrite");
    }
    source->SetSize(size);
    fs::create_directories(outdir / "truth");

    std::cerr << "phantom: rendering " << size << " ..." << std::endl;
    source->Update();
    auto writer = itk::ImageFileWriter<itk::CardiacPhantomImageSource::OutputImageType>::New();
    writer->SetInput(source->GetOutput());
    writer->SetFileName((outdir / "phantom.mha").string());
    writer->SetUseCompression(true);
    writer->Update();

    nlohmann::json summary;
    const auto *   image = source->GetOutput();
    for (unsigned int d = 0; d < 4; ++d)
    {
      summary["size"].push_back(size[d]);
      summary["spacing"].push_back(image->GetSpacing()[d]);
      summary["origin"].push_back(image->GetOrigin()[d]);
    }
    const auto box = source->GetBloodPoolBoundingBox();
    for (unsigned int d = 0; d < 3; ++d)
    {
      summary["bounding_box_mm"].push_back(box.GetLower()[d]);
    }
    for (unsigned int d = 0; d < 3; ++d)
    {
      summary["bounding_box_mm"].push_back(box.GetUpper()[d]);
    }
    double edv = 0.0;
    double esv = 1e300;
    for (unsigned int k = 0; k < size[3]; ++k)
    {
      std::ostringstream name;
      name << "frame_" << std::setw(3) << std::setfill('0') << k << ".vtp";
      auto polyData = itk::TriangleMeshToPolyData(source->GetEndocardialMesh(k).GetPointer());
      auto meshWriter = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
      meshWriter->SetInputData(polyData);
      meshWriter->SetFileName((outdir / "truth" / name.str()).string().c_str());
      if (meshWriter->Write() != 1)
      {
        throw std::runtime_error("could not write " + (outdir / "truth" / name.str()).string());
      }
      const double volumeMl = source->GetBloodPoolVolume(k) / 1000.0;
      summary["frames"].push_back({ { "frame", k },
                                    { "time_s", k * image->GetSpacing()[3] },
                                    { "volume_ml", volumeMl },
                                    { "mesh", "truth/" + name.str() } });
      edv = std::max(edv, volumeMl);
      esv = std::min(esv, volumeMl);
    }
    summary["edv_ml"] = edv;
    summary["esv_ml"] = esv;
    summary["ejection_fraction"] = (edv - esv) / edv;
    summary["end_systolic_frame"] = source->GetEndSystolicFrame();
    summary["noise_sigma"] = source->GetNoiseSigma();
    summary["bias_amplitude"] = source->GetBiasAmplitude();
    summary["seed"] = source->GetSeed();
    summary["receive_coil_distance_mm"] = source->GetReceiveCoilDistance();
    summary["receive_coil_radius_mm"] = source->GetReceiveCoilRadius();
    for (unsigned int d = 0; d < 3; ++d)
    {
      summary["receive_coil_direction"].push_back(source->GetReceiveCoilDirection()[d]);
    }
    std::ofstream json(outdir / "phantom.json");
    json << std::setw(2) << summary << std::endl;
    std::cerr << "phantom: wrote " << outdir / "phantom.mha"
              << ", " << size[3] << " truth meshes and " << outdir / "phantom.json"
              << "; EF " << std::setprecision(3) << 100.0 * (edv - esv) / edv << "%" << std::endl;
    return 0;
  }
  catch (const itk::ExceptionObject & e)
  {
    std::cerr << "dynamic-surface-phantom: " << e.GetDescription() << std::endl;
  }
  catch (const std::exception & e)
  {
    std::cerr << "dynamic-surface-phantom: " << e.what() << std::endl;
  }
  return 2;
}
