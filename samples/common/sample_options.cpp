// OptionParser (sample_options.h).
#include "sample_options.h"

#include "vk_check.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace pom::samples {

OptionParser::OptionParser(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {}

void OptionParser::add(const std::string& name, uint32_t* value, uint32_t min, uint32_t max, const std::string& help) {
  Option o;
  o.name = name;
  o.help = help;
  o.uint_value = value;
  o.min = min;
  o.max = max;
  options_.push_back(o);
}

void OptionParser::add(const std::string& name, float* value, float min, float max, const std::string& help) {
  Option o;
  o.name = name;
  o.help = help;
  o.float_value = value;
  o.min = min;
  o.max = max;
  options_.push_back(o);
}

std::string OptionParser::usage() const {
  std::ostringstream o;
  o << "usage: " << program_ << " [options]\n" << summary_ << "\n\noptions:\n"
    << "  --width N, --height N  size of the offscreen target in pixels (default 256 x 256)\n"
    << "  --out FILE.png         the last frame's colour attachment (default " << program_ << ".png)\n"
    << "  --frames N             frames to render and time (default 1)\n"
    << "  --count cpu|query      how fragments are counted: scan conversion on the CPU (default), or\n"
    << "                         also a precise occlusion query around the draws of one more pass\n"
    << "  --window               also show every frame in a window (needs a display: DISPLAY); the\n"
    << "                         PNG is still written. Headless without it\n"
    << "  --contexts N           N >= 2: N threads record the frame as N graphics contexts, one\n"
    << "                         command buffer each, submitted together through the device\n"
    << "                         extension VK_POMEGRANATE_parallel_api (the Pomegranate layer in\n"
    << "                         capture or pomegranate mode); ordered by graphics semaphores\n"
    << "                         (default 1: one command buffer, no extension)\n";
  for (const Option& option : options_) {
    std::string left = "  --" + option.name + (option.uint_value ? " N" : " X");
    if (left.size() < 25) left.resize(25, ' ');
    o << left << option.help << " (default " << (option.uint_value ? std::to_string(*option.uint_value) : "")
      << (option.float_value ? std::to_string(*option.float_value) : "") << ")\n";
  }
  return o.str();
}

void OptionParser::set(const Option& option, const std::string& text) const {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  SAMPLE_CHECK(!text.empty() && end && *end == '\0', "--" + option.name + ": '" + text + "' is not a number\n" + usage());
  SAMPLE_CHECK(value >= option.min && value <= option.max,
               "--" + option.name + " must be between " + std::to_string(option.min) + " and " +
                   std::to_string(option.max) + "\n" + usage());
  if (option.uint_value) {
    SAMPLE_CHECK(double(uint32_t(value)) == value, "--" + option.name + " takes a whole number\n" + usage());
    *option.uint_value = uint32_t(value);
  } else {
    *option.float_value = float(value);
  }
}

bool OptionParser::parse(int argc, char** argv, CommonOptions* common) {
  Option width{"width", "", &common->width, nullptr, 1, 4096};
  Option height{"height", "", &common->height, nullptr, 1, 4096};
  Option frames{"frames", "", &common->frames, nullptr, 1, 100000};
  Option contexts{"contexts", "", &common->contexts, nullptr, 2, 64};
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i], value;
    if (arg == "--help" || arg == "-h") {
      std::fputs(usage().c_str(), stdout);
      return false;
    }
    SAMPLE_CHECK(arg.rfind("--", 0) == 0, "unexpected argument '" + arg + "'\n" + usage());
    if (arg == "--window") {  // the one option without a value
      common->window = true;
      continue;
    }
    const size_t equals = arg.find('=');
    if (equals != std::string::npos) {
      value = arg.substr(equals + 1);
      arg = arg.substr(0, equals);
    } else {
      SAMPLE_CHECK(i + 1 < argc, arg + " needs a value\n" + usage());
      value = argv[++i];
    }
    const std::string name = arg.substr(2);
    if (name == "width") set(width, value);
    else if (name == "height") set(height, value);
    else if (name == "frames") set(frames, value);
    else if (name == "contexts") set(contexts, value);
    else if (name == "out") common->out = value;
    else if (name == "count") {
      SAMPLE_CHECK(value == "cpu" || value == "query", "--count takes cpu or query\n" + usage());
      common->count = value == "cpu" ? FragmentCount::Cpu : FragmentCount::Query;
    } else {
      bool known = false;
      for (const Option& option : options_) {
        if (option.name == name) {
          set(option, value);
          known = true;
        }
      }
      SAMPLE_CHECK(known, "unknown option '" + arg + "'\n" + usage());
    }
  }
  if (common->out.empty()) common->out = program_ + ".png";
  return true;
}

}  // namespace pom::samples
