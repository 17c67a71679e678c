/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
// Every class's Print() names every data member its header declares: the members are read from the header
// itself (each declaration `Type m_Name ...;` in the class's body), so a member added without a line in
// PrintSelf fails here. (Members of nested types are theirs, not the class's.)
#include "itkBloodPoolConditionedImageFilter.h"
#include "itkBloodPoolInsertedSliceOutlineImageFilter.h"
#include "itkBloodPoolSliceDistance.h"
#include "itkBoundaryVotesToPointSetFilter.h"
#include "itkBreathHoldSliceAlignmentImageFilter.h"
#include "itkCardiacPhantomAnatomy.h"
#include "itkCardiacPhantomImageSource.h"
#include "itkClusterBoundaryImageFilter.h"
#include "itkDicomCineSeriesReader.h"
#include "itkDynamicSurfaceReconstructionFilter.h"
#include "itkDynamicSurfaceReportWriter.h"
#include "itkDynamicSurfaceResultWriter.h"
#include "itkDynamicSurfaceTrackingFilter.h"
#include "itkHierarchicalLucasKanadeFlowImageFilter.h"
#include "itkLeftVentricleFinder.h"
#include "itkNoiseAdaptiveSmoothingImageFilter.h"
#include "itkOpticalFlowSliceInterpolationImageFilter.h"
#include "itkSeededBloodPoolImageFilter.h"
#include "itkSurfaceRemesher.h"
#include "itkPointSetToWeightedLeastSquaresSurfaceFilter.h"
#include "itkWLSSurfaceMeshSource.h"
#include "itkWeightedLeastSquaresSurface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {
// The data members declared in the body of `className` in include/<header>: what follows `m_` in each line that
// declares one (a type, the name, an optional initialiser, a semicolon).
std::set<std::string>
DeclaredMembers(const std::string & header, const std::string & className)
{
  std::ifstream in(std::string(DYNAMIC_SURFACE_SOURCE_DIR) + "/include/" + header);
  EXPECT_TRUE(in) << "cannot read include/" << header;
  std::stringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  const std::regex  opening("\\n(class|struct) " + className + "\\b[^;]*?\\n\\{");
  std::smatch       found;
  EXPECT_TRUE(std::regex_search(all, found, opening)) << "no class " << className << " in " << header;
  const std::size_t     begin = static_cast<std::size_t>(found.position(0));
  const std::string     body = all.substr(begin, all.find("\n};", begin) - begin);
  const std::regex      declaration("^\\s*(?!return\\b)[A-Za-z_][\\w:<>, *&]*[\\s*&>]m_(\\w+)\\s*(\\{[^;]*\\})?\\s*;");
  std::set<std::string> members;
  std::istringstream    lines(body);
  int                   depth = 0; // of braces: the class's own members are declared at depth 1
  for (std::string line; std::getline(lines, line);)
  {
    std::smatch m;
    if (depth == 1 && std::regex_search(line, m, declaration))
    {
      members.insert(m[1]);
    }
    depth += static_cast<int>(std::count(line.begin(), line.end(), '{') - std::count(line.begin(), line.end(), '}'));
  }
  return members;
}

template <typename TObject>
void
ExpectPrintNamesEveryMember(const TObject * object, const std::string & header, const std::string & className)
{
  std::ostringstream printed;
  object->Print(printed);
  const auto members = DeclaredMembers(header, className);
  EXPECT_FALSE(members.empty()) << className << ": no members found in " << header;
  for (const auto & member : members)
  {
    EXPECT_NE(printed.str().find(member), std::string::npos)
      << className << "::PrintSelf does not name m_" << member << "; it printed:\n"
      << printed.str();
  }
}

using Image4 = itk::Image<float, 4>;
using Mask4 = itk::Image<unsigned char, 4>;
using Surface = itk::WeightedLeastSquaresSurface<double, 4>;
using Boundary = itk::ClusterBoundaryImageFilter<Image4>;
using Conditioned = itk::BloodPoolConditionedImageFilter<Image4, Mask4>;
using Outline = itk::BloodPoolInsertedSliceOutlineImageFilter<Image4, Mask4>;
using Alignment = itk::BreathHoldSliceAlignmentImageFilter<Image4, Mask4>;
using Flow = itk::HierarchicalLucasKanadeFlowImageFilter<itk::Image<float, 2>>;
} // namespace

#define DYNAMIC_SURFACE_PRINT_TEST(Class, Header, Type)                                                                \
  TEST(PrintSelf, Class##NamesEveryMember)                                                                             \
  {                                                                                                                    \
    auto object = Type::New();                                                                                         \
    ExpectPrintNamesEveryMember(object.GetPointer(), Header, #Class);                                                  \
  }

DYNAMIC_SURFACE_PRINT_TEST(BloodPoolConditionedImageFilter, "itkBloodPoolConditionedImageFilter.h", Conditioned)
DYNAMIC_SURFACE_PRINT_TEST(BloodPoolInsertedSliceOutlineImageFilter,
                           "itkBloodPoolInsertedSliceOutlineImageFilter.h",
                           Outline)
DYNAMIC_SURFACE_PRINT_TEST(BloodPoolSliceDistance, "itkBloodPoolSliceDistance.h", itk::BloodPoolSliceDistance)
DYNAMIC_SURFACE_PRINT_TEST(BoundaryVotesToPointSetFilter,
                           "itkBoundaryVotesToPointSetFilter.h",
                           itk::BoundaryVotesToPointSetFilter<Boundary::OutputImageType>)
DYNAMIC_SURFACE_PRINT_TEST(BreathHoldSliceAlignmentImageFilter, "itkBreathHoldSliceAlignmentImageFilter.h", Alignment)
DYNAMIC_SURFACE_PRINT_TEST(CardiacPhantomAnatomy, "itkCardiacPhantomAnatomy.h", itk::CardiacPhantomAnatomy)
DYNAMIC_SURFACE_PRINT_TEST(CardiacPhantomImageSource, "itkCardiacPhantomImageSource.h", itk::CardiacPhantomImageSource)
DYNAMIC_SURFACE_PRINT_TEST(ClusterBoundaryImageFilter, "itkClusterBoundaryImageFilter.h", Boundary)
DYNAMIC_SURFACE_PRINT_TEST(DicomCineSeriesReader, "itkDicomCineSeriesReader.h", itk::DicomCineSeriesReader)
DYNAMIC_SURFACE_PRINT_TEST(DynamicSurfaceReconstructionFilter,
                           "itkDynamicSurfaceReconstructionFilter.h",
                           itk::DynamicSurfaceReconstructionFilter)
DYNAMIC_SURFACE_PRINT_TEST(DynamicSurfaceReportWriter,
                           "itkDynamicSurfaceReportWriter.h",
                           itk::DynamicSurfaceReportWriter)
DYNAMIC_SURFACE_PRINT_TEST(DynamicSurfaceResultWriter,
                           "itkDynamicSurfaceResultWriter.h",
                           itk::DynamicSurfaceResultWriter)
DYNAMIC_SURFACE_PRINT_TEST(DynamicSurfaceTrackingFilter,
                           "itkDynamicSurfaceTrackingFilter.h",
                           itk::DynamicSurfaceTrackingFilter)
DYNAMIC_SURFACE_PRINT_TEST(HierarchicalLucasKanadeFlowImageFilter, "itkHierarchicalLucasKanadeFlowImageFilter.h", Flow)
DYNAMIC_SURFACE_PRINT_TEST(LeftVentricleFinder, "itkLeftVentricleFinder.h", itk::LeftVentricleFinder<Image4>)
DYNAMIC_SURFACE_PRINT_TEST(NoiseAdaptiveSmoothingImageFilter,
                           "itkNoiseAdaptiveSmoothingImageFilter.h",
                           itk::NoiseAdaptiveSmoothingImageFilter<Image4>)
DYNAMIC_SURFACE_PRINT_TEST(OpticalFlowSliceInterpolationImageFilter,
                           "itkOpticalFlowSliceInterpolationImageFilter.h",
                           itk::OpticalFlowSliceInterpolationImageFilter<Image4>)
DYNAMIC_SURFACE_PRINT_TEST(SeededBloodPoolImageFilter,
                           "itkSeededBloodPoolImageFilter.h",
                           itk::SeededBloodPoolImageFilter<Image4>)
DYNAMIC_SURFACE_PRINT_TEST(SurfaceRemesher,
                           "itkSurfaceRemesher.h",
                           itk::SurfaceRemesher<itk::DynamicSurfaceTrackingFilter::QEMeshType>)
DYNAMIC_SURFACE_PRINT_TEST(WLSSurfaceMeshSource, "itkWLSSurfaceMeshSource.h", itk::WLSSurfaceMeshSource<Surface>)
DYNAMIC_SURFACE_PRINT_TEST(PointSetToWeightedLeastSquaresSurfaceFilter,
                           "itkPointSetToWeightedLeastSquaresSurfaceFilter.h",
                           itk::PointSetToWeightedLeastSquaresSurfaceFilter<
                             itk::BoundaryVotesToPointSetFilter<Boundary::OutputImageType>::OutputPointSetType>)
DYNAMIC_SURFACE_PRINT_TEST(WeightedLeastSquaresSurface, "itkWeightedLeastSquaresSurface.h", Surface)
