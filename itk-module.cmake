# ITK module metadata. Debian's ITK 5.2 installs no ITKModuleExternal.cmake, so the
# build itself is plain CMake (CMakeLists.txt); this file names the module and the
# ITK modules it really uses, for an ITK tree that builds it as a remote module.
# Outside ITK's module system the code also uses VTK 9.1 (mesh I/O, flying edges, the report's charts and SVG,
# decimation, connectivity, cell locator; found by CMakeLists.txt), Eigen 3.4 (through
# ITKEigen3 below) and the header-only nanoflann (the WLS surface's k-d tree; Debian's
# libnanoflann-dev in /usr/include).
set(DOCUMENTATION "Dynamic surface reconstruction from 4D (3D + time) MR images:
2-means boundary voting, optical-flow slice enrichment, a weighted least-squares
surface in space-time and a tracked triangle mesh per cardiac phase
(Fenchel, Gumhold and Seidel, VMV 2005).")

itk_module(DynamicSurface
  DEPENDS
    ITKCommon
    ITKImageSources
    ITKSmoothing
    ITKImageGrid
    ITKMesh
    ITKQuadEdgeMesh
    ITKImageFilterBase
    ITKImageFunction
    ITKImageIntensity
    ITKThresholding
    ITKBinaryMathematicalMorphology
    ITKMathematicalMorphology
    ITKConnectedComponents
    ITKLabelMap
    ITKDistanceMap
    ITKEigen3
  PRIVATE_DEPENDS
    ITKIOImageBase
    ITKIOGDCM
    ITKIOMeta
    ITKIONIFTI
    ITKNIFTI
    ITKIONRRD
    ITKIOMesh
    ITKZLIB
  TEST_DEPENDS
    ITKTestKernel
    ITKImageFeature
    ITKRegionGrowing
    ITKIOPNG
  DESCRIPTION
    "${DOCUMENTATION}"
  EXCLUDE_FROM_DEFAULT
)
