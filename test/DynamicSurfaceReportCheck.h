/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef DynamicSurfaceReportCheck_h
#define DynamicSurfaceReportCheck_h
// What every report.html must hold, checked the same way for the phantom and the real studies: summary.json's
// numbers, and one picture per slice at ED and at ES, each decoding (ITK's PNG reader) at the size its SVG says.
#include "DynamicSurfaceScratchFolder.h"
#include "itkImageFileReader.h"
#include "itkRGBPixel.h"
#include "itksys/Base64.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace ReportCheck {
inline std::string
ReadText(const std::filesystem::path & file)
{
  std::ifstream      in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string
Fixed(double value, int digits)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

inline void
ExpectSummarysNumbers(const std::string & html, const nlohmann::json & s)
{
  EXPECT_NE(html.find("<th>EDV</th><td>" + Fixed(s["edv_ml"], 1) + " ml</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>ESV</th><td>" + Fixed(s["esv_ml"], 1) + " ml</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>SV</th><td>" + Fixed(s["stroke_volume_ml"], 1) + " ml</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>EF</th><td>" + Fixed(100.0 * s["ejection_fraction"].get<double>(), 1) + " %</td>"),
            std::string::npos);
  const unsigned int ed = s["end_diastolic_frame"], es = s["end_systolic_frame"];
  EXPECT_NE(html.find("<th>end-diastolic frame</th><td>" + std::to_string(ed)), std::string::npos);
  EXPECT_NE(html.find("<th>end-systolic frame</th><td>" + std::to_string(es)), std::string::npos);
  EXPECT_NE(html.find("<h2>End-diastole, frame " + std::to_string(ed) + "</h2>"), std::string::npos);
  EXPECT_NE(html.find("<h2>End-systole, frame " + std::to_string(es) + "</h2>"), std::string::npos);
  for (const auto & frame : s["frames"])
  {
    EXPECT_NE(html.find("<td class=\"n\">" + Fixed(frame["volume_ml"], 1) + "</td>"), std::string::npos)
      << "frame " << frame["frame"];
  }
  // The program's own warnings, each shown.
  for (const auto & warning : s["warnings"])
  {
    EXPECT_NE(html.find(warning.get<std::string>()), std::string::npos) << warning;
  }
  // Self-contained: no script, nothing fetched (the only addresses are the SVG namespaces).
  EXPECT_EQ(html.find("<script"), std::string::npos);
  for (const char * fetch : { "src=\"http", "href=\"http", "src=\"//", "href=\"//", "url(http" })
  {
    EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
  }
}

// An attribute's value in an element's text: name="value".
inline std::string
Attribute(const std::string & element, const std::string & name)
{
  const auto start = element.find(" " + name + "=\"");
  if (start == std::string::npos)
  {
    return "";
  }
  const auto first = start + name.size() + 3;
  return element.substr(first, element.find('"', first) - first);
}

// The slice pictures: as many as expected (the galleries', then the every-frame strips'), every embedded PNG decoding
// at the size its <image> gives, shown at one zoom for both axes, a few hundred pixels wide. (Parsed by hand:
// libstdc++'s regex recurses once per character and overflows the stack on a base64 image.)
inline void
ExpectEveryPictureDecodes(const std::string & html, std::size_t expectedPictures, std::size_t stripPictures = 0)
{
  std::vector<std::array<int, 2>> pictures, images;
  for (auto at = html.find("<figure><svg "); at != std::string::npos; at = html.find("<figure><svg ", at + 1))
  {
    const std::string svg = html.substr(at, html.find('>', at + 13) - at);
    pictures.push_back({ std::stoi(Attribute(svg, "width")), std::stoi(Attribute(svg, "height")) });
  }
  EXPECT_EQ(pictures.size(), expectedPictures + stripPictures);
  for (auto at = html.find("<image id=\""); at != std::string::npos; at = html.find("<image id=\"", at + 1))
  {
    const std::string element = html.substr(at, html.find('>', at) - at);
    const std::string prefix = "data:image/png;base64,";
    const std::string source = Attribute(element, "xlink:href");
    ASSERT_EQ(source.compare(0, prefix.size(), prefix), 0) << element.substr(0, 200);
    const std::string text = source.substr(prefix.size());
    std::string       bytes(text.size(), '\0');
    const auto        length = itksysBase64_Decode(reinterpret_cast<const unsigned char *>(text.data()),
                                            0,
                                            reinterpret_cast<unsigned char *>(&bytes[0]),
                                            text.size());
    ASSERT_GT(length, 0u);
    const auto png = ProcessScratchFolder() / ("report_picture_" + std::to_string(images.size()) + ".png");
    std::ofstream(png, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(length));
    auto reader = itk::ImageFileReader<itk::Image<itk::RGBPixel<unsigned char>, 2>>::New();
    reader->SetFileName(png.string());
    ASSERT_NO_THROW(reader->Update()) << png;
    const auto size = reader->GetOutput()->GetLargestPossibleRegion().GetSize();
    EXPECT_EQ(static_cast<int>(size[0]), std::stoi(Attribute(element, "width")));
    EXPECT_EQ(static_cast<int>(size[1]), std::stoi(Attribute(element, "height")));
    images.push_back({ static_cast<int>(size[0]), static_cast<int>(size[1]) });
  }
  ASSERT_EQ(images.size(), pictures.size());
  for (std::size_t k = 0; k < images.size(); ++k)
  {
    const double zoom = static_cast<double>(pictures[k][0]) / images[k][0];
    EXPECT_NEAR(pictures[k][1], zoom * images[k][1], 1.0) << "picture " << k;
    // The galleries' pictures come first, about 260 pixels wide; the strips' after them, about 110.
    EXPECT_GE(pictures[k][0], k < expectedPictures ? 200 : 50) << "picture " << k;
    EXPECT_LE(pictures[k][0], k < expectedPictures ? 300 : 150) << "picture " << k;
  }
}

// The 3-D view: a PNG of 900 x 420 where an X display opens or Xvfb is installed (the README's set-up installs it),
// else the report says why there is none.
inline void
ExpectView3D(const std::string & html)
{
  const auto at = html.find("<img class=\"view3d\"");
  const bool canRender = std::filesystem::exists("/usr/bin/Xvfb") || std::getenv("DISPLAY") != nullptr;
  if (!canRender)
  {
    EXPECT_NE(html.find("No 3-D view: "), std::string::npos);
    return;
  }
  ASSERT_NE(at, std::string::npos) << "no 3-D view, though Xvfb is installed";
  const std::string element = html.substr(at, html.find('>', at) - at);
  const std::string prefix = "data:image/png;base64,";
  const std::string source = Attribute(element, "src");
  ASSERT_EQ(source.compare(0, prefix.size(), prefix), 0);
  const std::string text = source.substr(prefix.size());
  std::string       bytes(text.size(), '\0');
  const auto        length = itksysBase64_Decode(
    reinterpret_cast<const unsigned char *>(text.data()), 0, reinterpret_cast<unsigned char *>(&bytes[0]), text.size());
  const auto png = ProcessScratchFolder() / "report_view3d.png";
  std::ofstream(png, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(length));
  auto reader = itk::ImageFileReader<itk::Image<itk::RGBPixel<unsigned char>, 2>>::New();
  reader->SetFileName(png.string());
  ASSERT_NO_THROW(reader->Update());
  const auto size = reader->GetOutput()->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[0], 900u);
  EXPECT_EQ(size[1], 420u);
  // Not a blank picture: the meshes cover part of it, the background the rest.
  std::size_t white = 0;
  const auto  n = reader->GetOutput()->GetLargestPossibleRegion().GetNumberOfPixels();
  for (std::size_t i = 0; i < n; ++i)
  {
    const auto & p = reader->GetOutput()->GetBufferPointer()[i];
    white += p[0] == 255 && p[1] == 255 && p[2] == 255 ? 1 : 0;
  }
  EXPECT_GT(white, n / 4);
  EXPECT_LT(white, n - n / 10);
}

// The galleries of slices: ED, ES and each reference's other frame.
inline std::size_t
Galleries(const std::string & html)
{
  std::size_t count = 0;
  for (const char * heading : { "<h2>End-diastole, frame ", "<h2>End-systole, frame ", "(a reference's frame)</h2>" })
  {
    for (auto at = html.find(heading); at != std::string::npos; at = html.find(heading, at + 1))
    {
      ++count;
    }
  }
  return count;
}

// One row of the report's "Against the reference" table: slices compared, mean slice Dice, mean distance over the
// slices the mesh reached.
struct ReferenceRow
{
  unsigned int slices{ 0 }, cutSlices{ 0 };
  double       dice{ 0.0 }, distance{ 0.0 };
};

// The reference rows of OUTDIR's report, and summary.json's "reference" frames, equal what a test measured
// itself (by default to the report's rounding).
inline void
ExpectReferenceRows(const std::filesystem::path &        output,
                    const std::map<long, ReferenceRow> & expected,
                    double                               diceTolerance = 0.0051,
                    double                               distanceTolerance = 0.0051)
{
  const std::string html = ReadText(output / "report.html");
  nlohmann::json    summary;
  std::ifstream(output / "summary.json") >> summary;
  ASSERT_TRUE(summary.contains("reference")) << "summary.json has no \"reference\"";
  const auto & frames = summary["reference"]["frames"];
  ASSERT_EQ(frames.size(), expected.size());
  for (const auto & f : frames)
  {
    const long frame = f["frame"].get<long>();
    ASSERT_TRUE(expected.count(frame)) << "summary.json's reference frame " << frame;
    const ReferenceRow & e = expected.at(frame);
    EXPECT_EQ(f["slices"].get<unsigned int>(), e.slices) << "frame " << frame;
    EXPECT_NEAR(f["mean_slice_dice"].get<double>(), e.dice, diceTolerance) << "frame " << frame;
    EXPECT_NEAR(f["mean_distance_mm"].get<double>(), e.distance, distanceTolerance) << "frame " << frame;
    EXPECT_NEAR(f["mesh_volume_ml"].get<double>(), summary["frames"][frame]["volume_ml"].get<double>(), 1e-9);
  }

  const std::regex row(
    "<tr><td class=\"n\">([0-9]+)</td><td class=\"n\">[0-9.]+</td><td class=\"n\">[0-9.]+</td>"
    "<td class=\"n\">([0-9]+)</td><td class=\"n\">([0-9.]+|-)</td><td class=\"n\">([0-9.]+) mm</td>");
  std::map<long, ReferenceRow> found;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), row); it != std::sregex_iterator(); ++it)
  {
    ReferenceRow r;
    r.slices = static_cast<unsigned int>(std::stoul((*it)[2]));
    r.dice = std::stod((*it)[3]);
    r.distance = std::stod((*it)[4]);
    found[std::stol((*it)[1])] = r;
  }
  ASSERT_EQ(found.size(), expected.size());
  for (const auto & [frame, e] : expected)
  {
    ASSERT_TRUE(found.count(frame)) << "frame " << frame;
    EXPECT_EQ(found[frame].slices, e.slices) << "frame " << frame;
    EXPECT_NEAR(found[frame].dice, e.dice, diceTolerance) << "frame " << frame;
    EXPECT_NEAR(found[frame].distance, e.distance, distanceTolerance) << "frame " << frame;
  }
}

// Both checks on OUTDIR/report.html against OUTDIR/summary.json; a picture per slice in every gallery.
inline void
ExpectReportOfRun(const std::filesystem::path & output, std::size_t slices)
{
  ASSERT_TRUE(std::filesystem::exists(output / "report.html")) << output;
  const std::string html = ReadText(output / "report.html");
  nlohmann::json    summary;
  std::ifstream(output / "summary.json") >> summary;
  ExpectSummarysNumbers(html, summary);
  EXPECT_GE(Galleries(html), 2u);
  ExpectEveryPictureDecodes(html, Galleries(html) * slices);
  ExpectView3D(html);
}
} // namespace ReportCheck

#endif
