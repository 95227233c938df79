# Tests of pom_shader, the shader translator: every translation is validated with
# spirv-val, vertex outputs are compared bit for bit with lavapipe's transform feedback,
# fragment outputs with lavapipe's rendering, and unsupported inputs are refused.
set(corpus_dir ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(corpus_out ${CMAKE_CURRENT_BINARY_DIR}/corpus)
file(GLOB corpus_glsl CONFIGURE_DEPENDS ${corpus_dir}/*.vert ${corpus_dir}/*.frag ${corpus_dir}/*.geom)
pomegranate_compile_shaders(pom_shader_corpus_glsl ${corpus_out} ${corpus_glsl})

# HLSL through glslang's HLSL front end (entry point "main"; stage from the name prefix).
set(hlsl_headers)
file(GLOB corpus_hlsl CONFIGURE_DEPENDS ${corpus_dir}/*.hlsl)
foreach(src IN LISTS corpus_hlsl)
  get_filename_component(name ${src} NAME)
  string(REPLACE "." "_" var "${name}")
  if(name MATCHES "^vs_")
    set(stage vert)
  else()
    set(stage frag)
  endif()
  add_custom_command(OUTPUT ${corpus_out}/${name}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${corpus_out}
    COMMAND ${GLSLANG_VALIDATOR} -V -D -S ${stage} -e main --target-env vulkan1.1 --vn ${var}_spv
            -o ${corpus_out}/${name}.h ${src}
    DEPENDS ${src} COMMENT "glslang (HLSL) ${name}" VERBATIM)
  list(APPEND hlsl_headers ${corpus_out}/${name}.h)
endforeach()
add_custom_target(pom_shader_corpus_hlsl DEPENDS ${hlsl_headers})

# `spirv-opt -O` builds of some GLSL corpus shaders, made at build time: glslang, then
# spirv-opt -O, then embed_spirv.cmake wraps the result as <name>.opt.h with the array
# <var>_opt_spv. Optimised modules (phis, inlined calls, folded constants, no Function
# variables) exercise the interface and fragment rewriters on very different code.
find_program(SPIRV_OPT spirv-opt REQUIRED)
set(corpus_optimized
  fs_control_flow.frag fs_derivatives.frag fs_discard_loop.frag fs_separate_sampler.frag
  fs_side_effects.frag fs_texture_mips.frag fs_uniform_buffer.frag
  vs_aggregates.vert vs_storage_instances.vert vs_transform.vert)
set(opt_headers)
foreach(name IN LISTS corpus_optimized)
  string(REPLACE "." "_" var "${name}")
  set(src ${corpus_dir}/${name})
  add_custom_command(OUTPUT ${corpus_out}/${name}.opt.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${corpus_out}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.1 -o ${corpus_out}/${name}.spv ${src}
    COMMAND ${SPIRV_OPT} -O --target-env=vulkan1.1 ${corpus_out}/${name}.spv -o ${corpus_out}/${name}.opt.spv
    COMMAND ${CMAKE_COMMAND} -DINPUT=${corpus_out}/${name}.opt.spv -DOUTPUT=${corpus_out}/${name}.opt.h
            -DVAR=${var}_opt_spv -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
    DEPENDS ${src} ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
    COMMENT "glslang + spirv-opt -O ${name}" VERBATIM)
  list(APPEND opt_headers ${corpus_out}/${name}.opt.h)
endforeach()
add_custom_target(pom_shader_corpus_opt DEPENDS ${opt_headers})

# SPIR-V 1.0 builds (glslang --target-env vulkan1.0) of a few corpus shaders, <name>.v10.h
# with the array <var>_v10_spv: applications ship such modules (most of the traces), and
# the translator links them with a wrapper made for SPIR-V 1.3.
set(corpus_spirv10 fs_varying.frag fs_texture_mips.frag vs_transform.vert)
set(v10_headers)
foreach(name IN LISTS corpus_spirv10)
  string(REPLACE "." "_" var "${name}")
  set(src ${corpus_dir}/${name})
  add_custom_command(OUTPUT ${corpus_out}/${name}.v10.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${corpus_out}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.0 -o ${corpus_out}/${name}.v10.spv ${src}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${corpus_out}/${name}.v10.spv -DOUTPUT=${corpus_out}/${name}.v10.h
            -DVAR=${var}_v10_spv -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
    DEPENDS ${src} ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
    COMMENT "glslang (SPIR-V 1.0) ${name}" VERBATIM)
  list(APPEND v10_headers ${corpus_out}/${name}.v10.h)
endforeach()
add_custom_target(pom_shader_corpus_v10 DEPENDS ${v10_headers})

add_executable(pom_shader_tests
  shader_gpu.cpp
  xfb_capture.cpp
  vertex_translation_test.cpp
  fragment_translation_test.cpp
  fragment_reference.cpp
  fragment_compare.cpp
  fragment_image_test.cpp
  input_attachment_test.cpp
  unsupported_test.cpp)
# The CPU reference of llvmpipe's setup must round every float operation on its own.
set_source_files_properties(fragment_reference.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
add_dependencies(pom_shader_tests pom_shader_corpus_glsl pom_shader_corpus_hlsl pom_shader_corpus_opt pom_shader_corpus_v10)
target_include_directories(pom_shader_tests PRIVATE ${corpus_out} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pom_shader_tests PRIVATE pom_shader Vulkan::Vulkan GTest::gtest_main)
pom_discover_tests(pom_shader_tests LABELS shader ENVIRONMENT ${POMEGRANATE_TEST_ENV})
