#include "cli_options.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <sys/stat.h>

namespace po = boost::program_options;

namespace polarscan {
namespace apps {

CommandLine::CommandLine(std::string command, std::string synopsis, std::string description)
    : command_(std::move(command)), synopsis_(std::move(synopsis)), description_(std::move(description)),
      named_("options", 100, 60) {
  named_.add_options()("help,h", "print this help and exit");
}

CommandLine& CommandLine::positional(const std::string& name, const std::string& help, bool required) {
  positionals_.push_back({name, help, required});
  return *this;
}

std::string CommandLine::help() const {
  std::ostringstream os;
  os << "usage: polarscan " << command_ << " " << synopsis_ << "\n\n" << description_ << "\n";
  if (!positionals_.empty()) {
    os << "\narguments:\n";
    for (const auto& p : positionals_)
      os << "  " << p.name << std::string(p.name.size() < 10 ? 10 - p.name.size() : 1, ' ') << p.help << "\n";
  }
  os << "\n" << named_;
  return os.str();
}

bool CommandLine::parse(const std::vector<std::string>& args) {
  po::options_description all;
  all.add(named_);
  po::options_description hidden;
  po::positional_options_description order;
  for (const auto& p : positionals_) {
    hidden.add_options()(p.name.c_str(), po::value<std::string>());
    order.add(p.name.c_str(), 1);
  }
  all.add(hidden);
  const std::vector<std::string> rest(args.begin() + (args.empty() ? 0 : 1), args.end());
  try {
    po::store(po::command_line_parser(rest).options(all).positional(order).run(), values_);
    if (values_.count("help")) {
      std::cout << help();
      return false;
    }
    po::notify(values_);
  } catch (const po::too_many_positional_options_error&) {
    throw UsageError("too many arguments (usage: polarscan " + command_ + " " + synopsis_ + ")");
  } catch (const po::error& e) {
    throw UsageError(std::string(e.what()) + " (see polarscan " + command_ + " --help)");
  }
  for (const auto& p : positionals_) {
    if (p.required && !values_.count(p.name))
      throw UsageError("missing argument " + p.name + " (usage: polarscan " + command_ + " " + synopsis_ + ")");
  }
  return true;
}

std::array<double, 3> parsePose(const std::string& text, const std::string& field) {
  std::vector<std::string> items;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  if (items.size() != 3 || text.empty() || text.back() == ',')
    throw UsageError(field + ": expected three comma-separated numbers x,y,theta (m,m,rad), got '" + text + "'");
  std::array<double, 3> pose{};
  for (std::size_t i = 0; i < 3; ++i) {
    std::size_t used = 0;
    try {
      pose[i] = std::stod(items[i], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != items[i].size() || !std::isfinite(pose[i]))
      throw UsageError(field + ": '" + items[i] + "' is not a finite number (expected x,y,theta in m,m,rad)");
  }
  return pose;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

void requireChoice(const std::string& value, const std::vector<std::string>& choices, const std::string& field) {
  for (const auto& c : choices) {
    if (value == c) return;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
  throw UsageError(field + ": unknown value '" + value + "' (expected " + list + ")");
}

void requireInputFile(const std::string& path, const std::string& what) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throw UsageError(what + " file '" + path + "' does not exist");
  if (!S_ISREG(info.st_mode)) throw UsageError(what + " file '" + path + "' is not a regular file");
  std::ifstream probe(path);
  if (!probe) throw UsageError(what + " file '" + path + "' cannot be read");
}

}  // namespace apps
}  // namespace polarscan
