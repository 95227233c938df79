#version 450
// Not a stage kernel: the occlusion-query writer's fragment stage (query_samples.vert).
// It writes nothing; its only purpose is that every rasterized sample reaches the
// driver's sample counter.
void main() {}
