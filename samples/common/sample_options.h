// Command-line options of the samples: the common ones (--width, --height, --out,
// --frames, --count, --window, --contexts, --help) and the size/detail options each sample registers, all of
// the form `--name value` or `--name=value`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pom::samples {

enum class FragmentCount {
  Cpu,    // scan-convert the triangles on the CPU (fragment_counter.h); the default
  Query,  // also render once more with a precise occlusion query around the draws
};

struct CommonOptions {
  uint32_t width = 256;
  uint32_t height = 256;
  std::string out;  // default: <sample name>.png in the working directory
  uint32_t frames = 1;
  FragmentCount count = FragmentCount::Cpu;
  bool window = false;  // --window: also show every frame in an X11 window (window_presenter.h)
  // --contexts N (N >= 2): N threads record the frame as N graphics contexts, submitted
  // together with VK_POMEGRANATE_parallel_api (sample_runner.h). 1: one command buffer.
  uint32_t contexts = 1;
};

class OptionParser {
 public:
  OptionParser(std::string program, std::string summary);

  void add(const std::string& name, uint32_t* value, uint32_t min, uint32_t max, const std::string& help);
  void add(const std::string& name, float* value, float min, float max, const std::string& help);

  // Parses argv into `common` and the registered options. Returns false after printing the
  // usage for --help; throws SampleError (with the usage) on a bad option.
  bool parse(int argc, char** argv, CommonOptions* common);
  std::string usage() const;

 private:
  struct Option {
    std::string name, help;
    uint32_t* uint_value = nullptr;
    float* float_value = nullptr;
    double min = 0, max = 0;
  };
  void set(const Option& option, const std::string& text) const;

  std::string program_, summary_;
  std::vector<Option> options_;
};

}  // namespace pom::samples
