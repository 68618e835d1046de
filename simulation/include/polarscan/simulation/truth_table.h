#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include <polarscan/simulation/scan_pair.h>

namespace polarscan {
namespace simulation {

/** \brief A malformed truth.tsv; the message starts with "<file>:<line>:" and names the field. */
class TruthTableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** \brief One row of truth.tsv: the current sensor pose in the reference sensor frame.
  *
  * `family` is kept as text so that sets from other sources may use their own labels (no tabs/spaces).
  */
struct TruthRow {
  std::string id;
  std::string family;
  double dx = 0.0;      ///< [m]
  double dy = 0.0;      ///< [m]
  double dtheta = 0.0;  ///< [rad], in (-pi, pi]
  int movers = 0;       ///< number of moving objects; >= 0
};

/** \brief "id\tfamily\tdx\tdy\tdtheta\tmovers" (no newline). */
std::string truthTsvHeader();

/** \brief One tab-separated row (no newline); poses with 9 decimals (nanometres, nanoradians). */
std::string formatTruthRow(const TruthRow& row);

/** \brief The truth row of a simulated pair. */
TruthRow truthRow(const ScanPair& pair);

/** \brief Writes the header and the rows, one per line. */
void writeTruthTable(std::ostream& out, const std::vector<TruthRow>& rows);

/** \brief Parses a truth table; `source` names the stream in errors. Requires the exact header, six
  * tab-separated fields per row, finite numbers, a non-negative integer movers and unique ids; blank lines
  * and a trailing '\r' are accepted. Throws TruthTableError "<source>:<line>: ...".
  */
std::vector<TruthRow> parseTruthTable(std::istream& in, const std::string& source);

/** \brief Reads and parses the file at `path`; throws TruthTableError (also when it cannot be opened). */
std::vector<TruthRow> readTruthTable(const std::string& path);

}  // namespace simulation
}  // namespace polarscan
