# pomegranate_compile_shaders(<target> <out_dir> <glsl files...>)
# Compiles GLSL to SPIR-V at build time with glslangValidator and wraps each result in a
# C++ header (`static const uint32_t <name>_spv[]`), so no SPIR-V is ever committed.
# The variable name is the file name with '.' replaced by '_' (triangle.vert -> triangle_vert).
function(pomegranate_compile_shaders target out_dir)
  set(headers)
  foreach(src IN LISTS ARGN)
    get_filename_component(abs "${src}" ABSOLUTE)
    get_filename_component(name "${src}" NAME)
    string(REPLACE "." "_" var "${name}")
    set(header "${out_dir}/${name}.h")
    # The depfile makes an edit of an #included file (ring_access.glsl, records/*.h)
    # rebuild every kernel that includes it.
    add_custom_command(
      OUTPUT "${header}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${out_dir}"
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.1 -I${CMAKE_SOURCE_DIR}/compute_shaders -I${CMAKE_SOURCE_DIR}/runtime
              --depfile "${header}.d" --vn ${var}_spv -o "${header}" "${abs}"
      DEPENDS "${abs}"
      DEPFILE "${header}.d"
      COMMENT "glslang ${name}"
      VERBATIM)
    list(APPEND headers "${header}")
  endforeach()
  add_custom_target(${target} DEPENDS ${headers})
endfunction()
