find_package(benchmark REQUIRED)

function(dynamic_surface_add_benchmark name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE DynamicSurface benchmark::benchmark)
  dynamic_surface_warnings(${name})
endfunction()

dynamic_surface_add_benchmark(ClusterBoundaryBenchmark)
dynamic_surface_add_benchmark(ReconstructionBenchmark)
dynamic_surface_add_benchmark(ProjectionBenchmark)
dynamic_surface_add_benchmark(SliceInterpolationBenchmark)
dynamic_surface_add_benchmark(SunnybrookBenchmark)
target_compile_definitions(SunnybrookBenchmark PRIVATE DYNAMIC_SURFACE_DATA_DIR="${DYNAMIC_SURFACE_DATA_DIR}")
dynamic_surface_add_benchmark(AcdcBenchmark)
target_compile_definitions(AcdcBenchmark PRIVATE DYNAMIC_SURFACE_DATA_DIR="${DYNAMIC_SURFACE_DATA_DIR}")
dynamic_surface_add_benchmark(ReportBenchmark)
dynamic_surface_add_benchmark(LeftVentricleFinderBenchmark)
target_compile_definitions(LeftVentricleFinderBenchmark PRIVATE DYNAMIC_SURFACE_DATA_DIR="${DYNAMIC_SURFACE_DATA_DIR}")
add_executable(PeerComparison PeerComparison.cxx)
target_link_libraries(PeerComparison PRIVATE DynamicSurface)
# The edge-detector comparison is shared with the boundary detector's test.
target_include_directories(PeerComparison PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../test)
dynamic_surface_warnings(PeerComparison)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports Size<2>[2] in ITK 5.2's NeighborhoodOperator (Canny's 2-D Gaussian) once inlined here:
  # the index is guarded by the dimension loop there, a false positive inside a system header.
  target_compile_options(PeerComparison PRIVATE -Wno-array-bounds)
endif()
# The program against the per-frame peer on the real studies: runs build/bin/dynamic-surface, scores with the
# real-data tests' helpers.
add_executable(RealStudyPeerComparison RealStudyPeerComparison.cxx)
target_link_libraries(RealStudyPeerComparison PRIVATE DynamicSurface)
target_include_directories(RealStudyPeerComparison PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../test)
target_compile_definitions(RealStudyPeerComparison PRIVATE
  DYNAMIC_SURFACE_DATA_DIR="${DYNAMIC_SURFACE_DATA_DIR}" DYNAMIC_SURFACE_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(RealStudyPeerComparison dynamic-surface)
dynamic_surface_warnings(RealStudyPeerComparison)
