# One GoogleTest executable per module: tests/<module>_test.cpp, linked to the libraries it tests.
include(GoogleTest)

function(folar_test name)
  add_executable(${name}_test ${name}_test.cpp)
  target_link_libraries(${name}_test PRIVATE folar_core glm::glm GTest::gtest_main ${ARGN})
  gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60)
endfunction()

# What tests of the command-line tool need: the binary, the shipped scenes, the chart script.
function(folar_cli_test name)
  folar_test(${name} ${ARGN})
  target_compile_definitions(${name}_test PRIVATE FOLAR_EXE="$<TARGET_FILE:folar>"
                                                  FOLAR_SCENES_DIR="${CMAKE_SOURCE_DIR}/examples/scenes"
                                                  FOLAR_PLOT_SCRIPT="${CMAKE_SOURCE_DIR}/examples/reproduce/plot_study.py")
  add_dependencies(${name}_test folar)
endfunction()

# core
folar_test(cg)
folar_test(lanes)
folar_test(elementary)
folar_test(noise)
folar_test(density)
folar_test(icosahedron)
folar_test(frames)
folar_test(parallel)
folar_test(image_io OpenEXR::OpenEXR)
folar_cli_test(image_compare)
folar_cli_test(scene)
# precompute
folar_test(raymap folar_precompute)
folar_test(lsm folar_precompute)
folar_test(ilsm folar_precompute)
folar_test(lut folar_precompute)
folar_test(lut_sampling folar_precompute)
# raster
folar_test(folar_shader folar_precompute folar_raster)
folar_test(particle_shader folar_precompute folar_raster)
folar_test(pipeline folar_precompute folar_raster)
folar_test(folar_sweep folar_precompute folar_raster)
target_compile_definitions(folar_sweep_test PRIVATE FOLAR_SCENES_DIR="${CMAKE_SOURCE_DIR}/examples/scenes")
target_compile_definitions(pipeline_test PRIVATE FOLAR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# baseline, and both methods side by side
folar_test(baseline folar_precompute folar_baseline)
folar_test(stereo folar_precompute folar_raster folar_baseline)
# the command-line tool
folar_cli_test(cli folar_precompute)

# Generator of noise_golden.inc (run by hand; see the file's header).
add_executable(noise_golden_gen gen_golden.cpp)
target_link_libraries(noise_golden_gen PRIVATE folar_core)

# The GLSL port on llvmpipe (glsl/, its tool examples/glsl/): the stage checks, whole frames, and the folar and
# folar-gl binaries on the golden scene files, with llvmpipe's rasterizer on 2 threads. Fails,
# never skips, without an EGL display.
function(folar_gl_test name)
  add_executable(${name}_test ${name}_test.cpp)
  target_link_libraries(${name}_test PRIVATE folar_core glm::glm GTest::gtest_main ${ARGN})
  target_compile_definitions(${name}_test PRIVATE FOLAR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                                                  FOLAR_EXE="$<TARGET_FILE:folar>" FOLAR_GL_EXE="$<TARGET_FILE:folar-gl>"
                                                  FOLAR_SCENES_DIR="${CMAKE_SOURCE_DIR}/examples/scenes")
  add_dependencies(${name}_test folar folar-gl)
  gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
endfunction()
folar_gl_test(glsl folar_precompute folar_raster folar_gl)
