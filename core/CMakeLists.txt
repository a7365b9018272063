# folar_core: what every module shares (lane types, Cg helpers, elementary functions, noise,
# density, icosahedron, frames, scene files, views, coloring, lookup tables and their samplers,
# parallel-for, image I/O and comparison, output files, message text, child processes).
add_library(folar_core
  child_process.cpp
  density_image.cpp
  frames.cpp
  image_compare.cpp
  icosahedron.cpp
  image_io.cpp
  image_preview.cpp
  isa.cpp
  kernels.cpp
  lut.cpp
  lut_sampling.cpp
  noise.cpp
  output_files.cpp
  parallel.cpp
  port_tier.cpp
  printable.cpp
  progress.cpp
  scene.cpp
  view.cpp)
target_include_directories(folar_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
# version.h: the project version and the commit built, refreshed on every build.
add_custom_target(folar_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/version.h
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version.h
  COMMENT "version.h")
add_dependencies(folar_core folar_version)
target_link_libraries(folar_core
  PUBLIC folar_flags Threads::Threads
  PRIVATE OpenEXR::OpenEXR PNG::PNG nlohmann_json::nlohmann_json)

# The vector instruction sets' kernels (core/kernels.h), one object per set.
folar_isa_objects(folar_core_kernels simd/core_kernels.cpp)
foreach(isa IN LISTS FOLAR_ISAS)
  target_sources(folar_core PRIVATE $<TARGET_OBJECTS:folar_core_kernels_${isa}>)
endforeach()
