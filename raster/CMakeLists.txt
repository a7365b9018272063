# folar_raster: the software rasterizer (billboards through vertex stage, setup, binning,
# rasterization, the fragment stage and blending), the FOLAR fragment stage and the classic
# particle fog shader.
add_library(folar_raster
  binning.cpp
  clip.cpp
  pipeline.cpp
  setup.cpp
  vertex_stage.cpp)
target_include_directories(folar_raster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(folar_raster PUBLIC folar_core)
