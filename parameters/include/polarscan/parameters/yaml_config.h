#pragma once

#include <string>
#include <vector>

#include <polarscan/parameters/parameter_table.h>

namespace polarscan {
namespace parameters {

/** \brief The assignments of a YAML parameter file: a map of sections (`psm`, `restoration`, `robust`) to maps of
  * parameter names to scalars, as configToYaml() writes it.
  * \code
  * psm:
  *   sensor: lms200-361
  *   max_range: 30
  * restoration:
  *   interpolation: cartesian
  * \endcode
  * Each assignment's origin is "FILE:LINE". \throws ParameterError naming the file and line of a syntax
  * error, an unknown section or key, or a value that is not a scalar. */
std::vector<Assignment> readYamlAssignments(const std::string& path);

/** \brief The config as YAML that readYamlAssignments() reads back to the same config: every readable
  * parameter of every section, each with a comment giving its unit, range and meaning. */
std::string configToYaml(const evaluation::MatcherConfig& config);

}  // namespace parameters
}  // namespace polarscan
