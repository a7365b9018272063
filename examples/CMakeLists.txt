# build/folar: the command-line tool (main.cpp and one file per subcommand in cli/), a thin layer
# over the libraries, and the study it runs (folar reproduce, reproduce/).
add_executable(folar
  main.cpp
  cli/cli_util.cpp
  cli/compare_command.cpp
  cli/density_slice_command.cpp
  cli/precompute_command.cpp
  cli/render_command.cpp
  cli/reproduce_command.cpp
  reproduce/claims_section.cpp
  reproduce/failure_map_section.cpp
  reproduce/head_motion.cpp
  reproduce/methods.cpp
  reproduce/report_html.cpp
  reproduce/speed_accuracy_section.cpp
  reproduce/sse_section.cpp
  reproduce/study.cpp
  reproduce/study_analysis.cpp
  reproduce/table_size_section.cpp
  reproduce/timing_section.cpp)
target_include_directories(folar PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli ${CMAKE_CURRENT_SOURCE_DIR}/reproduce)
target_link_libraries(folar PRIVATE folar_core folar_precompute folar_raster folar_baseline CLI11::CLI11)
set_target_properties(folar PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
