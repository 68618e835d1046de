#pragma once

#include <functional>
#include <string>
#include <vector>

#include <polarscan/evaluation/method_runner.h>
#include <polarscan/parameters/parameter_table.h>
#include <polarscan/slam/occupancy_grid.h>
#include <polarscan/slam/slam.h>

namespace polarscan {
namespace parameters {

/** \brief What a run of `polarscan odometry` or `polarscan slam` is configured with (target
  * polarscan::slam_parameters), and so the Python polarscan.Slam, odometry() and slam_log(). */
struct SlamSettings {
  slam::SlamConfig slam;
  /** \brief The occupancy grid of the map (its resolution is an option). */
  slam::OccupancyGridConfig map;
  /** \brief Also draw the map of the log's reference poses (slam::referenceMap; --reference-map), which only a
    * keyframe log has; default false. */
  bool reference_map = false;
};

/** \brief One option of `polarscan odometry` and `polarscan slam` besides the matcher's parameter table: the
  * one description the CLI flags (--keyframe-distance) and the Python keywords (keyframe_distance) use.
  *
  * Values travel as text and are parsed the same way for both, the defaults too (so a default is exactly
  * what the same text given by hand gives). A new option of the two commands is one more entry in
  * slamOptions(): the CLI declares it and Python accepts it from there.
  */
struct SlamOption {
  /** \brief snake_case: the Python keyword, and with '-' for '_' the CLI flag. */
  std::string name;
  /** \brief The form of a value, as parse errors name it: "a number [m]", "T,TM,R,RR (four numbers)", ... */
  std::string expected;
  /** \brief What it does, with its unit. */
  std::string help;
  /** \brief The value when the option is not given, as text; "false" for a switch. */
  std::string default_text;
  /** \brief Writes `text` into the settings. \throws std::exception when it does not parse. */
  std::function<void(SlamSettings&, const std::string& text)> parse;
  /** \brief Only `slam` has it (the loop closure search), not `odometry`. */
  bool closures_only = false;
  /** \brief A CLI switch without a value (--no-odometry-fusion), "true" when given; in Python a bool. */
  bool is_switch = false;

  /** \brief "keyframe-distance". */
  std::string flag() const { return flagName(name); }
  /** \brief "new keyframe after this distance [m]; default 0.3" for --help and docstrings. */
  std::string describe() const;
};

/** \brief The options of `polarscan slam` (closures) or of `polarscan odometry` (without the closure search's),
  * in the order of --help. */
std::vector<const SlamOption*> slamOptions(bool closures);

/** \brief The option `name` (of either command). \throws ParameterError listing the names. */
const SlamOption& findSlamOption(const std::string& name);

/** \brief The settings of a run: the matcher from `matcher` (the parameter table's sections psm, restoration and
  * robust; the robust pipeline's as `polarscan match --method psm+moved` runs it), then every option of the
  * command, from `options` where given (section "slam", name = SlamOption::name; later ones win) and else from
  * its default; then the whole is checked.
  * \throws ParameterError naming the origin and the value for an option that is unknown to the command or does
  * not parse, std::invalid_argument naming the parameter (SlamConfig::validate) for a value out of range. */
SlamSettings slamSettings(const evaluation::MatcherConfig& matcher, const std::vector<Assignment>& options,
                          bool closures);

}  // namespace parameters
}  // namespace polarscan
