find_package(GTest REQUIRED)
include(GoogleTest)


# Under the sanitizers, Mesa's software OpenGL driver (which the report's 3-D view loads through Xvfb) is preloaded,
# so that it stays loaded to the end: when it is unloaded first, LeakSanitizer no longer sees its static pointers and
# reports the blocks they hold (2 of 56 bytes in every rendering test) as leaked. verify_asan_link_order=0
# (./run test --sanitize) lets the driver come before the ASan runtime.
# A test's time limit: the sanitized build runs the program about ten times slower (an ACDC patient's two runs took
# over 900 s there, session 20).
# dynamic_surface_test_properties and dynamic_surface_cohort_properties: what every gtest test and every cohort test
# gets (set_tests_properties' name-value pairs).
set(dynamic_surface_test_timeout 900)
set(dynamic_surface_cohort_timeout 600)
set(dynamic_surface_test_environment)
if(DYNAMIC_SURFACE_SANITIZE)
  set(dynamic_surface_test_timeout 5400)
  set(dynamic_surface_cohort_timeout 3600)
  find_file(DYNAMIC_SURFACE_MESA_DRIVER swrast_dri.so
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib/dri NO_DEFAULT_PATH)
  if(DYNAMIC_SURFACE_MESA_DRIVER)
    set(dynamic_surface_test_environment ENVIRONMENT "LD_PRELOAD=${DYNAMIC_SURFACE_MESA_DRIVER}")
  endif()
endif()
set(dynamic_surface_test_properties TIMEOUT ${dynamic_surface_test_timeout} ${dynamic_surface_test_environment})
set(dynamic_surface_cohort_properties TIMEOUT ${dynamic_surface_cohort_timeout} SKIP_RETURN_CODE 77 PROCESSORS 2
  ${dynamic_surface_test_environment})

function(dynamic_surface_add_test name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE DynamicSurface GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DYNAMIC_SURFACE_DATA_DIR="${DYNAMIC_SURFACE_DATA_DIR}"
    DYNAMIC_SURFACE_BINARY_DIR="${PROJECT_BINARY_DIR}"
    DYNAMIC_SURFACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  dynamic_surface_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${dynamic_surface_test_properties})
endfunction()

dynamic_surface_add_test(itkCardiacPhantomImageSourceTest)
dynamic_surface_add_test(itkTriangleMeshMeasuresTest)
dynamic_surface_add_test(itkMeshBeyondBloodPoolTest)
dynamic_surface_add_test(itkBloodPoolSliceDistanceTest)
dynamic_surface_add_test(itkBloodPoolEndSliceGrowthTest)
dynamic_surface_add_test(itkBloodPoolSectorLevelsTest)
dynamic_surface_add_test(itkBloodPoolInsertedSliceOutlineImageFilterTest)
dynamic_surface_add_test(itkNoiseAdaptiveSmoothingImageFilterTest)
dynamic_surface_add_test(itkBreathHoldSliceAlignmentImageFilterTest)
dynamic_surface_add_test(itkPrintSelfTest)
dynamic_surface_add_test(itkPhysicalBoxTest)
dynamic_surface_add_test(itkImageFileCompletenessTest)
dynamic_surface_add_test(itkClusterBoundaryImageFilterTest)
dynamic_surface_add_test(itkClusterBoundaryPhantomTest)
# GCC 12 reports a false -Warray-bounds inside ITK 5.2's Neighborhood, inlined from Canny into this test.
target_compile_options(itkClusterBoundaryPhantomTest PRIVATE -Wno-array-bounds)
dynamic_surface_add_test(itkBoundaryVotesToPointSetFilterTest)
dynamic_surface_add_test(itkWeightedLeastSquaresSurfaceTest)
dynamic_surface_add_test(itkWLSSurfaceMeshSourceTest)
dynamic_surface_add_test(itkPointSetToWeightedLeastSquaresSurfaceFilterTest)
dynamic_surface_add_test(itkSurfaceRemesherTest)
dynamic_surface_add_test(itkDynamicSurfaceTrackingFilterTest)
dynamic_surface_add_test(itkDynamicSurfaceReconstructionFilterTest)
dynamic_surface_add_test(itkDynamicSurfaceReportWriterTest)
dynamic_surface_add_test(itkDynamicSurfaceSettingsTest)
dynamic_surface_add_test(DynamicSurfaceCommandLineTest)
add_dependencies(DynamicSurfaceCommandLineTest dynamic-surface)
dynamic_surface_add_test(DynamicSurfaceCommandLineParseTest)
target_link_libraries(DynamicSurfaceCommandLineParseTest PRIVATE DynamicSurfaceCommandLine)
dynamic_surface_add_test(itkDicomCineSeriesReaderTest)
dynamic_surface_add_test(itkHierarchicalLucasKanadeFlowImageFilterTest)
dynamic_surface_add_test(itkOpticalFlowSliceInterpolationImageFilterTest)
dynamic_surface_add_test(OpticalFlowSliceInterpolationSunnybrookTest)
dynamic_surface_add_test(DynamicSurfaceRegressionTest)
dynamic_surface_add_test(DynamicSurfaceSunnybrookContourTest)
dynamic_surface_add_test(itkSeededBloodPoolImageFilterTest)
dynamic_surface_add_test(itkSliceShapeCompletionTest)
dynamic_surface_add_test(itkSeededBloodPoolAcdcTest)
dynamic_surface_add_test(itkLeftVentricleFinderTest)
dynamic_surface_add_test(itkSeededBloodPoolSunnybrookTest)
dynamic_surface_add_test(DynamicSurfaceAcdcTest)
add_dependencies(DynamicSurfaceAcdcTest dynamic-surface)
dynamic_surface_add_test(DynamicSurfacePerFramePeerTest)

# The cohort workflow (workflow/, Snakemake; issue #18): a local run of a small phantom cohort, and the same through a
# one-node SLURM cluster the test starts and stops itself (exit status 77, "skipped", where SLURM cannot start).
foreach(where local slurm)
  add_test(NAME CohortWorkflow.${where}
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/workflow/tests/test_cohort_${where}.py
      --program $<TARGET_FILE:dynamic-surface> --phantom-program $<TARGET_FILE:dynamic-surface-phantom>)
  set_tests_properties(CohortWorkflow.${where} PROPERTIES ${dynamic_surface_cohort_properties})
endforeach()
