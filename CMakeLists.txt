cmake_minimum_required(VERSION 3.16)
# C is needed: ITK's HDF5 module runs a C check when ITK is found.
project(DynamicSurface VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(DYNAMIC_SURFACE_BUILD_TESTING "Build the tests" ON)
option(DYNAMIC_SURFACE_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(DYNAMIC_SURFACE_BUILD_PYTHON "Build the Python module (pybind11, /usr/bin/python3)" ON)
option(DYNAMIC_SURFACE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (./run test --sanitize)" OFF)
if(DYNAMIC_SURFACE_SANITIZE)
  # Every target of the project; ITK's and VTK's libraries stay uninstrumented (Debian's builds).
  # UBSan's reports stay recoverable so that fuzz/ubsan.supp can silence those inside ITK's own headers;
  # halt_on_error=1 (./run test --sanitize) makes every other report fatal.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Debian's ITK 5.2 has no ITKModuleExternal.cmake: find the modules the code uses directly.
find_package(ITK 5.2 REQUIRED COMPONENTS
  ITKCommon ITKImageSources ITKImageGrid ITKImageFilterBase ITKImageIntensity ITKSmoothing
  ITKMesh ITKQuadEdgeMesh ITKImageFunction
  ITKIOImageBase ITKIOMeta ITKIONIFTI ITKNIFTI ITKIONRRD ITKIOGDCM ITKIOMesh ITKIOMeshVTK
  ITKImageFeature ITKThresholding ITKImageGradient ITKRegionGrowing
  ITKBinaryMathematicalMorphology ITKMathematicalMorphology ITKConnectedComponents ITKLabelMap ITKDistanceMap
  ITKIOPNG ITKZLIB)
# ITK's own headers warn under -Wall -Wextra (e.g. Neighborhood in Canny); they are not ours to fix.
include_directories(SYSTEM ${ITK_INCLUDE_DIRS})
include(${ITK_USE_FILE})
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel FiltersCore FiltersGeneral FiltersSources FiltersModeling IOXML IOLegacy IOGeometry
  ChartsCore RenderingContext2D RenderingCore RenderingFreeType RenderingOpenGL2 RenderingAnnotation IOExport IOImage)
# The report's 3-D view renders through X (VirtualDisplay opens one).
find_package(X11 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

include(cmake/DynamicSurfaceWarnings.cmake)
# Real data lives beside the project, never in it; tests and benchmarks that need it skip where it is missing.
set(DYNAMIC_SURFACE_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder with the sunnybrook/ studies (read by tests and benchmarks when present)")

add_subdirectory(src)
add_subdirectory(examples)
if(DYNAMIC_SURFACE_BUILD_PYTHON)
  # Debian's numpy and pybind11 belong to /usr/bin/python3, whatever python3 is first on the PATH.
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  add_subdirectory(wrapping/python)
endif()

if(DYNAMIC_SURFACE_BUILD_TESTING)
  enable_testing()
  add_subdirectory(test)
endif()
if(DYNAMIC_SURFACE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
