#include <polarscan/simulation/truth_table.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <ostream>
#include <set>
#include <sstream>

namespace polarscan {
namespace simulation {

namespace {

constexpr const char* kColumns[] = {"id", "family", "dx", "dy", "dtheta", "movers"};
constexpr std::size_t kColumnCount = 6;

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    fields.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return fields;
    start = tab + 1;
  }
}

class RowParser {
 public:
  RowParser(const std::string& source, std::size_t line) : source_(source), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw TruthTableError(source_ + ":" + std::to_string(line_) + ": " + what);
  }

  std::string label(const std::string& field, const std::string& text) const {
    if (text.empty()) fail("field '" + field + "' is empty");
    if (text.find_first_of(" \t\r\n") != std::string::npos) fail("field '" + field + "' contains whitespace: '" + text + "'");
    return text;
  }

  double number(const std::string& field, const std::string& text) const {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
      fail("field '" + field + "' is not a finite number: '" + text + "'");
    return value;
  }

  int count(const std::string& field, const std::string& text) const {
    errno = 0;
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || value < 0 || value > 1000000)
      fail("field '" + field + "' is not a non-negative integer: '" + text + "'");
    return static_cast<int>(value);
  }

 private:
  const std::string& source_;
  std::size_t line_;
};

}  // namespace

std::string truthTsvHeader() {
  std::string header;
  for (std::size_t i = 0; i < kColumnCount; ++i) header += (i ? "\t" : "") + std::string(kColumns[i]);
  return header;
}

std::string formatTruthRow(const TruthRow& row) {
  char numbers[128];
  std::snprintf(numbers, sizeof numbers, "%.9f\t%.9f\t%.9f\t%d", row.dx, row.dy, row.dtheta, row.movers);
  return row.id + "\t" + row.family + "\t" + numbers;
}

TruthRow truthRow(const ScanPair& pair) {
  return {pair.id, toString(pair.family), pair.truth.x, pair.truth.y, pair.truth.theta, pair.movers};
}

void writeTruthTable(std::ostream& out, const std::vector<TruthRow>& rows) {
  out << truthTsvHeader() << '\n';
  for (const TruthRow& row : rows) out << formatTruthRow(row) << '\n';
}

std::vector<TruthRow> parseTruthTable(std::istream& in, const std::string& source) {
  std::vector<TruthRow> rows;
  std::set<std::string> ids;
  std::string line;
  std::size_t line_number = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const RowParser parse(source, line_number);
    if (!header_seen) {
      if (line != truthTsvHeader()) parse.fail("expected the header '" + truthTsvHeader() + "' (tab-separated), got '" + line + "'");
      header_seen = true;
      continue;
    }
    const std::vector<std::string> fields = splitTabs(line);
    if (fields.size() != kColumnCount)
      parse.fail("expected " + std::to_string(kColumnCount) + " tab-separated fields, got " + std::to_string(fields.size()));
    TruthRow row;
    row.id = parse.label(kColumns[0], fields[0]);
    row.family = parse.label(kColumns[1], fields[1]);
    row.dx = parse.number(kColumns[2], fields[2]);
    row.dy = parse.number(kColumns[3], fields[3]);
    row.dtheta = parse.number(kColumns[4], fields[4]);
    row.movers = parse.count(kColumns[5], fields[5]);
    if (!ids.insert(row.id).second) parse.fail("duplicate id '" + row.id + "'");
    rows.push_back(row);
  }
  if (!header_seen) throw TruthTableError(source + ":1: empty file, expected the header '" + truthTsvHeader() + "'");
  return rows;
}

std::vector<TruthRow> readTruthTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TruthTableError(path + ":0: cannot open file");
  return parseTruthTable(in, path);
}

}  // namespace simulation
}  // namespace polarscan
