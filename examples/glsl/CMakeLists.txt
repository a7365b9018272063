# build/folar-gl: the command-line tool of the GLSL port (the library is raster/gl/, folar_gl: tests and benchmarks use it, and they may not depend on examples/).
add_executable(folar-gl folar_gl.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../cli/cli_util.cpp)
target_include_directories(folar-gl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
target_link_libraries(folar-gl PRIVATE folar_gl folar_precompute CLI11::CLI11)
set_target_properties(folar-gl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
