add_library(DynamicSurface
  itkCardiacPhantomAnatomy.cxx
  itkCardiacPhantomImageSource.cxx
  itkBloodPoolSliceDistance.cxx
  itkBloodPoolEndSliceGrowth.cxx
  itkDynamicSurfaceTrackingFilter.cxx
  itkDynamicSurfaceReconstructionFilter.cxx
  itkDynamicSurfaceResultWriter.cxx
  itkDynamicSurfaceReportWriter.cxx
  itkDynamicSurfaceResult.cxx
  itkDynamicSurfaceSettings.cxx
  itkDynamicSurfaceSummary.cxx
  itkMeshSliceCut.cxx
  itkSlicePicture.cxx
  itkSvgCanvas.cxx
  itkVolumeCurveChart.cxx
  itkVirtualDisplay.cxx
  itkWallMotionView.cxx
  itkDicomCineSeriesReader.cxx
  itkDicomFileCompleteness.cxx
  itkImageFileCompleteness.cxx
  )
target_include_directories(DynamicSurface PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(DynamicSurface PUBLIC ${ITK_LIBRARIES} ${VTK_LIBRARIES} Eigen3::Eigen)
target_link_libraries(DynamicSurface PRIVATE X11::X11)
dynamic_surface_warnings(DynamicSurface)
# The report's text is drawn by VTK's FreeType renderer, which VTK's object factories provide only when the
# modules' auto-initialisation is compiled in.
vtk_module_autoinit(TARGETS DynamicSurface MODULES ${VTK_LIBRARIES})
