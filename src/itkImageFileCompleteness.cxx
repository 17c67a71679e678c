/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#include "itkImageFileCompleteness.h"

#include "itkMacro.h"
#include "itk_zlib.h"
#include "nifti1_io.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

namespace itk {
namespace {
namespace fs = std::filesystem;

std::string
Lowered(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool
EndsWith(const std::string & s, const std::string & suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string
Trimmed(const std::string & s)
{
  const auto first = s.find_first_not_of(" \t\r");
  const auto last = s.find_last_not_of(" \t\r");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

[[noreturn]] void
Short(const std::string & fileName, const std::string & what)
{
  std::ostringstream message;
  message << "the file '" << fileName << "' is cut short: " << what
          << " (an interrupted copy or download?); its missing voxels would be read as zeros";
  throw ExceptionObject(__FILE__, __LINE__, message.str(), ITK_LOCATION);
}

// A header's whole number, or an error that names the field: std::stoll's own exception says only "stoll".
long long
WholeNumber(const std::string & fileName, const std::string & field, const std::string & text)
{
  char * end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
  {
    std::ostringstream message;
    message << "the file '" << fileName << "' has '" << text << "' as its " << field << ", not a whole number";
    throw ExceptionObject(__FILE__, __LINE__, message.str(), ITK_LOCATION);
  }
  return value;
}

// The bytes a zlib or gzip stream starting at `offset` inflates to, whether it reached its end, and its first
// `keep` bytes. zlib's own inflate loop: ITK's readers give no way to ask how much they found.
struct Inflated
{
  std::uint64_t     bytes{ 0 };
  bool              complete{ false };
  std::vector<char> prefix;
};

Inflated
Inflate(const std::string & fileName, std::uint64_t offset, bool gzip, std::size_t keep, bool onlyPrefix = false)
{
  Inflated      result;
  std::ifstream in(fileName, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  z_stream stream;
  std::memset(&stream, 0, sizeof(stream));
  if (inflateInit2(&stream, gzip ? 16 + MAX_WBITS : MAX_WBITS) != Z_OK)
  {
    throw ExceptionObject(__FILE__, __LINE__, "zlib could not start inflating", ITK_LOCATION);
  }
  std::vector<char>          input(1 << 16);
  std::vector<unsigned char> output(1 << 18);
  bool                       failed = false;
  while (!result.complete && !failed && in && !(onlyPrefix && result.prefix.size() >= keep))
  {
    in.read(input.data(), static_cast<std::streamsize>(input.size()));
    const auto got = in.gcount();
    if (got <= 0)
    {
      break;
    }
    stream.next_in = reinterpret_cast<Bytef *>(input.data());
    stream.avail_in = static_cast<uInt>(got);
    do
    {
      stream.next_out = output.data();
      stream.avail_out = static_cast<uInt>(output.size());
      const int         status = inflate(&stream, Z_NO_FLUSH);
      const std::size_t produced = output.size() - stream.avail_out;
      if (result.prefix.size() < keep)
      {
        const std::size_t take = std::min(produced, keep - result.prefix.size());
        result.prefix.insert(result.prefix.end(), output.begin(), output.begin() + take);
      }
      result.bytes += produced;
      if (status == Z_STREAM_END)
      {
        result.complete = true;
      }
      else if (status != Z_OK && status != Z_BUF_ERROR)
      {
        failed = true;
      }
    } while (!result.complete && !failed && stream.avail_out == 0);
  }
  inflateEnd(&stream);
  return result;
}

// "Key = Value" (MetaImage) or "key: value" (NRRD) lines up to the one that ends the header; `end` is the
// offset just after it. Returns false when no such line comes in the first MiB.
bool
ReadHeader(const std::string &                                                                        fileName,
           char                                                                                       separator,
           const std::function<bool(const std::string &, const std::string &, const std::string &)> & last,
           std::map<std::string, std::string> &                                                       fields,
           std::uint64_t &                                                                            end)
{
  std::ifstream in(fileName, std::ios::binary);
  std::string   line;
  end = 0;
  while (end < (1u << 20) && std::getline(in, line))
  {
    end += line.size() + 1;
    if (line.find('\0') != std::string::npos)
    {
      return false; // binary bytes before the header's end: not a text header
    }
    const std::string trimmed = Trimmed(line);
    const auto        at = trimmed.find(separator);
    const std::string key = at == std::string::npos ? trimmed : Lowered(Trimmed(trimmed.substr(0, at)));
    const std::string value = at == std::string::npos ? std::string() : Trimmed(trimmed.substr(at + 1));
    if (at != std::string::npos)
    {
      fields[key] = value;
    }
    if (last(trimmed, key, value))
    {
      return true;
    }
  }
  return false;
}

// The data file a header names, relative to the header's folder.
std::string
DataFileBeside(const std::string & header, const std::string & name)
{
  const fs::path path(name);
  return path.is_absolute() ? name : (fs::path(header).parent_path() / path).string();
}

ImageFileCompleteness::Result
Compare(const std::string & fileName, std::uint64_t expected, std::uint64_t found, const std::string & unit)
{
  if (found < expected)
  {
    std::ostringstream what;
    what << "its header promises " << expected << " bytes of " << unit << ", it holds " << found;
    Short(fileName, what.str());
  }
  return { true, expected, found };
}

ImageFileCompleteness::Result
VerifyInflated(const std::string & fileName, std::uint64_t offset, bool gzip, std::uint64_t expected)
{
  const Inflated inflated = Inflate(fileName, offset, gzip, 0);
  if (!inflated.complete || inflated.bytes < expected)
  {
    std::ostringstream what;
    what << "its compressed pixel data " << (inflated.complete ? "holds " : "ends early, after ") << inflated.bytes
         << " of the " << expected << " bytes its header promises";
    Short(fileName, what.str());
  }
  return { true, expected, inflated.bytes };
}

ImageFileCompleteness::Result
VerifyMetaImage(const std::string & fileName, std::uint64_t expected)
{
  std::map<std::string, std::string> fields;
  std::uint64_t                      end = 0;
  const auto                         isLast = [](const std::string &, const std::string & key, const std::string &) {
    return key == "elementdatafile";
  };
  if (!ReadHeader(fileName, '=', isLast, fields, end))
  {
    // MetaIO may still read something from it (found by ./run fuzz: a garbled header whose pixels it sized at
    // 2^63 bytes); what cannot be checked is not read.
    throw ExceptionObject(__FILE__,
                          __LINE__,
                          "the file '" + fileName +
                            "' has no readable 'ElementDataFile = ...' line ending a text header: not a MetaImage "
                            "file this program can check",
                          ITK_LOCATION);
  }
  const std::string dataFile = fields["elementdatafile"];
  const bool        local = Lowered(dataFile) == "local";
  if (!local && (Lowered(dataFile) == "list" || dataFile.find('%') != std::string::npos ||
                 dataFile.find(' ') != std::string::npos))
  {
    // A list or a numbered pattern of slice files: MetaIO divides by the pattern's step unchecked (a zero step
    // ended the process with SIGFPE, found by ./run fuzz), and a cine stack comes in one file.
    throw ExceptionObject(__FILE__,
                          __LINE__,
                          "the file '" + fileName + "' keeps its pixels in a list of files ('ElementDataFile = " +
                            dataFile + "'); give a 4-D image whose pixels are in one file (.mha, or .mhd and .raw)",
                          ITK_LOCATION);
  }
  const std::string data = local ? fileName : DataFileBeside(fileName, dataFile);
  if (!fs::exists(data))
  {
    Short(fileName, "its data file '" + data + "' does not exist");
  }
  long long headerSize = 0;
  if (!local && fields.count("headersize"))
  {
    headerSize = WholeNumber(fileName, "HeaderSize", fields["headersize"]);
  }
  const std::uint64_t offset = local ? end : static_cast<std::uint64_t>(std::max(0LL, headerSize));
  const std::uint64_t length = fs::file_size(data);
  const std::uint64_t after = length > offset ? length - offset : 0;
  if (Lowered(fields["compresseddata"]) == "true")
  {
    return VerifyInflated(data, offset, false, expected);
  }
  return Compare(fileName, expected, headerSize < 0 ? length : after, "pixel data");
}

ImageFileCompleteness::Result
VerifyNrrd(const std::string & fileName, std::uint64_t expected)
{
  std::map<std::string, std::string> fields;
  std::uint64_t                      end = 0;
  const auto isLast = [](const std::string & line, const std::string &, const std::string &) { return line.empty(); };
  const bool attached = ReadHeader(fileName, ':', isLast, fields, end);
  const std::string named = fields.count("data file") ? fields["data file"] : fields["datafile"];
  if (named.empty() && !attached)
  {
    return {};
  }
  if (named.find(' ') != std::string::npos || named.find('%') != std::string::npos || Lowered(named) == "list")
  {
    throw ExceptionObject(__FILE__,
                          __LINE__,
                          "the file '" + fileName + "' keeps its pixels in a list of files ('data file: " + named +
                            "'); give a 4-D image whose pixels are in one file (.nrrd, or .nhdr and its data file)",
                          ITK_LOCATION);
  }
  const std::string data = named.empty() ? fileName : DataFileBeside(fileName, named);
  if (!fs::exists(data))
  {
    Short(fileName, "its data file '" + data + "' does not exist");
  }
  if (fields.count("line skip") && WholeNumber(fileName, "line skip", fields["line skip"]) != 0)
  {
    return {};
  }
  const long long byteSkip = fields.count("byte skip") ? WholeNumber(fileName, "byte skip", fields["byte skip"]) : 0;
  const std::uint64_t offset = (named.empty() ? end : 0) + static_cast<std::uint64_t>(std::max(0LL, byteSkip));
  const std::uint64_t length = fs::file_size(data);
  const std::string   encoding = Lowered(fields["encoding"]);
  if (encoding == "raw")
  {
    return Compare(fileName, expected, byteSkip < 0 ? length : (length > offset ? length - offset : 0), "pixel data");
  }
  if (encoding == "gzip" || encoding == "gz")
  {
    return VerifyInflated(data, offset, true, expected);
  }
  return {}; // ASCII, hex, bzip2
}

// NIfTI-1 (348-byte header, vox_offset a float at byte 108) or NIfTI-2 (540 bytes, an int64 at 168), in either
// byte order; 0 if the bytes are neither.
std::uint64_t
NiftiDataOffset(const std::string & fileName, const char * header, std::size_t available)
{
  if (available < 4)
  {
    return 0;
  }
  const auto read = [&](std::size_t at, std::size_t bytes, bool swap, void * into) {
    char value[8];
    std::memcpy(value, header + at, bytes);
    if (swap)
    {
      std::reverse(value, value + bytes);
    }
    std::memcpy(into, value, bytes);
  };
  for (const bool swap : { false, true })
  {
    std::int32_t size = 0;
    read(0, 4, swap, &size);
    if (size == 348 && available >= 112)
    {
      float offset = 0.0f;
      read(108, 4, swap, &offset);
      if (!(offset >= 0.0f && offset < 1e15f)) // NaN too
      {
        std::ostringstream message;
        message << "the file '" << fileName << "' is no NIfTI image: its header puts the pixels at byte " << offset;
        throw ExceptionObject(__FILE__, __LINE__, message.str(), ITK_LOCATION);
      }
      return static_cast<std::uint64_t>(std::max(352.0f, offset));
    }
    if (size == 540 && available >= 176)
    {
      std::int64_t offset = 0;
      read(168, 8, swap, &offset);
      if (offset < 0)
      {
        std::ostringstream message;
        message << "the file '" << fileName << "' is no NIfTI image: its header puts the pixels at byte " << offset;
        throw ExceptionObject(__FILE__, __LINE__, message.str(), ITK_LOCATION);
      }
      return static_cast<std::uint64_t>(std::max<std::int64_t>(544, offset));
    }
  }
  return 0;
}

ImageFileCompleteness::Result
VerifyNifti(const std::string & fileName, std::uint64_t expected, bool compressed)
{
  if (compressed)
  {
    const Inflated      inflated = Inflate(fileName, 0, true, 544);
    const std::uint64_t offset = NiftiDataOffset(fileName, inflated.prefix.data(), inflated.prefix.size());
    if (offset == 0)
    {
      return {};
    }
    const std::uint64_t pixels = inflated.bytes > offset ? inflated.bytes - offset : 0;
    if (!inflated.complete || pixels < expected)
    {
      std::ostringstream what;
      what << "its compressed stream " << (inflated.complete ? "holds " : "ends early, after ") << pixels << " of the "
           << expected << " bytes of pixel data its header promises";
      Short(fileName, what.str());
    }
    return { true, expected, pixels };
  }
  std::vector<char> header(544, 0);
  std::ifstream     in(fileName, std::ios::binary);
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  const std::uint64_t offset = NiftiDataOffset(fileName, header.data(), static_cast<std::size_t>(in.gcount()));
  if (offset == 0)
  {
    return {};
  }
  const std::uint64_t length = fs::file_size(fileName);
  return Compare(fileName, expected, length > offset ? length - offset : 0, "pixel data");
}
// Whether every number of a NIfTI header's geometry (pixdim, the quaternion and its offset, the sform rows) is
// finite: NIfTI-1 floats at bytes 76-108 and 252-328, NIfTI-2 doubles at 104-168 and 360-504.
void
VerifyNiftiHeaderNumbers(const std::string & fileName, const std::vector<char> & header)
{
  if (header.size() < 4)
  {
    return;
  }
  for (const bool swap : { false, true })
  {
    const auto number = [&](std::size_t at, std::size_t bytes) {
      char value[8];
      std::memcpy(value, header.data() + at, bytes);
      if (swap)
      {
        std::reverse(value, value + bytes);
      }
      double result = 0.0;
      if (bytes == 4)
      {
        float f = 0.0f;
        std::memcpy(&f, value, 4);
        result = f;
      }
      else
      {
        std::memcpy(&result, value, 8);
      }
      return result;
    };
    std::int32_t size = 0;
    std::memcpy(&size, header.data(), 4);
    if (swap)
    {
      size = static_cast<std::int32_t>(__builtin_bswap32(static_cast<std::uint32_t>(size)));
    }
    std::vector<std::pair<std::size_t, std::size_t>> ranges; // [from, to) in bytes
    std::size_t                                      width = 4;
    if (size == 348 && header.size() >= 328)
    {
      ranges = { { 76, 108 }, { 256, 328 } };
    }
    else if (size == 540 && header.size() >= 504)
    {
      ranges = { { 104, 168 }, { 360, 504 } };
      width = 8;
    }
    for (const auto & range : ranges)
    {
      for (std::size_t at = range.first; at < range.second; at += width)
      {
        if (!std::isfinite(number(at, width)))
        {
          std::ostringstream message;
          message << "the file '" << fileName << "' has a NIfTI header whose spacing or orientation is not finite ("
                  << number(at, width) << " at byte " << at << ")";
          throw ExceptionObject(__FILE__, __LINE__, message.str(), ITK_LOCATION);
        }
      }
    }
    if (!ranges.empty())
    {
      return;
    }
  }
}
// Whether the geometry ITK will build from a NIfTI header is finite: the header as NIfTI's own library reads it
// (nifti_image_read without the pixels, as ITK's reader does), its spacings and both of its index-to-space
// matrices. A NaN there reaches vnl's SVD in ITK's reader, which aborts the process.
void
VerifyNiftiGeometry(const std::string & fileName)
{
  nifti_image * read = nifti_image_read(fileName.c_str(), 0);
  if (read == nullptr)
  {
    return; // not a NIfTI header nifti can read: ITK's reader then says what is wrong
  }
  const std::unique_ptr<nifti_image, void (*)(nifti_image *)> image(read, nifti_image_free);
  std::vector<double> numbers = { image->dx,        image->dy,        image->dz,        image->dt,
                                  image->du,        image->dv,        image->dw,        image->quatern_b,
                                  image->quatern_c, image->quatern_d, image->qoffset_x, image->qoffset_y,
                                  image->qoffset_z };
  for (unsigned int r = 0; r < 4; ++r)
  {
    for (unsigned int c = 0; c < 4; ++c)
    {
      numbers.push_back(image->qto_xyz.m[r][c]);
      numbers.push_back(image->sto_xyz.m[r][c]);
    }
  }
  // Finite, and within a million mm: ITK's SVD of the orientation did not come back from an offset of 1.7e38
  // (./run fuzz).
  const auto bad =
    std::find_if(numbers.begin(), numbers.end(), [](double v) { return !(std::isfinite(v) && std::abs(v) <= 1e6); });
  if (bad != numbers.end())
  {
    std::ostringstream message;
    message << "the file '" << fileName
            << "' has a NIfTI header whose spacing or orientation is not finite or beyond a million mm (" << *bad
            << ")";
    throw ExceptionObject(__FILE__, __LINE__, message.str(), ITK_LOCATION);
  }
  const double spacings[4] = { image->dx, image->dy, image->dz, image->dt };
  for (int d = 0; d < std::min(image->ndim, 4); ++d)
  {
    if (!(spacings[d] >= 1e-6))
    {
      std::ostringstream message;
      message << "the file '" << fileName << "' has a NIfTI spacing of " << spacings[d] << " along axis " << d
              << "; spacings are at least 1e-6 (mm or s)";
      throw ExceptionObject(__FILE__, __LINE__, message.str(), ITK_LOCATION);
    }
  }
}

// The numbers of a header line ("1 2.5 3"); false if any is not a finite number.
bool
Numbers(const std::string & text, std::vector<double> & values)
{
  values.clear();
  std::istringstream in(text);
  std::string        word;
  while (in >> word)
  {
    char *       end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (*end != '\0' || !std::isfinite(value))
    {
      return false;
    }
    values.push_back(value);
  }
  return true;
}

// A MetaImage header's dimension, sizes, spacing and origin: ITK 5.2's MetaIO loops for ever on a negative NDims
// (found by ./run fuzz) and takes sizes and spacings as they come.
void
VerifyMetaImageGeometry(const std::string & fileName)
{
  // Every line up to ElementDataFile must be "Key = Value" with a short key: MetaIO copies keys into fixed
  // buffers (a long one overflowed them, found by ./run fuzz; glibc stops the process). The first line that is
  // not is noted while the header is read.
  std::map<std::string, std::string> fields;
  std::uint64_t                      end = 0;
  unsigned int                       number = 0, badLine = 0;
  const auto isLast = [&number, &badLine](const std::string & trimmed, const std::string & key, const std::string &) {
    ++number;
    const auto at = trimmed.find('=');
    if (badLine == 0 && !trimmed.empty() && (at == std::string::npos || at > 64))
    {
      badLine = number;
    }
    return key == "elementdatafile";
  };
  const bool readable = ReadHeader(fileName, '=', isLast, fields, end);
  const auto refuse = [&](const std::string & what) {
    throw ExceptionObject(__FILE__, __LINE__, "the file '" + fileName + "' has " + what, ITK_LOCATION);
  };
  if (!readable)
  {
    // Binary bytes, or no end, before ElementDataFile: MetaIO's own parse of such a header looped for ever on
    // one (./run fuzz).
    refuse("no text header ending in a readable 'ElementDataFile = ...' line: not a MetaImage file this program can "
           "check");
  }
  // Before asking for NDims: MetaIO reads every line's key whether or not one of them is NDims (a header whose
  // NDims line was garbled still overflowed MetaIO on a long key, ./run fuzz).
  if (badLine > 0)
  {
    refuse("line " + std::to_string(badLine) + " of its header not of the form 'Key = Value' with a key of at most " +
           "64 characters: not a MetaImage header");
  }
  std::vector<double> values;
  if (!fields.count("ndims"))
  {
    return; // not a MetaImage header: ITK says so
  }
  if (!Numbers(fields["ndims"], values) || values.size() != 1 || !(values[0] >= 1 && values[0] <= 10) ||
      values[0] != std::floor(values[0]))
  {
    refuse("NDims = " + fields["ndims"] + "; a MetaImage has 1 to 10 dimensions");
  }
  const auto dimensions = static_cast<std::size_t>(values[0]);
  if (fields.count("dimsize") &&
      (!Numbers(fields["dimsize"], values) || values.size() != dimensions ||
       std::any_of(values.begin(), values.end(), [](double v) { return !(v >= 1 && v < 1e9) || v != std::floor(v); })))
  {
    refuse("DimSize = " + fields["dimsize"] + "; it takes NDims whole numbers of at least 1");
  }
  for (const char * key : { "elementspacing", "elementsize" })
  {
    if (fields.count(key) && (!Numbers(fields[key], values) || values.size() != dimensions ||
                              std::any_of(values.begin(), values.end(), [](double v) { return !(v > 0); })))
    {
      refuse(std::string(key == std::string("elementspacing") ? "ElementSpacing" : "ElementSize") + " = " +
             fields[key] + "; it takes NDims finite spacings above 0");
    }
  }
  for (const char * key : { "offset", "position", "origin" })
  {
    if (fields.count(key) && (!Numbers(fields[key], values) || values.size() != dimensions))
    {
      refuse(std::string("an origin of '") + fields[key] + "'; it takes NDims finite numbers");
    }
  }
}
} // namespace

void
ImageFileCompleteness::VerifyHeader(const std::string & fileName)
{
  const std::string name = Lowered(fileName);
  if (EndsWith(name, ".mha") || EndsWith(name, ".mhd"))
  {
    VerifyMetaImageGeometry(fileName);
  }
  if (EndsWith(name, ".nii.gz") || EndsWith(name, ".nii"))
  {
    // The raw numbers first (NIfTI's library replaces a NaN spacing by 1 mm), then the matrices it derives.
    std::vector<char> header;
    if (EndsWith(name, ".gz"))
    {
      header = Inflate(fileName, 0, true, 544, true).prefix;
    }
    else
    {
      header.assign(544, 0);
      std::ifstream in(fileName, std::ios::binary);
      in.read(header.data(), static_cast<std::streamsize>(header.size()));
      header.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
    }
    VerifyNiftiHeaderNumbers(fileName, header);
    VerifyNiftiGeometry(fileName);
  }
}

ImageFileCompleteness::Result
ImageFileCompleteness::Verify(const std::string & fileName, const ImageIOBase * io)
{
  return VerifyLength(fileName, io->GetImageSizeInBytes());
}

ImageFileCompleteness::Result
ImageFileCompleteness::VerifyLength(const std::string & fileName, std::uint64_t expected)
{
  const std::string name = Lowered(fileName);
  if (EndsWith(name, ".mha") || EndsWith(name, ".mhd"))
  {
    return VerifyMetaImage(fileName, expected);
  }
  if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
  {
    return VerifyNrrd(fileName, expected);
  }
  if (EndsWith(name, ".nii"))
  {
    return VerifyNifti(fileName, expected, false);
  }
  if (EndsWith(name, ".nii.gz"))
  {
    return VerifyNifti(fileName, expected, true);
  }
  return {};
}
} // namespace itk
