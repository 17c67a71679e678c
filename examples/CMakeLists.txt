add_executable(dynamic-surface-phantom DynamicSurfacePhantom.cxx)
target_link_libraries(dynamic-surface-phantom PRIVATE DynamicSurface)
dynamic_surface_warnings(dynamic-surface-phantom)
