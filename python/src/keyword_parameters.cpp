// Python keywords <-> the parameter table (parameters/parameter_table.h), so Python, the CLI and YAML agree.
#include "keyword_parameters.h"

#include <algorithm>

#include <polarscan/parameters/parameter_table.h>

namespace py = pybind11;

namespace polarscan {
namespace python {

namespace {

/** The text of a keyword value: bools as true/false, floats in their shortest round-trip form, sequences of
  * numbers as a comma list. */
std::string valueText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::float_>(value)) return parameters::formatDouble(value.cast<double>());
  if (py::isinstance<py::int_>(value) || py::isinstance<py::str>(value)) return py::str(value);
  if (py::isinstance<py::sequence>(value)) {
    std::string text;
    for (const py::handle item : value.cast<py::sequence>()) {
      if (!py::isinstance<py::float_>(item) && !py::isinstance<py::int_>(item))
        throw py::type_error("expected numbers in the sequence, got " + std::string(py::str(item.get_type())));
      text += (text.empty() ? "" : ",") + valueText(item);
    }
    return text;
  }
  throw py::type_error("expected a number, bool, string or sequence of numbers, got " +
                       std::string(py::str(value.get_type())));
}

}  // namespace

std::vector<Keyword> tableKeywords(const std::vector<std::string>& sections) {
  std::vector<Keyword> out;
  for (const auto& s : sections)
    for (const parameters::Parameter* p : parameters::sectionParameters(s)) out.push_back({s, p->name});
  return out;
}

std::vector<parameters::Assignment> keywordAssignments(const py::kwargs& keywords, const std::vector<Keyword>& known) {
  std::vector<parameters::Assignment> assignments;
  for (const auto& item : keywords) {
    const std::string name = py::str(item.first);
    const auto k = std::find_if(known.begin(), known.end(), [&](const Keyword& kw) { return kw.second == name; });
    if (k == known.end()) {
      std::string names;
      for (const Keyword& kw : known) names += (names.empty() ? "" : ", ") + kw.second;
      throw py::value_error("unknown keyword '" + name + "' (known: " + names + ")");
    }
    assignments.push_back({k->first, name, valueText(item.second), "keyword " + name});
  }
  return assignments;
}

evaluation::MatcherConfig configFromKeywords(const py::kwargs& keywords, const std::vector<std::string>& sections) {
  const std::vector<parameters::Assignment> assignments = keywordAssignments(keywords, tableKeywords(sections));
  evaluation::MatcherConfig config;
  try {
    parameters::applyAssignments(assignments, config);
  } catch (const parameters::ParameterError& e) {
    throw py::value_error(e.what());
  }
  return config;
}

std::string parameterDocs(const std::vector<std::string>& sections) {
  std::string doc = "Keyword parameters (the C++ setters in snake_case; `polarscan params` and --config use the same "
                    "names):\n";
  for (const auto& s : sections)
    for (const parameters::Parameter* p : parameters::sectionParameters(s)) doc += "  " + p->name + ": " + p->describe() + "\n";
  return doc;
}

void bindParameterTable(py::module_& m) {
  m.def("parameters", [](const std::string& section) {
    py::list out;
    for (const auto& p : parameters::parameterTable()) {
      if (!section.empty() && p.section != section) continue;
      py::dict d;
      d["section"] = p.section;
      d["name"] = p.name;
      d["unit"] = p.unit;
      d["default"] = p.defaultText();
      d["range"] = p.range;
      d["help"] = p.help;
      out.append(d);
    }
    return out;
  }, py::arg("section") = "",
        "The parameter table shared with the CLI and --config: [{section, name, unit, default, range, help}] of\n"
        "`section` (psm, restoration, robust) or of all; default '' for write-only entries (psm settings).");
}

py::dict configDict(const evaluation::MatcherConfig& config, const std::vector<std::string>& sections) {
  py::dict d;
  for (const auto& s : sections)
    for (const parameters::Parameter* p : parameters::sectionParameters(s))
      if (p->format) d[py::str(p->name)] = p->format(config);
  return d;
}

}  // namespace python
}  // namespace polarscan
