# folar_raster: the software rasterizer and the FOLAR fragment stage (header-only so far).
add_library(folar_raster INTERFACE)
target_include_directories(folar_raster INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(folar_raster INTERFACE folar_core)
