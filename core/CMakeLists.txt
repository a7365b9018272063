# folar_core: what every module shares (lane types, Cg helpers, elementary functions, noise,
# density, icosahedron, frames, scene files, views, coloring, lookup tables and their samplers,
# parallel-for, image I/O and comparison).
add_library(folar_core
  density_image.cpp
  frames.cpp
  image_compare.cpp
  icosahedron.cpp
  image_io.cpp
  image_preview.cpp
  lut.cpp
  lut_sampling.cpp
  noise.cpp
  output_files.cpp
  parallel.cpp
  progress.cpp
  scene.cpp
  view.cpp)
target_include_directories(folar_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(folar_core
  PUBLIC folar_flags Threads::Threads
  PRIVATE OpenEXR::OpenEXR PNG::PNG nlohmann_json::nlohmann_json)
