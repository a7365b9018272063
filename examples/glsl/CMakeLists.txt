# folar-gl: the GLSL port of FOLAR on a headless OpenGL 4.5 core context (Mesa llvmpipe through
# EGL's surfaceless platform). folar_gl is the library the tool, tests/glsl_test.cpp and
# benchmarks/gl_bench.cpp share.
find_package(OpenGL REQUIRED COMPONENTS EGL)

set(FOLAR_GL_SHADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/folar_common.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/setup_triangle.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/folar_exact.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/folar_gl.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/folar.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/fullscreen.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/background.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/resolve.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/stage_check.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/stage_check.comp
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/stage_check.frag)
set(FOLAR_GL_SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/folar_gl_shaders.h)
add_custom_command(
  OUTPUT ${FOLAR_GL_SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} "-DSHADERS=${FOLAR_GL_SHADERS}" -DOUTPUT=${FOLAR_GL_SHADER_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${FOLAR_GL_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding the GLSL sources of folar-gl"
  VERBATIM)

add_library(folar_gl gl_context.cpp gl_renderer.cpp ${FOLAR_GL_SHADER_HEADER})
target_include_directories(folar_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(folar_gl PUBLIC folar_core folar_raster folar_precompute OpenGL::EGL)

# build/folar-gl: the command-line tool.
add_executable(folar-gl folar_gl.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../cli/cli_util.cpp)
target_include_directories(folar-gl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
target_link_libraries(folar-gl PRIVATE folar_gl folar_precompute CLI11::CLI11)
set_target_properties(folar-gl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
