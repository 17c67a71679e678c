/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkDicomCineSeriesReader.h"
#include "itkDicomFileCompleteness.h"
#include "itkGDCMImageIO.h"
#include "itkImageFileReader.h"
#include "itkVector.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <sstream>

namespace itk {
namespace {
struct Header
{
  std::string file;
  double      position[3]{ 0, 0, 0 };
  double      row[3]{ 0, 0, 0 };
  double      column[3]{ 0, 0, 0 };
  double      spacing[2]{ 0, 0 };
  std::string series;
  std::string description;
  double      trigger{ 0.0 };
  long        instance{ 0 };
  unsigned    size[2]{ 0, 0 };
};

bool
ParseNumbers(const std::string & text, double * values, unsigned int count)
{
  std::string cleaned = text;
  std::replace(cleaned.begin(), cleaned.end(), '\\', ' ');
  std::istringstream in(cleaned);
  for (unsigned int i = 0; i < count; ++i)
  {
    if (!(in >> values[i]))
    {
      return false;
    }
  }
  return true;
}

[[noreturn]] void
Fail(const std::string & message)
{
  throw ExceptionObject(__FILE__, __LINE__, message, ITK_LOCATION);
}

// "UID ('description', n files), ..." for a message.
std::string
SeriesList(const std::vector<Header> & headers)
{
  std::map<std::string, std::pair<std::size_t, std::string>> series;
  for (const auto & h : headers)
  {
    ++series[h.series].first;
    series[h.series].second = h.description;
  }
  std::ostringstream list;
  for (const auto & s : series)
  {
    list << (list.tellp() > 0 ? ", " : "") << (s.first.empty() ? "(no UID)" : s.first) << " ('" << s.second.second
         << "', " << s.second.first << " files)";
  }
  return list.str();
}

// The files of one stack: those of the chosen series, or all of them when no two series hold the same slice
// position (some scanners write each slice of a cine stack as a series of its own). Two series over the same
// slices (a repeated acquisition) would otherwise be read as one series with twice the phases.
std::vector<Header>
OneStack(const std::vector<Header> & headers, const std::string & chosen, const std::string & folder)
{
  if (!chosen.empty())
  {
    std::vector<Header> kept;
    std::copy_if(
      headers.begin(), headers.end(), std::back_inserter(kept), [&](const Header & h) { return h.series == chosen; });
    if (kept.empty())
    {
      Fail("no DICOM image in '" + folder + "' belongs to the series '" + chosen + "'; it holds " +
           SeriesList(headers));
    }
    return kept;
  }
  std::map<std::string, std::string> seriesAt;
  for (const auto & h : headers)
  {
    std::ostringstream key;
    key << std::llround(h.position[0] * 100.0) << " " << std::llround(h.position[1] * 100.0) << " "
        << std::llround(h.position[2] * 100.0);
    const auto found = seriesAt.emplace(key.str(), h.series);
    if (!found.second && found.first->second != h.series)
    {
      Fail("the folder '" + folder + "' holds several series over the same slices: " + SeriesList(headers) +
           "; choose one by its SeriesInstanceUID (the program's --series, Python's series=)");
    }
  }
  return headers;
}
// The folder's regular files, sorted by name.
std::vector<std::string>
RegularFiles(const std::string & folder)
{
  namespace fs = std::filesystem;
  if (folder.empty() || !fs::is_directory(folder))
  {
    Fail("'" + folder + "' is not a folder; give the folder of the cine DICOM files");
  }
  std::vector<std::string> files;
  for (const auto & entry : fs::directory_iterator(folder))
  {
    if (entry.is_regular_file())
    {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The geometry, series and timing tags of one file; false for a file that is not a DICOM image (it is skipped),
// an exception for an image without the geometry a stack needs.
bool
ReadHeader(const std::string & file, Header & h)
{
  // Walked first: GDCM aborts the process on some short files and reads others with zeros for pixels.
  DicomFileCompleteness::Verify(file);
  auto io = GDCMImageIO::New();
  if (!io->CanReadFile(file.c_str()))
  {
    return false;
  }
  io->SetFileName(file);
  io->ReadImageInformation();
  std::string value;
  h.file = file;
  double orientation[6];
  if (!io->GetValueFromTag("0020|0032", value) || !ParseNumbers(value, h.position, 3) ||
      !io->GetValueFromTag("0020|0037", value) || !ParseNumbers(value, orientation, 6))
  {
    Fail("'" + file + "' has no ImagePositionPatient or ImageOrientationPatient: not a slice of a stack");
  }
  std::copy(orientation, orientation + 3, h.row);
  std::copy(orientation + 3, orientation + 6, h.column);
  // Row spacing (between rows), column spacing. Without it a pixel's size is unknown: never 1 mm by default.
  value.clear();
  if (!io->GetValueFromTag("0028|0030", value) || !ParseNumbers(value, h.spacing, 2) ||
      !(h.spacing[0] > 0.0 && h.spacing[1] > 0.0 && std::isfinite(h.spacing[0]) && std::isfinite(h.spacing[1])))
  {
    Fail("'" + file + "' has no valid PixelSpacing (0028,0030)" +
         (value.empty() ? std::string() : ": '" + value + "'") + "; the pixels' size in mm is needed for volumes");
  }
  io->GetValueFromTag("0020|000e", h.series);
  io->GetValueFromTag("0008|103e", h.description);
  if (io->GetValueFromTag("0018|1060", value))
  {
    ParseNumbers(value, &h.trigger, 1);
  }
  if (io->GetValueFromTag("0020|0013", value))
  {
    double instance = 0.0;
    ParseNumbers(value, &instance, 1);
    h.instance = static_cast<long>(instance);
  }
  h.size[0] = static_cast<unsigned>(io->GetDimensions(0));
  h.size[1] = static_cast<unsigned>(io->GetDimensions(1));
  return true;
}

// One stack: the same size, orientation and pixel spacing everywhere.
void
CheckOneGeometry(const std::vector<Header> & headers)
{
  const Header & first = headers.front();
  for (const auto & h : headers)
  {
    double difference = 0.0;
    for (unsigned int d = 0; d < 3; ++d)
    {
      difference += std::abs(h.row[d] - first.row[d]) + std::abs(h.column[d] - first.column[d]);
    }
    std::ostringstream message;
    if (std::abs(h.spacing[0] - first.spacing[0]) > 1e-4 * first.spacing[0] ||
        std::abs(h.spacing[1] - first.spacing[1]) > 1e-4 * first.spacing[1])
    {
      message << "'" << h.file << "' has pixels of " << h.spacing[0] << " x " << h.spacing[1] << " mm, '" << first.file
              << "' of " << first.spacing[0] << " x " << first.spacing[1]
              << " (PixelSpacing, 0028,0030): one stack has one pixel size";
      Fail(message.str());
    }
    if (h.size[0] != first.size[0] || h.size[1] != first.size[1] || difference > 1e-3)
    {
      message << "'" << h.file << "' is " << h.size[0] << " x " << h.size[1] << " or oriented differently from '"
              << first.file << "' (" << first.size[0] << " x " << first.size[1]
              << "): the folder mixes series; give one cine stack";
      Fail(message.str());
    }
  }
}

// The files in slices along the normal (to 0.01 mm) and phases by trigger time, checked for missing phases and
// gaps between slices.
struct Stack
{
  std::vector<std::vector<std::string>> files; // [slice][phase]
  std::vector<std::vector<long>>        instances;
  std::vector<double>                   positions; // mm along the normal
  std::size_t                           phases{ 0 };
  double                                meanInterval{ 0.0 }; // ms between phases
  Header                                lowest;              // the first phase of the lowest slice
};

Stack
SortIntoSlicesAndPhases(const std::vector<Header> & headers, const Vector<double, 3> & normal)
{
  std::map<long long, std::vector<Header>> slices;
  for (const auto & h : headers)
  {
    const double along = h.position[0] * normal[0] + h.position[1] * normal[1] + h.position[2] * normal[2];
    slices[std::llround(along * 100.0)].push_back(h);
  }
  if (slices.size() < 2)
  {
    Fail("the folder holds one slice position only; a 3-D stack over time needs at least two");
  }
  Stack               stack;
  std::vector<double> intervals;
  for (auto & slice : slices)
  {
    auto & list = slice.second;
    std::sort(list.begin(), list.end(), [](const Header & a, const Header & b) {
      return a.trigger != b.trigger ? a.trigger < b.trigger : a.instance < b.instance;
    });
    if (stack.phases == 0)
    {
      stack.phases = list.size();
    }
    if (list.size() != stack.phases)
    {
      std::ostringstream message;
      message << "the slice at " << slice.first / 100.0 << " mm along the normal has " << list.size()
              << " phases, the first slice " << stack.phases << ": a phase is missing or two series are mixed";
      Fail(message.str());
    }
    stack.positions.push_back(slice.first / 100.0);
    std::vector<std::string> names;
    std::vector<long>        instances;
    for (std::size_t p = 0; p < list.size(); ++p)
    {
      names.push_back(list[p].file);
      instances.push_back(list[p].instance);
      if (p > 0)
      {
        intervals.push_back(list[p].trigger - list[p - 1].trigger);
      }
    }
    stack.files.push_back(names);
    stack.instances.push_back(instances);
  }
  if (stack.phases < 2)
  {
    Fail("each slice has one phase only; a cine series needs at least two");
  }
  const auto & positions = stack.positions;
  const double sliceSpacing = (positions.back() - positions.front()) / (positions.size() - 1);
  for (std::size_t s = 1; s < positions.size(); ++s)
  {
    if (std::abs(positions[s] - positions[s - 1] - sliceSpacing) > 0.1 * sliceSpacing)
    {
      std::ostringstream message;
      message << "slices " << s - 1 << " and " << s << " are " << positions[s] - positions[s - 1]
              << " mm apart where the stack's mean is " << sliceSpacing << " mm: a gap or a missing slice";
      Fail(message.str());
    }
  }
  for (const double i : intervals)
  {
    stack.meanInterval += i / intervals.size();
  }
  stack.lowest = slices.begin()->second.front();
  return stack;
}
} // namespace

void
DicomCineSeriesReader::EnlargeOutputRequestedRegion(DataObject * output)
{
  output->SetRequestedRegionToLargestPossibleRegion(); // the files are read whole
}

void
DicomCineSeriesReader::GenerateOutputInformation()
{
  std::vector<Header> headers;
  for (const auto & file : RegularFiles(m_Directory))
  {
    Header h;
    if (ReadHeader(file, h))
    {
      headers.push_back(h);
    }
  }
  if (headers.empty())
  {
    itkExceptionMacro("no DICOM image in '" << m_Directory << "'");
  }
  headers = OneStack(headers, m_SeriesInstanceUID, m_Directory);
  CheckOneGeometry(headers);
  const Header &          first = headers.front();
  const Vector<double, 3> row(first.row), column(first.column);
  const Vector<double, 3> normal = CrossProduct(row, column);
  const Stack             stack = SortIntoSlicesAndPhases(headers, normal);
  m_FileNames = stack.files;
  m_InstanceNumbers = stack.instances;

  OutputImageType *           output = this->GetOutput();
  OutputImageType::RegionType region;
  OutputImageType::SizeType   size;
  size[0] = first.size[0];
  size[1] = first.size[1];
  size[2] = stack.positions.size();
  size[3] = stack.phases;
  region.SetSize(size);
  output->SetLargestPossibleRegion(region);
  OutputImageType::SpacingType spacing;
  spacing[0] = first.spacing[1]; // PixelSpacing is (between rows, between columns)
  spacing[1] = first.spacing[0];
  spacing[2] = (stack.positions.back() - stack.positions.front()) / (stack.positions.size() - 1);
  spacing[3] = stack.meanInterval > 0.0 ? stack.meanInterval / 1000.0 : 1.0;
  output->SetSpacing(spacing);
  OutputImageType::PointType origin;
  for (unsigned int d = 0; d < 3; ++d)
  {
    origin[d] = stack.lowest.position[d];
  }
  origin[3] = 0.0;
  output->SetOrigin(origin);
  OutputImageType::DirectionType direction;
  direction.SetIdentity();
  for (unsigned int d = 0; d < 3; ++d)
  {
    direction[d][0] = first.row[d];
    direction[d][1] = first.column[d];
    direction[d][2] = normal[d];
  }
  output->SetDirection(direction);
}

void
DicomCineSeriesReader::GenerateData()
{
  OutputImageType * output = this->GetOutput();
  this->AllocateOutputs();
  using SliceType = Image<float, 2>;
  const auto        size = output->GetLargestPossibleRegion().GetSize();
  const std::size_t sliceLength = size[0] * size[1];
  for (std::size_t s = 0; s < m_FileNames.size(); ++s)
  {
    for (std::size_t p = 0; p < m_FileNames[s].size(); ++p)
    {
      auto reader = ImageFileReader<SliceType>::New();
      reader->SetImageIO(GDCMImageIO::New());
      reader->SetFileName(m_FileNames[s][p]);
      reader->Update();
      const float * source = reader->GetOutput()->GetBufferPointer();
      float *       target = output->GetBufferPointer() + (p * size[2] + s) * sliceLength;
      std::copy(source, source + sliceLength, target);
    }
  }
}

void
DicomCineSeriesReader::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Directory: " << m_Directory << std::endl;
  os << indent << "SeriesInstanceUID: " << m_SeriesInstanceUID << std::endl;
  os << indent << "FileNames: " << m_FileNames.size() << " slices" << std::endl;
  os << indent << "InstanceNumbers: " << m_InstanceNumbers.size() << " slices" << std::endl;
}

} // end namespace itk
