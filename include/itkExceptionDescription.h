/*=========================================================================
 *  DynamicSurface: dynamic surface reconstruction from 4D MR images.
 *  Licensed under the Apache License, Version 2.0.
 *=========================================================================*/
#ifndef itkExceptionDescription_h
#define itkExceptionDescription_h

#include "itkMacro.h"

#include <string>

namespace itk {
/** An exception's description without the prefix ITK puts before it: "ITK ERROR: Class(0x...): " (or a generic
 * exception's "ITK ERROR: "). The class and its address are noise to the person who reads the message; the
 * program and the Python module both show only what follows.
 * \ingroup DynamicSurface
 */
inline std::string
DescriptionWithoutPrefix(const ExceptionObject & e)
{
  std::string       text = e.GetDescription();
  const std::size_t prefix = text.find("ITK ERROR: ");
  if (prefix == std::string::npos)
  {
    return text;
  }
  const std::size_t end = text.find("): ", prefix);
  return end != std::string::npos ? text.substr(end + 3) : text.substr(prefix + 11);
}
} // end namespace itk

#endif
