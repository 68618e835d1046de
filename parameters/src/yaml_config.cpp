#include <polarscan/parameters/yaml_config.h>

#include <sstream>

#include <yaml-cpp/yaml.h>

namespace polarscan {
namespace parameters {

namespace {

std::string where(const std::string& path, const YAML::Mark& mark) {
  return path + ":" + std::to_string(mark.line + 1);
}

}  // namespace

std::vector<Assignment> readYamlAssignments(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ParameterError(path + ": cannot read the parameter file");
  } catch (const YAML::ParserException& e) {
    throw ParameterError(where(path, e.mark) + ": not YAML: " + e.msg);
  }
  std::vector<Assignment> out;
  if (root.IsNull()) return out;  // an empty file sets nothing
  if (!root.IsMap())
    throw ParameterError(where(path, root.Mark()) + ": expected a map of sections (psm:, restoration:, robust:)");
  for (const auto& section : root) {
    const std::string name = section.first.as<std::string>();
    if (sectionParameters(name).empty())
      throw ParameterError(where(path, section.first.Mark()) + ": unknown section '" + name +
                           "' (expected psm, restoration, robust)");
    if (section.second.IsNull()) continue;
    if (!section.second.IsMap())
      throw ParameterError(where(path, section.second.Mark()) + ": section '" + name + "' must be a map of parameters");
    for (const auto& entry : section.second) {
      const std::string key = entry.first.as<std::string>();
      const std::string origin = where(path, entry.first.Mark());
      try {
        findParameter(name, key);
      } catch (const ParameterError& e) {
        throw ParameterError(origin + ": " + e.what());
      }
      if (!entry.second.IsScalar())
        throw ParameterError(origin + ": " + name + "." + key + " must be a single value");
      out.push_back({name, key, entry.second.Scalar(), origin});
    }
  }
  return out;
}

std::string configToYaml(const evaluation::MatcherConfig& config) {
  std::ostringstream os;
  os << "# polarscan parameters: read back with --config FILE (unit, range and meaning after each value)\n";
  std::string section;
  for (const auto& p : parameterTable()) {
    if (!p.format) continue;
    if (p.section != section) {
      section = p.section;
      os << section << ":\n";
    }
    std::string line = "  " + p.name + ": " + p.format(config);
    line += std::string(line.size() < 40 ? 40 - line.size() : 1, ' ');
    os << line << "# " << (p.unit.empty() ? "" : "[" + p.unit + "] ") << p.range << ": " << p.help << "\n";
  }
  return os.str();
}

}  // namespace parameters
}  // namespace polarscan
