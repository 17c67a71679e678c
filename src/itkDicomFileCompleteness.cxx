/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkDicomFileCompleteness.h"

#include "itkMacro.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <vector>

namespace itk {
namespace {
constexpr std::uint32_t Undefined = 0xFFFFFFFFu;

// Walks DICOM data elements (PS3.5 section 7) over a file's bytes, throwing where one runs past the end.
class ElementWalker
{
public:
  ElementWalker(const std::string & fileName, const std::vector<unsigned char> & bytes)
      : m_FileName(fileName)
      , m_Bytes(bytes)
  {
  }

  std::size_t m_Position{ 0 };
  bool        m_PixelData{ false };

  std::uint16_t
  U16(std::size_t at) const
  {
    return static_cast<std::uint16_t>(m_Bytes[at] | (m_Bytes[at + 1] << 8));
  }

  std::uint32_t
  U32(std::size_t at) const
  {
    return static_cast<std::uint32_t>(U16(at)) | (static_cast<std::uint32_t>(U16(at + 2)) << 16);
  }

  std::size_t
  Left() const
  {
    return m_Bytes.size() - m_Position;
  }

  [[noreturn]] void
  Short(std::uint16_t group, std::uint16_t element, const std::string & what) const
  {
    std::ostringstream message;
    message << "the DICOM file '" << m_FileName << "' is cut short or damaged: element (" << std::hex << std::uppercase
            << std::setfill('0') << std::setw(4) << group << "," << std::setw(4) << element << std::dec << ") " << what
            << " (an interrupted copy?)";
    throw ExceptionObject(__FILE__, __LINE__, message.str(), ITK_LOCATION);
  }

  void
  Need(std::size_t bytes, std::uint16_t group, std::uint16_t element, const char * part) const
  {
    if (Left() < bytes)
    {
      std::ostringstream what;
      what << "needs " << bytes << " bytes for its " << part << ", " << Left() << " remain";
      Short(group, element, what.str());
    }
  }

  // One element at m_Position; its value is skipped, or walked into where its length is undefined. Returns
  // the value's offset and length (length Undefined for a walked sequence).
  std::pair<std::size_t, std::uint32_t>
  Element(bool explicitVR)
  {
    Need(8, 0, 0, "tag");
    const std::uint16_t group = U16(m_Position), element = U16(m_Position + 2);
    std::uint32_t       length = 0;
    bool                sequence = false;
    bool                implicitInside = !explicitVR;
    if (explicitVR && group != 0xFFFE)
    {
      const char vr[3] = { static_cast<char>(m_Bytes[m_Position + 4]), static_cast<char>(m_Bytes[m_Position + 5]), 0 };
      static const char * longForms[] = {
        "OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"
      };
      bool longForm = false;
      for (const char * l : longForms)
      {
        longForm = longForm || std::strcmp(vr, l) == 0;
      }
      if (longForm)
      {
        Need(12, group, element, "header");
        length = U32(m_Position + 8);
        m_Position += 12;
      }
      else
      {
        length = U16(m_Position + 6);
        m_Position += 8;
      }
      sequence = std::strcmp(vr, "SQ") == 0;
      implicitInside = std::strcmp(vr, "UN") == 0; // an undefined-length UN holds implicit VR (PS3.5 6.2.2)
    }
    else
    {
      length = U32(m_Position + 4);
      m_Position += 8;
      sequence = length == Undefined;
    }
    const bool pixels = group == 0x7FE0 && element == 0x0010;
    m_PixelData = m_PixelData || pixels;
    const std::size_t start = m_Position;
    if (length == Undefined)
    {
      if (!sequence && !pixels && !implicitInside)
      {
        Short(group, element, "has an undefined length but is no sequence");
      }
      this->Items(pixels ? true : !implicitInside, group, element);
      return { start, Undefined };
    }
    Need(length, group, element, pixels ? "pixel data" : "value");
    m_Position += length;
    return { start, length };
  }

  // Items up to the sequence delimiter; an item of undefined length holds elements up to its delimiter.
  void
  Items(bool explicitVR, std::uint16_t group, std::uint16_t element)
  {
    while (true)
    {
      Need(8, group, element, "next item");
      const std::uint16_t g = U16(m_Position), e = U16(m_Position + 2);
      const std::uint32_t length = U32(m_Position + 4);
      m_Position += 8;
      if (g == 0xFFFE && e == 0xE0DD)
      {
        return;
      }
      if (g != 0xFFFE || e != 0xE000)
      {
        Short(group, element, "holds something other than items");
      }
      if (length != Undefined)
      {
        Need(length, group, element, "item");
        m_Position += length;
        continue;
      }
      while (true)
      {
        Need(8, group, element, "item's next element");
        if (U16(m_Position) == 0xFFFE && U16(m_Position + 2) == 0xE00D)
        {
          m_Position += 8;
          break;
        }
        this->Element(explicitVR);
      }
    }
  }

private:
  const std::string &                m_FileName;
  const std::vector<unsigned char> & m_Bytes;
};
} // namespace

bool
DicomFileCompleteness::Verify(const std::string & fileName)
{
  std::ifstream              in(fileName, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 132 || std::memcmp(bytes.data() + 128, "DICM", 4) != 0)
  {
    return false;
  }
  ElementWalker walker(fileName, bytes);
  walker.m_Position = 132;
  // The file meta group is explicit VR little endian whatever the data set's transfer syntax.
  std::string syntax;
  while (walker.Left() >= 4 && walker.U16(walker.m_Position) == 0x0002)
  {
    const bool isSyntax = walker.U16(walker.m_Position + 2) == 0x0010;
    const auto value = walker.Element(true);
    if (isSyntax)
    {
      syntax.assign(reinterpret_cast<const char *>(bytes.data() + value.first), value.second);
      syntax.erase(syntax.find_last_not_of(std::string(" \0", 2)) + 1);
    }
  }
  if (syntax == "1.2.840.10008.1.2.2" || syntax == "1.2.840.10008.1.2.1.99")
  {
    return false; // big endian, deflated: GDCM's to read
  }
  const bool explicitVR = syntax != "1.2.840.10008.1.2";
  // A few stray bytes after the pixel data are no element; GDCM ignores them too.
  while (walker.Left() > 0 && !(walker.m_PixelData && walker.Left() < 8))
  {
    walker.Element(explicitVR);
  }
  if (!walker.m_PixelData)
  {
    walker.Short(0x7FE0, 0x0010, "(the pixel data) is missing");
  }
  return true;
}
} // namespace itk
