// Shader translation benchmark (not a test): for every GLSL shader of the test corpus,
// the median wall time of a complete translation (fresh translator each time, so no
// result cache; the glslang wrapper compile is included), after warm-up runs. The
// one-time glslang initialisation is timed and printed separately. Vertex shaders get
// one RGBA32_SFLOAT attribute per input location; shaders the translator refuses print
// their "unsupported:" reason instead of a time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "corpus_index.h"
#include "shader/translator.h"

namespace {

struct CorpusShader {
  const char* name;
  const uint32_t* code;
  size_t size_bytes;
};

const CorpusShader kCorpus[] = {POM_SHADER_BENCH_CORPUS};

using Clock = std::chrono::steady_clock;

double milliseconds(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

pom::shader::TranslationResult translate_once(const CorpusShader& shader, bool vertex) {
  pom::shader::ShaderTranslator translator;
  if (vertex) {
    pom::shader::VertexRequest request;
    request.source.code = shader.code;
    request.source.size_bytes = shader.size_bytes;
    request.layer_set = 1;
    request.input.bindings.push_back({0, 16 * 8, VK_VERTEX_INPUT_RATE_VERTEX});
    for (uint32_t l = 0; l < 8; ++l) request.input.attributes.push_back({l, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 16 * l});
    return translator.translate_vertex(request);
  }
  pom::shader::FragmentRequest request;
  request.source.code = shader.code;
  request.source.size_bytes = shader.size_bytes;
  request.options.layer_set = 1;
  return translator.translate_fragment(request);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 21;
  const int warmups = 3;
  Clock::time_point start = Clock::now();
  pom::shader::initialize_glslang();
  std::printf("glslang initialisation: %.3f ms (once per process)\n", milliseconds(Clock::now() - start));
  std::printf("%-28s %12s   (median of %d runs after %d warm-up runs)\n", "shader", "median ms", runs, warmups);
  for (const CorpusShader& shader : kCorpus) {
    const std::string name = shader.name;
    const bool vertex = name.size() > 5 && name.compare(name.size() - 5, 5, ".vert") == 0;
    pom::shader::TranslationResult first = translate_once(shader, vertex);
    if (!first.ok) {
      std::printf("%-28s %12s   %s\n", shader.name, "-", first.message.substr(0, 90).c_str());
      continue;
    }
    for (int i = 1; i < warmups; ++i) translate_once(shader, vertex);
    std::vector<double> times;
    for (int i = 0; i < runs; ++i) {
      Clock::time_point t0 = Clock::now();
      translate_once(shader, vertex);
      times.push_back(milliseconds(Clock::now() - t0));
    }
    std::sort(times.begin(), times.end());
    std::printf("%-28s %12.3f\n", shader.name, times[times.size() / 2]);
  }
  return 0;
}
