// The `polarscan` command-line tool: one binary, one subcommand per file in apps/commands/.
#include <algorithm>
#include <exception>
#include <iostream>

#include "command_registry.h"

namespace polarscan {
namespace apps {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> all;
  return all;
}
}  // namespace

const std::vector<Command>& commands() { return registry(); }

CommandRegistration::CommandRegistration(const char* name, const char* summary, CommandFn run) {
  auto& all = registry();
  all.push_back({name, summary, run});
  std::sort(all.begin(), all.end(), [](const Command& a, const Command& b) { return std::string(a.name) < b.name; });
}

}  // namespace apps
}  // namespace polarscan

namespace {
void printUsage(std::ostream& os) {
  os << "usage: polarscan <command> [options]   (polarscan <command> --help for its options)\n\ncommands:\n";
  for (const auto& c : polarscan::apps::commands()) os << "  " << c.name << std::string(12 - std::min<size_t>(11, std::string(c.name).size()), ' ') << c.summary << "\n";
}
}  // namespace

int main(int argc, char** argv) {
  using namespace polarscan::apps;
  if (argc < 2) {
    printUsage(std::cerr);
    return kExitBadInput;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(std::cout);
    return kExitOk;
  }
  for (const auto& c : commands()) {
    if (name != c.name) continue;
    try {
      return c.run(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const std::exception& e) {
      std::cerr << "polarscan " << name << ": error: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  std::cerr << "polarscan: unknown command '" << name << "'\n";
  printUsage(std::cerr);
  return kExitBadInput;
}
