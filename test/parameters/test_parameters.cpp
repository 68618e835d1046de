// The parameter table and its YAML form (issue 10): every parameter reads back what it writes, a YAML file
// round-trips the whole config, and every bad name or value is an error naming the key, unit and range.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include <polarscan/parameters/parameter_table.h>
#include <polarscan/parameters/yaml_config.h>

#include "error_of.h"

namespace polarscan {
namespace parameters {
namespace {

namespace fs = std::filesystem;
using evaluation::MatcherConfig;

std::string writeFile(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / ("polarscan_test_parameters_" + name);
  std::ofstream(path) << text;
  return path.string();
}

/** Every readable parameter's text, keyed by section.name. */
std::map<std::string, std::string> texts(const MatcherConfig& c) {
  std::map<std::string, std::string> out;
  for (const auto& p : parameterTable())
    if (p.format) out[p.key()] = p.format(c);
  return out;
}

TEST(ParameterTable, NamesAreUniqueDocumentedAndDefaultsAreValid) {
  std::set<std::string> flags;
  for (const auto& p : parameterTable()) {
    EXPECT_TRUE(flags.insert(p.flag()).second) << "flag --" << p.flag() << " twice";
    if (!p.alias.empty()) {
      EXPECT_TRUE(flags.insert(p.alias).second) << p.alias;
    }
    EXPECT_FALSE(p.range.empty()) << p.key();
    EXPECT_FALSE(p.help.empty()) << p.key();
    EXPECT_TRUE(p.parse && p.valid) << p.key();
  }
  EXPECT_NO_THROW(validateParameters(MatcherConfig()));
  EXPECT_GE(sectionParameters("psm").size(), 28u);
  EXPECT_GE(sectionParameters("restoration").size(), 11u);
  EXPECT_GE(sectionParameters("robust").size(), 11u);
}

TEST(ParameterTable, SettersReachTheConfigFields) {
  MatcherConfig c;
  applyAssignments({{"psm", "max_range", "30", "t"}, {"psm", "median_window", "7", "t"},
                    {"psm", "translation_jacobian", "bearing", "t"}, {"psm", "sensor", "lms200-361", "t"},
                    {"psm", "motion_bound_rotation", "0.35", "t"}, {"restoration", "min_target_fraction", "0.0139", "t"},
                    {"restoration", "resample_to_bearing_grid", "false", "t"},
                    {"restoration", "interpolation", "cartesian", "t"}, {"robust", "max_rounds", "3", "t"},
                    {"robust", "moved_min_margin", "0.2", "t"}},
                   c);
  EXPECT_EQ(c.psm.preprocessing.range_max, 30.0);
  EXPECT_EQ(c.psm.preprocessing.median_window, 7);
  EXPECT_EQ(c.psm.matching.translation_jacobian, PsmTranslationJacobian::kBearing);
  ASSERT_TRUE(c.psm_sensor.has_value());
  EXPECT_EQ(*c.psm_sensor, SensorModel::kSickLms200_361);
  EXPECT_EQ(c.psm.matching.max_motion_rotation, 0.35);
  EXPECT_EQ(c.restoration.targets.c1, 0.0139);
  EXPECT_FALSE(c.restoration.resample_to_bearing_grid);
  EXPECT_EQ(c.restoration.interpolation, Interpolation::kCartesian);
  EXPECT_EQ(c.robust.max_rounds, 3);
  EXPECT_EQ(c.robust.detection.min_margin, 0.2);
}

TEST(ParameterTable, SettingsAreABaseAppliedFirst) {
  MatcherConfig c;
  // Given after max_error, the reference base still comes first and max_error stays.
  applyAssignments({{"psm", "max_error", "0.3", "a"}, {"psm", "settings", "reference", "b"}}, c);
  EXPECT_EQ(c.psm.matching.max_error, 0.3);
  EXPECT_EQ(c.psm.matching.robust_scale_factor, referencePsmConfig().matching.robust_scale_factor);
  EXPECT_TRUE(c.psm.preprocessing.reference_range_cap);
}

TEST(ParameterTable, MaxRangeTakesNoneReferenceAndNumbers) {
  MatcherConfig c;
  applyAssignments({{"psm", "max_range", "none", "t"}}, c);
  EXPECT_TRUE(std::isinf(c.psm.preprocessing.range_max));
  applyAssignments({{"psm", "max_range", "reference", "t"}}, c);
  EXPECT_EQ(c.psm.preprocessing.range_max, 0.0);
  EXPECT_TRUE(c.psm.preprocessing.reference_range_cap);
}

TEST(ParameterTable, BadValuesNameOriginKeyUnitAndRange) {
  MatcherConfig c;
  std::string e = errorOf([&] { applyAssignments({{"psm", "max_error", "-1", "--max-error"}}, c); });
  EXPECT_NE(e.find("--max-error"), std::string::npos) << e;
  EXPECT_NE(e.find("psm.max_error"), std::string::npos) << e;
  EXPECT_NE(e.find("unit m"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
  e = errorOf([&] { applyAssignments({{"psm", "median_window", "4", "x"}}, c); });
  EXPECT_NE(e.find("odd, 1 to 15"), std::string::npos) << e;
  e = errorOf([&] { applyAssignments({{"psm", "median_window", "five", "x"}}, c); });
  EXPECT_NE(e.find("not an integer"), std::string::npos) << e;
  EXPECT_NE(e.find("unit beams"), std::string::npos) << e;
  e = errorOf([&] { applyAssignments({{"psm", "max_range", "0.05", "x"}}, c); });  // below min_range 0.1
  EXPECT_NE(e.find("psm.max_range"), std::string::npos) << e;
  e = errorOf([&] { applyAssignments({{"restoration", "min_target_fraction", "0.5", "x"}}, c); });  // > c2
  EXPECT_NE(e.find("[0, max_target_fraction]"), std::string::npos) << e;
  e = errorOf([&] { applyAssignments({{"psm", "sensor", "lidar", "x"}}, c); });
  EXPECT_NE(e.find("utm30lx-181"), std::string::npos) << e;
  e = errorOf([&] { applyAssignments({{"psm", "max_eror", "1", "x"}}, c); });
  EXPECT_NE(e.find("unknown parameter 'psm.max_eror'"), std::string::npos) << e;
  EXPECT_NE(e.find("max_error"), std::string::npos) << e;  // lists the known names
  e = errorOf([&] { applyAssignments({{"psm", "stop_rotation", "nan", "x"}}, c); });
  EXPECT_NE(e.find("not a number"), std::string::npos) << e;
}

TEST(ParameterTable, EveryParameterReadsBackWhatItWrites) {
  MatcherConfig c;
  applyAssignments({{"psm", "settings", "reference", "t"}, {"psm", "min_range", "0.123456789012345678", "t"},
                    {"psm", "motion_bound_translation", "0.5", "t"}, {"restoration", "breakpoint_angle", "0.2", "t"}},
                   c);
  std::vector<Assignment> again;
  for (const auto& [key, text] : texts(c))
    again.push_back({key.substr(0, key.find('.')), key.substr(key.find('.') + 1), text, "t"});
  MatcherConfig d;
  applyAssignments(again, d);
  EXPECT_EQ(texts(c), texts(d));
  EXPECT_EQ(d.psm.preprocessing.range_min, 0.123456789012345678);  // bit for bit
}

TEST(YamlConfig, ConfigToYamlReadsBackToTheSameConfig) {
  MatcherConfig c;
  applyAssignments({{"psm", "sensor", "utm30lx", "t"}, {"psm", "stop_count", "4", "t"},
                    {"restoration", "gradient_threshold", "0.4", "t"}, {"robust", "moved_widen", "2", "t"}},
                   c);
  const std::string path = writeFile("roundtrip.yaml", configToYaml(resolveSensorPreset(c)));
  MatcherConfig d;
  applyAssignments(readYamlAssignments(path), d);
  EXPECT_EQ(texts(resolveSensorPreset(c)), texts(d));
  EXPECT_EQ(configToYaml(d), configToYaml(resolveSensorPreset(c)));
  EXPECT_EQ(d.psm.matching.orientation_window, psmPreset(SensorModel::kHokuyoUtm30lx).matching.orientation_window);
}

TEST(YamlConfig, ErrorsNameFileAndLine) {
  const std::string bad_key = writeFile("key.yaml", "psm:\n  max_range: 30\n  max_rnage: 3\n");
  std::string e = errorOf([&] { readYamlAssignments(bad_key); });
  EXPECT_NE(e.find("key.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("psm.max_rnage"), std::string::npos) << e;

  const std::string bad_value = writeFile("value.yaml", "# c\nrestoration:\n  range_noise: -2\n");
  MatcherConfig c;
  e = errorOf([&] { applyAssignments(readYamlAssignments(bad_value), c); });
  EXPECT_NE(e.find("value.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("restoration.range_noise"), std::string::npos) << e;
  EXPECT_NE(e.find(">= 0"), std::string::npos) << e;

  e = errorOf([&] { readYamlAssignments(writeFile("section.yaml", "icp:\n  x: 1\n")); });
  EXPECT_NE(e.find("section.yaml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown section 'icp'"), std::string::npos) << e;
  e = errorOf([&] { readYamlAssignments(writeFile("list.yaml", "psm:\n  max_range: [1, 2]\n")); });
  EXPECT_NE(e.find("list.yaml:2"), std::string::npos) << e;
  e = errorOf([&] { readYamlAssignments(writeFile("syntax.yaml", "psm:\n  a: [1,\n")); });
  EXPECT_NE(e.find("syntax.yaml:"), std::string::npos) << e;
  e = errorOf([&] { readYamlAssignments("/nonexistent/polarscan.yaml"); });
  EXPECT_NE(e.find("/nonexistent/polarscan.yaml"), std::string::npos) << e;
  EXPECT_TRUE(readYamlAssignments(writeFile("empty.yaml", "")).empty());
}

}  // namespace
}  // namespace parameters
}  // namespace polarscan
