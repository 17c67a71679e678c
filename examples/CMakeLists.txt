# The program's command line, apart from the program: the parse test and the argument fuzzer use it too.
add_library(DynamicSurfaceCommandLine STATIC DynamicSurfaceCommandLine.cxx)
target_include_directories(DynamicSurfaceCommandLine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
dynamic_surface_warnings(DynamicSurfaceCommandLine)

add_executable(dynamic-surface-phantom DynamicSurfacePhantom.cxx)
target_link_libraries(dynamic-surface-phantom PRIVATE DynamicSurface)
dynamic_surface_warnings(dynamic-surface-phantom)

add_executable(dynamic-surface DynamicSurfaceMain.cxx)
target_link_libraries(dynamic-surface PRIVATE DynamicSurface DynamicSurfaceCommandLine)
dynamic_surface_warnings(dynamic-surface)
