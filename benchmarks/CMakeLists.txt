add_executable(folar_bench core_bench.cpp)
target_link_libraries(folar_bench PRIVATE folar_core benchmark::benchmark)

add_executable(folar_precompute_bench precompute_bench.cpp)
target_link_libraries(folar_precompute_bench PRIVATE folar_precompute benchmark::benchmark)

add_executable(folar_raster_bench raster_bench.cpp)
target_link_libraries(folar_raster_bench PRIVATE folar_raster folar_precompute folar_baseline benchmark::benchmark)
target_compile_definitions(folar_raster_bench PRIVATE FOLAR_SCENES_DIR="${CMAKE_SOURCE_DIR}/examples/scenes")

# Per-instruction-set stage and fragment costs through the dispatched kernels.
add_executable(folar_isa_bench isa_bench.cpp)
target_link_libraries(folar_isa_bench PRIVATE folar_raster folar_precompute benchmark::benchmark)
# The GLSL port on llvmpipe beside the CPU path (RESULTS.md).
add_executable(folar_gl_bench gl_bench.cpp)
target_link_libraries(folar_gl_bench PRIVATE folar_gl folar_raster folar_precompute benchmark::benchmark)
target_compile_definitions(folar_gl_bench PRIVATE FOLAR_SCENES_DIR="${CMAKE_SOURCE_DIR}/examples/scenes")
# The two FOLAR variants against the converged ray-march (issue 16's targets; docs/accuracy.md).
add_executable(folar_variant_accuracy variant_accuracy.cpp)
target_link_libraries(folar_variant_accuracy PRIVATE folar_raster folar_precompute folar_baseline)
target_compile_definitions(folar_variant_accuracy PRIVATE FOLAR_SCENES_DIR="${CMAKE_SOURCE_DIR}/examples/scenes")
