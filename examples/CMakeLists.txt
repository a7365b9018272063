# build/folar: the command-line tool (main.cpp and one file per subcommand in cli/), a thin layer
# over the libraries, and the study it runs (folar reproduce, reproduce/).
add_executable(folar
  main.cpp
  cli/cli_util.cpp
  cli/data_files.cpp
  cli/compare_command.cpp
  cli/density_slice_command.cpp
  cli/golden_command.cpp
  cli/golden_set.cpp
  cli/precompute_command.cpp
  cli/render_command.cpp
  cli/render_metadata.cpp
  cli/reproduce_command.cpp
  reproduce/claims_section.cpp
  reproduce/failure_map_section.cpp
  reproduce/head_motion.cpp
  reproduce/methods.cpp
  reproduce/plus_targets.cpp
  reproduce/plus_targets_section.cpp
  reproduce/report_html.cpp
  reproduce/speed_accuracy_section.cpp
  reproduce/sse_section.cpp
  reproduce/study.cpp
  reproduce/study_analysis.cpp
  reproduce/table_size_section.cpp
  reproduce/timing_section.cpp)
target_include_directories(folar PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli ${CMAKE_CURRENT_SOURCE_DIR}/reproduce)
target_link_libraries(folar PRIVATE folar_core folar_precompute folar_raster folar_baseline CLI11::CLI11
                                    nlohmann_json::nlohmann_json OpenSSL::Crypto)
set_target_properties(folar PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# Data found from any working directory (cli/data_files.h): the source tree's examples/ for a build
# tree, share/folar next to an installed binary.
target_compile_definitions(folar PRIVATE FOLAR_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
install(TARGETS folar RUNTIME DESTINATION bin)

# The study's verdict functions on given numbers (reproduce/plus_targets.h): a test of the
# application's own code, so it lives here rather than in tests/ (which may not use examples/).
include(GoogleTest)
add_executable(plus_targets_test reproduce/plus_targets_test.cpp reproduce/plus_targets.cpp)
target_include_directories(plus_targets_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/reproduce)
target_link_libraries(plus_targets_test PRIVATE folar_core GTest::gtest_main)
gtest_discover_tests(plus_targets_test DISCOVERY_TIMEOUT 60)
install(DIRECTORY scenes DESTINATION share/folar)
install(FILES reproduce/plot_study.py DESTINATION share/folar)

# The GLSL port's tool on Mesa llvmpipe (EGL surfaceless, OpenGL 4.5 core): build/folar-gl.
add_subdirectory(glsl)
