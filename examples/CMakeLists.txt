# build/folar: the command-line tool, a thin layer over the libraries.
add_executable(folar folar.cpp)
target_link_libraries(folar PRIVATE folar_core folar_precompute folar_raster folar_baseline CLI11::CLI11)
set_target_properties(folar PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The GLSL port on Mesa llvmpipe (EGL surfaceless, OpenGL 4.5 core): build/folar-gl.
add_subdirectory(glsl)
