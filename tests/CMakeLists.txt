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

# Instruction sets: every vector set gives the scalar bits (skips a set the CPU lacks).
folar_precompute_test(isa)
target_link_libraries(isa_test PRIVATE folar_raster)

# ISA leak safety (docs/determinism.md): every per-ISA object defines only global symbols of its
# own lane types, contains no FMA or approximate reciprocal, and nothing beyond its ISA.
foreach(isa IN LISTS FOLAR_ISAS)
  foreach(unit folar_core_kernels folar_shade_kernels)
    add_test(NAME IsaObjects.${unit}_${isa}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_isa_objects.sh ${isa} $<TARGET_OBJECTS:${unit}_${isa}>)
  endforeach()
endforeach()
# The check can fail: a unit with a float instantiation of fbm and an FMA, built with the AVX-512
# flags (never linked), must be refused with both named.
add_library(folar_isa_leak_demo OBJECT isa_leak_demo.cpp)
target_compile_options(folar_isa_leak_demo PRIVATE ${FOLAR_ISA_FLAGS_avx512})
target_compile_definitions(folar_isa_leak_demo PRIVATE FOLAR_ISA_TU FOLAR_HWY_TARGET=HWY_AVX3 HWY_DISABLE_PCLMUL_AES
                           HWY_DISABLE_BMI2_FMA HWY_DISABLE_F16C)
target_link_libraries(folar_isa_leak_demo PRIVATE folar_flags hwy::hwy)
target_include_directories(folar_isa_leak_demo PRIVATE ${CMAKE_SOURCE_DIR}/core)
add_test(NAME IsaObjects.CheckFailsOnAFloatInstantiationAndAnFma
         COMMAND bash -c "out=$(bash '${CMAKE_CURRENT_SOURCE_DIR}/check_isa_objects.sh' avx512 '$<TARGET_OBJECTS:folar_isa_leak_demo>'); s=$?; echo \"$out\"; [ $s -ne 0 ] && grep -q 'folar::fbm<float>' <<< \"$out\" && grep -q vfmadd <<< \"$out\"")

# The dispatched binary under qemu-user on CPUs without AVX (Nehalem) and without AVX-512
# (Haswell): auto follows the CPU, runs there and gives this machine's bits.
add_executable(folar_isa_probe isa_probe.cpp)
target_link_libraries(folar_isa_probe PRIVATE folar_raster folar_precompute)
add_test(NAME IsaQemu.AutoPicksTheCpusSetAndGivesTheSameBits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/qemu_isa_test.sh $<TARGET_FILE:folar_isa_probe>)
set_tests_properties(IsaQemu.AutoPicksTheCpusSetAndGivesTheSameBits PROPERTIES TIMEOUT 600)

# Golden images and whole frames through the dispatched fragment kernels, under every ISA.
folar_precompute_test(isa_golden)
target_link_libraries(isa_golden_test PRIVATE folar_raster)
target_compile_definitions(isa_golden_test PRIVATE FOLAR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# pipeline_test's golden images with FOLAR_ISA set to each ISA (they pass unchanged; once the
# rasterizer calls raster/shade.h they test every set's frames).
foreach(isa scalar sse4 avx2 avx512)
  add_test(NAME Golden.PipelineUnderFolarIsa.${isa} COMMAND pipeline_test --gtest_filter=Golden.*)
  set_tests_properties(Golden.PipelineUnderFolarIsa.${isa} PROPERTIES ENVIRONMENT FOLAR_ISA=${isa})
endforeach()
