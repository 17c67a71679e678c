add_executable(dynamic-surface-phantom DynamicSurfacePhantom.cxx)
target_link_libraries(dynamic-surface-phantom PRIVATE DynamicSurface)
dynamic_surface_warnings(dynamic-surface-phantom)

add_executable(dynamic-surface DynamicSurfaceMain.cxx)
target_link_libraries(dynamic-surface PRIVATE DynamicSurface)
dynamic_surface_warnings(dynamic-surface)
