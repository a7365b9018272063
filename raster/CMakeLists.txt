# folar_raster: scene files, the software rasterizer and the FOLAR fragment stage.
add_library(folar_raster
  pipeline.cpp
  scene.cpp
  shade.cpp)
target_include_directories(folar_raster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(folar_raster PUBLIC folar_core PRIVATE nlohmann_json::nlohmann_json)

# The fragment stages' kernels per vector instruction set (raster/shade.h).
folar_isa_objects(folar_shade_kernels shade_kernels.cpp)
foreach(isa IN LISTS FOLAR_ISAS)
  target_sources(folar_raster PRIVATE $<TARGET_OBJECTS:folar_shade_kernels_${isa}>)
endforeach()
