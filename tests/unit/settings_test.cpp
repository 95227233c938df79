// Settings parsing: defaults, valid values, and every kind of rejected value.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "common/settings.h"

namespace {

pom::Settings parse(const std::map<std::string, std::string>& env, std::vector<std::string>* errors) {
  return pom::parse_settings(
      [&env](const char* name) -> const char* {
        auto it = env.find(name);
        return it == env.end() ? nullptr : it->second.c_str();
      },
      errors);
}

TEST(Settings, DefaultsWhenNothingIsSet) {
  std::vector<std::string> errors;
  pom::Settings s = parse({}, &errors);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(s.pipelines, 4u);
  EXPECT_EQ(s.mode, pom::Mode::pomegranate);
  EXPECT_EQ(s.log_level, pom::LogLevel::warn);
  EXPECT_EQ(s.fifo_primitive, pom::kPrimitiveFifoEntries);
  EXPECT_EQ(s.fifo_texture, pom::kTextureFifoEntries);
  EXPECT_EQ(s.fifo_fragment, pom::kFragmentFifoEntries);
  EXPECT_EQ(s.vis, pom::Visualisation::off);
  EXPECT_TRUE(s.stats_path.empty());
}

TEST(Settings, ValidValuesAreTaken) {
  std::vector<std::string> errors;
  pom::Settings s = parse({{"POMEGRANATE_PIPELINES", "64"},
                           {"POMEGRANATE_MODE", "passthrough"},
                           {"POMEGRANATE_LOG", "debug"},
                           {"POMEGRANATE_STATS", " stats.json "},
                           {"POMEGRANATE_FIFO_PRIMITIVE", "1"},
                           {"POMEGRANATE_VIS", "fragment"}},
                          &errors);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(s.pipelines, 64u);
  EXPECT_EQ(s.mode, pom::Mode::passthrough);
  EXPECT_EQ(s.log_level, pom::LogLevel::debug);
  EXPECT_EQ(s.stats_path, "stats.json");
  EXPECT_EQ(s.fifo_primitive, 1u);
  EXPECT_EQ(s.vis, pom::Visualisation::fragment);
}

struct BadValue {
  const char* name;
  const char* value;
};

class SettingsRejects : public ::testing::TestWithParam<BadValue> {};

TEST_P(SettingsRejects, InvalidValueKeepsDefaultAndSaysWhy) {
  std::vector<std::string> errors;
  pom::Settings s = parse({{GetParam().name, GetParam().value}}, &errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find(GetParam().name), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("default"), std::string::npos) << errors[0];
  pom::Settings defaults;
  EXPECT_EQ(s.pipelines, defaults.pipelines);
  EXPECT_EQ(s.mode, defaults.mode);
  EXPECT_EQ(s.log_level, defaults.log_level);
  EXPECT_EQ(s.fifo_texture, defaults.fifo_texture);
  EXPECT_EQ(s.vis, defaults.vis);
}

INSTANTIATE_TEST_SUITE_P(All, SettingsRejects,
                         ::testing::Values(BadValue{"POMEGRANATE_PIPELINES", "0"},
                                           BadValue{"POMEGRANATE_PIPELINES", "65"},
                                           BadValue{"POMEGRANATE_PIPELINES", "-4"},
                                           BadValue{"POMEGRANATE_PIPELINES", "4x"},
                                           BadValue{"POMEGRANATE_PIPELINES", ""},
                                           BadValue{"POMEGRANATE_PIPELINES", "99999999999999999999"},
                                           BadValue{"POMEGRANATE_MODE", "fast"},
                                           BadValue{"POMEGRANATE_LOG", "verbose"},
                                           BadValue{"POMEGRANATE_FIFO_TEXTURE", "0"},
                                           BadValue{"POMEGRANATE_VIS", "on"}));

TEST(Settings, ConfFileParsesKeyValueLinesAndReportsMalformedOnes) {
  std::vector<std::string> errors;
  auto kv = pom::parse_conf_file("# comment\n POMEGRANATE_PIPELINES = 16 # trailing\n\nnot a pair\n", &errors);
  ASSERT_EQ(kv.size(), 1u);
  EXPECT_EQ(kv[0].first, "POMEGRANATE_PIPELINES");
  EXPECT_EQ(kv[0].second, "16");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("line 4"), std::string::npos);
}

}  // namespace
