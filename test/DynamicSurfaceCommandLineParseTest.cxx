/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// The program's command line without running the program: what the flags give, and the one-line refusals of
// what they cannot take. (DynamicSurfaceCommandLineTest runs the program itself on bad input of every kind.)
#include "DynamicSurfaceCommandLine.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {
using dynamic_surface::ParseCommandLine;

std::vector<std::string>
Words(const std::string & line)
{
  std::istringstream       in(line);
  std::vector<std::string> words;
  for (std::string word; in >> word;)
  {
    words.push_back(word);
  }
  return words;
}

// The message of the refusal of line; the test fails where the line is accepted.
std::string
Refusal(const std::string & line)
{
  try
  {
    ParseCommandLine(Words(line));
  }
  catch (const std::invalid_argument & e)
  {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << line;
  return "";
}
} // namespace

TEST(CommandLineParse, EveryFlagReachesItsOption)
{
  const auto o = ParseCommandLine(
    Words("study.mha -o out --threshold 42.5 --bbox -40 -30.5 -50 40 50 40 --seed-index 1 2.5 3 --kernel-radius 2 "
          "--time-scale 3 --reference-frame 4 --edge-length 1.5 --not-periodic --lloyd --one-split --keep-noise "
          "--keep-slice-positions "
          "--enrichment off "
          "--interpolation flow --threads 2 --format obj --series 1.2.3 --overwrite --quiet --report-every-frame"));
  EXPECT_EQ(o.input, "study.mha");
  EXPECT_EQ(o.output, "out");
  EXPECT_TRUE(o.hasThreshold);
  EXPECT_FALSE(o.autoThreshold);
  EXPECT_DOUBLE_EQ(o.threshold, 42.5);
  ASSERT_TRUE(o.hasBox);
  EXPECT_FALSE(o.boxInIndices);
  const double box[6] = { -40, -30.5, -50, 40, 50, 40 };
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_DOUBLE_EQ(o.box[k], box[k]) << k;
  }
  ASSERT_TRUE(o.hasSeed);
  EXPECT_TRUE(o.seedInIndices);
  EXPECT_DOUBLE_EQ(o.seed[1], 2.5);
  EXPECT_DOUBLE_EQ(o.kernelRadius, 2.0);
  EXPECT_DOUBLE_EQ(o.timeScale, 3.0);
  EXPECT_EQ(o.referenceFrame, 4);
  EXPECT_DOUBLE_EQ(o.edgeLength, 1.5);
  EXPECT_FALSE(o.periodic);
  EXPECT_TRUE(o.lloyd);
  EXPECT_TRUE(o.oneSplit);
  EXPECT_TRUE(o.keepNoise);
  EXPECT_TRUE(o.keepSlicePositions);
  EXPECT_EQ(o.enrichment, "off");
  EXPECT_EQ(o.interpolation, "flow");
  EXPECT_EQ(o.threads, 2);
  EXPECT_EQ(o.format, "obj");
  EXPECT_EQ(o.series, "1.2.3");
  EXPECT_TRUE(o.overwrite);
  EXPECT_TRUE(o.quiet);
  EXPECT_TRUE(o.reportEveryFrame);
  EXPECT_FALSE(o.noReport);
  EXPECT_FALSE(o.demo);
  EXPECT_FALSE(o.help);
}

TEST(CommandLineParse, DefaultsAreThoseTheHelpNames)
{
  const auto o = ParseCommandLine(Words("study -o out --threshold auto"));
  EXPECT_TRUE(o.autoThreshold);
  EXPECT_FALSE(o.hasBox);
  EXPECT_FALSE(o.hasSeed);
  EXPECT_EQ(o.kernelRadius, 0.0);
  EXPECT_EQ(o.timeScale, 0.0);
  EXPECT_EQ(o.referenceFrame, 0);
  EXPECT_EQ(o.edgeLength, 0.0);
  EXPECT_TRUE(o.periodic);
  EXPECT_EQ(o.enrichment, "auto");
  EXPECT_EQ(o.interpolation, "linear");
  EXPECT_EQ(o.format, "");
  const auto demo = ParseCommandLine(Words("--demo -o out"));
  EXPECT_TRUE(demo.demo);
  EXPECT_FALSE(demo.hasThreshold);
}

TEST(CommandLineParse, HelpAnswersWhateverElseIsGiven)
{
  EXPECT_TRUE(ParseCommandLine(Words("--help")).help);
  EXPECT_TRUE(ParseCommandLine(Words("x --frobnicate -h")).help);
  EXPECT_TRUE(ParseCommandLine(Words("x -h --frobnicate")).help);
  EXPECT_NE(std::string(dynamic_surface::CommandLineUsage()).find("--bbox-index"), std::string::npos);
}

TEST(CommandLineParse, EachRefusalNamesTheFlagWhatItTakesAndWhatItGot)
{
  struct Case
  {
    std::string line;
    std::string words;
  };
  const std::vector<Case> cases = {
    { "x -o o --threshold abc", "--threshold takes a number (a grey-value step) or auto; got 'abc'" },
    { "x -o o --threshold nan", "--threshold takes a number" },
    { "x -o o --threshold", "--threshold needs a value" },
    { "x -o o --threshold 1 --bbox 1 2 3 4 5", "--bbox takes 6 numbers, X0 Y0 Z0 X1 Y1 Z1 (mm); got 5" },
    { "x --threshold 1 --bbox 1 2 3 4 5 -o o", "--bbox takes 6 numbers" },
    { "x -o o --threshold 1 --bbox-index 1 2 3", "--bbox-index takes 6 numbers, I0 J0 K0 I1 J1 K1" },
    { "x -o o --threshold 1 --bbox 10 0 0 0 10 10", "lower corner first" },
    { "x -o o --threshold 1 --bbox 0 0 0 1 1 1 --bbox-index 0 0 0 1 1 1", "give the box once" },
    { "x -o o --threshold 1 --bbox 0 0 0 1 1 inf", "--bbox takes a number; got 'inf'" },
    { "x -o o --threshold 1 --seed 1 2", "--seed takes 3 numbers, X Y Z (mm); got 2" },
    { "x -o o --threshold 1 --seed 1 2 3 --seed-index 1 2 3", "give the seed once" },
    { "x -o o --threshold 1 --seed 1 2 3 --whole-box", "--seed and --whole-box exclude each other" },
    { "x -o o --threshold 1 --reference-frame 1.5", "--reference-frame takes a whole number from 0 to 1000000" },
    { "x -o o --threshold 1 --threads -2", "--threads takes a whole number" },
    { "x -o o --threshold 1 --edge-length 1e999", "--edge-length takes a number; got '1e999'" },
    { "x -o o --threshold 1 --enrichment maybe", "--enrichment takes auto, on or off; got 'maybe'" },
    { "x -o o --threshold 1 --interpolation cubic", "--interpolation takes linear or flow; got 'cubic'" },
    { "x -o o --threshold 1 --format stl", "--format takes vtk or obj; got 'stl'" },
    { "x -o o --threshold 1 --frobnicate", "unknown flag '--frobnicate'" },
    { "x y -o o --threshold 1", "more than one input given ('x' and 'y')" },
    { "x --threshold 1", "no output folder" },
    { "-o o --threshold 1", "no input" },
    { "x -o o", "no threshold" },
  };
  for (const auto & c : cases)
  {
    const std::string message = Refusal(c.line);
    EXPECT_NE(message.find(c.words), std::string::npos) << c.line << "\n  said: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(CommandLineParse, WordsOfTheUsersStayOnTheMessagesOneLine)
{
  // Found by ./run fuzz: a word with a line break in it made a refusal of two lines.
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
    { { "a\nb", "c", "-o", "o" }, "more than one input given ('a\\nb' and 'c')" },
    { { "x", "-o", "o", "--threshold", "1\t2" }, "got '1\\t2'" },
    { { "x", "-o", "o", "--\x01" }, "unknown flag '--\\x01'" },
    { { "x", "-o", "o", "--threshold", std::string(200, '7') + "x" }, "got '" + std::string(80, '7') + "...'" },
    { { "", "-o", "o", "--threshold", "1" }, "an empty word where the input should be" },
  };
  for (const auto & c : cases)
  {
    std::string message;
    try
    {
      ParseCommandLine(c.first);
      ADD_FAILURE() << "accepted: " << c.second;
    }
    catch (const std::invalid_argument & e)
    {
      message = e.what();
    }
    EXPECT_NE(message.find(c.second), std::string::npos) << c.second << "\n  said: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(CommandLineParse, TheReportsFlags)
{
  EXPECT_TRUE(ParseCommandLine(Words("study.mha -o out --threshold 1 --no-report")).noReport);
  const auto o = ParseCommandLine(Words("study.mha -o out --threshold 1 --reference-labels 3 ed.nii.gz "
                                        "--reference-labels 12 es.nii.gz --reference-label 3 --reference c"));
  ASSERT_EQ(o.referenceLabels.size(), 2u);
  EXPECT_EQ(o.referenceLabels[0], std::make_pair(3, std::string("ed.nii.gz")));
  EXPECT_EQ(o.referenceLabels[1], std::make_pair(12, std::string("es.nii.gz")));
  EXPECT_EQ(o.referenceLabel, 3);
  EXPECT_EQ(o.reference, "c");
  EXPECT_EQ(ParseCommandLine(Words("study.mha -o out --threshold 1")).referenceLabel, -1);
  for (const char * bad : { "--reference-labels 1.5 ed.nii.gz",
                            "--reference-labels ed.nii.gz",
                            "--reference-label 0 --reference-labels 1 a",
                            "--reference-label 3",
                            "--report-every-frame --no-report",
                            "--reference c --no-report" })
  {
    EXPECT_THROW(ParseCommandLine(Words(std::string("study.mha -o out --threshold 1 ") + bad)), std::invalid_argument)
      << bad;
  }
}
