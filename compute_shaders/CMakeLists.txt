# Stage kernels (rasterizer, texture, fragment, display) are compiled here at build time
# into headers by pomegranate_compile_shaders(); they arrive with the end-to-end pipeline.
