find_package(benchmark REQUIRED)

function(dynamic_surface_add_benchmark name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE DynamicSurface benchmark::benchmark)
  dynamic_surface_warnings(${name})
endfunction()

# A benchmark on the real studies: the build's data folder, which the environment's DYNAMIC_SURFACE_DATA_DIR
# overrides at run time (test/DynamicSurfaceRealDataFolder.h).
function(dynamic_surface_reads_real_data name)
  target_compile_definitions(${name} PRIVATE DYNAMIC_SURFACE_DATA_DIR="${DYNAMIC_SURFACE_DATA_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../test)
endfunction()

dynamic_surface_add_benchmark(ClusterBoundaryBenchmark)
dynamic_surface_add_benchmark(ReconstructionBenchmark)
dynamic_surface_add_benchmark(ProjectionBenchmark)
dynamic_surface_add_benchmark(SliceInterpolationBenchmark)
dynamic_surface_add_benchmark(SunnybrookBenchmark)
dynamic_surface_reads_real_data(SunnybrookBenchmark)
dynamic_surface_add_benchmark(AcdcBenchmark)
dynamic_surface_reads_real_data(AcdcBenchmark)
dynamic_surface_add_benchmark(ReportBenchmark)
dynamic_surface_add_benchmark(LeftVentricleFinderBenchmark)
dynamic_surface_reads_real_data(LeftVentricleFinderBenchmark)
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
dynamic_surface_reads_real_data(RealStudyPeerComparison)
target_compile_definitions(RealStudyPeerComparison PRIVATE DYNAMIC_SURFACE_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(RealStudyPeerComparison dynamic-surface)
dynamic_surface_warnings(RealStudyPeerComparison)
