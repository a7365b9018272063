# folar_raster: the software rasterizer (billboards through vertex stage, setup, binning,
# rasterization, the fragment stage and blending), the FOLAR fragment stage and the classic
# particle fog shader.
add_library(folar_raster
  binning.cpp
  clip.cpp
  pipeline.cpp
  setup.cpp
  shade.cpp
  vertex_stage.cpp)
target_include_directories(folar_raster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(folar_raster PUBLIC folar_core)

# The fragment stages' kernels per vector instruction set (raster/shade.h).
folar_isa_objects(folar_shade_kernels shade_kernels.cpp)
foreach(isa IN LISTS FOLAR_ISAS)
  target_sources(folar_raster PRIVATE $<TARGET_OBJECTS:folar_shade_kernels_${isa}>)
endforeach()

# The GLSL port of the same pipeline on OpenGL (raster/gl/: shaders and their EGL host, folar_gl).
add_subdirectory(gl)
