#version 450
// fs_math.frag as first written: a precise fma plus normalize(v_a.xyz).x plus a
// smoothstep on smooth inputs. Differed by 1 ulp in 546 pixels in more.x while lavapipe's
// compiler could see how the translation computes its inputs; matches since the wrapper's
// computed inputs are opaque (pom_opaque, docs/shader-translation.md).
layout(location = 0) in vec4 v_a;
layout(location = 1) in vec4 v_b;
layout(location = 0) out vec4 color;
layout(location = 1) out vec4 more;
void main() {
  color = vec4(sin(v_a.x) * cos(v_b.y), exp2(v_a.y) + log2(abs(v_b.x) + 1.0),
               pow(abs(v_a.z) + 0.5, v_b.z), inversesqrt(abs(v_a.w) + 0.25));
  precise float f = fma(v_a.x, v_b.x, v_a.y);
  more = vec4(f, fract(v_a.z * 7.3), round(v_b.w * 3.0), atan(v_a.w, v_b.y));
  more += vec4(normalize(v_a.xyz), length(v_b.xy)) + vec4(smoothstep(0.0, 1.0, v_b.z));
}
