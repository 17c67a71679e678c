/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceAcdcStudy_h
#define DynamicSurfaceAcdcStudy_h
// One ACDC study of ../shared/data/acdc as the real-data tests use it: the 4-D image, the experts' label maps at
// end-diastole and end-systole, and the box a user would draw around the left-ventricular cavity (label 3):
// its extent at ED and ES, 10 mm more in-plane, one slice more.
#include "itkExtractImageFilter.h"
#include "itkImage.h"
#include "itkImageFileReader.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkMinimumMaximumImageCalculator.h"

#include "DynamicSurfaceSliceContours.h"
#include "DynamicSurfaceRealDataFolder.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace AcdcStudy {
using ImageType = itk::Image<float, 4>;
using LabelType = itk::Image<unsigned char, 3>;
using SliceType = itk::Image<float, 2>;
constexpr unsigned char cavity = 3;

inline std::filesystem::path
Folder()
{
  return RealDataFolder() / "acdc";
}

// Every patient* folder with an image, sorted; {"absent"} when there is none, so a suite can skip saying so.
inline std::vector<std::string>
Studies()
{
  std::vector<std::string> names;
  if (std::filesystem::is_directory(Folder()))
  {
    for (const auto & entry : std::filesystem::directory_iterator(Folder()))
    {
      if (entry.path().filename().string().rfind("patient", 0) == 0 &&
          std::filesystem::exists(entry.path() / "image.nii.gz"))
      {
        names.push_back(entry.path().filename().string());
      }
    }
  }
  std::sort(names.begin(), names.end());
  if (names.empty())
  {
    names.push_back("absent");
  }
  return names;
}

template <typename T>
typename T::Pointer
Read(const std::filesystem::path & file)
{
  auto reader = itk::ImageFileReader<T>::New();
  reader->SetFileName(file.string());
  reader->Update();
  return reader->GetOutput();
}

// The slice and picture helpers are shared with the Sunnybrook tests.
using SliceContours::Slice;
using SliceContours::WriteSlicePicture;

template <typename TLabel>
double
Voxels(const TLabel * labels, typename TLabel::PixelType value)
{
  double count = 0.0;
  for (itk::ImageRegionConstIteratorWithIndex<TLabel> it(labels, labels->GetLargestPossibleRegion()); !it.IsAtEnd();
       ++it)
  {
    count += it.Get() == value ? 1.0 : 0.0;
  }
  return count;
}

struct Study
{
  std::string                        name;
  ImageType::Pointer                 image;
  long                               ed{ 0 }, es{ 0 };
  std::map<long, LabelType::Pointer> labels;           // by frame: ED and ES
  std::array<long, 3>                lower{}, upper{}; // the box, voxel indices, corners included

  static Study
  Load(const std::string & name)
  {
    Study          s;
    const auto     folder = Folder() / name;
    nlohmann::json info;
    std::ifstream(folder / "info.json") >> info;
    s.name = name;
    s.ed = info["ed_frame"];
    s.es = info["es_frame"];
    s.image = Read<ImageType>(folder / "image.nii.gz");
    s.labels[s.ed] = Read<LabelType>(folder / "ed_gt.nii.gz");
    s.labels[s.es] = Read<LabelType>(folder / "es_gt.nii.gz");
    s.lower.fill(1L << 30);
    s.upper.fill(-1);
    for (const auto & [frame, label] : s.labels)
    {
      for (itk::ImageRegionConstIteratorWithIndex<LabelType> it(label, label->GetLargestPossibleRegion());
           !it.IsAtEnd();
           ++it)
      {
        if (it.Get() == cavity)
        {
          for (unsigned int d = 0; d < 3; ++d)
          {
            s.lower[d] = std::min(s.lower[d], it.GetIndex()[d]);
            s.upper[d] = std::max(s.upper[d], it.GetIndex()[d]);
          }
        }
      }
    }
    const auto size = s.image->GetLargestPossibleRegion().GetSize();
    for (unsigned int d = 0; d < 3; ++d)
    {
      const long margin = d < 2 ? static_cast<long>(std::ceil(10.0 / s.image->GetSpacing()[d])) : 1;
      s.lower[d] = std::max(0L, s.lower[d] - margin);
      s.upper[d] = std::min(static_cast<long>(size[d]) - 1, s.upper[d] + margin);
    }
    return s;
  }

  // The experts' cavity volume at one of their frames (ml): its voxels times a voxel's volume, as ACDC defines the
  // volumes.
  double
  ExpertVolume(long frame) const
  {
    const auto & label = labels.at(frame);
    const auto & s = label->GetSpacing();
    return Voxels(label.GetPointer(), cavity) * s[0] * s[1] * s[2] / 1000.0;
  }

  // The box as the command line's --bbox-index takes it.
  std::string
  BoxArgument() const
  {
    std::string a = "--bbox-index";
    for (const long v : lower)
    {
      a += " " + std::to_string(v);
    }
    for (const long v : upper)
    {
      a += " " + std::to_string(v);
    }
    return a;
  }
};
} // namespace AcdcStudy

#endif
