// The options of `polarscan odometry` and `polarscan slam` (parameters/slam_options.h), which the CLI flags and
// the Python keywords share: each reaches its field, the defaults are the commands' defaults, the matcher's
// parameters reach both matchers, and a bad name or value is an error naming where it came from.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include <polarscan/parameters/slam_options.h>

#include "error_of.h"

namespace polarscan {
namespace parameters {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

SlamSettings settings(const std::vector<Assignment>& options, bool closures = true,
                      const evaluation::MatcherConfig& matcher = evaluation::MatcherConfig()) {
  return slamSettings(matcher, options, closures);
}

Assignment option(const std::string& name, const std::string& value) { return {"slam", name, value, "--" + flagName(name)}; }

TEST(SlamOptions, FlagsAreUniqueDocumentedAndApartFromTheParameterTable) {
  std::set<std::string> flags;
  for (const auto& p : parameterTable()) flags.insert(p.flag());
  for (const SlamOption* o : slamOptions(true)) {
    EXPECT_TRUE(flags.insert(o->flag()).second) << "--" << o->flag() << " twice";
    EXPECT_FALSE(o->help.empty() || o->expected.empty()) << o->name;
    EXPECT_NE(o->describe().find(o->is_switch ? o->help : "; default " + o->default_text), std::string::npos);
  }
  // `odometry` has the options of `slam` but the closure search's.
  std::set<std::string> odometry;
  for (const SlamOption* o : slamOptions(false)) odometry.insert(o->name);
  EXPECT_EQ(odometry.size() + 3, slamOptions(true).size());
  EXPECT_EQ(odometry.count("search_radius") + odometry.count("closure_search_sigma") + odometry.count("max_candidates"), 0u);
  EXPECT_EQ(odometry.count("no_wide_basin") + odometry.count("reference_map"), 2u) << "both commands take them";
  EXPECT_EQ(findSlamOption("scan_timing").flag(), "scan-timing");
  EXPECT_NE(errorOf([] { findSlamOption("scan_timinng"); }).find("known: matcher"), std::string::npos);
}

TEST(SlamOptions, DefaultsAreTheCommandsAndTheMatchersAgree) {
  const SlamSettings s = settings({});
  const slam::OdometryConfig& o = s.slam.odometry;
  EXPECT_EQ(o.keyframe_distance, 0.3);
  EXPECT_EQ(o.keyframe_angle, 10.0 * kDegToRad);  // the CLI's degrees, converted as it always did
  EXPECT_EQ(o.odometry_sigma_rotation, 1.0 * kDegToRad);
  EXPECT_EQ(o.match_outlier_gate, 5.99);
  EXPECT_EQ(o.refinement_keyframes, 5u);
  EXPECT_TRUE(o.fuse_odometry && o.timing.instantaneous() && !o.matcher.robust);
  EXPECT_EQ(s.map.resolution, 0.05);
  EXPECT_TRUE(s.slam.loop_closures);
  EXPECT_EQ(s.slam.loop_closure.search_radius, 2.0);
  EXPECT_FALSE(settings({}, false).slam.loop_closures);
  // The wide basin's and the branch and bound closures' defaults are their configs'.
  EXPECT_TRUE(o.wide_basin.enabled);
  EXPECT_TRUE(o.noise_scale.enabled);
  EXPECT_EQ(o.wide_basin.vote_margin, slam::WideBasinConfig().vote_margin);
  EXPECT_EQ(o.wide_basin.dispute_margin, slam::WideBasinConfig().dispute_margin);
  EXPECT_EQ(o.wide_basin.matcher.translation_penalty, slam::WideBasinConfig::defaultMatcher().translation_penalty);
  EXPECT_EQ(findSlamOption("wide_basin_vote").default_text, "0.3");
  EXPECT_EQ(findSlamOption("wide_basin_penalty").default_text, "0.05");
  EXPECT_EQ(s.slam.loop_closure.guess_search_sigma, 0.25);
  EXPECT_FALSE(s.reference_map);
}

TEST(SlamOptions, EachOptionReachesItsField) {
  const SlamSettings s = settings({option("matcher", "psm+linear+moved"), option("keyframe_distance", "0.5"),
                                   option("keyframe_angle", "20"), option("odometry_noise", "0.01,0.03,2,0.2"),
                                   option("no_odometry_fusion", "true"), option("match_outlier_gate", ".inf"),
                                   option("refine_keyframes", "0"), option("no_wide_basin", "true"),
                                   option("no_noise_scale", "true"), option("no_map_fallback", "true"),
                                   option("wide_basin_vote", ".inf"),
                                   option("dispute_margin", "0.2"), option("wide_basin_penalty", "0.2"),
                                   option("scan_timing", "6.67,13.33"), option("map_resolution", "0.1"),
                                   option("reference_map", "true"), option("search_radius", "30"),
                                   option("closure_search_sigma", ".inf"), option("max_candidates", "2")});
  const slam::OdometryConfig& o = s.slam.odometry;
  EXPECT_TRUE(o.matcher.robust);
  EXPECT_EQ(o.matcher.robust_config.handling, MovedTargetHandling::kRestore);
  EXPECT_EQ(o.matcher.robust_config.restoration.interpolation, Interpolation::kLinear);
  EXPECT_EQ(o.keyframe_distance, 0.5);
  EXPECT_EQ(o.keyframe_angle, 20.0 * kDegToRad);
  EXPECT_EQ(o.odometry_sigma_translation, 0.01);
  EXPECT_EQ(o.odometry_sigma_per_metre, 0.03);
  EXPECT_EQ(o.odometry_sigma_rotation, 2.0 * kDegToRad);
  EXPECT_EQ(o.odometry_sigma_per_radian, 0.2);
  EXPECT_FALSE(o.fuse_odometry);
  EXPECT_TRUE(std::isinf(o.match_outlier_gate));
  EXPECT_EQ(o.refinement_keyframes, 0u);
  EXPECT_FALSE(o.wide_basin.enabled);
  EXPECT_FALSE(o.noise_scale.enabled);
  EXPECT_FALSE(o.wide_basin.map_fallback);
  EXPECT_TRUE(std::isinf(o.wide_basin.vote_margin));
  EXPECT_EQ(o.wide_basin.dispute_margin, 0.2);
  EXPECT_EQ(o.wide_basin.matcher.translation_penalty, 0.2);
  EXPECT_EQ(o.wide_basin.matcher.rotation_penalty, slam::WideBasinConfig::defaultMatcher().rotation_penalty);
  EXPECT_TRUE(s.reference_map);
  EXPECT_TRUE(std::isinf(s.slam.loop_closure.guess_search_sigma));
  EXPECT_DOUBLE_EQ(o.timing.sweep_duration, 6.67e-3);
  EXPECT_DOUBLE_EQ(o.timing.interlace_delay, 13.33e-3);
  EXPECT_EQ(s.map.resolution, 0.1);
  EXPECT_EQ(s.slam.loop_closure.search_radius, 30.0);
  EXPECT_EQ(s.slam.loop_closure.max_search_radius, 30.0);  // raised to the search radius
  EXPECT_EQ(s.slam.loop_closure.max_candidates, 2u);
  EXPECT_TRUE(s.slam.loop_closure.matcher.robust);  // the loop verifier runs the odometry's matcher
  // A later value of an option wins, as a later flag does.
  EXPECT_EQ(settings({option("keyframe_distance", "0.5"), option("keyframe_distance", "0.7")}).slam.odometry.keyframe_distance,
            0.7);
}

TEST(SlamOptions, TheMatchersParametersReachBothMatchers) {
  evaluation::MatcherConfig matcher;
  applyAssignments({{"psm", "max_range", "20", "test"}, {"psm", "sensor", "lms200-361", "test"},
                    {"robust", "max_rounds", "1", "test"}, {"restoration", "interpolation", "nearest", "test"}},
                   matcher);
  const SlamSettings s = settings({option("matcher", "psm+moved")}, true, matcher);
  for (const slam::ScanMatcherConfig* m : {&s.slam.odometry.matcher, &s.slam.loop_closure.matcher}) {
    EXPECT_EQ(m->psm.preprocessing.range_max, 20.0);
    EXPECT_EQ(m->sensor, SensorModel::kSickLms200_361);
    EXPECT_EQ(m->robust_config.max_rounds, 1);
    EXPECT_EQ(m->robust_config.restoration.interpolation, Interpolation::kNearest);
    EXPECT_EQ(m->robust_config.handling, MovedTargetHandling::kRemove);
  }
}

TEST(SlamOptions, BadNamesAndValuesAreNamed) {
  EXPECT_EQ(errorOf([] { settings({option("odometry_noise", "1,2")}); }),
            "--odometry-noise: '1,2' is not T,TM,R,RR (four numbers)");
  EXPECT_EQ(errorOf([] { settings({option("matcher", "icp")}); }),
            "--matcher: 'icp' is not psm, psm+moved or psm+linear+moved");
  EXPECT_EQ(errorOf([] { settings({{"slam", "scan_timing", "6.67,-1", "keyword scan_timing"}}); }),
            "keyword scan_timing: '6.67,-1' is not SWEEP,INTERLACE (two numbers >= 0) [ms]");
  EXPECT_EQ(errorOf([] { settings({option("refine_keyframes", "-1")}); }),
            "--refine-keyframes: '-1' is not a count >= 0 [keyframes]");
  const std::string unknown = errorOf([] { settings({option("search_radius", "3")}, false); });
  EXPECT_EQ(unknown.rfind("--search-radius: unknown option 'search_radius' of `polarscan odometry` (known: matcher, ", 0), 0u)
      << unknown;
  // In range is SlamConfig's and the grid's to say, naming the parameter.
  EXPECT_NE(errorOf<std::invalid_argument>([] { settings({option("keyframe_distance", "-1")}); }).find("keyframe_distance"),
            std::string::npos);
  EXPECT_NE(errorOf<std::invalid_argument>([] { settings({option("map_resolution", "0")}); }).find("resolution"),
            std::string::npos);
  EXPECT_NE(errorOf<std::invalid_argument>([] { settings({option("wide_basin_vote", "-1")}); }).find("vote_margin"),
            std::string::npos);
  EXPECT_NE(errorOf<std::invalid_argument>([] { settings({option("wide_basin_penalty", ".inf")}); })
                .find("translation_penalty"),
            std::string::npos);
  EXPECT_NE(errorOf<std::invalid_argument>([] { settings({option("closure_search_sigma", "0")}); })
                .find("guess_search_sigma"),
            std::string::npos);
  EXPECT_EQ(errorOf([] { settings({option("wide_basin_penalty", "steep")}); }),
            "--wide-basin-penalty: 'steep' is not a number [1/m^2]");
}

}  // namespace
}  // namespace parameters
}  // namespace polarscan
