#pragma once

#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include <polarscan/evaluation/method_runner.h>

namespace polarscan {
namespace python {

/** \brief A MatcherConfig from Python keywords named as in parameters/parameter_table.h (the C++ setters in
  * snake_case) of the given sections. Values may be numbers, bools or the same strings as in YAML.
  * \throws ValueError naming the keyword, its unit and its range. */
evaluation::MatcherConfig configFromKeywords(const pybind11::kwargs& keywords, const std::vector<std::string>& sections);

/** \brief The "Parameters" part of a docstring: every parameter of `sections` with unit, default and range. */
std::string parameterDocs(const std::vector<std::string>& sections);

/** \brief Registers parameters(): the table as a list of dicts (section, name, unit, default, range, help). */
void bindParameterTable(pybind11::module_& m);

/** \brief The config's parameters of `sections` as a dict {name: value text}. */
pybind11::dict configDict(const evaluation::MatcherConfig& config, const std::vector<std::string>& sections);

}  // namespace python
}  // namespace polarscan
