# folar_gl: the GLSL port of FOLAR (shaders/, embedded into the library at build time) and its
# host on a headless OpenGL 4.5 core context (Mesa llvmpipe through EGL's surfaceless platform):
# tables as textures, the CPU's set-up stage's billboards, blending, read-back. The tool
# build/folar-gl (examples/glsl/), tests/glsl_test.cpp and benchmarks/gl_bench.cpp use it.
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
target_link_libraries(folar_gl PUBLIC folar_core folar_raster OpenGL::EGL)
