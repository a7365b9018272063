# Writes OUTPUT, a C++ header holding each of the SHADERS files (a ;-list) as a raw string
# constant kShader_<name> (name: file name with '.' replaced by '_'), so that folar-gl carries its
# GLSL sources and runs from any folder. Run by glsl/CMakeLists.txt at build time.
set(content "// Generated from glsl/shaders by embed_shaders.cmake; do not edit.\n#pragma once\n\nnamespace folar::gl::shaders {\n")
foreach(file IN LISTS SHADERS)
  get_filename_component(name "${file}" NAME)
  string(REPLACE "." "_" id "${name}")
  file(READ "${file}" text)
  string(APPEND content "inline constexpr const char* kShader_${id} = R\"folarglsl(${text})folarglsl\";\n")
endforeach()
string(APPEND content "}  // namespace folar::gl::shaders\n")
file(WRITE "${OUTPUT}.tmp" "${content}")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
