# Writes OUTPUT, a C++ source defining one string constant per shader file of SHADERS
# ('|'-separated; kShader_<file name with . replaced by _>), so the shaders kept as files in the project are
# compiled into the backend. Run at build time: editing a shader rebuilds.
set(text "// Generated from comparisons/mesa/shaders by embed_shaders.cmake; edit the .glsl files.\n")
string(APPEND text "#include \"shaders.hpp\"\n\nnamespace shadeproof::mesa::detail {\n")
string(REPLACE "|" ";" SHADERS "${SHADERS}")
foreach(file IN LISTS SHADERS)
  get_filename_component(name "${file}" NAME)
  string(REPLACE "." "_" symbol "${name}")
  file(READ "${file}" body)
  string(APPEND text "const char* const kShader_${symbol} = R\"glsl(${body})glsl\";\n")
endforeach()
string(APPEND text "}  // namespace shadeproof::mesa::detail\n")
file(WRITE "${OUTPUT}" "${text}")
