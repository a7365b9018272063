# build/folar: the command-line tool, a thin layer over the libraries, and the study it runs
# (folar reproduce, examples/reproduce/).
add_executable(folar
  folar.cpp
  reproduce/head_motion.cpp
  reproduce/methods.cpp
  reproduce/study.cpp)
target_include_directories(folar PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/reproduce)
target_link_libraries(folar PRIVATE folar_core folar_precompute folar_raster folar_baseline CLI11::CLI11)
set_target_properties(folar PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
