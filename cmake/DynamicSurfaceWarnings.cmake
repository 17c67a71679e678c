# Warnings for the project's own targets; ITK's and VTK's headers are system headers.
function(dynamic_surface_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endif()
endfunction()
