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
