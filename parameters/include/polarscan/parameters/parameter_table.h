#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <polarscan/evaluation/method_runner.h>

namespace polarscan {
namespace parameters {

/** \brief A parameter name or value that cannot be used; the message names where it came from (flag, file and
  * line, keyword), the key, its unit and its valid range. */
class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/** \brief One tunable parameter of a stage (PSM, restoration, robust pipeline), the single description that the CLI flags,
  * the YAML --config reader, `polarscan params` and the Python keywords all use.
  *
  * `name` is the C++ setter's name in snake_case (setMaxRange -> max_range; a field name where the stage
  * has no setter), the key under `section` in YAML, the Python keyword, and with '-' for '_' the CLI flag.
  * Values travel as text: parse() reads what format() writes, exactly (doubles in their shortest
  * round-trip form, +infinity as `.inf`).
  */
struct Parameter {
  /** \brief "psm", "restoration" or "robust". */
  std::string section;
  std::string name;
  /** \brief e.g. "m", "rad", "beams", "m^2", "-" (dimensionless), "" for choices and flags. */
  std::string unit;
  /** \brief Valid values in words, e.g. "> 0", "[0, 1)", "odd, 1 to 15", "linear|nearest". */
  std::string range;
  /** \brief What it does, one sentence. */
  std::string help;
  /** \brief An older CLI spelling also accepted (e.g. "c1"), or empty. */
  std::string alias;
  /** \brief Writes `text` into the config. \throws ParameterError (without origin) when it does not parse. */
  std::function<void(evaluation::MatcherConfig&, const std::string& text)> parse;
  /** \brief The value as text; empty function for write-only entries (`settings`, a base preset). */
  std::function<std::string(const evaluation::MatcherConfig&)> format;
  /** \brief True when the value (in a complete config) is in range. */
  std::function<bool(const evaluation::MatcherConfig&)> valid;

  /** \brief "psm.max_range". */
  std::string key() const { return section + "." + name; }
  /** \brief "max-range". */
  std::string flag() const;
  /** \brief The default's text (format() of a default MatcherConfig); "" for write-only entries. */
  std::string defaultText() const;
  /** \brief "[m] default 0.1; range [0, max_range): help" for --help and docstrings. */
  std::string describe() const;
};

/** \brief Every parameter: the PSM section (settings first, then sensor, preprocessing, matching), the
  * restoration section (Lee et al. 2013, Section 3) and the robust pipeline's (robust/: rounds, fallback
  * sigmas, the moved-return detection), in a fixed order. */
const std::vector<Parameter>& parameterTable();

/** \brief The parameters of one section. */
std::vector<const Parameter*> sectionParameters(const std::string& section);

/** \brief The parameter `name` of `section`. \throws ParameterError listing the section's names. */
const Parameter& findParameter(const std::string& section, const std::string& name);

/** \brief One value to set, with where it came from for the error message ("--max-range", "cfg.yaml:4",
  * "keyword max_range"). */
struct Assignment {
  std::string section;
  std::string name;
  std::string value;
  std::string origin;
};

/** \brief Applies assignments in order, base presets (`psm.settings`) first, then checks every parameter's
  * range. Later assignments of a key win. \throws ParameterError naming the origin, key, unit and range. */
void applyAssignments(const std::vector<Assignment>& assignments, evaluation::MatcherConfig& config);

/** \brief Throws ParameterError naming the key, unit and range of the first parameter out of range. */
void validateParameters(const evaluation::MatcherConfig& config);

/** \brief The config with the PSM "preset" zeros filled in from its sensor (config.psm_sensor), as the
  * matcher will use them; unchanged without a sensor (the preset then depends on each scan's grid). */
evaluation::MatcherConfig resolveSensorPreset(const evaluation::MatcherConfig& config);

/** \brief Shortest text that reads back to exactly `value` ("0.1", "1e-08", ".inf"). */
std::string formatDouble(double value);

/** \brief Reads a finite number or +-infinity (".inf", "inf", YAML's ".Inf"); the whole text must be used.
  * \throws ParameterError (without origin) otherwise. */
double parseReal(const std::string& text);

/** \brief Reads an integer; the whole text must be used. \throws ParameterError (without origin) otherwise. */
long long parseInteger(const std::string& text);

/** \brief Reads true|false (also True, 1, yes, on and their opposites). \throws ParameterError otherwise. */
bool parseBool(const std::string& text);

/** \brief The CLI flag of a parameter or option name: '-' for '_' ("max_range" -> "max-range"). */
std::string flagName(const std::string& name);

}  // namespace parameters
}  // namespace polarscan
