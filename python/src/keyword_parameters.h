#pragma once

#include <string>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>

#include <polarscan/evaluation/method_runner.h>
#include <polarscan/parameters/parameter_table.h>

namespace polarscan {
namespace python {

/** \brief What a keyword may name: {section, name} of a parameter (parameters/parameter_table.h) or of another
  * option (section "slam": parameters/slam_options.h). */
using Keyword = std::pair<std::string, std::string>;

/** \brief The keywords of the parameter table's `sections`. */
std::vector<Keyword> tableKeywords(const std::vector<std::string>& sections);

/** \brief Each keyword as an assignment (origin "keyword NAME") to the one in `known` of its name. Values may be
  * numbers, bools, the same strings as in YAML or on the command line, or sequences of numbers (a comma list:
  * (6.67, 13.33) is "6.67,13.33"). \throws ValueError for a name not in `known` (listing them), TypeError for
  * another type of value. */
std::vector<parameters::Assignment> keywordAssignments(const pybind11::kwargs& keywords, const std::vector<Keyword>& known);

/** \brief A MatcherConfig from Python keywords named as in parameters/parameter_table.h (the C++ setters in
  * snake_case) of the given sections. \throws ValueError naming the keyword, its unit and its range. */
evaluation::MatcherConfig configFromKeywords(const pybind11::kwargs& keywords, const std::vector<std::string>& sections);

/** \brief The "Parameters" part of a docstring: every parameter of `sections` with unit, default and range. */
std::string parameterDocs(const std::vector<std::string>& sections);

/** \brief Registers parameters(): the table as a list of dicts (section, name, unit, default, range, help). */
void bindParameterTable(pybind11::module_& m);

/** \brief The config's parameters of `sections` as a dict {name: value text}. */
pybind11::dict configDict(const evaluation::MatcherConfig& config, const std::vector<std::string>& sections);

}  // namespace python
}  // namespace polarscan
