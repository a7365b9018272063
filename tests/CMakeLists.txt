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
target_compile_definitions(image_io_test PRIVATE FOLAR_EXR_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/exr")
folar_cli_test(image_compare)
folar_cli_test(scene)
# precompute
folar_test(raymap folar_precompute)
folar_test(lsm folar_precompute)
folar_test(ilsm folar_precompute)
folar_test(lut folar_precompute)
folar_test(lut_sampling folar_precompute)
folar_test(python_reader folar_precompute)
target_compile_definitions(python_reader_test PRIVATE FOLAR_PYTHON_READER="${CMAKE_SOURCE_DIR}/examples/python/folar_tables.py")
folar_test(table_sizing folar_precompute)
# raster
folar_test(folar_shader folar_precompute folar_raster)
folar_test(folar_plus folar_precompute folar_raster folar_baseline)
folar_test(particle_shader folar_precompute folar_raster)
folar_test(pipeline folar_precompute folar_raster)
folar_test(folar_sweep folar_precompute folar_raster)
target_compile_definitions(folar_sweep_test PRIVATE FOLAR_SCENES_DIR="${CMAKE_SOURCE_DIR}/examples/scenes")
target_compile_definitions(pipeline_test PRIVATE FOLAR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# baseline, and both methods side by side
folar_test(baseline folar_precompute folar_baseline)
folar_test(stereo folar_precompute folar_raster folar_baseline)
folar_test(eye_inside folar_precompute folar_raster folar_baseline)
# the command-line tool
folar_cli_test(cli folar_precompute)
target_compile_definitions(cli_test PRIVATE FOLAR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# A golden set's integrity: compare's checks of the files against the manifest, and rewrites
# stopped before each rename by a preloaded library (rename_kill_shim.cpp).
add_library(folar_rename_kill_shim SHARED rename_kill_shim.cpp)
target_link_libraries(folar_rename_kill_shim PRIVATE ${CMAKE_DL_LIBS})
folar_cli_test(golden_set nlohmann_json::nlohmann_json)
target_compile_definitions(golden_set_test PRIVATE FOLAR_RENAME_KILL_SHIM="$<TARGET_FILE:folar_rename_kill_shim>"
                                                FOLAR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
add_dependencies(golden_set_test folar_rename_kill_shim)

# What a port must reproduce for the exact tier (docs/method.md section 9), each statement pinned.
folar_test(exactness folar_precompute folar_raster folar_baseline)

# The port tier: CPU emulations of correct ports and of porting bugs against the golden set.
folar_test(port_tier folar_precompute folar_raster)
target_sources(port_tier_test PRIVATE port_emulation.cpp port_contracted.cpp port_bugs.cpp)
# The contracted emulation (port_contracted.cpp) alone is compiled with fused multiply-adds.
set_source_files_properties(port_contracted.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast;-mfma")
target_compile_definitions(port_tier_test PRIVATE FOLAR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")

# What a careful user relies on (docs/reliability.md): headers, render ids, inputs, the work
# limit, names, Ctrl-C, messages, table locks, links, fsync; and the crash-consistency test, which
# kills a render, a table build and a golden-set write at every file step.
foreach(name reliability crash)
  folar_cli_test(${name} folar_precompute PNG::PNG)
  target_compile_definitions(${name}_test PRIVATE FOLAR_GL_EXE="$<TARGET_FILE:folar-gl>")
  add_dependencies(${name}_test folar-gl)
endforeach()
target_link_libraries(crash_test PRIVATE OpenSSL::Crypto nlohmann_json::nlohmann_json)

# Generator of noise_golden.inc (run by hand; see the file's header).
add_executable(noise_golden_gen gen_golden.cpp)
target_link_libraries(noise_golden_gen PRIVATE folar_core)

# Instruction sets: every vector set gives the scalar bits (skips a set the CPU lacks).
folar_test(isa folar_precompute folar_raster folar_baseline)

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
folar_test(isa_golden folar_precompute folar_raster)
target_compile_definitions(isa_golden_test PRIVATE FOLAR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# pipeline_test's golden images with FOLAR_ISA set to each ISA (they pass unchanged; once the
# rasterizer calls raster/shade.h they test every set's frames).
foreach(isa scalar sse4 avx2 avx512)
  add_test(NAME Golden.PipelineUnderFolarIsa.${isa} COMMAND pipeline_test --gtest_filter=Golden.*)
  set_tests_properties(Golden.PipelineUnderFolarIsa.${isa} PROPERTIES ENVIRONMENT FOLAR_ISA=${isa})
endforeach()

if(FOLAR_FUZZ)
  add_subdirectory(fuzz)
endif()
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
  # Under the sanitizers, Mesa's driver (loaded with dlopen) leaks 112 bytes per context: leak
  # detection is off for the GL tests alone (address and undefined-behaviour checks stay on).
  if(FOLAR_SANITIZE OR FOLAR_FUZZ)
    gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2"
                         ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=set:detect_leaks=0")
  else()
    gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
  endif()
endfunction()
folar_gl_test(glsl folar_precompute folar_raster folar_gl)
# The port tier against the GLSL port's four modes, through the porter's commands (folar-gl render,
# folar compare --manifest --tier port).
folar_gl_test(port_tier_gl nlohmann_json::nlohmann_json)
