# libFuzzer targets over what reads untrusted bytes: the DICOM element walker, the image file path the program
# takes (ITK's readers behind ImageFileCompleteness) and the program's command line. Built with clang by scripts/run-fuzzers.sh
# (`./run fuzz`), apart from the main build: libFuzzer needs clang, the module builds with g++.
cmake_minimum_required(VERSION 3.16)
project(DynamicSurfaceFuzz C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ITK 5.2 REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIOMeta ITKIONIFTI ITKNIFTI ITKIONRRD ITKIOGDCM ITKZLIB)
include_directories(SYSTEM ${ITK_INCLUDE_DIRS})
include(${ITK_USE_FILE})
set(top ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(sanitize -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
# Debian's ITK headers know only the compiler they were configured with (itk_compiler_detection.h: GNU, else
# "#error Unsupported compiler"); clang passes as a GCC (10: glibc gives GCC 11 attributes clang 14 lacks).
add_compile_options(-U__clang__ -fgnuc-version=10.2.0 -Wno-builtin-macro-redefined)

function(dynamic_surface_fuzzer name)
  add_executable(${name} ${name}.cxx ${ARGN})
  target_include_directories(${name} PRIVATE ${top}/include)
  target_compile_options(${name} PRIVATE ${sanitize})
  target_link_options(${name} PRIVATE ${sanitize})
  target_link_libraries(${name} PRIVATE ${ITK_LIBRARIES})
endfunction()

dynamic_surface_fuzzer(DicomFileFuzzer ${top}/src/itkDicomFileCompleteness.cxx)
dynamic_surface_fuzzer(ImageFileFuzzer ${top}/src/itkImageFileCompleteness.cxx)
dynamic_surface_fuzzer(CommandLineFuzzer ${top}/examples/DynamicSurfaceCommandLine.cxx)
target_include_directories(CommandLineFuzzer PRIVATE ${top}/examples)

# The seed corpus: small images in every format, and DICOM files, written by ITK (no sanitizer, no fuzzer).
add_executable(WriteFuzzSeeds WriteFuzzSeeds.cxx)
target_link_libraries(WriteFuzzSeeds PRIVATE ${ITK_LIBRARIES})
