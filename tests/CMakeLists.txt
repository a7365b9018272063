# One GoogleTest executable per module: tests/<module>_test.cpp.
include(GoogleTest)

function(folar_test name)
  add_executable(${name}_test ${name}_test.cpp)
  target_link_libraries(${name}_test PRIVATE folar_core glm::glm GTest::gtest_main ${ARGN})
  gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60)
endfunction()

folar_test(cg)
folar_test(lanes)
folar_test(elementary)
folar_test(noise)
folar_test(density)
folar_test(icosahedron)
folar_test(frames)
folar_test(parallel)
folar_test(image_io OpenEXR::OpenEXR)
folar_test(cli folar_precompute)
target_compile_definitions(cli_test PRIVATE FOLAR_EXE="$<TARGET_FILE:folar>"
                                            FOLAR_SCENES_DIR="${CMAKE_SOURCE_DIR}/examples/scenes"
                                            FOLAR_PLOT_SCRIPT="${CMAKE_SOURCE_DIR}/examples/plot_study.py")
add_dependencies(cli_test folar)

# Generator of noise_golden.inc (run by hand; see the file's header).
add_executable(noise_golden_gen gen_golden.cpp)
target_link_libraries(noise_golden_gen PRIVATE folar_core)

# Precompute suites
function(folar_precompute_test name)
  folar_test(${name} folar_precompute)
endfunction()
folar_precompute_test(raymap)
folar_precompute_test(lsm)
folar_precompute_test(ilsm)
folar_precompute_test(lut)
folar_precompute_test(lut_sampling)
folar_precompute_test(folar_shader)
target_link_libraries(folar_shader_test PRIVATE folar_raster)
folar_precompute_test(pipeline)
target_link_libraries(pipeline_test PRIVATE folar_raster)
target_compile_definitions(pipeline_test PRIVATE FOLAR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
folar_test(scene folar_raster)
target_compile_definitions(scene_test PRIVATE FOLAR_EXE="$<TARGET_FILE:folar>"
                                              FOLAR_SCENES_DIR="${CMAKE_SOURCE_DIR}/examples/scenes"
                                            FOLAR_PLOT_SCRIPT="${CMAKE_SOURCE_DIR}/examples/plot_study.py")
add_dependencies(scene_test folar)
folar_precompute_test(baseline)
target_link_libraries(baseline_test PRIVATE folar_baseline)
folar_test(image_compare)
target_compile_definitions(image_compare_test PRIVATE FOLAR_EXE="$<TARGET_FILE:folar>")
add_dependencies(image_compare_test folar)
folar_precompute_test(stereo)
target_link_libraries(stereo_test PRIVATE folar_baseline)
folar_precompute_test(particle_shader)
target_link_libraries(particle_shader_test PRIVATE folar_raster)
# The GLSL port on llvmpipe (examples/glsl), with llvmpipe's rasterizer on 2 threads: fails, never
# skips, without an EGL display.
add_executable(glsl_test glsl_test.cpp)
target_link_libraries(glsl_test PRIVATE folar_core folar_precompute folar_raster folar_gl glm::glm GTest::gtest_main)
target_compile_definitions(glsl_test PRIVATE FOLAR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                                             FOLAR_GL_EXE="$<TARGET_FILE:folar-gl>" FOLAR_EXE="$<TARGET_FILE:folar>"
                                             FOLAR_SCENES_DIR="${CMAKE_SOURCE_DIR}/examples/scenes")
add_dependencies(glsl_test folar-gl folar)
gtest_discover_tests(glsl_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
