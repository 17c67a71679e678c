/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "DynamicSurfaceCommandLine.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <stdexcept>

namespace dynamic_surface {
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
--kernel-radius MM      WLS kernel radius h (default 0: 1.5 times the smallest pixel spacing, at least 2)
--time-scale MM         millimetres per frame in the space-time metric (default 0: equal to h)
--reference-frame N     the frame the seed and the automatic threshold refer to, at which the blood pool is
                        chosen (default 0); also the frame meshed first, unless its pool misses a slice
                        another frame's reaches (then the largest such pool's frame)
--edge-length MM        target edge length of the meshes, the first and every tracked one (default 0: 1.2
                        times the smallest spacing, at least 1.6)
--not-periodic          the frames do not cover one whole cycle (default: they do)
--series UID            of a DICOM folder that holds several series over the same slices, the one to read
                        (its SeriesInstanceUID; the refusal lists those in the folder)
--enrichment auto|on|off  slice enrichment before the boundary votes (default auto: on when the slices
                        are over twice as far apart as the pixels; new slices then about a kernel radius
                        apart: at least two per gap, at most as many as would lie a pixel apart)
--interpolation linear|flow  how enrichment makes the new slices: linear (default; it gave the better
                        surfaces on the phantom) or optical flow (the paper's 5.2; sharper edges)
--lloyd                 the paper's Lloyd iteration for 2-means instead of the exact split (faster)
--one-split             one grey-value split for the whole box, even in slices whose blood a receive coil's
                        falloff darkens below it or its nearness brightens, or shades across the slice
                        (default: such slices are split at their own level, following the shading)
--keep-noise            the image as given, however noisy (default: where the noise in the box exceeds
                        0.12 of its blood-wall contrast, every slice is first smoothed in-plane just
                        enough to bring it there; summary.json settings.noise_ratio says the image's)
--keep-slice-positions  the slices where they were acquired (default: a slice whose blood pool lies off the
                        line through its two neighbours', as a breath-hold that left the heart elsewhere puts
                        it, is moved onto it by whole pixels, the pool found again, and the meshes moved back
                        to the slices as acquired; summary.json settings.slice_offsets_px)
--threads N             worker threads (default: all cores)
--format vtk|obj        also write each frame as legacy .vtk or .obj
--overwrite             replace the files of an earlier run in OUTDIR
--no-report             do not write report.html
--report-every-frame    the report shows every frame of every slice too, one strip per slice (a larger file)
--reference-labels FRAME PATH  an expert's label image of that frame (3-D, the image's slices; repeatable):
                        the report draws its outline beside the mesh's cut, with each slice's Dice and distance
--reference-label N     the cavity's label in those images (default: their only label; ACDC's LV cavity is 3)
--reference PATH        experts' outlines drawn in the report as --reference-labels are: a folder of a DICOM
                        input's endocardial contours, Sunnybrook's way (IM-0001-NNNN-icontour-manual.txt: "x y"
                        pixel coordinates per line, NNNN the image's InstanceNumber), or a 4-D label image in
                        the input's grid (every frame that has the cavity's label)
--quiet                 no progress lines on stderr
--demo                  run on the built-in phantom and also write its ground truth into OUTDIR/truth
-h, --help              this text

Output in OUTDIR: frame_NNN.vtp (triangles, outward normals, point data VertexId), surface.pvd (open
in ParaView), volumes.csv (frame, time_s, volume_ml), summary.json (EDV, ESV, stroke volume, EF, the
ED and ES frames, settings, stage times, mesh statistics, the input's geometry) and report.html (one
self-contained page to check the result by eye: the numbers, the warnings, the volume curve and every
slice at ED and ES with the mesh's cut drawn over the image).

Example:
  dynamic-surface study/dicom -o out --threshold 60 --bbox -40 -30 -50 40 50 40
Exit status: 0 on success, 2 on bad input (one line on stderr says what is wrong), 3 when the result
failed its own checks (a frame without a positive volume, or whose mesh's volume is over a quarter away
from its blood pool's, or more than 1% of whose mesh lies over 5 mm outside its blood pool, or an end slice
of the pool larger at end-systole than at end-diastole, or an ejection fraction outside 5-85%): the files
are written for a look, but the volumes are not a measurement.
)";

// A word of the user's in a message: quoted, its control characters escaped and a long one cut, so that the
// message stays one readable line whatever was typed (or fed by a script).
std::string
Quoted(const std::string & word)
{
  static const char hex[] = "0123456789abcdef";
  const std::size_t shown = 80;
  std::string       text = "'";
  for (std::size_t i = 0; i < word.size() && i < shown; ++i)
  {
    const auto c = static_cast<unsigned char>(word[i]);
    if (c == '\n')
      text += "\\n";
    else if (c == '\t')
      text += "\\t";
    else if (c < 0x20 || c == 0x7f)
      text += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    else
      text += static_cast<char>(c);
  }
  return text + (word.size() > shown ? "...'" : "'");
}

double
Number(const std::string & flag, const std::string & text, const std::string & takes = "a number")
{
  char *       end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
  {
    throw std::invalid_argument(flag + " takes " + takes + "; got " + Quoted(text));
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
    throw std::invalid_argument(flag + " takes a whole number from 0 to 1000000; got " + Quoted(text));
  }
  return static_cast<int>(value);
}

std::string
OneOf(const std::string & flag, const std::string & text, const std::vector<std::string> & choices)
{
  std::string list;
  for (const auto & choice : choices)
  {
    if (text == choice)
    {
      return text;
    }
    list += (list.empty() ? "" : choices.back() == choice ? " or " : ", ") + choice;
  }
  throw std::invalid_argument(flag + " takes " + list + "; got " + Quoted(text));
}

// A word that is a flag, not a value: "-o", "--seed"; "-3" and "-.5" are numbers.
bool
IsFlag(const std::string & word)
{
  return word.size() > 1 && word[0] == '-' && !std::isdigit(static_cast<unsigned char>(word[1])) && word[1] != '.';
}

// The words in order, each flag taking its values from the words after it.
class WordCursor
{
public:
  explicit WordCursor(const std::vector<std::string> & words)
      : m_Words(words)
  {
  }

  bool
  AtEnd() const
  {
    return m_Next >= m_Words.size();
  }

  // Whether a value follows: a word that is not a flag.
  bool
  ValueFollows() const
  {
    return !AtEnd() && !IsFlag(m_Words[m_Next]);
  }

  const std::string &
  Take()
  {
    return m_Words[m_Next++];
  }

  // The value of the flag just taken.
  const std::string &
  Value(const std::string & flag)
  {
    if (AtEnd())
    {
      throw std::invalid_argument(flag + " needs a value (see --help)");
    }
    return Take();
  }

  // count numbers after the flag: fewer (the next word a flag, or the end) is an error that says how many came.
  void
  Numbers(const std::string & flag, double * values, int count, const std::string & shape)
  {
    for (int k = 0; k < count; ++k)
    {
      if (AtEnd() || IsFlag(m_Words[m_Next]))
      {
        throw std::invalid_argument(flag + " takes " + std::to_string(count) + " numbers, " + shape + "; got " +
                                    std::to_string(k));
      }
      values[k] = Number(flag, Take());
    }
  }

private:
  const std::vector<std::string> & m_Words;
  std::size_t                      m_Next{ 0 };
};

void
ReadBox(WordCursor & words, const std::string & flag, CommandLineOptions & o)
{
  if (o.hasBox)
  {
    throw std::invalid_argument("give the box once: --bbox X0 Y0 Z0 X1 Y1 Z1 (mm) or --bbox-index I0 J0 K0 I1 J1 K1");
  }
  o.hasBox = true;
  o.boxInIndices = flag == "--bbox-index";
  const std::string shape = o.boxInIndices ? "I0 J0 K0 I1 J1 K1 (voxel indices)" : "X0 Y0 Z0 X1 Y1 Z1 (mm)";
  words.Numbers(flag, o.box, 6, shape);
  for (int d = 0; d < 3; ++d)
  {
    if (o.box[d] > o.box[d + 3])
    {
      const std::string axis(1, "XYZ"[d]);
      throw std::invalid_argument(flag + " takes the lower corner first: " + shape + " with " + axis + "0 <= " + axis +
                                  "1; got " + std::to_string(o.box[d]) + " and " + std::to_string(o.box[d + 3]));
    }
  }
}

void
ReadSeed(WordCursor & words, const std::string & flag, CommandLineOptions & o)
{
  if (o.hasSeed)
  {
    throw std::invalid_argument("give the seed once: --seed X Y Z or --seed-index I J K");
  }
  o.hasSeed = true;
  o.seedInIndices = flag == "--seed-index";
  words.Numbers(flag, o.seed, 3, o.seedInIndices ? "I J K (voxel indices)" : "X Y Z (mm)");
}

// --threshold TAU or --threshold auto.
void
ReadThreshold(WordCursor & words, const std::string & flag, CommandLineOptions & o)
{
  const std::string & value = words.Value(flag);
  o.hasThreshold = true;
  o.autoThreshold = value == "auto";
  o.threshold = o.autoThreshold ? 0.0 : Number(flag, value, "a number (a grey-value step) or auto");
}

// --reference-labels FRAME PATH, as often as there are reference frames.
void
ReadReferenceLabels(WordCursor & words, const std::string & flag, CommandLineOptions & o)
{
  const std::string takes = flag + " takes FRAME PATH (a frame index, then a 3-D label image)";
  if (!words.ValueFollows())
  {
    throw std::invalid_argument(takes + "; got nothing");
  }
  const int frame = WholeNumber(flag, words.Value(flag));
  if (!words.ValueFollows())
  {
    throw std::invalid_argument(takes + "; got no PATH");
  }
  o.referenceLabels.emplace_back(frame, words.Value(flag));
}

// --reference-label N: the cavity's label in the reference label images.
void
ReadReferenceLabel(WordCursor & words, const std::string & flag, CommandLineOptions & o)
{
  const int label = WholeNumber(flag, words.Value(flag));
  if (label < 1 || label > 65535)
  {
    throw std::invalid_argument(flag + " takes a label from 1 to 65535; got " + std::to_string(label));
  }
  o.referenceLabel = label;
}

// What the flags together must say, once all are read.
void
CheckComplete(const CommandLineOptions & o)
{
  if (o.output.empty())
  {
    throw std::invalid_argument("no output folder: give -o OUTDIR (see --help)");
  }
  if (!o.demo && o.input.empty())
  {
    throw std::invalid_argument("no input: give a 4-D image file or a DICOM folder, or --demo (see --help)");
  }
  if (!o.demo && !o.hasThreshold)
  {
    throw std::invalid_argument("no threshold: give --threshold TAU (grey values) or --threshold auto");
  }
  if ((!o.referenceLabels.empty() || !o.reference.empty()) && o.noReport)
  {
    throw std::invalid_argument("references are drawn in the report: drop --no-report");
  }
  if (o.reportEveryFrame && o.noReport)
  {
    throw std::invalid_argument("--report-every-frame and --no-report exclude each other");
  }
  if (o.referenceLabel > 0 && o.referenceLabels.empty() && o.reference.empty())
  {
    throw std::invalid_argument(
      "--reference-label names the cavity of label images (--reference-labels FRAME PATH, --reference PATH): give one");
  }
  if (o.hasSeed && o.wholeBox)
  {
    throw std::invalid_argument("--seed and --whole-box exclude each other: the seed chooses the blood pool");
  }
}
} // namespace

const char *
CommandLineUsage()
{
  return usage;
}

CommandLineOptions
ParseCommandLine(const std::vector<std::string> & words)
{
  CommandLineOptions o;
  // --help answers alone, wherever it stands and whatever else is given.
  if (std::find(words.begin(), words.end(), "-h") != words.end() ||
      std::find(words.begin(), words.end(), "--help") != words.end())
  {
    o.help = true;
    return o;
  }
  WordCursor cursor(words);
  using Reader = std::function<void(const std::string & flag)>;
  const auto set = [](bool & option, bool value) { return [&option, value](const std::string &) { option = value; }; };
  const auto number = [&](double & option) {
    return [&option, &cursor](const std::string & flag) { option = Number(flag, cursor.Value(flag)); };
  };
  const auto whole = [&](int & option) {
    return [&option, &cursor](const std::string & flag) { option = WholeNumber(flag, cursor.Value(flag)); };
  };
  const auto text = [&](std::string & option) {
    return [&option, &cursor](const std::string & flag) { option = cursor.Value(flag); };
  };
  const auto choice = [&](std::string & option, std::vector<std::string> choices) {
    return [&option, &cursor, choices](const std::string & flag) { option = OneOf(flag, cursor.Value(flag), choices); };
  };
  const std::map<std::string, Reader> readers = {
    { "-o", text(o.output) },
    { "--output", text(o.output) },
    { "--threshold", [&](const std::string & flag) { ReadThreshold(cursor, flag, o); } },
    { "--bbox", [&](const std::string & flag) { ReadBox(cursor, flag, o); } },
    { "--bbox-index", [&](const std::string & flag) { ReadBox(cursor, flag, o); } },
    { "--seed", [&](const std::string & flag) { ReadSeed(cursor, flag, o); } },
    { "--seed-index", [&](const std::string & flag) { ReadSeed(cursor, flag, o); } },
    { "--whole-box", set(o.wholeBox, true) },
    { "--kernel-radius", number(o.kernelRadius) },
    { "--time-scale", number(o.timeScale) },
    { "--reference-frame", whole(o.referenceFrame) },
    { "--edge-length", number(o.edgeLength) },
    { "--not-periodic", set(o.periodic, false) },
    { "--lloyd", set(o.lloyd, true) },
    { "--one-split", set(o.oneSplit, true) },
    { "--keep-noise", set(o.keepNoise, true) },
    { "--keep-slice-positions", set(o.keepSlicePositions, true) },
    { "--enrichment", choice(o.enrichment, itk::DynamicSurfaceSettings::EnrichmentChoices()) },
    { "--interpolation", choice(o.interpolation, itk::DynamicSurfaceSettings::InterpolationChoices()) },
    { "--threads", whole(o.threads) },
    { "--format", choice(o.format, { "vtk", "obj" }) },
    { "--series", text(o.series) },
    { "--overwrite", set(o.overwrite, true) },
    { "--quiet", set(o.quiet, true) },
    { "--no-report", set(o.noReport, true) },
    { "--report-every-frame", set(o.reportEveryFrame, true) },
    { "--reference-labels", [&](const std::string & flag) { ReadReferenceLabels(cursor, flag, o); } },
    { "--reference", text(o.reference) },
    { "--reference-label", [&](const std::string & flag) { ReadReferenceLabel(cursor, flag, o); } },
    { "--demo", set(o.demo, true) },
  };
  while (!cursor.AtEnd())
  {
    const std::string & word = cursor.Take();
    const auto          reader = readers.find(word);
    if (reader != readers.end())
    {
      reader->second(word);
    }
    else if (!word.empty() && word[0] == '-')
    {
      throw std::invalid_argument("unknown flag " + Quoted(word) + " (see --help)");
    }
    else if (word.empty())
    {
      throw std::invalid_argument("an empty word where the input should be: give a 4-D image file or a DICOM folder");
    }
    else if (o.input.empty())
    {
      o.input = word;
    }
    else
    {
      throw std::invalid_argument("more than one input given (" + Quoted(o.input) + " and " + Quoted(word) + ")");
    }
  }
  CheckComplete(o);
  return o;
}

} // namespace dynamic_surface
