# folar_core: what every module shares (lane types, Cg helpers, elementary functions, noise,
# density, icosahedron, frames, parallel-for, image I/O).
add_library(folar_core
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
  parallel.cpp
  progress.cpp)
target_include_directories(folar_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(folar_core
  PUBLIC folar_flags Threads::Threads
  PRIVATE OpenEXR::OpenEXR PNG::PNG)

# The vector instruction sets' kernels (core/kernels.h), one object per set.
folar_isa_objects(folar_core_kernels simd/core_kernels.cpp)
foreach(isa IN LISTS FOLAR_ISAS)
  target_sources(folar_core PRIVATE $<TARGET_OBJECTS:folar_core_kernels_${isa}>)
endforeach()
