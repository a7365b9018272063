# libFuzzer targets (clang only; -DFOLAR_FUZZ=ON): the scene reader, the OpenEXR reader and image
# comparison, the table samplers, the comparison and previews. Each has a seed corpus in
# corpus/<target>/ and a dictionary <target>.dict; docs/reliability.md has the commands.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FOLAR_FUZZ needs clang++ (libFuzzer)")
endif()
foreach(target scene exr samplers compare)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE folar_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
