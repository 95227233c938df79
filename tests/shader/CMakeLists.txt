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

add_executable(pom_shader_tests
  shader_gpu.cpp
  xfb_capture.cpp
  vertex_translation_test.cpp
  fragment_translation_test.cpp
  fragment_reference.cpp
  fragment_compare.cpp
  fragment_image_test.cpp
  unsupported_test.cpp)
# The CPU reference of llvmpipe's setup must round every float operation on its own.
set_source_files_properties(fragment_reference.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
add_dependencies(pom_shader_tests pom_shader_corpus_glsl pom_shader_corpus_hlsl)
target_include_directories(pom_shader_tests PRIVATE ${corpus_out} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pom_shader_tests PRIVATE pom_shader Vulkan::Vulkan GTest::gtest_main)
pom_discover_tests(pom_shader_tests LABELS shader ENVIRONMENT ${POMEGRANATE_TEST_ENV})
