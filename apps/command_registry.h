#pragma once

#include <string>
#include <vector>

namespace polarscan {
namespace apps {

/** \brief Exit status of every subcommand. */
enum ExitStatus : int {
  kExitOk = 0,            ///< success
  kExitNotConverged = 1,  ///< a match did not converge
  kExitBadInput = 2,      ///< bad input or usage
  kExitSkipped = 3,       ///< done, but some inputs could not be read and were skipped (eval; reported)
};

/** \brief Runs one subcommand; args[0] is the subcommand's name. Returns an ExitStatus. */
using CommandFn = int (*)(const std::vector<std::string>& args);

/** \brief A subcommand of the `polarscan` binary. */
struct Command {
  const char* name;
  const char* summary;
  CommandFn run;
};

/** \brief All registered subcommands, in name order. */
const std::vector<Command>& commands();

/** \brief Registers a subcommand at static-initialisation time (use POLARSCAN_COMMAND). */
struct CommandRegistration {
  CommandRegistration(const char* name, const char* summary, CommandFn run);
};

}  // namespace apps
}  // namespace polarscan

/** \brief Declares a subcommand in one file of apps/commands/: POLARSCAN_COMMAND(match, "summary", runMatch). */
#define POLARSCAN_COMMAND(NAME, SUMMARY, FN) \
  static const ::polarscan::apps::CommandRegistration polarscan_command_##NAME(#NAME, SUMMARY, FN)
