# folar_raster: scene files, the software rasterizer and the FOLAR fragment stage.
add_library(folar_raster
  pipeline.cpp
  scene.cpp)
target_include_directories(folar_raster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(folar_raster PUBLIC folar_core PRIVATE nlohmann_json::nlohmann_json)
