// Scenes: a fragment shader without outputs, for depth-only and stencil-only passes.
#version 450
void main() {}
