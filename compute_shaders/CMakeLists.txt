# Stage kernels, compiled at build time into headers (build/compute_shaders/kernels/*.h)
# by pomegranate_compile_shaders(); the layer includes them when it runs the pipeline.
pomegranate_compile_shaders(pom_stage_kernels "${CMAKE_CURRENT_BINARY_DIR}/kernels"
  rasterizer.comp
  quad_router.comp
  fragment_processor.comp
  display.comp
  # Not stage kernels: the driver-side rectangle of the occlusion-query writer.
  query_samples.vert
  query_samples.frag)
# Built with everything else, so a kernel that stops compiling breaks the build at once.
add_custom_target(pom_stage_kernels_all ALL DEPENDS pom_stage_kernels)
