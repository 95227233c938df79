#version 450
// The second subpass of a two-subpass render pass: reads what the first wrote at this
// pixel (input attachment 0). Translated, a texelFetch of the layer's binding 4 at the
// pixel (fragment_wrapper.h): InputAttachment.MatchesNativeSubpass/*.
layout(input_attachment_index = 0, set = 0, binding = 0) uniform subpassInput previous;
layout(location = 0) out vec4 color;
void main() { color = subpassLoad(previous).wzyx * 2.0 + vec4(0.25, -0.5, 1.0, 0.125); }
