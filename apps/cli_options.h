#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace polarscan {
namespace apps {

/** \brief Bad usage or bad input of a subcommand; the dispatcher prints it and exits with kExitBadInput. */
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** \brief The command line of one subcommand: named options (Boost.ProgramOptions), required positional
  * arguments, and `--help`.
  *
  * Usage: declare options with options()(...), positionals with positional(), then parse(args).
  */
class CommandLine {
 public:
  /** \brief \param command the subcommand's name; \param synopsis its usage line after "polarscan <command> ";
    * \param description what it does (printed by --help). */
  CommandLine(std::string command, std::string synopsis, std::string description);

  /** \brief Adds named options, e.g. options()("method", po::value<std::string>(), "..."). */
  boost::program_options::options_description_easy_init options() { return named_.add_options(); }

  /** \brief Declares the next positional argument NAME (shown in --help as NAME: help). Optional ones must
    * come last; the command checks their presence with has(). */
  CommandLine& positional(const std::string& name, const std::string& help, bool required = true);

  /** \brief Parses args (args[0] is the subcommand's name). Returns false when --help was given (the help
    * text is then printed on stdout). \throws UsageError on unknown options, missing or extra arguments,
    * or values that do not parse. */
  bool parse(const std::vector<std::string>& args);

  /** \brief True when the option or positional was given (or has a default). */
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  /** \brief The value of an option or positional; the caller must know it is present. */
  template <typename T>
  T get(const std::string& name) const { return values_[name].as<T>(); }

  /** \brief The full --help text. */
  std::string help() const;

 private:
  std::string command_;
  std::string synopsis_;
  std::string description_;
  boost::program_options::options_description named_;
  struct Positional {
    std::string name;
    std::string help;
    bool required;
  };
  std::vector<Positional> positionals_;
  boost::program_options::variables_map values_;
};

/** \brief Parses "x,y,theta" (metres, metres, radians), e.g. a --guess. \throws UsageError naming `field`. */
std::array<double, 3> parsePose(const std::string& text, const std::string& field);

/** \brief Splits a comma-separated list, dropping empty items ("a,,b" -> {a, b}). */
std::vector<std::string> splitList(const std::string& text);

/** \brief Checks that `value` is one of `choices`. \throws UsageError naming `field` and the choices. */
void requireChoice(const std::string& value, const std::vector<std::string>& choices, const std::string& field);

/** \brief Checks that `path` names a readable regular file. \throws UsageError naming `what` and the path. */
void requireInputFile(const std::string& path, const std::string& what);

}  // namespace apps
}  // namespace polarscan
