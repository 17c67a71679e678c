add_library(DynamicSurface
  itkCardiacPhantomAnatomy.cxx
  itkCardiacPhantomImageSource.cxx
  itkBloodPoolSliceDistance.cxx
  itkDynamicSurfaceTrackingFilter.cxx
  itkDynamicSurfaceReconstructionFilter.cxx
  itkDynamicSurfaceResultWriter.cxx
  itkDicomCineSeriesReader.cxx
  itkDicomFileCompleteness.cxx
  itkImageFileCompleteness.cxx
  )
target_include_directories(DynamicSurface PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(DynamicSurface PUBLIC ${ITK_LIBRARIES} ${VTK_LIBRARIES} Eigen3::Eigen)
dynamic_surface_warnings(DynamicSurface)
