#include <polarscan/slam/trajectory.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <polarscan/io/format_error.h>
#include <polarscan/slam/timestamps.h>

namespace polarscan {
namespace slam {

namespace {
/** \brief The header, then line(buffer, size, times[i], pose i, scan index i) per pose. */
void writeLines(const std::string& path, const Trajectory& trajectory, const std::vector<double>& times,
                const std::string& header, void (*line)(char*, std::size_t, double, const Pose2&, std::size_t)) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write trajectory '" + path + "'");
  out << header << '\n';
  char buffer[256];
  for (std::size_t i = 0; i < trajectory.poses.size(); ++i) {
    line(buffer, sizeof buffer, times[i], trajectory.poses[i], trajectory.scan(i));
    out << buffer << '\n';
  }
  out.flush();
  if (!out) throw std::runtime_error("cannot write trajectory '" + path + "'");
}
}  // namespace

void writeTrajectoryTsv(const std::string& path, const Trajectory& trajectory) {
  writeLines(path, trajectory, trajectory.times, "# t x y theta scan  [s, m, m, rad, index in the log]",
             [](char* b, std::size_t n, double t, const Pose2& p, std::size_t scan) {
               std::snprintf(b, n, "%.6f\t%.9f\t%.9f\t%.9f\t%zu", t, p.x(), p.y(), p.z(), scan);
             });
}

void writeTrajectoryTum(const std::string& path, const Trajectory& trajectory) {
  const TimestampCheck check = checkTimestamps(trajectory.times);
  std::string header = "# timestamp tx ty tz qx qy qz qw";
  std::vector<double> times = trajectory.times;
  if (!check.usable()) {
    header += "  (timestamp = the scan index; the log's " + check.describe() + ")";
    for (std::size_t i = 0; i < times.size(); ++i) times[i] = static_cast<double>(trajectory.scan(i));
  }
  writeLines(path, trajectory, times, header, [](char* b, std::size_t n, double t, const Pose2& p, std::size_t) {
    std::snprintf(b, n, "%.6f %.9f %.9f 0 0 0 %.9f %.9f", t, p.x(), p.y(), std::sin(0.5 * p.z()), std::cos(0.5 * p.z()));
  });
}

Trajectory readTrajectoryTsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw io::FormatError(path, 0, "cannot open trajectory");
  Trajectory t;
  std::string text;
  std::size_t line = 0, columns = 0, first_line = 0;
  while (std::getline(in, text)) {
    ++line;
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos || text[first] == '#') continue;
    std::istringstream fields(text);
    std::vector<double> v;
    double x;
    while (fields >> x) v.push_back(x);
    const bool numbers = fields.eof();
    if (columns == 0 && numbers && (v.size() == 4 || v.size() == 5)) {
      columns = v.size();
      first_line = line;
    }
    if (!numbers || v.size() != columns)
      throw io::FormatError(path, line,
                            columns == 0 ? "trajectory: expected 5 numbers (t x y theta scan) or 4 (t x y theta), got '" +
                                               text + "'"
                                         : "trajectory: expected " + std::to_string(columns) + " numbers as on line " +
                                               std::to_string(first_line) + ", got '" + text + "'");
    for (double value : v)
      if (!std::isfinite(value)) throw io::FormatError(path, line, "trajectory: a value is not finite: '" + text + "'");
    if (columns == 5) {
      constexpr double kLargestIndex = 9007199254740992.0;  // 2^53: whole numbers up to it are exact doubles
      if (v[4] < 0.0 || v[4] != std::floor(v[4]) || v[4] > kLargestIndex)
        throw io::FormatError(path, line, "trajectory: scan index " + std::to_string(v[4]) + " is not a whole number >= 0");
      const auto scan = static_cast<std::size_t>(v[4]);
      if (!t.scans.empty() && scan <= t.scans.back())
        throw io::FormatError(path, line, "trajectory: scan index " + std::to_string(scan) +
                                              " does not follow the previous line's " + std::to_string(t.scans.back()));
      t.scans.push_back(scan);
    }
    t.times.push_back(v[0]);
    t.poses.emplace_back(v[1], v[2], v[3]);
  }
  if (t.poses.empty()) throw io::FormatError(path, 0, "trajectory holds no pose");
  return t;
}

}  // namespace slam
}  // namespace polarscan
